"""The piecewise-linear surface profile: geometry, evaluation and the tire-window lookup.

A profile is a list of vertices ``(x, z)`` in metres with ``x`` non-decreasing
(``x`` forward along the runway, ``z`` up).  Two consecutive vertices with the
same ``x`` form a vertical face (a step, the wall of a spall); at most two
vertices may share one ``x``.  Outside the listed vertices the ground is level
at the nearest end vertex's elevation (the paper: "the elevation for x outside
of the series defined by the nearest z_i"), for every ``x``: a profile of two
vertices (the paper's step) is a complete runway.  At a vertical face the
elevation is taken from the side after the face (right-continuous).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Distance [m] by which :attr:`Profile.padded_x` extends a profile at each end.
PAD_LENGTH = 1.0e4

#: Two z values closer than this [m] are the same level (superposition, obstacles).
Z_TOL = 1.0e-12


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
        return f"vertex {i} is not finite: ({float(x[i])!r}, {float(z[i])!r})"
    if kind == "backwards":
        return f"x goes backwards at vertex {i}: {float(x[i])!r} m after {float(x[i - 1])!r} m"
    return f"more than two vertices at x = {float(x[i])!r} m (vertices {i - 2} to {i})"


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
        True for a measured (CSV, ERD) profile: :meth:`obstacles` then returns one
        span over the whole measured stretch.

    Attributes
    ----------
    padded_x, padded_z : numpy.ndarray
        ``x`` and ``z`` with one level vertex prepended at ``x[0] - 1e4`` m and
        one appended at ``x[-1] + 1e4`` m, contiguous float64, read-only.
        Search them with ``numpy.searchsorted`` on a window (see
        :meth:`window`).  The two pad elements are level, so a window beyond
        them (an axle more than 10 km past an end) still gets the end pad
        element, whose line is the level ground there: no position is outside
        the profile.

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
