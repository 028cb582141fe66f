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
from numba import njit

HAVE_NUMBA = True
ENABLED = True

#: Elements reaching beyond this many outside radii from the axle are cut there first (accuracy).
CLIP = 2.0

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

    The first and last element of the result reach at least ``LEVEL_END_LENGTH``
    beyond the given ends and 100 m beyond ``reach`` = (lowest, highest axle x),
    so every axle position lies inside the array; an end element that is
    already level reaching far enough is kept as it is.
    """
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    need_lo, need_hi = reach[0] - 100.0, reach[1] + 100.0
    if len(x) == 1:
        return (np.array([min(x[0] - LEVEL_END_LENGTH, need_lo), max(x[0] + LEVEL_END_LENGTH, need_hi)]),
                np.array([z[0], z[0]]))
    x, z = list(x), list(z)
    if not (z[0] == z[1] and x[1] - x[0] >= LEVEL_END_LENGTH and x[0] <= need_lo):
        x.insert(0, min(x[0] - LEVEL_END_LENGTH, need_lo))
        z.insert(0, z[0])
    if not (z[-1] == z[-2] and x[-1] - x[-2] >= LEVEL_END_LENGTH and x[-1] >= need_hi):
        x.append(max(x[-1] + LEVEL_END_LENGTH, need_hi))
        z.append(z[-1])
    return np.ascontiguousarray(x, dtype=float), np.ascontiguousarray(z, dtype=float)

_GL_T0 = 0.5 - 0.5 * math.sqrt(0.6)
_GL_T2 = 0.5 + 0.5 * math.sqrt(0.6)
_GL_W0 = 5.0 / 18.0
_GL_W1 = 8.0 / 18.0


@njit(cache=True, inline="always")
def pneumatic_one(px, pz, x_s, z_s, r0, rbw, area_scale, volume_scale, force_scale, p_abs0, p_amb, p_carcass,
                  max_lost, gamma):
    """One wheel of the pneumatic model; returns the N_ROWS values.

    Each profile element inside the window [x_s - R0, x_s + R0] (found by
    bisection) clipped to the tire circle R = R0 is a section (Fig. 2), and
    clipped to R = R_b a bottomed section (Fig. 11).  Per section the
    integrands of Eq. 11 (1 - R^4/R0^4) and Eq. 17 (v Omega) are polynomials
    along the element's parameter, integrated exactly by 3-point
    Gauss-Legendre; a vertical face is the exact limit (A_v = 0, V' = 0).
    Lengths are made non-dimensional by R0.
    """
    last = px.shape[0] - 2
    inv = 1.0 / r0
    lo = np.searchsorted(px, x_s - r0, side="right") - 1
    hi = np.searchsorted(px, x_s + r0, side="right") - 1
    lo = min(max(lo, 0), last)
    hi = min(max(hi, 0), last)
    rb2 = rbw * rbw
    av = 0.0
    au = 0.0
    lost_int = 0.0
    fbv_n = 0.0
    fbu_n = 0.0
    dmin2 = math.inf
    above = False
    for j in range(lo, hi + 1):
        u1 = (px[j] - x_s) * inv
        v1 = (pz[j] - z_s) * inv
        du = (px[j + 1] - x_s) * inv - u1
        dv = (pz[j + 1] - z_s) * inv - v1
        if du > 0.0 and (u1 < -CLIP or u1 + du > CLIP):  # long elements: keep the part near the tire
            ua = max(u1, -CLIP)
            ub = min(u1 + du, CLIP)
            va = v1 + (ua - u1) / du * dv
            vb = v1 + (ub - u1) / du * dv
            u1, v1, du, dv = ua, va, ub - ua, vb - va
        dd = du * du + dv * dv
        pd = u1 * du + v1 * dv
        pp = u1 * u1 + v1 * v1
        if dd <= 0.0:
            if pp < dmin2:
                dmin2 = pp
            continue
        ts = min(max(-pd / dd, 0.0), 1.0)
        ux = u1 + ts * du
        vx = v1 + ts * dv
        d2 = ux * ux + vx * vx
        if d2 < dmin2:
            dmin2 = d2
        disc = pd * pd - dd * (pp - 1.0)
        if disc <= 0.0:
            continue
        root = math.sqrt(disc)
        t_lo = min(max((-pd - root) / dd, 0.0), 1.0)
        t_hi = min(max((-pd + root) / dd, 0.0), 1.0)
        span = t_hi - t_lo
        if span <= 0.0:
            continue
        wi = 0.0
        vi = 0.0
        for g in range(3):  # 3-point Gauss-Legendre, exact for Eqs. 11 and 17
            tg = _GL_T0 if g == 0 else (0.5 if g == 1 else _GL_T2)
            wg = _GL_W1 if g == 1 else _GL_W0
            t = t_lo + span * tg
            u = u1 + t * du
            v = v1 + t * dv
            r2 = u * u + v * v
            wi += wg * (1.0 - r2 * r2)
            vi += wg * v * (1.0 - r2) * (1.0 - r2)
        av += du * span * wi
        au += dv * span * wi
        lost_int += du * span * vi
        if max(v1 + t_lo * dv, v1 + t_hi * dv) > 1e-9:
            above = True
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
    area_v = max(area_scale * av, 0.0)  # never negative; rounding at grazing contact
    area_u = area_scale * au
    lost = 0.0 - volume_scale * lost_int
    held = min(max(lost, 0.0), max_lost)
    pressure = p_abs0 * (1.0 / (1.0 - held)) ** gamma - p_amb  # Eq. 12
    p_eff = pressure + p_carcass                               # Eq. 22
    fbv = force_scale * fbv_n
    fbu = force_scale * fbu_n
    contact = dmin2 < 1.0
    vertical = p_eff * area_v + fbv if contact else 0.0        # Eq. 1
    drag = p_eff * area_u + fbu if contact else 0.0            # Eq. 2
    return (vertical, drag, pressure, area_v, area_u, lost, fbv, fbu, r0 * (1.0 - math.sqrt(dmin2)),
            1.0 if contact else 0.0, 1.0 if above else 0.0)


@njit(cache=True)
def pneumatic_kernel(px, pz, xs, zs, R0, rb, area_scale, volume_scale, force_scale, p_abs0, p_amb,
                     p_carcass, max_lost, gamma, out):
    """The pneumatic model for n wheels into ``out`` (N_ROWS, n)."""
    for w in range(xs.shape[0]):
        r = pneumatic_one(px, pz, xs[w], zs[w], R0[w], rb[w], area_scale[w], volume_scale[w], force_scale[w],
                          p_abs0[w], p_amb[w], p_carcass[w], max_lost, gamma)
        for k in range(N_ROWS):
            out[k, w] = r[k]


@njit(cache=True, inline="always")
def spring_load(d, nodes_d, nodes_f, slopes):
    """The spring model's load-deflection table: vertical load [N] at deflection d (0 without contact)."""
    seg = 0
    for m in range(1, nodes_d.shape[0] - 1):
        if d >= nodes_d[m]:
            seg = m
    return nodes_f[seg] + slopes[seg] * (d - nodes_d[seg]) if d > 0.0 else 0.0


@njit(cache=True)
def spring_curve(d, nodes_d, nodes_f, slopes, out):
    """spring_load of wheel w at deflection d[w] into out[w] (tables of shape (n, k))."""
    for w in range(d.shape[0]):
        out[w] = spring_load(d[w], nodes_d[w], nodes_f[w], slopes[w])


@njit(cache=True, inline="always")
def spring_one(px, pz, x_s, z_s, r0, nodes_d, nodes_f, slopes):
    """One wheel of the point-contact spring model; returns the N_ROWS values."""
    last = px.shape[0] - 2
    i = np.searchsorted(px, x_s, side="right") - 1
    i = min(max(i, 0), last)
    x0 = px[i]
    z0 = pz[i]
    slope = (pz[i + 1] - z0) / (px[i + 1] - x0)
    ground = z0 + slope * (x_s - x0)
    d = r0 - (z_s - ground)
    load = spring_load(d, nodes_d, nodes_f, slopes)
    return (load, load * slope, math.nan, math.nan, math.nan, math.nan, 0.0, 0.0, d,
            1.0 if d > 0.0 else 0.0, 1.0 if ground > z_s else 0.0)


@njit(cache=True)
def spring_kernel(px, pz, xs, zs, R0, nodes_d, nodes_f, slopes, out):
    """The point-contact spring model for n wheels into ``out`` (N_ROWS, n)."""
    for w in range(xs.shape[0]):
        r = spring_one(px, pz, xs[w], zs[w], R0[w], nodes_d[w], nodes_f[w], slopes[w])
        for k in range(N_ROWS):
            out[k, w] = r[k]
