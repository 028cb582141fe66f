"""Interior elements summed by moments (kernels/tiremoments.py) against the explicit per-element sum."""

import numpy as np
import pytest

from oracles.tire_pneumatic import pneumatic_loads
from taxi_sim.kernels import tiremoments as tm
from taxi_sim.kernels.tire import N_ROWS, level_ends, pneumatic_one
from taxi_sim.kernels.tireprofile import profile_tables, window_crests, window_troughs
from taxi_sim.tire import PneumaticTire, TireParameters
from taxi_sim.tire.pneumatic import PneumaticTireSet

C130 = TireParameters.c130()
NOSE = TireParameters(0.508, 9.65e5, 1.0e5, 0.24, 2.9e5, 0.25, 3.3e5, name="nose")
# rows compared against a scale: the loads against the vertical load, the areas against the footprint area
SCALE_ROW = {1: 0, 4: 3, 6: 0, 7: 0}
NONE = np.empty(0)
NO_TABLES = np.empty((0, tm.N_COLUMNS))


def constants(params):
    """The kernel's constants of one tire (R0, R_b/R0, area, volume and force scales, pressures)."""
    c = PneumaticTireSet([PneumaticTire(params)]).coefficients
    return [c.R0[0], c.rb[0], c.area_scale[0], c.volume_scale[0], c.force_scale[0], c.p_abs0[0], c.p_amb[0],
            c.p_carcass[0]]


def rough_profile(rng, spacing, length, x0, z0, slope, amplitude):
    """Vertices every ``spacing`` (jittered) from x0, rough about a slope, level beyond the ends."""
    n = int(length / spacing) + 1
    dx = spacing * rng.uniform(0.5, 1.5, n - 1)
    x = x0 + np.concatenate([[0.0], np.cumsum(dx)])
    smooth = np.convolve(rng.normal(0.0, 1.0, n + 8), np.ones(9) / 3.0, mode="valid")[:n]
    z = z0 + slope * (x - x0) + amplitude * (smooth if rng.uniform() < 0.5 else rng.uniform(-1.0, 1.0, n))
    return level_ends(x, z, (x[0], x[-1]))


def assert_rows_close(got, want, rtol):
    for row in range(N_ROWS):
        scale = abs(want[SCALE_ROW.get(row, row)])
        assert abs(got[row] - want[row]) <= rtol * max(scale, abs(want[row])), (row, got[row], want[row])


class Batch:
    """One profile with its prepared arrays, called at many axle positions (faster than ``call``)."""

    def __init__(self, px, pz, span):
        self.px, self.pz, self.span = px, pz, span
        self.crest = window_crests(px, pz, span)
        self.trough, self.tab = profile_tables(px, pz, span)
        self.bad = self.tab.copy()
        self.bad[:, 1:tm.X_ORIGIN] *= 2.0  # the moments

    def rows(self, k, x_s, z_s, which):
        trough, tab = {"explicit": (NONE, NO_TABLES), "moments": (self.trough, self.tab),
                       "corrupt": (self.trough, self.bad)}[which]
        r = pneumatic_one(self.px, self.pz, 0, len(self.px), self.crest, self.span, trough, tab, np.zeros(1, dtype=np.int64), 0,
                          x_s, z_s, *k, 0.9, 1.4, True)
        return np.array([r[i] for i in range(N_ROWS)])


@pytest.mark.parametrize("seed", range(6))
def test_moments_give_every_output_row_of_the_explicit_sum(seed):
    """Spacings 5 mm to 1 m, R0 0.3-0.7 m, slopes, x near 4000 m and z offsets of metres: the same rows."""
    rng = np.random.default_rng(100 + seed)
    used = 0
    for spacing in (0.005, 0.012, 0.025, 0.06, 0.2, 1.0):
        r0 = rng.uniform(0.3, 0.7)
        params = C130 if rng.uniform() < 0.5 else NOSE
        k = constants(params)
        k[0] = r0  # the kernel's R0 (the other constants stay plausible)
        span = 2.0 * r0 * rng.uniform(1.0, 1.5)  # tables prepared for a larger tire too
        length = min(60.0 * spacing + 4.0, 12.0)
        px, pz = rough_profile(rng, spacing, length, rng.uniform(-10.0, 4000.0), rng.uniform(-5.0, 5.0),
                               rng.uniform(-0.05, 0.05), rng.uniform(0.002, 0.03))
        b = Batch(px, pz, span)
        lo, hi = px[1] + 1.0, px[-2] - 1.0
        for x_s in rng.uniform(lo, hi, 150):
            z_s = np.interp(x_s, px, pz) + r0 - rng.uniform(0.05, 0.35) * r0
            explicit = b.rows(k, x_s, z_s, "explicit")
            moments = b.rows(k, x_s, z_s, "moments")
            assert_rows_close(moments, explicit, 2e-13)
            assert moments[9] == explicit[9] and moments[10] == explicit[10]  # contact, surface above the axle
            used += not np.array_equal(b.rows(k, x_s, z_s, "corrupt"), moments)
    assert used > 300, used  # the moments were used (corrupting them changes the outputs)


