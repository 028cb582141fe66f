"""A model's profile preparations (crests, troughs, moment tables) are made once and reused by later packs."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from taxi_sim import load_scenario
from taxi_sim.dynamics import compiled
from taxi_sim.dynamics.simulation import build_model
from taxi_sim.kernels.tireprofile import fill_profile_tables, window_crests

ROOT = Path(__file__).resolve().parents[2]


def test_later_packs_reuse_the_preparations_and_they_are_the_profiles_own():
    sc = load_scenario(ROOT / "scenarios" / "takeoff-roll-measured-3track.yaml")
    model = build_model(sc)
    a = compiled.pack(model, sc.duration)
    b = compiled.pack(model, sc.duration)
    assert len(a.tires.tables) == len(a.tires.px) > 0  # this runway's profiles have tables
    assert b.tires.crest is a.tires.crest and b.tires.trough is a.tires.trough and b.tires.tables is a.tires.tables
    # what is reused is what a fresh preparation of each profile gives
    span = a.tires.crest_span
    for lo, hi in sorted(set(zip(a.tires.p_lo.tolist(), a.tires.p_hi.tolist()))):
        px, pz = a.tires.px[lo:hi], a.tires.pz[lo:hi]
        np.testing.assert_array_equal(a.tires.crest[lo:hi], window_crests(px, pz, span))
        trough, tables = np.full(hi - lo, -np.inf), np.zeros((hi - lo, a.tires.tables.shape[1]))
        fill_profile_tables(px, pz, span, trough, tables)
        np.testing.assert_array_equal(a.tires.trough[lo:hi], trough)
        np.testing.assert_array_equal(a.tires.tables[lo:hi], tables)
    # the trim's pack (no duration) reaches less far beyond the profile ends: its own preparations
    c = compiled.pack(model)
    if len(c.tires.px) != len(a.tires.px) or not np.array_equal(c.tires.px, a.tires.px):
        assert c.tires.crest is not a.tires.crest
    # another model of the same files prepares its own
    other = compiled.pack(build_model(sc), sc.duration)
    assert other.tires.tables is not a.tires.tables
    np.testing.assert_array_equal(other.tires.tables, a.tires.tables)
