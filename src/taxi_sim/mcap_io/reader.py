"""Reading MCAP files into a :class:`~taxi_sim.results.history.TimeHistory`, chunk by chunk with numpy.

The file is read once from the start, record by record (MCAP spec,
https://mcap.dev/spec), chunk CRCs checked. Each chunk's messages are found
from its Message Index records (or, when those are missing or do not cover
the chunk, by walking its records) and decoded per channel:

* protobuf messages in the writer's fixed layout (:mod:`.protobuf`): one
  ``np.frombuffer`` view per run of consecutive messages, no Python per message;
* any other protobuf message of a proto3 type of scalars and messages of
  scalars, and JSON messages (the files of taxi-sim 0.1), message by message
  (slower, :mod:`.decode`).

A channel whose metadata ``topics`` lists its message's fields and their topics
(:mod:`.groups`: ``/struts``) gives those topics (``/strut/nose``, ...); files of
one channel per component (the previous format) give the same.

A file without a footer (its writer was killed, or is still writing) is read
up to its last complete record and has status ``'incomplete'``; all topics
are cut to the number of samples every topic has. Anything that is not a
flat time history taxi-sim can read gives one :class:`~taxi_sim.errors.InputError`
naming the file, the topic and what is wrong.
"""

from __future__ import annotations

import contextlib
import json
import mmap
import os
import stat
import struct
import zlib
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..results.outpaths import note_input
from ..results.history import TimeHistory
from . import decode, groups
from .summary import chunk_index, damage_note, message_counts, read_status  # noqa: F401 - read_status re-exported
from .writer import MAGIC, RUN_STATUS

__all__ = ["McapRun", "read_mcap", "read_status"]

_OP_HEADER, _OP_FOOTER, _OP_SCHEMA, _OP_CHANNEL, _OP_MESSAGE, _OP_CHUNK = 1, 2, 3, 4, 5, 6
_OP_MESSAGE_INDEX, _OP_ATTACHMENT, _OP_STATISTICS, _OP_METADATA, _OP_DATA_END = 7, 9, 11, 12, 15


@dataclass
class McapRun(TimeHistory):
    """A :class:`TimeHistory` read from an MCAP file, with what the file adds.

    Attributes
    ----------
    path : str
        The file read.
    times_ns : numpy.ndarray
        ``log_time`` of the samples [ns] (int64); ``times`` is ``times_ns / 1e9``.
    schemas : dict
        Topic -> ``{"name", "encoding", "fields": {field: JSON type}}``.
    attachments, attachment_media_types : dict
        Attachment contents (bytes) and media types by name.
    complete : bool
        True if reading reached the footer and the closing magic.
    library, profile : str
        From the MCAP header.
    chunk_count : int
        Chunks read.
    damaged : list of dict
        Chunks that could not be read (a flipped bit, a cut): ``chunk`` (1-based, in file order),
        ``of`` (chunks in the file, when its summary says), ``start_s``, ``end_s`` (the times its
        record or index gives, or None), ``why``; their samples are missing, every other chunk is read.
    """

    path: str = ""
    times_ns: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    schemas: dict = field(default_factory=dict)
    attachments: dict = field(default_factory=dict)
    attachment_media_types: dict = field(default_factory=dict)
    complete: bool = False
    library: str = ""
    profile: str = ""
    chunk_count: int = 0
    damaged: list = field(default_factory=list)

    @property
    def wheel_strut(self) -> dict:
        """Wheel name -> strut name, from the ``aircraft`` metadata record (JSON text)."""
        value = self.metadata.get("aircraft", {}).get("wheel_strut")
        try:
            value = json.loads(value) if isinstance(value, str) else value
        except ValueError:
            return {}
        return dict(value) if isinstance(value, dict) else {}


