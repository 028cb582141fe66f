"""Running a sweep's cases and keeping their records: this process with warm local workers, or Dask.

Local runs (:class:`LocalRunner`): this process runs cases from the start,
longest first; with ``workers`` = N > 1 it also has N - 1 worker processes,
each started once, which take cases one after the other for the rest of the
sweep (two in hand, so that none waits for this process):

* on Linux (one thread), with two cases or more, it loads what the cases
  need (:func:`.case.warm_up` on a case of each tire model: modules, input
  files, compiled code, the spring model's curve fit), then forks N - 1
  copies of itself before its first case: they are warm at once and take
  their first cases at once. A fork and its stop cost a few milliseconds
  (:data:`WORKER_FORK_S`), less than any case, so the pool is worth it whenever
  there is a second case;
* elsewhere (or with ``TAXI_SIM_SWEEP_START=spawn``) it spawns them at the
  start; each imports taxi-sim and warms up on the first case
  (:func:`.case.warm_up`) while this process runs cases, and after two cases
  of its own, if the cases left are worth less than a worker's start-up
  (:data:`WORKER_START_S`), the workers not yet ready are stopped.

Records (``cases/<id>.json``) are written atomically by this process as each
case finishes. ``check()`` (the command line's signal state) is called between
cases, inside this process's running case (through the run's progress
callback) and at least every :data:`POLL_S` while waiting: an interrupt stops
the workers at once, keeps every finished record and writes ``results.csv``
of the finished cases (see :func:`run_sweep`).
"""

from __future__ import annotations

import gc
import json
import multiprocessing
import os
import time
from collections import deque
from dataclasses import dataclass
from multiprocessing.connection import wait
from pathlib import Path

from .. import __version__
from ..errors import InputError
from .case import run_case, warm_up
from .results import write_results

#: Wall time [s] before a spawned worker's first case on the 2-core machine (interpreter, imports, compiled
#: code; docs/performance.md): workers are kept only while the cases left are worth more than this.
WORKER_START_S = 1.5
#: Wall time [s] to fork a warm worker (a copy of this process) and stop it, measured on the 2-core machine
#: (benchmarks/sweep_speedup.py prints it): well below one case, so a sweep of two cases or more forks.
WORKER_FORK_S = 0.01
#: Seconds between signal checks while this process waits for workers.
POLL_S = 0.25
#: Seconds a Dask scheduler has to answer.
CONNECT_TIMEOUT_S = 5


@dataclass
class SweepOutcome:
    """What :func:`run_sweep` did: the rows in case order and the counts."""

    rows: list
    ran: int
    skipped: int
    failed: int
    files: list
    interrupted: bool = False


