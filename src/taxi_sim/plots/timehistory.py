"""Time-history figures of one or more taxi runs read back from MCAP (``taxi-sim plot``).

Runs are overlaid on shared axes, one colour per run (by tire model: the
pneumatic run blue, the spring run red, see :data:`taxi_sim.plots.style.COLORS`),
one line style per strut or station. The default figure has five panels:

(a) pilot-station and CG incremental vertical acceleration [g], with the
    +-0.4 g comfort band;
(b) nose gear vertical load (the first strut whose name contains ``nose``,
    else the first strut);
(c) main gear vertical load of the most loaded main strut: the main strut
    with the largest peak vertical load over all the runs plotted (a tie, as
    left and right on a symmetric runway, goes to the first in the aircraft's
    strut order);
(d) drag loads of those two struts (rearward positive);
(e) strokes of those two struts (compression positive).

Obstacles (the runway metadata's ``obstacles_m``) are marked by the times the
gear are over each one, from the wheels' own ``x_m`` series: a light span from
the nose gear axle reaching the obstacle's start to its leaving the obstacle's
end ("nose gear on obstacle"), and one from the leading main axle reaching the
start to the trailing main axle leaving the end ("main gear on obstacle"), each
with a dashed line where it starts.

With ``signals``, glob patterns over ``topic.field`` names choose what is drawn
instead: one panel per distinct field name, every matching topic in it.
"""

from __future__ import annotations

import fnmatch
import json
import math
import os
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..units import display
from .style import COLORS

__all__ = ["FORMATS", "available_signals", "check_output", "field_unit", "load_runs", "plot_runs",
           "run_label"]

#: Output formats, by file extension.
FORMATS = (".png", ".pdf", ".svg")

#: Topics a taxi-sim run writes (exact names, and prefixes).
TAXI_TOPICS = ("/airframe", "/stations")
TAXI_PREFIXES = ("/strut/", "/wheel/")

#: First bytes of every MCAP file.
MCAP_MAGIC = b"\x89MCAP0\r\n"

#: Comfort band of the incremental vertical acceleration [g].
COMFORT_G = 0.4

#: Colours of further runs once their tire model's colour is taken (or for other models).
EXTRA_COLORS = ("#2e8b57", "#d68910", "#7d3c98", "#17a589", "#5d6d7e", "#a04000", "#1abc9c", "#34495e")
#: Colours of topics when a single run is plotted with ``signals``.
TOPIC_COLORS = ("#1f4e9c", "#c0392b", "#2e8b57", "#d68910", "#7d3c98", "#17a589", "#5d6d7e", "#a04000",
                "#e84393", "#808000")
#: Line styles (strut, station or topic within a panel when several runs are overlaid).
STYLES = ("-", (0, (5, 2)), (0, (1, 1.5)), (0, (6, 2, 1.5, 2)), (0, (2.5, 1.5)), (0, (8, 2, 1.5, 2, 1.5, 2)),
          (0, (10, 3)), (0, (3, 1, 1, 1, 1, 1)))

NOSE_SPAN = "#e6a23c"   # amber: nose gear on obstacle
MAIN_SPAN = "#6aa84f"   # green: main gear on obstacle
BAND_COLOR = "0.55"

FIG_WIDTH = 7.0         # in: fits a report page
PANEL_HEIGHT = 1.85     # in per panel
DPI = 200


# ============================================================================ inputs
def check_output(path) -> Path:
    """Check an output figure path (:func:`taxi_sim.outpaths.check_output`, the one output-path check)."""
    from ..outpaths import check_output as check

    return check(path, kind="figure", option="--output", force=True)


def _is_taxi_topic(topic: str) -> bool:
    return topic in TAXI_TOPICS or topic.startswith(TAXI_PREFIXES)


