"""Oleo-pneumatic strut force: the one implementation (compiled, scalar).

Stroke s is compression positive (0 = fully extended); stroke rate s' > 0 in
compression.  The force pushes the airframe up and the axle down.  Equation
numbers (S1-S6) are those of docs/aircraft-model.md, "Oleo strut".

- Air spring (S1): isothermal servicing fixes the reference state
  (p_ref, V_ref) at the static stroke s_ref; motion from there is polytropic:
  F_a = A_a [p_ref (V_ref / (V0 - A_a s))^n - p_atm],  V_ref = V0 - A_a s_ref.
  With s_ref = 0 and p_ref = p0 this is the law referenced to full extension.
- Orifice damping (S2): F_h = k(s) s'|s'|, k = rho A_h^3 / (2 (C_d A_n(s))^2);
  the orifice area A_n(s) from a metering-pin table (area piecewise linear in
  stroke, held beyond its ends), separate compression and rebound tables.
- Friction (S3): sliding F_c = F_seal + mu_b N, with N the bearing normal
  load from the drag load F_d at the axle: lower bearing F_d (L + b)/b, upper
  F_d L/b, so N = |F_d| (1 + 2 L/b), L = L0 - s (axle below the lower bearing),
  b = b0 + s (bearing spacing); Currey, Aircraft Landing Gear Design (AIAA 1988),
  Sec. 5.3.  In a run (S5, Karnopp 1985) the strut slides with -F_c sign(s')
  outside a window |s'| <= STICK_VELOCITY and sticks inside it: the friction
  is what holds the stroke (solved with the airframe, kernels.airframe), up to
  the breakout F_s = F_breakout + mu_b N; :func:`strut_force` (the drop test,
  standalone uses) smooths the sliding law instead, F_c tanh(s'/v_f).
- Stops (S4): linear springs beyond s = 0 and s = stroke, with damping.
"""

from __future__ import annotations

import math

import numpy as np

from . import njit

#: Stroke-rate scale [m/s] over which friction builds up (tanh smoothing of Coulomb friction).
FRICTION_VELOCITY = 0.05
#: Damping ratio of the top-out and bottoming stops, on the unsprung mass.
STOP_DAMPING_RATIO = 0.3
#: The air law is held beyond this fraction of the stroke that would compress the gas to nothing.
MAX_AIR_FRACTION = 0.98
#: Smallest bearing spacing [m] used in the bearing-load lever arm (guards b -> 0).
MIN_BEARING_SPACING = 1e-3
#: Karnopp's window (S5): below this stroke rate [m/s] a strut may stick.
STICK_VELOCITY = 0.005
#: Time constant [s] with which a sticking strut's stroke rate is brought to zero (S5).
STICK_TIME = 0.02
#: Which side of the stick window a strut's friction takes (S5): by its stroke rate (WINDOW_STATE), or held
#: by the stepper for one step (inside; outside sliding with s' > 0; outside with s' < 0).
WINDOW_STATE, WINDOW_IN, WINDOW_OUT_UP, WINDOW_OUT_DOWN = 0, 1, 2, 3

# Rows of the per-strut parameter array SP (rows x n_struts).
(STROKE, AREA, V0, P_REF, S_REF, EXPONENT, P_ATM, MAX_AIR, K_STOP, C_STOP, SEAL, MU_BEARING,
 BEARING_SPACING, AXLE_BELOW_BEARING, N_PIN, OIL_AH3, DISCHARGE, BREAKOUT, PIN_PER_STEP) = range(19)
N_PARAMS = 19
# Rows of the metering-pin array PIN (n_struts x 3 x n_points): stroke [m], orifice areas [m^2].
PIN_STROKE, PIN_AREA_COMPRESSION, PIN_AREA_REBOUND = range(3)
# Entries of the output vector filled by strut_force.
TOTAL, AIR, HYDRAULIC, FRICTION, STOP = range(5)
N_OUT = 5


@njit(cache=True, inline='always')
def _pin_area(PIN, i, row, n, per_step, x):
    """Orifice area of strut i's metering-pin table (row ``row``) at stroke x (S2): piecewise linear, held beyond the ends.

    The interval is found from a guess, ``per_step`` (x - x_0) with per_step = (n - 1) / (x_n-1 - x_0) (exact for
    evenly spaced points, as pins are usually given), then walked to the one interval with
    x_lo <= x < x_lo+1: the same interval as a bisection, so the same area to the bit, whatever the spacing.
    """
    if n == 1 or x <= PIN[i, PIN_STROKE, 0]:
        return PIN[i, row, 0]
    if x >= PIN[i, PIN_STROKE, n - 1]:
        return PIN[i, row, n - 1]
    g = (x - PIN[i, PIN_STROKE, 0]) * per_step
    lo = int(g) if 0.0 <= g < n - 1 else (0 if g < 0.0 else n - 2)   # (a NaN stroke: n - 2, a NaN area)
    while lo > 0 and PIN[i, PIN_STROKE, lo] > x:
        lo -= 1
    while lo < n - 2 and PIN[i, PIN_STROKE, lo + 1] <= x:
        lo += 1
    x0 = PIN[i, PIN_STROKE, lo]
    w = (x - x0) / (PIN[i, PIN_STROKE, lo + 1] - x0)
    return PIN[i, row, lo] + w * (PIN[i, row, lo + 1] - PIN[i, row, lo])


