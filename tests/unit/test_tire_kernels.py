"""The compiled tire kernels against the numpy reference kernels (tests/oracles)."""

import numpy as np
import pytest

from oracles.tire_pneumatic import pneumatic_loads
from oracles.tire_spring import spring_loads
from taxi_sim.tire import PneumaticTire, SpringTire, TireParameters
from taxi_sim.tire.pneumatic import PneumaticTireSet
from taxi_sim.tire.spring import SpringTireSet

C130 = TireParameters.c130()
NOSE = TireParameters(0.508, 9.65e5, 1.0e5, 0.24, 2.9e5, 0.25, 3.3e5, name="nose")
rng = np.random.default_rng(7)


def random_profile():
    dx = rng.choice([0.0, 0.005, 0.05, 0.2], size=60, p=[0.2, 0.1, 0.4, 0.3]) * rng.uniform(0.2, 1, 60)
    x = np.cumsum(np.concatenate([[0.0], dx])) - 3.0
    z = np.cumsum(rng.normal(0, 0.01, 61))
    z -= z.max()
    return np.concatenate([[x[0] - 1e4], x, [x[-1] + 1e4]]), np.concatenate([[z[0]], z, [z[-1]]])


@pytest.mark.parametrize("seed", range(5))
def test_pneumatic_kernel_equals_reference(seed):
    px, pz = random_profile()
    tires = [PneumaticTire(C130), PneumaticTire(NOSE)] * 100
    xs = rng.uniform(-4, 4, 200)
    zs = np.array([t.outside_radius for t in tires]) - rng.uniform(-0.05, 0.4, 200)
    fast = PneumaticTireSet(tires).evaluate(px, pz, xs, zs)
    ref = pneumatic_loads(PneumaticTireSet(tires), px, pz, xs, zs)
    assert ref.in_contact.sum() > 50 and (ref.bottoming_vertical > 0).sum() > 5
    for field in ref._fields:
        np.testing.assert_allclose(getattr(fast, field), getattr(ref, field), rtol=1e-11, atol=1e-9, err_msg=field)


def test_spring_kernel_equals_reference():
    px, pz = random_profile()
    tires = [SpringTire(C130), SpringTire(NOSE)] * 50
    xs = rng.uniform(-4, 4, 100)
    zs = np.array([t.outside_radius for t in tires]) - rng.uniform(-0.05, 0.4, 100)
    fast = SpringTireSet(tires).evaluate(px, pz, xs, zs)
    ref = spring_loads(SpringTireSet(tires), px, pz, xs, zs)
    for field in ref._fields:
        np.testing.assert_allclose(getattr(fast, field), getattr(ref, field), rtol=1e-12, atol=1e-9, err_msg=field)


def test_section_moments_equal_quadrature_of_the_integrands():
    from scipy.integrate import quad

    from taxi_sim.kernels.tire import _section

    r = np.random.default_rng(11)
    for _ in range(200):
        u0, v0 = r.uniform(-1.0, 1.0, 2)
        du, dv = r.uniform(-1.5, 1.5, 2) * r.choice([1.0, 1e-3])

        def r2(t):
            return (u0 + t * du) ** 2 + (v0 + t * dv) ** 2

        wi, vi = _section(u0 * u0 + v0 * v0, 2.0 * (u0 * du + v0 * dv), du * du + dv * dv, v0, dv)
        w_ref = quad(lambda t: 1.0 - r2(t) ** 2, 0.0, 1.0, epsabs=1e-14, epsrel=1e-12)[0]        # Eq. 11
        v_ref = quad(lambda t: (v0 + t * dv) * (1.0 - r2(t)) ** 2, 0.0, 1.0, epsabs=1e-14, epsrel=1e-12)[0]  # Eq. 17
        assert abs(wi - w_ref) <= 1e-13 * max(1.0, abs(w_ref))
        assert abs(vi - v_ref) <= 1e-13 * max(1.0, abs(v_ref))


