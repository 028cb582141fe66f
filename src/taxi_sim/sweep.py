"""Parameter sweeps: many taxi runs from one sweep file, in parallel, resumable.

A sweep file (``scenarios/sweeps/*.yaml``, see docs/sweeps.md) names a base
scenario and the axes to vary (speed, start position, runway, tire model,
aircraft values by key path).  :func:`load_sweep` checks it and expands it
into :class:`Case` objects, each with a stable id; :func:`run_sweep` runs the
cases in a local process pool or on a Dask cluster, keeps one JSON record per
case (so a re-run skips finished cases) and writes ``results.csv`` (and
``results.parquet`` when pyarrow is there).

>>> sweep = load_sweep("scenarios/sweeps/benchmark-speeds.yaml")
>>> outcome = run_sweep(sweep, "out/sweep-benchmark", workers=2)
>>> outcome.rows[0]["peak_pilot_accel_g"]
"""

from __future__ import annotations

import csv
import difflib
import fnmatch
import glob
import hashlib
import itertools
import json
import os
import re
import socket
import time
from dataclasses import dataclass, field, replace
from datetime import datetime, timezone
from functools import lru_cache
from pathlib import Path

from . import __version__
from .aircraft import G0
from .errors import InputError
from .scenario import TIRE_MODELS, load_scenario
from .units import to_si
from .yamlio import Section, item_line, load_yaml

#: Aircraft values a sweep may override, by key path below ``aircraft.``, and their kind.
MASS_KEYS = {"gross_weight": "force", "mass": "mass", "cg.x": "length", "cg.y": "length",
             "cg_height": "length", "pitch_inertia": "inertia", "roll_inertia": "inertia"}
AERO_KEYS = {"air_density": "density", "wing_area": "area", "mean_chord": "length",
             "lift_coefficient": "dimensionless", "pitching_moment_coefficient": "dimensionless",
             "pitch_damping_coefficient": "dimensionless"}
STRUT_KEYS = {"x": "length", "y": "length", "unsprung_weight": "force", "unsprung_mass": "mass",
              "stroke": "length", "piston_area": "area", "air_volume_extended": "volume",
              "air_pressure_extended": "pressure", "polytropic_exponent": "dimensionless",
              "hydraulic_area": "area", "orifice_area": "area", "rebound_orifice_area": "area",
              "discharge_coefficient": "dimensionless", "oil_density": "density", "seal_friction": "force",
              "stop_stiffness": "stiffness"}
#: Keys whose value may be negative (positions, signed coefficients) or zero.
SIGNED = {"cg.x", "cg.y", "x", "y", "lift_coefficient", "pitching_moment_coefficient",
          "pitch_damping_coefficient"}
NONNEGATIVE = {"wing_area", "mean_chord", "hydraulic_area", "seal_friction"}
#: Short SI unit of each kind, for CSV column names.
COLUMN_UNITS = {"length": "m", "force": "N", "mass": "kg", "inertia": "kg_m2", "area": "m2", "volume": "m3",
                "pressure": "Pa", "density": "kg_m3", "stiffness": "N_per_m", "dimensionless": "",
                "speed": "mps"}
#: Scenario axes with a quantity value: kind and CSV column.
SCENARIO_AXES = {"speed": ("speed", "speed_mps"), "start_x": ("length", "start_x_m")}
TOP_KEYS = ("name", "description", "base", "mode", "axes", "start_x", "duration", "output", "solver")
MAX_CASES = 100_000
CONNECT_TIMEOUT_S = 5
TEXT_COLUMNS = ("case_id", "runway", "tire_model", "status", "error")


# ============================================================================ the sweep file
@dataclass(frozen=True)
class Axis:
    """One swept quantity: its key, values (SI floats, runway Paths or tire-model names) and labels."""

    key: str
    values: tuple
    labels: tuple
    kind: str = ""

    @property
    def column(self) -> str:
        if self.key in SCENARIO_AXES:
            return SCENARIO_AXES[self.key][1]
        if self.key in ("runway", "tire_model"):
            return self.key
        unit = COLUMN_UNITS[self.kind]
        return f"{self.key}_{unit}" if unit else self.key


