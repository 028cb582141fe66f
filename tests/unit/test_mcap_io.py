"""Tests of the MCAP sink and reader (taxi_sim.mcap_io)."""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from mcap.reader import make_reader

from taxi_sim import __version__
from taxi_sim.errors import InputError
from taxi_sim.mcap_io import RUN_STATUS, McapWriter, read_mcap

STRUT_FIELDS = {"stroke_m": "number", "force_n": "number", "mode": "integer",
                "bottomed": "boolean"}
WHEEL_FIELDS = {"fv_n": "number", "contact": "boolean", "label": "string", "slip_%": "number"}


def _raw(path):
    """(schema, channel, message) triples straight from the mcap library, in file order."""
    with open(path, "rb") as f:
        return list(make_reader(f).iter_messages(log_time_order=False))


def _summary(path):
    with open(path, "rb") as f:
        return make_reader(f).get_summary()


def _write_sample(path, **kwargs):
    """A small file with three topics written by write() and write_many()."""
    n = 250
    t = np.arange(n) * 0.004 + 1e-9 * 3  # times that are not round in binary
    rng = np.random.default_rng(7)
    cols = {"stroke_m": rng.normal(size=n), "force_n": rng.normal(scale=1e5, size=n),
            "mode": rng.integers(-5, 5, size=n), "bottomed": rng.random(n) > 0.5}
    with McapWriter(path, **kwargs) as out:
        out.add_topic("/strut/nose", STRUT_FIELDS, descriptions={"stroke_m": "stroke [m]"})
        out.add_topic("/strut/left_fwd", STRUT_FIELDS, descriptions={"stroke_m": "stroke [m]"})
        out.add_topic("/wheel/nose_l", WHEEL_FIELDS)
        out.write_many("/strut/nose", t, cols)
        for i in range(n):
            out.write("/strut/left_fwd", float(t[i]), {k: v[i] for k, v in cols.items()})
        for i in range(10):
            out.write("/wheel/nose_l", 0.1 * i, {"fv_n": 1.5 * i, "contact": i % 2 == 0,
                                                 "label": f"w{i}", "slip_%": 0.5})
    return t, cols


# ---------------------------------------------------------------------------- round trip
def test_round_trip_values_types_and_nanosecond_times(tmp_path):
    path = tmp_path / "run.mcap"
    t, cols = _write_sample(path)
    run = read_mcap(path)
    assert run.status == "ok" and run.complete
    assert set(run.topics) == {"/strut/nose", "/strut/left_fwd", "/wheel/nose_l"}
    expected_ns = np.array([round(x * 1e9) for x in t], dtype=np.int64)
    for topic in ("/strut/nose", "/strut/left_fwd"):
        got = run[topic]
        assert list(got) == ["t", "stroke_m", "force_n", "mode", "bottomed"]
        np.testing.assert_array_equal(run.log_times[topic], expected_ns)
        np.testing.assert_array_equal(np.rint(got["t"] * 1e9).astype(np.int64), expected_ns)
        # floats survive exactly (shortest repr round trip), not just approximately
        np.testing.assert_array_equal(got["stroke_m"], cols["stroke_m"])
        np.testing.assert_array_equal(got["force_n"], cols["force_n"])
        assert got["mode"].dtype == np.int64
        np.testing.assert_array_equal(got["mode"], cols["mode"])
        assert got["bottomed"].dtype == np.bool_
        np.testing.assert_array_equal(got["bottomed"], cols["bottomed"])
    wheel = run["/wheel/nose_l"]
    np.testing.assert_array_equal(run.log_times["/wheel/nose_l"],
                                  [round(0.1 * i * 1e9) for i in range(10)])
    np.testing.assert_array_equal(wheel["fv_n"], 1.5 * np.arange(10))
    np.testing.assert_array_equal(wheel["contact"], np.arange(10) % 2 == 0)
    assert wheel["label"].tolist() == [f"w{i}" for i in range(10)]
    assert wheel["slip_%"].tolist() == [0.5] * 10
    # log_time and publish_time are both the simulated time
    for _, channel, message in _raw(path):
        assert message.publish_time == message.log_time


