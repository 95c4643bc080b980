"""The hand and the object: palm, fingers curling with constant curvature until they touch, contacts and forces.

**Frames.** The hand frame has its origin at the palm's centre, ``z`` up; the palm holds
the fingers' bases at ``mount_radius`` from the axis, at azimuths ``mount_azimuths``.
Each finger hangs straight down, tilted outwards by ``mount_angle``, and curls towards
the axis in its own radial plane, as one circular arc (Eqs. 4-6). The point at arc length
``s`` of a finger bent through ``theta`` (``k = theta / L``) is (softgrasp model, the
integral of the rotating tangent)::

    p(s) = b + s sinc(k s / 2) [sin(m0 - k s / 2) e_r - cos(m0 - k s / 2) e_z]

The object (a :mod:`softgrasp.rig.shapes` sphere, cylinder or cuboid, with its signed
distance function) sits at a :class:`~softgrasp.rig.placement.Pose`: its centre in the hand
frame and its yaw about the vertical. The cylinder and the cuboid stand upright. Where to
put the fingers' bases for a sphere and where an object touches: :mod:`softgrasp.rig.placement`.

**Contact** (softgrasp model). As the pressure rises the finger bends freely until the
first point of its arc touches the object, at bend ``theta_c`` (found by a scan of the bend
range, since a finger that curls far enough can pass the object and loop back clear of it,
then bisection on the first bracket of the arc's smallest signed distance; the arc is
sampled at ``n_arc`` points). The touch
pressure is the finger model's pressure for that bend, ``P_t = pressure_for_angle(theta_c)``.
Above it the object blocks the finger at ``theta_c``; the excess pressure moment about the
base, ``(P - P_t) m_p``, is carried by the normal force ``N`` on the object at the contact
point, along the object's inward normal::

    N = (P - P_t) m_p / lever,    lever = -e_phi . ((p_c - b) x n_out)

the moment arm of the contact normal about the finger's bending axis ``e_phi``. For a
tip touching a sphere tangentially, ``lever = L sinc theta_c`` and ``N`` is exactly
:meth:`softgrasp.finger.model.FingerModel.contact_force`. What this leaves out: the finger's
thickness (the arc is the finger's bending face, its bottom layer), friction's own moment
about the base, the part of the finger beyond a contact that is not at the tip (it would
curl on and may touch again), the object moving as the forces rise, the finger's
stiffness across its plane (out-of-plane normals are taken as they are), and the palm
as an obstacle (poses keep the object well below it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from softgrasp import validate
from softgrasp.grasp import hold
from softgrasp.rig.placement import HandPlacement, Pose
from softgrasp.rig.shapes import normals


@dataclass
class Contacts:
    """The contacts of a placed hand, one row per finger (hand frame, SI).

    ``touched``: the finger meets the object within its bend range; ``theta``: bend at
    contact (rad); ``point``, ``normal`` (outward from the object), ``lever`` (m);
    ``touch_pressure`` (Pa, gauge) and ``slope`` (N/Pa): ``N = slope (P - touch_pressure)``.
    ``collides``: the straight finger already overlaps the object (the hand cannot be placed).
    """

    touched: np.ndarray
    theta: np.ndarray
    point: np.ndarray
    normal: np.ndarray
    lever: np.ndarray
    touch_pressure: np.ndarray
    slope: np.ndarray
    collides: bool = False
    arc_s: np.ndarray = field(default=None)

    def normal_force(self, pressure):
        """Normal force (N) of every finger at gauge ``pressure`` (Pa).

        Parameters
        ----------
        pressure : float
            Gauge pressure (Pa).

        Returns
        -------
        numpy.ndarray
        """
        return np.where(self.touched, self.slope * np.maximum(pressure - self.touch_pressure, 0.0), 0.0)

    def holding_pressure(self, centre, mass: float, mu, p_max: float) -> hold.Holding:
        """The smallest pressure at which these contacts hold the object (:func:`softgrasp.grasp.hold.holding_pressure`).

        Parameters
        ----------
        centre : array_like
            The object's centre of mass (m, hand frame).
        mass : float
            kg.
        mu : float or array_like
            Friction coefficient, one or one per finger.
        p_max : float
            Largest pressure (Pa).

        Returns
        -------
        softgrasp.grasp.hold.Holding
        """
        return hold.holding_pressure(self.point, self.normal, self.touched, self.touch_pressure, self.slope,
                                      centre, mass, mu, p_max)


@dataclass(frozen=True)
class Hand(HandPlacement):
    """A palm with fingers at ``mount_radius`` (m) and ``mount_azimuths`` (rad), tilted out by ``mount_angle`` (rad).

    ``finger`` is a :class:`softgrasp.finger.model.FingerModel` (any finger: analytical,
    softened, damaged, calibrated); ``n_arc`` the arc's samples for the contact search,
    ``n_scan`` the bends scanned for the first touch before the bisection.
    """

    finger: object
    mount_radius: float
    mount_azimuths: tuple
    mount_angle: float = 0.0
    n_arc: int = 97
    n_scan: int = 24

    def __post_init__(self):
        object.__setattr__(self, "mount_radius",
                           validate.check("positive", self.mount_radius, "mount_radius", scalar=True))
        validate.finite("mount_azimuths", self.mount_azimuths)
        object.__setattr__(self, "mount_angle", validate.check("", self.mount_angle, "mount_angle", scalar=True,
                                                          rng=validate.Range(-0.5 * math.pi, 0.5 * math.pi, "rad")))
        validate.integer("n_arc", self.n_arc, 3)
        validate.integer("n_scan", self.n_scan, 1)
        object.__setattr__(self, "mount_azimuths", tuple(float(a) for a in self.mount_azimuths))

    @property
    def n_fingers(self) -> int:
        return len(self.mount_azimuths)

    @property
    def max_bend(self) -> float:
        """The finger's bend (rad) at its largest valid pressure."""
        return float(self.finger.bending_angle(self.finger.max_pressure))

    def frames(self):
        """Per finger: base point ``b``, radial ``e_r``, azimuthal ``e_phi`` (the bending axis); each (nf, 3)."""
        phi = np.asarray(self.mount_azimuths)
        e_r = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], -1)
        e_phi = np.stack([-np.sin(phi), np.cos(phi), np.zeros_like(phi)], -1)
        return self.mount_radius * e_r, e_r, e_phi

    def arc(self, theta, s=None):
        """Points (nf, ns, 3) of every finger bent through ``theta`` (rad, (nf,)) at arc lengths ``s`` (m).

        The arc of the module docstring, ``p(s)`` in the hand frame (Eqs. 4-5 turned onto each
        finger's radial plane and tilted by ``mount_angle``).

        Parameters
        ----------
        theta : array_like
            Bend of each finger (rad), shape ``(nf,)``.
        s : array_like, optional
            Arc lengths (m) from the base, shape ``(ns,)``; default ``n_arc`` points from 0 to ``L``.

        Returns
        -------
        numpy.ndarray
            Points in the hand frame (m), shape ``(nf, ns, 3)``.
        """
        L = float(self.finger.length)
        s = np.linspace(0.0, L, self.n_arc) if s is None else np.asarray(s, dtype=float)
        b, e_r, _ = self.frames()
        k = np.asarray(theta, dtype=float)[:, None] / L
        half = 0.5 * k * s
        ang = self.mount_angle - half
        r = s * np.sinc(half / math.pi)
        ez = np.array([0.0, 0.0, 1.0])
        return (b[:, None, :] + (r * np.sin(ang))[..., None] * e_r[:, None, :]
                - (r * np.cos(ang))[..., None] * ez)

    def contacts(self, obj, pose: Pose, iterations: int = 48) -> Contacts:
        """Where each finger first touches ``obj`` at ``pose`` as the pressure rises (module docstring).

        Parameters
        ----------
        obj : Sphere, Cylinder or Cuboid
            The object (:mod:`softgrasp.rig.shapes`).
        pose : Pose
            Its centre (m) and yaw (rad) in the hand frame.
        iterations : int
            Bisection steps on the scan's first bracket of each finger's touching bend (each halves it).

        Returns
        -------
        Contacts
            One row per finger; a finger that misses the object within its bend range is not ``touched``.
        """
        nf, tmax = self.n_fingers, self.max_bend
        s = np.linspace(0.0, float(self.finger.length), self.n_arc)[1:]

        def gap(theta):
            return obj.sdf(pose.to_object(self.arc(theta, s))).min(-1)

        collides = bool(np.any(gap(np.zeros(nf)) <= 0.0))
        # the first bend that reaches the object: scan the bend range (a finger that curls far
        # enough can pass the object and loop back clear of it), then bisect the first bracket
        grid = np.linspace(0.0, tmax, self.n_scan + 1)
        hits = np.array([gap(np.full(nf, t)) <= 0.0 for t in grid[1:]])  # (n_scan, nf)
        touched = hits.any(0)
        first = np.where(touched, hits.argmax(0), self.n_scan - 1)
        lo, hi = grid[first], grid[first + 1]
        for _ in range(iterations):  # bisection on the first bend that reaches the object
            mid = 0.5 * (lo + hi)
            hit = gap(mid) <= 0.0
            hi, lo = np.where(hit, mid, hi), np.where(hit, lo, mid)
        theta = np.where(touched, hi, np.nan)
        pts = self.arc(np.where(touched, hi, 0.0), s)
        j = obj.sdf(pose.to_object(pts)).argmin(-1)
        point = pts[np.arange(nf), j]
        normal = pose.to_hand_vector(normals(obj, pose.to_object(point)))
        b, _, e_phi = self.frames()
        lever = -np.einsum("ij,ij->i", e_phi, np.cross(point - b, normal))
        touched = touched & (lever > 1e-9) & (not collides)
        th = np.where(touched, theta, 0.0)
        pt = np.where(touched, self.finger.pressure_for_angle(th), np.inf)
        slope = np.where(touched, float(self.finger.pressure_moment_arm) / np.where(touched, lever, 1.0), 0.0)
        return Contacts(touched, theta, point, normal, lever, pt, slope, collides, s[j])


__all__ = ["Contacts", "Hand"]