@dataclass(frozen=True)
class Case:
    """One run of a sweep.

    Attributes
    ----------
    index : int
        Position in the sweep (product order: the last axis varies fastest).
    id : str
        ``<labels of the swept values>_<8 hex digits of the definition hash>``.
    scenario : Scenario
        The run, with absolute file paths.
    aircraft_overrides : tuple of (str, float)
        ``('aircraft.mass.cg.x', -22.6)``, SI, applied by :func:`apply_overrides`.
    inputs : dict
        CSV column -> value of the case's inputs (SI; runway by name).
    definition : dict
        Everything that decides the run (the hashed text), values to 12 digits.
    digest : str
        SHA-256 of the definition (hex).
    """

    index: int
    id: str
    scenario: object
    aircraft_overrides: tuple
    inputs: dict
    definition: dict = field(repr=False)
    digest: str = field(repr=False)


@dataclass(frozen=True)
class Sweep:
    """A checked sweep file and its cases."""

    path: str
    name: str
    mode: str
    axes: tuple
    cases: tuple
    description: str = ""


def load_sweep(path) -> Sweep:
    """Read and check a sweep file and expand it into cases.

    Raises
    ------
    InputError
        Unknown keys or axes (with a did-you-mean), bad units, an empty axis,
        a runway glob that matches nothing, zip axes of different lengths, an
        aircraft key path that does not exist, a value the loaders would refuse.
    """
    from .aircraft import load_aircraft

    sec = load_yaml(path, "sweep file")
    sec.check_keys(TOP_KEYS, ("base", "axes"))
    base_path = sec.path_value("base")
    if not base_path.exists():
        raise sec.error("base", f"scenario file {str(base_path)!r} does not exist")
    base = load_scenario(base_path)
    base = base.with_(aircraft=base.aircraft.resolve(), runway=base.runway.resolve(), output_path=None)
    base = _scenario_overrides(sec, base)
    mode = sec.string("mode", "product", choices=("product", "zip"))
    aircraft = load_aircraft(base.aircraft)
    axes_sec = sec.section("axes")
    if not axes_sec.keys():
        raise axes_sec.error(None, "needs at least one axis (speed, start_x, runway, tire_model, aircraft.<key>)")
    axes = tuple(_axis(axes_sec, key, aircraft) for key in axes_sec.keys())
    if "start_x" in sec and "start_x" in axes_sec:
        raise sec.error("start_x", "is also an axis; give it in one place")
    relative = (_relative(sec, "start_x", "before_obstacle", "length"),
                _relative(sec, "duration", "after_obstacle", "time"))
    combos = _combinations(axes, mode, axes_sec)
    context = {"sec": sec, "relative": relative, "runways": {},
               "aircraft_sha256": _files_digest([aircraft.source] + [t.source for t in aircraft.tires().values()])}
    cases = [_make_case(index, axes, combo, base, aircraft, context) for index, combo in enumerate(combos)]
    return Sweep(path=str(path), name=sec.string("name", Path(path).stem), mode=mode, axes=axes,
                 cases=tuple(cases), description=sec.string("description", ""))


def _scenario_overrides(sec: Section, base):
    """Top-level overrides of the base scenario: start_x, a fixed duration, output.rate, solver.*."""
    changes = {}
    if "start_x" in sec and not isinstance(sec.raw("start_x"), dict):
        changes["start_x"] = sec.quantity("start_x", "length")
    if "duration" in sec and not isinstance(sec.raw("duration"), dict):
        changes["duration"] = sec.quantity("duration", "time", positive=True)
    if "output" in sec:
        out = sec.section("output")
        out.check_keys(("rate",))
        changes["output_rate"] = out.quantity("rate", "frequency", base.output_rate, positive=True)
    if "solver" in sec:
        sol = sec.section("solver")
        sol.check_keys(("rtol", "atol", "max_step"))
        changes.update(rtol=sol.number("rtol", base.rtol, positive=True),
                       atol=sol.number("atol", base.atol, positive=True))
        if "max_step" in sol:
            changes["max_step"] = sol.quantity("max_step", "time", positive=True)
    return base.with_(**changes)


def _relative(sec: Section, key: str, sub: str, kind: str):
    """``key: {sub: value}`` -> the value in SI; a plain value or no key -> None."""
    if key not in sec or not isinstance(sec.raw(key), dict):
        return None
    d = sec.section(key)
    d.check_keys((sub,), (sub,))
    return d.quantity(sub, kind, nonnegative=True)


