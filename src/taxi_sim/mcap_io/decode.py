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


class _Columns:
    """Growable output columns of one channel: log times and one array per field."""

    def __init__(self, dtypes: dict, capacity: int):
        self.n = 0
        self.capacity = max(int(capacity), 16)
        self.ns = np.empty(self.capacity, dtype=np.int64)
        self.cols = {name: np.empty(self.capacity, dtype=dt) for name, dt in dtypes.items()}

    def room(self, k: int) -> int:
        """Index where ``k`` more rows go (the arrays grow if needed)."""
        if self.n + k > self.capacity:
            self.capacity = max(2 * self.capacity, self.n + k)
            self.ns = _grown(self.ns, self.capacity, self.n)
            self.cols = {name: _grown(a, self.capacity, self.n) for name, a in self.cols.items()}
        start = self.n
        self.n += k
        return start

    def result(self):
        return self.ns[:self.n], {name: a[:self.n] for name, a in self.cols.items()}


def _grown(a: np.ndarray, capacity: int, n: int) -> np.ndarray:
    out = np.empty(capacity, dtype=a.dtype)
    out[:n] = a[:n]
    return out


class ChannelDecoder:
    """Collects and decodes the messages of one channel.

    Parameters
    ----------
    topic : str
    encoding : str
        The channel's message encoding (``"protobuf"`` or ``"json"``).
    schema : tuple of (name, encoding, data) or None
    capacity : int
        Expected number of messages (the output arrays grow past it).
    """

    def __init__(self, topic: str, encoding: str, schema, capacity: int = 1024):
        self.topic, self.encoding = topic, encoding
        name, sencoding, data = schema if schema is not None else ("", "", b"")
        self.schema_name, self.schema_encoding = name, sencoding
        self.json_rows: list = []  # (log_time, dict) for JSON
        self.fields: dict[str, str] = {}  # name -> JSON type
        self.nested_types: dict[str, str] = {}
        self.capacity = capacity
        self.out = None
        self._fixed = None
        if encoding == "protobuf":
            if sencoding != "protobuf":
                raise Unreadable(f"protobuf messages need a protobuf schema (a FileDescriptorSet), "
                                 f"got schema encoding {sencoding!r}")
            try:
                tree = pb.message_fields(data, name)
            except (pb.DecodeError, UnicodeDecodeError) as err:
                raise Unreadable(f"schema {name!r} is not a usable FileDescriptorSet: {err}") from None
            self.proto = _numbers(tree)
            self.nested_types = {t[0]: t[4] for t in tree if t[3] is not None}  # field -> message type
            self.flat = pb.flat_fields(tree)  # nested messages' values as 'field.sub'
            self.fields = {fname: pb.JSON_TYPE[ptype] for fname, ptype in self.flat}
            spec = pb.layout_fields(tree)
            lay = pb.layout(spec) if spec is not None else None
            if lay is not None:
                self._fixed = _Fixed(lay, [f for f, _ in self.flat], [p for _, p in self.flat])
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

    def _columns(self) -> _Columns:
        if self.out is None:
            self.out = _Columns({fname: pb.numpy_dtype(ptype) for fname, ptype in self.flat}, self.capacity)
        return self.out

    # ------------------------------------------------------------------ input
    def add(self, chunk: np.ndarray, offsets: np.ndarray, lengths: np.ndarray) -> None:
        """Messages at these offsets of a decompressed chunk (uint8 array), record lengths given."""
        if offsets.size == 0:
            return
        if self._fixed is not None and (lengths == self._fixed.size - 9).all():
            size = self._fixed.size
            breaks = np.flatnonzero(np.diff(offsets) != size) + 1
            bounds = np.concatenate(([0], breaks, [offsets.size])).tolist()
            for a, b in zip(bounds[:-1], bounds[1:]):
                start, count = int(offsets[a]), b - a
                block = chunk[start:start + count * size]
                if self._fixed.valid(block.reshape(count, size)):
                    out = self._columns()
                    self._fixed.copy(block.view(self._fixed.dtype), out, out.room(count))
                else:  # the same length, another layout (fields in another order): one by one
                    self._slow(chunk, offsets[a:b], lengths[a:b])
            return
        self._slow(chunk, offsets, lengths)

    def _slow(self, chunk: np.ndarray, offsets: np.ndarray, lengths: np.ndarray) -> None:
        ns = _u64(chunk, offsets + 15)
        for off, size, t in zip(offsets.tolist(), lengths.tolist(), ns.tolist()):
            self.add_loose(t, chunk[off + _HEADER:off + 9 + size].tobytes())

    def add_loose(self, log_time: int, data: bytes) -> None:
        """One message (its data bytes)."""
        if self.encoding == "json":
            self.json_rows.append((log_time, self._json(data, len(self.json_rows))))
            return
        values = {fname: pb.default(ptype) for fname, ptype in self.flat}
        try:
            _decode_into(values, self.proto, data, "")
        except (pb.DecodeError, UnicodeDecodeError) as err:
            raise Unreadable(f"a message at log time {log_time} ns does not decode as "
                             f"{self.schema_name}: {err}") from None
        out = self._columns()
        k = out.room(1)
        out.ns[k] = log_time
        for fname, value in values.items():
            out.cols[fname][k] = value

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
        return self._columns().result()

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


