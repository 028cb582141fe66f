"""The integrator driver: trim, the compiled Dormand-Prince stepper with a bounded step, outputs.

:func:`simulate` returns a :class:`RunResult` (a :class:`~taxi_sim.results.history.TimeHistory`
with the scenario, model and trim); sinks such as the MCAP writer receive the
outputs batch by batch while the run goes, so a long run streams.  The
integrator is the compiled stepper of :mod:`taxi_sim.kernels.dopri` (the
method and step control of scipy's RK45, tested against it); peaks and
exceedances come from the solution (:mod:`taxi_sim.analysis.peaks`).
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass, field

import numpy as np

from .. import __version__, interrupts
from .ahead import Ahead
from ..aircraft import Aircraft, load_aircraft
from ..errors import SimulationError, TaxiSimError
from ..results.history import TimeHistory
from .model import AircraftModel
from ..results.outputs import assemble
from ..results.signals import topic_fields
from ..runway import Runway, load_runway
from ..inputs.scenario import Scenario
from .stepper import PROGRESS_INTERVAL, CompiledStepper, _load_compiled
from .trim import Trim, trim

#: Fraction of the shortest feature or footprint the aircraft may travel in one step.
STEP_TRAVEL_FRACTION = 1.0


@dataclass
class RunResult(TimeHistory):
    """A finished (or failed) run: a :class:`TimeHistory` with its scenario, model and trim.

    Extra attributes: ``scenario``, ``model``, ``trim``, ``fault`` (the
    SimulationError of a failed run), ``exceedances`` (see
    :class:`taxi_sim.analysis.peaks.Exceedances`).
    """

    scenario: Scenario = None
    model: AircraftModel = None
    trim: Trim = None
    fault: object = None
    exceedances: list = field(default_factory=list)
    _exceed: object = field(default=None, repr=False)

    def envelope(self, station: str, bin_m: float):
        """(x_edges_m, peak_abs_g): largest |acceleration| of the solution per bin of nose-gear runway x."""
        return self._exceed.envelope(station, bin_m)


class Events:
    """First wheel hop and tire bottoming of each wheel, from the output samples."""

    def __init__(self, model):
        self.model = model
        self.seen = set()
        self.items = []

    def update(self, t, out):
        if len(self.seen) == 2 * len(self.model.wheel_names) or not len(t):
            return
        names = self.model.wheel_names
        contact = np.array([out[f"/wheel/{w}"]["in_contact"] for w in names])          # (nw, B)
        deflection = np.array([out[f"/wheel/{w}"]["deflection_m"] for w in names])
        bottoming = np.array([wh.tire.bottoming_deflection for wh in self.model.aircraft.wheels])
        masks = (("wheel hop", ~contact), ("tire bottoming", deflection > bottoming[:, None]))
        hit = masks[0][1].any(axis=1) | masks[1][1].any(axis=1)
        for j in np.flatnonzero(hit):  # per wheel, hop before bottoming: the order of the one-by-one search
            w = names[j]
            for what, mask in masks:
                if (w, what) not in self.seen and mask[j].any():
                    self.seen.add((w, what))
                    self.items.append((float(t[np.argmax(mask[j])]), w, what))


def step_bound(model: AircraftModel, trim_: Trim, duration: float) -> tuple[float, float]:
    """Largest step [s] that cannot jump over what a tire could miss: the footprint's scale.

    Dormand-Prince stages sit at 0, 1/5, 3/10, 4/5, 8/9 and 1 of a step, so
    no gap between them exceeds half a step.  Keeping the travel per step
    below the shortest static footprint means every stretch of runway is
    under a tire at two stages at least; a hill shorter than the footprint
    (:func:`taxi_sim.dynamics.model.shortest_hill`, in the traversed part of the
    simplified profiles) may be stepped over by a tire that barely touches,
    so it bounds the step too.  The profile's sampling (its element lengths)
    does not.

    Returns
    -------
    max_step : float [s]
    length : float
        The controlling length [m].
    """
    from .model import shortest_hill

    x0 = float(min(model.motion.x(0.0), model.motion.x(duration))) + model.wheel_offset_x.min() \
        - model.outside_radius.max()
    x1 = float(max(model.motion.x(0.0), model.motion.x(duration))) + model.outside_radius.max()
    d = trim_.tire_deflection
    footprint = 2.0 * np.sqrt(np.maximum(2.0 * model.outside_radius * d - d * d, 0.0))
    lengths = [footprint.min() if footprint.min() > 0 else model.outside_radius.min()]
    for prof in model.profiles():
        x, z = model.profile_arrays_for(prof)  # simplified profiles
        lengths.append(shortest_hill(x, z, x0, x1, lengths[0]))
    length = float(min(lengths))
    speed = model.motion.max_speed(duration)  # the largest speed of the run
    return max(STEP_TRAVEL_FRACTION * length / speed, 1e-6), length


def build_model(scenario: Scenario, tire_model: str | None = None, aircraft: Aircraft | None = None,
                runway: Runway | None = None, **model_options) -> AircraftModel:
    """Load the scenario's aircraft and runway (once) and build the model.

    A run may start and end anywhere: beyond the profile's first and last
    vertex the ground is level at the end vertex's elevation.
    """
    from .startcheck import check_start_conditions

    aircraft = aircraft or load_aircraft(scenario.aircraft)
    if getattr(scenario, "loading", None) is not None:   # payload and fuel placed, modes recomputed
        from ..aircraft.loading import apply_loading

        aircraft = apply_loading(aircraft, scenario.loading)
    runway = runway or load_runway(scenario.runway)
    model_options.setdefault("motion", getattr(scenario, "motion", None))
    model = AircraftModel(aircraft, runway, tire_model or scenario.tire_model, scenario.speed,
                          scenario.start_x, **model_options)
    check_start_conditions(scenario, model)
    return model


def simulate(scenario: Scenario, *, tire_model: str | None = None, model: AircraftModel | None = None,
             sinks=(), keep: bool = True, progress=None, integrator="compiled",
             criterion_g: float | None = None) -> RunResult:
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
        Called as ``progress(t, duration)`` at least every PROGRESS_INTERVAL s of wall time
        while the integrator runs (even when no sample was written); a
        KeyboardInterrupt raised there stops the run with finished sinks.
    integrator : 'compiled' or a stepper class
        The compiled Dormand-Prince stepper (:mod:`taxi_sim.kernels.dopri`);
        tests pass a reference stepper class with the same interface.
    criterion_g : float, optional
        Ride-quality criterion [g] for the exceedances (default: the scenario's, else 0.4 g).

    Returns
    -------
    RunResult
        ``status`` is 'failed' with ``reason`` when the run stopped on a
        fault (the sinks are finished either way); KeyboardInterrupt finishes
        the sinks as 'interrupted' and is re-raised; any other exception
        finishes them as 'failed' with its text and is re-raised (an OSError,
        such as a full disk, is left to the caller: ``sink.abort``, since
        finishing would write to the failing file).
    """
    from ..analysis.peaks import CRITERION_G, Exceedances

    if integrator == "compiled":
        stepper_class = CompiledStepper
    elif isinstance(integrator, type):
        stepper_class = integrator
    else:
        raise ValueError(f"integrator must be 'compiled' or a stepper class, not {integrator!r}")
    wall0 = time.perf_counter()
    model = model or build_model(scenario, tire_model)
    c_load = time.process_time()
    if stepper_class is CompiledStepper:
        _load_compiled(model, scenario)
    load_cpu = time.process_time() - c_load
    cpu0 = time.process_time()
    tr = trim(model)
    cpu_trim = time.process_time() - cpu0
    n = model.n
    y0 = np.concatenate([tr.position, np.zeros(n)])
    duration = min(scenario.duration, getattr(model.motion, "end_time", np.inf))
    max_step, length = step_bound(model, tr, duration)
    if scenario.max_step is not None:
        max_step = min(max_step, scenario.max_step)
    # at most MAX_SAMPLES_PER_STEP output samples inside one step: the sample buffer stays small
    max_step = min(max_step, MAX_SAMPLES_PER_STEP / scenario.output_rate, max(duration, 1e-6))
    crit = criterion_g if criterion_g is not None else getattr(scenario, "criterion", None) or CRITERION_G
    topics = topic_fields(model)
    metadata = run_metadata(scenario, model, tr, max_step, length)
    metadata["scenario"]["integrator"] = getattr(stepper_class, "NAME", stepper_class.__name__)
    metadata["scenario"]["criterion_g"] = crit
    metadata["scenario"]["end_s"] = duration
    rate = scenario.output_rate
    n_samples = float(np.floor(duration * rate + 1e-9)) + 1.0
    kept, kept_t = [], []
    events = Events(model)
    exceed = Exceedances(model, crit)
    model.counters.output_evaluations = 0
    status, reason, fault, error = "ok", "", None, None
    written = 0
    sink_cpu = 0.0
    cpu_setup = time.process_time()
    started = []
    stepper = None

    def finish_sinks(extra):
        for s in started:
            try:
                s.finish(status, reason, extra)
            except Exception:  # noqa: BLE001 - the first error is the one to report
                if error is None:
                    raise

    ahead = None
    stopped_at = []  # (state before the chunk, the fault) of a batch that holds a fault

    def consume(batch):
        """One batch into the sinks; a fault in it: only the samples before the fault, then raise it."""
        nonlocal written, sink_cpu
        ts, Y, forces, trace = batch[:4]
        fault_here = None
        if ts is not None and len(ts):
            out = assemble(model, tr.position, ts, Y, *forces)
            found = _first_fault(model, ts, out)
            if found is not None:  # every sample before the fault, nothing after it
                k, fault_here = found
                stopped_at.append((batch[4] if len(batch) > 4 else None, fault_here))
                ts = ts[:k]
                out = {topic: {f: a[:k] for f, a in cols.items()} if isinstance(cols, dict) else cols[:k]
                       for topic, cols in out.items()}
            written += len(ts)
            out.pop("_surface_above_axle")
            events.update(ts, out)
            c_sink = time.thread_time()  # this thread's: the integrator runs in its own
            for s in sinks:
                s.write(ts, out)
            sink_cpu += time.thread_time() - c_sink
            if keep:
                kept.append(out)
                kept_t.append(ts)
        if fault_here is not None:
            raise fault_here
        exceed.feed(trace)

    try:
        criterion = {"criterion_g": crit} if stepper_class is CompiledStepper else {}
        stepper = stepper_class(model, tr, y0, scenario, max_step, rate, n_samples, duration, **criterion)
        cpu1 = time.process_time()
        setup = cpu1 - cpu_setup
        for s in sinks:
            s.start(model, tr, topics, metadata)
            started.append(s)
        last_progress = time.perf_counter()
        # the integrator makes the next batches in a thread while this one writes (the stepper releases the GIL)
        ahead = Ahead(stepper.batches(), depth=AHEAD_BATCHES).start()
        for batch in ahead:
            with interrupts.critical():  # a signal lands between batches: the file and the peaks end together
                consume(batch)
            if progress is not None and time.perf_counter() - last_progress >= PROGRESS_INTERVAL / 2:
                last_progress = time.perf_counter()
                progress(float(stepper.t), duration)
        if progress is not None:
            progress(float(stepper.t), duration)
    except SimulationError as exc:
        status, reason, fault = "failed", str(exc), exc
    except KeyboardInterrupt as exc:
        status, reason, error = "interrupted", getattr(exc, "reason", "interrupted by the user (SIGINT)"), exc
        if ahead is not None:  # the file ends where the peaks do
            with contextlib.suppress(BaseException), interrupts.critical():
                left = ahead.stop()
                if left and len(left[0]) > 4 and hasattr(stepper, "restore"):
                    # the batches made ahead are dropped: the integrator goes back to the state before the first
                    # of them, the end of the last batch written (its peaks, counts and time with it)
                    stepper.restore(left[0][4])
                else:
                    for batch in left:
                        consume(batch)
    except BaseException as exc:  # noqa: BLE001 - finish the file, then re-raise
        status, reason, error = "failed", f"{type(exc).__name__}: {exc}", exc
        if isinstance(exc, TaxiSimError):
            fault = exc
    finally:
        if ahead is not None:
            ahead.close()
    if stopped_at and hasattr(stepper, "replay_to"):
        # the integrator ran on past the fault in its thread: its peaks, counts and trace are taken again from
        # the state before the fault's chunk up to the fault time, so they cover exactly the run up to it
        state, exc = stopped_at[0]
        if state is not None:
            t_fault = float(exc.time)
            trace = stepper.replay_to(state, t_fault)
            exceed.feed(trace[trace[:, 0] <= t_fault])
    cpu1 = locals().get("cpu1", time.process_time())
    setup = locals().get("setup", 0.0)
    stats = _stats(model, stepper, cpu1, cpu_trim, wall0, max_step, length, n_samples, written, sink_cpu)
    stats["setup_cpu_s"] = setup + load_cpu
    if fault is not None and getattr(fault, "time", None) is not None:
        stats["t_end_s"] = min(stats["t_end_s"], float(fault.time))
    pk = _peaks(model, stepper, events)
    ex = exceed.finish()
    if not isinstance(error, OSError):  # an OS error (full disk) is the sink's own: its caller aborts it
        finish_sinks({"stats": stats, "peaks": pk, "exceedances": ex, "criterion_g": crit})
    if error is not None:
        raise error
    times, outs = _concat(kept, kept_t)
    result = RunResult(times=times, topics=outs, metadata=metadata, status=status, reason=reason, peaks=pk,
                       stats=stats, scenario=scenario, model=model, trim=tr, fault=fault, exceedances=ex,
                       _exceed=exceed)
    return result


