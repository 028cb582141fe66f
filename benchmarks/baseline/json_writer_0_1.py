"""MCAP output: a streaming sink for time histories, and a reader.

The writer knows nothing about the physics: a caller declares topics (a flat
record of named, typed fields per topic) and writes rows of values stamped
with simulated time. The file layout follows the "Files" part of the design:

* zstd-compressed chunks;
* JSON messages (channel ``message_encoding`` ``"json"``) with one JSON Schema
  (schema ``encoding`` ``"jsonschema"``) per topic; topics that share their
  first path segment and their fields share one schema
  (``/strut/nose`` and ``/strut/left_fwd`` -> ``taxi_sim.strut``);
* ``log_time`` = ``publish_time`` = simulated time in integer nanoseconds;
* never a NaN or an infinity in the JSON (see "Non-finite numbers" below);
* metadata records and attachments for the inputs, and a final metadata record
  ``run_status`` that says whether the run finished, failed or was interrupted.

Non-finite numbers
------------------
JSON has no NaN or infinity. A non-finite value of a ``"number"`` field is
counted (:attr:`McapWriter.nonfinite_count`) and, by default
(``nonfinite="omit"``), left out of that message: number fields are not in the
schema's ``required`` list, so every message still validates against a schema
whose number fields are plain ``{"type": "number"}``. With ``nonfinite="null"``
the field is written as ``null`` and number fields are declared
``{"type": ["number", "null"]}``. That form is stricter JSON Schema, but the
JSON Schema parser of Foxglove Studio (open-source releases, and the Lichtblick
fork) accepts only a single type string per field and rejects the whole channel
when it meets a type array, which is why it is not the default. Either way
:func:`read_mcap` gives NaN for the missing value.

Crash safety
------------
Records reach the operating system as soon as the mcap library emits them
(every completed chunk, every metadata record and attachment), so a process
killed with SIGKILL leaves a file whose completed chunks :func:`read_mcap`
recovers; only the chunk in progress is lost. :meth:`McapWriter.flush` also
closes the chunk in progress. Nothing is fsync'ed: the data survives the death
of the process, not the loss of power of the machine.
"""

from __future__ import annotations

import json
import math
import operator
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from mcap.records import Attachment, Channel, Chunk, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer

from . import __version__
from .errors import InputError

__all__ = [
    "FIELD_TYPES",
    "RUN_STATUS",
    "McapRun",
    "McapWriter",
    "read_mcap",
]

#: Field types accepted by :meth:`McapWriter.add_topic`.
FIELD_TYPES = ("number", "integer", "boolean", "string")

#: Name of the metadata record written by :meth:`McapWriter.finish`.
RUN_STATUS = "run_status"

#: Prefix of every schema name.
SCHEMA_PREFIX = "taxi_sim"

#: Field name the reader uses for the time column; no topic may declare it.
TIME_FIELD = "t"

_NONFINITE_MODES = ("omit", "null")
_SEGMENT_CLEAN = re.compile(r"[^0-9A-Za-z_]+")
_JSON_SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"
_UINT32 = 1 << 32


def _time_ns(time_s: Any) -> int:
    """Simulated time in seconds -> integer nanoseconds (``round(t * 1e9)``)."""
    t = float(time_s)
    if not math.isfinite(t) or t < 0.0:
        raise ValueError(f"time must be finite and non-negative, got {time_s!r}")
    return round(t * 1e9)


def _plain(value: Any) -> Any:
    """Turn a value into plain JSON-encodable Python: numpy -> Python, NaN -> None."""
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


def _as_text(value: Any) -> str:
    """A metadata value as a string: strings unchanged, anything else as compact JSON."""
    if isinstance(value, str):
        return value
    return json.dumps(_plain(value), separators=(",", ":"), allow_nan=False)


class _FlushingFile:
    """File wrapper handed to :class:`mcap.writer.Writer`.

    The mcap writer only writes to its stream when it emits whole records (the
    header, a finished chunk and its message indexes, a metadata record, an
    attachment, the summary); messages wait in memory in the chunk being
    built. Flushing after every write therefore puts each completed chunk in
    the operating system's hands at once, at the cost of a system call per
    chunk. The wrapper is deliberately not an :class:`io.RawIOBase`, so the
    mcap writer does not add its own buffer on top.
    """

    def __init__(self, file):
        self._file = file
        self.bytes_written = 0

    def write(self, data) -> int:
        if not data:
            return 0
        n = self._file.write(data)
        self._file.flush()
        self.bytes_written += len(data)
        return n

    def tell(self) -> int:
        return self._file.tell()

    def flush(self) -> None:
        self._file.flush()


