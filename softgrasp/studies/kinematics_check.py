"""The kinematics chapter (Fig. 6a, Eqs. 4-6): the constant-curvature finger and a numerical check of Eq. (6).

The computations of the chapter ``fig06_kinematics``: Eqs. (4)-(5) at the finger model's
curvatures (:func:`eq45_rows`) and the checks of the transform of Eq. (6) over curvatures of a
full turn either way (:func:`curvatures`, :func:`eq6_checks`): against the tip positions, Eq. (5)
as printed, the integral of the rotating tangent, a rigid transform's properties, the centre of
curvature, composition and the straight-finger limit. Lengths in m, curvatures in 1/m.
"""

from __future__ import annotations

import numpy as np

from softgrasp import validate
from softgrasp.finger import kinematics
from softgrasp.studies import report

GAUSS_POINTS = 64
"""Gauss-Legendre points of the integral of the rotating tangent along the arc."""


def eq45_rows(k_model, length: float, pressures) -> list[list]:
    """Per pressure: curvature, bending angle (deg), radius, chord and tip (mm) from Eqs. (4)-(5).

    Parameters
    ----------
    k_model : array_like
        Curvatures (1/m) of the finger model at ``pressures``.
    length : float
        Finger length L (m).
    pressures : array_like
        Pressures (Pa).

    Returns
    -------
    list of list
    """
    theta = kinematics.bending_angle(k_model, length)
    chord = kinematics.chord(k_model, length)
    tip = kinematics.tip_position(k_model, length)
    return [[p / 1e3, k, np.degrees(t), 1e3 / k, c * 1e3, x * 1e3, z * 1e3]
            for p, k, t, c, (x, _, z) in zip(pressures, k_model, theta, chord, tip)]


def curvatures(length: float, n: int, quick: bool) -> np.ndarray:
    """The check's curvatures (1/m): zero, four tiny ones and ``n`` from -2 pi / L to 2 pi / L (201 when quick).

    Parameters
    ----------
    length : float
        Finger length L (m).
    n : int
        Curvatures over a full turn either way (at least 3).
    quick : bool
        201 instead of ``n``.

    Returns
    -------
    numpy.ndarray
    """
    n = 201 if quick else int(validate.integer("n_check", n, 3))
    return np.concatenate([[0.0], np.geomspace(1e-9, 1e-3, 4) / length, np.linspace(-2 * np.pi, 2 * np.pi, n) / length])


