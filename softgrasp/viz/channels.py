"""The channel chapter's figures (Figs. 2-5 and the checks), each one call returning its figure.

Built on :mod:`softgrasp.viz.fem` (deformed sections, curves over pressure) and
:mod:`softgrasp.viz.finger` (the section's outline), in :mod:`softgrasp.viz.style`'s text
column: at most 7.5 in wide, no text below 9 pt; panels are stacked, not squeezed side by
side. Inputs are :func:`softgrasp.studies.channels.collect`'s runs and
:func:`softgrasp.studies.channel_report.digest`'s digest. Lengths in mm, stresses in MPa,
angles in degrees, forces in N.
"""

from __future__ import annotations

import numpy as np

from softgrasp.fem import compare
from softgrasp.fem import mesh as fmesh
from softgrasp.finger.geometry import CHANNELS, FingerGeometry, thinnest_wall
from softgrasp.finger.model import finger_model
from softgrasp.viz import fem, finger, style

ANGLE_TOP = 380.0
"""Top of the tip-rotation axes (deg): a full turn and a little more (past it the plane-strain bound curls off
the page)."""


def profiles(mesh_size: float = 2e-3):
    """The three channels' sections as meshed (fillets included), stacked, clamp drawn.

    Parameters
    ----------
    mesh_size : float
        Element size (m) of the drawn mesh's outline.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = style.figure(3, 1, height=5.4, sharex=True)
    for ax, ch in zip(axes, CHANNELS):
        g = FingerGeometry(channel=ch)
        finger.profile(g, ax=ax, clamp=True, polygons=fmesh.mesh_finger(g, mesh_size).polygons,
                       title=f"{ch} channel: thinnest wall {thinnest_wall(g) * 1e3:.2f} mm")
    fig.tight_layout()
    return fig


def sections(by_channel: dict, vmax: float, title: str, missing: str):
    """Each channel's deformed section at its first step, one colour scale, stacked.

    Parameters
    ----------
    by_channel : dict
        Runs keyed by channel.
    vmax : float
        Top of the colour scale (MPa).
    title : str
        Each panel's title, formatted with ``channel``.
    missing : str
        The title of a panel whose run did not reach its load, formatted with ``channel``.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = style.figure(len(by_channel), 1, height=2.35 * len(by_channel), layout="constrained")
    art = None
    for ax, (ch, res) in zip(np.atleast_1d(axes), by_channel.items()):
        if res["fields"]:
            art = fem.deformed(res, 0, vmax=vmax, title=title.format(channel=ch), ax=ax).collections[0]
        else:
            ax.set_title(missing.format(channel=ch))
            ax.axis("off")
    if art is not None:
        fig.colorbar(art, ax=axes, label="von Mises (MPa)", shrink=0.8)
    return fig


def mullins(results, preconditioning):
    """Fig. 5: the finger without and with the Mullins effect (``results``: the two runs, virgin first), stacked,
    on one colour scale.

    Parameters
    ----------
    results : sequence of dict
        The chapter's ``mullins`` runs: virgin, then preconditioned.
    preconditioning : float
        The pressure (Pa) the softened finger was ventilated to first.

    Returns
    -------
    matplotlib.figure.Figure
    """
    virgin, soft = results
    return sections({"without Mullins": virgin, f"with Mullins (after {preconditioning / 1e3:g} kPa)": soft},
                    fem.stress_scale((virgin, soft)), "30 kPa, {channel}", "{channel}: not reached")