# ---------------------------------------------------------------------------- axes
def _axis(axes: Section, key: str, aircraft) -> Axis:
    where = axes.keypath(key)
    if key in SCENARIO_AXES:
        kind = SCENARIO_AXES[key][0]
        values, labels = _quantities(axes, key, kind)
        if key == "speed" and min(values) <= 0:
            raise axes.error(key, "speeds must be greater than zero")
        return Axis(key, values, labels, kind)
    if key == "runway":
        paths = _runway_paths(axes, key)
        return Axis(key, tuple(paths), tuple(p.stem for p in paths))
    if key == "tire_model":
        items = _items(axes, key)
        for i, v in enumerate(items):
            if v not in TIRE_MODELS:
                raise InputError(f"{v!r} is not one of {', '.join(map(repr, TIRE_MODELS))}", file=axes.file,
                                 key=f"{where}[{i}]", line=item_line(items, i) or axes.line(key))
        return Axis(key, tuple(items), tuple(items))
    if key.startswith("aircraft."):
        kind = _override_kind(key, aircraft, axes)
        values, labels = _quantities(axes, key, kind)
        name = key.rsplit(".", 1)[-1]
        bad = [v for v in values if (name not in SIGNED and (v < 0 or (v == 0 and name not in NONNEGATIVE)))]
        if bad:
            raise axes.error(key, f"must be {'non-negative' if name in NONNEGATIVE else 'greater than zero'}, "
                                  f"got {bad[0]!r} (SI)")
        return Axis(key, values, labels, kind)
    known = list(SCENARIO_AXES) + ["runway", "tire_model", "aircraft.mass.gross_weight", "aircraft.mass.cg.x"]
    close = difflib.get_close_matches(key, known, n=1, cutoff=0.5)
    hint = f"; did you mean {close[0]!r}?" if close else \
        "; axes are speed, start_x, runway, tire_model and aircraft.<key path> (aircraft.mass.gross_weight, ...)"
    raise axes.error(key, f"unknown axis {key!r}{hint}")


def _items(axes: Section, key: str) -> list:
    value = axes.raw(key)
    items = value if isinstance(value, list) else [value]
    if not items:
        raise axes.error(key, "is empty; give at least one value")
    return items


def _quantities(axes: Section, key: str, kind: str) -> tuple[tuple, tuple]:
    """A list of quantities or a ``{from, to, step}`` range: (SI values, labels)."""
    where = axes.keypath(key)
    if isinstance(axes.raw(key), dict):
        rng = axes.section(key)
        rng.check_keys(("from", "to", "step"), ("from", "to", "step"))
        lo, hi, step = rng.quantity("from", kind), rng.quantity("to", kind), rng.quantity("step", kind, positive=True)
        unit = _split_quantity(rng.raw("from"))[1]  # the values are written in the unit of 'from'
        factor = to_si(f"1 {unit}", kind) if unit else 1.0
        lo, hi, step = lo / factor, hi / factor, step / factor
        if hi < lo:
            raise rng.error("to", f"must not be less than 'from' ({rng.raw('from')!r})")
        n = int((hi - lo) / step + 1e-9) + 1
        if n > MAX_CASES:
            raise rng.error("step", f"gives {n:,} values; use a larger step")
        texts = [f"{float(f'{lo + k * step:.12g}')!r} {unit}".strip() for k in range(n)]
        return tuple(to_si(t, kind) for t in texts), tuple(_label(t) for t in texts)
    items = _items(axes, key)
    values = tuple(to_si(v, kind, file=axes.file, key=f"{where}[{i}]", line=item_line(items, i) or axes.line(key))
                   for i, v in enumerate(items))
    return values, tuple(_label(v) for v in items)


def _split_quantity(text) -> tuple[str, str]:
    m = re.match(r"^\s*([-+0-9.eE]+)\s*(.*?)\s*$", str(text))
    return (m.group(1), m.group(2)) if m else (str(text), "")


def _label(value) -> str:
    """A value's text as a file-name-safe label: '60 kn' -> '60kn', '-74.5 ft' -> '-74.5ft'."""
    number, unit = _split_quantity(value)
    try:
        number = f"{float(number):g}"
    except ValueError:
        pass
    return re.sub(r"[^A-Za-z0-9.+-]+", "", f"{number}{unit}".replace("^", "").replace("/", "p")) or "x"


