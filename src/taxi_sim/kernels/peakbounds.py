"""Bounds and interpolants of the in-step peak search (docs/aircraft-model.md, "Peaks from the solution").

Plain-float functions of a few sampled points of one quantity, used by the
refinement in :mod:`.steppeaks`: the parabola through three points and its
vertex, and the secant bound that ends a refinement once the extreme is
known to round-off (:func:`_secant_bound`).
"""

from __future__ import annotations

import math

from . import njit


@njit(cache=True)
def _vertex(x0, f0, x1, f1, x2, f2):
    """Abscissa of the extreme of the parabola through three points (nan if degenerate)."""
    d = (x1 - x0) * (f1 - f2) - (x1 - x2) * (f1 - f0)
    if d == 0.0:
        return math.nan
    return x1 - 0.5 * ((x1 - x0) ** 2 * (f1 - f2) - (x1 - x2) ** 2 * (f1 - f0)) / d


@njit(cache=True)
def _parabola(x0, f0, x1, f1, x2, f2, x):
    """The parabola through three points, at x (Lagrange form)."""
    return (f0 * (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2)) + f1 * (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2))
            + f2 * (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1)))


@njit(cache=True)
def _line_at(x0, f0, x1, f1, x):
    return f0 + (f1 - f0) * (x - x0) / (x1 - x0)


@njit(cache=True)
def _side_bounds(xl, fl, xa, fa, xb, fb, xc, fc, xr, fr):
    """The most f can reach inside [xa, xb] and inside [xb, xc] (see _secant_bound; inf, inf if it cannot be told)."""
    if not (math.isfinite(xl) and math.isfinite(xr) and xl < xa < xb < xc < xr):
        return math.inf, math.inf
    if xl < 0.0 < xr:
        return math.inf, math.inf
    m_l, m_ab, m_bc, m_r = (fa - fl) / (xa - xl), (fb - fa) / (xb - xa), (fc - fb) / (xc - xb), (fr - fc) / (xr - xc)
    # a straight arm is concave too: its secant slopes agree to the round-off of the values over the spacing
    eps = 8.0 * 2.2e-16 * max(abs(fl), abs(fa), abs(fb), abs(fc), abs(fr)) / min(xa - xl, xb - xa, xc - xb, xr - xc)
    # each side: its points and the outer arm carried inward, to xb
    left, right = max(fa, fb, fa + m_l * (xb - xa)), max(fb, fc, fc - m_r * (xc - xb))
    lo, hi = -math.inf, -math.inf
    if m_bc >= m_r - eps:  # the break in [xa, xb]: xb, xc, xr on one concave piece, whose arm reaches back to xa
        lo, hi = max(lo, left, fb - m_bc * (xb - xa)), max(hi, right)
    if m_l >= m_ab - eps:  # the break in [xb, xc]: xl, xa, xb on one concave piece, whose arm reaches on to xc
        lo, hi = max(lo, left), max(hi, right, fb + m_ab * (xc - xb))
    if lo == -math.inf:
        return math.inf, math.inf
    return lo, hi


@njit(cache=True)
def _secant_bound(xl, fl, xa, fa, xb, fb, xc, fc, xr, fr):
    """The most f can reach inside [xa, xc] if it is concave on each side of one break (inf if that cannot be told).

    The break (a kink, or a jump such as a stick-slip switch) lies in
    [xa, xb] or in [xb, xc], or there is none (a smooth extreme, concave
    close enough to it).  A concave piece lies below each of its secants
    beyond the secant's chord, so with the break in [xb, xc] f stays below
    the secant through xl, xa carried to xb, the one through xa, xb carried
    to xc and the one through xc, xr carried back to xb (likewise, mirrored,
    with the break in [xa, xb]).  A case whose points are not concave on
    each side (secant slopes not decreasing, e.g. a jump between xb and xc
    rules out the break in [xa, xb]) is ruled out.  Both outer points must
    be known (finite) and the five ordered; a bracket across the step
    boundary (where the fraction of the step changes scale) is not bounded.
    """
    lo, hi = _side_bounds(xl, fl, xa, fa, xb, fb, xc, fc, xr, fr)
    return max(lo, hi)
