"""The tire models as compiled (numba) scalar kernels: one wheel per call.

:func:`pneumatic_one` is the paper's pneumatic (enveloping) model (equation
numbers are the paper's, see docs/tire-model.md); :func:`spring_one` is the
point-contact spring baseline.  Both return the N_ROWS output values of one
wheel (the row names below are THE definition of the tire's outputs).
numba compiles on first use and caches the machine code on disk
(``cache=True``), so later runs start at once.  Tests compare these kernels
against the readable numpy forms kept in ``tests/oracles/``.

Profiles handed to the kernels are level beyond their first and last vertex
(the paper: "the elevation for x outside of the series defined by the
nearest z_i"); :func:`level_ends` makes any vertex list so.
"""

from __future__ import annotations

import math

import numpy as np
from . import njit
from .tiremoments import MAX_VERTICES, N_COLUMNS, interior_nearest, interior_run, interior_sums
from .tireprofile import profile_tables, window_crests

HAVE_NUMBA = True
ENABLED = True

#: Elements reaching beyond this many outside radii from the axle are cut there first (accuracy).
CLIP = 2.0

#: Elements a window start is walked before bisection takes over (see window_start).
WALK = 8

# Output rows of the kernels (vertical load Eq. 1, drag load Eq. 2, gauge pressure Eq. 12, footprint
# area Eq. 3a, drag area Eq. 3b, lost-volume fraction Eq. 3c, bottoming loads Eqs. 3d-e, deflection,
# contact, surface above the axle).
VERTICAL, DRAG, PRESSURE, AREA_V, AREA_U, LOST, FBV, FBU, DEFLECTION, CONTACT, ABOVE = range(11)
N_ROWS = 11
ROW_NAMES = ("vertical", "drag", "pressure", "footprint_area", "drag_area", "lost_volume_fraction",
             "bottoming_vertical", "bottoming_drag", "deflection", "in_contact", "surface_above_axle")

#: Least length [m] of the level ground added beyond each end of a profile (see level_ends).
LEVEL_END_LENGTH = 1.0e4


def level_ends(x, z, reach=(0.0, 0.0)):
    """The vertices ``x, z`` extended by level ground at the end elevations (contiguous float64).

    The first and last element of the result are level and reach 100 m beyond
    ``reach`` = (lowest, highest axle x), so every axle position lies inside
    the array; an added one reaches at least ``LEVEL_END_LENGTH`` beyond the
    given end.  An end element that is already level reaching far enough (a
    :attr:`~taxi_sim.runway.Profile.padded_x` profile) is kept: then the
    arrays are returned as they are, not copied, so a call costs the same on
    any profile length.
    """
    x = np.ascontiguousarray(x, dtype=float)
    z = np.ascontiguousarray(z, dtype=float)
    need_lo, need_hi = reach[0] - 100.0, reach[1] + 100.0
    if len(x) == 1:
        return (np.array([min(x[0] - LEVEL_END_LENGTH, need_lo), max(x[0] + LEVEL_END_LENGTH, need_hi)]),
                np.array([z[0], z[0]]))
    head = not (z[0] == z[1] and x[0] <= need_lo)
    tail = not (z[-1] == z[-2] and x[-1] >= need_hi)
    if not (head or tail):
        return x, z
    xa = [[min(x[0] - LEVEL_END_LENGTH, need_lo)]] if head else []
    za = [[z[0]]] if head else []
    xb = [[max(x[-1] + LEVEL_END_LENGTH, need_hi)]] if tail else []
    zb = [[z[-1]]] if tail else []
    return np.concatenate(xa + [x] + xb), np.concatenate(za + [z] + zb)



@njit(cache=True, inline="always")
def bisect_right(px, lo, hi, x):
    """The first index k in [lo, hi] with px[k] > x for every earlier k >= lo (hi if none).

    ``lo + searchsorted(px[lo:hi], x, side="right")`` without making the view.
    """
    a = lo
    b = hi
    while a < b:
        mid = (a + b) >> 1
        if px[mid] <= x:
            a = mid + 1
        else:
            b = mid
    return a


