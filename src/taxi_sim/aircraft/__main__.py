"""``python -m taxi_sim.aircraft [docs/aircraft-format.md]``: rewrite the aircraft key tables of the format doc."""

from .keys import main

main()
