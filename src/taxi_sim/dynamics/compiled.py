"""Packing a model for the compiled kernels, and Python-side calls of them.

:func:`pack` turns an :class:`~taxi_sim.dynamics.model.AircraftModel` into the named
structures of :mod:`taxi_sim.kernels.airframe` (built once per run or trim);
:func:`evaluate` evaluates the compiled forces at many states (output
sampling, trim, tests).  The physics itself is only in :mod:`taxi_sim.kernels`.
"""

from __future__ import annotations

import numpy as np

from .. import kernels
from ..kernels import airframe, dopri
from ..kernels import strut as strut_law
from ..kernels.airframe import N_STRUT_ROWS, N_WHEEL_ROWS
from ..kernels.tire import level_ends, window_crests

ENABLED = True


def pack_profiles(model, duration: float = 0.0):
    """Each wheel's profile (deduplicated by identity), concatenated: px, pz, p_lo, p_hi.

    Each is level beyond its ends far enough for every axle over [0, duration].
    """
    xn = [float(model.motion.x(0.0)), float(model.motion.x(duration))]
    reach = (min(xn) + float(model.wheel_offset_x.min()) - 10.0, max(xn) + 10.0)
    profiles, index, lo, hi, xs, zs = [], {}, [], [], [], []
    start = 0
    for y in model.wheel_y:
        prof = model.runway.profile_for(float(y))
        if id(prof) not in index:
            x, z = model.profile_arrays_for(prof)
            x, z = level_ends(x, z, reach)
            index[id(prof)] = (start, start + len(x))
            xs.append(x)
            zs.append(z)
            start += len(x)
            profiles.append(prof)
        a, b = index[id(prof)]
        lo.append(a)
        hi.append(b)
    return (np.ascontiguousarray(np.concatenate(xs)), np.ascontiguousarray(np.concatenate(zs)),
            np.array(lo, dtype=np.int64), np.array(hi, dtype=np.int64))


def pack_airframe(model) -> airframe.Airframe:
    """The rigid, modal and aerodynamic constants (A5-A8)."""
    ac = model.aircraft
    a = ac.aero
    aero = model.aero_on
    nm = model.n_modes
    modal_aero = np.array([getattr(m, "aero_damping_per_speed", 0.0) for m in ac.modes], dtype=float) \
        if (aero and model.damping) else np.zeros(nm)
    air = airframe.Airframe(
        T=np.ascontiguousarray(model.T, dtype=float), S=np.ascontiguousarray(model.S, dtype=float),
        mass=model.mass_air.astype(float).copy(), omega=model.omega.astype(float).copy(),
        zeta=model.zeta.astype(float).copy(), aero_damping=modal_aero,
        modal_static=np.asarray(model.modal_static_force, dtype=float).copy(),
        modal_lift=np.array([getattr(m, "lift_share", 0.0) for m in ac.modes], dtype=float),
        sprung_weight=float(model.sprung_mass * model.G0), g=float(model.G0),
        half_rho=0.5 * a.air_density if aero else 0.0, wing_area=float(a.wing_area), chord=float(a.mean_chord),
        cl=float(a.lift_coefficient), cm=float(a.pitching_moment_coefficient), cmq=float(a.pitch_damping_coefficient))
    return air


def profile_tables(model, px, pz, lo, hi, span):
    """The troughs and interior moment tables of each profile (kernels.tireprofile.profile_tables), concatenated like px.

    Only for the pneumatic model and profiles of more than ``kernels.PLAIN_SIZE`` vertices (a shorter
    one has too few vertices under a footprint to pay for loading the compiled preparation) and at most
    ``tiremoments.MAX_VERTICES`` (memory); a profile without tables has troughs of -inf (every
    element explicitly), and with none at all the arrays are empty.
    """
    from ..kernels.tireprofile import fill_profile_tables
    from ..kernels.tiremoments import MAX_VERTICES, N_COLUMNS

    spans = [(a, b) for a, b in sorted(set(zip(lo.tolist(), hi.tolist())))
             if kernels.PLAIN_SIZE < b - a <= MAX_VERTICES]
    if model.tire_model == "spring" or kernels.PYTHON or not spans:
        return np.empty(0), np.empty((0, N_COLUMNS))
    trough = np.full(len(px), -np.inf)
    tables = np.zeros((len(px), N_COLUMNS))
    for a, b in spans:
        fill_profile_tables(px[a:b], pz[a:b], span, trough[a:b], tables[a:b])
    return trough, tables