#: Most output samples the dense output writes inside one step (bounds the step at very high rates).
MAX_SAMPLES_PER_STEP = 4096

#: Batches the integrator thread may make ahead of the writing (:class:`.ahead.Ahead`).
AHEAD_BATCHES = 4



def _peaks(model, stepper, events):
    from ..analysis import peaks

    if stepper is None or getattr(stepper, "pk_val", None) is None:
        return {"stations_accel_g": {}, "stations": {}, "struts": {}, "wheels": {}, "events": []}
    return peaks.build(model, stepper.pk_val, stepper.pk_t, stepper.pk_aux, events.items)


def _stats(model, stepper, cpu1, cpu_trim, wall0, max_step, length, n_samples, written, sink_cpu=0.0):
    steps, evals, tire_calls = stepper.counts_() if stepper is not None else (0, 0, 0)
    extra = {}
    if stepper is not None and hasattr(stepper, "d"):
        d = stepper.d
        extra = {"rejected_steps": int(stepper.counts[d.C_REJECTED]),
                 "peak_evaluations": int(stepper.counts[d.C_PEAK_EVALS]),
                 "peak_tire_calls": int(stepper.counts[d.C_PEAK_TIRE_CALLS]),
                 "peak_skipped_steps": int(stepper.counts[d.C_PEAK_SKIPPED])}
    cpu = time.process_time() - cpu1
    return {"steps": steps, "rhs_evaluations": evals, "tire_calls": tire_calls,
            "output_samples": written, "output_samples_planned": float(n_samples),
            "cpu_s": cpu - sink_cpu, "output_writing_cpu_s": sink_cpu, "trim_cpu_s": cpu_trim,
            "wall_s": time.perf_counter() - wall0, "max_step_s": max_step, "step_length_m": length,
            "t_end_s": float(stepper.t) if stepper is not None else 0.0, **extra}


