"""The stick-slip system's in-place Cholesky solve (kernels.spd) against numpy.linalg.solve.

Tolerances come from backward-error analysis, not from the answers: a computed x of A x = b
has the normwise backward error eta = ||b - A x|| / (||A|| ||x||) (the smallest ||dA|| / ||A||
with (A + dA) x = b); Cholesky's is at most n gamma_{3n+1} (Higham, "Accuracy and Stability
of Numerical Algorithms", 2nd ed., Theorem 10.4 with || |R^T||R| ||_2 <= n ||A||_2), and the
forward error of a solution with backward error eta is at most kappa eta / (1 - kappa eta)
(kappa the 2-norm condition number), which bounds the distance to numpy's solution through
the backward errors of both.
"""

from itertools import combinations
from pathlib import Path

import numpy as np
import pytest

from taxi_sim.kernels.spd import solve_sub

ROOT = Path(__file__).resolve().parents[2]
U = np.finfo(float).eps / 2  # unit roundoff


def gamma(k):
    return k * U / (1.0 - k * U)


def backward_error(A, x, b):
    """An upper bound of the normwise backward error of x: the residual in extended precision plus its
    own rounding bound, gamma_{n+1} (|b| + |A||x|) in that precision (Higham, section 3.5)."""
    n = len(b)
    ld = np.longdouble
    r = b.astype(ld) - A.astype(ld) @ x.astype(ld)
    u = float(np.finfo(ld).eps) / 2
    slack = (n + 1) * u / (1 - (n + 1) * u) * np.linalg.norm(np.abs(b) + np.abs(A) @ np.abs(x))
    return (float(np.linalg.norm(r.astype(float))) + slack) / (np.linalg.norm(A, 2) * np.linalg.norm(x))


def spd(rng, n, cond):
    """A random symmetric positive definite matrix with 2-norm condition number ``cond``."""
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    a = (q * np.logspace(0.0, -np.log10(cond), n)) @ q.T
    return 0.5 * (a + a.T)


def ours(A, b, idx=None, solver=solve_sub):
    c = len(b)
    idx = np.arange(c, dtype=np.int64) if idx is None else np.asarray(idx, dtype=np.int64)
    work = np.full((A.shape[0] + 2, A.shape[0] + 2), np.nan)  # larger than needed, garbage outside c x c
    x = np.concatenate([b, [np.nan, np.nan]])
    solver(A, idx, c, work, x)
    assert np.all(np.isnan(x[c:]))  # nothing written past the system
    return x[:c]


def check_against_numpy(A, b, x):
    n = len(b)
    kappa = np.linalg.cond(A, 2)
    eta = backward_error(A, x, b)
    assert eta <= n * gamma(3 * n + 1)
    ref = np.linalg.solve(A, b)
    eta_ref = backward_error(A, ref, b)
    bound = kappa * eta / (1 - kappa * eta) + kappa * eta_ref / (1 - kappa * eta_ref)
    # the bound is relative to the exact solution; the computed one is within it of the exact
    assert np.linalg.norm(x - ref) <= bound * np.linalg.norm(ref) / (1 - kappa * eta_ref / (1 - kappa * eta_ref))


@pytest.mark.parametrize("solver", [solve_sub, getattr(solve_sub, "py_func", solve_sub)], ids=["compiled", "python"])
@pytest.mark.parametrize("cond", [1e1, 1e4, 1e10])
def test_random_systems_against_numpy(solver, cond):
    rng = np.random.default_rng(int(np.log10(cond)))
    for n in range(1, 11):
        for _ in range(20):
            A = spd(rng, n, cond)
            b = rng.standard_normal(n)
            check_against_numpy(A, b, ours(A, b, solver=solver))


def test_a_submatrix_picked_by_index_in_any_order():
    rng = np.random.default_rng(7)
    D = spd(rng, 9, 1e3)
    for idx in ([4], [8, 0, 3], [2, 7, 5, 1, 6], list(range(9))[::-1]):
        sub = D[np.ix_(idx, idx)]
        b = rng.standard_normal(len(idx))
        x = ours(D, b, idx)
        check_against_numpy(sub, b, x)


@pytest.mark.parametrize("solver", [solve_sub, getattr(solve_sub, "py_func", solve_sub)], ids=["compiled", "python"])
def test_singular_or_indefinite_is_refused(solver):
    # numpy.linalg.solve (LAPACK dgesv), used before, raises LinAlgError on an exactly singular matrix
    v = np.array([1.0, 2.0, 3.0])
    singular = np.outer(v, v)
    with pytest.raises(np.linalg.LinAlgError):
        np.linalg.solve(np.array([[1.0, 2.0], [2.0, 4.0]]), np.ones(2))
    for A in (singular, np.diag([1.0, -1.0, 2.0]), np.zeros((3, 3)), np.diag([1.0, np.nan, 1.0])):
        with pytest.raises(np.linalg.LinAlgError):
            ours(A, np.ones(3), solver=solver)


