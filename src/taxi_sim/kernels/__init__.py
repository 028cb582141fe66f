"""Compiled (numba) scalar kernels: the one implementation of the physics.

Each submodule holds one component's equations as plain-float functions; the
right-hand side, trim, output sampling and the single-component commands
(excursion, load-deflection, drop-test) all call these.
"""
