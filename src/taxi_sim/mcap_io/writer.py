"""The MCAP writer: zstd chunks of fixed-layout protobuf messages packed with numpy.

File layout (MCAP spec, https://mcap.dev/spec):

* header; then each Schema and Channel record in the data section as the topic
  is declared (before any of its messages), metadata records and attachments
  as they are added;
* chunks of Message records, zstd-compressed, each followed by its Message
  Index records; a chunk is closed as soon as it grows past its limit
  (uncompressed: 256 KiB for the first, doubling up to ``chunk_size``), at a
  message boundary as the reference ``mcap`` writer would close it, and is
  then written and flushed at once;
* at :meth:`McapWriter.finish`: the ``run_status`` metadata record, Data End,
  the summary (schemas, channels, statistics, chunk, attachment and metadata
  indexes, summary offsets), footer, magic.

Messages are protobuf (:mod:`.protobuf`): one FileDescriptorSet schema per
kind of topic (``/strut/nose`` and ``/strut/main-left-1`` share
``taxi_sim.Strut``), or, for a group (:meth:`McapWriter.add_group`, how a run
writes its struts and wheels), one channel ``/struts`` whose message holds each
member topic's message as a field; every field written in a fixed layout, so that a batch of
messages is one numpy structured array filled column by column; the records
(opcode, length, channel, sequence, ``log_time`` = ``publish_time`` =
simulated time in integer ns) are part of the same array. NaN is written as
NaN (a protobuf double): the spring model's tire pressure is NaN.

Crash safety: every completed chunk, metadata record and attachment is handed
to the operating system when it is complete (the file is flushed), so a
process killed with SIGKILL leaves a file whose complete chunks the reader
recovers; only the chunk in progress is lost. Nothing is fsync'ed.
"""

from __future__ import annotations

import os
import struct
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import Attachment, AttachmentIndex, Channel, ChunkIndex, Header, Metadata, MetadataIndex, Schema

from .. import __version__
from ..results.outpaths import open_new, replace_into_place
from . import protobuf as pb
from .chunks import MAGIC, ChunkBuilder, summary
from .columns import FIELD_TYPES, as_int, as_text, check_fields, column, schema_names, time_ns
from .groups import GroupWriting

__all__ = ["FIELD_TYPES", "MAGIC", "RUN_STATUS", "McapWriter", "as_text"]

#: Name of the metadata record written by :meth:`McapWriter.finish`.
RUN_STATUS = "run_status"
#: Message encoding and schema encoding of every channel.
ENCODING = "protobuf"
#: zstd level of the chunks (measured on 4-MiB chunks of a 1-kHz run: 1 -> ratio 3.38, 2 -> 3.54 for 20 % more time).
ZSTD_LEVEL = 2

#: Uncompressed size [bytes] past which the first chunk closes; each next one may be twice as large, up to
#: ``chunk_size``: a short run, or one stopped early (a full disk, a kill), keeps its first data in small chunks.
FIRST_CHUNK_SIZE = 256 * 1024

_HEADER = 31  # Message record: opcode 1, length 8, channel 2, sequence 4, log time 8, publish time 8
_RECORD_DTYPE = [("h_op", "u1"), ("h_len", "<u8"), ("h_ch", "<u2"), ("h_seq", "<u4"),
                 ("h_log", "<u8"), ("h_pub", "<u8")]


@dataclass
class _Topic:
    """What the writer keeps per topic: its channel, fields and record layout."""

    channel_id: int
    names: tuple
    types: tuple
    name_set: frozenset
    size: int = 0                      # bytes of one Message record (0: no fixed layout)
    template: np.ndarray | None = None  # one record with the constant bytes in place
    dtype: np.dtype | None = None       # structured view of one record
    sequence: int = 0


