"""The whole aircraft: state layout, rigging and the packed constants (pure SI).

Freedoms (n = 3 + n_modes + n_struts): airframe CG height Z [m, above the
runway datum], pitch theta [rad, nose up +], roll phi [rad, left wing up +],
modal coordinates q_k, and each strut's axle height z_u [m] (docs/aircraft-model.md,
Eq. A1).  The state is ``y = [positions, velocities]`` (2 n values: 28 for
the default aircraft).

Small angles: a point at (dx, dy) from the CG moves vertically by
Z + dx theta + dy phi + sum_k phi_k q_k (A2).  Strut stroke (compression +) is
s = e - (Z_attach - z_u), with the rigging length e fixed so the parked
aircraft sits level at its CG height (see :meth:`AircraftModel.rig`).  The
equations of motion are the compiled kernels of :mod:`taxi_sim.kernels`
(the only implementation); this module sets up what they read.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..aircraft import G0, Aircraft, parked_strut_loads
from ..errors import InputError
from ..numerics.roots import bracketed_root
from ..kernels import PLAIN_SIZE, plain
from ..kernels import strut as strut_law
from ..kernels.tireprofile import douglas_peucker
from ..tire import make_tire_set


@dataclass
class Counters:
    """Work counts of calls made through :meth:`AircraftModel.rhs` (tests, scipy's solvers)."""

    rhs_evaluations: int = 0
    tire_calls: int = 0        # counted inside the compiled kernel, one per wheel call
    output_evaluations: int = 0


class StrutLimits:
    """Per-strut constants read outside the kernels: full stroke and piston area, shape (n_struts,)."""

    def __init__(self, SP):
        self.stroke = SP[strut_law.STROKE].copy()
        self.piston_area = SP[strut_law.AREA].copy()


class AircraftModel:
    """An aircraft on a runway at a constant forward speed.

    Parameters
    ----------
    aircraft : Aircraft
    runway : taxi_sim.runway.Runway
    tire_model : {'pneumatic', 'spring'}
    speed : float
        Forward speed [m/s] at t = 0 (constant unless ``motion`` says otherwise).
    start_x : float
        Runway x of the nose-gear axle at t = 0 [m].
    motion : taxi_sim.dynamics.motion.Motion, optional
        Nose-gear x(t) and V(t); default constant speed ``speed`` from ``start_x``.
    damping : bool
        False turns off oleo, friction, stop and modal damping (energy tests).
    aero : bool
        False turns off taxi lift, pitching moment and pitch damping.
    stiction : bool
        False replaces the stick-slip seal friction (S5) by the smoothed law of S3.
    """

    G0 = G0

    def __init__(self, aircraft: Aircraft, runway, tire_model: str, speed: float, start_x: float,
                 damping: bool = True, aero: bool = True, motion=None, stiction: bool = True):
        if tire_model not in ("pneumatic", "spring"):
            raise InputError(f"tire model must be 'pneumatic' or 'spring', got {tire_model!r}")
        self.aircraft, self.runway, self.tire_model = aircraft, runway, tire_model
        from .motion import ConstantSpeed

        self.motion = motion if motion is not None else ConstantSpeed(float(start_x), float(speed))
        self.speed, self.start_x = float(self.motion.speed(0.0)), float(self.motion.x(0.0))
        self.damping, self.aero_on, self.stiction = damping, aero, bool(stiction)
        self.counters = Counters()
        ac = aircraft
        self.strut_names = [s.name for s in ac.struts]
        self.wheel_names = [w.name for w in ac.wheels]
        self.mode_names = [m.name for m in ac.modes]
        self.station_names = list(ac.stations)
        ns, nm = len(ac.struts), len(ac.modes)
        self.n_struts, self.n_modes, self.n_wheels = ns, nm, len(ac.wheels)
        self.n_air = 3 + nm
        self.n = self.n_air + ns

        def shape_row(dx, dy, shapes):
            return np.concatenate([[1.0, dx, dy], shapes])

        # Vertical displacement of attachments and stations per airframe coordinate.
        self.T = np.array([shape_row(s.x - ac.cg_x, s.y - ac.cg_y,
                                     [m.strut_shape.get(s.name, 0.0) for m in ac.modes]) for s in ac.struts])
        self.S = np.array([shape_row(x - ac.cg_x, y - ac.cg_y,
                                     [m.station_shape.get(name, 0.0) for m in ac.modes])
                           for name, (x, y) in ac.stations.items()]).reshape(len(ac.stations), self.n_air)
        self.unsprung_mass = np.array([s.unsprung_mass for s in ac.struts])
        # The gross weight includes the unsprung masses; the airframe carries the rest.
        self.sprung_mass = ac.mass - self.unsprung_mass.sum()
        if not self.sprung_mass > 0:
            raise InputError("the unsprung weights of the struts add up to more than the gross weight",
                             file=ac.path or None, key="struts")
        self.mass_air = np.concatenate([[self.sprung_mass, ac.pitch_inertia, ac.roll_inertia],
                                        [m.generalized_mass for m in ac.modes]])
        self.omega = np.array([2 * np.pi * m.frequency for m in ac.modes])
        self.zeta = np.array([m.damping_ratio for m in ac.modes]) if damping else np.zeros(nm)

        # Wheels.
        self.wheel_strut = np.array([ac.strut_index(w.strut) for w in ac.wheels])
        nose = ac.nose_strut
        self.nose_strut_x = nose.x
        self.wheel_offset_x = np.array([ac.struts[i].x - nose.x for i in self.wheel_strut])
        self.wheel_y = np.array([ac.struts[i].y + w.y_offset for i, w in zip(self.wheel_strut, ac.wheels)])
        self.tires = make_tire_set(tire_model, [w.tire for w in ac.wheels])
        self.outside_radius = np.array([w.tire.outside_radius for w in ac.wheels])
        self._profile_cache = {}
        self.wheels_per_strut = np.bincount(self.wheel_strut, minlength=ns)
        self.wheel_to_strut = np.zeros((self.n_wheels, ns))
        self.wheel_to_strut[np.arange(self.n_wheels), self.wheel_strut] = 1.0

        self.braked = self._braked_wheels()
        self.rig()
        # Aerodynamics at the start speed (A6, A7; the run follows V(t)).
        self.lift, self.aero_moment, self.pitch_damping = self.aero_loads(self.speed)

    # ------------------------------------------------------------------
    def profile_arrays_for(self, profile):
        """The vertices of ``profile`` as the kernels use them: simplified (see :func:`simplified`)."""
        key = id(profile)
        if key not in self._profile_cache:
            x = getattr(profile, "padded_x", profile.x)
            z = getattr(profile, "padded_z", profile.z)
            self._profile_cache[key] = (profile, simplified(x, z))
        return self._profile_cache[key][1]

    def profiles(self):
        """The distinct profiles under the wheels, in wheel order."""
        seen = {}
        for y in self.wheel_y:
            p = self.runway.profile_for(float(y))
            seen.setdefault(id(p), p)
        return list(seen.values())

    def aero_loads(self, speed: float):
        """Taxi lift [N], pitching moment [N m], pitch-damping coefficient at ``speed`` (the kernel's A6, A7)."""
        from .compiled import pack_airframe
        from ..kernels.airframe import aero_loads

        return tuple(float(v) for v in plain(aero_loads)(pack_airframe(self), float(speed)))

    def _braked_wheels(self) -> np.ndarray:
        """1.0 for each braked wheel of a landing roll (default: every wheel off the nose strut), else 0."""
        names = getattr(self.motion, "braked_wheels", None)
        nose = self.aircraft.nose_strut.name
        if names is None:
            return np.array([0.0 if w.strut == nose else 1.0 for w in self.aircraft.wheels])
        unknown = [n for n in names if n not in self.wheel_names]
        if unknown:
            raise InputError(f"braked wheel {unknown[0]!r} is not a wheel of the aircraft; accepted: "
                             f"{', '.join(self.wheel_names)}", key="motion.braked_wheels")
        return np.array([1.0 if w in names else 0.0 for w in self.wheel_names])

    def roll_constants(self) -> dict:
        """The constants of the roll's longitudinal loads (the kernel's Longitudinal, L1-L5), SI."""
        from ..kernels.airframe import LONG_BRAKES, LONG_NONE, LONG_THRUST

        m = self.motion
        kind = {"takeoff": LONG_THRUST, "landing": LONG_BRAKES}.get(getattr(m, "kind", "constant"), LONG_NONE)
        ac = self.aircraft
        a = ac.aero
        h_t = a.thrust_line_height if a.thrust_line_height is not None else ac.cg_height
        return dict(kind=kind, mass=float(ac.mass), weight=float(ac.mass * G0),
                    rolling=float(getattr(m, "rolling_resistance", 0.0)),
                    drag_area=float(getattr(m, "drag_coefficient", 0.0) * a.wing_area) if self.aero_on else 0.0,
                    thrust=float(getattr(m, "thrust", 0.0)), thrust_arm=float(h_t - ac.cg_height),
                    friction=float(getattr(m, "friction", np.inf)), braked=self.braked.astype(float).copy())

    def static_strut_loads(self) -> np.ndarray:
        """Parked strut loads [N] (no lift): :func:`taxi_sim.aircraft.parked_strut_loads`."""
        return parked_strut_loads(self.aircraft)

    def rig(self):
        """Rigging lengths e and parked loads F0, so that parked the aircraft sits level at cg_height."""
        ac = self.aircraft
        f0 = self.static_strut_loads()
        if np.any(f0 <= 0):
            bad = self.strut_names[int(np.argmin(f0))]
            raise InputError(f"strut {bad!r} would carry no load parked (CG outside the gear footprint?)",
                             file=ac.path or None, key="struts")
        self.SP, self.PIN = strut_law.pack_struts(ac.struts, f0)
        self.strut = StrutLimits(self.SP)
        stroke0 = np.empty(self.n_struts)
        for i, st in enumerate(ac.struts):
            preload = float(plain(strut_law.air_force)(i, 0.0, self.SP))
            if f0[i] <= preload:
                raise InputError(
                    f"strut {st.name!r}: the parked load {f0[i]:.0f} N is below the top-out preload "
                    f"{preload:.0f} N (piston_area x air_pressure_extended), so the strut would sit on its stop",
                    file=ac.path or None, key=f"struts.{st.name}.air_pressure_extended")
            stroke0[i] = st.oleo.stroke_at_air_force(f0[i])
            if not stroke0[i] < st.oleo.stroke:
                raise InputError(f"strut {st.name!r}: the parked load {f0[i]:.0f} N needs a stroke of "
                                 f"{stroke0[i]:.3f} m, beyond the full stroke {st.oleo.stroke:.3f} m",
                                 file=ac.path or None, key=f"struts.{st.name}.stroke")
        tire_load = (f0[self.wheel_strut] + self.unsprung_mass[self.wheel_strut] * G0) \
            / self.wheels_per_strut[self.wheel_strut]
        solved = {}  # wheels with the same tire and load (a strut's pair, the two sides) share one root
        for i in range(self.n_wheels):
            key = (id(self.tires.tires[i]), float(tire_load[i]))
            if key not in solved:
                solved[key] = self._static_deflection(i, tire_load[i])
        deflection = np.array([solved[(id(self.tires.tires[i]), float(tire_load[i]))] for i in range(self.n_wheels)])
        axle = self.outside_radius - deflection
        zu0 = np.array([axle[self.wheel_strut == i].mean() for i in range(self.n_struts)])
        self.static_force = f0
        self.parked_stroke = stroke0
        self.parked_tire_deflection = deflection
        self.rigging = stroke0 + ac.cg_height - zu0
        self.parked_position = np.concatenate([[ac.cg_height, 0.0, 0.0], np.zeros(self.n_modes), zu0])
        self.modal_static_force = self.T[:, 3:].T @ f0

    def _parked_stroke(self, i: int, force: float) -> float:
        """The stroke at which strut i's air spring (the kernel's S1) carries ``force``."""
        top = float(self.SP[strut_law.MAX_AIR, i])
        air_force = plain(strut_law.air_force)
        f = lambda s: air_force(i, s, self.SP) - force  # noqa: E731
        if f(top) < 0:
            return top * 1.0001 + 1.0
        return bracketed_root(f, 0.0, top, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)

    def _static_deflection(self, wheel: int, load: float) -> float:
        tire = self.tires.tires[wheel]
        p = tire.params
        if self.tire_model == "pneumatic":
            def f(d):
                return tire.flat_curve([d]).vertical[0] - load
        else:
            def f(d):
                return tire.load([d])[0] - load
        top = p.bottomed_deflection
        if f(top) < 0:
            raise InputError(f"wheel {self.wheel_names[wheel]!r}: the parked tire load {load:.0f} N is beyond "
                             f"the tire's bottomed load {p.bottomed_load:.0f} N", file=p.path or None)
        return bracketed_root(f, 1e-9, top, xtol=1e-12)

    # ------------------------------------------------------------------
    def nose_x(self, t):
        """Runway x of the nose-gear axle at times t [m] (the motion's x(t))."""
        return self.motion.x(t)

    def packed(self):
        """The compiled kernels' named structures for this model (built on each call)."""
        from .compiled import pack

        return pack(self)

    def rhs(self, t, y):
        """dy/dt at one state through the compiled right-hand side (for tests and scipy's solvers)."""
        from .compiled import rhs_function

        f = self.__dict__.get("_rhs")
        if f is None:
            f = self._rhs = rhs_function(self.packed())
        self.counters.rhs_evaluations += 1
        out = f(t, y)
        self.counters.tire_calls = int(f.calls[0])
        return out


#: Least height [m] of a hill (rise then fall) that bounds the step when it is shorter than the footprint.
HILL_HEIGHT = 1e-3


def shortest_hill(x, z, x0: float, x1: float, shorter_than: float, height: float = HILL_HEIGHT) -> float:
    """The base length [m] of the shortest hill of the profile (x, z) over [x0, x1] shorter than ``shorter_than``.

    A hill is a rise, a level top (or none) and a fall (runs of elements of
    one slope sign; vertical faces count with their sign), its base from the
    foot of the rise to the foot of the fall; only hills at least ``height``
    high on both sides count.  These are what a tire can step over between
    two stages of the integrator when its footprint is smaller than they are
    (a wheel just touching, or in the air), so they keep bounding the step;
    anything longer than the footprint is seen by every stage while the tire
    is on it.  inf when there is none.
    """
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    if len(x) < 3:
        return np.inf
    sign = np.sign(np.diff(z))
    # runs of equal sign: start vertex index of each run
    starts = np.flatnonzero(np.concatenate([[True], sign[1:] != sign[:-1]]))
    ends = np.concatenate([starts[1:], [len(sign)]])          # one past the run's last element
    run_sign = sign[starts]
    best = np.inf
    for r in range(len(starts)):
        if run_sign[r] <= 0:
            continue
        q = r + 1
        if q < len(starts) and run_sign[q] == 0:
            q += 1                                             # a level top
        if q >= len(starts) or run_sign[q] >= 0:
            continue
        a, b = starts[r], ends[q]                              # foot of the rise, foot of the fall (vertices)
        length = x[b] - x[a]
        if length >= shorter_than or x[b] < x0 or x[a] > x1:
            continue
        top = z[starts[q]]
        if min(top - z[a], top - z[b]) >= height:
            best = min(best, length)
    return float(best)


#: Largest change of elevation [m] allowed when dropping vertices of a profile (1 micrometre).
SIMPLIFY_TOLERANCE = 1e-6


def simplified(x, z, tolerance: float = SIMPLIFY_TOLERANCE):
    """A profile's vertices without those that add nothing: the same surface within ``tolerance``.

    A measured or resampled profile may give a straight stretch as many
    vertices; the tire window then holds many elements where one would do,
    and the step bound sees short "features" that are not there.  Vertices
    are dropped by Douglas-Peucker simplification of each stretch between
    vertical faces (faces are kept), so that no elevation changes by more
    than ``tolerance``: the cost of a run depends on the geometry, not on how
    densely it was sampled.
    """
    x = np.ascontiguousarray(x, dtype=float)
    z = np.ascontiguousarray(z, dtype=float)
    if len(x) < 3:
        return x, z
    keep = np.zeros(len(x), dtype=np.bool_)
    # a short profile (a vertex list, features) in Python: loading the machine code would cost more
    (plain(douglas_peucker) if len(x) <= PLAIN_SIZE else douglas_peucker)(x, z, tolerance, keep)
    return np.ascontiguousarray(x[keep]), np.ascontiguousarray(z[keep])
