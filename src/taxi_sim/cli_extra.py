"""Sub-commands that stand on the run: plot (registered by :mod:`taxi_sim.cli`)."""


def add_commands(sub) -> None:
    """Add the post-processing sub-commands to the parser."""
