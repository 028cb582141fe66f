"""How :func:`taxi_sim.cli.main` turns every error into an exit status and one line on stderr.

=====================================  ======  ==========================================
error                                  status  line
=====================================  ======  ==========================================
InputError (bad file, key, option)     2       ``taxi-sim: error: FILE:LINE: KEY: REASON``
SimulationError (a run that failed)    1       ``taxi-sim: run failed: ...``
OSError before the work started        2       ``taxi-sim: error: PATH: REASON``
OSError after the work started         1       ``taxi-sim: failed: PATH: REASON``
MemoryError                            2 / 1   ``... ran out of memory ...``
RecursionError                         2       ``... nested too deeply ...``
KeyboardInterrupt, SIGINT / SIGTERM    130/143 ``taxi-sim: interrupted by SIGINT``
BrokenPipeError (``| head``)           0       nothing (the reader has what it wanted)
anything else                          1       ``taxi-sim: internal error: ...`` (the
                                               traceback with TAXI_SIM_TRACEBACK=1)
=====================================  ======  ==========================================

A command marks the point where its work starts with :func:`started` (for
``run``: the model is built and the output file claimed), so that an
operating-system error is bad input before it and a failed run after it.
"""

from __future__ import annotations

import gc
import os
import signal
import sys

from .. import interrupts
from ..errors import InputError, SimulationError
from .common import RunInterrupted, exit_status, taken


def started(args) -> None:
    """From here on an operating-system error is a failed run (exit 1), not bad input.

    Prints the notes gathered while the options were read (bare numbers).
    """
    args._started = True
    release_collector()
    for line in getattr(args, "_notes", ()):
        print(line, file=sys.stderr)
    args._notes = []


#: True while :func:`hold_collector` keeps Python's cyclic garbage collector off.
_COLLECTOR_HELD = [False]


def hold_collector() -> None:
    """Turn the cyclic garbage collector off while the ``taxi-sim`` process starts.

    Importing numba and loading the compiled code make about 10^5 objects that live as long as
    the process; the collector would walk them again and again while they are made (about 0.05 s
    of the bench-mark's start-up). Only the console script calls this: a command ends with its
    process. Reference counting still frees everything that holds no cycle.
    """
    gc.disable()
    _COLLECTOR_HELD[0] = True


def release_collector() -> None:
    """The collector back on, past the objects made so far (``gc.freeze``), if :func:`hold_collector` held it.

    Called when a command's set-up is over (:func:`started`), or before any command that does
    not mark its start (see :func:`taxi_sim.cli.main`).
    """
    if _COLLECTOR_HELD[0]:
        _COLLECTOR_HELD[0] = False
        gc.freeze()
        gc.enable()


def _os_message(exc: OSError) -> str:
    what = exc.strerror or str(exc) or type(exc).__name__
    names = [n for n in (exc.filename, getattr(exc, "filename2", None)) if n]
    if names:
        return f"{os.fsdecode(names[0])}: {what}"
    return what


def _terminate(signum, frame):
    """SIGINT, SIGTERM, SIGHUP outside a run's own handling: an interrupt at once, held in a critical section."""
    taken(signum)
    if interrupts.may_leave_now():  # nothing to finish: leave before raising into code that may not take it
        interrupts.leave(signum)
    if interrupts.in_critical():
        def raise_it():
            raise RunInterrupted(signum)

        interrupts.hold(raise_it)
        return
    raise RunInterrupted(signum)


def run_guarded(func, args) -> int:
    """``func(args)``, every error class turned into an exit status and one stderr line.

    SIGINT, SIGTERM and SIGHUP outside a run's own handling (loading,
    building, writing a CSV) are an interrupt: exit 128 + N with one line,
    temporary files removed; a watchdog thread leaves for a signal the main
    thread cannot take within half a second (stuck in compiled code).
    """
    from ..results.outpaths import command_inputs
    from .common import STOP_SIGNALS, start_watchdog

    args._started = False
    args._notes = []
    old = {}
    for sig in STOP_SIGNALS:
        try:
            old[sig] = signal.signal(sig, _terminate)
        except ValueError:  # not the main thread
            pass
    dog = start_watchdog() if old else None
    try:
        with command_inputs():  # every file the command reads is an input no output may replace
            return _guarded(func, args)
    finally:
        if dog is not None:
            dog.close()
        for sig, handler in old.items():
            signal.signal(sig, handler)


def _guarded(func, args) -> int:
    try:
        return func(args)
    except InputError as exc:
        _say(f"taxi-sim: error: {exc}")
        return 2
    except SimulationError as exc:
        _say(f"taxi-sim: run failed: {exc}")
        return 1
    except KeyboardInterrupt as exc:
        _say(f"\ntaxi-sim: {getattr(exc, 'reason', 'interrupted')}")
        return exit_status(exc)
    except BrokenPipeError:
        _quiet_stdout()
        return 0
    except FileNotFoundError as exc:
        if _cwd_gone():
            _say("taxi-sim: error: the current folder no longer exists (deleted or moved); cd to a folder that "
                 "exists and run again")
            return 2
        return _os_error(exc, args)
    except OSError as exc:
        return _os_error(exc, args)
    except MemoryError:
        if args._started:
            _say("taxi-sim: failed: ran out of memory during the run; use a shorter duration, a lower output rate "
                 "or a coarser profile")
            return 1
        _say("taxi-sim: error: ran out of memory reading the input (a file or value far larger than a real one)")
        return 2
    except RecursionError:
        _say("taxi-sim: error: an input is nested too deeply to read (lists or mappings inside each other "
             "hundreds of levels deep)")
        return 2
    except Exception as exc:  # noqa: BLE001 - the last line of defence: one line, not a traceback
        if os.environ.get("TAXI_SIM_TRACEBACK"):
            raise
        _say(f"taxi-sim: internal error: {type(exc).__name__}: {_short(str(exc))} (a bug in taxi-sim: please "
             "report it with the command; TAXI_SIM_TRACEBACK=1 shows the traceback)")
        return 1


def _os_error(exc: OSError, args) -> int:
    if args._started:
        _say(f"taxi-sim: failed: {_os_message(exc)}")
        return 1
    _say(f"taxi-sim: error: {_os_message(exc)}")
    return 2


def _cwd_gone() -> bool:
    try:
        os.getcwd()
    except FileNotFoundError:
        return True
    return False


def _short(text: str, limit: int = 200) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit] + " ..."


def _say(line: str) -> None:
    try:
        print(line, file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass


def _quiet_stdout() -> None:
    """After a broken pipe: point stdout at /dev/null so Python's exit flush says nothing."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
