"""Start-up: `taxi-sim check` keeps the kernels plain Python (no numba), a run leaves scipy.linalg out."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "benchmark-60kt-ramp.yaml"
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")}


def test_check_does_not_import_numba():
    r = subprocess.run([sys.executable, "-X", "importtime", "-m", "taxi_sim.cli", "check", str(SCENARIO)],
                       capture_output=True, text=True, env=ENV)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.strip().startswith(f"{SCENARIO}: ok (scenario; gross weight ")
    imported = {line.rsplit("|", 1)[-1].strip() for line in r.stderr.splitlines() if line.startswith("import time:")}
    assert "taxi_sim.kernels.airframe" in imported  # the check did evaluate the forces' module ...
    assert not {m for m in imported if m.split(".")[0] in ("numba", "llvmlite")}  # ... without numba


def test_python_kernels_trim_as_the_compiled_ones():
    from taxi_sim.inputs.scenario import load_scenario
    from taxi_sim.dynamics.simulation import build_model
    from taxi_sim.dynamics.trim import trim

    code = ("import sys; from taxi_sim import kernels; assert kernels.use_python(); "
            "from taxi_sim.inputs.scenario import load_scenario; from taxi_sim.dynamics.simulation import build_model; "
            "from taxi_sim.dynamics.trim import trim; t = trim(build_model(load_scenario(sys.argv[1]))); "
            "assert 'numba' not in sys.modules; print(' '.join(repr(float(v)) for v in t.position))")
    r = subprocess.run([sys.executable, "-c", code, str(SCENARIO)], capture_output=True, text=True, env=ENV)
    assert r.returncode == 0, r.stderr[-2000:]
    python = np.array([float(v) for v in r.stdout.split()])
    compiled = trim(build_model(load_scenario(SCENARIO))).position  # this process: numba's kernels
    assert len(python) == len(compiled) > 10
    np.testing.assert_allclose(python, compiled, rtol=1e-12, atol=1e-12)


def test_use_python_refuses_once_a_kernel_is_compiled():
    import taxi_sim.kernels.tire  # noqa: F401  (numba's, in this process)
    from taxi_sim import kernels

    assert kernels.use_python() is False and kernels.PYTHON is False


def test_compiled_kernels_start_without_scipy_linalg():
    code = ("import sys; import numpy as np; from taxi_sim.tire import PneumaticTire, TireParameters; "
            "t = PneumaticTire(TireParameters.c130()); f = t.flat_curve([0.05, 0.1]).vertical; "
            "assert f[1] > f[0] > 0; assert 'numba' in sys.modules and 'scipy.linalg' not in sys.modules; "
            "import scipy.linalg; from numba import njit; "
            "g = njit(lambda a, b: np.dot(a, b)); print(g(np.arange(3.0), np.arange(3.0)))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=ENV)
    assert r.returncode == 0, r.stderr[-2000:]
    assert float(r.stdout) == 5.0  # numba's own linear algebra still compiles once scipy.linalg is wanted


def test_a_run_imports_no_scipy(tmp_path):
    """A whole `taxi-sim run` of the bench-mark (to a file) loads no scipy module: not the IRI's matrix
    exponential through the ride sink's package, not numba's start-up checks, not LAPACK for the
    stick-slip solve."""
    out = tmp_path / "bm.mcap"
    code = ("import sys; import taxi_sim.cli as cli; cli.CONSOLE = True; "
            "rc = cli.main(['run', sys.argv[1], '-o', sys.argv[2]]); "
            "print('RC', rc); print('MODULES', ' '.join(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('scipy', 'numba'))))")
    r = subprocess.run([sys.executable, "-c", code, str(SCENARIO), str(out)], capture_output=True, text=True, env=ENV)
    assert r.returncode == 0, r.stderr[-2000:]
    lines = dict(line.split(" ", 1) for line in r.stdout.splitlines() if line.startswith(("RC ", "MODULES ")))
    assert lines["RC"] == "0" and out.stat().st_size > 100_000
    modules = lines["MODULES"].split()
    assert "numba" in modules                               # the run did load the compiled kernels ...
    assert [m for m in modules if m.split(".")[0] == "scipy"] == []  # ... and no scipy module