def _shipped_stick_matrices():
    from taxi_sim.aircraft.loader import load_aircraft
    from taxi_sim.dynamics.compiled import pack
    from taxi_sim.dynamics.simulation import build_model
    from taxi_sim.inputs.scenario import load_scenario

    scenario = load_scenario(ROOT / "scenarios" / "benchmark-60kt-ramp.yaml")
    for path in sorted((ROOT / "aircraft").glob("*.yaml")):
        model = build_model(scenario, aircraft=load_aircraft(path))
        yield path.stem, pack(model).gear.stick_D


def test_shipped_aircraft_stick_matrices_are_spd_and_solve_as_numpy():
    seen = 0
    rng = np.random.default_rng(3)
    for name, D in _shipped_stick_matrices():
        ns = D.shape[0]
        assert ns >= 3, name
        assert np.array_equal(D, D.T), name                       # symmetric (the Cholesky premise) ...
        assert np.linalg.eigvalsh(D).min() > 0.0, name            # ... and positive definite
        for c in range(1, ns + 1):                                # every set of sticking struts
            for idx in combinations(range(ns), c):
                sub = D[np.ix_(idx, idx)]
                b = rng.standard_normal(c) * np.abs(np.diag(sub)) * 1e5  # stroke-acceleration scales
                check_against_numpy(sub, b, ours(D, b, idx))
        seen += 1
    assert seen >= 2


def test_stick_with_its_work_arrays_as_with_fresh_ones():
    """The preallocated work arrays (reused between evaluations) give what fresh ones give."""
    from taxi_sim.dynamics.compiled import evaluate, pack
    from taxi_sim.dynamics.simulation import build_model
    from taxi_sim.dynamics.trim import trim
    from taxi_sim.inputs.scenario import load_scenario
    from taxi_sim.kernels import airframe as kf
    from taxi_sim.kernels import strut as strut_law

    model = build_model(load_scenario(ROOT / "scenarios" / "benchmark-60kt-ramp.yaml"))
    tr = trim(model)
    P = pack(model, 2.0)
    n = model.n
    rng = np.random.default_rng(5)
    B = 300
    Y = np.zeros((B, 2 * n))
    Y[:, :n] = np.asarray(tr.position) + 1e-3 * rng.standard_normal((B, n))
    Y[:, n:] = 0.5 * strut_law.STICK_VELOCITY * rng.standard_normal((B, n))
    t = rng.uniform(0.0, 2.0, B)
    acc, _, s = evaluate(P, t, Y)
    assert np.any(P.gear.stick_flags[kf.F_STATE] != kf.S_FREE)  # the run's own work arrays were used
    fresh = P._replace(gear=P.gear._replace(stick_work=np.zeros((0, 0)),
                                            stick_flags=np.zeros((0, 0), dtype=np.int64)))
    acc2, _, s2 = evaluate(fresh, t, Y)
    assert np.array_equal(acc, acc2) and np.array_equal(s, s2)
    assert np.mean(np.any(s[:, kf.R_FRICTION] != 0.0, axis=1)) > 0.5  # the states did stick


def test_kept_factor_gives_what_a_new_factor_gives():
    """Evaluations with the same struts sticking reuse the Cholesky factor: the same forces as a factor made anew."""
    from taxi_sim.dynamics.compiled import evaluate, pack
    from taxi_sim.dynamics.simulation import build_model
    from taxi_sim.dynamics.trim import trim
    from taxi_sim.inputs.scenario import load_scenario
    from taxi_sim.kernels import airframe as kf
    from taxi_sim.kernels import strut as strut_law

    model = build_model(load_scenario(ROOT / "scenarios" / "benchmark-60kt-ramp.yaml"))
    tr = trim(model)
    P = pack(model, 2.0)
    n = model.n
    rng = np.random.default_rng(7)
    B = 120
    Y = np.zeros((B, 2 * n))
    Y[:, :n] = np.asarray(tr.position) + 1e-3 * rng.standard_normal((B, n))
    Y[:, n:] = 0.5 * strut_law.STICK_VELOCITY * rng.standard_normal((B, n))
    t = rng.uniform(0.0, 2.0, B)
    Y, t = np.repeat(Y, 3, axis=0), np.repeat(t, 3)  # each state thrice in a row: the later two keep the factor
    acc, _, s = evaluate(P, t, Y)
    assert P.gear.stick_flags[kf.F_CACHE, 0] > 0                  # a factor was kept
    fresh = P._replace(gear=P.gear._replace(stick_work=np.zeros((0, 0)),
                                            stick_flags=np.zeros((0, 0), dtype=np.int64)))
    acc2, _, s2 = evaluate(fresh, t, Y)                         # a factor made at every solve
    assert np.array_equal(acc, acc2) and np.array_equal(s, s2)
    assert np.array_equal(acc[0::3], acc[1::3]) and np.array_equal(acc[0::3], acc[2::3])
    assert np.mean(np.any(s[:, kf.R_FRICTION] != 0.0, axis=1)) > 0.5  # the states did stick
