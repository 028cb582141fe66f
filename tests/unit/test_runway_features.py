"""1-cosine bumps and ISO 8608 random roughness."""

from __future__ import annotations


import numpy as np
import pytest
from scipy import signal

from taxi_sim.errors import InputError
from taxi_sim.runway import (ISO8608_GD0, double_one_cosine, load_runway, one_cosine, psd_gd,
                             random_roughness)


def test_one_cosine_shape():
    p = one_cosine(10.0, 8.0, 0.05)
    x = np.linspace(9.0, 19.0, 1001)
    exact = np.where((x >= 10) & (x <= 18), 0.025 * (1 - np.cos(2 * np.pi * (x - 10) / 8.0)), 0.0)
    # 64 chords: interpolation error at most pi^2 / (4 * 64^2) of the height
    assert np.max(np.abs(p.elevation(x) - exact)) <= np.pi ** 2 / (4 * 64 ** 2) * 0.05 * (1 + 1e-9)
    assert p.elevation(14.0) == pytest.approx(0.05)
    assert p.obstacles() == [(10.0, 18.0)]
    assert one_cosine(0.0, 2.0, -0.01).elevation(1.0) == pytest.approx(-0.01)


def test_double_one_cosine():
    p = double_one_cosine(100.0, 6.0, 0.03, 20.0)
    assert p.elevation([103.0, 113.0, 123.0]) == pytest.approx([0.03, 0.0, 0.03])
    np.testing.assert_allclose(p.obstacles(), [(100.0, 106.0), (120.0, 126.0)])
    with pytest.raises(ValueError, match="overlap"):
        double_one_cosine(0.0, 6.0, 0.03, 5.0)


@pytest.mark.parametrize("cls", ["A", "C", "E"])
def test_random_roughness_psd_matches_the_iso_8608_class(cls):
    # Welch's estimate of the one-sided displacement PSD (scipy.signal.welch, density scaling) averaged
    # over the band, compensated by (n / n0)^2, recovers Gd(n0) of the class (ISO 8608:2016, Table C.1:
    # Gd(0.1) = 16e-6 m^3 for A, x 4 per class)
    gd0, dx, length = ISO8608_GD0[cls], 0.05, 4000.0
    p = random_roughness(0.0, length, gd0, spacing=dx, seed=7, band=(0.011, 2.83), taper=0.0)
    interior = (p.x > 0) & (p.x < length)
    f, pxx = signal.welch(p.z[interior], fs=1 / dx, nperseg=8192)
    band = (f >= 0.05) & (f <= 2.0)
    ratio = pxx[band] / psd_gd(f[band], gd0)
    assert np.mean(ratio) == pytest.approx(1.0, rel=0.1)
    assert np.median(ratio) == pytest.approx(1.0, rel=0.2)
    # outside the band nothing
    assert np.all(pxx[f > 3.5] < 1e-4 * psd_gd(3.5, gd0))


def test_random_roughness_is_reproducible_and_level_outside():
    a = random_roughness(50.0, 200.0, ISO8608_GD0["C"], seed=3)
    b = random_roughness(50.0, 200.0, ISO8608_GD0["C"], seed=3)
    c = random_roughness(50.0, 200.0, ISO8608_GD0["C"], seed=4)
    np.testing.assert_array_equal(a.z, b.z)
    assert not np.array_equal(a.z, c.z)
    assert a.elevation(49.0) == 0.0 and a.elevation(251.0) == 0.0


def test_feature_keys_in_a_runway_file(tmp_path):
    path = tmp_path / "r.yaml"
    path.write_text("""length_unit: mm
features:
  - {type: one-cosine, start: '100 m', wavelength: '10 m', height: 30}
  - {type: double-one-cosine, start: '200 m', wavelength: '5 m', height: 20, spacing: '15 m'}
  - {type: random, start: '300 m', length: '100 m', class: C, seed: 2}
""")
    p = load_runway(path).profile_for(0.0)
    assert p.elevation(105.0) == pytest.approx(0.03)
    assert p.elevation(217.5) == pytest.approx(0.02)
    assert np.std(p.elevation(np.linspace(320, 380, 999))) > 1e-3


@pytest.mark.parametrize("feature, fragment", [
    ("{type: random, start: 0, length: 100}", "exactly one of 'class'"),
    ("{type: random, start: 0, length: 100, class: Q}", "class"),
    ("{type: random, start: 0, length: 100, class: A, band: [2, 1]}", "band"),
    ("{type: random, start: 0, length: 100, class: A, spacing: 1}", "Nyquist"),
    ("{type: one-cosine, start: 0, wavelength: 0, height: 1}", "greater than zero"),
    ("{type: double-one-cosine, start: 0, wavelength: 10, height: 1, spacing: 5}", "overlap"),
    ("{type: one-cosine, start: 0, length: 10, height: 1}", "unknown key 'length'"),
])
def test_bad_features(tmp_path, feature, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(f"features:\n  - {feature}\n")
    with pytest.raises(InputError, match=fragment) as info:
        load_runway(path)
    assert "bad.yaml:2" in str(info.value)