@dataclass
class _Topic:
    """What the writer keeps per topic."""

    channel_id: int
    names: tuple[str, ...]
    types: tuple[str, ...]
    name_set: frozenset[str]
    sequence: int = 0


class McapWriter:
    """Streaming MCAP sink: zstd chunks of JSON messages, one JSON Schema per topic.

    Parameters
    ----------
    path : str or os.PathLike
        Output file.
    chunk_size : int, optional
        Uncompressed size [bytes] at which a chunk is closed, compressed and
        written. Smaller chunks lose less data if the process is killed and
        compress a little worse.
    profile : str, optional
        MCAP header profile (empty: none).
    atomic : bool, optional
        If true (default), write to ``path + ".partial"`` in the same directory
        and rename it to ``path`` in :meth:`finish`; a file already at ``path``
        stays untouched until then. The rename also happens when the run
        failed or was interrupted, because the file is finished and its
        ``run_status`` record says why. If the process is killed, ``path`` is
        untouched and the recoverable data is in ``path + ".partial"``. If
        false, write ``path`` directly.
    nonfinite : {"omit", "null"}, optional
        What to do with a non-finite value of a number field: leave the field
        out of that message (default), or write ``null``; see the module
        docstring for the schema each choice declares and why "omit" is the
        default.

    Attributes
    ----------
    path : str
        Final path of the file.
    write_path : str
        Path being written (``path + ".partial"`` in atomic mode).
    nonfinite_count : int
        Number of non-finite number values that were omitted or written as null.
    message_count : int
        Number of messages written.
    status : str or None
        Status recorded by :meth:`finish`, None while the file is open.

    Examples
    --------
    >>> with McapWriter("run.mcap") as out:                     # doctest: +SKIP
    ...     out.add_topic("/strut/nose", {"stroke_m": "number", "bottomed": "boolean"})
    ...     out.write("/strut/nose", 0.0, {"stroke_m": 0.31, "bottomed": False})
    """

    def __init__(self, path: str | os.PathLike, *, chunk_size: int = 256 * 1024,
                 profile: str = "", atomic: bool = True, nonfinite: str = "omit"):
        if nonfinite not in _NONFINITE_MODES:
            raise ValueError(f"nonfinite must be one of {_NONFINITE_MODES}, got {nonfinite!r}")
        if int(chunk_size) <= 0:
            raise ValueError(f"chunk_size must be positive, got {chunk_size!r}")
        self.path = os.fspath(path)
        self.atomic = bool(atomic)
        self.write_path = self.path + ".partial" if self.atomic else self.path
        self.nonfinite = nonfinite
        self.nonfinite_count = 0
        self.message_count = 0
        self.status: str | None = None
        self._topics: dict[str, _Topic] = {}
        self._schemas: dict[str, tuple[int, bytes]] = {}
        self._finished = False
        self._encode = json.JSONEncoder(separators=(",", ":"), allow_nan=False).encode
        self._file = open(self.write_path, "wb")
        try:
            self._stream = _FlushingFile(self._file)
            self._writer = Writer(self._stream, chunk_size=int(chunk_size),
                                  compression=CompressionType.ZSTD)
            self._writer.start(profile=profile, library=f"taxi-sim {__version__}")
        except BaseException:
            self._file.close()
            os.unlink(self.write_path)
            raise

    # ------------------------------------------------------------------ context
    def __enter__(self) -> McapWriter:
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        if self._finished:
            return False
        if exc_type is None:
            self.finish("ok")
            return False
        status = "interrupted" if issubclass(exc_type, KeyboardInterrupt) else "failed"
        text = str(exc)
        reason = f"{exc_type.__name__}: {text}" if text else exc_type.__name__
        try:
            self.finish(status, reason)
        except Exception as err:  # keep the original exception the one that propagates
            if hasattr(exc, "add_note"):
                exc.add_note(f"taxi-sim could not finish the MCAP file {self.write_path}: {err!r}")
        return False

    # ------------------------------------------------------------------ topics
    def add_topic(self, topic: str, fields: Mapping[str, str], *, title: str | None = None,
                  descriptions: Mapping[str, str] | None = None) -> None:
        """Declare a topic: its fields, their JSON types, and its schema.

        Parameters
        ----------
        topic : str
            Topic name, e.g. ``"/strut/nose"``. The schema is named after the
            first path segment (``"taxi_sim.strut"``) and shared by every topic
            with that segment and the same schema; a topic whose schema differs
            from the one already registered under that name gets a schema
            named after its full path (``"taxi_sim.strut.nose"``).
        fields : mapping of str to str
            Field name -> type, one of ``"number"``, ``"integer"``,
            ``"boolean"``, ``"string"``, in the order the fields are written.
            The name ``"t"`` is reserved for the time column of the reader.
        title : str, optional
            Schema title (default: the schema name).
        descriptions : mapping of str to str, optional
            Field name -> description (units belong here or in the name).

        Raises
        ------
        ValueError
            If the topic exists, or a field name, type or description key is bad.
        """
        self._check_open()
        if not isinstance(topic, str) or not topic:
            raise ValueError(f"topic must be a non-empty string, got {topic!r}")
        if topic in self._topics:
            raise ValueError(f"topic {topic!r} is already declared")
        if not fields:
            raise ValueError(f"topic {topic!r} needs at least one field")
        for name, kind in fields.items():
            if not isinstance(name, str) or not name:
                raise ValueError(f"topic {topic!r}: field names must be non-empty strings, "
                                 f"got {name!r}")
            if name == TIME_FIELD:
                raise ValueError(f"topic {topic!r}: field name {TIME_FIELD!r} is reserved for "
                                 "the time column")
            if kind not in FIELD_TYPES:
                raise ValueError(f"topic {topic!r}, field {name!r}: type must be one of "
                                 f"{FIELD_TYPES}, got {kind!r}")
        descriptions = dict(descriptions or {})
        unknown = set(descriptions) - set(fields)
        if unknown:
            raise ValueError(f"topic {topic!r}: descriptions for unknown fields {sorted(unknown)}")

        short_name, long_name = _schema_names(topic)
        schema = self._json_schema(fields, title or short_name, descriptions)
        data = json.dumps(schema, separators=(",", ":"), allow_nan=False).encode()
        schema_id = self._schema_id(data, short_name, long_name)
        channel_id = self._writer.register_channel(topic=topic, message_encoding="json",
                                                   schema_id=schema_id)
        names = tuple(fields)
        self._topics[topic] = _Topic(channel_id=channel_id, names=names,
                                     types=tuple(fields[n] for n in names),
                                     name_set=frozenset(names))

    def _json_schema(self, fields: Mapping[str, str], title: str,
                     descriptions: Mapping[str, str]) -> dict:
        properties = {}
        for name, kind in fields.items():
            prop: dict[str, Any] = {"type": kind}
            if kind == "number" and self.nonfinite == "null":
                prop["type"] = ["number", "null"]
            if descriptions.get(name):
                prop["description"] = str(descriptions[name])
            properties[name] = prop
        if self.nonfinite == "omit":
            required = [n for n, k in fields.items() if k != "number"]
            note = ("A number field is left out of a message where its value was not "
                    "finite (NaN or infinite).")
        else:
            required = list(fields)
            note = "A number field is null where its value was not finite (NaN or infinite)."
        return {
            "$schema": _JSON_SCHEMA_DIALECT,
            "title": title,
            "description": note,
            "type": "object",
            "properties": properties,
            "required": required,
            "additionalProperties": False,
        }

    def _schema_id(self, data: bytes, short_name: str, long_name: str) -> int:
        candidates = [short_name, long_name]
        suffix = 2
        while True:
            for name in candidates:
                known = self._schemas.get(name)
                if known is None:
                    schema_id = self._writer.register_schema(name=name, encoding="jsonschema",
                                                             data=data)
                    self._schemas[name] = (schema_id, data)
                    return schema_id
                if known[1] == data:
                    return known[0]
            candidates = [f"{long_name}_{suffix}"]
            suffix += 1

    def _spec(self, topic: str) -> _Topic:
        self._check_open()
        try:
            return self._topics[topic]
        except KeyError:
            raise ValueError(f"topic {topic!r} is not declared (add_topic first)") from None

    def _check_open(self) -> None:
        if self._finished:
            raise RuntimeError(f"MCAP file {self.path} is already finished")

    def _check_names(self, spec: _Topic, topic: str, given) -> None:
        if given != spec.name_set:
            given = set(given)
            missing = sorted(spec.name_set - given)
            extra = sorted(given - spec.name_set)
            raise ValueError(f"topic {topic!r}: missing fields {missing}, unknown fields {extra}")

    def _add(self, spec: _Topic, ns: int, row: dict) -> None:
        self._writer.add_message(channel_id=spec.channel_id, log_time=ns,
                                 data=self._encode(row).encode(), publish_time=ns,
                                 sequence=spec.sequence % _UINT32)
        spec.sequence += 1

    # ------------------------------------------------------------------ messages
    def write(self, topic: str, time_s: float, values: Mapping[str, Any]) -> None:
        """Write one message.

        Parameters
        ----------
        topic : str
            A declared topic.
        time_s : float
            Simulated time [s], finite and non-negative; stored as
            ``round(time_s * 1e9)`` ns in ``log_time`` and ``publish_time``.
        values : mapping
            One value per declared field (no more, no fewer). Numbers may be
            Python or numpy scalars; an integer field accepts an integral float.

        Raises
        ------
        ValueError
            Bad time, missing or unknown fields, a non-integral integer value.
        TypeError
            A value of the wrong kind (a string for a number, 1 for a boolean).
        """
        spec = self._spec(topic)
        ns = _time_ns(time_s)
        self._check_names(spec, topic, values.keys())
        row: dict[str, Any] = {}
        for name, kind in zip(spec.names, spec.types):
            value = values[name]
            if kind == "number":
                if isinstance(value, (str, bytes)):
                    raise TypeError(f"topic {topic!r}, field {name!r}: number expected, "
                                    f"got {value!r}")
                x = float(value)
                if math.isfinite(x):
                    row[name] = x
                else:
                    self.nonfinite_count += 1
                    if self.nonfinite == "null":
                        row[name] = None
            elif kind == "integer":
                row[name] = _as_int(value, topic, name)
            elif kind == "boolean":
                if not isinstance(value, (bool, np.bool_)):
                    raise TypeError(f"topic {topic!r}, field {name!r}: boolean expected, "
                                    f"got {value!r}")
                row[name] = bool(value)
            else:
                if not isinstance(value, str):
                    raise TypeError(f"topic {topic!r}, field {name!r}: string expected, "
                                    f"got {value!r}")
                row[name] = value
        self._add(spec, ns, row)
        self.message_count += 1

    def write_many(self, topic: str, times, columns: Mapping[str, Any], *,
                   batch: int = 4096) -> None:
        """Write many messages of one topic from column arrays.

        Equivalent to calling :meth:`write` once per row, in row order (the
        file is byte for byte the same), about twice as fast: columns are
        checked and converted with numpy, turned into JSON text tokens with
        ``tolist`` and ``map``, and each message is one string format. The
        per-message cost of the mcap library (about 6 us) remains.

        Parameters
        ----------
        topic : str
            A declared topic.
        times : array_like, shape (n,)
            Simulated times [s], finite and non-negative.
        columns : mapping of str to array_like, shape (n,)
            One column per declared field.
        batch : int, optional
            Rows converted at a time (bounds the temporary Python objects).

        Raises
        ------
        ValueError
            Bad times, missing or unknown fields, wrong column lengths,
            non-integral values in an integer column.
        TypeError
            A column of the wrong kind.
        """
        spec = self._spec(topic)
        t = np.asarray(times, dtype=np.float64)
        if t.ndim != 1:
            raise ValueError(f"topic {topic!r}: times must be one-dimensional, got shape {t.shape}")
        if t.size and not (np.all(np.isfinite(t)) and t.min() >= 0.0):
            raise ValueError(f"topic {topic!r}: times must be finite and non-negative")
        self._check_names(spec, topic, columns.keys())
        n = t.size
        ns = np.rint(t * 1e9)
        arrays = []
        holes: list[tuple[str, np.ndarray]] = []
        for name, kind in zip(spec.names, spec.types):
            arr = _column_for_write(columns[name], kind, n, topic, name)
            if kind == "number":
                bad = ~np.isfinite(arr)
                if bad.any():
                    holes.append((name, bad))
                    self.nonfinite_count += int(bad.sum())
            arrays.append(arr)
        # Each column becomes a list of JSON tokens (the same text json.dumps makes:
        # float.__repr__, int.__repr__, true/false, ASCII-escaped strings), and each
        # message is one %-format of a per-topic template.
        keys = [_json_string(name) for name in spec.names]
        template = "{" + ",".join(f"{key.replace('%', '%%')}:%s" for key in keys) + "}"
        null = self.nonfinite == "null"
        add = self._writer.add_message
        channel_id = spec.channel_id
        sequence = spec.sequence
        batch = max(1, int(batch))
        for start in range(0, n, batch):
            stop = min(start + batch, n)
            tokens = [_TOKENS[kind](a[start:stop].tolist())
                      for kind, a in zip(spec.types, arrays)]
            texts = [template % vals for vals in zip(*tokens)]
            if holes:
                col = {name: j for j, name in enumerate(spec.names)}
                rows_with_holes: set[int] = set()
                for name, bad in holes:
                    idx = np.flatnonzero(bad[start:stop]).tolist()
                    for i in idx:
                        tokens[col[name]][i] = None
                    rows_with_holes.update(idx)
                for i in rows_with_holes:
                    vals = [tok[i] for tok in tokens]
                    if null:
                        texts[i] = template % tuple("null" if v is None else v for v in vals)
                    else:
                        texts[i] = "{" + ",".join(f"{k}:{v}" for k, v in zip(keys, vals)
                                                  if v is not None) + "}"
            for tn, text in zip(ns[start:stop].tolist(), texts):
                tn = int(tn)
                add(channel_id=channel_id, log_time=tn, data=text.encode(), publish_time=tn,
                    sequence=sequence % _UINT32)
                sequence += 1
        spec.sequence = sequence
        self.message_count += n

    # ------------------------------------------------------------------ records
    def add_metadata(self, name: str, data: Mapping[str, Any]) -> None:
        """Write a metadata record (a named map of strings).

        Parameters
        ----------
        name : str
            Record name, e.g. ``"scenario"``. ``"run_status"`` is reserved for
            :meth:`finish`.
        data : mapping of str to any
            Values that are not strings are stored as compact JSON text
            (numpy values converted, non-finite floats as null).
        """
        self._check_open()
        if not isinstance(name, str) or not name:
            raise ValueError(f"metadata name must be a non-empty string, got {name!r}")
        if name == RUN_STATUS:
            raise ValueError(f"metadata name {RUN_STATUS!r} is reserved for finish()")
        record = {}
        for key, value in data.items():
            if not isinstance(key, str):
                raise TypeError(f"metadata {name!r}: keys must be strings, got {key!r}")
            record[key] = _as_text(value)
        self._writer.add_metadata(name, record)

    def add_attachment(self, name: str, data: bytes | str, media_type: str = "application/yaml",
                       time_s: float = 0.0) -> None:
        """Attach a file (an input YAML, a profile CSV) to the MCAP file.

        Parameters
        ----------
        name : str
            Attachment name, e.g. ``"scenario.yaml"``.
        data : bytes or str
            Content; text is stored as UTF-8.
        media_type : str, optional
            Media type (default ``"application/yaml"``).
        time_s : float, optional
            Simulated time [s] stored as the attachment's log time. Its create
            time is 0 (unknown), which keeps output files reproducible.
        """
        self._check_open()
        if isinstance(data, str):
            data = data.encode("utf-8")
        elif isinstance(data, (bytearray, memoryview)):
            data = bytes(data)
        elif not isinstance(data, bytes):
            raise TypeError(f"attachment {name!r}: bytes or str expected, "
                            f"got {type(data).__name__}")
        self._writer.add_attachment(create_time=0, log_time=_time_ns(time_s), name=str(name),
                                    media_type=str(media_type), data=data)

    def flush(self) -> None:
        """Close the chunk in progress and hand everything written so far to the OS.

        After this a killed process leaves every message written so far
        recoverable. Flushing often makes chunks smaller and compression worse.
        Nothing is fsync'ed.
        """
        self._check_open()
        flush = getattr(self._writer, "flush", None)  # mcap >= 1.2
        if flush is not None:
            flush()
        else:
            self._file.flush()

    def finish(self, status: str = "ok", reason: str | None = None,
               extra: Mapping[str, Any] | None = None) -> None:
        """Record how the run ended, write the summary and footer, close the file.

        Writes the metadata record ``run_status`` with ``status``, ``reason``
        (empty if None), ``message_count``, ``nonfinite_count``,
        ``taxi_sim_version`` and the items of ``extra`` (non-strings as JSON;
        they cannot override the keys above), then ends the file. In atomic
        mode the file is then renamed to :attr:`path`, whatever the status.
        Calling it again does nothing.

        Parameters
        ----------
        status : str, optional
            ``"ok"``, ``"failed"`` or ``"interrupted"`` by convention.
        reason : str, optional
            Why the run did not end normally.
        extra : mapping, optional
            More items for the ``run_status`` record.
        """
        if self._finished:
            return
        self._finished = True
        record = {str(k): _as_text(v) for k, v in (extra or {}).items()}
        record.update({
            "status": str(status),
            "reason": "" if reason is None else str(reason),
            "message_count": str(self.message_count),
            "nonfinite_count": str(self.nonfinite_count),
            "taxi_sim_version": __version__,
        })
        try:
            # close the chunk in progress first, so that every message precedes the record
            flush = getattr(self._writer, "flush", None)
            if flush is not None:
                flush()
            self._writer.add_metadata(RUN_STATUS, record)
            self._writer.finish()
            self._file.flush()
        finally:
            self._file.close()
        self.status = str(status)
        if self.atomic:
            os.replace(self.write_path, self.path)

    @property
    def finished(self) -> bool:
        """True once :meth:`finish` has been called."""
        return self._finished

    @property
    def bytes_written(self) -> int:
        """Bytes handed to the operating system so far."""
        return self._stream.bytes_written


