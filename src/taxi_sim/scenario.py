"""Scenario files (``scenarios/*.yaml``): what to run."""

from __future__ import annotations

import difflib
import math
import numbers
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from .errors import InputError
from .yamlio import load_yaml

TIRE_MODELS = ("pneumatic", "spring")

#: Solver defaults (relative and absolute tolerance; max_step None = from the profile).
DEFAULT_RTOL = 1e-6
DEFAULT_ATOL = 1e-8
DEFAULT_RATE = 1000.0  # output samples per second

#: Highest output rate [Hz]: a sample interval of at least 1 microsecond.  The solver's own
#: step bound never goes below 1 us (simulation.step_bound), MCAP log times are whole
#: nanoseconds, and nothing in the model (unsprung-mass and stop dynamics: tens to hundreds
#: of Hz) moves on a shorter time scale, so a faster rate only repeats the dense output.
MAX_OUTPUT_RATE = 1.0e6
#: Most output samples in one run (duration x rate).  One sample of the default 14-wheel
#: aircraft is about 1.5 kB of zstd-compressed MCAP and ~0.5 ms of output work, so ten
#: million samples is ~15 GB and over an hour of writing: beyond that a run is a mistake.
MAX_SAMPLES = 10_000_000
#: Smallest solver.max_step [s]: the floor of the solver's own step bound.
MIN_MAX_STEP = 1.0e-6
#: Tightest relative tolerance: 100 x machine epsilon (scipy's RK45 floor; tighter is round-off).
MIN_RTOL = 100 * float(np.finfo(float).eps)
#: Loosest relative tolerance (exclusive).
MAX_RTOL = 0.1

_TOP = ("name", "description", "aircraft", "runway", "speed", "start_x", "duration", "tire_model", "output",
        "solver", "motion", "criterion")
_REQUIRED = ("aircraft", "runway", "start_x", "duration")  # and speed or motion (taxi_sim.motion)

#: Scenario attribute -> key path in a scenario file (for messages).
FIELD_KEYS = {"speed": "speed", "start_x": "start_x", "duration": "duration", "tire_model": "tire_model",
              "output_rate": "output.rate", "output_path": "output.path", "rtol": "solver.rtol",
              "atol": "solver.atol", "max_step": "solver.max_step", "aircraft": "aircraft", "runway": "runway"}


@dataclass(frozen=True)
class Scenario:
    """One run, SI.

    Attributes
    ----------
    aircraft, runway : Path
    speed : float [m/s]
    start_x : float
        Runway x of the nose-gear axle at t = 0 [m].
    duration : float [s]
    tire_model : str
    output_path : Path or None
    output_rate : float [Hz]
    rtol, atol : float
    max_step : float or None [s]
    name : str
    lines : dict
        YAML line of each key path (``'speed'``, ``'output.rate'``) in the file it was read from.

    Raises
    ------
    InputError
        On construction (also by :meth:`with_`) when a value is out of its range:
        the same rules as :func:`load_scenario`, named by attribute.
    """

    aircraft: Path
    runway: Path
    speed: float
    start_x: float
    duration: float
    tire_model: str = "pneumatic"
    output_path: Path | None = None
    output_rate: float = DEFAULT_RATE
    rtol: float = DEFAULT_RTOL
    atol: float = DEFAULT_ATOL
    max_step: float | None = None
    motion: object = None           # taxi_sim.motion.Motion; None: constant ``speed``
    criterion: float | None = None  # ride-quality criterion [g] (taxi_sim.peaks), None: 0.4 g
    name: str = ""
    description: str = ""
    path: str = ""
    source: str = field(default="", repr=False)
    lines: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        # A safety net for values set in code or from the command line (with_); a file's
        # values were checked by load_scenario first, with their lines.
        def fail(attr, reason):
            return InputError(reason, key=attr)

        _check_values(self, fail)

    def with_(self, **changes) -> "Scenario":
        """A copy with some attributes changed (checked as on loading)."""
        return replace(self, **changes)

    def where(self, key: str) -> dict:
        """``file``, ``key``, ``line`` of a key path of the scenario file, for an :class:`InputError`."""
        return dict(file=self.path or None, key=key, line=self.lines.get(key))


