// Reads an MCAP file with the TypeScript reader @mcap/core and decodes its protobuf messages the way
// Foxglove does (protobufjs Root.fromDescriptor on the FileDescriptorSet schema, lookupType(schema name)).
// Prints JSON: header, per channel the message count, schema, channel metadata, and the first and last message
// (as message paths: nested fields as "field.sub").
// Usage: NODE_PATH=<node_modules with @mcap/core, fzstd, protobufjs> node read_mcap.cjs FILE [indexed|stream]
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const fzstd = require("fzstd");
const protobuf = require("protobufjs");
const descriptor = require("protobufjs/ext/descriptor");

const decompressHandlers = { zstd: (data, size) => fzstd.decompress(data, new Uint8Array(Number(size))) };
const file = process.argv[2];
const mode = process.argv[3] || "indexed";

// A decoded message as {message path: value}: nested messages' fields as "field.sub" (Foxglove's
// message path /topic.field.sub), non-finite numbers and longs as strings.
function plain(obj, prefix = "", out = {}) {
  for (const [k, v] of Object.entries(obj)) {
    const path = prefix + k;
    if (typeof v === "object" && v !== null && !(v instanceof Uint8Array) && !Array.isArray(v)) plain(v, path + ".", out);
    else out[path] = typeof v === "number" && !Number.isFinite(v) ? String(v) : (typeof v === "object" && v !== null ? String(v) : v);
  }
  return out;
}

function decoderFor(schema) {
  const set = descriptor.FileDescriptorSet.decode(schema.data);
  const root = protobuf.Root.fromDescriptor(set);
  root.resolveAll();
  const type = root.lookupType(schema.name);
  return (data) => type.toObject(type.decode(data), { defaults: true, longs: String });
}

async function main() {
  const topics = {};
  const decoders = new Map();
  const schemas = new Map();
  const channels = new Map();
  const seen = (channel, message) => {
    const schema = schemas.get(channel.schemaId);
    let t = topics[channel.topic];
    if (!t) {
      t = topics[channel.topic] = { count: 0, schema: schema.name, encoding: channel.messageEncoding,
                                    schema_encoding: schema.encoding, metadata: Object.fromEntries(channel.metadata),
                                    first: null, last: null, last_time_ns: null };
    }
    if (!decoders.has(schema.id)) decoders.set(schema.id, decoderFor(schema));
    const value = plain(decoders.get(schema.id)(message.data));
    if (t.count === 0) t.first = value;
    t.last = value;
    t.last_time_ns = String(message.logTime);
    t.count += 1;
  };
  const result = { mode, topics, header: null, metadata: [], attachments: [] };
  if (mode === "indexed") {
    const fd = await fs.promises.open(file, "r");
    const size = (await fd.stat()).size;
    const readable = {
      size: async () => BigInt(size),
      read: async (offset, length) => {
        const buf = Buffer.alloc(Number(length));
        await fd.read(buf, 0, Number(length), Number(offset));
        return new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
      },
    };
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    for (const [id, s] of reader.schemasById) schemas.set(id, s);
    for await (const message of reader.readMessages()) seen(reader.channelsById.get(message.channelId), message);
    result.header = reader.header;
    for await (const m of reader.readMetadata()) result.metadata.push(m.name);
    for await (const a of reader.readAttachments()) result.attachments.push(a.name);
    await fd.close();
  } else {
    const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
    reader.append(new Uint8Array(fs.readFileSync(file)));
    for (let rec; (rec = reader.nextRecord()); ) {
      if (rec.type === "Schema") schemas.set(rec.id, rec);
      else if (rec.type === "Channel") channels.set(rec.id, rec);
      else if (rec.type === "Message") seen(channels.get(rec.channelId), rec);
      else if (rec.type === "Header") result.header = rec;
      else if (rec.type === "Metadata") result.metadata.push(rec.name);
      else if (rec.type === "Attachment") result.attachments.push(rec.name);
    }
    result.done = reader.done();
  }
  process.stdout.write(JSON.stringify(result, (k, v) => (typeof v === "bigint" ? String(v) : v)));
}

main().catch((err) => { process.stderr.write(String(err && err.stack || err) + "\n"); process.exit(1); });
