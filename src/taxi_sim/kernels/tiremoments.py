"""Interior elements of the pneumatic model summed by their moments: O(1) in the vertices under the footprint.

An element whose both vertices lie strictly inside the tire circle (R < R0) is a whole section
(the disc is convex), and its contributions to the footprint area (Eq. 11 in Eq. 5), the drag
area (Eq. 6) and the lost-volume integral (Eq. 17) are polynomials along the element in the
axle-relative coordinates X = x - x_s, Z = z - z_s (docs/tire-model.md, "Interior elements"):

- sum du W  = (x_b - x_a) / R0 - R0^-5 INT (X^2 + Z^2)^2 dx,
- sum dv W  = (z_b - z_a) / R0 - R0^-5 INT (X^2 + Z^2)^2 dz,
- sum du Vi = R0^-2 INT Z (1 - (X^2 + Z^2) / R0^2)^2 dx,

along the profile from vertex a to vertex b.  The dz integral is turned into dx integrals by
parts: INT (X^4 + 2 X^2 Z^2 + Z^4) dz = [X^4 Z + 2/3 X^2 Z^3 + Z^5 / 5] - INT (4 X^3 Z + 4/3 X Z^3) dx.
Each needed INT X^i Z^k dx is a combination of the monomial moments INT xi^p zeta^q dx in local
coordinates xi = x - x_o, zeta = z - z_o about a block origin (x_o, z_o) (the first vertex of
its block: never the global coordinates, whose size would cancel), and the moments are kept as
prefix sums within each block (:func:`moment_tables`, prepared once per profile).  A run of
interior elements is then, per block it touches, one prefix difference and one polynomial
evaluation.
"""

from __future__ import annotations

import math

import numpy as np
from . import njit

