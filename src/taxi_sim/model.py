"""The whole aircraft: state layout, rigging, and the right-hand side (pure SI).

Freedoms (n = 3 + n_modes + n_struts): airframe CG height Z [m, above the
runway datum], pitch theta [rad, nose up +], roll phi [rad, left wing up +],
modal coordinates q_k, and each strut's axle height z_u [m].  The state is
``y = [positions, velocities]`` (2 n values: 28 for the default aircraft).

Small angles: a point at (dx, dy) from the CG moves vertically by
Z + dx theta + dy phi + sum_k phi_k q_k.  Strut stroke (compression +) is
s = e - (Z_attach - z_u), with the rigging length e fixed so the parked
aircraft sits level at its CG height (see :meth:`AircraftModel.rig`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .aircraft import G0, Aircraft
from .errors import InputError
from .gear import StrutArrays, strut_forces
from .tire import make_tire_set
from .tire.kernels import njit


@dataclass
class Counters:
    """Work counts of one run."""

    rhs_evaluations: int = 0
    tire_calls: int = 0        # one per wheel per evaluation
    output_evaluations: int = 0


class AircraftModel:
    """An aircraft on a runway at a constant forward speed.

    Parameters
    ----------
    aircraft : Aircraft
    runway : taxi_sim.runway.Runway
    tire_model : {'pneumatic', 'spring'}
    speed : float
        Forward speed [m/s], held constant.
    start_x : float
        Runway x of the nose-gear axle at t = 0 [m].
    damping : bool
        False turns off oleo, friction, stop and modal damping (energy tests).
    aero : bool
        False turns off taxi lift, pitching moment and pitch damping.
    """

    def __init__(self, aircraft: Aircraft, runway, tire_model: str, speed: float, start_x: float,
                 damping: bool = True, aero: bool = True):
        if tire_model not in ("pneumatic", "spring"):
            raise InputError(f"tire model must be 'pneumatic' or 'spring', got {tire_model!r}")
        self.aircraft, self.runway, self.tire_model = aircraft, runway, tire_model
        self.speed, self.start_x = float(speed), float(start_x)
        self.damping, self.aero_on = damping, aero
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
        self._groups = self._profile_groups(runway)
        self.wheels_per_strut = np.bincount(self.wheel_strut, minlength=ns)
        self.wheel_to_strut = np.zeros((self.n_wheels, ns))
        self.wheel_to_strut[np.arange(self.n_wheels), self.wheel_strut] = 1.0

        # Aerodynamics.
        a = ac.aero
        self.qbar = 0.5 * a.air_density * self.speed ** 2 if aero else 0.0
        self.lift = self.qbar * a.wing_area * a.lift_coefficient
        self.aero_moment = self.qbar * a.wing_area * a.mean_chord * a.pitching_moment_coefficient
        self.pitch_damping = (self.qbar * a.wing_area * a.mean_chord * a.pitch_damping_coefficient
                              * a.mean_chord / (2.0 * self.speed)) if aero and self.speed > 0 else 0.0

        self.rig()

    # ------------------------------------------------------------------
    def _profile_groups(self, runway):
        """Wheels grouped by the profile under them: [(wheel indices, px, pz, tire set)]."""
        if len(runway.profiles) > 2:  # runway workstream guard until the per-wheel packing of profile_for
            raise InputError(f"runway {runway.name!r} has {len(runway.profiles)} track profiles; this model "
                             "packs at most two (left and right)", file=str(runway.path or "") or None)
        self.profile_arrays = {"left": simplified(runway.left.padded_x, runway.left.padded_z)}
        self.profile_arrays["right"] = self.profile_arrays["left"] if runway.is_uniform else \
            simplified(runway.right.padded_x, runway.right.padded_z)
        if runway.is_uniform:
            px, pz = self.profile_arrays["left"]
            return [(np.arange(self.n_wheels), px, pz, self.tires)]
        groups = []
        for name, side in (("left", runway.left), ("right", runway.right)):
            idx = np.array([i for i, y in enumerate(self.wheel_y) if runway.profile_for(y) is side])
            if idx.size:
                tires = type(self.tires)([self.tires.tires[i] for i in idx])
                groups.append((idx, *self.profile_arrays[name], tires))
        return groups

    def static_strut_loads(self) -> np.ndarray:
        """Parked strut loads [N]: the least-norm set in equilibrium with the weight.

        The airframe is statically indeterminate on more than three struts; the
        parked loads are those of a rigid airframe on equal-stiffness struts
        (loads linear in strut x and y), which balance weight, pitch and roll.
        """
        A = np.vstack([np.ones(self.n_struts), self.T[:, 1], self.T[:, 2]])
        airframe_weight = self.sprung_mass * G0
        rhs = np.array([airframe_weight, 0.0, 0.0])
        loads = A.T @ np.linalg.lstsq(A @ A.T, rhs, rcond=None)[0]
        return loads

    def rig(self):
        """Rigging lengths e and parked loads F0, so that parked the aircraft sits level at cg_height."""
        ac = self.aircraft
        f0 = self.static_strut_loads()
        if np.any(f0 <= 0):
            bad = self.strut_names[int(np.argmin(f0))]
            raise InputError(f"strut {bad!r} would carry no load parked (CG outside the gear footprint?)",
                             file=ac.path or None, key="struts")
        self.strut = StrutArrays.build(ac.struts, f0)
        stroke0 = np.empty(self.n_struts)
        for i, st in enumerate(ac.struts):
            preload = st.oleo.air_force(0.0)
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
        deflection = np.array([self._static_deflection(i, tire_load[i]) for i in range(self.n_wheels)])
        axle = self.outside_radius - deflection
        zu0 = np.array([axle[self.wheel_strut == i].mean() for i in range(self.n_struts)])
        self.static_force = f0
        self.parked_stroke = stroke0
        self.parked_tire_deflection = deflection
        self.rigging = stroke0 + ac.cg_height - zu0
        self.parked_position = np.concatenate([[ac.cg_height, 0.0, 0.0], np.zeros(self.n_modes), zu0])
        self.modal_static_force = self.T[:, 3:].T @ f0

    def _static_deflection(self, wheel: int, load: float) -> float:
        from scipy.optimize import brentq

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
        return brentq(f, 1e-9, top, xtol=1e-12)

    # ------------------------------------------------------------------
    def nose_x(self, t):
        return self.start_x + self.speed * t

    def evaluate(self, t, pos, vel, details: bool = False, count: bool = True):
        """Forces and accelerations for a batch of states.

        Parameters
        ----------
        t : ndarray, shape (B,)
        pos, vel : ndarray, shape (B, n)
        details : bool
            Return every part (outputs) as well as the accelerations.
        count : bool
            Count the tire-model calls (False for outputs and trim, which are not state evaluations).

        Returns
        -------
        acc : ndarray, shape (B, n)
        parts : dict (when ``details``)
        """
        B = pos.shape[0]
        na = self.n_air
        air, air_v = pos[:, :na], vel[:, :na]
        zu, zu_v = pos[:, na:], vel[:, na:]
        za = air @ self.T.T
        za_v = air_v @ self.T.T
        s = self.rigging - (za - zu)
        s_dot = zu_v - za_v
        f_strut, f_air, f_hyd, f_fric, f_stop = strut_forces(self.strut, s, s_dot, self.damping)

        # Tires: all wheels of all batch rows in one call per profile.
        xw = (self.start_x + self.speed * t)[:, None] + self.wheel_offset_x
        zw = zu[:, self.wheel_strut]
        loads = self._tire_loads(xw, zw)
        if count:
            self.counters.tire_calls += B * self.n_wheels
        fv = loads.vertical.reshape(B, self.n_wheels)
        fu = loads.drag.reshape(B, self.n_wheels)
        fv_strut = fv @ self.wheel_to_strut

        # Airframe generalized forces.
        q_air = f_strut @ self.T
        q_air[:, 0] += self.lift - self.sprung_mass * G0
        drag_arm = air[:, :1] - zw                       # CG height above each axle
        q_air[:, 1] += self.aero_moment + self.pitch_damping * air_v[:, 1] - (fu * drag_arm).sum(axis=1)
        q_air[:, 3:] -= self.modal_static_force
        acc_air = q_air / self.mass_air
        if self.n_modes:
            q, qd = air[:, 3:], air_v[:, 3:]
            acc_air[:, 3:] -= 2.0 * self.zeta * self.omega * qd + self.omega ** 2 * q
        acc_u = (fv_strut - f_strut) / self.unsprung_mass - G0
        acc = np.concatenate([acc_air, acc_u], axis=1)
        if not details:
            return acc
        parts = dict(stroke=s, stroke_rate=s_dot, strut_force=f_strut, air_force=f_air, hydraulic_force=f_hyd,
                     friction_force=f_fric, stop_force=f_stop, wheel_x=xw, wheel_z=zw, tire=loads,
                     tire_vertical=fv, tire_drag=fu, station_accel=acc_air @ self.S.T)
        return acc, parts

    def _tire_loads(self, xw, zw):
        B = xw.shape[0]
        if len(self._groups) == 1:
            idx, px, pz, tires = self._groups[0]
            if B > 1:
                tires = self._batch_tires(tires, B)
            return tires.evaluate(px, pz, xw.ravel(), zw.ravel())
        out = None
        for idx, px, pz, tires in self._groups:
            if B > 1:
                tires = self._batch_tires(tires, B)
            part = tires.evaluate(px, pz, xw[:, idx].ravel(), zw[:, idx].ravel())
            if out is None:
                out = [np.empty((B, self.n_wheels), dtype=np.asarray(a).dtype) for a in part]
            for k, a in enumerate(part):
                out[k][:, idx] = np.asarray(a).reshape(B, len(idx))
        return type(part)(*(a.ravel() for a in out))

    def _batch_tires(self, tires, B):
        """The tire set repeated B times, for a batch of B states (kept for the last batch size)."""
        key = (id(tires), B)
        cache = self.__dict__.setdefault("_batch_cache", {})
        if key not in cache:
            if len(cache) > 8:
                cache.clear()
            cache[key] = type(tires)(tires.tires * B)
        return cache[key]

    def rhs(self, t, y):
        """dy/dt for the integrator (one state)."""
        self.counters.rhs_evaluations += 1
        n = self.n
        acc = self.evaluate(np.array([t]), y[None, :n], y[None, n:])
        return np.concatenate([y[n:], acc[0]])

    # ------------------------------------------------------------------
    def energy(self, y):
        """Mechanical energy [J] of states y (shape (B, 2n)) on a flat runway with damping off.

        Kinetic + gravity + air springs + tires + modal strain (+ the parked
        modal load); conserved when damping and aerodynamics are off.
        """
        n, na = self.n, self.n_air
        pos, vel = y[:, :n], y[:, n:]
        ke = 0.5 * (vel[:, :na] ** 2 * self.mass_air).sum(axis=1) + 0.5 * (vel[:, na:] ** 2 * self.unsprung_mass).sum(axis=1)
        pe = self.sprung_mass * G0 * pos[:, 0] + (self.unsprung_mass * G0 * pos[:, na:]).sum(axis=1)
        q = pos[:, 3:na]
        pe += 0.5 * (self.mass_air[3:] * self.omega ** 2 * q ** 2).sum(axis=1) + q @ self.modal_static_force
        za = pos[:, :na] @ self.T.T
        s = self.rigging - (za - pos[:, na:])
        pe += self._strut_energy(s).sum(axis=1)
        zw = pos[:, na:][:, self.wheel_strut]
        pe += self._tire_energy(zw).sum(axis=1)
        return ke + pe

    def _strut_energy(self, s):
        c = self.strut
        n = c.exponent
        v = c.air_volume - c.piston_area * s
        # integral of the polytropic force from 0 to s, minus atmosphere
        isothermal = np.isclose(n, 1.0)
        m = np.where(isothermal, 2.0, n)  # placeholder exponent where the log form applies
        e_poly = c.p0_abs * c.air_volume ** m * (v ** (1 - m) - c.air_volume ** (1 - m)) / (m - 1)
        e_log = c.p0_abs * c.air_volume * np.log(c.air_volume / v)
        e_air = np.where(isothermal, e_log, e_poly) - c.p_atm * c.piston_area * s
        over = np.maximum(s - c.stroke, 0.0)
        under = np.minimum(s, 0.0)
        return e_air + 0.5 * c.stop_stiffness * (over ** 2 + under ** 2)

    def _tire_energy(self, zw):
        """Work stored in each tire on a flat runway at z = 0 (quadrature of its flat curve)."""
        defl = self.outside_radius - zw
        out = np.zeros_like(defl)
        grid = np.linspace(0.0, 1.0, 4001)
        for i, tire in enumerate(self.tires.tires):
            d = np.maximum(defl[:, i], 0.0)
            top = max(d.max(), 1e-9)
            dd = grid * top
            f = tire.flat_curve(dd).vertical if self.tire_model == "pneumatic" else tire.load(dd)
            w = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(dd))])
            out[:, i] = np.interp(d, dd, w)
        return out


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
    _douglas_peucker(x, z, tolerance, keep)
    return np.ascontiguousarray(x[keep]), np.ascontiguousarray(z[keep])


@njit(cache=True)
def _douglas_peucker(x, z, tol, keep):
    n = x.shape[0]
    keep[0] = True
    keep[n - 1] = True
    for i in range(n - 1):  # both vertices of a vertical face stay
        if x[i + 1] == x[i]:
            keep[i] = True
            keep[i + 1] = True
    stack = np.empty((n, 2), dtype=np.int64)
    top = 0
    start = 0
    for i in range(1, n):  # stretches between kept vertices
        if keep[i]:
            if i - start > 1:
                stack[top, 0] = start
                stack[top, 1] = i
                top += 1
            start = i
    while top > 0:
        top -= 1
        a = stack[top, 0]
        b = stack[top, 1]
        slope = (z[b] - z[a]) / (x[b] - x[a])
        worst = -1.0
        k = -1
        for i in range(a + 1, b):
            d = abs(z[i] - (z[a] + slope * (x[i] - x[a])))
            if d > worst:
                worst = d
                k = i
        if worst > tol:
            keep[k] = True
            if k - a > 1:
                stack[top, 0] = a
                stack[top, 1] = k
                top += 1
            if b - k > 1:
                stack[top, 0] = k
                stack[top, 1] = b
                top += 1
