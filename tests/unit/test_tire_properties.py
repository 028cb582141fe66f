"""Properties of the tire models on random profiles and axle positions (hypothesis).

Both models (the paper's pneumatic model and the point-contact spring model),
the paper's C-130 20.00-20 tire.  Profiles are random piecewise-linear
vertex lists built through :func:`taxi_sim.runway.from_points` (vertical faces
included), evaluated on their padded arrays as the aircraft model does.

The model's own domain is a surface below the axle inside the tire circle
(the ``surface_above_axle`` flag); examples outside it are dropped with
``assume``.  Properties:

- loads finite, vertical load never negative (to rounding: at grazing contact
  the footprint area comes out as -3e-12 m^2 and the load as -3e-6 N, so the
  bound is -1e-9 L_t, half a milli-newton);
- no load out of contact (the least distance from the axle to the surface,
  computed here independently, beyond R0);
- the pneumatic loads continuous in axle position (most examples straddle a
  geometric event: a vertex under the axle, at the window's edge, or crossing
  the tire or the bottoming circle): a step of 1e-8 m changes
  them by less than 1e8 N/m x 1e-8 m = 1 N (their true slope is pressure x
  d(area)/dx + area x d(pressure)/dx: a few 1e6 N/m for this tire, 2e7 N/m
  deep in bottoming at 3 MN; rounding adds ~0.1 N; a jump of a newton or two
  fails);  the spring model's vertical load on profiles
  without vertical faces by at most its steepest table slope x the steepest
  profile slope x the step;
- mirroring the profile and the axle about a point: vertical load equal,
  drag opposite (drag is positive rearward), to 1e-6 of the load scale
  max(|F_v|, L_t) (the worst found is 7e-8: section ends cut from the 1e4-m
  padded end elements carry ~1e-12 m of rounding, which the square root of
  Eq. 28 at the R_b crossing magnifies);
- on flat ground, lowering the axle never decreases the vertical load.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from taxi_sim.runway import from_points
from taxi_sim.tire import PneumaticTire, SpringTire, TireParameters, load_tire

ROOT = Path(__file__).resolve().parents[2]
C130 = TireParameters.c130()
R0 = C130.outside_radius
MODELS = {"pneumatic": PneumaticTire(C130), "spring": SpringTire(C130)}
NOSE = load_tire(ROOT / "aircraft" / "tires" / "nose-40x15.5-16.yaml")
FLAT_TIRES = {"c130": C130, "nose-40x15.5-16": NOSE}
FLAT_MODELS = {(t, m): (PneumaticTire(p) if m == "pneumatic" else SpringTire(p))
               for t, p in FLAT_TIRES.items() for m in ("pneumatic", "spring")}

#: Lipschitz bound [N/m] of the pneumatic loads in axle x (generous: the true slope is a few 1e6).
LIPSCHITZ = 1.0e8
DX = 1.0e-8
#: Load scale [N] of the rounding tolerances: the C-130 tire's bottoming load L_t (489 kN).
LOAD_SCALE = C130.bottoming_load

PROPERTY = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])

finite = dict(allow_nan=False, allow_infinity=False)


@st.composite
def profiles(draw, vertical_faces=True, max_vertices=10):
    """A random profile: 2..max_vertices vertices over a few metres, elevations within +-0.2 m."""
    n = draw(st.integers(2, max_vertices))
    x0 = draw(st.floats(-50.0, 50.0, **finite))
    step = st.floats(0.01, 0.8, **finite)
    steps = draw(st.lists(st.one_of(st.just(0.0), step) if vertical_faces else step, min_size=n - 1,
                          max_size=n - 1))
    for i in range(1, len(steps)):  # at most two vertices at one x
        if steps[i] == 0.0 and steps[i - 1] == 0.0:
            steps[i] = 0.1
    x = x0 + np.concatenate([[0.0], np.cumsum(steps)])
    z = np.array(draw(st.lists(st.floats(-0.2, 0.2, **finite), min_size=n, max_size=n)))
    return from_points(np.column_stack([x, z]), name="random")


def events(profile, z, r0=R0, rb=C130.outside_radius - C130.bottoming_deflection):
    """Axle x where the geometry changes: a vertex under the axle, entering or leaving the window
    [x - R0, x + R0], crossing the tire circle R0 or the bottoming circle R_b."""
    out = [profile.x, profile.x - r0, profile.x + r0]
    for radius in (r0, rb):
        h2 = radius ** 2 - (z - profile.z) ** 2
        half = np.sqrt(np.where(h2 > 0, h2, np.nan))
        out += [profile.x - half, profile.x + half]
    x = np.concatenate(out)
    return x[np.isfinite(x)]


@st.composite
def cases(draw, vertical_faces=True, near_events=False):
    """(profile, axle x, axle z): the axle within a metre of the profile's ends, deflection -0.1 to 0.4 m.

    ``near_events``: most examples put the axle just before a geometric event (see :func:`events`),
    so that [x, x + DX] straddles it.
    """
    profile = draw(profiles(vertical_faces=vertical_faces))
    a, b = profile.extent
    x = draw(st.floats(a - 1.0, b + 1.0, **finite))
    deflection = draw(st.floats(-0.1, 0.4, **finite))
    z = float(profile.elevation(x)) + R0 - deflection
    if near_events and draw(st.integers(0, 3)):
        candidates = events(profile, z)
        x = float(candidates[draw(st.integers(0, len(candidates) - 1))]) - draw(st.floats(0.0, 1.0)) * DX
    return profile, x, z


def evaluate(model, profile, x, z):
    return MODELS[model].evaluate(profile.padded_x, profile.padded_z, np.atleast_1d(np.asarray(x, float)), z)


def in_domain(profile, x, z) -> bool:
    """The surface stays below the axle inside the tire circle (the model's flag)."""
    return not bool(evaluate("pneumatic", profile, x, z).surface_above_axle.any())


def distance_to_surface(profile, x, z) -> float:
    """Least distance [m] from (x, z) to the padded polyline, by brute force over every element."""
    px, pz = profile.padded_x, profile.padded_z
    ax, az = px[:-1], pz[:-1]
    dx, dz = np.diff(px), np.diff(pz)
    dd = dx * dx + dz * dz
    t = np.clip(((x - ax) * dx + (z - az) * dz) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    return float(np.sqrt(((ax + t * dx - x) ** 2 + (az + t * dz - z) ** 2).min()))


# --------------------------------------------------------------------------
@pytest.mark.parametrize("model", ["pneumatic", "spring"])
@PROPERTY
@given(case=cases())
def test_loads_are_finite_and_vertical_load_is_not_negative(model, case):
    profile, x, z = case
    assume(in_domain(profile, x, z))
    r = evaluate(model, profile, x, z)
    assert np.isfinite(r.vertical[0]) and np.isfinite(r.drag[0]), r
    assert np.isfinite(r.deflection[0])
    assert r.vertical[0] >= -1e-9 * LOAD_SCALE, r
    if model == "pneumatic":
        for name in ("pressure", "footprint_area", "drag_area", "lost_volume_fraction", "bottoming_vertical",
                     "bottoming_drag"):
            assert np.isfinite(getattr(r, name)[0]), name
        assert r.footprint_area[0] >= -1e-9 and r.bottoming_vertical[0] >= 0.0, r


@PROPERTY
@given(case=cases())
def test_pneumatic_no_load_out_of_contact(case):
    profile, x, z = case
    assume(in_domain(profile, x, z))
    gap = distance_to_surface(profile, x, z) - R0
    r = evaluate("pneumatic", profile, x, z)
    if gap > 1e-9 * R0:
        assert r.vertical[0] == 0.0 and r.drag[0] == 0.0 and not r.in_contact[0], (gap, r)
    elif gap < -1e-9 * R0:
        assert r.in_contact[0], (gap, r)


@PROPERTY
@given(case=cases())
def test_spring_no_load_out_of_contact(case):
    profile, x, z = case
    clearance = z - float(profile.elevation(x)) - R0  # the point under the axle
    r = evaluate("spring", profile, x, z)
    if clearance >= 0.0:
        assert r.vertical[0] == 0.0 and r.drag[0] == 0.0, (clearance, r)
    else:
        assert r.vertical[0] > 0.0


@PROPERTY
@given(case=cases(near_events=True))
def test_pneumatic_loads_continuous_in_axle_position(case):
    profile, x, z = case
    assume(in_domain(profile, x, z) and in_domain(profile, x + DX, z))
    r = evaluate("pneumatic", profile, [x, x + DX], z)
    bound = LIPSCHITZ * DX
    assert abs(r.vertical[1] - r.vertical[0]) < bound, r.vertical
    assert abs(r.drag[1] - r.drag[0]) < bound, r.drag


@PROPERTY
@given(case=cases(vertical_faces=False, near_events=True))
def test_spring_vertical_load_lipschitz_on_profiles_without_vertical_faces(case):
    profile, x, z = case
    table = MODELS["spring"].table
    stiffness = np.max(np.diff(table[:, 1]) / np.diff(table[:, 0]))
    slope = np.abs(np.diff(profile.z) / np.diff(profile.x)).max()
    r = evaluate("spring", profile, [x, x + DX], z)
    assert abs(r.vertical[1] - r.vertical[0]) <= stiffness * slope * DX * (1 + 1e-6) + 1e-6


@pytest.mark.parametrize("model", ["pneumatic", "spring"])
@PROPERTY
@given(case=cases())
def test_mirrored_profile_gives_equal_vertical_and_opposite_drag(model, case):
    profile, x, z = case
    assume(in_domain(profile, x, z))
    if model == "spring":
        # point contact: at a vertex the slope (right-continuous) is another element's after mirroring
        assume(np.abs(profile.x - x).min() > 1e-9)
    a, b = profile.extent
    mirrored = profile.mirrored()
    xm = (a + b) - x
    assume(in_domain(mirrored, xm, z))
    r = evaluate(model, profile, x, z)
    m = evaluate(model, mirrored, xm, z)
    tolerance = 1e-6 * max(abs(r.vertical[0]), LOAD_SCALE)
    assert abs(m.vertical[0] - r.vertical[0]) <= tolerance, (r.vertical, m.vertical)
    assert abs(m.drag[0] + r.drag[0]) <= tolerance, (r.drag, m.drag)


@pytest.mark.parametrize("tire", sorted(FLAT_TIRES))
@pytest.mark.parametrize("model", ["pneumatic", "spring"])
@PROPERTY
@given(ground=st.floats(-1.0, 1.0, **finite), x=st.floats(-20.0, 20.0, **finite),
       d1=st.floats(-0.05, 1.0, **finite), d2=st.floats(-0.05, 1.0, **finite))
def test_flat_ground_lowering_the_axle_never_decreases_the_vertical_load(tire, model, ground, x, d1, d2):
    """Deflections d1 < d2 as fractions of R0 (up to the axle on the ground): F(d1) <= F(d2)."""
    params = FLAT_TIRES[tire]
    r0 = params.outside_radius
    lo, hi = sorted((d1, d2))
    assume(hi < 1.0 - 1e-6)  # the axle stays above the ground
    profile = from_points([[x - 5.0, ground], [x + 5.0, ground]])
    z = ground + r0 * (1.0 - np.array([lo, hi]))
    tires = FLAT_MODELS[(tire, model)]
    r = tires.evaluate(profile.padded_x, profile.padded_z, np.array([x, x]), z)
    assert not r.surface_above_axle.any()
    assert r.vertical[1] >= r.vertical[0] * (1 - 1e-12), (lo, hi, r.vertical)