@pytest.mark.parametrize("nonfinite", ["omit", "null"])
def test_write_many_is_byte_identical_to_write(tmp_path, nonfinite):
    n = 300
    t = np.linspace(0.0, 3.0, n)
    cols = {"stroke_m": np.cos(t), "force_n": np.where(t > 2.0, np.nan, t * 1e5),
            "mode": np.arange(n) % 3, "bottomed": t > 1.5}
    cols["stroke_m"][::7] = -np.inf
    wheel = {"fv_n": np.arange(n, dtype=np.float32) / 3, "contact": t < 1.0,
             "label": np.array([f'w"{i}\u00e9' for i in range(n)]),
             "slip_%": np.where(t > 2.5, np.nan, t)}
    files = []
    for how in ("many", "one"):
        path = tmp_path / f"{how}.mcap"
        with McapWriter(path, chunk_size=4096, nonfinite=nonfinite) as out:
            out.add_topic("/strut/nose", STRUT_FIELDS)
            out.add_topic("/wheel/nose_l", WHEEL_FIELDS)
            if how == "many":
                out.write_many("/strut/nose", t, cols, batch=64)
                out.write_many("/wheel/nose_l", t, wheel, batch=1000)
            else:
                for i in range(n):
                    out.write("/strut/nose", t[i], {k: v[i] for k, v in cols.items()})
                for i in range(n):
                    out.write("/wheel/nose_l", t[i], {k: v[i] for k, v in wheel.items()})
            counts = out.nonfinite_count
        files.append(path.read_bytes())
        assert counts == int(np.sum(t > 2.0)) + len(range(0, n, 7)) + int(np.sum(t > 2.5))
    assert files[0] == files[1]


def test_reader_returns_time_order(tmp_path):
    path = tmp_path / "order.mcap"
    with McapWriter(path) as out:
        out.add_topic("/airframe", {"az_g": "number"})
        for time_s, value in [(0.3, 3.0), (0.1, 1.0), (0.2, 2.0), (0.0, 0.0)]:
            out.write("/airframe", time_s, {"az_g": value})
    run = read_mcap(path)
    np.testing.assert_array_equal(run["/airframe"]["az_g"], [0.0, 1.0, 2.0, 3.0])
    np.testing.assert_array_equal(run.log_times["/airframe"], [0, 100_000_000, 200_000_000,
                                                               300_000_000])


# ---------------------------------------------------------------------------- schemas
_PY_TYPES = {"number": (int, float), "integer": (int,), "boolean": (bool,), "string": (str,),
             "null": (type(None),)}


def _matches(value, json_type):
    types = json_type if isinstance(json_type, list) else [json_type]
    for kind in types:
        ok = isinstance(value, _PY_TYPES[kind])
        if kind in ("number", "integer") and isinstance(value, bool):
            ok = False
        if ok:
            return True
    return False


def _check_schema_form(schema, fields, nullable_numbers):
    assert schema["type"] == "object"
    assert isinstance(schema["title"], str) and schema["title"]
    assert list(schema["properties"]) == list(fields)
    for name, kind in fields.items():
        declared = schema["properties"][name]["type"]
        if kind == "number" and nullable_numbers:
            assert declared == ["number", "null"]
        else:
            assert declared == kind
    optional = {n for n, k in fields.items() if k == "number" and not nullable_numbers}
    assert set(schema["required"]) == set(fields) - optional