def run_sweep(sweep, out_dir, *, workers: int | None = None, scheduler: str | None = None,
              keep_mcap: bool = False, progress=None, check=None) -> SweepOutcome:
    """Run a sweep's cases, skipping those already done; write the results.

    Parameters
    ----------
    sweep : Sweep
    out_dir : str or Path
        ``cases/<id>.json`` (one record per case, written atomically),
        ``results.csv``, ``results.parquet`` (with pyarrow), ``mcap/<id>.mcap``.
    workers : int, optional
        Local workers, this process included (default: the CPU count); 1 runs
        every case in this process.
    scheduler : str, optional
        A Dask scheduler address: run the cases on that cluster instead.
    keep_mcap : bool
        Keep each case's MCAP file.
    progress : callable, optional
        ``progress(event, **info)`` with event 'start' (total, skipped, todo,
        where) and 'case' (record, done, total, failed, left_s).
    check : callable, optional
        Raises KeyboardInterrupt to stop the sweep (signals).

    Returns
    -------
    SweepOutcome

    Raises
    ------
    KeyboardInterrupt
        From ``check``, after the workers are stopped and ``results.csv``
        holds the finished cases; its ``outcome`` attribute is the
        :class:`SweepOutcome` (``interrupted`` true).
    """
    runner = DaskRunner(scheduler) if scheduler else LocalRunner(workers)
    out = Path(out_dir).resolve()
    cases_dir = out / "cases"
    cases_dir.mkdir(parents=True, exist_ok=True)
    mcap_dir = str(out / "mcap") if keep_mcap else None
    rows, todo = {}, []
    for case in sweep.cases:
        rec = _read_record(cases_dir / f"{case.id}.json")
        ok = (isinstance(rec, dict) and rec.get("definition_sha256") == case.digest
              and isinstance(rec.get("row"), dict) and rec["row"].get("status") == "ok")
        if ok and (not keep_mcap or (out / "mcap" / f"{case.id}.mcap").exists()):
            rows[case.id] = rec["row"]
        else:
            todo.append(case)
    progress = progress or (lambda event, **info: None)
    check = check or (lambda: None)
    progress("start", total=len(sweep.cases), skipped=len(rows), todo=len(todo), where=runner.where)
    t0, done, failed, interrupted = time.perf_counter(), 0, 0, None
    try:
        for case, rec in runner.run(todo, mcap_dir, check):
            rec.update(id=case.id, index=case.index, definition_sha256=case.digest, definition=case.definition,
                       taxi_sim_version=__version__)
            _write_atomic(cases_dir / f"{case.id}.json", json.dumps(rec, indent=1, allow_nan=False,
                                                                     default=str))
            rows[case.id] = rec["row"]
            done += 1
            failed += rec["row"]["status"] != "ok"
            left = (time.perf_counter() - t0) / done * (len(todo) - done)
            progress("case", record=rec, done=done, total=len(todo), failed=failed, left_s=left)
            check()
    except KeyboardInterrupt as exc:
        interrupted = exc
        raise
    finally:
        runner.close(now=interrupted is not None)
        ordered = [rows[c.id] for c in sweep.cases if c.id in rows]
        fallback = ["case_id", "status", "error", *sweep.cases[0].inputs] if sweep.cases else ["case_id"]
        files = write_results(ordered, out, fallback)
        outcome = SweepOutcome(ordered, ran=done, skipped=len(sweep.cases) - len(todo),
                               failed=sum(r["status"] != "ok" for r in ordered), files=files,
                               interrupted=interrupted is not None)
        if interrupted is not None:
            interrupted.outcome = outcome
    return outcome


def _read_record(path: Path):
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _longest_first(cases):
    """The longest runs first, so that no long case is left running alone at the end."""
    return sorted(cases, key=lambda c: -c.scenario.duration * c.scenario.output_rate)


def _failed_record(case, reason: str) -> dict:
    from .case import _now

    row = {"case_id": case.id, "status": "failed", "error": reason, **case.inputs}
    return {"row": row, "worker": "", "started_utc": "", "finished_utc": _now()}


# ============================================================================ local
class _Worker:
    """A worker process and the cases it holds."""

    def __init__(self, ctx, first_case, others=()):
        from .worker import main

        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=main, args=(child, first_case, [w.conn for w in others]), daemon=True,
                                name="taxi-sim sweep worker")
        self.proc.start()
        child.close()
        self.ready = False
        self.held: dict[int, object] = {}


