"""The grasped objects: a sphere, an upright cylinder and an upright cuboid, as signed distance functions.

Each object is centred on its own frame's origin (``z`` up; the cylinder and the cuboid
stand upright) and answers what the hand's contact search asks of it: its signed distance
``sdf(x)`` (m, < 0 inside), its ``volume`` (m^3) and its ``half_width`` (m, from the axis to
the face the fingers meet). :func:`normals` differentiates any of them;
:func:`same_volume_shapes` gives the three of one volume (Section 4.3, Fig. 16). Where an
object sits in the hand is a :class:`softgrasp.rig.placement.Pose`. SI units (m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from softgrasp import validate


@dataclass(frozen=True)
class Sphere:
    """A sphere of ``radius`` (m), centred on its frame's origin."""

    radius: float

    def __post_init__(self):
        object.__setattr__(self, "radius", validate.check("positive", self.radius, "radius", scalar=True))

    name = "sphere"

    @property
    def volume(self) -> float:
        """``4/3 pi r^3`` (m^3)."""
        return 4.0 / 3.0 * math.pi * self.radius ** 3

    @property
    def half_width(self) -> float:
        """Horizontal distance (m) from the axis to the face the fingers meet at the contact height."""
        return self.radius

    def sdf(self, x):
        """Signed distance (m) of points ``x`` in the object frame: ``|x| - r``, < 0 inside.

        Parameters
        ----------
        x : array_like
            Points (m), shape ``(..., 3)``, in the object frame.

        Returns
        -------
        numpy.ndarray
            Distances (m), shape ``x.shape[:-1]``.
        """
        return np.linalg.norm(x, axis=-1) - self.radius


@dataclass(frozen=True)
class Cylinder:
    """An upright cylinder of ``radius`` and ``height`` (m), centred on its frame's origin."""

    radius: float
    height: float

    def __post_init__(self):
        object.__setattr__(self, "radius", validate.check("positive", self.radius, "radius", scalar=True))
        object.__setattr__(self, "height", validate.check("positive", self.height, "height", scalar=True))

    name = "cylinder"

    @property
    def volume(self) -> float:
        """``pi r^2 h`` (m^3)."""
        return math.pi * self.radius ** 2 * self.height

    def sdf(self, x):
        """Exact signed distance (m) to the cylinder's mantle, caps and rims; < 0 inside.

        Parameters
        ----------
        x : array_like
            Points in the object frame (m, axis along ``z``), shape ``(..., 3)``.

        Returns
        -------
        numpy.ndarray
            Shape ``x.shape[:-1]`` (m).
        """
        x = np.asarray(x, dtype=float)
        d = np.stack([np.hypot(x[..., 0], x[..., 1]) - self.radius, np.abs(x[..., 2]) - 0.5 * self.height], -1)
        return np.minimum(d.max(-1), 0.0) + np.linalg.norm(np.maximum(d, 0.0), axis=-1)

    @property
    def half_width(self) -> float:
        """The radius (m): the mantle is where the fingers meet it."""
        return self.radius


@dataclass(frozen=True)
class Cuboid:
    """An upright cuboid of ``width`` (x), ``depth`` (y) and ``height`` (z) (m), centred on its frame's origin."""

    width: float
    depth: float
    height: float

    def __post_init__(self):
        for name in ("width", "depth", "height"):
            object.__setattr__(self, name, validate.check("positive", getattr(self, name), name, scalar=True))

    name = "cuboid"

    @property
    def volume(self) -> float:
        """Width times depth times height (m^3)."""
        return self.width * self.depth * self.height

    @property
    def half_width(self) -> float:
        """Half the narrower side (m): the nearest face to the axis."""
        return 0.5 * min(self.width, self.depth)

    def sdf(self, x):
        """Exact signed distance (m) to the box's faces, edges and corners (unrotated); < 0 inside.

        Parameters
        ----------
        x : array_like
            Points in the object frame, its axes along the box's edges (m), shape ``(..., 3)``.

        Returns
        -------
        numpy.ndarray
            Shape ``x.shape[:-1]`` (m).
        """
        q = np.abs(np.asarray(x, dtype=float)) - 0.5 * np.array([self.width, self.depth, self.height])
        return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(-1), 0.0)


def same_volume_shapes(volume: float, cylinder_aspect: float = 1.0, cuboid_aspect: float = 1.0) -> dict:
    """Sphere, upright cylinder and square cuboid of the same ``volume`` (m^3).

    The paper says only "the same weight and volume" (Section 4.3, Fig. 16): the proportions
    are softgrasp's assumption, ``height = cylinder_aspect * diameter`` for the cylinder and
    ``height = cuboid_aspect * side`` on a square base for the cuboid (1 and 1: as tall as wide).

    Parameters
    ----------
    volume : float
        The common volume (m^3), > 0.
    cylinder_aspect : float
        The cylinder's height over its diameter, > 0.
    cuboid_aspect : float
        The cuboid's height over its side, > 0.

    Returns
    -------
    dict
        ``{"sphere": Sphere, "cylinder": Cylinder, "cuboid": Cuboid}``.

    Raises
    ------
    ParameterError
        A value not positive or not finite.
    """
    v = validate.check("positive", volume, "volume", scalar=True)
    ca = validate.check("positive", cylinder_aspect, "cylinder_aspect", scalar=True)
    qa = validate.check("positive", cuboid_aspect, "cuboid_aspect", scalar=True)
    r_cyl = (v / (2.0 * math.pi * ca)) ** (1.0 / 3.0)
    side = (v / qa) ** (1.0 / 3.0)
    return {"sphere": Sphere((3.0 * v / (4.0 * math.pi)) ** (1.0 / 3.0)),
            "cylinder": Cylinder(r_cyl, 2.0 * ca * r_cyl),
            "cuboid": Cuboid(side, side, qa * side)}


def normals(obj, x, h: float = 1e-7):
    """Outward unit normals (..., 3) of ``obj`` at points ``x`` (object frame), by central differences of its sdf.

    Parameters
    ----------
    obj : Sphere, Cylinder or Cuboid
        Any object with an ``sdf``.
    x : array_like
        Points on or near its surface (m, object frame), shape ``(..., 3)``.
    h : float
        The difference step (m); on an edge or a corner the normal bisects the faces' normals.

    Returns
    -------
    numpy.ndarray
        Unit vectors, shape ``x.shape``.
    """
    x = np.asarray(x, dtype=float)
    g = np.stack([obj.sdf(x + h * e) - obj.sdf(x - h * e) for e in np.eye(3)], -1)
    return g / np.linalg.norm(g, axis=-1, keepdims=True)


__all__ = ["Sphere", "Cylinder", "Cuboid", "same_volume_shapes", "normals"]
