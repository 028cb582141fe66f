"""A damaged chunk is reported as damaged (which chunk, which times) and every good chunk is still read.

Issue 22: one flipped bit in chunk 2 of 5 made ``plot`` draw one sample with exit 0; the reader said "no
footer" (the footer was intact) and dropped the three good chunks after it.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from taxi_sim.mcap_io import McapWriter, read_mcap
from taxi_sim.mcap_io.summary import chunk_index as _chunk_index

FIELDS = {"az_g": "number", "stroke_m": "number"}


TOPICS = ("/airframe", "/strut/nose", "/strut/main-left")


def written(path, n=4000, grouped=False):
    """Three topics, one channel each, or /airframe and one /struts channel holding the two struts (a run's file)."""
    t = np.arange(n) * 1e-3

    def cols(k, sl):
        return {"az_g": np.sin(t[sl]) + k, "stroke_m": np.cos(t[sl]) * (k + 1)}

    with McapWriter(path, chunk_size=4096) as out:
        out.add_topic(TOPICS[0], FIELDS)
        if grouped:
            out.add_group("/struts", {topic: FIELDS for topic in TOPICS[1:]})
        else:
            for topic in TOPICS[1:]:
                out.add_topic(topic, FIELDS)
        for i in range(0, n, 250):  # batches, topic after topic, as a run writes them
            sl = slice(i, i + 250)
            out.write_many(TOPICS[0], t[sl], cols(0, sl))
            if grouped:
                out.write_group("/struts", t[sl], {topic: cols(k, sl) for k, topic in enumerate(TOPICS[1:], 1)})
            else:
                for k, topic in enumerate(TOPICS[1:], 1):
                    out.write_many(topic, t[sl], cols(k, sl))
    return t


@pytest.mark.parametrize("grouped", [False, True], ids=["channel per topic", "grouped"])
@pytest.mark.parametrize("where", ["payload", "length field", "opcode"])
def test_a_flipped_bit_loses_its_chunk_only_and_says_which(tmp_path, where, grouped):
    path = tmp_path / "run.mcap"
    t = written(path, grouped=grouped)
    data = bytearray(path.read_bytes())
    chunks = _chunk_index(data)
    assert len(chunks) >= 5
    off, size, t0, t1 = chunks[1]
    k = {"payload": off + size // 2, "length field": off + 3, "opcode": off}[where]
    data[k] ^= 0x08
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        run = read_mcap(bad)
    assert run.complete and run.status == "ok"  # the footer and the run_status record are intact
    assert [(d["chunk"], d["of"]) for d in run.damaged] == [(2, len(chunks))]
    assert run.damaged[0]["start_s"] == pytest.approx(t0 / 1e9) and run.damaged[0]["end_s"] == pytest.approx(t1 / 1e9)
    lines = [str(w.message) for w in caught]
    assert len(lines) == 1 and "chunk 2 of" in lines[0] and "every other chunk was read" in lines[0]
    # every sample outside the lost chunk's time span is there, with its values
    outside = (t < t0 / 1e9 - 1e-12) | (t > t1 / 1e9 + 1e-12)
    assert np.isin(np.round(t[outside] * 1e9).astype(np.int64), run.times_ns).all()
    assert len(run.times) >= outside.sum()
    ref = read_mcap(path)
    keep = np.isin(ref.times_ns, run.times_ns)
    assert list(run.topics) == list(ref.topics) == list(TOPICS)
    for topic in TOPICS:
        for f in FIELDS:
            np.testing.assert_array_equal(run[topic][f], ref[topic][f][keep])


@pytest.mark.parametrize("grouped", [False, True], ids=["channel per topic", "grouped"])
def test_an_intact_file_has_no_damage(tmp_path, grouped):
    path = tmp_path / "run.mcap"
    written(path, grouped=grouped)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run = read_mcap(path)
    assert run.damaged == [] and run.status == "ok" and len(run.times) == 4000