def load_runs(paths) -> list:
    """Read MCAP files for plotting; each must hold taxi-sim topics.

    Raises
    ------
    InputError
        Missing or unreadable file, not an MCAP file, no taxi-sim topics.
    """
    from ..mcap_io import read_mcap

    runs = []
    for p in paths:
        p = os.fspath(p)
        if not os.path.exists(p):
            raise InputError("no such file", file=p)
        if os.path.isdir(p):
            raise InputError("is a folder, not an MCAP file", file=p)
        try:
            with open(p, "rb") as f:
                head = f.read(len(MCAP_MAGIC))
        except OSError as err:
            raise InputError(f"cannot open: {err.strerror or err}", file=p) from None
        if not head:
            raise InputError("is empty, not an MCAP file", file=p)
        if head != MCAP_MAGIC:
            raise InputError("not an MCAP file (it does not start with the MCAP magic bytes); give a file "
                             "written by 'taxi-sim run'", file=p)
        run = read_mcap(p)
        _check_taxi_run(run)
        runs.append(run)
    return runs


def _check_taxi_run(run) -> None:
    if any(_is_taxi_topic(t) for t in run.topics):
        return
    found = ", ".join(sorted(run.topics)[:5]) if run.topics else "none"
    note = f"; the file is {run.status} ({_short(run.reason, 80)})" if run.status != "ok" else ""
    raise InputError(f"holds no taxi-sim topics (/stations, /airframe, /strut/<name>, /wheel/<name>); "
                     f"topics found: {found}{note}", file=run.path)


def _short(text: str, n: int) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= n else text[: n - 1].rstrip() + "…"


# ============================================================================ metadata helpers
def _meta(run, record: str, key: str, default=None):
    value = run.metadata.get(record, {}).get(key)
    return default if value is None else value


def _meta_json(run, record: str, key: str, default=None):
    value = _meta(run, record, key)
    if value is None:
        return default
    try:
        return json.loads(value)
    except (TypeError, ValueError):
        return default


def _tire_model(run) -> str:
    return _meta(run, "scenario", "tire_model", "") or ""


def run_label(run) -> str:
    """Default legend label: '<scenario name> (<tire model>)', else the file name."""
    name = _meta(run, "scenario", "name") or Path(run.path).stem
    model = _tire_model(run)
    return f"{name} ({model})" if model else name


def _struts(run) -> list[str]:
    names = _meta_json(run, "aircraft", "struts")
    if isinstance(names, list) and names:
        return [str(n) for n in names if f"/strut/{n}" in run.topics] or [str(n) for n in names]
    return [t[len("/strut/"):] for t in run.topics if t.startswith("/strut/")]


def _wheels(run) -> list[str]:
    names = _meta_json(run, "aircraft", "wheels")
    if isinstance(names, list) and names:
        return [str(n) for n in names if f"/wheel/{n}" in run.topics]
    return [t[len("/wheel/"):] for t in run.topics if t.startswith("/wheel/")]


def _nose_strut(struts: list[str]) -> str | None:
    for s in struts:
        if "nose" in s.lower():
            return s
    return struts[0] if struts else None


def _wheel_strut(wheel: str, struts: list[str]) -> str | None:
    """The strut a wheel hangs on, by name: the longest strut name the wheel name starts with."""
    best = None
    for s in struts:
        if wheel == s or wheel.startswith(s + "-") or wheel.startswith(s + "_"):
            if best is None or len(s) > len(best):
                best = s
    return best


def _gear_wheels(run, nose_strut: str | None) -> tuple[list[str], list[str]]:
    """The nose gear's wheels and the main gear's wheels (every other wheel), by name.

    A wheel belongs to the strut whose name its own name starts with (``nose-left`` on
    ``nose``); a wheel that matches no strut is a nose wheel if its name says ``nose``.
    """
    struts = _struts(run)
    nose, main = [], []
    for w in _wheels(run):
        s = _wheel_strut(w, struts)
        is_nose = (s == nose_strut) if s is not None else ("nose" in w.lower())
        (nose if is_nose else main).append(w)
    return nose, main


def _finite_peak(values) -> float:
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    return float(v.max()) if v.size else -math.inf


def _choose_main(runs, noses) -> str | None:
    """Main strut with the largest peak vertical load over all runs (ties to the first in order)."""
    order: list[str] = []
    peak: dict[str, float] = {}
    for run, nose in zip(runs, noses):
        for s in _struts(run):
            if s == nose:
                continue
            if s not in peak:
                order.append(s)
                peak[s] = -math.inf
            data = run.topics.get(f"/strut/{s}", {})
            if "vertical_load_N" in data:
                peak[s] = max(peak[s], _finite_peak(data["vertical_load_N"]))
    if not order:
        return None
    top = max(peak.values())
    if not math.isfinite(top):
        return order[0]
    tol = 1e-6 * max(abs(top), 1.0)
    return next(s for s in order if peak[s] >= top - tol)


