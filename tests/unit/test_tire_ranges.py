"""The tire kernel on a run's concatenated profiles (a vertex range, no views) and without the nearest-distance scans.

Two properties of kernels/tire.py: (1) the kernel called on the whole concatenated arrays of several
profiles with one profile's vertex range [lo, hi) gives the rows of the same kernel called on that
profile alone, to the bit, and a window hint that is the alone call's shifted by lo; (2) with
``nearest`` False (the stepper's Runge-Kutta stages) every row but the deflection is the full call's
to the bit, and the deflection is left unset (NaN), so the scans are really skipped.
"""

from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario
from taxi_sim.dynamics import compiled
from taxi_sim.dynamics.simulation import build_model
from taxi_sim.dynamics.trim import trim
from taxi_sim.kernels import airframe
from taxi_sim.kernels import tiremoments as tm
from taxi_sim.kernels.tire import CONTACT, DEFLECTION, N_ROWS, level_ends, pneumatic_one, spring_one
from taxi_sim.kernels.tireprofile import fill_profile_tables, window_crests
from taxi_sim.tire import PneumaticTire, TireParameters
from taxi_sim.tire.pneumatic import PneumaticTireSet

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
C130 = TireParameters.c130()


def constants():
    c = PneumaticTireSet([PneumaticTire(C130)]).coefficients
    return [c.R0[0], c.rb[0], c.area_scale[0], c.volume_scale[0], c.force_scale[0], c.p_abs0[0], c.p_amb[0],
            c.p_carcass[0]]


def profile(rng, spacing, x0, n):
    """A rough profile of n vertices about ``spacing`` apart from x0, level beyond its ends."""
    x = x0 + np.concatenate([[0.0], np.cumsum(spacing * rng.uniform(0.5, 1.5, n - 1))])
    z = 0.02 * rng.uniform(-1.0, 1.0, n) + 0.01 * np.sin(x)
    return level_ends(x, z, (x[0], x[-1]))


def prepared(profiles, span):
    """The profiles concatenated with their crests, troughs and moment tables, each prepared on its own part
    (as the run's packing does), and each part's [lo, hi)."""
    px = np.concatenate([p[0] for p in profiles])
    pz = np.concatenate([p[1] for p in profiles])
    ends = np.cumsum([0] + [len(p[0]) for p in profiles])
    crest = np.empty(len(px))
    trough = np.empty(len(px))
    tables = np.empty((len(px), tm.N_COLUMNS))
    for a, b in zip(ends[:-1], ends[1:]):
        crest[a:b] = window_crests(px[a:b], pz[a:b], span)
        fill_profile_tables(px[a:b], pz[a:b], span, trough[a:b], tables[a:b])
    return px, pz, crest, trough, tables, list(zip(ends[:-1], ends[1:]))


def rows(r):
    return np.array([r[i] for i in range(N_ROWS)])


def test_a_profile_inside_concatenated_arrays_gives_the_rows_of_the_profile_alone():
    """Offsets into the concatenated arrays (the block origins of the moment tables count from each profile's
    start): the same rows to the bit and the window hint shifted by the profile's first vertex."""
    rng = np.random.default_rng(5)
    k = constants()
    r0 = k[0]
    span = 2.0 * r0
    parts = [profile(rng, 0.3, -20.0, 60), profile(rng, 0.025, -5.0, 800), profile(rng, 0.01, 2.0, 1500)]
    px, pz, crest, trough, tables, ranges = prepared(parts, span)
    seen = {"contact": 0, "hop": 0, "moments": 0}
    for p, (lo, hi) in enumerate(ranges):
        qx, qz = px[lo:hi].copy(), pz[lo:hi].copy()  # the profile alone, in arrays of its own
        qc, qt, qtab = crest[lo:hi].copy(), trough[lo:hi].copy(), tables[lo:hi].copy()
        h_all = np.zeros(1, dtype=np.int64)
        h_one = np.zeros(1, dtype=np.int64)
        for x_s in np.sort(rng.uniform(qx[1] - 1.0, qx[-2] + 1.0, 150)):
            z_s = np.interp(x_s, qx, qz) + r0 - rng.uniform(-0.05, 0.25)
            for nearest in (True, False):
                got = rows(pneumatic_one(px, pz, lo, hi, crest, span, trough, tables, h_all, 0, x_s, z_s, *k,
                                         0.9, 1.4, nearest))
                want = rows(pneumatic_one(qx, qz, 0, len(qx), qc, span, qt, qtab, h_one, 0, x_s, z_s, *k, 0.9, 1.4,
                                          nearest))
                np.testing.assert_array_equal(got, want)
                assert h_all[0] == lo + h_one[0]
            seen["contact"] += want[CONTACT] == 1.0
            seen["hop"] += want[CONTACT] == 0.0
            # the moments were used: the rows differ from the explicit sum's (no tables) in the last bits
            plain = rows(pneumatic_one(qx, qz, 0, len(qx), qc, span, qt[:0], qtab[:0], h_one, 0, x_s, z_s, *k,
                                       0.9, 1.4, True))
            seen["moments"] += p > 0 and not np.array_equal(plain, want)
    assert min(seen.values()) > 10, seen