def read_mcap(path: str | os.PathLike) -> McapRun:
    """Read a taxi-sim MCAP file, finished or not.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    McapRun
        ``status``: the ``run_status`` record's status (``'ok'``, ``'failed'``,
        ``'interrupted'``; ``'unknown'`` without one), or ``'incomplete'`` when
        reading did not reach the footer (``reason`` says where it stopped).

    Raises
    ------
    InputError
        The file cannot be read, is not an MCAP file, or holds a channel that
        is not a flat time history in protobuf or JSON (with the topic and why).
    """
    path = os.fspath(path)
    with _mapped(path) as data:
        if data[:len(MAGIC)] != MAGIC:
            what = ("an empty file" if not len(data) else
                    f"{len(data)} bytes that do not start with the MCAP magic")
            raise InputError(f"not an MCAP file ({what}); expected a file written by taxi-sim run", file=path)
        reader = _Reader(path, data)
        try:
            run = reader.read()
        finally:
            reader.view.release()
    if run.damaged:
        import warnings

        warnings.warn(f"{path}: {damage_note(run.damaged)}", stacklevel=2)
    return run


@contextlib.contextmanager
def _mapped(path: str):
    """The bytes of a regular file, memory-mapped (read as they are used, never copied whole)."""
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise InputError("no such file", file=path) from None
    except IsADirectoryError:
        raise InputError("is a folder, not an MCAP file", file=path) from None
    except OSError as err:
        raise InputError(f"cannot open the MCAP file: {err.strerror or err}", file=path) from None
    try:
        st = os.fstat(fd)
        note_input(path, st)  # no output of this command may replace it
        if stat.S_ISDIR(st.st_mode):
            raise InputError("is a folder, not an MCAP file", file=path)
        if not stat.S_ISREG(st.st_mode):
            raise InputError("is not a regular file (a pipe, device or socket); expected an MCAP file", file=path)
        if st.st_size == 0:
            yield b""
            return
        try:
            mapped = mmap.mmap(fd, 0, access=mmap.ACCESS_READ)
        except (OSError, ValueError) as err:
            raise InputError(f"cannot read the MCAP file: {err}", file=path) from None
        try:
            yield mapped
        finally:
            try:
                mapped.close()
            except BufferError:  # arrays still look at it; the mapping goes when they do
                pass
    finally:
        os.close(fd)


