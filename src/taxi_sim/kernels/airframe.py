"""The whole aircraft's right-hand side as one compiled loop over wheels and struts.

Equation numbers (A1-A9) are those of docs/aircraft-model.md.  The packed
parameters are named structures (NamedTuples of arrays and floats that numba
takes as they are); :func:`taxi_sim.dynamics.compiled.pack` builds them from a model.

State y = [positions, velocities] with positions (Z, theta, phi, q_1..q_m,
z_u1..z_uns) (A1).  Per evaluation: the tires first (each wheel's loads on
its strut's unsprung mass, A4), then each strut's force from its stroke,
stroke rate and tire drag (the strut law in :mod:`.strut`, A3), then the
airframe and modal equations (A6-A8) and the unsprung masses (A9).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from . import njit

from . import strut as strut_law
from .spd import factor_sub, solve_factored
from .tire import N_ROWS, pneumatic_one, spring_one
from .tiremoments import N_COLUMNS

# Rows of the per-strut output array (strut_out): the strut law's parts (strut.TOTAL..STOP) after
# stroke and stroke rate, then the sums of the strut's tire loads.
STRUT_ROWS = ("stroke", "stroke_rate", "strut_force", "air_force", "hydraulic_force", "friction_force",
              "stop_force", "tire_vertical", "tire_drag")
(R_STROKE, R_STROKE_RATE, R_FORCE, R_AIR, R_HYDRAULIC, R_FRICTION, R_STOP, R_TIRE_VERTICAL,
 R_TIRE_DRAG) = range(9)
N_STRUT_ROWS = 9
# Rows of the per-wheel output array (wheel_out): the tire kernel's N_ROWS, then wheel x, axle z, and the
# longitudinal ground forces of a roll (L3): rolling resistance and brake force (rearward +).
R_WHEEL_X, R_AXLE_Z, R_ROLLING, R_BRAKE = N_ROWS, N_ROWS + 1, N_ROWS + 2, N_ROWS + 3
N_WHEEL_ROWS = N_ROWS + 4
#: Kinds of longitudinal balance (L1): none (constant speed), thrust closes it (takeoff), brakes close it (landing).
LONG_NONE, LONG_THRUST, LONG_BRAKES = 0, 1, 2


class Airframe(NamedTuple):
    """Rigid and modal constants (A5-A8)."""

    T: np.ndarray                 # (n_struts, n_air): attachment displacement per airframe coordinate (A2)
    S: np.ndarray                 # (n_stations, n_air): station displacement per airframe coordinate (A10)
    mass: np.ndarray              # (n_air,): sprung mass, pitch and roll inertia, generalized masses
    omega: np.ndarray             # (n_modes,) [rad/s]
    zeta: np.ndarray              # (n_modes,) structural damping ratio (0 with damping off)
    aero_damping: np.ndarray      # (n_modes,) [kg/m] modal aerodynamic damping per unit speed (A8)
    modal_static: np.ndarray      # (n_modes,) modal load of the parked strut loads
    modal_lift: np.ndarray        # (n_modes,) generalized lift per unit lift (B8: lift over the wing nodes)
    sprung_weight: float          # [N]
    g: float                      # [m/s^2]
    half_rho: float               # 0.5 x air density [kg/m^3] (0 with aerodynamics off)
    wing_area: float
    chord: float
    cl: float
    cm: float
    cmq: float


class Gear(NamedTuple):
    """Struts (the strut law's SP and PIN) and their unsprung masses."""

    SP: np.ndarray
    PIN: np.ndarray
    rigging: np.ndarray           # (n_struts,) rigging length e (A2)
    unsprung_mass: np.ndarray
    damping: bool
    stiction: bool = True         # Karnopp stick-slip seal friction (S5); False: the smoothed law (trim)
    stick_D: np.ndarray = np.zeros((0, 0))  # (n_struts, n_struts) stick_matrix of the airframe (empty: computed)
    stick_work: np.ndarray = np.zeros((0, 0))  # stick()'s work arrays (stick_work; empty: made per call)
    stick_flags: np.ndarray = np.zeros((0, 0), dtype=np.int64)
    window: np.ndarray = np.zeros(0, dtype=np.int64)  # (n_struts,) strut_law.WINDOW_* held by the stepper (empty: state)


class Tires(NamedTuple):
    """Per-wheel tire constants and the runway profiles under the wheels."""

    spring: bool                  # True: point-contact spring model; False: pneumatic
    strut: np.ndarray             # (n_wheels,) int64 strut of each wheel
    offset_x: np.ndarray          # (n_wheels,) wheel x behind the nose gear [m] (negative aft)
    p_lo: np.ndarray              # (n_wheels,) int64 first vertex of the wheel's profile in px, pz
    p_hi: np.ndarray              # (n_wheels,) int64 one past its last vertex
    hint: np.ndarray              # (n_wheels,) int64 each wheel's last window start, an index of px (tire.window_start)
    px: np.ndarray                # every profile's vertices, concatenated, level beyond each end
    pz: np.ndarray
    crest: np.ndarray             # kernels.tireprofile.window_crests of each profile (concatenated like px)
    crest_span: float             # the window width those crests hold: 2 R0 of the largest tire
    coef: np.ndarray              # (8, n_wheels) pneumatic constants (R0, R_b/R0, area, volume, force scales,
                                  # P0 + Pa, Pa, carcass shift); spring: row 0 = R0
    nodes_d: np.ndarray           # (n_wheels, k) spring table
    nodes_f: np.ndarray
    slopes: np.ndarray
    max_lost: float
    gamma: float
    trough: np.ndarray = np.empty(0)  # kernels.tireprofile.window_troughs of each profile, concatenated like px
                                      # (-inf: no tables for that profile; empty: none at all)
    tables: np.ndarray = np.empty((0, N_COLUMNS))  # kernels.tiremoments.moment_tables likewise


class Motion(NamedTuple):
    """Nose-gear runway position and speed: piecewise constant acceleration from t[k] (M1)."""

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    a: np.ndarray


class Longitudinal(NamedTuple):
    """Loads of the prescribed roll's acceleration (L1-L5, docs/aircraft-model.md "Longitudinal loads")."""

    kind: int                     # LONG_NONE, LONG_THRUST or LONG_BRAKES
    mass: float                   # [kg] whole aircraft (airframe and unsprung masses)
    weight: float                 # [N]
    rolling: float                # rolling-resistance coefficient mu_r (all wheels)
    drag_area: float              # C_D S [m^2] (aerodynamic drag at the CG)
    thrust: float                 # [N] thrust of a landing roll (LONG_BRAKES; negative: reverse thrust)
    thrust_arm: float             # [m] thrust line above the CG (fixed to the airframe)
    friction: float               # tire-runway friction coefficient: brake force per wheel at most friction x F_v
    braked: np.ndarray            # (n_wheels,) 1.0 on braked wheels


class Packed(NamedTuple):
    """Everything the compiled right-hand side reads.

    It also holds work arrays the evaluations write (each wheel's window hint, the stick-slip
    solve's ``gear.stick_work``): one thread evaluates a Packed at a time (a run's integrator
    thread does all of its evaluations); another thread packs its own.
    """

    air: Airframe
    gear: Gear
    tires: Tires
    motion: Motion
    roll: Longitudinal


@njit(cache=True, inline='always')
def segment(M, t):
    """The motion segment k holding time t: the last k with M.t[k] <= t (bisection; 0 before the first)."""
    lo, hi = 0, M.t.shape[0]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if M.t[mid] <= t:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True, inline='always')
