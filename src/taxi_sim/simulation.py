"""The integrator driver: trim, adaptive RK45 with a bounded step, sampled outputs.

:func:`simulate` returns a :class:`RunResult` (times, outputs by topic and
field, trim, solver statistics, peaks); sinks such as the MCAP writer receive
the outputs batch by batch while the run goes, so a long run streams.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import RK45

from . import __version__
from .aircraft import Aircraft, load_aircraft
from .errors import InputError, SimulationError
from .model import AircraftModel
from .outputs import _ident, assemble, batch, topic_fields
from .runway import Runway, load_runway
from .scenario import Scenario
from .trim import Trim, trim

#: Fraction of the shortest feature or footprint the aircraft may travel in one step.
STEP_TRAVEL_FRACTION = 1.0


@dataclass
class RunResult:
    """A finished (or failed) run.

    Attributes
    ----------
    times : ndarray
        Sample times [s].
    topics : dict
        Topic -> field -> ndarray, as written to MCAP (empty when not kept).
    trim : Trim
    stats : dict
        steps, rejected steps, rhs_evaluations, tire_calls, cpu_s, wall_s,
        max_step_s, ...
    peaks : dict
        Extremes over the run (see :class:`Peaks`).
    status : str
        'ok', 'failed' or 'interrupted'.
    reason : str
    """

    scenario: Scenario
    model: AircraftModel
    trim: Trim
    times: np.ndarray
    topics: dict
    stats: dict
    peaks: dict
    status: str = "ok"
    reason: str = ""
    metadata: dict = field(default_factory=dict)

    def __getitem__(self, topic):
        return self.topics[topic]

    @property
    def ok(self) -> bool:
        return self.status == "ok"


class Peaks:
    """Running extremes of the outputs, updated batch by batch (memory flat in duration)."""

    def __init__(self, model):
        self.model = model
        self.station = {s: 0.0 for s in model.station_names}
        self.strut = {s: {"max_vertical_N": -np.inf, "min_vertical_N": np.inf, "max_abs_drag_N": 0.0,
                          "min_stroke_m": np.inf, "max_stroke_m": -np.inf, "bottomed": False,
                          "topped_out": False} for s in model.strut_names}
        self.wheel = {w: {"hop": False, "tire_bottomed": False, "max_vertical_N": 0.0}
                      for w in model.wheel_names}
        self.events = []

    def update(self, t, out):
        for s in self.station:
            a = out["/stations"][f"{_ident(s)}_accel_g"]
            k = int(np.argmax(np.abs(a)))
            if abs(a[k]) > abs(self.station[s]):
                self.station[s] = float(a[k])
        for s, d in self.strut.items():
            o = out[f"/strut/{s}"]
            d["max_vertical_N"] = max(d["max_vertical_N"], float(o["vertical_load_N"].max()))
            d["min_vertical_N"] = min(d["min_vertical_N"], float(o["vertical_load_N"].min()))
            d["max_abs_drag_N"] = max(d["max_abs_drag_N"], float(np.abs(o["drag_load_N"]).max()))
            d["min_stroke_m"] = min(d["min_stroke_m"], float(o["stroke_m"].min()))
            d["max_stroke_m"] = max(d["max_stroke_m"], float(o["stroke_m"].max()))
            d["bottomed"] |= bool(o["bottomed"].any())
            d["topped_out"] |= bool(o["topped_out"].any())
        for j, (w, d) in enumerate(self.wheel.items()):
            o = out[f"/wheel/{w}"]
            hop = ~o["in_contact"]
            bottomed = o["deflection_m"] > self.model.aircraft.wheels[j].tire.bottoming_deflection
            if hop.any() and not d["hop"]:
                self.events.append((float(t[np.argmax(hop)]), w, "wheel hop"))
            if bottomed.any() and not d["tire_bottomed"]:
                self.events.append((float(t[np.argmax(bottomed)]), w, "tire bottoming"))
            d["hop"] |= bool(hop.any())
            d["tire_bottomed"] |= bool(bottomed.any())
            d["max_vertical_N"] = max(d["max_vertical_N"], float(o["vertical_load_N"].max()))

    def as_dict(self) -> dict:
        return {"stations_accel_g": dict(self.station), "struts": self.strut, "wheels": self.wheel,
                "events": [{"t_s": t, "component": c, "event": e} for t, c, e in self.events]}


def step_bound(model: AircraftModel, trim_: Trim, duration: float) -> tuple[float, float]:
    """Largest step [s] that cannot jump over a feature shorter than the footprint.

    Dormand-Prince stages sit at 0, 1/5, 3/10, 4/5, 8/9 and 1 of a step, so
    no gap between them exceeds half a step.  Keeping the travel per step
    below the shortest feature (an element of the simplified profile, see
    :func:`taxi_sim.model.simplified`, in the traversed part) and below the
    shortest static footprint means every feature is seen by at least two
    stages of the step that crosses it.

    Returns
    -------
    max_step : float [s]
    length : float
        The controlling length [m].
    """
    lengths = []
    x0 = model.start_x + model.wheel_offset_x.min() - model.outside_radius.max()
    x1 = model.start_x + model.speed * duration + model.outside_radius.max()
    arrays = {id(a[0]): a for a in model.profile_arrays.values()}
    for x, z in arrays.values():  # simplified profiles: an element is a feature of equal slope
        dx = np.diff(x)
        inside = (dx > 0) & (x[1:] > x0) & (x[:-1] < x1)
        if inside.any():
            lengths.append(dx[inside].min())
    d = trim_.tire_deflection
    footprint = 2.0 * np.sqrt(np.maximum(2.0 * model.outside_radius * d - d * d, 0.0))
    lengths.append(footprint.min() if footprint.min() > 0 else model.outside_radius.min())
    length = float(min(lengths))
    return max(STEP_TRAVEL_FRACTION * length / model.speed, 1e-6), length


def build_model(scenario: Scenario, tire_model: str | None = None, aircraft: Aircraft | None = None,
                runway: Runway | None = None, **model_options) -> AircraftModel:
    """Load the scenario's aircraft and runway (once) and build the model."""
    from .startcheck import check_start_conditions

    aircraft = aircraft or load_aircraft(scenario.aircraft)
    runway = runway or load_runway(scenario.runway)
    check_start(scenario, aircraft, runway)
    model = AircraftModel(aircraft, runway, tire_model or scenario.tire_model, scenario.speed,
                          scenario.start_x, **model_options)
    check_start_conditions(scenario, model)
    return model


