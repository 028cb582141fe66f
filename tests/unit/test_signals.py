"""The signal table: fields declared once; topics, batches, descriptions, peaks and the README from it."""

from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, simulate
from taxi_sim.results.outputs import batch
from taxi_sim.analysis.peaks import sweep_columns
from taxi_sim.results.signals import SIGNALS, describe, expand, ident, lookup, markdown_table, topic_fields

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"


@pytest.fixture(scope="module")
def run():
    return simulate(load_scenario(DATA / "scenario-bump.yaml").with_(duration=0.3, output_rate=200.0))


def test_each_field_is_declared_once():
    keys = [(s.topic, s.name) for s in SIGNALS]
    assert len(keys) == len(set(keys))
    assert all(s.type in ("number", "boolean") and s.description and s.source for s in SIGNALS)


def test_batches_hold_exactly_the_declared_fields(run):
    topics = topic_fields(run.model)
    assert set(run.topics) == set(topics)
    for topic, fields in topics.items():
        assert set(run[topic]) == set(fields), topic
        for f, kind in fields.items():
            a = run[topic][f]
            assert len(a) == len(run.times)
            assert (a.dtype == bool) == (kind == "boolean"), (topic, f)


def test_batch_recomputed_from_states_equals_the_run(run):
    m = run.model
    n = m.n
    pos = np.column_stack([run["/airframe"]["cg_height_m"], run["/airframe"]["pitch_rad"] + run.trim.position[1],
                           run["/airframe"]["roll_rad"] + run.trim.position[2]] +
                          [run["/airframe"][f"q_{ident(k)}"] for k in m.mode_names] +
                          [run[f"/strut/{s}"]["axle_z_m"] for s in m.strut_names])
    vel = np.column_stack([run["/airframe"]["heave_rate_mps"], run["/airframe"]["pitch_rate_radps"],
                           run["/airframe"]["roll_rate_radps"]] +
                          [run["/airframe"][f"q_{ident(k)}_rate"] for k in m.mode_names] + [np.zeros((len(run.times), m.n_struts))])
    assert pos.shape[1] == n
    out = batch(m, run.trim.position, run.times, np.hstack([pos, vel]))
    np.testing.assert_allclose(out["/strut/nose"]["air_force_N"], run["/strut/nose"]["air_force_N"], rtol=1e-12)
    np.testing.assert_allclose(out["/wheel/nose-l"]["vertical_load_N"], run["/wheel/nose-l"]["vertical_load_N"],
                               rtol=1e-12)


def test_describe_gives_units_and_the_most_specific_template():
    assert describe("/stations", "pilot_accel_g")[0] == "g"
    assert "rigid" in describe("/stations", "pilot_rigid_accel_g")[1]
    assert describe("/strut/main-left-1", "force_N") == ("N", lookup("/strut/x", "force_N").description)
    assert describe("/nowhere", "x") == ("", "")


def test_peak_keys_and_sweep_columns_come_from_the_table(run):
    declared = {key for s in SIGNALS for key in s.peaks}
    for d in run.peaks["struts"].values():
        assert {"max_vertical_N", "min_vertical_N", "max_abs_drag_N", "max_stroke_m", "min_stroke_m"} <= set(d)
        for key in declared & set(d):
            assert f"{key}_t_s" in d and f"{key}_x_m" in d
    cols = sweep_columns(run)
    assert cols["peak_pilot_accel_g"] == run.peaks["stations_accel_g"]["pilot"]
    assert cols["strut.nose.max_vertical_N"] == run.peaks["struts"]["nose"]["max_vertical_N"]


def test_peak_x_is_the_nose_gear_station_at_the_peak_time(run):
    for d in run.peaks["stations"].values():
        assert d["accel_g_x_m"] == pytest.approx(float(run.model.motion.x(d["accel_g_t_s"])))


def test_expand_covers_every_component(run):
    m = run.model
    fields = expand(m)
    assert sum(1 for _, _, _, t, _ in fields if t.startswith("/wheel/")) == len(m.wheel_names) * sum(
        1 for s in SIGNALS if s.topic.startswith("/wheel/"))


def test_readme_topic_table_is_the_generated_one():
    text = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    start = text.index(markdown_table().splitlines()[0])
    end = start
    while end < len(text) and text[end].startswith("|"):
        end += 1
    assert "\n".join(text[start:end]) == markdown_table()


def test_each_field_is_its_own_component_of_the_compiled_forces(run):
    """The assembled fields (component-major views) against the compiled forces evaluated here at the run's
    states: each wheel's and strut's row of its own component, the stations' A10 sums, the states less trim."""
    from taxi_sim.dynamics.compiled import evaluate, pack
    from taxi_sim.kernels import airframe as kf
    from taxi_sim.kernels import tire as kt
    from taxi_sim.results.outputs import assemble

    m = run.model
    rng = np.random.default_rng(4)
    t = run.times[:40]
    Y = np.tile(np.concatenate([run.trim.position, np.zeros(m.n)]), (len(t), 1))
    Y += rng.normal(0.0, 1e-3, Y.shape)  # every component different from every other
    acc, w, s = evaluate(pack(m, float(t[-1])), t, Y)
    out = assemble(m, run.trim.position, t, Y, acc, w, s)
    for j, name in enumerate(m.wheel_names):
        o = out[f"/wheel/{name}"]
        np.testing.assert_array_equal(o["vertical_load_N"], w[:, kt.VERTICAL, j])
        np.testing.assert_array_equal(o["deflection_m"], w[:, kt.DEFLECTION, j])
        np.testing.assert_array_equal(o["in_contact"], w[:, kt.CONTACT, j] > 0.5)
        assert o["vertical_load_N"].flags.c_contiguous
    for i, name in enumerate(m.strut_names):
        o = out[f"/strut/{name}"]
        np.testing.assert_array_equal(o["stroke_m"], s[:, kf.R_STROKE, i])
        np.testing.assert_array_equal(o["force_N"], s[:, kf.R_FORCE, i])
        np.testing.assert_array_equal(o["axle_z_m"], Y[:, m.n_air + i])
    np.testing.assert_array_equal(out["/airframe"]["pitch_rad"], Y[:, 1] - run.trim.position[1])
    np.testing.assert_array_equal(out["/airframe"]["roll_rate_radps"], Y[:, m.n + 2])
    for k, st in enumerate(m.station_names):
        g = sum(acc[:, c] * m.S[k, c] for c in range(m.n_air)) / m.G0   # A10, term by term
        np.testing.assert_allclose(out["/stations"][f"{ident(st)}_accel_g"], g, rtol=1e-12, atol=1e-12)
