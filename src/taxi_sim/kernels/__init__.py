"""Compiled (numba) scalar kernels: the one implementation of the physics.

Each submodule holds one component's equations as plain-float functions; the
right-hand side, trim, output sampling and the single-component commands
(excursion, load-deflection, drop-test) all call these.  They are decorated
with this package's :func:`njit`, numba's own unless :data:`PYTHON` is set
before the first kernel module is imported (see :func:`use_python`).

numba's on-disk cache (``cache=True``) checks only the source file of each
function, not of the functions it calls in other modules: after an edit of
``strut.py`` the cached right-hand side of ``airframe.py`` would still hold
the old strut law.  :func:`_cache_dir` therefore keys the whole folder's cache on a hash of
every kernel source.

An install compiles the kernels' entry points ahead of time (:mod:`.aot`): a process
whose kernel sources and machine are the ones compiled for calls that machine code and never
imports numba; numba compiles anything else (and everything in a source tree).
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

#: True: the kernels stay plain Python functions and numba is never imported (``taxi-sim check``,
#: which evaluates the forces about a hundred times in its trim: compiling or loading machine code
#: would cost more than the evaluations).  Set only through :func:`use_python`.
PYTHON = False

_KERNELS = ("airframe", "dopri", "spd", "steppeaks", "strut", "tire", "tiremoments", "tireprofile", "window")


def use_python() -> bool:
    """Make the kernels plain Python in this process, if none is imported yet; whether they are now."""
    global PYTHON
    if not any(f"{__name__}.{k}" in sys.modules for k in _KERNELS):
        PYTHON = True
    return PYTHON


def sources_digest() -> str:
    """A hash of every kernel source file (this folder's ``*.py``)."""
    digest = hashlib.sha1()
    for f in sorted(Path(__file__).parent.glob("*.py")):
        digest.update(f.name.encode())
        digest.update(f.read_bytes())
    return digest.hexdigest()


def _cache_dir() -> str:
    """numba's cache folder, named by a hash of these kernels' sources.

    numba keys a function's cached machine code on its own source file only,
    so a caller compiled from one file keeps the old copy of a kernel it
    inlined from another (the strut law into the right-hand side, say) after
    that other file changes.  A folder per version of the kernel sources
    makes any change compile afresh.  ``NUMBA_CACHE_DIR`` set by the user wins.
    """
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "taxi-sim" / "numba"
    return str(base / sources_digest()[:16])


_configured = False


#: Inputs of at most this many elements (a profile's vertices) are cheap enough for :func:`plain`.
PLAIN_SIZE = 200


def plain(f):
    """The plain-Python function of the kernel ``f`` (``f`` itself with :data:`PYTHON`).

    For a one-off call from Python on small inputs of a kernel that calls no other kernel:
    loading its machine code from numba's cache (each entry point 3-15 ms at start-up) would
    cost more than running it.  The same operations in the same order: the same results.
    """
    return getattr(f, "py_func", f)


#: The ahead-of-time module and its exports (:func:`.aot.load`), False: none; None: not looked for yet.
_precompiled = None


def precompiled() -> bool:
    """Whether this process calls kernels compiled ahead of time (at install) rather than numba's."""
    global _precompiled
    if _precompiled is None:
        from . import aot

        _precompiled = aot.load(sources_digest()) or False
    return bool(_precompiled)


def njit(*args, **kwargs):
    """The kernel decorator: the machine code compiled ahead of time where there is one for these sources
    (:mod:`.aot`), else numba's ``njit`` (its cache in :func:`_cache_dir`); with
    :data:`PYTHON`, no decorator at all."""
    if PYTHON:
        if args and callable(args[0]):
            return args[0]
        return lambda f: f
    if precompiled():
        from .aot import wrap

        if args and callable(args[0]):
            return wrap(args[0], kwargs, _precompiled)
        return lambda f: wrap(f, kwargs, _precompiled)
    return jit_decorator(*args, **kwargs)


def jit_decorator(*args, **kwargs):
    """numba's ``njit`` with its cache in :func:`_cache_dir` (loading cached code the quick way)."""
    global _configured
    if not _configured:
        import numba

        if not os.environ.get("NUMBA_CACHE_DIR"):
            numba.config.CACHE_DIR = _cache_dir()
        if _precompiled:  # numba compiles a kernel the module lacks: its calls of the others too
            from .aot import register_with_numba

            register_with_numba()
        _configured = True
    import numba

    if not kwargs.get("cache") or args:
        return numba.njit(*args, **kwargs)

    def decorate(f):
        dispatcher = numba.njit(**kwargs)(f)
        cache = getattr(dispatcher, "_cache", None)
        if type(cache).__name__ == "FunctionCache":
            cache.__class__ = _quick_load_class(type(cache))
        return dispatcher

    return decorate


_QUICK = {}


def _quick_load_class(base):
    """``base`` (numba's ``FunctionCache``) loading cached machine code without numba's full set-up.

    numba refreshes its target context before it loads a cached function: it imports and
    installs the typing and lowering registries of everything it can compile (its array,
    linear-algebra, random, typed-container, jitclass and CFFI support: about 0.1 s at
    start-up), which only compiling uses. Loading needs the runtime (NRT), which this
    initializes. A compilation, of a signature not in the cache or after a change of the
    kernels, goes through numba's compiler, which refreshes both contexts in full first; a
    load that fails here is retried by numba's own path.
    """
    cls = _QUICK.get(base)
    if cls is None:
        from numba.core.runtime import rtsys

        class QuickLoadCache(base):
            def load_overload(self, sig, target_context):
                rtsys.initialize(target_context)
                try:
                    loaded = self._load_overload(sig, target_context)
                except Exception:  # numba's own path: full set-up, then the load (or a compilation)
                    loaded = None
                return loaded if loaded is not None else base.load_overload(self, sig, target_context)

        cls = _QUICK[base] = QuickLoadCache
    return cls


class _NoBlasCheck:
    """An import hook that refuses scipy to two checks numba makes at its start-up, and only to them.

    ``import numba`` imports scipy (``numba._ensure_critical_deps``) only to refuse a scipy older
    than 1.0 (this package requires a newer one), and numba's one-time set-up (on the first
    compiled call) imports ``numba.np.arraymath``, whose ``_check_blas`` imports
    scipy.linalg.cython_blas, and with it all of scipy.linalg (0.1-0.3 s), only to know whether
    ``np.dot`` and its kin may call BLAS; no kernel here uses them (numba then uses its own loop
    for the few that would).  Both checks take an ImportError as "no scipy" and go on.  Any other
    import of scipy, numba's own when it compiles a linear-algebra call included, goes through as
    usual: a run imports no scipy module at all.
    """

    #: (module, function) of the checks refused.
    CHECKS = {("numba", "_ensure_critical_deps"), ("numba.np.arraymath", "_check_blas")}

    def find_spec(self, name, path=None, target=None):
        if name == "scipy" or name.startswith("scipy."):
            f = sys._getframe(1)
            while f is not None:
                if (f.f_globals.get("__name__"), f.f_code.co_name) in self.CHECKS:
                    raise ImportError(f"{name} is not loaded for numba's start-up checks (taxi_sim.kernels)")
                f = f.f_back
        return None


if not any(isinstance(h, _NoBlasCheck) for h in sys.meta_path):  # before any import of numba here
    sys.meta_path.insert(0, _NoBlasCheck())
