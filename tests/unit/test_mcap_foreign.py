"""MCAP files taxi-sim did not write, and taxi-sim's files read by other readers.

Foreign files are made with the ``mcap`` package's own writer. Each must be
read (protobuf from a standard encoder, the JSON files of taxi-sim 0.1) or be
refused with one InputError naming the file, the topic and what is wrong,
also through ``taxi-sim plot`` (exit 2, one line, no traceback). The
TypeScript check reads a real run with ``@mcap/core`` and decodes it with
protobufjs the way Foxglove does; it is skipped without node and those packages
(``npm install --prefix DIR @mcap/core fzstd protobufjs``, then
``TAXI_SIM_NODE_MODULES=DIR/node_modules``).
"""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from mcap.writer import CompressionType, Writer

from taxi_sim.cli import main
from taxi_sim.errors import InputError
from taxi_sim.mcap_io import McapWriter, read_mcap

ROOT = Path(__file__).resolve().parents[2]
JS = ROOT / "tests" / "js" / "read_mcap.cjs"


def _foreign(path, schema_encoding, schema_data, message_encoding, messages, schema_name="thing",
             compression=CompressionType.ZSTD):
    with open(path, "wb") as f:
        w = Writer(f, compression=compression)
        w.start(profile="", library="someone else")
        sid = w.register_schema(name=schema_name, encoding=schema_encoding, data=schema_data)
        cid = w.register_channel(topic="/stations", message_encoding=message_encoding, schema_id=sid)
        for i, data in enumerate(messages):
            w.add_message(channel_id=cid, log_time=i * 1000, data=data, publish_time=i * 1000)
        w.finish()
    return path


JSON_SCHEMA = json.dumps({"type": "object", "properties": {"pilot_accel_g": {"type": "number"}}}).encode()

REFUSED = {
    "ros1": ("ros1msg", b"float64 pilot_accel_g", "ros1", [b"\0" * 8], "message encoding 'ros1'"),
    "not-json": ("jsonschema", JSON_SCHEMA, "json", [b'{"pilot_accel_g": 1}', b"\xff{"], "is not JSON"),
    "json-list": ("jsonschema", JSON_SCHEMA, "json", [b"[1, 2]"], "JSON list, not an object"),
    "string-number": ("jsonschema", JSON_SCHEMA, "json", [b'{"pilot_accel_g": "0.3 g"}'],
                      "'0.3 g', not a number"),
    "bad-json-schema": ("jsonschema", b"{not json", "json", [b"{}"], "JSON schema 'thing' is not JSON"),
    "proto-bad-schema": ("protobuf", b"\xff\xff\xff", "protobuf", [b""], "not a usable FileDescriptorSet"),
    "proto-no-schema": ("", b"", "protobuf", [b""], "need a protobuf schema"),
}


@pytest.mark.parametrize("case", list(REFUSED))
def test_foreign_files_are_refused_with_one_line(tmp_path, capsys, case):
    enc, data, menc, messages, words = REFUSED[case]
    path = _foreign(tmp_path / f"{case}.mcap", enc, data, menc, messages)
    with pytest.raises(InputError) as exc:
        read_mcap(path)
    text = str(exc.value)
    assert str(path) in text and "/stations" in text and words in text, text
    rc = main(["plot", str(path), "-o", str(tmp_path / "fig.png")])
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1 and words in err and "Traceback" not in err
    assert not (tmp_path / "fig.png").exists()


def _descriptor(tmp_path):
    """A taxi-sim file's Stations schema, to build foreign protobuf files from."""
    path = tmp_path / "ours.mcap"
    with McapWriter(path) as out:
        out.add_topic("/stations", {"pilot_accel_g": "number", "cg_accel_g": "number", "hop": "boolean"})
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        (schema,) = make_reader(f).get_summary().schemas.values()
    return schema.data


def test_protobuf_that_does_not_decode_is_refused(tmp_path):
    path = _foreign(tmp_path / "garbage.mcap", "protobuf", _descriptor(tmp_path), "protobuf",
                    [b"\x09" + b"\0" * 8, b"\x09\x01"], schema_name="taxi_sim.Stations")
    with pytest.raises(InputError, match="does not decode as taxi_sim.Stations"):
        read_mcap(path)
    path = _foreign(tmp_path / "other-type.mcap", "protobuf", _descriptor(tmp_path), "protobuf", [b""],
                    schema_name="taxi_sim.Nothing")
    with pytest.raises(InputError, match="'taxi_sim.Nothing' is not in the schema"):
        read_mcap(path)


