"""The in-step peak search (kernels/steppeaks.py) on quantities whose extremes are known in closed form.

``track_step`` is driven step by step over prescribed functions of time in place of
the aircraft's forces (the plain-Python kernels in a child process, with the point
evaluation replaced): a smooth maximum, a V-shaped kink (a contact starting), a jump
(a stick-slip switch), each placed inside a step and away from the step's points.
Every extreme must be found within the refinement's round-off tolerance, at its time,
in fewer evaluations than the same search takes without the bound's early end (on to
REFINE_WIDTH or REFINE_STEPS), in the same process.  The
secant bound that ends a refinement is checked against the exact supremum of random
piecewise-concave functions.
"""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]

CHILD = r"""
import json, math, sys
import numpy as np
from taxi_sim import kernels
assert kernels.use_python()
from taxi_sim.kernels import steppeaks as sp

H = 0.01            # step [s]
T0, T1, T2, T3 = 0.3137, 0.5871, 0.8123, 0.4519   # the extremes, inside steps and off the step's points
def funcs(t):
    smooth = 2.0 - 40.0 * (t - T0) ** 2 + 30.0 * (t - T0) ** 3             # max 2 at T0
    kink = 1.0e5 - 3.0e2 * (T1 - t) if t < T1 else 1.0e5 - 8.0e2 * (t - T1)   # max 1e5 at T1 (a V)
    jump = 0.2 + 0.005 * (t - T2) if t <= T2 else 0.15 - 0.005 * (t - T2)       # sup 0.2 at T2 (from the left)
    slip = 2.0e4 + 50.0 * (t - T3) if t <= T3 else 1.5e4 - 50.0 * (t - T3)    # sup 2e4 at T3 (a force)
    return np.array([smooth, kink, jump, slip])

def evaluate(t, yq, P, acc, wbuf, sbuf, Q, R, counts):
    Q[:] = funcs(t)
    counts[sp.C_PEAK_EVALS] += 1
    return 1
sp._evaluate_point = evaluate

nq = 4
qtol = np.array([1e-7, 1e-3, 1e-7, 1e-3])
refine = sp._refine
spent = [0]
def counted(*a):
    counts = a[28]  # _refine(k, s, xl, fl, xa, xb, xc, xr, fa, fb, fc, fr, t, h, y, K, y_prev, K_prev, h_prev, Pd, P,
    #                qtol, pk_val, pk_t, pk_aux, judge, trace, n_trace, counts, ...)
    c = counts[sp.C_PEAK_EVALS]
    r = refine(*a)
    spent[0] += int(counts[sp.C_PEAK_EVALS] - c)
    return r
sp._refine = counted

def run():
    V = np.zeros((sp.V_ROWS, nq)); pk_val = np.full((2, nq), -np.inf); pk_t = np.zeros((2, nq))
    pk_aux = np.zeros((2, nq)); counts = np.zeros(sp.N_COUNTS, dtype=np.int64)
    judge = np.zeros(0, dtype=np.int64); trace = np.empty((10, 1)); R = np.zeros(0)
    y = np.zeros(2); K = np.zeros((7, 2)); Pd = np.zeros((7, 4)); yq = np.zeros(2)
    memo_u = np.empty(sp.MEMO_POINTS); memo_Q = np.empty((sp.MEMO_POINTS, nq)); memo_R = np.empty((sp.MEMO_POINTS, 0))
    Q = np.zeros(nq)
    V[0] = funcs(0.0)
    sp.record(0.0, V[0], R, pk_val, pk_t, pk_aux, judge, trace, 0)
    h_prev = 0.0
    spent[0] = 0
    for i in range(100):
        t = i * H
        Q_end = funcs(t + H)
        sp.track_step(t, H, y, K, Pd, None, V, Q_end, R, pk_val, pk_t, pk_aux, qtol, np.full(nq, np.inf), judge,
                      trace, 0, counts, yq, None, None, None, Q, R, y, K, h_prev, memo_u, memo_Q, memo_R)
        h_prev = H
    return {"max": pk_val[0].tolist(), "t": pk_t[0].tolist(), "evals": int(counts[sp.C_PEAK_EVALS]),
            "refine_evals": int(spent[0]), "skipped": int(counts[sp.C_PEAK_SKIPPED]), "steps": 100}

now = run()

def first_trials(n=400):
    # (stop said by _trial, evaluations _refine then made, trace rows it added) on random brackets
    rng = np.random.default_rng(7)
    out = []
    for case in range(n):
        xa, xb, xc = np.sort(rng.uniform(0.0, 1.0, 3))
        xl = xa - rng.uniform(0.01, 0.3) if case % 3 else math.nan
        xr = xc + rng.uniform(0.01, 0.3) if case % 4 else math.nan
        shape, scale = case % 4, 10.0 ** rng.uniform(-9, 2)  # a concave parabola, a line (monotone), a V, noise
        def f(x):
            if shape == 0:
                return 1.0 - (x - xb) ** 2 * scale
            if shape == 1:
                return 0.3 * x
            if shape == 2:
                return 1.0 - abs(x - xb) * scale
            return rng.normal()
        fl, fa, fb, fc, fr = (f(x) if math.isfinite(x) else math.nan for x in (xl, xa, xb, xc, xr))
        k = case % 2
        stop = sp._trial(0, False, xl, fl, xa, fa, xb, fb, xc, fc, xr, fr, qtol[k])[0]
        counts = np.zeros(sp.N_COUNTS, dtype=np.int64)
        trace = np.empty((64, 1)); judge = np.zeros(0, dtype=np.int64)
        y = np.zeros(2); K = np.zeros((7, 2)); Pd = np.zeros((7, 4))
        memo_u = np.empty(sp.MEMO_POINTS); memo_Q = np.empty((sp.MEMO_POINTS, nq)); memo_R = np.empty((sp.MEMO_POINTS, 0))
        n_trace, _ = refine(k, 1.0, xl, fl, xa, xb, xc, xr, fa, fb, fc, fr, 0.2, H, y, K, y, K, H, Pd, None, qtol,
                            np.full((2, nq), -np.inf), np.zeros((2, nq)), np.zeros((2, nq)), judge, trace, 0, counts,
                            np.zeros(2), None, None, None, np.zeros(nq), np.zeros(0), memo_u, memo_Q, memo_R, 0)
        out.append([bool(stop), int(counts[sp.C_PEAK_EVALS]), int(n_trace)])
    return out

trials = first_trials()
sp.BOUND_FRACTION = -1.0   # the same search without the secant bound's early end (on to REFINE_WIDTH)
sp.SNAP_FRACTION = 0.0
print(json.dumps({"now": now, "trials": trials, "width_only": run(), "width": sp.REFINE_WIDTH, "h": H, "roundoff": sp.BOUND_ROUNDOFF,
                  "fraction": 0.5}))
"""


