"""The build's one addition to pyproject.toml: the kernels compiled ahead of time (taxi_sim.precompile).

After the sources are copied into the build, ``python -m taxi_sim.precompile`` runs the package's
commands once with numba and compiles the kernels they call into ``taxi_sim/kernels/_aot`` for
this machine (2-3 minutes), so that a run never imports numba.  If that fails (no C compiler, say),
the install goes on with a warning and numba compiles the kernels at the first run instead.
``TAXI_SIM_NO_PRECOMPILE=1`` skips it.
"""

import os
import subprocess
import sys
import tempfile
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = Path(__file__).resolve().parent


class BuildWithKernels(build_py):
    def run(self):
        super().run()
        if getattr(self, "editable_mode", False) or os.environ.get("TAXI_SIM_NO_PRECOMPILE"):
            return
        lib = Path(self.build_lib).resolve()
        out = lib / "taxi_sim" / "kernels"
        print("taxi-sim: compiling the kernels ahead of time (2-3 minutes)", file=sys.stderr, flush=True)
        with tempfile.TemporaryDirectory(prefix="taxi-sim-build-") as cache:  # numba's warm-up code: not kept
            env = {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, [str(lib), os.environ.get("PYTHONPATH")])),
                   "MPLBACKEND": "Agg", "NUMBA_CACHE_DIR": cache}
            r = subprocess.run([sys.executable, "-m", "taxi_sim.precompile", "--out", str(out), "--inputs", str(ROOT)],
                               env=env, cwd=str(ROOT))
        if r.returncode != 0:
            print("taxi-sim: warning: the kernels were not compiled ahead of time; numba compiles them at "
                  "the first run instead", file=sys.stderr)


class PlatformDistribution(Distribution):
    """A wheel with the compiled kernels is for this platform (and, compiled for this CPU, this machine)."""

    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": BuildWithKernels}, distclass=PlatformDistribution)
