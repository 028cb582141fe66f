"""Speed profiles (taxi_sim.dynamics.motion) and their use in a run."""

from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, simulate
from taxi_sim.dynamics.motion import Accelerating, ConstantSpeed, thrust_roll

DATA = Path(__file__).resolve().parents[1] / "data"


def test_constant_speed_is_exact():
    m = ConstantSpeed(90.0, 30.0)
    t = np.linspace(0, 3, 7)
    np.testing.assert_array_equal(m.x(t), 90.0 + 30.0 * t)
    np.testing.assert_array_equal(m.speed(t), 30.0)


def test_takeoff_roll_with_constant_acceleration_matches_closed_form():
    m = Accelerating(0.0, 10.0, 2.0, 70.0, stop_at_end=True)
    assert m.end_time == pytest.approx(30.0)
    t = np.array([0.0, 5.0, 30.0, 40.0])
    np.testing.assert_allclose(m.speed(t), [10.0, 20.0, 70.0, 70.0])
    np.testing.assert_allclose(m.x(t), [0.0, 75.0, 10 * 30 + 900.0, 1200.0 + 700.0])


def test_thrust_roll_without_aerodynamics_is_uniform_acceleration():
    """m dV/dt = T - mu W: constant acceleration (T - mu W)/m; RK4 is exact for it."""
    mass, thrust, mu = 1.0e5, 3.0e5, 0.02
    m = thrust_roll(0.0, 5.0, 80.0, mass, thrust, mu, 0.0, 0.0, 1.225, mass * 9.80665)
    a = (thrust - mu * mass * 9.80665) / mass
    t = np.linspace(0, m.end_time, 11)
    np.testing.assert_allclose(m.speed(t), 5.0 + a * t, rtol=1e-12)
    np.testing.assert_allclose(m.x(t), 5.0 * t + 0.5 * a * t * t, rtol=1e-9, atol=1e-9)
    assert m.speed(m.end_time) == pytest.approx(80.0)


def test_thrust_roll_with_drag_is_slower_than_without():
    args = (0.0, 5.0, 80.0, 1.0e5, 3.0e5, 0.02)
    free = thrust_roll(*args, 0.0, 0.0, 1.225, 1.0e5 * 9.80665)
    drag = thrust_roll(*args, 30.0, 0.0, 1.225, 1.0e5 * 9.80665)
    assert drag.end_time > free.end_time


def test_a_takeoff_roll_records_the_speed_and_ends_at_rotation(tmp_path):
    text = (DATA / "scenario-bump.yaml").read_text().replace(
        "speed: 60 kn", "motion: {type: takeoff, start_speed: '50 kn', acceleration: '3 m/s^2', "
                        "rotation_speed: '55 kn'}")
    path = tmp_path / "roll.yaml"
    path.write_text(text.replace("../../runways/", str(DATA.parents[1] / "runways") + "/").replace(
        "tricycle.yaml", str(DATA / "tricycle.yaml")))
    sc = load_scenario(path)
    r = simulate(sc)
    assert r.status == "ok"
    v = r["/airframe"]["speed_mps"]
    assert v[0] == pytest.approx(50 * 0.514444, rel=1e-4)
    t_rot = (55 - 50) * 0.514444444 / 3.0
    assert r.times[-1] <= t_rot + 1e-9 and v[-1] == pytest.approx(55 * 0.5144444, rel=1e-3)
    np.testing.assert_allclose(np.diff(r["/airframe"]["nose_gear_x_m"]) > 0, True)
    # the step bound used the largest speed
    assert r.stats["max_step_s"] * 55 * 0.514444 <= r.stats["step_length_m"] * (1 + 1e-9)


def test_one_time_gives_the_value_of_the_table_at_that_time_bit_for_bit():
    """x(t) and V(t) for one time (the scalar path, without arrays) equal the vectorized ones exactly, for
    times before, inside, on the knots of and after the segment table, and nan where the time is nan."""
    from taxi_sim.dynamics.motion import force_roll

    profiles = [ConstantSpeed(3.0, 30.0), Accelerating(1.0, 5.0, 2.0, 40.0),
                Accelerating(1.0, 50.0, -2.0, 0.0, stop_at_end=True, kind="landing"),
                force_roll(0.0, 5.0, 60.0, lambda v: 3.0 - 1e-3 * v * v)]
    rng = np.random.default_rng(3)
    for m in profiles:
        ts = np.concatenate([rng.uniform(-5.0, 60.0, 300), m.t, [0.0, -1.0]])
        X, V = m.x(ts), m.speed(ts)
        for i, t in enumerate(ts):
            for one in (float(t), np.float64(t), int(t) if t == int(t) else float(t)):
                x, v = m.x(one), m.speed(one)
                assert isinstance(x, np.floating) and isinstance(v, np.floating)
                assert x == X[i] and v == V[i], (m.kind, t)
        assert np.isnan(m.x(float("nan"))) and np.isnan(m.x(np.array([np.nan]))[0])