def check_start(scenario: Scenario, aircraft: Aircraft, runway: Runway) -> None:
    """The gear must be on the profile at the start, and the nose gear at the end."""
    nose = aircraft.nose_strut.x
    sides = [runway.left] if runway.is_uniform else [runway.left, runway.right]
    x_first = max(p.extent[0] for p in sides)  # the shorter side decides
    x_last = min(p.extent[1] for p in sides)
    behind = min(s.x for s in aircraft.struts) - nose
    r = max(w.tire.outside_radius for w in aircraft.wheels)
    where = scenario.where("start_x")
    if scenario.start_x + behind - r < x_first:
        raise InputError(f"the rearmost gear starts at runway x = {scenario.start_x + behind:.2f} m, before the "
                         f"profile's first vertex at {x_first:.2f} m; start_x must be at least "
                         f"{x_first - behind + r:.2f} m", **where)
    end = scenario.start_x + scenario.speed * scenario.duration
    if end + r > x_last:
        raise InputError(f"the nose gear would reach runway x = {end:.2f} m, past the profile's last vertex at "
                         f"{x_last:.2f} m; shorten the duration or start earlier", **where)


def simulate(scenario: Scenario, *, tire_model: str | None = None, model: AircraftModel | None = None,
             sinks=(), keep: bool = True, progress=None, integrator: str = "auto") -> RunResult:
    """Run a scenario.

    Parameters
    ----------
    scenario : Scenario
    tire_model : str, optional
        Overrides the scenario's.
    model : AircraftModel, optional
        A model already built (for repeated runs).
    sinks : sequence
        Objects with ``start(model, trim, topics, metadata)``, ``write(times, outputs)`` and
        ``finish(status, reason, metadata)`` (the MCAP writer's adapter).
    keep : bool
        Keep the outputs in memory (False for long runs that stream).
    progress : callable, optional
        Called as ``progress(t, duration)`` as the run goes.
    integrator : {'auto', 'compiled', 'scipy'}
        'compiled': the fused compiled right-hand side and Dormand-Prince
        stepper (:mod:`taxi_sim.compiled`); 'scipy': ``scipy.integrate.RK45``
        on the numpy right-hand side (the reference); 'auto': compiled when
        numba is there.

    Returns
    -------
    RunResult
        ``status`` is 'failed' with ``reason`` when the run stopped on a
        fault (the sinks are finished either way); KeyboardInterrupt finishes
        the sinks as 'interrupted' and is re-raised.
    """
    from . import compiled

    if integrator == "auto":
        integrator = "compiled" if compiled.ENABLED and _jit_enabled() else "scipy"
    if integrator not in ("compiled", "scipy"):
        raise ValueError(f"integrator must be 'auto', 'compiled' or 'scipy', not {integrator!r}")
    wall0 = time.perf_counter()
    model = model or build_model(scenario, tire_model)
    c_load = time.process_time()
    _load_tire_kernels(model)
    cpu0 = time.process_time()
    tr = trim(model)
    cpu_trim = time.process_time() - cpu0
    load = cpu0 - c_load
    n = model.n
    y0 = np.concatenate([tr.position, np.zeros(n)])
    max_step, length = step_bound(model, tr, scenario.duration)
    if scenario.max_step is not None:
        max_step = min(max_step, scenario.max_step)
    topics = topic_fields(model)
    metadata = run_metadata(scenario, model, tr, max_step, length)
    metadata["scenario"]["integrator"] = integrator
    for s in sinks:
        s.start(model, tr, topics, metadata)

    rate = scenario.output_rate
    n_samples = int(np.floor(scenario.duration * rate + 1e-9)) + 1
    sample_t = np.arange(n_samples) / rate
    kept = []
    peaks = Peaks(model)
    model.counters.rhs_evaluations = model.counters.tire_calls = model.counters.output_evaluations = 0
    status, reason, fault = "ok", "", None
    written = 0
    sink_cpu = [0.0]
    cpu_setup = time.process_time()
    stepper = (_CompiledStepper if integrator == "compiled" else _ScipyStepper)(
        model, tr, y0, scenario, max_step, sample_t)
    cpu1 = time.process_time()
    setup = cpu1 - cpu_setup + load
    try:
        for ts, Y, parts in stepper.batches():
            out = assemble(model, tr.position, ts, Y, parts) if parts is not None else batch(model, tr.position, ts, Y)
            written += len(ts)
            _check_faults(model, ts, out)
            out.pop("_surface_above_axle")
            peaks.update(ts, out)
            c_sink = time.process_time()
            for s in sinks:
                s.write(ts, out)
            sink_cpu[0] += time.process_time() - c_sink
            if keep:
                kept.append(out)
            if progress is not None:
                progress(float(ts[-1]), scenario.duration)
    except SimulationError as exc:
        status, reason, fault = "failed", str(exc), exc
    except KeyboardInterrupt as exc:
        status, reason = "interrupted", getattr(exc, "reason", "interrupted by the user (SIGINT)")
        stats = _stats(model, stepper, cpu1, cpu_trim, wall0, max_step, length, n_samples, written, sink_cpu[0])
        stats["setup_cpu_s"] = setup
        for s in sinks:
            s.finish(status, reason, {"stats": stats, "peaks": peaks.as_dict()})
        raise
    stats = _stats(model, stepper, cpu1, cpu_trim, wall0, max_step, length, n_samples, written, sink_cpu[0])
    stats["setup_cpu_s"] = setup
    for s in sinks:
        s.finish(status, reason, {"stats": stats, "peaks": peaks.as_dict()})
    times, outs = _concat(kept, sample_t[:written]) if keep else (sample_t[:written], {})
    result = RunResult(scenario, model, tr, times, outs, stats, peaks.as_dict(), status, reason, metadata)
    result.fault = fault
    return result