@pytest.mark.parametrize("nonfinite", ["omit", "null"])
def test_schema_per_topic_and_every_message_validates(tmp_path, nonfinite):
    path = tmp_path / "schema.mcap"
    with McapWriter(path, nonfinite=nonfinite, chunk_size=2048) as out:
        out.add_topic("/strut/nose", STRUT_FIELDS)
        out.add_topic("/strut/left_fwd", STRUT_FIELDS)
        out.add_topic("/strut/odd", {"x": "number"})  # same prefix, different fields
        out.add_topic("/wheel/nose_l", WHEEL_FIELDS, title="Nose wheel, left")
        t = np.arange(40) * 0.01
        out.write_many("/strut/nose", t, {"stroke_m": np.where(t > 0.2, np.inf, t),
                                          "force_n": t, "mode": np.zeros(40, int),
                                          "bottomed": t > 0.1})
        out.write("/strut/left_fwd", 0.0, {"stroke_m": float("nan"), "force_n": -0.0,
                                           "mode": np.int64(3), "bottomed": np.bool_(True)})
        out.write("/strut/odd", 0.5, {"x": 2})
        out.write("/wheel/nose_l", 0.5, {"fv_n": 1e300, "contact": False, "label": "é\"x",
                                         "slip_%": 5e-324})

    summary = _summary(path)
    by_topic = {c.topic: c for c in summary.channels.values()}
    for channel in by_topic.values():
        assert channel.message_encoding == "json"
        assert summary.schemas[channel.schema_id].encoding == "jsonschema"
    name = {topic: summary.schemas[c.schema_id].name for topic, c in by_topic.items()}
    assert name["/strut/nose"] == name["/strut/left_fwd"] == "taxi_sim.strut"
    assert by_topic["/strut/nose"].schema_id == by_topic["/strut/left_fwd"].schema_id
    assert name["/strut/odd"] == "taxi_sim.strut.odd"
    assert name["/wheel/nose_l"] == "taxi_sim.wheel"

    fields_of = {"/strut/nose": STRUT_FIELDS, "/strut/left_fwd": STRUT_FIELDS,
                 "/strut/odd": {"x": "number"}, "/wheel/nose_l": WHEEL_FIELDS}
    schema_of = {}
    for topic, channel in by_topic.items():
        schema = json.loads(summary.schemas[channel.schema_id].data)
        _check_schema_form(schema, fields_of[topic], nullable_numbers=(nonfinite == "null"))
        schema_of[topic] = schema
    assert schema_of["/wheel/nose_l"]["title"] == "Nose wheel, left"
    assert read_mcap(path).schemas["/strut/nose"] == schema_of["/strut/nose"]

    try:
        import jsonschema
    except ImportError:  # the hand check below still runs
        jsonschema = None
    if jsonschema is not None:
        for schema in schema_of.values():
            jsonschema.Draft202012Validator.check_schema(schema)

    raw = _raw(path)
    assert len(raw) == 43
    nulls = 0
    for _, channel, message in raw:
        text = message.data.decode()
        for bad in ("NaN", "Infinity", ", ", ": "):
            assert bad not in text
        record = json.loads(text)
        schema = schema_of[channel.topic]
        assert set(record) <= set(schema["properties"])
        assert set(schema["required"]) <= set(record)
        for key, value in record.items():
            assert _matches(value, schema["properties"][key]["type"]), (channel.topic, key, value)
            nulls += value is None
        if jsonschema is not None:
            jsonschema.validate(record, schema)
    assert nulls == (20 if nonfinite == "null" else 0)


def test_zstd_chunks_header_and_library(tmp_path):
    path = tmp_path / "z.mcap"
    _write_sample(path, chunk_size=1024, profile="taxi-sim")
    summary = _summary(path)
    assert len(summary.chunk_indexes) > 3
    assert all(ci.compression == "zstd" for ci in summary.chunk_indexes)
    assert all(ci.compressed_size < ci.uncompressed_size for ci in summary.chunk_indexes)
    with open(path, "rb") as f:
        header = make_reader(f).get_header()
    assert header.library == f"taxi-sim {__version__}"
    assert header.profile == "taxi-sim"
    run = read_mcap(path)
    assert run.library == header.library and run.chunk_count == len(summary.chunk_indexes)


# ---------------------------------------------------------------------------- non-finite
@pytest.mark.parametrize("nonfinite", ["omit", "null"])
def test_nonfinite_values_never_reach_json(tmp_path, nonfinite):
    path = tmp_path / "nan.mcap"
    with McapWriter(path, nonfinite=nonfinite) as out:
        out.add_topic("/airframe", {"az_g": "number", "pitch_rad": "number"})
        out.write("/airframe", 0.0, {"az_g": float("nan"), "pitch_rad": 0.25})
        out.write("/airframe", 0.1, {"az_g": 1.0, "pitch_rad": float("-inf")})
        out.write_many("/airframe", [0.2, 0.3, 0.4],
                       {"az_g": np.array([np.inf, 2.0, np.nan]),
                        "pitch_rad": np.array([0.5, np.nan, 0.75], dtype=np.float32)})
        assert out.nonfinite_count == 5
    texts = [m.data.decode() for _, _, m in _raw(path)]
    if nonfinite == "null":
        assert texts[0] == '{"az_g":null,"pitch_rad":0.25}'
        assert texts[3] == '{"az_g":2.0,"pitch_rad":null}'
    else:
        assert texts[0] == '{"pitch_rad":0.25}'
        assert texts[1] == '{"az_g":1.0}'
        assert texts[3] == '{"az_g":2.0}'
    run = read_mcap(path)
    az = run["/airframe"]["az_g"]
    pitch = run["/airframe"]["pitch_rad"]
    np.testing.assert_array_equal(np.isnan(az), [True, False, True, False, True])
    np.testing.assert_array_equal(np.isnan(pitch), [False, True, False, True, False])
    np.testing.assert_array_equal(az[[1, 3]], [1.0, 2.0])
    np.testing.assert_array_equal(pitch[[0, 2, 4]], [0.25, 0.5, 0.75])
    assert run.metadata[RUN_STATUS]["nonfinite_count"] == "5"
    assert run.metadata[RUN_STATUS]["message_count"] == "5"


