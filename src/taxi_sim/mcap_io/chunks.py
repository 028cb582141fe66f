"""Building MCAP chunks with numpy, and the summary section (MCAP spec, https://mcap.dev/spec).

:class:`ChunkBuilder` packs a batch of fixed-layout messages as one numpy
structured array written into the chunk's bytes (opcode, length, channel,
sequence, ``log_time`` = ``publish_time``, then the protobuf message), keeps
each channel's (log time, offset) pairs for its Message Index record, and
closes the chunk: zstd, CRC-32 of the uncompressed records, Chunk record,
Message Index records, Chunk Index for the summary. :func:`summary` writes
Data End, the summary groups, summary offsets, the footer and the magic.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field

import numpy as np
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import ChunkIndex, DataEnd, Footer, Statistics, SummaryOffset

from . import protobuf as pb

MAGIC = b"\x89MCAP0\r\n"


@dataclass
class _Chunk:
    """The chunk being built: its bytes so far and, per channel, where its messages are."""

    used: int = 0
    start: int = 0
    end: int = 0
    count: int = 0
    index: dict = field(default_factory=dict)  # channel id -> list of (ns array, offsets array)


class ChunkBuilder:
    """The chunk in progress: its bytes, and where each channel's messages are in it."""

    def __init__(self, capacity: int, zstd_level: int):
        import zstandard

        self.zstd = zstandard.ZstdCompressor(level=int(zstd_level))
        self.buf = np.empty(capacity, dtype=np.uint8)
        self.chunk = _Chunk()

    @property
    def used(self) -> int:
        return self.chunk.used

    def room(self, nbytes: int) -> int:
        """Offset where ``nbytes`` more bytes of the chunk go (the buffer grows if needed)."""
        chunk = self.chunk
        need = chunk.used + nbytes
        if need > self.buf.size:
            grown = np.empty(max(need, 2 * self.buf.size), dtype=np.uint8)
            grown[:chunk.used] = self.buf[:chunk.used]
            self.buf = grown
        return chunk.used

    def pack(self, spec, ns, arrays, start: int, stop: int) -> None:
        """Rows [start, stop) of a fixed-layout topic -> Message records in the chunk."""
        k = stop - start
        size = spec.size
        pos = self.room(k * size)
        block = self.buf[pos:pos + k * size]
        block.reshape(k, size)[:] = spec.template
        rec = block.view(spec.dtype)
        seq0 = spec.sequence + start
        rec["h_seq"] = np.arange(seq0, seq0 + k, dtype=np.uint64).astype(np.uint32)
        t = ns[start:stop]
        rec["h_log"] = t
        rec["h_pub"] = t
        for i, a in enumerate(arrays):
            rec[f"v{i}"] = a[start:stop]
        self.note(spec.channel_id, t, pos + size * np.arange(k, dtype=np.uint64), pos + k * size)

    def pack_one(self, spec, ns, arrays, row: int) -> None:
        """One message of a topic without a fixed layout (it has a string field)."""
        body = bytearray()
        for number, (kind, a) in enumerate(zip(spec.types, arrays), start=1):
            value = a[row]
            if kind == "number":
                body += pb.key(number, 1) + struct.pack("<d", float(value))
            elif kind == "integer":
                body += pb.key(number, 1) + struct.pack("<q", int(value))
            elif kind == "boolean":
                body += pb.key(number, 0) + (b"\x01" if value else b"\x00")
            else:
                text = str(value).encode("utf-8")
                body += pb.key(number, 2) + pb.varint(len(text)) + text
        t = int(ns[row])
        rec = struct.pack("<BQHIQQ", Opcode.MESSAGE, 22 + len(body), spec.channel_id,
                          (spec.sequence + row) % (1 << 32), t, t) + bytes(body)
        pos = self.room(len(rec))
        self.buf[pos:pos + len(rec)] = np.frombuffer(rec, dtype=np.uint8)
        self.note(spec.channel_id, ns[row:row + 1], np.array([pos], dtype=np.uint64), pos + len(rec))

    def note(self, channel_id: int, t: np.ndarray, offsets: np.ndarray, used: int) -> None:
        chunk = self.chunk
        lo, hi = int(t.min()), int(t.max())
        if chunk.count == 0:
            chunk.start, chunk.end = lo, hi
        else:
            chunk.start, chunk.end = min(chunk.start, lo), max(chunk.end, hi)
        chunk.count += len(t)
        chunk.used = used
        chunk.index.setdefault(channel_id, []).append((t, offsets))

    def close(self, chunk_start: int):
        """The chunk in progress as (Chunk record + compressed records, Message Index records, ChunkIndex).

        ``chunk_start`` is the file offset where the Chunk record goes; None when the chunk is empty.
        The builder is then ready for the next chunk.
        """
        chunk = self.chunk
        if chunk.count == 0:
            return None
        data = self.buf[:chunk.used]
        compressed = self.zstd.compress(data)
        head = struct.pack("<QQQI", chunk.start, chunk.end, chunk.used, zlib.crc32(data))
        head += struct.pack("<I", 4) + b"zstd" + struct.pack("<Q", len(compressed))
        record = struct.pack("<BQ", Opcode.CHUNK, len(head) + len(compressed)) + head
        index_start = chunk_start + len(record) + len(compressed)
        parts, offsets, pos = [], {}, index_start
        for cid, entries in chunk.index.items():
            pairs = np.empty((sum(len(t) for t, _ in entries), 2), dtype="<u8")
            i = 0
            for t, o in entries:
                pairs[i:i + len(t), 0] = t
                pairs[i:i + len(t), 1] = o
                i += len(t)
            body = pairs.tobytes()
            rec = struct.pack("<BQHI", Opcode.MESSAGE_INDEX, 6 + len(body), cid, len(body)) + body
            offsets[cid] = pos
            pos += len(rec)
            parts.append(rec)
        index = ChunkIndex(
            message_start_time=chunk.start, message_end_time=chunk.end,
            chunk_start_offset=chunk_start, chunk_length=len(record) + len(compressed),
            message_index_offsets=offsets, message_index_length=pos - index_start,
            compression="zstd", compressed_size=len(compressed), uncompressed_size=chunk.used)
        self.chunk = _Chunk()
        return record + compressed, b"".join(parts), index


