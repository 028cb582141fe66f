"""The panels of ``taxi-sim plot``: the five default panels, or one per field matched by ``--signals``."""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .labels import description, field_unit, ylabel
from .meta import choose_main, nose_strut, struts

#: Colours of topics when a single run is plotted with ``signals``.
TOPIC_COLORS = ("#1f4e9c", "#c0392b", "#2e8b57", "#d68910", "#7d3c98", "#17a589", "#5d6d7e", "#a04000",
                "#e84393", "#808000")
#: Line styles (strut, station or topic within a panel when several runs are overlaid).
STYLES = ("-", (0, (5, 2)), (0, (1, 1.5)), (0, (6, 2, 1.5, 2)), (0, (2.5, 1.5)), (0, (8, 2, 1.5, 2, 1.5, 2)),
          (0, (10, 3)), (0, (3, 1, 1, 1, 1, 1)))


@dataclass
class Line:
    run: int
    topic: str
    field: str
    style: object
    key: str            # what the line style means, for the panel legend
    color: str | None = None


@dataclass
class Panel:
    title: str
    ylabel: str
    factor: float
    lines: list
    band: bool = False
    zero: bool = False        # draw the zero line
    boolean: bool = False     # 0/1 steps
    from_zero: bool = False   # y axis from 0 (loads that stay positive)


def default_panels(runs, units):
    noses = [nose_strut(r) for r in runs]
    main = choose_main(runs, noses)
    mains = []
    for r in runs:
        s = struts(r)
        mains.append(main if main in s else choose_main([r], [nose_strut(r)]))
    lf = field_unit("vertical_load_N", units)
    ls_ = field_unit("stroke_m", units)
    nose_name = join_names(noses)
    main_name = join_names(mains)
    panels = []
    acc = []
    for i, r in enumerate(runs):
        acc.append(Line(i, "/stations", "pilot_accel_g", STYLES[0], "pilot station"))
        acc.append(Line(i, "/stations", "cg_accel_g", STYLES[1], "CG"))
    panels.append(Panel("Incremental vertical acceleration", "Acceleration [g]", 1.0, acc,
                         band=True, zero=True))
    panels.append(Panel(f"Nose gear vertical load, strut {nose_name}", ylabel(lf), lf.factor,
                         [Line(i, f"/strut/{n}", "vertical_load_N", STYLES[0], n)
                          for i, n in enumerate(noses) if n], from_zero=True))
    panels.append(Panel(f"Main gear vertical load, strut {main_name} (most loaded main strut)",
                         ylabel(lf), lf.factor,
                         [Line(i, f"/strut/{m}", "vertical_load_N", STYLES[0], m)
                          for i, m in enumerate(mains) if m], from_zero=True))
    for field, title, unit, zero in (
            ("drag_load_N", "Drag load, rearward +", lf, True),
            ("stroke_m", "Stroke, compression +", ls_, False)):
        lines = []
        for i, (n, m) in enumerate(zip(noses, mains)):
            if n:
                lines.append(Line(i, f"/strut/{n}", field, STYLES[0], n))
            if m:
                lines.append(Line(i, f"/strut/{m}", field, STYLES[1], m))
        panels.append(Panel(f"{title}, struts {nose_name} and {main_name}",
                             ylabel(field_unit(field, units)), unit.factor, lines, zero=zero))
    return panels, noses, mains


def join_names(items):
    uniq = list(dict.fromkeys(n for n in items if n))
    return " / ".join(uniq) if uniq else "(none)"


def available_signals(runs) -> list[str]:
    """Every 'topic.field' name in the runs (numeric and boolean fields), in file order."""
    names = []
    seen = set()
    for r in runs:
        for topic, data in r.topics.items():
            for field, values in data.items():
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


def signal_panels(runs, patterns, units):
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
                lines.append(Line(i, topic, field, style, topic, color))
        where = topics[0] if len(topics) == 1 else f"{len(topics)} topics"
        what = description(topics[0], field) or fu.quantity  # the signal table's words when it has the field
        panels.append(Panel(f"{what[:1].upper() + what[1:]} ({field}): {where}", ylabel(fu), fu.factor, lines,
                             zero=not boolean, boolean=boolean))
    return panels
