"""Peaks inside a Dormand-Prince step from its dense output (docs/aircraft-model.md, "Peaks from the solution").

The compiled stepper (:mod:`.dopri`) calls :func:`track_step` after each
accepted step: the tracked quantities (:func:`.airframe.quantities`) at
interior points of the step's dense output (Shampine's interpolant,
:func:`dense`), then, where a new extreme lies inside the step, its
refinement by parabolic interpolation and golden sections (forces evaluated
at the interpolated state), so the peaks do not depend on the output rate.
A step that cannot hold a new extreme is left unsearched (:func:`_can_skip`),
and a searched step's first quarter point is left out where the first half
cannot hold one (:func:`_first_half_free`) and no bracket needs it; a point
one step has already evaluated is taken from its memory (:func:`_point`), and
a refinement ends once the bound of :mod:`.peakbounds` holds its extreme to
round-off.
"""

from __future__ import annotations

import math

import numpy as np
from . import njit

from .airframe import forces, quantities
from .peakbounds import _line_at, _parabola, _side_bounds, _vertex


# Entries of the counts array (int64): steps, evaluations, rejected steps, tire calls of the
# integration, peak evaluations, tire calls of the peak search, collapsed steps in a row,
# steps not searched inside (see PEAK_SKIP_SAFETY).
C_STEPS, C_EVALS, C_REJECTED, C_TIRE_CALLS, C_PEAK_EVALS, C_PEAK_TIRE_CALLS, C_COLLAPSED, C_PEAK_SKIPPED = range(8)
N_COUNTS = 8

#: Rows of the per-quantity step memory ``V`` of :func:`track_step`.
V_ROWS = 10

#: Interior points of each step at which the tracked quantities are evaluated (fractions of the step).
PEAK_THETA = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
#: Refinement of an in-step extreme: at most this many evaluations (2 parabolic, then golden sections) ...
REFINE_STEPS = 30
#: ... down to a bracket of this fraction of the step.
REFINE_WIDTH = 1e-6
#: A parabolic step ends the refinement (its value predicted within qtol) only inside a bracket this narrow.
PARABOLA_BRACKET = 0.1
#: A refinement also ends once the secants about its bracket bound the extreme (if concave on each side of one
#: break) within this fraction of qtol, or of BOUND_ROUNDOFF relative (if smaller), above the best point
#: (see peakbounds._secant_bound): what it then reports lies within round-off of anything the solution reaches there.
BOUND_FRACTION = 0.5
#: ... relative to the best value (at least 1 in the quantity's unit).
BOUND_ROUNDOFF = 1e-9
#: A step whose end values stand below every running extreme (and criterion cap) by more than this
#: multiple of the curvature bound |q''| h^2 / 8 (q'' from the second difference over the last two steps),
#: less the refinement tolerance qtol, is not searched inside: no new extreme can lie in it. 8 also covers
#: a kink anywhere in the step.
PEAK_SKIP_SAFETY = 8.0
#: A parabolic step that misses its prediction by more than this fraction of the bracket's spread (best less
#: lower end) marks the extreme as a kink or a jump: bisections of the side with the higher bound follow.
KINK_MISS = 0.1
#: A refinement's trial moves to a point of the step already evaluated if one lies within this fraction of its
#: bracket (see _near_known).
SNAP_FRACTION = 0.02
#: Points of one step whose quantities are kept for reuse (see _point); beyond, points are evaluated as usual.
MEMO_POINTS = 256


@njit(cache=True, inline='always')
def _weight(Pd, j, x, x2):
    """Stage j's weight of Shampine's interpolant at fraction x of the step (x2 = x^2)."""
    return Pd[j, 0] * x + Pd[j, 1] * x2 + Pd[j, 2] * x2 * x + Pd[j, 3] * x2 * x2


