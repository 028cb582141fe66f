"""MCAP output and input: the writer, the reader and the protobuf encoding.

* :mod:`.writer` — :class:`McapWriter`, a streaming sink of zstd chunks of
  fixed-layout protobuf messages packed with numpy;
* :mod:`.reader` — :func:`read_mcap`, a file (finished or not) -> :class:`McapRun`
  (a :class:`~taxi_sim.history.TimeHistory`);
* :mod:`.decode` — one channel's messages -> columns (fixed layout with numpy,
  other protobuf and JSON message by message);
* :mod:`.protobuf` — FileDescriptorSet schemas, fixed layouts, the wire format.

The format is described in docs/performance.md ("MCAP output").
"""

from .reader import McapRun, read_mcap
from .writer import FIELD_TYPES, RUN_STATUS, McapWriter

__all__ = ["FIELD_TYPES", "RUN_STATUS", "McapRun", "McapWriter", "read_mcap"]
