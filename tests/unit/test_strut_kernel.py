"""The strut force law (taxi_sim.kernels.strut), against its equations S1-S4 written out here."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from taxi_sim.aircraft import Oleo, Strut
from taxi_sim.kernels import strut as K

IN, LBF, PSI = 0.0254, 4.4482216152605, 6894.757293168361
P_ATM = 101325.0

OLEO = Oleo(stroke=20 * IN, piston_area=35 * IN ** 2, air_volume_extended=765 * IN ** 3,
            air_pressure_extended=490 * PSI, polytropic_exponent=1.3, hydraulic_area=35 * IN ** 2,
            orifice_area=0.23 * IN ** 2, rebound_orifice_area=0.14 * IN ** 2, seal_friction=1200 * LBF)
STATIC = 60000 * LBF


def force(oleo, s, sd, drag=0.0, static=STATIC, damping=True, mu=800.0):
    SP, PIN = K.pack_struts([Strut("s", 0.0, 0.0, mu, oleo)], [static])
    out = np.empty(K.N_OUT)
    K.strut_force(0, s, sd, drag, SP, PIN, damping, out)
    return out


def orifice(oleo, area, sd):
    return oleo.oil_density * oleo.hydraulic_area ** 3 / (2 * (oleo.discharge_coefficient * area) ** 2) * sd * abs(sd)


@pytest.mark.parametrize("s, sd", [(0.05, 0.3), (0.3, -0.7), (0.45, 1.5), (0.2, 0.0), (0.1, -0.02)])
def test_defaults_are_the_extended_polytropic_law(s, sd):
    """S1 with s_ref = 0, S2 with one orifice each way, S3 seal only (the 0.1 law)."""
    o = OLEO
    p0 = o.air_pressure_extended + P_ATM
    air = o.piston_area * (p0 * (o.air_volume_extended / (o.air_volume_extended - o.piston_area * s)) ** 1.3 - P_ATM)
    hyd = orifice(o, o.orifice_area if sd >= 0 else o.rebound_orifice_area, sd)
    fric = o.seal_friction * math.tanh(sd / K.FRICTION_VELOCITY)
    out = force(o, s, sd)
    assert out[K.AIR] == pytest.approx(air, rel=1e-14)
    assert out[K.HYDRAULIC] == pytest.approx(hyd, rel=1e-14, abs=1e-9)
    assert out[K.FRICTION] == pytest.approx(fric, rel=1e-14, abs=1e-9)
    assert out[K.TOTAL] == pytest.approx(air + hyd + fric, rel=1e-13)
    assert float(o.air_force(s)) == pytest.approx(air, rel=1e-14)


def test_isothermal_servicing_carries_the_static_load_at_the_boyle_stroke():
    o = replace(OLEO, servicing="isothermal")
    s_static = o.stroke_at_air_force(STATIC)
    p0 = o.air_pressure_extended + P_ATM
    p = STATIC / o.piston_area + P_ATM
    assert p0 * o.air_volume_extended == pytest.approx(p * (o.air_volume_extended - o.piston_area * s_static))
    assert force(o, s_static, 0.0)[K.AIR] == pytest.approx(STATIC, rel=1e-12)
    # polytropic in motion from there: dF/ds = n p A^2 / V at the static state
    h = 1e-6
    slope = (force(o, s_static + h, 0.0)[K.AIR] - force(o, s_static - h, 0.0)[K.AIR]) / (2 * h)
    v = o.air_volume_extended - o.piston_area * s_static
    assert slope == pytest.approx(1.3 * p * o.piston_area ** 2 / v, rel=1e-6)
    # the extended law would need a smaller stroke for the same load (n > 1 is stiffer from full extension)
    assert OLEO.stroke_at_air_force(STATIC) < s_static


def test_metering_pin_area_is_linear_in_stroke_and_held_beyond_the_ends():
    pin = ((0.0, 0.7 * IN ** 2, None), (0.2, 0.4 * IN ** 2, 0.1 * IN ** 2), (0.4, 0.2 * IN ** 2, None))
    o = replace(OLEO, metering_pin=pin, rebound_orifice_area=0.15 * IN ** 2)
    for s, area in ((0.1, 0.55 * IN ** 2), (0.3, 0.3 * IN ** 2), (-0.01, 0.7 * IN ** 2), (0.45, 0.2 * IN ** 2)):
        assert force(o, s, 0.8)[K.HYDRAULIC] == pytest.approx(orifice(o, area, 0.8), rel=1e-12)
    # rebound: a row's own third value, else rebound_orifice_area, linear between
    assert force(o, 0.2, -0.5)[K.HYDRAULIC] == pytest.approx(orifice(o, 0.1 * IN ** 2, -0.5), rel=1e-12)
    assert force(o, 0.1, -0.5)[K.HYDRAULIC] == pytest.approx(orifice(o, 0.125 * IN ** 2, -0.5), rel=1e-12)


def test_bearing_friction_from_the_drag_load():
    """S3: (F_seal + mu |F_d| (1 + 2 L / b)) tanh(s'/v_f), L = L0 - s, b = b0 + s (Currey Sec. 5.3)."""
    o = replace(OLEO, bearing_friction_coefficient=0.1, bearing_spacing_extended=20 * IN,
                axle_below_bearing_extended=30 * IN)
    s, sd, drag = 0.25, 0.03, -40000.0
    lever, b = 30 * IN - s, 20 * IN + s
    want = (o.seal_friction + 0.1 * 40000.0 * (1 + 2 * lever / b)) * math.tanh(sd / K.FRICTION_VELOCITY)
    assert force(o, s, sd, drag)[K.FRICTION] == pytest.approx(want, rel=1e-13)
    assert force(o, s, sd, 0.0)[K.FRICTION] == pytest.approx(o.seal_friction * math.tanh(sd / K.FRICTION_VELOCITY))


def test_stops_and_no_damping():
    o = OLEO
    SP, _ = K.pack_struts([Strut("s", 0.0, 0.0, 800.0, o)], [STATIC])
    k = SP[K.K_STOP, 0]
    assert k == pytest.approx(50 * STATIC / o.stroke)
    assert force(o, -0.01, 0.0)[K.STOP] == pytest.approx(-0.01 * k)
    assert force(o, o.stroke + 0.01, 0.0)[K.STOP] == pytest.approx(0.01 * k)
    out = force(o, 0.3, 1.0, damping=False)
    assert out[K.HYDRAULIC] == 0.0 and out[K.FRICTION] == 0.0 and out[K.TOTAL] == out[K.AIR]


def _bisection_area(xs, ys, x):
    """The metering-pin table's piecewise-linear area at x by plain bisection (held beyond the ends)."""
    n = len(xs)
    if n == 1 or x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    return ys[lo] + (x - xs[lo]) / (xs[hi] - xs[lo]) * (ys[hi] - ys[lo])


@pytest.mark.parametrize("spacing", ["even", "uneven", "one row", "two rows"])
def test_pin_area_is_the_bisection_interpolant_to_the_bit(spacing):
    """The pin lookup's guessed-then-walked interval is the bisection's: the same area to the bit (S2)."""
    rng = np.random.default_rng(11)
    if spacing == "even":
        xs = np.linspace(0.0, 22.5, 11) * IN
    elif spacing == "uneven":
        xs = np.cumsum(np.r_[0.0, rng.uniform(0.01, 3.0, 12) ** 3]) * IN   # steps from 1e-6 to 27 in
    elif spacing == "one row":
        xs = np.array([0.0])
    else:
        xs = np.array([2.0, 18.0]) * IN
    pin = tuple((x, a, 0.5 * a) for x, a in zip(xs, rng.uniform(0.1, 0.4, len(xs)) * IN ** 2))
    SP, PIN = K.pack_struts([Strut("s", 0.0, 0.0, 800.0, replace(OLEO, metering_pin=pin))], [STATIC])
    span = xs[-1] - xs[0]
    strokes = np.r_[xs, np.nextafter(xs, -np.inf), np.nextafter(xs, np.inf), xs[0] - 0.1, xs[-1] + 0.1,
                    rng.uniform(xs[0] - 0.05 * span, xs[-1] + 0.05 * span, 400)]
    n = int(SP[K.N_PIN, 0])
    for row in (K.PIN_AREA_COMPRESSION, K.PIN_AREA_REBOUND):
        for s in strokes:
            got = K._pin_area(PIN, 0, row, n, SP[K.PIN_PER_STEP, 0], s)
            assert got == _bisection_area(PIN[0, K.PIN_STROKE, :n], PIN[0, row, :n], s), (row, s)


def test_pin_area_of_a_nan_stroke_is_nan_compiled_and_plain():
    """A non-finite stroke (a diverging run) gives a NaN area, not an error, in the kernel and its plain form."""
    pin = tuple((x * IN, 0.3 * IN ** 2, 0.1 * IN ** 2) for x in (0.0, 5.0, 12.0, 20.0))
    SP, PIN = K.pack_struts([Strut("s", 0.0, 0.0, 800.0, replace(OLEO, metering_pin=pin))], [STATIC])
    for f in (K._pin_area, K._pin_area.py_func):
        assert math.isnan(f(PIN, 0, K.PIN_AREA_COMPRESSION, 4, SP[K.PIN_PER_STEP, 0], math.nan))