def _schema_names(topic: str) -> tuple[str, str]:
    """Schema names for a topic: from its first path segment, and from its full path."""
    segments = [_SEGMENT_CLEAN.sub("_", s) for s in topic.split("/") if s]
    if not segments:
        raise ValueError(f"topic {topic!r} has no name")
    return (f"{SCHEMA_PREFIX}.{segments[0]}", f"{SCHEMA_PREFIX}." + ".".join(segments))


_json_string = json.encoder.encode_basestring_ascii  # what json.dumps uses by default


def _bool_tokens(values: list) -> list[str]:
    return ["true" if v else "false" for v in values]


_TOKENS = {
    "number": lambda values: list(map(float.__repr__, values)),
    "integer": lambda values: list(map(int.__repr__, values)),
    "boolean": _bool_tokens,
    "string": lambda values: list(map(_json_string, values)),
}


def _as_int(value: Any, topic: str, name: str) -> int:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"topic {topic!r}, field {name!r}: integer expected, got {value!r}")
    try:
        return operator.index(value)
    except TypeError:
        pass
    if isinstance(value, (float, np.floating)):
        x = float(value)
        if math.isfinite(x) and x.is_integer():
            return int(x)
        raise ValueError(f"topic {topic!r}, field {name!r}: integer expected, got {value!r}")
    raise TypeError(f"topic {topic!r}, field {name!r}: integer expected, got {value!r}")


