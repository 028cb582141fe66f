"""Pieces shared by the command modules: the parser class, quantities, progress, signals, CSV output."""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import signal
import sys
import threading
import time

from .. import interrupts
from ..errors import InputError

# The numeric libraries' own threads: none. The command's linear algebra is on matrices of a few dozen rows
# (trim, modes), where threads gain nothing; OpenBLAS starts one per core at numpy's import, each reserving its
# buffers, and under a low memory limit (ulimit -v) that start-up hangs. Set before numpy is imported (the
# command line imports it only after this module); a value the user set wins.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

#: A negative number as a person types it on the command line: ``-40``, ``-40in``, ``-.5m``, ``-1e-3``.
NEGATIVE_QUANTITY = re.compile(r"^-(?:\d|\.\d)")


class Parser(argparse.ArgumentParser):
    """argparse, except that a word like ``-40in`` is a value, not an unknown option.

    argparse takes ``-40`` for a value but ``-40in`` for an option (its
    negative-number pattern is digits only); no taxi-sim option starts with a
    digit, so every ``-<digit>...`` word is a value.  Sub-parsers are of this
    class too (``add_subparsers`` uses the parent's class).
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_QUANTITY


#: Least address space [bytes] a command needs: numba's compiler (LLVM) and the numeric libraries map up to 770 MB
#: before a run starts (VmPeak 766 MB for a first run compiling, 647 MB for a cached one, the 2-s bench-mark).
#: Below it the libraries fail in ways that are not errors (OpenBLAS retries its buffer forever; LLVM aborts).
MIN_ADDRESS_SPACE = 1 << 30


def check_memory_limit() -> None:
    """InputError (one line, exit 2) when the address-space limit (``ulimit -v``) is below what a command needs.

    Looked at before anything heavy is imported, so that a low limit is said, never a hang or an abort.
    """
    try:
        import resource
    except ImportError:  # pragma: no cover - not POSIX
        return
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft != resource.RLIM_INFINITY and soft < MIN_ADDRESS_SPACE:
        raise InputError(f"the address-space limit (ulimit -v) is {soft / 2**20:,.0f} MB, below the "
                         f"{MIN_ADDRESS_SPACE >> 20:,} MB taxi-sim needs (numba's compiler and the numeric libraries "
                         "map up to 770 MB before a run starts); accepted: a limit of at least "
                         f"{MIN_ADDRESS_SPACE >> 10:,} kB (ulimit -v {MIN_ADDRESS_SPACE >> 10}), or none")


#: Kinds whose bare numbers are noted on stderr: the SI unit is one of several a person may mean.
_NOTE_BARE = {"length": "metres", "force": "newtons", "pressure": "pascals", "speed": "m/s", "mass": "kilograms"}


def quantity(text, kind, option, notes=None):
    """An option's value in SI; a bare number of an ambiguous kind is noted.

    Parameters
    ----------
    text : str
        The value as typed (``'-40 in'``, ``'-40in'``, ``'2'``).
    kind : str
        Unit kind (:data:`taxi_sim.inputs.units.SI_UNITS`).
    option : str
        The option's name, for messages.
    notes : list, optional
        Where the note on a bare number goes (printed by
        :func:`taxi_sim.cli.errors.started` once every option is good, so an
        error stays one line); default: printed on stderr at once.  A bare
        length, force, pressure, speed or mass is taken in SI and said so
        (``--from -40 taken as -40 m (metres); give a unit to mean another,
        e.g. '-40 in'``); a bare time (s) or frequency (Hz) is not ambiguous
        and passes silently.
    """
    from ..inputs.units import SI_UNITS, to_si

    value = to_si(text, kind, key=option)
    if kind in _NOTE_BARE and _is_bare(text):
        bare = str(text).strip()
        line = f"taxi-sim: note: {option} {bare} taken as {value:g} {SI_UNITS[kind]} ({_NOTE_BARE[kind]})"
        if kind == "length":
            line += f"; give a unit to mean another, e.g. '{bare} in'"
        if notes is None:
            print(line, file=sys.stderr)
        else:
            notes.append(line)
    return value


def _is_bare(text) -> bool:
    try:
        float(str(text))
    except ValueError:
        return False
    return True


def slow_start_notice(stream, after: float = 1.5):
    """Say what is happening if the run has not started after ``after`` seconds (compiling, once)."""

    def say():
        stream.write("  compiling the simulation code with numba (up to two minutes, once; an install with a C "
                     "compiler does it ahead of time), later runs start at once\n")
        stream.flush()

    timer = threading.Timer(after, say)
    timer.daemon = True
    timer.start()
    return timer


#: Seconds between progress lines when stderr is not a terminal (a pipe, a log file).
PIPED_PROGRESS_SECONDS = 2.0


def progress_printer(stream, every: float = PIPED_PROGRESS_SECONDS):
    """``show(t, duration)``: a progress line on ``stream``.

    On a terminal an updating line (at most five updates a second); otherwise
    (piped, a log) one line every ``every`` seconds of wall time, so a long run
    says where it is.
    """
    tty = stream.isatty()
    start = time.perf_counter()
    last = [start if not tty else 0.0]

    def show(t, duration):
        now = time.perf_counter()
        gap = 0.2 if tty else every
        if now - last[0] < gap and (t < duration or not tty):
            return
        last[0] = now
        share = 100 * t / duration if duration > 0 else 100.0
        if tty:
            stream.write(f"\r  simulating: t = {t:7.3f} / {duration:.3f} s ({share:5.1f} %)")
            if t >= duration:
                stream.write("\r" + " " * 60 + "\r")
        else:
            stream.write(f"taxi-sim: simulating: t = {t:.3f} / {duration:.3f} s ({share:.1f} %), "
                         f"{now - start:.0f} s of wall time\n")
        stream.flush()

    return show


class RunInterrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM during a run: the run stops and its files are finished."""

    def __init__(self, signum):
        self.signum = signum
        self.reason = f"interrupted by {signal.Signals(signum).name}"
        super().__init__(self.reason)


