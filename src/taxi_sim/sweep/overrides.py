"""Aircraft values a sweep may override, by key path, and applying them to an aircraft."""

from __future__ import annotations

import difflib
import fnmatch
from dataclasses import replace

from ..aircraft import G0
from ..errors import InputError
from ..yamlio import Section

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


def override_paths(aircraft) -> list[str]:
    paths = [f"aircraft.mass.{k}" for k in MASS_KEYS] + [f"aircraft.aero.{k}" for k in AERO_KEYS]
    return paths + [f"aircraft.struts.{s.name}.{k}" for s in aircraft.struts for k in STRUT_KEYS]


def override_kind(key: str, aircraft, sec: Section) -> str:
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
        close = difflib.get_close_matches(key, override_paths(aircraft), n=1, cutoff=0.6)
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