def test_protobuf_from_a_standard_encoder_is_read(tmp_path):
    """google.protobuf leaves fields at their default out; the reader gives the defaults (slow path)."""
    pytest.importorskip("google.protobuf", reason="protobuf is not installed")
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    data = _descriptor(tmp_path)
    pool = descriptor_pool.DescriptorPool()
    for fd in descriptor_pb2.FileDescriptorSet.FromString(data).file:
        pool.Add(fd)
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName("taxi_sim.Stations"))
    values = [(0.0, 0.5, False), (0.25, 0.0, True), (float("nan"), -1.0, True)]
    messages = [cls(pilot_accel_g=a, cg_accel_g=b, hop=h).SerializeToString() for a, b, h in values]
    assert len(messages[0]) < len(messages[2])  # not the fixed layout
    path = _foreign(tmp_path / "standard.mcap", "protobuf", data, "protobuf", messages,
                    schema_name="taxi_sim.Stations")
    run = read_mcap(path)
    np.testing.assert_array_equal(run["/stations"]["pilot_accel_g"], [0.0, 0.25, np.nan])
    np.testing.assert_array_equal(run["/stations"]["cg_accel_g"], [0.5, 0.0, -1.0])
    assert run["/stations"]["hop"].tolist() == [False, True, True]
    assert run.status == "unknown" and run.complete and run.library == "someone else"


def test_uncompressed_and_json_files_without_a_schema_are_read(tmp_path):
    path = _foreign(tmp_path / "plain.mcap", "", b"", "json", [b'{"pilot_accel_g": 0.5, "n": 2}',
                                                               b'{"pilot_accel_g": null, "n": 3}'],
                    compression=CompressionType.NONE)
    run = read_mcap(path)
    np.testing.assert_array_equal(run["/stations"]["pilot_accel_g"], [0.5, np.nan])
    assert run["/stations"]["n"].tolist() == [2, 3]


def _json_writer_0_1():
    spec = importlib.util.spec_from_file_location("json_writer_0_1",
                                                  ROOT / "benchmarks" / "baseline" / "json_writer_0_1.py")
    module = importlib.util.module_from_spec(spec)
    import taxi_sim  # the baseline imports its package's __version__ and InputError relatively

    module.__package__ = "taxi_sim"
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    assert taxi_sim
    return module


def test_files_of_taxi_sim_0_1_json_are_read(tmp_path):
    old = _json_writer_0_1()
    path = tmp_path / "old.mcap"
    t = np.arange(50) * 0.01
    with old.McapWriter(path, chunk_size=512) as out:
        out.add_metadata("aircraft", {"nose_strut": "nose"})
        out.add_topic("/strut/nose", {"force_N": "number", "bottomed": "boolean"})
        out.add_topic("/stations", {"pilot_accel_g": "number"})
        out.write_many("/strut/nose", t, {"force_N": np.where(t > 0.3, np.nan, t), "bottomed": t > 0.2})
        out.write_many("/stations", t, {"pilot_accel_g": -t})
    run = read_mcap(path)
    assert run.status == "ok" and run.nose_strut == "nose"
    np.testing.assert_array_equal(run.times_ns, [round(x * 1e9) for x in t])
    np.testing.assert_array_equal(run["/strut/nose"]["force_N"], np.where(t > 0.3, np.nan, t))
    np.testing.assert_array_equal(run["/strut/nose"]["bottomed"], t > 0.2)
    np.testing.assert_array_equal(run["/stations"]["pilot_accel_g"], -t)
    assert run.schemas["/stations"] == {"name": "taxi_sim.stations", "encoding": "json",
                                        "fields": {"pilot_accel_g": "number"}}