def kinematics(M, t):
    """Nose-gear x [m] and speed V [m/s] at time t (M1): exact piecewise-constant-acceleration motion."""
    k = segment(M, t)
    dt = t - M.t[k]
    return M.x[k] + M.v[k] * dt + 0.5 * M.a[k] * dt * dt, M.v[k] + M.a[k] * dt


@njit(cache=True, inline='always')
def roll_forces(L, accel, speed, qbar, lift, vertical):
    """Thrust T [N] and total brake force B [N] that make the prescribed acceleration (L1, L2).

    m a = T - D - R - B with D = q C_D S.  Takeoff: B = 0 and the thrust
    closes the balance with the rolling resistance of the quasi-static wheel
    loads, R = mu_r (W - L(V)) (engines do not follow the bumps); landing: T
    is given and the brakes close it with the rolling resistance of the
    wheels' vertical loads ``vertical`` (their sum), R = mu_r sum F_v, so the
    ground forces always sum to m a - T + D (held by an automatic brake).
    No rolling resistance standing still.
    """
    if L.kind == LONG_NONE:
        return 0.0, 0.0
    drag = qbar * L.drag_area
    if L.kind == LONG_THRUST:
        rolling = L.rolling * max(L.weight - lift, 0.0) if speed > 0.0 else 0.0
        return L.mass * accel + drag + rolling, 0.0
    rolling = L.rolling * vertical if speed > 0.0 else 0.0
    return L.thrust, L.thrust - drag - rolling - L.mass * accel


