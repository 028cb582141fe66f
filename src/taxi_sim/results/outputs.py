"""Output batches: the values of every signal (:mod:`taxi_sim.results.signals`) at sample times.

The forces at the sample states come from the compiled kernels
(:func:`taxi_sim.dynamics.compiled.evaluate`); :func:`assemble` turns them into
topic -> field -> ndarray by walking the signal table, so no field is
listed here.
"""

from __future__ import annotations

import numpy as np

from ..dynamics.compiled import evaluate
from ..kernels import tire as kt
from .signals import SIGNALS, expand, ident


class Batch:
    """What the signal getters read for B sample states, component-major: each signal is a contiguous row.

    Attributes: t, pos, vel, rel (positions - trim), each (n, B); acc (B, n) as
    evaluated; wheel (rows, nw, B), strut (rows, ns, B); x_nose, speed (B,);
    station_g, rigid_g (n_stations, B); n_air, piston_area, full_stroke.  A
    getter's row (``b.wheel[row, i]``) is a view, so a batch's fields are not
    copied one by one.
    """

    def __init__(self, model, trim_position, t, Y, acc, wheel, strut):
        n = model.n
        YT = np.ascontiguousarray(Y.T)
        self.t, self.pos, self.vel = t, YT[:n], YT[n:]
        self.rel = self.pos - trim_position[:, None]
        self.acc = acc
        self.wheel = np.ascontiguousarray(wheel.transpose(1, 2, 0))
        self.strut = np.ascontiguousarray(strut.transpose(1, 2, 0))
        self.n_air = model.n_air
        self.x_nose = model.motion.x(t)
        self.speed = model.motion.speed(t)
        S = model.S
        rigid = acc[:, :3] @ S[:, :3].T
        elastic = acc[:, 3:model.n_air] @ S[:, 3:].T
        self.rigid_g = np.ascontiguousarray((rigid / model.G0).T)
        self.station_g = np.ascontiguousarray(((rigid + elastic) / model.G0).T)       # Eq. A10
        self.piston_area = model.strut.piston_area
        self.full_stroke = model.strut.stroke


def batch(model, trim_position, t, Y, P=None):
    """Outputs at sample times t (B,) for states Y (B, 2n): topic -> field -> ndarray (B,).

    The extra key ``"_surface_above_axle"`` (B, n_wheels) is for the fault checks.
    """
    P = P if P is not None else model.packed()
    acc, w, s = evaluate(P, t, Y)
    model.counters.output_evaluations += len(t)
    return assemble(model, trim_position, t, Y, acc, w, s)


def assemble(model, trim_position, t, Y, acc, wheel, strut):
    """Outputs by topic and field from compiled forces at the sample states."""
    b = Batch(model, trim_position, t, Y, acc, wheel, strut)
    out: dict = {}
    for sig, i, _, topic, name in expand(model):
        out.setdefault(topic, {})[name] = np.ascontiguousarray(sig.get(b, i))
    out["_surface_above_axle"] = wheel[:, kt.ABOVE, :] > 0.5
    return out


_ident = ident  # compatibility

#: Field name -> description (compatibility for sinks; signals.describe(topic, field) is the interface).
DESCRIPTIONS = {s.name: s.description for s in SIGNALS if "{" not in s.name}