# ============================================================================ units
@dataclass(frozen=True)
class FieldUnit:
    quantity: str     # axis quantity, e.g. "Vertical load"
    unit: str         # display unit, e.g. "lbf" ("" when none)
    factor: float     # SI -> display


_WORDS = {"accel": "acceleration", "cg": "CG", "x": "x", "z": "z", "q": "q", "nose": "nose"}


def _human(stem: str) -> str:
    words = [_WORDS.get(w, w) for w in stem.split("_") if w]
    text = " ".join(words) if words else stem
    return text[:1].upper() + text[1:]


def field_unit(field: str, units: str = "us", boolean: bool = False) -> FieldUnit:
    """Display quantity, unit and factor of a field, from its name's unit suffix.

    ``_N`` force (lbf | kN), ``_m`` length (in | mm; ``x_m`` and ``*_x_m`` a
    runway distance in ft | m), ``_m2`` area (in² | m²), ``_Pa`` pressure
    (psi | kPa), ``_rate_mps`` and ``_rate_radps`` rates (in/s | m/s, deg/s),
    ``_mps`` speed (kn | m/s), ``_rad`` angle (deg), ``_radps`` (deg/s), ``_g``
    (g), booleans 0/1; anything else as stored.
    """
    if boolean:
        return FieldUnit(_human(field), "0/1", 1.0)

    def disp(kind):
        return display(units, kind)

    rules = [
        ("_N", lambda: disp("force")),
        ("_m2", lambda: disp("area")),
        ("_Pa", lambda: disp("pressure")),
        ("_rate_mps", lambda: ("in/s", 1 / 0.0254) if units == "us" else ("m/s", 1.0)),
        ("_mps", lambda: disp("speed")),
        ("_radps", lambda: ("deg/s", 180 / math.pi)),
        ("_rad", lambda: ("deg", 180 / math.pi)),
        ("_g", lambda: ("g", 1.0)),
        ("_m", lambda: disp("distance") if field == "x_m" or field.endswith("_x_m") else disp("length")),
    ]
    for suffix, unit in rules:
        if field.endswith(suffix) and len(field) > len(suffix):
            label, factor = unit()
            stem = field[: -len(suffix)]
            if suffix == "_rate_mps":
                stem += "_rate"
            return FieldUnit(_human(stem), label, float(factor))
    return FieldUnit(_human(field), "", 1.0)


def _ylabel(fu: FieldUnit) -> str:
    return f"{fu.quantity} [{fu.unit}]" if fu.unit else fu.quantity


# ============================================================================ axes helpers
def _tick_formatter():
    import matplotlib.ticker as mticker

    class Thousands(mticker.Formatter):
        """Tick labels with thousands separators and just enough decimals for the ticks shown."""

        decimals = 0

        def format_ticks(self, values):
            v = np.asarray(values, dtype=float)
            v = v[np.isfinite(v)]
            self.decimals = 0
            if v.size:
                scale = max(float(np.abs(v).max()), 1e-12)
                self.decimals = next((d for d in range(7)
                                      if np.all(np.abs(np.round(v, d) - v) <= 1e-9 * scale)), 6)
            return [self(x, i) for i, x in enumerate(values)]

        def __call__(self, x, pos=None):
            text = f"{x:,.{self.decimals}f}"
            if float(text.replace(",", "")) == 0.0:
                text = text.lstrip("-")
            return text.replace("-", "\u2212")

    return Thousands()


def _style_axes(ax):
    ax.grid(True, color="0.88", linewidth=0.6)
    ax.tick_params(labelsize=8.5)
    ax.yaxis.set_major_formatter(_tick_formatter())
    ax.xaxis.set_major_formatter(_tick_formatter())
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


def _run_colors(runs) -> list[str]:
    used: set[str] = set()
    extra = iter(EXTRA_COLORS * 4)
    colors = []
    for run in runs:
        c = COLORS.get(_tire_model(run))
        if c is None or c in used:
            c = next(extra)
        used.add(c)
        colors.append(c)
    return colors


