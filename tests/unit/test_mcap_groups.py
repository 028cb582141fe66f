"""One channel per kind of component (taxi_sim.mcap_io.groups): /struts holds every /strut/<name> as a field.

The values read back are the values written, bit for bit; other readers (the ``mcap`` package and
google.protobuf, independent of taxi-sim's decoder) find them at ``<channel>.<field>.<value>``; files
of the previous format (one channel per component) and nested protobuf from a standard encoder are
read; names that give the same identifier stay apart; wrong grouping metadata is refused.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from taxi_sim.errors import InputError
from taxi_sim.mcap_io import McapWriter, read_mcap
from taxi_sim.mcap_io import decode
from taxi_sim.mcap_io.groups import file_channels, identifiers

FIELDS = {"stroke_m": "number", "force_N": "number", "mode": "integer", "bottomed": "boolean"}
NAMES = ("nose", "main-left-1", "main_left_1", "2nd", "é-gear")


def _columns(rng, n, k):
    """Doubles of every kind (tiny, huge, negative zero, NaN, infinities), integers, booleans."""
    x = rng.standard_normal(n) * 10.0 ** rng.integers(-300, 300, n)
    x[::7] = np.nan
    x[1::11] = np.inf
    x[2::13] = -0.0
    return {"stroke_m": x, "force_N": rng.standard_normal(n) + k, "mode": rng.integers(-2**62, 2**62, n),
            "bottomed": rng.random(n) < 0.5}


def _write(path, n=600, names=NAMES, chunk_size=4096):
    rng = np.random.default_rng(5)
    t = np.arange(n) * 1e-3
    members = {f"/strut/{s}": FIELDS for s in names}
    data = {m: _columns(rng, n, k) for k, m in enumerate(members)}
    with McapWriter(path, chunk_size=chunk_size) as out:
        out.add_topic("/airframe", {"heave_m": "number"})
        out.add_group("/struts", members, title="struts", descriptions={"stroke_m": "stroke [m]"})
        for i in range(0, n, 250):  # batches, as a run writes them
            sl = slice(i, i + 250)
            out.write_many("/airframe", t[sl], {"heave_m": t[sl]})
            out.write_group("/struts", t[sl], {m: {f: a[sl] for f, a in c.items()} for m, c in data.items()})
    return t, data


def _same(a, b):
    """Bit for bit (NaN payloads, the sign of zero)."""
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def test_identifiers_are_distinct_protobuf_identifiers_in_a_fixed_order():
    rng = np.random.default_rng(1)
    alphabet = list("ab_-1 .é")
    for _ in range(300):
        names = list(dict.fromkeys("".join(rng.choice(alphabet, rng.integers(1, 5))) for _ in range(8)))
        got = identifiers(names)
        assert len(set(got)) == len(names)
        assert all(re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", g) for g in got)
        assert identifiers(names) == got  # deterministic
        valid = [n for n in names if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", n)]
        assert identifiers(valid) == valid  # names that are identifiers are kept as they are
    assert identifiers(["main-left-1", "main_left_1", "main_left_1_2"]) == ["main_left_1", "main_left_1_3",
                                                                             "main_left_1_2"]
    assert identifiers(["2nd", "nose"]) == ["c_2nd", "nose"]


def test_a_group_reads_back_bit_for_bit_on_the_fixed_layout_path(tmp_path, monkeypatch):
    path = tmp_path / "g.mcap"
    t, data = _write(path)

    def slow(self, *args):
        raise AssertionError(f"message-by-message decoding of {self.topic}")

    monkeypatch.setattr(decode.ChannelDecoder, "_slow", slow)
    run = read_mcap(path)
    assert list(run.topics) == ["/airframe"] + [f"/strut/{s}" for s in NAMES]
    np.testing.assert_array_equal(run.times_ns, np.round(t * 1e9).astype(np.int64))
    for topic, cols in data.items():
        assert list(run[topic]) == list(FIELDS)
        for f, a in cols.items():
            assert _same(run[topic][f], a), (topic, f)
        assert run.schemas[topic] == {"name": "taxi_sim.Strut", "encoding": "protobuf", "fields": FIELDS}


def test_other_readers_find_the_values_at_channel_field_value(tmp_path):
    pytest.importorskip("google.protobuf", reason="protobuf is not installed")
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    path = tmp_path / "g.mcap"
    t, data = _write(path)
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        (channel,) = [c for c in summary.channels.values() if c.topic == "/struts"]
        pairs = json.loads(channel.metadata["topics"])
        assert pairs == [[i, f"/strut/{s}"] for i, s in zip(identifiers(NAMES), NAMES)]
        schema = summary.schemas[channel.schema_id]
        fds = descriptor_pb2.FileDescriptorSet.FromString(schema.data)
        (file,) = fds.file
        assert schema.name == "taxi_sim.Struts" and [m.name for m in file.message_type] == ["Struts", "Strut"]
        for field, (ident, _) in zip(file.message_type[0].field, pairs):
            assert (field.name, field.type, field.type_name) == (ident, field.TYPE_MESSAGE, ".taxi_sim.Strut")
        comments = {tuple(loc.path): loc.leading_comments for loc in file.source_code_info.location}
        assert comments[(4, 1, 2, 0)] == " stroke [m]"  # the member type's field comments (units)
        assert comments[(4, 0, 2, 1)] == " /strut/main-left-1"
        pool = descriptor_pool.DescriptorPool()
        pool.Add(file)
        cls = message_factory.GetMessageClass(pool.FindMessageTypeByName("taxi_sim.Struts"))
        got = {topic: {f: [] for f in FIELDS} for _, topic in pairs}
        sizes = set()
        for _, ch, message in reader.iter_messages(topics=["/struts"]):
            sizes.add(len(message.data))
            m = cls.FromString(message.data)
            for ident, topic in pairs:
                for f in FIELDS:
                    got[topic][f].append(getattr(getattr(m, ident), f))
        assert len(sizes) == 1  # the fixed layout: every message of the channel has the same bytes
        assert summary.statistics.channel_message_counts[channel.id] == t.size  # one message per sample
    for topic, cols in data.items():
        for f, a in cols.items():
            assert _same(np.array(got[topic][f], dtype=a.dtype), a), (topic, f)


def test_files_of_the_previous_format_one_channel_per_component_are_read(tmp_path):
    path, old = tmp_path / "new.mcap", tmp_path / "old.mcap"
    t, data = _write(path, names=("nose", "main-left"))
    with McapWriter(old) as out:
        out.add_topic("/airframe", {"heave_m": "number"})
        for topic in data:
            out.add_topic(topic, FIELDS)
        out.write_many("/airframe", t, {"heave_m": t})
        for topic, cols in data.items():
            out.write_many(topic, t, cols)
    a, b = read_mcap(path), read_mcap(old)
    assert list(a.topics) == list(b.topics) and a.schemas == b.schemas
    for topic in a.topics:
        for f in a[topic]:
            assert _same(a[topic][f], b[topic][f])


def _foreign(path, schema, channel_metadata, messages):
    with open(path, "wb") as f:
        w = Writer(f, compression=CompressionType.NONE)
        w.start(profile="", library="someone else")
        sid = w.register_schema(name="taxi_sim.Struts", encoding="protobuf", data=schema)
        cid = w.register_channel(topic="/struts", message_encoding="protobuf", schema_id=sid,
                                 metadata=channel_metadata)
        for i, data in enumerate(messages):
            w.add_message(channel_id=cid, log_time=i * 1000, data=data, publish_time=i * 1000)
        w.finish()
    return path


def _schema_and_metadata(tmp_path):
    path = tmp_path / "ours.mcap"
    with McapWriter(path) as out:
        out.add_group("/struts", {"/strut/nose": FIELDS, "/strut/main-left": FIELDS})
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    (channel,) = summary.channels.values()
    return summary.schemas[channel.schema_id].data, dict(channel.metadata)


def test_nested_protobuf_from_a_standard_encoder_is_read(tmp_path):
    """google.protobuf leaves default fields (and empty sub-messages) out: the message-by-message path."""
    pytest.importorskip("google.protobuf", reason="protobuf is not installed")
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    schema, meta = _schema_and_metadata(tmp_path)
    pool = descriptor_pool.DescriptorPool()
    for fd in descriptor_pb2.FileDescriptorSet.FromString(schema).file:
        pool.Add(fd)
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName("taxi_sim.Struts"))
    rows = [({"stroke_m": 0.5, "mode": 3}, {}), ({}, {"force_N": -2.0, "bottomed": True}),
            ({"force_N": float("nan")}, {"stroke_m": 1e-300, "mode": -7})]
    messages = []
    for nose, main in rows:
        m = cls()
        m.nose.CopyFrom(m.nose.__class__(**nose))
        if main:
            m.main_left.CopyFrom(m.main_left.__class__(**main))
        messages.append(m.SerializeToString())
    run = read_mcap(_foreign(tmp_path / "std.mcap", schema, meta, messages))
    assert list(run.topics) == ["/strut/nose", "/strut/main-left"]
    default = {"stroke_m": 0.0, "force_N": 0.0, "mode": 0, "bottomed": False}
    for topic, k in (("/strut/nose", 0), ("/strut/main-left", 1)):
        for f in FIELDS:
            want = [r[k].get(f, default[f]) for r in rows]
            np.testing.assert_array_equal(run[topic][f], want, err_msg=f"{topic} {f}")
    # without the grouping metadata the channel is one topic, its nested values under dotted names
    plain = read_mcap(_foreign(tmp_path / "plain.mcap", schema, {}, messages))
    assert list(plain.topics) == ["/struts"]
    np.testing.assert_array_equal(plain["/struts"]["main_left.force_N"], [0.0, -2.0, 0.0])


@pytest.mark.parametrize("metadata, words", [
    ('[["nose", "/strut/nose"], ["tail", "/strut/tail"]]', "names field 'tail'"),
    ('{"nose": "/strut/nose"}', "not a list of [field, topic] pairs"),
    ('[["nose", "/strut/a"], ["nose", "/strut/b"]]', "names a field or a topic twice"),
    ("[[", "not a list of [field, topic] pairs"),
])
def test_wrong_grouping_metadata_is_refused_naming_the_channel(tmp_path, metadata, words):
    schema, meta = _schema_and_metadata(tmp_path)
    path = _foreign(tmp_path / "bad.mcap", schema, {**meta, "topics": metadata}, [b""])
    with pytest.raises(InputError) as exc:
        read_mcap(path)
    text = str(exc.value)
    assert str(path) in text and "/struts" in text and words in text and "\n" not in text, text


def test_a_recursive_message_type_is_refused(tmp_path):
    from taxi_sim.mcap_io import protobuf as pb

    schema = pb.descriptor_set("taxi_sim.Loop", {"x": "number", "next": ".taxi_sim.Loop"})
    schema_path = tmp_path / "loop2.mcap"
    with open(schema_path, "wb") as f:
        w = Writer(f, compression=CompressionType.NONE)
        w.start(profile="", library="someone else")
        sid = w.register_schema(name="taxi_sim.Loop", encoding="protobuf", data=schema)
        cid = w.register_channel(topic="/loop", message_encoding="protobuf", schema_id=sid)
        w.add_message(channel_id=cid, log_time=0, data=b"", publish_time=0)
        w.finish()
    with pytest.raises(InputError, match="nests messages more than 8 deep"):
        read_mcap(schema_path)


def test_file_channels_groups_each_kind_and_refuses_what_it_cannot_group():
    topics = {"/airframe": {"a": "number"}, "/strut/nose": FIELDS, "/wheel/n-l": {"w": "number"},
              "/strut/main": FIELDS, "/wheel/n-r": {"w": "number"}}
    assert file_channels(topics) == {"/airframe": ["/airframe"], "/struts": ["/strut/nose", "/strut/main"],
                                     "/wheels": ["/wheel/n-l", "/wheel/n-r"]}
    with pytest.raises(ValueError, match="different fields"):
        file_channels({"/strut/a": FIELDS, "/strut/b": {"x": "number"}})
    with pytest.raises(ValueError, match="has the name of the channel"):
        file_channels({"/strut/a": FIELDS, "/struts": FIELDS})


def test_add_group_refuses_members_it_cannot_lay_out(tmp_path):
    with McapWriter(tmp_path / "x.mcap") as out:
        with pytest.raises(ValueError, match="other fields"):
            out.add_group("/struts", {"/strut/a": FIELDS, "/strut/b": {"x": "number"}})
        with pytest.raises(ValueError, match="not strings"):
            out.add_group("/tags", {"/tag/a": {"s": "string"}})
        with pytest.raises(ValueError, match="would have its members' name"):
            out.add_group("/strut", {"/strut/a": FIELDS})
        out.add_group("/struts", {"/strut/a": FIELDS})
        with pytest.raises(ValueError, match="columns for"):
            out.write_group("/struts", [0.0], {"/strut/b": {f: [0] for f in FIELDS}})


def test_a_run_whose_wheel_names_give_one_identifier_keeps_both_wheels(tmp_path):
    """``main-left-o`` and ``main_left_o`` on one aircraft: two fields of /wheels, two topics read back."""
    from pathlib import Path

    from taxi_sim import load_scenario, simulate
    from taxi_sim.results.sinks import McapSink

    data = Path(__file__).resolve().parents[1] / "data"
    aircraft = (data / "tricycle.yaml").read_text().replace("  main-left-i:", "  main_left_o:")
    (tmp_path / "tricycle.yaml").write_text(aircraft)
    (tmp_path / "tire-c130.yaml").write_text((data / "tire-c130.yaml").read_text())
    scenario = (data / "scenario-bump.yaml").read_text()
    runway = re.search(r"^runway:\s*(\S+)", scenario, re.M).group(1)
    (tmp_path / "s.yaml").write_text(scenario.replace(runway, str((data / runway).resolve())))
    out = tmp_path / "run.mcap"
    sc = load_scenario(tmp_path / "s.yaml").with_(duration=0.2, output_rate=100.0)
    result = simulate(sc, sinks=[McapSink(out, full_precision=True)])
    run = read_mcap(out)
    with open(out, "rb") as f:
        (wheels,) = [c for c in make_reader(f).get_summary().channels.values() if c.topic == "/wheels"]
    pairs = dict((t, i) for i, t in json.loads(wheels.metadata["topics"]))
    assert pairs["/wheel/main-left-o"] == "main_left_o" and pairs["/wheel/main_left_o"] == "main_left_o_2"
    for topic in ("/wheel/main-left-o", "/wheel/main_left_o"):
        for f, a in result[topic].items():
            assert _same(run[topic][f], a), (topic, f)
    # six wheels, the two names of one identifier among them: none merged, none lost
    assert set(run.topics) == set(result.topics) and len([t for t in run.topics if t.startswith("/wheel/")]) == 6
