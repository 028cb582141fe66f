"""The paper's C-130 20.00-20 tire: calibration identities and physical invariants.

Source: the paper, "Model Verification": R0 27.5 in, P0 95 psi, Pc 21 psi,
Bt 13.4 in, Lt 110,000 lb, Bb 14.0 in, Lb 130,000 lb.
"""

import numpy as np
import pytest

from taxi_sim.tire import PneumaticTire, SpringTire, TireParameters

INCH, LBF, PSI = 0.0254, 4.4482216152605, 6894.757293168361
C130 = TireParameters.c130()
PNEU = PneumaticTire(C130)
SPRING = SpringTire(C130)
R0 = C130.outside_radius


def padded(x, z):
    x, z = np.asarray(x, float), np.asarray(z, float)
    return np.concatenate([[x[0] - 1e4], x, [x[-1] + 1e4]]), np.concatenate([[z[0]], z, [z[-1]]])


def bump(start, length, height):
    return padded([start - 5, start, start, start + length, start + length, start + length + 5],
                  [0, 0, height, height, 0, 0])


def test_paper_parameters():
    assert C130.outside_radius == pytest.approx(0.6985)
    assert C130.inflation_pressure / PSI == pytest.approx(95)
    assert C130.bottomed_load / LBF == pytest.approx(130000)


def test_flat_surface_load_is_lt_at_bt_and_lb_at_bb():
    r = PNEU.flat_curve([C130.bottoming_deflection, C130.bottomed_deflection])
    assert r.vertical[0] == pytest.approx(C130.bottoming_load, rel=1e-12)
    assert r.vertical[1] == pytest.approx(C130.bottomed_load, rel=1e-12)
    assert r.bottoming_vertical[0] == pytest.approx(0.0, abs=1e-6)  # bottoming starts at B_t
    assert r.bottoming_vertical[1] > 0


def test_pressure_at_bt_follows_eq18_and_lost_volume_eq19():
    r = PNEU.flat_curve([C130.bottoming_deflection])
    beta = C130.bottoming_deflection / R0
    p0a = C130.inflation_pressure + C130.ambient_pressure
    assert r.lost_volume_fraction[0] == pytest.approx(0.375 * beta / (1 + 0.375 * beta), rel=1e-12)
    assert (r.pressure[0] + C130.ambient_pressure) / p0a == pytest.approx((1 + 0.375 * beta) ** 1.4, rel=1e-12)


def test_flat_curve_is_monotone_and_stiffens_at_bottoming():
    d = np.linspace(0.001, 1.2 * C130.bottomed_deflection, 500)
    f = PNEU.flat_curve(d).vertical
    assert np.all(np.diff(f) > 0)
    below = np.diff(f)[d[1:] < C130.bottoming_deflection][-1]
    above = np.diff(f)[d[1:] > C130.bottoming_deflection + 0.005][0]
    assert above > 3 * below


def test_no_load_out_of_contact():
    px, pz = bump(0.0, 6 * INCH, 3 * INCH)
    xs = np.linspace(-2, 2, 101)
    r = PNEU.evaluate(px, pz, xs, R0 + 3 * INCH + 1e-6)
    assert np.all(r.vertical == 0) and np.all(r.drag == 0) and not r.in_contact.any()
    s = SPRING.evaluate(px, pz, xs, R0 + 3 * INCH + 1e-6)
    assert np.all(s.vertical == 0)


@pytest.mark.parametrize("length_in", [6.0, 20.0, 36.0])
def test_symmetric_bump_gives_symmetric_vertical_and_antisymmetric_drag(length_in):
    length = length_in * INCH
    px, pz = bump(0.0, length, 3 * INCH)
    offsets = np.linspace(0, 1.2, 61)
    z = R0 - 4 * INCH
    ahead = PNEU.evaluate(px, pz, 0.5 * length + offsets, z)
    behind = PNEU.evaluate(px, pz, 0.5 * length - offsets, z)
    np.testing.assert_allclose(ahead.vertical, behind.vertical, rtol=1e-10, atol=1e-6)
    np.testing.assert_allclose(ahead.drag, -behind.drag, rtol=1e-10, atol=1e-6)
    assert np.abs(ahead.drag).max() > 500 * LBF


