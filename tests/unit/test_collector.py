"""The console script holds the cyclic garbage collector off while a command starts, and gives it back."""

import gc

import pytest

from taxi_sim import cli
from taxi_sim.cli import errors


@pytest.fixture
def collector():
    was = gc.isenabled()
    yield
    errors._COLLECTOR_HELD[0] = False
    gc.enable() if was else gc.disable()


def test_hold_and_release(collector):
    errors.hold_collector()
    assert not gc.isenabled()
    errors.release_collector()
    assert gc.isenabled()
    gc.disable()
    errors.release_collector()          # released once: a second call changes nothing
    assert not gc.isenabled()


def test_release_without_hold_leaves_the_collector_alone(collector):
    gc.disable()
    errors.release_collector()
    assert not gc.isenabled()


def test_run_gets_the_collector_back_when_its_work_starts(collector):
    class Args:
        pass

    errors.hold_collector()
    errors.started(Args())
    assert gc.isenabled()


@pytest.mark.parametrize("argv, enabled", [(["run", "s.yaml"], False),       # back on at `started`
                                            (["check", "s.yaml"], False),     # short: off to its end
                                            (["profile", "r.yaml"], True),
                                            (["modes", "a.yaml"], True),
                                            (["sweep", "w.yaml"], True)])
def test_which_commands_start_with_the_collector_held(collector, argv, enabled):
    seen = []
    wrapped = cli._within_memory(lambda args: seen.append(gc.isenabled()))
    args = cli.build_parser().parse_args(argv)
    errors.hold_collector()
    wrapped(args)
    assert seen == [enabled]
