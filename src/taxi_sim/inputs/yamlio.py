"""YAML reading with line numbers, and checked access to keys.

Every input file kind (runway, tire, aircraft, scenario) is read through
:class:`Section`, so that every error names the file, the key path and the
YAML line, and says what is accepted.

Hostile files are refused before they hang or exhaust the reader: the file
is read through :func:`taxi_sim.inputs.fileio.read_text` (regular files, bounded
size), mappings and lists may nest at most :data:`MAX_DEPTH` levels, and
aliases may add at most :data:`MAX_ALIAS_EXPANSION` values to the document
("billion laughs").  Messages quote values through :func:`short`, which never
walks a whole structure.
"""

from __future__ import annotations

import difflib
import math
import re
from pathlib import Path

import yaml

from ..errors import InputError, short
from .fileio import read_text
from .units import to_si

#: Deepest nesting of mappings and lists in an input file (real files nest 4-5 levels).
MAX_DEPTH = 64
#: Most values that aliases (``*name``) may add to a document; merge keys of real files add tens.
MAX_ALIAS_EXPANSION = 100_000


_MISSING = object()

#: A bare number written as text: YAML 1.1 (PyYAML) reads ``1e-6`` and ``-1e-8`` as strings.
_PLAIN_NUMBER = re.compile(r"^\s*[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\s*$")


class LineDict(dict):
    """A mapping that remembers the YAML line of each key."""

    lines: dict
    start_line: int | None = None


class LineList(list):
    """A sequence that remembers the YAML line of each item."""

    lines: list
    start_line: int | None = None


class _Limits:
    """Lines kept, a nesting limit and an alias-expansion limit, for a loader built on PyYAML's composer."""

    def _start(self, source_path):
        self.source_path = source_path
        self.duplicate = None
        self._depth = 0
        self._sizes = {}
        self._expanded = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.events.AliasEvent):
            mark = self.peek_event().start_mark
            node = super().compose_node(parent, index)
            self._expanded += self._sizes.get(id(node), 1)
            if self._expanded > MAX_ALIAS_EXPANSION:
                raise InputError(f"aliases (*name) expand to more than {MAX_ALIAS_EXPANSION:,} values; expected "
                                 "a file that uses aliases sparingly (an alias bomb is refused)",
                                 file=self.source_path, line=mark.line + 1)
            return node
        self._depth += 1
        if self._depth > MAX_DEPTH:
            mark = self.peek_event().start_mark
            raise InputError(f"mappings and lists nested more than {MAX_DEPTH} levels deep; expected an input "
                             "file (they nest a few levels)", file=self.source_path, line=mark.line + 1)
        try:
            node = super().compose_node(parent, index)
        finally:
            self._depth -= 1
        if isinstance(node, yaml.SequenceNode):
            self._sizes[id(node)] = 1 + sum(self._sizes.get(id(c), 1) for c in node.value)
        elif isinstance(node, yaml.MappingNode):
            self._sizes[id(node)] = 1 + sum(self._sizes.get(id(k), 1) + self._sizes.get(id(v), 1)
                                            for k, v in node.value)
        return node


class _Loader(_Limits, yaml.SafeLoader):
    """PyYAML's safe loader, with lines kept, a nesting limit and an alias-expansion limit."""

    def __init__(self, text, source_path=None):
        self._start(source_path)
        super().__init__(text)


try:
    from yaml._yaml import CParser as _CParser  # libyaml's scanner and parser (PyYAML built with it)
except ImportError:  # pragma: no cover - a PyYAML without libyaml
    _CParser = None

if _CParser is not None:
    class _FastLoader(_Limits, yaml.composer.Composer, _CParser, yaml.constructor.SafeConstructor,
                      yaml.resolver.Resolver):
        """:class:`_Loader` on libyaml's parser events (the same composer, limits, constructors, resolver,
        nodes and lines; about 6x faster): used when the pure-Python reader accepts every character; on
        any YAML error the file goes to :class:`_Loader`, whose messages are the ones a user gets."""

        def __init__(self, text, source_path=None):
            self._start(source_path)
            _CParser.__init__(self, text)
            yaml.composer.Composer.__init__(self)
            yaml.constructor.SafeConstructor.__init__(self)
            yaml.resolver.Resolver.__init__(self)
else:  # pragma: no cover
    _FastLoader = None


