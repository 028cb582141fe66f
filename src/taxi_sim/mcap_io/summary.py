"""What a taxi-sim MCAP file's summary says without reading its messages: its status, its chunks.

- :func:`read_status`: the ``run_status`` of a finished file from its footer, summary and the chain of
  its records' headers (no chunk decoded): what a run checks after finishing its file, in milliseconds
  whatever the file's size.
- :func:`chunk_index`: each chunk's offset, length and time span from the summary's Chunk Index
  records, which the reader uses to go on past a damaged chunk.
- :func:`damage_note`: the one line that names the damaged chunks of a file.
- :func:`message_counts`: each channel's message count from the Statistics record (the reader's
  column sizes).
"""

from __future__ import annotations

import os
import struct

from ..errors import InputError
from .writer import MAGIC, RUN_STATUS

_OP_FOOTER, _OP_CHUNK_INDEX, _OP_METADATA, _OP_METADATA_INDEX, _OP_DATA_END = 2, 8, 12, 13, 15
_OP_STATISTICS = 11


def damage_note(damaged) -> str:
    """One line on the damaged chunks of a file: which, which times, why; the rest was read."""
    def one(d):
        span = (f", t = {d['start_s']:.3f} to {d['end_s']:.3f} s" if d.get("start_s") is not None
                and d.get("end_s") is not None else "")
        of = f" of {d['of']}" if d.get("of") else ""
        return f"chunk {d['chunk']}{of}{span} ({d['why']})"
    head = "a damaged chunk" if len(damaged) == 1 else f"{len(damaged)} damaged chunks"
    return (f"{head}: " + "; ".join(one(d) for d in damaged[:5]) + ("; ..." if len(damaged) > 5 else "")
            + "; its samples are missing, every other chunk was read")


def read_status(path) -> str:
    """The ``run_status`` of a finished file from its summary alone (no message is read): what a writer checks
    after finishing a file, in constant time whatever its size.

    Returns
    -------
    str
        The record's status (``'ok'``, ``'failed'``, ``'interrupted'``),
        ``'unknown'`` for a finished file without one, ``'incomplete'`` when
        the file has no intact footer, closing magic and summary.
    """
    from .reader import _mapped, _string, _string_map

    path = os.fspath(path)
    try:
        with _mapped(path) as data:
            n = len(data)
            footer = n - len(MAGIC) - 29
            if footer < len(MAGIC) or data[:len(MAGIC)] != MAGIC or data[n - len(MAGIC):] != MAGIC \
                    or data[footer] != _OP_FOOTER:
                return "incomplete"
            pos = struct.unpack_from("<Q", data, footer + 9)[0]
            if not len(MAGIC) <= pos <= footer:
                return "incomplete"
            if not _records_chain(data, pos):
                return "incomplete"
            while pos < footer:
                op = data[pos]
                length = int.from_bytes(data[pos + 1:pos + 9], "little")
                if pos + 9 + length > footer:
                    return "incomplete"
                if op == _OP_METADATA_INDEX:
                    offset = struct.unpack_from("<Q", data, pos + 9)[0]
                    name, _ = _string(memoryview(data)[pos + 9:pos + 9 + length], 16)
                    if name == RUN_STATUS and data[offset] == _OP_METADATA:
                        size = int.from_bytes(data[offset + 1:offset + 9], "little")
                        body = memoryview(data)[offset + 9:offset + 9 + size]
                        try:
                            _, p = _string(body, 0)
                            return _string_map(body, p).get("status", "unknown")
                        finally:
                            body.release()
                pos += 9 + length
            return "unknown"
    except (InputError, struct.error, IndexError, ValueError, UnicodeDecodeError, OSError):
        return "incomplete"


def _records_chain(data, summary_start: int) -> bool:
    """The data section's records follow each other whole up to the Data End record (headers only, no chunk
    decoded): no record was cut short by a failed write."""
    pos = len(MAGIC)
    while pos < summary_start:
        if pos + 9 > summary_start:
            return False
        op = data[pos]
        pos += 9 + int.from_bytes(data[pos + 1:pos + 9], "little")
        if op == _OP_DATA_END:
            return pos == summary_start
    return False


def chunk_index(data) -> list:
    """(chunk offset, chunk record length, start ns, end ns) of each Chunk Index record of an intact summary."""
    n = len(data)
    footer = n - len(MAGIC) - 29
    out = []
    try:
        if footer < len(MAGIC) or data[n - len(MAGIC):] != MAGIC or data[footer] != _OP_FOOTER:
            return []
        pos = struct.unpack_from("<Q", data, footer + 9)[0]
        while len(MAGIC) <= pos < footer:
            op = data[pos]
            length = int.from_bytes(data[pos + 1:pos + 9], "little")
            if op == _OP_CHUNK_INDEX:
                t0, t1, off, size = struct.unpack_from("<QQQQ", data, pos + 9)
                if len(MAGIC) <= off and off + size <= footer:
                    out.append((off, size, t0, t1))
            pos += 9 + length
    except (struct.error, IndexError):
        return []
    return sorted(out)


def message_counts(data) -> dict:
    """Channel -> message count from the Statistics record of a finished file's summary (else empty)."""
    n = len(data)
    footer = n - len(MAGIC) - 29
    try:
        if footer < len(MAGIC) or data[n - len(MAGIC):] != MAGIC or data[footer] != _OP_FOOTER:
            return {}
        start, end = struct.unpack_from("<Q", data, footer + 9)[0], footer
        pos = start
        while len(MAGIC) <= pos < end:
            op = data[pos]
            length = int.from_bytes(data[pos + 1:pos + 9], "little")
            if op == _OP_STATISTICS:
                p = pos + 9 + 8 + 2 + 4 * 4 + 16
                size = struct.unpack_from("<I", data, p)[0]
                pairs = [struct.unpack_from("<HQ", data, q) for q in range(p + 4, p + 4 + size, 10)]
                return {cid: min(count, n) for cid, count in pairs}
            pos += 9 + length
    except (struct.error, IndexError):
        pass
    return {}