#: The monomials (p, q) of xi^p zeta^q whose moments INT xi^p zeta^q dx are kept, in column order
#: (from column 1; column 0 holds the block's first vertex, the last column its origin's x).
MONOMIALS = ((0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (0, 1), (1, 1), (2, 1), (3, 1), (4, 1),
             (0, 2), (1, 2), (2, 2), (0, 3), (1, 3), (2, 3), (0, 4), (0, 5))
#: Columns of a table row: the block's first vertex, the prefix moments, the block origin's x.
N_COLUMNS = 2 + len(MONOMIALS)
X_ORIGIN = N_COLUMNS - 1

#: Profiles with more vertices than this get no tables (the explicit sum over elements; memory:
#: the tables take N_COLUMNS doubles a vertex).
MAX_VERTICES = 2_000_000

#: Least number of interior elements summed by moments (fewer: the explicit per-element sum is cheaper).
MIN_RUN = 12

#: Least number of vertices in a window (2 R0 of the largest tire) for the kernel to look for an
#: interior run there (:func:`taxi_sim.kernels.tire.fill_profile_tables`): a certified zone spans about
#: half the window at the usual deflections, so sparser windows would rarely reach MIN_RUN.
DENSE_WINDOW = 2 * MIN_RUN

#: Relative margin on the certified zone's half width squared (far above the rounding of R^2 near 1).
ZONE_MARGIN = 1e-9

# 3-point Gauss-Legendre on [0, 1]: exact to degree 5, the highest monomial kept
_G = math.sqrt(0.6)
_T0 = 0.5 * (1.0 - _G)
_T2 = 0.5 * (1.0 + _G)
_W0 = 5.0 / 18.0
_W1 = 8.0 / 18.0


#: A block's length [m] in x, as a fraction of the span of the windows the tables serve (2 R0 of the
#: largest tire): R0.  Its origin is at its middle, so |xi| and |zeta| stay within R0 / 2 (and the
#: axle within 1.5 R0 of it when the block holds interior elements): the binomial shifts lose at
#: most a factor 1.5^5 of the terms' size to cancellation.
BLOCK = 0.5


@njit(cache=True)
def moment_tables(px, pz, block_length):
    """The tables of :func:`fill_moment_tables`, in a new (len(px), N_COLUMNS) array."""
    tab = np.empty((px.shape[0], N_COLUMNS))
    fill_moment_tables(px, pz, block_length, tab)
    return tab


@njit(cache=True)
def fill_moment_tables(px, pz, block_length, tab):
    """Per vertex e: its block's first vertex and the prefix sums, within the block, of each element's moments.

    Element e runs from vertex e to e + 1; it belongs to the block of vertex e, whose first
    vertex is s and origin (x_o, z_o) = (px[s] + block_length / 2, pz[s]) (xi = x - x_o,
    zeta = z - z_o).  A block ends before the first vertex more than ``block_length`` beyond px[s]
    or half of it above or below pz[s].  Row e holds ``s``, for each monomial of
    :data:`MONOMIALS` the sum over elements s..e of INT xi^p zeta^q dx, and x_o (last column) (exact: 3-point Gauss-Legendre of a degree <= 5 polynomial).  The
    last row (no element) repeats the one before it.  Linear in the profile's length.  Written
    into ``tab`` (len(px), N_COLUMNS).
    """
    n = px.shape[0]
    half = 0.5 * block_length
    tab[:] = 0.0
    g = np.zeros(len(MONOMIALS))  # one element's moments
    s = 0
    for e in range(n):
        if e > 0 and (px[e] - px[s] > block_length or abs(pz[e] - pz[s]) > half):
            s = e
        tab[e, 0] = s
        x_o = px[s] + half
        z_o = pz[s]
        tab[e, X_ORIGIN] = x_o
        if e == n - 1:
            if e > 0 and s < e:
                for m in range(1, X_ORIGIN):
                    tab[e, m] = tab[e - 1, m]
            break
        xa = px[e] - x_o
        za = pz[e] - z_o
        dx = px[e + 1] - px[e]
        dz = pz[e + 1] - pz[e]
        g[:] = 0.0
        for k in range(3):
            t = _T0 if k == 0 else (0.5 if k == 1 else _T2)
            w = dx * (_W1 if k == 1 else _W0)
            x1 = xa + t * dx
            z1 = za + t * dz
            x2 = x1 * x1
            x3 = x2 * x1
            x4 = x2 * x2
            z2 = z1 * z1
            z3 = z2 * z1
            g[0] += w                      # the order of MONOMIALS
            g[1] += w * x1
            g[2] += w * x2
            g[3] += w * x3
            g[4] += w * x4
            g[5] += w * z1
            g[6] += w * x1 * z1
            g[7] += w * x2 * z1
            g[8] += w * x3 * z1
            g[9] += w * x4 * z1
            g[10] += w * z2
            g[11] += w * x1 * z2
            g[12] += w * x2 * z2
            g[13] += w * z3
            g[14] += w * x1 * z3
            g[15] += w * x2 * z3
            g[16] += w * z2 * z2
            g[17] += w * z2 * z3
        for m in range(len(MONOMIALS)):
            tab[e, 1 + m] = (tab[e - 1, 1 + m] if e > s else 0.0) + g[m]


@njit(cache=True)
def interior_sums(px, pz, tab, lo, ka, kb, x_s, z_s, inv):
    """(A_v, A_u, lost-volume integral) non-dimensional over the interior elements ka..kb-1 (Eqs. 5, 6, 11, 17).

    The profile starts at vertex ``lo`` of the arrays (concatenated profiles, each with its own
    tables: a block's first vertex in ``tab`` counts from its profile's start); ka, kb are the
    arrays' indices.

    The same quantities as :func:`taxi_sim.kernels.tire._sections` sums element by element
    (``du W``, ``dv W``, ``du Vi``), from the prefix moments ``tab`` (:func:`moment_tables`):
    per block the run touches, one difference of two rows and one polynomial in the axle's
    position relative to the block's origin.
    """
    i1 = 0.0   # INT (X^2 + Z^2)^2 dx
    k2 = 0.0   # INT (4 X^3 Z + 4/3 X Z^3) dx
    iz = 0.0   # INT Z dx
    iz2 = 0.0  # INT Z (X^2 + Z^2) dx
    iz4 = 0.0  # INT Z (X^2 + Z^2)^2 dx
    e_hi = kb - 1
    while e_hi >= ka:
        s = lo + int(tab[e_hi, 0])
        e_lo = max(s, ka)
        e_g = e_lo - 1 if e_lo > s else e_lo
        f = 1.0 if e_lo > s else 0.0  # the prefix before the run (none at the block's origin)
        m00 = tab[e_hi, 1] - f * tab[e_g, 1]
        m10 = tab[e_hi, 2] - f * tab[e_g, 2]
        m20 = tab[e_hi, 3] - f * tab[e_g, 3]
        m30 = tab[e_hi, 4] - f * tab[e_g, 4]
        m40 = tab[e_hi, 5] - f * tab[e_g, 5]
        m01 = tab[e_hi, 6] - f * tab[e_g, 6]
        m11 = tab[e_hi, 7] - f * tab[e_g, 7]
        m21 = tab[e_hi, 8] - f * tab[e_g, 8]
        m31 = tab[e_hi, 9] - f * tab[e_g, 9]
        m41 = tab[e_hi, 10] - f * tab[e_g, 10]
        m02 = tab[e_hi, 11] - f * tab[e_g, 11]
        m12 = tab[e_hi, 12] - f * tab[e_g, 12]
        m22 = tab[e_hi, 13] - f * tab[e_g, 13]
        m03 = tab[e_hi, 14] - f * tab[e_g, 14]
        m13 = tab[e_hi, 15] - f * tab[e_g, 15]
        m23 = tab[e_hi, 16] - f * tab[e_g, 16]
        m04 = tab[e_hi, 17] - f * tab[e_g, 17]
        m05 = tab[e_hi, 18] - f * tab[e_g, 18]
        # X = xi + a, Z = zeta + c (a, c: the block's origin relative to the axle)
        a = tab[e_hi, X_ORIGIN] - x_s
        c = pz[s] - z_s
        c2 = c * c
        c3 = c2 * c
        # S_pk = INT xi^p Z^k dx (binomial shift in zeta)
        s01 = m01 + c * m00
        s11 = m11 + c * m10
        s21 = m21 + c * m20
        s31 = m31 + c * m30
        s41 = m41 + c * m40
        s02 = m02 + 2.0 * c * m01 + c2 * m00
        s12 = m12 + 2.0 * c * m11 + c2 * m10
        s22 = m22 + 2.0 * c * m21 + c2 * m20
        s03 = m03 + 3.0 * c * m02 + 3.0 * c2 * m01 + c3 * m00
        s13 = m13 + 3.0 * c * m12 + 3.0 * c2 * m11 + c3 * m10
        s23 = m23 + 3.0 * c * m22 + 3.0 * c2 * m21 + c3 * m20
        s04 = m04 + 4.0 * c * m03 + 6.0 * c2 * m02 + 4.0 * c3 * m01 + c2 * c2 * m00
        s05 = m05 + 5.0 * c * m04 + 10.0 * c2 * m03 + 10.0 * c3 * m02 + 5.0 * c2 * c2 * m01 + c3 * c2 * m00
        # J_ik = INT X^i Z^k dx (binomial shift in xi)
        a2 = a * a
        a3 = a2 * a
        a4 = a2 * a2
        j40 = m40 + 4.0 * a * m30 + 6.0 * a2 * m20 + 4.0 * a3 * m10 + a4 * m00
        j22 = s22 + 2.0 * a * s12 + a2 * s02
        j31 = s31 + 3.0 * a * s21 + 3.0 * a2 * s11 + a3 * s01
        j13 = s13 + a * s03
        j21 = s21 + 2.0 * a * s11 + a2 * s01
        j41 = s41 + 4.0 * a * s31 + 6.0 * a2 * s21 + 4.0 * a3 * s11 + a4 * s01
        j23 = s23 + 2.0 * a * s13 + a2 * s03
        i1 += j40 + 2.0 * j22 + s04
        k2 += 4.0 * j31 + (4.0 / 3.0) * j13
        iz += s01
        iz2 += j21 + s03
        iz4 += j41 + 2.0 * j23 + s05
        e_hi = e_lo - 1
    xa = px[ka] - x_s
    za = pz[ka] - z_s
    xb = px[kb] - x_s
    zb = pz[kb] - z_s
    ends = (xb ** 4 * zb + (2.0 / 3.0) * xb * xb * zb ** 3 + 0.2 * zb ** 5
            - (xa ** 4 * za + (2.0 / 3.0) * xa * xa * za ** 3 + 0.2 * za ** 5))
    inv2 = inv * inv
    inv5 = inv2 * inv2 * inv
    av = (px[kb] - px[ka]) * inv - inv5 * i1            # Eqs. 5, 11
    au = (pz[kb] - pz[ka]) * inv - inv5 * (ends - k2)   # Eq. 6
    lost_int = inv2 * (iz - 2.0 * inv2 * iz2 + inv2 * inv2 * iz4)  # Eq. 17
    return av, au, lost_int


@njit(cache=True, inline="always")
def _d2(u1, v1, ub, vb):
    """The least R^2 on the element from (u1, v1) to (ub, vb) (the arithmetic of tire._sections)."""
    du = ub - u1
    dv = vb - v1
    pd = u1 * du + v1 * dv
    dd = du * du + dv * dv
    if pd >= 0.0 or dd <= 0.0:
        return u1 * u1 + v1 * v1
    if pd <= -dd:
        return ub * ub + vb * vb
    ts = -pd / dd
    ux = u1 + ts * du
    vx = v1 + ts * dv
    return ux * ux + vx * vx


@njit(cache=True)
def interior_nearest(px, pz, ka, kb, x_s, z_s, inv, v_top, dmin2):
    """The least R^2 over ``dmin2`` and the interior elements ka..kb-1, visiting only those that can be nearer.

    Every point of the window lies at or below ``v_top`` < 0 (the crest), so a point at u has
    R^2 >= u^2 + v_top^2.  With U the least of ``dmin2`` and the R^2 of the element under the
    axle, only the elements reaching |u| < sqrt(U - v_top^2) can be nearer: those are visited,
    in a loop without branches on their values.
    """
    top2 = v_top * v_top
    # the last element of the run starting at or before the axle (ka if none): the run's middle
    # (the certified zone is centred on the axle), then walked
    ec = (ka + kb) // 2
    while ec < kb - 1 and px[ec + 1] <= x_s:
        ec += 1
    while ec > ka and px[ec] > x_s:
        ec -= 1
    u0 = (px[ec] - x_s) * inv
    v0 = (pz[ec] - z_s) * inv
    u1 = (px[ec + 1] - x_s) * inv
    v1 = (pz[ec + 1] - z_s) * inv
    dmin2 = min(dmin2, _d2(u0, v0, u1, v1))
    w2 = (dmin2 - top2) / (inv * inv)  # reach^2 [m^2]: only elements reaching |x - x_s| < reach can be nearer
    e = ec - 1
    while e >= ka and (px[e + 1] - x_s) ** 2 < w2:  # element e ends at (u0, v0)
        ua = (px[e] - x_s) * inv
        va = (pz[e] - z_s) * inv
        dmin2 = min(dmin2, _d2(ua, va, u0, v0))
        u0 = ua
        v0 = va
        e -= 1
    e = ec + 1
    while e < kb and (px[e] - x_s) ** 2 < w2:  # element e starts at (u1, v1)
        ub = (px[e + 1] - x_s) * inv
        vb = (pz[e + 1] - z_s) * inv
        dmin2 = min(dmin2, _d2(u1, v1, ub, vb))
        u1 = ub
        v1 = vb
        e += 1
    return dmin2


@njit(cache=True, inline="always")
def last_before(px, n, k, x, guess):
    """The last vertex at or after k, before n, with px < x (px[k] < x assumed), galloping from ``guess``."""
    g = min(max(guess, k), n - 1)
    if px[g] < x:  # forward: lo has px < x
        lo = g
        step = 1
        while lo + step < n and px[lo + step] < x:
            lo += step
            step *= 2
        hi = min(lo + step, n)
    else:  # backward: hi has px >= x
        hi = g
        step = 1
        while hi - step > k and px[hi - step] >= x:
            hi -= step
            step *= 2
        lo = max(hi - step, k)
    while hi - lo > 1:  # px[lo] < x <= px[hi] (hi == n: beyond the end)
        mid = (lo + hi) // 2
        if px[mid] < x:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True)