# ---------------------------------------------------------------------------- metadata
def test_metadata_and_attachments_round_trip(tmp_path):
    path = tmp_path / "meta.mcap"
    yaml_text = "aircraft: transport-400k\nspeed: 60 kn\n"
    blob = bytes(range(256)) * 3
    with McapWriter(path) as out:
        out.add_metadata("scenario", {"name": "bump-36x3", "speed_mps": 30.5, "gear": [1, 2],
                                      "ok": True, "nested": {"a": np.float64(0.5)},
                                      "bad": float("nan")})
        out.add_attachment("scenario.yaml", yaml_text)
        out.add_attachment("profile.bin", blob, media_type="application/octet-stream",
                           time_s=1.5)
        with pytest.raises(ValueError):
            out.add_metadata(RUN_STATUS, {"status": "forged"})
        out.add_topic("/airframe", {"az_g": "number"})
        out.write("/airframe", 0.0, {"az_g": 0.0})
        out.finish(extra={"wall_time_s": 1.25, "solver": "RK45"})
    run = read_mcap(path)
    meta = run.metadata["scenario"]
    assert meta["name"] == "bump-36x3"
    assert meta["speed_mps"] == "30.5"
    assert json.loads(meta["gear"]) == [1, 2]
    assert meta["ok"] == "true"
    assert json.loads(meta["nested"]) == {"a": 0.5}
    assert meta["bad"] == "null"
    assert run.attachments == {"scenario.yaml": yaml_text.encode(), "profile.bin": blob}
    assert run.attachment_media_types == {"scenario.yaml": "application/yaml",
                                          "profile.bin": "application/octet-stream"}
    status = run.metadata[RUN_STATUS]
    assert status["status"] == "ok" and status["reason"] == ""
    assert status["wall_time_s"] == "1.25" and status["solver"] == "RK45"
    assert status["taxi_sim_version"] == __version__
    with open(path, "rb") as f:
        reader = make_reader(f)
        attachments = {a.name: a for a in reader.iter_attachments()}
    assert attachments["profile.bin"].log_time == 1_500_000_000
    assert attachments["profile.bin"].create_time == 0


# ---------------------------------------------------------------------------- finishing
def test_exception_is_recorded_as_failed_and_reraised(tmp_path):
    path = tmp_path / "fail.mcap"
    with pytest.raises(RuntimeError, match="solver diverged"):
        with McapWriter(path) as out:
            out.add_topic("/airframe", {"az_g": "number"})
            out.write_many("/airframe", np.arange(5) * 0.1, {"az_g": np.arange(5.0)})
            raise RuntimeError("solver diverged at t = 0.5 s")
    assert not os.path.exists(str(path) + ".partial")
    run = read_mcap(path)
    assert run.complete
    assert run.status == "failed"
    assert run.reason == "RuntimeError: solver diverged at t = 0.5 s"
    np.testing.assert_array_equal(run["/airframe"]["az_g"], np.arange(5.0))


def test_keyboard_interrupt_is_recorded_as_interrupted(tmp_path):
    path = tmp_path / "int.mcap"
    with pytest.raises(KeyboardInterrupt):
        with McapWriter(path) as out:
            out.add_topic("/airframe", {"az_g": "number"})
            out.write("/airframe", 0.0, {"az_g": 1.0})
            raise KeyboardInterrupt
    run = read_mcap(path)
    assert run.status == "interrupted" and run.reason == "KeyboardInterrupt"
    assert run["/airframe"]["az_g"].tolist() == [1.0]


