"""Declarative input schemas: each key of each input file kind is declared once.

A :class:`Schema` is a list of :class:`Key` declarations (name, unit kind,
default, rule, description).  The same declaration drives the loader
(:meth:`Schema.read` checks and converts a :class:`~taxi_sim.yamlio.Section`),
``taxi-sim check``, the sweep overrides and the key tables of the format docs
(:meth:`Schema.markdown`; a test compares them with ``docs/*-format.md``).

Kinds: a unit kind of :mod:`taxi_sim.units` ('length', 'force', 'pressure',
...), or one of ``number``, ``integer``, ``text``, ``boolean``, ``path``,
``mapping`` (a nested :class:`Schema`), ``named`` (name -> nested schema),
``list``, ``any``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from .yamlio import Section

REQUIRED = object()   # the default of a key that must be given

_PLAIN = {"number", "integer", "text", "boolean", "path", "mapping", "named", "list", "any"}


@dataclass(frozen=True)
class Key:
    """One input key.

    Parameters
    ----------
    name : str
    kind : str
        Unit kind or plain kind (see the module docstring).
    default : Any
        ``REQUIRED``, None (optional, no value), or a value (may carry a unit: ``'14.7 psi'``).
    doc : str
        One-line description for the format docs.
    positive, nonnegative : bool
        Sign rules.
    choices : tuple, optional
        Accepted values of a text key.
    range : (lo, hi), optional
        Closed interval of accepted values (SI).
    schema : Schema, optional
        Nested schema of a ``mapping`` or ``named`` key.
    check : callable, optional
        ``check(value) -> str | None``: a reason to refuse the value.
    """

    name: str
    kind: str
    default: Any = None
    doc: str = ""
    positive: bool = False
    nonnegative: bool = False
    choices: tuple | None = None
    range: tuple | None = None
    schema: "Schema | None" = None
    check: Callable | None = None

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    def read(self, sec: Section):
        """The key's checked SI value from ``sec`` (its default when absent)."""
        missing = self.name not in sec
        if missing and self.required:
            raise sec.error(None, f"missing key {sec.keypath(self.name)!r} ({self.describe()})")
        d = None if self.required else self.default
        k = self.kind
        if k == "mapping":
            value = self.schema.read(sec.section(self.name)) if not missing else None
        elif k == "named":
            value = {n: self.schema.read(s) for n, s in sec.named_sections(self.name)} if not missing else None
        elif k in ("number", "integer"):
            value = sec.number(self.name, d, positive=self.positive, nonnegative=self.nonnegative,
                               integer=k == "integer")
        elif k == "text":
            value = sec.string(self.name, d, choices=self.choices)
        elif k == "boolean":
            value = sec.boolean(self.name, d)
        elif k == "path":
            value = sec.path_value(self.name, d)
        elif k == "list":
            value = sec.list(self.name, d)
        elif k == "any":
            value = sec.raw(self.name, d)
        else:
            value = sec.quantity(self.name, k, d, positive=self.positive, nonnegative=self.nonnegative)
        if value is not None and not missing:
            if self.range is not None and not self.range[0] <= value <= self.range[1]:
                raise sec.error(self.name, f"{sec.data[self.name]!r} is outside {self.range[0]:g} to "
                                           f"{self.range[1]:g} ({self.describe()})")
            if self.check is not None:
                reason = self.check(value)
                if reason:
                    raise sec.error(self.name, reason)
        return value

    def describe(self) -> str:
        """The accepted form, in words ('a length', 'a number > 0', 'one of ...')."""
        if self.choices:
            return "one of " + ", ".join(map(repr, self.choices))
        if self.kind in _PLAIN:
            words = {"number": "a number", "integer": "a whole number", "text": "text", "boolean": "true or false",
                     "path": "a file path", "mapping": "a mapping", "named": "a mapping of names to mappings",
                     "list": "a list", "any": "a value"}[self.kind]
        else:
            words = "a " + self.kind.replace("_", " ") + " with a unit"
        if self.positive:
            words += " > 0"
        elif self.nonnegative:
            words += " >= 0"
        return words


@dataclass(frozen=True)
class Schema:
    """The keys of one mapping of an input file."""

    name: str
    keys: tuple
    doc: str = ""
    extra: tuple = field(default=())   # keys accepted but read by hand (documented elsewhere)

    def __post_init__(self):
        names = [k.name for k in self.keys]
        if len(set(names)) != len(names):
            raise ValueError(f"schema {self.name}: a key is declared twice")

    @property
    def names(self) -> tuple:
        return tuple(k.name for k in self.keys) + tuple(self.extra)

    def key(self, name: str) -> Key:
        for k in self.keys:
            if k.name == name:
                return k
        raise KeyError(name)

    def read(self, sec: Section) -> dict:
        """Check the keys of ``sec`` (unknown ones refused, with a suggestion) and read each one."""
        sec.check_keys(self.names, [k.name for k in self.keys if k.required])
        return {k.name: k.read(sec) for k in self.keys}

    def markdown(self) -> str:
        """The key table of the format docs: key, kind, default, description."""
        rows = ["| key | accepts | default | meaning |", "| --- | --- | --- | --- |"]
        for k in self.keys:
            default = "required" if k.required else ("-" if k.default is None else f"`{k.default}`")
            rows.append(f"| `{k.name}` | {k.describe()} | {default} | {k.doc} |")
        return "\n".join(rows)


#: Every schema by name (``aircraft.strut``, ...): the doc-table generator and ``taxi-sim check`` read it.
REGISTRY: dict = {}
