"""The aircraft description: mass properties, stations, aerodynamics, struts, wheels, modes.

Plain SI dataclasses (the physics core reads only these) and the loader of
``aircraft/*.yaml``.  Axes: x forward, y to the left, z up, from any fixed
datum; see docs/aircraft-format.md.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .tire.params import TireParameters, load_tire
from .yamlio import load_yaml

G0 = 9.80665  # standard gravity [m/s^2]
STANDARD_ATMOSPHERE = 101325.0  # [Pa]

#: Accepted range of a strut's polytropic exponent: isothermal (1.0) to the adiabatic exponent of a
#: monatomic gas (5/3); nitrogen or air in an oleo lie between 1.0 and 1.4.
POLYTROPIC_RANGE = (1.0, 5.0 / 3.0)


@dataclass(frozen=True)
class Oleo:
    """An oleo-pneumatic shock absorber (SI). Stroke s is compression positive."""

    stroke: float                   # full stroke: bottoming stop at s = stroke [m]
    piston_area: float              # A_a [m^2]
    air_volume_extended: float      # V0 at s = 0 [m^3]
    air_pressure_extended: float    # gauge at s = 0 [Pa]
    polytropic_exponent: float = 1.3
    hydraulic_area: float = 0.0     # A_h [m^2]
    orifice_area: float = 1.0       # A_n, compression [m^2]
    rebound_orifice_area: float | None = None
    discharge_coefficient: float = 0.9
    oil_density: float = 850.0
    seal_friction: float = 0.0      # Coulomb magnitude [N]
    stop_stiffness: float | None = None   # top-out and bottoming stops [N/m]; default from the strut
    atmospheric_pressure: float = STANDARD_ATMOSPHERE
    # Read by taxi_sim.kernels.strut (the strut force law); the defaults give the 0.1 behaviour.
    metering_pin: tuple = ()        # ((stroke, compression orifice area, rebound area or None), ...) [m, m^2]
    servicing: str = "extended"     # 'isothermal': reference state at the parked stroke; 'extended': at s = 0
    bearing_friction_coefficient: float = 0.0
    bearing_spacing_extended: float = 0.0      # b0 [m]
    axle_below_bearing_extended: float = 0.0   # L0 [m]

    def air_force(self, s):
        """Polytropic air spring force [N] (DESIGN.md, Aircraft)."""
        p0 = self.air_pressure_extended + self.atmospheric_pressure
        v = self.air_volume_extended - self.piston_area * np.asarray(s, dtype=float)
        return self.piston_area * (p0 * (self.air_volume_extended / v) ** self.polytropic_exponent
                                   - self.atmospheric_pressure)

    def air_pressure(self, s):
        """Gauge air pressure [Pa] at stroke s."""
        return self.air_force(s) / self.piston_area

    def stroke_at_air_force(self, force: float) -> float:
        """The stroke whose air force is ``force`` (inverse of the polytropic law)."""
        p0 = self.air_pressure_extended + self.atmospheric_pressure
        ratio = (force / self.piston_area + self.atmospheric_pressure) / p0
        return float(self.air_volume_extended / self.piston_area * (1.0 - ratio ** (-1.0 / self.polytropic_exponent)))


@dataclass(frozen=True)
class Strut:
    name: str
    x: float
    y: float
    unsprung_mass: float
    oleo: Oleo


@dataclass(frozen=True)
class Wheel:
    name: str
    strut: str
    y_offset: float
    tire: TireParameters


@dataclass(frozen=True)
class Mode:
    name: str
    frequency: float        # [Hz]
    damping_ratio: float
    generalized_mass: float  # [kg]
    strut_shape: dict        # strut name -> vertical displacement per unit q
    station_shape: dict      # station name -> value


@dataclass(frozen=True)
class Aero:
    air_density: float = 1.225
    wing_area: float = 0.0
    mean_chord: float = 0.0
    lift_coefficient: float = 0.0
    pitching_moment_coefficient: float = 0.0
    pitch_damping_coefficient: float = 0.0


@dataclass(frozen=True)
class Aircraft:
    """A whole aircraft, SI."""

    name: str
    mass: float
    cg_x: float
    cg_y: float
    cg_height: float
    pitch_inertia: float
    roll_inertia: float
    stations: dict            # name -> (x, y)
    aero: Aero
    struts: tuple
    wheels: tuple
    modes: tuple
    description: str = ""
    source: str = field(default="", repr=False)
    path: str = ""

    @property
    def weight(self) -> float:
        return self.mass * G0

    def strut_index(self, name: str) -> int:
        return [s.name for s in self.struts].index(name)

    @property
    def nose_strut(self) -> Strut:
        """The most forward strut."""
        return max(self.struts, key=lambda s: s.x)

    def tires(self) -> dict:
        """Distinct tire files: path -> TireParameters."""
        return {w.tire.path or w.tire.name: w.tire for w in self.wheels}

    @property
    def sprung_mass(self) -> float:
        """The gross mass less the struts' unsprung masses [kg]: what the oleos carry."""
        return self.mass - sum(s.unsprung_mass for s in self.struts)