def summary(w, pos: int) -> bytes:
    """Data End, the summary section, the footer and the closing magic of writer ``w`` at file offset ``pos``."""
    b = RecordBuilder()
    DataEnd(data_section_crc=0).write(b)
    data_end = b.end()
    start = pos + len(data_end)
    tr = w._time_range or [0, 0]
    groups = [
        (Opcode.SCHEMA, w._schema_records), (Opcode.CHANNEL, w._channels),
        (Opcode.STATISTICS, [Statistics(
            message_count=w.message_count, schema_count=len(w._schema_records),
            channel_count=len(w._channels), attachment_count=len(w._attachment_indexes),
            metadata_count=len(w._metadata_indexes), chunk_count=len(w._chunk_indexes),
            message_start_time=tr[0], message_end_time=tr[1],
            channel_message_counts=dict(w._channel_counts))]),
        (Opcode.CHUNK_INDEX, w._chunk_indexes),
        (Opcode.ATTACHMENT_INDEX, w._attachment_indexes),
        (Opcode.METADATA_INDEX, w._metadata_indexes)]
    s = RecordBuilder()
    offsets = []
    for opcode, records in groups:
        g0 = s.count
        for r in records:
            r.write(s)
        offsets.append(SummaryOffset(group_opcode=opcode, group_start=start + g0,
                                     group_length=s.count - g0))
    offset_start = start + s.count
    for o in offsets:
        o.write(s)
    summary = s.end()
    crc = zlib.crc32(summary)
    crc = zlib.crc32(struct.pack("<BQQQ", Opcode.FOOTER, 20, start, offset_start), crc)
    f = RecordBuilder()
    Footer(summary_start=start, summary_offset_start=offset_start, summary_crc=crc).write(f)
    return data_end + summary + f.end() + MAGIC
