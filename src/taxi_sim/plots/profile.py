"""The figure of ``taxi-sim profile``: each track's elevation, its IRI per segment, the straightedge gap."""

from __future__ import annotations

import numpy as np

from ..roughness import STRAIGHTEDGE_LIMIT
from .style import figure, save


def plot_profile(runway, reports: dict, out_path, units: str = "us") -> None:
    """Draw every track of ``runway`` with the figures of ``reports`` (track name -> profile_report dict).

    One pair of axes per track: elevation against station (straightedge
    location marked), and below it the IRI of each segment as steps.
    """
    z_unit, z_scale = ("in", 1 / 0.0254) if units == "us" else ("mm", 1e3)
    tracks = [t for t in runway.tracks if t.name in reports]
    fig, axes = figure(2 * len(tracks), 1, height=1.9, width=8.0, sharex=True)
    for k, t in enumerate(tracks):
        rep = reports[t.name]
        ax, bx = axes[2 * k, 0], axes[2 * k + 1, 0]
        p = t.profile
        segs = rep["segments"]
        a = min([p.x[0]] + [s["start_m"] for s in segs])
        b = max([p.x[-1]] + [s["end_m"] for s in segs])
        x = np.concatenate(([a], p.x, [b]))
        z = np.concatenate(([p.z[0]], p.z, [p.z[-1]]))
        ax.plot(x, z * z_scale, color="#1f4e9c", linewidth=0.8)
        se = rep["straightedge"]
        flag = se["max_deviation_m"] > STRAIGHTEDGE_LIMIT
        ax.axvline(se["at_m"], color="#c0392b" if flag else "0.5", linestyle="--", linewidth=0.8)
        ax.set_ylabel(f"z [{z_unit}]")
        ax.set_title(f"{t.name} (y = {t.y:+g} m): IRI {rep['iri_m_per_km']:.2f} m/km; "
                     f"{se['length_m']:g}-m straightedge {se['max_deviation_m'] * 1e3:.1f} mm at "
                     f"{se['at_m']:.1f} m", fontsize=9.5, loc="left")
        if segs:
            edges = [s["start_m"] for s in segs] + [segs[-1]["end_m"]]
            values = [s["iri_m_per_km"] for s in segs]
            bx.stairs(values, edges, color="#2e8b57", fill=True, alpha=0.5)
        bx.set_ylabel("IRI [m/km]")
    axes[-1, 0].set_xlabel("runway station x [m]")
    fig.suptitle(runway.title or runway.name, fontsize=11)
    save(fig, out_path)