def parked_strut_loads(aircraft: Aircraft) -> np.ndarray:
    """Oleo loads [N] of the parked aircraft (no lift), one per strut.

    The airframe on more than three struts is statically indeterminate; these
    are the loads of a rigid airframe on equal-stiffness struts (linear in
    strut x and y), which balance the sprung weight, pitch and roll: the
    least-norm solution, as :meth:`taxi_sim.model.AircraftModel.static_strut_loads`.
    """
    dx = np.array([s.x - aircraft.cg_x for s in aircraft.struts])
    dy = np.array([s.y - aircraft.cg_y for s in aircraft.struts])
    A = np.vstack([np.ones(len(dx)), dx, dy])
    rhs = np.array([aircraft.sprung_mass * G0, 0.0, 0.0])
    return A.T @ np.linalg.lstsq(A @ A.T, rhs, rcond=None)[0]


_TOP = ("name", "description", "mass", "stations", "aero", "struts", "wheels", "modes")
_MASS = ("gross_weight", "mass", "cg", "cg_height", "pitch_inertia", "roll_inertia")
_STRUT = ("x", "y", "unsprung_weight", "unsprung_mass", "stroke", "piston_area", "air_volume_extended",
          "air_pressure_extended", "polytropic_exponent", "hydraulic_area", "orifice_area",
          "rebound_orifice_area", "discharge_coefficient", "oil_density", "seal_friction", "stop_stiffness",
          "description")
_AERO = ("air_density", "wing_area", "mean_chord", "lift_coefficient", "pitching_moment_coefficient",
         "pitch_damping_coefficient")


def _polytropic_exponent(s) -> float:
    n = s.number("polytropic_exponent", 1.3)
    lo, hi = POLYTROPIC_RANGE
    if not lo <= n <= hi:
        raise s.error("polytropic_exponent", f"{n!r} is outside {lo:.1f} to {hi:.2f}; expected a bare number from "
                                             "1.0 (isothermal) to 1.4 (adiabatic nitrogen or air), at most 5/3")
    return n


def _lbf(newtons: float) -> str:
    return f"{newtons:,.0f} N ({newtons / 4.4482216152605:,.0f} lbf)"


def _xy(sec, key):
    pos = sec.section(key)
    pos.check_keys(("x", "y", "z", "description"), ("x",))
    return pos.quantity("x", "length"), pos.quantity("y", "length", 0.0)


