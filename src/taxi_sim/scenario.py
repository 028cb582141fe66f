"""Scenario files (``scenarios/*.yaml``): what to run."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from .errors import InputError
from .yamlio import load_yaml

TIRE_MODELS = ("pneumatic", "spring")

#: Solver defaults (relative and absolute tolerance; max_step None = from the profile).
DEFAULT_RTOL = 1e-6
DEFAULT_ATOL = 1e-8
DEFAULT_RATE = 1000.0  # output samples per second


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
    name: str = ""
    description: str = ""
    path: str = ""
    source: str = field(default="", repr=False)

    def with_(self, **changes) -> "Scenario":
        return replace(self, **changes)


def load_scenario(path) -> Scenario:
    """Read a scenario file; paths inside are relative to it.

    Raises
    ------
    InputError
        Unknown or missing keys, bad units, a non-positive speed, duration,
        rate or tolerance, a tire model that is neither 'pneumatic' nor 'spring'.
    """
    sec = load_yaml(path, "scenario file")
    sec.check_keys(("name", "description", "aircraft", "runway", "speed", "start_x", "duration",
                    "tire_model", "output", "solver"), ("aircraft", "runway", "speed", "start_x", "duration"))
    out_path, rate = None, DEFAULT_RATE
    if "output" in sec:
        out = sec.section("output")
        out.check_keys(("path", "rate"))
        out_path = out.path_value("path", None)
        rate = out.quantity("rate", "frequency", DEFAULT_RATE, positive=True)
    rtol, atol, max_step = DEFAULT_RTOL, DEFAULT_ATOL, None
    if "solver" in sec:
        sol = sec.section("solver")
        sol.check_keys(("rtol", "atol", "max_step"))
        rtol = sol.number("rtol", DEFAULT_RTOL, positive=True)
        atol = sol.number("atol", DEFAULT_ATOL, positive=True)
        max_step = sol.quantity("max_step", "time", None, positive=True) if "max_step" in sol else None
        if rtol >= 0.1:
            raise sol.error("rtol", f"{rtol} is too loose to mean anything; use 1e-3 or tighter")
    for key in ("aircraft", "runway"):
        p = sec.path_value(key)
        if not p.exists():
            raise sec.error(key, f"file {str(p)!r} does not exist")
    scenario = Scenario(
        aircraft=sec.path_value("aircraft"), runway=sec.path_value("runway"),
        speed=sec.quantity("speed", "speed", positive=True),
        start_x=sec.quantity("start_x", "length"),
        duration=sec.quantity("duration", "time", positive=True),
        tire_model=sec.string("tire_model", "pneumatic", choices=TIRE_MODELS),
        output_path=out_path, output_rate=rate, rtol=rtol, atol=atol, max_step=max_step,
        name=sec.string("name", Path(path).stem), description=sec.string("description", ""),
        path=str(path), source=Path(path).read_text(encoding="utf-8"))
    if scenario.duration * scenario.output_rate > 5e7:
        raise sec.error("output", "duration x rate exceeds 50 million samples; lower the rate")
    return scenario


def check_tire_model(value: str, where: str = "--tire-model") -> str:
    if value not in TIRE_MODELS:
        raise InputError(f"{value!r} is not one of 'pneumatic', 'spring'", key=where)
    return value