@njit(cache=True, inline='always')
def aero_loads(A, speed):
    """Taxi lift [N], pitching moment [N m] and pitch-damping coefficient [N m s] at speed V (A6, A7)."""
    qbar = A.half_rho * speed ** 2
    lift = qbar * A.wing_area * A.cl
    moment = qbar * A.wing_area * A.chord * A.cm
    pitch_damping = qbar * A.wing_area * A.chord * A.cmq * A.chord / (2.0 * speed) if speed > 0.0 else 0.0
    return lift, moment, pitch_damping


@njit(cache=True)
def forces(t, y, P, acc, wheel_out, strut_out, calls, nearest):
    """Accelerations ``acc`` (n,) at (t, y); wheel_out (N_WHEEL_ROWS, nw) and strut_out (N_STRUT_ROWS, ns).

    ``calls[0]`` is incremented once per tire-model call (one per wheel).  ``nearest`` False (a stage
    evaluation, see :func:`rhs_stage`): the pneumatic tire's deflection row is NaN, all else the same to
    the bit; a roll with longitudinal loads reads it (the contact height, L5) and is always full.
    """
    A, G, W, L = P.air, P.gear, P.tires, P.roll
    ns = A.T.shape[0]
    na = A.T.shape[1]
    nm = na - 3
    nw = W.strut.shape[0]
    n = na + ns
    M = P.motion
    k_seg = segment(M, t)
    accel = M.a[k_seg]
    x_nose, speed = kinematics(M, t)
    full = nearest or L.kind != LONG_NONE
    for i in range(ns):
        strut_out[R_TIRE_VERTICAL, i] = 0.0
        strut_out[R_TIRE_DRAG, i] = 0.0
    # tires (A4): each wheel on the profile under it
    drag_moment = 0.0
    braked_load = 0.0
    vertical = 0.0
    for w in range(nw):
        i = W.strut[w]
        xw = x_nose + W.offset_x[w]
        zw = y[na + i]
        lo = W.p_lo[w]  # the wheel's profile in the concatenated arrays (no view made per wheel)
        hi = W.p_hi[w]
        if W.spring:
            r = spring_one(W.px, W.pz, lo, hi, xw, zw, W.coef[0, w], W.nodes_d, W.nodes_f, W.slopes, w)
        else:
            r = pneumatic_one(W.px, W.pz, lo, hi, W.crest, W.crest_span, W.trough, W.tables, W.hint, w, xw, zw,
                              W.coef[0, w], W.coef[1, w], W.coef[2, w], W.coef[3, w], W.coef[4, w], W.coef[5, w],
                              W.coef[6, w], W.coef[7, w], W.max_lost, W.gamma, full)
        calls[0] += 1
        for k in range(N_ROWS):
            wheel_out[k, w] = r[k]
        wheel_out[R_WHEEL_X, w] = xw
        wheel_out[R_AXLE_Z, w] = zw
        strut_out[R_TIRE_VERTICAL, i] += r[0]
        strut_out[R_TIRE_DRAG, i] += r[1]
        drag_moment -= r[1] * (y[0] - zw)          # drag at axle height pitches the airframe (A7)
        vertical += max(r[0], 0.0)
        if L.braked[w] > 0.0:
            braked_load += max(r[0], 0.0)
    qbar = A.half_rho * speed ** 2
    lift = qbar * A.wing_area * A.cl
    # longitudinal ground forces of a roll (L1-L4): rolling resistance on every wheel, braking on the
    # braked ones in proportion to their vertical loads (limited by friction), all at the contact
    if L.kind != LONG_NONE:
        thrust, brake = roll_forces(L, accel, speed, qbar, lift, vertical)
        drag_moment -= thrust * L.thrust_arm                      # thrust line above the CG: nose down (L5)
        for w in range(nw):
            i = W.strut[w]
            fv = max(wheel_out[0, w], 0.0)
            roll = L.rolling * fv if speed > 0.0 else 0.0
            br = 0.0
            if L.braked[w] > 0.0 and braked_load > 0.0:
                br = brake * fv / braked_load
                cap = L.friction * fv
                br = min(max(br, -cap), cap)
            wheel_out[R_ROLLING, w] = roll
            wheel_out[R_BRAKE, w] = br
            strut_out[R_TIRE_DRAG, i] += roll + br
            zc = y[na + i] - W.coef[0, w] + wheel_out[8, w]       # contact height: axle - (R0 - deflection)
            drag_moment -= (roll + br) * (y[0] - zc)              # at the contact (L5)
        for i in range(ns):                                        # the unsprung masses' inertia (L4)
            strut_out[R_TIRE_DRAG, i] += G.unsprung_mass[i] * accel
            drag_moment -= G.unsprung_mass[i] * accel * (y[0] - y[na + i])
    else:
        for w in range(nw):
            wheel_out[R_ROLLING, w] = 0.0
            wheel_out[R_BRAKE, w] = 0.0
    # struts (A2, A3)
    for i in range(ns):
        za = 0.0
        za_v = 0.0
        for k in range(na):
            za += A.T[i, k] * y[k]
            za_v += A.T[i, k] * y[n + k]
        s = G.rigging[i] - (za - y[na + i])
        sd = y[n + na + i] - za_v
        wm = G.window[i] if G.window.shape[0] == ns else strut_law.WINDOW_STATE
        parts = strut_law.strut_parts(i, s, sd, strut_out[R_TIRE_DRAG, i], G.SP, G.PIN, G.damping, G.stiction, wm)
        for k in range(strut_law.N_OUT):                          # the strut law's parts (TOTAL..STOP)
            strut_out[R_FORCE + k, i] = parts[k]
        strut_out[R_STROKE, i] = s
        strut_out[R_STROKE_RATE, i] = sd
    lift, moment, pitch_damping = aero_loads(A, speed)
    # airframe generalized forces (A5-A7)
    for k in range(na):
        q = 0.0
        for i in range(ns):
            q += strut_out[R_FORCE, i] * A.T[i, k]
        acc[k] = q
    acc[0] += lift - A.sprung_weight
    for m in range(nm):                            # the lift spread over the wing nodes bends the wing (B8)
        acc[3 + m] += lift * A.modal_lift[m]
    acc[1] += moment + pitch_damping * y[n + 1] + drag_moment
    for k in range(na):
        acc[k] /= A.mass[k]
    # modes (A8): structural plus aerodynamic damping at the current speed
    for m in range(nm):
        mass, om = A.mass[3 + m], A.omega[m]
        zeta = A.zeta[m] + A.aero_damping[m] * speed / (2.0 * mass * om)
        acc[3 + m] -= A.modal_static[m] / mass
        acc[3 + m] -= 2.0 * zeta * om * y[n + 3 + m] + om ** 2 * y[3 + m]
    # unsprung masses (A9)
    for i in range(ns):
        acc[na + i] = (strut_out[R_TIRE_VERTICAL, i] - strut_out[R_FORCE, i]) / G.unsprung_mass[i] - A.g
    if G.stiction and G.damping:
        stick(A, G, y, acc, strut_out)


