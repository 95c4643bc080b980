"""The PneuNet finger's geometry, its section quadrature and its meshable mid-plane profile.

A finger (:class:`FingerGeometry`, SI units) of ``length`` x ``width`` x ``height``
lies on a thin strain-limiting bottom layer (``bottom_thickness``). Above the
layer, a silicone floor (``floor_thickness``, derived: what is left of the
height) carries ``n_chambers`` chambers at ``pitch``; each chamber unit is a
front wall, a cavity and a back wall (``wall_thickness``), under a roof
(``roof_thickness``), and neighbouring units are separated by a ``gap`` down to
the floor (half a gap on each side of each unit). The chambered span
``n_chambers * pitch`` is centred in the length; the rest are solid end caps.
The ``channel`` sets the cavity's ceiling along each chamber (the paper's
step-, sine- and ramp-function channels, Section 2.1), with ``xi`` in [0, 1]
along the cavity:

- ``step``: ``h(xi) = chamber_height`` (rectangular chambers),
- ``sine``: ``h(xi) = chamber_height sin(pi xi)`` (a half-sine ceiling),
- ``ramp``: ``h(xi) = chamber_height xi`` (a ceiling rising towards the tip, a vertical back wall).

**One outer contour for the three channels.** Every chamber unit is the same
rectangular block (the step finger's: its end faces and its top at ``height``);
only the cavity inside it changes with the channel. The roof is what lies between
the cavity's ceiling and the unit's top, so measured along the ceiling's normal it
is ``roof_thickness`` thick where the ceiling is highest and thicker elsewhere:
no roof or wall of any channel is thinner than ``min_wall_thickness`` (checked
at construction; :func:`thinnest_wall` measures it along the normal).
:meth:`FingerGeometry.section_nodes`
is the quadrature of the length-averaged section that the bending model of
:mod:`softgrasp.finger` integrates over; :meth:`FingerGeometry.profile` (:mod:`softgrasp.finger.profile`) returns the
longitudinal mid-plane section as polygons (silicone body, cavities, bottom layer)
for the finite-element chapter (:mod:`softgrasp.fem`) to mesh. The profile uses x
from base (0) to tip (L) and y up from the bottom face (the roof side is +y, i.e.
-z of Eq. (5)).

The defaults (100 x 20 x 18 mm, ten 9 mm chambers 12 mm tall, 1.5 mm walls, 2 mm
roof, 0.1 mm paper-like bottom layer) are a typical PneuNet finger (softgrasp's
choice: the paper gives no dimensions); with the paper's Yeoh values they bend
through about 10-32 deg over the paper's 25-80 kPa (Ecoflex 00-30 curls a full turn by 47 kPa).
:data:`SIZED` is a second, stronger geometry, sized (not measured) to the paper's
reported capacity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from softgrasp import validate
from softgrasp.finger.profile import FingerProfile, ceiling_shape

CHANNELS = ("step", "sine", "ramp")
"""Chamber ceiling shapes of Section 2.1: step-, sine- and ramp-function channels."""

N_HEIGHT = 6
"""Gauss-Legendre nodes per band in height."""

N_ALONG = 12
"""Gauss-Legendre nodes along a chamber (for the sine and ramp ceilings)."""

_GY, _WY = np.polynomial.legendre.leggauss(N_HEIGHT)
_GX, _WX = np.polynomial.legendre.leggauss(N_ALONG)
_XI = 0.5 * (_GX + 1.0)
_WXI = 0.5 * _WX


@dataclass(frozen=True)
class FingerGeometry(FingerProfile):
    """A PneuNet finger (all lengths in m). See the module docstring for the layout and the defaults.

    ``height`` is the total height, bottom layer included; the floor under the
    chambers is what is left, ``height - bottom_thickness - chamber_height - roof_thickness``,
    and must be positive. ``min_wall_thickness``: the thinnest silicone allowed between
    a cavity and the outside, measured along the normal (the roof and the end walls).
    """

    length: float = 0.100
    width: float = 0.020
    height: float = 0.018
    n_chambers: int = 10
    pitch: float = 0.009
    gap: float = 0.001
    chamber_height: float = 0.012
    wall_thickness: float = 0.0015
    roof_thickness: float = 0.002
    bottom_thickness: float = 0.0001
    channel: str = "step"
    min_wall_thickness: float = 0.001

    def __post_init__(self):
        for name in ("length", "width", "height", "pitch", "chamber_height", "wall_thickness",
                     "roof_thickness", "bottom_thickness", "min_wall_thickness"):
            object.__setattr__(self, name, validate.check("positive", getattr(self, name), name, scalar=True))
        object.__setattr__(self, "gap", validate.check("nonnegative", self.gap, "gap", scalar=True))
        object.__setattr__(self, "n_chambers", validate.integer("n_chambers", self.n_chambers, 1))
        validate.choice("channel", self.channel, CHANNELS)
        room = self.height - self.bottom_thickness - self.roof_thickness
        if not self.chamber_height < room:
            raise ValueError(f"chamber_height must be < height - bottom_thickness - roof_thickness = {room:g} m "
                             f"(the chamber must fit under the roof, above a floor), got {self.chamber_height:g}")
        if self.n_chambers * self.pitch > self.length * (1 + 1e-12):
            raise ValueError(f"pitch must be <= length / n_chambers = {self.length / self.n_chambers:g} m "
                             f"(the {self.n_chambers} chambers must fit in the length), got {self.pitch:g}")
        if not self.gap < self.pitch:
            raise ValueError(f"gap must be < pitch = {self.pitch:g} m, got {self.gap:g}")
        wmax = min(0.5 * (self.pitch - self.gap), 0.5 * self.width)
        if not self.wall_thickness < wmax:
            raise ValueError(f"wall_thickness must be < min((pitch - gap)/2, width/2) = {wmax:g} m "
                             f"(the chamber needs a cavity), got {self.wall_thickness:g}")
        for name in ("wall_thickness", "roof_thickness"):
            if getattr(self, name) < self.min_wall_thickness:
                raise ValueError(f"{name} must be >= min_wall_thickness = {self.min_wall_thickness:g} m "
                                 f"(the thinnest wall allowed), got {getattr(self, name):g}")

    # derived sizes
    @property
    def floor_thickness(self) -> float:
        """Silicone between the bottom layer and the chambers (m)."""
        return self.height - self.bottom_thickness - self.chamber_height - self.roof_thickness

    @property
    def floor_top(self) -> float:
        """Height of the chambers' floor above the finger's bottom face (m)."""
        return self.bottom_thickness + self.floor_thickness

    @property
    def neutral_axis(self) -> float:
        """Height of the neutral axis: the bottom layer's mid-plane (m)."""
        return 0.5 * self.bottom_thickness

    @property
    def cavity_length(self) -> float:
        """Inner length of a chamber along the finger (m)."""
        return self.pitch - self.gap - 2.0 * self.wall_thickness

    @property
    def cavity_width(self) -> float:
        """Inner width of a chamber (m)."""
        return self.width - 2.0 * self.wall_thickness

    @property
    def cap_length(self) -> float:
        """Length of each solid end cap (m)."""
        return 0.5 * (self.length - self.n_chambers * self.pitch)

    def cavity_height(self, xi) -> np.ndarray:
        """Cavity height (m) at ``xi`` in [0, 1] along a chamber (the channel's profile).

        Parameters
        ----------
        xi : array_like
            Position along the cavity, from its base end (0) to its tip end (1).

        Returns
        -------
        numpy.ndarray
            ``chamber_height`` times :func:`~softgrasp.finger.profile.ceiling_shape` (m).

        Raises
        ------
        ParameterError
            ``xi`` outside ``[0, 1]``.
        """
        xi = validate.in_range("xi", xi, 0.0, 1.0)
        return self.chamber_height * ceiling_shape(self.channel, xi)

    def cavity_area(self) -> float:
        """Mean cavity cross-section over a chamber (m^2)."""
        mean = {"step": 1.0, "sine": 2.0 / math.pi, "ramp": 0.5}[self.channel]
        return self.cavity_width * self.chamber_height * mean

    def pressure_arm(self) -> float:
        """``m_p`` (m^3): the length-averaged first moment of the cavity sections about the neutral axis.

        Pressure times ``m_p`` is the pressure's bending moment (softgrasp model).
        """
        h, d = self.chamber_height, self.floor_top - self.neutral_axis
        per = {"step": h * d + h * h / 2,  # int_0^1 h (d + h/2) dxi, closed form per channel
               "sine": 2 * h * d / math.pi + h * h / 4,
               "ramp": h * d / 2 + h * h / 6}[self.channel]
        return self.n_chambers * self.cavity_length * self.cavity_width * per / self.length

    def top_fibre(self) -> float:
        """Largest height of silicone above the neutral axis (m): the outermost fibre."""
        return self.height - self.neutral_axis

    def with_(self, **changes) -> "FingerGeometry":
        """A copy with some fields changed (validated again).

        Parameters
        ----------
        **changes
            Fields and their new values (m for lengths; ``channel``, ``n_chambers`` as at construction).

        Returns
        -------
        FingerGeometry

        Raises
        ------
        ValueError
            A field the construction refuses (it names the field and its bound).
        """
        return replace(self, **changes)

    def with_units(self, n: int) -> "FingerGeometry":
        """The finger cut to its first ``n`` chamber units: the same caps, pitch and section, ``n`` chambers.

        Parameters
        ----------
        n : int
            Chamber units, 1 to ``n_chambers``.

        Returns
        -------
        FingerGeometry
            ``n_chambers = n`` and ``length = 2 * cap_length + n * pitch`` (m).
        """
        n = validate.integer("units", n, 1, self.n_chambers)
        return replace(self, n_chambers=n, length=2.0 * self.cap_length + n * self.pitch)

    # the section's quadrature (softgrasp model)
    def _bands(self):
        """(y0, y1, width * length fraction) of every band of silicone above the bottom layer."""
        L, w, n = self.length, self.width, self.n_chambers
        yf, H, tw = self.floor_top, self.height, self.wall_thickness
        bands = [(self.bottom_thickness, yf, w),  # floor, the whole length
                 (yf, H, w * 2 * self.cap_length / L),  # end caps, solid
                 (yf, H, w * n * 2 * tw / L)]  # front and back walls, the unit's full height
        frac = n * self.cavity_length / L
        if self.channel == "step":  # a constant ceiling needs one section
            xi, wxi = np.array([0.5]), np.array([1.0])
        else:
            xi, wxi = _XI, _WXI
        h = self.chamber_height * ceiling_shape(self.channel, xi)
        for hk, wk in zip(h, wxi):
            bands.append((yf, yf + hk, 2 * tw * frac * wk))  # side walls beside the cavity
            bands.append((yf + hk, H, w * frac * wk))  # the roof over the cavity, up to the unit's top
        return bands

    def section_nodes(self) -> tuple[np.ndarray, np.ndarray]:
        """Quadrature of the averaged section: heights ``s`` above the neutral axis (m) and weights (m^2).

        ``sum(weights * f(s))`` approximates ``(1/L) int int f(s) b(x, s) ds dx`` over the silicone.
        """
        s, wq = [], []
        yn = self.neutral_axis
        for y0, y1, bw in self._bands():
            half = 0.5 * (y1 - y0)
            s.append(y0 + half * (_GY + 1.0) - yn)
            wq.append(bw * half * _WY)
        return np.concatenate(s), np.concatenate(wq)


