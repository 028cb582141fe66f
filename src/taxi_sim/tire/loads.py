"""The result of one tire-model call for many wheels."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class TireLoads(NamedTuple):
    """Loads and their parts for n wheels (arrays of shape (n,), SI).

    Attributes
    ----------
    vertical : vertical load F_v, positive up [N] (Eq. 1)
    drag : drag load F_u, positive rearward [N] (Eq. 2)
    pressure : tire gas pressure P_p, gauge [Pa] (Eq. 12); the loads use P_p + P_c (Eq. 22)
    footprint_area : vertical projection A_v [m^2] (Eq. 3a)
    drag_area : horizontal projection A_u [m^2] (Eq. 3b)
    lost_volume_fraction : V'/V_t (Eq. 3c)
    bottoming_vertical : F_bv [N] (Eq. 3d)
    bottoming_drag : F_bu [N] (Eq. 3e)
    deflection : R0 minus the least distance from axle to surface [m] (spring model: at the point under the axle)
    in_contact : bool
    surface_above_axle : bool, the profile rises above axle height inside the tire circle
    """

    vertical: np.ndarray
    drag: np.ndarray
    pressure: np.ndarray
    footprint_area: np.ndarray
    drag_area: np.ndarray
    lost_volume_fraction: np.ndarray
    bottoming_vertical: np.ndarray
    bottoming_drag: np.ndarray
    deflection: np.ndarray
    in_contact: np.ndarray
    surface_above_axle: np.ndarray


def loads_from_rows(out) -> TireLoads:
    """TireLoads from a compiled kernel's (11, n) output rows."""
    return TireLoads(out[0], out[1], out[2], out[3], out[4], out[5], out[6], out[7], out[8],
                     out[9] > 0.5, out[10] > 0.5)