@njit(cache=True)
def dense(y, h, K, Pd, x, out):
    """Shampine's 4th-order interpolant at fraction x of the step into ``out``.

    The seven stage weights are formed once, not once per component (the same
    arithmetic, in the same order).
    """
    x2 = x * x
    b0, b1, b2, b3 = _weight(Pd, 0, x, x2), _weight(Pd, 1, x, x2), _weight(Pd, 2, x, x2), _weight(Pd, 3, x, x2)
    b4, b5, b6 = _weight(Pd, 4, x, x2), _weight(Pd, 5, x, x2), _weight(Pd, 6, x, x2)
    for k in range(y.shape[0]):
        q = 0.0
        q += K[0, k] * b0
        q += K[1, k] * b1
        q += K[2, k] * b2
        q += K[3, k] * b3
        q += K[4, k] * b4
        q += K[5, k] * b5
        q += K[6, k] * b6
        out[k] = y[k] + h * q


@njit(cache=True, inline='always')
def record(t, Q, R, pk_val, pk_t, pk_aux, judge, trace, n_trace):
    """Fold one evaluated solution point into the peaks; append the judged stations to the trace."""
    for k in range(Q.shape[0]):
        if Q[k] > pk_val[0, k]:
            pk_val[0, k] = Q[k]
            pk_t[0, k] = t
            pk_aux[0, k] = R[k] if k < R.shape[0] else 0.0
        if -Q[k] > pk_val[1, k]:
            pk_val[1, k] = -Q[k]
            pk_t[1, k] = t
            pk_aux[1, k] = R[k] if k < R.shape[0] else 0.0
    if n_trace < trace.shape[0]:
        trace[n_trace, 0] = t
        for j in range(judge.shape[0]):
            trace[n_trace, 1 + j] = Q[judge[j]]
        n_trace += 1
    return n_trace


@njit(cache=True, inline='always')
def _evaluate_point(t, yq, P, acc, wbuf, sbuf, Q, R, counts):
    n = yq.shape[0] // 2
    calls = counts[C_PEAK_TIRE_CALLS:C_PEAK_TIRE_CALLS + 1]
    forces(t, yq, P, acc, wbuf, sbuf, calls, True)
    counts[C_PEAK_EVALS] += 1
    quantities(P, acc, wbuf, sbuf, Q, R)
    return n




@njit(cache=True, inline='always')
def _point(u, t, h, y, K, y_prev, K_prev, h_prev, Pd, P, pk_val, pk_t, pk_aux, judge, trace, n_trace, counts,
           yq, acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo):
    """The quantities Q, R at t + u h (u < 0: the previous step, see _dense_at), recorded; (n_trace, n_memo).

    A point this step has already evaluated (the same u, so the same
    interpolated state and the same forces, bit for bit) is taken from the
    step's memory (``memo_*``, ``n_memo`` entries) instead of evaluated again:
    recording it again would change no extreme (they are strict) and would
    only repeat its row of the trace, so it is not recorded again either.
    Several quantities refined in one step (the two wheels of a strut on a
    uniform runway, a strut's load and its wheels') often try the same points.
    """
    for i in range(n_memo):
        if memo_u[i] == u:
            for k in range(Q.shape[0]):
                Q[k] = memo_Q[i, k]
            for k in range(R.shape[0]):
                R[k] = memo_R[i, k]
            return n_trace, n_memo
    tv = _dense_at(u, t, h, y, K, y_prev, K_prev, h_prev, Pd, yq)
    _evaluate_point(tv, yq, P, acc, wbuf, sbuf, Q, R, counts)
    n_trace = record(tv, Q, R, pk_val, pk_t, pk_aux, judge, trace, n_trace)
    if n_memo < memo_u.shape[0]:
        memo_u[n_memo] = u
        for k in range(Q.shape[0]):
            memo_Q[n_memo, k] = Q[k]
        for k in range(R.shape[0]):
            memo_R[n_memo, k] = R[k]
        n_memo += 1
    return n_trace, n_memo


@njit(cache=True, inline='always')
def _dense_at(u, t, h, y, K, y_prev, K_prev, h_prev, Pd, out):
    """The solution at t + u h (u >= 0, this step) or t + u h_prev (u < 0, the previous step); its time."""
    if u >= 0.0:
        dense(y, h, K, Pd, u, out)
        return t + u * h
    dense(y_prev, h_prev, K_prev, Pd, 1.0 + u, out)
    return t + u * h_prev


