"""Runway surface profiles: the profile, feature builders, tracks, file loading and importers.

Modules: :mod:`.profile` (:class:`Profile`: piecewise-linear elevation, level
ground beyond the end vertices, the tire-window lookup), :mod:`.features`
(bump, dip, step, ramp, spalls, 1-cosine, ISO 8608 random roughness,
superposition), :mod:`.tracks` (:class:`Runway`, :class:`Track`: wheel tracks
at lateral offsets, :meth:`Runway.profile_for`), :mod:`.loader` (the runway
YAML file and its schema), :mod:`.specs` (feature keys), :mod:`.importers`
(CSV, ERD, the high-pass check).  Format: ``docs/runway-format.md``.
"""

from .features import (COSINE_SEGMENTS, ISO8608_BAND, ISO8608_GD0, ISO8608_N0, bump, dip, double_one_cosine,
                       from_points, one_cosine, psd_gd, ramp, random_roughness, spalls, step, superpose)
from .loader import PROFILE_SCHEMA, RUNWAY_SCHEMA, TRACK_SCHEMA, ProfileWarning, load_runway
from .profile import PAD_LENGTH, Z_TOL, Profile
from .specs import FEATURE_SCHEMAS, FEATURE_TYPES, MAX_SPALLS
from .tracks import SIDE_Y, Runway, Track

__all__ = ["COSINE_SEGMENTS", "FEATURE_SCHEMAS", "FEATURE_TYPES", "ISO8608_BAND", "ISO8608_GD0", "ISO8608_N0",
           "MAX_SPALLS", "PAD_LENGTH", "PROFILE_SCHEMA", "RUNWAY_SCHEMA", "SIDE_Y", "TRACK_SCHEMA", "Z_TOL",
           "Profile", "ProfileWarning", "Runway", "Track", "bump", "dip", "double_one_cosine", "from_points",
           "load_runway", "one_cosine", "psd_gd", "ramp", "random_roughness", "spalls", "step", "superpose"]
