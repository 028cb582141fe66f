"""Test oracle: the paper's pneumatic tire model in readable, vectorized numpy.

This was the implementation of taxi-sim 0.1; the one implementation is now
the compiled kernel :func:`taxi_sim.kernels.tire.pneumatic_one`, which the
tests compare against this.  Equation numbers are the paper's.
"""

import numpy as np

from taxi_sim.kernels.tire import CLIP
from taxi_sim.tire.loads import TireLoads
from taxi_sim.tire.pneumatic import GAMMA, MAX_LOST_VOLUME_FRACTION

# 3-point Gauss-Legendre nodes and weights on [0, 1].
_GL_T = np.array([0.5 - 0.5 * np.sqrt(0.6), 0.5, 0.5 + 0.5 * np.sqrt(0.6)])
_GL_W = np.array([5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0])


def pneumatic_loads(tire_set, px, pz, xs, zs) -> TireLoads:
    """Loads of every wheel of a PneumaticTireSet at axle positions (xs, zs) on profile (px, pz)."""
    return _evaluate(tire_set.coefficients, np.asarray(px, float), np.asarray(pz, float),
                     np.asarray(xs, float), np.asarray(zs, float))[0]


def _evaluate(c, px, pz, xs, zs):
    n = xs.shape[0]
    last = px.shape[0] - 2
    # Elements overlapping the window, by bisection (cost independent of profile length).
    lo = np.searchsorted(px, xs - c.R0, side="right") - 1
    hi = np.searchsorted(px, xs + c.R0, side="right") - 1
    np.clip(lo, 0, last, out=lo)
    np.clip(hi, 0, last, out=hi)
    width = int((hi - lo).max()) + 1 if n else 1
    j = lo[:, None] + np.arange(width)
    valid = j <= hi[:, None]
    np.minimum(j, last, out=j)
    inv = c.inv_R0[:, None]
    xs2, zs2 = xs[:, None], zs[:, None]
    u1 = (px[j] - xs2) * inv
    v1 = (pz[j] - zs2) * inv
    du = (px[j + 1] - xs2) * inv - u1
    dv = (pz[j + 1] - zs2) * inv - v1
    # long elements (the padded ends): keep the part near the tire, so no digits are lost
    long_ = (du > 0.0) & ((u1 < -CLIP) | (u1 + du > CLIP))
    if long_.any():
        ua = np.where(long_, np.maximum(u1, -CLIP), u1)
        ub = np.where(long_, np.minimum(u1 + du, CLIP), u1 + du)
        safe = np.where(du > 0.0, du, 1.0)
        va = v1 + (ua - u1) / safe * dv
        vb = v1 + (ub - u1) / safe * dv
        u1, v1, du, dv = ua, np.where(long_, va, v1), ub - ua, np.where(long_, vb - va, dv)
    dd = du * du + dv * dv
    pd = u1 * du + v1 * dv
    pp = u1 * u1 + v1 * v1
    usable = valid & (dd > 0.0)
    dd_safe = np.where(usable, dd, 1.0)

    # Least distance from axle to surface, for deflection and contact.
    ts = np.clip(-pd / dd_safe, 0.0, 1.0)
    dist2 = np.where(valid, (u1 + ts * du) ** 2 + (v1 + ts * dv) ** 2, np.inf)
    dmin2 = dist2.min(axis=1)

    # Sections: element clipped to the tire circle R = R0.
    disc = pd * pd - dd * (pp - 1.0)
    cut = usable & (disc > 0.0)
    root = np.sqrt(np.where(cut, disc, 0.0))
    t_lo = np.clip((-pd - root) / dd_safe, 0.0, 1.0)
    t_hi = np.clip((-pd + root) / dd_safe, 0.0, 1.0)
    span = np.where(cut, t_hi - t_lo, 0.0)

    width_int = np.zeros_like(span)   # integral over t of 1 - R^4 (Eqs. 10, 11)
    volume_int = np.zeros_like(span)  # integral over t of v (1 - R^2)^2 (Eqs. 16, 17)
    for tg, wg in zip(_GL_T, _GL_W):
        t = t_lo + span * tg
        u = u1 + t * du
        v = v1 + t * dv
        r2 = u * u + v * v
        width_int += wg * (1.0 - r2 * r2)
        volume_int += wg * v * (1.0 - r2) ** 2
    du_span = du * span
    footprint_area = np.maximum(c.area_scale * (du_span * width_int).sum(axis=1), 0.0)  # Eqs. 3a, 5, 11
    drag_area = c.area_scale * ((dv * span) * width_int).sum(axis=1)           # Eqs. 3b, 6
    lost = 0.0 - c.volume_scale * (du_span * volume_int).sum(axis=1)          # Eqs. 3c, 17
    v_top = np.maximum(v1 + t_lo * dv, v1 + t_hi * dv)
    above = (cut & (span > 0.0) & (v_top > 1e-9)).any(axis=1)

    # Bottomed sections: element clipped to R = R_b (Eqs. 26-29).
    rb = c.rb[:, None]
    rb2 = rb * rb
    disc_b = pd * pd - dd * (pp - rb2)
    cut_b = usable & (disc_b > 0.0)
    fbv = np.zeros(n)
    fbu = np.zeros(n)
    if cut_b.any():
        root_b = np.sqrt(np.where(cut_b, disc_b, 0.0))
        ta = np.clip((-pd - root_b) / dd_safe, 0.0, 1.0)
        tb = np.clip((-pd + root_b) / dd_safe, 0.0, 1.0)
        ua, va = u1 + ta * du, v1 + ta * dv
        ub, vb = u1 + tb * du, v1 + tb * dv
        ua = np.clip(ua, -rb, rb)
        ub = np.clip(ub, -rb, rb)

        def s(u):
            return u * np.sqrt(np.maximum(rb2 - u * u, 0.0)) + rb2 * np.arcsin(u / rb)

        fb = 0.5 * ((ub - ua) * (va + vb) + s(ub) - s(ua))  # Eq. 28, F_b / (C_b R0^2)
        fb = np.where(cut_b & (tb > ta), np.maximum(fb, 0.0), 0.0)
        um, vm = 0.5 * (ua + ub), 0.5 * (va + vb)
        rm = np.sqrt(um * um + vm * vm)
        rm = np.where(rm > 0.0, rm, 1.0)
        fbv = c.force_scale * (-fb * vm / rm).sum(axis=1)                     # Eq. 29a
        fbu = c.force_scale * (fb * um / rm).sum(axis=1)                      # Eq. 29b

    lost_held = np.clip(lost, 0.0, MAX_LOST_VOLUME_FRACTION)
    pressure = c.p_abs0 * (1.0 / (1.0 - lost_held)) ** GAMMA - c.p_amb        # Eq. 12
    p_eff = pressure + c.p_carcass                                             # Eq. 22
    in_contact = dmin2 < 1.0
    vertical = np.where(in_contact, p_eff * footprint_area + fbv, 0.0)        # Eq. 1
    drag = np.where(in_contact, p_eff * drag_area + fbu, 0.0)                 # Eq. 2
    deflection = c.R0 * (1.0 - np.sqrt(dmin2))
    loads = TireLoads(vertical, drag, pressure, footprint_area, drag_area, lost, fbv, fbu,
                      deflection, in_contact, above)
    return loads, p_eff
