"""The paper's closed forms and the fast kernel against numerical quadrature.

The printed equations (Eqs. 11, 17, 28) are checked against
scipy.integrate.quad of their integrands (Eqs. 5 + 10, 14 + 16, 26) on random
sections; the kernel is checked against an independent quadrature of whole
profiles (section limits found with numpy.roots, integrals with quad).
"""

import numpy as np
import pytest
from scipy.integrate import quad

from taxi_sim.tire import PneumaticTire, TireParameters
from taxi_sim.tire import closed_forms as cf
from taxi_sim.tire.pneumatic import PneumaticTireSet

C130 = TireParameters.c130()
TIRE = PneumaticTire(C130)
R0 = C130.outside_radius
BT = C130.bottoming_deflection
RB = R0 - BT
CV = TIRE.constants.volume_constant
WT = TIRE.constants.section_width
CB = TIRE.constants.bottoming_constant

rng = np.random.default_rng(20261214)


def random_sections(count, radius, slopes):
    """Random (m, b, u1, u2) with the section inside the circle of ``radius`` and below the axle."""
    out = []
    while len(out) < count:
        m = rng.choice(slopes) * rng.uniform(0.0, 1.0)
        b = -rng.uniform(0.05, 0.98) * radius
        disc = (1 + m * m) * radius ** 2 - b * b
        if disc <= 0:
            continue
        lo = (-m * b - np.sqrt(disc)) / (1 + m * m)
        hi = (-m * b + np.sqrt(disc)) / (1 + m * m)
        u1, u2 = np.sort(rng.uniform(lo, hi, 2))
        if rng.random() < 0.3:  # a full chord, cut by the circle at both ends
            u1, u2 = lo, hi
        if max(m * u1 + b, m * u2 + b) > 0:
            continue
        out.append((m, b, u1, u2))
    return out


SECTIONS = random_sections(60, R0, [-2.0, -0.3, 0.0, 0.3, 2.0])


@pytest.mark.parametrize("m,b,u1,u2", SECTIONS[:30])
def test_eq11_footprint_area_against_quadrature(m, b, u1, u2):
    def width(u):  # Eq. 10 with Eq. 7
        return 1.0 - ((u * u + (m * u + b) ** 2) / R0 ** 2) ** 2

    ref, _ = quad(width, u1, u2, epsabs=1e-14, epsrel=1e-12)
    assert cf.footprint_width_integral(m, b, u1, u2, R0) == pytest.approx(ref, rel=1e-9, abs=1e-13)


@pytest.mark.parametrize("m,b,u1,u2", SECTIONS[30:])
def test_eq17_lost_volume_against_quadrature(m, b, u1, u2):
    def integrand(u):  # Eq. 14 (with the sign of Eq. 17) and Eq. 16
        v = m * u + b
        r2 = u * u + v * v
        return v * CV * (1.0 - r2 / R0 ** 2) ** 2

    integral, _ = quad(integrand, u1, u2, epsabs=1e-14, epsrel=1e-12)
    ref = -integral / (R0 * 2.0 * np.pi * (R0 - 0.5 * BT))  # (A_s0/R0) / V_t with Eq. 13
    assert cf.lost_volume_fraction(m, b, u1, u2, R0, BT, CV) == pytest.approx(ref, rel=1e-9, abs=1e-14)


BOTTOMED = random_sections(20, RB, [-1.5, 0.0, 1.5])


@pytest.mark.parametrize("m,b,u1,u2", BOTTOMED)
def test_eq28_bottoming_load_against_quadrature(m, b, u1, u2):
    ref, _ = quad(lambda u: (m * u + b) + np.sqrt(RB ** 2 - u * u), u1, u2, epsabs=1e-14)  # Eq. 26
    assert cf.bottoming_integral(m, b, u1, u2, RB) == pytest.approx(ref, rel=1e-9, abs=1e-14)


def test_eq28_as_printed_is_a_misprint():
    """The printed 2b(u2 + u1) disagrees with the integral wherever u1 != 0."""
    m, b, u1, u2 = 0.1, -0.8 * RB, -0.2 * RB, 0.3 * RB
    ref, _ = quad(lambda u: (m * u + b) + np.sqrt(RB ** 2 - u * u), u1, u2)
    printed = cf.bottoming_integral(m, b, u1, u2, RB) + b * (u2 + u1) - b * (u2 - u1)
    assert abs(printed - ref) > 1e-3 * abs(ref)
    assert cf.bottoming_integral(m, b, u1, u2, RB) == pytest.approx(ref, rel=1e-10)


