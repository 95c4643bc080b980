"""The explorer's 3D view: one figure kept between redraws, only the contacts and fingers redrawn.

Building a 3D figure costs about as much as drawing it, so :class:`GraspView` builds the axes and
the sphere once (again only when the radius changes) and, for each new grasp, removes the old
contacts, normals and fingers, draws the new ones and renders a PNG. The sphere has 16 bands pole to
pole (the book's figures 24): enough for a translucent ball, and a third of the drawing time.
``benchmarks/explore.py`` measures a redraw against building the figure anew.
"""

from __future__ import annotations

import io

from matplotlib.figure import Figure

from softgrasp.explore.model import Outcome
from softgrasp.viz import grasp as draw

FACETS = 16
"""Bands of the explorer's sphere, pole to pole."""


class GraspView:
    """A 3D view of a grasp that redraws only what changes: ``GraspView().png(outcome, radius)``.

    Parameters
    ----------
    dpi : int
        Resolution of the PNG (72: a 432 px square).

    Attributes
    ----------
    figure, ax
        The kept figure and its 3D axes (``None`` before the first :meth:`png`).
    drawn : list
        The artists of the grasp drawn last (removed at the next :meth:`png`).
    """

    def __init__(self, dpi: int = 72):
        self.dpi = int(dpi)
        self.figure = self.ax = None
        self._radius = None
        self.drawn = []

    def _axes(self, radius: float):
        if self.figure is None or radius != self._radius:
            self.figure = Figure(figsize=(6, 6))  # not pyplot's: no global state, closed with the view
            self.ax = self.figure.add_subplot(projection="3d")
            draw.sphere_3d(radius, self.ax, FACETS)
            self._radius, self.drawn = radius, []
        return self.ax

    def png(self, outcome: Outcome, radius: float) -> bytes:
        """The grasp of ``outcome`` on a sphere of ``radius`` (m) as PNG bytes; empty for a refusal.

        Parameters
        ----------
        outcome : Outcome
            What :func:`softgrasp.explore.model.evaluate` found.
        radius : float
            Sphere radius (m).

        Returns
        -------
        bytes
        """
        if outcome.message:
            return b""
        ax = self._axes(float(radius))
        for artist in self.drawn:
            artist.remove()
        self.drawn = draw.contacts_3d(outcome.alpha, outcome.beta, radius, ax)
        ax.set_title(f"eta = {outcome.eta:.3g} m$^3$")
        buf = io.BytesIO()
        self.figure.savefig(buf, format="png", dpi=self.dpi)
        return buf.getvalue()


def figure_png(outcome: Outcome, radius: float, dpi: int = 72) -> bytes:
    """The 3D view drawn from scratch (what :class:`GraspView` avoids repeating): PNG bytes, empty for a refusal.

    Parameters
    ----------
    outcome : Outcome
        What :func:`softgrasp.explore.model.evaluate` found.
    radius : float
        Sphere radius (m).
    dpi : int
        Resolution.

    Returns
    -------
    bytes
    """
    return GraspView(dpi).png(outcome, radius)


__all__ = ["FACETS", "GraspView", "figure_png"]
