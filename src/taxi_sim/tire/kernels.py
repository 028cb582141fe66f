"""Compatibility: the tire kernels live in :mod:`taxi_sim.kernels.tire`."""

from ..kernels.tire import *  # noqa: F401,F403
from ..kernels.tire import CLIP, ENABLED, HAVE_NUMBA, N_ROWS, njit, pneumatic_one, spring_one  # noqa: F401
