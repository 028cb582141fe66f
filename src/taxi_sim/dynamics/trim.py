"""Static equilibrium at the start position and speed (taxi lift included).

Trim solves the compiled forces the run integrates (:mod:`taxi_sim.kernels.airframe`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..aircraft import G0
from .compiled import evaluate, pack
from ..errors import SimulationError
from ..kernels import airframe as kf
from ..kernels import plain
from ..kernels import strut as strut_law
from ..kernels.tire import DEFLECTION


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


def trim(model, t: float = 0.0, friction_limit: bool = True) -> Trim:
    """Find positions where every acceleration is zero, with zero velocities.

    ``friction_limit`` False lifts the brakes' tire-runway friction limit
    (L3), to find what the start needs.  Starts from the parked (rigged)
    position raised or lowered by the ground
    under the gear, then solves the n equilibrium equations with Newton's
    method (:func:`_newton`).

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
    # static equilibrium without stiction: a sticking strut would hold any stroke within its breakout (S5)
    P = P._replace(gear=P.gear._replace(stiction=False))
    if not friction_limit:  # the brakes' friction unlimited (L3): what the start needs, for the check
        P = P._replace(roll=P.roll._replace(friction=np.inf))
    def residuals(X):  # the scaled accelerations at positions X (k, n), zero velocities: one compiled call
        states = np.zeros((len(X), 2 * n))
        states[:, :n] = X
        return evaluate(P, np.full(len(X), float(t)), states)[0] / scale

    x = _newton(residuals, guess)
    state = np.zeros((1, 2 * n))
    state[0, :n] = x
    acc, w, s = evaluate(P, np.array([t], dtype=float), state)
    acc, w, s = acc[0], w[0], s[0]
    res = float(np.abs(acc).max())
    if not np.all(np.isfinite(x)) or res > 1e-6:
        raise SimulationError(f"no static equilibrium found at the start position (largest residual "
                              f"acceleration {res:.3g}); the aircraft cannot stand there", time=t, component="trim")
    area = model.SP[strut_law.AREA]
    nose = model.strut_names.index(model.aircraft.nose_strut.name)
    tire_v = w[0].copy()
    nose_load = tire_v[model.wheel_strut == nose].sum()
    lift = float(plain(kf.aero_loads)(P.air, float(model.motion.speed(t)))[0])
    return Trim(position=x, residual=res, strut_force=s[kf.R_FORCE].copy(), stroke=s[kf.R_STROKE].copy(),
                air_pressure=s[kf.R_AIR] / area, tire_vertical=tire_v, tire_deflection=w[DEFLECTION].copy(),
                lift=lift, nose_share=float(nose_load / tire_v.sum()), pitch=float(x[1]), roll=float(x[2]),
                cg_height=float(x[0]))


#: Newton iterations of the trim at most, and the relative step below which it has converged.
TRIM_ITERATIONS, TRIM_XTOL = 60, 1e-13


def _newton(residuals, x0):
    """A root near x0: Newton's method, forward-difference Jacobian, step halving.

    ``residuals(X)`` gives the residual at each row of X (k, n); the
    Jacobian's n displaced points go in one call.  Returns the last iterate
    (the caller checks the residual).
    """
    x = np.array(x0, dtype=float)
    r = residuals(x[None])[0]
    norm = float(np.abs(r).max())
    n = x.size
    for _ in range(TRIM_ITERATIONS):
        if not np.isfinite(norm) or norm == 0.0:
            break
        dx = 1.5e-8 * np.maximum(np.abs(x), 1e-3)
        X = np.tile(x, (n, 1))
        X[np.arange(n), np.arange(n)] += dx
        J = ((residuals(X) - r) / dx[:, None]).T  # column j: the displacement of x_j
        try:
            step = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            step = np.linalg.lstsq(J, -r, rcond=None)[0]
        lam = 1.0
        while True:  # halve the step until the residual falls (or the step is negligible)
            xn = x + lam * step
            rn = residuals(xn[None])[0]
            nn = float(np.abs(rn).max())
            if nn < norm or lam < 1e-4:
                break
            lam *= 0.5
        converged = np.all(np.abs(xn - x) <= TRIM_XTOL * np.maximum(np.abs(xn), 1e-3))
        x, r, norm = xn, rn, nn
        if converged:
            break
    return x


def _ground_under_struts(model, t):
    """Mean runway elevation under each strut's wheels at time t [m]."""
    xw = model.nose_x(t) + model.wheel_offset_x
    z = np.array([model.runway.profile_for(y).elevation(x) for x, y in zip(xw, model.wheel_y)])
    return np.array([z[model.wheel_strut == i].mean() for i in range(model.n_struts)])


def brake_friction_needed(model, tr: Trim, t: float = 0.0) -> float:
    """The tire-runway friction the brakes need at the trimmed state: total brake force / braked wheel loads (L3).

    0 when the roll does not brake.
    """
    P = pack(model)
    L = P.roll
    if L.kind != kf.LONG_BRAKES:
        return 0.0
    speed = float(model.motion.speed(t))
    qbar = P.air.half_rho * speed ** 2
    accel = float(P.motion.a[kf.segment(P.motion, t)])
    _, brake = kf.roll_forces(L, accel, speed, qbar, qbar * P.air.wing_area * P.air.cl,
                              float(np.maximum(tr.tire_vertical, 0.0).sum()))
    braked = float(tr.tire_vertical[model.braked > 0].sum())
    return abs(brake) / braked if braked > 0 else float("inf")
