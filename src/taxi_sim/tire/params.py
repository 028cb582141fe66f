"""Tire data-sheet parameters and the tire file loader."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..units import to_si
from ..yamlio import item_line, load_yaml

#: Ambient pressure used when a tire file gives none (14.7 psi).
STANDARD_AMBIENT_PRESSURE = 101352.93  # Pa


@dataclass(frozen=True)
class TireParameters:
    """The seven data-sheet parameters of the paper, SI.

    Attributes
    ----------
    outside_radius : float
        R0 [m].
    inflation_pressure : float
        P0, gauge [Pa].
    carcass_pressure_shift : float
        Pc [Pa].
    bottoming_deflection : float
        Bt, deflection at the bottoming threshold [m].
    bottoming_load : float
        Lt, flat-surface load at Bt [N].
    bottomed_deflection : float
        Bb [m], greater than Bt.
    bottomed_load : float
        Lb [N], flat-surface load at Bb, greater than Lt.
    ambient_pressure : float
        Pa [Pa].
    load_deflection : ndarray or None
        Optional (k, 2) table of [deflection m, load N] for the spring model.
    name : str
    source : str
        The file text, for output metadata.
    """

    outside_radius: float
    inflation_pressure: float
    carcass_pressure_shift: float
    bottoming_deflection: float
    bottoming_load: float
    bottomed_deflection: float
    bottomed_load: float
    ambient_pressure: float = STANDARD_AMBIENT_PRESSURE
    load_deflection: np.ndarray | None = field(default=None, compare=False)
    name: str = ""
    source: str = field(default="", compare=False, repr=False)
    path: str = field(default="", compare=False, repr=False)

    def __post_init__(self):
        check_parameters(self)

    @classmethod
    def c130(cls) -> "TireParameters":
        """The paper's C-130 main tire 20.00-20 ("Model Verification")."""
        inch, psi, lbf = 0.0254, 6894.757293168361, 4.4482216152605
        return cls(27.5 * inch, 95 * psi, 21 * psi, 13.4 * inch, 110000 * lbf, 14.0 * inch,
                   130000 * lbf, name="C-130 20.00-20")


def check_parameters(p: TireParameters, where=None) -> None:
    """Raise InputError unless the parameters are in the order the model needs."""
    where = where or (lambda key, reason: InputError(reason, file=p.path or None, key=key))
    for key in ("outside_radius", "inflation_pressure", "bottoming_deflection", "bottoming_load",
                "bottomed_deflection", "bottomed_load", "ambient_pressure"):
        if not getattr(p, key) > 0:
            raise where(key, f"must be greater than zero, got {getattr(p, key)!r} (SI)")
    if p.carcass_pressure_shift < 0:
        raise where("carcass_pressure_shift", "must not be negative")
    if not p.bottoming_deflection < p.outside_radius:
        raise where("bottoming_deflection", "must be less than outside_radius")
    if not p.bottomed_deflection > p.bottoming_deflection:
        raise where("bottomed_deflection", "must be greater than bottoming_deflection (B_b > B_t)")
    if not p.bottomed_deflection < p.outside_radius:
        raise where("bottomed_deflection", "must be less than outside_radius")
    if not p.bottomed_load > p.bottoming_load:
        raise where("bottomed_load", "must be greater than bottoming_load (L_b > L_t)")


_KEYS = ("name", "description", "outside_radius", "inflation_pressure", "carcass_pressure_shift",
         "bottoming_deflection", "bottoming_load", "bottomed_deflection", "bottomed_load",
         "ambient_pressure", "load_deflection", "section_height", "section_width", "rated_load",
         "rim_diameter")
_REQUIRED = ("outside_radius", "inflation_pressure", "carcass_pressure_shift", "bottoming_deflection",
             "bottoming_load", "bottomed_deflection", "bottomed_load")


