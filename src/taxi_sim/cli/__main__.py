"""``python -m taxi_sim.cli`` is ``taxi-sim``."""

import sys

from . import main

sys.exit(main())