def _series(run, topic: str, field: str):
    data = run.topics.get(topic)
    if not data or field not in data:
        return None
    y = np.asarray(data[field])
    if y.dtype == bool:
        y = y.astype(float)
    elif y.dtype.kind not in "biuf":
        try:
            y = y.astype(float)
        except (TypeError, ValueError):
            return None
    y = np.asarray(y, dtype=float)
    if not y.size or not np.isfinite(y).any():
        return None
    return np.asarray(data["t"], dtype=float), y


# ============================================================================ obstacles
def _cross_time(t, x, xq):
    """Time at which a forward-moving axle reaches runway x = xq (None if not in the run)."""
    ok = np.isfinite(x) & np.isfinite(t)
    t, x = t[ok], x[ok]
    if x.size < 2 or xq > x.max():
        return None
    if xq <= x[0]:
        return float(t[0])
    if np.all(np.diff(x) >= 0):
        return float(np.interp(xq, x, t))
    i = int(np.argmax(x >= xq))
    return float(t[i])


def _obstacle_spans(run, wheels: list[str]):
    """Per obstacle reached in the run: (first axle reaching its start, last axle leaving its end) [s].

    From the ``x_m`` series of the given wheels (a gear's wheels); overlapping spans are merged.
    """
    obstacles = _meta_json(run, "runway", "obstacles_m", []) or []
    series = []
    for w in wheels:
        data = run.topics.get(f"/wheel/{w}")
        if data and "x_m" in data and len(data["t"]):
            series.append((np.asarray(data["t"], dtype=float), np.asarray(data["x_m"], dtype=float)))
    spans = []
    for ob in obstacles:
        try:
            x0, x1 = float(ob[0]), float(ob[1])
        except (TypeError, ValueError, IndexError):
            continue
        starts, ends = [], []
        for t, x in series:
            t0 = _cross_time(t, x, x0)
            if t0 is None:
                continue
            t1 = _cross_time(t, x, x1)
            starts.append(t0)
            ends.append(t1 if t1 is not None else float(t[-1]))
        if starts:
            spans.append((min(starts), max(ends)))
    return _merge_overlaps(spans)


def _merge_overlaps(spans):
    out = []
    for a, b in sorted(spans):
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def _merge_spans(lists):
    """Spans of several runs: the same span (within 1 ms) once."""
    out = []
    for spans in lists:
        for a, b in spans:
            if not any(abs(a - c) < 1e-3 and abs(b - d) < 1e-3 for c, d in out):
                out.append((a, b))
    return sorted(out)


def _mark_obstacles(axes, nose_spans, main_spans):
    for ax in axes:
        for spans, color in ((nose_spans, NOSE_SPAN), (main_spans, MAIN_SPAN)):
            for a, b in spans:
                ax.axvspan(a, max(b, a + 1e-9), color=color, alpha=0.22, lw=0, zorder=0.5)
                ax.axvline(a, color=color, lw=0.9, ls=(0, (3, 2)), zorder=0.6)


# ============================================================================ panels
@dataclass
class _Line:
    run: int
    topic: str
    field: str
    style: object
    key: str            # what the line style means, for the panel legend
    color: str | None = None


@dataclass
class _Panel:
    title: str
    ylabel: str
    factor: float
    lines: list
    band: bool = False
    zero: bool = False        # draw the zero line
    boolean: bool = False     # 0/1 steps
    from_zero: bool = False   # y axis from 0 (loads that stay positive)