@njit(cache=True)
def stick_matrix(T, mass, unsprung_mass):
    """The stick-slip system's matrix diag(1/m_u) + C, C_ij = sum_k T_ik T_jk / M_k (S5), built once per pack."""
    ns = T.shape[0]
    na = T.shape[1]
    D = np.zeros((ns, ns))
    for i in range(ns):
        for j in range(ns):
            c = 0.0
            for k in range(na):
                c += T[i, k] * T[j, k] / mass[k]
            D[i, j] = c
        D[i, i] += 1.0 / unsprung_mass[i]
    return D


# Work arrays of the stick-slip solve (stick_work): after the ns rows of the Cholesky factor, one
# row each of sliding friction, breakout, need, friction and right-hand side; the flags hold the
# system's strut indices, each strut's state (free, sticking, sliding after all) and, in
# flags[F_CACHE, 0], which struts the factor in the work array is of (1 + their bit mask; 0: none), so
# that an evaluation with the same struts sticking as the last solve reuses it (the same factor to the
# bit: same rows of the same stick_D).  The work arrays therefore belong to the stick_D packed with them.
W_SLIDE, W_BREAKOUT, W_NEED, W_F, W_B = range(5)
W_ROWS = 5
F_INDEX, F_STATE, F_CACHE = range(3)
F_ROWS = 3
#: Most struts whose set fits the cache key's bit mask (more: the factor is made at every solve).
CACHE_STRUTS = 62
S_FREE, S_STICK, S_FIXED = 0, 1, 2


