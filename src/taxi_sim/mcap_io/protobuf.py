"""Protobuf for the MCAP messages: schemas, fixed message layouts, and a wire-format decoder.

taxi-sim messages are records of scalars (proto3), or of messages of scalars:
a channel of one kind of component (``/struts``, :mod:`.groups`) has one field
per component holding a ``taxi_sim.Strut``. Each schema is a
``google.protobuf.FileDescriptorSet`` built here by hand (the descriptor
messages are themselves protobuf: ``descriptor.proto`` field numbers below).

The writer always writes every field, in field-number order, so that each
message of a type has the same bytes at the same places (a *fixed layout*):

========== ============ ====================== =================
JSON type  proto3 type  wire type              value bytes
========== ============ ====================== =================
number     double       1 (64-bit)             8, little-endian
integer    sfixed64     1 (64-bit)             8, two's complement
boolean    bool         0 (varint)             1 (0 or 1)
string     string       2 (length-delimited)   varint length + UTF-8
========== ============ ====================== =================

A nested message is its key, its length (a varint) and its own fixed layout,
so it has a fixed length too. A proto3 decoder accepts fields at their default value (0.0, false) being
present, so the fixed layout is ordinary protobuf; NaN and infinities are
ordinary doubles. Topics with a string field have no fixed layout and are
encoded message by message (slow, unused by the simulator).

Reference: protobuf encoding guide (https://protobuf.dev/programming-guides/encoding/)
and ``google/protobuf/descriptor.proto``.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

#: descriptor.proto FieldDescriptorProto.Type values.
TYPE_DOUBLE, TYPE_FLOAT, TYPE_INT64, TYPE_UINT64, TYPE_INT32 = 1, 2, 3, 4, 5
TYPE_FIXED64, TYPE_FIXED32, TYPE_BOOL, TYPE_STRING, TYPE_MESSAGE = 6, 7, 8, 9, 11
TYPE_BYTES, TYPE_UINT32, TYPE_ENUM, TYPE_SFIXED32, TYPE_SFIXED64 = 12, 13, 14, 15, 16
TYPE_SINT32, TYPE_SINT64 = 17, 18
LABEL_OPTIONAL, LABEL_REPEATED = 1, 3

#: JSON type of a taxi-sim field -> protobuf type.
PROTO_TYPE = {"number": TYPE_DOUBLE, "integer": TYPE_SFIXED64, "boolean": TYPE_BOOL,
              "string": TYPE_STRING}
#: protobuf scalar type -> the JSON type the reader gives it.
JSON_TYPE = {TYPE_DOUBLE: "number", TYPE_FLOAT: "number", TYPE_INT64: "integer",
             TYPE_UINT64: "integer", TYPE_INT32: "integer", TYPE_FIXED64: "integer",
             TYPE_FIXED32: "integer", TYPE_BOOL: "boolean", TYPE_STRING: "string",
             TYPE_UINT32: "integer", TYPE_ENUM: "integer", TYPE_SFIXED32: "integer",
             TYPE_SFIXED64: "integer", TYPE_SINT32: "integer", TYPE_SINT64: "integer"}
#: Types of fixed size on the wire: (wire type, bytes, numpy dtype).
FIXED = {TYPE_DOUBLE: (1, 8, "<f8"), TYPE_SFIXED64: (1, 8, "<i8"), TYPE_FIXED64: (1, 8, "<u8"),
         TYPE_FLOAT: (5, 4, "<f4"), TYPE_SFIXED32: (5, 4, "<i4"), TYPE_FIXED32: (5, 4, "<u4"),
         TYPE_BOOL: (0, 1, "u1")}
_STRUCT = {TYPE_DOUBLE: "<d", TYPE_SFIXED64: "<q", TYPE_FIXED64: "<Q", TYPE_FLOAT: "<f",
           TYPE_SFIXED32: "<i", TYPE_FIXED32: "<I"}
WIRE = {TYPE_DOUBLE: 1, TYPE_FLOAT: 5, TYPE_INT64: 0, TYPE_UINT64: 0, TYPE_INT32: 0,
        TYPE_FIXED64: 1, TYPE_FIXED32: 5, TYPE_BOOL: 0, TYPE_STRING: 2, TYPE_UINT32: 0,
        TYPE_ENUM: 0, TYPE_SFIXED32: 5, TYPE_SFIXED64: 1, TYPE_SINT32: 0, TYPE_SINT64: 0,
        TYPE_BYTES: 2, TYPE_MESSAGE: 2}


class DecodeError(ValueError):
    """Bytes that are not the protobuf they should be."""


# ============================================================================ encoding
def varint(n: int) -> bytes:
    """Unsigned base-128 varint (negative numbers as 64-bit two's complement)."""
    n &= (1 << 64) - 1
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        if n:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def key(number: int, wire: int) -> bytes:
    """A field's key: varint of (number << 3) | wire type."""
    return varint((number << 3) | wire)


def _len(number: int, payload: bytes) -> bytes:
    return key(number, 2) + varint(len(payload)) + payload


def _str(number: int, text: str) -> bytes:
    return _len(number, text.encode("utf-8"))


def _int(number: int, value: int) -> bytes:
    return key(number, 0) + varint(value)


def descriptor_set(full_name: str, fields: dict[str, str],
                   descriptions: dict[str, str] | None = None,
                   nested: tuple = ()) -> bytes:
    """A serialized FileDescriptorSet holding one proto3 message type (and the types its fields hold).

    Parameters
    ----------
    full_name : str
        ``package.Message`` (e.g. ``taxi_sim.Strut``): the MCAP schema name.
    fields : dict
        Field name -> JSON type, or ``.package.Message`` (a field holding a
        message of a type given in ``nested``); field numbers 1, 2, ... in this order.
    descriptions : dict, optional
        Field name -> text, stored as the field's leading comment
        (``SourceCodeInfo``), where descriptor-aware tools show it.
    nested : tuple, optional
        ``(full_name, fields, descriptions)`` of each other message type of the
        same package, written after the first in the same file.
    """
    messages = ((full_name, tuple(fields.items()), tuple((descriptions or {}).items())),)
    messages += tuple((n, tuple(f.items()), tuple((d or {}).items())) for n, f, d in nested)
    return _descriptor_set(messages)


@lru_cache(maxsize=256)
def _descriptor_set(messages: tuple) -> bytes:
    """Cached body of :func:`descriptor_set`: one file, its message types in order."""
    package = messages[0][0].rpartition(".")[0]
    types, locations = b"", b""
    for m, (full_name, fields, descriptions) in enumerate(messages):
        if full_name.rpartition(".")[0] != package:
            raise ValueError(f"message type {full_name!r} is not in package {package!r}")
        body = _str(1, full_name.rpartition(".")[2])          # DescriptorProto.name
        descriptions = dict(descriptions)
        for i, (name, kind) in enumerate(fields):
            f = _str(1, name) + _int(3, i + 1) + _int(4, LABEL_OPTIONAL)
            if kind.startswith("."):                          # a message: type 11, type_name (6)
                f += _int(5, TYPE_MESSAGE) + _str(6, kind)
            else:
                f += _int(5, PROTO_TYPE[kind])
            body += _len(2, f)                                # DescriptorProto.field
            text = descriptions.get(name)
            if text:
                # Location{path = [4 (message_type), m, 2 (field), i] packed, span = [0, 0, 0], leading_comments}
                path = b"".join(varint(v) for v in (4, m, 2, i))
                loc = _len(1, path) + _len(2, b"\0\0\0") + _str(3, " " + str(text))
                locations += _len(1, loc)
        types += _len(4, body)                                # FileDescriptorProto.message_type
    full_name = messages[0][0]
    file = (_str(1, full_name.replace(".", "/") + ".proto") + (_str(2, package) if package else b"")
            + types + (_len(9, locations) if locations else b"") + _str(12, "proto3"))
    return _len(1, file)                                      # FileDescriptorSet.file


# ============================================================================ fixed layouts
@dataclass(frozen=True)
class Layout:
    """Where each field's value sits in a message with every field present, in order.

    Attributes
    ----------
    size : int
        Bytes of one message.
    template : bytes
        A message with every key in place and every value zero.
    offsets : dict
        Field name -> byte offset of its value.
    dtypes : dict
        Field name -> numpy dtype of its value.
    """

    size: int
    template: bytes
    offsets: dict
    dtypes: dict


def layout(fields) -> Layout | None:
    """The fixed layout of a message type, fields in number order 1, 2, ...

    Each field is ``(name, protobuf type)``, or ``(name, fields)`` for a field
    holding a message (itself of fixed layout: its length is the same in every
    message); such a field's values are named ``name.sub`` (as Foxglove's
    message paths name them). None when a field has no fixed size (a string, a varint integer).
    """
    return _layout(tuple(fields))


@lru_cache(maxsize=256)
def _layout(fields: tuple) -> Layout | None:
    """Cached body of :func:`layout`."""
    template = bytearray()
    offsets, dtypes = {}, {}
    for number, (name, ptype) in enumerate(fields, start=1):
        if isinstance(ptype, tuple):  # a nested message: key, length, its own fixed layout
            sub = _layout(ptype)
            if sub is None:
                return None
            template += key(number, 2) + varint(sub.size)
            for k, o in sub.offsets.items():
                offsets[f"{name}.{k}"] = len(template) + o
                dtypes[f"{name}.{k}"] = sub.dtypes[k]
            template += sub.template
            continue
        if ptype not in FIXED:
            return None
        wire, size, dtype = FIXED[ptype]
        template += key(number, wire)
        offsets[name] = len(template)
        dtypes[name] = dtype
        template += bytes(size)
    return Layout(len(template), bytes(template), offsets, dtypes)


# ============================================================================ decoding
def read_varint(buf, pos: int) -> tuple[int, int]:
    """(value, next position) of the varint at ``pos``."""
    result = shift = 0
    while True:
        if pos >= len(buf) or shift > 63:
            raise DecodeError("truncated or overlong varint")
        b = buf[pos]
        pos += 1
        result |= (b & 0x7F) << shift
        if b < 0x80:
            return result, pos
        shift += 7


def fields_of(buf) -> list[tuple[int, int, object]]:
    """Every (field number, wire type, raw value) of one protobuf message, in order.

    Values: int for varints, bytes for the fixed and length-delimited types.
    """
    out = []
    pos, end = 0, len(buf)
    while pos < end:
        k, pos = read_varint(buf, pos)
        number, wire = k >> 3, k & 7
        if number == 0:
            raise DecodeError("field number 0")
        if wire == 0:
            value, pos = read_varint(buf, pos)
        elif wire in (1, 5):
            n = 8 if wire == 1 else 4
            if pos + n > end:
                raise DecodeError("truncated fixed-size value")
            value, pos = bytes(buf[pos:pos + n]), pos + n
        elif wire == 2:
            n, pos = read_varint(buf, pos)
            if pos + n > end:
                raise DecodeError("truncated length-delimited value")
            value, pos = bytes(buf[pos:pos + n]), pos + n
        else:
            raise DecodeError(f"unsupported wire type {wire}")
        out.append((number, wire, value))
    return out


#: Deepest nesting of message fields the reader follows (taxi-sim writes one level).
MAX_DEPTH = 8


def _message_types(schema_data: bytes) -> dict:
    """Full name (no leading dot) -> the raw fields of every message type of a FileDescriptorSet,
    nested types included: a list of (name, number, type, label, type_name)."""
    types: dict = {}

    def walk(msg: bytes, prefix: str) -> None:
        parts = fields_of(msg)
        name = next((v.decode() for k, wt, v in parts if k == 1 and wt == 2), "")
        full = f"{prefix}.{name}" if prefix else name
        out = []
        for k, wt, v in parts:
            if k == 2 and wt == 2:                            # DescriptorProto.field
                info = {num: val for num, _, val in fields_of(v)}
                out.append((info.get(1, b"").decode(), int(info.get(3, 0)), info.get(5),
                            info.get(4, LABEL_OPTIONAL), info.get(6, b"").decode()))
            elif k == 3 and wt == 2:                          # DescriptorProto.nested_type
                walk(v, full)
        types.setdefault(full, out)

    for fnum, _, file in fields_of(schema_data):
        if fnum != 1 or not isinstance(file, bytes):
            continue
        parts = fields_of(file)
        package = next((v.decode() for n, w, v in parts if n == 2 and w == 2), "")
        for n, w, msg in parts:
            if n == 4 and w == 2:
                walk(msg, package)
    return types


def message_fields(schema_data: bytes, full_name: str) -> list[tuple]:
    """(name, number, type, children, type name) of each field of ``full_name`` in a FileDescriptorSet.

    ``children`` is None for a scalar, and the same list for a field holding
    a message (``TYPE_MESSAGE``, its type name, without the leading dot, looked up in the set).

    Raises
    ------
    DecodeError
        The bytes are not a FileDescriptorSet, the type is not in it, or a field
        is repeated, of an unknown type, or nests messages deeper than
        :data:`MAX_DEPTH` (a recursive type): only records of single values are read.
    """
    types = _message_types(schema_data)

    def resolve(name: str, depth: int) -> list:
        if depth > MAX_DEPTH:
            raise DecodeError(f"message type {name!r} nests messages more than {MAX_DEPTH} deep "
                              "(a recursive type?); only records of single values are read")
        out = []
        for fname, number, ftype, label, type_name in types[name]:
            if label == LABEL_REPEATED:
                raise DecodeError(f"field {fname!r} is repeated; only records of single values are read")
            if ftype == TYPE_MESSAGE:
                sub = type_name.lstrip(".")
                if sub not in types:
                    raise DecodeError(f"field {fname!r} holds message type {type_name!r}, which is not in "
                                      "the schema's FileDescriptorSet")
                out.append((fname, number, TYPE_MESSAGE, resolve(sub, depth + 1), sub))
            elif ftype in JSON_TYPE:
                out.append((fname, number, int(ftype), None, ""))
            else:
                raise DecodeError(f"field {fname!r} is not a single scalar or message (type {ftype}, "
                                  f"label {label}); only records of single values are read")
        return out

    if full_name.lstrip(".") not in types:
        raise DecodeError(f"message type {full_name!r} is not in the schema's FileDescriptorSet")
    return resolve(full_name.lstrip("."), 0)


def flat_fields(tree: list, prefix: str = "") -> list[tuple[str, int]]:
    """(dotted name, scalar type) of every value of a :func:`message_fields` tree, in order."""
    out = []
    for name, _, ptype, children, _ in tree:
        if children is None:
            out.append((prefix + name, ptype))
        else:
            out += flat_fields(children, f"{prefix}{name}.")
    return out


def layout_fields(tree: list):
    """The :func:`layout` argument of a :func:`message_fields` tree; None if its numbers are not 1, 2, ..."""
    if [t[1] for t in tree] != list(range(1, len(tree) + 1)):
        return None
    out = []
    for name, _, ptype, children, _ in tree:
        if children is None:
            out.append((name, ptype))
        else:
            sub = layout_fields(children)
            if sub is None:
                return None
            out.append((name, sub))
    return tuple(out)


def scalar(ptype: int, wire: int, raw) -> object:
    """A decoded field value as Python (float, int, bool, str)."""
    if WIRE[ptype] != wire:
        raise DecodeError(f"wire type {wire} for a field of type {ptype}")
    if ptype in FIXED and ptype != TYPE_BOOL:
        return struct.unpack(_STRUCT[ptype], raw)[0]
    if ptype == TYPE_BOOL:
        return raw != 0
    if ptype == TYPE_STRING:
        return raw.decode("utf-8")
    if ptype in (TYPE_SINT32, TYPE_SINT64):
        return (raw >> 1) ^ -(raw & 1)
    if ptype in (TYPE_INT64, TYPE_INT32, TYPE_ENUM):
        return raw - (1 << 64) if raw >= 1 << 63 else raw
    return raw


def default(ptype: int) -> object:
    """proto3 default of a scalar type (a field absent from a message has it)."""
    return {TYPE_BOOL: False, TYPE_STRING: "", TYPE_DOUBLE: 0.0, TYPE_FLOAT: 0.0}.get(ptype, 0)


def numpy_dtype(ptype: int):
    """numpy dtype of a decoded column of a scalar type."""
    kind = JSON_TYPE[ptype]
    return {"number": np.float64, "integer": np.int64, "boolean": np.bool_}.get(kind, object)