def exit_status(exc: BaseException) -> int:
    """128 + the signal number of an interrupt (130 for SIGINT, 143 for SIGTERM)."""
    return 128 + int(getattr(exc, "signum", signal.SIGINT))


#: The signals that stop a command (SIGHUP: the terminal or the container went away), handled alike.
STOP_SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))


class Signals:
    """SIGINT, SIGTERM and SIGHUP during a run, taken at a safe point.

    By default the first signal is recorded and raised as
    :class:`RunInterrupted` by :meth:`check`, which the caller's progress
    callback calls (at least every 0.25 s of wall time while the integrator
    runs; never inside the writing of a file); a second signal raises at once
    (outside a critical section).

    With ``immediate`` (``taxi-sim run``), the first signal acts where it
    lands: with the run's file being written, it raises at once unless the
    main thread is inside a critical section (:func:`taxi_sim.interrupts.critical`:
    a batch being written, the file being finished), where it is held and
    raised when the section ends; with no file open yet (loading, compiling,
    trimming), the ``taxi-sim`` process leaves at once
    (:func:`taxi_sim.interrupts.leave`: the lock removed). Later signals are
    noted only: the run is already stopping, and its file must be finished.
    """

    def __init__(self, immediate: bool = False):
        self.signum = None
        self.raised = False
        self.immediate = immediate

    def handler(self, signum, frame):
        taken(signum)
        first = self.signum is None
        if first:
            self.signum = signum
        if not self.immediate:
            if not first and not interrupts.in_critical():
                raise RunInterrupted(signum)
            return
        if not first:
            return
        if interrupts.may_leave_now():
            interrupts.leave(signum)
        if interrupts.in_critical():
            interrupts.hold(self.check)
            return
        self.check()

    def check(self):
        if self.signum is not None and not self.raised:
            self.raised = True
            raise RunInterrupted(self.signum)


@contextlib.contextmanager
def signals_as_interrupts(immediate: bool = False):
    """Take SIGINT, SIGTERM and SIGHUP while a run goes; yields the :class:`Signals` (see there for ``immediate``)."""
    state = Signals(immediate)
    old = {}
    for sig in STOP_SIGNALS:
        try:
            old[sig] = signal.signal(sig, state.handler)
        except ValueError:  # not the main thread
            pass
    try:
        yield state
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