@njit(cache=True, inline='always')
def air_force(i, s, SP):
    """Air-spring force [N] of strut i at stroke s (S1)."""
    area = SP[AREA, i]
    v0 = SP[V0, i]
    s_air = min(s, SP[MAX_AIR, i])
    v_ref = v0 - area * SP[S_REF, i]
    return area * (SP[P_REF, i] * (v_ref / (v0 - area * s_air)) ** SP[EXPONENT, i] - SP[P_ATM, i])


@njit(cache=True, inline='always')
def friction_levels(i, s, drag, SP):
    """Sliding friction F_c and breakout F_s [N] of strut i at stroke s under the axle drag load (S3, S5)."""
    normal = 0.0
    if SP[MU_BEARING, i] > 0.0:
        b = max(SP[BEARING_SPACING, i] + s, MIN_BEARING_SPACING)
        lever = max(SP[AXLE_BELOW_BEARING, i] - s, 0.0)
        normal = abs(drag) * (1.0 + 2.0 * lever / b)
    bearing = SP[MU_BEARING, i] * normal
    return SP[SEAL, i] + bearing, SP[BREAKOUT, i] + bearing


@njit(cache=True, inline='always')
def strut_parts(i, s, sd, drag, SP, PIN, damping, sliding, window=WINDOW_STATE):
    """The strut law (S1-S5), the one implementation: (total, air, hydraulic, friction, stop) [N] of strut i.

    ``sliding`` False: the smoothed friction F_c tanh(s'/v_f) (S3); True: Karnopp's sliding friction
    (S5), F_c sign(s') outside the stick window (``window``: by the stroke rate, or held by the
    stepper), 0 inside it.  Compiled inline into its callers (no array crosses a call).
    """
    air = air_force(i, s, SP)
    over = s - SP[STROKE, i]
    stop = 0.0
    if s < 0.0:
        stop = SP[K_STOP, i] * s
    elif over > 0.0:
        stop = SP[K_STOP, i] * over
    hyd = 0.0
    fric = 0.0
    if damping:
        n = int(SP[N_PIN, i])
        row = PIN_AREA_COMPRESSION if sd >= 0.0 else PIN_AREA_REBOUND
        a = _pin_area(PIN, i, row, n, SP[PIN_PER_STEP, i], s)
        hyd = SP[OIL_AH3, i] / (2.0 * (SP[DISCHARGE, i] * a) ** 2) * sd * abs(sd)      # S2
        if sliding:                                                                     # S5
            side = 0
            if window == WINDOW_STATE:
                if abs(sd) > STICK_VELOCITY:
                    side = 1 if sd > 0.0 else -1
            elif window == WINDOW_OUT_UP:
                side = 1
            elif window == WINDOW_OUT_DOWN:
                side = -1
            if side != 0:                       # inside the window the caller solves the friction
                slide, _ = friction_levels(i, s, drag, SP)
                fric = slide if side > 0 else -slide
        else:                                                                           # S3
            slide, _ = friction_levels(i, s, drag, SP)
            fric = slide * math.tanh(sd / FRICTION_VELOCITY)
        if s < 0.0 or over > 0.0:
            stop += SP[C_STOP, i] * sd
    return air + hyd + fric + stop, air, hyd, fric, stop


@njit(cache=True, inline='always')
def _into(parts, out):
    total, air, hyd, fric, stop = parts
    out[TOTAL] = total
    out[AIR] = air
    out[HYDRAULIC] = hyd
    out[FRICTION] = fric
    out[STOP] = stop
    return total


@njit(cache=True, inline='always')
def strut_force(i, s, sd, drag, SP, PIN, damping, out):
    """Force of strut i at stroke s, stroke rate sd and axle drag load drag; parts into out[0:5].

    Returns the total [N] (also out[TOTAL]).  ``damping`` False turns off the
    orifice, friction and stop damping (energy tests).  Friction is the
    smoothed sliding law F_c tanh(s'/v_f) (S3).
    """
    return _into(strut_parts(i, s, sd, drag, SP, PIN, damping, False), out)


