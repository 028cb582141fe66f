"""Shared helpers of the benchmark scripts (CPU time, medians, temporary inputs)."""

from __future__ import annotations

import statistics
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def cpu_median(fn, repeats):
    """Median CPU seconds of ``fn()`` over ``repeats`` calls, and the list."""
    runs = []
    for _ in range(repeats):
        c0 = time.process_time()
        fn()
        runs.append(time.process_time() - c0)
    return statistics.median(runs), runs


def write_scenario(folder: Path, name: str, runway: Path, speed="60 kn", start_x="30 m", duration="2 s",
                   rate="1000 Hz", aircraft=ROOT / "aircraft" / "transport-400k.yaml") -> Path:
    path = folder / f"{name}.yaml"
    path.write_text(f"aircraft: {aircraft}\nrunway: {runway}\nspeed: {speed}\nstart_x: {start_x}\n"
                    f"duration: {duration}\noutput: {{rate: {rate}}}\n", encoding="utf-8")
    return path
