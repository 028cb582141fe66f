"""The pneumatic (enveloping) tire model of the paper: calibration and many-wheel calls.

The model itself is the compiled kernel :func:`taxi_sim.kernels.tire.pneumatic_one`;
this module holds the per-tire constants (W_t and C_b calibrated so the
flat-surface load is L_t at B_t and L_b at B_b) and the wheel sets that call
the kernel.  For each wheel the profile elements inside the window
[x_s - R0, x_s + R0] are found by bisection; each element clipped to the
tire circle R = R0 is a section (Fig. 2), and clipped to R = R_b a bottomed
section (Fig. 11).

Per section the integrands of Eq. 11 (1 - R^4/R0^4, degree 4 in u) and
Eq. 17 (v Omega, degree 5) are polynomials, integrated exactly by their
moments (the 3-point Gauss-Legendre rule gives the same): the same closed
forms, written along the element's own parameter t in [0, 1] instead of
expanded in u.
That form needs no slope m, so a vertical face (m -> infinity) is the exact
limit (A_v = 0, V' = 0, A_u = W_t * integral over v), and steep elements do
not lose digits to cancellation as the expanded Eq. 11 does.  Eq. 28 is used
as printed, with its misprint corrected (see :mod:`.closed_forms`).

All lengths inside the kernel are made non-dimensional by R0.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .closed_forms import volume_constant
from ..kernels import tire as kernels
from .loads import TireLoads, loads_from_rows

if TYPE_CHECKING:  # annotations only: the loader (params) uses this model, not the reverse
    from .params import TireParameters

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

    def __init__(self, tires):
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
            Profile vertices [m], x non-decreasing; level ground beyond the
            first and last vertex (see :func:`taxi_sim.kernels.tire.level_ends`).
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
        return _kernel(self.coefficients, profile_x, profile_z, xs, zs)[0]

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
    return _kernel(coeffs, _FLAT_X, _FLAT_Z, np.zeros(len(deflection)), coeffs.R0 - np.asarray(deflection, float))


def _read_only(a):
    """A read-only view of the array ``a`` (no copy)."""
    v = a.view()
    v.flags.writeable = False
    return v


def _kernel(c, px, pz, xs, zs):
    """The compiled model for n wheels (Eqs. 1-3, 11, 12, 17, 22, 26-29): loads and P_p + P_c (Eq. 22)."""
    xs = np.ascontiguousarray(xs, dtype=float)
    px, pz = kernels.level_ends(px, pz, (xs.min(initial=0.0), xs.max(initial=0.0)))
    zs = np.ascontiguousarray(zs, dtype=float)
    out = np.empty((kernels.N_ROWS, len(xs)))
    # read-only views, whatever the caller's arrays (a profile's padded arrays are read-only, a
    # broadcast axle height too): one compiled signature to load, not one per mix of flags
    px, pz, xs, zs = (_read_only(a) for a in (px, pz, xs, zs))
    kernels.pneumatic_kernel(px, pz, xs, zs, c.R0, c.rb, c.area_scale, c.volume_scale, c.force_scale, c.p_abs0,
                             c.p_amb, c.p_carcass, MAX_LOST_VOLUME_FRACTION, GAMMA, out)
    return loads_from_rows(out), out[kernels.PRESSURE] + c.p_carcass
