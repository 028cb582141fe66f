"""The stick window's switches as events of the compiled stepper (docs/aircraft-model.md, "Integration").

Karnopp's stick-slip law (S5) changes the friction of a strut at once where
its stroke rate enters the window |s'| <= STICK_VELOCITY: outside, it slides
at -F_c sign(s'); inside, it holds the stroke.  Left to the error control, each
entry costs a run of rejected and shrunken steps.  The stepper instead holds
each strut's side of the window for a whole step (``Gear.window``, so that
every stage of the step sees the same smooth law), finds where a sliding
strut's stroke rate reaches the window on the step's dense output, and ends
a step there; the strut takes the window's law from the next step on.
"""

from __future__ import annotations

from . import njit
from . import strut as strut_law

#: A step ends on a strut's entry when its stroke rate is that close to the window: this fraction of the error
#: control's scale of the strut's velocity, atol + rtol |v| (measured: at 1 the bench-mark's nose-strut load
#: moved by 1e-4 of its peak, at 0.1 by 1e-5, for 6 % more evaluations on a dense runway).
LANDING_MARGIN = 0.1
#: Row of the stepper's window state (2, n_struts): struts entering the window at the next step start ...
W_PENDING = 0
#: ... and the window sides the state derivative ``f`` was evaluated with (-1: not known).
W_OF_F = 1


@njit(cache=True)
def stroke_rate(T, y, i):
    """s' of strut i in the state y (A2): the unsprung mass's velocity less the airframe's at the strut."""
    n = y.shape[0] // 2
    na = T.shape[1]
    v = 0.0
    for k in range(na):
        v += T[i, k] * y[n + k]
    return y[n + na + i] - v


@njit(cache=True)
def _dense_rate(T, y, h, K, Pd, x, i):
    """s' of strut i on the step's dense output (Shampine's interpolant, steppeaks.dense) at fraction x."""
    n = y.shape[0] // 2
    na = T.shape[1]
    x2 = x * x
    v = 0.0
    for k in range(na + 1):
        col = n + k if k < na else n + na + i
        q = 0.0
        for j in range(7):
            q += K[j, col] * (Pd[j, 0] * x + Pd[j, 1] * x2 + Pd[j, 2] * x2 * x + Pd[j, 3] * x2 * x2)
        val = y[col] + h * q
        v += -T[i, k] * val if k < na else val
    return v


@njit(cache=True)
def margin(T, y, y_new, i, atol, rtol):
    """How near the window [m/s] strut i's stroke rate counts as on it (LANDING_MARGIN)."""
    col = y.shape[0] // 2 + T.shape[1] + i
    return LANDING_MARGIN * (atol + rtol * max(abs(y[col]), abs(y_new[col])))


@njit(cache=True)
def set_windows(T, y, win, wst, atol, rtol):
    """Each strut's side of the window for the step starting at y; True if it differs from f's sides.

    A strut marked pending (it reached the window at the end of the last
    step, or at the start of this one) or within its :func:`margin` of the
    window is inside; the marks are cleared once a step is taken.
    """
    changed = False
    for i in range(win.shape[0]):
        sd = stroke_rate(T, y, i)
        if wst[W_PENDING, i] == 1 or abs(sd) <= strut_law.STICK_VELOCITY + margin(T, y, y, i, atol, rtol):
            m = strut_law.WINDOW_IN
        elif sd > 0.0:
            m = strut_law.WINDOW_OUT_UP
        else:
            m = strut_law.WINDOW_OUT_DOWN
        win[i] = m
        if wst[W_OF_F, i] != m:
            changed = True
    return changed


@njit(cache=True)
def _g(T, y, h, K, Pd, x, i, sg):
    return sg * _dense_rate(T, y, h, K, Pd, x, i) - strut_law.STICK_VELOCITY


@njit(cache=True)
def entry(T, y, h, K, Pd, y_new, win, atol, rtol):
    """The first fraction of the step (0, 1] at which a sliding strut's stroke rate reaches the window.

    Returns (x, strut): x > 1 if none reaches it before the step's end (a strut
    that reaches it within its :func:`margin` of the end counts as reaching it
    at the end: the step ends on its entry); ``strut`` the first to reach it.
    A strut whose rate at the start could carry it to the window within the
    step is also looked at inside the step (at quarter points), so that a
    dip into the window and out again is not missed.  The root of
    sign * s'(x) = STICK_VELOCITY on the dense output, by the Illinois method.
    """
    first = 2.0
    who = -1
    for i in range(win.shape[0]):
        m = win[i]
        if m == strut_law.WINDOW_IN:
            continue
        sg = 1.0 if m == strut_law.WINDOW_OUT_UP else -1.0
        tol = margin(T, y, y_new, i, atol, rtol)
        ga = sg * stroke_rate(T, y, i) - strut_law.STICK_VELOCITY
        g1 = sg * stroke_rate(T, y_new, i) - strut_law.STICK_VELOCITY
        a, b, gb = 0.0, 1.0, g1
        if g1 > 0.0:
            # no entry at the end; one inside needs the rate to fall by ga within the step
            if min(ga, g1) >= -sg * stroke_rate(T, K[0], i) * h:
                continue
            b = 2.0
            for q in range(1, 4):
                x = 0.25 * q
                gx = _g(T, y, h, K, Pd, x, i, sg)
                if gx <= 0.0:
                    b, gb = x, gx
                    break
                a, ga = x, gx
            if b > 1.0:
                continue
        elif g1 >= -tol:
            continue  # the step ends on its entry
        if a == 0.0 and ga <= tol:  # on the window at the step start already
            first, who = 0.0, i
            continue
        side = 0
        root = b
        for _ in range(60):
            x = (a * gb - b * ga) / (gb - ga)
            if not (a < x < b):
                x = 0.5 * (a + b)
            gx = _g(T, y, h, K, Pd, x, i, sg)
            if abs(gx) < 0.25 * tol or b - a < 1e-12:
                root = x
                break
            if gx > 0.0:
                a, ga = x, gx
                if side == 1:
                    gb *= 0.5
                side = 1
            else:
                b, gb = x, gx
                if side == -1:
                    ga *= 0.5
                side = -1
            root = b
        if root < first:
            first, who = root, i
    return first, who


@njit(cache=True)
def entered(T, y, y_new, win, wst, atol, rtol):
    """Mark the sliding struts whose stroke rate ended the step within its :func:`margin` of the window (or inside)."""
    for i in range(win.shape[0]):
        m = win[i]
        if m == strut_law.WINDOW_IN:
            continue
        sg = 1.0 if m == strut_law.WINDOW_OUT_UP else -1.0
        if sg * stroke_rate(T, y_new, i) - strut_law.STICK_VELOCITY <= margin(T, y, y_new, i, atol, rtol):
            wst[W_PENDING, i] = 1