def test_loads_continuous_as_axle_crosses_vertices():
    px, pz = padded([-3, 0.0, 0.0, 0.3, 0.5, 0.5, 1.0, 1.6], [0, 0, 0.05, 0.07, 0.07, 0.02, 0.0, 0.03])
    z = R0 - 0.08
    for h in (1e-3, 1e-4):
        xs = np.arange(-1.0, 2.5, h)
        r = PNEU.evaluate(px, pz, xs, z)
        jump_v = np.abs(np.diff(r.vertical)).max()
        jump_u = np.abs(np.diff(r.drag)).max()
        # a continuous function's largest step shrinks with the sampling step
        assert jump_v < 2e6 * h and jump_u < 2e6 * h, (h, jump_v, jump_u)


def test_enveloping_short_bump_load_rise_well_below_spring_model():
    """Fig. 14: over the 6 x 3-in bump the tire swallows the bump; the spring model cannot."""
    px, pz = bump(0.0, 6 * INCH, 3 * INCH)
    z = R0 - 4 * INCH
    xs = np.linspace(-1.5, 1.5, 601)
    p = PNEU.evaluate(px, pz, xs, z).vertical
    s = SPRING.evaluate(px, pz, xs, z).vertical
    rise_p = p.max() - p[0]
    rise_s = s.max() - s[0]
    assert rise_s > 4 * rise_p
    assert p[0] == pytest.approx(s[0], rel=0.05)  # same tire on the flat


def test_long_gentle_ramp_pneumatic_and_spring_agree():
    """Paper: the spring model is valid for long (> 10 ft), gentle (< 5 %) irregularities."""
    length, slope = 20 * 12 * INCH, 0.03
    px, pz = padded([-5, 0, length, length + 5], [0, 0, slope * length, slope * length])
    xs = np.linspace(0.3 * length, 0.7 * length, 41)
    z = R0 - 4 * INCH + slope * xs
    p = PNEU.evaluate(px, pz, xs, z)
    s = SPRING.evaluate(px, pz, xs, z)
    np.testing.assert_allclose(p.vertical, s.vertical, rtol=0.03)
    np.testing.assert_allclose(p.drag, s.drag, rtol=0.05)


def test_cost_window_gives_same_loads_on_a_finely_sampled_profile():
    """The same geometry with 40,000 vertices gives the same loads (window look-up is exact)."""
    coarse = padded([-10, 0, 0.6096, 1.2192, 10], [0, 0, 0.0762, 0.0762, 0.0762])
    fx = np.linspace(-10, 10, 40000)
    fx = np.union1d(fx, [0.0, 0.6096, 1.2192])
    fz = np.interp(fx, coarse[0], coarse[1])
    fine = padded(fx, fz)
    xs = np.linspace(-1, 2, 50)
    z = R0 - 4 * INCH + np.interp(xs, coarse[0], coarse[1])
    a = PNEU.evaluate(*coarse, xs, z)
    b = PNEU.evaluate(*fine, xs, z)
    np.testing.assert_allclose(a.vertical, b.vertical, rtol=1e-9)
    np.testing.assert_allclose(a.drag, b.drag, rtol=1e-8, atol=1e-6)


def test_surface_above_axle_is_flagged():
    px, pz = bump(0.0, 0.5, 0.2)
    r = PNEU.evaluate(px, pz, [0.2], 0.1)
    assert r.surface_above_axle[0]
    r = PNEU.evaluate(px, pz, [0.2], 0.3)
    assert not r.surface_above_axle[0]


def test_spring_fit_is_close_to_the_pneumatic_curve():
    d = np.linspace(0, C130.bottomed_deflection, 300)
    p = PNEU.flat_curve(d).vertical
    s = SPRING.load(d)
    assert np.abs(s - p).max() < 0.03 * C130.bottoming_load
    assert len(SPRING.table) == 5  # four parts
    assert SPRING.load([C130.bottoming_deflection])[0] == pytest.approx(C130.bottoming_load, rel=1e-9)