def _load_tire_kernels(model) -> None:
    """One call of the tire model, so that loading its compiled code is not counted as trim."""
    _, px, pz, tires = model._groups[0]
    tires.evaluate(px, pz, np.zeros(len(tires)), np.full(len(tires), 1e3))


def _jit_enabled() -> bool:
    from .tire import kernels

    return kernels.ENABLED


class _ScipyStepper:
    """scipy.integrate.RK45 stepping the numpy right-hand side (the reference path)."""

    def __init__(self, model, tr, y0, scenario, max_step, sample_t):
        self.model, self.y0, self.sample_t = model, y0, sample_t
        self.scenario, self.max_step = scenario, max_step
        self.steps = 0
        self.t = 0.0

    def batches(self):
        sc = self.scenario
        solver = RK45(self.model.rhs, 0.0, self.y0, sc.duration, max_step=self.max_step, rtol=sc.rtol,
                      atol=sc.atol)
        yield self.sample_t[:1], self.y0[None, :].copy(), None
        k = 1
        while solver.status == "running":
            msg = solver.step()
            self.steps += 1
            self.t = solver.t
            if solver.status == "failed":
                raise SimulationError(f"the integrator failed: {msg}", time=solver.t)
            if not np.all(np.isfinite(solver.y)):
                raise SimulationError("the state became non-finite (diverging)", time=solver.t,
                                      component=_bad_component(self.model, solver.y))
            end = len(self.sample_t) if solver.status == "finished" else \
                int(np.searchsorted(self.sample_t, solver.t, side="right"))
            if end > k:
                ts = self.sample_t[k:end]
                yield ts, np.asarray(solver.dense_output()(ts)).T.reshape(len(ts), -1), None
                k = end

    def counts(self):
        c = self.model.counters
        return self.steps, c.rhs_evaluations, c.tire_calls


