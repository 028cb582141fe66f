"""Checking and converting what the writer is given: times, columns, metadata values, topic names."""

from __future__ import annotations

import json
import math
import operator
import os
import re
from collections.abc import Mapping
from typing import Any

import numpy as np

#: Field types accepted by :meth:`McapWriter.add_topic`.
FIELD_TYPES = ("number", "integer", "boolean", "string")
#: Package of every message type.
SCHEMA_PACKAGE = "taxi_sim"

_SEGMENT_CLEAN = re.compile(r"[^0-9A-Za-z]+")
_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def time_ns(time_s: Any) -> int:
    """Simulated time in seconds -> integer nanoseconds (``round(t * 1e9)``)."""
    t = float(time_s)
    if not math.isfinite(t) or t < 0.0:
        raise ValueError(f"time must be finite and non-negative, got {time_s!r}")
    return round(t * 1e9)


def _plain(value: Any) -> Any:
    """Plain JSON-encodable Python: numpy -> Python, NaN -> None, paths -> str."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    elif isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, (str, int, bool)) or value is None:
        return value
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        return [_plain(v) for v in value]
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    return str(value)


def as_text(value: Any) -> str:
    """A metadata value as a string: strings unchanged, anything else as compact JSON."""
    if isinstance(value, str):
        return value
    return json.dumps(_plain(value), separators=(",", ":"), allow_nan=False)


def camel(segment: str) -> str:
    words = [w for w in _SEGMENT_CLEAN.split(segment) if w]
    name = "".join(w[:1].upper() + w[1:] for w in words) or "Topic"
    return name if name[0].isalpha() else "T" + name


def schema_names(topic: str) -> tuple[str, str]:
    """Message type names of a topic: from its first path segment, and from its full path.

    ``/strut/nose`` -> ``("taxi_sim.Strut", "taxi_sim.StrutNose")``.
    """
    segments = [s for s in topic.split("/") if s]
    if not segments or not any(_SEGMENT_CLEAN.sub("", s) for s in segments):
        raise ValueError(f"topic {topic!r} has no name")
    return (f"{SCHEMA_PACKAGE}.{camel(segments[0])}",
            f"{SCHEMA_PACKAGE}." + "".join(camel(s) for s in segments))


def check_fields(topic: str, fields: Mapping[str, str], descriptions, types) -> None:
    """A topic's fields: identifiers, each of one of ``types``; descriptions only for those fields (else ValueError)."""
    if not fields:
        raise ValueError(f"topic {topic!r} needs at least one field")
    for name, kind in fields.items():
        if not isinstance(name, str) or not _IDENT.match(name):
            raise ValueError(f"topic {topic!r}: field name {name!r} is not an identifier "
                             "(letters, digits and '_', not starting with a digit)")
        if kind not in types:
            raise ValueError(f"topic {topic!r}, field {name!r}: type must be one of {types}, got {kind!r}")
    unknown = set(descriptions or {}) - set(fields)
    if unknown:
        raise ValueError(f"topic {topic!r}: descriptions for unknown fields {sorted(unknown)}")


def as_int(value: Any, where: str) -> int:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{where}: integer expected, got {value!r}")
    try:
        return operator.index(value)
    except TypeError:
        pass
    if isinstance(value, (float, np.floating)):
        x = float(value)
        if math.isfinite(x) and x.is_integer():
            return int(x)
        raise ValueError(f"{where}: integer expected, got {value!r}")
    raise TypeError(f"{where}: integer expected, got {value!r}")


def column(column: Any, kind: str, n: int, topic: str, name: str) -> np.ndarray:
    """Check one column of :meth:`McapWriter.write_many` (no copy when it is already right)."""
    arr = column if isinstance(column, np.ndarray) else np.asarray(column)
    if arr.shape != (n,):
        raise ValueError(f"topic {topic!r}, field {name!r}: expected shape ({n},), got {arr.shape}")
    k = arr.dtype.kind
    if kind == "number":
        if k == "f" or k in "biu":
            return arr
        raise TypeError(f"topic {topic!r}, field {name!r}: numeric column expected, got dtype "
                        f"{arr.dtype}")
    if kind == "boolean":
        if k == "b":
            return arr
        raise TypeError(f"topic {topic!r}, field {name!r}: boolean column expected, got dtype "
                        f"{arr.dtype}")
    if kind == "integer":
        if k in "iu":
            return arr
        if k == "f":
            if n and not (np.isfinite(arr).all() and (arr == np.round(arr)).all()):
                raise ValueError(f"topic {topic!r}, field {name!r}: integer values expected")
            return arr.astype(np.int64)
        raise TypeError(f"topic {topic!r}, field {name!r}: integer column expected, got dtype "
                        f"{arr.dtype}")
    if k == "U" or (k == "O" and all(isinstance(v, str) for v in arr)):
        return arr
    raise TypeError(f"topic {topic!r}, field {name!r}: string column expected, got dtype {arr.dtype}")


def round_significant(values: np.ndarray, bits: int) -> np.ndarray:
    """Doubles rounded to ``bits`` significant mantissa bits (of 52), to nearest; NaN and inf kept as they are.

    The relative change is at most 2**-(bits + 1); the dropped low bits become
    zeros, which compress (the noise of the last digits does not).
    """
    a = np.ascontiguousarray(values, dtype=np.float64)
    drop = 52 - int(bits)
    if drop <= 0:
        return a
    u = a.view(np.uint64)
    r = ((u + np.uint64(1 << (drop - 1))) & ~np.uint64((1 << drop) - 1)).view(np.float64)
    return np.where(np.isfinite(a) & np.isfinite(r), r, a)
