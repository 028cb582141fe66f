"""Sinks that consume a run as it goes: the MCAP file, written crash-safe and one run at a time.

How :class:`McapSink` writes ``run.mcap``:

1. :meth:`McapSink.claim` takes an exclusive lock on ``run.mcap.lock`` (``fcntl.flock``,
   non-blocking): a second run writing the same file stops at once with an
   :class:`~taxi_sim.errors.InputError` naming the first run's process (exit 2).
   Under the lock, the ``.partial`` files left by killed runs of that name are
   kept: renamed to ``run.recovered-<n>.mcap`` (never truncated), with a note.
2. The run is written to a unique ``run.mcap.<pid>.<random>.partial`` in the same
   folder, its chunks flushed every ``flush_seconds``, so a killed process loses
   at most that much (``taxi_sim.read_mcap`` reads an incomplete file).
   Before each batch the free space is checked: below :data:`MIN_FREE_BYTES` the
   run stops with an ``OSError`` (ENOSPC) before anything is cut short, and its
   file is finished as failed in the space kept by a 1-MiB reserve file.
3. When the run ends the file is finished (``run_status`` says how) and renamed:
   to ``run.mcap`` when it succeeded, when there was no file there, or with
   ``force``; else to ``run.failed.mcap`` / ``run.interrupted.mcap`` beside the
   good old one.  The lock file is removed.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import re
import time
from pathlib import Path

import numpy as np

from .. import interrupts
from ..errors import InputError
from .outpaths import NEW_FILE_FLAGS, input_named, replace_into_place, temporary_name

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX
    fcntl = None


#: Significant mantissa bits of the numbers in a time history (of 52): a relative rounding of at most
#: 2**-29 = 1.9e-9 (nine significant digits), 500 times finer than the solver's rtol 1e-6. The low bits,
#: only the integration's noise, become zeros, which compress: the 120-s, 1-kHz rough run's file is
#: 231 MB exact, 181 MB at 36 bits, 140 MB at 28 (benchmarks/long_run.py); --full-precision writes exact doubles.
TIME_HISTORY_BITS = 28


def rounded_outputs(outputs: dict, bits: int) -> dict:
    """topic -> field -> array with every float column rounded to ``bits`` significant bits (one numpy pass)."""
    from ..mcap_io.columns import round_significant

    where = [(topic, name) for topic, cols in outputs.items() for name, a in cols.items() if a.dtype == np.float64]
    if not where:
        return outputs
    block = round_significant(np.stack([outputs[t][f] for t, f in where]), bits)
    out = {topic: dict(cols) for topic, cols in outputs.items()}
    for (topic, name), row in zip(where, block):
        out[topic][name] = row
    return out


class McapSink:
    """Streams a run into an MCAP file (see the module docstring).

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
    full_precision : bool
        Write every double exactly; by default numbers are rounded to
        :data:`TIME_HISTORY_BITS` significant bits (a smaller file).

    Attributes
    ----------
    partial_path : Path or None
        The file being written (``<name>.<pid>.<random>.partial``).
    final_path : Path or None
        Where the finished file went.
    recovered : list of Path
        Partial files of killed runs kept by :meth:`claim`.
    """

    def __init__(self, path, flush_seconds: float = 1.0, force: bool = False, full_precision: bool = False):
        self.path = Path(path)
        self.significant_bits = None if full_precision else TIME_HISTORY_BITS
        self.flush_seconds = flush_seconds
        self.force = force
        self.writer = None
        self._channels = {}  # file channel -> the logical topics it holds
        self.final_path = None
        self.partial_path = None
        self.recovered = []
        self._lock_fd = None
        self._reserve = None
        self._last_room = -1.0
        self._last_flush = 0.0

    # -- one run per output file ---------------------------------------------
    @property
    def lock_path(self) -> Path:
        return self.path.with_name(self.path.name + ".lock")

    def claim(self) -> list:
        """Lock the output name for this run and keep the partials of killed runs; notes for the user.

        Raises
        ------
        InputError
            Another run holds the lock, the lock file cannot be made (a folder
            in its place, a read-only folder), or the disk has less than
            :data:`MIN_FREE_BYTES` free.
        """
        if self._lock_fd is not None:
            return []
        with interrupts.critical():  # a signal here is raised once the lock is taken and recorded
            return self._claim()

    def _claim(self) -> list:
        free = _free_bytes(self.path.parent if str(self.path.parent) else Path("."))
        if free is not None and free < MIN_FREE_BYTES:
            raise InputError(f"the disk holding it has {free / 1024:,.0f} kB free; a run needs at least "
                             f"{MIN_FREE_BYTES >> 20} MiB free to write and finish its file", file=str(self.path))
        self._lock_fd = _lock(self.lock_path, self.path)
        interrupts.on_leave(self, self._drop_lock)  # a process that must leave at once removes its lock
        notes = []
        for old in stale_reserves(self.path):  # space set aside by killed runs
            with contextlib.suppress(OSError):
                os.unlink(old)
        for old in stale_partials(self.path):
            kept = recovered_path(self.path)
            try:
                _rename_new(old, kept)
            except OSError:
                continue
            self.recovered.append(kept)
            notes.append(f"{old.name}, left by a run that was killed, was kept as {kept} (incomplete; "
                         "taxi-sim plot reads it)")
        return notes

    def release(self) -> None:
        """Remove the lock file and drop the lock (also when the run failed)."""
        with interrupts.critical():
            self._drop_lock()

    def _drop_lock(self) -> None:
        fd, self._lock_fd = self._lock_fd, None
        interrupts.on_leave(self, None)
        if fd is None:
            return
        with contextlib.suppress(OSError):
            if _same_inode(fd, self.lock_path):
                os.unlink(self.lock_path)
        with contextlib.suppress(OSError):
            os.close(fd)

    # -- the sink interface ----------------------------------------------------
    def start(self, model, trim, topics, metadata):
        with interrupts.critical():  # a signal is raised once the file has its header and inputs
            self._start(model, trim, topics, metadata)

    def _start(self, model, trim, topics, metadata):
        from ..mcap_io import McapWriter
        from ..mcap_io.groups import file_channels
        from .outputs import DESCRIPTIONS

        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.claim()
        self.partial_path = temporary_name(self.path)
        self._reserve = _reserve_space(self.partial_path.with_name(self.partial_path.name[:-len(".partial")]
                                                                   + ".reserve"))
        interrupts.file_started(self)  # only the main thread can finish it: the watchdog never leaves now
        self.writer = McapWriter(self.partial_path, profile="", atomic=False)
        self._channels = file_channels(topics)  # one channel per kind of component: /struts, /wheels
        for channel, members in self._channels.items():
            fields = topics[members[0]]
            described = {f: DESCRIPTIONS[f] for f in fields if f in DESCRIPTIONS}
            if members == [channel]:
                self.writer.add_topic(channel, fields, title=f"taxi-sim {channel}", descriptions=described)
            else:
                self.writer.add_group(channel, {m: topics[m] for m in members}, title=f"taxi-sim {channel}",
                                      descriptions=described)
        for name, data in metadata.items():
            if name == "scenario":  # how exactly the numbers are stored (52: exactly)
                data = {**data, "output_significant_bits": self.significant_bits or 52}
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
                from ..inputs.fileio import read_bytes

                self.writer.add_attachment(f"runway/{Path(csv).name}", read_bytes(csv, "runway CSV"), "text/csv")
            except (InputError, OSError):
                pass

    def _attach(self, name, text):
        if text:
            self.writer.add_attachment(name, text, "application/yaml")

    def write(self, times, outputs):
        with interrupts.critical():  # whole records only
            self._write(times, outputs)

    def _write(self, times, outputs):
        self._check_room()
        if self.significant_bits is not None:
            outputs = rounded_outputs(outputs, self.significant_bits)
        for channel, members in self._channels.items():
            if members == [channel]:
                self.writer.write_many(channel, times, outputs[channel])
            else:
                self.writer.write_group(channel, times, {m: outputs[m] for m in members})
        now = time.monotonic()
        if now - self._last_flush > self.flush_seconds:  # close the chunk: a killed run loses at most this
            self.writer.flush()
            self._last_flush = now

    def finish(self, status, reason, extra):
        with interrupts.critical():
            self._finish(status, reason, extra)

    def _finish(self, status, reason, extra):
        if self.writer is not None and not self.writer.finished:
            self._free_reserve()  # room for the footer on a full disk
            try:
                self.writer.finish(status, reason, extra)
            except OSError as exc:
                if self.writer.finished:
                    raise
                # the disk filled up: say so in the file if the footer fits now
                self.writer.finish("failed", f"{reason or status}; then: cannot write: {exc.strerror or exc}", extra)
            final = self._destination(status)
            replace_into_place(self.partial_path, final)
            self.final_path = final
            interrupts.file_started(self, False)
            self.release()

    def _check_room(self) -> None:
        """Stop the run cleanly before the disk fills: a record cut short would hide the file's end.

        Looked at most every 0.1 s of wall time (a run writes well under the
        8-MiB margin in that time).
        """
        now = time.monotonic()
        if now - self._last_room < 0.1:
            return
        self._last_room = now
        free = _free_bytes(self.partial_path.parent)
        if free is not None and free < MIN_FREE_BYTES:
            raise OSError(errno.ENOSPC, f"the disk is nearly full ({free / 1024:,.0f} kB free, below the "
                                        f"{MIN_FREE_BYTES >> 20} MiB taxi-sim keeps to finish the file)",
                          str(self.partial_path.parent))

    def _free_reserve(self) -> None:
        reserve, self._reserve = getattr(self, "_reserve", None), None
        if reserve is not None:
            with contextlib.suppress(OSError):
                os.unlink(reserve)

    def abort(self, status, reason):
        """Finish the file when the run stopped outside the integrator (an OS error, trim, a signal)."""
        self.finish(status, reason, None)

    def _destination(self, status) -> Path:
        """Where the finished file goes: over an existing file only when the run succeeded (or --force).

        Never over an input of the run (a link or a file put there while it
        ran): then beside it, as ``<name>.<status>.mcap`` (or the first free
        ``<name>.recovered-<n>.mcap``).
        """
        exists = self.path.exists() or self.path.is_symlink()
        if input_named(self.path) is None and not self.path.is_symlink() and (
                status == "ok" or self.force or not exists):
            return self.path
        aside = failed_path(self.path, status)
        if input_named(aside) is None and not aside.is_symlink():
            return aside
        return recovered_path(self.path)


#: Space set aside beside a run's file [bytes] and freed to finish it: a full disk still gets its footer.
RESERVE_BYTES = 1 << 20
#: Free space below which a run stops before writing more [bytes]: twice the largest chunk (4 MiB).
MIN_FREE_BYTES = 8 << 20


def _free_bytes(folder: Path):
    """Bytes free to this user on the disk holding ``folder``, or None when it cannot be told."""
    try:
        st = os.statvfs(folder)
    except (OSError, AttributeError):
        return None
    return st.f_bavail * st.f_frsize


def _reserve_space(path: Path):
    """A file of :data:`RESERVE_BYTES` (allocated, not sparse), or None when the disk has no room for it."""
    try:
        fd = os.open(path, NEW_FILE_FLAGS, 0o600)
    except OSError:
        return None
    try:
        if hasattr(os, "posix_fallocate"):
            os.posix_fallocate(fd, 0, RESERVE_BYTES)
        else:  # pragma: no cover
            os.write(fd, b"\0" * RESERVE_BYTES)
    except OSError:
        os.close(fd)
        with contextlib.suppress(OSError):
            os.unlink(path)
        return None
    os.close(fd)
    return path


def _lock(lock_path: Path, path: Path) -> int:
    """An exclusive, non-blocking lock on ``lock_path``; its descriptor.

    The lock file is made new (``O_EXCL | O_NOFOLLOW``) or, when a run left
    one, opened without following a link and taken only when it is a plain
    file of its own (one name, not an input of the run): a link planted there
    is refused, never followed, its target never created nor truncated.
    """
    while True:
        try:
            fd = _open_lock(lock_path, path)
        except IsADirectoryError:
            raise InputError(f"{lock_path.name} beside it is a folder, where taxi-sim keeps the lock of a run "
                             "writing this file; remove it or give another output name", file=str(path)) from None
        except OSError as exc:
            if exc.errno == errno.ELOOP or lock_path.is_symlink():
                raise InputError(f"{lock_path.name} beside it is a symbolic link, where taxi-sim keeps the lock of a "
                                 "run writing this file; taxi-sim never writes through a link: remove it or give "
                                 "another output name", file=str(path)) from None
            raise InputError(f"cannot create the lock file {lock_path.name} beside it: {exc.strerror or exc}",
                             file=str(path)) from None
        if fd is None:  # removed between the two opens: try again
            continue
        if fcntl is None:  # pragma: no cover
            return fd
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            owner = _read_owner(fd)
            os.close(fd)
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise InputError(f"another taxi-sim run{owner} is writing this file; wait for it to finish or give "
                                 "another --output", file=str(path)) from None
            raise InputError(f"cannot lock {lock_path.name}: {exc.strerror or exc}", file=str(path)) from None
        if not _same_inode(fd, lock_path):  # removed by the run that held it just before: take the new one
            os.close(fd)
            continue
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        return fd


def _open_lock(lock_path: Path, path: Path):
    """The lock file's descriptor: created new, or an existing plain file of its own (None: it went away)."""
    try:
        return os.open(lock_path, NEW_FILE_FLAGS & ~os.O_WRONLY | os.O_RDWR, 0o644)
    except FileExistsError:
        pass
    try:
        fd = os.open(lock_path, os.O_RDWR | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
                     | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        return None
    st = os.fstat(fd)
    import stat as _stat

    why = None
    if not _stat.S_ISREG(st.st_mode):
        why = "is not a plain file (a pipe, device or socket)"
    elif st.st_nlink != 1:
        why = f"is a hard link ({st.st_nlink} names share it), perhaps to another file"
    elif input_named(lock_path) is not None:
        why = f"is an input of this run ({input_named(lock_path)})"
    elif st.st_size > 64:
        why = f"holds {st.st_size} bytes, more than a lock's process number: it is not a taxi-sim lock"
    if why is not None:
        os.close(fd)
        raise InputError(f"{lock_path.name} beside it, where taxi-sim keeps the lock of a run writing this file, "
                         f"{why}; taxi-sim never writes to it: remove it or give another output name",
                         file=str(path))
    os.set_blocking(fd, True)
    return fd


def _same_inode(fd: int, path: Path) -> bool:
    try:
        a, b = os.fstat(fd), os.stat(path)
    except OSError:
        return False
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)


