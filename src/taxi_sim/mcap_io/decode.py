"""Decoding one channel's messages into columns: numpy for the fixed layout, Python otherwise.

:class:`ChannelDecoder` takes a channel's messages chunk by chunk, as byte
offsets of Message records in a decompressed chunk, and gives the log times
[ns] and one array per field:

* protobuf in the writer's fixed layout (every field present, in number
  order, the same bytes at the same places: :func:`.protobuf.layout`): a run of
  consecutive records is one slice of the chunk viewed as a structured array;
  the keys are checked to be where the layout puts them;
* other protobuf (fields left out at their proto3 default, other orders, unknown
  fields skipped): decoded message by message;
* JSON (channel ``message_encoding`` ``"json"``, the files of taxi-sim 0.1):
  ``json.loads`` per message; a number field that is null or absent is NaN.

Anything else raises :class:`Unreadable` with what is wrong.
"""

from __future__ import annotations

import json

import numpy as np

from . import protobuf as pb

_HEADER = 31


class Unreadable(Exception):
    """A channel or message taxi-sim cannot read as a flat time history."""


class ChannelDecoder:
    """Collects and decodes the messages of one channel.

    Parameters
    ----------
    topic : str
    encoding : str
        The channel's message encoding (``"protobuf"`` or ``"json"``).
    schema : tuple of (name, encoding, data) or None
    """

    def __init__(self, topic: str, encoding: str, schema):
        self.topic, self.encoding = topic, encoding
        name, sencoding, data = schema if schema is not None else ("", "", b"")
        self.schema_name, self.schema_encoding = name, sencoding
        self.pieces: list[tuple[np.ndarray, dict]] = []
        self.json_rows: list = []  # (log_time, dict) for JSON
        self.fields: dict[str, str] = {}  # name -> JSON type
        self._fixed = None
        if encoding == "protobuf":
            if sencoding != "protobuf":
                raise Unreadable(f"protobuf messages need a protobuf schema (a FileDescriptorSet), "
                                 f"got schema encoding {sencoding!r}")
            try:
                fields = pb.message_fields(data, name)
            except (pb.DecodeError, UnicodeDecodeError) as err:
                raise Unreadable(f"schema {name!r} is not a usable FileDescriptorSet: {err}") from None
            self.proto = {number: (fname, ptype) for fname, number, ptype in fields}
            self.fields = {fname: pb.JSON_TYPE[ptype] for fname, _, ptype in fields}
            if [number for _, number, _ in fields] == list(range(1, len(fields) + 1)):
                lay = pb.layout([(fname, ptype) for fname, _, ptype in fields])
                if lay is not None:
                    self._fixed = _Fixed(lay, [fname for fname, _, _ in fields],
                                         [ptype for _, _, ptype in fields])
        elif encoding == "json":
            self.properties = {}
            if sencoding == "jsonschema" and data:
                try:
                    schema_obj = json.loads(data)
                except (ValueError, UnicodeDecodeError) as err:
                    raise Unreadable(f"JSON schema {name!r} is not JSON: {err}") from None
                props = schema_obj.get("properties") if isinstance(schema_obj, dict) else None
                if isinstance(props, dict):
                    self.properties = {k: _json_type(v) for k, v in props.items()}
            elif sencoding not in ("", "jsonschema"):
                raise Unreadable(f"JSON messages with a {sencoding!r} schema; expected a JSON Schema")
        else:
            what = f" (schema encoding {sencoding!r})" if sencoding else ""
            raise Unreadable(f"message encoding {encoding!r}{what} is not read; taxi-sim reads protobuf "
                             "(FileDescriptorSet schemas) and JSON")

    # ------------------------------------------------------------------ input
    def add(self, chunk: np.ndarray, offsets: np.ndarray) -> None:
        """Messages at these offsets of a decompressed chunk (uint8 array)."""
        if offsets.size == 0:
            return
        if self._fixed is not None:
            piece = self._fixed.decode(chunk, offsets)
            if piece is not None:
                self.pieces.append(piece)
                return
        lengths = chunk[offsets[:, None] + np.arange(1, 9)].copy().view("<u8").ravel().astype(np.int64)
        ns = chunk[offsets[:, None] + np.arange(15, 23)].copy().view("<u8").ravel()
        for off, size, t in zip(offsets.tolist(), lengths.tolist(), ns.tolist()):
            self.add_loose(t, chunk[off + _HEADER:off + 9 + size].tobytes())

    def add_loose(self, log_time: int, data: bytes) -> None:
        """One message (its data bytes)."""
        if self.encoding == "json":
            self.json_rows.append((log_time, self._json(data, len(self.json_rows))))
        else:
            self.pieces.append(self._proto_one(log_time, data))

    def _proto_one(self, log_time: int, data: bytes):
        values = {fname: pb.default(ptype) for fname, ptype in self.proto.values()}
        try:
            for number, wire, raw in pb.fields_of(data):
                if number in self.proto:
                    fname, ptype = self.proto[number]
                    values[fname] = pb.scalar(ptype, wire, raw)
        except (pb.DecodeError, UnicodeDecodeError) as err:
            raise Unreadable(f"a message at log time {log_time} ns does not decode as "
                             f"{self.schema_name}: {err}") from None
        cols = {fname: np.array([values[fname]], dtype=pb.numpy_dtype(ptype))
                for fname, ptype in self.proto.values()}
        return np.array([log_time], dtype=np.uint64), cols

    def _json(self, data: bytes, i: int) -> dict:
        try:
            row = json.loads(data)
        except (ValueError, UnicodeDecodeError) as err:
            raise Unreadable(f"message {i} is not JSON: {err}") from None
        if not isinstance(row, dict):
            raise Unreadable(f"message {i} is a JSON {type(row).__name__}, not an object of fields")
        for name, value in row.items():
            kind = self.properties.get(name)
            if value is None or kind is None:
                continue
            ok = {"number": isinstance(value, (int, float)) and not isinstance(value, bool),
                  "integer": isinstance(value, int) and not isinstance(value, bool),
                  "boolean": isinstance(value, bool), "string": isinstance(value, str)}.get(kind, True)
            if not ok:
                raise Unreadable(f"message {i}: field {name!r} is {value!r}, not a {kind} as its schema says")
        return row

    # ------------------------------------------------------------------ output
    def result(self) -> tuple[np.ndarray, dict]:
        """(log times [ns] int64, field -> array), in the order received."""
        if self.encoding == "json":
            return self._json_result()
        names = list(self.fields)
        if not self.pieces:
            return np.zeros(0, dtype=np.int64), {n: np.zeros(0, dtype=pb.numpy_dtype(p))
                                                 for n, p in self.proto.values()}
        ns = np.concatenate([p[0] for p in self.pieces]).astype(np.int64)
        cols = {n: np.concatenate([p[1][n] for p in self.pieces]) for n in names}
        return ns, cols

    def _json_result(self):
        names = list(self.properties) or list(dict.fromkeys(k for _, r in self.json_rows for k in r))
        ns = np.array([t for t, _ in self.json_rows], dtype=np.int64)
        cols = {}
        for name in names:
            values = [r.get(name) for _, r in self.json_rows]
            cols[name] = _column_for_read(values, self.properties.get(name))
            self.fields[name] = _kind_of(cols[name])
        return ns, cols

    def describe(self) -> dict:
        return {"name": self.schema_name, "encoding": self.encoding, "fields": dict(self.fields)}


