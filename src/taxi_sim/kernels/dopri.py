"""The compiled Dormand-Prince 5(4) stepper, with output sampling and peaks from the solution.

The same method as ``scipy.integrate.RK45`` (Dormand-Prince 5(4) with local
extrapolation, the same step-size control, starting step and 4th-order dense
output; tests compare them step by step), stepping, sampling and tracking
peaks without going back to Python between steps.

Peaks (docs/aircraft-model.md, "Peaks from the solution"): the tracked
quantities (:func:`.airframe.quantities`) are evaluated at every accepted
step end (the FSAL evaluation already has every force) and at interior
points of the dense output; where a new extreme lies inside a step it is
refined by parabolic interpolation on the dense output (forces evaluated at
the interpolated state), so the peaks do not depend on the output rate.

Coefficients: J. R. Dormand, P. J. Prince, "A family of embedded Runge-Kutta
formulae", J. Comp. Appl. Math. 6 (1980); dense output after L. F. Shampine,
"Some practical Runge-Kutta formulas", Math. Comp. 46 (1986), as given in
Hairer, Norsett & Wanner, Solving ODEs I, Sec. II.6.
"""

from __future__ import annotations

import math

import numpy as np
from . import njit

from .airframe import N_STRUT_ROWS, N_WHEEL_ROWS, quantities, rhs, rhs_stage
from .steppeaks import (C_COLLAPSED, C_EVALS, C_PEAK_EVALS, C_PEAK_SKIPPED, C_PEAK_TIRE_CALLS,  # noqa: F401
                        C_REJECTED, C_STEPS, C_TIRE_CALLS, MEMO_POINTS, N_COUNTS, PEAK_SKIP_SAFETY, PEAK_THETA,
                        V_ROWS, dense, record, track_step)
from .strut import WINDOW_STATE
from .window import W_OF_F, W_PENDING, entered, entry, set_windows

# Dormand-Prince 5(4) tableau.
DP_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0])
DP_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]])
DP_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
DP_E = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
DP_P = np.array([
    [1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0.0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
    [0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]])
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
#: Tries to end a step on a strut's entry into the stick window (kernels.window); then it switches at the step end.
MAX_LANDINGS = 4

#: A step below this fraction of the step bound counts as collapsed ...
COLLAPSED_STEP_FRACTION = 1e-4
#: ... and this many collapsed steps in a row stop the run (status -3).
COLLAPSED_STEPS = 5000

# Status codes returned by dopri5.
FINISHED, MORE, STEP_TOO_SMALL, NON_FINITE, COLLAPSED = 1, 0, -1, -2, -3


@njit(cache=True)
def _rms(x):
    s = 0.0
    for v in x:
        s += v * v
    return math.sqrt(s / x.shape[0])


@njit
def initial_step(t0, y0, f0, t_end, max_step, rtol, atol, P, wheel_out, strut_out, counts):
    """The starting step of scipy's RK45 (Hairer, Norsett & Wanner, Sec. II.4)."""
    n = y0.shape[0]
    scale = atol + np.abs(y0) * rtol
    d0 = _rms(y0 / scale)
    d1 = _rms(f0 / scale)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t_end - t0)
    y1 = y0 + h0 * f0
    f1 = np.empty(n)
    calls = counts[C_TIRE_CALLS:C_TIRE_CALLS + 1]
    rhs(t0 + h0, y1, P, f1, wheel_out, strut_out, calls)
    counts[C_EVALS] += 1
    d2 = _rms((f1 - f0) / scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 5.0)
    return min(100 * h0, h1, t_end - t0, max_step)


