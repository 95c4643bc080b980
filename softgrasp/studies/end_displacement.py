"""The end-displacement chapter (Fig. 14): where the finger's end goes, in the stated frame and axes swapped.

The computations and claims of the chapter ``fig14_end_displacement``: the end's displacement
over the pressure range, at the paper's pressures and at the start of ventilation
(:func:`displacements`), the bend at which both components are equal (:func:`equal_bend`), the
sentences that state the findings (:func:`findings`) and the two claims (:func:`claims`).
Displacements in m in the Fig. 14a frame (x along the finger, y towards the bending side),
pressures in Pa.
"""

from __future__ import annotations

import numpy as np
from scipy import optimize

from softgrasp import validate, verdict
from softgrasp.finger.model import finger_model
from softgrasp.finger.pose import to_fig14
from softgrasp.studies import report

MM_PER_M = 1e3
"""Millimetres in a metre."""


def displacements(material: str, channel: str, pressures_kpa, p_max_kpa: float, p_start_kpa: float, n: int) -> dict:
    """The end's displacement over the range, at the paper's pressures and over the start of ventilation.

    Parameters
    ----------
    material : str
        Top-layer preset.
    channel : str
        Channel shape.
    pressures_kpa : sequence of float
        The paper's pressures (kPa).
    p_max_kpa : float
        Top of the curves (kPa), positive.
    p_start_kpa : float
        End of the "beginning of ventilation" window (kPa), positive.
    n : int
        Pressures per curve.

    Returns
    -------
    dict
        ``model``; ``Pg``, ``x``, ``y`` (the curve, Pa and m); ``P``, ``xp``, ``yp`` (the paper's
        pressures); ``Ps``, ``xs``, ``ys`` (the start window); ``theta_p`` (rad).
    """
    model = finger_model(material, channel)
    P = np.array(pressures_kpa, dtype=float) * 1e3
    top = min(float(validate.positive("p_max_kpa", p_max_kpa)) * 1e3, float(model.max_pressure))
    Pg = np.linspace(0.0, top, n)  # the model's valid range (viz.finger.valid_pressures)
    Ps = np.linspace(0.0, float(validate.positive("p_start_kpa", p_start_kpa)) * 1e3, n)
    (x, y), (xp, yp), (xs, ys) = (model.end_displacement(p) for p in (Pg, P, Ps))
    return dict(model=model, Pg=Pg, x=x, y=y, P=P, xp=xp, yp=yp, Ps=Ps, xs=xs, ys=ys,
                theta_p=model.bending_angle(P), p_start_kpa=p_start_kpa)


def rows(d: dict, swapped: bool = False) -> list[list]:
    """Per paper pressure: the displacements (mm) and their ratio; ``swapped``: with the axes swapped.

    Parameters
    ----------
    d : dict
        :func:`displacements`.
    swapped : bool
        The alternative reading (x perpendicular, y along the finger).

    Returns
    -------
    list of list
    """
    if swapped:
        return [[p / 1e3, b * MM_PER_M, a * MM_PER_M, abs(a) / abs(b)] for p, a, b in zip(d["P"], d["xp"], d["yp"])]
    return [[p / 1e3, np.degrees(t), a * MM_PER_M, b * MM_PER_M, abs(b) / abs(a)]
            for p, t, a, b in zip(d["P"], d["theta_p"], d["xp"], d["yp"])]


def trajectory_check(d: dict, points: int = 60) -> tuple:
    """The finger's arcs at the paper's pressures, and how far their ends lie from ``end_displacement``'s (m).

    Parameters
    ----------
    d : dict
        :func:`displacements`.
    points : int
        Points per arc.

    Returns
    -------
    tuple
        ``(arcs, deviation)``.
    """
    arcs = d["model"].arc(d["P"], points)
    dev = np.abs(np.stack(to_fig14(arcs[:, -1], d["model"].length), -1) - np.stack([d["xp"], d["yp"]], -1)).max()
    return arcs, float(dev)


def trajectory_sentence(deviation: float) -> str:
    """What :func:`trajectory_check` found, wrapped to :data:`~softgrasp.studies.report.LINE_WIDTH`.

    Parameters
    ----------
    deviation : float
        The largest distance between an arc's end and ``end_displacement``'s (m).

    Returns
    -------
    str
    """
    return report.wrap("The drawn arcs end where end_displacement puts the end: largest deviation "
                       f"{deviation:.1e} m.")


def equal_bend() -> float:
    """The bend (rad) at which a constant-curvature finger's end moves as far along itself as across.

    ``theta - sin theta = 1 - cos theta`` (Eq. 5 in the Fig. 14a frame).

    Returns
    -------
    float
    """
    return float(optimize.brentq(lambda t: (t - np.sin(t)) - (1 - np.cos(t)), 0.5, np.pi))


