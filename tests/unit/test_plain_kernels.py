"""Kernels called through their plain-Python functions at start-up give exactly what their machine code gives."""

from pathlib import Path

import numpy as np

from taxi_sim import kernels
from taxi_sim.dynamics.compiled import evaluate, pack
from taxi_sim.kernels.tireprofile import douglas_peucker as _douglas_peucker
from taxi_sim.dynamics.simulation import build_model
from taxi_sim.inputs.scenario import load_scenario
from taxi_sim.kernels import airframe as kf
from taxi_sim.kernels import strut as strut_law
from taxi_sim.kernels.tire import window_crests

ROOT = Path(__file__).resolve().parents[2]


def _model():
    return build_model(load_scenario(ROOT / "scenarios" / "benchmark-60kt-ramp.yaml"))


def test_plain_is_the_python_function_of_a_compiled_kernel():
    assert not kernels.PYTHON
    assert kernels.plain(kf.aero_loads) is kf.aero_loads.py_func
    assert kernels.plain(len) is len  # a plain function is itself


def test_small_kernels_bit_for_bit():
    model = _model()
    P = pack(model, 2.0)
    for speed in (0.0, 12.5, 30.866):
        assert kernels.plain(kf.aero_loads)(P.air, speed) == kf.aero_loads(P.air, speed)
    for i in range(model.n_struts):
        for s in np.linspace(-0.01, float(model.SP[strut_law.MAX_AIR, i]) * 1.1, 23):
            assert kernels.plain(strut_law.air_force)(i, s, model.SP) == strut_law.air_force(i, s, model.SP)
    D = kf.stick_matrix(P.air.T, P.air.mass, P.gear.unsprung_mass)
    assert np.array_equal(kernels.plain(kf.stick_matrix)(P.air.T, P.air.mass, P.gear.unsprung_mass), D)
    assert np.array_equal(P.gear.stick_D, D)


def test_profile_kernels_bit_for_bit():
    rng = np.random.default_rng(11)
    dropped = 0
    for n in (3, 17, 150, 200):
        x = np.cumsum(rng.uniform(0.0, 0.5, n))
        x[n // 3] = x[n // 3 - 1]                    # a vertical face
        z = np.cumsum(rng.normal(0.0, 2e-6, n))      # within and beyond the 1-um tolerance
        keep_c, keep_p = np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.bool_)
        _douglas_peucker(x, z, 1e-6, keep_c)
        kernels.plain(_douglas_peucker)(x, z, 1e-6, keep_p)
        assert np.array_equal(keep_c, keep_p) and keep_c[0] and keep_c[-1]
        dropped += n - int(keep_c.sum())
        assert np.array_equal(kernels.plain(window_crests)(x, z, 2.2), window_crests(x, z, 2.2))
    assert dropped > 50  # the simplification did drop vertices (the comparison is not of no-ops)


def test_quantities_bit_for_bit():
    model = _model()
    P = pack(model, 2.0)
    n = model.n
    y = np.concatenate([model.parked_position, np.zeros(n)])
    acc, w, s = evaluate(P, np.zeros(1), y[None])
    _, nq = kf.q_offsets(len(model.station_names), model.n_struts, model.n_wheels)
    Q1, R1, Q2, R2 = np.empty(nq), np.empty(len(model.station_names)), np.empty(nq), np.empty(len(model.station_names))
    kf.quantities(P, acc[0], w[0], s[0], Q1, R1)
    kernels.plain(kf.quantities)(P, acc[0], w[0], s[0], Q2, R2)
    assert np.array_equal(Q1, Q2) and np.array_equal(R1, R2)