def test_eq21_volume_constant_against_calibration_by_quadrature():
    """C_V solves Eq. 17 = Eq. 19 on a flat surface at B_t (Eq. 20); the print's 1.1045 is 45 pi/128."""
    b = -(R0 - BT)
    half = np.sqrt(2 * R0 * BT - BT ** 2)
    integral, _ = quad(lambda u: b * (1 - (u * u + b * b) / R0 ** 2) ** 2, -half, half, epsrel=1e-13)
    per_cv = -integral / (R0 * 2 * np.pi * (R0 - 0.5 * BT))
    beta = BT / R0
    target = 0.375 * beta / (1 + 0.375 * beta)  # Eq. 19
    cv_quad = target / per_cv
    assert cf.volume_constant(R0, BT) == pytest.approx(cv_quad, rel=1e-10)
    printed = 1.1045 * beta * (2 - beta) / ((1 + 0.375 * beta) * (1 - beta) * (2 * beta - beta ** 2) ** 2.5)
    assert printed == pytest.approx(cv_quad, rel=1e-4)


# ---------------------------------------------------------------------------
# The kernel against an independent quadrature of a whole profile.

def reference_loads(px, pz, xs, zs):
    """Eqs. 1-3, 12, 22, 29 by quadrature over each element (independent of the kernel)."""
    p = C130
    av = au = lost = fbv = fbu = 0.0
    for x1, z1, x2, z2 in zip(px[:-1], pz[:-1], px[1:], pz[1:]):
        if x2 == x1:  # vertical face: integrate over v at fixed u (limit m -> inf)
            u0 = x1 - xs
            if abs(u0) >= R0:
                continue
            s = np.sqrt(R0 ** 2 - u0 ** 2)
            va, vb = np.clip([z1 - zs, z2 - zs], -s, s)
            au += WT * quad(lambda v: 1 - ((u0 ** 2 + v ** 2) / R0 ** 2) ** 2, va, vb)[0]
            continue
        m = (z2 - z1) / (x2 - x1)
        b = (z1 - zs) - m * (x1 - xs)
        ua, ub = x1 - xs, x2 - xs
        for radius, kind in ((R0, "tire"), (RB, "bottom")):
            roots = np.roots([1 + m * m, 2 * m * b, b * b - radius ** 2])
            roots = np.sort(roots[np.isreal(roots)].real)
            if len(roots) < 2:
                continue
            u1, u2 = max(ua, roots[0]), min(ub, roots[1])
            if u2 <= u1:
                continue
            if kind == "tire":
                w = quad(lambda u: 1 - ((u * u + (m * u + b) ** 2) / R0 ** 2) ** 2, u1, u2, epsabs=1e-15)[0]
                av += WT * w
                au += WT * m * w
                lost += -CV / (R0 * 2 * np.pi * (R0 - 0.5 * BT)) * quad(
                    lambda u: (m * u + b) * (1 - (u * u + (m * u + b) ** 2) / R0 ** 2) ** 2, u1, u2,
                    epsabs=1e-15)[0]
            else:
                fb = CB * quad(lambda u: (m * u + b) + np.sqrt(RB ** 2 - u * u), u1, u2, epsabs=1e-15)[0]
                um = 0.5 * (u1 + u2)
                vm = m * um + b
                rm = np.hypot(um, vm)
                fbv += -fb * vm / rm
                fbu += fb * um / rm
    pp = (p.inflation_pressure + p.ambient_pressure) * (1 / (1 - lost)) ** 1.4 - p.ambient_pressure
    pe = pp + p.carcass_pressure_shift
    return dict(vertical=pe * av + fbv, drag=pe * au + fbu, footprint_area=av, drag_area=au,
                lost_volume_fraction=lost, pressure=pp, bottoming_vertical=fbv, bottoming_drag=fbu)


def padded(x, z):
    return np.concatenate([[x[0] - 1e4], x, [x[-1] + 1e4]]), np.concatenate([[z[0]], z, [z[-1]]])


