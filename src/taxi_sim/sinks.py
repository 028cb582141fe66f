"""Sinks that consume a run as it goes: the MCAP file."""

from __future__ import annotations

import json
from pathlib import Path

from .mcap_io import McapWriter
from .outputs import DESCRIPTIONS


class McapSink:
    """Streams a run into an MCAP file (see :mod:`taxi_sim.mcap_io`).

    Metadata records: ``program``, ``scenario``, ``aircraft``, ``runway``,
    ``trim``; at the end ``run_status`` with the solver statistics and peaks.
    Attachments: the scenario, aircraft, tire and runway files as given.

    Parameters
    ----------
    path : str or Path
    flush_every : int
        Batches between flushes of the chunk in progress, so a killed process
        loses little.
    """

    def __init__(self, path, flush_every: int = 50):
        self.path = Path(path)
        self.flush_every = flush_every
        self.writer = None
        self._batches = 0

    def start(self, model, trim, topics, metadata):
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.writer = McapWriter(self.path, profile="")
        for topic, fields in topics.items():
            self.writer.add_topic(topic, fields, title=f"taxi-sim {topic}",
                                  descriptions={f: DESCRIPTIONS[f] for f in fields if f in DESCRIPTIONS})
        for name, data in metadata.items():
            self.writer.add_metadata(name, {k: v if isinstance(v, str) else json.dumps(v) for k, v in data.items()})
        sc = metadata["scenario"]
        ac = model.aircraft
        if sc.get("path"):
            self._attach(f"scenario/{Path(sc['path']).name}", model_source(sc["path"]))
        self._attach(f"aircraft/{Path(ac.path).name if ac.path else 'aircraft.yaml'}", ac.source)
        for tire in {w.tire.path: w.tire for w in ac.wheels}.values():
            self._attach(f"tires/{Path(tire.path).name if tire.path else tire.name}", tire.source)
        rw = model.runway
        self._attach(f"runway/{Path(str(rw.path)).name if rw.path else rw.name}", rw.source)
        for csv in getattr(rw, "csv_paths", ()):
            try:
                self.writer.add_attachment(f"runway/{Path(csv).name}", Path(csv).read_bytes(), "text/csv")
            except OSError:
                pass

    def _attach(self, name, text):
        if text:
            self.writer.add_attachment(name, text, "application/yaml")

    def write(self, times, outputs):
        for topic, columns in outputs.items():
            self.writer.write_many(topic, times, columns)
        self._batches += 1
        if self._batches % self.flush_every == 0:
            self.writer.flush()

    def finish(self, status, reason, extra):
        if self.writer is not None:
            self.writer.finish(status, reason, extra)

    def abort(self, status, reason):
        """Finish the file when the run could not start (after an error in trim, say)."""
        if self.writer is not None and not self.writer.finished:
            self.writer.finish(status, reason)


def model_source(path) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError:
        return ""