def test_window_start_is_the_bisection_whatever_the_hint():
    from taxi_sim.kernels.tire import WALK, window_start

    r = np.random.default_rng(5)
    dx = r.choice([0.0, 0.01, 0.3], size=400, p=[0.2, 0.5, 0.3])  # repeated x: vertical faces
    px = np.concatenate([[-1e4], np.cumsum(dx), [1e4]])
    last = len(px) - 2
    for x in np.concatenate([r.uniform(-5.0, px[-2] + 5.0, 300), px[1:-1:7], [-2e4, 2e4]]):
        want = min(max(int(np.searchsorted(px, x, side="right")) - 1, 0), last)
        for hint in {0, last, want, want - 1, want + 1, want - WALK - 3, want + WALK + 3, -5, last + 9}:
            assert window_start(px, 0, len(px), x, hint) == want, (x, hint)


def test_window_crests_are_the_highest_vertex_of_each_window():
    from taxi_sim.kernels.tire import window_crests

    r = np.random.default_rng(3)
    for span in (0.3, 1.4, 5.0):
        dx = r.choice([0.0, 0.02, 0.3], size=300, p=[0.2, 0.5, 0.3])  # repeated x: vertical faces
        px = np.concatenate([[-1e4], np.cumsum(dx), [np.sum(dx) + 1e4]])
        pz = r.normal(0.0, 0.05, len(px))
        crest = window_crests(px, pz, span)
        n = len(px)
        for j in range(n):
            reach = px[min(j + 1, n - 1)] + span
            beyond = np.nonzero(px > reach)[0]
            k = int(beyond[0]) if len(beyond) else n - 1
            assert crest[j] == pz[j:k + 1].max(), (span, j)


def test_a_window_cut_by_its_crest_gives_every_output_of_the_whole_window():
    """Elements beyond |u| = sqrt(1 - v_max^2) cannot touch: skipping them changes no output bit."""
    from taxi_sim.kernels.tire import N_ROWS, pneumatic_one, window_crests
    from taxi_sim.kernels.tiremoments import N_COLUMNS

    c = PneumaticTireSet([PneumaticTire(C130)]).coefficients
    k = [c.R0[0], c.rb[0], c.area_scale[0], c.volume_scale[0], c.force_scale[0], c.p_abs0[0], c.p_amb[0],
         c.p_carcass[0]]
    seen = {"cut": 0, "hop": 0, "bottomed": 0, "above": 0}
    for _ in range(4):
        px, pz = random_profile()
        span = 2.0 * c.R0[0]
        crest = window_crests(px, pz, span)
        none = np.empty(0)
        no_tables = np.empty((0, N_COLUMNS))
        hints = np.zeros(2, dtype=np.int64)
        for x_s in rng.uniform(-4.0, 4.0, 300):
            z_s = np.interp(x_s, px, pz) + c.R0[0] - rng.uniform(-0.1, 0.45)
            if rng.uniform() < 0.1:  # the surface above the axle (the cut is off: v_max >= 0)
                near = np.abs(px - x_s) < 0.5 * c.R0[0]
                z_s = pz[near].max() - 0.02 if near.any() else z_s
            whole = pneumatic_one(px, pz, 0, len(px), none, span, none, no_tables, hints, 0, x_s, z_s, *k, 0.9, 1.4, True)
            cut = pneumatic_one(px, pz, 0, len(px), crest, span, none, no_tables, hints, 1, x_s, z_s, *k, 0.9, 1.4, True)
            assert [cut[i] for i in range(N_ROWS)] == [whole[i] for i in range(N_ROWS)], x_s
            j = int(np.searchsorted(px, x_s - c.R0[0], side="right")) - 1
            seen["cut"] += crest[j] < z_s - 0.05 * c.R0[0]
            seen["hop"] += whole[9] == 0.0
            seen["bottomed"] += whole[6] > 0.0
            seen["above"] += whole[10] == 1.0
    assert min(seen.values()) > 5, seen
