"""Cached machine code loads without numba's compiler set-up, and gives the same answers as numba's own loading.

numba refreshes its target context (every typing and lowering registry it can compile with) before
it loads a cached function; taxi_sim.kernels' caches load with the runtime alone and leave the full
set-up to a compilation. The marker of the full set-up is a module only that refresh imports
(numba's random Generator lowering).
"""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "benchmark-60kt-ramp.yaml"
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")}
#: Imported by numba's full refresh of its contexts, by nothing a cached kernel's loading needs.
FULL_SET_UP = "numba.np.random.generator_methods"

KERNEL = '''
import numpy as np
from taxi_sim.kernels import njit

@njit(cache=True)
def energy(x):
    out = np.empty(2)
    out[0] = 0.0
    for v in x:
        out[0] += 0.5 * v * v
    out[1] = x.shape[0]
    return out
'''

CALL = '''
import sys
sys.path.insert(0, sys.argv[1])
import taxi_sim.kernels as k
if sys.argv[2] == "numba":
    k._quick_load_class = lambda base: base  # numba's own loading
import numpy as np
from kern import energy
r = energy(np.arange(7.0))
print(repr(float(r[0])), int(r[1]), sum(energy.stats.cache_hits.values()), "{full}" in sys.modules)
'''.replace("{full}", FULL_SET_UP)


def _call(folder, mode, cache):
    r = subprocess.run([sys.executable, "-c", CALL, str(folder), mode], capture_output=True, text=True,
                       env={**ENV, "NUMBA_CACHE_DIR": str(cache)})
    assert r.returncode == 0, r.stderr[-2000:]
    value, n, hits, full = r.stdout.split()
    return float(value), int(n), int(hits), full == "True"


def test_a_cached_kernel_loads_without_the_compiler_set_up(tmp_path):
    (tmp_path / "kern.py").write_text(KERNEL)
    cache = tmp_path / "cache"
    first = _call(tmp_path, "quick", cache)       # nothing cached: compiled, with numba's full set-up
    assert first == (0.5 * sum(v * v for v in range(7)), 7, 0, True)
    again = _call(tmp_path, "quick", cache)       # loaded from the cache, the runtime alone
    assert again == (first[0], 7, 1, False)
    numba_own = _call(tmp_path, "numba", cache)   # numba's own loading of the same cache entry
    assert numba_own == (first[0], 7, 1, True)


def test_a_stale_cache_entry_is_compiled_again(tmp_path):
    (tmp_path / "kern.py").write_text(KERNEL)
    cache = tmp_path / "cache"
    _call(tmp_path, "quick", cache)
    (tmp_path / "kern.py").write_text(KERNEL.replace("0.5 * v * v", "v * v"))  # the source changed
    value, n, hits, full = _call(tmp_path, "quick", cache)
    assert (value, n, hits, full) == (float(sum(v * v for v in range(7))), 7, 0, True)


def test_the_bench_mark_run_is_the_same_whichever_loading(tmp_path):
    """The whole bench-mark run, its compiled code loaded by the runtime alone or by numba's own path."""
    code = ("import sys; import taxi_sim.kernels as k\n"
            "if sys.argv[3] == 'numba': k._quick_load_class = lambda base: base\n"
            "import taxi_sim.cli as cli; cli.CONSOLE = True\n"
            "rc = cli.main(['run', sys.argv[1], '-o', sys.argv[2], '--quiet', '--full-precision'])\n"
            f"print(rc, {FULL_SET_UP!r} in sys.modules)")
    outs = {}
    # a first run fills the kernels' cache (on a fresh machine it compiles, which needs the full set-up)
    subprocess.run([sys.executable, "-c", code, str(SCENARIO), str(tmp_path / "warm.mcap"), "quick"],
                   capture_output=True, text=True, env=ENV, check=True)
    for mode in ("quick", "numba"):
        outs[mode] = tmp_path / f"{mode}.mcap"
        r = subprocess.run([sys.executable, "-c", code, str(SCENARIO), str(outs[mode]), mode],
                           capture_output=True, text=True, env=ENV)
        assert r.returncode == 0, r.stderr[-2000:]
        assert r.stdout.split() == ["0", str(mode == "numba")]
    from taxi_sim.mcap_io.reader import read_mcap

    a, b = read_mcap(outs["quick"]), read_mcap(outs["numba"])
    assert set(a.topics) == set(b.topics) and len(a.topics) > 20
    for topic, fields in a.topics.items():
        for name, values in fields.items():
            np.testing.assert_array_equal(values, b.topics[topic][name], err_msg=f"{topic}.{name}")
