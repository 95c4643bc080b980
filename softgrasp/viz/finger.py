"""Finger drawings (matplotlib): arcs and frames, the section, bending and stress-stretch curves.

Drawing aids only: the numbers a chapter reports come from :mod:`softgrasp.finger.model`,
:mod:`softgrasp.finger.kinematics` and :mod:`softgrasp.finger.material`. Lengths are drawn in mm,
pressures in kPa, stresses in kPa or MPa, angles in degrees, in two frames (the methods page,
"The analytical finger"): the base frame of Eqs. (5)-(6) (the finger along ``-x``, curling
towards ``+z``) and the frame of Fig. 14a (origin at the finger's end before ventilation, ``x``
along the finger, ``y`` towards the side it bends to; :func:`softgrasp.finger.pose.to_fig14`).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from softgrasp.finger import kinematics
from softgrasp.finger.pose import to_fig14
from softgrasp.viz.axes import axes

MM = 1e3
"""Metres to millimetres."""


# ----------------------------------------------------------------------------- arcs and frames


def frame_xz(T, size, ax=None, label=None, colors=("C3", "C0"), origin_marker=True):
    """Draw the x and z axes of the frame ``T`` in the x-z plane (mm); a dot marks the y axis at the origin.

    Parameters
    ----------
    T : array_like
        The frame, a 4x4 transform in the base frame (m), e.g. Eq. (6).
    size : float
        The drawn length of each axis (m).
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    label : str, optional
        A text at the origin.
    colors : tuple of str
        The x and z axes' colours.
    origin_marker : bool
        Mark the origin (the y axis, out of the plane).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = axes(ax, (6, 5))
    T = np.asarray(T, dtype=float)
    o = T[:3, 3] * MM
    for j, (name, c) in enumerate(zip(("x", "z"), colors)):
        d = T[:3, 2 * j] * size * MM
        # an invisible line lets autoscale see the arrow
        ax.plot([o[0], o[0] + 1.25 * d[0]], [o[2], o[2] + 1.25 * d[2]], color="k", alpha=0.0)
        ax.annotate("", xy=(o[0] + d[0], o[2] + d[2]), xytext=(o[0], o[2]),
                    arrowprops=dict(arrowstyle="-|>", color=c, lw=1.4, shrinkA=0, shrinkB=0))
        ax.text(o[0] + 1.12 * d[0], o[2] + 1.12 * d[2], name, color=c, ha="center", va="center",
                fontsize=9)
    if origin_marker:
        ax.plot(o[0], o[2], "o", color="k", ms=3)
    if label:
        ax.text(o[0], o[2], f" {label}", ha="left", va="top")
    return ax


def arcs_xz(curvatures, length, ax=None, n=60, frames=True, frame_size=None, labels=None,
            cmap="viridis"):
    """Constant-curvature fingers (Eqs. (4)-(5)) at each curvature, in the x-z plane of the base frame (mm).

    Parameters
    ----------
    curvatures : array_like
        Curvatures ``k`` (1/m).
    length : float
        The finger's length (m).
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    n : int
        Points per finger.
    frames : bool
        Draw the tip frame ``T`` of Eq. (6) at every tip and the base frame once.
    frame_size : float, optional
        The frames' axis length (m; default 15 % of ``length``).
    labels : list of str, optional
        One legend entry per finger.
    cmap : str
        The fingers' colour map.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = axes(ax, (6, 5))
    k = np.atleast_1d(np.asarray(curvatures, dtype=float))
    size = 0.15 * length if frame_size is None else frame_size
    colors = plt.get_cmap(cmap)(np.linspace(0.0, 0.85, len(k)))
    pts = kinematics.arc_points(k, length, n) * MM
    T = kinematics.transform(k, length)
    for i, (p, c) in enumerate(zip(pts, colors)):
        ax.plot(p[:, 0], p[:, 2], color=c, lw=2.5, solid_capstyle="round",
                label=None if labels is None else labels[i])
        if frames:
            frame_xz(T[i], size, ax=ax)
    if frames:
        frame_xz(np.eye(4), size, ax=ax, label="base")
    ax.set(xlabel="x of the base frame (mm)", ylabel="z of the base frame (mm)", aspect="equal")
    return ax


def fingers_fig14(arcs, length, ax=None, labels=None, cmap="viridis"):
    """Bent fingers in the Fig. 14a frame (mm), the unbent one dashed.

    Parameters
    ----------
    arcs : array_like
        Fingers as points in the base frame (m), shape ``(m, n, 3)``.
    length : float
        The finger's length (m).
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    labels : list of str, optional
        One legend entry per finger.
    cmap : str
        The fingers' colour map.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = axes(ax, (6, 5))
    colors = plt.get_cmap(cmap)(np.linspace(0.0, 0.85, len(arcs)))
    ax.plot([-length * MM, 0.0], [0.0, 0.0], color="0.5", ls="--", lw=1.5,
            label="before ventilation")
    for i, (a, c) in enumerate(zip(arcs, colors)):
        x, y = to_fig14(a, length)
        ax.plot(x * MM, y * MM, color=c, lw=2.5, solid_capstyle="round",
                label=None if labels is None else labels[i])
    ax.set(xlabel="x, along the finger (mm)", ylabel="y, towards the bending side (mm)",
           aspect="equal")
    return ax


