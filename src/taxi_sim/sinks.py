"""Sinks that consume a run as it goes: the MCAP file."""

from __future__ import annotations

import json
import time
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
    flush_seconds : float
        Wall time between flushes of the chunk in progress, so that a killed
        process loses at most about this much of the run.
    force : bool
        Replace an existing file even when the run fails.

    Notes
    -----
    The file is written as ``<path>.partial`` and renamed when the run ends
    (so an existing file is never half-overwritten).  A run that fails or is
    interrupted does not replace an existing file at ``path``: it goes to
    ``<stem>.failed.mcap`` / ``<stem>.interrupted.mcap`` beside it, unless
    ``force``.  After SIGKILL the completed chunks are in ``<path>.partial``,
    which :func:`taxi_sim.read_mcap` reads.
    """

    def __init__(self, path, flush_seconds: float = 1.0, force: bool = False):
        self.path = Path(path)
        self.flush_seconds = flush_seconds
        self.force = force
        self.writer = None
        self.final_path = None
        self._last_flush = 0.0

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
        now = time.monotonic()
        if now - self._last_flush > self.flush_seconds:  # close the chunk: a killed run loses at most this
            self.writer.flush()
            self._last_flush = now

    def finish(self, status, reason, extra):
        if self.writer is not None and not self.writer.finished:
            self.writer.path = str(self._destination(status))
            self.writer.finish(status, reason, extra)
            self.final_path = Path(self.writer.path)

    def abort(self, status, reason):
        """Finish the file when the run could not start (after an error in trim, say)."""
        self.finish(status, reason, None)

    def _destination(self, status) -> Path:
        """Where the finished file goes: over an existing file only when the run succeeded (or --force)."""
        if status == "ok" or self.force or not self.path.exists():
            return self.path
        return failed_path(self.path, status)


def failed_path(path: Path, status: str) -> Path:
    """``run.mcap`` -> ``run.failed.mcap`` (or ``.interrupted.mcap``), kept beside a good older file."""
    return path.with_name(f"{path.stem}.{status}{path.suffix or '.mcap'}")


def model_source(path) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError:
        return ""
