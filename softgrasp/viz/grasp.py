"""Grasp drawings: the sphere with its contacts and fingers, the GA's convergence.

Drawing aids only: contacts, normals and fitness values come from
:mod:`softgrasp.grasp.matrix` and :mod:`softgrasp.grasp.ga`. Lengths are drawn in m, as computed.
"""

from __future__ import annotations

import numpy as np

from softgrasp import validate
from softgrasp.finger import kinematics
from softgrasp.grasp import inputs, matrix
from softgrasp.viz.axes import axes


def fingers_to_contacts(alpha, beta, radius, palm_height=None, palm_radius=None, n=40):
    """Constant-curvature fingers (Eqs. 4-6) from a palm above the sphere to each contact.

    Finger ``i`` hangs from the palm at azimuth ``beta_i``, pointing straight down; it curls
    inward in its vertical plane and its tip reaches the contact
    (:func:`softgrasp.finger.kinematics.arc_through`). A drawing aid: the fingers' own length and
    pressure come from the finger model.

    Parameters
    ----------
    alpha, beta : array_like
        Contact angles of Eq. (16) (rad), shape ``(n_c,)``.
    radius : float
        Sphere radius ``A`` (m).
    palm_height : float, optional
        Height of the palm above the centre (m, default ``1.5 A``).
    palm_radius : float, optional
        Distance of the fingers' bases from the axis (m, default ``1.25 A``).
    n : int
        Points per finger.

    Returns
    -------
    numpy.ndarray
        Shape ``(n_c, n, 3)`` (m).

    Raises
    ------
    ParameterError
        Refused angles or radius.
    """
    A = validate.check("radius", radius, scalar=True)
    h = 1.5 * A if palm_height is None else palm_height
    rp = 1.25 * A if palm_radius is None else palm_radius
    alpha, beta = inputs.check_angles(alpha, beta)
    arcs = []
    for b, target in zip(beta, matrix.contact_points(alpha, beta, A)):
        u = np.array([np.cos(b), np.sin(b), 0.0])  # radial direction of the finger's plane
        base = rp * u + np.array([0.0, 0.0, h])
        dz, du = target[2] - h, target @ u - rp  # finger frame: x up, z radially inward
        k, L = kinematics.arc_through(dz, -du)
        pts = kinematics.arc_points(k, L, n)  # (n, 3) in the finger frame
        arcs.append(base + pts[:, [0]] * np.array([0, 0, 1.0]) - pts[:, [2]] * u)
    return np.array(arcs)


def grasp_3d(alpha, beta, radius, ax=None, label=None, color="C3", fingers=True):
    """The sphere, the contacts, their inward normals and the fingers, in 3-D (m).

    Parameters
    ----------
    alpha, beta : array_like
        Contact angles of Eq. (16) (rad), shape ``(n,)``.
    radius : float
        Sphere radius (m).
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        A 3-D axes (``None``: a new one).
    label : str, optional
        The contacts' legend entry.
    color : str
        The contacts' and normals' colour.
    fingers : bool
        Draw the fingers (:func:`fingers_to_contacts`).

    Returns
    -------
    mpl_toolkits.mplot3d.Axes3D
        The axes drawn on.

    Raises
    ------
    ParameterError
        Refused angles or radius.
    """
    ax = axes(ax, (6, 6), projection="3d")
    sphere_3d(radius, ax)
    contacts_3d(alpha, beta, radius, ax, label, color, fingers)
    return ax


def sphere_3d(radius, ax=None, facets=24):
    """The sphere (``facets`` bands pole to pole, twice as many round), its equator and the axes' limits.

    Parameters
    ----------
    radius : float
        Sphere radius (m).
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        A 3-D axes (``None``: a new one).
    facets : int
        Bands from pole to pole (>= 4; fewer draw faster).

    Returns
    -------
    list
        The artists drawn (on ``ax``, or on the new axes: ``artists[0].axes``).

    Raises
    ------
    ParameterError
        Refused radius.
    """
    A = validate.check("radius", radius, scalar=True)
    ax = axes(ax, (6, 6), projection="3d")
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 2 * facets), np.linspace(0, np.pi, facets))
    out = [ax.plot_surface(A * np.cos(u) * np.sin(v), A * np.sin(u) * np.sin(v), A * np.cos(v),
                           color="0.85", alpha=0.35, linewidth=0)]
    t = np.linspace(0, 2 * np.pi, 100)
    out += ax.plot(A * np.cos(t), A * np.sin(t), 0 * t, color="0.5", lw=0.8, ls="--")  # the xoy plane
    lim = 1.3 * A
    ax.set(xlim=(-lim, lim), ylim=(-lim, lim), zlim=(-lim, 1.6 * A), xlabel="x (m)", ylabel="y (m)",
           zlabel="z (m)")
    ax.set_box_aspect((1, 1, (1.6 + 1.3) / 2.6))
    return out


def contacts_3d(alpha, beta, radius, ax=None, label=None, color="C3", fingers=True):
    """The contacts, their inward normals and (``fingers``) the fingers on a sphere of ``radius`` (m).

    Parameters
    ----------
    alpha, beta : array_like
        Contact angles of Eq. (16) (rad), shape ``(n,)``.
    radius : float
        Sphere radius (m).
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        A 3-D axes (``None``: a new one).
    label : str, optional
        The contacts' legend entry.
    color : str
        The contacts' and normals' colour.
    fingers : bool
        Draw the fingers (:func:`fingers_to_contacts`).

    Returns
    -------
    list
        The artists drawn (remove them to redraw other contacts on the same sphere).

    Raises
    ------
    ParameterError
        Refused angles or radius.
    """
    A = validate.check("radius", radius, scalar=True)
    ax = axes(ax, (6, 6), projection="3d")
    p = matrix.contact_points(alpha, beta, A)
    out = [ax.scatter(*p.T, color=color, s=40, depthshade=False, label=label)]
    nrm = matrix.contact_frames(alpha, beta)[..., 2]
    out.append(ax.quiver(*p.T, *(0.35 * A * nrm).T, color=color, lw=1))
    if fingers:
        for arc in fingers_to_contacts(alpha, beta, A):
            out += ax.plot(*arc.T, color="C0", lw=4, alpha=0.7, solid_capstyle="round")
    return out


def convergence(logbook, ax=None, label="", color="C0", mean=True, optimum=None,
                ylabel="eta (m$^3$)", **line):
    """Best (and with ``mean`` the mean) fitness per generation of a DEAP ``logbook``.

    Parameters
    ----------
    logbook : deap.tools.Logbook
        The GA's (:attr:`softgrasp.grasp.ga.GAResult.logbook`).
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    label : str
        Names the best line (``None``: no legend entry).
    color : str
        The lines' colour.
    mean : bool
        Draw the mean fitness too (dotted).
    optimum : float, optional
        Drawn as a dashed line labelled "exact optimum" (the fitness' unit).
    ylabel : str
        The fitness axis' label (with its unit).
    **line
        Matplotlib options of both lines.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = axes(ax)
    gen = np.asarray(logbook.select("gen"))
    ax.plot(gen, logbook.select("max"), color=color, label=label, **line)
    if mean:
        ax.plot(gen, logbook.select("avg"), color=color, ls=":", label=f"{label} (mean)" if label else None,
                **line)
    if optimum is not None:
        ax.axhline(optimum, color="k", lw=0.8, ls="--", label="exact optimum")
    ax.set(xlabel="generation", ylabel=ylabel)
    return ax


__all__ = ["sphere_3d", "contacts_3d", "fingers_to_contacts", "grasp_3d", "convergence"]