def test_moments_with_vertical_faces_and_repeated_vertices_inside_the_footprint():
    """Steps (two vertices at one x) and zero-length elements in the interior run: the same rows."""
    rng = np.random.default_rng(5)
    k = constants(C130)
    r0 = k[0]
    used = 0
    for _ in range(6):
        dx = rng.choice([0.0, 0.01, 0.02], size=400, p=[0.15, 0.45, 0.4])
        x = 1000.0 + np.concatenate([[0.0], np.cumsum(dx)])
        step = rng.normal(0.0, 0.003, len(x))
        step[1:][(dx == 0.0) & (rng.uniform(size=len(dx)) < 0.3)] = 0.0  # some repeated vertices
        z = np.cumsum(step)
        assert np.any((dx == 0.0) & (step[1:] != 0.0)) and np.any((dx == 0.0) & (step[1:] == 0.0))
        px, pz = level_ends(x, z, (x[0], x[-1]))
        b = Batch(px, pz, 2.0 * r0)
        for x_s in rng.uniform(x[0] + 1.0, x[-1] - 1.0, 60):
            z_s = np.interp(x_s, px, pz) + r0 - rng.uniform(0.05, 0.3) * r0
            explicit = b.rows(k, x_s, z_s, "explicit")
            moments = b.rows(k, x_s, z_s, "moments")
            assert_rows_close(moments, explicit, 2e-13)
            used += not np.array_equal(b.rows(k, x_s, z_s, "corrupt"), moments)
    assert used > 300, used


def test_moments_against_the_numpy_oracle_on_a_dense_profile():
    """The batch route (tables prepared) against tests/oracles at the oracle test's tolerances."""
    rng = np.random.default_rng(4)
    px, pz = rough_profile(rng, 0.02, 6.0, 0.0, 0.0, 0.01, 0.01)
    tires = [PneumaticTire(C130), PneumaticTire(NOSE)] * 30
    xs = rng.uniform(1.0, 5.0, 60)
    zs = np.interp(xs, px, pz) + np.array([t.outside_radius for t in tires]) - rng.uniform(0.02, 0.2, 60)
    assert 16 * len(xs) >= len(px)  # the route that prepares the tables
    fast = PneumaticTireSet(tires).evaluate(px, pz, xs, zs)
    ref = pneumatic_loads(PneumaticTireSet(tires), px, pz, xs, zs)
    for field in ref._fields:
        np.testing.assert_allclose(getattr(fast, field), getattr(ref, field), rtol=1e-11, atol=1e-9, err_msg=field)


def test_bottoming_and_grazing_windows_take_the_explicit_path():
    """A vertex possibly within R_b, a window reaching below the circle, or the surface above the axle: explicit."""
    rng = np.random.default_rng(8)
    k = constants(C130)
    r0, rbw = k[0], k[1]
    px, pz = rough_profile(rng, 0.01, 6.0, 0.0, 0.0, 0.0, 0.004)
    b = Batch(px, pz, 2.0 * r0)
    seen = {"bottoming": 0, "grazing": 0, "above": 0}
    for x_s in rng.uniform(1.5, 4.5, 300):
        ground = np.interp(x_s, px, pz)
        case = ("bottoming", "grazing", "above")[int(rng.integers(3))]
        if case == "bottoming":  # the crest within R_b of the axle
            j = int(np.searchsorted(px, x_s - r0, side="right")) - 1
            z_s = b.crest[j] + rbw * r0 * rng.uniform(0.5, 1.0)
        elif case == "grazing":  # the trough at or below the circle's lowest point: no certified zone
            j = int(np.searchsorted(px, x_s - r0, side="right")) - 1
            z_s = window_troughs(px, pz, 2.0 * r0)[j] + r0 * rng.uniform(1.0, 1.001)
        else:
            z_s = ground + rng.uniform(-0.05, 0.0)
        moments = b.rows(k, x_s, z_s, "moments")
        assert np.array_equal(moments, b.rows(k, x_s, z_s, "explicit"), equal_nan=True), (case, x_s)
        assert np.array_equal(moments, b.rows(k, x_s, z_s, "corrupt"), equal_nan=True), (case, x_s)  # not used
        seen[case] += 1
    assert min(seen.values()) > 50


