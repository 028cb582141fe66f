"""Compiled (numba) scalar kernels: the one implementation of the physics.

Each submodule holds one component's equations as plain-float functions; the
right-hand side, trim, output sampling and the single-component commands
(excursion, load-deflection, drop-test) all call these.

numba's on-disk cache (``cache=True``) checks only the source file of each
function, not of the functions it calls in other modules: after an edit of
``strut.py`` the cached right-hand side of ``airframe.py`` would still hold
the old strut law.  :func:`_drop_stale_cache` therefore keys the whole
folder's cache on a hash of every kernel source and drops it when any
changed.
"""

from __future__ import annotations

import hashlib
from pathlib import Path


def _drop_stale_cache() -> None:
    here = Path(__file__).resolve().parent
    digest = hashlib.sha256(b"".join(p.read_bytes() for p in sorted(here.glob("*.py")))).hexdigest()
    cache = here / "__pycache__"
    stamp = cache / "kernels.sources.sha256"
    try:
        if stamp.read_text() == digest:
            return
    except OSError:
        pass
    try:
        cache.mkdir(exist_ok=True)
        for f in list(cache.glob("*.nbi")) + list(cache.glob("*.nbc")):
            f.unlink()
        stamp.write_text(digest)
    except OSError:  # a read-only install: numba falls back to its own checks
        pass


_drop_stale_cache()
