"""Compiled (numba) scalar kernels: the one implementation of the physics.

Each submodule holds one component's equations as plain-float functions; the
right-hand side, trim, output sampling and the single-component commands
(excursion, load-deflection, drop-test) all call these.

numba's on-disk cache (``cache=True``) checks only the source file of each
function, not of the functions it calls in other modules: after an edit of
``strut.py`` the cached right-hand side of ``airframe.py`` would still hold
the old strut law.  :func:`_cache_dir` therefore keys the whole folder's cache on a hash of
every kernel source.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba


def _cache_dir() -> str:
    """numba's cache folder, named by a hash of these kernels' sources.

    numba keys a function's cached machine code on its own source file only,
    so a caller compiled from one file keeps the old copy of a kernel it
    inlined from another (the strut law into the right-hand side, say) after
    that other file changes.  A folder per version of the kernel sources
    makes any change compile afresh.  ``NUMBA_CACHE_DIR`` set by the user wins.
    """
    digest = hashlib.sha1()
    for f in sorted(Path(__file__).parent.glob("*.py")):
        digest.update(f.name.encode())
        digest.update(f.read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "taxi-sim" / "numba"
    return str(base / digest.hexdigest()[:16])


if not os.environ.get("NUMBA_CACHE_DIR"):
    numba.config.CACHE_DIR = _cache_dir()