def _construct_mapping(loader, node):
    explicit = sum(1 for k, _ in node.value if k.tag != "tag:yaml.org,2002:merge")
    loader.flatten_mapping(node)
    merged = len(node.value) - explicit  # flatten_mapping puts merged (<<) entries first
    result = LineDict()
    result.lines = {}
    result.start_line = node.start_mark.line + 1
    for index, (key_node, value_node) in enumerate(node.value):
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, (str, int, float, bool)):
            raise InputError(f"a mapping key must be a plain name, got {short(key)}",
                             file=getattr(loader, "source_path", None), line=key_node.start_mark.line + 1)
        key = str(key)
        if index < merged and key in result:
            continue  # the first merged mapping wins among merged ones
        if key in result and index >= merged and result.lines.get(key, -1) < 0:
            pass  # an explicit key overrides a merged one
        elif key in result:
            # Reported after loading, when the key path of this mapping is known (_raise_duplicate).
            if getattr(loader, "duplicate", None) is None:
                loader.duplicate = (result, key, key_node.start_mark.line + 1, abs(result.lines[key]))
            continue
        try:
            result[key] = loader.construct_object(value_node, deep=True)
        except InputError as exc:  # a value refused while built: name its key path, from the inside out
            raise _under(exc, key) from None
        result.lines[key] = key_node.start_mark.line + 1 if index >= merged else -(key_node.start_mark.line + 1)
    return result


def _under(exc: InputError, key: str, index: bool = False) -> InputError:
    """``exc`` with ``key`` (or ``[index]``) put in front of its key path."""
    inner = exc.key or ""
    if index:
        path = f"[{key}]" + inner if inner.startswith("[") or not inner else f"[{key}].{inner}"
    else:
        path = key + (inner if inner.startswith("[") else f".{inner}" if inner else "")
    return InputError(exc.reason, file=exc.file, key=path, line=exc.line)


def _construct_sequence(loader, node):
    items = []
    for i, child in enumerate(node.value):
        try:
            items.append(loader.construct_object(child, deep=True))
        except InputError as exc:
            raise _under(exc, str(i), index=True) from None
    result = LineList(items)
    result.lines = [child.start_mark.line + 1 for child in node.value]
    result.start_line = node.start_mark.line + 1
    return result


def _construct_int(loader, node):
    """A YAML integer; one too large to be a number of the program (beyond 1.8e308, a float's range) is refused
    here with its line, before it can overflow a conversion (a count or duration of 10^400)."""
    text = str(node.value).replace("_", "").lstrip("+-")
    digits = len(text.lstrip("0")) if text.isdigit() else 0
    if digits > 308:
        raise InputError(f"the integer {short(node.value)} ({digits} digits) is too large to be a number (beyond "
                         "1.8e308); accepted: a number of at most 308 digits, within the key's range (taxi-sim "
                         "check names it)", file=getattr(loader, "source_path", None),
                         line=node.start_mark.line + 1)
    return loader.construct_yaml_int(node)


for _cls in (_Loader, _FastLoader):
    if _cls is not None:
        _cls.add_constructor("tag:yaml.org,2002:int", _construct_int)
        _cls.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
        _cls.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def _compose(text, path):
    """(loader, data) of ``text``: libyaml's parser when it is there and the text is one the pure-Python
    reader accepts, else (and on any YAML error, to raise it with PyYAML's own words) the pure-Python one."""
    if _FastLoader is not None and not yaml.reader.Reader.NON_PRINTABLE.search(text):
        loader = _FastLoader(text, path)
        try:
            return loader, loader.get_single_data()
        except yaml.YAMLError:
            pass
        finally:
            loader.dispose()
    loader = _Loader(text, path)
    try:
        return loader, loader.get_single_data()
    finally:
        loader.dispose()


def load_yaml(path, what: str = "file") -> "Section":
    """Read a YAML file whose top level is a mapping.

    Parameters
    ----------
    path : str or Path
        The file.
    what : str
        What kind of file this is, for messages ("runway file").

    Returns
    -------
    Section
        The top-level mapping.

    Raises
    ------
    InputError
        Missing or unreadable file, YAML syntax error (with its line), a top
        level that is not a mapping.
    """
    path = Path(path)
    text = read_text(path, f"{what} (YAML)")
    if "\0" in text:
        line = text[:text.index("\0")].count("\n") + 1
        raise InputError(f"holds a NUL character; expected {_article(what)} {what} (YAML text)", file=str(path),
                         line=line)
    try:
        loader, data = _compose(text, str(path))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "syntax error"
        if exc.context and exc.context_mark is not None and exc.context_mark.line + 1 != line:
            start = exc.context_mark.line + 1
            problem = f"{problem} ({exc.context} that starts at line {start})"
            line = start if "quoted" in exc.context else line
        raise InputError(f"YAML syntax error: {problem}", file=str(path), line=line) from None
    except yaml.reader.ReaderError as exc:
        line = text[:exc.position].count("\n") + 1
        raise InputError(f"YAML cannot hold the character #x{exc.character:04x}; expected {_article(what)} {what} "
                         "(YAML text)", file=str(path), line=line) from None
    except yaml.YAMLError as exc:
        raise InputError(f"YAML error: {' '.join(str(exc).split())[:200]}", file=str(path)) from None
    if loader.duplicate is not None:
        _raise_duplicate(data, loader.duplicate, str(path))
    if not isinstance(data, LineDict):
        raise InputError(f"{_article(what)} {what} must be a YAML mapping of keys to values, got "
                         f"{_type_name(data) if data is not None else 'an empty file'}", file=str(path))
    return Section(data, file=str(path), path="")


