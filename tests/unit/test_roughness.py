"""IRI and straightedge against answers known independently of the code.

IRI: for a sinusoidal profile y = A sin(2 pi x / lambda) the golden car (Sayers, Gillespie and
Paterson, World Bank Technical Paper 46, 1986; ASTM E1926: its quarter-car equations and parameters)
settles to a steady state; its suspension stroke rate is then a sinusoid of amplitude
omega |H(omega)| A_s, where H = (Zs - Zu) / Y is the quarter car's frequency response at
omega = 2 pi V / lambda and A_s = A G is the amplitude after the 250-mm moving average, whose gain
for k samples spaced dx is the Dirichlet kernel G = |sin(pi k dx / lambda) / (k sin(pi dx / lambda))|.
The average of |sin| is 2 / pi, so IRI = 1000 (2 / pi) omega |H| A_s / V in m/km.

Straightedge: closed forms of the gap under a straightedge resting on a surface (a chord over a
convex trough, the depth of a notch narrower than the straightedge, no gap under a crest or a plane).
"""

from __future__ import annotations

import numpy as np
import pytest

from taxi_sim.roughness import IRI_BASE, IRI_SPEED, iri, profile_report, straightedge
from taxi_sim.runway import bump, from_points, one_cosine, step, superpose

# golden car per unit sprung mass, written out here independently of the module
GOLDEN = dict(k1=653.0, k2=63.3, c=6.0, mu=0.15)
V = 80.0 / 3.6


def stroke_response(omega: float) -> complex:
    """(Zs - Zu) / Y of the quarter car at angular frequency omega (harmonic balance)."""
    k1, k2, c, mu = GOLDEN.values()
    s = 1j * omega
    m = np.array([[s * s + c * s + k2, -(c * s + k2)],
                  [-(c * s + k2), mu * s * s + c * s + k2 + k1]])
    zs, zu = np.linalg.solve(m, np.array([0.0, k1]))
    return zs - zu


def expected_iri(amplitude: float, wavelength: float, dx: float) -> float:
    k = round(IRI_BASE / dx)
    gain = abs(np.sin(np.pi * k * dx / wavelength) / (k * np.sin(np.pi * dx / wavelength)))
    omega = 2 * np.pi * V / wavelength
    return 1000.0 * (2 / np.pi) * omega * abs(stroke_response(omega)) * amplitude * gain / V


@pytest.mark.parametrize("wavelength", [1.0, 2.5, 5.0, 16.0])
def test_iri_of_a_sinusoid_matches_the_quarter_car_frequency_response(wavelength):
    # dx small against the wavelength: the profile is linear between samples, which for a sinusoid
    # changes its amplitude by sinc^2(dx / lambda) (3e-4 at 1 m); the reference ignores it
    dx, amplitude = 0.01, 0.004
    x = np.arange(0.0, 2000.0 + dx / 2, dx)
    z = amplitude * np.sin(2 * np.pi * x / wavelength)
    r = iri(x, z, segment=200.0, dx=dx)
    want = expected_iri(amplitude, wavelength, dx)
    # after the start transient (gone within ~500 m) every whole segment is in the steady state
    steady = [s["iri_m_per_km"] for s in r.segments if s["start_m"] >= 600.0 and s["end_m"] <= 1800.0]
    np.testing.assert_allclose(steady, want, rtol=5e-4)
    assert r.iri_m_per_km == pytest.approx(want, rel=5e-3)  # the start transient is in it


def test_iri_speed_and_golden_car_figures():
    assert IRI_SPEED == pytest.approx(V)
    # the resonances of the golden car: body ~1.2 Hz, wheel ~10 Hz give the largest response
    body = expected_iri(0.001, V / 1.2, 0.05)
    assert body > expected_iri(0.001, V / 0.3, 0.05)


def test_iri_is_zero_on_flat_and_on_a_constant_grade():
    x = np.array([0.0, 1000.0])
    assert iri(x, np.zeros(2)).iri_m_per_km == pytest.approx(0.0, abs=1e-12)
    assert iri(x, np.array([0.0, 10.0])).iri_m_per_km == pytest.approx(0.0, abs=1e-9)  # 1 % grade


def test_iri_is_linear_in_amplitude():
    x = np.arange(0, 500, 0.1)
    z = 0.003 * np.sin(2 * np.pi * x / 7.0) + 0.001 * np.sin(2 * np.pi * x / 1.3)
    assert iri(x, 3 * z).iri_m_per_km == pytest.approx(3 * iri(x, z).iri_m_per_km, rel=1e-10)


def test_segments_tile_the_profile():
    x = np.arange(0, 1050.0, 0.25)
    r = iri(x, 0.002 * np.sin(x), segment=100.0)
    starts = [s["start_m"] for s in r.segments]
    ends = [s["end_m"] for s in r.segments]
    assert starts[0] == 0.0 and ends[-1] == pytest.approx(x[-1]) and starts[1:] == ends[:-1]
    assert len(r.segments) == 11


# ---------------------------------------------------------------- straightedge
def test_straightedge_on_a_long_sinusoid_is_the_chord_sag():
    # z = A sin(2 pi x / lam) with lam > 2 L: at a trough the surface is convex, the straightedge rests
    # on the two ends, L / 2 either side: gap = A (1 - cos(pi L / lam))
    amplitude, lam, length = 0.005, 10.0, 3.0
    x = np.arange(0.0, 60.0, 0.01)
    se = straightedge(x, amplitude * np.sin(2 * np.pi * x / lam), length)
    assert se.max_deviation_m == pytest.approx(amplitude * (1 - np.cos(np.pi * length / lam)), rel=1e-3)
    trough = (se.at_m - 7.5) % lam
    assert min(trough, lam - trough) < 0.05
    assert se.length_m == length


def test_straightedge_over_a_v_notch_and_a_bump():
    d = 0.004
    notch = from_points([(0, 0), (20, 0), (20.5, -d), (21, 0), (40, 0)])
    se = straightedge(notch.x, notch.z, 3.0)
    assert se.max_deviation_m == pytest.approx(d, rel=1e-12) and se.at_m == pytest.approx(20.5)
    # a narrow bump of height h: the straightedge rests on its top and the ground, the gap at its foot
    # tends to h (within one grid step of length / 100)
    h = 0.01
    b = superpose(from_points([(0, 0), (40, 0)]), bump(20.0, 0.1, h))
    se = straightedge(b.x, b.z, 3.0)
    assert h * (1 - 2 / 100) <= se.max_deviation_m <= h


def test_straightedge_finds_no_gap_on_concave_or_straight_surfaces():
    x = np.linspace(-20, 20, 2001)
    crest = -x ** 2 / (2 * 500.0)  # a crest: the straightedge touches everywhere under it
    assert straightedge(x, crest, 3.0).max_deviation_m == pytest.approx(0.0, abs=1e-12)
    assert straightedge([0, 100], [0, 1.5], 3.0).max_deviation_m == pytest.approx(0.0, abs=1e-12)
    assert straightedge([0, 100], [0, 0], 3.0).max_deviation_m == 0.0


def test_report_of_a_short_feature_uses_level_ground_around_it():
    rep = profile_report(one_cosine(100.0, 10.0, 0.03), segment=50.0)
    assert set(rep) == {"iri_m_per_km", "segments", "straightedge"}
    assert rep["iri_m_per_km"] > 0 and rep["segments"][0]["start_m"] < 100.0
    assert set(rep["straightedge"]) == {"length_m", "max_deviation_m", "at_m"}
    assert profile_report(step(100.0, 0.0762))["straightedge"]["max_deviation_m"] > 0.07
