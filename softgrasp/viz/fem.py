"""Drawings of the finite-element channel chapter: deformed meshes coloured by stress, curves over pressure.

The ax convention of :mod:`softgrasp.viz` (data first, ``ax=None`` a new figure, the axes
returned); :func:`deformed`'s stress colouring is the axes' first collection
(``ax.collections[0]``, for a colour bar); the section itself is
:func:`softgrasp.viz.finger.profile`. Lengths in mm, stresses in MPa.
"""

from __future__ import annotations

import numpy as np

from softgrasp.viz.axes import axes

COLOURS = {"step": "tab:blue", "sine": "tab:orange", "ramp": "tab:green"}


def _section_frame(ax, title):
    """Equal aspect, lengths in mm and the title: the frame of every section drawing here."""
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    if title:
        ax.set_title(title)
    return ax


def deformed(result, index=0, vmax=None, cmap="viridis", title=None, ax=None):
    """The deformed mesh of ``result["fields"][index]`` coloured by element von Mises stress.

    The side walls (if modelled: out-of-plane layers over the cavities) are drawn pale grey,
    without a stress colour (their fitted stiffness makes their strain no wall's); the bottom
    layer as lines.

    Parameters
    ----------
    result : dict
        One finite-element run (:func:`softgrasp.fem.study.run`): its ``mesh`` and ``fields``
        (points in m, stresses in Pa).
    index : int
        Which field (pressure step).
    vmax : float, optional
        Top of the colour scale (MPa; default the silicone's 99 % quantile).
    cmap : str
        The colour map.
    title : str, optional
        The axes' title.
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on (lengths in mm).
    """
    ax = axes(ax, figsize=(7.5, 3))
    f = result["fields"][index]
    tri = np.asarray(result["mesh"]["triangles"]).T
    pts = np.asarray(f["points"]) * 1e3
    vm = np.asarray(f["von_mises"]) / 1e6
    ns = result["mesh"].get("n_silicone", len(vm))
    nw = result["mesh"].get("n_side", 0)
    top = vmax if vmax is not None else float(np.quantile(vm[:ns], 0.99))
    ax.tripcolor(pts[0], pts[1], tri[:ns], facecolors=vm[:ns], cmap=cmap, vmin=0.0, vmax=top, shading="flat")
    if nw:
        ax.tripcolor(pts[0], pts[1], tri[ns:ns + nw], facecolors=np.zeros(nw), cmap="Greys", vmin=0.0, vmax=1.0,
                     shading="flat", alpha=0.15)
    ax.triplot(pts[0], pts[1], tri[ns + nw:], color="k", lw=0.6)
    return _section_frame(ax, title)


def stress_scale(results, index=0, quantile=0.99) -> float:
    """A common top of the colour scale of :func:`deformed` drawings of several ``results``.

    The largest ``quantile`` of the silicone's element stresses (the stiff bottom layer, an order
    of magnitude above, would wash the silicone out).

    Parameters
    ----------
    results : list of dict
        Finite-element runs.
    index : int
        Which field of each.
    quantile : float
        The quantile, in ``[0, 1]``.

    Returns
    -------
    float
        The top (MPa); 1 when no run has that field.
    """
    tops = [float(np.quantile(np.asarray(r["fields"][index]["von_mises"])[: r["mesh"].get("n_silicone")], quantile))
            for r in results if len(r["fields"]) > index]
    return max(tops, default=1e6) / 1e6


def curves(results, key, ylabel, analytical=None, style="-o", ax=None, label="", bound=None):
    """``key`` of every reached row against pressure, one line per channel.

    Parameters
    ----------
    results : list of dict
        Finite-element runs, each with its ``rows`` (``pressure_kpa``, ``channel``, ``key``).
    key : str
        The row's value to draw.
    ylabel : str
        Its axis label (with its unit).
    analytical : list of list of dict, optional
        Rows of the analytical finger per channel, drawn dotted.
    style : str
        The matplotlib format of the finite-element lines.
    ax : matplotlib.axes.Axes, optional
        Where to draw (``None``: a new figure).
    label : str
        Appended to each channel's name in the legend.
    bound : list of dict, optional
        More runs drawn dashed and pale, labelled "(plane strain)" (the soft bound).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = axes(ax)
    for group, st, alpha, suffix in ((results, style, 1.0, label), (bound or [], "--", 0.55, " (plane strain)")):
        for res in group:
            rows = [r for r in res["rows"] if r.get("reached", True) and r[key] is not None]
            if not rows:
                continue
            ch = rows[0]["channel"]
            ax.plot([r["pressure_kpa"] for r in rows], [r[key] for r in rows], st, color=COLOURS[ch],
                    alpha=alpha, label=f"{ch}{suffix}", ms=4)
    for rows in analytical or []:
        ch = rows[0]["channel"]
        ok = [r for r in rows if r.get("reached", True)]
        ax.plot([r["pressure_kpa"] for r in ok], [r[key] for r in ok], ":", color=COLOURS[ch],
                label=f"{ch} (analytical)")
    ax.set_xlabel("pressure (kPa)")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=9)
    return ax


__all__ = ["COLOURS", "deformed", "stress_scale", "curves"]
