import os
import sys

import matplotlib

matplotlib.use("Agg")

os.environ.setdefault("MPLBACKEND", "Agg")

# test helper modules (clitools) live beside this file
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


import pytest  # noqa: E402
from pathlib import Path  # noqa: E402

DATA = Path(__file__).resolve().parent / "data"


@pytest.fixture
def soft_stop_scenario(tmp_path):
    """A scenario whose nose strut goes through a soft bottoming stop: the run fails at about 0.26 s."""
    text = (DATA / "tricycle.yaml").read_text().replace("    stroke: 16 in\n",
                                                      "    stroke: 16 in\n    stop_stiffness: 2.0e5 N/m\n", 1)
    (tmp_path / "soft.yaml").write_text(text)
    (tmp_path / "tire-c130.yaml").write_text((DATA / "tire-c130.yaml").read_text())
    sc = (DATA / "scenario-bump.yaml").read_text().replace("tricycle.yaml", str(tmp_path / "soft.yaml")).replace(
        "../../runways/bump-6x3in.yaml", str(DATA / "bump-10ft-8in.yaml")).replace("speed: 60 kn", "speed: 20 m/s")
    path = tmp_path / "fails.yaml"
    path.write_text(sc)
    return path
