"""The compiled right-hand side and Dormand-Prince stepper against the numpy reference and scipy's RK45."""

from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import RK45

from oracles import model_numpy
from oracles.scipy_stepper import ScipyStepper
from taxi_sim.dynamics import compiled
from taxi_sim import load_scenario, simulate
from taxi_sim.kernels import airframe, dopri
from taxi_sim.dynamics.simulation import build_model
from taxi_sim.dynamics.trim import trim

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
rng = np.random.default_rng(11)


def test_method_coefficients_are_scipys_rk45():
    np.testing.assert_array_equal(dopri.DP_C, RK45.C)
    np.testing.assert_array_equal(dopri.DP_A, RK45.A)
    np.testing.assert_array_equal(dopri.DP_B, RK45.B)
    np.testing.assert_array_equal(dopri.DP_E, RK45.E)
    np.testing.assert_array_equal(dopri.DP_P, RK45.P)


@pytest.mark.parametrize("tire_model", ["pneumatic", "spring"])
@pytest.mark.parametrize("runway", ["bump-6x3in.yaml", "one-side-bump.yaml", "spalls-pair-2ft-2.5in.yaml"])
def test_fused_forces_equal_the_numpy_model(tire_model, runway):
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(runway=ROOT / "runways" / runway, start_x=99.0)
    model = build_model(sc, tire_model)
    tr = trim(model)
    P = compiled.pack(model)
    B = 40
    pos = tr.position + rng.normal(0, 1, (B, model.n)) * np.concatenate(
        [[0.03, 0.01, 0.01], np.full(model.n_modes, 0.02), np.full(model.n_struts, 0.03)])
    vel = rng.normal(0, 0.3, (B, model.n))
    t = rng.uniform(0, 0.2, B)
    acc_ref, parts = model_numpy.evaluate(model, t, pos, vel, details=True)
    acc, w, s = compiled.evaluate(P, t, np.hstack([pos, vel]))
    np.testing.assert_allclose(acc, acc_ref, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(w[:, 0, :], parts["tire_vertical"], rtol=1e-10, atol=1e-6)
    np.testing.assert_allclose(w[:, 1, :], parts["tire_drag"], rtol=1e-10, atol=1e-6)
    for i, name in enumerate(airframe.STRUT_ROWS[:7]):
        np.testing.assert_allclose(s[:, i, :], parts[name], rtol=1e-10, atol=1e-6, err_msg=name)
    assert (parts["tire_vertical"] > 0).sum() > B  # the states do load the tires


def test_tire_calls_are_counted_where_the_tire_is_called():
    """The counter is incremented inside the compiled loop, once per wheel call: a model with one wheel
    removed from the count would differ, and outputs (batch_forces) do not count."""
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(duration=0.2)
    r = simulate(sc)
    f = compiled.rhs_function(compiled.pack(r.model))
    for k in range(5):
        f(0.0, np.concatenate([r.trim.position, np.zeros(r.model.n)]))
    assert f.calls[0] == 5 * r.model.n_wheels
    assert r.stats["tire_calls"] > 0 and r.stats["tire_calls"] % r.model.n_wheels == 0
    assert r.stats["tire_calls"] // r.model.n_wheels == r.stats["rhs_evaluations"]


def test_compiled_stepper_takes_scipys_steps():
    """Same method, same control: the same accepted steps as scipy.integrate.RK45."""
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(duration=0.6)
    model = build_model(sc, "pneumatic")
    tr = trim(model)
    P = compiled.pack(model, sc.duration)
    y0 = np.concatenate([tr.position, np.zeros(model.n)])
    solver = RK45(compiled.rhs_function(P), 0.0, y0, sc.duration, max_step=0.004, rtol=sc.rtol, atol=sc.atol)
    ref_t = []
    while solver.status == "running" and len(ref_t) < 60:
        solver.step()
        ref_t.append(solver.t)
    y, f = y0.copy(), np.empty_like(y0)
    wb = np.empty((airframe.N_WHEEL_ROWS, model.n_wheels))
    sb = np.empty((airframe.N_STRUT_ROWS, model.n_struts))
    counts = np.zeros(dopri.N_COUNTS, dtype=np.int64)
    airframe.rhs(0.0, y, P, f, wb, sb, counts[3:4])
    h = 0.0  # dopri5's first call takes the starting step, scipy's (Hairer, Norsett & Wanner, Sec. II.4)
    nq = airframe.q_offsets(len(model.station_names), model.n_struts, model.n_wheels)[1]
    V, pv, pt, pa = np.zeros((dopri.V_ROWS, nq)), np.full((2, nq), -np.inf), np.zeros((2, nq)), np.zeros((2, nq))
    got_t = []
    t = 0.0
    Y = np.empty((10, model.n * 2))
    T = np.empty(10)
    for _ in range(60):
        t, h, _, _, _, status = dopri.dopri5(
            t, y, f, h, sc.duration, sc.rtol, sc.atol, 0.004, P, 1.0, 1.0, 0.0, Y, T, 1, 1, counts, wb, sb,
            np.empty((7, 2 * model.n)), dopri.DP_A, dopri.DP_B, dopri.DP_C, dopri.DP_E, dopri.DP_P, V, pv, pt, pa,
            np.full(nq, 1e300), np.full(nq, np.inf), np.zeros(0, dtype=np.int64), np.empty((100, 1)), np.zeros(2 * model.n),
            np.zeros((7, 2 * model.n)), np.zeros(1), np.zeros((2, model.n_struts), dtype=np.int64))
        got_t.append(t)
    np.testing.assert_allclose(got_t, ref_t, rtol=1e-9)
    np.testing.assert_allclose(y, solver.y, rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("tire_model", ["pneumatic", "spring"])
def test_compiled_and_scipy_runs_agree_within_tolerance(tire_model):
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(output_rate=500.0)
    a = simulate(sc, tire_model=tire_model, integrator=ScipyStepper)
    b = simulate(sc, tire_model=tire_model, integrator="compiled")
    np.testing.assert_allclose(a["/stations"]["pilot_accel_g"], b["/stations"]["pilot_accel_g"], atol=2e-4)
    np.testing.assert_allclose(a["/strut/nose"]["force_N"], b["/strut/nose"]["force_N"], rtol=1e-4, atol=20.0)
    assert a["/strut/main-left"]["vertical_load_N"].max() == pytest.approx(
        b["/strut/main-left"]["vertical_load_N"].max(), rel=1e-5)


def test_simplified_profile_is_the_same_surface_within_a_micrometre():
    from taxi_sim.dynamics.model import simplified

    # the same surface with thousands of vertices, rounded to the nanometre as a CSV would be
    pieces = [np.linspace(a, b, 1000, endpoint=False) for a, b in ((0, 2), (2, 6), (6, 7))]
    fx = np.concatenate([pieces[0], [2.0], pieces[1], [6.0], pieces[2], [7.0]])
    fz = np.concatenate([np.zeros(1000), [0.0], 0.1 + 0.05 * (pieces[1] - 2), [0.3], np.zeros(1000), [0.0]])
    fz = np.round(fz, 9)
    sx, sz = simplified(fx, fz)
    np.testing.assert_allclose(sx, [0.0, 2.0, 2.0, 6.0, 6.0, 7.0], atol=1e-12)
    np.testing.assert_allclose(sz, [0.0, 0.0, 0.1, 0.3, 0.0, 0.0], atol=1e-8)
    # whatever is dropped, the surface moves by no more than the tolerance
    rng = np.random.default_rng(3)
    rx = np.cumsum(rng.uniform(0.001, 0.3, 3000))
    rz = np.cumsum(rng.normal(0, 1e-6, 3000))
    sx, sz = simplified(rx, rz)
    assert len(sx) < len(rx)
    assert np.abs(np.interp(rx, sx, sz) - rz).max() <= 1e-6 + 1e-15
    # a profile with real roughness keeps nearly all its vertices (only near inflections is it straight)
    cx = np.linspace(0, 10, 1001)
    cz = 1e-2 * np.sin(7 * cx)
    sx, sz = simplified(cx, cz)
    assert len(sx) > 0.95 * len(cx)
    assert np.abs(np.interp(cx, sx, sz) - cz).max() <= 1e-6


def test_the_fused_rhs_calls_the_strut_law_with_the_struts_tire_drag():
    """Bearing friction needs the drag at the axle: the strut law gets the sum of the strut's tire drag."""
    import dataclasses

    from taxi_sim.kernels import strut as strut_law

    sc = load_scenario(DATA / "scenario-bump.yaml").with_(runway=ROOT / "runways" / "bump-6x3in.yaml", start_x=99.0)
    base = build_model(sc)
    struts = tuple(dataclasses.replace(s, oleo=dataclasses.replace(
        s.oleo, bearing_friction_coefficient=0.1, bearing_spacing_extended=0.5, axle_below_bearing_extended=0.8))
        for s in base.aircraft.struts)
    model = build_model(sc, aircraft=dataclasses.replace(base.aircraft, struts=struts))
    tr = trim(model)
    P = compiled.pack(model)
    y = np.concatenate([tr.position, rng.normal(0, 0.2, model.n)])
    acc, w, s = compiled.evaluate(P, [1.02 / model.speed], y)  # the nose tires on the bump at x = 100 m
    drag = s[0, airframe.R_TIRE_DRAG]
    np.testing.assert_allclose(drag, w[0, 1] @ model.wheel_to_strut, rtol=1e-12)
    assert np.abs(drag).max() > 0
    out = np.empty(strut_law.N_OUT)
    for i in range(model.n_struts):
        if abs(s[0, airframe.R_STROKE_RATE, i]) <= strut_law.STICK_VELOCITY:
            continue  # a sticking strut's friction is solved with the airframe (tests/unit/test_stiction.py)
        # the run's law slides at the full friction outside the stick window (S5)
        total = strut_law.strut_force_sliding(i, s[0, airframe.R_STROKE, i], s[0, airframe.R_STROKE_RATE, i],
                                              drag[i], model.SP, model.PIN, True, out)
        assert total == s[0, airframe.R_FORCE, i]
        assert out[strut_law.FRICTION] == s[0, airframe.R_FRICTION, i]


def test_a_point_of_the_step_evaluated_again_comes_from_the_steps_memory_unchanged():
    from taxi_sim.kernels import steppeaks as sp

    sc = load_scenario(DATA / "scenario-bump.yaml")
    model = build_model(sc)
    tr = trim(model)
    P = compiled.pack(model)
    n2 = 2 * model.n
    y = np.concatenate([tr.position, np.zeros(model.n)])
    K = rng.normal(0, 0.5, (7, n2))
    nq = airframe.q_offsets(len(model.station_names), model.n_struts, model.n_wheels)[1]
    nr = len(model.station_names)
    pv, pt, pa = np.full((2, nq), -np.inf), np.zeros((2, nq)), np.zeros((2, nq))
    trace = np.empty((50, 2))
    judge = np.zeros(1, dtype=np.int64)
    counts = np.zeros(dopri.N_COUNTS, dtype=np.int64)
    bufs = (np.empty(n2), np.empty(model.n), np.empty((compiled.N_WHEEL_ROWS, model.n_wheels)),
            np.empty((compiled.N_STRUT_ROWS, model.n_struts)))
    memo = (np.empty(8), np.empty((8, nq)), np.empty((8, nr)))
    Q, R = np.empty(nq), np.empty(nr)
    args = (0.1, 2e-3, y, K, y, K, 2e-3, dopri.DP_P, P, pv, pt, pa, judge, trace)
    n_trace, n_memo = 0, 0
    firsts = {}
    for u in (0.25, -0.25, 0.6180339887, 0.25, 0.6180339887, 0.5):
        before = (pv.copy(), pt.copy(), int(counts[dopri.C_PEAK_EVALS]))
        n_trace, n_memo = sp._point(u, *args, n_trace, counts, *bufs, Q, R, *memo, n_memo)
        if u in firsts:  # the same numbers, no evaluation, nothing recorded again
            np.testing.assert_array_equal(Q, firsts[u][0])
            np.testing.assert_array_equal(R, firsts[u][1])
            assert int(counts[dopri.C_PEAK_EVALS]) == before[2]
            np.testing.assert_array_equal(pv, before[0])
            np.testing.assert_array_equal(pt, before[1])
        else:
            firsts[u] = (Q.copy(), R.copy())
            assert int(counts[dopri.C_PEAK_EVALS]) == before[2] + 1
    assert n_memo == 4 and n_trace == 4 and counts[dopri.C_PEAK_EVALS] == 4
    # a fresh evaluation at a remembered point gives the remembered numbers (the memory is exact)
    fresh = (np.empty(8), np.empty((8, nq)), np.empty((8, nr)))
    sp._point(0.25, *args, 0, counts, *bufs, Q, R, *fresh, 0)
    np.testing.assert_array_equal(Q, firsts[0.25][0])