def test_window_troughs_are_the_lowest_vertex_of_each_window():
    r = np.random.default_rng(13)
    for span in (0.3, 1.4, 5.0):
        dx = r.choice([0.0, 0.02, 0.3], size=300, p=[0.2, 0.5, 0.3])  # repeated x: vertical faces
        px = np.concatenate([[-1e4], np.cumsum(dx), [np.sum(dx) + 1e4]])
        pz = r.normal(0.0, 0.05, len(px))
        trough = window_troughs(px, pz, span)
        n = len(px)
        for j in range(n):
            reach = px[min(j + 1, n - 1)] + span
            beyond = np.nonzero(px > reach)[0]
            k = int(beyond[0]) if len(beyond) else n - 1
            assert trough[j] == pz[j:k + 1].min(), (span, j)


def test_moment_tables_hold_the_prefix_integrals_of_each_block():
    """Each row: the block's first vertex and the sums of INT xi^p zeta^q dx over the block's elements so far.

    The integrals are taken independently: the exact antiderivative of the monomial along each
    element (numpy's polynomial algebra in the element's parameter).
    """
    from numpy.polynomial import polynomial as P

    r = np.random.default_rng(21)
    x = np.concatenate([[0.0], np.cumsum(r.choice([0.0, 0.01, 0.05, 0.4], size=200, p=[0.1, 0.5, 0.3, 0.1]))])
    z = 2.0 + np.cumsum(r.normal(0.0, 0.01, len(x)))
    length = 0.6
    tab = tm.moment_tables(x, z, length)
    start = tab[:, 0].astype(int)
    for e in range(len(x)):
        s = start[e]
        assert s <= e and (s == 0 or start[s - 1] < s) and start[s] == s
        assert x[e] - x[s] <= length and abs(z[e] - z[s]) <= 0.5 * length
        if e > s:
            assert start[e - 1] == s  # blocks are runs of consecutive vertices
    x_o = x[start] + 0.5 * length
    z_o = z[start]
    for e in range(len(x) - 1):
        s = start[e]
        want = np.zeros(len(tm.MONOMIALS))
        for f in range(s, e + 1):
            xi = [x[f] - x_o[e], x[f + 1] - x[f]]  # xi(t), zeta(t) on t in [0, 1]
            ze = [z[f] - z_o[e], z[f + 1] - z[f]]
            for m, (p, q) in enumerate(tm.MONOMIALS):
                poly = P.polymul(P.polypow(xi, p), P.polypow(ze, q))
                want[m] += (x[f + 1] - x[f]) * P.polyval(1.0, P.polyint(poly))
        np.testing.assert_allclose(tab[e, 1:tm.X_ORIGIN], want, rtol=1e-12, atol=1e-15, err_msg=str(e))
        assert tab[e, tm.X_ORIGIN] == x_o[e]


def test_profiles_get_tables_only_where_they_pay_and_fit():
    """pack's preparation: tables for a long pneumatic profile, troughs of -inf (explicit) for a short one."""
    from types import SimpleNamespace

    from taxi_sim import kernels
    from taxi_sim.dynamics.compiled import profile_tables as pack_tables

    r = np.random.default_rng(2)
    long_x = np.arange(0.0, 30.0, 0.025)
    short_x = np.arange(0.0, 2.0, 0.05)
    px = np.concatenate([long_x, short_x])
    pz = r.normal(0.0, 0.01, len(px))
    lo = np.array([0, len(long_x)])
    hi = np.array([len(long_x), len(px)])
    assert len(short_x) <= kernels.PLAIN_SIZE < len(long_x)
    trough, tables = pack_tables(SimpleNamespace(tire_model="pneumatic"), px, pz, lo, hi, 1.4)
    t_long, m_long = profile_tables(long_x.copy(), pz[:len(long_x)].copy(), 1.4)
    assert np.array_equal(trough[:len(long_x)], t_long) and np.array_equal(tables[:len(long_x)], m_long)
    assert np.all(trough[len(long_x):] == -np.inf)
    trough, tables = pack_tables(SimpleNamespace(tire_model="spring"), px, pz, lo, hi, 1.4)
    assert trough.shape == (0,) and tables.shape == (0, tm.N_COLUMNS)