def _default_panels(runs, units):
    noses = [_nose_strut(_struts(r)) for r in runs]
    main = _choose_main(runs, noses)
    mains = []
    for r in runs:
        s = _struts(r)
        mains.append(main if main in s else _choose_main([r], [_nose_strut(s)]))
    lf = field_unit("vertical_load_N", units)
    ls_ = field_unit("stroke_m", units)
    nose_name = _names(noses)
    main_name = _names(mains)
    panels = []
    acc = []
    for i, r in enumerate(runs):
        acc.append(_Line(i, "/stations", "pilot_accel_g", STYLES[0], "pilot station"))
        acc.append(_Line(i, "/stations", "cg_accel_g", STYLES[1], "CG"))
    panels.append(_Panel("Incremental vertical acceleration", "Acceleration [g]", 1.0, acc,
                         band=True, zero=True))
    panels.append(_Panel(f"Nose gear vertical load, strut {nose_name}", _ylabel(lf), lf.factor,
                         [_Line(i, f"/strut/{n}", "vertical_load_N", STYLES[0], n)
                          for i, n in enumerate(noses) if n], from_zero=True))
    panels.append(_Panel(f"Main gear vertical load, strut {main_name} (most loaded main strut)",
                         _ylabel(lf), lf.factor,
                         [_Line(i, f"/strut/{m}", "vertical_load_N", STYLES[0], m)
                          for i, m in enumerate(mains) if m], from_zero=True))
    for field, title, unit, zero in (
            ("drag_load_N", "Drag load, rearward +", lf, True),
            ("stroke_m", "Stroke, compression +", ls_, False)):
        lines = []
        for i, (n, m) in enumerate(zip(noses, mains)):
            if n:
                lines.append(_Line(i, f"/strut/{n}", field, STYLES[0], n))
            if m:
                lines.append(_Line(i, f"/strut/{m}", field, STYLES[1], m))
        panels.append(_Panel(f"{title}, struts {nose_name} and {main_name}",
                             _ylabel(field_unit(field, units)), unit.factor, lines, zero=zero))
    return panels, noses, mains


def _names(names):
    uniq = list(dict.fromkeys(n for n in names if n))
    return " / ".join(uniq) if uniq else "(none)"


def available_signals(runs) -> list[str]:
    """Every 'topic.field' name in the runs (numeric and boolean fields), in file order."""
    names = []
    seen = set()
    for r in runs:
        for topic, data in r.topics.items():
            for field, values in data.items():
                if field == "t":
                    continue
                kind = np.asarray(values).dtype.kind
                if kind not in "biuf":
                    continue
                name = f"{topic}.{field}"
                if name not in seen:
                    seen.add(name)
                    names.append(name)
    return names


def _split_signal(name: str) -> tuple[str, str]:
    topic, _, field = name.rpartition(".")
    return topic, field


def _suggest(pattern: str, available: list[str]) -> str:
    """A few names to try instead of a pattern that matched nothing."""
    topics = list(dict.fromkeys(_split_signal(n)[0] for n in available))
    topic_part = pattern.rpartition(".")[0] if "." in pattern else pattern
    near = [t for t in topics if fnmatch.fnmatchcase(t, topic_part)] if topic_part else []
    if near:
        fields = [_split_signal(n)[1] for n in available if _split_signal(n)[0] == near[0]]
        more = ", ..." if len(fields) > 8 else ""
        return f"{near[0]} has the fields {', '.join(fields[:8])}{more}"
    examples, seen = [], set()
    for n in available:  # one name per kind of topic
        topic = _split_signal(n)[0]
        kind = topic.strip("/").split("/")[0]
        if kind not in seen:
            seen.add(kind)
            examples.append(n)
    hint = "" if "." in pattern else "patterns match 'topic.field' names; "
    return (f"{hint}available names include {', '.join(examples[:5])} "
            f"({len(available)} in all, over {len(topics)} topics)")


def _signal_panels(runs, patterns, units):
    available = available_signals(runs)
    chosen: list[str] = []
    for pat in patterns:
        pat = str(pat).strip()
        hits = [n for n in available if fnmatch.fnmatchcase(n, pat)]
        if not hits:
            raise InputError(f"pattern {pat!r} matches no signal; {_suggest(pat, available)}", key="--signals")
        chosen.extend(h for h in hits if h not in chosen)
    by_field: dict[str, list[str]] = {}
    for name in chosen:
        topic, field = _split_signal(name)
        by_field.setdefault(field, [])
        if topic not in by_field[field]:
            by_field[field].append(topic)
    panels = []
    multi = len(runs) > 1
    for field, topics in by_field.items():
        boolean = any(np.asarray(r.topics.get(t, {}).get(field, np.zeros(0, float))).dtype == bool
                      for r in runs for t in topics)
        fu = field_unit(field, units, boolean=boolean)
        lines = []
        for k, topic in enumerate(topics):
            style = STYLES[k % len(STYLES)] if multi else STYLES[0]
            color = None if multi else TOPIC_COLORS[k % len(TOPIC_COLORS)]
            for i in range(len(runs)):
                lines.append(_Line(i, topic, field, style, topic, color))
        where = topics[0] if len(topics) == 1 else f"{len(topics)} topics"
        panels.append(_Panel(f"{fu.quantity} ({field}): {where}", _ylabel(fu), fu.factor, lines,
                             zero=not boolean, boolean=boolean))
    return panels