def test_finish_is_idempotent_and_explicit_status_wins(tmp_path):
    path = tmp_path / "idem.mcap"
    with McapWriter(path) as out:
        out.add_topic("/airframe", {"az_g": "number"})
        out.finish("failed", "tire burst")
        out.finish("ok")
        assert out.finished and out.status == "failed"
        with pytest.raises(RuntimeError):
            out.write("/airframe", 0.0, {"az_g": 1.0})
    with open(path, "rb") as f:
        records = [m for m in make_reader(f).iter_metadata() if m.name == RUN_STATUS]
    assert len(records) == 1
    run = read_mcap(path)
    assert (run.status, run.reason) == ("failed", "tire burst")


def test_plain_exit_is_ok(tmp_path):
    path = tmp_path / "ok.mcap"
    with McapWriter(path) as out:
        out.add_topic("/airframe", {"az_g": "number"})
    run = read_mcap(path)
    assert run.status == "ok" and run.complete
    assert run["/airframe"]["az_g"].size == 0 and run["/airframe"]["t"].size == 0


# ---------------------------------------------------------------------------- atomic
def test_atomic_mode_leaves_path_untouched_until_finish(tmp_path):
    path = tmp_path / "run.mcap"
    partial = tmp_path / "run.mcap.partial"
    out = McapWriter(path)
    assert out.write_path == str(partial)
    out.add_topic("/airframe", {"az_g": "number"})
    out.write("/airframe", 0.0, {"az_g": 1.0})
    out.flush()
    assert not path.exists() and partial.exists()
    out.finish()
    assert path.exists() and not partial.exists()
    assert read_mcap(path).status == "ok"

    # an existing file is replaced only at finish
    path.write_bytes(b"previous results")
    out = McapWriter(path)
    out.add_topic("/airframe", {"az_g": "number"})
    out.write("/airframe", 0.0, {"az_g": 2.0})
    out.flush()
    assert path.read_bytes() == b"previous results"
    out.finish("failed", "stopped")  # a failed run still replaces it: the file says why
    run = read_mcap(path)
    assert run.status == "failed" and run["/airframe"]["az_g"].tolist() == [2.0]
    assert not partial.exists()


def test_non_atomic_mode_writes_path_directly(tmp_path):
    path = tmp_path / "direct.mcap"
    out = McapWriter(path, atomic=False)
    assert out.write_path == str(path)
    assert path.exists() and not (tmp_path / "direct.mcap.partial").exists()
    out.finish()
    assert read_mcap(path).status == "ok"


# ---------------------------------------------------------------------------- truncation
def _many(path, n=2000, chunk_size=2048):
    with McapWriter(path, chunk_size=chunk_size) as out:
        out.add_metadata("scenario", {"name": "long"})
        out.add_topic("/strut/nose", STRUT_FIELDS)
        t = np.arange(n) * 1e-3
        out.write_many("/strut/nose", t, {"stroke_m": np.sin(t), "force_n": t * 10.0,
                                          "mode": np.arange(n), "bottomed": t > 1.0})
    return t


