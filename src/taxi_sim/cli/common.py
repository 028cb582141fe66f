"""Pieces shared by the command modules: the parser class, quantities, progress, signals, CSV output."""

from __future__ import annotations

import argparse
import contextlib
import re
import signal
import sys
import threading
import time

from ..errors import InputError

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


#: Kinds whose bare numbers are noted on stderr: the SI unit is one of several a person may mean.
_NOTE_BARE = {"length": "metres", "force": "newtons", "pressure": "pascals", "speed": "m/s", "mass": "kilograms"}


def quantity(text, kind, option, notes=None):
    """An option's value in SI; a bare number of an ambiguous kind is noted.

    Parameters
    ----------
    text : str
        The value as typed (``'-40 in'``, ``'-40in'``, ``'2'``).
    kind : str
        Unit kind (:data:`taxi_sim.units.SI_UNITS`).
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
    from ..units import SI_UNITS, to_si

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
        stream.write("  compiling the simulation code with numba: the first run after installing takes about "
                     "10 s, later runs start at once\n")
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


class Signals:
    """SIGINT and SIGTERM during a run, taken at a safe point.

    The first signal is recorded and raised as :class:`RunInterrupted` by
    :meth:`check`, which the run's progress callback calls (at least every
    0.25 s of wall time while the integrator runs; never inside the writing of
    a file); a second signal raises at once.
    """

    def __init__(self):
        self.signum = None

    def handler(self, signum, frame):
        if self.signum is not None:
            raise RunInterrupted(signum)
        self.signum = signum

    def check(self):
        if self.signum is not None:
            raise RunInterrupted(self.signum)


@contextlib.contextmanager
def signals_as_interrupts():
    """Record SIGINT and SIGTERM while a run goes; yields the :class:`Signals` to check."""
    state = Signals()
    old = {}
    for sig in (signal.SIGINT, signal.SIGTERM):
        try:
            old[sig] = signal.signal(sig, state.handler)
        except ValueError:  # not the main thread
            pass
    try:
        yield state
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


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
    from ..outpaths import write_atomically

    with write_atomically(path) as f:
        np.savetxt(f, data, delimiter=",", header=header, comments="", fmt="%.10g")


def positive(value, option):
    """``value`` when it is > 0, else an InputError naming ``option``."""
    if not value > 0:
        raise InputError("must be greater than zero", key=option)
    return value
