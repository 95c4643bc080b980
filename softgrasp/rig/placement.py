"""Where the object sits in the hand: its pose, and the hand's placements for a sphere and any object.

A :class:`Pose` is the object's centre in the hand frame (m) and its yaw about the vertical
(rad). :class:`HandPlacement` gives :class:`softgrasp.rig.hand.Hand` its placement methods:
the hand whose tips touch a sphere tangentially at a contact angle (the design of Table 2's
hand), the sphere's pose for those contacts, and the centred pose at which a finger first
touches any object at a chosen height (the other shapes of Fig. 16). The frames and the
contact model are :mod:`softgrasp.rig.hand`'s. SI units (m, rad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from softgrasp import validate


@dataclass(frozen=True)
class Pose:
    """The object's centre in the hand frame (m) and its yaw about the vertical (rad)."""

    x: float = 0.0
    y: float = 0.0
    z: float = -0.1
    yaw: float = 0.0

    def __post_init__(self):
        for name in ("x", "y", "z", "yaw"):
            object.__setattr__(self, name, validate.check("finite", getattr(self, name), name, scalar=True))

    def to_object(self, p):
        """Hand-frame points ``p`` (..., 3) in the object frame: shifted to its centre, turned back by its yaw.

        Parameters
        ----------
        p : array_like
            Points in the hand frame (m), shape ``(..., 3)``.

        Returns
        -------
        numpy.ndarray
            The same points in the object frame (m), shape ``p.shape``.
        """
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        d = np.asarray(p, dtype=float) - np.array([self.x, self.y, self.z])
        return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1], d[..., 2]], -1)

    def to_hand_vector(self, v):
        """Object-frame vectors ``v`` (..., 3) in the hand frame: turned by the yaw, not shifted.

        Parameters
        ----------
        v : array_like
            Directions in the object frame (a normal, a force), shape ``(..., 3)``, any unit.

        Returns
        -------
        numpy.ndarray
            In the hand frame, same unit and shape.
        """
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        v = np.asarray(v, dtype=float)
        return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1], v[..., 2]], -1)

    def moved(self, dx=0.0, dy=0.0, dz=0.0, dyaw=0.0) -> "Pose":
        """This pose shifted by ``(dx, dy, dz)`` (m, hand frame) and turned by ``dyaw`` (rad).

        Parameters
        ----------
        dx, dy, dz : float
            The shift of the centre (m).
        dyaw : float
            The extra yaw (rad).

        Returns
        -------
        Pose
        """
        return Pose(self.x + dx, self.y + dy, self.z + dz, self.yaw + dyaw)


class HandPlacement:
    """The placement methods of :class:`~softgrasp.rig.hand.Hand` (it supplies ``finger``, ``arc`` and ``contacts``)."""

    @classmethod
    def for_sphere(cls, finger, radius: float, alpha: float, azimuths, mount_angle: float = 0.0,
                   n_arc: int = 97) -> "Hand":
        """The hand whose tips touch a sphere of ``radius`` (m) tangentially at polar angle ``alpha`` (rad).

        The tip is tangent to the sphere at ``alpha`` when the bend is
        ``theta_c = alpha - pi/2 + mount_angle`` (as in ``FingerModel.wrap_angle``); the mount
        radius follows from the tip's radial position at that bend.

        Parameters
        ----------
        finger : FingerModel
            The fingers (all alike).
        radius : float
            Sphere radius (m).
        alpha : float
            The contacts' polar angle of Eq. (16) (rad).
        azimuths : sequence of float
            The fingers' azimuths about the vertical (rad), one per finger.
        mount_angle : float
            Outward tilt of the fingers' bases (rad), in ``[-pi/2, pi/2]``.
        n_arc : int
            Samples of each finger's arc for the contact search, >= 3.

        Returns
        -------
        Hand

        Raises
        ------
        ParameterError
            A contact the tips cannot make (:meth:`FingerModel.wrap_angle`), a mount radius that
            comes out <= 0, or a ``mount_angle`` or ``n_arc`` the hand refuses.
        """
        th = float(finger.wrap_angle(radius, alpha, mount_angle))
        L = float(finger.length)
        half = 0.5 * th
        inward = L * float(np.sinc(half / math.pi)) * math.sin(mount_angle - half)
        return cls(finger, radius * math.sin(alpha) - inward, tuple(azimuths), mount_angle, n_arc)

    def sphere_pose(self, radius: float, alpha: float) -> Pose:
        """The pose (centred, yaw 0) at which the tips touch a sphere of ``radius`` tangentially at ``alpha``.

        Parameters
        ----------
        radius : float
            Sphere radius (m).
        alpha : float
            The contacts' polar angle of Eq. (16) (rad); with :meth:`for_sphere`'s ``radius`` and
            ``alpha`` the tips touch where the hand was designed to.

        Returns
        -------
        Pose
            The sphere's centre below the palm (m).

        Raises
        ------
        ParameterError
            A contact the tips cannot make (:meth:`FingerModel.wrap_angle`).
        """
        th = float(self.finger.wrap_angle(radius, alpha, self.mount_angle))
        tip = self.arc(np.full(self.n_fingers, th), [float(self.finger.length)])[0, 0]
        return Pose(0.0, 0.0, float(tip[2] - radius * math.cos(alpha)), 0.0)

    def centred_pose(self, obj, contact_height: float = 0.0, yaw: float = 0.0) -> Pose:
        """The centred pose at which finger 0 first touches ``obj`` at ``contact_height`` (m) above its centre.

        Found by a bracketed root search (brentq) on the object's depth below the palm,
        between ``-2 L - 2 half_width`` and the palm.

        Parameters
        ----------
        obj : Sphere, Cylinder or Cuboid
            The object (:mod:`softgrasp.rig.shapes`).
        contact_height : float
            Height (m) of finger 0's first contact above the object's centre.
        yaw : float
            The object's yaw about the vertical (rad).

        Returns
        -------
        Pose
            Centred (``x = y = 0``), at the depth found.

        Raises
        ------
        ValueError
            No depth in range gives that contact.
        """
        L = float(self.finger.length)

        def height_at(z):
            c = self.contacts(obj, Pose(0.0, 0.0, z, yaw))
            if c.collides or not c.touched[0]:
                return None
            return float(c.point[0, 2] - z)

        zs = np.linspace(-2.0 * L - 2.0 * obj.half_width, 0.0, 17)
        hs = [height_at(z) for z in zs]
        for i in range(len(zs) - 1):
            a, b = hs[i], hs[i + 1]
            if a is not None and b is not None and (a - contact_height) * (b - contact_height) <= 0:
                def miss(z, a=a):
                    h = height_at(z)
                    return (a if h is None else h) - contact_height

                z = brentq(miss, zs[i], zs[i + 1], xtol=1e-8)
                return Pose(0.0, 0.0, float(z), yaw)
        raise ValueError(f"contact_height must be reachable by this hand on a {obj.name}, got {contact_height:g} m")


__all__ = ["Pose", "HandPlacement"]