@njit(cache=True, inline='always')
def _can_skip(h, V, Q_end, pk_val, qtol, qcap, h_prev):
    """True if no quantity can beat its running extreme by more than qtol, or reach its cap, inside the step.

    Updates V[8] (this step's |q''| estimate).
    """
    skip = h_prev > 0.0
    for k in range(Q_end.shape[0]):
        curv = 0.0
        if h_prev > 0.0:
            curv = abs((Q_end[k] - V[0, k]) / h - (V[0, k] - V[7, k]) / h_prev) / (0.5 * (h + h_prev))
        if skip:
            # the most the quantity can reach inside the step, each way
            margin = PEAK_SKIP_SAFETY * max(curv, V[8, k]) * h * h / 8.0
            hi, lo = max(V[0, k], Q_end[k]) + margin, -min(V[0, k], Q_end[k]) + margin
            # a rise within qtol is not a new extreme (it would not be refined either)
            if (hi > pk_val[0, k] + qtol[k] or lo > pk_val[1, k] + qtol[k] or hi >= qcap[k] or lo >= qcap[k]
                    or V[5, k] > qtol[k] or V[6, k] > qtol[k] or not math.isfinite(margin)):
                skip = False
        V[8, k] = curv
    return skip


@njit(cache=True, inline='always')
def _first_half_free(h, V, pk_val, qtol, qcap, h_prev):
    """True if no quantity can beat its running extreme by more than qtol, or reach its cap, in the step's first half.

    Called with V[0], V[2], V[3], V[4] of this step and V[9] (the previous
    step's 3/4 point) known, and every point of the step so far recorded:
    the _can_skip bound over the half (length L = h / 2), q'' from the
    second differences over the quarter of the previous step before it and
    over the two halves, against the running extremes now.  Only where that
    quarter (h_prev / 4) is no longer than L, so that the factor
    PEAK_SKIP_SAFETY still covers a kink anywhere in the half.
    """
    L, S = 0.5 * h, 0.25 * h_prev
    if not (h_prev > 0.0 and S <= L):
        return False
    for k in range(V.shape[1]):
        if not math.isfinite(V[9, k]):
            return False
        c_in = abs((V[4, k] - V[2, k]) / L - (V[2, k] - V[0, k]) / L) / L
        c_before = abs((V[2, k] - V[0, k]) / L - (V[0, k] - V[9, k]) / S) / (0.5 * (L + S))
        margin = PEAK_SKIP_SAFETY * max(c_in, c_before) * L * L / 8.0
        hi, lo = max(V[0, k], V[2, k]) + margin, -min(V[0, k], V[2, k]) + margin
        if (hi > pk_val[0, k] + qtol[k] or lo > pk_val[1, k] + qtol[k] or hi >= qcap[k] or lo >= qcap[k]
                or not math.isfinite(margin)):
            return False
    return True


@njit(cache=True, inline='always')
def _kink_bound(p, s, V, k, h, h_prev):
    """The most s q can reach between points p - 1 and p + 1 of the step if it has a kink there.

    Points 0..4 at PEAK_THETA (V[0..4]); before point 0 the previous step's
    start (V[7], at -h_prev / h) when there is one.  The arms of a kink are
    the secants beyond the neighbours: where both are known, the peak is at
    their crossing (or the point itself); where one is missing, the steeper
    neighbouring slope carried over the whole interval bounds it.
    """
    fp = s * V[p, k]
    x_m, f_m = PEAK_THETA[p - 1], s * V[p - 1, k]
    x_p, f_p1 = PEAK_THETA[p + 1], s * V[p + 1, k]
    have_left = p >= 2 or h_prev > 0.0
    have_right = p + 2 <= 4
    if have_left and have_right:
        if p >= 2:
            x_l, f_l = PEAK_THETA[p - 2], s * V[p - 2, k]
        else:
            x_l, f_l = -h_prev / h, s * V[7, k]
        x_r, f_r = PEAK_THETA[p + 2], s * V[p + 2, k]
        m1 = (f_m - f_l) / (x_m - x_l)
        m2 = (f_r - f_p1) / (x_r - x_p)
        if m1 > m2:
            xc = (f_p1 - f_m + m1 * x_m - m2 * x_p) / (m1 - m2)
            if x_m <= xc <= x_p:
                return max(fp, _line_at(x_l, f_l, x_m, f_m, xc))
        return fp
    return fp + max(abs(fp - f_m), abs(f_p1 - fp))