class _Fixed:
    """The fixed layout of a message type and a structured view of its records."""

    def __init__(self, lay: pb.Layout, names, ptypes):
        self.size = _HEADER + lay.size
        self.names, self.ptypes = names, ptypes
        self.dtype = np.dtype({"names": ["h_log"] + [f"v{i}" for i in range(len(names))],
                               "formats": ["<u8"] + [lay.dtypes[n] for n in names],
                               "offsets": [15] + [_HEADER + lay.offsets[n] for n in names],
                               "itemsize": self.size})
        template = np.frombuffer(lay.template, dtype=np.uint8)
        values = np.zeros(lay.size, dtype=bool)
        for n in names:
            o = lay.offsets[n]
            values[o:o + np.dtype(lay.dtypes[n]).itemsize] = True
        self.key_pos = _HEADER + np.flatnonzero(~values)
        self.key_bytes = template[~values]
        self.bool_pos = [_HEADER + lay.offsets[n] for n, p in zip(names, ptypes) if p == pb.TYPE_BOOL]

    def decode(self, chunk: np.ndarray, offsets: np.ndarray):
        """(ns, columns) of records at these offsets, or None if they are not all in the layout."""
        size = self.size
        if offsets.max() + size > chunk.size:
            return None
        lengths = chunk[offsets[:, None] + np.arange(1, 9)].copy().view("<u8").ravel()
        if not (lengths == size - 9).all():
            return None
        breaks = np.flatnonzero(np.diff(offsets) != size) + 1
        runs = np.split(offsets, breaks) if breaks.size else [offsets]
        rows = [chunk[r[0]:r[0] + size * r.size].reshape(r.size, size) for r in runs]
        rows = rows[0] if len(rows) == 1 else np.concatenate(rows)
        if not (rows[:, self.key_pos] == self.key_bytes).all():
            return None
        if self.bool_pos and not (rows[:, self.bool_pos] <= 1).all():
            return None
        rec = np.ascontiguousarray(rows).view(self.dtype).ravel()
        cols = {}
        for i, (n, p) in enumerate(zip(self.names, self.ptypes)):
            col = rec[f"v{i}"]
            cols[n] = col.astype(bool) if p == pb.TYPE_BOOL else col.astype(col.dtype.newbyteorder("="))
        return rec["h_log"].copy(), cols


