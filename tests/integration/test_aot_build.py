"""The kernels compiled ahead of time (``python -m taxi_sim.precompile``, which ``pip install`` runs):
a run through them imports no numba and gives numba's answers to the bit; other kernel sources,
another machine or ``TAXI_SIM_KERNELS=numba`` turn them off; a call they were not compiled for is numba's."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import taxi_sim
from taxi_sim.mcap_io.reader import read_mcap

def _c_compiler() -> bool:
    """Whether the C compiler numba.pycc builds with is on this machine."""
    from taxi_sim.precompile import c_compiler

    return shutil.which(c_compiler()) is not None


#: Without a C compiler nothing can be compiled ahead of time (pip install then leaves it to numba).
needs_compiler = pytest.mark.skipif(not _c_compiler(), reason="no C compiler to compile the kernels ahead of time")
ROOT = Path(__file__).resolve().parents[2]
PACKAGE = Path(taxi_sim.__file__).resolve().parent  # the tree under test (installed or a source tree)
RAMP = ROOT / "scenarios" / "benchmark-60kt-ramp.yaml"


def _env(site, **extra):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "TAXI_SIM_KERNELS")}
    return {**env, "PYTHONPATH": str(site), "MPLBACKEND": "Agg", **extra}


def _copy(src, dst):
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("__pycache__", "_aot.*", "aot.json"))


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A copy of the package with its kernels compiled ahead of time, and numba's cache for it."""
    tmp = tmp_path_factory.mktemp("aot")
    site = tmp / "site"
    _copy(PACKAGE, site / "taxi_sim")
    cache = tmp / "numba"
    r = subprocess.run([sys.executable, "-m", "taxi_sim.precompile", "--out", str(site / "taxi_sim" / "kernels"),
                        "--inputs", str(ROOT)], env=_env(site, NUMBA_CACHE_DIR=str(cache)),
                       capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "kernel entry points ahead of time" in r.stderr
    return site, cache


RUN = ("import sys, taxi_sim.cli as cli; code = cli.main(['run', sys.argv[1], '-o', sys.argv[2], '--quiet'] + "
       "sys.argv[3:]); from taxi_sim import kernels; print(code, kernels.precompiled(), 'numba' in sys.modules)")


def _run(site, cache, out, *args, **extra):
    r = subprocess.run([sys.executable, "-c", RUN, str(RAMP), str(out), *args],
                       env=_env(site, NUMBA_CACHE_DIR=str(cache), **extra), capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    return r.stdout.split()


@needs_compiler
@pytest.mark.parametrize("tire", ["pneumatic", "spring"])
def test_a_run_on_the_precompiled_kernels_imports_no_numba_and_gives_numbas_answers(built, tmp_path, tire):
    site, cache = built
    assert _run(site, cache, tmp_path / "aot.mcap", "--tire-model", tire) == ["0", "True", "False"]
    jit = _run(site, cache, tmp_path / "jit.mcap", "--tire-model", tire, TAXI_SIM_KERNELS="numba")
    assert jit == ["0", "False", "True"]
    a, b = read_mcap(tmp_path / "aot.mcap"), read_mcap(tmp_path / "jit.mcap")
    assert a.topics.keys() == b.topics.keys() and len(a.times) == len(b.times) > 2000
    for topic, fields in a.topics.items():
        for name, values in fields.items():
            assert np.array_equal(np.asarray(values), np.asarray(b.topics[topic][name]), equal_nan=True), (topic, name)
    assert a.peaks == b.peaks
    for key in ("steps", "rhs_evaluations", "tire_calls"):
        assert a.stats[key] == b.stats[key], key


PROBE = "from taxi_sim import kernels; print(kernels.precompiled())"


def _probe(site, **extra):
    r = subprocess.run([sys.executable, "-c", PROBE], env=_env(site, **extra), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    return r.stdout.strip()


@needs_compiler
def test_other_sources_another_machine_or_the_numba_choice_turn_them_off(built, tmp_path):
    site, _ = built
    assert _probe(site) == "True"
    assert _probe(site, TAXI_SIM_KERNELS="numba") == "False"
    assert _probe(site, TAXI_SIM_KERNELS="precompiled") == "True"
    changed = tmp_path / "changed"
    shutil.copytree(site, changed, ignore=shutil.ignore_patterns("__pycache__"))
    strut = changed / "taxi_sim" / "kernels" / "strut.py"
    strut.write_text(strut.read_text() + "\n# an edited kernel source\n")
    assert _probe(changed) == "False"
    other = tmp_path / "other"
    shutil.copytree(site, other, ignore=shutil.ignore_patterns("__pycache__"))
    meta = other / "taxi_sim" / "kernels" / "aot.json"
    description = json.loads(meta.read_text())
    meta.write_text(json.dumps({**description, "machine": "0" * 16}))
    assert _probe(other) == "False"


CALL = ("import sys, json, numpy as np; from taxi_sim import kernels; from taxi_sim.kernels import tire; "
        "d = np.linspace(0.0, 0.3, 7); nodes_d = np.tile([0.0, 0.1, 0.2, 0.4], (7, 1)); "
        "nodes_f = np.tile([0.0, 1e4, 3e4, 9e4], (7, 1)); slopes = np.diff(nodes_f) / np.diff(nodes_d); "
        "out = np.empty(7); "
        "r = {'precompiled': kernels.precompiled()}; tire.spring_curve(d, nodes_d, nodes_f, slopes, out); "
        "r['numba after the compiled type'] = 'numba' in sys.modules; "
        "strided = np.asfortranarray(np.vstack([d, d]))[0]; out2 = np.empty(7); "
        "tire.spring_curve(strided, nodes_d, nodes_f, slopes, out2); "
        "r['numba after a strided array'] = 'numba' in sys.modules; r['out'] = out.tolist(); "
        "r['out2'] = out2.tolist(); print(json.dumps(r))")


def _call(site, cache, **extra):
    r = subprocess.run([sys.executable, "-c", CALL], env=_env(site, NUMBA_CACHE_DIR=str(cache), **extra),
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    return json.loads(r.stdout)


@needs_compiler
def test_a_call_the_module_was_not_compiled_for_is_numbas(built):
    site, cache = built
    aot = _call(site, cache)
    assert aot["precompiled"] and not aot["numba after the compiled type"] and aot["numba after a strided array"]
    jit = _call(site, cache, TAXI_SIM_KERNELS="numba")
    assert not jit["precompiled"]
    assert aot["out"] == jit["out"] == jit["out2"] == aot["out2"] and aot["out"][-1] > aot["out"][1] > 0.0


def test_a_failed_build_says_so_and_leaves_numba(tmp_path):
    site = tmp_path / "site"
    _copy(PACKAGE, site / "taxi_sim")
    r = subprocess.run([sys.executable, "-m", "taxi_sim.precompile", "--out", str(site / "taxi_sim" / "kernels"),
                        "--inputs", str(tmp_path / "no-project")], env=_env(site), capture_output=True, text=True)
    assert r.returncode == 1
    assert "the kernels were not compiled ahead of time" in r.stderr and "numba compiles them" in r.stderr
    assert not list((site / "taxi_sim" / "kernels").glob("_aot.*")) and _probe(site) == "False"


def test_no_c_compiler_is_said_before_any_work(tmp_path):
    site = tmp_path / "site"
    _copy(PACKAGE, site / "taxi_sim")
    r = subprocess.run([sys.executable, "-m", "taxi_sim.precompile", "--out", str(site / "taxi_sim" / "kernels"),
                        "--inputs", str(ROOT)], env=_env(site, CC=str(tmp_path / "no-such-cc")),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1
    assert f"no C compiler ('{tmp_path / 'no-such-cc'}' not found; CC names another)" in r.stderr
    assert "numba compiles them at the first run instead" in r.stderr and _probe(site) == "False"


@pytest.mark.skipif((ROOT / "src") in PACKAGE.parents, reason="a source tree: pip install compiles the kernels")
@needs_compiler
def test_the_installed_package_runs_its_precompiled_kernels():
    r = subprocess.run([sys.executable, "-c", PROBE], env=_env(PACKAGE.parent), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.strip() == "True"