def _runway_paths(axes: Section, key: str) -> list[Path]:
    """Runway files and globs, relative to the sweep file, in order, without repeats."""
    items = _items(axes, key)
    root = Path(axes.file).parent
    paths: list[Path] = []
    for i, item in enumerate(items):
        where = dict(file=axes.file, key=f"{axes.keypath(key)}[{i}]", line=item_line(items, i) or axes.line(key))
        if not isinstance(item, str):
            raise InputError(f"expected a runway file or a glob, got {item!r}", **where)
        pattern = item if Path(item).is_absolute() else str(root / item)
        found = sorted(glob.glob(pattern)) if glob.has_magic(item) else [pattern]
        if not found:
            raise InputError(f"the glob {item!r} matches no file", **where)
        for f in found:
            p = Path(f).resolve()
            if not p.is_file():
                raise InputError(f"runway file {item!r} does not exist", **where)
            if p not in paths:
                paths.append(p)
    return paths


def _combinations(axes, mode, axes_sec) -> list[tuple]:
    if mode == "product":
        n = 1
        for a in axes:
            n *= len(a.values)
        if n > MAX_CASES:
            raise axes_sec.error(None, f"the product of the axes has {n:,} cases (at most {MAX_CASES:,})")
        return list(itertools.product(*(range(len(a.values)) for a in axes)))
    lengths = {len(a.values) for a in axes} - {1}
    if len(lengths) > 1:
        sizes = ", ".join(f"{a.key} {len(a.values)}" for a in axes)
        raise axes_sec.error(None, f"mode 'zip' needs axes of equal length (or of one value); got {sizes}")
    n = lengths.pop() if lengths else 1
    return [tuple(0 if len(a.values) == 1 else k for a in axes) for k in range(n)]


# ---------------------------------------------------------------------------- aircraft overrides
def _override_paths(aircraft) -> list[str]:
    paths = [f"aircraft.mass.{k}" for k in MASS_KEYS] + [f"aircraft.aero.{k}" for k in AERO_KEYS]
    return paths + [f"aircraft.struts.{s.name}.{k}" for s in aircraft.struts for k in STRUT_KEYS]


def _override_kind(key: str, aircraft, sec: Section) -> str:
    """The kind of an aircraft key path; InputError with a did-you-mean when it does not exist."""
    parts = key.split(".")
    kind = None
    if parts[1:2] == ["mass"]:
        kind = MASS_KEYS.get(".".join(parts[2:]))
    elif parts[1:2] == ["aero"] and len(parts) == 3:
        kind = AERO_KEYS.get(parts[2])
    elif parts[1:2] == ["struts"] and len(parts) >= 4:
        pattern = ".".join(parts[2:-1])
        if parts[-1] in STRUT_KEYS and any(fnmatch.fnmatchcase(s.name, pattern) for s in aircraft.struts):
            kind = STRUT_KEYS[parts[-1]]
    if kind is None:
        close = difflib.get_close_matches(key, _override_paths(aircraft), n=1, cutoff=0.6)
        hint = f"; did you mean {close[0]!r}?" if close else \
            ("; overridable: aircraft.mass.<key>, aircraft.aero.<key>, aircraft.struts.<name or glob>.<key> "
             "(see docs/sweeps.md)")
        raise sec.error(key, f"the aircraft {aircraft.name!r} has no value {key!r}{hint}")
    return kind


def apply_overrides(aircraft, overrides):
    """The aircraft with values replaced (``dataclasses.replace``), SI.

    Parameters
    ----------
    aircraft : Aircraft
    overrides : sequence of (str, float)
        Key paths as in a sweep file (``aircraft.mass.gross_weight``,
        ``aircraft.struts.main-*.air_pressure_extended``) and SI values.

    Returns
    -------
    Aircraft
        Moving the CG moves a ``cg`` station that sat at the CG with it. The
        aircraft's ``source`` text gets the overrides appended as comments, so
        an MCAP file's attachment says what was run.

    Raises
    ------
    InputError
        A strut whose air volume no longer exceeds piston area x stroke.
    """
    note = []
    for key, value in overrides:
        parts = key.split(".")[1:]
        if parts[0] == "mass":
            name = ".".join(parts[1:])
            if name in ("cg.x", "cg.y"):
                attr = "cg_" + name[-1]
                old = (aircraft.cg_x, aircraft.cg_y)
                aircraft = replace(aircraft, **{attr: value})
                stations = dict(aircraft.stations)
                if "cg" in stations and all(abs(a - b) < 1e-3 for a, b in zip(stations["cg"], old)):
                    stations["cg"] = (aircraft.cg_x, aircraft.cg_y)
                aircraft = replace(aircraft, stations=stations)
            else:
                aircraft = replace(aircraft, **{"mass" if name in ("gross_weight", "mass") else name:
                                                value / G0 if name == "gross_weight" else value})
        elif parts[0] == "aero":
            aircraft = replace(aircraft, aero=replace(aircraft.aero, **{parts[1]: value}))
        else:
            pattern, name = ".".join(parts[1:-1]), parts[-1]
            aircraft = replace(aircraft, struts=tuple(_strut_with(s, name, value, key)
                                                      if fnmatch.fnmatchcase(s.name, pattern) else s
                                                      for s in aircraft.struts))
        note.append(f"#   {key}: {value!r} (SI)")
    if note:
        aircraft = replace(aircraft, source=aircraft.source + "\n# taxi-sim sweep overrides:\n" + "\n".join(note) + "\n")
    return aircraft


