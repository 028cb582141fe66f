"""Runway profiles: geometry, builders, superposition, files and input errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from taxi_sim.errors import InputError
from taxi_sim.runway import (
    PAD_LENGTH,
    Profile,
    Runway,
    bump,
    dip,
    from_points,
    load_runway,
    ramp,
    spalls,
    step,
    superpose,
)

RUNWAYS = Path(__file__).resolve().parents[2] / "runways"
IN = 0.0254
FT = 0.3048


@pytest.fixture
def faced():
    """Rise 0->1 over [0, 1], a vertical face 1->3 at x = 1, level to 3, fall to 1 at x = 4."""
    return from_points([(0, 0), (1, 1), (1, 3), (3, 3), (4, 1)], name="faced")


# --------------------------------------------------------------------------
# elevation and slope
# --------------------------------------------------------------------------
def test_elevation_hand_values(faced):
    xs = [-1e6, -5.0, 0.0, 0.25, 0.5, 1.0, 2.0, 3.0, 3.5, 3.75, 4.0, 10.0, 1e6]
    want = [0.0, 0.0, 0.0, 0.25, 0.5, 3.0, 3.0, 3.0, 2.0, 1.5, 1.0, 1.0, 1.0]
    np.testing.assert_allclose(faced.elevation(xs), want, rtol=0, atol=1e-15)


def test_elevation_around_a_vertical_face(faced):
    # just before the face: on the rising element; at and after it: the upper side
    assert faced.elevation(1.0 - 1e-9) == pytest.approx(1.0 - 1e-9, abs=1e-15)
    assert faced.elevation(1.0) == 3.0
    assert faced.elevation(1.0 + 1e-9) == 3.0


def test_elevation_scalar_returns_float_and_arrays_keep_shape(faced):
    assert isinstance(faced.elevation(0.5), float)
    assert isinstance(faced.slope(0.5), float)
    grid = np.linspace(-2, 6, 24).reshape(4, 6)
    assert faced.elevation(grid).shape == (4, 6)
    assert faced.slope(grid).shape == (4, 6)
    np.testing.assert_array_equal(faced.elevation(grid).ravel(), faced.elevation(grid.ravel()))


def test_slope_hand_values(faced):
    xs = [-5.0, 0.0, 0.5, 1.0 - 1e-9, 1.0, 2.0, 3.0, 3.5, 4.0, 9.0]
    want = [0.0, 1.0, 1.0, 1.0, 0.0, 0.0, -2.0, -2.0, 0.0, 0.0]
    np.testing.assert_array_equal(faced.slope(xs), want)


def test_slope_never_infinite_at_faces():
    p = spalls(10.0, 0.5, 0.05, 3, 1.0)
    xs = np.concatenate([p.x, p.x - 1e-12, p.x + 1e-12, np.linspace(0, 20, 2001)])
    s = p.slope(xs)
    assert np.all(np.isfinite(s))
    # a rectangular profile has level elements only
    np.testing.assert_array_equal(s, 0.0)


def test_vertical_faces_at_the_ends():
    up_at_end = from_points([(0, 0), (1, 0), (1, 2)])
    assert up_at_end.elevation(0.999) == 0.0
    assert up_at_end.elevation(1.0) == 2.0
    assert up_at_end.elevation(50.0) == 2.0
    up_at_start = from_points([(0, 0), (0, 1), (1, 1)])
    assert up_at_start.elevation(-1.0) == 0.0  # nearest end vertex is (0, 0)
    assert up_at_start.elevation(0.0) == 1.0
    assert up_at_start.elevation(0.5) == 1.0


def test_single_vertex_profile_is_level():
    p = from_points([(5.0, 0.2)])
    np.testing.assert_array_equal(p.elevation([-1e5, 5.0, 1e5]), 0.2)
    np.testing.assert_array_equal(p.slope([-1.0, 5.0, 9.0]), 0.0)


def test_padded_arrays(faced):
    px, pz = faced.padded_x, faced.padded_z
    assert px.dtype == np.float64 and pz.dtype == np.float64
    assert px.flags["C_CONTIGUOUS"] and pz.flags["C_CONTIGUOUS"]
    np.testing.assert_array_equal(px, [-PAD_LENGTH, 0, 1, 1, 3, 4, 4 + PAD_LENGTH])
    np.testing.assert_array_equal(pz, [0, 0, 1, 3, 3, 1, 1])
    assert PAD_LENGTH == 1.0e4
    with pytest.raises(ValueError):
        faced.x[0] = 5.0  # read-only: a shared profile cannot be changed by accident


def test_window_covers_the_elements_under_a_tire(faced):
    i0, i1 = faced.window(0.5, 1.5)
    np.testing.assert_array_equal(faced.padded_x[i0:i1], [0, 1, 1, 3])
    i0, i1 = faced.window(-100.0, -50.0)  # before the profile: the leading pad element
    np.testing.assert_array_equal(faced.padded_x[i0:i1], [-PAD_LENGTH, 0])
    i0, i1 = faced.window(20.0, 30.0)
    np.testing.assert_array_equal(faced.padded_x[i0:i1], [4, 4 + PAD_LENGTH])


@pytest.mark.parametrize("points, fragment", [
    ([(0, 0), (2, 0), (1, 0)], "backwards at vertex 2"),
    ([(0, 0), (1, 0), (1, 1), (1, 2)], "more than two vertices"),
    ([(0, 0), (np.nan, 0)], "not finite"),
    ([(0, 0), (1, np.inf)], "not finite"),
])
def test_profile_rejects_bad_vertices(points, fragment):
    with pytest.raises(ValueError, match=fragment):
        from_points(points)


def test_profile_rejects_empty():
    with pytest.raises(ValueError, match="at least one vertex"):
        Profile([], [])


# --------------------------------------------------------------------------
# builders
# --------------------------------------------------------------------------
def vertices(p: Profile):
    return np.column_stack([p.x, p.z])


def test_bump_vertices():
    np.testing.assert_array_equal(vertices(bump(10.0, 0.5, 0.1)),
                                  [[10, 0], [10, 0.1], [10.5, 0.1], [10.5, 0]])


def test_dip_vertices():
    np.testing.assert_array_equal(vertices(dip(10.0, 0.5, 0.1)),
                                  [[10, 0], [10, -0.1], [10.5, -0.1], [10.5, 0]])


def test_step_vertices_up_and_down():
    np.testing.assert_array_equal(vertices(step(3.0, 0.05)), [[3, 0], [3, 0.05]])
    down = step(3.0, -0.05)
    np.testing.assert_array_equal(vertices(down), [[3, 0], [3, -0.05]])
    assert down.elevation(2.9) == 0.0 and down.elevation(3.0) == -0.05


def test_ramp_vertices_and_level_after():
    r = ramp(2.0, 4.0, 0.2)
    np.testing.assert_array_equal(vertices(r), [[2, 0], [6, 0.2]])
    assert r.elevation(4.0) == pytest.approx(0.1, abs=1e-15)
    assert r.elevation(100.0) == 0.2
    assert r.slope(3.0) == pytest.approx(0.05, abs=1e-15)


def test_spalls_vertices_and_pitch():
    p = spalls(10.0, 0.5, 0.05, 3, 2.0)
    want = []
    for lead in (10.0, 12.0, 14.0):
        want += [[lead, 0], [lead, -0.05], [lead + 0.5, -0.05], [lead + 0.5, 0]]
    np.testing.assert_allclose(vertices(p), want, rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.array(p.obstacles()), [(10.0, 10.5), (12.0, 12.5), (14.0, 14.5)], rtol=1e-12)


def test_spalls_edge_to_edge_is_one_dip():
    p = spalls(10.0, 0.6, 0.05, 3, 0.6)
    np.testing.assert_allclose(vertices(p), [[10, 0], [10, -0.05], [11.8, -0.05], [11.8, 0]], atol=1e-12)


@pytest.mark.parametrize("build", [
    lambda: bump(0, 0, 0.1), lambda: bump(0, 1, -0.1), lambda: dip(0, -1, 0.1), lambda: dip(0, 1, 0),
    lambda: step(0, 0), lambda: ramp(0, 0, 1), lambda: ramp(0, 1, 0),
    lambda: spalls(0, 1, 0.1, 0, 2), lambda: spalls(0, 1, 0.1, 2.5, 2), lambda: spalls(0, 1, 0.1, 2, 0.5),
    lambda: bump(np.nan, 1, 0.1),
])
def test_builders_reject_bad_sizes(build):
    with pytest.raises(ValueError):
        build()


# --------------------------------------------------------------------------
# superposition
# --------------------------------------------------------------------------
def test_superpose_matches_summed_elevations_at_random_x():
    parts = [from_points([(0, 0), (30, 0)]), bump(10.0, 1.0, 0.1), dip(10.5, 1.0, 0.05), ramp(9.0, 4.0, 0.2),
             step(10.5, 0.03), spalls(5.0, 0.6, 0.02, 4, 2.0), from_points([(8, 0), (9, 0.01), (12, -0.02)])]
    total = superpose(*parts)
    rng = np.random.default_rng(7)
    xs = np.concatenate([rng.uniform(-5, 35, 5000), total.x, total.x - 1e-9, total.x + 1e-9])
    want = sum(p.elevation(xs) for p in parts)
    np.testing.assert_allclose(total.elevation(xs), want, rtol=0, atol=1e-12)
    # slopes too, away from vertices
    xr = rng.uniform(-5, 35, 2000)
    np.testing.assert_allclose(total.slope(xr), sum(p.slope(xr) for p in parts), rtol=0, atol=1e-9)
    assert np.all(np.diff(total.x) >= 0)


def test_superpose_faces_exact_and_no_redundant_vertices():
    # a bump on a flat base: just the bump's vertices plus the base ends
    total = superpose(from_points([(0, 0), (20, 0)]), bump(10.0, 1.0, 0.1))
    np.testing.assert_array_equal(vertices(total), [[0, 0], [10, 0], [10, 0.1], [11, 0.1], [11, 0], [20, 0]])
    # two walls that cancel at x = 1 leave no face there
    merged = superpose(dip(0.0, 1.0, 0.1), dip(1.0, 1.0, 0.1))
    np.testing.assert_array_equal(vertices(merged), [[0, 0], [0, -0.1], [2, -0.1], [2, 0]])
    # collinear pieces merge: two ramps end to end on one line
    line = superpose(ramp(0.0, 1.0, 1.0), ramp(1.0, 1.0, 1.0))
    np.testing.assert_allclose(vertices(line), [[0, 0], [2, 2]], atol=1e-15)


def test_superpose_of_overlapping_bumps_adds_heights():
    total = superpose(bump(0.0, 2.0, 0.1), bump(1.0, 2.0, 0.1))
    assert total.elevation(0.5) == pytest.approx(0.1)
    assert total.elevation(1.5) == pytest.approx(0.2)
    assert total.elevation(2.5) == pytest.approx(0.1)
    assert total.elevation(3.5) == 0.0
    assert np.count_nonzero(total.x == 1.0) == 2  # the second bump's face stays vertical


# --------------------------------------------------------------------------
# mirroring and obstacles
# --------------------------------------------------------------------------
def test_mirrored_profile():
    p = superpose(from_points([(0, 0), (10, 0)]), ramp(2.0, 2.0, 0.2), bump(6.0, 1.0, 0.05))
    m = p.mirrored()
    assert m.extent == p.extent
    rng = np.random.default_rng(3)
    xs = rng.uniform(-2, 12, 3000)
    np.testing.assert_allclose(m.elevation(10.0 - xs), p.elevation(xs), atol=1e-12)
    np.testing.assert_allclose(m.slope(10.0 - xs), -p.slope(xs), atol=1e-12)
    np.testing.assert_allclose(vertices(m.mirrored()), vertices(p), atol=1e-12)
    # the ramp now falls from 0.2 at x = 6 to 0 at x = 8; the bump spans [3, 4]
    assert m.elevation(5.0) == pytest.approx(0.2) and m.elevation(9.0) == 0.0
    assert m.elevation(3.5) == pytest.approx(0.25)


def test_obstacles():
    base = from_points([(0, 0), (100, 0)])
    assert superpose(base, bump(40.0, 1.0, 0.1)).obstacles() == [(40.0, 41.0)]
    assert superpose(base, step(40.0, 0.1)).obstacles() == [(40.0, 40.0)]
    assert superpose(base, ramp(40.0, 2.0, 0.1)).obstacles() == [(40.0, 42.0)]
    two = superpose(base, ramp(40.0, 2.0, 0.1), bump(60.0, 1.0, 0.05))
    assert two.obstacles() == [(40.0, 42.0), (60.0, 61.0)]
    assert base.obstacles() == []
    # a bump as high as the level after a later ramp is still an obstacle
    mixed = superpose(base, bump(20.0, 1.0, 0.1), ramp(40.0, 2.0, 0.1), dip(60.0, 1.0, 0.05))
    assert mixed.obstacles() == [(20.0, 21.0), (40.0, 42.0), (60.0, 61.0)]
    stairs = superpose(base, step(40.0, 0.1), step(45.0, 0.1))
    assert stairs.obstacles() == [(40.0, 45.0)]
    rough = from_points([(10, 0), (11, 0.01), (12, -0.01), (13, 0)], measured=True).extended(0, 50)
    assert rough.obstacles() == [(10.0, 13.0)]


def test_extended_adds_level_ground():
    p = bump(10.0, 1.0, 0.1).extended(0.0, 50.0)
    assert p.extent == (0.0, 50.0)
    np.testing.assert_array_equal(p.elevation([0.0, 5.0, 10.5, 30.0]), [0, 0, 0.1, 0])
    with pytest.raises(ValueError, match="does not contain"):
        p.extended(5.0, 60.0)


# --------------------------------------------------------------------------
# Runway
# --------------------------------------------------------------------------
def test_runway_sides():
    flat = from_points([(0, 0), (10, 0)])
    b = superpose(flat, bump(5, 1, 0.1))
    r = Runway.sided(b, flat, name="t")
    assert not r.is_uniform
    assert r.profile_for(1.5) is b and r.profile_for(-1.5) is flat and r.profile_for(0.0) is flat
    u = Runway.uniform(flat, name="u")
    assert u.is_uniform and u.profile_for(3.0) is u.profile_for(-3.0)
    m = r.mirrored()
    assert m.left.elevation(4.5) == pytest.approx(0.1) and m.right.elevation(4.5) == 0.0


# --------------------------------------------------------------------------
# files: csv import
# --------------------------------------------------------------------------
POINTS = [(0.0, 0.0), (1.5, 0.01), (1.5, 0.03), (2.25, -0.02), (4.0, 0.0)]


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("csv_text", [
    "x,z\n" + "".join(f"{x},{z}\n" for x, z in POINTS),
    "".join(f"{x},{z}\n" for x, z in POINTS),
    "x z\n" + "".join(f"{x}   {z}\n" for x, z in POINTS),
    "# comment line\n\n" + "".join(f"{x}\t{z}\n" for x, z in POINTS),
    "x_ft, z_ft\n" + "".join(f"{x}, {z}\n" for x, z in POINTS),
])
def test_csv_matches_points_form(tmp_path, csv_text):
    write(tmp_path / "p.csv", csv_text)
    pts = "\n".join(f"  - [{x}, {z}]" for x, z in POINTS)
    a = load_runway(write(tmp_path / "a.yaml", "length_unit: ft\ncsv: p.csv\n"))
    b = load_runway(write(tmp_path / "b.yaml", f"length_unit: ft\npoints:\n{pts}\n"))
    np.testing.assert_allclose(vertices(a.left), vertices(b.left), rtol=0, atol=1e-15)
    np.testing.assert_allclose(a.left.x, np.array(POINTS)[:, 0] * FT, rtol=1e-12)
    assert a.left.measured and not b.left.measured
    assert a.csv_paths == (tmp_path / "p.csv",)


@pytest.mark.filterwarnings("ignore::taxi_sim.runway.ProfileWarning")  # white noise: no long waves
def test_large_csv_loads(tmp_path):
    x = np.arange(40000) * 0.05
    z = 0.01 * np.sin(x)
    np.savetxt(tmp_path / "big.csv", np.column_stack([x, z]), delimiter=",", header="x,z", comments="")
    r = load_runway(write(tmp_path / "big.yaml", "csv: big.csv\n"))
    assert r.left.x.size == 40000
    np.testing.assert_allclose(r.left.z, z, rtol=0, atol=1e-15)


def test_points_features_and_csv_superpose(tmp_path):
    write(tmp_path / "p.csv", "0,0\n10,0.01\n")
    r = load_runway(write(tmp_path / "r.yaml", """