#: Limits past which a run stops with a fault.
STROKE_OVERTRAVEL = 0.05     # fraction of the stroke beyond the bottoming stop
WHEEL_FAR_OFF = 1.0          # axle this far [m] above its tire's reach of the ground


def _check_faults(model, ts, out):
    """Raise the earliest fault of a batch of outputs (SimulationError with its time and component)."""
    found = _first_fault(model, ts, out)
    if found is not None:
        raise found[1]


def _first_fault(model, ts, out):
    """The earliest fault of a batch of outputs: (its sample index, the SimulationError), or None."""
    faults = []  # (sample index, message, component)
    if not len(ts):
        return None
    strokes = np.array([out[f"/strut/{s}"]["stroke_m"] for s in model.strut_names])     # (ns, B)
    limits = model.strut.stroke * (1 + STROKE_OVERTRAVEL)
    for i in np.flatnonzero(strokes.max(axis=1) > limits):
        stroke, limit = strokes[i], limits[i]
        k = int(np.argmax(stroke > limit))
        faults.append((k, f"strut bottomed through its stop (stroke {stroke[k]:.3f} m, full stroke "
                          f"{model.strut.stroke[i]:.3f} m)", f"strut {model.strut_names[i]}"))
    above = out["_surface_above_axle"]
    d_all = np.array([out[f"/wheel/{w}"]["deflection_m"] for w in model.wheel_names])   # (nw, B)
    tires = [wh.tire for wh in model.aircraft.wheels]
    rim = np.array([t.bottomed_deflection + 0.5 * (t.outside_radius - t.bottomed_deflection) for t in tires])
    suspect = (d_all.max(axis=1) > rim) | above.any(axis=0) | (d_all.min(axis=1) < -WHEEL_FAR_OFF)
    for j in np.flatnonzero(suspect):  # per wheel in order, as the fault list was built one by one
        w, d, limit = model.wheel_names[j], d_all[j], rim[j]
        if d.max() > limit or above[:, j].any():
            k = int(np.argmax((d > limit) | above[:, j]))
            faults.append((k, f"tire deflection {d[k]:.3f} m beyond its physical limit {limit:.3f} m "
                              "(the runway reaches the wheel rim)" if not above[k, j] else
                              "the runway surface is above the axle", f"wheel {w}"))
        if d.min() < -WHEEL_FAR_OFF:
            k = int(np.argmax(d < -WHEEL_FAR_OFF))
            faults.append((k, f"wheel far off the ground ({-d[k]:.2f} m clear): the state is diverging",
                           f"wheel {w}"))
    if faults:
        k, message, component = min(faults, key=lambda f: f[0])
        return k, SimulationError(message, time=float(ts[k]), component=component)
    return None


def _concat(kept, kept_t):
    if not kept:
        return np.zeros(0), {}
    out = {}
    for topic in kept[0]:
        out[topic] = {f: np.concatenate([k[topic][f] for k in kept]) for f in kept[0][topic]}
    return np.concatenate(kept_t), out


def _weight_and_balance(ac) -> dict:
    """Gross weight, CG (and %MAC) and the loading used (taxi_sim.aircraft.loading.weight_and_balance)."""
    from ..aircraft.loading import weight_and_balance

    return weight_and_balance(ac)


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
        "aircraft": {"name": ac.name, "path": ac.path, "mass_kg": ac.mass, **_weight_and_balance(ac),
                     "struts": model.strut_names,
                     "wheels": model.wheel_names, "modes": model.mode_names, "states": 2 * model.n,
                     "stations": model.station_names, "nose_strut": ac.nose_strut.name,
                     "wheel_strut": {w.name: w.strut for w in ac.wheels}},
        "runway": {"name": model.runway.name, "path": str(model.runway.path or ""),
                   "obstacles_m": [list(o) for o in model.runway.obstacles()]},
        "trim": tr.as_dict(model),
    }