def _strut_with(strut, name, value, key):
    if name in ("x", "y"):
        return replace(strut, **{name: value})
    if name in ("unsprung_weight", "unsprung_mass"):
        return replace(strut, unsprung_mass=value / G0 if name == "unsprung_weight" else value)
    oleo = replace(strut.oleo, **{name: value})
    if not oleo.piston_area * oleo.stroke < oleo.air_volume_extended:
        raise InputError(f"gives strut {strut.name!r} an air volume at full extension that does not exceed "
                         "piston_area x stroke", key=key)
    if oleo.discharge_coefficient > 1:
        raise InputError("a discharge coefficient must be at most 1", key=key)
    return replace(strut, oleo=oleo)


# ---------------------------------------------------------------------------- cases
def _make_case(index, axes, combo, base, aircraft, context) -> Case:
    from .runway import load_runway

    sec, runways = context["sec"], context["runways"]
    changes, overrides = {}, []
    for axis, k in zip(axes, combo):
        value = axis.values[k]
        if axis.key in SCENARIO_AXES or axis.key in ("runway", "tire_model"):
            changes[axis.key] = value
        else:
            overrides.append((axis.key, value))
    scenario = base.with_(**changes)
    try:
        ac = apply_overrides(aircraft, overrides)
    except InputError as exc:  # say where in the sweep file
        raise InputError(exc.reason, file=sec.file, key=f"axes.{exc.key}") from None
    if scenario.runway not in runways:
        rw = load_runway(scenario.runway)
        runways[scenario.runway] = rw, _files_digest([rw.source] + [Path(p).read_text(encoding="utf-8")
                                                                    for p in rw.csv_paths])
    runway, runway_sha256 = runways[scenario.runway]
    before, after = context["relative"]
    spans = runway.left.obstacles() + runway.right.obstacles()
    for key, value in (("start_x", before), ("duration", after)):
        if value is not None and not spans:
            raise sec.error(key, f"a start or duration relative to the obstacle needs one, and runway "
                                 f"{runway.name!r} has none; give a fixed {key}")
    if before is not None:
        scenario = scenario.with_(start_x=min(s for s, _ in spans) - before)
    if after is not None:
        wheelbase = ac.nose_strut.x - min(s.x for s in ac.struts)
        radius = max(w.tire.outside_radius for w in ac.wheels)
        clear = max(e for _, e in spans) + radius + wheelbase - scenario.start_x
        scenario = scenario.with_(duration=float(f"{max(clear, 0.0) / scenario.speed + after:.6g}"))
        if not scenario.duration > 0:
            raise sec.error("duration", f"the gear starts past the obstacle of {runway.name!r} and "
                                        "after_obstacle is 0: nothing to run")
    labels = [axis.labels[k] for axis, k in zip(axes, combo) if len(axis.values) > 1] or \
        [axis.labels[k] for axis, k in zip(axes, combo)]
    inputs = {"speed_mps": scenario.speed, "runway": scenario.runway.stem, "tire_model": scenario.tire_model,
              "start_x_m": scenario.start_x, "duration_s": scenario.duration}
    inputs.update({axis.column: axis.values[k] for axis, k in zip(axes, combo) if axis.key.startswith("aircraft.")})
    definition = {
        "scenario": {"speed_mps": _g(scenario.speed), "start_x_m": _g(scenario.start_x),
                     "duration_s": _g(scenario.duration), "tire_model": scenario.tire_model,
                     "output_rate_hz": _g(scenario.output_rate), "rtol": _g(scenario.rtol),
                     "atol": _g(scenario.atol), "max_step_s": None if scenario.max_step is None
                     else _g(scenario.max_step)},
        "aircraft": {"file": Path(ac.path).name, "sha256": context["aircraft_sha256"],
                     "overrides": {k: _g(v) for k, v in overrides}},
        "runway": {"file": scenario.runway.name, "sha256": runway_sha256},
    }
    digest = hashlib.sha256(json.dumps(definition, sort_keys=True).encode()).hexdigest()
    readable = "_".join(labels)[:72].strip("_")
    case_id = f"{readable}_{digest[:8]}"
    if case_id[0] in "-.":
        case_id = "c" + case_id
    scenario = scenario.with_(name=f"{Path(sec.file).stem}/{case_id}")
    return Case(index, case_id, scenario, tuple(overrides), inputs, definition, digest)


