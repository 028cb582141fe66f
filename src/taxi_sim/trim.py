"""Static equilibrium at the start position (taxi lift included)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import root

from .aircraft import G0
from .errors import SimulationError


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
    zero = np.zeros((1, n))
    scale = np.concatenate([[G0, 1.0, 1.0], np.ones(model.n_modes), np.full(model.n_struts, G0)])
    tt = np.array([t])

    def residual(p):
        return model.evaluate(tt, p[None, :], zero, count=False)[0] / scale

    sol = root(residual, guess, method="hybr", options={"xtol": 1e-13, "maxfev": 2000})
    acc, parts = model.evaluate(tt, sol.x[None, :], zero, details=True, count=False)
    res = float(np.abs(acc).max())
    if not np.all(np.isfinite(sol.x)) or res > 1e-6:
        raise SimulationError(f"no static equilibrium found at the start position (largest residual "
                              f"acceleration {res:.3g}); the aircraft cannot stand there", time=t, component="trim")
    stroke = parts["stroke"][0]
    area = model.strut.piston_area
    nose = model.strut_names.index(model.aircraft.nose_strut.name)
    tire_v = parts["tire_vertical"][0]
    nose_load = tire_v[model.wheel_strut == nose].sum()
    return Trim(position=sol.x, residual=res, strut_force=parts["strut_force"][0], stroke=stroke,
                air_pressure=parts["air_force"][0] / area, tire_vertical=tire_v,
                tire_deflection=np.asarray(parts["tire"].deflection).reshape(1, -1)[0], lift=model.lift,
                nose_share=float(nose_load / tire_v.sum()), pitch=float(sol.x[1]), roll=float(sol.x[2]),
                cg_height=float(sol.x[0]))


def _ground_under_struts(model, t):
    """Mean runway elevation under each strut's wheels at time t [m]."""
    xw = model.nose_x(t) + model.wheel_offset_x
    z = np.array([model.runway.profile_for(y).elevation(x) for x, y in zip(xw, model.wheel_y)])
    return np.array([z[model.wheel_strut == i].mean() for i in range(model.n_struts)])