@njit(cache=True, inline="always")
def window_start(px, lo, hi, x_left, hint):
    """The first element of a window: the largest j <= hi - 2 with px[j] <= x_left (lo if none).

    The profile is px[lo:hi] (a part of the concatenated profiles of a run,
    or lo = 0, hi = len(px)), and indices are px's.  The same index as
    ``lo + searchsorted(px[lo:hi], x_left, side="right") - 1`` clipped to
    the elements, found by walking from ``hint`` (the wheel's last window: in a
    run it moves by an element or none per call) and by bisection when the
    walk would be long, so the cost never grows with the profile's length.
    """
    last = hi - 2
    j = min(max(hint, lo), last)
    if px[j] <= x_left:
        for _ in range(WALK):
            if j >= last or px[j + 1] > x_left:
                return j
            j += 1
        if j >= last or px[j + 1] > x_left:
            return j
    else:
        for _ in range(WALK):
            j -= 1
            if j <= lo:
                return lo
            if px[j] <= x_left:
                return j
    j = bisect_right(px, lo, hi, x_left) - 1
    return min(max(j, lo), last)


_THIRD = 1.0 / 3.0  # multiplications: a division by a constant stays a division
_SIXTH = 1.0 / 6.0


@njit(cache=True, inline="always")
def _section(a, b, c, v0, dv):
    """Eqs. 11 and 17 along one section, R^2 = a + b t + c t^2 and v = v0 + dv t for t in [0, 1].

    Returns the integrals over t of 1 - R^4 and of v (1 - R^2)^2 (lengths over R0): the
    polynomials' exact moments (the 3-point Gauss-Legendre rule gives the same numbers).
    """
    bc = b * c
    cc = 0.2 * c * c
    r4 = a * a + a * b + _THIRD * (b * b + 2.0 * a * c) + 0.5 * bc + cc
    e = 1.0 - a
    k2 = b * b - 2.0 * e * c
    m0 = e * e - e * b + _THIRD * k2 + 0.5 * bc + cc
    m1 = 0.5 * e * e - 2.0 * _THIRD * e * b + 0.25 * k2 + 0.4 * bc + _SIXTH * c * c
    return 1.0 - r4, v0 * m0 + dv * m1


#: Slack added to the reach of a window cut by the crest (non-dimensional, see pneumatic_one): far
#: above the rounding of R^2 near 1 (1e-16), far below any element length that matters.
REACH_SLACK = 1e-9


@njit(cache=True)
def _nearest(px, pz, last, j, x_right, x_s, z_s, inv):
    """The least R^2 from the axle to the elements from j to the last starting at or before x_right.

    ``last`` is the profile's last element.  The same arithmetic as :func:`_sections` (so the
    same number), without the sections: the nearest distance of a wheel out of contact (its
    deflection is then minus the clearance).
    """
    dmin2 = math.inf
    ub_ = (px[j] - x_s) * inv
    vb_ = (pz[j] - z_s) * inv
    rb_ = ub_ * ub_ + vb_ * vb_
    while True:
        u1 = ub_
        v1 = vb_
        pp = rb_
        ub_ = (px[j + 1] - x_s) * inv
        vb_ = (pz[j + 1] - z_s) * inv
        rb_ = ub_ * ub_ + vb_ * vb_
        qq = rb_
        du = ub_ - u1
        dv = vb_ - v1
        if du > 0.0 and (u1 < -CLIP or u1 + du > CLIP):
            ua = max(u1, -CLIP)
            ub = min(u1 + du, CLIP)
            va = v1 + (ua - u1) / du * dv
            vb = v1 + (ub - u1) / du * dv
            u1, v1, du, dv = ua, va, ub - ua, vb - va
            pp = u1 * u1 + v1 * v1
            qq = ub * ub + vb * vb
        j += 1
        pd = u1 * du + v1 * dv
        dd = du * du + dv * dv
        if pd >= 0.0 or dd <= 0.0:
            d2 = pp
        elif pd <= -dd:
            d2 = qq
        else:
            ts = -pd / dd
            ux = u1 + ts * du
            vx = v1 + ts * dv
            d2 = ux * ux + vx * vx
        if d2 < dmin2:
            dmin2 = d2
        if j > last or px[j] > x_right:
            break
    return dmin2