points: [[0, 0], [20, 0.02]]
features:
  - {type: bump, start: 5, length: 1, height: 0.1}
csv: p.csv
extent: [-10, 30]
"""))
    xs = np.linspace(-12, 32, 441)
    want = (from_points([(0, 0), (20, 0.02)]).elevation(xs) + bump(5, 1, 0.1).elevation(xs)
            + from_points([(0, 0), (10, 0.01)]).elevation(xs))
    np.testing.assert_allclose(r.left.elevation(xs), want, atol=1e-12)
    assert r.left.extent == (-10.0, 30.0)


def test_units_in_values_and_length_unit(tmp_path):
    r = load_runway(write(tmp_path / "r.yaml", """
length_unit: in
extent: ['0 m', '50 ft']
features:
  - {type: bump, start: '10 ft', length: 36, height: '76.2 mm'}
"""))
    assert r.left.extent == pytest.approx((0.0, 50 * FT))
    np.testing.assert_allclose(r.left.obstacles(), [(10 * FT, 10 * FT + 36 * IN)], rtol=1e-12)
    assert r.left.z.max() == pytest.approx(3 * IN, abs=1e-12)
    assert r.name == "r" and r.title == "r" and "bump" in r.source


# --------------------------------------------------------------------------
# shipped runway files
# --------------------------------------------------------------------------
SHIPPED = sorted(RUNWAYS.glob("*.yaml"))


def test_every_expected_file_is_shipped():
    names = {p.stem for p in SHIPPED}
    assert {"flat", "bump-36x3in", "dip-20x3in", "bump-6x3in", "ramp-4ft-3in", "spalls-pair-2ft-2.5in",
            "spalls-six-2ft-2in", "measured-example", "one-side-bump"} <= names


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_file_loads_with_room_around_obstacles(path):
    r = load_runway(path)
    assert r.name == path.stem and r.title and r.description
    for side in r.profiles:
        spans = side.obstacles()
        if not spans or path.stem == "measured-3track":  # a whole-runway profile has no obstacle at 100 m
            continue
        assert spans[0][0] == pytest.approx(100.0, abs=1e-9)
        if "extent:" in r.source:  # an extent is a plotting hint: it leaves room around the obstacles
            a, b = side.extent
            assert spans[0][0] - a >= 60.0
            assert b - spans[-1][1] >= 150.0


def test_flat_file():
    r = load_runway(RUNWAYS / "flat.yaml")
    assert r.left.extent == (0.0, 3000.0)
    np.testing.assert_array_equal(r.left.z, 0.0)
    assert r.left.obstacles() == []


@pytest.mark.parametrize("stem, length, height", [
    ("bump-36x3in", 36 * IN, 3 * IN), ("dip-20x3in", 20 * IN, -3 * IN), ("bump-6x3in", 6 * IN, 3 * IN)])
def test_rectangular_validation_obstacles(stem, length, height):
    p = load_runway(RUNWAYS / f"{stem}.yaml").left
    [(a, b)] = p.obstacles()
    assert b - a == pytest.approx(length, abs=1e-12)
    # vertical faces: two vertices at each wall
    assert np.count_nonzero(p.x == a) == 2 and np.count_nonzero(p.x == b) == 2
    assert p.elevation(a) == pytest.approx(height, abs=1e-12)
    assert p.elevation((a + b) / 2) == pytest.approx(height, abs=1e-12)
    assert p.elevation(b) == 0.0 and p.elevation(a - 1e-9) == 0.0


def test_bump_6x3in_exact_size():
    p = load_runway(RUNWAYS / "bump-6x3in.yaml").left
    [(a, b)] = p.obstacles()
    assert b - a == pytest.approx(0.1524, abs=1e-12)
    assert p.z.max() - p.z.min() == pytest.approx(0.0762, abs=1e-12)


def test_ramp_file():
    p = load_runway(RUNWAYS / "ramp-4ft-3in.yaml").left
    [(a, b)] = p.obstacles()
    assert b - a == pytest.approx(4 * FT, abs=1e-12)
    assert p.slope((a + b) / 2) == pytest.approx(3 * IN / (4 * FT), rel=1e-12)
    assert p.elevation(b + 10.0) == pytest.approx(3 * IN, abs=1e-12)
    assert not np.any(np.diff(p.x) == 0)  # no vertical face on a ramp


@pytest.mark.parametrize("stem, count, depth, pitch", [
    ("spalls-pair-2ft-2.5in", 2, 2.5 * IN, 20 * FT), ("spalls-six-2ft-2in", 6, 2 * IN, 15 * FT)])
def test_spall_files(stem, count, depth, pitch):
    r = load_runway(RUNWAYS / f"{stem}.yaml")
    p = r.left
    spans = p.obstacles()
    assert len(spans) == count
    for a, b in spans:
        assert b - a == pytest.approx(2 * FT, abs=1e-12)
        assert p.elevation((a + b) / 2) == pytest.approx(-depth, abs=1e-12)
        assert np.count_nonzero(p.x == a) == 2 and np.count_nonzero(p.x == b) == 2
    np.testing.assert_allclose(np.diff([a for a, _ in spans]), pitch, rtol=1e-12)
    assert f"{pitch / FT:.0f} ft" in r.description


def test_measured_example_file():
    r = load_runway(RUNWAYS / "measured-example.yaml")
    p = r.left
    assert p.measured and len(r.csv_paths) == 1 and r.csv_paths[0].name == "measured-example.csv"
    assert 300 <= p.x.size <= 1000
    assert p.obstacles() == [(100.0, 200.0)]
    assert 0.001 < np.std(p.z[(p.x >= 100) & (p.x <= 200)]) < 0.02
    assert "synthetic" in r.description.lower()


def test_one_side_bump_file():
    r = load_runway(RUNWAYS / "one-side-bump.yaml")
    assert not r.is_uniform
    assert r.profile_for(2.0) is r.left and r.profile_for(-2.0) is r.right
    [(a, b)] = r.left.obstacles()
    assert (a, b) == pytest.approx((100.0, 100.0 + 36 * IN), abs=1e-12)
    assert r.left.z.max() == pytest.approx(3 * IN, abs=1e-12)
    assert r.right.obstacles() == [] and np.all(r.right.z == 0.0)
    assert r.right.extent == r.left.extent == (0.0, 500.0)


# --------------------------------------------------------------------------
# bad input files
# --------------------------------------------------------------------------
BAD = {
    "x backwards": ("points: [[0, 0], [5, 0], [3, 0]]\n", "points[2]", "backwards"),
    "three at one x": ("points: [[0, 0], [1, 0], [1, 1], [1, 2]]\n", "points[3]", "more than two"),
    "nan": ("points: [[0, 0], [.nan, 0]]\n", "points[1]", "not finite"),
    "inf": ("points: [[0, 0], [1, .inf]]\n", "points[1]", "not finite"),
    "not a pair": ("points: [[0, 0], [1, 2, 3]]\n", "points[1]", "[x, z] pair"),
    "unknown unit": ("points: [[0, 0], ['1 furlongz', 0]]\n", "points[1]", "unknown unit"),
    "wrong dimension": ("features:\n  - {type: bump, start: 1, length: '3 psi', height: 0.1}\n",
                        "features[0].length", "pressure"),
    "bad length_unit": ("length_unit: parsecz\npoints: [[0, 0], [1, 0]]\n", "length_unit", "not a length unit"),
    "length_unit not a length": ("length_unit: psi\npoints: [[0, 0], [1, 0]]\n", "length_unit", "pressure"),
    "unknown type": ("features:\n  - {type: bumpp, start: 1, length: 1, height: 0.1}\n",
                     "features[0].type", "did you mean 'bump'"),
    "missing type": ("features:\n  - {start: 1, length: 1, height: 0.1}\n", "features[0]", "missing key 'type'"),
    "missing key": ("features:\n  - {type: bump, start: 1, length: 1}\n", "features[0]", "missing key 'height'"),
    "unknown feature key": ("features:\n  - {type: bump, start: 1, length: 1, hieght: 0.1, height: 0.1}\n",
                            "features[0].hieght", "did you mean 'height'"),
    "non-positive length": ("features:\n  - {type: dip, start: 1, length: 0, depth: 0.1}\n",
                            "features[0].length", "greater than zero"),
    "negative depth": ("features:\n  - {type: spall, start: 1, length: 1, depth: -0.1}\n",
                       "features[0].depth", "greater than zero"),
    "zero step": ("features:\n  - {type: step, at: 1, height: 0}\n", "features[0].height", "must not be zero"),
    "zero count": ("features:\n  - {type: spalls, start: 1, length: 1, depth: 0.1, count: 0, spacing: 2}\n",
                   "features[0].count", "whole number"),
    "fractional count": ("features:\n  - {type: spalls, start: 1, length: 1, depth: 0.1, count: 2.5, spacing: 2}\n",
                         "features[0].count", "whole number"),
    "overlapping spalls": ("features:\n  - {type: spalls, start: 1, length: 1, depth: 0.1, count: 3, "
                           "spacing: 0.5}\n", "features[0].spacing", "overlap"),
    "empty profile": ("name: nothing here\n", "bad.yaml", "empty profile"),
    "empty features": ("features: []\n", "bad.yaml", "empty profile"),
    "unknown top key": ("pionts: [[0, 0], [1, 0]]\n", "pionts", "did you mean 'points'"),
    "csv missing": ("csv: nowhere.csv\n", "csv", "not found"),
    "extent too short": ("points: [[0, 0], [10, 0]]\nextent: [2, 8]\n", "extent", "does not contain"),
    "extent reversed": ("points: [[0, 0], [10, 0]]\nextent: [20, -5]\n", "extent", "less than"),
    "extent not a pair": ("points: [[0, 0], [10, 0]]\nextent: [0]\n", "extent", "[x_first, x_last]"),
    "sides and top-level points": ("points: [[0, 0]]\nleft: {points: [[0, 0]]}\nright: {points: [[0, 0]]}\n",
                                   "points", "not allowed"),
    "missing right": ("left: {points: [[0, 0], [1, 0]]}\n", "bad.yaml", "missing key 'right'"),
    "empty side": ("left: {points: [[0, 0], [1, 0]]}\nright: {extent: [0, 1]}\n", "right", "empty profile"),
}


def _line_of(message: str):
    head = message.split(": ", 1)[0]
    return int(head.rsplit(":", 1)[1]) if ":" in head else None


@pytest.mark.parametrize("case", sorted(BAD), ids=str)
def test_bad_runway_file(tmp_path, case):
    text, key, fragment = BAD[case]
    path = write(tmp_path / "bad.yaml", text)
    with pytest.raises(InputError) as info:
        load_runway(path)
    message = str(info.value)
    assert "bad.yaml" in message
    assert key in message
    assert fragment in message
    assert "\n" not in message
    assert info.value.line is not None


BAD_CSV = {
    "one row": ("x,z\n0,0\n", None, "at least 2 rows"),
    "no rows": ("x,z\n", None, "at least 2 rows"),
    "wrong column count": ("x,z\n0,0\n1,0\n2,0,5\n3,0\n", 4, "3 columns"),
    "one column whitespace": ("0 0\n1 0\n2\n", 3, "1 column,"),
    "not a number": ("0,0\n1,abc\n", 2, "'abc'"),
    "backwards": ("0,0\n2,0\n1,0\n", 3, "backwards"),
    "three at one x": ("0,0\n1,0\n1,1\n1,2\n", 4, "more than two"),
    "nan": ("0,0\n1,nan\n", 2, "not finite"),
}


@pytest.mark.parametrize("case", sorted(BAD_CSV), ids=str)
def test_bad_csv(tmp_path, case):
    text, line, fragment = BAD_CSV[case]
    write(tmp_path / "prof.csv", text)
    path = write(tmp_path / "bad.yaml", "csv: prof.csv\n")
    with pytest.raises(InputError) as info:
        load_runway(path)
    message = str(info.value)
    assert "prof.csv" in message and "bad.yaml" in message and "'csv'" in message
    assert fragment in message
    assert info.value.line == line
    assert "\n" not in message


def test_unit_errors_name_length_unit(tmp_path):
    path = write(tmp_path / "bad.yaml",
                 "length_unit: in\nfeatures:\n  - {type: bump, start: 1, length: '3 psi', height: 3}\n")
    with pytest.raises(InputError) as info:
        load_runway(path)
    assert info.value.line == 3 and info.value.key == "features[0].length"
    assert "bare number is in length_unit, in" in str(info.value)


def test_error_lines_point_at_the_bad_item(tmp_path):
    path = write(tmp_path / "bad.yaml", "name: x\npoints:\n  - [0, 0]\n  - [5, 0]\n  - [3, 0]\n")
    with pytest.raises(InputError) as info:
        load_runway(path)
    assert info.value.line == 5
    assert info.value.key == "points[2]"
    assert "5 m" in str(info.value) and "3 m" in str(info.value)


def test_missing_runway_file(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_runway(tmp_path / "nope.yaml")