def _column_for_write(column: Any, kind: str, n: int, topic: str, name: str) -> np.ndarray:
    """Check and convert one column for :meth:`McapWriter.write_many`."""
    arr = np.asarray(column)
    if arr.shape != (n,):
        raise ValueError(f"topic {topic!r}, field {name!r}: expected shape ({n},), "
                         f"got {arr.shape}")
    where = f"topic {topic!r}, field {name!r}"
    if kind == "number":
        if arr.dtype.kind not in "biuf":
            raise TypeError(f"{where}: numeric column expected, got dtype {arr.dtype}")
        return arr.astype(np.float64, copy=False)
    if kind == "integer":
        if arr.dtype.kind in "iu":
            return arr
        if arr.dtype.kind == "f":
            if n and not (np.all(np.isfinite(arr)) and np.all(arr == np.round(arr))):
                raise ValueError(f"{where}: integer values expected")
            return arr.astype(np.int64)
        raise TypeError(f"{where}: integer column expected, got dtype {arr.dtype}")
    if kind == "boolean":
        if arr.dtype.kind != "b":
            raise TypeError(f"{where}: boolean column expected, got dtype {arr.dtype}")
        return arr
    if arr.dtype.kind == "U" or (arr.dtype.kind == "O" and all(isinstance(v, str) for v in arr)):
        return arr
    raise TypeError(f"{where}: string column expected, got dtype {arr.dtype}")