@njit(cache=True, nogil=True)  # runs beside the writing (taxi_sim.dynamics.ahead)
def dopri5(t, y, f, h_abs, t_end, rtol, atol, max_step, P, rate, k_sample, n_samples, Y_out, T_out, soft_limit,
           max_steps, counts, wbuf, sbuf, K, A, B, C, E, Pd, V, pk_val, pk_t, pk_aux, qtol, qcap, judge, trace, y_prev,
           K_prev, h_prev, wst):
    """Advance until t_end, ``max_steps`` steps, ``soft_limit`` samples written, or the trace is full.

    ``y`` and ``f`` (the state and its derivative) are updated in place.
    Sample k is at time k / rate (k a float counter, so that any duration
    works); states at samples k_sample .. n_samples - 1 are written into rows
    of ``Y_out`` (times in ``T_out``) from each step's dense output (``Y_out``
    must hold ``soft_limit`` plus the samples of one step).  ``counts``
    accumulates the N_COUNTS figures; peaks go into pk_val / pk_t / pk_aux
    (rows MAX, MIN) and the judged stations' values into ``trace``;
    ``y_prev``, ``K_prev``, ``h_prev`` (1,) keep the last step (h_prev 0: none).

    ``h_abs`` <= 0 starts a run: the first step is then :func:`initial_step`'s.

    Returns
    -------
    t, h_abs, k_sample, written, n_trace, status
    """
    n = y.shape[0]
    nq = V.shape[1]
    y_new = np.empty(n)
    f_new = np.empty(n)
    yi = np.empty(n)
    yq = np.empty(n)
    acc = np.empty(n // 2)
    wq = np.empty((N_WHEEL_ROWS, wbuf.shape[1]))
    sq = np.empty((N_STRUT_ROWS, sbuf.shape[1]))
    Q = np.empty(nq)
    R = np.empty(P.air.S.shape[0])
    Q_end = np.empty(nq)
    R_end = np.empty(P.air.S.shape[0])
    memo_u = np.empty(MEMO_POINTS)
    memo_Q = np.empty((MEMO_POINTS, nq))
    memo_R = np.empty((MEMO_POINTS, P.air.S.shape[0]))
    calls = counts[C_TIRE_CALLS:C_TIRE_CALLS + 1]
    written = 0
    n_trace = 0
    room = trace.shape[0] - 64
    win = P.gear.window
    windows = win.shape[0] > 0 and P.gear.stiction and P.gear.damping
    T = P.air.T
    if h_abs <= 0.0:
        # the run's first call: its starting step, every strut's window by its rate as at the start (the
        # same from a replay); inside this entry point, one compiled function fewer to load at start-up
        win[:] = WINDOW_STATE
        h_abs = initial_step(t, y, f, t_end, max_step, rtol, atol, P, wbuf, sbuf, counts)
    for _ in range(max_steps):
        if t >= t_end:
            return t, h_abs, k_sample, written, n_trace, FINISHED
        if windows and set_windows(T, y, win, wst, atol, rtol):
            # a strut changed its side of the stick window: f and the quantities at t on the new side
            rhs(t, y, P, f, wbuf, sbuf, calls)
            counts[C_EVALS] += 1
            quantities(P, f[n // 2:], wbuf, sbuf, Q_end, R_end)
            n_trace = record(t, Q_end, R_end, pk_val, pk_t, pk_aux, judge, trace, n_trace)
            for k in range(nq):
                V[0, k] = Q_end[k]
            for i in range(win.shape[0]):
                wst[W_OF_F, i] = win[i]
        min_step = 10.0 * (np.nextafter(t, np.inf) - t)
        h_abs = min(max(h_abs, min_step), max_step)
        rejected = False
        restart = False
        landings = 0
        while True:
            if h_abs < min_step:
                return t, h_abs, k_sample, written, n_trace, STEP_TOO_SMALL
            t_new = t + h_abs
            if t_new > t_end:
                t_new = t_end
            h = t_new - t
            h_abs = abs(h)
            for k in range(n):
                K[0, k] = f[k]
            for s in range(1, 6):
                for k in range(n):
                    a = 0.0
                    for j in range(s):
                        a += A[s, j] * K[j, k]
                    yi[k] = y[k] + h * a
                # the stages' wheel rows are not read (the step end's FSAL evaluation below is full)
                rhs_stage(t + C[s] * h, yi, P, K[s], wbuf, sbuf, calls)
                counts[C_EVALS] += 1
            for k in range(n):
                a = 0.0
                for j in range(6):
                    a += B[j] * K[j, k]
                y_new[k] = y[k] + h * a
            rhs(t + h, y_new, P, f_new, wbuf, sbuf, calls)
            counts[C_EVALS] += 1
            finite = True
            err2 = 0.0
            for k in range(n):
                K[6, k] = f_new[k]
                if not math.isfinite(y_new[k]):
                    finite = False
                e = 0.0
                for j in range(7):
                    e += E[j] * K[j, k]
                sc_k = atol + max(abs(y[k]), abs(y_new[k])) * rtol
                err2 += (h * e / sc_k) ** 2
            if not finite:
                return t, h_abs, k_sample, written, n_trace, NON_FINITE
            error_norm = math.sqrt(err2 / n)
            x_in, who = 2.0, -1
            if windows:
                x_in, who = entry(T, y, h, K, Pd, y_new, win, atol, rtol)
            if x_in <= 1.0 and landings < MAX_LANDINGS:
                # a sliding strut enters the stick window inside the step: end the step there
                counts[C_REJECTED] += 1
                landings += 1
                h_in = x_in * h
                if error_norm >= 1.0:
                    h_in = min(h_in, h_abs * max(MIN_FACTOR, SAFETY * error_norm ** -0.2))
                if h_in < 1000.0 * min_step:
                    wst[W_PENDING, who] = 1  # at the step start already: it switches now
                    restart = True
                    break
                h_abs = h_in
                continue
            if error_norm < 1.0:
                factor = MAX_FACTOR if error_norm == 0.0 else min(MAX_FACTOR, SAFETY * error_norm ** -0.2)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            h_abs *= max(MIN_FACTOR, SAFETY * error_norm ** -0.2)
            rejected = True
            counts[C_REJECTED] += 1
        if restart:
            continue
        if windows:
            for i in range(win.shape[0]):
                wst[W_PENDING, i] = 0
            entered(T, y, y_new, win, wst, atol, rtol)
            for i in range(win.shape[0]):
                wst[W_OF_F, i] = win[i]
        # the FSAL evaluation at the step end holds every force of the new state
        quantities(P, f_new[n // 2:], wbuf, sbuf, Q_end, R_end)
        n_trace = track_step(t, h, y, K, Pd, P, V, Q_end, R_end, pk_val, pk_t, pk_aux, qtol, qcap, judge, trace, n_trace,
                             counts, yq, acc, wq, sq, Q, R, y_prev, K_prev, h_prev[0], memo_u, memo_Q, memo_R)
        for k in range(n):  # the previous step, for extremes at a step boundary
            y_prev[k] = y[k]
            for j in range(7):
                K_prev[j, k] = K[j, k]
        h_prev[0] = h
        # dense output at the sample times inside (t, t_new]
        while k_sample < n_samples and k_sample / rate <= t_new:
            ts = k_sample / rate
            dense(y, h, K, Pd, (ts - t) / h, Y_out[written])
            T_out[written] = ts
            k_sample += 1.0
            written += 1
        if h < COLLAPSED_STEP_FRACTION * max_step and t_new < t_end:
            counts[C_COLLAPSED] += 1
        else:
            counts[C_COLLAPSED] = 0
        t = t_new
        for k in range(n):
            y[k] = y_new[k]
            f[k] = f_new[k]
        counts[C_STEPS] += 1
        if counts[C_COLLAPSED] >= COLLAPSED_STEPS:
            return t, h_abs, k_sample, written, n_trace, COLLAPSED
        if written >= soft_limit or n_trace >= room:
            break
    return t, h_abs, k_sample, written, n_trace, FINISHED if t >= t_end else MORE