def test_the_spring_model_inside_concatenated_arrays_gives_the_rows_of_the_profile_alone():
    rng = np.random.default_rng(6)
    parts = [profile(rng, 0.3, -20.0, 60), profile(rng, 0.05, -5.0, 300)]
    px, pz, _, _, _, ranges = prepared(parts, 1.0)
    nodes_d = np.array([[0.0, 0.05, 0.1, 0.2, 0.3], [0.0, 0.04, 0.12, 0.25, 0.3]])
    nodes_f = np.array([[0.0, 1e4, 3e4, 9e4, 1.6e5], [0.0, 2e4, 5e4, 1e5, 1.2e5]])
    slopes = np.diff(nodes_f, axis=1) / np.diff(nodes_d, axis=1)
    for lo, hi in ranges:
        qx, qz = px[lo:hi].copy(), pz[lo:hi].copy()
        for w in (0, 1):
            for x_s in rng.uniform(qx[0] - 1.0, qx[-1] + 1.0, 100):
                z_s = np.interp(x_s, qx, qz) + 0.6 - rng.uniform(-0.05, 0.25)
                got = rows(spring_one(px, pz, lo, hi, x_s, z_s, 0.6, nodes_d, nodes_f, slopes, w))
                want = rows(spring_one(qx, qz, 0, len(qx), x_s, z_s, 0.6, nodes_d[w:w + 1].copy(),
                                       nodes_f[w:w + 1].copy(), slopes[w:w + 1].copy(), 0))
                np.testing.assert_array_equal(got, want)


def _states(model, tr, n, rng):
    pos = tr.position + rng.normal(0, 1, (n, model.n)) * np.concatenate(
        [[0.03, 0.01, 0.01], np.full(model.n_modes, 0.02), np.full(model.n_struts, 0.08)])
    return np.hstack([pos, rng.normal(0, 0.3, (n, model.n))])


def _evaluate(P, model, t, y, nearest):
    acc = np.zeros(model.n)
    wo = np.zeros((airframe.N_WHEEL_ROWS, model.n_wheels))
    so = np.zeros((airframe.N_STRUT_ROWS, model.n_struts))
    airframe.forces(t, y, P, acc, wo, so, np.zeros(1, dtype=np.int64), nearest)
    return acc, wo, so


@pytest.mark.parametrize("runway", ["dense", "spalls-pair-2ft-2.5in.yaml"])
def test_a_stage_evaluation_gives_the_full_evaluations_forces_without_the_deflections(runway):
    """Without the scans (nearest False): accelerations, strut rows and every wheel row but the deflection
    the same to the bit as the full evaluation's; the deflection row is left unset (NaN)."""
    sc = load_scenario(DATA / "scenario-bump.yaml")
    if runway == "dense":  # 25-mm vertices: the interior runs summed by moments
        sc = sc.with_(runway=ROOT / "benchmarks" / "data" / "dense-class-c-25mm.yaml", start_x=50.0)
    else:
        sc = sc.with_(runway=ROOT / "runways" / runway, start_x=99.0)
    model = build_model(sc, "pneumatic")
    tr = trim(model)
    P = compiled.pack(model)
    rng = np.random.default_rng(3)
    in_contact = hop = 0
    for y in _states(model, tr, 60, rng):
        t = rng.uniform(0.0, 0.3)
        acc, wo, so = _evaluate(P, model, t, y, True)
        acc_s, wo_s, so_s = _evaluate(P, model, t, y, False)
        np.testing.assert_array_equal(acc_s, acc)
        np.testing.assert_array_equal(so_s, so)
        keep = [r for r in range(airframe.N_WHEEL_ROWS) if r != DEFLECTION]
        np.testing.assert_array_equal(wo_s[keep], wo[keep])
        assert np.isnan(wo_s[DEFLECTION]).all() and np.isfinite(wo[DEFLECTION]).all()
        in_contact += int((wo[CONTACT] == 1.0).sum())
        hop += int((wo[CONTACT] == 0.0).sum())
    assert in_contact > 50 and hop > 5, (in_contact, hop)


def test_a_roll_with_longitudinal_loads_keeps_the_deflections_in_its_stages():
    """The contact height of a roll's ground forces (L5) reads the deflection: its stages are full evaluations."""
    sc = load_scenario(ROOT / "scenarios" / "takeoff-roll-measured-3track.yaml")
    model = build_model(sc, "pneumatic")
    tr = trim(model)
    P = compiled.pack(model)
    assert P.roll.kind != airframe.LONG_NONE
    rng = np.random.default_rng(4)
    for y in _states(model, tr, 10, rng):
        full = _evaluate(P, model, 0.1, y, True)
        stage = _evaluate(P, model, 0.1, y, False)
        for a, b in zip(stage, full):
            np.testing.assert_array_equal(a, b)
        assert np.isfinite(stage[1][DEFLECTION]).all()