# ============================================================================ reading
@dataclass
class McapRun:
    """Everything :func:`read_mcap` recovered from a file.

    Attributes
    ----------
    path : str
        The file read.
    topics : dict of str to dict of str to numpy.ndarray
        Per topic, ``"t"`` (simulated time [s], from ``log_time``) and one
        array per field, in time order. Number fields are float arrays with
        NaN where the value was null or absent; integer fields int64 (float
        with NaN if a value is missing); boolean fields bool; string fields
        str (object arrays if a value is missing).
    log_times : dict of str to numpy.ndarray
        Per topic, ``log_time`` in integer nanoseconds (int64), same order.
    schemas : dict of str to dict
        Per topic, the parsed JSON Schema (empty if the channel has none).
    metadata : dict of str to dict of str to str
        Metadata records by name (a later record of the same name wins).
    attachments : dict of str to bytes
        Attachment contents by name.
    attachment_media_types : dict of str to str
        Attachment media types by name.
    status : str
        ``run_status`` status of a complete file (``"ok"``, ``"failed"``,
        ``"interrupted"``, or ``"unknown"`` if it has no such record), or
        ``"unfinished"`` if reading did not reach the footer: the writer was
        killed or is still writing (or, rarely, a chunk is damaged; reading
        stops there too).
    reason : str
        The recorded reason, or for an unfinished file where and why reading
        stopped.
    complete : bool
        True if reading reached the footer and the closing magic without error.
    library, profile : str
        From the MCAP header.
    chunk_count : int
        Chunks read.
    """

    path: str
    topics: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    log_times: dict[str, np.ndarray] = field(default_factory=dict)
    schemas: dict[str, dict] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    attachments: dict[str, bytes] = field(default_factory=dict)
    attachment_media_types: dict[str, str] = field(default_factory=dict)
    status: str = "unfinished"
    reason: str = ""
    complete: bool = False
    library: str = ""
    profile: str = ""
    chunk_count: int = 0

    def __getitem__(self, topic: str) -> dict[str, np.ndarray]:
        return self.topics[topic]

    def __contains__(self, topic: object) -> bool:
        return topic in self.topics


