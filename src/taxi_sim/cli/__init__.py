"""The ``taxi-sim`` command line: the parser, :func:`main` and the list of command modules.

Each command group is one module of this package with ``register(sub)``, which
adds its sub-parsers (each with ``set_defaults(func=...)``):

- :mod:`.run` — ``run`` (a scenario to MCAP);
- :mod:`.tire` — ``excursion`` and ``load-deflection`` (one tire, no aircraft);
- :mod:`.check` — ``check`` (input files, start conditions);
- :mod:`.plot` — ``plot`` (time histories from MCAP);
- :mod:`.sweep` — ``sweep`` and ``plot-sweep``;
- :mod:`.benchmark` — ``benchmark`` (the paper's bench-mark);
- :mod:`.modes` — ``modes`` (elastic modes of an aircraft);
- :mod:`.drop_test` — ``drop-test`` (one strut dropped, NACA Report 1154);
- :mod:`.profile` — ``profile`` (IRI and straightedge of a runway's tracks);
- :mod:`.aircraft` — ``aircraft new`` (an aircraft file from its planning data).

A new command is a new module here and one name in :data:`COMMANDS`.
:func:`main` turns every error class into an exit status and one line on
stderr (see :mod:`.errors`): never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings

from .. import __version__
from .common import Parser
from .errors import hold_collector, release_collector, run_guarded

#: Commands that turn the garbage collector back on themselves when their set-up is over (``started``),
#: or end soon enough to keep it off (``check``); every other command gets it back before it starts.
COLLECTOR_HELD_BY = frozenset({"run", "check"})

#: The command modules, in the order of ``taxi-sim --help``.
COMMANDS = ("run", "tire", "check", "plot", "sweep", "benchmark", "modes", "drop_test", "profile", "aircraft")

DESCRIPTION = """\
taxi-sim: aircraft taxi time-history simulation over runway roughness, with the
pneumatic (enveloping) tire model and the point-contact spring model.

Quantities on the command line may carry units ('27.5 in', '60 kn', '2 ft',
'-40in'); a bare number is SI (m, N, Pa, m/s, s) and a bare length says so on
stderr.  Exit status: 0 success, 1 a run that failed (its MCAP file is still
finished and says why), 2 bad input, 130 interrupted (SIGINT), 143 (SIGTERM), 129 (SIGHUP)."""


def build_parser() -> argparse.ArgumentParser:
    """The ``taxi-sim`` parser with every command module's sub-commands."""
    p = Parser(prog="taxi-sim", description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"taxi-sim {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return p


def main(argv=None) -> int:
    """Run ``taxi-sim argv``; the exit status (0 ok, 1 failed run, 2 bad input, 128+N signal).

    While it runs, a signal that finds no file being written leaves the process at once
    (:data:`taxi_sim.interrupts.LEAVE_AT_ONCE`): the command is the process.
    """
    from .. import interrupts

    before = interrupts.LEAVE_AT_ONCE[0]
    interrupts.LEAVE_AT_ONCE[0] = True
    try:
        return _main(argv)
    except KeyboardInterrupt:  # Ctrl-C while the modules load, before a command's own handling
        print("\ntaxi-sim: interrupted", file=sys.stderr)
        return 130
    finally:
        interrupts.LEAVE_AT_ONCE[0] = before


#: True in the ``taxi-sim`` process itself (:func:`console`), which ends with its command: a command may
#: then choose for the whole process (``check`` keeps the kernels plain Python, see taxi_sim.kernels).
CONSOLE = False


def console() -> None:
    """The ``taxi-sim`` console script (and ``python -m taxi_sim.cli``): :func:`main`, then exit.

    Every file a command writes is finished and closed when it returns; with no other thread and no
    child process left, the process flushes its standard streams and leaves with ``os._exit``, which
    skips the interpreter's teardown of the loaded modules (about 0.15 s once the compiled code is
    loaded: the user waits for the whole command).
    """
    global CONSOLE
    CONSOLE = True
    hold_collector()
    try:
        code = main()
    except SystemExit as exc:
        if exc.code is None or isinstance(exc.code, int):
            code = exc.code or 0
        else:
            print(exc.code, file=sys.stderr)
            code = 1
    import threading

    mp = sys.modules.get("multiprocessing")
    if threading.active_count() == 1 and (mp is None or not mp.active_children()):
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):  # a closed pipe (| head): nothing more can reach it
                pass
        os._exit(code)
    sys.exit(code)


def _main(argv) -> int:
    argv = [str(a) for a in (sys.argv[1:] if argv is None else argv)]
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    with warnings.catch_warnings():
        warnings.showwarning = _one_line_warning  # e.g. a runway profile that looks high-pass filtered
        return run_guarded(_within_memory(args.func), args)


def _within_memory(func):
    """``func`` after the address-space limit is checked (an InputError, exit 2, when it is too low)."""
    from .common import check_memory_limit

    def checked(args):
        if args.command not in COLLECTOR_HELD_BY:
            release_collector()
        check_memory_limit()
        return func(args)

    return checked


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    print(f"taxi-sim: warning: {message}", file=file or sys.stderr)


if __name__ == "__main__":  # pragma: no cover
    console()