class McapWriter(GroupWriting):
    """Streaming MCAP sink: zstd chunks of protobuf messages, one schema per kind of topic.

    :meth:`add_group` declares a channel holding several topics as fields of
    one message (:mod:`.groups`: one channel per kind of component).

    Parameters
    ----------
    path : str or os.PathLike
        Output file.
    chunk_size : int, optional
        Uncompressed size [bytes] past which a chunk is closed, compressed and
        written; the first chunk closes past :data:`FIRST_CHUNK_SIZE` (if
        smaller) and each next one may be twice as large, up to this. Smaller
        chunks lose less data if the process is killed.
    profile : str, optional
        MCAP header profile (empty: none).
    atomic : bool, optional
        If true (default), write ``path + ".partial"`` and rename it to
        ``path`` in :meth:`finish` (whatever the status: the ``run_status``
        record says why a run stopped). If the process is killed, ``path`` is
        untouched and the recoverable data is in ``path + ".partial"``.
    zstd_level : int, optional
        zstd compression level of the chunks.

    Attributes
    ----------
    path, write_path : str
        Final path, and the path being written.
    message_count : int
        Messages written.
    status : str or None
        Status recorded by :meth:`finish`, None while the file is open.
    """

    def __init__(self, path: str | os.PathLike, *, chunk_size: int = 4 << 20, profile: str = "",
                 atomic: bool = True, zstd_level: int = ZSTD_LEVEL):
        if int(chunk_size) <= 0:
            raise ValueError(f"chunk_size must be positive, got {chunk_size!r}")
        self.path = os.fspath(path)
        self.atomic = bool(atomic)
        self.write_path = self.path + ".partial" if self.atomic else self.path
        self.chunk_size = int(chunk_size)
        self._limit = min(self.chunk_size, FIRST_CHUNK_SIZE)  # doubles with each chunk up to chunk_size
        self.message_count = 0
        self.status: str | None = None
        self._topics: dict[str, _Topic] = {}
        self._groups: dict[str, tuple] = {}
        self._schemas: dict[str, tuple[int, bytes]] = {}
        self._schema_records: list[Schema] = []
        self._channels: list[Channel] = []
        self._chunk_indexes: list[ChunkIndex] = []
        self._attachment_indexes: list[AttachmentIndex] = []
        self._metadata_indexes: list[MetadataIndex] = []
        self._channel_counts: dict[int, int] = {}
        self._time_range: list[int] | None = None
        self._chunks = ChunkBuilder(self.chunk_size + 4096, zstd_level)
        self._finished = False
        self._failure: BaseException | None = None
        self._pos = 0
        self._file = _open_fresh(self.write_path)
        try:
            b = RecordBuilder()
            Header(profile=profile, library=f"taxi-sim {__version__}").write(b)
            self._write(MAGIC + b.end())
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
            exc.add_note(f"taxi-sim could not finish the MCAP file {self.write_path}: {err!r}")
        return False

    # ------------------------------------------------------------------ low level
    def _write(self, data) -> None:
        """Hand bytes to the operating system at once (completed records only)."""
        self._file.write(data)
        self._file.flush()
        self._pos += len(data)

    def _check_open(self) -> None:
        if self._finished:
            raise RuntimeError(f"MCAP file {self.path} is already finished")

    # ------------------------------------------------------------------ topics
    def add_topic(self, topic: str, fields: Mapping[str, str], *, title: str | None = None,
                  descriptions: Mapping[str, str] | None = None) -> None:
        """Declare a topic: its fields, their types, and its schema.

        Parameters
        ----------
        topic : str
            Topic name, e.g. ``"/strut/nose"``. Its message type is named after
            the first path segment (``taxi_sim.Strut``) and shared by every topic
            with that segment and the same fields; a topic whose fields differ
            gets a type named after its full path (``taxi_sim.StrutOdd``).
        fields : mapping of str to str
            Field name (a protobuf identifier: letters, digits, ``_``) -> type,
            one of ``"number"``, ``"integer"``, ``"boolean"``, ``"string"``, in
            the order of the field numbers.
        title : str, optional
            Stored in the channel's metadata (``title``).
        descriptions : mapping of str to str, optional
            Field name -> description, stored as the fields' comments in the schema.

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
        check_fields(topic, fields, descriptions, FIELD_TYPES)
        descriptions = {k: str(v) for k, v in (descriptions or {}).items()}
        short, long = schema_names(topic)
        schema_id = self._schema_id(dict(fields), descriptions, short, long)
        names = tuple(fields)
        self._declare(topic, schema_id, {"title": str(title)} if title else {}, names,
                      tuple(fields[n] for n in names), tuple((n, pb.PROTO_TYPE[fields[n]]) for n in names))

    def _declare(self, topic: str, schema_id: int, metadata: dict, names: tuple, types: tuple,
                 spec_fields: tuple) -> None:
        """Write the Channel record of a topic and keep its record layout.

        ``names``, ``types``: its columns (a nested message's as ``field.sub``) and their JSON
        types, in layout order; ``spec_fields``: the :func:`.protobuf.layout` argument.
        """
        channel = Channel(id=len(self._channels) + 1, topic=topic, message_encoding=ENCODING,
                          metadata=metadata, schema_id=schema_id)
        b = RecordBuilder()
        channel.write(b)
        self._write(b.end())
        self._channels.append(channel)
        spec = _Topic(channel.id, names, types, frozenset(names))
        lay = pb.layout(spec_fields)
        if lay is not None:
            spec.size = _HEADER + lay.size
            template = bytearray(struct.pack("<BQHIQQ", Opcode.MESSAGE, spec.size - 9, channel.id,
                                             0, 0, 0)) + lay.template
            spec.template = np.frombuffer(bytes(template), dtype=np.uint8)
            spec.dtype = np.dtype({
                "names": [n for n, _ in _RECORD_DTYPE] + [f"v{i}" for i in range(len(names))],
                "formats": [f for _, f in _RECORD_DTYPE] + [lay.dtypes[n] for n in names],
                "offsets": [0, 1, 9, 11, 15, 23] + [_HEADER + lay.offsets[n] for n in names],
                "itemsize": spec.size})
        self._topics[topic] = spec
        self._channel_counts[channel.id] = 0

    def _schema_id(self, fields, descriptions, short: str, long: str, nested: tuple = ()) -> int:
        candidates, suffix = [short, long], 2
        while True:
            for name in candidates:
                data = pb.descriptor_set(name, fields, descriptions, nested)
                known = self._schemas.get(name)
                if known is None:
                    schema = Schema(id=len(self._schema_records) + 1, name=name, encoding=ENCODING,
                                    data=data)
                    b = RecordBuilder()
                    schema.write(b)
                    self._write(b.end())
                    self._schema_records.append(schema)
                    self._schemas[name] = (schema.id, data)
                    return schema.id
                if known[1] == data:
                    return known[0]
            candidates = [f"{long}{suffix}"]
            suffix += 1

    def _spec(self, topic: str) -> _Topic:
        self._check_open()
        try:
            return self._topics[topic]
        except KeyError:
            raise ValueError(f"topic {topic!r} is not declared (add_topic first)") from None

    def _check_names(self, spec: _Topic, topic: str, given) -> None:
        if given != spec.name_set:
            given = set(given)
            missing = sorted(spec.name_set - given)
            extra = sorted(given - spec.name_set)
            raise ValueError(f"topic {topic!r}: missing fields {missing}, unknown fields {extra}")

    # ------------------------------------------------------------------ messages
    def write(self, topic: str, time_s: float, values: Mapping[str, Any]) -> None:
        """Write one message (the same bytes as :meth:`write_many` with one row).

        Parameters
        ----------
        topic : str
            A declared topic.
        time_s : float
            Simulated time [s], finite and non-negative; ``round(time_s * 1e9)``
            ns in ``log_time`` and ``publish_time``.
        values : mapping
            One value per declared field. An integer field accepts an integral float.

        Raises
        ------
        ValueError
            Bad time, missing or unknown fields, a non-integral integer value.
        TypeError
            A value of the wrong kind (a string for a number, 1 for a boolean).
        """
        spec = self._spec(topic)
        time_ns(time_s)
        self._check_names(spec, topic, values.keys())
        columns = {}
        for name, kind in zip(spec.names, spec.types):
            value = values[name]
            where = f"topic {topic!r}, field {name!r}"
            if kind == "number":
                if isinstance(value, (str, bytes)):
                    raise TypeError(f"{where}: number expected, got {value!r}")
                columns[name] = np.array([float(value)])
            elif kind == "integer":
                columns[name] = np.array([as_int(value, where)], dtype=np.int64)
            elif kind == "boolean":
                if not isinstance(value, (bool, np.bool_)):
                    raise TypeError(f"{where}: boolean expected, got {value!r}")
                columns[name] = np.array([bool(value)])
            else:
                if not isinstance(value, str):
                    raise TypeError(f"{where}: string expected, got {value!r}")
                columns[name] = np.array([value], dtype=object)
        self.write_many(topic, [float(time_s)], columns)

    def write_many(self, topic: str, times, columns: Mapping[str, Any]) -> None:
        """Write many messages of one topic from column arrays, in row order.

        Parameters
        ----------
        topic : str
            A declared topic.
        times : array_like, shape (n,)
            Simulated times [s], finite and non-negative.
        columns : mapping of str to array_like, shape (n,)
            One column per declared field.

        Raises
        ------
        ValueError
            Bad times, missing or unknown fields, wrong column lengths,
            non-integral values in an integer column.
        TypeError
            A column of the wrong kind.
        """
        spec = self._spec(topic)
        ns = self._times_ns(times, topic)
        if columns.keys() != spec.name_set:
            self._check_names(spec, topic, columns.keys())
        n = ns.size
        arrays = [column(columns[name], kind, n, topic, name)
                  for name, kind in zip(spec.names, spec.types)]
        start = 0
        chunks = self._chunks
        while start < n:
            if spec.size:  # rows that fit before the chunk grows past its limit (then it closes)
                stop = min(n, start + (self._limit - chunks.used) // spec.size + 1)
                chunks.pack(spec, ns, arrays, start, stop)
            else:
                stop = start + 1
                chunks.pack_one(spec, ns, arrays, start)
            start = stop
            if chunks.used > self._limit:
                self._close_chunk()
        spec.sequence += n
        self.message_count += n
        self._channel_counts[spec.channel_id] += n
        if n:
            lo, hi = int(ns.min()), int(ns.max())
            tr = self._time_range
            self._time_range = [lo, hi] if tr is None else [min(tr[0], lo), max(tr[1], hi)]

    def _times_ns(self, times, topic: str) -> np.ndarray:
        t = np.asarray(times, dtype=np.float64)
        if t.ndim != 1:
            raise ValueError(f"topic {topic!r}: times must be one-dimensional, got shape {t.shape}")
        if t.size and not (np.isfinite(t).all() and t.min() >= 0.0):
            raise ValueError(f"topic {topic!r}: times must be finite and non-negative")
        return np.rint(t * 1e9).astype(np.uint64)

    def _close_chunk(self) -> None:
        """Write the chunk in progress and its message indexes, and flush."""
        closed = self._chunks.close(self._pos)
        if closed is not None:
            self._limit = min(2 * self._limit, self.chunk_size)
            chunk, indexes, entry = closed
            self._file.write(chunk)
            self._pos += len(chunk)
            self._write(indexes)
            self._chunk_indexes.append(entry)

    # ------------------------------------------------------------------ records
    def add_metadata(self, name: str, data: Mapping[str, Any]) -> None:
        """Write a metadata record (a named map of strings; other values as compact JSON).

        ``"run_status"`` is reserved for :meth:`finish`.
        """
        self._check_open()
        if not isinstance(name, str) or not name:
            raise ValueError(f"metadata name must be a non-empty string, got {name!r}")
        if name == RUN_STATUS:
            raise ValueError(f"metadata name {RUN_STATUS!r} is reserved for finish()")
        record = {}
        for k, value in data.items():
            if not isinstance(k, str):
                raise TypeError(f"metadata {name!r}: keys must be strings, got {k!r}")
            record[k] = as_text(value)
        self._metadata(name, record)

    def _metadata(self, name: str, record: dict) -> None:
        b = RecordBuilder()
        Metadata(name=name, metadata=record).write(b)
        data = b.end()
        self._metadata_indexes.append(MetadataIndex(offset=self._pos, length=len(data), name=name))
        self._write(data)

    def add_attachment(self, name: str, data: bytes | str, media_type: str = "application/yaml",
                       time_s: float = 0.0) -> None:
        """Attach a file (an input YAML, a profile CSV); text is stored as UTF-8.

        ``time_s`` is the attachment's log time; its create time is 0 (unknown),
        which keeps output files reproducible.
        """
        self._check_open()
        if isinstance(data, str):
            data = data.encode("utf-8")
        elif isinstance(data, (bytearray, memoryview)):
            data = bytes(data)
        elif not isinstance(data, bytes):
            raise TypeError(f"attachment {name!r}: bytes or str expected, "
                            f"got {type(data).__name__}")
        log_time = time_ns(time_s)
        b = RecordBuilder()
        Attachment(create_time=0, log_time=log_time, name=str(name), media_type=str(media_type),
                   data=data).write(b)
        rec = b.end()
        self._attachment_indexes.append(AttachmentIndex(
            offset=self._pos, length=len(rec), log_time=log_time, create_time=0,
            data_size=len(data), name=str(name), media_type=str(media_type)))
        self._write(rec)

    def flush(self) -> None:
        """Close the chunk in progress: every message written so far survives a kill."""
        self._check_open()
        self._close_chunk()
        self._file.flush()

    def finish(self, status: str = "ok", reason: str | None = None,
               extra: Mapping[str, Any] | None = None) -> None:
        """Record how the run ended, write the summary and footer, close (and rename) the file.

        Writes the metadata record ``run_status`` with ``status``, ``reason``
        (empty if None), ``message_count``, ``taxi_sim_version`` and the items
        of ``extra`` (non-strings as JSON; they cannot override those keys).
        Calling it again does nothing, or, when it failed (a full disk), raises
        the same error: the file is closed as it is, readable up to its last
        complete chunk, and :attr:`finished` stays False.
        """
        if self._finished:
            if self._failure is not None:
                raise self._failure
            return
        self._finished = True
        record = {str(k): as_text(v) for k, v in (extra or {}).items()}
        record.update({"status": str(status), "reason": "" if reason is None else str(reason),
                       "message_count": str(self.message_count), "taxi_sim_version": __version__})
        try:
            self._close_chunk()  # every message precedes the record
            self._metadata(RUN_STATUS, record)
            self._write(summary(self, self._pos))
        except BaseException as exc:
            self._failure = exc
            try:
                self._file.close()
            except OSError:
                pass
            raise
        self._file.close()
        self.status = str(status)
        if self.atomic:
            replace_into_place(self.write_path, self.path)

    @property
    def finished(self) -> bool:
        """True once :meth:`finish` has succeeded."""
        return self._finished and self._failure is None

    @property
    def bytes_written(self) -> int:
        """Bytes handed to the operating system so far."""
        return self._pos


def _open_fresh(path: str):
    """A new file at ``path``, never written through a link: a file or link of that name is removed first
    (the name only: a link's target and a hard link's other names are untouched)."""
    try:
        if not os.path.isdir(path) or os.path.islink(path):
            os.unlink(path)
    except FileNotFoundError:
        pass
    return open_new(path)