def interior_run(px, lo, hi, trough, j, x_s, z_s, r0):
    """The certified interior run (ka, kb) of vertices, or (-1, -1): fewer than MIN_RUN elements.

    The profile is px[lo:hi]; j, ka and kb are indices of px.

    ``trough`` is the window's lowest vertex (v_min = (trough - z_s) / R0 below the axle) and j the
    first element the crest cut keeps.  Every vertex with |u| < sqrt(1 - v_min^2) lies inside the
    tire circle (R^2 = u^2 + v^2 <= u^2 + v_min^2, with a relative margin), and so does each
    element between two of them (the disc is convex): ka is the first such vertex, kb the last.
    """
    v_min = (trough - z_s) / r0
    h2 = 1.0 - v_min * v_min - ZONE_MARGIN
    if h2 <= 0.0:
        return -1, -1
    h = math.sqrt(h2) * r0
    last = hi - 1
    k = j + 1
    while k < last and px[k] <= x_s - h:
        k += 1
    if not (x_s - h < px[k] < x_s + h):
        return -1, -1
    # the last vertex within the zone, galloping from a guess: the left part's mean spacing
    per_metre = (k - j) / (px[k] - px[j]) if px[k] > px[j] else 0.0
    kb = last_before(px, hi, k, x_s + h, k + int(min(2.0 * h * per_metre, float(last - lo))))
    if kb - k < MIN_RUN:
        return -1, -1
    return k, kb
