"""Protobuf for the MCAP messages: schemas, fixed message layouts, and a wire-format decoder.

taxi-sim messages are flat records of scalars (proto3). Each kind of topic gets
one message type (``/strut/*`` -> ``taxi_sim.Strut``) whose schema is a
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

A proto3 decoder accepts fields at their default value (0.0, false) being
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
                   descriptions: dict[str, str] | None = None) -> bytes:
    """A serialized FileDescriptorSet holding one proto3 message type.

    Parameters
    ----------
    full_name : str
        ``package.Message`` (e.g. ``taxi_sim.Strut``): the MCAP schema name.
    fields : dict
        Field name -> JSON type; field numbers 1, 2, ... in this order.
    descriptions : dict, optional
        Field name -> text, stored as the field's leading comment
        (``SourceCodeInfo``), where descriptor-aware tools show it.
    """
    return _descriptor_set(full_name, tuple(fields.items()), tuple((descriptions or {}).items()))


@lru_cache(maxsize=256)
def _descriptor_set(full_name: str, fields: tuple, descriptions: tuple) -> bytes:
    """Cached body of :func:`descriptor_set`."""
    package, _, message = full_name.rpartition(".")
    body = _str(1, message)                                   # DescriptorProto.name
    locations = b""
    descriptions = dict(descriptions)
    for i, (name, kind) in enumerate(fields):
        f = _str(1, name) + _int(3, i + 1) + _int(4, LABEL_OPTIONAL) + _int(5, PROTO_TYPE[kind])
        body += _len(2, f)                                    # DescriptorProto.field
        text = descriptions.get(name)
        if text:
            # Location{path = [4 (message_type), 0, 2 (field), i] packed, span = [0, 0, 0], leading_comments}
            path = b"".join(varint(v) for v in (4, 0, 2, i))
            loc = _len(1, path) + _len(2, b"\0\0\0") + _str(3, " " + str(text))
            locations += _len(1, loc)
    file = (_str(1, full_name.replace(".", "/") + ".proto") + (_str(2, package) if package else b"")
            + _len(4, body) + (_len(9, locations) if locations else b"") + _str(12, "proto3"))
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
    """The fixed layout of a message type, fields (name, protobuf type) in number order 1, 2, ...

    None when a field has no fixed size (a string, a varint integer).
    """
    return _layout(tuple(fields))


@lru_cache(maxsize=256)
def _layout(fields: tuple) -> Layout | None:
    """Cached body of :func:`layout`."""
    template = bytearray()
    offsets, dtypes = {}, {}
    for number, (name, ptype) in enumerate(fields, start=1):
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


def message_fields(schema_data: bytes, full_name: str) -> list[tuple[str, int, int]]:
    """(name, number, type) of each field of ``full_name`` in a FileDescriptorSet.

    Raises
    ------
    DecodeError
        The bytes are not a FileDescriptorSet, the type is not in it, or a field
        is not a scalar (nested messages and repeated fields are not flat records).
    """
    for fnum, _, file in fields_of(schema_data):
        if fnum != 1 or not isinstance(file, bytes):
            continue
        parts = fields_of(file)
        package = next((v.decode() for n, w, v in parts if n == 2 and w == 2), "")
        for n, w, msg in parts:
            if n != 4 or w != 2:
                continue
            mparts = fields_of(msg)
            name = next((v.decode() for k, wt, v in mparts if k == 1 and wt == 2), "")
            if (f"{package}.{name}" if package else name) != full_name.lstrip("."):
                continue
            out = []
            for k, wt, fbytes in mparts:
                if k != 2 or wt != 2:
                    continue
                info = {num: v for num, _, v in fields_of(fbytes)}
                fname = info.get(1, b"").decode()
                ftype, label = info.get(5), info.get(4, LABEL_OPTIONAL)
                if label == LABEL_REPEATED or ftype not in JSON_TYPE:
                    raise DecodeError(f"field {fname!r} is not a single scalar (type {ftype}, "
                                      f"label {label}); only flat records are read")
                out.append((fname, int(info.get(3, 0)), int(ftype)))
            return out
    raise DecodeError(f"message type {full_name!r} is not in the schema's FileDescriptorSet")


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