@njit(cache=True, inline="always")
def _sections(px, pz, last, j, x_right, x_s, z_s, inv, rbw, rb2, skip_lo, skip_hi):
    """Eqs. 5, 6, 11, 17 and 26-29 summed over the elements from j to the last starting at or before x_right.

    ``last`` is the profile's last element.  The elements skip_lo..skip_hi-1 (interior elements summed by moments, see
    :mod:`~taxi_sim.kernels.tiremoments`; none if skip_lo < 0) are passed over.
    Returns (A_v, A_u, lost-volume integral, F_bv, F_bu) non-dimensional, the least R^2 from the axle,
    and whether a section lies above the axle.
    """
    av = 0.0
    au = 0.0
    lost_int = 0.0
    fbv_n = 0.0
    fbu_n = 0.0
    dmin2 = math.inf
    above = False
    ub_ = (px[j] - x_s) * inv
    vb_ = (pz[j] - z_s) * inv
    rb_ = ub_ * ub_ + vb_ * vb_
    j_stop = skip_lo - 1 if skip_lo >= 0 else last  # the last element before the skipped run, or the last
    while True:
        u1 = ub_
        v1 = vb_
        pp = rb_
        ub_ = (px[j + 1] - x_s) * inv
        vb_ = (pz[j + 1] - z_s) * inv
        rb_ = ub_ * ub_ + vb_ * vb_
        qq = rb_
        du = ub_ - u1
        dv = vb_ - v1
        if du > 0.0 and (u1 < -CLIP or u1 + du > CLIP):  # long elements: keep the part near the tire
            ua = max(u1, -CLIP)
            ub = min(u1 + du, CLIP)
            va = v1 + (ua - u1) / du * dv
            vb = v1 + (ub - u1) / du * dv
            u1, v1, du, dv = ua, va, ub - ua, vb - va
            pp = u1 * u1 + v1 * v1
            qq = ub * ub + vb * vb
        j += 1
        pd = u1 * du + v1 * dv
        dd = du * du + dv * dv
        # the element's point nearest the axle (deflection, contact)
        if pd >= 0.0 or dd <= 0.0:
            d2 = pp
        elif pd <= -dd:
            d2 = qq
        else:
            ts = -pd / dd
            ux = u1 + ts * du
            vx = v1 + ts * dv
            d2 = ux * ux + vx * vx
        if d2 < dmin2:
            dmin2 = d2
        if d2 < 1.0 and dd > 0.0:
            t_lo = 0.0
            t_hi = 1.0
            if pp >= 1.0 or qq >= 1.0:  # the element crosses the circle: cut it there
                root = math.sqrt(max(pd * pd - dd * (pp - 1.0), 0.0))
                if pp >= 1.0:
                    t_lo = min(max((-pd - root) / dd, 0.0), 1.0)
                if qq >= 1.0:
                    t_hi = min(max((-pd + root) / dd, 0.0), 1.0)
            span = t_hi - t_lo
            if span > 0.0:
                if span == 1.0:  # the whole element
                    wi, vi = _section(pp, 2.0 * pd, dd, v1, dv)
                else:
                    ua = u1 + t_lo * du
                    va = v1 + t_lo * dv
                    wi, vi = _section(ua * ua + va * va, 2.0 * span * pd + 2.0 * t_lo * span * dd,
                                      span * span * dd, va, span * dv)
                av += du * span * wi        # Eqs. 5, 11
                au += dv * span * wi        # Eq. 6
                lost_int += du * span * vi  # Eq. 17
                if max(v1 + t_lo * dv, v1 + t_hi * dv) > 1e-9:
                    above = True
            if d2 < rb2:  # the bottomed section: the element clipped to R = R_b (Eqs. 26-29)
                disc_b = pd * pd - dd * (pp - rb2)
                if disc_b > 0.0:
                    root_b = math.sqrt(disc_b)
                    ta = min(max((-pd - root_b) / dd, 0.0), 1.0)
                    tb = min(max((-pd + root_b) / dd, 0.0), 1.0)
                    if tb > ta:
                        ua = min(max(u1 + ta * du, -rbw), rbw)
                        ub = min(max(u1 + tb * du, -rbw), rbw)
                        va = v1 + ta * dv
                        vb = v1 + tb * dv
                        sa = ua * math.sqrt(max(rb2 - ua * ua, 0.0)) + rb2 * math.asin(ua / rbw)
                        sb = ub * math.sqrt(max(rb2 - ub * ub, 0.0)) + rb2 * math.asin(ub / rbw)
                        fb = 0.5 * ((ub - ua) * (va + vb) + sb - sa)  # Eq. 28
                        if fb > 0.0:
                            um = 0.5 * (ua + ub)
                            vm = 0.5 * (va + vb)
                            rm = math.sqrt(um * um + vm * vm)
                            if rm <= 0.0:
                                rm = 1.0
                            fbv_n += -fb * vm / rm  # Eq. 29a
                            fbu_n += fb * um / rm   # Eq. 29b
        if j > j_stop or px[j] > x_right:
            if j != skip_lo or j > last:
                break
            j = skip_hi  # over the skipped run, on to its last vertex's element
            j_stop = last
            ub_ = (px[j] - x_s) * inv
            vb_ = (pz[j] - z_s) * inv
            rb_ = ub_ * ub_ + vb_ * vb_
            if j > last or px[j] > x_right:
                break
    return av, au, lost_int, fbv_n, fbu_n, dmin2, above


