"""The whole right-hand side and a Dormand-Prince stepper, compiled with numba.

The same physics as :meth:`taxi_sim.model.AircraftModel.evaluate` (the numpy
reference, which tests compare this against), fused into one loop over
struts and wheels, and the same method as ``scipy.integrate.RK45``
(Dormand-Prince 5(4) with local extrapolation, the same step-size control and
the same 4th-order dense output), stepping and sampling without going back to
Python between steps.

Coefficients: J. R. Dormand, P. J. Prince, "A family of embedded Runge-Kutta
formulae", J. Comp. Appl. Math. 6 (1980); dense output after L. F. Shampine,
"Some practical Runge-Kutta formulas", Math. Comp. 46 (1986), as given in
Hairer, Norsett & Wanner, Solving ODEs I, Sec. II.6.
"""

from __future__ import annotations

import math

import numpy as np

from .tire.kernels import HAVE_NUMBA, N_ROWS, njit, pneumatic_one, spring_one

ENABLED = HAVE_NUMBA

# Dormand-Prince 5(4) tableau.
DP_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0])
DP_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]])
DP_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
DP_E = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
DP_P = np.array([
    [1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0.0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
    [0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]])
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0

# Indices into the scalar parameter vector.
(S_START_X, S_SPEED, S_SPRUNG_WEIGHT, S_LIFT, S_AERO_MOMENT, S_PITCH_DAMPING, S_G, S_DAMPING, S_TIRE_MODEL,
 S_MAX_LOST, S_GAMMA, S_FRICTION_V) = range(12)
# Rows of the strut parameter array.
(P_STROKE, P_AREA, P_VOLUME, P_P0, P_PATM, P_EXP, P_MAX_AIR, P_KC, P_KR, P_FRICTION, P_KSTOP, P_CSTOP,
 P_RIG, P_MU) = range(14)
# Rows of the strut output array.
STRUT_ROWS = ("stroke", "stroke_rate", "strut_force", "air_force", "hydraulic_force", "friction_force",
              "stop_force")


def pack(model):
    """The model's parameters as the tuple the compiled functions take (built once per run)."""
    from .gear import FRICTION_VELOCITY
    from .tire.pneumatic import GAMMA, MAX_LOST_VOLUME_FRACTION

    c = model.strut
    sc = np.zeros(12)
    sc[S_START_X], sc[S_SPEED] = model.start_x, model.speed
    sc[S_SPRUNG_WEIGHT] = model.sprung_mass * 9.80665
    sc[S_LIFT], sc[S_AERO_MOMENT], sc[S_PITCH_DAMPING] = model.lift, model.aero_moment, model.pitch_damping
    sc[S_G], sc[S_DAMPING] = 9.80665, 1.0 if model.damping else 0.0
    sc[S_TIRE_MODEL] = 0.0 if model.tire_model == "pneumatic" else 1.0
    sc[S_MAX_LOST], sc[S_GAMMA], sc[S_FRICTION_V] = MAX_LOST_VOLUME_FRACTION, GAMMA, FRICTION_VELOCITY
    strut = np.vstack([c.stroke, c.piston_area, c.air_volume, c.p0_abs, c.p_atm, c.exponent, c.max_air_stroke,
                       c.k_compression, c.k_rebound, c.seal_friction, c.stop_stiffness, c.stop_damping,
                       model.rigging, model.unsprung_mass])
    modal = np.vstack([model.mass_air[3:], model.omega, model.zeta, model.modal_static_force]) \
        if model.n_modes else np.zeros((4, 0))
    tires = model.tires
    nw = model.n_wheels
    if model.tire_model == "pneumatic":
        k = tires.coefficients
        tire_p = np.vstack([k.R0, k.rb, k.area_scale, k.volume_scale, k.force_scale, k.p_abs0, k.p_amb, k.p_carcass])
        nd = nf = sl = np.zeros((nw, 2))
    else:
        tire_p = np.vstack([tires.outside_radius] + [np.zeros(nw)] * 7)
        nd, nf, sl = tires.nodes_d, tires.nodes_f, np.ascontiguousarray(tires.slopes)
    runway = model.runway
    side = np.array([0 if runway.profile_for(y) is runway.left else 1 for y in model.wheel_y], dtype=np.int64)
    (lx, lz), (rx, rz) = model.profile_arrays["left"], model.profile_arrays["right"]
    return (sc, np.ascontiguousarray(model.T), np.ascontiguousarray(model.S), model.mass_air.copy(), modal,
            strut, model.wheel_strut.astype(np.int64), side, model.wheel_offset_x.copy(), tire_p,
            np.ascontiguousarray(nd), np.ascontiguousarray(nf), sl, lx, lz, rx, rz)


@njit(cache=True)
def forces(t, y, P, acc, wheel_out, strut_out):
    """Accelerations ``acc`` (n,) at (t, y); per-wheel tire rows and per-strut force rows filled too."""
    (sc, T, S, mass_air, modal, strut, wheel_strut, side, offset_x, tire_p, nd, nf, sl, pxl, pzl, pxr, pzr) = P
    ns = T.shape[0]
    na = T.shape[1]
    nm = na - 3
    nw = wheel_strut.shape[0]
    n = na + ns
    damping = sc[S_DAMPING] > 0.5
    # strut strokes and forces
    for i in range(ns):
        za = 0.0
        za_v = 0.0
        for k in range(na):
            za += T[i, k] * y[k]
            za_v += T[i, k] * y[n + k]
        s = strut[P_RIG, i] - (za - y[na + i])
        sd = y[n + na + i] - za_v
        s_air = min(s, strut[P_MAX_AIR, i])
        v0 = strut[P_VOLUME, i]
        area = strut[P_AREA, i]
        air = area * (strut[P_P0, i] * (v0 / (v0 - area * s_air)) ** strut[P_EXP, i] - strut[P_PATM, i])
        over = s - strut[P_STROKE, i]
        stop = 0.0
        if s < 0.0:
            stop = strut[P_KSTOP, i] * s
        elif over > 0.0:
            stop = strut[P_KSTOP, i] * over
        hyd = 0.0
        fric = 0.0
        if damping:
            kd = strut[P_KC, i] if sd >= 0.0 else strut[P_KR, i]
            hyd = kd * sd * abs(sd)
            fric = strut[P_FRICTION, i] * math.tanh(sd / sc[S_FRICTION_V])
            if s < 0.0 or over > 0.0:
                stop += strut[P_CSTOP, i] * sd
        strut_out[0, i] = s
        strut_out[1, i] = sd
        strut_out[2, i] = air + hyd + fric + stop
        strut_out[3, i] = air
        strut_out[4, i] = hyd
        strut_out[5, i] = fric
        strut_out[6, i] = stop
    # tires
    x_nose = sc[S_START_X] + sc[S_SPEED] * t
    spring = sc[S_TIRE_MODEL] > 0.5
    for i in range(na):
        acc[i] = 0.0
    for i in range(ns):
        acc[na + i] = 0.0  # collects the tire loads of the strut
    drag_moment = 0.0
    for w in range(nw):
        i = wheel_strut[w]
        xw = x_nose + offset_x[w]
        zw = y[na + i]
        if side[w] == 0:
            px, pz = pxl, pzl
        else:
            px, pz = pxr, pzr
        if spring:
            r = spring_one(px, pz, xw, zw, tire_p[0, w], nd[w], nf[w], sl[w])
        else:
            r = pneumatic_one(px, pz, xw, zw, tire_p[0, w], tire_p[1, w], tire_p[2, w], tire_p[3, w], tire_p[4, w],
                              tire_p[5, w], tire_p[6, w], tire_p[7, w], sc[S_MAX_LOST], sc[S_GAMMA])
        for k in range(N_ROWS):
            wheel_out[k, w] = r[k]
        acc[na + i] += r[0]
        drag_moment -= r[1] * (y[0] - zw)
    # airframe generalized forces
    for k in range(na):
        q = 0.0
        for i in range(ns):
            q += strut_out[2, i] * T[i, k]
        acc[k] = q
    acc[0] += sc[S_LIFT] - sc[S_SPRUNG_WEIGHT]
    acc[1] += sc[S_AERO_MOMENT] + sc[S_PITCH_DAMPING] * y[n + 1] + drag_moment
    for k in range(na):
        acc[k] /= mass_air[k]
    for m in range(nm):
        acc[3 + m] -= modal[3, m] / modal[0, m]
        acc[3 + m] -= 2.0 * modal[2, m] * modal[1, m] * y[n + 3 + m] + modal[1, m] ** 2 * y[3 + m]
    for i in range(ns):
        acc[na + i] = (acc[na + i] - strut_out[2, i]) / strut[P_MU, i] - sc[S_G]


@njit(cache=True)
def rhs(t, y, P, dydt, wheel_out, strut_out):
    """dy/dt into ``dydt``."""
    n = y.shape[0] // 2
    acc = dydt[n:]
    forces(t, y, P, acc, wheel_out, strut_out)
    for k in range(n):
        dydt[k] = y[n + k]


@njit(cache=True)
def _rms(x):
    s = 0.0
    for v in x:
        s += v * v
    return math.sqrt(s / x.shape[0])


@njit(cache=True)
def initial_step(t0, y0, f0, t_end, max_step, rtol, atol, P, wheel_out, strut_out):
    """The starting step of scipy's RK45 (Hairer, Norsett & Wanner, Sec. II.4)."""
    n = y0.shape[0]
    scale = atol + np.abs(y0) * rtol
    d0 = _rms(y0 / scale)
    d1 = _rms(f0 / scale)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t_end - t0)
    y1 = y0 + h0 * f0
    f1 = np.empty(n)
    rhs(t0 + h0, y1, P, f1, wheel_out, strut_out)
    d2 = _rms((f1 - f0) / scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 5.0)
    return min(100 * h0, h1, t_end - t0, max_step)