class _CompiledStepper:
    """The compiled Dormand-Prince stepper on the fused right-hand side (taxi_sim.compiled)."""

    CHUNK_SAMPLES = 250
    CHUNK_STEPS = 200

    def __init__(self, model, tr, y0, scenario, max_step, sample_t):
        from . import compiled

        self.c = compiled
        self.model, self.sample_t, self.scenario, self.max_step = model, sample_t, scenario, max_step
        self.P = compiled.pack(model)
        self.y = y0.copy()
        self.f = np.empty_like(y0)
        self.wbuf = np.empty((compiled.N_ROWS, model.n_wheels))
        self.sbuf = np.empty((len(compiled.STRUT_ROWS), model.n_struts))
        self.K = np.empty((7, len(y0)))
        self.counters = np.zeros(3, dtype=np.int64)
        self.t = 0.0
        self._load()

    def _load(self):
        """Call each compiled function once on the real arguments (loads the cached code, or compiles)."""
        c, sc = self.c, self.scenario
        y, f = self.y.copy(), np.empty_like(self.y)
        c.rhs(0.0, y, self.P, f, self.wbuf, self.sbuf)
        c.initial_step(0.0, y, f, sc.duration, self.max_step, sc.rtol, sc.atol, self.P, self.wbuf, self.sbuf)
        Y = np.empty((2, len(y)))
        c.dopri5(0.0, y, f, 1e-6, sc.duration, sc.rtol, sc.atol, self.max_step, self.P, self.sample_t, 1, Y, 1, 0,
                 np.zeros(3, dtype=np.int64), self.wbuf, self.sbuf, self.K, c.DP_A, c.DP_B, c.DP_C, c.DP_E, c.DP_P)
        c.batch_outputs(self.sample_t[:1], y[None, :], self.P, np.empty((1, self.model.n)),
                        np.empty((1, c.N_ROWS, self.model.n_wheels)),
                        np.empty((1, len(c.STRUT_ROWS), self.model.n_struts)))

    def batches(self):
        c, sc, m = self.c, self.scenario, self.model
        c.rhs(0.0, self.y, self.P, self.f, self.wbuf, self.sbuf)
        h = c.initial_step(0.0, self.y, self.f, sc.duration, self.max_step, sc.rtol, sc.atol, self.P,
                           self.wbuf, self.sbuf)
        self.counters[1] = 2
        yield self._parts(self.sample_t[:1], self.y[None, :].copy())
        per_step = int(np.ceil(self.max_step * sc.output_rate)) + 2
        Y = np.empty((self.CHUNK_SAMPLES + per_step, len(self.y)))
        k, status, t = 1, 0, 0.0
        while status == 0:
            t, h, k_new, written, status = c.dopri5(
                t, self.y, self.f, h, sc.duration, sc.rtol, sc.atol, self.max_step, self.P, self.sample_t, k, Y,
                self.CHUNK_SAMPLES, self.CHUNK_STEPS, self.counters, self.wbuf, self.sbuf, self.K, c.DP_A, c.DP_B,
                c.DP_C, c.DP_E, c.DP_P)
            self.t = t
            if written:
                yield self._parts(self.sample_t[k:k_new], Y[:written].copy())
            k = k_new
            if status == -1:
                raise SimulationError("the step size fell below the smallest step the time can resolve", time=t)
            if status == -2:
                raise SimulationError("the state became non-finite (diverging)", time=t,
                                      component=_bad_component(m, np.where(np.isfinite(self.y), self.y, np.nan)))

    def _parts(self, ts, Y):
        c, m = self.c, self.model
        B = len(ts)
        acc = np.empty((B, m.n))
        w = np.empty((B, c.N_ROWS, m.n_wheels))
        s = np.empty((B, len(c.STRUT_ROWS), m.n_struts))
        c.batch_outputs(ts, Y, self.P, acc, w, s)
        from .tire.loads import TireLoads

        rows = [w[:, k, :] for k in range(c.N_ROWS)]
        tire = TireLoads(*(r.ravel() for r in rows[:9]), rows[9].ravel() > 0.5, rows[10].ravel() > 0.5)
        parts = {name: s[:, i, :] for i, name in enumerate(c.STRUT_ROWS)}
        parts.update(wheel_x=(m.start_x + m.speed * ts)[:, None] + m.wheel_offset_x, wheel_z=Y[:, m.n_air:m.n][:, m.wheel_strut],
                     tire=tire, tire_vertical=rows[0], tire_drag=rows[1], station_accel=acc[:, :m.n_air] @ m.S.T)
        m.counters.output_evaluations += B
        return ts, Y, parts

    def counts(self):
        steps, evals = int(self.counters[0]), int(self.counters[1])
        return steps, evals, evals * self.model.n_wheels