def profile(geometry, ax=None, title=None, polygons=None, clamp: bool = False):
    """The finger's longitudinal mid-plane section in mm: silicone, cavities, bottom layer.

    Parameters
    ----------
    geometry : FingerGeometry
        The finger.
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    title : str, optional
        The axes' title.
    polygons : tuple, optional
        ``(body, cavities)`` (m) to draw instead of :meth:`FingerGeometry.profile`'s, e.g. the
        filleted section as meshed (:attr:`softgrasp.fem.mesh.FingerMesh.polygons`).
    clamp : bool
        Mark the clamped base (x = 0).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = axes(ax, (7.5, 2.2))
    prof = geometry.profile()
    body, cavities = polygons if polygons is not None else (prof.body, prof.cavities)
    ax.fill(*(np.asarray(body) * MM).T, color="0.8", ec="0.3", lw=0.8, label="silicone")
    for i, c in enumerate(cavities):
        ax.fill(*(np.asarray(c) * MM).T, color="white", ec="C0", lw=0.8, label="cavity" if i == 0 else None)
    ax.fill(*(prof.bottom_layer * MM).T, color="C1", ec="C1", lw=1.5, label="bottom layer")
    if clamp:
        ax.plot([0, 0], [-2, geometry.height * MM + 2], color="k", lw=3)
    ax.set(xlabel="x, base to tip (mm)", ylabel="y (mm)", aspect="equal")
    if title:
        ax.set_title(title)
    return ax


# ----------------------------------------------------------------------------- bending and stress curves


def valid_pressures(model, p_max, n=81):
    """``n`` pressures from 0 to ``min(p_max, model.max_pressure)``: the model's valid range.

    Parameters
    ----------
    model : FingerModel
        The finger.
    p_max : float
        The largest pressure wanted (Pa).
    n : int
        Number of pressures.

    Returns
    -------
    numpy.ndarray
        Pressures (Pa).
    """
    top = min(float(p_max), float(model.max_pressure))
    return np.linspace(0.0, top, n)


def bending_curves(models, p_max, ax=None, n=81, markers=None, styles=None,
                   ylabel="bending angle (deg)"):
    """Bending angle (deg) versus ventilation pressure (kPa) of each finger.

    Each curve runs over the model's valid range only (:func:`valid_pressures`); a curve cut short
    by the model's limit ends in a cross and says so in its label.

    Parameters
    ----------
    models : dict
        ``{label: FingerModel}``.
    p_max : float
        The largest pressure (Pa).
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    n : int
        Pressures per curve.
    markers : array_like, optional
        Pressures to mark on each curve (Pa; those inside its range).
    styles : dict, optional
        ``{label: dict(matplotlib options)}``.
    ylabel : str
        The angle axis' label.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = axes(ax)
    for i, (label, m) in enumerate(models.items()):
        P = valid_pressures(m, p_max, n)
        th = m.bending_angle(P)
        st = dict(color=f"C{i}", lw=2)
        st.update((styles or {}).get(label, {}))
        cut = P[-1] < float(p_max) * (1 - 1e-9)
        lab = label + (f" (valid to {P[-1] / 1e3:.1f} kPa: {m.limit_reason})" if cut else "")
        ax.plot(P / 1e3, np.degrees(th), label=lab, **st)
        if cut:
            ax.plot(P[-1] / 1e3, np.degrees(th[-1]), "x", color=st["color"], ms=9, mew=2)
        if markers is not None:
            pm = np.asarray(markers, dtype=float)
            pm = pm[pm <= P[-1]]
            if pm.size:
                ax.plot(pm / 1e3, np.degrees(m.bending_angle(pm)), "o", color=st["color"], ms=5)
    ax.set(xlabel="ventilation pressure (kPa)", ylabel=ylabel)
    ax.grid(alpha=0.3)
    return ax


def stress_stretch(material, stretch, ax=None, modes=("uniaxial", "planar", "equibiaxial"),
                   scale=1e-3, unit="kPa", ls="-", label_suffix="", colors=None):
    """Nominal stress versus stretch of ``material`` in each test ``mode``.

    Parameters
    ----------
    material : MaterialLaw
        The material.
    stretch : array_like
        Stretches, > 0.
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    modes : tuple of str
        Tests, of :data:`softgrasp.finger.material.MODES`.
    scale : float
        Pa to the drawn ``unit`` (1e-3: kPa).
    unit : str
        The stress axis' unit.
    ls : str
        The lines' style.
    label_suffix : str
        Added to each test's legend entry.
    colors : dict, optional
        ``{mode: colour}``.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = axes(ax)
    lam = np.asarray(stretch, dtype=float)
    for i, mode in enumerate(modes):
        c = (colors or {}).get(mode, f"C{i}")
        ax.plot(lam, material.nominal_stress(lam, mode) * scale, color=c, ls=ls,
                label=f"{mode}{label_suffix}")
    ax.set(xlabel="stretch $\\lambda$ (-)", ylabel=f"nominal stress ({unit})")
    ax.grid(alpha=0.3)
    return ax


__all__ = ["MM", "frame_xz", "arcs_xz", "fingers_fig14", "profile", "valid_pressures",
           "bending_curves", "stress_stretch"]