def test_truncated_file_is_recovered_up_to_last_complete_chunk(tmp_path):
    full = tmp_path / "full.mcap"
    t = _many(full)
    data = full.read_bytes()
    chunks = _summary(full).chunk_indexes
    assert len(chunks) > 10
    ns = np.array([round(x * 1e9) for x in t], dtype=np.int64)

    def cut_and_read(nbytes):
        cut = tmp_path / "cut.mcap"
        cut.write_bytes(data[:nbytes])
        return read_mcap(cut)

    for k in (1, 5, len(chunks) - 1):
        chunk = chunks[k]
        expected = ns[ns <= chunks[k - 1].message_end_time]
        for nbytes in (chunk.chunk_start_offset + chunk.chunk_length // 2,  # inside chunk k
                       chunk.chunk_start_offset,  # right before chunk k
                       chunk.chunk_start_offset + 5,  # inside chunk k's record header
                       chunks[k - 1].chunk_start_offset + chunks[k - 1].chunk_length + 3):
            run = cut_and_read(nbytes)
            assert run.status == "unfinished" and not run.complete
            assert run.chunk_count == k
            np.testing.assert_array_equal(run.log_times["/strut/nose"], expected)
            got = run["/strut/nose"]
            np.testing.assert_array_equal(got["mode"], np.arange(expected.size))
            np.testing.assert_array_equal(got["stroke_m"], np.sin(t[:expected.size]))
            assert run.metadata["scenario"] == {"name": "long"}
            assert RUN_STATUS not in run.metadata

    # killed before the first chunk was complete: no channel, no messages, but readable
    run = cut_and_read(chunks[0].chunk_start_offset + 10)
    assert run.status == "unfinished" and run.topics == {}
    assert run.metadata["scenario"] == {"name": "long"}

    # killed while writing the summary: every message is there, still "unfinished"
    run = cut_and_read(len(data) - 40)
    assert run.status == "unfinished" and "'ok'" in run.reason
    np.testing.assert_array_equal(run.log_times["/strut/nose"], ns)

    # not an MCAP file at all
    with pytest.raises(InputError):
        cut_and_read(4)


def test_corrupted_chunk_stops_reading(tmp_path):
    full = tmp_path / "full.mcap"
    t = _many(full)
    chunks = _summary(full).chunk_indexes
    data = bytearray(full.read_bytes())
    k = 4
    data[chunks[k].chunk_start_offset + chunks[k].chunk_length - 10] ^= 0xFF
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    run = read_mcap(bad)
    assert run.status == "unfinished" and run.chunk_count == k
    ns = np.array([round(x * 1e9) for x in t], dtype=np.int64)
    np.testing.assert_array_equal(run.log_times["/strut/nose"],
                                  ns[ns <= chunks[k - 1].message_end_time])


_KILLED_WRITER = textwrap.dedent("""
    import sys, time
    import numpy as np
    from taxi_sim.mcap_io import McapWriter
    path, n, flush = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
    out = McapWriter(path, chunk_size=2048)
    out.add_metadata("scenario", {"name": "killed"})
    out.add_topic("/strut/nose", {"stroke_m": "number", "force_n": "number",
                                  "mode": "integer", "bottomed": "boolean"})
    for i in range(n):
        out.write("/strut/nose", i * 1e-3, {"stroke_m": float(np.sin(i * 1e-3)),
                                            "force_n": i * 1e-2, "mode": i,
                                            "bottomed": i * 1e-3 > 1.0})
    if flush:
        out.flush()
    print("ready", out.bytes_written, flush=True)
    time.sleep(600)
""")