# ---------------------------------------------------------------------------- the watchdog
#: Seconds the main thread has to take a signal before the watchdog leaves for it (stuck in compiled code).
WATCHDOG_GRACE_S = 0.5
_taken = [0]


def taken(signum) -> None:
    """A Python-level handler has run for a signal (the watchdog need not act)."""
    _taken[0] += 1


class Watchdog:
    """Leaves the process on a signal the main thread cannot take (stuck in compiled code: numba compiling).

    The operating system writes each signal's number to a pipe at once
    (``signal.set_wakeup_fd``), whatever the main thread is doing; this
    thread reads it and, when no Python handler has run within
    :data:`WATCHDOG_GRACE_S`, and no file is being written (which only the
    main thread can finish), runs the registered clean-up actions
    (:func:`taxi_sim.interrupts.on_leave`: the lock file), says so in one line
    and leaves with ``128 + signal``.
    """

    def __init__(self):
        self._base = _taken[0]
        self._r, self._w = os.pipe()
        os.set_blocking(self._w, False)
        self._old = signal.set_wakeup_fd(self._w, warn_on_full_buffer=False)
        self._thread = threading.Thread(target=self._watch, name="taxi-sim signal watchdog", daemon=True)
        self._thread.start()
        _WATCHDOGS.append(self)

    def _watch(self):
        seen = 0
        while True:
            data = os.read(self._r, 1)
            if not data or data == b"\0":
                return
            seen += 1
            signum = data[0]
            deadline = time.monotonic() + WATCHDOG_GRACE_S
            while _taken[0] < seen + self._base and time.monotonic() < deadline:
                time.sleep(0.01)
            if _taken[0] >= seen + self._base or interrupts.writing():
                continue
            interrupts.leave(signum, " (in compiled code)")

    def close(self):
        """Stop watching (the thread ends; the previous wake-up descriptor is restored)."""
        with contextlib.suppress(ValueError):
            _WATCHDOGS.remove(self)
        with contextlib.suppress(ValueError, OSError):
            signal.set_wakeup_fd(self._old)
        with contextlib.suppress(OSError):
            os.write(self._w, b"\0")
        self._thread.join(timeout=1.0)
        for fd in (self._r, self._w):
            with contextlib.suppress(OSError):
                os.close(fd)


_WATCHDOGS: list = []


def _forget_in_child() -> None:
    """A forked child (a sweep worker) neither wakes its parent's watchdog nor keeps its pipe."""
    try:
        signal.set_wakeup_fd(-1)
    except (ValueError, OSError):  # forked from another thread: the pipe stays open, so no fd number is reused
        return
    for dog in _WATCHDOGS:
        for fd in (dog._r, dog._w):
            with contextlib.suppress(OSError):
                os.close(fd)
    _WATCHDOGS.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_in_child)


def start_watchdog():
    """A :class:`Watchdog` (None outside the main thread, where signals cannot be taken)."""
    if threading.current_thread() is not threading.main_thread():
        return None
    try:
        dog = Watchdog()
    except (ValueError, OSError):
        return None
    return dog


def say_to(csv_path):
    """Print for people: to stderr when the CSV goes to stdout."""
    stream = sys.stderr if csv_path == "-" else sys.stdout
    return lambda text: print(text, file=stream)


def write_csv(path, header, cols):
    """Columns to a CSV file (or stdout for ``'-'``), SI, 10 significant digits."""
    import numpy as np

    data = np.column_stack(cols)
    if path == "-":
        np.savetxt(sys.stdout, data, delimiter=",", header=header, comments="", fmt="%.10g")
        return
    from ..results.outpaths import write_atomically

    with write_atomically(path) as f:
        np.savetxt(f, data, delimiter=",", header=header, comments="", fmt="%.10g")


def positive(value, option):
    """``value`` when it is > 0, else an InputError naming ``option``."""
    if not value > 0:
        raise InputError("must be greater than zero", key=option)
    return value