class _Reader:
    """One pass over the records of a file held in memory."""

    def __init__(self, path: str, data: bytes):
        self.path, self.data = path, data
        self.view = memoryview(data)
        self.schemas: dict[int, tuple[str, str, bytes]] = {}
        self.decoders: dict[int, decode.ChannelDecoder] = {}
        self.channel_metadata: dict[int, dict] = {}
        self.metadata: dict[str, dict] = {}
        self.attachments: dict[str, bytes] = {}
        self.media_types: dict[str, str] = {}
        self.header = ("", "")
        self.chunk_count = 0
        self.pending = None  # (chunk bytes, {channel: index bytes}) awaiting its message indexes
        self.counts = message_counts(data)
        self.chunk_index = chunk_index(data)  # (offset, length, start_ns, end_ns) per chunk, from the summary
        self.chunk_at = {off: size for off, size, _, _ in self.chunk_index}
        self.damaged: list = []
        self.chunks_seen = 0

    # ------------------------------------------------------------------ top level
    def read(self) -> McapRun:
        data, n = self.data, len(self.data)
        pos, complete, stop = len(MAGIC), False, None
        in_summary = False
        while True:
            if pos == n:
                stop = "end of data"
                break
            if pos + 9 > n:
                stop = "a record header cut short"
                break
            op = data[pos]
            length = int.from_bytes(data[pos + 1:pos + 9], "little")
            end = pos + 9 + length
            listed = self.chunk_at.get(pos) if not in_summary else None
            if listed is not None and (op != _OP_CHUNK or end != pos + listed):
                self._flush_chunk()  # the summary says a chunk starts here, of this length: its header is damaged
                self.chunks_seen += 1
                self.pending = None
                self._damage(pos, None, "its record header is damaged")
                pos += listed
                continue
            if end > n or (not in_summary and not _KNOWN_OP.get(op, False)):
                ahead = self._resync(pos)  # a damaged record header: go on at the next chunk the summary lists
                if ahead is not None:
                    pos = ahead
                    continue
                stop = (f"a record (opcode {op:#04x}) of {length} bytes cut short" if end > n else
                        f"an unknown record (opcode {op:#04x}) at byte {pos}")
                break
            body = self.view[pos + 9:end]
            if op != _OP_MESSAGE_INDEX:
                self._flush_chunk()
            try:
                if op == _OP_FOOTER:
                    complete = data[end:end + len(MAGIC)] == MAGIC
                    stop = None if complete else "no closing magic after the footer"
                    pos = end
                    break
                if op == _OP_DATA_END:
                    in_summary = True
                elif not in_summary:
                    if op == _OP_CHUNK:
                        self.chunks_seen += 1
                    self._record(op, body)
            except (struct.error, ValueError, IndexError, UnicodeDecodeError) as err:
                if op == _OP_CHUNK:  # this chunk is lost; the records around it are whole: read on
                    self.pending = None
                    self._damage(pos, body, str(err))
                    pos = end
                    continue
                stop = f"a damaged record (opcode {op:#04x}): {err}"
                break
            pos = end
        self._flush_chunk()
        return self._result(complete, pos, stop)

    def _damage(self, pos: int, body, why: str) -> None:
        """Note the chunk at file offset ``pos`` as damaged: its number and times from the summary's chunk
        index when the file has one, else from the count of chunks read and its own header."""
        start = end = None
        number = self.chunks_seen
        listed = [c for c in self.chunk_index if c[0] <= pos]
        if listed and pos < listed[-1][0] + listed[-1][1]:
            number, (_, _, start, end) = len(listed), listed[-1]
        elif body is not None and len(body) >= 16:
            start, end = struct.unpack_from("<QQ", body, 0)
        if self.damaged and self.damaged[-1]["chunk"] == max(number, 1):
            return  # the same chunk, seen damaged twice
        self.damaged.append({"chunk": max(number, 1), "of": len(self.chunk_index) or None,
                             "start_s": None if start is None else start / 1e9,
                             "end_s": None if end is None else end / 1e9, "why": why})

    def _resync(self, pos: int):
        """The offset of the first chunk after ``pos`` (from the summary), the damaged one noted; None: none."""
        later = [off for off, *_ in self.chunk_index if off > pos]
        if not later:
            return None
        self._flush_chunk()
        self.pending = None
        self._damage(pos, None, "its record header is damaged")
        return min(later)

    def _record(self, op: int, body) -> None:
        if op == _OP_CHUNK:
            self._chunk(body)
        elif op == _OP_MESSAGE_INDEX:
            if self.pending is not None:
                cid, size = struct.unpack_from("<HI", body, 0)
                self.pending[1][cid] = bytes(body[6:6 + size])
        elif op == _OP_MESSAGE:
            cid, _, log_time = struct.unpack_from("<HIQ", body, 0)
            dec = self._decoder(cid)
            try:
                dec.add_loose(log_time, bytes(body[22:]))
            except decode.Unreadable as err:
                raise InputError(f"topic {dec.topic!r}: {err}", file=self.path) from None
        else:
            self._other(op, body)

    def _other(self, op: int, body) -> None:
        """Header, schema, channel, metadata and attachment records (also inside chunks)."""
        if op == _OP_HEADER:
            profile, p = _string(body, 0)
            library, _ = _string(body, p)
            self.header = (profile, library)
        elif op == _OP_SCHEMA:
            sid = struct.unpack_from("<H", body, 0)[0]
            name, p = _string(body, 2)
            encoding, p = _string(body, p)
            size = struct.unpack_from("<I", body, p)[0]
            self.schemas[sid] = (name, encoding, bytes(body[p + 4:p + 4 + size]))
        elif op == _OP_CHANNEL:
            cid, sid = struct.unpack_from("<HH", body, 0)
            topic, p = _string(body, 4)
            encoding, p = _string(body, p)
            if cid not in self.decoders:
                self.channel_metadata[cid] = _string_map(body, p)
                schema = self.schemas.get(sid) if sid else None
                try:
                    self.decoders[cid] = decode.ChannelDecoder(topic, encoding, schema,
                                                               self.counts.get(cid, 1024))
                except decode.Unreadable as err:
                    raise InputError(f"topic {topic!r}: {err}", file=self.path) from None
        elif op == _OP_METADATA:
            name, p = _string(body, 0)
            self.metadata[name] = _string_map(body, p)
        elif op == _OP_ATTACHMENT:
            _, _ = struct.unpack_from("<QQ", body, 0)
            name, p = _string(body, 16)
            media, p = _string(body, p)
            size = struct.unpack_from("<Q", body, p)[0]
            self.attachments[name] = bytes(body[p + 8:p + 8 + size])
            self.media_types[name] = media

    def _decoder(self, cid: int) -> decode.ChannelDecoder:
        try:
            return self.decoders[cid]
        except KeyError:
            raise InputError(f"a message on channel {cid}, which no channel record declares",
                             file=self.path) from None

    # ------------------------------------------------------------------ chunks
    def _chunk(self, body) -> None:
        start, end, size, crc = struct.unpack_from("<QQQI", body, 0)
        compression, p = _string(body, 28)
        n = struct.unpack_from("<Q", body, p)[0]
        raw = body[p + 8:p + 8 + n]
        if len(raw) != n:
            raise ValueError("chunk records cut short")
        if compression == "":
            records = bytes(raw)
        elif compression == "zstd":
            import zstandard

            try:
                records = zstandard.ZstdDecompressor().decompress(raw, max_output_size=size)
            except zstandard.ZstdError as err:
                raise ValueError(f"zstd: {err}") from None
        elif compression == "lz4":
            try:
                import lz4.frame
            except ImportError:
                raise InputError("has lz4-compressed chunks; install the lz4 package to read it",
                                 file=self.path) from None
            records = lz4.frame.decompress(bytes(raw))
        else:
            raise InputError(f"chunk compression {compression!r} is not zstd, lz4 or none", file=self.path)
        if len(records) != size:
            raise ValueError(f"chunk holds {len(records)} bytes, its record says {size}")
        if crc and zlib.crc32(records) != crc:
            raise ValueError("chunk CRC mismatch")
        self.chunk_count += 1
        self.pending = (records, {})

    def _flush_chunk(self) -> None:
        """Decode the chunk read last, with its message indexes if they cover it."""
        if self.pending is None:
            return
        records, indexes = self.pending
        self.pending = None
        chunk = np.frombuffer(records, dtype=np.uint8)
        found = self._indexed(chunk, indexes)
        if found is None:
            found = self._walk(records)
        for cid, (offsets, lengths) in found.items():
            dec = self._decoder(cid)
            try:
                dec.add(chunk, offsets, lengths)
            except decode.Unreadable as err:
                raise InputError(f"topic {dec.topic!r}: {err}", file=self.path) from None

    def _indexed(self, chunk: np.ndarray, indexes: dict):
        """Channel -> (offsets, record lengths) from the message indexes; None if they do not cover the chunk."""
        if not indexes:
            return None
        found, covered = {}, 0
        for cid, raw in indexes.items():
            if cid not in self.decoders or len(raw) % 16:
                return None
            offsets = np.frombuffer(raw, dtype="<u8").reshape(-1, 2)[:, 1].astype(np.int64)
            if offsets.size == 0:
                continue
            if offsets.min() < 0 or offsets.max() + 31 > chunk.size:
                return None
            if not ((chunk[offsets] == _OP_MESSAGE).all() and (decode.u16(chunk, offsets + 9) == cid).all()):
                return None
            lengths = decode.u64(chunk, offsets + 1)
            if lengths.max() > chunk.size:
                return None
            lengths = lengths.astype(np.int64)
            covered += int(lengths.sum()) + 9 * offsets.size
            found[cid] = (offsets, lengths)
        return found if covered == chunk.size else None

    def _walk(self, records: bytes) -> dict:
        """Channel -> (offsets, lengths) of its messages, reading each record (other records handled)."""
        found: dict[int, tuple[list, list]] = {}
        pos, n, view = 0, len(records), memoryview(records)
        while pos < n:
            if pos + 9 > n:
                raise ValueError("a record inside a chunk is cut short")
            op = records[pos]
            length = int.from_bytes(records[pos + 1:pos + 9], "little")
            end = pos + 9 + length
            if end > n:
                raise ValueError("a record inside a chunk is cut short")
            if op == _OP_MESSAGE:
                if length < 22:
                    raise ValueError("a message record shorter than its header")
                o, ln = found.setdefault(int.from_bytes(records[pos + 9:pos + 11], "little"), ([], []))
                o.append(pos)
                ln.append(length)
            else:
                self._other(op, view[pos + 9:end])
            pos = end
        for cid in found:
            self._decoder(cid)
        return {cid: (np.array(o, dtype=np.int64), np.array(ln, dtype=np.int64))
                for cid, (o, ln) in found.items()}

    # ------------------------------------------------------------------ result
    def _result(self, complete: bool, pos: int, stop: str | None) -> McapRun:
        profile, library = self.header
        by_topic: dict[str, list] = {}  # logical topic -> [(ns, columns, schema)] from its channels
        for cid, dec in self.decoders.items():
            for topic, part in self._topics_of(cid, dec):
                by_topic.setdefault(topic, []).append(part)
        topics, times, schemas = {}, {}, {}
        for topic, parts in by_topic.items():
            try:
                ns, cols = decode.merge([(ns, cols) for ns, cols, _ in parts])
            except decode.Unreadable as err:
                raise InputError(f"topic {topic!r}: {err}", file=self.path) from None
            topics[topic], times[topic] = cols, ns
            schemas[topic] = parts[0][2]
        if self.damaged and times:  # a lost chunk holds part of some topics: keep the times every topic has
            shared = None
            for t in times.values():
                shared = t if shared is None else np.intersect1d(shared, t, assume_unique=True)
            for topic, t in list(times.items()):
                keep = np.isin(t, shared, assume_unique=True)
                times[topic] = t[keep]
                topics[topic] = {k: v[keep] for k, v in topics[topic].items()}
        common = min((len(t) for t in times.values()), default=0)
        ref_topic = next(iter(times), None)
        ref = times[ref_topic][:common] if ref_topic is not None else np.zeros(0, dtype=np.int64)
        for topic, t in times.items():
            if not np.array_equal(t[:common], ref):
                raise InputError(f"topics {ref_topic!r} and {topic!r} are sampled at different times; "
                                 "taxi-sim reads files whose topics share their sample times (written by "
                                 "taxi-sim run)", file=self.path)
            if len(t) != common:
                topics[topic] = {k: v[:common] for k, v in topics[topic].items()}
        status_rec = self.metadata.get(RUN_STATUS)
        if complete:
            status = status_rec.get("status", "unknown") if status_rec else "unknown"
            reason = status_rec.get("reason", "") if status_rec else ""
        else:
            status = "incomplete"
            note = f"; its run_status record says {status_rec.get('status')!r}" if status_rec else ""
            reason = (f"no footer: reading stopped at byte {pos} ({stop}); {self.chunk_count} complete "
                      f"chunks recovered{note}")
        return McapRun(times=ref / 1e9, topics=topics, metadata=self.metadata, status=status, reason=reason,
                       peaks=_json_record(status_rec, "peaks"), stats=_json_record(status_rec, "stats"),
                       path=self.path, times_ns=ref, schemas=schemas, attachments=self.attachments,
                       attachment_media_types=self.media_types, complete=complete, library=library,
                       profile=profile, chunk_count=self.chunk_count, damaged=self.damaged)


    def _topics_of(self, cid: int, dec: decode.ChannelDecoder) -> list:
        """(logical topic, (ns, columns, schema)) of a channel: itself, or the topics its message groups."""
        try:
            return groups.split(dec, self.channel_metadata.get(cid, {}))
        except ValueError as err:
            raise InputError(f"topic {dec.topic!r}: {err}", file=self.path) from None


#: Record opcodes a taxi-sim file's data section holds (a byte there that is none of them: a damaged header).
_KNOWN_OP = {1: True, 3: True, 4: True, 5: True, 6: True, 7: True, 9: True, 12: True, 15: True, 2: True}


def _string(body, pos: int) -> tuple[str, int]:
    size = struct.unpack_from("<I", body, pos)[0]
    end = pos + 4 + size
    if end > len(body):
        raise ValueError("string past the end of its record")
    return str(body[pos + 4:end], "utf-8"), end


def _string_map(body, pos: int) -> dict:
    size = struct.unpack_from("<I", body, pos)[0]
    end, pos, out = pos + 4 + size, pos + 4, {}
    if end > len(body):
        raise ValueError("map past the end of its record")
    while pos < end:
        k, pos = _string(body, pos)
        v, pos = _string(body, pos)
        out[k] = v
    return out


def _json_record(record, key: str) -> dict:
    try:
        value = json.loads(record[key]) if record and key in record else {}
    except ValueError:
        return {}
    return value if isinstance(value, dict) else {}