def _article(word: str) -> str:
    return "an" if word[:1].lower() in "aeiou" else "a"


def _find_path(node, target, path="", seen=None):
    """Dotted key path (as :meth:`Section.keypath` writes it) of the mapping ``target`` inside ``node``.

    Each mapping or list is visited once (aliases share them), so the walk is
    bounded by the size of the file, not of its expansion.
    """
    if node is target:
        return path
    seen = set() if seen is None else seen
    if isinstance(node, (dict, list)):
        if id(node) in seen:
            return None
        seen.add(id(node))
    if isinstance(node, dict):
        for key, value in node.items():
            found = _find_path(value, target, f"{path}.{key}" if path else str(key), seen)
            if found is not None:
                return found
    elif isinstance(node, list):
        for i, value in enumerate(node):
            found = _find_path(value, target, f"{path}[{i}]", seen)
            if found is not None:
                return found
    return None


def _raise_duplicate(data, duplicate, file):
    mapping, key, line, first = duplicate
    parent = _find_path(data, mapping)
    keypath = f"{parent}.{key}" if parent else key
    kind = _NAMED.get(parent.rsplit(".", 1)[-1] if parent else "")
    if kind:
        reason = (f"two {kind}s named {key!r} (lines {first} and {line}); {kind} names must be unique")
    else:
        reason = f"key {key!r} appears twice in the same mapping (lines {first} and {line}); a key may appear once"
    raise InputError(reason, file=file, key=keypath, line=line)


#: Mappings whose keys are names of things, for the duplicate-key message.
_NAMED = {"struts": "strut", "wheels": "wheel", "stations": "station", "modes": "mode"}


def _type_name(value) -> str:
    if isinstance(value, bool):
        return repr(value)
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, str):
        return f"the text {short(value)}"
    if value is None:
        return "nothing"
    return short(value)