def load_aircraft(path) -> Aircraft:
    """Read and check an aircraft file (``aircraft/*.yaml``).

    Raises
    ------
    InputError
        Naming the file, key and line: unknown or missing keys, bad units,
        non-positive masses or areas, stroke limits out of order, duplicate
        names, wheels referring to missing struts or tire files.
    """
    sec = load_yaml(path, "aircraft file")
    sec.check_keys(_TOP, ("mass", "struts", "wheels"))
    m = sec.section("mass")
    m.check_keys(_MASS, ("cg", "cg_height", "pitch_inertia", "roll_inertia"))
    if ("gross_weight" in m) == ("mass" in m):
        raise m.error(None, "give exactly one of 'gross_weight' (a force, '400000 lbf') or 'mass' ('400000 lb')")
    mass = m.quantity("gross_weight", "force", positive=True) / G0 if "gross_weight" in m \
        else m.quantity("mass", "mass", positive=True)
    cg_x, cg_y = _xy(m, "cg")
    cg_height = m.quantity("cg_height", "length", positive=True)
    iyy = m.quantity("pitch_inertia", "inertia", positive=True)
    ixx = m.quantity("roll_inertia", "inertia", positive=True)

    stations = {}
    if "stations" in sec:
        for name, st in sec.named_sections("stations"):
            st.check_keys(("x", "y", "z", "description"), ("x",))
            stations[name] = (st.quantity("x", "length"), st.quantity("y", "length", 0.0))
    stations.setdefault("cg", (cg_x, cg_y))

    aero = Aero()
    if "aero" in sec:
        a = sec.section("aero")
        a.check_keys(_AERO)
        aero = Aero(
            air_density=a.quantity("air_density", "density", 1.225, positive=True),
            wing_area=a.quantity("wing_area", "area", 0.0, nonnegative=True),
            mean_chord=a.quantity("mean_chord", "length", 0.0, nonnegative=True),
            lift_coefficient=a.quantity("lift_coefficient", "dimensionless", 0.0),
            pitching_moment_coefficient=a.quantity("pitching_moment_coefficient", "dimensionless", 0.0),
            pitch_damping_coefficient=a.quantity("pitch_damping_coefficient", "dimensionless", 0.0),
        )

    struts = []
    strut_sections = {}
    for name, s in sec.named_sections("struts"):
        strut_sections[name] = s
        s.check_keys(_STRUT, ("x", "stroke", "piston_area", "air_volume_extended", "air_pressure_extended"))
        if ("unsprung_weight" in s) == ("unsprung_mass" in s):
            raise s.error(None, "give exactly one of 'unsprung_weight' (a force) or 'unsprung_mass'")
        mu = s.quantity("unsprung_weight", "force", positive=True) / G0 if "unsprung_weight" in s \
            else s.quantity("unsprung_mass", "mass", positive=True)
        orifice = s.quantity("orifice_area", "area", positive=True) if "orifice_area" in s else None
        hydraulic = s.quantity("hydraulic_area", "area", 0.0, nonnegative=True)
        if hydraulic > 0 and orifice is None:
            raise s.error("hydraulic_area", "needs 'orifice_area' too (the damping orifice)")
        oleo = Oleo(
            stroke=s.quantity("stroke", "length", positive=True),
            piston_area=s.quantity("piston_area", "area", positive=True),
            air_volume_extended=s.quantity("air_volume_extended", "volume", positive=True),
            air_pressure_extended=s.quantity("air_pressure_extended", "pressure", positive=True),
            polytropic_exponent=_polytropic_exponent(s),
            hydraulic_area=hydraulic,
            orifice_area=orifice if orifice is not None else 1.0,
            rebound_orifice_area=s.quantity("rebound_orifice_area", "area", None, positive=True)
            if "rebound_orifice_area" in s else None,
            discharge_coefficient=s.quantity("discharge_coefficient", "dimensionless", 0.9, positive=True),
            oil_density=s.quantity("oil_density", "density", 850.0, positive=True),
            seal_friction=s.quantity("seal_friction", "force", 0.0, nonnegative=True),
            stop_stiffness=s.quantity("stop_stiffness", "stiffness", None, positive=True)
            if "stop_stiffness" in s else None,
        )
        if not oleo.piston_area * oleo.stroke < oleo.air_volume_extended:
            raise s.error("air_volume_extended",
                          "must exceed piston_area x stroke (the air would be compressed to nothing before "
                          "the bottoming stop)")
        if oleo.discharge_coefficient > 1:
            raise s.error("discharge_coefficient", "must be at most 1")
        struts.append(Strut(name, s.quantity("x", "length"), s.quantity("y", "length", 0.0), mu, oleo))
    if not struts:
        raise sec.error("struts", "needs at least one strut")
    names = [st.name for st in struts]

    tire_cache = {}
    wheels = []
    wheel_sections = {}
    for name, w in sec.named_sections("wheels"):
        wheel_sections[name] = w
        w.check_keys(("strut", "y_offset", "tire", "description"), ("strut", "tire"))
        strut = w.string("strut")
        if strut not in names:
            close = difflib.get_close_matches(strut, names, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else f"; struts are {', '.join(names)}"
            raise w.error("strut", f"no strut named {strut!r}{hint}")
        tire_path = w.path_value("tire")
        key = str(tire_path.resolve())
        if key not in tire_cache:
            if not tire_path.exists():
                raise w.error("tire", f"tire file {str(tire_path)!r} does not exist; expected a path to a tire "
                                      "file, relative to the aircraft file's folder")
            if tire_path.is_dir():
                raise w.error("tire", f"{str(tire_path)!r} is a folder; expected a tire file (YAML), relative to "
                                      "the aircraft file's folder")
            tire_cache[key] = load_tire(tire_path)
        wheels.append(Wheel(name, strut, w.quantity("y_offset", "length", 0.0), tire_cache[key]))
    if not wheels:
        raise sec.error("wheels", "needs at least one wheel")
    for st in struts:
        if not any(w.strut == st.name for w in wheels):
            raise sec.error("wheels", f"strut {st.name!r} has no wheel")

    modes = []
    if "modes" in sec:
        for name, md in sec.named_sections("modes"):
            md.check_keys(("frequency", "damping_ratio", "generalized_mass", "shape", "description"),
                          ("frequency", "generalized_mass", "shape"))
            shape = md.section("shape")
            shape.check_keys(("struts", "stations"))
            strut_shape, station_shape = {}, {}
            if "struts" in shape:
                sub = shape.section("struts")
                for key in sub.keys():
                    if key not in names:
                        close = difflib.get_close_matches(key, names, n=1)
                        hint = f"; did you mean {close[0]!r}?" if close else ""
                        raise sub.error(key, f"no strut named {key!r}{hint}")
                    strut_shape[key] = sub.quantity(key, "dimensionless")
            if "stations" in shape:
                sub = shape.section("stations")
                for key in sub.keys():
                    if key not in stations:
                        close = difflib.get_close_matches(key, list(stations), n=1)
                        hint = f"; did you mean {close[0]!r}?" if close else ""
                        raise sub.error(key, f"no station named {key!r}{hint}")
                    station_shape[key] = sub.quantity(key, "dimensionless")
            zeta = md.quantity("damping_ratio", "dimensionless", 0.02, nonnegative=True)
            if not zeta < 1:
                raise md.error("damping_ratio", f"{md.data['damping_ratio']!r} is not below 1: an elastic mode is "
                                                "an underdamped oscillation; expected a fraction of critical damping "
                                                "from 0 to below 1, such as 0.02 or '2 %'")
            modes.append(Mode(name, md.quantity("frequency", "frequency", positive=True), zeta,
                              md.quantity("generalized_mass", "mass", positive=True), strut_shape, station_shape))

    aircraft = Aircraft(
        name=sec.string("name", Path(path).stem), mass=mass, cg_x=cg_x, cg_y=cg_y, cg_height=cg_height,
        pitch_inertia=iyy, roll_inertia=ixx, stations=stations, aero=aero, struts=tuple(struts),
        wheels=tuple(wheels), modes=tuple(modes), description=sec.string("description", ""),
        source=Path(path).read_text(encoding="utf-8"), path=str(path))
    _check_parked(aircraft, m, strut_sections, wheel_sections)
    return aircraft


def _check_parked(ac: Aircraft, mass_sec, strut_sections, wheel_sections) -> None:
    """The parked aircraft must stand on its gear: every oleo loaded between its stops, no tire beyond bottomed.

    The same conditions as :meth:`taxi_sim.model.AircraftModel.rig`, checked here so that the
    messages carry the YAML line and ``taxi-sim check`` finds them in an aircraft file alone.
    """
    weight_key = "gross_weight" if "gross_weight" in mass_sec else "mass"
    unsprung = sum(s.unsprung_mass for s in ac.struts)
    if not ac.sprung_mass > 0:
        raise mass_sec.error(weight_key, f"the gross weight {_lbf(ac.weight)} does not exceed the struts' unsprung "
                                         f"weights, {_lbf(unsprung * G0)} together; the gross weight is the whole "
                                         "aircraft's, unsprung weights included")
    f0 = parked_strut_loads(ac)
    k = int(np.argmin(f0))
    if not f0[k] > 0:
        raise mass_sec.error("cg", f"strut {ac.struts[k].name!r} would carry no load parked ({f0[k]:,.0f} N): the CG "
                                   "is outside the gear footprint (or too near its edge); expected a CG x, y "
                                   "between the struts' positions")
    for st, load in zip(ac.struts, f0):
        sub = strut_sections[st.name]
        preload = float(st.oleo.air_force(0.0))
        if not load > preload:
            raise sub.error("air_pressure_extended",
                            f"the parked oleo load {_lbf(load)} does not exceed the top-out preload {_lbf(preload)} "
                            "(piston_area x air_pressure_extended), so the strut would sit on its top-out stop; "
                            "lower air_pressure_extended or piston_area")
        parked = st.oleo.stroke_at_air_force(load)
        if not parked < st.oleo.stroke:
            raise sub.error("stroke", f"the parked oleo load {_lbf(load)} needs a stroke of {parked:.3f} m, not less "
                                      f"than the full stroke {st.oleo.stroke:.3f} m: the strut would sit on its "
                                      "bottoming stop; raise air_pressure_extended, piston_area or stroke")
    per_strut = {st.name: sum(1 for w in ac.wheels if w.strut == st.name) for st in ac.struts}
    for w in ac.wheels:
        i = ac.strut_index(w.strut)
        load = (f0[i] + ac.struts[i].unsprung_mass * G0) / per_strut[w.strut]
        if not load < w.tire.bottomed_load:
            raise wheel_sections[w.name].error(
                "tire", f"the parked load of wheel {w.name!r}, {_lbf(load)}, is not below its tire's bottomed load "
                        f"{_lbf(w.tire.bottomed_load)} (bottomed_load in {w.tire.path or w.tire.name}): the tire "
                        "would be crushed to the rim parked")


