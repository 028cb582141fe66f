"""Per-profile preparations of the pneumatic kernel (once per profile, linear in its length).

:func:`window_crests` (the highest vertex a window can hold: the crest cut of
:func:`taxi_sim.kernels.tire.pneumatic_one`), :func:`window_troughs` (the lowest: the certified
interior zone), :func:`profile_tables` (the troughs and the interior moment tables of
:mod:`taxi_sim.kernels.tiremoments`) and :func:`douglas_peucker` (the vertices a profile keeps,
``taxi_sim.dynamics.model.simplified``).
"""

from __future__ import annotations

import numpy as np
from . import njit
from .tiremoments import BLOCK, DENSE_WINDOW, N_COLUMNS, fill_moment_tables


@njit(cache=True)
def window_crests(px, pz, span):
    """Per element j, the highest vertex an axle window starting there can hold (prepared once per profile).

    ``crest[j] = max(pz[j..k])`` with k the first vertex beyond ``px[j + 1] + span``
    (the last vertex if none): a window of width at most ``span`` (2 R0 of
    the largest tire on the profile) whose first element is j
    (:func:`window_start`) has all its vertices in j..k.  One pass with a
    monotone queue, so the cost is linear in the profile's length.
    """
    n = px.shape[0]
    crest = np.empty(n)
    queue = np.empty(n, dtype=np.int64)  # vertices of falling elevation, the window's maximum first
    head = 0
    tail = 0
    k = 0  # next vertex to enter
    for j in range(n):
        reach = px[min(j + 1, n - 1)] + span
        while k < n and not (k > 0 and px[k - 1] > reach):  # up to and with the first vertex beyond
            while tail > head and pz[queue[tail - 1]] <= pz[k]:
                tail -= 1
            queue[tail] = k
            tail += 1
            k += 1
        while queue[head] < j:
            head += 1
        crest[j] = pz[queue[head]]
    return crest


@njit(cache=True)
def window_troughs(px, pz, span):
    """Per element j, the lowest vertex an axle window starting there can hold (:func:`window_crests` mirrored)."""
    return -window_crests(px, -pz, span)


@njit(cache=True)
def profile_tables(px, pz, span):
    """The troughs (:func:`window_troughs`) and the interior moment tables of a profile, for windows up to ``span``.

    Prepared once per profile (beside :func:`window_crests`); the tables' blocks are at most
    ``BLOCK`` of the span (R0 of the largest tire) long (:func:`~taxi_sim.kernels.tiremoments.moment_tables`).
    """
    trough = np.empty(px.shape[0])
    tables = np.empty((px.shape[0], N_COLUMNS))
    fill_profile_tables(px, pz, span, trough, tables)
    return trough, tables


@njit(cache=True)
def fill_profile_tables(px, pz, span, trough, tables):
    """:func:`profile_tables` written into ``trough`` (n,) and ``tables`` (n, N_COLUMNS) (no copies).

    A window holding fewer than ``DENSE_WINDOW`` vertices gets a trough of -inf: its interior run
    would be too short to pay for the moments, and the kernel then skips the search for it (one
    comparison; every element explicitly).
    """
    trough[:] = window_troughs(px, pz, span)
    n = px.shape[0]
    k = 0
    for j in range(n):  # k: the first vertex beyond the window of element j (as window_crests)
        reach = px[min(j + 1, n - 1)] + span
        while k < n and not (k > 0 and px[k - 1] > reach):
            k += 1
        if k - j < DENSE_WINDOW:
            trough[j] = -np.inf
    fill_moment_tables(px, pz, BLOCK * span, tables)


@njit(cache=True)
def douglas_peucker(x, z, tol, keep):
    """Mark in ``keep`` the vertices a Douglas-Peucker simplification within ``tol`` keeps (vertical faces kept)."""
    n = x.shape[0]
    keep[0] = True
    keep[n - 1] = True
    for i in range(n - 1):  # both vertices of a vertical face stay
        if x[i + 1] == x[i]:
            keep[i] = True
            keep[i + 1] = True
    stack = np.empty((n, 2), dtype=np.int64)
    top = 0
    start = 0
    for i in range(1, n):  # stretches between kept vertices
        if keep[i]:
            if i - start > 1:
                stack[top, 0] = start
                stack[top, 1] = i
                top += 1
            start = i
    while top > 0:
        top -= 1
        a = stack[top, 0]
        b = stack[top, 1]
        slope = (z[b] - z[a]) / (x[b] - x[a])
        worst = -1.0
        k = -1
        for i in range(a + 1, b):
            d = abs(z[i] - (z[a] + slope * (x[i] - x[a])))
            if d > worst:
                worst = d
                k = i
        if worst > tol:
            keep[k] = True
            if k - a > 1:
                stack[top, 0] = a
                stack[top, 1] = k
                top += 1
            if b - k > 1:
                stack[top, 0] = k
                stack[top, 1] = b
                top += 1