def pressure_curves(runs: dict):
    """Fig. 3: the converged peak stress (top) and the tip rotation (bottom) against pressure.

    The side-walls fingers as lines with markers, the plane-strain bound dashed and pale, the
    analytical finger dotted.

    Parameters
    ----------
    runs : dict
        The chapter's runs by group (``channels``, ``plane_strain``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    pressures = [25e3, 45e3, 65e3, 75e3, 80e3]
    analytical = [compare.analytical_rows(ch, pressures) for ch in CHANNELS]
    fig, (a, b) = style.figure(2, 1, height=6.4, layout="constrained")
    fem.curves(runs["channels"], "stress_mpa", "converged peak von Mises (MPa)", ax=a)
    fem.curves(runs["channels"], "bending_angle_deg", "tip rotation (deg)", ax=b,
               bound=runs["plane_strain"], analytical=analytical)
    a.set_title("Fig. 3a: stress (side walls)")
    b.set_title("Fig. 3b: bending angle")
    b.set_ylim(0, ANGLE_TOP)
    b.legend(ncol=3, loc="center right", bbox_to_anchor=(1.0, 0.32))  # between the fingers and the analytical lines
    return fig


def convergence(d: dict):
    """The convergence study: tip rotation (top) and the raw and converged peaks (bottom) over element size.

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s digest.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, (a, b) = style.figure(2, 1, height=5.6, layout="constrained", sharex=True)
    for rf, lab in ((0.3, "0.3 mm fillets"), (0.0, "sharp corners")):
        pts = [r for r in d["convergence"] if abs(r["fillet_mm"] - rf) < 1e-9 and r["reached"]]
        h = [r["mesh_mm"] for r in pts]
        a.plot(h, [r["bending_angle_deg"] for r in pts], "o-", label=lab)
        b.plot(h, [r["max_von_mises_mpa"] for r in pts], "o-", label=f"raw, {lab}")
        b.plot(h, [r["stress_mpa"] for r in pts], "s--", label=f"converged, {lab}")
    a.set_ylabel("tip rotation at 25 kPa (deg)")
    b.set_ylabel("von Mises at 25 kPa (MPa)")
    b.set_xlabel("element size (mm)")
    a.invert_xaxis()
    a.legend()
    b.legend(ncol=2)
    return fig


def open_channel(feed: float, mesh_size: float = 2e-3):
    """The step finger's section with an open feed channel of height ``feed`` (m) through the floor.

    Parameters
    ----------
    feed : float
        The feed channel's height (m).
    mesh_size : float
        Element size (m) of the drawn mesh's outline.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = style.figure(1, 1, height=2.6)
    g = FingerGeometry()
    finger.profile(g, ax=ax, clamp=True, polygons=fmesh.mesh_finger(g, mesh_size, feed_channel=feed).polygons,
                   title=f"step channel with a {feed * 1e3:g} mm open feed channel through the floor")
    fig.tight_layout()
    return fig


def calibration(d: dict, step_sw: dict, step_ps: dict):
    """The step finger's tip rotation over pressure: side walls, plane strain, analytical and calibrated.

    Parameters
    ----------
    d : dict
        The digest (its ``calibration``).
    step_sw, step_ps : dict
        The step channel's side-walls and plane-strain runs.

    Returns
    -------
    matplotlib.figure.Figure
    """
    factor = d["calibration"]["factor"]
    cal = finger_model("paper", "step", factor)
    P = np.linspace(0.0, 80e3, 81)
    fig, ax = style.figure(1, 1, height=3.8, layout="constrained")
    for res, mark, lab in ((step_sw, "o", "finite element, side walls"), (step_ps, "x", "finite element, plane strain")):
        ok = [r for r in res["rows"] if r["reached"]]
        ax.plot([r["pressure_kpa"] for r in ok], [r["bending_angle_deg"] for r in ok], mark, label=lab)
    ax.plot(P / 1e3, np.degrees(finger_model("paper", "step", 1.0).bending_angle(P)), "--", label="analytical finger")
    Pc = P[P <= cal.max_pressure]
    ax.plot(Pc / 1e3, np.degrees(cal.bending_angle(Pc)), "-", label=f"calibrated (stiffness x {factor:.3f})")
    ax.set_xlabel("pressure (kPa)")
    ax.set_ylabel("tip rotation (deg)")
    ax.set_ylim(0, ANGLE_TOP)
    ax.legend()
    return fig


def blocked(d: dict):
    """The blocked tip force over pressure, finite element (side walls) and analytical.

    Parameters
    ----------
    d : dict
        The digest (its ``blocked``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    b = d["blocked"]
    ok = [r for r in b["rows"] if r["reached"]]
    fig, ax = style.figure(1, 1, height=3.4, layout="constrained")
    ax.plot([r["pressure_kpa"] for r in ok], [r["blocked_force_n"] for r in ok], "o-",
            label="finite element, side walls (tip held in y)")
    ax.plot(list(b["analytical_n"]), list(b["analytical_n"].values()), "--", label="analytical (P m_p / L)")
    ax.set_xlabel("pressure (kPa)")
    ax.set_ylabel("blocked tip force (N)")
    ax.legend()
    return fig


__all__ = ["ANGLE_TOP", "profiles", "sections", "mullins", "pressure_curves", "convergence", "open_channel", "calibration",
           "blocked"]
