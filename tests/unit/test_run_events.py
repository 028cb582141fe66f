"""First wheel hop and tire bottoming of each wheel from the output batches (dynamics.simulation.Events)."""

from types import SimpleNamespace

import numpy as np

from taxi_sim.dynamics.simulation import Events


def _model(names, bottoming):
    wheels = [SimpleNamespace(tire=SimpleNamespace(bottoming_deflection=b)) for b in bottoming]
    return SimpleNamespace(wheel_names=names, aircraft=SimpleNamespace(wheels=wheels))


def _reference(model, batches):
    """The events found one wheel and one kind at a time, batch by batch (the plain statement of the rule)."""
    seen, items = set(), []
    for t, out in batches:
        for j, w in enumerate(model.wheel_names):
            o = out[f"/wheel/{w}"]
            b = model.aircraft.wheels[j].tire.bottoming_deflection
            for what, mask in (("wheel hop", ~o["in_contact"]), ("tire bottoming", o["deflection_m"] > b)):
                hits = np.flatnonzero(mask)
                if (w, what) not in seen and hits.size:
                    seen.add((w, what))
                    items.append((float(t[hits[0]]), w, what))
    return items


def test_events_are_the_first_of_each_wheel_and_kind_in_the_order_found():
    rng = np.random.default_rng(2)
    names = ["nose", "left-a", "left-b", "right"]
    model = _model(names, [0.10, 0.12, 0.12, 0.11])
    batches = []
    for b in range(4):
        t = 0.01 * np.arange(b * 50, (b + 1) * 50)
        out = {}
        for j, w in enumerate(names):
            d = rng.uniform(0.0, 0.1, 50)
            contact = np.ones(50, dtype=bool)
            if rng.random() < 0.4:
                contact[rng.integers(50):] = False
            if rng.random() < 0.4:
                d[rng.integers(50)] = 0.2
            out[f"/wheel/{w}"] = {"in_contact": contact, "deflection_m": d}
        batches.append((t, out))
    ev = Events(model)
    for t, out in batches:
        ev.update(t, out)
    expected = _reference(model, batches)
    assert ev.items == expected
    assert len({what for _, _, what in expected}) == 2  # both kinds occur, in several wheels
    assert len({w for _, w, _ in expected}) >= 3