def stick_work(ns):
    """Fresh work arrays of :func:`stick` for ns struts: floats (ns + W_ROWS, ns), flags (F_ROWS, ns)."""
    return np.zeros((ns + W_ROWS, ns)), np.zeros((F_ROWS, ns), dtype=np.int64)


@njit(cache=True, inline='always')
def stick(A, G, y, acc, strut_out):
    """Karnopp stick-slip of the seal and bearing friction (S5): the friction of struts in the stick window.

    A strut whose stroke rate is inside the window (|s'| <= STICK_VELOCITY)
    gets the friction f that brings its stroke rate to zero, s'' = -s'/STICK_TIME,
    solved with every other sticking strut through the airframe:
    (diag(1/m_u) + C) f = s''_0 + s'/STICK_TIME, C_ij = sum_k T_ik T_jk / M_k,
    s''_0 the stroke accelerations without it.  A strut that would need more
    than its breakout F_s slides instead at -F_c sign (the tendency), the
    others solved again.  Adds f to the struts' forces and the accelerations.

    The system is symmetric positive definite and solved by Cholesky in G's
    work arrays (:mod:`.spd`, :func:`stick_work`): no allocation per evaluation.
    """
    ns = A.T.shape[0]
    na = A.T.shape[1]
    SP = G.SP
    work, flag = G.stick_work, G.stick_flags
    if work.shape[0] != ns + W_ROWS or flag.shape[0] != F_ROWS:  # a Gear built without them
        work, flag = np.zeros((ns + W_ROWS, ns)), np.zeros((F_ROWS, ns), dtype=np.int64)
    m = 0
    for i in range(ns):  # the arrays indexed in place: no row views (reference counts) when none sticks
        flag[F_STATE, i] = S_FREE
        work[ns + W_F, i] = 0.0
        sd = strut_out[R_STROKE_RATE, i]
        wm = G.window[i] if G.window.shape[0] == ns else strut_law.WINDOW_STATE
        if wm == strut_law.WINDOW_IN or (wm == strut_law.WINDOW_STATE and abs(sd) <= strut_law.STICK_VELOCITY):
            work[ns + W_SLIDE, i], work[ns + W_BREAKOUT, i] = strut_law.friction_levels(
                i, strut_out[R_STROKE, i], strut_out[R_TIRE_DRAG, i], SP)
            if work[ns + W_BREAKOUT, i] > 0.0 or work[ns + W_SLIDE, i] > 0.0:
                flag[F_STATE, i] = S_STICK
                m += 1
    if m == 0:
        return
    slide, breakout, need, f, b = work[ns + W_SLIDE], work[ns + W_BREAKOUT], work[ns + W_NEED], \
        work[ns + W_F], work[ns + W_B]
    idx, state = flag[F_INDEX], flag[F_STATE]
    # stroke accelerations without the sticking friction, and what it needs
    for i in range(ns):
        if state[i] == S_STICK:
            za = 0.0
            for k in range(na):
                za += A.T[i, k] * acc[k]
            need[i] = acc[na + i] - za + strut_out[R_STROKE_RATE, i] / strut_law.STICK_TIME
    cache = G.stick_D.shape[0] == ns and ns <= CACHE_STRUTS   # the factor kept only with the packed stick_D
    D = G.stick_D if G.stick_D.shape[0] == ns else stick_matrix(A.T, A.mass, G.unsprung_mass)
    for _ in range(ns):
        c = 0
        key = 1
        for i in range(ns):
            if state[i] == S_STICK:
                idx[c] = i
                c += 1
                key += 1 << i
        if c == 0:
            break
        for a in range(c):
            i = idx[a]
            b[a] = need[i]
            for j in range(ns):
                if state[j] == S_FIXED:
                    b[a] -= D[i, j] * f[j]
        if not (cache and flag[F_CACHE, 0] == key):
            flag[F_CACHE, 0] = 0
            factor_sub(D, idx, c, work)
            if cache:
                flag[F_CACHE, 0] = key
        solve_factored(work, c, b)
        worst, over = -1, 0.0
        for a in range(c):
            i = idx[a]
            f[i] = b[a]
            if abs(b[a]) - breakout[i] > over:
                worst, over = i, abs(b[a]) - breakout[i]
        if worst < 0:
            break
        state[worst] = S_FIXED                 # sliding after all: friction fixed at -F_c sign(tendency)
        f[worst] = slide[worst] if f[worst] > 0.0 else -slide[worst]
    for i in range(ns):
        if state[i] == S_FREE:
            continue
        strut_out[R_FRICTION, i] = f[i]
        strut_out[R_FORCE, i] += f[i]
        for k in range(na):
            acc[k] += f[i] * A.T[i, k] / A.mass[k]
        acc[na + i] -= f[i] / G.unsprung_mass[i]


