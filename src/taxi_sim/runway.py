"""Runway surface profiles: piecewise-linear elevation, feature builders, file loading.

A profile is a list of vertices ``(x, z)`` in metres with ``x`` non-decreasing
(``x`` forward along the runway, ``z`` up).  Two consecutive vertices with the
same ``x`` form a vertical face (a step, the wall of a spall); at most two
vertices may share one ``x``.  Outside the listed vertices the elevation is
that of the nearest end vertex.  At a vertical face the elevation is taken
from the side after the face (right-continuous).

Feature builders (:func:`bump`, :func:`dip`, :func:`step`, :func:`ramp`,
:func:`spalls`) return profiles that are level at ``z = 0`` before their
start; :func:`superpose` adds profiles exactly, vertical faces included.
:func:`load_runway` reads a runway file (format in ``docs/runway-format.md``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import InputError
from .units import to_si
from .yamlio import Section, item_line, load_yaml

#: Distance [m] by which :attr:`Profile.padded_x` extends a profile at each end.
PAD_LENGTH = 1.0e4

#: Two z values closer than this [m] are the same level (superposition, obstacles).
Z_TOL = 1.0e-12

FEATURE_TYPES = ("bump", "dip", "spall", "step", "ramp", "spalls")

# Keys of each feature type (all required besides "type").
_FEATURE_KEYS = {
    "bump": ("start", "length", "height"),
    "dip": ("start", "length", "depth"),
    "spall": ("start", "length", "depth"),
    "step": ("at", "height"),
    "ramp": ("start", "length", "height"),
    "spalls": ("start", "length", "depth", "count", "spacing"),
}

_PROFILE_KEYS = ("points", "features", "csv", "extent")
_TOP_KEYS = ("name", "description", "length_unit")

#: Most spalls one ``spalls`` feature may hold (building the profile costs about 0.2 s per 1,000,
#: growing faster than linearly).
MAX_SPALLS = 1000


# --------------------------------------------------------------------------
# Profile
# --------------------------------------------------------------------------
def _vertex_problem(x: np.ndarray, z: np.ndarray):
    """First problem in a vertex list, as ``(kind, index)``, or None.

    ``kind`` is 'empty', 'shape', 'nonfinite', 'backwards' (x[index] < x[index-1])
    or 'triple' (x[index-2] == x[index-1] == x[index]).
    """
    if x.ndim != 1 or z.shape != x.shape:
        return "shape", None
    if x.size == 0:
        return "empty", None
    bad = np.flatnonzero(~(np.isfinite(x) & np.isfinite(z)))
    if bad.size:
        return "nonfinite", int(bad[0])
    dx = np.diff(x)
    back = np.flatnonzero(dx < 0)
    if back.size:
        return "backwards", int(back[0]) + 1
    triple = np.flatnonzero((dx[:-1] == 0) & (dx[1:] == 0))
    if triple.size:
        return "triple", int(triple[0]) + 2
    return None


def _vertex_message(problem, x, z) -> str:
    kind, i = problem
    if kind == "shape":
        return f"x and z must be 1-D arrays of the same length, got shapes {x.shape} and {z.shape}"
    if kind == "empty":
        return "a profile needs at least one vertex"
    if kind == "nonfinite":
        return f"vertex {i} is not finite: ({x[i]!r}, {z[i]!r})"
    if kind == "backwards":
        return f"x goes backwards at vertex {i}: {x[i]!r} after {x[i - 1]!r}"
    return f"more than two vertices at x = {x[i]!r} (vertices {i - 2} to {i})"


@dataclass(frozen=True, eq=False)
class Profile:
    """A piecewise-linear surface elevation profile.

    Parameters
    ----------
    x, z : array_like
        Vertex positions and elevations [m]; ``x`` non-decreasing, at most two
        vertices at one ``x`` (a vertical face), all finite, at least one vertex.
    name : str
        A label for plots and messages.
    measured : bool
        True for a measured (CSV) profile: :meth:`obstacles` then returns one
        span over the whole measured stretch.

    Attributes
    ----------
    padded_x, padded_z : numpy.ndarray
        ``x`` and ``z`` with one level vertex prepended at ``x[0] - 1e4`` m and
        one appended at ``x[-1] + 1e4`` m, contiguous float64, read-only.  Any
        axle position lies inside an element of these arrays; search them with
        ``numpy.searchsorted`` on a window (see :meth:`window`).

    Raises
    ------
    ValueError
        Vertices that break the rules above (loaders check first and raise
        :class:`~taxi_sim.errors.InputError` with the file and line).
    """

    x: np.ndarray
    z: np.ndarray
    name: str = "profile"
    measured: bool = False
    padded_x: np.ndarray = field(init=False, repr=False)
    padded_z: np.ndarray = field(init=False, repr=False)
    _slopes: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        x = np.atleast_1d(np.array(self.x, dtype=np.float64))
        z = np.atleast_1d(np.array(self.z, dtype=np.float64))
        problem = _vertex_problem(x, z)
        if problem is not None:
            raise ValueError(_vertex_message(problem, x, z))
        px = np.ascontiguousarray(np.concatenate(([x[0] - PAD_LENGTH], x, [x[-1] + PAD_LENGTH])))
        pz = np.ascontiguousarray(np.concatenate(([z[0]], z, [z[-1]])))
        dx = np.diff(px)
        slopes = np.zeros_like(dx)
        np.divide(np.diff(pz), dx, out=slopes, where=dx > 0)  # vertical faces: never used
        for array in (x, z, px, pz, slopes):
            array.flags.writeable = False
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "z", z)
        object.__setattr__(self, "padded_x", px)
        object.__setattr__(self, "padded_z", pz)
        object.__setattr__(self, "_slopes", slopes)

    def __repr__(self) -> str:
        return (f"Profile({self.name!r}, {self.x.size} vertices, x from {self.x[0]:g} "
                f"to {self.x[-1]:g} m{', measured' if self.measured else ''})")

    # -- evaluation --------------------------------------------------------
    def _element(self, x):
        """Clamped query points and the padded element index holding each (right-continuous)."""
        px = self.padded_x
        xq = np.clip(np.asarray(x, dtype=np.float64), px[0], px[-1])
        # px[0] <= xq, so i >= 0; only xq == px[-1] needs pulling back into the last element.
        i = np.minimum(np.searchsorted(px, xq, side="right") - 1, px.size - 2)
        # i is the last vertex with px[i] <= xq, so px[i + 1] > px[i]: no vertical element.
        return xq, i

    def elevation(self, x):
        """Surface elevation [m] at ``x`` [m].

        Parameters
        ----------
        x : float or array_like
            Positions along the runway [m].

        Returns
        -------
        float or numpy.ndarray
            Elevation, same shape as ``x``; right-continuous at a vertical face,
            the nearest end vertex's elevation beyond the ends.
        """
        xq, i = self._element(x)
        z = self.padded_z[i] + (xq - self.padded_x[i]) * self._slopes[i]
        return float(z) if z.ndim == 0 else z

    def slope(self, x):
        """Slope dz/dx of the element containing ``x`` (right-continuous, 0 beyond the ends).

        Parameters
        ----------
        x : float or array_like
            Positions along the runway [m].

        Returns
        -------
        float or numpy.ndarray
            Slope, same shape as ``x``; finite everywhere (a vertical face has no width).
        """
        _, i = self._element(x)
        s = self._slopes[i]
        return float(s) if s.ndim == 0 else s

    def limits(self, x):
        """Left and right limits of the elevation at ``x`` (they differ only at a vertical face).

        Parameters
        ----------
        x : array_like
            Positions [m].

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            Elevation just before and just after each ``x``.  At a vertex the
            vertex values themselves are returned, without interpolation error.
        """
        px, pz = self.padded_x, self.padded_z
        xq = np.clip(np.atleast_1d(np.asarray(x, dtype=np.float64)), px[0], px[-1])
        lo = np.searchsorted(px, xq, side="left")
        hi = np.searchsorted(px, xq, side="right")
        at_vertex = hi > lo
        right = np.asarray(self.elevation(xq), dtype=np.float64)
        left = right.copy()
        left[at_vertex] = pz[lo[at_vertex]]      # first vertex at this x
        right[at_vertex] = pz[hi[at_vertex] - 1]  # last vertex at this x
        return left, right

    def window(self, x_lo: float, x_hi: float) -> tuple[int, int]:
        """Index range of the padded vertices whose elements meet ``[x_lo, x_hi]``.

        Parameters
        ----------
        x_lo, x_hi : float
            Window bounds [m], for a tire ``x_s - R0`` and ``x_s + R0``.

        Returns
        -------
        (int, int)
            ``i0, i1`` such that ``padded_x[i0:i1]`` and ``padded_z[i0:i1]`` are
            the vertices of every element overlapping the window (at least two).
            Cost is O(log n).
        """
        px = self.padded_x
        i0 = max(int(np.searchsorted(px, x_lo, side="right")) - 1, 0)
        i1 = min(int(np.searchsorted(px, x_hi, side="left")) + 1, px.size)
        i0 = min(i0, px.size - 2)
        return i0, max(i1, i0 + 2)

    # -- geometry ----------------------------------------------------------
    @property
    def extent(self) -> tuple[float, float]:
        """(x_first, x_last) [m]: the first and last vertex positions."""
        return float(self.x[0]), float(self.x[-1])

    def obstacles(self) -> list[tuple[float, float]]:
        """Spans ``(x_start, x_end)`` [m] where the profile departs from its base levels.

        The base is the level of the first vertex (the ground before) up to the
        last element at that level, and the level of the last vertex (the ground
        after) beyond it.  Every element that is not level at the base belongs
        to an obstacle; consecutive such elements form one span.  A step
        gives a zero-width span at its face.  A measured profile returns one
        span over its whole rough stretch (the measured data's extent, without
        the level ground an ``extent`` key adds).
        """
        x, z = self.x, self.z
        if x.size < 2:
            return []
        level = (np.abs(np.diff(z)) <= Z_TOL) & (np.diff(x) > 0)
        at_first = level & (np.abs(z[:-1] - z[0]) <= Z_TOL)
        at_last = level & (np.abs(z[:-1] - z[-1]) <= Z_TOL)
        # the base is the first level up to the last element at that level, the last level after
        cut = np.flatnonzero(at_first)[-1] if at_first.any() else -1
        index = np.arange(level.size)
        odd = ~np.where(index <= cut, at_first, at_last)
        edges = np.diff(np.concatenate(([0], odd.astype(np.int8), [0])))
        first_elements, after_last = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        spans = [(float(x[i]), float(x[j])) for i, j in zip(first_elements, after_last)]
        if self.measured and spans:  # one span over the whole rough stretch
            return [(spans[0][0], spans[-1][1])]
        return spans

    def mirrored(self) -> "Profile":
        """The profile reflected about the middle of its extent, x -> (x_first + x_last) - x."""
        a, b = self.extent
        return Profile((a + b) - self.x[::-1], self.z[::-1].copy(), name=f"{self.name} (mirrored)",
                       measured=self.measured)

    def extended(self, x_first: float, x_last: float) -> "Profile":
        """The profile with level ground added out to ``x_first`` and ``x_last`` [m].

        Raises
        ------
        ValueError
            If the new extent does not contain the current one.
        """
        a, b = self.extent
        if not (x_first <= a and x_last >= b):
            raise ValueError(f"extent [{x_first:g}, {x_last:g}] m does not contain the profile, "
                             f"which spans [{a:g}, {b:g}] m")
        x, z = self.x, self.z
        if x_first < a:
            x, z = np.concatenate(([x_first], x)), np.concatenate(([z[0]], z))
        if x_last > b:
            x, z = np.concatenate((x, [x_last])), np.concatenate((z, [z[-1]]))
        return Profile(x, z, name=self.name, measured=self.measured)

    def renamed(self, name: str) -> "Profile":
        """The same vertices under another name."""
        return Profile(self.x, self.z, name=name, measured=self.measured)


# --------------------------------------------------------------------------
# Builders
# --------------------------------------------------------------------------
def _check_positive(**values):
    for key, value in values.items():
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{key} must be a finite number greater than zero, got {value!r}")


def _check_finite(**values):
    for key, value in values.items():
        if not np.isfinite(value):
            raise ValueError(f"{key} must be finite, got {value!r}")


def from_points(points, name: str = "points", measured: bool = False) -> Profile:
    """A profile from a sequence of ``(x, z)`` pairs [m].

    Parameters
    ----------
    points : array_like, shape (n, 2)
        Vertices, x non-decreasing, at most two per x.
    name : str
        Profile name.
    measured : bool
        Mark the profile as measured (see :meth:`Profile.obstacles`).
    """
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 2:
        raise ValueError(f"points must be a list of (x, z) pairs, got an array of shape {p.shape}")
    return Profile(p[:, 0], p[:, 1], name=name, measured=measured)


def bump(start: float, length: float, height: float) -> Profile:
    """A rectangular bump with vertical faces: up by ``height`` over ``[start, start + length]`` [m]."""
    _check_finite(start=start)
    _check_positive(length=length, height=height)
    e = start + length
    return Profile([start, start, e, e], [0.0, height, height, 0.0],
                   name=f"bump {length:g} x {height:g} m at {start:g} m")


def dip(start: float, length: float, depth: float) -> Profile:
    """A rectangular dip (spall) with vertical walls: down by ``depth`` over ``[start, start + length]`` [m]."""
    _check_finite(start=start)
    _check_positive(length=length, depth=depth)
    e = start + length
    return Profile([start, start, e, e], [0.0, -depth, -depth, 0.0],
                   name=f"dip {length:g} x {depth:g} m at {start:g} m")


def step(at: float, height: float) -> Profile:
    """A vertical step at ``at`` [m]: level 0 before, ``height`` after (negative = step down)."""
    _check_finite(at=at, height=height)
    if height == 0:
        raise ValueError("step height must not be zero")
    return Profile([at, at], [0.0, height], name=f"step {height:g} m at {at:g} m")


def ramp(start: float, length: float, height: float) -> Profile:
    """A linear rise of ``height`` [m] over ``length`` [m] from ``start``, then level (negative = down)."""
    _check_finite(start=start, height=height)
    _check_positive(length=length)
    if height == 0:
        raise ValueError("ramp height must not be zero")
    return Profile([start, start + length], [0.0, height],
                   name=f"ramp {height:g} m over {length:g} m at {start:g} m")


def spalls(start: float, length: float, depth: float, count: int, spacing: float) -> Profile:
    """A series of ``count`` rectangular spalls (dips with vertical walls).

    Parameters
    ----------
    start : float
        Leading edge of the first spall [m].
    length, depth : float
        Size of each spall [m], both positive (depth is downward).
    count : int
        Number of spalls, at least 1.
    spacing : float
        Pitch [m] from one spall's leading edge to the next one's leading edge
        (not the gap between them); at least ``length``.  Equal to ``length``
        gives one continuous dip.
    """
    if int(count) != count or count < 1:
        raise ValueError(f"count must be a whole number of at least 1, got {count!r}")
    _check_positive(length=length, depth=depth, spacing=spacing)
    if spacing < length:
        raise ValueError(f"spacing {spacing!r} m is smaller than length {length!r} m: the spalls would overlap")
    count = int(count)
    if spacing == length:  # edge to edge: one long dip (avoids rounding slivers between the walls)
        dips = [dip(start, count * length, depth)]
    else:
        dips = [dip(start + k * spacing, length, depth) for k in range(count)]
    return superpose(*dips, name=f"{count} spalls {length:g} x {depth:g} m, pitch {spacing:g} m "
                                 f"from {start:g} m")


def _drop_collinear(x: np.ndarray, z: np.ndarray):
    """Remove interior vertices lying on the straight line through their neighbours."""
    if x.size < 3:
        return x, z
    x0, x1, x2 = x[:-2], x[1:-1], x[2:]
    z0, z1, z2 = z[:-2], z[1:-1], z[2:]
    span = x2 - x0
    inside = (x0 < x1) & (x1 < x2)
    t = np.divide(x1 - x0, span, out=np.zeros_like(span), where=span > 0)
    on_line = np.abs(z1 - (z0 + t * (z2 - z0))) <= Z_TOL
    keep = np.ones(x.size, dtype=bool)
    keep[1:-1] = ~(inside & on_line)
    return x[keep], z[keep]


def superpose(*profiles: Profile, name: str | None = None) -> Profile:
    """The sum of profiles' elevations, exact at vertical faces.

    At every breakpoint of the union of the profiles' vertices the left and
    right limits of the sum are taken; two vertices are emitted where they
    differ (a vertical face), one where they agree, and vertices on a straight
    line between their neighbours are dropped.  Each profile keeps its end
    elevations beyond its own extent, so a feature that is level at 0 before
    its start and after its end adds nothing outside it.

    Parameters
    ----------
    *profiles : Profile
        At least one profile.
    name : str, optional
        Name of the result (default: the names joined by ' + ').

    Returns
    -------
    Profile
        Measured if any input is measured.
    """
    if not profiles:
        raise ValueError("superpose needs at least one profile")
    name = name if name is not None else " + ".join(p.name for p in profiles)
    u = np.unique(np.concatenate([p.x for p in profiles]))
    left = np.zeros_like(u)
    right = np.zeros_like(u)
    for p in profiles:
        lp, rp = p.limits(u)
        left += lp
        right += rp
    jump = np.abs(right - left) > Z_TOL
    reps = 1 + jump.astype(np.intp)
    first = np.cumsum(reps) - reps
    x = np.repeat(u, reps)
    z = np.empty_like(x)
    z[first] = left
    z[first + jump] = np.where(jump, right, left)
    x, z = _drop_collinear(x, z)
    return Profile(x, z, name=name, measured=any(p.measured for p in profiles))


# --------------------------------------------------------------------------
# Runway
# --------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Runway:
    """A runway: one profile under each side of the aircraft.

    Parameters
    ----------
    left, right : Profile
        Profiles under the left (y > 0) and right (y <= 0) wheels; the same
        object when the runway is uniform across its width.
    name : str
        Short name (the runway file's stem).
    title : str
        The file's ``name:`` text, or ``name``.
    description : str
        The file's ``description:`` text.
    source : str
        The runway file's YAML text ('' when built in code).
    path : Path or None
        The runway file.
    csv_paths : tuple of Path
        Measured-profile CSV files the runway file refers to.
    """

    left: Profile
    right: Profile
    name: str = "runway"
    title: str = ""
    description: str = ""
    source: str = ""
    path: Path | None = None
    csv_paths: tuple = ()

    @classmethod
    def uniform(cls, profile: Profile, name: str | None = None, **kwargs) -> "Runway":
        """A runway with the same profile under both sides."""
        name = name or profile.name
        return cls(left=profile, right=profile, name=name, title=kwargs.pop("title", name), **kwargs)

    @property
    def is_uniform(self) -> bool:
        """True when both sides share one profile."""
        return self.left is self.right

    def profile_for(self, y: float) -> Profile:
        """The profile under a wheel at lateral position ``y`` [m] (positive to the left)."""
        return self.left if y > 0 else self.right

    @property
    def extent(self) -> tuple[float, float]:
        """(x_first, x_last) [m] covered by both sides' vertices."""
        return (min(self.left.extent[0], self.right.extent[0]),
                max(self.left.extent[1], self.right.extent[1]))

    def mirrored(self) -> "Runway":
        """The runway with both profiles reflected about the middle of the runway's extent."""
        a, b = self.extent

        def flip(p: Profile) -> Profile:
            return Profile((a + b) - p.x[::-1], p.z[::-1].copy(), name=f"{p.name} (mirrored)",
                           measured=p.measured)

        left = flip(self.left)
        right = left if self.is_uniform else flip(self.right)
        return Runway(left=left, right=right, name=self.name, title=self.title,
                      description=self.description, source=self.source, path=self.path,
                      csv_paths=self.csv_paths)


# --------------------------------------------------------------------------
# Loading
# --------------------------------------------------------------------------
_LENGTH_FORM = "a length such as '36 in', '0.9144 m' or a bare number in length_unit"


class _Context:
    """What a profile spec needs to know about its file."""

    def __init__(self, unit: str, factor: float):
        self.unit = unit
        self.factor = factor  # SI metres per length_unit
        self.csv_paths: list[Path] = []

    def show(self, metres: float) -> str:
        return f"{metres / self.factor:g} {self.unit}"


def _to_length(value, ctx: _Context, *, file, key, line) -> float:
    """:func:`to_si` for a length whose bare numbers are in ``length_unit``."""
    try:
        return to_si(value, "length", file=file, key=key, line=line, default_unit=ctx.unit)
    except InputError as exc:
        reason = exc.reason.replace("(a bare number is SI)", f"(a bare number is in length_unit, {ctx.unit})")
        raise InputError(reason, file=exc.file, key=exc.key, line=exc.line) from None


def _length(sec: Section, key, ctx: _Context, *, positive=False, nonzero=False, where=None):
    """A length value of a feature or extent, to metres."""
    sec.raw(key)
    value = _to_length(sec.data[key], ctx, file=sec.file, key=sec.keypath(key), line=sec.line(key))
    if positive and not value > 0:
        raise sec.error(key, f"must be greater than zero, got {sec.data[key]!r}; expected {_LENGTH_FORM}")
    if nonzero and value == 0:
        raise sec.error(key, f"must not be zero ({where}); expected {_LENGTH_FORM}")
    return value


def _vertex_error(problem, x, z, ctx, describe):
    """Reason text and index for a vertex problem; ``describe(i)`` names vertex i."""
    kind, i = problem
    if kind == "nonfinite":
        return i, f"{describe(i)} is not finite ({float(x[i])!r}, {float(z[i])!r}); expected finite numbers"
    if kind == "backwards":
        return i, (f"x goes backwards: {describe(i)} has x = {ctx.show(x[i])} after x = {ctx.show(x[i - 1])} "
                   f"at {describe(i - 1)}; x must not decrease (two vertices with the same x are a vertical face)")
    if kind == "triple":
        return i, (f"more than two vertices at x = {ctx.show(x[i])} ({describe(i - 2)} to {describe(i)}); "
                   "at most two vertices may share one x (a vertical face)")
    return None, "needs at least one [x, z] vertex"


def _parse_points(sec: Section, ctx: _Context, name: str) -> Profile:
    items = sec.list("points")
    key = sec.keypath("points")
    if len(items) == 0:
        raise sec.error("points", "is empty; expected a list of [x, z] pairs such as [[0, 0], [100, 0]]")
    x = np.empty(len(items))
    z = np.empty(len(items))
    for i, item in enumerate(items):
        line = item_line(items, i)
        if not isinstance(item, list) or len(item) != 2:
            raise InputError(f"expected an [x, z] pair such as [100, 0.0762] or ['328 ft', '3 in'], got {item!r}",
                             file=sec.file, key=f"{key}[{i}]", line=line)
        for j, (target, what) in enumerate(((x, "x"), (z, "z"))):
            value = item[j]
            if isinstance(value, (int, float)) and not isinstance(value, bool) and np.isfinite(value):
                target[i] = value * ctx.factor
            else:
                target[i] = _to_length(value, ctx, file=sec.file, key=f"{key}[{i}] {what}", line=line)
    problem = _vertex_problem(x, z)
    if problem is not None:
        i, reason = _vertex_error(problem, x, z, ctx, lambda k: f"points[{k}]")
        raise InputError(reason, file=sec.file, key=f"{key}[{i}]", line=item_line(items, i))
    return Profile(x, z, name=name)


def _parse_feature(feat: Section, ctx: _Context) -> Profile:
    kind = feat.string("type", choices=FEATURE_TYPES) if "type" in feat else None
    if kind is None:
        raise feat.error(None, f"missing key 'type'; expected one of {', '.join(FEATURE_TYPES)}")
    needed = _FEATURE_KEYS[kind]
    feat.check_keys(("type",) + needed)
    for key in needed:
        if key not in feat:
            kinds = "a whole number such as 6" if key == "count" else _LENGTH_FORM
            raise feat.error(None, f"missing key {key!r} ({kinds}); a {kind} takes {', '.join(needed)}")
    if kind == "step":
        at = _length(feat, "at", ctx)
        height = _length(feat, "height", ctx, nonzero=True, where="a step's height; negative steps down")
        return step(at, height)
    start = _length(feat, "start", ctx)
    length = _length(feat, "length", ctx, positive=True)
    if kind == "bump":
        return bump(start, length, _length(feat, "height", ctx, positive=True))
    if kind == "ramp":
        return ramp(start, length, _length(feat, "height", ctx, nonzero=True,
                                           where="a ramp's rise; negative goes down"))
    depth = _length(feat, "depth", ctx, positive=True)
    if kind in ("dip", "spall"):
        return dip(start, length, depth)
    count = feat.raw("count")
    if isinstance(count, bool) or not isinstance(count, (int, float)) or not np.isfinite(count) \
            or int(count) != count or count < 1 or count > MAX_SPALLS:
        raise feat.error("count", f"got {count!r}; expected a whole number of spalls, at least 1 and at most "
                                  f"{MAX_SPALLS:,} (a longer series is a measured profile: give it as a csv)")
    spacing = _length(feat, "spacing", ctx, positive=True)
    if spacing < length:
        raise feat.error("spacing", f"spacing {ctx.show(spacing)} is smaller than length {ctx.show(length)}, "
                                    "so the spalls would overlap; spacing is the pitch from one spall's "
                                    "leading edge to the next and must be at least the length")
    return spalls(start, length, depth, int(count), spacing)


def _read_csv(sec: Section, ctx: _Context, name: str) -> Profile:
    path = sec.path_value("csv")
    key = sec.keypath("csv")
    here = f"(the csv given by {key!r} in {sec.file}:{sec.line('csv')})"
    if path.is_dir():
        raise sec.error("csv", f"{str(path)!r} is a folder; expected a path to a two-column x, z file, relative "
                               "to the runway file's folder")
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise sec.error("csv", f"csv file {str(path)!r} not found; expected a path to a two-column x, z file, "
                               "relative to the runway file's folder") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise sec.error("csv", f"cannot read csv file {str(path)!r}: {exc}") from None
    ctx.csv_paths.append(path)

    def fail(reason, line=None):
        return InputError(f"{reason} {here}", file=str(path), line=line)

    lines = text.splitlines()
    rows = [i for i, ln in enumerate(lines) if ln.strip() and not ln.lstrip().startswith("#")]
    if not rows:
        raise fail("has no data rows; expected two columns x, z (comma or whitespace separated)")
    delimiter = "," if "," in lines[rows[0]] else None
    fields = [lines[i].split(delimiter) for i in rows]
    first = fields[0]
    try:
        [float(t) for t in first]
        header = False
    except ValueError:
        header = True
    if header:
        rows, fields = rows[1:], fields[1:]
    counts = np.fromiter(map(len, fields), dtype=np.intp, count=len(fields))
    bad = np.flatnonzero(counts != 2)
    if bad.size:
        k = int(bad[0])
        other = next((c for c in ";|" if c in lines[rows[k]]), None) if delimiter is None else None
        hint = f" ({other!r} is not a separator)" if other else ""
        raise fail(f"row has {counts[k]} column{'s' if counts[k] != 1 else ''}, expected 2 (x, z) separated by "
                   f"{'commas' if delimiter else 'whitespace'}{hint}", line=rows[k] + 1)
    if len(rows) < 2:
        raise fail(f"has {len(rows)} data row{'s' if len(rows) != 1 else ''}; a profile needs at least 2 rows "
                   "of x, z (comma or whitespace separated, an optional header row)")
    flat = [t for f in fields for t in f]
    try:
        values = np.array(list(map(float, flat)), dtype=np.float64).reshape(-1, 2)
    except ValueError:
        for k, f in enumerate(fields):
            for t in f:
                try:
                    float(t)
                except ValueError:
                    raise fail(f"cannot read {t.strip()!r} as a number; expected two numbers x, z "
                               f"in {ctx.unit}", line=rows[k] + 1) from None
        raise  # pragma: no cover - unreachable
    x = values[:, 0] * ctx.factor
    z = values[:, 1] * ctx.factor
    problem = _vertex_problem(x, z)
    if problem is not None:
        i, reason = _vertex_error(problem, x, z, ctx, lambda k: f"line {rows[k] + 1}")
        raise fail(reason, line=rows[i] + 1)
    return Profile(x, z, name=name, measured=True)


def _parse_extent(sec: Section, ctx: _Context):
    """``(x_first, x_last, section)`` from ``sec``'s ``extent`` key."""
    items = sec.list("extent")
    if len(items) != 2:
        raise sec.error("extent", f"expected [x_first, x_last] such as [0, 500] or ['0 ft', '1640 ft'], got {items!r}")
    a, b = (_to_length(v, ctx, file=sec.file, key=f"{sec.keypath('extent')}[{i}]", line=item_line(items, i))
            for i, v in enumerate(items))
    if not a < b:
        raise sec.error("extent", f"x_first {ctx.show(a)} must be less than x_last {ctx.show(b)}; "
                                  "expected [x_first, x_last] such as [0, 500]")
    return a, b, sec


def _parse_profile(sec: Section, ctx: _Context, name: str, extent=None) -> Profile:
    """A profile spec (points, features, csv, extent) of one side or of the whole runway.

    ``extent`` is an inherited ``(x_first, x_last, section)``; an ``extent`` key in
    ``sec`` overrides it.
    """
    parts = []
    if "points" in sec:
        parts.append(_parse_points(sec, ctx, name))
    if "features" in sec:
        for feat in sec.sections("features"):
            parts.append(_parse_feature(feat, ctx))
    if "csv" in sec:
        parts.append(_read_csv(sec, ctx, name))
    if not parts:
        where = f"{sec.path!r}" if sec.path else "the runway"
        raise sec.error(None, f"empty profile: {where} needs at least one of 'points' (a list of [x, z]), "
                              "'features' (a list of bump, dip, spall, step, ramp, spalls) or 'csv' (a file)")
    profile = parts[0] if len(parts) == 1 else superpose(*parts)
    profile = profile.renamed(name)
    if "extent" in sec:
        extent = _parse_extent(sec, ctx)
    if extent is not None:
        a, b, owner = extent
        x0, x1 = profile.extent
        if not (a <= x0 and b >= x1):
            raise owner.error("extent", f"extent [{ctx.show(a)}, {ctx.show(b)}] does not contain the "
                                        f"{sec.path + ' ' if sec.path else ''}profile, which spans "
                                        f"[{ctx.show(x0)}, {ctx.show(x1)}]; extent may only add level ground "
                                        "at the ends")
        profile = profile.extended(a, b)
    return profile


def load_runway(path) -> Runway:
    """Read a runway file (YAML; format in ``docs/runway-format.md``).

    Parameters
    ----------
    path : str or Path
        The runway file.

    Returns
    -------
    Runway
        Profiles in SI metres; ``name`` is the file stem.

    Raises
    ------
    InputError
        Any problem with the file or a CSV it names: the message gives the
        file, key, line, reason and accepted form.
    """
    path = Path(path)
    sec = load_yaml(path, "runway file")
    sided = "left" in sec or "right" in sec
    if sided:
        for key in ("points", "features", "csv"):
            if key in sec:
                raise sec.error(key, f"top-level {key!r} is not allowed when 'left' and 'right' are given; "
                                     "put it inside both 'left' and 'right'")
        sec.check_keys(_TOP_KEYS + ("extent", "left", "right"))
        for key in ("left", "right"):
            if key not in sec:
                raise sec.error(None, f"missing key {key!r}: a runway with sides needs both 'left' and 'right', "
                                      "each a profile (points, features or csv)")
    else:
        sec.check_keys(_TOP_KEYS + _PROFILE_KEYS)

    unit = sec.string("length_unit", "m")
    try:
        factor = to_si(f"1 {unit}", "length")
    except InputError as exc:
        raise sec.error("length_unit", f"{unit!r} is not a length unit ({exc.reason})") from None
    title = sec.string("name", None)
    description = sec.string("description", "")
    if description is None:
        description = ""
    ctx = _Context(unit, factor)
    stem = path.stem

    if sided:
        extent = _parse_extent(sec, ctx) if "extent" in sec else None
        profiles = {}
        for side in ("left", "right"):
            sub = sec.section(side)
            sub.check_keys(_PROFILE_KEYS)
            profiles[side] = _parse_profile(sub, ctx, f"{stem} {side}", extent)
        left, right = profiles["left"], profiles["right"]
    else:
        left = right = _parse_profile(sec, ctx, stem)

    return Runway(left=left, right=right, name=stem, title=title or stem, description=description.strip(),
                  source=path.read_text(encoding="utf-8"), path=path, csv_paths=tuple(ctx.csv_paths))
