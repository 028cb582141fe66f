"""The ahead-of-time kernels' dispatch (taxi_sim.kernels.aot): an export is called only with the argument
types it was compiled for (numba's own typing is the reference), anything else goes to numba."""

from typing import NamedTuple

import numba
import numpy as np
import pytest

from taxi_sim import kernels
from taxi_sim.kernels import aot
from taxi_sim.precompile import spec


class Pair(NamedTuple):
    a: np.ndarray
    b: float


class Other(NamedTuple):
    a: np.ndarray
    b: float


def _values():
    f8 = np.arange(6.0)
    ro = f8.copy()
    ro.flags.writeable = False
    return {
        "float": 1.5, "np.float64": np.float64(2.0), "np.float32": np.float32(2.0), "int": 3, "np.int64": np.int64(3),
        "np.int32": np.int32(3), "bool": True, "np.bool_": np.bool_(False),
        "f8[:]": f8, "f8[:] read-only": ro, "f8[::2]": f8[::2], "f4[:]": f8.astype(np.float32),
        "i8[:]": np.arange(6), "f8[:, :]": f8.reshape(2, 3), "f8[:, :] Fortran": np.asfortranarray(f8.reshape(2, 3)),
        "f8[:, :] transposed view": f8.reshape(2, 3).T, "b1[:]": np.zeros(3, np.bool_),
        "Pair": Pair(f8, 1.0), "Pair of float32": Pair(f8.astype(np.float32), 1.0), "Other": Other(f8, 1.0),
        "tuple": (f8, 1.0), "tuple of 3": (f8, 1.0, 2.0),
    }


def _same_code(t_export, t_arg) -> bool:
    """Whether numba's code for argument type ``t_export`` serves an argument typed ``t_arg`` unchanged."""
    if t_export == t_arg:
        return True
    if isinstance(t_export, numba.types.Array) and isinstance(t_arg, numba.types.Array):  # 'A' takes any layout
        return (t_export.dtype == t_arg.dtype and t_export.ndim == t_arg.ndim and t_export.layout in ("A", t_arg.layout)
                and (t_arg.mutable or not t_export.mutable))
    return False


VALUES = _values()


@pytest.mark.parametrize("compiled_for", sorted(VALUES))
def test_an_export_takes_exactly_the_types_numba_would_compile_it_for(compiled_for):
    t_export = numba.typeof(VALUES[compiled_for])
    s = spec(t_export)
    if s is None:  # not exported (32-bit types): every call goes to numba
        assert "32" in compiled_for or compiled_for == "f4[:]"
        return
    prepared = aot._prepared(s)  # as the module's exports hold it: numpy dtypes
    for name, value in VALUES.items():
        expected = _same_code(t_export, numba.typeof(value))
        assert aot._fits(s, value) is expected, (compiled_for, name)
        assert aot._fits(prepared, value) is expected, (compiled_for, name)


def _twice(x, out):
    for i in range(x.shape[0]):
        out[i] = 2.0 * x[i]
    return out.shape[0]


def test_a_call_the_module_lacks_is_compiled_by_numba():
    calls = []

    def export(x, out):
        calls.append(x)
        return -1  # what the fake machine code answers: the dispatch is seen by the answer

    x = np.arange(4.0)
    specs = [spec(numba.typeof(x)), spec(numba.typeof(np.empty(4)))]
    k = aot.Precompiled(_twice, {"cache": False}, [(export, specs)])
    out = np.empty(4)
    assert k(x, out) == -1 and len(calls) == 1 and not k.called
    # int64 input: not the export's type; numba compiles it and answers
    assert k(np.arange(4), out) == 4 and len(calls) == 1 and k.called
    np.testing.assert_array_equal(out, 2.0 * np.arange(4))
    assert kernels.plain(k) is _twice


def _inner(x):
    return 3.0 * x


def test_numba_compiles_a_kernel_calling_a_precompiled_one():
    aot.register_with_numba()
    inner = aot.Precompiled(_inner, {"cache": False, "inline": "always"}, [])
    scope = {"inner": inner}
    exec("def outer(x):\n    return inner(x) + 1.0\n", scope)
    outer = numba.njit(scope["outer"])
    assert outer(2.0) == 7.0
    assert inner.jit().targetoptions.get("inline") == "always"


def test_an_unknown_kernels_choice_is_said_and_ignored():
    import os
    import subprocess
    import sys

    env = {**os.environ, "TAXI_SIM_KERNELS": "fastest"}
    code = "from taxi_sim import kernels; print(kernels.precompiled() in (True, False))"
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "True"
    assert r.stderr.strip() == "taxi-sim: note: TAXI_SIM_KERNELS='fastest' ignored; accepted: precompiled or numba"