@njit(cache=True)
def rhs(t, y, P, dydt, wheel_out, strut_out, calls):
    """dy/dt into ``dydt`` (every output of ``wheel_out`` and ``strut_out`` too)."""
    n = y.shape[0] // 2
    acc = dydt[n:]
    forces(t, y, P, acc, wheel_out, strut_out, calls, True)
    for k in range(n):
        dydt[k] = y[n + k]


@njit(cache=True)
def rhs_stage(t, y, P, dydt, wheel_out, strut_out, calls):
    """dy/dt for a Runge-Kutta stage (the step end's FSAL evaluation is full): no tire deflections (NaN rows)."""
    n = y.shape[0] // 2
    forces(t, y, P, dydt[n:], wheel_out, strut_out, calls, False)
    for k in range(n):
        dydt[k] = y[n + k]


@njit(cache=True, nogil=True)  # runs beside the writing (taxi_sim.dynamics.ahead)
def batch_forces(ts, Y, P, acc_out, wheel_out, strut_out):
    """Forces at many states: acc_out (B, n), wheel_out (B, N_WHEEL_ROWS, nw), strut_out (B, N_STRUT_ROWS, ns)."""
    calls = np.zeros(1, dtype=np.int64)
    for b in range(ts.shape[0]):
        forces(ts[b], Y[b], P, acc_out[b], wheel_out[b], strut_out[b], calls, True)


# Blocks of the tracked-quantity vector (peaks from the solution, see kernels.dopri): station
# accelerations [g], per strut vertical load, drag load, stroke, per wheel vertical load, deflection.
Q_BLOCKS = ("station_accel_g", "strut_vertical_N", "strut_drag_N", "strut_stroke_m", "wheel_vertical_N",
            "wheel_deflection_m")


def q_offsets(n_stations, n_struts, n_wheels):
    """Start of each Q block and the vector's length."""
    sizes = (n_stations, n_struts, n_struts, n_struts, n_wheels, n_wheels)
    starts = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    return {b: int(s) for b, s in zip(Q_BLOCKS, starts)}, int(starts[-1])


@njit(cache=True, inline='always')
def quantities(P, acc, wheel_out, strut_out, Q, rigid):
    """The tracked quantities Q (see Q_BLOCKS) and each station's rigid part ``rigid`` [g] (A10)."""
    S = P.air.S
    g = P.air.g
    nst = S.shape[0]
    na = S.shape[1]
    ns = strut_out.shape[1]
    nw = wheel_out.shape[1]
    for j in range(nst):
        r = S[j, 0] * acc[0] + S[j, 1] * acc[1] + S[j, 2] * acc[2]
        e = 0.0
        for k in range(3, na):
            e += S[j, k] * acc[k]
        Q[j] = (r + e) / g
        rigid[j] = r / g
    o = nst
    for i in range(ns):
        Q[o + i] = strut_out[R_TIRE_VERTICAL, i]
        Q[o + ns + i] = strut_out[R_TIRE_DRAG, i]
        Q[o + 2 * ns + i] = strut_out[R_STROKE, i]
    o += 3 * ns
    for w in range(nw):
        Q[o + w] = wheel_out[0, w]
        Q[o + nw + w] = wheel_out[8, w]

