"""Feature builders: profiles of the standard obstacles, level at ``z = 0`` before they start.

Rectangular bumps and dips (spalls), steps, ramps and spall series (the paper's
validation shapes); single and double 1-cosine bumps (the shapes of dynamic
taxi loads, CS / AC 25.491); random roughness from a displacement PSD (ISO
8608 classes A-H).  :func:`superpose` adds profiles exactly, vertical faces
included.  Shapes and keys are documented in ``docs/runway-format.md``.
"""

from __future__ import annotations

import numpy as np

from .profile import Z_TOL, Profile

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


#: Segments per wavelength of a 1-cosine bump: the linear interpolation error is at most
#: pi^2 / (4 N^2) of the height (6e-4 for N = 64).
COSINE_SEGMENTS = 64


def one_cosine(start: float, wavelength: float, height: float, segments: int = COSINE_SEGMENTS) -> Profile:
    """A 1-cosine bump: ``z = height / 2 (1 - cos(2 pi (x - start) / wavelength))`` over one wavelength.

    Parameters
    ----------
    start : float
        Where the bump begins [m].
    wavelength : float
        Its length [m], > 0.
    height : float
        Peak height [m], not 0 (negative: a 1-cosine dip).
    segments : int
        Straight segments approximating the cosine.
    """
    _check_finite(start=start, height=height)
    _check_positive(wavelength=wavelength)
    if height == 0:
        raise ValueError("1-cosine height must not be zero")
    s = np.linspace(0.0, 1.0, int(segments) + 1)
    z = 0.5 * height * (1.0 - np.cos(2.0 * np.pi * s))
    z[0] = z[-1] = 0.0
    return Profile(start + wavelength * s, z, name=f"1-cosine {wavelength:g} x {height:g} m at {start:g} m")


def double_one_cosine(start: float, wavelength: float, height: float, spacing: float,
                      segments: int = COSINE_SEGMENTS) -> Profile:
    """Two equal 1-cosine bumps, the second starting ``spacing`` [m] after the first.

    ``spacing`` is the pitch (start to start, as for :func:`spalls`), at least
    ``wavelength`` (equal: the bumps touch).
    """
    _check_positive(spacing=spacing)
    if spacing < wavelength:
        raise ValueError(f"spacing {spacing!r} m is smaller than wavelength {wavelength!r} m: the bumps would overlap")
    return superpose(one_cosine(start, wavelength, height, segments),
                     one_cosine(start + spacing, wavelength, height, segments),
                     name=f"double 1-cosine {wavelength:g} x {height:g} m, pitch {spacing:g} m from {start:g} m")


#: ISO 8608:2016 road classes: geometric mean of the displacement PSD Gd(n0) [m^3] at n0.
ISO8608_GD0 = {"A": 16e-6, "B": 64e-6, "C": 256e-6, "D": 1024e-6, "E": 4096e-6, "F": 16384e-6,
               "G": 65536e-6, "H": 262144e-6}
#: Reference spatial frequency of ISO 8608 [cycles/m].
ISO8608_N0 = 0.1
#: Spatial-frequency band of ISO 8608's classification [cycles/m].
ISO8608_BAND = (0.011, 2.83)


def psd_gd(n, gd0: float, waviness: float = 2.0, n0: float = ISO8608_N0):
    """Displacement PSD ``Gd(n) = Gd(n0) (n / n0)^-w`` [m^3] (ISO 8608, one-sided)."""
    return gd0 * (np.asarray(n, dtype=np.float64) / n0) ** (-waviness)


def random_roughness(start: float, length: float, gd0: float, *, waviness: float = 2.0,
                     band: tuple = ISO8608_BAND, spacing: float = 0.05, seed: int = 0,
                     taper: float | None = None) -> Profile:
    """Random roughness whose one-sided displacement PSD is ``Gd(n) = gd0 (n / 0.1)^-waviness`` in ``band``.

    Harmonic superposition on the frequency grid ``n_k = k / length``: each
    harmonic inside ``band`` has amplitude ``sqrt(2 Gd(n_k) / length)`` and a
    phase uniform in [0, 2 pi) drawn from ``numpy.random.default_rng(seed)``
    (so a seed always gives the same profile), summed by an inverse FFT onto
    ``spacing``.  The ends are blended to ``z = 0`` with raised-cosine tapers
    of ``taper`` [m] (default ``min(10 m, length / 10)``) so the feature is
    level at 0 outside ``[start, start + length]`` (``taper=0``: no blend, the
    ends keep their random elevations).

    Parameters
    ----------
    start, length : float
        Where the rough stretch begins and how long it is [m].
    gd0 : float
        Gd(n0) [m^3] at n0 = 0.1 cycles/m (:data:`ISO8608_GD0` holds the classes).
    waviness : float
        Exponent w (ISO 8608: 2).
    band : (float, float)
        Lowest and highest spatial frequency [cycles/m]; the highest at most the
        Nyquist frequency ``1 / (2 spacing)``.
    spacing : float
        Vertex spacing [m].
    seed : int
        Seed of the phases.
    taper : float, optional
        Length of each end taper [m].
    """
    _check_finite(start=start)
    _check_positive(length=length, gd0=gd0, spacing=spacing)
    n_lo, n_hi = float(band[0]), float(band[1])
    if not (0 < n_lo < n_hi):
        raise ValueError(f"band must be two frequencies 0 < low < high, got {band!r}")
    if n_hi > 0.5 / spacing * (1 + 1e-12):
        raise ValueError(f"band's high end {n_hi:g} cycles/m is above the Nyquist frequency "
                         f"{0.5 / spacing:g} cycles/m of spacing {spacing:g} m")
    count = int(round(length / spacing))
    if count < 4:
        raise ValueError(f"length {length:g} m holds fewer than 4 spacings of {spacing:g} m")
    span = count * spacing
    k = np.arange(count // 2 + 1)
    n = k / span
    inside = (n >= n_lo) & (n <= n_hi) & (k > 0)
    amplitude = np.zeros(k.size)
    amplitude[inside] = np.sqrt(2.0 * psd_gd(n[inside], gd0, waviness) / span)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, k.size)
    # irfft of c_k gives (1/count) sum c_k e^{i 2 pi k j / count} (+ conjugates): c_k = count a_k / 2 e^{i phi}
    spectrum = 0.5 * count * amplitude * np.exp(1j * phase)
    z = np.fft.irfft(spectrum, n=count)
    z = np.append(z, z[0])  # periodic: the last vertex closes the period
    s = np.arange(count + 1) * spacing
    t = min(10.0, span / 10.0) if taper is None else float(taper)
    if t > 0:
        w = np.ones_like(s)
        head, tail = s < t, s > span - t
        w[head] = 0.5 * (1.0 - np.cos(np.pi * s[head] / t))
        w[tail] = 0.5 * (1.0 - np.cos(np.pi * (span - s[tail]) / t))
        z = z * w
        z[0] = z[-1] = 0.0
    return Profile(start + s, z, name=f"random roughness Gd(n0) = {gd0:g} m^3, w = {waviness:g}, "
                                      f"seed {seed}, from {start:g} m")
