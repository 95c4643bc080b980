"""The analytical finger against the finite-element finger, a calibrated analytical finger, the force capacity.

- :func:`analytical_rows`: the constant-curvature model of :mod:`softgrasp.finger.model`
  on the same geometry and material, at the same pressures (bending angle, tip in
  the Fig. 14a frame, blocked force).
- :func:`calibrate`: the analytical finger with **one** correction factor, a
  factor ``c`` on the silicone's stiffness (``stiffness_factor`` of
  :func:`softgrasp.finger.model.finger_model`), fitted by least squares in the bending
  angle (deg, the tip rotation) to finite-element points; returns ``c`` and the RMS
  residual (the calibrated finger is ``finger_model(..., stiffness_factor=c)``). One factor is the fewest
  that can carry the main discrepancy: the analytical section counts the roof and the
  walls as bending fibres continuous along the finger, while the slots between the
  chamber units cut them, so the finite-element finger is softer.
  :data:`CALIBRATION_FACTOR` is the channel chapter's fit to the side-walls section
  (the rig's calibrated finger and the sensitivity chapter's variant use it).
- :func:`contact_capacity`: the analytical finger's largest contact force on a
  sphere at Table 2's contact, for the default geometry or another one (e.g.
  :data:`softgrasp.finger.geometry.SIZED`, sized to the paper's reported capacity, not
  measured).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import optimize

from softgrasp import paper, validate
from softgrasp.finger.model import finger_model

CALIBRATION_FACTOR = 0.0588
"""The channel chapter's fit (``calibration.factor`` in its results): the analytical default step finger's
silicone stiffness times this bends as the side-walls finite-element finger does over the paper's pressures
(1 mm mesh, the side walls' fitted stiffness; the 25-65 kPa points below a full turn: RMS residual 5.3 deg).
With the full side walls smeared over the width the fit was 0.374; against the plane-strain section, 0.082."""


def analytical_rows(channel: str, pressures, material="paper", **geometry) -> list[dict]:
    """Rows of the analytical finger (the paper's units) at ``pressures`` (Pa).

    Parameters
    ----------
    channel : str
        Channel shape (:data:`softgrasp.finger.geometry.CHANNELS`).
    pressures : array_like
        Ventilation pressures (Pa, >= 0).
    material : str or material
        The silicone (:func:`softgrasp.finger.model.finger_model`).
    **geometry
        :class:`softgrasp.finger.geometry.FingerGeometry` fields changed from the defaults.

    Returns
    -------
    list of dict
        Per pressure: ``channel``, ``pressure_kpa``, ``reached`` and, where reached,
        ``bending_angle_deg``, ``tip_x_mm``, ``tip_y_mm``, ``blocked_force_n``.

    Raises
    ------
    ParameterError
        If a pressure is negative.
    """
    m = finger_model(material, channel, **geometry)
    P = np.asarray(validate.nonnegative("pressure", pressures), dtype=float)
    ok = P <= m.max_pressure
    rows = []
    for p, good in zip(P, ok):
        if not good:
            rows.append({"channel": channel, "pressure_kpa": p / 1e3, "bending_angle_deg": None, "reached": False})
            continue
        x, y = m.end_displacement(p)
        rows.append({"channel": channel, "pressure_kpa": p / 1e3, "reached": True,
                     "bending_angle_deg": math.degrees(float(m.bending_angle(p))),
                     "tip_x_mm": float(x) * 1e3, "tip_y_mm": float(y) * 1e3,
                     "blocked_force_n": float(m.blocked_force(p))})
    return rows


def calibrate(fe_rows, channel: str = "step", material="paper", max_angle_deg: float = 360.0, **geometry) -> dict:
    """Fit the stiffness factor ``c`` to finite-element rows (reached, below ``max_angle_deg``).

    Returns ``{"factor", "rms_deg", "max_deg", "points"}``: the factor, the RMS and
    largest residual in the bending angle (deg), and the (P kPa, FE deg, fit deg) triples.

    Parameters
    ----------
    fe_rows : list of dict
        Finite-element rows with ``pressure_kpa`` and ``bending_angle_deg``.
    channel : str
        Channel shape of the analytical finger.
    material : str or material
        The silicone.
    max_angle_deg : float
        Largest bend fitted (deg).
    **geometry
        :class:`softgrasp.finger.geometry.FingerGeometry` fields changed from the defaults.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If no row is reached at a positive pressure with a bend below ``max_angle_deg``.
    """
    pts = [(r["pressure_kpa"] * 1e3, r["bending_angle_deg"]) for r in fe_rows
           if r.get("reached", True) and r["bending_angle_deg"] is not None and 0 < r["pressure_kpa"]
           and r["bending_angle_deg"] <= max_angle_deg]
    if len(pts) < 1:
        raise ValueError("fe_rows must hold at least one reached pressure with a bend below max_angle_deg")
    P, th = np.array(pts).T

    def angles(logc):
        m = finger_model(material, channel, math.exp(logc), **geometry)
        Pc = np.minimum(P, m.max_pressure)
        return np.degrees(m.bending_angle(Pc))

    res = optimize.minimize_scalar(lambda lc: float(np.sum((angles(lc) - th) ** 2)), bounds=(-6.0, 2.0),
                                   method="bounded", options={"xatol": 1e-6})
    fit = angles(res.x)
    r = fit - th
    return {"factor": math.exp(res.x), "rms_deg": float(np.sqrt(np.mean(r**2))), "max_deg": float(np.abs(r).max()),
            "points": [(p / 1e3, a, b) for p, a, b in zip(P, th, fit)]}


def contact_capacity(pressure=80e3, radius=paper.RADIUS, alpha=math.radians(91.65), material="paper", channel="step",
                     **geometry) -> float:
    """Largest contact force (N) of the analytical finger at ``pressure`` (Pa, at most its own limit) on a sphere.

    ``radius`` (m) and ``alpha`` (rad): Table 2's contact on the 54 mm sphere by
    default; ``geometry``: :class:`softgrasp.finger.geometry.FingerGeometry` fields changed from
    the defaults (e.g. ``**softgrasp.finger.geometry.SIZED``).

    Parameters
    ----------
    pressure : float
        Ventilation pressure (Pa, >= 0).
    radius : float
        Sphere radius (m).
    alpha : float
        The contact's polar angle (rad).
    material, channel : str
        The silicone and the channel shape.
    **geometry
        Geometry fields changed from the defaults.

    Returns
    -------
    float

    Raises
    ------
    ParameterError
        If ``pressure`` is negative.
    """
    m = finger_model(material, channel, **geometry)
    P = min(float(validate.nonnegative("pressure", pressure)), m.max_pressure)
    return float(m.contact_force(P, radius, alpha))


__all__ = ["CALIBRATION_FACTOR", "analytical_rows", "calibrate", "contact_capacity"]