def eq6_checks(ks, length: float, k_model, model, pressures) -> dict:
    """The largest deviation of each check of Eq. (6) over the curvatures ``ks`` (m for positions, - for rotations).

    Parameters
    ----------
    ks : array_like
        Curvatures (1/m), from :func:`curvatures`.
    length : float
        Finger length L (m).
    k_model : array_like
        The finger model's curvatures at ``pressures`` (1/m).
    model : FingerModel
        The finger model (its ``tip_position``).
    pressures : array_like
        Pressures (Pa).

    Returns
    -------
    dict
        ``{check: largest deviation}``.
    """
    L, ks = length, np.asarray(ks, dtype=float)
    T = kinematics.transform(ks, L)
    R, t = T[:, :3, :3], T[:, :3, 3]
    checks = {}
    # T's translation against the kinematics' tip positions, the arc's last point and the finger model
    checks["T translation vs kinematics.tip_position (m)"] = np.abs(t - kinematics.tip_position(ks, L)).max()
    checks["T translation vs last point of kinematics.arc_points (m)"] = np.abs(
        t - kinematics.arc_points(ks, L, 5)[:, -1]).max()
    checks["T translation vs finger model tip_position at the paper's pressures (m)"] = np.abs(
        kinematics.transform(k_model, L)[:, :3, 3] - model.tip_position(pressures)).max()
    # Eq. (5) exactly as printed (k != 0 only: it divides by k)
    kn = ks[np.abs(ks) > 0]
    half = L * kn / 2
    printed = np.stack([-(2 / kn) * np.sin(half) * np.cos(half), 0 * kn, (2 / kn) * np.sin(half) ** 2], axis=-1)
    checks["T translation vs Eq. (5) as printed, k != 0 (m)"] = np.abs(
        kinematics.transform(kn, L)[:, :3, 3] - printed).max()
    # independent: the position is the integral of the direction of travel, -R(k s) e_x
    g, w = np.polynomial.legendre.leggauss(GAUSS_POINTS)
    s = 0.5 * L * (g + 1.0)
    Rs = kinematics.rotation(ks[:, None], s[None, :])  # (K, 64, 3, 3)
    r_int = 0.5 * L * np.einsum("q,kqi->ki", w, -Rs[..., :, 0])
    checks["T translation vs integral of the rotating tangent (m)"] = np.abs(t - r_int).max()
    # rigid transform: orthonormal rotation with determinant +1, bottom row [0 0 0 1]
    checks["|R^T R - I| (-)"] = np.abs(np.einsum("kji,kjl->kil", R, R) - np.eye(3)).max()
    checks["|det R - 1| (-)"] = np.abs(np.linalg.det(R) - 1.0).max()
    checks["|bottom row - [0 0 0 1]| (-)"] = np.abs(T[:, 3] - [0, 0, 0, 1]).max()
    # the tip frame's z axis points to the centre of curvature (0, 0, 1/k)
    kc = np.abs(ks) > 1e-3 / L
    centre = np.stack([0 * ks[kc], 0 * ks[kc], 1 / ks[kc]], axis=-1)
    checks["tip + z_tip / k vs centre (0, 0, 1/k) (m)"] = np.abs(t[kc] + R[kc][:, :, 2] / ks[kc, None] - centre).max()
    # constant curvature: T(L1) T(L2) = T(L1 + L2)
    T1, T2 = kinematics.transform(ks, 0.3 * L), kinematics.transform(ks, 0.7 * L)
    checks["T(0.3 L) T(0.7 L) vs T(L) (-, m)"] = np.abs(T1 @ T2 - T).max()
    # the straight finger: T(0) = [[I, (-L, 0, 0)], [0, 1]], and continuity next to it
    T0 = np.eye(4)
    T0[0, 3] = -L
    checks["T(k = 0) vs straight finger (-, m)"] = np.abs(kinematics.transform(0.0, L) - T0).max()
    eps = 1e-9  # a bending angle next to the straight finger (rad): T follows its first-order expansion
    T_lin = T0.copy()
    T_lin[0, 2], T_lin[2, 0], T_lin[2, 3] = eps, -eps, L * eps / 2
    checks["T(theta = 1e-9) vs its first-order expansion (-, m)"] = np.abs(kinematics.transform(eps / L, L) - T_lin).max()
    return checks


def straight_finger_sentences(checks: dict, count: int, length: float) -> str:
    """The largest position deviation, and Eq. (5) as printed against ``kinematics`` at k = 0, wrapped.

    Parameters
    ----------
    checks : dict
        :func:`eq6_checks`.
    count : int
        Curvatures checked.
    length : float
        Finger length L (m).

    Returns
    -------
    str
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        literal_at_zero = -(2 / np.float64(0.0)) * np.sin(0.0) * np.cos(0.0)
    worst = max(v for name, v in checks.items() if "(m)" in name)
    lines = [f"Largest position deviation over {count} curvatures: {worst:.2e} m ({worst / length:.1e} of the finger "
             "length).",
             f"Eq. (5) as printed at k = 0 gives x' = {literal_at_zero}; kinematics.tip_position gives "
             f"{kinematics.tip_position(0.0, length)} m (the straight finger)."]
    return report.paragraphs(lines)


def extra(checks: dict, k_model, length: float, count: int) -> dict:
    """The chapter's results (it checks no claim of the claims list), as its results file records them.

    Parameters
    ----------
    checks : dict
        :func:`eq6_checks`.
    k_model : array_like
        The finger model's curvatures (1/m).
    length : float
        Finger length L (m).
    count : int
        Curvatures checked.

    Returns
    -------
    dict
    """
    return dict(checks_max_deviation={name: float(v) for name, v in checks.items()}, model_curvature_per_m=k_model,
                model_bending_angle_deg=np.degrees(kinematics.bending_angle(k_model, length)),
                model_tip_mm=kinematics.tip_position(k_model, length) * 1e3, n_curvatures_checked=int(count))


def summary_rows(checks: dict) -> list[list]:
    """The chapter's results in three rows: no claim, the number of checks, the largest deviation.

    Parameters
    ----------
    checks : dict
        :func:`eq6_checks`.

    Returns
    -------
    list of list
    """
    return [["claims of claims.csv checked here", "none"], ["checks of Eqs. (4)-(6) saved", len(checks)],
            ["largest deviation of any check", max(float(v) for v in checks.values())]]


__all__ = ["GAUSS_POINTS", "eq45_rows", "curvatures", "eq6_checks", "straight_finger_sentences", "extra",
           "summary_rows"]
