#!/usr/bin/env python3
"""Derived figures of the default aircraft, aircraft/transport-400k.yaml.

Reads the aircraft file and its tire files, prints every derived figure quoted
in the YAML comments with the range it must fall in, and exits with status 1
if any figure is out of range (``OUT``).  Lines marked ``info`` have no range.

    python docs/derivations/transport-400k.py [aircraft.yaml] [--print-modes]

``--print-modes`` prints the ``modes:`` block derived from the lumped-mass
beam models below (the YAML holds these values, rounded).

Needs numpy, PyYAML and ``taxi_sim.units.to_si`` (from the checkout's src/
when taxi_sim is not installed).  Sources of the ranges: DESIGN.md "Typical
ranges" unless the line says otherwise.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import yaml

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
try:
    from taxi_sim.units import to_si
except ImportError:  # running from a checkout without an install
    sys.path.insert(0, str(REPO / "src"))
    from taxi_sim.units import to_si

# ---------------------------------------------------------------- constants
IN, FT, LB, LBF, PSI = 0.0254, 0.3048, 0.45359237, 4.4482216152605, 6894.757293168361
G0 = 9.80665
KN = 1852.0 / 3600.0
SLUG_FT2 = 1.3558179483314004
P_ATM = 101325.0                 # p_atm of the strut law (taxi_sim.aircraft uses 101,325 Pa)

# Design figures of the generic aircraft that are not keys of the file format.
FUSELAGE_LENGTH = 150 * FT       # DESIGN.md: "fuselage ~150 ft"
WING_SPAN = 160 * FT             # aspect ratio 8 on 3,200 ft^2
SIDE_OF_BODY = 10 * FT           # wing root at the fuselage side (fuselage ~20 ft wide)
TAXI_SPEED = 60 * KN             # DESIGN.md: taxi lift checked at 60 kn
BRAKING_DECEL = 0.3              # g, for the nose-tire braking case (info only)

# Mass breakdown of the lumped-mass beam models (estimates in the proportions of
# transport weight statements: wing ~10 %, fuel ~25 %, power plant ~9 %,
# fuselage ~12 %, systems ~16 %, payload ~20 %, empennage ~2.5 %, gear ~4.5 % of
# gross weight).  lb.  The airframe excludes the unsprung weights of the file.
WING_STRUCTURE = 40000.0         # both sides
WING_FUEL = 100000.0             # both sides, inboard 75 % of the semi-span, ~chord^2
ENGINE = 9000.0                  # each of 4, with nacelle and pylon
ENGINE_Y = (28.0 * FT, 50.0 * FT)  # 35 % and 62 % of the semi-span
FUSELAGE_STRUCTURE = 50000.0     # uniform along the fuselage
PAYLOAD = 80000.0                # uniform over the hold, 25-125 ft aft of the nose
PAYLOAD_SPAN = (25 * FT, 125 * FT)
EMPENNAGE = 10000.0              # at 140 ft aft of the nose
EMPENNAGE_S = 140 * FT
NOSE_GEAR_SPRUNG = 1200.0        # nose strut cylinder, drag brace, actuators
MAIN_GEAR_SPRUNG = 800.0         # per main strut: cylinder, pod structure
WING_PITCH_GYRATION = 9 * FT     # radius of gyration of the wing about its own CG (pitch)
FUSELAGE_ROLL_GYRATION = 8 * FT  # fuselage and payload about the x axis (fuselage radius ~11 ft)
WING_TAPER = 0.35
WING_STATIONS = ("wingtip-left", "wingtip-right")   # stations on the wing, not the fuselage
# SYSTEMS (uniform along the fuselage) takes the rest of the gross weight.


# ------------------------------------------------------------------ reading
def load(path):
    with open(path, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def q(value, kind):
    return to_si(value, kind)


class Tire:
    """The paper's data sheet and its flat-surface load-deflection curve.

    Own implementation of the paper's flat-surface equations (m = 0): footprint
    Eqs. (5), (10); lost volume Eqs. (14), (16) normalised by Eq. (13); pressure
    Eq. (22); C_V from Eq. (19) at Bt; W_t from Lt at Bt; bottoming Eqs. (26),
    (27), (29a) and C_b from Lb at Bb.  Integrals by 64-point Gauss-Legendre.
    """

    _x, _w = np.polynomial.legendre.leggauss(64)

    def __init__(self, path):
        d = load(path)
        self.path = Path(path)
        self.name = d["name"]
        self.R0 = q(d["outside_radius"], "length")
        self.P0 = q(d["inflation_pressure"], "pressure")
        self.Pc = q(d["carcass_pressure_shift"], "pressure")
        self.Bt = q(d["bottoming_deflection"], "length")
        self.Lt = q(d["bottoming_load"], "force")
        self.Bb = q(d["bottomed_deflection"], "length")
        self.Lb = q(d["bottomed_load"], "force")
        self.Pa = q(d.get("ambient_pressure", "14.7 psi"), "pressure")
        self.H = q(d["section_height"], "length") if "section_height" in d else None
        self.rated = q(d["rated_load"], "force") if "rated_load" in d else None
        r = self.Bt / self.R0
        self.Cv = (0.375 * r / (1 + 0.375 * r)) / self._lost(self.Bt, 1.0)
        self.Wt = self.Lt / (self._pressure(self.Bt) * self._area(self.Bt))
        self.Rb = self.R0 - self.Bt
        self.Cb = (self.Lb - self._pressure(self.Bb) * self.Wt * self._area(self.Bb)) / self._bottom(self.Bb)

    def _integ(self, f, a, b):
        u = 0.5 * (b - a) * self._x + 0.5 * (a + b)
        return 0.5 * (b - a) * float(np.sum(self._w * f(u)))

    def _area(self, d):      # A_v / W_t
        h = self.R0 - d
        c = math.sqrt(max(self.R0 ** 2 - h * h, 0.0))
        return self._integ(lambda u: 1 - ((u * u + h * h) / self.R0 ** 2) ** 2, -c, c)

    def _lost(self, d, cv):  # V'/V_t
        h = self.R0 - d
        c = math.sqrt(max(self.R0 ** 2 - h * h, 0.0))
        integral = self._integ(lambda u: h * (1 - (u * u + h * h) / self.R0 ** 2) ** 2, -c, c)
        return cv * integral / (2 * math.pi * self.R0 * (self.R0 - 0.5 * self.Bt))

    def _pressure(self, d):
        return (self.P0 + self.Pa) * (1 / (1 - self._lost(d, self.Cv))) ** 1.4 - self.Pa + self.Pc

    def _bottom(self, d):    # F_b / C_b on a flat surface
        h = self.R0 - d
        if h >= self.Rb:
            return 0.0
        c = math.sqrt(self.Rb ** 2 - h * h)
        return self._integ(lambda u: np.sqrt(np.maximum(self.Rb ** 2 - u * u, 0.0)) - h, -c, c)

    def load(self, d):
        """Vertical load (N) at deflection d (m) on a flat surface."""
        if d <= 0:
            return 0.0
        return self._pressure(d) * self.Wt * self._area(d) + self.Cb * self._bottom(d)

    def linear_load(self, d):
        """DESIGN fallback estimate: linear from 0 to Lt at Bt."""
        return max(d, 0.0) * self.Lt / self.Bt

    def deflection(self, load, linear=False):
        f = self.linear_load if linear else self.load
        lo, hi = 0.0, self.R0 * 0.999
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if f(mid) < load else (lo, mid)
        return 0.5 * (lo + hi)


class Strut:
    def __init__(self, name, d, tires):
        self.name = name
        self.x = q(d["x"], "length")
        self.y = q(d["y"], "length")
        if "unsprung_weight" in d:
            self.mu = q(d["unsprung_weight"], "force") / G0
        else:
            self.mu = q(d["unsprung_mass"], "mass")
        self.stroke = q(d["stroke"], "length")
        self.Aa = q(d["piston_area"], "area")
        self.V0 = q(d["air_volume_extended"], "volume")
        self.p0 = q(d["air_pressure_extended"], "pressure")
        self.n = float(d.get("polytropic_exponent", 1.3))
        self.Ah = q(d["hydraulic_area"], "area")
        self.An = q(d["orifice_area"], "area")
        self.Anr = q(d.get("rebound_orifice_area", d["orifice_area"]), "area")
        self.Cd = float(d.get("discharge_coefficient", 0.9))
        self.rho = q(d.get("oil_density", "850 kg/m^3"), "density")
        self.friction = q(d.get("seal_friction", "0 lbf"), "force")
        self.tires = tires          # list of Tire, one per wheel

    def air_force(self, s):
        return self.Aa * (self.air_pressure_abs(s) - P_ATM)

    def air_pressure_abs(self, s):
        return (self.p0 + P_ATM) * (self.V0 / (self.V0 - self.Aa * s)) ** self.n

    def preload(self):
        return self.air_force(0.0)

    def static_stroke(self, force):
        """Stroke at which the air spring carries ``force`` (0 below the preload)."""
        if force <= self.preload():
            return 0.0
        lo, hi = 0.0, self.V0 / self.Aa * 0.999999
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.air_force(mid) < force else (lo, mid)
        return 0.5 * (lo + hi)

    def damping_force(self, v, rebound=False):
        a = self.Anr if rebound else self.An
        return self.rho * self.Ah ** 3 * v * v / (2 * (self.Cd * a) ** 2)

    def ground_load(self, d):
        """Ground load for total deflection d = stroke + tire deflection (static)."""
        tire = lambda dt: sum(t.load(dt) for t in self.tires)
        w = self.mu * G0
        if tire(d) - w <= self.preload():
            return tire(d), 0.0
        lo, hi = 0.0, min(self.stroke, d)
        if self.air_force(hi) + w < tire(d - hi):
            return tire(d - hi), hi       # bottomed
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.air_force(mid) + w < tire(d - mid) else (lo, mid)
        s = 0.5 * (lo + hi)
        return tire(d - s), s


# ------------------------------------------------------------------ reporting
class Report:
    def __init__(self):
        self.failed = []

    def check(self, what, value, lo, hi, fmt="{:.3g}", where="DESIGN.md"):
        ok = lo <= value <= hi
        status = "ok " if ok else "OUT"
        rng = f"[{fmt.format(lo)}, {fmt.format(hi)}]"
        print(f"  {status} {what}: {fmt.format(value)}   range {rng} ({where})")
        if not ok:
            self.failed.append(what)

    def info(self, what, text):
        print(f"  info {what}: {text}")

    @staticmethod
    def head(text):
        print(f"\n{text}")


# ------------------------------------------------------------------ beam models
def beam_matrices(nodes, mu, ei):
    """Euler-Bernoulli beam, DOFs (w, dw/ds) per node; consistent mass."""
    n = len(nodes)
    K = np.zeros((2 * n, 2 * n))
    M = np.zeros((2 * n, 2 * n))
    for e in range(n - 1):
        l = nodes[e + 1] - nodes[e]
        s = 0.5 * (nodes[e] + nodes[e + 1])
        k = ei(s) / l ** 3 * np.array([[12, 6 * l, -12, 6 * l], [6 * l, 4 * l * l, -6 * l, 2 * l * l],
                                       [-12, -6 * l, 12, -6 * l], [6 * l, 2 * l * l, -6 * l, 4 * l * l]])
        m = mu(s) * l / 420 * np.array([[156, 22 * l, 54, -13 * l], [22 * l, 4 * l * l, 13 * l, -3 * l * l],
                                        [54, 13 * l, 156, -22 * l], [-13 * l, -3 * l * l, -22 * l, 4 * l * l]])
        K[2 * e:2 * e + 4, 2 * e:2 * e + 4] += k
        M[2 * e:2 * e + 4, 2 * e:2 * e + 4] += m
    return K, M


def modes_of(K, M):
    L = np.linalg.cholesky(M)
    Li = np.linalg.inv(L)
    w2, v = np.linalg.eigh(Li @ K @ Li.T)
    return np.sqrt(np.abs(w2)) / (2 * math.pi), Li.T @ v


def derive_modes(ac, struts):
    """Four elastic modes from lumped-mass beam models (see the module constants).

    Fuselage: free-free beam with the wing as a rigid mass at its CG station;
    EI uniform over the middle, tapering to 40 % at the ends.  Wing: semi-span
    beam from the side of body to the tip, EI ~ chord^3; symmetric modes with
    the fuselage as a heaving point mass at the root (root slope zero),
    antisymmetric modes with the fuselage as a rolling rigid body.  The EI
    levels are set so that wing-bending-1-sym and fuselage-bending-1 have the
    frequencies of the file; the other two frequencies follow from the same
    stiffness.  Returns (modes, mass model summary).
    """
    mass = ac["mass"]
    W = q(mass["gross_weight"], "force") / G0 / LB if "gross_weight" in mass else q(mass["mass"], "mass") / LB
    x_cg = q(mass["cg"]["x"], "length")
    unsprung = {n: s.mu / LB for n, s in struts.items()}
    gear_sprung = {n: (NOSE_GEAR_SPRUNG if abs(s.y) < 1e-9 else MAIN_GEAR_SPRUNG) for n, s in struts.items()}
    wing_total = WING_STRUCTURE + WING_FUEL + 4 * ENGINE
    systems = W - sum(unsprung.values()) - wing_total - FUSELAGE_STRUCTURE - PAYLOAD - EMPENNAGE \
        - sum(gear_sprung.values())
    # fuselage coordinate s = -x (aft positive, datum at the nose tip)
    Lf = FUSELAGE_LENGTH
    fus_line = (FUSELAGE_STRUCTURE + systems) / Lf                     # lb per m
    pay_line = PAYLOAD / (PAYLOAD_SPAN[1] - PAYLOAD_SPAN[0])
    # whole-aircraft moment about the datum, to place the wing CG
    mom = (FUSELAGE_STRUCTURE + systems) * Lf / 2 + PAYLOAD * sum(PAYLOAD_SPAN) / 2 + EMPENNAGE * EMPENNAGE_S
    mom += sum((unsprung[n] + gear_sprung[n]) * (-s.x) for n, s in struts.items())
    s_wing = (W * (-x_cg) - mom) / wing_total
    stations = {n: (q(p["x"], "length"), q(p.get("y", 0), "length")) for n, p in ac["stations"].items()}
    special = [0.0, Lf, s_wing, EMPENNAGE_S, *PAYLOAD_SPAN] + [-s.x for s in struts.values()] \
        + [-x for n, (x, y) in stations.items() if n not in WING_STATIONS]
    nodes = np.unique(np.round(np.concatenate([np.linspace(0, Lf, 61), special]), 9))

    def mu_f(s):
        return (fus_line + (pay_line if PAYLOAD_SPAN[0] <= s <= PAYLOAD_SPAN[1] else 0.0)) * LB

    def ei_f(s):  # relative EI: 1 within 30 ft of the wing station, linear to 0.4 at the ends
        d = abs(s - s_wing) - 30 * FT
        end = (s_wing if s < s_wing else Lf - s_wing) - 30 * FT
        return 1.0 if d <= 0 else 1.0 - 0.6 * d / end

    K, M = beam_matrices(nodes, mu_f, ei_f)

    def node(s):
        return int(np.argmin(np.abs(nodes - s)))

    M[2 * node(EMPENNAGE_S), 2 * node(EMPENNAGE_S)] += EMPENNAGE * LB
    for n, s in struts.items():
        M[2 * node(-s.x), 2 * node(-s.x)] += gear_sprung[n] * LB
    iw = node(s_wing)
    M[2 * iw, 2 * iw] += wing_total * LB
    M[2 * iw + 1, 2 * iw + 1] += wing_total * LB * WING_PITCH_GYRATION ** 2
    rigid = np.zeros(2 * len(nodes))
    rigid[0::2] = 1.0
    airframe_mass = rigid @ M @ rigid
    pitch = np.zeros(2 * len(nodes))
    s_cg_af = (W * (-x_cg) - sum(unsprung[n] * (-s.x) for n, s in struts.items())) / (W - sum(unsprung.values()))
    pitch[0::2] = nodes - s_cg_af
    pitch[1::2] = 1.0
    Iyy_model = pitch @ M @ pitch
    f_fus, phi_fus = modes_of(K, M)

    # wing half model, y from the side of body to the tip
    yt = WING_SPAN / 2
    tip_y = [abs(stations[n][1]) for n in WING_STATIONS if n in stations]
    wn = np.unique(np.round(np.concatenate([np.linspace(SIDE_OF_BODY, yt, 29), list(ENGINE_Y), tip_y]), 9))
    chord = lambda y: 1 - (1 - WING_TAPER) * (y - SIDE_OF_BODY) / (yt - SIDE_OF_BODY)
    fuel_end = SIDE_OF_BODY + 0.75 * (yt - SIDE_OF_BODY)
    yy = np.linspace(SIDE_OF_BODY, yt, 4001)
    c_int = np.trapezoid(chord(yy), yy)
    c2_int = np.trapezoid(chord(yy) ** 2 * (yy <= fuel_end), yy)

    def mu_w(y):
        d = WING_STRUCTURE / 2 * chord(y) / c_int
        if y <= fuel_end:
            d += WING_FUEL / 2 * chord(y) ** 2 / c2_int
        return d * LB

    Kw, Mw = beam_matrices(wn, mu_w, lambda y: chord(y) ** 3)
    wnode = lambda y: int(np.argmin(np.abs(wn - y)))
    for y in ENGINE_Y:
        Mw[2 * wnode(y), 2 * wnode(y)] += ENGINE * LB
    nonwing_half = (airframe_mass - wing_total * LB) / 2                       # kg
    # symmetric: root slope removed, fuselage heave mass at the root
    keep = [i for i in range(len(Kw)) if i != 1]
    Ks, Ms = Kw[np.ix_(keep, keep)], Mw[np.ix_(keep, keep)].copy()
    Ms[0, 0] += nonwing_half
    f_sym, phi_sym = modes_of(Ks, Ms)
    # antisymmetric: root (w, slope) = (y_sob theta, theta), fuselage roll inertia
    nw = len(Kw)
    T = np.zeros((nw, nw - 1))
    T[0, 0], T[1, 0] = SIDE_OF_BODY, 1.0
    for j in range(2, nw):
        T[j, j - 1] = 1.0
    Ka, Ma = T.T @ Kw @ T, T.T @ Mw @ T
    i_fus = (airframe_mass - wing_total * LB) * FUSELAGE_ROLL_GYRATION ** 2 \
        + sum(gear_sprung[n] * LB * s.y ** 2 for n, s in struts.items())
    Ma[0, 0] += i_fus / 2
    roll = np.zeros(nw - 1)
    roll[0] = 1.0
    roll[1::2] = wn[1:]
    roll[2::2] = 1.0
    Ixx_model = 2 * roll @ Ma @ roll                  # both halves; i_fus / 2 in each
    f_anti, phi_anti = modes_of(Ka, Ma)

    # stiffness levels from the file's frequencies
    fmodes = ac["modes"]
    f_target_wing = q(fmodes["wing-bending-1-sym"]["frequency"], "frequency")
    f_target_fus = q(fmodes["fuselage-bending-1"]["frequency"], "frequency")
    kw_scale = (f_target_wing / f_sym[1]) ** 2
    kf_scale = (f_target_fus / f_fus[2]) ** 2

    def fus_value(ph, x, y, name):
        s = -x
        if name in WING_STATIONS:
            w, slope = ph[2 * iw], ph[2 * iw + 1]
            return w + slope * (s - s_wing)
        i = node(s)
        return ph[2 * i]

    def wing_w(ph_full, y):
        return ph_full[2 * wnode(abs(y))]

    out = {}
    # fuselage modes: index 2, 3 (0, 1 are rigid heave/pitch)
    for name, j in (("fuselage-bending-1", 2), ("fuselage-bending-2", 3)):
        ph = phi_fus[:, j]
        out[name] = dict(frequency=f_fus[j] * math.sqrt(kf_scale),
                         phi=ph, M=M,
                         struts={n: fus_value(ph, s.x, s.y, n) for n, s in struts.items()},
                         stations={n: fus_value(ph, x, y, n) for n, (x, y) in stations.items()})
    # symmetric wing: full vector with the root slope reinserted
    ph = np.insert(phi_sym[:, 1], 1, 0.0)
    Msf = np.insert(np.insert(Ms, 1, 0.0, axis=0), 1, 0.0, axis=1)
    out["wing-bending-1-sym"] = dict(
        frequency=f_sym[1] * math.sqrt(kw_scale), phi=ph, M=2 * Msf,
        struts={n: ph[0] for n in struts},
        stations={n: (wing_w(ph, y) if n in WING_STATIONS else ph[0]) for n, (x, y) in stations.items()})
    pa = phi_anti[:, 1]
    full = T @ pa
    theta = pa[0]
    out["wing-bending-1-anti"] = dict(
        frequency=f_anti[1] * math.sqrt(kw_scale), phi=pa, M=2 * Ma,
        struts={n: theta * s.y for n, s in struts.items()},
        stations={n: (wing_w(full, y) * math.copysign(1.0, y) if n in WING_STATIONS else theta * y)
                  for n, (x, y) in stations.items()})
    for name, m in out.items():
        big = max(m["stations"].values(), key=abs)
        ref = m["stations"].get("pilot") if name.startswith("fuselage") else None
        sign = math.copysign(1.0, ref if ref else big)
        scale = sign / abs(big)
        m["struts"] = {k: v * scale for k, v in m["struts"].items()}
        m["stations"] = {k: v * scale for k, v in m["stations"].items()}
        m["generalized_mass"] = float(scale ** 2 * (m["phi"] @ m["M"] @ m["phi"]))
    nodal = {}
    for name in ("fuselage-bending-1", "fuselage-bending-2"):
        w = out[name]["phi"][0::2]
        crossings = np.nonzero(np.sign(w[1:]) != np.sign(w[:-1]))[0]
        nodal[name] = [nodes[i] - w[i] * (nodes[i + 1] - nodes[i]) / (w[i + 1] - w[i]) for i in crossings]
    summary = dict(airframe_mass=airframe_mass, systems=systems, s_wing=s_wing, Iyy=Iyy_model,
                   Ixx=Ixx_model, ei_wing_root=kw_scale, ei_fuselage=kf_scale, nodes=nodal)
    return out, summary


def print_modes_yaml(modes, order):
    print("modes:")
    for name in order:
        m = modes[name]
        print(f"  {name}:")
        print(f"    frequency: '{m['frequency']:.2f} Hz'")
        print(f"    generalized_mass: '{m['generalized_mass']:.0f} kg'")
        print("    shape:")
        for part in ("struts", "stations"):
            values = ", ".join(f"{k}: {round(v, 3) + 0.0:.3f}" for k, v in m[part].items())
            print(f"      {part}: {{{values}}}")


# ------------------------------------------------------------------ main
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("aircraft", nargs="?", default=str(REPO / "aircraft" / "transport-400k.yaml"))
    ap.add_argument("--print-modes", action="store_true", help="print the derived modes block and exit")
    args = ap.parse_args(argv)
    path = Path(args.aircraft)
    ac = load(path)
    r = Report()

    tires = {}

    def tire(ref):
        p = (path.parent / ref).resolve()
        if p not in tires:
            tires[p] = Tire(p)
        return tires[p]

    wheels_of = {}
    for wname, w in ac["wheels"].items():
        wheels_of.setdefault(w["strut"], []).append((wname, q(w["y_offset"], "length"), tire(w["tire"])))
    struts = {n: Strut(n, d, [t for _, _, t in wheels_of[n]]) for n, d in ac["struts"].items()}

    if args.print_modes:
        modes, _ = derive_modes(ac, struts)
        print_modes_yaml(modes, list(ac["modes"]))
        return 0

    mass = ac["mass"]
    W = q(mass["gross_weight"], "force") if "gross_weight" in mass else q(mass["mass"], "mass") * G0
    m_total = W / G0
    x_cg = q(mass["cg"]["x"], "length")
    h_cg = q(mass["cg_height"], "length")
    Iyy = q(mass["pitch_inertia"], "inertia")
    Ixx = q(mass["roll_inertia"], "inertia")
    print(f"{ac['name']}  ({path})")
    print(f"gross weight {W / LBF:,.0f} lbf; CG x = {x_cg / FT:.2f} ft from the datum, height {h_cg / FT:.1f} ft")

    # ---------------- geometry
    r.head("Gear geometry")
    nose = struts["nose"]
    mains = [s for n, s in struts.items() if n != "nose"]
    r.check("number of struts / wheels", len(struts) * 100 + len(ac["wheels"]), 714, 714, "{:.0f}",
            "DESIGN: 7 struts (x100) + 14 wheels")
    x_main = np.mean([s.x for s in mains])
    wheelbase = nose.x - x_main
    r.check("wheelbase, nose to main-strut centroid (ft)", wheelbase / FT, 60, 80, "{:.1f}")
    left = [s for s in mains if s.y > 0]
    right = [s for s in mains if s.y < 0]
    track = np.mean([s.y for s in left]) - np.mean([s.y for s in right])
    r.check("main-gear track, strut to strut (ft)", track / FT, 20, 35, "{:.1f}")
    xs = sorted({round(s.x, 6) for s in left})
    spacing = np.diff(xs)
    r.check("tandem struts per side", len(xs), 3, 3, "{:.0f}", "DESIGN")
    r.check("tandem spacing, min (ft)", spacing.min() / FT, 5, 6, "{:.2f}", "brief: ~5-6 ft")
    r.check("tandem spacing, max (ft)", spacing.max() / FT, 5, 6, "{:.2f}", "brief: ~5-6 ft")
    main_tire = mains[0].tires[0]
    r.check("tandem tire clearance, spacing - tire diameter (in)", (spacing.min() - 2 * main_tire.R0) / IN,
            3, 30, "{:.1f}", "geometry: tires must not touch")
    for n, lst in sorted(wheels_of.items()):
        offs = sorted(o for _, o, _ in lst)
        if n in ("nose", "main-left-1"):
            r.info(f"dual wheel spacing {n}", f"{(offs[-1] - offs[0]) / IN:.1f} in between the two wheels")
    share_geo = (x_cg - x_main) / wheelbase
    r.check("nose-gear share of static weight, moment balance (%)", 100 * share_geo, 6, 12, "{:.2f}")

    # ---------------- static loads (equal share on the mains)
    r.head("Static strut loads (moment balance, taxi lift neglected, 6 equal main struts)")
    loads = {"nose": share_geo * W}
    for s in mains:
        loads[s.name] = (1 - share_geo) * W / len(mains)
    for n, s in struts.items():
        r.info(f"{n} ground load", f"{loads[n] / LBF:,.0f} lbf; oleo (less unsprung {s.mu * G0 / LBF:,.0f} lbf) "
               f"{(loads[n] - s.mu * G0) / LBF:,.0f} lbf")

    # parked loads of a rigid airframe on equal-stiffness struts: oleo loads linear in x and y
    # (the least-norm set that balances weight, pitch and roll), a second static load case
    names = list(struts)
    A = np.vstack([np.ones(len(names)), [struts[n].x - x_cg for n in names], [struts[n].y for n in names]])
    sprung = W - sum(s.mu for s in struts.values()) * G0
    lin = A.T @ np.linalg.solve(A @ A.T, np.array([sprung, 0.0, 0.0]))
    loads_linear = {n: f for n, f in zip(names, lin)}     # oleo loads
    r.check("nose-gear share of static weight, oleo loads linear in x (%)",
            100 * (loads_linear["nose"] + nose.mu * G0) / W, 6, 12, "{:.2f}")

    # ---------------- struts
    for label, s in (("Nose strut", nose), ("Main strut (main-left-1; all six are identical)", struts["main-left-1"])):
        r.head(label)
        F = loads[s.name] - s.mu * G0
        ss = s.static_stroke(F)
        p_static = s.air_pressure_abs(ss) - P_ATM
        r.info("top-out preload A_a p0", f"{s.preload() / LBF:,.0f} lbf ({s.preload() / F:.2f} of the static oleo load)")
        if s is not nose:
            r.check("stroke (in)", s.stroke / IN, 18, 24, "{:.1f}")
            r.check("unsprung weight (lbf)", s.mu * G0 / LBF, 1500, 2500, "{:.0f}")
        else:
            r.info("stroke", f"{s.stroke / IN:.1f} in")
            r.info("unsprung weight", f"{s.mu * G0 / LBF:.0f} lbf")
        r.check("static stroke / stroke", ss / s.stroke, 2 / 3, 0.85, "{:.3f}")
        r.info("static stroke", f"{ss / IN:.2f} in")
        group = [n for n in names if (n == "nose") == (s is nose)]
        fl = [loads_linear[n] for n in group]
        cases = (("least", min(fl)), ("most", max(fl))) if len(fl) > 1 else (("the only strut", fl[0]),)
        for what, f_ in cases:
            ss_ = s.static_stroke(f_)
            r.check(f"static stroke / stroke, oleo loads linear in x ({what}, {f_ / LBF:,.0f} lbf)",
                    ss_ / s.stroke, 2 / 3, 0.85, "{:.3f}")
            r.check(f"air pressure at static, oleo loads linear in x ({what}) (psi gauge)",
                    (s.air_pressure_abs(ss_) - P_ATM) / PSI, 1500, 2000, "{:.0f}")
        r.check("air pressure at static load (psi gauge)", p_static / PSI, 1500, 2000, "{:.0f}")
        r.info("static : extended absolute pressure", f"{s.air_pressure_abs(ss) / s.air_pressure_abs(0):.2f}")
        r.check("air volume left at full stroke (in^3)", (s.V0 - s.Aa * s.stroke) / IN ** 3, 1, 1e9, "{:.0f}",
                "must be > 0")
        p_full = s.air_pressure_abs(s.stroke) - P_ATM
        r.info("air pressure at full stroke", f"{p_full / PSI:,.0f} psi gauge; force {s.air_force(s.stroke) / LBF:,.0f} lbf")
        k = s.n * s.air_pressure_abs(ss) * s.Aa ** 2 / (s.V0 - s.Aa * ss)
        r.info("air-spring rate at static", f"{k / (LBF / IN):,.0f} lbf/in")
        fd = s.damping_force(1.0)
        r.check("orifice damping at 1 m/s / static oleo load", fd / F, 0.5, 2.0, "{:.2f}",
                "brief: of the order of the static load")
        r.info("damping force at 1 m/s", f"compression {fd / LBF:,.0f} lbf, rebound {s.damping_force(1.0, True) / LBF:,.0f} lbf")
        r.check("rebound / compression orifice area", s.Anr / s.An, 0.2, 1.0, "{:.2f}", "rebound smaller")
        r.check("polytropic exponent", s.n, 1.0, 1.4, "{:.2f}", "isothermal..adiabatic")
        r.check("discharge coefficient", s.Cd, 0.6, 1.0, "{:.2f}", "sharp..rounded orifice")

    # ---------------- tires
    r.head("Tires (flat-surface curve of the paper's equations: taxi_sim.tire.pneumatic when importable, else this script's own)")
    try:
        from taxi_sim.tire.params import load_tire
        from taxi_sim.tire.pneumatic import PneumaticTire
    except ImportError:
        PneumaticTire = None
        r.info("taxi_sim.tire.pneumatic", "not importable: curve from this script only")

    def project_deflection(t, load):
        """Static deflection from taxi_sim.tire.pneumatic's flat-surface curve (bisection)."""
        model = PneumaticTire(load_tire(t.path))
        lo, hi = 0.0, t.Bb
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if model.flat_curve(mid).vertical[0] < load else (lo, mid)
        return 0.5 * (lo + hi)

    for label, s in (("main", struts["main-left-1"]), ("nose", nose)):
        t = s.tires[0]
        per = loads[s.name] / len(s.tires)
        d = t.deflection(per)
        dl = t.deflection(per, linear=True)
        if PneumaticTire is not None:
            dp = project_deflection(t, per)
            r.info(f"{label} tire static deflection, taxi_sim.tire.pneumatic", f"{dp / IN:.3f} in "
                   f"(this script {d / IN:.3f} in)")
            r.check(f"{label} tire static deflection, taxi_sim / this script", dp / d, 0.99, 1.01, "{:.4f}",
                    "two implementations of the paper agree")
            d = dp
        r.info(f"{label} tire {t.name}", f"C_V {t.Cv:.4f}, W_t {t.Wt / IN:.2f} in (W_t/R0 {t.Wt / t.R0:.3f}), "
               f"C_b {t.Cb / (LBF / IN ** 2):,.0f} lbf/in^2; static load {per / LBF:,.0f} lbf per tire")
        r.check(f"{label} tire Bb > Bt and Lb > Lt", float(t.Bb > t.Bt and t.Lb > t.Lt), 1, 1, "{:.0f}", "data sheet")
        r.check(f"{label} tire: pneumatic curve reproduces Lt at Bt (lbf)", t.load(t.Bt) / LBF,
                t.Lt / LBF * 0.999, t.Lt / LBF * 1.001, "{:,.0f}", "paper")
        r.check(f"{label} tire: pneumatic curve reproduces Lb at Bb (lbf)", t.load(t.Bb) / LBF,
                t.Lb / LBF * 0.999, t.Lb / LBF * 1.001, "{:,.0f}", "paper")
        r.info(f"{label} tire static deflection", f"{d / IN:.2f} in pneumatic model, {dl / IN:.2f} in linear 0..Lt at Bt")
        if t.H:
            r.check(f"{label} tire static deflection / rated deflection (H/3)", d / (t.H / 3), 0.7, 1.15, "{:.2f}",
                    "DESIGN: near rated deflection, about H/3")
            r.info(f"{label} tire static deflection / section height", f"{d / t.H:.3f}")
        r.check(f"{label} tire static deflection / Bt", d / t.Bt, 0.0, 0.5, "{:.2f}", "DESIGN: far from bottoming")
        if t.rated:
            r.check(f"{label} tire static load / rated load", per / t.rated, 0.6, 1.0, "{:.2f}", "at or below rating")
            r.check(f"{label} tire Lt / rated load", t.Lt / t.rated, 2.5, 3.5, "{:.2f}", "brief: roughly 3")
        loaded_radius = t.R0 - d
        r.info(f"{label} axle height (loaded radius)", f"{loaded_radius / IN:.2f} in; drag moment arm to the CG "
               f"{(h_cg - loaded_radius) / FT:.2f} ft")
    t = nose.tires[0]
    extra = W * BRAKING_DECEL * h_cg / wheelbase
    per_b = (loads["nose"] + extra) / len(nose.tires)
    db = t.deflection(per_b)
    r.check(f"nose tire deflection / Bt, braking at {BRAKING_DECEL:g} g ({per_b / LBF:,.0f} lbf per tire)",
            db / t.Bt, 0.0, 0.8, "{:.2f}", "estimate: no bottoming under braking")

    # ---------------- rigid trim with the strut and tire curves (info)
    r.head("Rigid static trim with the strut and tire curves (reference: at zero heave and pitch every strut is "
           "fully extended and every tire just touches; no aero)")

    def residual(h, th):
        out = {n: s.ground_load(h - th * (s.x - x_cg)) for n, s in struts.items()}
        Fz = sum(v[0] for v in out.values())
        My = sum(v[0] * (struts[n].x - x_cg) for n, v in out.items())
        return np.array([Fz - W, My / 10.0]), out

    z = np.array([0.5, 0.0])
    for _ in range(40):
        res, out = residual(*z)
        J = np.zeros((2, 2))
        for j, dz in enumerate((1e-5, 1e-7)):
            zz = z.copy()
            zz[j] += dz
            J[:, j] = (residual(*zz)[0] - res) / dz
        step = np.linalg.solve(J, -res)
        z = z + step
        if abs(step[0]) < 1e-9 and abs(step[1]) < 1e-11:
            break
    res, out = residual(*z)
    r.info("trim", f"CG sink {z[0] / IN:.2f} in, pitch {math.degrees(z[1]):+.3f} deg (nose up +), "
           f"residual {abs(res[0]) / LBF:.1e} lbf")
    share_trim = out["nose"][0] / W
    r.check("nose-gear share of static weight, trimmed with strut/tire curves (%)", 100 * share_trim, 6, 12, "{:.2f}")
    for n, (g, s) in out.items():
        r.info(f"trim {n}", f"ground load {g / LBF:,.0f} lbf, stroke {s / IN:.2f} in "
               f"({s / struts[n].stroke:.2f} of stroke), air {(struts[n].air_pressure_abs(s) - P_ATM) / PSI:,.0f} psi")
    mains_trim = [out[s.name][0] for s in mains]
    r.check("trimmed main strut loads, max/min", max(mains_trim) / min(mains_trim), 1.0, 1.15, "{:.3f}",
            "estimate: tandem struts share nearly equally")

    # ---------------- mass properties
    r.head("Mass properties")
    m_unsprung = sum(s.mu for s in struts.values())
    m_af = m_total - m_unsprung
    ky = math.sqrt(Iyy / m_af)
    kx = math.sqrt(Ixx / m_af)
    r.check("pitch radius of gyration / fuselage length (150 ft)", ky / FUSELAGE_LENGTH, 0.17, 0.21, "{:.3f}",
            "DESIGN: about 0.19")
    r.check("roll radius of gyration / semi-span (80 ft)", kx / (WING_SPAN / 2), 0.25, 0.35, "{:.3f}",
            "Boeing 747: 0.31 from Ix 18.2e6 slug ft^2 at 636,636 lb, span 195.7 ft (Nelson, Flight Stability "
            "and Automatic Control, App. B)")
    modes_derived, summary = derive_modes(ac, struts)
    r.info("airframe (sprung) mass", f"{m_af / LB:,.0f} lb = gross less {m_unsprung / LB:,.0f} lb unsprung")
    r.info("lumped-mass model", f"systems {summary['systems']:,.0f} lb, wing CG {summary['s_wing'] / FT:.1f} ft aft of "
           f"the datum, Iyy {summary['Iyy'] / SLUG_FT2:.3g} slug ft^2, Ixx {summary['Ixx'] / SLUG_FT2:.3g} slug ft^2")
    r.info("beam stiffness", f"wing EI at the side of body {summary['ei_wing_root']:.3g} N m^2 (~chord^3 outboard), "
           f"fuselage EI {summary['ei_fuselage']:.3g} N m^2 over the wing (40 % at the ends)")
    for name, xs_nodes in summary["nodes"].items():
        r.info(f"{name} nodes", ", ".join(f"{v / FT:.0f} ft" for v in xs_nodes) + " aft of the datum")
    r.check("file Iyy / lumped-model Iyy", Iyy / summary["Iyy"], 0.85, 1.15, "{:.3f}", "cross-check, estimate")
    r.check("file Ixx / lumped-model Ixx", Ixx / summary["Ixx"], 0.85, 1.15, "{:.3f}", "cross-check, estimate")
    r.check("drag moment arm, cg height - main axle height (ft)",
            (h_cg - (main_tire.R0 - main_tire.deflection(loads['main-left-1'] / 2))) / FT, 5, 20, "{:.2f}",
            "estimate")

    # ---------------- aero
    r.head("Aerodynamics")
    aero = ac["aero"]
    rho = q(aero["air_density"], "density")
    S = q(aero["wing_area"], "area")
    c = q(aero["mean_chord"], "length")
    CL = float(aero["lift_coefficient"])
    Cm = float(aero["pitching_moment_coefficient"])
    Cmq = float(aero["pitch_damping_coefficient"])
    qd = 0.5 * rho * TAXI_SPEED ** 2
    lift = qd * S * CL
    r.check("taxi lift at 60 kn / weight (%)", 100 * lift / W, 5, 10, "{:.2f}")
    r.info("dynamic pressure at 60 kn", f"{qd:.1f} Pa = {qd / 47.880259:.2f} lbf/ft^2; lift {lift / LBF:,.0f} lbf")
    M = qd * S * c * Cm
    r.info("pitching moment at 60 kn", f"{M / (LBF * FT):,.0f} lbf ft; adds {-M / wheelbase / LBF:,.0f} lbf to the "
           "nose-gear load")
    r.check("wing loading (lbf/ft^2)", W / S / 47.880259, 100, 160, "{:.0f}",
            "Boeing 707-320B ~110, A400M ~130, C-17 ~154 at MTOW")
    r.check("aspect ratio (span 160 ft)", WING_SPAN ** 2 / S, 6, 10, "{:.2f}", "transports")
    r.check("pitch damping coefficient Cm_q (per rad)", Cmq, -60, -5, "{:.1f}", "negative; transports ~ -20..-40")
    r.info("pitch damping moment at 60 kn", f"{qd * S * c * Cmq * c / (2 * TAXI_SPEED) / (LBF * FT):,.0f} lbf ft per rad/s")

    # ---------------- modes
    r.head("Elastic modes (file values against the lumped-mass beam models of this script)")
    first = ("wing-bending-1-sym", "fuselage-bending-1", "wing-bending-1-anti")
    for name, md in ac["modes"].items():
        f = q(md["frequency"], "frequency")
        zeta = float(md["damping_ratio"])
        gm = q(md["generalized_mass"], "mass")
        if name in first:
            r.check(f"{name} frequency (Hz)", f, 1.5, 4.0, "{:.2f}")
        else:
            r.check(f"{name} frequency (Hz)", f, 4.0, 12.0, "{:.2f}", "estimate: second bending")
        r.check(f"{name} damping ratio", zeta, 0.01, 0.03, "{:.3f}")
        lo = 0.02 if name.startswith("wing") else 0.05
        r.check(f"{name} generalized mass / aircraft mass", gm / m_total, lo, 0.25, "{:.3f}",
                "brief 5-20 %; 2 % for wing modes normalised to the tip")
        shape = md["shape"]
        missing = (set(struts) - set(shape["struts"])) | (set(ac["stations"]) - set(shape["stations"]))
        r.check(f"{name} shape values missing", len(missing), 0, 0, "{:.0f}", "every strut and station")
        r.check(f"{name} largest |station value|", max(abs(v) for v in shape["stations"].values()), 0.999, 1.001,
                "{:.3f}", "normalised to 1")
        d = modes_derived.get(name)
        if d is not None:
            r.check(f"{name} frequency / beam model", f / d["frequency"], 0.97, 1.03, "{:.3f}", "this script")
            r.check(f"{name} generalized mass / beam model", gm / d["generalized_mass"], 0.95, 1.05, "{:.3f}",
                    "this script")
            dev = max([abs(shape["struts"][k] - v) for k, v in d["struts"].items()]
                      + [abs(shape["stations"][k] - v) for k, v in d["stations"].items()])
            r.check(f"{name} shape, max deviation from beam model", dev, 0.0, 0.01, "{:.4f}", "this script")
        sv = [shape["struts"][s.name] for s in mains]
        if name == "wing-bending-1-sym":
            r.check(f"{name} |shape| at the main struts, max", max(abs(v) for v in sv), 0.05, 0.2, "{:.3f}",
                    "brief: gear near the wing root")
            r.check(f"{name} |shape| at the main struts, min", min(abs(v) for v in sv), 0.05, 0.2, "{:.3f}",
                    "brief: gear near the wing root")
        if name == "fuselage-bending-1":
            r.check(f"{name} shape at the pilot", shape["stations"]["pilot"], 0.9, 1.0, "{:.3f}", "brief: ~1.0")
        if name.endswith("-anti"):
            asym = max(abs(shape["struts"][f"main-left-{i}"] + shape["struts"][f"main-right-{i}"]) for i in (1, 2, 3))
            r.check(f"{name} left + right at the main struts (antisymmetric)", asym, 0.0, 1e-3, "{:.4f}", "antisymmetric")
            r.check(f"{name} sign at main-left-1 vs main-right-1",
                    math.copysign(1, shape["struts"]["main-left-1"]) * math.copysign(1, shape["struts"]["main-right-1"]),
                    -1, -1, "{:.0f}", "opposite")

    r.head("Modal response compared with the rigid response (info): acceleration per unit force")
    for fname, fstruts, sname in (("nose strut", ["nose"], "pilot"), ("all main struts", [s.name for s in mains], "pilot"),
                                  ("all main struts", [s.name for s in mains], "cg")):
        xs_ = q(ac["stations"][sname]["x"], "length")
        ys_ = q(ac["stations"][sname].get("y", 0), "length")
        n_ = len(fstruts)
        rigid = sum(1 / m_af + (struts[k].x - x_cg) * (xs_ - x_cg) / Iyy + struts[k].y * ys_ / Ixx for k in fstruts) / n_
        parts = []
        for name, md in ac["modes"].items():
            gm = q(md["generalized_mass"], "mass")
            modal = sum(md["shape"]["struts"][k] for k in fstruts) / n_ * md["shape"]["stations"][sname] / gm
            parts.append(f"{name} {modal / rigid:+.2f}")
        r.info(f"{fname} -> {sname}", f"rigid {rigid * 1e6:.3f} (m/s^2 per MN); modal/rigid: " + ", ".join(parts))
    for name, md in ac["modes"].items():
        f = q(md["frequency"], "frequency")
        gm = q(md["generalized_mass"], "mass")
        gen_force = sum(md["shape"]["struts"][n] * loads[n] for n in struts)
        eta = gen_force / (gm * (2 * math.pi * f) ** 2)
        disp = {k: v * eta for k, v in md["shape"]["stations"].items()}
        r.info(f"{name} static deflection under the gear loads",
               ", ".join(f"{k} {v * 1000:+.0f} mm" for k, v in disp.items()))

    print()
    if r.failed:
        print(f"{len(r.failed)} figure(s) OUT of range:")
        for w in r.failed:
            print(f"  - {w}")
        return 1
    print("all figures in range")
    return 0


if __name__ == "__main__":
    sys.exit(main())