# ============================================================================ the figure
def _speed_text(run):
    v = _meta_json(run, "scenario", "speed_mps")
    if not isinstance(v, (int, float)):
        return ""
    return f"{v / 0.514444444444:.0f} kn"


def _default_title(runs):
    """Two lines: the scenario name(s); then aircraft, runway, speed and the tire models."""
    names = list(dict.fromkeys(_meta(r, "scenario", "name") or Path(r.path).stem for r in runs))
    parts = []
    aircraft = list(dict.fromkeys(_meta(r, "aircraft", "name") for r in runs if _meta(r, "aircraft", "name")))
    if aircraft:
        parts.append(" / ".join(aircraft))
    runways = list(dict.fromkeys(_meta(r, "runway", "name") for r in runs if _meta(r, "runway", "name")))
    if runways:
        parts.append("runway " + " / ".join(runways))
    speeds = list(dict.fromkeys(_speed_text(r) for r in runs if _speed_text(r)))
    if speeds:
        parts.append(" / ".join(speeds))
    models = list(dict.fromkeys(_tire_model(r) for r in runs if _tire_model(r)))
    if models:
        parts.append(" vs ".join(models) + (" tire models" if len(models) > 1 else " tire model"))
    head = " vs ".join(names)
    return f"{head}\n{', '.join(parts)}" if parts else head


def _last_time(run):
    ends = [float(d["t"][-1]) for d in run.topics.values() if len(d.get("t", ()))]
    return max(ends) if ends else None


def _status_lines(runs, labels):
    """One line (wrapped) per run that did not finish normally: its status, how far it got, why."""
    lines = []
    for r, lab in zip(runs, labels):
        if r.status == "ok":
            continue
        last = _last_time(r)
        upto = f"data to t = {last:.3f} s" if last is not None else "no data"
        if r.status == "unfinished":
            why = "the file has no footer: its writer stopped"
        else:
            why = _short(r.reason, 70) if r.reason else ""
        text = f"{lab}: run {r.status.upper()}, {upto}" + (f" ({why})" if why else "")
        lines.extend(textwrap.wrap(text, 78))
    return lines


def _unique_labels(runs, labels):
    """Labels per run; labels that repeat get the file name, then a number."""
    if labels is None:
        labels = [run_label(r) for r in runs]
    else:
        labels = [str(x) for x in labels]
        if len(labels) != len(runs):
            raise InputError(f"{len(labels)} label{'s' if len(labels) != 1 else ''} for {len(runs)} runs; "
                             "give --label once per run, in order", key="--label")
    counts = {lab: labels.count(lab) for lab in labels}
    out: list[str] = []
    for r, lab in zip(runs, labels):
        if counts[lab] > 1:
            lab = f"{lab} [{Path(r.path).name}]"
        base, k = lab, 2
        while lab in out:
            lab = f"{base} #{k}"
            k += 1
        out.append(lab)
    return out