def merge(results: list) -> tuple[np.ndarray, dict]:
    """One topic's (ns, columns) from one or more channels, in time order."""
    if len(results) == 1:
        ns, cols = results[0]
    else:
        names = list(results[0][1])
        for _, c in results[1:]:
            if list(c) != names:
                raise Unreadable("has channels with different fields")
        ns = np.concatenate([r[0] for r in results])
        cols = {n: np.concatenate([r[1][n] for r in results]) for n in names}
    if ns.size > 1 and (np.diff(ns) < 0).any():
        order = np.argsort(ns, kind="stable")
        ns = ns[order]
        cols = {n: c[order] for n, c in cols.items()}
    return ns, cols


def _json_type(prop) -> str | None:
    """The non-null JSON type of a JSON Schema property (None if not stated)."""
    kind = prop.get("type") if isinstance(prop, dict) else None
    if isinstance(kind, list):
        kinds = [k for k in kind if k != "null"]
        kind = kinds[0] if len(kinds) == 1 else None
    return kind if isinstance(kind, str) else None


def _kind_of(col: np.ndarray) -> str:
    return {"f": "number", "i": "integer", "b": "boolean", "U": "string"}.get(col.dtype.kind, "unknown")


def _column_for_read(values: list, kind: str | None) -> np.ndarray:
    """Decoded JSON values -> a numpy array of the field's type (NaN for a missing number)."""
    missing = any(v is None for v in values)
    if kind is None:
        present = [v for v in values if v is not None]
        if present and all(isinstance(v, bool) for v in present):
            kind = "boolean"
        elif all(isinstance(v, int) and not isinstance(v, bool) for v in present):
            kind = "integer" if present else "number"
        elif all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
            kind = "number"
        elif all(isinstance(v, str) for v in present):
            kind = "string"
        else:
            return np.array(values, dtype=object)
    if kind == "number":
        return np.array([np.nan if v is None else v for v in values], dtype=np.float64)
    if kind == "integer":
        return np.array([np.nan if v is None else v for v in values],
                        dtype=np.float64 if missing else np.int64)
    if kind == "boolean":
        return np.array(values, dtype=object if missing else bool)
    if kind == "string":
        return np.array(values, dtype=object) if missing else np.array(values, dtype=str)
    return np.array(values, dtype=object)