@njit(cache=True, inline='always')
def _near_known(xv, xa, xb, xc, memo_u, n_memo):
    """A point of the step already evaluated within SNAP_FRACTION of the bracket (xa, xc) of the trial xv, else xv.

    Quantities that peak together (the stations of a stiff airframe, a
    strut's load and its wheels') refine nearly the same brackets; a trial
    moved by a sliver of its bracket to a known point shrinks the bracket
    about as much, and costs no evaluation.
    """
    best, gap = xv, SNAP_FRACTION * (xc - xa)
    for i in range(n_memo):
        u = memo_u[i]
        if abs(u - xv) <= gap and xa < u < xc and abs(u - xb) >= 1e-6:
            best, gap = u, abs(u - xv)
    return best


@njit(cache=True, inline='always')
def _outer(i, s, V, k, h, h_prev):
    """The points beyond the bracket of point i of the step's five (x, s q each; nan where there is none)."""
    xl = fl = xr = fr = math.nan
    if i == 2:  # (the first quarter point, i - 2 = 1, is left out where the first half is free: never used)
        xl, fl = PEAK_THETA[0], s * V[0, k]
    if i + 2 <= 4:
        xr, fr = PEAK_THETA[i + 2], s * V[i + 2, k]
    return xl, fl, xr, fr


@njit(cache=True, inline='always')
def _kink_bound_late(s, V, k):
    """The most s q can reach in [1/2, 3/4] of the step if it has a kink there, the first quarter point unknown.

    With the first half free of new extremes (_first_half_free), a kink
    about the midpoint matters only on its right: the arms are the secant
    over the first half, carried on, and the secant over the last quarter,
    carried back; the peak is at their crossing (or the midpoint itself).
    """
    f0, f2, f3, f4 = s * V[0, k], s * V[2, k], s * V[3, k], s * V[4, k]
    m1, m2 = (f2 - f0) / 0.5, (f4 - f3) / 0.25
    if m1 > m2:
        xc = (f3 - f2 + m1 * 0.5 - m2 * 0.75) / (m1 - m2)
        if 0.5 <= xc <= 0.75:
            return max(f2, f2 + m1 * (xc - 0.5))
    return f2


@njit(cache=True, inline='always')
def _trial(it, kinked, xl, fl, xa, fa, xb, fb, xc, fc, xr, fr, tol):
    """Trial ``it`` of a refinement (:func:`_refine`) on its bracket: (stop, x, parabolic, bracketed).

    ``stop`` True: the refinement ends before evaluating anything more (the
    secant bound holds the extreme, or no parabolic step fits and the
    points do not bracket one, or the bracket is narrow enough).  Plain
    floats, no side effects: :func:`track_step` asks it first, so that a
    refinement that would stop at once costs no call of :func:`_refine`.
    """
    bracketed = fb >= fa and fb >= fc and xa < xb < xc
    lo, hi = math.inf, math.inf
    if bracketed:
        lo, hi = _side_bounds(xl, fl, xa, fa, xb, fb, xc, fc, xr, fr)
        if max(lo, hi) - fb <= BOUND_FRACTION * min(tol, BOUND_ROUNDOFF * max(abs(fb), 1.0)):
            return True, math.nan, False, bracketed
    parabolic = False
    xv = math.nan
    if it % 2 == 0 and not kinked:  # parabolic steps (smooth extremes) alternate with golden sections (kinks)
        xv = _vertex(xa, fa, xb, fb, xc, fc)
        if not (xv > xa and xv < xc) or abs(xv - xb) < 1e-6:
            xv = math.nan
        parabolic = math.isfinite(xv)
    if not parabolic:
        if not bracketed or xc - xa < REFINE_WIDTH:
            return True, math.nan, False, bracketed
        if kinked and math.isfinite(max(lo, hi)):
            # a kink or a jump: halve the side whose bound is the higher (the bound shrinks with it)
            xv = 0.5 * (xb + xc) if hi >= lo else 0.5 * (xa + xb)
        elif xc - xb > xb - xa:
            xv = xb + 0.381966 * (xc - xb)
        else:
            xv = xb - 0.381966 * (xb - xa)
    return False, xv, parabolic, bracketed


