"""The body of a local sweep worker process (forked or spawned by :class:`.runners.LocalRunner`).

It ignores SIGINT (Ctrl-C reaches every process of the terminal's group; the
parent decides and stops the workers), warms up on the sweep's first case
when it was spawned (a forked worker is a copy of the warm parent),
says ``("ready",)``, then runs each ``(case, mcap_dir)`` it receives and sends
``("done", case.index, record)``, until it receives None or its pipe closes.
"""

from __future__ import annotations

import signal


def main(conn, first_case, others=()) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # a forked copy has the parent's handler
    for other in others:  # a forked copy holds the parent's ends of the other workers' pipes
        other.close()
    from .case import run_case, warm_up

    if first_case is not None:  # a spawned worker; a forked one is a copy of a warm process
        warm_up(first_case)
    conn.send(("ready",))
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        case, mcap_dir = msg
        conn.send(("done", case.index, run_case(case, mcap_dir)))