def _read_owner(fd: int) -> str:
    try:
        text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
    except OSError:
        return ""
    return f" (process {text})" if text.isdigit() else ""


def stale_partials(path: Path) -> list:
    """``.partial`` files of ``path`` on disk: ``<name>.partial`` (0.1) and ``<name>.<pid>.<random>.partial``."""
    pattern = re.compile(re.escape(path.name) + r"(?:\.\d+\.[0-9a-f]+)?\.partial$")
    try:
        names = os.listdir(path.parent if str(path.parent) else ".")
    except OSError:
        return []
    return sorted(path.with_name(n) for n in names if pattern.match(n) and _plain(path.with_name(n)))


def _plain(p: Path) -> bool:
    """A regular file of one name (not a link, not a hard link to another file)."""
    import stat as _stat

    try:
        st = os.lstat(p)
    except OSError:
        return False
    return _stat.S_ISREG(st.st_mode) and st.st_nlink == 1


def stale_reserves(path: Path) -> list:
    """``<name>.<pid>.<random>.reserve`` files of ``path`` (space set aside by runs that were killed)."""
    pattern = re.compile(re.escape(path.name) + r"\.\d+\.[0-9a-f]+\.reserve$")
    try:
        names = os.listdir(path.parent if str(path.parent) else ".")
    except OSError:
        return []
    return sorted(path.with_name(n) for n in names if pattern.match(n) and _plain(path.with_name(n)))


def _rename_new(old: Path, new: Path) -> None:
    """Rename ``old`` to ``new`` only when nothing has that name (a link there is never replaced nor followed)."""
    os.link(old, new, follow_symlinks=False)
    os.unlink(old)


def recovered_path(path: Path) -> Path:
    """``run.mcap`` -> the first free ``run.recovered-<n>.mcap``."""
    n = 1
    while True:
        p = path.with_name(f"{path.stem}.recovered-{n}{path.suffix or '.mcap'}")
        if not p.exists() and not p.is_symlink():
            return p
        n += 1


def failed_path(path: Path, status: str) -> Path:
    """``run.mcap`` -> ``run.failed.mcap`` (or ``.interrupted.mcap``), kept beside a good older file."""
    return path.with_name(f"{path.stem}.{status}{path.suffix or '.mcap'}")


def model_source(path) -> str:
    from ..inputs.fileio import read_text

    try:
        return read_text(path, "scenario file")
    except InputError:
        return ""