@njit(cache=True)
def _refine(k, s, xl, fl, xa, xb, xc, xr, fa, fb, fc, fr, t, h, y, K, y_prev, K_prev, h_prev, Pd, P, qtol, pk_val, pk_t, pk_aux,
            judge, trace, n_trace, counts, yq, acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo):
    """Refine the extreme of s q_k from the bracket (xa, xb, xc) (fractions of the step; < 0: the previous one).

    Parabolic steps (smooth extremes) alternate with golden sections (kinks,
    once the bracket holds its best point inside) down to REFINE_WIDTH; a
    parabolic step whose value the parabola predicted within qtol, inside a
    bracket narrower than PARABOLA_BRACKET, ends it, and so does a bracket
    whose secant bound (:func:`.peakbounds._secant_bound`, from the nearest points
    outside it, ``xl`` and ``xr``: nan where there is none) lies within
    BOUND_FRACTION of qtol (or of BOUND_ROUNDOFF relative, if smaller) of
    its best point.  Once a parabolic step misses its prediction by more
    than KINK_MISS of the bracket's spread (a kink or a jump, not a smooth
    extreme), the golden sections become bisections of the side whose
    bound is the higher, where the bound is known.  Each trial evaluates the
    forces at the interpolated state and is recorded.
    """
    kinked = False  # a parabolic step missed its prediction by a good part of the bracket's spread: no more of them
    for it in range(REFINE_STEPS):
        stop, xv, parabolic, bracketed = _trial(it, kinked, xl, fl, xa, fa, xb, fb, xc, fc, xr, fr, qtol[k])
        if stop:
            break
        xv = _near_known(xv, xa, xb, xc, memo_u, n_memo)
        n_trace, n_memo = _point(xv, t, h, y, K, y_prev, K_prev, h_prev, Pd, P, pk_val, pk_t, pk_aux, judge, trace,
                                 n_trace, counts, yq, acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo)
        fv = s * Q[k]
        # a parabolic step has found a smooth extreme when the parabola predicted its value (within qtol):
        # a kink inside the bracket (a V, or a stick-slip switch) breaks the prediction, golden sections go on
        # (and only once the bracket is narrow: a parabola over a wide bracket may hide a kink in it)
        miss = abs(fv - _parabola(xa, fa, xb, fb, xc, fc, xv)) if parabolic else 0.0
        converged = parabolic and bracketed and fv >= fb and xc - xa <= PARABOLA_BRACKET and miss <= qtol[k]
        if parabolic and bracketed and miss > KINK_MISS * (fb - min(fa, fc)):
            kinked = True
        # keep the best point and its two neighbours, and the nearest point beyond each (for the secant bound)
        if xv < xb:
            if fv >= fb:
                xr, fr, xc, fc, xb, fb = xc, fc, xb, fb, xv, fv
            else:
                xl, fl, xa, fa = xa, fa, xv, fv
        else:
            if fv >= fb:
                xl, fl, xa, fa, xb, fb = xa, fa, xb, fb, xv, fv
            else:
                xr, fr, xc, fc = xc, fc, xv, fv
        if converged:
            break
    return n_trace, n_memo


@njit(cache=True, inline='always')
def _quarter(t, h, y, K, y_prev, K_prev, h_prev, Pd, P, V, pk_val, pk_t, pk_aux, judge, trace, n_trace, counts, yq,
             acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo):
    """Evaluate (and record) the step's point at PEAK_THETA[1] into V[1]; (n_trace, n_memo)."""
    n_trace, n_memo = _point(PEAK_THETA[1], t, h, y, K, y_prev, K_prev, h_prev, Pd, P, pk_val, pk_t, pk_aux, judge,
                             trace, n_trace, counts, yq, acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo)
    for k in range(V.shape[1]):
        V[1, k] = Q[k]
    return n_trace, n_memo