def random_profile(k):
    """k random vertices across the footprint with vertical faces and steep elements."""
    dx = rng.choice([0.0, 0.01, 0.1, 0.25], size=k - 1, p=[0.3, 0.15, 0.35, 0.2]) * rng.uniform(0.3, 1.0, k - 1)
    x = np.cumsum(np.concatenate([[0.0], dx]))
    x -= 0.5 * x[-1]
    z = rng.uniform(-0.03, 0.08, k)
    return padded(x, z)


CASES = []
for _ in range(48):
    px, pz = random_profile(int(rng.integers(3, 10)))
    xs = rng.uniform(-0.4, 0.4)
    window = np.abs(px - xs) < R0
    top = pz[window].max() if window.any() else pz.max()
    zs = top + R0 * (1.0 - rng.uniform(-0.1, 0.6))  # no contact to past bottoming
    CASES.append((px, pz, xs, max(zs, top + 1e-3)))


@pytest.mark.parametrize("case", range(len(CASES)))
def test_kernel_against_quadrature_on_random_profiles(case):
    px, pz, xs, zs = CASES[case]
    got = TIRE.evaluate(px, pz, [xs], zs)
    ref = reference_loads(px, pz, xs, zs)
    scale_force = C130.bottoming_load
    for key in ("vertical", "drag", "bottoming_vertical", "bottoming_drag"):
        assert getattr(got, key)[0] == pytest.approx(ref[key], rel=1e-8, abs=1e-8 * scale_force), key
    for key in ("footprint_area", "drag_area"):
        assert getattr(got, key)[0] == pytest.approx(ref[key], rel=1e-8, abs=1e-12), key
    assert got.lost_volume_fraction[0] == pytest.approx(ref["lost_volume_fraction"], rel=1e-8, abs=1e-14)
    assert got.pressure[0] == pytest.approx(ref["pressure"], rel=1e-10)


def test_cases_exercise_faces_bottoming_and_no_contact():
    """The random cases above reach every branch: faces in the footprint, bottoming, no contact."""
    bottomed = contact = faces = 0
    for px, pz, xs, zs in CASES:
        r = TIRE.evaluate(px, pz, [xs], zs)
        bottomed += r.bottoming_vertical[0] > 0
        contact += bool(r.in_contact[0])
        inside = (np.abs(px - xs) < R0)
        faces += np.any((np.diff(px) == 0) & inside[:-1])
    assert bottomed >= 3 and contact >= 10 and faces >= 10 and contact < len(CASES)


def test_vertical_face_is_the_limit_of_steep_elements():
    """A face given as x, x and as x, x + 1e-9 gives the same loads (m -> inf limit)."""
    h = 3 * 0.0254
    face = padded(np.array([-1.0, 0.1, 0.1, 1.0]), np.array([0.0, 0.0, h, h]))
    steep = padded(np.array([-1.0, 0.1, 0.1 + 1e-9, 1.0]), np.array([0.0, 0.0, h, h]))
    xs = np.linspace(-0.5, 0.5, 41)
    a = TIRE.evaluate(*face, xs, R0 - 0.1)
    b = TIRE.evaluate(*steep, xs, R0 - 0.1)
    np.testing.assert_allclose(a.vertical, b.vertical, rtol=1e-7, atol=1e-3)
    np.testing.assert_allclose(a.drag, b.drag, rtol=1e-7, atol=1e-3)
    assert np.abs(a.drag).max() > 1000.0


def test_set_of_mixed_tires_equals_tires_one_by_one():
    nose = TireParameters(0.5, 1.2e6, 1.0e5, 0.22, 2.4e5, 0.24, 2.8e5, name="nose")
    tires = [PneumaticTire(C130), PneumaticTire(nose)] * 7
    px, pz = padded(np.array([-2.0, 0.0, 0.0, 0.5, 0.5, 2.0]), np.array([0, 0, 0.06, 0.06, 0, 0.0]))
    xs = np.linspace(-0.8, 1.2, 14)
    zs = np.array([t.outside_radius for t in tires]) - 0.08
    together = PneumaticTireSet(tires).evaluate(px, pz, xs, zs)
    for i, t in enumerate(tires):
        alone = t.evaluate(px, pz, [xs[i]], zs[i])
        assert together.vertical[i] == pytest.approx(alone.vertical[0], rel=1e-12)
        assert together.drag[i] == pytest.approx(alone.drag[0], rel=1e-12, abs=1e-9)