def _g(value: float) -> str:
    """A float as 12 significant digits: the same text on every machine."""
    return f"{value:.12g}"


def _files_digest(texts) -> str:
    h = hashlib.sha256()
    for t in texts:
        h.update(t.replace("\r\n", "\n").encode())
        h.update(b"\0")
    return h.hexdigest()


# ============================================================================ one case
@lru_cache(maxsize=32)
def _load(kind: str, path: str, stamp: tuple):
    from .aircraft import load_aircraft
    from .runway import load_runway

    return load_aircraft(path) if kind == "aircraft" else load_runway(path)


def _cached(kind, path):
    st = os.stat(path)
    return _load(kind, str(path), (st.st_mtime_ns, st.st_size))


def run_case(case: Case, mcap_dir: str | None = None) -> dict:
    """Run one case and return its record (never raises for a failed run).

    Parameters
    ----------
    case : Case
    mcap_dir : str, optional
        Write the case's time history to ``<mcap_dir>/<id>.mcap``.

    Returns
    -------
    dict
        ``row`` (the CSV row: inputs, status, error, peaks, solver figures;
        ``cpu_s`` the CPU time of the whole case, loading the files, building
        the model and writing the MCAP file included, ``sim_cpu_s`` that of
        trim and integration, ``wall_s`` the run's real time),
        ``worker``, ``started_utc``, ``finished_utc``.  A run whose status is
        'failed', bad input found only when the case is built (a start too
        close to the profile's end, say) or any exception gives status
        'failed' and the error text; peaks of a failed run cover the run up
        to the fault (``t_end_s``).
    """
    from .errors import SimulationError
    from .simulation import build_model, simulate
    from .sinks import McapSink

    started, cpu0 = _now(), time.process_time()
    row = {"case_id": case.id, "status": "failed", "error": "", **case.inputs}
    sink = None
    try:
        sc = case.scenario
        aircraft = apply_overrides(_cached("aircraft", sc.aircraft), case.aircraft_overrides)
        model = build_model(sc, aircraft=aircraft, runway=_cached("runway", sc.runway))
        if mcap_dir:
            sink = McapSink(Path(mcap_dir) / f"{case.id}.mcap")
        result = simulate(sc, model=model, sinks=[sink] if sink else [], keep=False)
        row.update(status=result.status, error=result.reason)
        row.update(_peak_columns(result, aircraft))
    except Exception as exc:  # noqa: BLE001 - a case's error is recorded, the sweep goes on
        if sink is not None and isinstance(exc, SimulationError):
            sink.abort("failed", str(exc))
        row["error"] = str(exc) if isinstance(exc, (InputError, SimulationError)) else f"{type(exc).__name__}: {exc}"
    row["cpu_s"] = time.process_time() - cpu0
    return {"row": row, "worker": f"{socket.gethostname()}:{os.getpid()}", "started_utc": started,
            "finished_utc": _now()}


def _peak_columns(result, aircraft) -> dict:
    p, st, m = result.peaks, result.stats, result.model
    static = {n: float(result.trim.tire_vertical[m.wheel_strut == i].sum()) for i, n in enumerate(m.strut_names)}
    cols = {f"peak_{name}_accel_g": g for name, g in p["stations_accel_g"].items()}
    nose = aircraft.nose_strut.name
    mains = [s.name for s in aircraft.struts if s.name != nose]
    for gear, names in (("nose_gear", [nose]), ("main_gear", mains)):
        if names:  # over the gear's struts: the largest peak (and which strut), static load and drag
            top = max(names, key=lambda n: p["struts"][n]["max_vertical_N"])
            cols.update({f"{gear}.strut": top, f"{gear}.max_vertical_N": p["struts"][top]["max_vertical_N"],
                         f"{gear}.static_vertical_N": max(static[n] for n in names),
                         f"{gear}.max_abs_drag_N": max(p["struts"][n]["max_abs_drag_N"] for n in names)})
    cols["any_strut_bottomed"] = any(d["bottomed"] for d in p["struts"].values())
    cols["any_tire_bottomed"] = any(d["tire_bottomed"] for d in p["wheels"].values())
    cols["any_wheel_hop"] = any(d["hop"] for d in p["wheels"].values())
    for name, d in p["struts"].items():
        cols[f"strut.{name}.static_vertical_N"] = static[name]
        for q in ("max_vertical_N", "min_vertical_N", "max_abs_drag_N", "min_stroke_m", "max_stroke_m",
                  "bottomed", "topped_out"):
            cols[f"strut.{name}.{q}"] = d[q]
    for name, d in p["wheels"].items():
        cols[f"wheel.{name}.hop"] = d["hop"]
        cols[f"wheel.{name}.tire_bottomed"] = d["tire_bottomed"]
    cols.update(sim_cpu_s=st["cpu_s"] + st["trim_cpu_s"], wall_s=st["wall_s"], steps=st["steps"],
                t_end_s=st["t_end_s"])
    return cols


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