@njit(cache=True, inline="always")
def pneumatic_one(px, pz, lo, hi, crest, crest_span, trough, tables, hints, w, x_s, z_s, r0, rbw, area_scale, volume_scale,
                  force_scale, p_abs0, p_amb, p_carcass, max_lost, gamma, nearest):
    """One wheel of the pneumatic model on the profile px[lo:hi], pz[lo:hi]; returns the N_ROWS values.

    ``px``, ``pz``, ``crest``, ``trough`` and ``tables`` may hold several profiles
    concatenated (a run's wheels): the wheel's is the vertex range [lo, hi) (lo = 0,
    hi = len(px) for a profile alone), and every index (``hints``, window starts) is one
    of the whole arrays, so no view of them is made per call.
    Each profile element inside the window [x_s - R0, x_s + R0] clipped to the
    tire circle R = R0 is a section (Fig. 2), and clipped to R = R_b a
    bottomed section (Fig. 11).  Per section the integrands of Eq. 11
    (1 - R^4/R0^4) and Eq. 17 (v Omega) are polynomials along the element's
    parameter, integrated exactly by their moments (:func:`_section`); a vertical face
    is the exact limit (A_v = 0, V' = 0).  Lengths are made non-dimensional
    by R0.  ``hints[w]`` is wheel w's window start of its last call
    (:func:`window_start`), updated here.

    Each vertex is moved into wheel coordinates once (it ends one element and
    starts the next); an element with both ends inside the circle is a whole
    section (the disc is convex), so only elements that cross the circle
    take a square root.

    ``crest`` (:func:`window_crests` of the profile for a window of
    ``crest_span`` >= 2 R0; empty: none) bounds the window's highest vertex
    v_max < 0 below the axle: a point inside the circle has
    u^2 < 1 - v^2 <= 1 - v_max^2, so only elements within
    |u| < sqrt(1 - v_max^2) can touch, and the others are not visited.  Out of
    contact the whole window is visited for the nearest distance, so every
    output is the one of the whole window.

    ``trough`` (:func:`~taxi_sim.kernels.tireprofile.window_troughs`, the window's lowest vertex v_min) and
    ``tables`` (:func:`~taxi_sim.kernels.tiremoments.moment_tables`; either
    empty: none) certify the vertices with |u| < sqrt(1 - v_min^2) inside the
    circle (R^2 <= u^2 + v_min^2); a run of at least ``MIN_RUN`` elements
    between such vertices is summed by its moments in O(1), and only its
    elements that can hold the nearest point are visited (deflection).  Not
    when a vertex may lie within R_b (bottoming): then every element explicitly.

    ``nearest`` False skips the nearest-distance scans that serve only the deflection (the interior
    run's elements and, out of contact, the whole window): the DEFLECTION row is then NaN and every
    other row the same to the bit.  Contact (dmin2 < 1) needs neither: the interior run's vertices
    are certified inside the circle (R^2 < 1 - ZONE_MARGIN), so the full scan's dmin2 is < 1
    whenever there is a run, and out of contact the elements beyond the crest cut have R^2 >= 1
    (REACH_SLACK), so the whole window's dmin2 stays >= 1.
    """
    last = hi - 2
    inv = 1.0 / r0
    rb2 = rbw * rbw
    j0 = window_start(px, lo, hi, x_s - r0, hints[w])
    hints[w] = j0
    j = j0
    x_right = x_s + r0
    cut = False
    ka = -1  # the interior run's first and last vertex (none: ka < 0)
    kb = -1
    v_max = 0.0
    if crest.shape[0] == px.shape[0] and 2.0 * r0 <= crest_span:
        v_max = (crest[j0] - z_s) * inv
        if v_max < 0.0:
            reach = (math.sqrt(max(1.0 - v_max * v_max, 0.0)) + REACH_SLACK) * r0
            if reach < r0:
                cut = True
                x_right = x_s + reach
                x_left = x_s - reach
                while j < last and px[j + 1] <= x_left:
                    j += 1
                if (tables.shape[0] == px.shape[0] and trough.shape[0] == px.shape[0] and -v_max > rbw + REACH_SLACK
                        and trough[j0] > -math.inf):  # no vertex within R_b: no bottoming
                    ka, kb = interior_run(px, lo, hi, trough[j0], j, x_s, z_s, r0)
    av, au, lost_int, fbv_n, fbu_n, dmin2, above = _sections(px, pz, last, j, x_right, x_s, z_s, inv, rbw, rb2,
                                                             ka, kb)
    if ka >= 0:  # the interior run (Eqs. 5, 6, 11, 17 by moments), and its elements that can be nearest
        iav, iau, ilost = interior_sums(px, pz, tables, lo, ka, kb, x_s, z_s, inv)
        av += iav
        au += iau
        lost_int += ilost
        if nearest:
            dmin2 = interior_nearest(px, pz, ka, kb, x_s, z_s, inv, v_max, dmin2)
    if nearest and cut and not dmin2 < 1.0:  # no contact (no sections): the nearest distance over the whole window
        dmin2 = _nearest(px, pz, last, j0, x_s + r0, x_s, z_s, inv)
    area_v = max(area_scale * av, 0.0)  # never negative; rounding at grazing contact
    area_u = area_scale * au
    lost = 0.0 - volume_scale * lost_int
    held = min(max(lost, 0.0), max_lost)
    pressure = p_abs0 * math.exp(-gamma * math.log1p(-held)) - p_amb  # Eq. 12: (1 / (1 - V'/V_t))^gamma
    p_eff = pressure + p_carcass                               # Eq. 22
    fbv = force_scale * fbv_n
    fbu = force_scale * fbu_n
    contact = dmin2 < 1.0 or (ka >= 0 and not nearest)  # a run: certified inside (the full scan's dmin2 < 1 too)
    vertical = p_eff * area_v + fbv if contact else 0.0        # Eq. 1
    drag = p_eff * area_u + fbu if contact else 0.0            # Eq. 2
    deflection = r0 * (1.0 - math.sqrt(dmin2)) if nearest else math.nan
    return (vertical, drag, pressure, area_v, area_u, lost, fbv, fbu, deflection,
            1.0 if contact else 0.0, 1.0 if above else 0.0)