def thinnest_wall(geometry: FingerGeometry, n: int = 400) -> float:
    """The thinnest silicone between a cavity and the outside of its unit (m), along the normal.

    The smallest distance from the cavity's boundary (its ceiling sampled at ``n``
    points) to the unit's outer faces: its top at ``height`` and its end faces.

    Parameters
    ----------
    geometry : FingerGeometry
        The finger.
    n : int
        Intervals of the ceiling's sampling, ``>= 2``.

    Returns
    -------
    float
        The thinnest wall (m): no less than ``min_wall_thickness``, which construction checks.

    Raises
    ------
    ParameterError
        ``n`` not a whole number ``>= 2``.
    """
    g = geometry
    xi = np.linspace(0.0, 1.0, validate.integer("n", n, 2) + 1)
    x = 0.5 * g.gap + g.wall_thickness + xi * g.cavity_length  # the cavity in the unit's frame
    y = g.floor_top + g.chamber_height * ceiling_shape(g.channel, xi)
    x1 = g.pitch - 0.5 * g.gap
    return float(min(np.min(g.height - y), np.min(x - 0.5 * g.gap), np.min(x1 - x)))


SIZED = {"width": 0.040, "height": 0.024, "chamber_height": 0.017}
"""A stronger finger (:class:`FingerGeometry` fields changed from the defaults, m), **sized, not measured**.

40 mm wide, 24 mm tall, 17 mm chambers (all else as the default): chosen with the
analytical finger of :mod:`softgrasp.finger` so that at Table 2's contacts on the
54 mm sphere, with the rig's 5 deg outward tilt, it reaches about 3.5 N within
100 kPa: enough for four fingers to hold the paper's heaviest sphere, 600 g, at
mu = 0.5 near the paper's top pressure of 80 kPa. The default finger reaches about
0.84 N there and holds only up to about 150 g. The rig chapters and the channel
chapter use this one geometry."""

__all__ = ["CHANNELS", "N_HEIGHT", "N_ALONG", "FingerGeometry", "thinnest_wall", "SIZED"]