# ============================================================================ running a sweep
@dataclass
class SweepOutcome:
    """What :func:`run_sweep` did: the rows in case order and the counts."""

    rows: list
    ran: int
    skipped: int
    failed: int
    files: list


def run_sweep(sweep: Sweep, out_dir, *, workers: int | None = None, scheduler: str | None = None,
              keep_mcap: bool = False, progress=None) -> SweepOutcome:
    """Run a sweep's cases, skipping those already done; write the results.

    Parameters
    ----------
    sweep : Sweep
    out_dir : str or Path
        ``cases/<id>.json`` (one record per case, written atomically),
        ``results.csv``, ``results.parquet`` (with pyarrow), ``mcap/<id>.mcap``.
    workers : int, optional
        Local worker processes (default: the CPU count); 1 runs the cases in
        this process.
    scheduler : str, optional
        A Dask scheduler address: run the cases on that cluster instead (the
        workers must see the input files, and with ``keep_mcap`` the output
        folder, at the same paths).
    keep_mcap : bool
        Keep each case's MCAP file.
    progress : callable, optional
        ``progress(event, **info)`` with event 'start' (total, skipped, todo,
        where) and 'case' (record, done, total, failed, left_s).

    Returns
    -------
    SweepOutcome
    """
    runner = _dask_runner(scheduler) if scheduler else _local_runner(workers)
    out = Path(out_dir).resolve()
    cases_dir = out / "cases"
    cases_dir.mkdir(parents=True, exist_ok=True)
    mcap_dir = str(out / "mcap") if keep_mcap else None
    rows, todo = {}, []
    for case in sweep.cases:
        rec = _read_record(cases_dir / f"{case.id}.json")
        ok = rec is not None and rec.get("definition_sha256") == case.digest and rec["row"]["status"] == "ok"
        if ok and (not keep_mcap or (out / "mcap" / f"{case.id}.mcap").exists()):
            rows[case.id] = rec["row"]
        else:
            todo.append(case)
    progress = progress or (lambda event, **info: None)
    progress("start", total=len(sweep.cases), skipped=len(rows), todo=len(todo), where=runner.where)
    t0, done, failed = time.perf_counter(), 0, 0
    try:
        for case, rec in runner.run(todo, mcap_dir):
            rec.update(id=case.id, index=case.index, definition_sha256=case.digest, definition=case.definition,
                       taxi_sim_version=__version__)
            _write_atomic(cases_dir / f"{case.id}.json", json.dumps(rec, indent=1, allow_nan=False,
                                                                     default=str))
            rows[case.id] = rec["row"]
            done += 1
            failed += rec["row"]["status"] != "ok"
            left = (time.perf_counter() - t0) / done * (len(todo) - done)
            progress("case", record=rec, done=done, total=len(todo), failed=failed, left_s=left)
    finally:
        ordered = [rows[c.id] for c in sweep.cases if c.id in rows]
        files = write_results(ordered, out)
    return SweepOutcome(ordered, ran=done, skipped=len(sweep.cases) - len(todo),
                        failed=sum(r["status"] != "ok" for r in ordered), files=files)


def _read_record(path: Path):
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


