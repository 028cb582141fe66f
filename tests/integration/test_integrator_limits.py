"""The integrator stops itself when the step size collapses; any exception finishes the sinks (issue 14)."""

import time
from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, simulate
from taxi_sim.errors import SimulationError

DATA = Path(__file__).resolve().parents[1] / "data"


def _stiff_scenario(tmp_path):
    """orifice_area in mm^2 where in^2 was meant (a unit slip): a strut damper 10^12 times too stiff."""
    text = (DATA / "tricycle.yaml").read_text().replace("orifice_area: 0.5 in^2", "orifice_area: 1.0e-9 in^2", 1)
    (tmp_path / "stiff.yaml").write_text(text)
    (tmp_path / "tire-c130.yaml").write_text((DATA / "tire-c130.yaml").read_text())
    sc = (DATA / "scenario-bump.yaml").read_text().replace("tricycle.yaml", str(tmp_path / "stiff.yaml")).replace(
        "../../runways/", str(DATA.parents[1] / "runways") + "/")
    (tmp_path / "sc.yaml").write_text(sc)
    return load_scenario(tmp_path / "sc.yaml")


class Recorder:
    def __init__(self):
        self.finished = None

    def start(self, model, trim, topics, metadata):
        pass

    def write(self, times, outputs):
        pass

    def finish(self, status, reason, extra):
        self.finished = (status, reason, extra)


def test_a_collapsing_step_size_stops_the_run_with_a_reason(tmp_path):
    sc = _stiff_scenario(tmp_path)
    sink = Recorder()
    w0 = time.perf_counter()
    r = simulate(sc, sinks=[sink], keep=False)
    assert r.status == "failed"
    assert "step size" in r.reason
    assert sink.finished[0] == "failed"
    assert time.perf_counter() - w0 < 120  # it stops itself; no hang


def test_progress_keeps_coming_while_steps_are_tiny(tmp_path):
    """Progress is called between bounded chunks of steps even when no sample is written."""
    sc = _stiff_scenario(tmp_path).with_(output_rate=2.0)
    stamps = [time.perf_counter()]
    calls = []
    simulate(sc, keep=False, progress=lambda t, d: calls.append(time.perf_counter()))
    stamps += calls + [time.perf_counter()]
    gaps = np.diff(stamps)  # from the call to the end of the run: never a second without progress
    assert len(calls) >= 1 and gaps.max() < 1.0


def test_an_interrupt_in_progress_stops_the_run_with_finished_sinks(tmp_path):
    sc = _stiff_scenario(tmp_path)
    sink = Recorder()

    def stop(t, d):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        simulate(sc, sinks=[sink], progress=stop)
    assert sink.finished[0] == "interrupted"


class Boom(RuntimeError):
    pass


def test_any_exception_finishes_the_sinks_and_is_re_raised():
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(duration=0.3)
    sink = Recorder()

    class Breaks(Recorder):
        def write(self, times, outputs):
            raise Boom("disk on fire")

    with pytest.raises(Boom):
        simulate(sc, sinks=[sink, Breaks()])
    status, reason, extra = sink.finished
    assert status == "failed" and "Boom: disk on fire" in reason and "stats" in extra


def test_simulation_errors_are_reported_not_raised(tmp_path):
    r = simulate(_stiff_scenario(tmp_path))
    assert isinstance(r.fault, SimulationError)
