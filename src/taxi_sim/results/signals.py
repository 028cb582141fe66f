"""The signal table: every output field of a run, declared once.

Each :class:`Signal` gives the topic, the field name, the JSON type, the
unit, a description, where the value comes from, and (for the fields whose
extremes matter to a loads engineer) which peaks are tracked from the
solution.  Topic and field names may hold ``{strut}``, ``{wheel}``,
``{station}`` or ``{mode}``, expanded per component.  From this table come:
the topics and fields a run writes (:func:`topic_fields`), the batches
(:mod:`taxi_sim.results.outputs`), units and descriptions (:func:`describe`), the
peak keys (:mod:`taxi_sim.analysis.peaks`), the sweep's peak columns and the README's
topic table (:func:`markdown_table`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from ..kernels import airframe as kf
from ..kernels import tire as kt


@dataclass(frozen=True)
class Signal:
    """One output field.

    Attributes
    ----------
    topic, name : str
        MCAP topic and field name (templates, see the module notes).
    type : {'number', 'boolean'}
    unit, description, source : str
    get : callable
        ``get(batch, i)`` -> ndarray (B,): the value for component i of a
        :class:`taxi_sim.results.outputs.Batch`.
    peaks : dict
        Peak key -> extreme ('max', 'min', 'abs'): tracked from the solution
        (kernel quantity ``quantity``); the key is what ``result.peaks`` uses.
    quantity : str
        Block of the kernel's tracked quantities (kernels.airframe.Q_BLOCKS).
    """

    topic: str
    name: str
    type: str
    unit: str
    description: str
    source: str
    get: Callable = field(repr=False, compare=False)
    peaks: dict = field(default_factory=dict)
    quantity: str = ""


def _wheel(row):
    return lambda b, i: b.wheel[row, i]


def _strut(row):
    return lambda b, i: b.strut[row, i]


S = Signal
SIGNALS = (
    # -- airframe (Eq. A1) --------------------------------------------------------------------
    S("/airframe", "heave_m", "number", "m", "CG vertical displacement from trim, up positive", "state Z - trim",
      lambda b, i: b.rel[0]),
    S("/airframe", "pitch_rad", "number", "rad", "pitch from trim, nose up positive", "state theta - trim",
      lambda b, i: b.rel[1]),
    S("/airframe", "roll_rad", "number", "rad", "roll from trim, left wing up positive", "state phi - trim",
      lambda b, i: b.rel[2]),
    S("/airframe", "heave_rate_mps", "number", "m/s", "CG vertical velocity, up positive", "state dZ/dt",
      lambda b, i: b.vel[0]),
    S("/airframe", "pitch_rate_radps", "number", "rad/s", "pitch rate, nose up positive", "state dtheta/dt",
      lambda b, i: b.vel[1]),
    S("/airframe", "roll_rate_radps", "number", "rad/s", "roll rate, left wing up positive", "state dphi/dt",
      lambda b, i: b.vel[2]),
    S("/airframe", "cg_height_m", "number", "m", "CG height above the runway datum", "state Z",
      lambda b, i: b.pos[0]),
    S("/airframe", "nose_gear_x_m", "number", "m", "runway x of the nose-gear axle", "motion x(t) (Eq. M1)",
      lambda b, i: b.x_nose),
    S("/airframe", "speed_mps", "number", "m/s", "forward speed", "motion V(t) (Eq. M1)",
      lambda b, i: b.speed),
    S("/airframe", "q_{mode}", "number", "1", "modal coordinate of the mode", "state q_k",
      lambda b, i: b.pos[3 + i]),
    S("/airframe", "q_{mode}_rate", "number", "1/s", "modal velocity of the mode", "state dq_k/dt",
      lambda b, i: b.vel[3 + i]),
    # -- stations (Eq. A10) -------------------------------------------------------------------
    S("/stations", "{station}_accel_g", "number", "g", "incremental vertical acceleration, + = up",
      "airframe accelerations x station shapes (A10) / g0", lambda b, i: b.station_g[i],
      peaks={"accel_g": "abs"}, quantity="station_accel_g"),
    S("/stations", "{station}_rigid_accel_g", "number", "g",
      "rigid-body part (heave, pitch, roll) of the acceleration, + = up", "A10, rigid terms / g0",
      lambda b, i: b.rigid_g[i]),
    S("/stations", "{station}_elastic_accel_g", "number", "g",
      "elastic part (sum of the modes) of the acceleration, + = up", "A10, modal terms / g0",
      lambda b, i: b.station_g[i] - b.rigid_g[i]),
    # -- struts (Eqs. A2, A3, S1-S4) ------------------------------------------------------------
    S("/strut/{strut}", "stroke_m", "number", "m", "strut stroke, compression positive (0 = fully extended)",
      "A2", _strut(kf.R_STROKE), peaks={"max_stroke_m": "max", "min_stroke_m": "min"}, quantity="strut_stroke_m"),
    S("/strut/{strut}", "stroke_rate_mps", "number", "m/s", "stroke rate, compression positive", "A2",
      _strut(kf.R_STROKE_RATE)),
    S("/strut/{strut}", "force_N", "number", "N", "strut force on the airframe, up positive", "strut law, total",
      _strut(kf.R_FORCE)),
    S("/strut/{strut}", "air_force_N", "number", "N", "air-spring force", "strut law S1", _strut(kf.R_AIR)),
    S("/strut/{strut}", "hydraulic_force_N", "number", "N", "orifice damping force", "strut law S2",
      _strut(kf.R_HYDRAULIC)),
    S("/strut/{strut}", "friction_force_N", "number", "N", "seal and bearing friction force", "strut law S3",
      _strut(kf.R_FRICTION)),
    S("/strut/{strut}", "stop_force_N", "number", "N", "top-out and bottoming stop force", "strut law S4",
      _strut(kf.R_STOP)),
    S("/strut/{strut}", "air_pressure_Pa", "number", "Pa", "air-spring gauge pressure", "air force / piston area",
      lambda b, i: b.strut[kf.R_AIR, i] / b.piston_area[i]),
    S("/strut/{strut}", "axle_z_m", "number", "m", "axle height above the runway datum", "state z_u",
      lambda b, i: b.pos[b.n_air + i]),
    S("/strut/{strut}", "vertical_load_N", "number", "N", "sum of the strut's tire vertical loads, up positive",
      "tire kernel, summed per strut (A4)", _strut(kf.R_TIRE_VERTICAL),
      peaks={"max_vertical_N": "max", "min_vertical_N": "min"}, quantity="strut_vertical_N"),
    S("/strut/{strut}", "drag_load_N", "number", "N",
      "drag load on the strut at the axle, rearward positive: its tires' drag, rolling resistance and braking, "
      "plus the unsprung mass's inertia in a roll", "tire kernel summed per strut (A4), L3, L4",
      _strut(kf.R_TIRE_DRAG), peaks={"max_abs_drag_N": "abs"},
      quantity="strut_drag_N"),
    S("/strut/{strut}", "bottomed", "boolean", "", "stroke beyond the full stroke (on the bottoming stop)",
      "stroke > full stroke", lambda b, i: b.strut[kf.R_STROKE, i] > b.full_stroke[i]),
    S("/strut/{strut}", "topped_out", "boolean", "", "stroke below 0 (on the top-out stop)", "stroke < 0",
      lambda b, i: b.strut[kf.R_STROKE, i] < 0.0),
    # -- wheels (the paper's tire model, Eqs. 1-29) ---------------------------------------------
    S("/wheel/{wheel}", "x_m", "number", "m", "runway x of the axle", "x(t) + wheel offset",
      _wheel(kf.R_WHEEL_X)),
    S("/wheel/{wheel}", "axle_z_m", "number", "m", "axle height above the runway datum", "state z_u of its strut",
      _wheel(kf.R_AXLE_Z)),
    S("/wheel/{wheel}", "vertical_load_N", "number", "N", "tire vertical load, up positive", "tire kernel (Eq. 1)",
      _wheel(kt.VERTICAL), peaks={"max_vertical_N": "max"}, quantity="wheel_vertical_N"),
    S("/wheel/{wheel}", "drag_load_N", "number", "N", "tire drag load, rearward positive", "tire kernel (Eq. 2)",
      _wheel(kt.DRAG)),
    S("/wheel/{wheel}", "rolling_resistance_N", "number", "N",
      "rolling resistance of a takeoff or landing roll at the contact, rearward positive", "L3",
      _wheel(kf.R_ROLLING)),
    S("/wheel/{wheel}", "brake_force_N", "number", "N", "brake force of a landing roll at the contact, rearward "
      "positive", "L3", _wheel(kf.R_BRAKE)),
    S("/wheel/{wheel}", "tire_pressure_Pa", "number", "Pa", "tire gas pressure, gauge; null for the spring model",
      "tire kernel (Eq. 12)", _wheel(kt.PRESSURE)),
    S("/wheel/{wheel}", "deflection_m", "number", "m",
      "tire deflection: outside radius minus least axle-to-surface distance", "tire kernel",
      _wheel(kt.DEFLECTION), peaks={"max_deflection_m": "max", "min_deflection_m": "min"},
      quantity="wheel_deflection_m"),
    S("/wheel/{wheel}", "footprint_area_m2", "number", "m^2", "footprint area, vertical projection A_v",
      "tire kernel (Eq. 3a)", _wheel(kt.AREA_V)),
    S("/wheel/{wheel}", "drag_area_m2", "number", "m^2", "footprint area, horizontal projection A_u",
      "tire kernel (Eq. 3b)", _wheel(kt.AREA_U)),
    S("/wheel/{wheel}", "lost_volume_fraction", "number", "1", "lost volume V'/V_t", "tire kernel (Eq. 3c)",
      _wheel(kt.LOST)),
    S("/wheel/{wheel}", "bottoming_vertical_N", "number", "N", "bottoming vertical load F_bv",
      "tire kernel (Eq. 3d)", _wheel(kt.FBV)),
    S("/wheel/{wheel}", "bottoming_drag_N", "number", "N", "bottoming drag load F_bu", "tire kernel (Eq. 3e)",
      _wheel(kt.FBU)),
    S("/wheel/{wheel}", "in_contact", "boolean", "", "tire touches the runway", "tire kernel",
      lambda b, i: b.wheel[kt.CONTACT, i] > 0.5),
)
del S

#: Which model list expands each template placeholder.
PLACEHOLDERS = {"{strut}": "strut_names", "{wheel}": "wheel_names", "{station}": "station_names",
                "{mode}": "mode_names"}


def ident(name: str) -> str:
    """A component name as it appears in field names (anything not alphanumeric becomes '_')."""
    return "".join(c if c.isalnum() else "_" for c in name)


def _placeholder(sig: Signal):
    for ph, attr in PLACEHOLDERS.items():
        if ph in sig.topic or ph in sig.name:
            return ph, attr
    return None, None


def expand(model):
    """(signal, component index, component name, topic, field) for every output field of ``model``, in order."""
    key = tuple(tuple(getattr(model, attr, ())) for attr in PLACEHOLDERS.values())
    if key not in _EXPANDED:  # called per output batch: built once per set of component names
        if len(_EXPANDED) > 64:
            _EXPANDED.clear()
        _EXPANDED[key] = tuple(_expand(model))
    return _EXPANDED[key]


#: expand() results by the model's component names.
_EXPANDED: dict = {}


def _expand(model):
    out = []
    for sig in SIGNALS:
        ph, attr = _placeholder(sig)
        names = getattr(model, attr) if ph else [None]
        for i, comp in enumerate(names):
            topic, name = sig.topic, sig.name
            if ph:  # topics keep the component name; field names use its identifier form
                topic = topic.replace(ph, comp)
                name = name.replace(ph, ident(comp))
            out.append((sig, i, comp, topic, name))
    return out


def topic_fields(model) -> dict:
    """Topic name -> {field: JSON type} for a model (topics in table order)."""
    topics: dict = {}
    for sig, _, _, topic, name in expand(model):
        topics.setdefault(topic, {})[name] = sig.type
    return topics


def _match(template: str, text: str) -> bool:
    import re

    pattern = re.escape(template)
    for ph in PLACEHOLDERS:
        pattern = pattern.replace(re.escape(ph), r"[^/]+")
    return re.fullmatch(pattern, text) is not None


def lookup(topic: str, field: str) -> Signal | None:
    """The signal of a concrete topic and field (None if not in the table)."""
    best = None
    for sig in SIGNALS:
        if _match(sig.topic, topic) and _match(sig.name, field):
            # the most specific template wins ('{station}_rigid_accel_g' over '{station}_accel_g')
            if best is None or len(sig.name) > len(best.name):
                best = sig
    return best


def describe(topic: str, field: str) -> tuple[str, str]:
    """(unit, description) of a field, or ('', '') if it is not in the table."""
    sig = lookup(topic, field)
    return (sig.unit, sig.description) if sig else ("", "")


#: How a template placeholder is shown in the README table.
_SHOWN = {"{strut}": "<name>", "{wheel}": "<name>", "{station}": "<station>", "{mode}": "<mode>"}


def _shown(text: str) -> str:
    for ph, shown in _SHOWN.items():
        text = text.replace(ph, shown)
    return text


def markdown_table() -> str:
    """The README / Foxglove topic table (Markdown): one row per topic with its file channel, Foxglove's
    message path of its fields, and its fields, in table order."""
    from ..mcap_io.groups import channel_of

    rows: dict = {}
    for sig in SIGNALS:
        rows.setdefault(sig.topic, []).append(f"`{_shown(sig.name)}`")
    lines = ["| topic (Python) | channel in the file | Foxglove message path | fields (SI; names carry the unit) |",
             "| --- | --- | --- | --- |"]
    for topic, fields in rows.items():
        channel = channel_of(topic)  # a component's field is its name as an identifier (main-left -> main_left)
        path = f"{topic}.<field>" if channel == topic else f"{channel}.<name>.<field>"
        lines.append(f"| `{_shown(topic)}` | `{channel}` | `{_shown(path)}` | {', '.join(fields)} |")
    return "\n".join(lines)


def markdown_fields() -> str:
    """Every field with type, unit, description and source (Markdown), for the docs."""
    lines = ["| topic | field | type | unit | description | from |", "| --- | --- | --- | --- | --- | --- |"]
    for sig in SIGNALS:
        lines.append(f"| `{_shown(sig.topic)}` | `{_shown(sig.name)}` | {sig.type} | {sig.unit or '-'} | "
                     f"{sig.description} | {sig.source} |")
    return "\n".join(lines)


def peak_signals():
    """The signals whose extremes are tracked from the solution."""
    return [s for s in SIGNALS if s.peaks]


__all__ = ["Signal", "SIGNALS", "topic_fields", "describe", "lookup", "markdown_table", "markdown_fields", "expand", "ident",
           "peak_signals"]