class LocalRunner:
    """This process and ``workers - 1`` warm worker processes (see the module docstring)."""

    #: Cases a worker holds (one running, one waiting).
    DEPTH = 2

    def __init__(self, workers):
        self.workers = workers or os.cpu_count() or 1
        if self.workers < 1:
            raise InputError("must be at least 1", key="--workers")
        self.where = "in this process" if self.workers == 1 else \
            f"in this process and {self.workers - 1} worker process{'es' if self.workers > 2 else ''}"
        self.pool: list[_Worker] = []

    def run(self, cases, mcap_dir, check):
        queue = deque(_longest_first(cases))
        self.mcap_dir = mcap_dir
        fork = _can_fork()
        if self.workers > 1 and len(queue) >= 2 and fork:
            # modules, input files and compiled code, for each tire model of the sweep (with the spring model's
            # curve fit): the copies of this process are warm at once
            for case in {c.scenario.tire_model: c for c in reversed(queue)}.values():
                warm_up(case)
                check()
            self._start("fork", None)
        elif self.workers > 1 and len(queue) >= 3:
            self._start("spawn", queue[0])
        mine = 0
        while queue or any(w.held for w in self.pool):
            yield from self._collect(queue, block=False, check=check)
            if queue:
                case = queue.popleft()
                t0 = time.perf_counter()
                rec = run_case(case, mcap_dir, progress=lambda t, d: check())
                mine += 1
                if mine == 2 and not fork:
                    self._worth_it(len(queue), time.perf_counter() - t0)
                yield case, rec
            else:
                yield from self._collect(queue, block=True, check=check)
            check()

    def _start(self, method: str, first_case) -> None:
        ctx = multiprocessing.get_context(method)
        if method == "fork":  # the collector then leaves the objects the copies share alone (no copy-on-write)
            gc.freeze()
        for _ in range(self.workers - 1):
            self.pool.append(_Worker(ctx, first_case, self.pool))
            # a forked copy can take cases at once (they wait in its pipe): it gets its first ones now,
            # not after this process's first case
            self.pool[-1].ready = method == "fork"

    def _worth_it(self, left: int, warm: float) -> None:
        """Stop the workers that are not ready yet if the cases left cost less than starting them."""
        if left * warm < WORKER_START_S:
            for w in [w for w in self.pool if not w.ready]:
                self._stop(w, now=True)
                self.pool.remove(w)

    def _feed(self, queue) -> None:
        for w in self.pool:
            while w.ready and queue and len(w.held) < self.DEPTH:
                case = queue.popleft()
                w.held[case.index] = case
                w.conn.send((case, self.mcap_dir))

    def _collect(self, queue, block: bool, check):
        """Records the workers have finished; with ``block``, wait (checking signals) for at least one."""
        while True:
            self._feed(queue)
            conns = [w.conn for w in self.pool]
            ready = wait(conns, timeout=POLL_S if block else 0) if conns else []
            got = False
            for w in [w for w in self.pool if w.conn in ready]:
                try:
                    msg = w.conn.recv()
                except (EOFError, OSError):  # the worker died: its running case failed, the next goes back
                    self.pool.remove(w)
                    w.proc.join(timeout=2.0)
                    held = list(w.held.values())
                    queue.extendleft(reversed(held[1:]))
                    if held:
                        got = True
                        yield held[0], _failed_record(held[0], "worker failed: its process ended (exit code "
                                                               f"{w.proc.exitcode}) while running this case")
                    continue
                if msg[0] == "ready":
                    w.ready = True
                elif msg[0] == "done":
                    case = w.held.pop(msg[1])
                    got = True
                    yield case, msg[2]
            self._feed(queue)
            if not block or got or not any(w.held for w in self.pool):
                return
            check()

    @staticmethod
    def _stop(w: _Worker, now: bool) -> None:
        try:
            if not now:
                w.conn.send(None)
        except OSError:
            pass
        w.proc.join(timeout=0 if now else 2.0)
        if w.proc.is_alive():
            w.proc.terminate()
            w.proc.join(timeout=2.0)
        if w.proc.is_alive():
            w.proc.kill()
            w.proc.join()
        w.conn.close()

    def close(self, now: bool = False) -> None:
        """Stop every worker (at once when ``now``: an interrupt), leaving no process behind."""
        for w in self.pool:
            self._stop(w, now)
        self.pool = []


def _can_fork() -> bool:
    """Fork warm copies of this process (Linux, one thread) rather than spawn fresh interpreters."""
    import sys
    import threading

    return (sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()
            and threading.active_count() == 1 and os.environ.get("TAXI_SIM_SWEEP_START", "") != "spawn")


# ============================================================================ Dask
class DaskRunner:
    """Cases on a Dask cluster (``dask.distributed.Client(address)``)."""

    def __init__(self, address):
        try:
            from dask.distributed import Client
        except ImportError:
            raise InputError("needs dask.distributed, which is not installed: pip install 'taxi-sim[dask]'",
                             key="--scheduler") from None
        try:
            self.client = Client(address, timeout=CONNECT_TIMEOUT_S)
        except Exception as exc:  # noqa: BLE001 - OSError, TimeoutError, ValueError for a bad address
            raise InputError(f"cannot reach the Dask scheduler at {address!r} within {CONNECT_TIMEOUT_S} s "
                             f"({type(exc).__name__}: {exc})".replace("\n", " "), key="--scheduler") from None
        n = len(self.client.scheduler_info().get("workers", {}))
        self.where = f"on the Dask cluster at {address} ({n} workers)"

    def run(self, cases, mcap_dir, check):
        from dask.distributed import as_completed

        futures = {self.client.submit(run_case, c, mcap_dir, pure=False): c for c in _longest_first(cases)}
        self.futures = futures
        for f in as_completed(futures):
            case = futures[f]
            try:
                rec = f.result()
            except Exception as exc:  # noqa: BLE001 - a dead worker process, a lost connection
                rec = _failed_record(case, f"worker failed: {type(exc).__name__}: {exc}")
            yield case, rec
            check()

    def close(self, now: bool = False) -> None:
        if now:
            for f in getattr(self, "futures", {}):
                f.cancel()
        self.client.close()
