"""Drop test (taxi_sim.droptest): a closed-form linear drop, and the energy balance of the real struts."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from taxi_sim.droptest import drop

ROOT = Path(__file__).resolve().parents[2]


def linear_drop_closed_form(m, k, c, v):
    """Peak displacement and peak force of a mass m on a spring k and dashpot c, hitting at speed v.

    With lift = weight the mass moves as damped free vibration from x(0) = 0, x'(0) = v
    (Thomson & Dahleh, Theory of Vibration with Applications, 5th ed., Sec. 2.6):
        x(t) = Im(A e^{lambda t}),  A = v / w_d,  lambda = -zeta w_n + i w_d = w_n e^{i (pi - phi)},
    phi = arccos(zeta), w_d = w_n sin(phi).  The force on the mass is F = k x + c x' = -m x''.
      - x' = Im(A lambda e^{lambda t}) = 0 first at w_d t = phi:
            x_max = (v / w_n) exp(-zeta phi / sqrt(1 - zeta^2)).
      - F' = -m x''' = -m Im(A lambda^3 e^{lambda t}) = 0 when 3 (pi - phi) + w_d t = n pi; the first
        maximum (zeta < 1/2) is n = 2, w_d t = 3 phi - pi, where -x'' = A w_n^2 e^{-zeta w_n t} sin(phi):
            F_max = m v w_n exp(-zeta (3 phi - pi) / sqrt(1 - zeta^2)).
    At x_max all the kinetic energy 1/2 m v^2 has gone into the strut: efficiency = 1/2 m v^2 / (F_max x_max).
    """
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    phi = math.acos(zeta)
    q = math.sqrt(1 - zeta ** 2)
    x_max = v / wn * math.exp(-zeta * phi / q)
    f_max = m * v * wn * math.exp(-zeta * (3 * phi - math.pi) / q)
    return x_max, f_max, 0.5 * m * v ** 2 / (f_max * x_max)


@pytest.mark.parametrize("zeta", [0.1, 0.25, 0.4])
def test_linear_spring_damper_drop_matches_closed_form(zeta):
    m, k, v = 5000.0, 2.0e6, 3.048
    c = 2 * zeta * math.sqrt(k * m)
    r = drop(m, 100.0, lambda s, sd: (k * s + c * sd, k * s), None, v, lift=m * 9.80665, stroke=1.0)
    x_max, f_max, eta = linear_drop_closed_form(m, k, c, v)
    assert r.stroke_used_m == pytest.approx(x_max, rel=1e-6)
    assert r.peak_force_N == pytest.approx(f_max, rel=1e-5)
    assert r.stroke_efficiency == pytest.approx(eta, rel=1e-5)
    assert abs(r.energy_error) < 1e-8
    # energy absorbed by the dashpot until the rebound = work of c x'^2 (independent quadrature)
    h = r.history
    dissipated = np.trapezoid(c * h["stroke_rate"] ** 2, h["t"])
    assert r.energy_absorbed_J == pytest.approx(dissipated, rel=1e-4)
    assert not r.bottomed


def test_undamped_drop_is_a_quarter_period_with_all_energy_returned():
    m, k, v = 2000.0, 1.0e6, 2.0
    r = drop(m, 1.0, lambda s, sd: (k * s, k * s), None, v, lift=m * 9.80665, stroke=1.0)
    assert r.stroke_used_m == pytest.approx(v * math.sqrt(m / k), rel=1e-7)
    assert r.stroke_efficiency == pytest.approx(0.5, rel=1e-5)       # triangle under the linear spring
    assert abs(r.energy_absorbed_J) < 1e-6 * r.energy_in_J


def test_every_default_strut_absorbs_the_limit_landing(capsys):
    """DESIGN.md Gear sizing: 10 ft/s at the design landing weight, efficiency 0.75-0.90, no bottoming."""
    from taxi_sim.cli import main

    from taxi_sim.aircraft import load_aircraft

    ac = load_aircraft(ROOT / "aircraft" / "transport-400k.yaml")
    for st in ac.struts:
        if st.name.startswith("main-right"):
            continue                     # mirror images of main-left-*
        assert main(["drop-test", str(ROOT / "aircraft" / "transport-400k.yaml"), "--strut", st.name,
                     "--sink-speed", "10 ft/s", "--json", "-"]) == 0
        rep = json.loads(capsys.readouterr().out)
        assert set(rep) == {"peak_force_N", "load_factor", "stroke_used_m", "stroke_m", "stroke_efficiency",
                            "energy_error"}
        assert 0.75 <= rep["stroke_efficiency"] <= 0.90, st.name
        assert rep["stroke_used_m"] < rep["stroke_m"], st.name
        assert abs(rep["energy_error"]) < 0.01, st.name


def test_energy_error_measures_the_integration():
    """The balance is not an identity: a coarse integration shows an error the fine one does not."""
    m, k, c, v = 5000.0, 2.0e6, 2 * 0.3 * math.sqrt(2.0e6 * 5000.0), 3.048

    def strut(s, sd):     # a hardening spring, so that no low-order method is exact
        return k * s * (1 + 30 * s * s) + c * sd, k * s * (1 + 30 * s * s)

    fine = drop(m, 100.0, strut, None, v, lift=m * 9.80665, stroke=1.0)
    coarse = drop(m, 100.0, strut, None, v, lift=m * 9.80665, stroke=1.0, rtol=1e-2, max_step=0.05)
    assert abs(fine.energy_error) < 1e-9
    assert abs(coarse.energy_error) > 100 * abs(fine.energy_error)
