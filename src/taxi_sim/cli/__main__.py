"""``python -m taxi_sim.cli`` is ``taxi-sim``."""

from . import console

console()