@pytest.mark.parametrize("flush", [False, True])
def test_sigkilled_writer_leaves_recoverable_file(tmp_path, flush):
    if not hasattr(signal, "SIGKILL"):
        pytest.skip("no SIGKILL on this platform")
    n = 1510
    path = tmp_path / "killed.mcap"
    script = tmp_path / "writer.py"
    script.write_text(_KILLED_WRITER)
    proc = subprocess.Popen([sys.executable, str(script), str(path), str(n), "1" if flush else "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline().split()
        assert line[:1] == ["ready"], proc.stderr.read()
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()
    assert proc.returncode == -signal.SIGKILL
    assert not path.exists()  # atomic mode: the target appears only at finish
    partial = str(path) + ".partial"
    # every byte the writer had emitted reached the OS, none was left in a user-space buffer
    assert os.path.getsize(partial) == int(line[1])
    run = read_mcap(partial)
    assert run.status == "unfinished"
    assert run.metadata["scenario"] == {"name": "killed"}
    got = run.log_times["/strut/nose"]

    if flush:
        expected = n
    else:
        # the same messages, finished normally: all chunks but the last were complete
        # (and, with the per-chunk flush, on disk) when the process was killed
        ref = tmp_path / "ref.mcap"
        with McapWriter(ref, chunk_size=2048) as out:
            out.add_metadata("scenario", {"name": "killed"})
            out.add_topic("/strut/nose", STRUT_FIELDS)
            for i in range(n):
                out.write("/strut/nose", i * 1e-3, {"stroke_m": float(np.sin(i * 1e-3)),
                                                    "force_n": i * 1e-2, "mode": i,
                                                    "bottomed": i * 1e-3 > 1.0})
        chunks = _summary(ref).chunk_indexes
        assert len(chunks) > 10
        # a chunk closed while writing grew past chunk_size; the one finish() closed did not
        last_complete = max(c.message_end_time for c in chunks if c.uncompressed_size > 2048)
        expected = sum(1 for i in range(n) if round(i * 1e-3 * 1e9) <= last_complete)
        assert 0 < expected < n
    assert got.size == expected
    np.testing.assert_array_equal(got, [round(i * 1e-3 * 1e9) for i in range(expected)])
    np.testing.assert_array_equal(run["/strut/nose"]["mode"], np.arange(expected))


def test_unfinished_file_being_written_can_be_read(tmp_path):
    """A reader can look at a file while its writer is still open (same process)."""
    path = tmp_path / "live.mcap"
    out = McapWriter(path, atomic=False, chunk_size=1024)
    out.add_topic("/airframe", {"az_g": "number"})
    out.write_many("/airframe", np.arange(500) * 0.01, {"az_g": np.arange(500.0)})
    out.flush()
    copy = tmp_path / "copy.mcap"
    shutil.copyfile(path, copy)
    run = read_mcap(copy)
    assert run.status == "unfinished"
    np.testing.assert_array_equal(run["/airframe"]["az_g"], np.arange(500.0))
    out.finish()


# ---------------------------------------------------------------------------- input checks
def test_bad_inputs_are_rejected(tmp_path):
    with McapWriter(tmp_path / "bad.mcap") as out:
        with pytest.raises(ValueError):
            out.add_topic("/x", {"a": "float"})
        with pytest.raises(ValueError):
            out.add_topic("/x", {"t": "number"})
        with pytest.raises(ValueError):
            out.add_topic("/", {"a": "number"})
        with pytest.raises(ValueError):
            out.add_topic("/x", {"a": "number"}, descriptions={"b": "no such field"})
        out.add_topic("/x", {"a": "number", "n": "integer", "b": "boolean"})
        with pytest.raises(ValueError):
            out.add_topic("/x", {"a": "number"})
        ok = {"a": 1.0, "n": 1, "b": True}
        with pytest.raises(ValueError):
            out.write("/y", 0.0, ok)
        with pytest.raises(ValueError):
            out.write("/x", -1.0, ok)
        with pytest.raises(ValueError):
            out.write("/x", math.nan, ok)
        with pytest.raises(ValueError):
            out.write("/x", 0.0, {"a": 1.0, "n": 1})
        with pytest.raises(ValueError):
            out.write("/x", 0.0, {**ok, "extra": 1})
        with pytest.raises(ValueError):
            out.write("/x", 0.0, {**ok, "n": 1.5})
        with pytest.raises(TypeError):
            out.write("/x", 0.0, {**ok, "b": 1})
        with pytest.raises(TypeError):
            out.write("/x", 0.0, {**ok, "a": "1.0"})
        with pytest.raises(ValueError):
            out.write_many("/x", [0.0, 0.1], {"a": [1.0], "n": [1, 2], "b": [True, False]})
        with pytest.raises(ValueError):
            out.write_many("/x", [0.0, 0.1], {"a": [1.0, 2.0], "n": [1.0, 2.5],
                                              "b": [True, False]})
        with pytest.raises(TypeError):
            out.write_many("/x", [0.0, 0.1], {"a": [1.0, 2.0], "n": [1, 2], "b": [1, 0]})
        out.write("/x", 0.0, {**ok, "n": 2.0})  # an integral float is an integer
        assert out.message_count == 1
    run = read_mcap(tmp_path / "bad.mcap")
    assert run["/x"]["n"].tolist() == [2] and run.status == "ok"
    with pytest.raises(InputError):
        read_mcap(tmp_path / "missing.mcap")


def test_reader_names_a_file_that_is_not_mcap(tmp_path):
    from taxi_sim.errors import InputError

    empty = tmp_path / "empty.mcap"
    empty.write_bytes(b"")
    text = tmp_path / "notes.mcap"
    text.write_text("hello")
    for path, words in ((empty, "an empty file"), (text, "do not start with the MCAP magic")):
        with pytest.raises(InputError) as exc:
            read_mcap(path)
        assert path.name in str(exc.value) and words in str(exc.value)