def plot_runs(runs, out_path, signals=None, units="us", labels=None, title=None) -> dict:
    """Plot time histories of one or more runs, overlaid, to a PNG, PDF or SVG file.

    Parameters
    ----------
    runs : list of McapRun (or paths to MCAP files)
        Runs read by :func:`taxi_sim.read_mcap`.
    out_path : str or Path
        Output figure; the extension chooses the format (.png, .pdf, .svg).
    signals : list of str, optional
        Glob patterns over 'topic.field' names (``'/strut/*.force_N'``,
        ``'/stations.pilot_accel_g'``, ``'*vertical_load_N'``): one panel per
        distinct field name. Default: the five standard panels.
    units : {'us', 'si'}
        Display units: lbf, in, psi | kN, mm, kPa; time in s, accelerations in g.
    labels : list of str, optional
        Legend label per run (default '<scenario name> (<tire model>)').
    title : str, optional
        Figure title (default: scenario, runway, speed, aircraft; plus the
        status of any run that did not finish normally).

    Returns
    -------
    dict
        ``path`` (str), ``panels`` (list of panel titles), ``ylabels`` (their
        y-axis labels), ``legend`` (the figure legend's entries), ``lines``
        (number of data lines drawn), ``runs`` (labels), ``title``, ``nose_strut`` and
        ``main_strut`` (default panels, else None), ``obstacle_markers``
        ({'nose': n, 'main': n} spans marked), ``status`` (per run).

    Raises
    ------
    InputError
        Bad units or output extension, a pattern that matches nothing, a run
        without taxi-sim topics, a label count that does not match.
    """
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    if units not in ("us", "si"):
        raise InputError(f"unknown unit system {units!r}; use 'us' or 'si'", key="--units")
    out = check_output(out_path)
    runs = [load_runs([r])[0] if isinstance(r, (str, os.PathLike)) else r for r in runs]
    if not runs:
        raise InputError("no run to plot; give at least one MCAP file")
    for r in runs:
        _check_taxi_run(r)
    labels = _unique_labels(runs, labels)
    colors = _run_colors(runs)

    if signals:
        panels = _signal_panels(runs, list(signals), units)
        nose_strut = main_strut = None
        noses = [_nose_strut(_struts(r)) for r in runs]
    else:
        panels, noses, mains = _default_panels(runs, units)
        nose_strut, main_strut = _names(noses), _names(mains)

    gears = [_gear_wheels(r, n) for r, n in zip(runs, noses)]
    nose_spans = _merge_spans(_obstacle_spans(r, g[0]) for r, g in zip(runs, gears))
    main_spans = _merge_spans(_obstacle_spans(r, g[1]) for r, g in zip(runs, gears))

    n = len(panels)
    fig = Figure(figsize=(FIG_WIDTH, max(3.2, PANEL_HEIGHT * n + 1.35)), layout="constrained")
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    t_min, t_max = math.inf, -math.inf
    drawn = 0
    for k, (ax, panel) in enumerate(zip(axes, panels)):
        _style_axes(ax)
        keys: dict[str, object] = {}
        for line in panel.lines:
            s = _series(runs[line.run], line.topic, line.field)
            if s is None:
                continue
            t, y = s
            color = line.color or colors[line.run]
            kw = {"drawstyle": "steps-post"} if panel.boolean else {}
            ax.plot(t, y * panel.factor, color=color, ls=line.style, lw=1.25, **kw)
            drawn += 1
            keys.setdefault(line.key, (line.style, line.color))
            if t.size:
                t_min, t_max = min(t_min, float(t[0])), max(t_max, float(t[-1]))
        if panel.band:
            ax.axhspan(-COMFORT_G, COMFORT_G, color="0.93", zorder=0.2, lw=0)
            for g in (-COMFORT_G, COMFORT_G):
                ax.axhline(g, color=BAND_COLOR, lw=0.8, ls=(0, (1, 1.2)), zorder=0.7)
            lo, hi = ax.get_ylim()
            ax.set_ylim(min(lo, -1.25 * COMFORT_G), max(hi, 1.25 * COMFORT_G))
        if panel.from_zero:
            lo, hi = ax.get_ylim()
            if lo > 0:
                top = max((float(np.nanmax(ln.get_ydata())) for ln in ax.get_lines() if len(ln.get_ydata())),
                          default=hi)
                ax.set_ylim(0.0, max(hi, 1.08 * top))
        if panel.zero:
            lo, hi = ax.get_ylim()
            if lo < 0 < hi:
                ax.axhline(0.0, color="0.45", lw=0.6, zorder=0.8)
        if panel.boolean:
            ax.set_ylim(-0.15, 1.15)
            ax.set_yticks([0, 1])
        ax.set_title(f"({chr(ord('a') + k)}) {panel.title}", fontsize=9.5, loc="left")
        ax.set_ylabel(panel.ylabel, fontsize=9)
        # panel legend: what the line styles (or, for one run with signals, the colours) mean
        if len(keys) > 1 or (signals and len(runs) == 1 and keys):
            handles = [Line2D([], [], color=c or "0.25", ls=st, lw=1.3, label=name)
                       for name, (st, c) in keys.items()]
            if signals:  # possibly many topics: beside the panel, never over the data
                ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5,
                          frameon=False, handlelength=2.6, borderaxespad=0.0)
            else:        # two line styles: on the title line, at the right
                ax.legend(handles=handles, loc="lower right", bbox_to_anchor=(1.0, 0.995), ncol=len(handles),
                          fontsize=8, frameon=False, handlelength=2.6, borderaxespad=0.1,
                          columnspacing=1.2)
    # a run that stopped early: the axis spans the planned duration, a line marks where it stopped
    stopped = [(i, _last_time(r)) for i, r in enumerate(runs) if r.status != "ok" and _last_time(r) is not None]
    planned = [d for d in (_meta_json(r, "scenario", "duration_s") for r in runs if r.status != "ok")
               if isinstance(d, (int, float)) and d > 0]
    if planned and math.isfinite(t_min):
        t_max = max(t_max, max(planned))
    if math.isfinite(t_min) and t_max > t_min:
        axes[-1].set_xlim(t_min, t_max)
    for i, t_stop in stopped:
        for ax in axes:
            ax.axvline(t_stop, color=colors[i], lw=1.2, ls=(0, (1, 1)), zorder=3)
    _mark_obstacles(axes, nose_spans, main_spans)
    axes[-1].set_xlabel("Time [s]", fontsize=9)

    # figure legend: runs (colours), comfort band, obstacles
    fig_handles = [Line2D([], [], color=c, lw=2.0, label=lab) for c, lab in zip(colors, labels)]
    if signals and len(runs) == 1:
        fig_handles = []  # the colours are topics (panel legends); the title names the run
    if any(p.band for p in panels):
        fig_handles.append(Patch(facecolor="0.93", edgecolor=BAND_COLOR, ls=":",
                                 label=f"±{COMFORT_G:g} g comfort band"))
    if stopped:
        fig_handles.append(Line2D([], [], color="0.3", lw=1.2, ls=(0, (1, 1)), label="run stopped"))
    if nose_spans:
        fig_handles.append(Patch(facecolor=NOSE_SPAN, alpha=0.45, label="nose gear on obstacle"))
    if main_spans:
        fig_handles.append(Patch(facecolor=MAIN_SPAN, alpha=0.45,
                                 label="main gear on obstacle (leading to trailing axle)"))
    ncol = len(fig_handles) if len(fig_handles) <= 2 else 2
    if fig_handles:
        fig.legend(handles=fig_handles, loc="outside lower center", ncol=max(ncol, 1), fontsize=8.5,
                   frameon=False, handlelength=2.2, columnspacing=1.4)

    head = title or _default_title(runs)
    status = _status_lines(runs, labels)
    if status:  # an unfinished or failed run says so, whatever the title
        head = head + "\n" + "\n".join(status)
    fig.suptitle(head, fontsize=10, fontweight="bold", linespacing=1.35)
    import matplotlib

    with matplotlib.rc_context({"pdf.fonttype": 42}):  # TrueType in PDFs: text stays text for reports
        fig.savefig(out, dpi=DPI, metadata=_file_metadata(out, head))
    return {
        "path": str(out),
        "panels": [p.title for p in panels],
        "ylabels": [p.ylabel for p in panels],
        "legend": [h.get_label() for h in fig_handles],
        "lines": drawn,
        "runs": labels,
        "title": head,
        "nose_strut": nose_strut,
        "main_strut": main_strut,
        "obstacle_markers": {"nose": len(nose_spans), "main": len(main_spans)},
        "status": [r.status for r in runs],
    }


def _file_metadata(out: Path, title: str):
    ext = out.suffix.lower()
    creator = "taxi-sim plot"
    if ext == ".png":
        return {"Title": title, "Software": creator}
    if ext == ".pdf":
        return {"Title": title, "Creator": creator, "CreationDate": None}
    if ext == ".svg":
        return {"Title": title, "Creator": creator, "Date": None}
    return None