def profile_preparations(model, px, pz, lo, hi, span):
    """(crests, troughs, moment tables) of the packed profiles, prepared once per model and profiles.

    A run packs its model several times (the compiled code's warm-up, the trim, the stepper); the
    preparations depend only on the profiles' vertices, the window span and the tire model, so a
    later pack of the same ones reuses the arrays (the kernels only read them).
    """
    memo = model.__dict__.setdefault("_profile_preparations", [])
    for key, prepared in memo:
        if key[0] == (span, model.tire_model) and np.array_equal(key[1], lo) and np.array_equal(key[2], hi) \
                and np.array_equal(key[3], px) and np.array_equal(key[4], pz):
            return prepared
    crest = np.full(len(px), np.inf)  # no crest: every window whole (the spring model never reads it)
    if not (model.tire_model == "spring" or kernels.PYTHON):  # a plain-Python pass would cost more than it saves
        for a, b in sorted(set(zip(lo.tolist(), hi.tolist()))):  # each profile once
            crests = kernels.plain(window_crests) if b - a <= kernels.PLAIN_SIZE else window_crests
            crest[a:b] = crests(px[a:b], pz[a:b], span)
    prepared = (crest, *profile_tables(model, px, pz, lo, hi, span))
    del memo[:-1]  # the last two kinds of pack (a run's and its trim's) at most
    memo.append((((span, model.tire_model), lo.copy(), hi.copy(), px.copy(), pz.copy()), prepared))
    return prepared


def pack(model, duration: float = 0.0) -> airframe.Packed:
    """The model's parameters as the named structures the compiled functions take (for a run of ``duration``)."""
    from ..tire.pneumatic import GAMMA, MAX_LOST_VOLUME_FRACTION

    air = pack_airframe(model)
    work, flags = airframe.stick_work(model.n_struts)
    gear = airframe.Gear(SP=model.SP, PIN=model.PIN, rigging=np.asarray(model.rigging, dtype=float).copy(),
                         unsprung_mass=model.unsprung_mass.astype(float).copy(), damping=bool(model.damping),
                         stiction=bool(getattr(model, "stiction", True)),
                         stick_D=kernels.plain(airframe.stick_matrix)(air.T, air.mass,
                                                                      model.unsprung_mass.astype(float)),
                         stick_work=work, stick_flags=flags)
    nw = model.n_wheels
    tires = model.tires
    if model.tire_model == "pneumatic":
        k = tires.coefficients
        coef = np.vstack([k.R0, k.rb, k.area_scale, k.volume_scale, k.force_scale, k.p_abs0, k.p_amb, k.p_carcass])
        nd = nf = sl = np.zeros((nw, 2))
    else:
        coef = np.vstack([tires.outside_radius] + [np.zeros(nw)] * 7)
        nd, nf, sl = tires.nodes_d, tires.nodes_f, tires.slopes
    px, pz, lo, hi = pack_profiles(model, duration)
    crest_span = 2.0 * float(np.max(coef[0]))
    crest, trough, tables = profile_preparations(model, px, pz, lo, hi, crest_span)
    tp = airframe.Tires(spring=model.tire_model == "spring", strut=model.wheel_strut.astype(np.int64),
                        offset_x=model.wheel_offset_x.astype(float).copy(), p_lo=lo, p_hi=hi,
                        hint=np.zeros(nw, dtype=np.int64), px=px, pz=pz, crest=crest,
                        crest_span=crest_span,
                        coef=np.ascontiguousarray(coef), nodes_d=np.ascontiguousarray(nd, dtype=float),
                        nodes_f=np.ascontiguousarray(nf, dtype=float), slopes=np.ascontiguousarray(sl, dtype=float),
                        max_lost=MAX_LOST_VOLUME_FRACTION, gamma=GAMMA, trough=trough, tables=tables)
    mt, mx, mv, ma = model.motion.table()
    motion = airframe.Motion(t=mt, x=mx, v=mv, a=ma)
    roll = airframe.Longitudinal(**model.roll_constants())
    return airframe.Packed(air=air, gear=gear, tires=tp, motion=motion, roll=roll)


def evaluate(P, t, Y):
    """Compiled forces at states Y (B, 2n) and times t (B,): acc (B, n), wheel rows, strut rows."""
    t = np.ascontiguousarray(np.atleast_1d(t), dtype=float)
    Y = np.ascontiguousarray(np.atleast_2d(Y), dtype=float)
    B = len(t)
    n = Y.shape[1] // 2
    acc = np.empty((B, n))
    w = np.empty((B, N_WHEEL_ROWS, P.tires.strut.shape[0]))
    s = np.empty((B, N_STRUT_ROWS, P.gear.rigging.shape[0]))
    airframe.batch_forces(t, Y, P, acc, w, s)
    return acc, w, s


def rhs_function(P):
    """dy/dt(t, y) as a Python callable on the compiled right-hand side (for scipy's solvers in tests)."""
    wb = np.empty((N_WHEEL_ROWS, P.tires.strut.shape[0]))
    sb = np.empty((N_STRUT_ROWS, P.gear.rigging.shape[0]))
    calls = np.zeros(1, dtype=np.int64)

    def f(t, y):
        out = np.empty(len(y))
        airframe.rhs(float(t), np.ascontiguousarray(y, dtype=float), P, out, wb, sb, calls)
        return out

    f.calls = calls
    return f


__all__ = ["pack", "evaluate", "rhs_function", "airframe", "dopri", "strut_law"]