def load_tire(path) -> TireParameters:
    """Read a tire file (``aircraft/tires/*.yaml``).

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    TireParameters

    Raises
    ------
    InputError
        Missing file or key, bad unit, parameters out of order.
    """
    sec = load_yaml(path, "tire file")
    sec.check_keys(_KEYS, _REQUIRED)
    q = sec.quantity
    values = dict(
        outside_radius=q("outside_radius", "length", positive=True),
        inflation_pressure=q("inflation_pressure", "pressure", positive=True),
        carcass_pressure_shift=q("carcass_pressure_shift", "pressure", nonnegative=True),
        bottoming_deflection=q("bottoming_deflection", "length", positive=True),
        bottoming_load=q("bottoming_load", "force", positive=True),
        bottomed_deflection=q("bottomed_deflection", "length", positive=True),
        bottomed_load=q("bottomed_load", "force", positive=True),
        ambient_pressure=q("ambient_pressure", "pressure", STANDARD_AMBIENT_PRESSURE, positive=True),
    )
    for key in ("section_height", "section_width", "rim_diameter"):
        q(key, "length", None)
    q("rated_load", "force", None)
    table = None
    if "load_deflection" in sec:
        rows = sec.list("load_deflection")
        table = []
        for i, row in enumerate(rows):
            key = f"load_deflection[{i}]"
            if not isinstance(row, list) or len(row) != 2:
                raise InputError("expected a pair [deflection, load], e.g. ['4 in', '30000 lbf']",
                                 file=sec.file, key=key, line=item_line(rows, i))
            d = to_si(row[0], "length", file=sec.file, key=key, line=item_line(rows, i))
            f = to_si(row[1], "force", file=sec.file, key=key, line=item_line(rows, i))
            table.append((d, f))
        table = np.array(table, dtype=float)
        if len(table) < 2:
            raise sec.error("load_deflection", "needs at least two [deflection, load] pairs")
        if np.any(table[:, 0] < 0) or np.any(table[:, 1] < 0):
            raise sec.error("load_deflection", "deflections and loads must not be negative")
        for i in range(1, len(table)):
            if not table[i, 0] > table[i - 1, 0]:
                raise InputError(f"deflections must increase from row to row: {rows[i][0]!r} after {rows[i - 1][0]!r}",
                                 file=sec.file, key=f"load_deflection[{i}]", line=item_line(rows, i))
            if table[i, 1] < table[i - 1, 1]:
                raise InputError(f"loads must not decrease from row to row: {rows[i][1]!r} after {rows[i - 1][1]!r} "
                                 "(a tire does not get softer as it deflects more)",
                                 file=sec.file, key=f"load_deflection[{i}]", line=item_line(rows, i))
    name = sec.string("name", Path(path).stem)

    def where(key, reason):
        return sec.error(key, reason)

    params = object.__new__(TireParameters)
    for k, v in dict(values, load_deflection=table, name=name, source=Path(path).read_text(encoding="utf-8"),
                     path=str(path)).items():
        object.__setattr__(params, k, v)
    check_parameters(params, where)
    check_calibration(params, where)
    return params


def check_calibration(p: TireParameters, where=None) -> None:
    """Raise InputError unless the pneumatic model calibrated to ``p`` has a rising flat-surface curve.

    Parameters in the right order can still be inconsistent: the bottoming
    constant C_b comes from L_b less the load the gas pressure alone gives at
    B_b, and is not positive when L_b is too close to L_t for the gap between
    B_t and B_b; a load that falls as the tire deflects more can follow.
    """
    from .pneumatic import PneumaticTire

    where = where or (lambda key, reason: InputError(reason, file=p.path or None, key=key))
    tire = PneumaticTire(p)
    if not tire.constants.bottoming_constant > 0:
        r = tire.flat_curve([p.bottomed_deflection])
        gas = float(r.vertical[0] - r.bottoming_vertical[0])
        raise where("bottomed_load", f"L_b = {p.bottomed_load / _LBF:,.0f} lbf is not above the {gas / _LBF:,.0f} lbf "
                                     "that the gas pressure alone gives at B_b, so the bottoming constant C_b "
                                     "would not be positive; expected a larger bottomed_load, or a "
                                     "bottomed_deflection nearer bottoming_deflection")
    d = np.linspace(0.0, p.bottomed_deflection, 401)
    f = tire.flat_curve(d).vertical
    falls = np.flatnonzero(np.diff(f) < 0)
    if falls.size:
        at = d[falls[0]]
        raise where("bottomed_deflection", f"with these parameters the model's flat-surface load falls as the tire "
                                           f"deflects past {at / 0.0254:.2f} in ({at:.4f} m), before B_b; expected a "
                                           "bottomed_deflection nearer bottoming_deflection (the paper's C-130 tire: "
                                           "13.4 and 14.0 in)")


_LBF = 4.4482216152605  # N per lbf