@njit(cache=True)
def dopri5(t, y, f, h_abs, t_end, rtol, atol, max_step, P, sample_t, k_sample, Y_out, soft_limit, max_steps,
           counts, wheel_out, strut_out, K, A, B, C, E, Pd):
    """Advance with Dormand-Prince 5(4) until t_end, ``max_steps`` steps, or ``soft_limit`` samples written.

    ``y`` and ``f`` (the state and its derivative) are updated in place;
    states at ``sample_t[k_sample:]`` are written into rows of ``Y_out``
    from each step's dense output (``Y_out`` must hold ``soft_limit`` plus
    the samples of one step).  ``counts`` accumulates [steps, evaluations,
    rejected steps].

    Returns
    -------
    t, h_abs, k_sample, written, status
        status 1 finished, 0 more to do, -1 step too small, -2 non-finite state.
    """
    n = y.shape[0]
    y_new = np.empty(n)
    f_new = np.empty(n)
    yi = np.empty(n)
    n_samples = sample_t.shape[0]
    written = 0
    for _ in range(max_steps):
        if t >= t_end:
            return t, h_abs, k_sample, written, 1
        min_step = 10.0 * (np.nextafter(t, np.inf) - t)
        h_abs = min(max(h_abs, min_step), max_step)
        rejected = False
        while True:
            if h_abs < min_step:
                return t, h_abs, k_sample, written, -1
            t_new = t + h_abs
            if t_new > t_end:
                t_new = t_end
            h = t_new - t
            h_abs = abs(h)
            for k in range(n):
                K[0, k] = f[k]
            for s in range(1, 6):
                for k in range(n):
                    acc = 0.0
                    for j in range(s):
                        acc += A[s, j] * K[j, k]
                    yi[k] = y[k] + h * acc
                rhs(t + C[s] * h, yi, P, K[s], wheel_out, strut_out)
                counts[1] += 1
            for k in range(n):
                acc = 0.0
                for j in range(6):
                    acc += B[j] * K[j, k]
                y_new[k] = y[k] + h * acc
            rhs(t + h, y_new, P, f_new, wheel_out, strut_out)
            counts[1] += 1
            finite = True
            err2 = 0.0
            for k in range(n):
                K[6, k] = f_new[k]
                if not math.isfinite(y_new[k]):
                    finite = False
                e = 0.0
                for j in range(7):
                    e += E[j] * K[j, k]
                sc_k = atol + max(abs(y[k]), abs(y_new[k])) * rtol
                err2 += (h * e / sc_k) ** 2
            if not finite:
                return t, h_abs, k_sample, written, -2
            error_norm = math.sqrt(err2 / n)
            if error_norm < 1.0:
                factor = MAX_FACTOR if error_norm == 0.0 else min(MAX_FACTOR, SAFETY * error_norm ** -0.2)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            h_abs *= max(MIN_FACTOR, SAFETY * error_norm ** -0.2)
            rejected = True
            counts[2] += 1
        # dense output (Shampine's 4th-order interpolant) at the sample times inside (t, t_new]
        while k_sample < n_samples and sample_t[k_sample] <= t_new:
            x = (sample_t[k_sample] - t) / h
            x2 = x * x
            for k in range(n):
                q = 0.0
                for j in range(7):
                    q += K[j, k] * (Pd[j, 0] * x + Pd[j, 1] * x2 + Pd[j, 2] * x2 * x + Pd[j, 3] * x2 * x2)
                Y_out[written, k] = y[k] + h * q
            k_sample += 1
            written += 1
        t = t_new
        for k in range(n):
            y[k] = y_new[k]
            f[k] = f_new[k]
        counts[0] += 1
        if written >= soft_limit:
            break
    return t, h_abs, k_sample, written, 1 if t >= t_end else 0


@njit(cache=True)
def batch_outputs(ts, Y, P, acc_out, wheel_out, strut_out):
    """Forces at many sample states: acc_out (B, n), wheel_out (B, N_ROWS, nw), strut_out (B, 7, ns)."""
    for b in range(ts.shape[0]):
        forces(ts[b], Y[b], P, acc_out[b], wheel_out[b], strut_out[b])
