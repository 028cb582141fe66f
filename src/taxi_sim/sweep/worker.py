"""The body of a local sweep worker process (started with ``spawn`` by :class:`.runners.LocalRunner`).

It ignores SIGINT (Ctrl-C reaches every process of the terminal's group; the
parent decides and stops the workers), warms up on the sweep's first case,
says ``("ready",)``, then runs each ``(case, mcap_dir)`` it receives and sends
``("done", case.index, record)``, until it receives None or its pipe closes.
"""

from __future__ import annotations

import signal


def main(conn, first_case) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from .case import run_case, warm_up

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
