"""MCAP output and input: the writer, the reader and the protobuf encoding.

* :mod:`.writer` — :class:`McapWriter`, a streaming sink of zstd chunks of
  fixed-layout protobuf messages packed with numpy (:mod:`.chunks` builds the
  chunks and the summary, :mod:`.columns` checks what it is given);
* :mod:`.reader` — :func:`read_mcap`, a file (finished or not) -> :class:`McapRun`
  (a :class:`~taxi_sim.results.history.TimeHistory`);
* :mod:`.decode` — one channel's messages -> columns (fixed layout with numpy,
  other protobuf and JSON message by message);
* :mod:`.protobuf` — FileDescriptorSet schemas, fixed layouts, the wire format;
* :mod:`.groups` — one channel per kind of component (``/struts`` holds every
  ``/strut/<name>``), written and split back into the topics.

The reader is imported only when used (a run needs the writer alone). The
format and its figures are in docs/performance.md ("MCAP output").
"""

from .writer import FIELD_TYPES, RUN_STATUS, McapWriter

__all__ = ["FIELD_TYPES", "RUN_STATUS", "McapRun", "McapWriter", "read_mcap"]


def __getattr__(name):
    if name in ("McapRun", "read_mcap"):
        from . import reader

        return getattr(reader, name)
    raise AttributeError(name)
