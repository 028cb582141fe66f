"""``taxi-sim check``: load and check input files without running; a scenario through its start checks."""

from __future__ import annotations

import sys
from pathlib import Path

from ..errors import InputError, SimulationError

#: What each kind of file is told by: keys only that kind has at its top level.
KIND_KEYS = (
    ("scenario", {"aircraft", "runway"}),
    ("aircraft", {"struts", "wheels"}),
    ("tire", {"outside_radius", "inflation_pressure"}),
    ("runway", {"points", "features", "csv", "left", "right", "length_unit"}),
)
KINDS_WORDS = "sweep, scenario, aircraft, tire or runway"
YAML_ENDINGS = (".yaml", ".yml")


def register(sub) -> None:
    """Add ``check``."""
    c = sub.add_parser("check", help="validate input files without running",
                       description="Load and check YAML input files: sweep, scenario, aircraft, tire and runway "
                                   "files (the kind is told from the keys). A scenario is checked with its "
                                   "aircraft and runway, through the rigging of the gear, the start checks "
                                   "(no wheel against a wall, the aircraft on the ground) and the trim, so a "
                                   "run that cannot start fails here. A runway's CSV profile is checked through "
                                   "the runway file that names it.")
    c.add_argument("files", nargs="+")
    c.set_defaults(func=cmd_check)


def cmd_check(args) -> int:
    from . import CONSOLE

    if CONSOLE:  # a check evaluates the forces about a hundred times: numba's start-up would cost more
        from .. import kernels

        if not kernels.precompiled():  # the kernels compiled at install cost less still
            kernels.use_python()
    bad = 0
    for f in args.files:
        try:
            kind = guess_kind(f)
            cases = load_kind(kind, f)
            detail = f", {cases} cases" if kind == "sweep" else f"; {cases}" if cases else ""
            print(f"{f}: ok ({kind}{detail})")
        except InputError as exc:
            print(f"taxi-sim: error: {exc}", file=sys.stderr)
            bad += 1
    return 2 if bad else 0


def guess_kind(path) -> str:
    """The kind of an input file, from its ending and its top-level keys."""
    from ..inputs.yamlio import load_yaml

    ending = Path(path).suffix.lower()
    if ending not in YAML_ENDINGS:
        hint = (" (a runway profile: it is checked through the runway YAML file whose 'csv' key names it)"
                if ending in (".csv", ".txt", ".erd") else "")
        raise InputError(f"check takes YAML files ({KINDS_WORDS}; ending in .yaml or .yml), not a "
                         f"{ending or 'no-ending'} file{hint}", file=str(path))
    keys = set(load_yaml(path).keys())
    if "base" in keys and "axes" in keys:
        return "sweep"
    for kind, marks in KIND_KEYS:
        if marks & keys:
            return kind
    raise InputError(f"cannot tell what kind of file this is ({KINDS_WORDS}): it has none of their keys",
                     file=str(path))


def load_kind(kind, path):
    """Load ``path`` as ``kind`` with every check; a sweep's case count, an aircraft's or a scenario's weight,
    CG and loading (taxi_sim.aircraft.loading.describe)."""
    from ..aircraft.loading import describe

    if kind == "sweep":
        from ..sweep import load_sweep

        return len(load_sweep(path).cases)
    if kind == "scenario":
        return describe(check_scenario(path).aircraft)
    if kind == "aircraft":
        from ..aircraft import load_aircraft

        ac = load_aircraft(path)
        cases = ac.loading_plan.cases if ac.loading_plan is not None else {}
        return describe(ac) + (f"; loading cases: {', '.join(cases)}" if cases else "")
    elif kind == "tire":
        from ..tire import load_tire

        load_tire(path)
    else:
        from ..runway import load_runway

        load_runway(path)
    return None


def check_scenario(path):
    """A scenario as ``run`` would start it: load, build (start checks), trim; the model."""
    from ..inputs.scenario import load_scenario
    from ..dynamics.simulation import build_model
    from ..dynamics.trim import trim

    scenario = load_scenario(path)
    model = build_model(scenario)
    try:
        trim(model)
    except SimulationError as exc:
        raise InputError(f"the run cannot start: {exc}", file=str(path)) from None
    return model
