"""Oleo-pneumatic strut forces, vectorized across struts (pure SI, no I/O)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Stroke-rate scale [m/s] over which seal friction builds up (tanh smoothing of Coulomb friction).
FRICTION_VELOCITY = 0.05

#: Damping ratio of the top-out and bottoming stops, on the unsprung mass.
STOP_DAMPING_RATIO = 0.3


@dataclass(frozen=True)
class StrutArrays:
    """Per-strut oleo constants as arrays of shape (n_struts,)."""

    stroke: np.ndarray
    piston_area: np.ndarray
    air_volume: np.ndarray
    p0_abs: np.ndarray
    p_atm: np.ndarray
    exponent: np.ndarray
    max_air_stroke: np.ndarray      # the air law is held beyond this stroke
    k_compression: np.ndarray       # rho A_h^3 / (2 (C_d A_n)^2)
    k_rebound: np.ndarray
    seal_friction: np.ndarray
    stop_stiffness: np.ndarray
    stop_damping: np.ndarray

    @classmethod
    def build(cls, struts, static_force):
        """Constants of ``struts`` (aircraft.Strut); ``static_force`` sets default stop stiffness."""
        o = [s.oleo for s in struts]
        arr = lambda f: np.array([f(x) for x in o], dtype=float)  # noqa: E731
        stroke = arr(lambda x: x.stroke)
        area = arr(lambda x: x.piston_area)
        vol = arr(lambda x: x.air_volume_extended)

        def kd(x, orifice):
            return x.oil_density * x.hydraulic_area ** 3 / (2.0 * (x.discharge_coefficient * orifice) ** 2)

        k_c = arr(lambda x: kd(x, x.orifice_area))
        k_r = arr(lambda x: kd(x, x.rebound_orifice_area or x.orifice_area))
        default_k = 50.0 * np.maximum(static_force, 1.0) / stroke
        k_stop = np.array([x.stop_stiffness if x.stop_stiffness else k for x, k in zip(o, default_k)])
        mu = np.array([s.unsprung_mass for s in struts])
        return cls(stroke=stroke, piston_area=area, air_volume=vol,
                   p0_abs=arr(lambda x: x.air_pressure_extended + x.atmospheric_pressure),
                   p_atm=arr(lambda x: x.atmospheric_pressure), exponent=arr(lambda x: x.polytropic_exponent),
                   max_air_stroke=0.98 * vol / area, k_compression=k_c, k_rebound=k_r,
                   seal_friction=arr(lambda x: x.seal_friction), stop_stiffness=k_stop,
                   stop_damping=2.0 * STOP_DAMPING_RATIO * np.sqrt(k_stop * mu))


def strut_forces(c: StrutArrays, s, s_dot, damping: bool = True):
    """Strut force (compression positive: pushes the airframe up and the axle down).

    Parameters
    ----------
    c : StrutArrays
    s, s_dot : ndarray, shape (..., n_struts)
        Stroke [m] and stroke rate [m/s].
    damping : bool
        False turns off the orifice, friction and stop damping (energy tests).

    Returns
    -------
    total, air, hydraulic, friction, stop : ndarray
        Forces [N].
    """
    s_air = np.minimum(s, c.max_air_stroke)
    air = c.piston_area * (c.p0_abs * (c.air_volume / (c.air_volume - c.piston_area * s_air)) ** c.exponent
                           - c.p_atm)
    over = s - c.stroke
    stop = np.where(s < 0.0, c.stop_stiffness * s, 0.0) + np.where(over > 0.0, c.stop_stiffness * over, 0.0)
    if damping:
        k = np.where(s_dot >= 0.0, c.k_compression, c.k_rebound)
        hydraulic = k * s_dot * np.abs(s_dot)
        friction = c.seal_friction * np.tanh(s_dot / FRICTION_VELOCITY)
        engaged = (s < 0.0) | (over > 0.0)
        stop = stop + np.where(engaged, c.stop_damping * s_dot, 0.0)
    else:
        hydraulic = np.zeros_like(air)
        friction = hydraulic
    return air + hydraulic + friction + stop, air, hydraulic, friction, stop