def _finite(value) -> bool:
    """A real number (not a boolean), finite."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)


def _samples(duration: float, rate: float) -> int:
    """Output samples of a run, t = 0 included (as :func:`taxi_sim.simulation.simulate` takes them)."""
    return int(math.floor(duration * rate + 1e-9)) + 1


def _show_rate(rate: float) -> str:
    for scale, unit in ((1e6, "MHz"), (1e3, "kHz")):
        if rate >= scale:
            return f"{rate / scale:,.6g} {unit}"
    return f"{rate:.6g} Hz"


def check_output_rate(rate: float, duration: float, fail=None) -> float:
    """Check an output rate [Hz] against the run's duration [s]; return it.

    Accepted: finite and positive, at most :data:`MAX_OUTPUT_RATE` (a sample
    interval of 1 us or more), at least one sample after t = 0 and at most
    :data:`MAX_SAMPLES` samples in all.

    Parameters
    ----------
    fail : callable, optional
        ``fail(reason) -> InputError``; by default the error names ``--rate``.
    """
    fail = fail or (lambda reason: InputError(reason, key="--rate"))
    if not (_finite(rate) and rate > 0):
        raise fail(f"must be a finite frequency greater than zero, got {rate!r} Hz; expected a rate such as "
                   "'1000 Hz'")
    if rate > MAX_OUTPUT_RATE:
        raise fail(f"{_show_rate(rate)} is above {_show_rate(MAX_OUTPUT_RATE)}: a sample interval shorter than 1 us "
                   "resolves nothing the solver or the model holds; expected at most 1 MHz, typically "
                   "500-2000 Hz")
    n = _samples(duration, rate)
    if n < 2:
        raise fail(f"{_show_rate(rate)} gives no sample after t = 0 in a {duration:g} s run; expected at least "
                   f"{_show_rate(1.0 / duration)}")
    if n > MAX_SAMPLES:
        raise fail(f"{_show_rate(rate)} for {duration:g} s gives {n:,} samples, more than {MAX_SAMPLES:,} "
                   f"(~1.5 kB of MCAP each); expected at most {_show_rate(MAX_SAMPLES / duration)} for this "
                   "duration")
    return rate


def _check_values(sc: Scenario, fail) -> None:
    """Ranges of every value; ``fail(attribute, reason)`` builds the error."""
    for attr in ("speed", "duration"):
        value = getattr(sc, attr)
        if not (_finite(value) and value > 0):
            raise fail(attr, f"must be finite and greater than zero, got {value!r} (SI)")
    if not _finite(sc.start_x):
        raise fail("start_x", f"must be a finite length, got {sc.start_x!r}")
    if sc.tire_model not in TIRE_MODELS:
        raise fail("tire_model", _not_a_tire_model(sc.tire_model))
    check_output_rate(sc.output_rate, sc.duration, lambda reason: fail("output_rate", reason))
    check_tolerances(sc.rtol, sc.atol, fail)
    if sc.max_step is not None:
        if not (_finite(sc.max_step) and sc.max_step > 0):
            raise fail("max_step", f"must be a finite time greater than zero, got {sc.max_step!r}")
        if sc.max_step < MIN_MAX_STEP:
            raise fail("max_step", f"{sc.max_step:g} s is below {MIN_MAX_STEP:g} s, the floor of the solver's own "
                                   "step bound: the run would take millions of steps per second simulated; "
                                   "expected a time such as '1 ms', or leave it out (bounded from the profile)")


def check_tolerances(rtol, atol, fail) -> None:
    """rtol in [:data:`MIN_RTOL`, :data:`MAX_RTOL`), atol finite and positive."""
    for attr, value in (("rtol", rtol), ("atol", atol)):
        if not _finite(value):
            raise fail(attr, f"expected a finite number, got {value!r}")
        if not value > 0:
            raise fail(attr, f"must be greater than zero, got {value!r}; expected a number such as "
                             f"{DEFAULT_RTOL if attr == 'rtol' else DEFAULT_ATOL:g}")
    if rtol >= MAX_RTOL:
        raise fail("rtol", f"{rtol} is too loose to mean anything; use 1e-3 or tighter")
    if rtol < MIN_RTOL:
        raise fail("rtol", f"{rtol:g} is tighter than double precision can resolve; expected at least "
                           f"{MIN_RTOL:.2g} (100 x machine epsilon), typically 1e-6")


def load_scenario(path) -> Scenario:
    """Read a scenario file; paths inside are relative to it.

    Raises
    ------
    InputError
        Unknown or missing keys, bad units, a non-positive speed or duration,
        an output rate the run cannot sample (see :func:`check_output_rate`),
        tolerances or a max_step out of range, a missing aircraft or runway
        file, an output path that cannot be a file, a tire model that is
        neither 'pneumatic' nor 'spring'.
    """
    sec = load_yaml(path, "scenario file")
    sec.check_keys(_TOP, _REQUIRED)
    lines = {}

    def note(section, key):
        lines[section.keypath(key)] = section.line(key)

    for key in _TOP:
        if key in sec:
            note(sec, key)
    for key in ("aircraft", "runway"):
        p = sec.path_value(key)
        if not p.exists():
            raise sec.error(key, f"file {str(p)!r} does not exist; expected a path to the {key} file, relative "
                                 "to the scenario file's folder")
        if p.is_dir():
            raise sec.error(key, f"{str(p)!r} is a folder; expected a path to the {key} file (YAML), relative "
                                 "to the scenario file's folder")
    start_x = sec.quantity("start_x", "length")
    motion, criterion = _motion_and_criterion(sec, start_x)
    speed = float(motion.speed(0.0)) if motion is not None else sec.quantity("speed", "speed", positive=True)
    duration = sec.quantity("duration", "time", positive=True)
    tire_model = sec.string("tire_model", "pneumatic")
    if tire_model not in TIRE_MODELS:
        raise sec.error("tire_model", _not_a_tire_model(tire_model))

    out_path, rate = None, DEFAULT_RATE
    if "output" in sec:
        out = sec.section("output")
        out.check_keys(("path", "rate"))
        for key in ("path", "rate"):
            if key in out:
                note(out, key)
        out_path = out.path_value("path", None)
        if out_path is not None:
            _check_output_path(out_path, out)
        rate = out.quantity("rate", "frequency", DEFAULT_RATE, positive=True)
        where = "rate" if "rate" in out else None
        check_output_rate(rate, duration, lambda reason: out.error(where, reason + (
            "" if where else f" (the default output.rate, {DEFAULT_RATE:g} Hz)")))
    else:
        check_output_rate(rate, duration, lambda reason: sec.error("duration", reason + (
            f" (the default output rate, {DEFAULT_RATE:g} Hz)")))

    rtol, atol, max_step = DEFAULT_RTOL, DEFAULT_ATOL, None
    if "solver" in sec:
        sol = sec.section("solver")
        sol.check_keys(("rtol", "atol", "max_step"))
        for key in ("rtol", "atol", "max_step"):
            if key in sol:
                note(sol, key)
        rtol = sol.number("rtol", DEFAULT_RTOL)
        atol = sol.number("atol", DEFAULT_ATOL)
        check_tolerances(rtol, atol, lambda key, reason: sol.error(key, reason))
        if "max_step" in sol:
            max_step = sol.quantity("max_step", "time", positive=True)
            if max_step < MIN_MAX_STEP:
                raise sol.error("max_step", f"{sol.data['max_step']!r} is below {MIN_MAX_STEP:g} s, the floor of the "
                                            "solver's own step bound: the run would take millions of steps per "
                                            "second simulated; expected a time such as '1 ms', or leave it out "
                                            "(bounded from the profile)")

    def fail(attr, reason):  # anything the checks above let through
        key = FIELD_KEYS.get(attr, attr)
        return InputError(reason, file=str(path), key=key, line=lines.get(key))

    values = dict(aircraft=sec.path_value("aircraft"), runway=sec.path_value("runway"), speed=speed, start_x=start_x,
                  duration=duration, tire_model=tire_model, output_path=out_path, output_rate=rate, rtol=rtol,
                  atol=atol, max_step=max_step, name=sec.string("name", Path(path).stem),
                  description=sec.string("description", ""), path=str(path),
                  source=Path(path).read_text(encoding="utf-8"), lines=lines, motion=motion, criterion=criterion)
    _check_values(SimpleNamespace(**values), fail)
    return Scenario(**values)


def _motion_and_criterion(sec, start_x):
    """The ``motion`` and ``criterion`` keys, read by taxi_sim.motion and taxi_sim.peaks."""
    from .motion import motion_from_section
    from .peaks import parse_criterion

    motion = criterion = None
    if "motion" in sec:
        if "speed" in sec:
            raise sec.error("speed", "give either speed (constant) or motion (a speed profile), not both")
        from .aircraft import load_aircraft

        motion = motion_from_section(sec.section("motion"), start_x, lambda: load_aircraft(sec.path_value("aircraft")))
    elif "speed" not in sec:
        raise sec.error(None, "missing key 'speed' (or 'motion', a speed profile)")
    if "criterion" in sec:
        try:
            criterion = parse_criterion(sec.data["criterion"])
        except ValueError as exc:
            raise sec.error("criterion", f"{exc}; expected e.g. '0.4 g'") from None
    return motion, criterion


def _check_output_path(p: Path, out) -> None:
    if p.is_dir():
        raise out.error("path", f"{str(p)!r} is a folder; expected an MCAP file name such as 'out/run.mcap'")
    if p.suffix.lower() != ".mcap":
        raise out.error("path", f"{str(p)!r} does not end in .mcap; expected an MCAP file name such as "
                                "'out/run.mcap'")
    for parent in p.parents:
        if parent.exists():
            if not parent.is_dir():
                raise out.error("path", f"{str(parent)!r} is a file, so {str(p)!r} cannot be created; expected an "
                                        "MCAP file name in a folder")
            break


def _not_a_tire_model(value) -> str:
    close = difflib.get_close_matches(str(value), TIRE_MODELS, n=1, cutoff=0.6)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    return f"{value!r} is not one of 'pneumatic', 'spring'{hint}"


def check_tire_model(value: str, where: str = "--tire-model") -> str:
    if value not in TIRE_MODELS:
        raise InputError(_not_a_tire_model(value), key=where)
    return value


def check_start_conditions(scenario: Scenario, model) -> None:
    """What the built model can tell about the start: the aircraft must stand, not fly, and no wall in a tire.

    Called after the model is built (:func:`taxi_sim.simulation.build_model`),
    before trimming.

    Raises
    ------
    InputError
        - ``speed``: the taxi lift at the scenario speed reaches the gross weight;
        - ``start_x``: at the start position the runway surface rises above a
          wheel's axle inside its tire circle (the axle at its parked height above
          the ground under it), so the tire would stand against a wall.
    """
    from .tire import PneumaticTire

    ac = model.aircraft
    if model.lift >= ac.weight:
        a = ac.aero
        v_max = math.sqrt(2.0 * ac.weight / (a.air_density * a.wing_area * a.lift_coefficient))
        raise InputError(f"at {scenario.speed:.2f} m/s ({scenario.speed / 0.514444444444:.1f} kn) the taxi lift "
                         f"{model.lift:,.0f} N reaches the gross weight {ac.weight:,.0f} N: the aircraft would fly; "
                         f"expected a taxi speed below {v_max:.2f} m/s ({v_max / 0.514444444444:.1f} kn) with the "
                         f"aero of {Path(ac.path).name if ac.path else ac.name}", **scenario.where("speed"))
    runway = model.runway
    tires = {}
    for j, w in enumerate(ac.wheels):
        profile = runway.profile_for(float(model.wheel_y[j]))
        x = scenario.start_x + float(model.wheel_offset_x[j])
        r0, d = w.tire.outside_radius, float(model.parked_tire_deflection[j])
        height = r0 - d
        # The wheel stands on the highest ground of its parked footprint (a step's upper edge, say).
        half = math.sqrt(max(2.0 * r0 * d - d * d, 0.0))
        lo, hi = profile.limits(np.array([x - half, x + half]))
        inside = profile.z[(profile.x > x - half) & (profile.x < x + half)]
        ground = float(max(lo.max(), hi.max(), inside.max(initial=-np.inf)))
        z = ground + height
        tire = tires.setdefault(id(w.tire), PneumaticTire(w.tire))
        loads = tire.evaluate(profile.padded_x, profile.padded_z, [x], z)
        if bool(loads.surface_above_axle[0]):
            where = f" of {runway.path}" if runway.path else ""
            raise InputError(f"at the start the runway surface{where} rises above the axle of wheel {w.name!r} "
                             f"inside its tire circle (wheel at runway x = {x:.3f} m, axle at z = {z:.3f} m, its "
                             f"parked height {height:.3f} m above the highest ground of its footprint): the tire "
                             "would stand against a wall; expected a start_x that puts every wheel on level or "
                             "gently sloping ground, before or past the obstacle", **scenario.where("start_x"))