@njit(cache=True)
def pneumatic_kernel(px, pz, xs, zs, R0, rb, area_scale, volume_scale, force_scale, p_abs0, p_amb,
                     p_carcass, max_lost, gamma, out):
    """The pneumatic model for n wheels into ``out`` (N_ROWS, n).

    The profile's crests (:func:`window_crests`), troughs and moment tables
    (:func:`profile_tables`) are prepared when the batch
    is at least a sixteenth of the profile's vertex count (so a call's cost
    never grows with the profile's length); the outputs are the same either way
    (the moments to round-off).
    """
    hints = np.zeros(1, dtype=np.int64)  # each wheel's search starts at the previous wheel's window
    span = 2.0 * R0.max() if R0.shape[0] else 0.0
    prepare = 16 * xs.shape[0] >= px.shape[0]
    crest = window_crests(px, pz, span) if prepare else np.empty(0)
    trough = np.empty(0)
    tables = np.empty((0, N_COLUMNS))
    if prepare and px.shape[0] <= MAX_VERTICES:
        trough, tables = profile_tables(px, pz, span)
    for w in range(xs.shape[0]):
        r = pneumatic_one(px, pz, 0, px.shape[0], crest, span, trough, tables, hints, 0, xs[w], zs[w], R0[w], rb[w], area_scale[w],
                          volume_scale[w], force_scale[w], p_abs0[w], p_amb[w], p_carcass[w], max_lost, gamma, True)
        for k in range(N_ROWS):
            out[k, w] = r[k]


