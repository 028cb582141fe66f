"""Compatibility: the strut force law is :mod:`taxi_sim.kernels.strut` (the one implementation).

The readable numpy form of 0.1 is kept as a test oracle in tests/oracles/model_numpy.py.
"""

from .kernels.strut import FRICTION_VELOCITY, STOP_DAMPING_RATIO, pack_struts, strut_force  # noqa: F401
