"""Kernels compiled ahead of time: their machine code called without numba.

``pip install`` compiles the kernels' entry points (the functions Python calls: the stepper, the
output forces, the tire kernels) into the extension module ``_aot`` beside this file (see
``taxi_sim.precompile``), with ``aot.json`` saying which kernel sources, which machine and
which argument types it was compiled for.  A process whose kernel sources and machine are those
(:func:`load`) calls that machine code, and so never imports numba: start-up is numpy's and this
package's.  Any call the module was not compiled for (another argument type, a kernel that is not
an entry point) is compiled by numba as usual (:meth:`Precompiled.jit`), so every call gives the
answer numba's own compilation of the same source gives.
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import json
import os
import platform
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
#: What the build writes beside the extension module.
META = HERE / "aot.json"
MODULE = "_aot"
#: The environment variable choosing the kernels: "numba" (numba's compilation) or "precompiled"/unset.
CHOICE = "TAXI_SIM_KERNELS"
CHOICES = ("", "precompiled", "numba")


def machine_id() -> str:
    """The machine's architecture and CPU model and features (Linux), hashed: what the code was compiled for."""
    parts = [platform.machine(), platform.system()]
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                key = line.split(":", 1)[0].strip()
                if key in ("vendor_id", "model name", "flags", "Features", "CPU part"):
                    parts.append(line.strip())
                elif not line.strip() and len(parts) > 2:
                    break  # the first processor only
    except OSError:
        pass
    return hashlib.sha1("\n".join(parts).encode()).hexdigest()[:16]


def host_specific() -> bool:
    """Whether the build may compile for this CPU model (its features are then part of :func:`machine_id`)."""
    return os.path.exists("/proc/cpuinfo")


def _fits(spec, value) -> bool:
    """Whether ``value`` has the numba type ``spec`` (see ``taxi_sim.precompile.spec``) an export was compiled for."""
    kind = spec[0]
    if kind == "array":
        _, dtype, ndim, layout, mutable = spec
        if not isinstance(value, np.ndarray) or value.ndim != ndim:
            return False
        if value.dtype is not dtype and value.dtype != dtype:  # dtype: a numpy dtype (prepared) or its string
            return False
        flags = value.flags
        if not flags.aligned or (mutable and not flags.writeable):
            return False
        return layout == "A" or (flags.c_contiguous if layout == "C" else flags.f_contiguous)
    if kind == "float":
        return type(value) is float or type(value) is np.float64
    if kind == "int":
        return type(value) is int or type(value) is np.int64
    if kind == "bool":
        return type(value) is bool or type(value) is np.bool_
    if kind == "tuple":
        _, name, items = spec
        return (isinstance(value, tuple) and len(value) == len(items)
                and ((type(value) is tuple) if name is None else type(value).__qualname__ == name)
                and all(_fits(s, v) for s, v in zip(items, value)))
    return False


class Precompiled:
    """A kernel whose entry signatures were compiled ahead of time; numba compiles any other call.

    Parameters
    ----------
    py_func : callable
        The kernel's Python source (also :func:`taxi_sim.kernels.plain`'s function).
    options : dict
        numba's options for the kernel (``cache``, ``nogil``, ``inline``).
    exports : list of (callable, list)
        The module's compiled functions for this kernel and the argument types each takes.
    """

    def __init__(self, py_func, options, exports):
        functools.update_wrapper(self, py_func)
        self.py_func = py_func
        self.options = options
        self.targetoptions = options  # as a numba dispatcher's: numba inlines an ``inline='always'`` kernel
        self.exports = exports
        self.called = False  # from Python (what the build compiles: taxi_sim.precompile)
        self._dispatcher = None
        self._seen = {}  # id -> (tuple argument, fits): a packed model is checked once

    def _matches(self, specs, args) -> bool:
        if len(specs) != len(args):
            return False
        for s, a in zip(specs, args):
            if s[0] == "tuple":
                hit = self._seen.get((id(a), id(s)))
                if hit is None or hit[0] is not a:
                    if len(self._seen) > 64:
                        self._seen.clear()
                    hit = self._seen[(id(a), id(s))] = (a, _fits(s, a))
                if not hit[1]:
                    return False
            elif not _fits(s, a):
                return False
        return True

    def __call__(self, *args):
        for f, specs in self.exports:
            if self._matches(specs, args):
                return f(*args)
        self.called = True
        return self.jit()(*args)

    def jit(self):
        """numba's dispatcher of this kernel (imports numba; its calls of other kernels are compiled with it)."""
        if self._dispatcher is None:
            from . import jit_decorator

            self._dispatcher = jit_decorator(**self.options)(self.py_func)
        return self._dispatcher


_MODULE = None


def load(sources: str):
    """The ahead-of-time module compiled from kernel sources of digest ``sources`` for this machine, or None.

    None when there is none (a source tree, an editable install, ``TAXI_SIM_KERNELS=numba``), or
    when it was compiled from other sources, for another machine or another numpy: numba compiles then.
    """
    global _MODULE
    if _MODULE is not None:
        return _MODULE or None
    _MODULE = False
    choice = os.environ.get(CHOICE, "")
    if choice not in CHOICES:
        print(f"taxi-sim: note: {CHOICE}={choice!r} ignored; accepted: {' or '.join(c for c in CHOICES if c)}",
              file=sys.stderr)
    elif choice == "numba":
        return None
    try:
        meta = json.loads(META.read_text())
        if (meta["sources"] != sources or meta["machine"] != machine_id()
                or meta["numpy"] != np.__version__.split(".")[0]):
            return None
        module = importlib.import_module(f"{__package__}.{MODULE}")
    except (OSError, ValueError, KeyError, ImportError):
        return None
    _MODULE = (module, meta["exports"])
    return _MODULE


#: What :func:`load` gives while the build records the calls from Python: no module, no exports.
RECORDING = (None, {})


def wrap(f, options, loaded):
    """``f`` as a :class:`Precompiled` kernel of the loaded module ``loaded`` (from :func:`load`, or RECORDING)."""
    module, exports = loaded
    mine = exports.get(f"{f.__module__.rsplit('.', 1)[-1]}.{f.__name__}", [])
    return Precompiled(f, options, [(getattr(module, name), [_prepared(s) for s in specs]) for name, specs in mine])


def _prepared(spec):
    """``spec`` with its dtypes as numpy dtypes (compared by identity first)."""
    if spec[0] == "array":
        return ["array", np.dtype(spec[1]), *spec[2:]]
    if spec[0] == "tuple":
        return ["tuple", spec[1], [_prepared(s) for s in spec[2]]]
    return spec


_registered = False


def register_with_numba() -> None:
    """Type a :class:`Precompiled` kernel as its numba dispatcher, so numba compiles the kernels calling it."""
    global _registered
    if _registered:
        return
    from numba.core import types
    from numba.extending import typeof_impl

    @typeof_impl.register(Precompiled)
    def _typeof(value, context):
        return types.Dispatcher(value.jit())

    _registered = True
