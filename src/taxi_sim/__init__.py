"""taxi-sim: aircraft taxi time-history simulation with the pneumatic tire model."""

__version__ = "0.1.0"

from .errors import InputError, SimulationError, TaxiSimError  # noqa: E402

__all__ = ["__version__", "InputError", "SimulationError", "TaxiSimError"]