def _numbers(tree: list) -> dict:
    """Field number -> (name, type, the same for a nested message's fields or None)."""
    return {number: (name, ptype, None if children is None else _numbers(children))
            for name, number, ptype, children, _ in tree}


def _decode_into(values: dict, proto: dict, data: bytes, prefix: str) -> None:
    """Decode one message's fields into ``values`` (nested messages' fields as ``prefix + 'field.sub'``)."""
    for number, wire, raw in pb.fields_of(data):
        if number not in proto:
            continue  # an unknown field: skipped, as protobuf decoders do
        fname, ptype, sub = proto[number]
        if sub is None:
            values[prefix + fname] = pb.scalar(ptype, wire, raw)
        elif wire != 2:
            raise pb.DecodeError(f"wire type {wire} for field {prefix + fname!r}, which holds a message")
        else:  # a message field given twice is merged, as protobuf decoders do
            _decode_into(values, sub, raw, f"{prefix}{fname}.")


def _u64(chunk: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """Little-endian uint64 at each offset of a byte array (offsets + 8 within it)."""
    windows = np.lib.stride_tricks.as_strided(chunk, (max(chunk.size - 7, 0), 8), (1, 1))
    return windows[offsets].view("<u8").ravel()


def u16(chunk: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """Little-endian uint16 at each offset of a byte array."""
    windows = np.lib.stride_tricks.as_strided(chunk, (max(chunk.size - 1, 0), 2), (1, 1))
    return windows[offsets].view("<u2").ravel()


u64 = _u64


class _Fixed:
    """The fixed layout of a message type as a structured view of whole Message records."""

    def __init__(self, lay: pb.Layout, names, ptypes):
        self.size = _HEADER + lay.size
        self.names, self.ptypes = names, ptypes
        self.dtype = np.dtype({"names": ["h_log"] + [f"v{i}" for i in range(len(names))],
                               "formats": ["<u8"] + [lay.dtypes[n] for n in names],
                               "offsets": [15] + [_HEADER + lay.offsets[n] for n in names],
                               "itemsize": self.size})
        # the bytes every record has: opcode, record length, and the keys of the fields
        const = np.zeros(self.size, dtype=bool)
        const[:9] = True
        const[_HEADER:] = True
        for n in names:
            o = _HEADER + lay.offsets[n]
            const[o:o + np.dtype(lay.dtypes[n]).itemsize] = False
        record = bytes([5]) + (self.size - 9).to_bytes(8, "little") + bytes(_HEADER - 9) + lay.template
        self.const_pos = np.flatnonzero(const)
        self.const_bytes = np.frombuffer(record, dtype=np.uint8)[self.const_pos]
        self.bool_pos = np.array([_HEADER + lay.offsets[n] for n, p in zip(names, ptypes)
                                  if p == pb.TYPE_BOOL], dtype=np.intp)

    def valid(self, rows: np.ndarray) -> bool:
        """Every record (a row of bytes) a Message with the layout's keys in place and bools 0 or 1."""
        if not (rows[:, self.const_pos] == self.const_bytes).all():
            return False
        return not self.bool_pos.size or bool((rows[:, self.bool_pos] <= 1).all())

    def copy(self, rec: np.ndarray, out: _Columns, k: int) -> None:
        n = rec.size
        out.ns[k:k + n] = rec["h_log"]
        for i, name in enumerate(self.names):
            out.cols[name][k:k + n] = rec[f"v{i}"]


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
