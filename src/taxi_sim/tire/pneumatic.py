"""The pneumatic (enveloping) tire model of the paper, vectorized across wheels.

For each wheel the profile elements inside the window [x_s - R0, x_s + R0]
are found by bisection; each element clipped to the tire circle R = R0 is a
section (Fig. 2), and clipped to R = R_b a bottomed section (Fig. 11).

Per section the integrands of Eq. 11 (1 - R^4/R0^4, degree 4 in u) and
Eq. 17 (v Omega, degree 5) are polynomials, so the 3-point Gauss-Legendre
rule over the section gives them exactly: the same closed forms, written
along the element's own parameter t in [0, 1] instead of expanded in u.
That form needs no slope m, so a vertical face (m -> infinity) is the exact
limit (A_v = 0, V' = 0, A_u = W_t * integral over v), and steep elements do
not lose digits to cancellation as the expanded Eq. 11 does.  Eq. 28 is used
as printed, with its misprint corrected (see :mod:`.closed_forms`).

All lengths inside the kernel are made non-dimensional by R0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .closed_forms import volume_constant
from . import kernels
from .kernels import CLIP
from .loads import TireLoads, loads_from_rows
from .params import TireParameters

# 3-point Gauss-Legendre nodes and weights on [0, 1].
_GL_T = np.array([0.5 - 0.5 * np.sqrt(0.6), 0.5, 0.5 + 0.5 * np.sqrt(0.6)])
_GL_W = np.array([5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0])

#: Lost-volume fraction at which the pressure law (Eq. 12) is held (it is singular at 1).
MAX_LOST_VOLUME_FRACTION = 0.9

#: Polytropic exponent of the tire gas (Eq. 12: reversible adiabatic).
GAMMA = 1.4


@dataclass(frozen=True)
class PneumaticConstants:
    """The four model constants of one tire (paper, "Input Parameters"), SI.

    Attributes
    ----------
    volume_constant : C_V, Eq. 21
    section_width : W_t [m], from L_t at B_t
    bottoming_radius : R_b = R0 - B_t [m], Eq. 27
    bottoming_constant : C_b [N/m^2], from L_b at B_b
    """

    volume_constant: float
    section_width: float
    bottoming_radius: float
    bottoming_constant: float


class PneumaticTire:
    """One tire of the pneumatic model.

    Parameters
    ----------
    params : TireParameters
        The seven data-sheet parameters.

    Notes
    -----
    W_t and C_b are found with the model's own flat-surface evaluation, so
    the flat-surface load is L_t at B_t and L_b at B_b to rounding.
    """

    def __init__(self, params: TireParameters):
        self.params = params
        R0, Bt = params.outside_radius, params.bottoming_deflection
        cv = float(volume_constant(R0, Bt))
        rb = R0 - Bt
        # Calibrate with unit W_t and C_b: loads are linear in them.
        unit = _Coefficients.build([params], [cv], [1.0], [1.0])
        at_bt, p_bt = _flat(unit, np.array([Bt]))
        wt = params.bottoming_load / (p_bt[0] * at_bt.footprint_area[0])
        unit = _Coefficients.build([params], [cv], [wt], [1.0])
        at_bb, p_bb = _flat(unit, np.array([params.bottomed_deflection]))
        cb = (params.bottomed_load - p_bb[0] * at_bb.footprint_area[0]) / at_bb.bottoming_vertical[0]
        self.constants = PneumaticConstants(cv, float(wt), float(rb), float(cb))

    @property
    def outside_radius(self) -> float:
        return self.params.outside_radius

    def flat_curve(self, deflection) -> TireLoads:
        """Loads on a flat surface at the given deflections [m] (Fig. 15)."""
        return PneumaticTireSet([self]).flat(np.atleast_1d(np.asarray(deflection, dtype=float)))

    def evaluate(self, profile_x, profile_z, axle_x, axle_z) -> TireLoads:
        """Loads at many axle positions of this one tire (an excursion)."""
        axle_x = np.atleast_1d(np.asarray(axle_x, dtype=float))
        axle_z = np.broadcast_to(np.asarray(axle_z, dtype=float), axle_x.shape)
        return PneumaticTireSet([self] * len(axle_x)).evaluate(profile_x, profile_z, axle_x, axle_z)


@dataclass(frozen=True)
class _Coefficients:
    """Per-wheel arrays the kernel needs (shape (n,))."""

    R0: np.ndarray
    inv_R0: np.ndarray
    rb: np.ndarray            # R_b / R0
    area_scale: np.ndarray    # W_t R0: A_v = area_scale * integral over u/R0 of (1 - R^4)
    volume_scale: np.ndarray  # C_V / (2 pi (1 - B_t / (2 R0))), Eq. 17 made non-dimensional
    force_scale: np.ndarray   # C_b R0^2
    p_abs0: np.ndarray        # P0 + Pa
    p_amb: np.ndarray
    p_carcass: np.ndarray

    @classmethod
    def build(cls, params, cv, wt, cb):
        R0 = np.array([p.outside_radius for p in params], dtype=float)
        Bt = np.array([p.bottoming_deflection for p in params], dtype=float)
        cv, wt, cb = (np.asarray(a, dtype=float) for a in (cv, wt, cb))
        return cls(
            R0=R0, inv_R0=1.0 / R0, rb=(R0 - Bt) / R0,
            area_scale=wt * R0,
            volume_scale=cv / (2.0 * np.pi * (1.0 - 0.5 * Bt / R0)),
            force_scale=cb * R0 ** 2,
            p_abs0=np.array([p.inflation_pressure + p.ambient_pressure for p in params]),
            p_amb=np.array([p.ambient_pressure for p in params]),
            p_carcass=np.array([p.carcass_pressure_shift for p in params]),
        )

    def take(self, index):
        return _Coefficients(*(getattr(self, f)[index] for f in self.__dataclass_fields__))


class PneumaticTireSet:
    """Many wheels' pneumatic tires evaluated in one call.

    Parameters
    ----------
    tires : sequence of PneumaticTire
        One per wheel (the same object may repeat).
    """

    model = "pneumatic"

    def __init__(self, tires, jit: bool = True):
        self.jit = jit
        self.tires = list(tires)
        c = [t.constants for t in self.tires]
        self.coefficients = _Coefficients.build(
            [t.params for t in self.tires], [k.volume_constant for k in c],
            [k.section_width for k in c], [k.bottoming_constant for k in c])
        self.outside_radius = self.coefficients.R0

    def __len__(self):
        return len(self.tires)

    def evaluate(self, profile_x, profile_z, axle_x, axle_z) -> TireLoads:
        """Loads of every wheel for axle positions in the Earth frame.

        Parameters
        ----------
        profile_x, profile_z : ndarray
            Profile vertices [m], x non-decreasing, padded so that every
            window lies inside (``Profile.padded_x``, ``padded_z``).
        axle_x, axle_z : ndarray, shape (n,)
            Axle positions [m].

        Returns
        -------
        TireLoads
        """
        xs = np.ascontiguousarray(axle_x, dtype=float)
        zs = np.ascontiguousarray(axle_z, dtype=float)
        if len(xs) != len(self.coefficients.R0):
            raise ValueError(f"{len(xs)} axle positions for {len(self.coefficients.R0)} tires")
        if kernels.ENABLED and self.jit:
            c = self.coefficients
            out = np.empty((kernels.N_ROWS, len(xs)))
            kernels.pneumatic_kernel(profile_x, profile_z, xs, zs, c.R0, c.rb, c.area_scale, c.volume_scale,
                                     c.force_scale, c.p_abs0, c.p_amb, c.p_carcass, MAX_LOST_VOLUME_FRACTION,
                                     GAMMA, out)
            return loads_from_rows(out)
        return pneumatic_kernel(self.coefficients, profile_x, profile_z, xs, zs)

    def flat(self, deflection) -> TireLoads:
        """Flat-surface loads at ``deflection``: one value per wheel, or any number for a set of one tire."""
        coeffs = self.coefficients
        if len(deflection) != len(coeffs.R0):
            if len(coeffs.R0) != 1:
                raise ValueError(f"{len(deflection)} deflections for {len(coeffs.R0)} tires")
            coeffs = coeffs.take(np.zeros(len(deflection), dtype=int))
        return _flat(coeffs, deflection)[0]



_FLAT_X = np.array([-1.0e4, 1.0e4])
_FLAT_Z = np.zeros(2)


def _flat(coeffs, deflection):
    """Flat-surface loads, and the effective pressure P_p + P_c, at ``deflection`` (one per row of coeffs)."""
    return _evaluate(coeffs, _FLAT_X, _FLAT_Z, np.zeros(len(deflection)), coeffs.R0 - deflection)


def pneumatic_kernel(coeffs, px, pz, xs, zs) -> TireLoads:
    """The model for n wheels: Eqs. 1-3, 11, 12, 17, 22, 26-29 (see module notes)."""
    return _evaluate(coeffs, px, pz, xs, zs)[0]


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
