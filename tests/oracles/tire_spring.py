"""Test oracle: the point-contact spring tire in numpy (the implementation of taxi-sim 0.1)."""

import numpy as np

from taxi_sim.tire.loads import TireLoads


def spring_curve(tire_set, deflection):
    """Vertical load of each wheel at its deflection (four-part table, last slope beyond it)."""
    d, f, s = tire_set.nodes_d, tire_set.nodes_f, tire_set.slopes
    rows = np.arange(len(deflection))
    seg = np.clip((deflection[:, None] >= d[:, 1:-1]).sum(axis=1), 0, s.shape[1] - 1)
    load = f[rows, seg] + s[rows, seg] * (deflection - d[rows, seg])
    return np.where(deflection > 0.0, load, 0.0)


def spring_loads(tire_set, profile_x, profile_z, xs, zs) -> TireLoads:
    """Loads of every wheel: deflection at the point under the axle, drag = load x slope (profile padded)."""
    xs = np.asarray(xs, float)
    zs = np.asarray(zs, float)
    i = np.searchsorted(profile_x, xs, side="right") - 1
    np.clip(i, 0, profile_x.shape[0] - 2, out=i)
    x0, z0 = profile_x[i], profile_z[i]
    slope = (profile_z[i + 1] - z0) / (profile_x[i + 1] - x0)
    ground = z0 + slope * (xs - x0)
    deflection = tire_set.outside_radius - (zs - ground)
    vertical = spring_curve(tire_set, deflection)
    nan = np.full(xs.shape, np.nan)
    zero = np.zeros(xs.shape)
    return TireLoads(vertical, vertical * slope, nan, nan, nan, nan, zero, zero, deflection,
                     deflection > 0.0, ground > zs)
