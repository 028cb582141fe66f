"""Tire models: the paper's pneumatic (enveloping) model and the point-contact spring baseline."""

from .loads import TireLoads
from .params import TireParameters, load_tire
from .pneumatic import PneumaticTire, PneumaticTireSet
from .spring import SpringTire, SpringTireSet

__all__ = ["TireLoads", "TireParameters", "load_tire", "PneumaticTire", "PneumaticTireSet",
           "SpringTire", "SpringTireSet", "make_tire_set"]


def make_tire_set(model: str, params_per_wheel):
    """A tire set of ``model`` ('pneumatic' or 'spring') for one TireParameters per wheel.

    Tires with equal parameters share one calibrated model object.
    """
    cache = {}
    tires = []
    for p in params_per_wheel:
        key = (model, id(p))
        if key not in cache:
            cache[key] = PneumaticTire(p) if model == "pneumatic" else SpringTire(p)
        tires.append(cache[key])
    return PneumaticTireSet(tires) if model == "pneumatic" else SpringTireSet(tires)
