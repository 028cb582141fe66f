"""Speed profiles: the nose gear's runway position x(t) and forward speed V(t), and the roll's loads.

The longitudinal motion is prescribed, decoupled from the vertical dynamics
(the vertical response does not change the speed): every profile is a table
of segments of constant acceleration, and the compiled right-hand side
evaluates x(t) and V(t) exactly on it (docs/aircraft-model.md, Eq. M1).
A takeoff or landing roll's acceleration also becomes loads (L1-L5): the
profile carries what those need (rolling resistance, aerodynamic drag, the
landing thrust, braked wheels and tire-runway friction).

- :class:`ConstantSpeed`: V constant (the scenario's ``speed:`` shorthand); no longitudinal loads.
- :class:`Accelerating`: from a start speed with a constant acceleration
  (a takeoff roll, a > 0, or a landing roll-out, a < 0) until an end speed
  (rotation speed, or a stop), then constant (a roll-out stops at 0).
- :func:`thrust_roll`: a takeoff roll from thrust, rolling resistance and
  aerodynamic drag, m dV/dt = T - mu (W - L(V)) - D(V) (M2), integrated once
  at load time (classical RK4, 2 ms steps) into the segment table.
- :func:`force_roll`: the same for any net force (a landing roll from a brake force, M3).

Scenario key ``motion:`` (docs/scenario-format.md, "Speed profiles"; keys in
:data:`MOTION`), read by :func:`motion_from_section`.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np

from ..aircraft import G0
from ..inputs.units import KNOT, LBF
from ..inputs.schema import REQUIRED, Key, Schema, register

#: Time step [s] of the thrust-roll table (M2 integrated with RK4; segments of constant acceleration).
THRUST_TABLE_STEP = 0.002

MOTION_TYPES = ("constant", "takeoff", "landing")


@dataclass(frozen=True)
class Motion:
    """Segments k of constant acceleration a[k] from time t[k], position x[k], speed v[k] (M1)."""

    t: np.ndarray
    x0: np.ndarray
    v0: np.ndarray
    a: np.ndarray
    end_time: float = float("inf")   # when the profile says the run ends (rotation), else inf
    kind: str = "constant"
    # what the roll's loads need (L1-L5); a constant-speed profile has none
    rolling_resistance: float = 0.0  # mu_r on every wheel
    drag_coefficient: float = 0.0    # C_D on the wing area
    thrust: float = 0.0              # [N] landing: the thrust during the roll (negative: reverse thrust)
    braked_wheels: tuple | None = None  # landing: names of the braked wheels (None: every wheel off the nose strut)
    friction: float = float("inf")   # tire-runway friction coefficient limiting each wheel's brake force

    def table(self):
        """(t, x, v, a) as contiguous float arrays for the compiled kernel."""
        return tuple(np.ascontiguousarray(q, dtype=float) for q in (self.t, self.x0, self.v0, self.a))

    def _seg(self, t):
        if isinstance(t, (float, int, np.floating, np.integer)):  # one time: no array round trip
            t = float(t)
            starts = self.__dict__.get("_starts")
            if starts is None:  # the segment starts as a list, once (the dataclass is frozen)
                starts = self.t.tolist()
                object.__setattr__(self, "_starts", starts)
            k = min(max(bisect.bisect_right(starts, t) - 1, 0), len(starts) - 1)
            return t, k, t - self.t[k]
        t = np.asarray(t, dtype=float)
        k = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 1)
        return t, k, t - self.t[k]

    def x(self, t):
        """Nose-gear runway x [m] at t [s]."""
        t, k, dt = self._seg(t)
        return self.x0[k] + self.v0[k] * dt + 0.5 * self.a[k] * dt * dt

    def speed(self, t):
        """Forward speed [m/s] at t [s]."""
        t, k, dt = self._seg(t)
        return self.v0[k] + self.a[k] * dt

    def max_speed(self, duration: float) -> float:
        """Largest speed over [0, duration] (speeds are piecewise linear: at a segment end)."""
        ts = np.concatenate([self.t[self.t <= duration], [duration]])
        return float(np.max(self.speed(ts)))


def ConstantSpeed(start_x: float, speed: float) -> Motion:  # noqa: N802 - a constructor
    """Constant speed from start_x."""
    return Motion(np.array([0.0]), np.array([float(start_x)]), np.array([float(speed)]), np.array([0.0]))


def Accelerating(start_x: float, start_speed: float, acceleration: float, end_speed: float | None = None,
                 stop_at_end: bool = False, kind: str = "takeoff", **roll) -> Motion:  # noqa: N802
    """Constant acceleration from start_speed to end_speed (then constant; ``stop_at_end`` ends the run there).

    ``roll`` holds the Motion's load fields (rolling resistance, drag, ...).
    """
    a = float(acceleration)
    v0 = float(start_speed)
    if end_speed is None or a == 0.0:
        return Motion(np.array([0.0]), np.array([float(start_x)]), np.array([v0]), np.array([a]), kind=kind, **roll)
    t1 = (float(end_speed) - v0) / a
    x1 = start_x + v0 * t1 + 0.5 * a * t1 * t1
    return Motion(np.array([0.0, t1]), np.array([float(start_x), x1]), np.array([v0, float(end_speed)]),
                  np.array([a, 0.0]), end_time=t1 if stop_at_end else float("inf"), kind=kind, **roll)


def force_roll(start_x: float, start_speed: float, end_speed: float, accel, stop_at_end: bool = True,
               duration: float = 600.0, kind: str = "takeoff", **roll) -> Motion:
    """A roll from a net force: dV/dt = accel(V), integrated with RK4 in THRUST_TABLE_STEP steps.

    Each step becomes a segment of constant acceleration that matches the
    step's speed change exactly; the last one ends at ``end_speed`` (the
    speed must move towards it).  ``roll`` holds the Motion's load fields.
    """
    rising = end_speed > start_speed
    sign = 1.0 if rising else -1.0
    if not sign * accel(start_speed) > 0.0:
        raise ValueError("the net force does not move the speed towards its end speed at the start")
    dt = THRUST_TABLE_STEP
    ts, xs, vs, accs = [0.0], [float(start_x)], [float(start_speed)], []
    v, x, t = float(start_speed), float(start_x), 0.0
    while sign * (end_speed - v) > 0.0 and t < duration:
        k1 = accel(v)
        k2 = accel(v + 0.5 * dt * k1)
        k3 = accel(v + 0.5 * dt * k2)
        k4 = accel(v + dt * k3)
        v_new = v + dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0
        a = (v_new - v) / dt
        h = dt
        if sign * (v_new - end_speed) > 0.0:  # the last segment ends at the end speed
            h = (end_speed - v) / a
            v_new = end_speed
        accs.append(a)
        x += v * h + 0.5 * a * h * h
        t += h
        v = v_new
        ts.append(t)
        xs.append(x)
        vs.append(v)
    accs.append(0.0)
    end = t if (stop_at_end and v == end_speed) else float("inf")
    return Motion(np.array(ts), np.array(xs), np.array(vs), np.array(accs), end_time=end, kind=kind, **roll)


def thrust_roll(start_x: float, start_speed: float, rotation_speed: float, mass: float, thrust: float,
                rolling_coefficient: float, drag_area: float, lift_area: float, air_density: float,
                weight: float, stop_at_rotation: bool = True, duration: float = 600.0,
                drag_coefficient: float = 0.0) -> Motion:
    """Takeoff roll from thrust (M2): m dV/dt = T - mu (W - q S C_L) - q (C_D S), q = rho V^2 / 2.

    ``drag_area`` is C_D S [m^2], ``lift_area`` C_L S [m^2].  Integrated with
    RK4 in THRUST_TABLE_STEP steps up to rotation speed (or ``duration``);
    each step becomes a segment of constant acceleration that matches the
    step's speed change exactly.
    """
    def accel(v):
        q = 0.5 * air_density * v * v
        return (thrust - rolling_coefficient * max(weight - q * lift_area, 0.0) - q * drag_area) / mass

    if not accel(start_speed) > 0.0:
        raise ValueError("the thrust does not overcome rolling resistance and drag at the start speed")
    if not accel(rotation_speed) > 0.0:
        raise ValueError("the thrust does not overcome rolling resistance and drag before rotation speed")
    return force_roll(start_x, start_speed, rotation_speed, accel, stop_at_rotation, duration, kind="takeoff",
                      rolling_resistance=rolling_coefficient, drag_coefficient=drag_coefficient)


def brake_roll(start_x: float, touchdown_speed: float, mass: float, brake_force: float, thrust: float,
               rolling_coefficient: float, drag_area: float, lift_area: float, air_density: float,
               weight: float, stop_at_end: bool = True, duration: float = 600.0, **roll) -> Motion:
    """Landing roll-out from a brake force (M3): m dV/dt = T - B - mu (W - q S C_L) - q C_D S, to a stop."""
    def accel(v):
        q = 0.5 * air_density * v * v
        return (thrust - brake_force - rolling_coefficient * max(weight - q * lift_area, 0.0) - q * drag_area) / mass

    if not accel(0.0) < 0.0:
        raise ValueError("the brake force, rolling resistance and drag do not overcome the thrust at low speed")
    return force_roll(start_x, touchdown_speed, 0.0, accel, stop_at_end, duration, kind="landing",
                      rolling_resistance=rolling_coefficient, thrust=thrust, **roll)


def _friction(mu):
    return None if mu <= 2.0 else f"{mu!r} is above 2 (dry concrete gives about 0.8, wet 0.4-0.5, ice 0.05-0.1)"


def _rolling(mu):
    return None if mu <= 0.2 else f"{mu!r} is above 0.2 (0.01-0.02 on concrete, 0.05-0.1 on grass)"


#: The keys of a scenario's ``motion:`` mapping (which apply to which ``type``: :data:`FOR_TYPE`).
MOTION = Schema("scenario.motion", (
    Key("type", "text", REQUIRED, "the kind of profile", choices=("constant", "takeoff", "landing")),
    Key("speed", "speed", None, "constant: the same as `speed:`", positive=True),
    Key("start_speed", "speed", None, "takeoff: speed at t = 0 (required)", positive=True),
    Key("rotation_speed", "speed", None, "takeoff: the roll accelerates up to it (required)", positive=True),
    Key("acceleration", "acceleration", None, "takeoff: constant acceleration (`'2 m/s^2'`, `'0.2 g0'`); or give "
        "`thrust`; the thrust that makes it acts at the thrust line (L2)", positive=True),
    Key("thrust", "force", None, "takeoff: total thrust, m dV/dt = T - μ (W - L) - D (M2), integrated once at "
        "load time; landing: thrust during the roll-out, negative for reverse thrust (default 0)"),
    Key("rolling_resistance", "number", 0.02, "takeoff and landing: μ_r, on every wheel's vertical load (L3)",
        nonnegative=True, check=_rolling),
    Key("drag_coefficient", "number", 0.0, "takeoff and landing: C_D on the wing area (D = q C_D S, at the CG)",
        nonnegative=True),
    Key("end", "text", None, "takeoff: `rotation` (default) or `duration`; landing: `stop` (default) or "
        "`duration`"),
    Key("touchdown_speed", "speed", None, "landing: speed at t = 0 (required)", positive=True),
    Key("deceleration", "acceleration", None, "landing: constant deceleration (positive); the brakes give what "
        "drag, rolling resistance and thrust do not (L2); or give `brake_force`", positive=True),
    Key("brake_force", "force", None, "landing: total brake force on the braked wheels; the deceleration follows "
        "(M3), integrated once at load time", positive=True),
    Key("braked_wheels", "list", None, "landing: names of the braked wheels; default every wheel off the nose "
        "strut"),
    Key("friction", "number", None, "landing: tire-runway friction coefficient μ: each braked wheel's brake force "
        "is at most μ times its vertical load (L3); the start must not need more; default no limit",
        positive=True, check=_friction),
), doc="A speed profile instead of `speed` (docs/aircraft-model.md M1-M3, L1-L5).")
register(MOTION)

#: Keys of MOTION that apply to each type (``type`` itself to all).
FOR_TYPE = {
    "constant": ("speed",),
    "takeoff": ("start_speed", "rotation_speed", "acceleration", "thrust", "rolling_resistance", "drag_coefficient",
                "end"),
    "landing": ("touchdown_speed", "deceleration", "brake_force", "thrust", "rolling_resistance", "drag_coefficient",
                "end", "braked_wheels", "friction"),
}


def motion_from_section(sec, start_x: float, aircraft_loader=None) -> Motion:
    """A Motion from a scenario's ``motion:`` mapping (a taxi_sim.inputs.yamlio Section); keys in :data:`MOTION`.

    Keys that do not apply to the ``type`` are refused.  A landing roll
    needs the aircraft (``aircraft_loader``) to check that the brakes are
    not asked to push forward (the deceleration below what drag and rolling
    resistance give alone) and for a ``brake_force`` roll.
    """
    v = MOTION.read(sec)
    kind = v["type"]
    for key in MOTION.names:
        if key != "type" and key in sec and key not in FOR_TYPE[kind]:
            raise sec.error(key, f"does not apply to a {kind} profile; its keys: {', '.join(FOR_TYPE[kind])}")
    if kind == "constant":
        if v["speed"] is None:
            raise sec.error(None, "missing key 'motion.speed' (a constant profile's speed)")
        return ConstantSpeed(start_x, v["speed"])
    roll = {"rolling_resistance": v["rolling_resistance"], "drag_coefficient": v["drag_coefficient"]}
    end = v["end"]
    if kind == "landing":
        if v["touchdown_speed"] is None:
            raise sec.error(None, "missing key 'motion.touchdown_speed'")
        if (v["deceleration"] is None) == (v["brake_force"] is None):
            raise sec.error("deceleration" if v["deceleration"] is not None else None,
                            "give one of 'deceleration' and 'brake_force'")
        if end not in (None, "stop", "duration"):
            raise sec.error("end", f"{end!r} does not end a landing roll; accepted: 'stop', 'duration'")
        wheels = v["braked_wheels"]
        if wheels is not None:
            if not wheels or not all(isinstance(w, str) for w in wheels):
                raise sec.error("braked_wheels", "expected a non-empty list of wheel names")
            wheels = tuple(wheels)
        roll.update(thrust=v["thrust"] or 0.0, braked_wheels=wheels,
                    friction=v["friction"] if v["friction"] is not None else float("inf"))
        ac = aircraft_loader() if aircraft_loader is not None else None
        stop = end != "duration"
        if v["brake_force"] is not None:
            if ac is None:
                raise ValueError("a landing roll from a brake force needs the aircraft")
            a = ac.aero
            try:
                return brake_roll(start_x, v["touchdown_speed"], ac.mass, v["brake_force"], roll["thrust"],
                                  roll["rolling_resistance"], roll["drag_coefficient"] * a.wing_area,
                                  a.lift_coefficient * a.wing_area, a.air_density, ac.mass * G0,
                                  stop_at_end=stop, drag_coefficient=roll["drag_coefficient"],
                                  braked_wheels=wheels, friction=roll["friction"])
            except ValueError as exc:
                raise sec.error("brake_force", str(exc)) from None
        if ac is not None:
            _check_brakes_pull_back(sec, ac, v["touchdown_speed"], v["deceleration"], roll)
        return Accelerating(start_x, v["touchdown_speed"], -v["deceleration"], 0.0, stop_at_end=stop,
                            kind="landing", **roll)
    for key in ("start_speed", "rotation_speed"):
        if v[key] is None:
            raise sec.error(None, f"missing key 'motion.{key}'")
    v0, vr = v["start_speed"], v["rotation_speed"]
    if not vr > v0:  # a takeoff accelerates to rotation: a rotation speed at or below the start contradicts it
        raise sec.error("rotation_speed", f"{vr / KNOT:.1f} kn is not above the start_speed {v0 / KNOT:.1f} kn; "
                                          "accepted: a rotation speed above the start speed")
    if end not in (None, "rotation", "duration"):
        raise sec.error("end", f"{end!r} does not end a takeoff roll; accepted: 'rotation', 'duration'")
    stop = end != "duration"
    if v["acceleration"] is not None:
        if v["thrust"] is not None:
            raise sec.error("thrust", "give one of 'acceleration' and 'thrust'")
        return Accelerating(start_x, v["start_speed"], v["acceleration"], v["rotation_speed"], stop_at_end=stop,
                            **roll)
    if v["thrust"] is None:
        raise sec.error(None, "a takeoff profile needs 'acceleration' or 'thrust'")
    if not v["thrust"] > 0:
        raise sec.error("thrust", f"a takeoff thrust must be greater than zero, got {sec.data['thrust']!r}")
    if aircraft_loader is None:
        raise ValueError("a thrust takeoff roll needs the aircraft")
    ac = aircraft_loader()
    a = ac.aero
    mu, drag_area, lift_area = roll["rolling_resistance"], roll["drag_coefficient"] * a.wing_area, \
        a.lift_coefficient * a.wing_area
    need = max(_resistance(u, mu, ac.mass * G0, drag_area, lift_area, a.air_density) for u in (v0, vr))
    if not v["thrust"] > need:
        raise sec.error("thrust", f"{v['thrust'] / LBF:,.0f} lbf ({v['thrust']:,.0f} N) does not overcome rolling "
                                  f"resistance and drag between the start and rotation speeds, which need "
                                  f"{need / LBF:,.0f} lbf: the aircraft would not reach rotation; accepted: a thrust "
                                  f"above {need / LBF:,.0f} lbf")
    try:
        return thrust_roll(start_x, v["start_speed"], v["rotation_speed"], ac.mass, v["thrust"],
                           roll["rolling_resistance"], roll["drag_coefficient"] * a.wing_area,
                           a.lift_coefficient * a.wing_area, a.air_density, ac.mass * G0, stop_at_rotation=stop,
                           drag_coefficient=roll["drag_coefficient"])
    except ValueError as exc:
        raise sec.error("thrust", str(exc)) from None


def _resistance(v, mu, weight, drag_area, lift_area, rho):
    """Rolling resistance and drag [N] at speed v (M2's right-hand side without thrust)."""
    q = 0.5 * rho * v * v
    return mu * max(weight - q * lift_area, 0.0) + q * drag_area


def _check_brakes_pull_back(sec, ac, v0, dec, roll) -> None:
    """Refuse a deceleration the brakes would have to push forward for (L2: B >= 0 over the roll).

    B(V) = T - q C_D S - mu_r (W - q C_L S) + m dec is linear in q: its least
    value over 0 < V <= v0 is at V -> 0 or at V = v0.
    """
    a = ac.aero
    w = ac.mass * G0
    for v in (0.0, v0):
        q = 0.5 * a.air_density * v * v
        brake = roll["thrust"] - q * roll["drag_coefficient"] * a.wing_area \
            - roll["rolling_resistance"] * max(w - q * a.lift_coefficient * a.wing_area, 0.0) + ac.mass * dec
        if brake < 0.0:
            least = (-roll["thrust"] + q * roll["drag_coefficient"] * a.wing_area
                     + roll["rolling_resistance"] * max(w - q * a.lift_coefficient * a.wing_area, 0.0)) / ac.mass
            raise sec.error("deceleration", f"at {v:.1f} m/s drag, rolling resistance and thrust alone decelerate the "
                            f"aircraft by {least:.3g} m/s^2, more than the {dec:.3g} m/s^2 asked (the brakes would "
                            f"push forward); accepted: at least {least:.3g} m/s^2, or less drag or more thrust")