@njit(cache=True, inline="always")
def spring_load(d, nodes_d, nodes_f, slopes, w):
    """Wheel w's load-deflection table (row w of the (n, k) tables): vertical load [N] at deflection d (0 without contact)."""
    seg = 0
    for m in range(1, nodes_d.shape[1] - 1):
        if d >= nodes_d[w, m]:
            seg = m
    return nodes_f[w, seg] + slopes[w, seg] * (d - nodes_d[w, seg]) if d > 0.0 else 0.0


@njit(cache=True)
def spring_curve(d, nodes_d, nodes_f, slopes, out):
    """spring_load of wheel w at deflection d[w] into out[w] (tables of shape (n, k))."""
    for w in range(d.shape[0]):
        out[w] = spring_load(d[w], nodes_d, nodes_f, slopes, w)


@njit(cache=True, inline="always")
def spring_one(px, pz, lo, hi, x_s, z_s, r0, nodes_d, nodes_f, slopes, w):
    """Wheel w of the point-contact spring model on the profile px[lo:hi], pz[lo:hi]; returns the N_ROWS values.

    Indices are the whole arrays' (as :func:`pneumatic_one`); the tables are (n, k), row w the wheel's.
    """
    last = hi - 2
    i = bisect_right(px, lo, hi, x_s) - 1
    i = min(max(i, lo), last)
    x0 = px[i]
    z0 = pz[i]
    slope = (pz[i + 1] - z0) / (px[i + 1] - x0)
    ground = z0 + slope * (x_s - x0)
    d = r0 - (z_s - ground)
    load = spring_load(d, nodes_d, nodes_f, slopes, w)
    return (load, load * slope, math.nan, math.nan, math.nan, math.nan, 0.0, 0.0, d,
            1.0 if d > 0.0 else 0.0, 1.0 if ground > z_s else 0.0)


@njit(cache=True)
def spring_kernel(px, pz, xs, zs, R0, nodes_d, nodes_f, slopes, out):
    """The point-contact spring model for n wheels into ``out`` (N_ROWS, n)."""
    for w in range(xs.shape[0]):
        r = spring_one(px, pz, 0, px.shape[0], xs[w], zs[w], R0[w], nodes_d, nodes_f, slopes, w)
        for k in range(N_ROWS):
            out[k, w] = r[k]
