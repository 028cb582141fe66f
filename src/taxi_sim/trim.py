"""Static equilibrium at the start position and speed (taxi lift included).

Trim solves the compiled forces the run integrates (:mod:`taxi_sim.kernels.airframe`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import root

from .aircraft import G0
from .compiled import evaluate, pack
from .errors import SimulationError
from .kernels import airframe as kf
from .kernels import strut as strut_law
from .kernels.tire import DEFLECTION


@dataclass
class Trim:
    """The trimmed state and what holds it up.

    Attributes
    ----------
    position : ndarray, shape (n,)
        Trimmed positions (velocities are zero).
    residual : float
        Largest |acceleration| left [m/s^2 or rad/s^2].
    strut_force, stroke, air_pressure : ndarray
        Per strut [N], [m], [Pa].
    tire_vertical, tire_deflection : ndarray
        Per wheel [N], [m].
    lift : float [N]
    nose_share : float
        Fraction of (weight - lift) on the nose strut's tires.
    """

    position: np.ndarray
    residual: float
    strut_force: np.ndarray
    stroke: np.ndarray
    air_pressure: np.ndarray
    tire_vertical: np.ndarray
    tire_deflection: np.ndarray
    lift: float
    nose_share: float
    pitch: float
    roll: float
    cg_height: float

    def as_dict(self, model) -> dict:
        """Plain floats by name (for metadata and summaries)."""
        return {
            "residual": float(self.residual),
            "cg_height_m": float(self.cg_height),
            "pitch_rad": float(self.pitch),
            "roll_rad": float(self.roll),
            "lift_N": float(self.lift),
            "nose_share": float(self.nose_share),
            "struts": {n: {"force_N": float(f), "stroke_m": float(s), "air_pressure_Pa": float(p)}
                       for n, f, s, p in zip(model.strut_names, self.strut_force, self.stroke, self.air_pressure)},
            "wheels": {n: {"vertical_load_N": float(f), "deflection_m": float(d)}
                       for n, f, d in zip(model.wheel_names, self.tire_vertical, self.tire_deflection)},
        }


def trim(model, t: float = 0.0) -> Trim:
    """Find positions where every acceleration is zero, with zero velocities.

    Starts from the parked (rigged) position raised or lowered by the ground
    under the gear, then solves the n equilibrium equations with Powell's
    hybrid method.

    Raises
    ------
    SimulationError
        If no equilibrium is found (the aircraft cannot stand there).
    """
    n = model.n
    ground = _ground_under_struts(model, t)
    guess = model.parked_position.copy()
    guess[model.n_air:] += ground
    guess[0] += ground.mean()
    scale = np.concatenate([[G0, 1.0, 1.0], np.ones(model.n_modes), np.full(model.n_struts, G0)])
    P = pack(model)
    tt = np.array([t])
    state = np.zeros((1, 2 * n))

    def residual(p):
        state[0, :n] = p
        return evaluate(P, tt, state)[0][0] / scale

    sol = root(residual, guess, method="hybr", options={"xtol": 1e-13, "maxfev": 2000})
    state[0, :n] = sol.x
    acc, w, s = evaluate(P, tt, state)
    acc, w, s = acc[0], w[0], s[0]
    res = float(np.abs(acc).max())
    if not np.all(np.isfinite(sol.x)) or res > 1e-6:
        raise SimulationError(f"no static equilibrium found at the start position (largest residual "
                              f"acceleration {res:.3g}); the aircraft cannot stand there", time=t, component="trim")
    area = model.SP[strut_law.AREA]
    nose = model.strut_names.index(model.aircraft.nose_strut.name)
    tire_v = w[0].copy()
    nose_load = tire_v[model.wheel_strut == nose].sum()
    lift = float(kf.aero_loads(P.air, float(model.motion.speed(t)))[0])
    return Trim(position=sol.x, residual=res, strut_force=s[kf.R_FORCE].copy(), stroke=s[kf.R_STROKE].copy(),
                air_pressure=s[kf.R_AIR] / area, tire_vertical=tire_v, tire_deflection=w[DEFLECTION].copy(),
                lift=lift, nose_share=float(nose_load / tire_v.sum()), pitch=float(sol.x[1]), roll=float(sol.x[2]),
                cg_height=float(sol.x[0]))


def _ground_under_struts(model, t):
    """Mean runway elevation under each strut's wheels at time t [m]."""
    xw = model.nose_x(t) + model.wheel_offset_x
    z = np.array([model.runway.profile_for(y).elevation(x) for x, y in zip(xw, model.wheel_y)])
    return np.array([z[model.wheel_strut == i].mean() for i in range(model.n_struts)])