@pytest.fixture(scope="module")
def searched():
    out = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"}).stdout
    return json.loads(out.strip().splitlines()[-1])


@pytest.mark.parametrize("k, peak, at, slope", [(0, 2.0, 0.3137, None), (1, 1.0e5, 0.5871, 8.0e2),
                                                (2, 0.2, 0.8123, 0.005), (3, 2.0e4, 0.4519, 50.0)],
                         ids=["smooth", "kink", "jump", "force-jump"])
def test_an_extreme_inside_a_step_is_found_within_round_off(searched, k, peak, at, slope):
    """Within half the refinement tolerance (the smaller of qtol and 1e-9 relative) of the closed form, or,
    where golden sections reach REFINE_WIDTH first, within the arm's slope over that width."""
    s = searched["now"]
    tol = searched["fraction"] * min(1e-3 if k in (1, 3) else 1e-7, searched["roundoff"] * max(abs(peak), 1.0))
    if slope is not None:
        tol = max(tol, slope * searched["width"] * searched["h"])
    got = s["max"][k]
    assert got <= peak + 1e-15 * abs(peak)          # a value of the function, never above its supremum
    assert peak - got <= tol, (k, peak - got, tol)
    # its time: where the function is within tol of its extreme
    if slope is None:
        assert abs(s["t"][k] - at) <= math.sqrt(tol / 40.0) * 1.01
    else:
        assert abs(s["t"][k] - at) <= tol / slope * 1.01
    # and no further from it than the search that refines to REFINE_WIDTH
    assert abs(got - searched["width_only"]["max"][k]) <= tol


def test_a_refinement_skipped_by_its_first_trial_would_have_done_nothing(searched):
    """track_step calls _refine only where _trial(0, ...) lets it go: on random brackets, a stop means _refine
    evaluates and records nothing, and a go means it evaluates at least one point (so both outcomes occur)."""
    trials = searched["trials"]
    for stop, evals, rows in trials:
        assert (evals == 0 and rows == 0) if stop else evals >= 1, (stop, evals, rows)
    assert {stop for stop, _, _ in trials} == {True, False}


def test_the_bound_ends_refinements_earlier_than_refining_to_the_width(searched):
    now, old = searched["now"], searched["width_only"]
    assert now["refine_evals"] < old["refine_evals"], (now, old)


def _sup_piecewise(lo, hi, break_at, left, right):
    xs = np.linspace(lo, hi, 200001)
    f = np.where(xs < break_at, left(xs), right(xs))
    return f.max()


def test_the_secant_bound_holds_every_piecewise_concave_function():
    """Random concave pieces (parabolas) meeting at one break (a kink or a jump) in the bracket: the bound
    is never below the supremum on [xa, xc]; with straight arms it is the V's tip itself."""
    from taxi_sim.kernels.peakbounds import _secant_bound

    rng = np.random.default_rng(23)
    bounded = 0
    for _ in range(400):
        xs = np.sort(rng.uniform(0.0, 1.0, 5))
        if np.min(np.diff(xs)) < 1e-3:
            continue
        xl, xa, xb, xc, xr = xs
        z = rng.uniform(xa, xc)
        c1, c2 = rng.uniform(0, 50, 2)
        m1, m2 = rng.uniform(-5, 20), rng.uniform(-20, 5)
        jump = rng.choice([0.0, rng.uniform(-2, 0.5)])
        left = lambda x: 1.0 + m1 * (x - z) - c1 * (x - z) ** 2                 # noqa: E731
        right = lambda x: 1.0 + jump + m2 * (x - z) - c2 * (x - z) ** 2         # noqa: E731
        f = lambda x: left(x) if x < z else right(x)                            # noqa: E731
        b = _secant_bound(xl, f(xl), xa, f(xa), xb, f(xb), xc, f(xc), xr, f(xr))
        if math.isfinite(b):
            bounded += 1
            assert b >= _sup_piecewise(xa, xc, z, left, right) - 1e-12
    assert bounded > 100
    # a V with straight arms: the bound is above its tip by at most the steeper arm over the bracket
    f = lambda x: 3.0 - 2.0 * (0.43 - x) if x < 0.43 else 3.0 - 7.0 * (x - 0.43)  # noqa: E731
    pts = [0.1, 0.3, 0.4, 0.5, 0.6]
    b = _secant_bound(*[v for x in pts for v in (x, f(x))])
    assert 3.0 <= b <= 3.0 + 7.0 * (0.5 - 0.3)
    # convex points (no concave piece on either side of any break) give no bound
    g = [0.0, 0.1, 0.3, 0.6, 1.0]
    assert _secant_bound(*[v for x, y in zip(pts, g) for v in (x, y)]) == math.inf
