"""Compile the kernels' entry points ahead of time (run by ``pip install``, see setup.py).

    python -m taxi_sim.precompile --out DIR --inputs PROJECT_ROOT

Runs the package's commands once with numba (a run of the bench-mark ramp with each tire model, the
measured take-off roll, an excursion with each model, a load-deflection curve, a drop test: the
project's own aircraft, runway and scenario files under ``--inputs``), takes every kernel Python
called and the argument types it was called with, and compiles those with numba's ahead-of-time
compiler (``numba.pycc``) for this machine into ``DIR/_aot`` with ``DIR/aot.json``
(the kernel sources' digest, the machine, the exports and their argument types;
:mod:`taxi_sim.kernels.aot` reads it).  Functions that release the GIL under numba
(``nogil``: the stepper, which runs beside the writing) release it here too.  Exit status 0, or 1
with the reason on stderr (then the kernels are compiled by numba at first use).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import shutil
import sys
import tempfile
import time
import warnings
from pathlib import Path


def warm_up_commands(root: Path, out: Path) -> list:
    """The commands whose kernel calls are compiled: every entry point a run and the tire tools use."""
    sc, ac, tire = root / "scenarios", root / "aircraft", root / "aircraft" / "tires" / "c130-20.00-20.yaml"
    bump = root / "runways" / "bump-6x3in.yaml"
    runs = [["run", str(sc / "benchmark-60kt-ramp.yaml"), "-o", str(out / "ramp.mcap"), "--quiet"],
            ["run", str(sc / "benchmark-60kt-ramp.yaml"), "--tire-model", "spring", "-o", str(out / "spring.mcap"),
             "--quiet"],
            ["run", str(sc / "takeoff-roll-measured-3track.yaml"), "-o", str(out / "roll.mcap"), "--quiet"]]
    tools = [["excursion", str(tire), str(bump), "--axle-height", "20 in", "--from", "-1 m", "--to", "3 m",
              "--step", "0.1 m", "--model", model, "--csv", str(out / f"excursion-{model}.csv")]
             for model in ("pneumatic", "spring")]
    tools += [["load-deflection", str(tire), "--to", "10 in", "--csv", str(out / "load-deflection.csv")],
              ["drop-test", str(ac / "twin-narrow-737-800.yaml"), "--strut", "nose", "--sink-speed", "10 ft/s"]]
    return runs + tools


def spec(t):
    """A numba type as the plain description :func:`taxi_sim.kernels.aot._fits` checks; None: not exported."""
    from numba.core import types
    from numba.np.numpy_support import as_dtype

    if isinstance(t, types.Array):
        return ["array", as_dtype(t.dtype).str, t.ndim, t.layout, bool(t.mutable)] if t.aligned else None
    if isinstance(t, types.Boolean):
        return ["bool"]
    if isinstance(t, types.Integer):
        return ["int"] if t.bitwidth == 64 and t.signed else None
    if isinstance(t, types.Float):
        return ["float"] if t.bitwidth == 64 else None
    if isinstance(t, types.BaseTuple):
        items = [spec(x) for x in t.types]
        if any(x is None for x in items):
            return None
        name = t.instance_class.__qualname__ if isinstance(t, types.BaseNamedTuple) else None
        return ["tuple", name, items]
    return None


def entry_points():
    """(short module name, kernel name, numba dispatcher) of every kernel this process called from Python."""
    from taxi_sim.kernels.aot import Precompiled

    found = []
    for name, module in sorted(sys.modules.items()):
        if not name.startswith("taxi_sim.kernels.") or module is None:
            continue
        for attr, value in sorted(vars(module).items()):
            if (isinstance(value, Precompiled) and value.py_func.__module__ == name and value.called
                    and value.jit().signatures):
                found.append((name.rsplit(".", 1)[-1], attr, value.jit()))
    return found


def build(out_dir: Path, root: Path, log=sys.stderr) -> dict:
    """Warm up, compile and write the module and its description into ``out_dir``; the description."""
    from taxi_sim import kernels
    from taxi_sim.kernels import aot as precompiled

    if any(m.startswith("taxi_sim.kernels.") and m != "taxi_sim.kernels.aot" for m in sys.modules):
        raise RuntimeError("the kernels were imported before the warm-up could record their calls")
    kernels._precompiled = precompiled.RECORDING  # every kernel through numba; calls from Python noted
    from taxi_sim import cli

    compiler = c_compiler()
    if shutil.which(compiler) is None:
        raise RuntimeError(f"no C compiler ({compiler!r} not found; CC names another)")
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="taxi-sim-precompile-") as tmp:
        for cmd in warm_up_commands(root, Path(tmp)):
            with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as err:
                code = cli.main(cmd)
            if code != 0:
                raise RuntimeError(f"warm-up command {' '.join(cmd[:2])} failed: {err.getvalue().strip()[-300:]}")
    warm_s = time.perf_counter() - t0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import numba.pycc.compiler as pycc_compiler
        from numba.core.compiler import Flags
        from numba.pycc import CC

    class GilReleasingFlags(Flags):
        """The exports' wrappers release the GIL (the kernels are nopython: they touch no Python object)."""

        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.release_gil = True

    pycc_compiler.Flags = GilReleasingFlags
    cc = CC(precompiled.MODULE)
    cc.output_dir = str(out_dir)
    cc.verbose = False
    if precompiled.host_specific():
        cc.target_cpu = "host"
    exports, skipped = {}, []
    for module, name, dispatcher in entry_points():
        for k, sig in enumerate(dispatcher.nopython_signatures):
            specs = [spec(t) for t in sig.args]
            if any(s is None for s in specs):
                skipped.append(f"{module}.{name}{sig}")
                continue
            symbol = f"{module}__{name}__{k}"
            cc.export(symbol, sig)(dispatcher.py_func)
            exports.setdefault(f"{module}.{name}", []).append([symbol, specs])
    if not exports:
        raise RuntimeError("no kernel entry point was called by the warm-up")
    t1 = time.perf_counter()
    cc.compile()
    import numpy as np

    meta = {"sources": kernels.sources_digest(), "machine": precompiled.machine_id(),
            "numpy": np.__version__.split(".")[0], "numba": numba_version(), "exports": exports}
    tmp_meta = out_dir / f".{precompiled.META.name}.{os.getpid()}"
    tmp_meta.write_text(json.dumps(meta, indent=1))
    os.replace(tmp_meta, out_dir / precompiled.META.name)
    print(f"taxi-sim: compiled {sum(len(v) for v in exports.values())} kernel entry points ahead of time "
          f"(warm-up {warm_s:.0f} s, compilation {time.perf_counter() - t1:.0f} s)"
          + (f"; left to numba: {', '.join(skipped)}" if skipped else ""), file=log)
    return meta


def c_compiler() -> str:
    """The C compiler numba.pycc builds with: ``CC`` or the one Python was built with."""
    import sysconfig

    return (os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc").split()[0]


def numba_version() -> str:
    import numba

    return numba.__version__


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m taxi_sim.precompile", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="folder of the installed taxi_sim/kernels package")
    p.add_argument("--inputs", required=True, help="the project's root (its aircraft/, runways/, scenarios/)")
    a = p.parse_args(argv)
    try:
        build(Path(a.out), Path(a.inputs))
    except Exception as exc:  # noqa: BLE001 - any failure leaves numba's compilation at first use
        print(f"taxi-sim: the kernels were not compiled ahead of time ({type(exc).__name__}: {exc}); "
              "numba compiles them at the first run instead", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