def read_mcap(path: str | os.PathLike) -> McapRun:
    """Read a taxi-sim MCAP file, finished or not.

    The file is read once from the start, record by record, with chunk CRCs
    checked. A file without a footer (its writer was killed) is read up to its
    last complete record: the messages of every complete chunk, and the
    metadata and attachments before the break, are returned, and ``status`` is
    ``"unfinished"``.

    Parameters
    ----------
    path : str or os.PathLike
        MCAP file.

    Returns
    -------
    McapRun

    Raises
    ------
    InputError
        If the file cannot be opened, does not start with an MCAP header, or
        holds a channel that is not JSON-encoded.
    """
    path = os.fspath(path)
    run = McapRun(path=path)
    try:
        file = open(path, "rb")
    except OSError as err:
        raise InputError(f"cannot open MCAP file: {err.strerror or err}", file=path) from err

    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    messages: dict[int, tuple[list[int], list[bytes]]] = {}
    header = footer = None
    error: Exception | None = None
    with file:
        records = StreamReader(file, emit_chunks=True, validate_crcs=True).records
        while True:
            good = file.tell()
            try:
                record = next(records)
                inner = (breakup_chunk(record, validate_crc=True) if isinstance(record, Chunk)
                         else (record,))
            except StopIteration:
                break
            except Exception as err:  # a truncated or damaged tail: stop at the last good record
                error = err
                break
            if isinstance(record, Chunk):
                run.chunk_count += 1
            for rec in inner:
                if isinstance(rec, Message):
                    if rec.channel_id not in channels:
                        raise InputError(f"message on unknown channel {rec.channel_id}", file=path)
                    times, datas = messages[rec.channel_id]
                    times.append(rec.log_time)
                    datas.append(rec.data)
                elif isinstance(rec, Channel):
                    if rec.message_encoding != "json":
                        raise InputError(f"channel {rec.topic!r} has message encoding "
                                         f"{rec.message_encoding!r}; only 'json' is read",
                                         file=path)
                    channels[rec.id] = rec
                    messages.setdefault(rec.id, ([], []))
                elif isinstance(rec, Schema):
                    schemas[rec.id] = rec
                elif isinstance(rec, Metadata):
                    run.metadata[rec.name] = dict(rec.metadata)
                elif isinstance(rec, Attachment):
                    run.attachments[rec.name] = bytes(rec.data)
                    run.attachment_media_types[rec.name] = rec.media_type
                elif isinstance(rec, Header):
                    header = rec
                elif isinstance(rec, Footer):
                    footer = rec
    if header is None:
        size = os.path.getsize(path)
        what = "an empty file" if size == 0 else f"{size} bytes that do not start with the MCAP magic"
        raise InputError(f"not an MCAP file ({what}); expected a file written by taxi-sim run", file=path)
    run.library = header.library
    run.profile = header.profile

    by_topic: dict[str, list[int]] = {}
    for cid, channel in channels.items():
        by_topic.setdefault(channel.topic, []).append(cid)
    for topic, cids in by_topic.items():
        schema_rec = schemas.get(channels[cids[0]].schema_id)
        schema: dict = {}
        if schema_rec is not None and schema_rec.encoding == "jsonschema" and schema_rec.data:
            schema = json.loads(schema_rec.data)
        run.schemas[topic] = schema
        ns_list: list[int] = []
        datas: list[bytes] = []
        for cid in cids:
            ns_list.extend(messages[cid][0])
            datas.extend(messages[cid][1])
        ns = np.array(ns_list, dtype=np.int64)
        rows = [json.loads(d) for d in datas]
        if ns.size > 1 and np.any(np.diff(ns) < 0):
            order = np.argsort(ns, kind="stable")
            ns = ns[order]
            rows = [rows[i] for i in order.tolist()]
        properties = schema.get("properties") if isinstance(schema, dict) else None
        if properties:
            names = list(properties)
        else:
            names = list(dict.fromkeys(k for row in rows for k in row))
        columns = {TIME_FIELD: ns / 1e9}
        for name in names:
            kind = _json_type((properties or {}).get(name, {}))
            columns[name] = _column_for_read([row.get(name) for row in rows], kind)
        run.topics[topic] = columns
        run.log_times[topic] = ns

    run.complete = footer is not None and error is None
    status = run.metadata.get(RUN_STATUS)
    if run.complete:
        run.status = status.get("status", "unknown") if status else "unknown"
        run.reason = status.get("reason", "") if status else ""
    else:
        run.status = "unfinished"
        cause = f"{type(error).__name__}: {error}" if error is not None else "end of data"
        note = (f"; its run_status record says {status.get('status')!r}" if status else "")
        run.reason = (f"no footer: reading stopped at byte {good} ({cause}); "
                      f"{run.chunk_count} complete chunks recovered{note}")
    return run


def _json_type(prop: Mapping[str, Any]) -> str | None:
    """The non-null JSON type of a schema property (None if not stated)."""
    kind = prop.get("type") if isinstance(prop, Mapping) else None
    if isinstance(kind, list):
        kinds = [k for k in kind if k != "null"]
        kind = kinds[0] if len(kinds) == 1 else None
    return kind if isinstance(kind, str) else None


def _column_for_read(values: list, kind: str | None) -> np.ndarray:
    """A list of decoded JSON values -> a numpy array of the field's type."""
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
        return np.array(values, dtype=np.float64)
    if kind == "integer":
        return np.array(values, dtype=np.float64 if missing else np.int64)
    if kind == "boolean":
        return np.array(values, dtype=object if missing else bool)
    if kind == "string":
        return np.array(values, dtype=object) if missing else np.array(values, dtype=str)
    return np.array(values, dtype=object)