def test_unknown_compression_and_unknown_channel(tmp_path):
    path = tmp_path / "ok.mcap"
    with McapWriter(path) as out:
        out.add_topic("/stations", {"pilot_accel_g": "number"})
        out.write_many("/stations", [0.0, 0.1], {"pilot_accel_g": [1.0, 2.0]})
    data = path.read_bytes()
    bad = tmp_path / "brotli.mcap"
    bad.write_bytes(data.replace(b"\x04\x00\x00\x00zstd", b"\x04\x00\x00\x00brot", 1))
    with pytest.raises(InputError, match="compression 'brot'"):
        read_mcap(bad)
    # a channel record whose id differs from the messages' channel
    i = data.index(b"\x04", 8)  # the Channel record follows the Schema record
    assert data[i + 9:i + 11] == b"\x01\x00"
    bad.write_bytes(data[:i + 9] + b"\x07\x00" + data[i + 11:])
    with pytest.raises(InputError, match="channel 1, which no channel record declares"):
        read_mcap(bad)


# ---------------------------------------------------------------------------- the TypeScript reader
def _node_modules():
    node = shutil.which("node")
    where = os.environ.get("TAXI_SIM_NODE_MODULES", "")
    if not node or not where:
        return None, None
    probe = subprocess.run([node, "-e", "require('@mcap/core'); require('fzstd'); require('protobufjs')"],
                           env={**os.environ, "NODE_PATH": where}, capture_output=True)
    return (node, where) if probe.returncode == 0 else (None, None)


def test_typescript_reader_and_protobufjs_read_a_run(tmp_path):
    node, where = _node_modules()
    if node is None:
        pytest.skip("node with @mcap/core, fzstd and protobufjs is not available (set TAXI_SIM_NODE_MODULES)")
    from taxi_sim import load_scenario, simulate
    from taxi_sim.results.sinks import McapSink

    out = tmp_path / "run.mcap"
    sc = load_scenario(ROOT / "tests" / "data" / "scenario-bump.yaml").with_(duration=0.3, output_rate=200.0)
    simulate(sc, sinks=[McapSink(out)], keep=False)
    ours = read_mcap(out)
    cut = tmp_path / "cut.mcap.partial"
    cut.write_bytes(out.read_bytes()[: out.stat().st_size * 2 // 3])
    for path, mode in ((out, "indexed"), (out, "stream"), (cut, "stream")):
        proc = subprocess.run([node, str(JS), str(path), mode], env={**os.environ, "NODE_PATH": where},
                              capture_output=True, text=True, timeout=120)
        if path == cut:  # the stream reader reads the complete chunks, then reports the end
            assert proc.returncode == 0 or "truncated" in proc.stderr.lower(), proc.stderr
            continue
        assert proc.returncode == 0, proc.stderr
        got = json.loads(proc.stdout)
        assert got["header"]["library"] == ours.library
        # one channel per kind of component; Foxglove's message paths /struts.<strut>.<field>
        assert set(got["topics"]) == {"/airframe", "/stations", "/struts", "/wheels"}
        paths = {}  # logical topic -> (channel, path prefix)
        for channel, info in got["topics"].items():
            assert info["count"] == ours.times.size
            assert info["encoding"] == "protobuf" and info["schema_encoding"] == "protobuf"
            assert int(info["last_time_ns"]) == int(ours.times_ns[-1])
            if channel in ("/airframe", "/stations"):
                assert info["schema"] == ours.schemas[channel]["name"]
                paths[channel] = (channel, "")
            else:
                assert info["schema"] == {"/struts": "taxi_sim.Struts", "/wheels": "taxi_sim.Wheels"}[channel]
                for ident, topic in json.loads(info["metadata"]["topics"]):
                    paths[topic] = (channel, ident + ".")
        assert set(paths) == set(ours.topics)
        assert paths["/strut/main-left"] == ("/struts", "main_left.")
        for topic, (channel, prefix) in paths.items():
            last = {k[len(prefix):]: v for k, v in got["topics"][channel]["last"].items() if k.startswith(prefix)}
            assert set(last) == set(ours[topic])  # Foxglove's field names: force_N, not forceN
            for field, value in last.items():
                mine = ours[topic][field][-1]
                if isinstance(value, str):
                    assert str(float(mine)) == {"NaN": "nan"}.get(value, value), (topic, field)
                else:
                    assert value == mine, (topic, field)
        if mode == "indexed":
            assert set(got["metadata"]) >= {"scenario", "aircraft", "run_status"}