class Section:
    """Checked access to one YAML mapping.

    Parameters
    ----------
    data : dict
        The mapping (a :class:`LineDict` when read from a file).
    file : str
        The file it came from.
    path : str
        Its dotted key path in the file ('' for the top level).
    """

    def __init__(self, data: dict, file: str | None, path: str = ""):
        self.data = data
        self.file = file
        self.path = path
        self._used: set[str] = set()

    # -- locations -------------------------------------------------------
    def keypath(self, key) -> str:
        return f"{self.path}.{key}" if self.path else str(key)

    def line(self, key=None):
        lines = getattr(self.data, "lines", {})
        if key is not None and key in lines:
            return abs(lines[key])
        return getattr(self.data, "start_line", None)

    def error(self, key, reason: str) -> InputError:
        """An :class:`InputError` located at ``key`` of this section."""
        return InputError(reason, file=self.file, key=self.keypath(key) if key is not None else self.path or None,
                          line=self.line(key))

    def __contains__(self, key) -> bool:
        return key in self.data

    def keys(self):
        return list(self.data.keys())

    # -- structure -------------------------------------------------------
    def check_keys(self, allowed, required=()) -> None:
        """Fail on a key that is not in ``allowed`` (with a suggestion) or a missing required one."""
        allowed = list(allowed)
        for key in self.data:
            if key not in allowed:
                close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
                hint = f"; did you mean {close[0]!r}?" if close else f"; accepted keys: {', '.join(allowed)}"
                raise self.error(key, f"unknown key {short(key)}{hint}")
        for key in required:
            if key not in self.data:
                raise self.error(None, f"missing key {key!r}")

    def raw(self, key, default=_MISSING):
        if key not in self.data:
            if default is _MISSING:
                raise self.error(None, f"missing key {self.keypath(key)!r}")
            return default
        self._used.add(key)
        return self.data[key]

    def section(self, key, default=_MISSING) -> "Section":
        value = self.raw(key, default)
        if value is default and default is not _MISSING and key not in self.data:
            return Section(LineDict(), self.file, self.keypath(key)) if default is None else default
        if not isinstance(value, dict):
            raise self.error(key, f"expected a mapping of keys to values, got {_type_name(value)}")
        return Section(value, self.file, self.keypath(key))

    def sections(self, key) -> list["Section"]:
        """A list of mappings, each as a Section."""
        items = self.list(key)
        out = []
        for i, item in enumerate(items):
            if not isinstance(item, dict):
                raise InputError(f"expected a mapping, got {_type_name(item)}", file=self.file,
                                 key=f"{self.keypath(key)}[{i}]", line=_item_line(items, i))
            out.append(Section(item, self.file, f"{self.keypath(key)}[{i}]"))
        return out

    def named_sections(self, key) -> list[tuple[str, "Section"]]:
        """A mapping of name -> mapping, as (name, Section) pairs in file order."""
        sub = self.section(key)
        out = []
        for name, value in sub.data.items():
            if not isinstance(value, dict):
                raise sub.error(name, f"expected a mapping of keys to values, got {_type_name(value)}")
            out.append((str(name), Section(value, self.file, sub.keypath(name))))
        return out

    def list(self, key, default=_MISSING) -> list:
        value = self.raw(key, default)
        if key not in self.data:
            return value
        if not isinstance(value, list):
            raise self.error(key, f"expected a list, got {_type_name(value)}")
        return value

    # -- values ----------------------------------------------------------
    def quantity(self, key, kind: str, default=_MISSING, *, positive=False, nonnegative=False,
                 default_unit=None) -> float:
        """A value with a unit, converted to SI; ``default`` may itself carry a unit."""
        if key not in self.data:
            if default is _MISSING:
                raise self.error(None, f"missing key {self.keypath(key)!r} (a {kind.replace('_', ' ')})")
            if default is None:
                return None
            value = to_si(default, kind)
        else:
            value = to_si(self.raw(key), kind, file=self.file, key=self.keypath(key), line=self.line(key),
                          default_unit=default_unit)
        if positive and not value > 0:
            raise self.error(key, f"must be greater than zero, got {short(self.data.get(key, default))}")
        if nonnegative and value < 0:
            raise self.error(key, f"must not be negative, got {short(self.data.get(key, default))}")
        return value

    def number(self, key, default=_MISSING, *, positive=False, nonnegative=False, integer=False):
        """A plain number (no unit)."""
        value = self.raw(key, default)
        if key not in self.data:
            return value
        if isinstance(value, str) and _PLAIN_NUMBER.match(value):
            value = float(value)  # YAML 1.1 reads 1e-6 (no dot) as text
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(key, f"expected a number, got {_type_name(value)}")
        if not math.isfinite(value):
            raise self.error(key, f"expected a finite number, got {short(value)}")
        if integer and int(value) != value:
            raise self.error(key, f"expected a whole number, got {short(value)}")
        if positive and not value > 0:
            raise self.error(key, f"must be greater than zero, got {short(value)}")
        if nonnegative and value < 0:
            raise self.error(key, f"must not be negative, got {short(value)}")
        return int(value) if integer else float(value)

    def string(self, key, default=_MISSING, choices=None) -> str:
        value = self.raw(key, default)
        if key not in self.data:
            return value
        if not isinstance(value, str):
            raise self.error(key, f"expected text, got {_type_name(value)}")
        if choices is not None and value not in choices:
            close = difflib.get_close_matches(value, list(choices), n=1, cutoff=0.6)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise self.error(key, f"{short(value)} is not one of {', '.join(map(repr, choices))}{hint}")
        return value

    def boolean(self, key, default=_MISSING) -> bool:
        value = self.raw(key, default)
        if key not in self.data:
            return value
        if not isinstance(value, bool):
            raise self.error(key, f"expected true or false, got {_type_name(value)}")
        return value

    def path_value(self, key, default=_MISSING) -> Path:
        """A file path, relative to the directory of this file."""
        value = self.string(key, default)
        if value is None:
            return None
        p = Path(value)
        if not p.is_absolute() and self.file:
            p = Path(self.file).parent / p
        return p


def _item_line(items, i):
    lines = getattr(items, "lines", None)
    if lines and i < len(lines):
        return lines[i]
    return getattr(items, "start_line", None)


def item_line(items, i):
    """YAML line of item ``i`` of a list read by :func:`load_yaml`, or None."""
    return _item_line(items, i)