def _stats(model, stepper, cpu1, cpu_trim, wall0, max_step, length, n_samples, written, sink_cpu=0.0):
    steps, evals, tire_calls = stepper.counts()
    cpu = time.process_time() - cpu1
    return {"steps": steps, "rhs_evaluations": evals, "tire_calls": tire_calls,
            "output_samples": written, "output_samples_planned": n_samples,
            "cpu_s": cpu - sink_cpu, "output_writing_cpu_s": sink_cpu, "trim_cpu_s": cpu_trim, "wall_s": time.perf_counter() - wall0,
            "max_step_s": max_step, "step_length_m": length, "t_end_s": float(stepper.t)}


#: Limits past which a run stops with a fault.
STROKE_OVERTRAVEL = 0.05     # fraction of the stroke beyond the bottoming stop
WHEEL_FAR_OFF = 1.0          # axle this far [m] above its tire's reach of the ground


def _check_faults(model, ts, out):
    for i, s in enumerate(model.strut_names):
        stroke = out[f"/strut/{s}"]["stroke_m"]
        limit = model.strut.stroke[i] * (1 + STROKE_OVERTRAVEL)
        if stroke.max() > limit:
            k = int(np.argmax(stroke > limit))
            raise SimulationError(f"strut bottomed through its stop (stroke {stroke[k]:.3f} m, full stroke "
                                  f"{model.strut.stroke[i]:.3f} m)", time=float(ts[k]), component=f"strut {s}")
    above = out["_surface_above_axle"]
    for j, w in enumerate(model.wheel_names):
        o = out[f"/wheel/{w}"]
        tire = model.aircraft.wheels[j].tire
        d = o["deflection_m"]
        limit = tire.bottomed_deflection + 0.5 * (tire.outside_radius - tire.bottomed_deflection)
        if d.max() > limit or above[:, j].any():
            k = int(np.argmax((d > limit) | above[:, j]))
            raise SimulationError(f"tire deflection {d[k]:.3f} m beyond its physical limit {limit:.3f} m "
                                  "(the runway reaches the wheel rim)" if not above[k, j] else
                                  "the runway surface is above the axle", time=float(ts[k]), component=f"wheel {w}")
        if d.min() < -WHEEL_FAR_OFF:
            k = int(np.argmin(d))
            raise SimulationError(f"wheel far off the ground ({-d[k]:.2f} m clear): the state is diverging",
                                  time=float(ts[k]), component=f"wheel {w}")


def _bad_component(model, y):
    bad = np.flatnonzero(~np.isfinite(y)) % model.n
    names = ["heave", "pitch", "roll"] + [f"mode {m}" for m in model.mode_names] + \
        [f"strut {s} unsprung mass" for s in model.strut_names]
    return names[int(bad[0])] if bad.size else None


def _concat(kept, times):
    if not kept:
        return times, {}
    out = {}
    for topic in kept[0]:
        out[topic] = {f: np.concatenate([k[topic][f] for k in kept]) for f in kept[0][topic]}
    return times, out


def run_metadata(scenario, model, tr, max_step, length) -> dict:
    """What a file needs to explain itself."""
    ac = model.aircraft
    return {
        "program": {"name": "taxi-sim", "version": __version__},
        "scenario": {"name": scenario.name, "path": scenario.path, "speed_mps": scenario.speed,
                     "start_x_m": scenario.start_x, "duration_s": scenario.duration,
                     "tire_model": model.tire_model, "output_rate_hz": scenario.output_rate,
                     "rtol": scenario.rtol, "atol": scenario.atol, "max_step_s": max_step,
                     "step_length_m": length},
        "aircraft": {"name": ac.name, "path": ac.path, "mass_kg": ac.mass, "struts": model.strut_names,
                     "wheels": model.wheel_names, "modes": model.mode_names, "states": 2 * model.n,
                     "stations": model.station_names, "nose_strut": ac.nose_strut.name,
                     "wheel_strut": {w.name: w.strut for w in ac.wheels}},
        "runway": {"name": model.runway.name, "path": str(model.runway.path or ""),
                   "obstacles_m": [list(o) for o in model.runway.left.obstacles()]},
        "trim": tr.as_dict(model),
    }