def findings(d: dict) -> str:
    """The equal bend against the bends of the paper's pressures, and the smallest y at the start, wrapped.

    Parameters
    ----------
    d : dict
        :func:`displacements`.

    Returns
    -------
    str
    """
    model, th, ys, Ps = d["model"], d["theta_p"], d["ys"], d["Ps"]
    theta_max = float(model.bending_angle(model.max_pressure))
    lines = [f"In the stated frame |x| = |y| only at a bend of {np.degrees(equal_bend()):.1f} deg (theta - sin theta = "
             f"1 - cos theta); the paper's pressures bend this finger through {np.degrees(th.min()):.1f}-"
             f"{np.degrees(th.max()):.1f} deg, and the model's whole range (to {model.max_pressure / 1e3:g} kPa) "
             f"reaches {np.degrees(theta_max):.1f} deg.",
             f"Over (0, {d['p_start_kpa']:g}] kPa: smallest y = {float(ys[1:].min()) * MM_PER_M:.4f} mm (at "
             f"{Ps[1] / 1e3:.3g} kPa: y = {ys[1] * MM_PER_M:.4f} mm, x = {d['xs'][1] * MM_PER_M:.2e} mm); y is never negative."]
    return report.paragraphs(lines)


def claims(d: dict) -> list[dict]:
    """The chapter's two claims: y smaller than x (the weakest reading), and a negative y at the start.

    Parameters
    ----------
    d : dict
        :func:`displacements`.

    Returns
    -------
    list of dict
    """
    P, Pg, x, y, xp, yp, xs, ys = (d[k] for k in ("P", "Pg", "x", "y", "xp", "yp", "xs", "ys"))
    in_range = (Pg >= P.min()) & (Pg <= P.max())
    y_smaller = bool(np.all(np.abs(y[in_range]) < np.abs(x[in_range])))
    swapped_smaller = bool(np.all(np.abs(x[in_range]) < np.abs(y[in_range])))
    y_start_min, p_start = float(ys[1:].min()), d["p_start_kpa"]
    ratios = (f"|y|/|x| = {abs(yp[0] / xp[0]):.1f} at {P[0] / 1e3:g} kPa to {abs(yp[-1] / xp[-1]):.1f} at "
              f"{P[-1] / 1e3:g} kPa (x = {xp[-1] * MM_PER_M:.1f} mm, y = {yp[-1] * MM_PER_M:+.1f} mm at {P[-1] / 1e3:g} kPa)")
    return [
        verdict.judge("end-y-smaller-than-x", ours=ratios, agrees=y_smaller, basis="independent",
                      tolerance=f"|y| < |x| at every pressure of {P.min() / 1e3:g}-{P.max() / 1e3:g} kPa "
                                "(the weakest reading of 'much smaller')",
                      note=f"analytical model in the stated Fig. 14a frame (x along the finger): y is the larger; "
                           f"|x| = |y| only at a {np.degrees(equal_bend()):.0f} deg bend. Alternative interpretation "
                           f"(axes swapped): the claim {'holds' if swapped_smaller else 'fails'} at every pressure"),
        verdict.judge("end-y-negative-start",
                      ours=f"smallest y over (0, {p_start:g}] kPa: {y_start_min * MM_PER_M:+.4f} mm "
                           f"(y = {ys[1] * MM_PER_M:+.3f} mm at {d['Ps'][1] / 1e3:.3g} kPa)",
                      agrees=bool(np.any(ys[1:] < 0)), basis="construction",
                      tolerance=f"any y < 0 in (0, {p_start:g}] kPa",
                      assumption="constant curvature on an inextensible bottom layer with walls that keep their "
                                 "shape: the end can only move towards the bending side, so the model's y is never "
                                 "negative",
                      note="an extensible or ballooning finger (the finite-element chapter) may give a negative "
                           "start. Axes swapped, the along-finger displacement is negative at every pressure, not "
                           "only at the start"),
    ]


def extra(d: dict) -> dict:
    """The chapter's extra results, as its results file records them.

    Parameters
    ----------
    d : dict
        :func:`displacements`.

    Returns
    -------
    dict
    """
    in_range = (d["Pg"] >= d["P"].min()) & (d["Pg"] <= d["P"].max())
    return dict(pressures_kpa=d["P"] / 1e3, x_mm=d["xp"] * MM_PER_M, y_mm=d["yp"] * MM_PER_M,
                bending_angle_deg=np.degrees(d["theta_p"]), equal_displacement_bend_deg=float(np.degrees(equal_bend())),
                min_y_start_mm=float(d["ys"][1:].min()) * MM_PER_M,
                swapped_axes_claim_holds=bool(np.all(np.abs(d["x"][in_range]) < np.abs(d["y"][in_range]))))


__all__ = ["MM_PER_M", "displacements", "rows", "trajectory_check", "trajectory_sentence", "equal_bend", "findings", "claims", "extra"]
