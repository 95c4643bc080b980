"""``softgrasp finger`` and ``softgrasp pressure``: the soft finger's response and the pressure for a contact force.

Units at this edge: pressure in kPa, lengths in mm, angles in degrees, forces in N.
The finger is :mod:`softgrasp.finger`'s model of :mod:`softgrasp.geometry`'s default
geometry with the chosen channel and top-layer material; ``tip_x_mm`` / ``tip_y_mm``
are the end displacement in the frame of Fig. 14a (x along the finger, y perpendicular, towards the bending side).
"""

from __future__ import annotations

import math

import numpy as np

from softgrasp import finger, geometry, grasp, material, validate
from softgrasp.cli import emit

FORCE_MAX = 1e3
"""Largest contact force the command accepts (N): far beyond any soft finger, a bound for the input."""


def _model_flags(p):
    p.add_argument("--material", choices=material.SILICONES, default="paper",
                   help="top-layer silicone: paper (the paper's Yeoh values, default) or ecoflex-00-30")
    p.add_argument("--channel", choices=geometry.CHANNELS, default="step",
                   help="chamber channel shape: step (default), sine or ramp")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def register(sub) -> None:
    p = sub.add_parser("finger", help="bending angle, end displacement and blocked force versus pressure")
    p.add_argument("--pressure-kpa", type=float, nargs="+", required=True, metavar="P",
                   help="ventilation pressures (kPa, >= 0, up to the model's limit)")
    _model_flags(p)
    p.set_defaults(func=finger_cmd)

    q = sub.add_parser("pressure", help="ventilation pressure for a contact force on a sphere")
    q.add_argument("--force-n", type=float, required=True, help="required normal contact force (N, > 0)")
    q.add_argument("--radius-mm", type=float, required=True, help="sphere radius (mm, > 0)")
    q.add_argument("--alpha", type=float, required=True,
                   help="contact angle alpha of Eq. (16) (deg, polar angle from the top; >= 90 for a finger "
                        "hanging from the palm)")
    _model_flags(q)
    q.set_defaults(func=pressure_cmd)


def _pressures(model, values, flag="--pressure-kpa"):
    P = np.array([float(validate.nonnegative(flag, v)) for v in values])  # one value per message
    pmax = model.max_pressure / 1e3
    for given, v in zip(values, P):
        if v > pmax:
            raise ValueError(f"{flag} must be <= {pmax:.6g} kPa (the model's upper limit for this finger and "
                             f"material: {model.limit_reason}), got {validate.fmt(given)}")
    return P * 1e3


def finger_cmd(args) -> int:
    model = finger.finger_model(args.material, args.channel)
    P = _pressures(model, args.pressure_kpa)
    theta = model.bending_angle(P)
    dx, dy = model.end_displacement(P)
    fb = model.blocked_force(P)
    rows = [{"pressure_kpa": p / 1e3, "bending_angle_deg": math.degrees(t), "tip_x_mm": x * 1e3 + 0.0,
             "tip_y_mm": y * 1e3 + 0.0, "blocked_force_n": f} for p, t, x, y, f in zip(P, theta, dx, dy, fb)]
    payload = {"material": args.material, "channel": args.channel, "max_pressure_kpa": model.max_pressure / 1e3,
               "rows": rows}
    lines = [f"finger: material {args.material}, channel {args.channel} (model valid to "
             f"{model.max_pressure / 1e3:.4g} kPa); tip displacement in the Fig. 14a frame",
             f"{'P (kPa)':>9} {'theta (deg)':>12} {'x (mm)':>9} {'y (mm)':>9} {'F_blocked (N)':>14}"]
    lines += [f"{r['pressure_kpa']:9.4g} {r['bending_angle_deg']:12.4f} {r['tip_x_mm']:9.3f} {r['tip_y_mm']:9.3f} "
              f"{r['blocked_force_n']:14.4f}" for r in rows]
    emit(payload, args.json, lines)
    return 0


def pressure_cmd(args) -> int:
    force = float(validate.positive("--force-n", args.force_n))
    validate.in_range("--force-n", force, 0.0, FORCE_MAX, "N")
    lo_mm, hi_mm = (1e3 * r for r in grasp.RADIUS_RANGE)
    radius = float(validate.in_range("--radius-mm", args.radius_mm, lo_mm, hi_mm, "mm")) / 1e3
    alpha_deg = float(validate.finite("--alpha", args.alpha))
    model = finger.finger_model(args.material, args.channel)
    lo = 90.0
    hi = min(180.0, lo + math.degrees(min(model.length / radius, math.pi)))
    validate.in_range("--alpha", alpha_deg, lo, hi, "deg")
    alpha = math.radians(alpha_deg)
    fmax = float(model.max_contact_force(radius, alpha))
    if force > fmax:
        raise ValueError(f"--force-n {validate.fmt(force)} N cannot be reached within the model's valid pressure range "
                         f"(<= {model.max_pressure / 1e3:.4g} kPa): the largest reachable force at this contact "
                         f"is {fmax:.4g} N")
    P = float(model.pressure_for_force(force, radius, alpha))
    touch = float(model.touch_pressure(radius, alpha))
    payload = {"pressure_kpa": P / 1e3, "force_n": force, "radius_mm": radius * 1e3, "alpha_deg": alpha_deg,
               "wrap_angle_deg": math.degrees(float(model.wrap_angle(radius, alpha))),
               "touch_pressure_kpa": touch / 1e3, "max_force_n": fmax, "material": args.material,
               "channel": args.channel}
    lines = [f"pressure for {force:g} N on a {radius * 1e3:g} mm sphere at alpha = {alpha_deg:g} deg "
             f"({args.material}, {args.channel}): {P / 1e3:.4f} kPa",
             f"  the tip touches at {touch / 1e3:.4f} kPa; the largest reachable force here is {fmax:.4g} N"]
    emit(payload, args.json, lines)
    return 0
