"""The finger's longitudinal mid-plane section as polygons: the outline the finite-element meshes are built on.

:class:`FingerProfile` gives :class:`softgrasp.finger.geometry.FingerGeometry` its
:meth:`~FingerProfile.profile`: the silicone body (every chamber unit the same block, one
outer contour for the three channels), the cavities under each channel's ceiling
(:func:`ceiling_shape`: step, half-sine or ramp, Section 2.1) and the bottom layer, as
counter-clockwise polygons in a :class:`Profile`. A curved ceiling is sampled evenly or by
its turning, so that a tall sine chamber's crown is resolved. x runs from the base (0) to
the tip (L), y up from the bottom face (m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from softgrasp import validate


def ceiling_shape(channel: str, xi):
    """Cavity height over ``chamber_height`` at ``xi`` in [0, 1] along the chamber: the channel's ceiling.

    Parameters
    ----------
    channel : str
        ``step`` (1), ``sine`` (``sin(pi xi)``) or ``ramp`` (``xi``, rising towards the tip); unchecked.
    xi : array_like
        Position along the cavity, 0 at its base end, 1 at its tip end; unchecked.

    Returns
    -------
    numpy.ndarray
        The dimensionless ceiling height, of the shape of ``xi``.
    """
    xi = np.asarray(xi, dtype=float)
    if channel == "step":
        return np.ones_like(xi)
    if channel == "sine":
        return np.sin(np.pi * xi)
    return xi


@dataclass(frozen=True)
class Profile:
    """Longitudinal mid-plane section of a finger, as polygons (m), for meshing.

    ``body``: the silicone's outer boundary, counter-clockwise, x from base (0) to tip
    (L), y up from the finger's bottom face; it sits on ``bottom_layer``
    (``[0, L] x [0, bottom_thickness]``, counter-clockwise). ``cavities``: one
    counter-clockwise polygon per chamber, strictly inside ``body``; the pressure acts
    on their boundaries. The feed channel that connects the chambers (it runs through
    the floor, off the mid-plane) is not drawn.
    """

    body: np.ndarray
    cavities: tuple
    bottom_layer: np.ndarray

    @staticmethod
    def area(polygon) -> float:
        """Signed area of a polygon (m^2; > 0 counter-clockwise), by the shoelace formula.

        Parameters
        ----------
        polygon : array_like
            Vertices (m), shape ``(n, 2)``, open (the last joins the first).
        """
        x, y = np.asarray(polygon, dtype=float).T
        return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))

    @property
    def silicone_area(self) -> float:
        """Area of silicone in the section (m^2): the body less its cavities."""
        return self.area(self.body) - sum(self.area(c) for c in self.cavities)


class FingerProfile:
    """The profile method of :class:`~softgrasp.finger.geometry.FingerGeometry` (it supplies the dimensions)."""

    def profile(self, n_per_chamber: int = 24, max_turn: float | None = None,
                max_chord: float | None = None) -> Profile:
        """The longitudinal mid-plane section as polygons (m), see :class:`Profile`.

        ``n_per_chamber`` points, even in ``xi``, sample a curved ceiling (sine); straight
        ones need none. With ``max_turn`` (rad) the curve is sampled by its turning
        instead: each chord turns by at most ``max_turn`` and is at most ``max_chord``
        (m) long, so the sharply curved crown of a tall sine chamber is resolved (the
        finite-element mesh asks for this).

        Parameters
        ----------
        n_per_chamber : int
            Intervals of a sine ceiling, even in ``xi``, >= 2 (without ``max_turn``).
        max_turn : float, optional
            Largest turn of the sine ceiling's tangent over one chord (rad), in ``[1e-3, 1]``.
        max_chord : float, optional
            Longest chord with ``max_turn`` (m), > 0; default the ``pitch``.

        Returns
        -------
        Profile
            Body, cavities (one per chamber) and bottom layer (m).

        Raises
        ------
        ParameterError
            ``n_per_chamber``, ``max_turn`` or ``max_chord`` out of range.
        """
        n_pts = validate.integer("n_per_chamber", n_per_chamber, 2)
        if max_turn is not None:
            max_turn = float(validate.in_range("max_turn", max_turn, 1e-3, 1.0, "rad"))
            max_chord = float(validate.positive("max_chord", max_chord if max_chord is not None else self.pitch))
        L, tb, H = self.length, self.bottom_thickness, self.height
        yf, tw, hc = self.floor_top, self.wall_thickness, self.chamber_height
        top = [(0.0, H), (self.cap_length, H)]
        cavities = []
        for i in range(self.n_chambers):
            x0 = self.cap_length + i * self.pitch + 0.5 * self.gap
            x1 = x0 + self.pitch - self.gap
            c0, c1 = x0 + tw, x1 - tw
            if self.gap > 0:
                top += [(x0 - 0.5 * self.gap, yf), (x0, yf)]
            top += [(x0, H), (x1, H)]  # every unit the same block: one outer contour for the channels
            if self.gap > 0:
                top += [(x1, yf), (x1 + 0.5 * self.gap, yf)]
            if self.channel != "sine":
                xi = np.array([0.0, 1.0])
            elif max_turn is None:
                xi = np.linspace(0.0, 1.0, n_pts + 1)
            else:
                xi = _sample_by_turning(c1 - c0, hc, max_turn, max_chord)
            xs = c0 + xi * (c1 - c0)
            hs = hc * ceiling_shape(self.channel, xi)
            # cavity, counter-clockwise: along the floor, then back under the ceiling
            ceiling = [(x, yf + h) for x, h in zip(xs[::-1], hs[::-1]) if h > 1e-12 * hc]
            cavities.append(_clean([(c0, yf), (c1, yf)] + ceiling))
        top += [(L - self.cap_length, H), (L, H)]
        body = [(0.0, tb), (L, tb)] + top[::-1]
        bottom = np.array([(0.0, 0.0), (L, 0.0), (L, tb), (0.0, tb)])
        return Profile(body=_clean(body), cavities=tuple(cavities), bottom_layer=bottom)


def _sample_by_turning(length, height, max_turn, max_chord, n_dense=4000) -> np.ndarray:
    """Parameters ``xi`` in [0, 1] along the half-sine ceiling ``(length xi, height sin(pi xi))``.

    Walks a dense sampling and starts a new chord when the tangent has turned by
    ``max_turn`` (rad) or the chord has reached ``max_chord`` (m) since the last kept point.
    """
    xi = np.linspace(0.0, 1.0, n_dense + 1)
    x, y = length * xi, height * np.sin(np.pi * xi)
    phi = np.arctan2(height * np.pi * np.cos(np.pi * xi), length)  # tangent direction
    keep, last = [0], 0
    for i in range(1, n_dense):
        if abs(phi[i] - phi[last]) >= max_turn or np.hypot(x[i] - x[last], y[i] - y[last]) >= max_chord:
            keep.append(i)
            last = i
    keep.append(n_dense)
    return xi[keep]


def _clean(points) -> np.ndarray:
    """Drop consecutive duplicate vertices and collinear middles of a closed polygon."""
    pts = [np.asarray(p, dtype=float) for p in points]
    out = []
    for p in pts:
        if not out or np.hypot(*(p - out[-1])) > 1e-12:
            out.append(p)
    if len(out) > 1 and np.hypot(*(out[0] - out[-1])) <= 1e-12:
        out.pop()
    keep = []
    n = len(out)
    for i in range(n):
        a, b, c = out[i - 1], out[i], out[(i + 1) % n]
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if abs(cross) > 1e-18:
            keep.append(b)
    return np.array(keep)


__all__ = ["FingerProfile", "Profile", "ceiling_shape"]
