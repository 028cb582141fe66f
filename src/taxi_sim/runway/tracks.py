"""The runway: one or more wheel tracks (longitudinal profiles at lateral offsets).

A :class:`Runway` holds :class:`Track` objects, each a :class:`Profile` at a
lateral position ``y`` [m] (positive to the left, as the aircraft's wheel
``y``).  A wheel reads the **nearest** track: :meth:`Runway.profile_for` takes
the track whose ``y`` is closest to the wheel's; a wheel exactly half-way
between two tracks reads the one further right (smaller ``y``).  A uniform
runway is one track; the ``left`` / ``right`` form of a runway file is two
tracks at the nominal ``y = +1 m`` and ``y = -1 m``, so the boundary is
``y = 0``: wheels with ``y > 0`` read ``left``, the others ``right``.

:meth:`Runway.profile_for` is the interface the model packs: one profile per
wheel, the same object for wheels on the same track.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .profile import Profile

#: Nominal lateral positions [m] of the ``left`` and ``right`` tracks (the boundary between them is y = 0).
SIDE_Y = {"left": 1.0, "right": -1.0}


@dataclass(frozen=True)
class Track:
    """One longitudinal profile at a lateral position.

    Parameters
    ----------
    name : str
        Track name (the key in the runway file: ``nose``, ``left-main``, ``left``, ...).
    y : float
        Lateral position [m], positive to the left.
    profile : Profile
    """

    name: str
    y: float
    profile: Profile


@dataclass(frozen=True, eq=False)
class Runway:
    """A runway: its tracks, file provenance and load-time warnings.

    Parameters
    ----------
    tracks : tuple of Track
        At least one; any order (kept sorted by ``y`` inside), distinct ``y`` and names.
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
        Measured-profile files (CSV, ERD) the runway file refers to.
    warnings : tuple of str
        Load-time warnings (e.g. a profile that looks high-pass filtered).
    """

    tracks: tuple
    name: str = "runway"
    title: str = ""
    description: str = ""
    source: str = ""
    path: Path | None = None
    csv_paths: tuple = ()
    warnings: tuple = ()
    _y: np.ndarray = field(init=False, repr=False)
    _bounds: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        tracks = tuple(sorted(self.tracks, key=lambda t: t.y))
        if not tracks:
            raise ValueError("a runway needs at least one track")
        y = np.array([t.y for t in tracks], dtype=np.float64)
        if not np.all(np.isfinite(y)):
            raise ValueError("track positions y must be finite")
        if np.any(np.diff(y) == 0):
            raise ValueError("two tracks share one lateral position y")
        names = [t.name for t in tracks]
        if len(set(names)) != len(names):
            raise ValueError("two tracks share one name")
        object.__setattr__(self, "tracks", tracks)
        object.__setattr__(self, "_y", y)
        object.__setattr__(self, "_bounds", 0.5 * (y[1:] + y[:-1]))

    # -- construction ----------------------------------------------------
    @classmethod
    def uniform(cls, profile: Profile, name: str | None = None, **kwargs) -> "Runway":
        """A runway with one profile under every wheel."""
        name = name or profile.name
        kwargs.setdefault("title", name)
        return cls(tracks=(Track("all", 0.0, profile),), name=name, **kwargs)

    @classmethod
    def sided(cls, left: Profile, right: Profile, **kwargs) -> "Runway":
        """A runway whose left (y > 0) and right (y <= 0) wheels read different profiles."""
        if left is right:
            return cls.uniform(left, **kwargs)
        return cls(tracks=(Track("left", SIDE_Y["left"], left), Track("right", SIDE_Y["right"], right)),
                   **kwargs)

    # -- lookup ------------------------------------------------------------
    def profile_for(self, y: float) -> Profile:
        """The profile under a wheel at lateral position ``y`` [m]: the nearest track's.

        Half-way between two tracks the one with the smaller ``y`` (further
        right) is taken.
        """
        return self.tracks[int(np.searchsorted(self._bounds, float(y), side="left"))].profile

    def track(self, name: str) -> Track:
        """The track called ``name``."""
        for t in self.tracks:
            if t.name == name:
                return t
        raise KeyError(name)

    @property
    def profiles(self) -> tuple:
        """The tracks' profiles, from right to left (each object once)."""
        seen, out = set(), []
        for t in self.tracks:
            if id(t.profile) not in seen:
                seen.add(id(t.profile))
                out.append(t.profile)
        return tuple(out)

    @property
    def is_uniform(self) -> bool:
        """True when every wheel reads one profile."""
        return len(self.profiles) == 1

    @property
    def left(self) -> Profile:
        """The leftmost track's profile (the ``left`` side of a two-sided runway)."""
        return self.tracks[-1].profile

    @property
    def right(self) -> Profile:
        """The rightmost track's profile (the ``right`` side of a two-sided runway)."""
        return self.tracks[0].profile

    @property
    def extent(self) -> tuple[float, float]:
        """(x_first, x_last) [m] covered by the vertices of all tracks (a plotting hint)."""
        return (min(p.extent[0] for p in self.profiles), max(p.extent[1] for p in self.profiles))

    def obstacles(self) -> list[tuple[float, float]]:
        """Obstacle spans of every track, merged and sorted (see :meth:`Profile.obstacles`)."""
        spans = sorted(s for p in self.profiles for s in p.obstacles())
        merged: list[list[float]] = []
        for a, b in spans:
            if merged and a <= merged[-1][1]:
                merged[-1][1] = max(merged[-1][1], b)
            else:
                merged.append([a, b])
        return [(a, b) for a, b in merged]

    def mirrored(self) -> "Runway":
        """The runway with every track reflected about the middle of the runway's extent."""
        a, b = self.extent
        flipped: dict[int, Profile] = {}

        def flip(p: Profile) -> Profile:
            if id(p) not in flipped:
                flipped[id(p)] = Profile((a + b) - p.x[::-1], p.z[::-1].copy(), name=f"{p.name} (mirrored)",
                                         measured=p.measured)
            return flipped[id(p)]

        return Runway(tracks=tuple(Track(t.name, t.y, flip(t.profile)) for t in self.tracks), name=self.name,
                      title=self.title, description=self.description, source=self.source, path=self.path,
                      csv_paths=self.csv_paths, warnings=self.warnings)
