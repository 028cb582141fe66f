"""The ``taxi-sim sweep`` and ``taxi-sim plot-sweep`` sub-commands (registered by :mod:`taxi_sim.cli`)."""


def add_sweep_commands(sub) -> None:
    """Add the sweep sub-commands to the parser."""