class _local_runner:
    """Cases in this process (1 worker) or in a 'spawn' process pool (safe with numba)."""

    def __init__(self, workers):
        self.workers = workers or os.cpu_count() or 1
        if self.workers < 1:
            raise InputError("must be at least 1", key="--workers")
        self.where = "in this process" if self.workers == 1 else f"in {self.workers} local worker processes"

    def run(self, cases, mcap_dir):
        if self.workers == 1 or len(cases) <= 1:
            for case in cases:
                yield case, run_case(case, mcap_dir)
            return
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        pool = ProcessPoolExecutor(min(self.workers, len(cases)), mp_context=multiprocessing.get_context("spawn"))
        try:
            futures = {pool.submit(run_case, c, mcap_dir): c for c in _longest_first(cases)}
            for f in as_completed(futures):
                yield futures[f], _outcome(f, futures[f])
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


class _dask_runner:
    """Cases on a Dask cluster (``dask.distributed.Client(address)``)."""

    def __init__(self, address):
        try:
            from dask.distributed import Client
        except ImportError:
            raise InputError("needs dask.distributed, which is not installed: pip install 'taxi-sim[dask]'",
                             key="--scheduler") from None
        try:
            self.client = Client(address, timeout=CONNECT_TIMEOUT_S)
        except Exception as exc:  # noqa: BLE001 - OSError, TimeoutError, ValueError for a bad address
            raise InputError(f"cannot reach the Dask scheduler at {address!r} within {CONNECT_TIMEOUT_S} s "
                             f"({type(exc).__name__}: {exc})".replace("\n", " "), key="--scheduler") from None
        n = len(self.client.scheduler_info().get("workers", {}))
        self.where = f"on the Dask cluster at {address} ({n} workers)"

    def run(self, cases, mcap_dir):
        from dask.distributed import as_completed

        try:
            futures = {self.client.submit(run_case, c, mcap_dir, pure=False): c for c in _longest_first(cases)}
            for f in as_completed(futures):
                yield futures[f], _outcome(f, futures[f])
        finally:
            self.client.close()


def _longest_first(cases):
    """The longest runs first, so that no long case is left running alone at the end."""
    return sorted(cases, key=lambda c: -c.scenario.duration * c.scenario.output_rate)


def _outcome(future, case) -> dict:
    """A future's record, or a failed record when the worker itself died."""
    try:
        return future.result()
    except Exception as exc:  # noqa: BLE001 - a dead worker process, a lost connection
        row = {"case_id": case.id, "status": "failed", "error": f"worker failed: {type(exc).__name__}: {exc}",
               **case.inputs}
        return {"row": row, "worker": "", "started_utc": "", "finished_utc": _now()}


# ============================================================================ results
#: Columns that close every row, in this order.
TAIL_COLUMNS = ("cpu_s", "sim_cpu_s", "wall_s", "steps", "t_end_s")


def columns(rows) -> list[str]:
    """CSV columns: the union of the rows' keys in order of first appearance, the solver figures last."""
    cols = [k for k in dict.fromkeys(k for r in rows for k in r) if k not in TAIL_COLUMNS]
    return cols + [k for k in TAIL_COLUMNS if any(k in r for r in rows)]


def write_results(rows, out_dir) -> list[Path]:
    """``results.csv`` (SI; blank for a value a failed case lacks) and ``results.parquet`` with pyarrow."""
    out = Path(out_dir)
    cols = columns(rows)
    path = out / "results.csv"
    tmp = out / ".results.csv.tmp"
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=cols, restval="", lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    os.replace(tmp, path)
    files = [path]
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        (out / "results.parquet").unlink(missing_ok=True)  # never leave a stale one beside a new CSV
        return files
    table = pa.Table.from_pylist([{k: r.get(k) for k in cols} for r in rows])
    pq.write_table(table, out / "results.parquet")
    return files + [out / "results.parquet"]


def read_results(path) -> list[dict]:
    """Rows of a ``results.csv``: numbers as floats, True/False as bools, blanks as None."""
    def value(text):
        if text == "":
            return None
        if text in ("True", "False"):
            return text == "True"
        try:
            return float(text)
        except ValueError:
            return text

    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = [{k: v if k in TEXT_COLUMNS or k.endswith(".strut") else value(v)
                     for k, v in r.items()} for r in csv.DictReader(f)]
    except FileNotFoundError:
        raise InputError("no such file", file=str(path)) from None
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(f"cannot read the results: {exc}", file=str(path)) from None
    if not rows or not {"case_id", "speed_mps", "runway", "tire_model", "status"} <= set(rows[0]):
        raise InputError("not a sweep results file (it needs the columns case_id, speed_mps, runway, "
                         "tire_model, status; write one with 'taxi-sim sweep')", file=str(path))
    return rows
