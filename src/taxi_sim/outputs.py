"""What a run records: topics, fields, and the batch of values at sample times."""

from __future__ import annotations

import numpy as np

from .aircraft import G0

#: Fields of the per-strut and per-wheel topics: name -> JSON type.
STRUT_FIELDS = {
    "stroke_m": "number", "stroke_rate_mps": "number", "force_N": "number", "air_force_N": "number",
    "hydraulic_force_N": "number", "friction_force_N": "number", "stop_force_N": "number",
    "air_pressure_Pa": "number", "axle_z_m": "number", "vertical_load_N": "number", "drag_load_N": "number",
    "bottomed": "boolean", "topped_out": "boolean",
}
WHEEL_FIELDS = {
    "x_m": "number", "axle_z_m": "number", "vertical_load_N": "number", "drag_load_N": "number",
    "tire_pressure_Pa": "number", "deflection_m": "number", "footprint_area_m2": "number",
    "drag_area_m2": "number", "lost_volume_fraction": "number", "bottoming_vertical_N": "number",
    "bottoming_drag_N": "number", "in_contact": "boolean",
}

DESCRIPTIONS = {
    "heave_m": "CG vertical displacement from trim, up positive",
    "pitch_rad": "pitch from trim, nose up positive",
    "roll_rad": "roll from trim, left wing up positive",
    "stroke_m": "strut stroke, compression positive (0 = fully extended)",
    "force_N": "strut force on the airframe, up positive",
    "vertical_load_N": "tire vertical load, up positive",
    "drag_load_N": "tire drag load, rearward positive",
    "tire_pressure_Pa": "tire gas pressure, gauge (Eq. 12); null for the spring model",
    "deflection_m": "tire deflection: outside radius minus least axle-to-surface distance",
    "in_contact": "tire touches the runway",
}


def topic_fields(model) -> dict:
    """Topic name -> {field: JSON type} for a model."""
    air = {"heave_m": "number", "pitch_rad": "number", "roll_rad": "number", "heave_rate_mps": "number",
           "pitch_rate_radps": "number", "roll_rate_radps": "number", "cg_height_m": "number",
           "nose_gear_x_m": "number"}
    for m in model.mode_names:
        air[f"q_{_ident(m)}"] = "number"
        air[f"q_{_ident(m)}_rate"] = "number"
    topics = {"/airframe": air,
              "/stations": {f"{_ident(s)}_accel_g": "number" for s in model.station_names}}
    for s in model.strut_names:
        topics[f"/strut/{s}"] = dict(STRUT_FIELDS)
    for w in model.wheel_names:
        topics[f"/wheel/{w}"] = dict(WHEEL_FIELDS)
    return topics


def _ident(name: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in name)


def batch(model, trim_position, t, Y):
    """Outputs at sample times.

    Parameters
    ----------
    model : AircraftModel
    trim_position : ndarray (n,)
    t : ndarray (B,)
    Y : ndarray (B, 2n)

    Returns
    -------
    dict
        Topic -> field -> ndarray (B,).
    """
    acc, p = model.evaluate(t, Y[:, :model.n], Y[:, model.n:], details=True, count=False)
    model.counters.output_evaluations += len(t)
    return assemble(model, trim_position, t, Y, p)


def assemble(model, trim_position, t, Y, p):
    """Outputs by topic and field from the parts of an evaluation (see :meth:`AircraftModel.evaluate`)."""
    n, na = model.n, model.n_air
    pos, vel = Y[:, :n], Y[:, n:]
    rel = pos - trim_position
    out = {}
    air = {"heave_m": rel[:, 0], "pitch_rad": rel[:, 1], "roll_rad": rel[:, 2], "heave_rate_mps": vel[:, 0],
           "pitch_rate_radps": vel[:, 1], "roll_rate_radps": vel[:, 2], "cg_height_m": pos[:, 0],
           "nose_gear_x_m": model.nose_x(t)}
    for k, m in enumerate(model.mode_names):
        air[f"q_{_ident(m)}"] = pos[:, 3 + k]
        air[f"q_{_ident(m)}_rate"] = vel[:, 3 + k]
    out["/airframe"] = air
    st = p["station_accel"] / G0
    out["/stations"] = {f"{_ident(s)}_accel_g": st[:, i] for i, s in enumerate(model.station_names)}
    stroke = p["stroke"]
    zu = pos[:, na:]
    fv, fu = p["tire_vertical"], p["tire_drag"]
    fv_strut = fv @ model.wheel_to_strut
    fu_strut = fu @ model.wheel_to_strut
    for i, s in enumerate(model.strut_names):
        out[f"/strut/{s}"] = {
            "stroke_m": stroke[:, i], "stroke_rate_mps": p["stroke_rate"][:, i], "force_N": p["strut_force"][:, i],
            "air_force_N": p["air_force"][:, i], "hydraulic_force_N": p["hydraulic_force"][:, i],
            "friction_force_N": np.broadcast_to(p["friction_force"], stroke.shape)[:, i],
            "stop_force_N": p["stop_force"][:, i],
            "air_pressure_Pa": p["air_force"][:, i] / model.strut.piston_area[i], "axle_z_m": zu[:, i],
            "vertical_load_N": fv_strut[:, i], "drag_load_N": fu_strut[:, i],
            "bottomed": stroke[:, i] > model.strut.stroke[i], "topped_out": stroke[:, i] < 0.0,
        }
    B, W = len(t), model.n_wheels
    tl = p["tire"]

    def col(a):
        return np.asarray(a).reshape(B, W)

    fields = {"vertical_load_N": fv, "drag_load_N": fu, "tire_pressure_Pa": col(tl.pressure),
              "deflection_m": col(tl.deflection), "footprint_area_m2": col(tl.footprint_area),
              "drag_area_m2": col(tl.drag_area), "lost_volume_fraction": col(tl.lost_volume_fraction),
              "bottoming_vertical_N": col(tl.bottoming_vertical), "bottoming_drag_N": col(tl.bottoming_drag),
              "in_contact": col(tl.in_contact), "x_m": p["wheel_x"], "axle_z_m": p["wheel_z"]}
    for j, w in enumerate(model.wheel_names):
        out[f"/wheel/{w}"] = {k: v[:, j] for k, v in fields.items()}
    out["_surface_above_axle"] = col(tl.surface_above_axle)
    return out
