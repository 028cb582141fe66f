"""The ``taxi-sim`` command line."""

from __future__ import annotations

import argparse
import contextlib
import signal
import sys
import time
from pathlib import Path

from . import __version__
from .errors import InputError, SimulationError

EXCURSION_HEADER = ("axle_x_m,axle_z_m,vertical_load_N,drag_load_N,pressure_Pa,footprint_area_m2,"
                    "lost_volume_fraction,bottoming_vertical_N,bottoming_drag_N")
LOAD_DEFLECTION_HEADER = ("deflection_m,vertical_load_N,pressure_Pa,footprint_area_m2,lost_volume_fraction,"
                          "bottoming_vertical_N,spring_vertical_load_N")

DESCRIPTION = """\
taxi-sim: aircraft taxi time-history simulation over runway roughness, with the
pneumatic (enveloping) tire model and the point-contact spring model.

Quantities on the command line may carry units ('27.5 in', '60 kn', '2 ft');
a bare number is SI (m, N, Pa, m/s, s).  Exit status: 0 success, 1 a run that
failed (its MCAP file is still finished and says why), 2 bad input."""


def _quantity(text, kind, option):
    from .units import to_si

    return to_si(text, kind, key=option)


def _slow_start_notice(stream, after: float = 1.5):
    """Say what is happening if the run has not started after ``after`` seconds (compiling, once)."""
    import threading

    def say():
        stream.write("  compiling the simulation code with numba: the first run after installing takes about "
                     "10 s, later runs start at once\n")
        stream.flush()

    timer = threading.Timer(after, say)
    timer.daemon = True
    timer.start()
    return timer


def _progress_printer(stream):
    """A progress line on a terminal, at most five updates a second."""
    if not stream.isatty():
        return None
    last = [0.0]

    def show(t, duration):
        now = time.perf_counter()
        if now - last[0] < 0.2 and t < duration:
            return
        last[0] = now
        stream.write(f"\r  simulating: t = {t:7.3f} / {duration:.3f} s ({100 * t / duration:5.1f} %)")
        if t >= duration:
            stream.write("\r" + " " * 60 + "\r")
        stream.flush()

    return show


# -- run ------------------------------------------------------------------
def cmd_run(args) -> int:
    from .prints.summary import run_summary
    from .scenario import check_tire_model, load_scenario
    from .simulation import build_model, simulate
    from .sinks import McapSink

    scenario = load_scenario(args.scenario)
    if args.tire_model:
        scenario = scenario.with_(tire_model=check_tire_model(args.tire_model))
    if args.rate:
        from .scenario import check_output_rate

        rate = check_output_rate(_quantity(args.rate, "frequency", "--rate"), scenario.duration)
        scenario = scenario.with_(output_rate=rate)
    out = Path(args.output) if args.output else scenario.output_path or \
        Path("out") / f"{Path(args.scenario).stem}-{scenario.tire_model}.mcap"
    if out.exists() and out.is_dir():
        raise InputError("is a directory; give a file name ending in .mcap", key="--output", file=str(out))
    if out.suffix.lower() != ".mcap":
        raise InputError("an output file name must end in .mcap", file=str(out), key="--output")
    parent = next((p for p in out.parents if p.exists()), None)
    if parent is not None and not parent.is_dir():
        raise InputError(f"{str(parent)!r} is a file, not a folder; expected a path in a folder", file=str(out),
                         key="--output")
    out.parent.mkdir(parents=True, exist_ok=True)
    model = build_model(scenario)
    sink = McapSink(out, force=args.force)
    show = None if args.quiet else _progress_printer(sys.stderr)
    notice = None if args.quiet else _slow_start_notice(sys.stderr)
    signals = None

    def progress(t, duration):  # after each output batch: the safe point for signals
        if notice is not None:
            notice.cancel()
        signals.check()
        if show is not None:
            show(t, duration)

    try:
        with _signals_as_interrupts() as signals:
            try:
                result = simulate(scenario, model=model, sinks=[sink], keep=False, progress=progress)
            except SimulationError as exc:  # trim failed: the file still says why
                sink.abort("failed", str(exc))
                print(f"taxi-sim: run failed: {exc} (see {sink.final_path or out})", file=sys.stderr)
                return 1
            except KeyboardInterrupt as exc:
                sink.abort("interrupted", getattr(exc, "reason", "interrupted"))
                print(f"\ntaxi-sim: {getattr(exc, 'reason', 'interrupted')}; {sink.final_path} holds the run up to "
                      "then", file=sys.stderr)
                return 130 if getattr(exc, "signum", signal.SIGINT) == signal.SIGINT else 128 + exc.signum
    finally:
        if notice is not None:
            notice.cancel()
    final = sink.final_path or out
    if not args.quiet:
        print(run_summary(result, final, units=args.units))
    if result.status != "ok":
        kept = f"; the existing {out} was kept" if final != out else ""
        print(f"taxi-sim: run failed: {result.reason} (the MCAP file {final} holds the run up to then{kept})",
              file=sys.stderr)
        return 1
    return 0


class RunInterrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM during a run: the run stops and its files are finished."""

    def __init__(self, signum):
        self.signum = signum
        name = signal.Signals(signum).name
        self.reason = f"interrupted by {name}"
        super().__init__(self.reason)


class _Signals:
    """SIGINT and SIGTERM during a run, taken at a safe point.

    The first signal is recorded and raised as :class:`RunInterrupted` by
    :meth:`check`, which the run calls between output batches (never inside
    the writing of a file); a second signal raises at once.
    """

    def __init__(self):
        self.signum = None

    def handler(self, signum, frame):
        if self.signum is not None:
            raise RunInterrupted(signum)
        self.signum = signum

    def check(self):
        if self.signum is not None:
            raise RunInterrupted(self.signum)


@contextlib.contextmanager
def _signals_as_interrupts():
    """Record SIGINT and SIGTERM while a run goes; yields the :class:`_Signals` to check."""
    state = _Signals()
    old = {}
    for sig in (signal.SIGINT, signal.SIGTERM):
        try:
            old[sig] = signal.signal(sig, state.handler)
        except ValueError:  # not the main thread
            pass
    try:
        yield state
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


# -- excursion --------------------------------------------------------------
def cmd_excursion(args) -> int:
    import numpy as np

    from .runway import load_runway
    from .tire import PneumaticTire, SpringTire, load_tire

    tire = load_tire(args.tire)
    runway = load_runway(args.runway)
    profile = runway.profile_for(1.0 if args.side == "left" else -1.0)
    h = _quantity(args.axle_height, "length", "--axle-height")
    x0 = _quantity(args.x_from, "length", "--from")
    x1 = _quantity(args.x_to, "length", "--to")
    dx = _quantity(args.step, "length", "--step")
    if not dx > 0:
        raise InputError("must be greater than zero", key="--step")
    if not x1 > x0:
        raise InputError(f"must be greater than --from ({args.x_from})", key="--to")
    if (x1 - x0) / dx > 5e6:
        raise InputError("gives more than 5 million positions; use a larger step", key="--step")
    x = x0 + dx * np.arange(int(np.floor((x1 - x0) / dx + 1e-9)) + 1)
    _check_output(args.csv, "--csv", (".csv", ".txt"))
    _check_output(args.plot, "--plot", FIGURE_TYPES)
    models = {"pneumatic": PneumaticTire(tire), "spring": SpringTire(tire)}
    results = {name: t.evaluate(profile.padded_x, profile.padded_z, x, h) for name, t in models.items()}
    above = results["pneumatic"].surface_above_axle | (profile.elevation(x) >= h)
    if above.any():
        k = int(np.argmax(above))
        raise InputError(f"the runway surface rises above the axle (at {h:.4f} m) inside the tire circle at axle "
                         f"x = {x[k]:.4f} m; the model needs the surface below the axle: raise --axle-height or "
                         "move --from/--to", file=args.runway, key="--axle-height")
    r = results[args.model]
    if args.csv:
        cols = [x, np.full_like(x, h), r.vertical, r.drag, r.pressure, r.footprint_area, r.lost_volume_fraction,
                r.bottoming_vertical, r.bottoming_drag]
        _write_csv(args.csv, EXCURSION_HEADER, cols)
    if args.plot:
        from .plots.tire import excursion_figure

        excursion_figure(args.plot, x, results, profile, h, tire, units=args.units,
                         title=args.title)
    from .units import display

    lf, ff = display(args.units, "force")
    lx, fx = display(args.units, "length")
    say = _say(args.csv)
    say(f"Excursion of {tire.name} over {runway.name}: {len(x)} axle positions from {x0 * fx:.2f} to "
          f"{x1 * fx:.2f} {lx}, axle at {h * fx:.2f} {lx}")
    for name, res in results.items():
        mark = "*" if name == args.model else " "
        say(f" {mark}{name:<10} vertical {res.vertical.min() * ff:>10,.0f} .. {res.vertical.max() * ff:>10,.0f} {lf}"
              f"   drag {res.drag.min() * ff:>10,.0f} .. {res.drag.max() * ff:>10,.0f} {lf}")
    for path in (args.csv, args.plot):
        if path and path != "-":
            say(f"  wrote {path}")
    return 0


def _say(csv_path):
    """Print for people: to stderr when the CSV goes to stdout."""
    stream = sys.stderr if csv_path == "-" else sys.stdout
    return lambda text: print(text, file=stream)


FIGURE_TYPES = (".png", ".pdf", ".svg")


def _check_output(path, option, suffixes):
    """Fail before any work on an output path that cannot be written."""
    if not path or path == "-":
        return
    p = Path(path)
    if p.is_dir():
        raise InputError("is a folder; give a file name", file=str(p), key=option)
    if not p.parent.exists():
        raise InputError(f"the folder {str(p.parent)!r} does not exist", file=str(p), key=option)
    if option == "--plot" and p.suffix.lower() not in suffixes:
        raise InputError(f"cannot write a figure of type {p.suffix or '(none)'!r}; use one of "
                         f"{', '.join(suffixes)}", file=str(p), key=option)


def _write_csv(path, header, cols):
    import numpy as np

    data = np.column_stack(cols)
    if path == "-":
        np.savetxt(sys.stdout, data, delimiter=",", header=header, comments="", fmt="%.10g")
        return
    _check_output(path, "--csv", ())
    np.savetxt(Path(path), data, delimiter=",", header=header, comments="", fmt="%.10g")


# -- load-deflection --------------------------------------------------------
def cmd_load_deflection(args) -> int:
    import numpy as np

    from .tire import PneumaticTire, SpringTire, load_tire

    tire = load_tire(args.tire)
    top = _quantity(args.to, "length", "--to")
    if not 0 < top < tire.outside_radius:
        raise InputError(f"must be between 0 and the outside radius ({tire.outside_radius:.4f} m)", key="--to")
    step = _quantity(args.step, "length", "--step") if args.step else top / 200
    if not step > 0:
        raise InputError("must be greater than zero", key="--step")
    d = step * np.arange(int(np.floor(top / step + 1e-9)) + 1)
    _check_output(args.csv, "--csv", (".csv", ".txt"))
    _check_output(args.plot, "--plot", FIGURE_TYPES)
    p = PneumaticTire(tire).flat_curve(d)
    spring = SpringTire(tire)
    s = spring.load(d)
    if args.csv:
        _write_csv(args.csv, LOAD_DEFLECTION_HEADER,
                   [d, p.vertical, p.pressure, p.footprint_area, p.lost_volume_fraction, p.bottoming_vertical, s])
    if args.plot:
        from .plots.tire import load_deflection_figure

        load_deflection_figure(args.plot, d, p, spring.table, s, tire, units=args.units)
    from .units import display

    lf, ff = display(args.units, "force")
    lx, fx = display(args.units, "length")
    say = _say(args.csv)
    say(f"Flat-surface load-deflection of {tire.name}, 0 to {top * fx:.2f} {lx}:")
    for dd, label in ((tire.bottoming_deflection, "B_t"), (tire.bottomed_deflection, "B_b")):
        if dd <= top:
            f = PneumaticTire(tire).flat_curve([dd]).vertical[0]
            say(f"  at {label} = {dd * fx:.2f} {lx}: {f * ff:,.0f} {lf}")
    say("  spring table: " + ", ".join(f"({a * fx:.2f} {lx}, {b * ff:,.0f} {lf})" for a, b in spring.table))
    for path in (args.csv, args.plot):
        if path and path != "-":
            say(f"  wrote {path}")
    return 0


# -- check ------------------------------------------------------------------
def cmd_check(args) -> int:
    from .yamlio import load_yaml

    bad = 0
    for f in args.files:
        try:
            kind = _guess_kind(f, load_yaml)
            cases = _load_kind(kind, f)
            print(f"{f}: ok ({kind}{f', {cases} cases' if kind == 'sweep' else ''})")
        except InputError as exc:
            print(f"taxi-sim: error: {exc}", file=sys.stderr)
            bad += 1
    return 2 if bad else 0


def _guess_kind(path, load_yaml):
    sec = load_yaml(path)
    keys = set(sec.keys())
    if "base" in keys and "axes" in keys:
        return "sweep"
    if {"aircraft", "runway"} & keys:
        return "scenario"
    if "struts" in keys or "wheels" in keys:
        return "aircraft"
    if "outside_radius" in keys or "inflation_pressure" in keys:
        return "tire"
    if keys & {"points", "features", "csv", "left", "right", "length_unit"}:
        return "runway"
    raise InputError("cannot tell what kind of file this is (sweep, scenario, aircraft, tire or runway): it has none "
                     "of their keys", file=str(path))


def _load_kind(kind, path):
    if kind == "sweep":
        from .sweep import load_sweep

        sweep = load_sweep(path)
        return len(sweep.cases)
    if kind == "scenario":
        from .scenario import load_scenario
        from .simulation import build_model

        build_model(load_scenario(path))
    elif kind == "aircraft":
        from .aircraft import load_aircraft

        load_aircraft(path)
    elif kind == "tire":
        from .tire import load_tire

        load_tire(path)
    else:
        from .runway import load_runway

        load_runway(path)


# -- parser -----------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="taxi-sim", description=DESCRIPTION,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"taxi-sim {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    r = sub.add_parser("run", help="simulate a scenario and write its time history to MCAP",
                       description="Trim the aircraft at the start position, integrate the taxi run with "
                                   "adaptive RK45, stream the time history to MCAP and print a summary.")
    r.add_argument("scenario", help="scenario file (scenarios/*.yaml)")
    r.add_argument("--output", "-o", help="MCAP file to write (default: the scenario's output.path, else "
                                          "out/<scenario>-<tire model>.mcap); written as <name>.partial and renamed when the run ends")
    r.add_argument("--tire-model", help="pneumatic or spring (overrides the scenario)")
    r.add_argument("--rate", help="output sample rate, e.g. '1000 Hz' (overrides the scenario)")
    r.add_argument("--force", action="store_true",
                   help="replace an existing output file even if the run fails (by default a failed or interrupted "
                        "run goes to <name>.failed.mcap / <name>.interrupted.mcap and the existing file is kept)")
    r.add_argument("--quiet", "-q", action="store_true", help="no progress, no summary")
    r.add_argument("--units", choices=("us", "si"), default="us", help="units of the summary (default us)")
    r.set_defaults(func=cmd_run)

    e = sub.add_parser("excursion", help="fixed-axle excursion of one tire over a runway profile (paper Figs. 12-14)",
                       description="Move an axle at a fixed height across a profile and compute the tire loads. "
                                   "The CSV holds the chosen model (SI units); the plot shows both models. "
                                   "Lengths may carry units ('23.5 in', '99 m'); a bare number is metres.",
                       epilog="example: taxi-sim excursion aircraft/tires/c130-20.00-20.yaml runways/bump-6x3in.yaml "
                              "--axle-height '23.5 in' --from '99 m' --to '101.2 m' --step '0.25 in' --plot bump.png")
    e.add_argument("tire", help="tire file (aircraft/tires/*.yaml)")
    e.add_argument("runway", help="runway file (runways/*.yaml)")
    e.add_argument("--axle-height", required=True, help="axle height above the runway datum z = 0, e.g. '23.5 in'")
    e.add_argument("--from", dest="x_from", required=True, help="first axle x, e.g. '95 m' or '-40 in'")
    e.add_argument("--to", dest="x_to", required=True, help="last axle x")
    e.add_argument("--step", required=True, help="axle x increment, e.g. '0.25 in'")
    e.add_argument("--model", choices=("pneumatic", "spring"), default="pneumatic", help="model for the CSV")
    e.add_argument("--side", choices=("left", "right"), default="left", help="profile side, for runways that differ")
    e.add_argument("--csv", help="write the CSV here ('-' for standard output); SI units")
    e.add_argument("--plot", help="write the figure here (.png, .pdf, .svg)")
    e.add_argument("--title", help="figure title")
    e.add_argument("--units", choices=("us", "si"), default="us", help="units of plots and printed figures")
    e.set_defaults(func=cmd_excursion)

    d = sub.add_parser("load-deflection", help="flat-surface load-deflection curve of a tire (paper Fig. 15)",
                       description="The pneumatic model's vertical load on a flat surface against deflection, with "
                                   "the spring model's four-part table. The CSV is in SI units. Lengths may carry "
                                   "units ('14 in'); a bare number is metres.",
                       epilog="example: taxi-sim load-deflection aircraft/tires/c130-20.00-20.yaml --to '15 in' "
                              "--plot c130.png")
    d.add_argument("tire", help="tire file")
    d.add_argument("--to", required=True, help="largest deflection, e.g. '14 in'")
    d.add_argument("--step", help="deflection increment (default: --to / 200)")
    d.add_argument("--csv", help="write the CSV here ('-' for standard output); SI units")
    d.add_argument("--plot", help="write the figure here")
    d.add_argument("--units", choices=("us", "si"), default="us")
    d.set_defaults(func=cmd_load_deflection)

    c = sub.add_parser("check", help="validate input files without running",
                       description="Load and check scenario, aircraft, tire and runway files (the kind is told "
                                   "from the keys); a scenario is checked with its aircraft and runway, through "
                                   "the rigging of the gear.")
    c.add_argument("files", nargs="+")
    c.set_defaults(func=cmd_check)

    from . import cli_benchmark, cli_extra, cli_sweep

    cli_extra.add_commands(sub)
    cli_benchmark.add_benchmark_command(sub)
    cli_sweep.add_sweep_commands(sub)
    from . import cli_drop_test, cli_modes  # gear; the lead moves them into cli/
    cli_modes.register(sub)
    cli_drop_test.register(sub)
    return p


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except InputError as exc:
        print(f"taxi-sim: error: {exc}", file=sys.stderr)
        return 2
    except SimulationError as exc:
        print(f"taxi-sim: run failed: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("\ntaxi-sim: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