@njit(cache=True, inline='always')
def strut_force_sliding(i, s, sd, drag, SP, PIN, damping, out, window=WINDOW_STATE):
    """:func:`strut_force` with Karnopp's sliding friction (S5): F_c sign(s') outside the stick window, 0 inside.

    Inside the window the caller solves the friction that holds the stroke
    (kernels.airframe) and limits it to the breakout of :func:`friction_levels`.
    """
    return _into(strut_parts(i, s, sd, drag, SP, PIN, damping, True, window), out)


@njit(cache=True)
def strut_force_many(i, s, sd, drag, SP, PIN, damping, out):
    """strut_force over arrays s, sd, drag (shape (B,)); out (5, B)."""
    tmp = np.empty(N_OUT)
    for b in range(s.shape[0]):
        strut_force(i, s[b], sd[b], drag[b], SP, PIN, damping, tmp)
        for k in range(N_OUT):
            out[k, b] = tmp[k]


def pack_struts(struts, static_force):
    """Per-strut parameters (SP, PIN) of ``struts`` (aircraft.Strut), built once per model.

    ``static_force`` [N] (one per strut, the parked oleo loads) sets the
    isothermal reference state of struts serviced that way and the default
    stop stiffness.
    """
    ns = len(struts)
    static_force = np.asarray(static_force, dtype=float)
    tables = []
    for st in struts:
        o = st.oleo
        pin = getattr(o, "metering_pin", None)
        if pin:
            xs = np.array([p[0] for p in pin], dtype=float)
            a_c = np.array([p[1] for p in pin], dtype=float)
            a_r = np.array([p[2] if len(p) > 2 and p[2] is not None else
                            (o.rebound_orifice_area or p[1]) for p in pin], dtype=float)
        else:
            xs = np.zeros(1)
            a_c = np.array([o.orifice_area])
            a_r = np.array([o.rebound_orifice_area or o.orifice_area])
        tables.append((xs, a_c, a_r))
    n_max = max(len(t[0]) for t in tables)
    PIN = np.zeros((ns, 3, n_max))
    SP = np.zeros((N_PARAMS, ns))
    for i, (st, (xs, ac, ar)) in enumerate(zip(struts, tables)):
        o = st.oleo
        n = len(xs)
        PIN[i, PIN_STROKE, :n], PIN[i, PIN_AREA_COMPRESSION, :n], PIN[i, PIN_AREA_REBOUND, :n] = xs, ac, ar
        PIN[i, PIN_AREA_COMPRESSION:, n:] = 1.0      # unused columns: finite areas
        SP[N_PIN, i] = n
        SP[PIN_PER_STEP, i] = (n - 1) / (xs[-1] - xs[0]) if n > 1 and xs[-1] > xs[0] else 0.0  # _pin_area's guess
        SP[OIL_AH3, i] = o.oil_density * o.hydraulic_area ** 3     # k = rho A_h^3 / (2 (C_d A_n)^2), S2
        SP[DISCHARGE, i] = o.discharge_coefficient
        p0 = o.air_pressure_extended + o.atmospheric_pressure
        SP[STROKE, i], SP[AREA, i], SP[V0, i] = o.stroke, o.piston_area, o.air_volume_extended
        SP[EXPONENT, i], SP[P_ATM, i] = o.polytropic_exponent, o.atmospheric_pressure
        SP[MAX_AIR, i] = MAX_AIR_FRACTION * o.air_volume_extended / o.piston_area
        if getattr(o, "servicing", "extended") == "isothermal":
            s_ref = o.stroke_at_air_force(static_force[i])     # p V = const from full extension
            SP[S_REF, i] = s_ref
            SP[P_REF, i] = p0 * o.air_volume_extended / (o.air_volume_extended - o.piston_area * s_ref)
        else:
            SP[S_REF, i], SP[P_REF, i] = 0.0, p0
        k_stop = o.stop_stiffness if o.stop_stiffness else 50.0 * max(static_force[i], 1.0) / o.stroke
        SP[K_STOP, i] = k_stop
        SP[C_STOP, i] = 2.0 * STOP_DAMPING_RATIO * math.sqrt(k_stop * st.unsprung_mass)
        SP[SEAL, i] = o.seal_friction
        breakout = getattr(o, "breakout_friction", None)
        SP[BREAKOUT, i] = o.seal_friction if breakout is None else breakout
        SP[MU_BEARING, i] = getattr(o, "bearing_friction_coefficient", 0.0)
        SP[BEARING_SPACING, i] = getattr(o, "bearing_spacing_extended", 0.0)
        SP[AXLE_BELOW_BEARING, i] = getattr(o, "axle_below_bearing_extended", 0.0)
    return SP, PIN