@njit(cache=True)
def track_step(t, h, y, K, Pd, P, V, Q_end, R_end, pk_val, pk_t, pk_aux, qtol, qcap, judge, trace, n_trace, counts,
               yq, acc, wbuf, sbuf, Q, R, y_prev, K_prev, h_prev, memo_u, memo_Q, memo_R):
    """Peaks inside the step (t, t + h]: interior points, then refinement of new extremes.

    ``V`` (V_ROWS, nq) holds on entry V[0] = the quantities at t (previous
    step end), V[5], V[6] = how much the previous step raised each running
    extreme, V[7] = the quantities at t - h_prev, V[8] = the previous step's
    |q''| estimate, V[9] = the quantities at 1 - PEAK_THETA[1] of the previous
    step if it was searched (else nan: its point across the boundary is then
    evaluated, not taken again); on exit the same for this step. A step that
    :func:`_can_skip` clears gets no interior points: only its end is
    recorded. ``qcap`` (nq,) caps the extremes a step must stay below to be
    skipped (the exceedance criterion for the judged stations, else inf).
    """
    nq = Q_end.shape[0]
    if _can_skip(h, V, Q_end, pk_val, qtol, qcap, h_prev):
        counts[C_PEAK_SKIPPED] += 1
        n_trace = record(t + h, Q_end, R_end, pk_val, pk_t, pk_aux, judge, trace, n_trace)
        for k in range(nq):
            V[7, k] = V[0, k]
            V[0, k] = Q_end[k]
            V[5, k] = 0.0
            V[6, k] = 0.0
            V[9, k] = math.nan
        return n_trace
    prev = pk_val.copy()  # the running extremes before this step
    n_memo = 0  # the points of this step evaluated so far (see _point)
    for p in range(2, 4):
        n_trace, n_memo = _point(PEAK_THETA[p], t, h, y, K, y_prev, K_prev, h_prev, Pd, P, pk_val, pk_t, pk_aux, judge,
                                 trace, n_trace, counts, yq, acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo)
        for k in range(nq):
            V[p, k] = Q[k]
    for k in range(nq):
        V[4, k] = Q_end[k]
    n_trace = record(t + h, Q_end, R_end, pk_val, pk_t, pk_aux, judge, trace, n_trace)
    # the first quarter point only where the first half may hold a new extreme, or a bracket needs it
    have1 = not _first_half_free(h, V, pk_val, qtol, qcap, h_prev)
    if have1:
        n_trace, n_memo = _quarter(t, h, y, K, y_prev, K_prev, h_prev, Pd, P, V, pk_val, pk_t, pk_aux, judge, trace,
                                   n_trace, counts, yq, acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo)
    # refine: for each quantity and sign whose best point beats the running extreme by more than qtol
    for k in range(nq):
        for sgn in range(2):
            s = 1.0 if sgn == 0 else -1.0
            best = 0
            for p in range(1 if have1 else 2, 5):
                if s * V[p, k] > s * V[best, k]:
                    best = p
            # the previous step raised this extreme (V[5 + sgn]): it may lie just across the step boundary
            at_start = best == 0 and V[5 + sgn, k] > qtol[k]
            refined = False
            if s * V[best, k] > prev[sgn, k] + qtol[k] or at_start:
                refined = True
                if not have1 and best < 3:
                    n_trace, n_memo = _quarter(t, h, y, K, y_prev, K_prev, h_prev, Pd, P, V, pk_val, pk_t, pk_aux,
                                               judge, trace, n_trace, counts, yq, acc, wbuf, sbuf, Q, R, memo_u,
                                               memo_Q, memo_R, n_memo)
                    have1 = True
                    if s * V[1, k] > s * V[best, k]:
                        best = 1
                i = min(max(best, 1), 3)
                xa, xb, xc = PEAK_THETA[i - 1], PEAK_THETA[i], PEAK_THETA[i + 1]
                fa, fb, fc = s * V[i - 1, k], s * V[i, k], s * V[i + 1, k]
                xl, fl, xr, fr = _outer(i, s, V, k, h, h_prev)
                if not (fb >= fa and fb >= fc):
                    # monotone over the bracket: the extreme is at an end, a point already recorded, unless it
                    # lies inside the end interval (a parabola's vertex there, or a kink: the search goes on
                    # with golden sections once a trial beats both ends)
                    if best == 4:
                        xa, xb, xc, fa, fb, fc = PEAK_THETA[2], PEAK_THETA[3], 1.0, s * V[2, k], s * V[3, k], s * V[4, k]
                        xl, fl, xr, fr = math.nan, math.nan, math.nan, math.nan
                    elif best == 0 and at_start and h_prev > 0.0:
                        # the extreme is near the step boundary: bracket it across, with the previous step's end
                        # (its point at 1 - PEAK_THETA[1], kept in V[9] if that step was searched)
                        if math.isfinite(V[9, k]):
                            fa = s * V[9, k]
                        else:
                            n_trace, n_memo = _point(-PEAK_THETA[1], t, h, y, K, y_prev, K_prev, h_prev, Pd, P,
                                                     pk_val, pk_t, pk_aux, judge, trace, n_trace, counts, yq, acc,
                                                     wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo)
                            fa = s * Q[k]
                        xa, xb, xc, fb, fc = -PEAK_THETA[1], 0.0, PEAK_THETA[1], s * V[0, k], s * V[1, k]
                        xl, fl, xr, fr = math.nan, math.nan, PEAK_THETA[2], s * V[2, k]
                    elif best == 0:
                        xa, xb, xc, fa, fb, fc = 0.0, PEAK_THETA[1], PEAK_THETA[2], s * V[0, k], s * V[1, k], s * V[2, k]
                        xl, fl, xr, fr = math.nan, math.nan, PEAK_THETA[3], s * V[3, k]
                if not _trial(0, False, xl, fl, xa, fa, xb, fb, xc, fc, xr, fr, qtol[k])[0]:  # else it stops at once
                    n_trace, n_memo = _refine(k, s, xl, fl, xa, xb, xc, xr, fa, fb, fc, fr, t, h, y, K, y_prev, K_prev,
                                              h_prev, Pd, P, qtol, pk_val, pk_t, pk_aux, judge, trace, n_trace, counts,
                                              yq, acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo)
            # a kink between the points (a contact starting or ending, a strut on a stop, a profile vertex):
            # a local extreme of the points whose arms, extended, meet beyond the running extreme
            for p in range(1, 4):
                if p == best and refined:
                    continue
                if p == 1 and not have1:  # the first half holds no new extreme (_first_half_free)
                    continue
                fp = s * V[p, k]
                if p == 2 and not have1:
                    # a kink about the middle matters only right of it (the first half is free): its left
                    # neighbour, the first quarter point, is evaluated only where such a kink may beat the extreme
                    if not (fp >= s * V[3, k] and _kink_bound_late(s, V, k) > pk_val[sgn, k] + qtol[k]):
                        continue
                    n_trace, n_memo = _quarter(t, h, y, K, y_prev, K_prev, h_prev, Pd, P, V, pk_val, pk_t, pk_aux,
                                               judge, trace, n_trace, counts, yq, acc, wbuf, sbuf, Q, R, memo_u,
                                               memo_Q, memo_R, n_memo)
                    have1 = True
                if not (fp >= s * V[p - 1, k] and fp >= s * V[p + 1, k]):
                    continue
                if _kink_bound(p, s, V, k, h, h_prev) <= pk_val[sgn, k] + qtol[k]:
                    continue
                xl, fl, xr, fr = _outer(p, s, V, k, h, h_prev)
                xa, xb, xc, fa, fc = PEAK_THETA[p - 1], PEAK_THETA[p], PEAK_THETA[p + 1], s * V[p - 1, k], s * V[p + 1, k]
                if _trial(0, False, xl, fl, xa, fa, xb, fp, xc, fc, xr, fr, qtol[k])[0]:
                    continue  # the refinement would stop at once
                n_trace, n_memo = _refine(k, s, xl, fl, xa, xb, xc, xr, fa, fp, fc, fr, t, h, y, K, y_prev, K_prev,
                                          h_prev, Pd, P, qtol, pk_val, pk_t, pk_aux, judge, trace, n_trace, counts, yq,
                                          acc, wbuf, sbuf, Q, R, memo_u, memo_Q, memo_R, n_memo)
    for k in range(nq):
        V[7, k] = V[0, k]
        V[0, k] = Q_end[k]
        V[5, k] = pk_val[0, k] - prev[0, k]
        V[6, k] = pk_val[1, k] - prev[1, k]
        V[9, k] = V[3, k]
    return n_trace
