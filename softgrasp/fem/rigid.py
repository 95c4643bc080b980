"""Frictionless contact of the section with a rigid circle, and the circle pressed in under displacement control.

**The object.** The grasped sphere, cut by the finger's mid-plane, is a rigid circle
of radius ``R`` and centre ``c`` (m) in the section's plane. Only its position is
prescribed (displacement control): it does not rotate, and the contact is
frictionless, so only the centre's position matters.

**Gap.** A node of the finger's outer boundary at ``x`` (deformed, m) has the gap

    g = |x - c| - R                  (> 0 apart, < 0 inside the circle),

with gradient ``dg/dx = n = (x - c) / |x - c|`` (the circle's outward normal through
the node) and Hessian ``d2g/dx2 = (I - n n^T) / |x - c|``.

**Penalty** (node-to-rigid-surface, frictionless, augmented Lagrangian as
:mod:`softgrasp.fem.contact` does it, with the same penalty scale): a node carries
the contact pressure ``t = max(0, lambda - eps g)`` (Pa; ``eps`` Pa/m, ``lambda``
the node's multiplier), over its tributary length ``w`` of the reference boundary
(m, Simpson's weights of the quadratic facets), so its force on the finger is
``f = w t n`` (N per metre of width). It enters the residual ``R = f_int - f_ext``
as ``-f`` and the Newton tangent as its exact derivative
``w (eps dt/dz n n^T - t (I - n n^T) / |x - c|)``. The corner of ``max(0, z)`` is
rounded over ``eps * smooth`` (m of overlap), as in :mod:`softgrasp.fem.contact`.
The Uzawa updates (:meth:`Circle.augment`) bring the deepest penetration below the
solver's ``contact_tol``; a reported state has penetrated the circle by at most
the study's contact tolerance (``softgrasp.fem.case.CONTACT_TOL``, 0.01 mm).

**Reaction.** The force of the circle on the finger is the sum of the nodal contact
forces ``F = sum f`` (N/m, the section's forces are per unit width); the grasp force
is its component along the direction the circle moves in (into the finger),
times the finger's width for the 3D force (N), as the study converts every
section force.
The circle joined to the section's self-contact, and the press under displacement control, are
:mod:`softgrasp.fem.press`.
"""

from __future__ import annotations


import numpy as np
import scipy.sparse as sp

from softgrasp import validate
from softgrasp.fem.contact import SMOOTH


def circle_gaps(x, centre, radius):
    """Gaps of points to a circle and the circle's outward normals through them.

    Parameters
    ----------
    x : array_like, shape (n, 2)
        Deformed positions (m).
    centre : array_like, shape (2,)
        The circle's centre (m).
    radius : float
        The circle's radius (m).

    Returns
    -------
    g : ndarray, shape (n,)
        ``|x - c| - R`` (m; negative inside the circle).
    normal : ndarray, shape (n, 2)
        ``(x - c) / |x - c|``.
    distance : ndarray, shape (n,)
        ``|x - c|`` (m).
    """
    d = np.asarray(x, dtype=float) - np.asarray(centre, dtype=float)[None, :]
    r = np.linalg.norm(d, axis=1)
    return r - radius, d / np.maximum(r, 1e-300)[:, None], r


def smoothed_pressure(z, band):
    """``max(0, z)`` with its corner rounded over ``band`` (Pa), and its slope ``dt/dz``.

    Parameters
    ----------
    z : ndarray
        ``lambda - eps g`` (Pa).
    band : float
        Width of the rounded corner (Pa): ``eps * smooth``.

    Returns
    -------
    t, slope : ndarray
        The contact pressure (Pa) and ``dt/dz`` (-).
    """
    t = np.where(z >= band, z - 0.5 * band, np.where(z > 0.0, 0.5 * z * z / band, 0.0))
    return t, np.clip(z / band, 0.0, 1.0)


def circle_contact(x, w, centre, radius, penalty, lam=None, smooth=SMOOTH, tangent=True):
    """Contact pressures, nodal forces on the finger and their tangent blocks for nodes against a rigid circle.

    Parameters
    ----------
    x : array_like, shape (n, 2)
        Deformed node positions (m).
    w : array_like, shape (n,)
        Tributary lengths of the nodes (m).
    centre : array_like, shape (2,)
        The circle's centre (m).
    radius : float
        The circle's radius (m).
    penalty : float
        ``eps`` (Pa/m): contact pressure per metre of penetration.
    lam : array_like, shape (n,), optional
        Augmented-Lagrangian multipliers (Pa); default 0 (the plain penalty).
    smooth : float
        Overlap (m) over which the pressure's corner at first touch is rounded.
    tangent : bool
        Also return the tangent blocks.

    Returns
    -------
    t : ndarray, shape (n,)
        Contact pressures (Pa).
    f : ndarray, shape (n, 2)
        Forces of the circle on the nodes (N/m): ``w t n``.
    K : ndarray, shape (n, 2, 2) or None
        ``-df/dx`` (N/m^2): the nodes' contribution to the Newton tangent.
    g : ndarray, shape (n,)
        Gaps (m).
    """
    g, n, r = circle_gaps(x, centre, radius)
    w = np.asarray(w, dtype=float)
    lam = np.zeros(len(g)) if lam is None else np.asarray(lam, dtype=float)
    t, slope = smoothed_pressure(lam - penalty * g, penalty * smooth)
    f = (w * t)[:, None] * n
    if not tangent:
        return t, f, None, g
    nn = np.einsum("mi,mj->mij", n, n)
    P = np.eye(2)[None] - nn
    K = w[:, None, None] * ((penalty * slope)[:, None, None] * nn - (t / np.maximum(r, 1e-300))[:, None, None] * P)
    return t, f, K, g


class Circle:
    """A rigid circle against the nodes of a boundary (see the module docstring).

    Parameters
    ----------
    dofs : array_like, shape (n, 2)
        The x and y displacement dofs of each node.
    X : array_like, shape (n, 2)
        Reference node positions (m).
    w : array_like, shape (n,)
        Tributary lengths (m).
    radius : float
        The circle's radius (m).
    penalty : float
        ``eps`` (Pa/m).
    smooth : float
        The rounded corner (m of overlap).

    Attributes
    ----------
    centre : ndarray, shape (2,) or None
        The circle's centre (m); None: not placed (no contact).
    lam : ndarray, shape (n,)
        Multipliers (Pa).
    """

    def __init__(self, dofs, X, w, radius: float, penalty: float, smooth: float = SMOOTH):
        self.dofs = np.asarray(dofs, dtype=int)
        self.X = np.asarray(X, dtype=float)
        self.w = np.asarray(w, dtype=float)
        self.radius = float(validate.positive("radius", radius))
        self.penalty = float(validate.positive("penalty", penalty))
        self.smooth = float(validate.positive("smooth", smooth))
        self.centre = None
        self.lam = np.zeros(len(self.X))

    @classmethod
    def on(cls, surface, radius: float, penalty: float, smooth: float = SMOOTH) -> "Circle":
        """A circle against the nodes of a :class:`softgrasp.fem.contact.Surface`.

        Parameters
        ----------
        surface : softgrasp.fem.contact.Surface
        radius, penalty, smooth : float
            As for the class (m, Pa/m, m).

        Returns
        -------
        Circle
        """
        return cls(surface.dofs, surface.X, surface.w, radius, penalty, smooth)

    def positions(self, u) -> np.ndarray:
        """Deformed node positions ``(n, 2)`` (m).

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        """
        return self.X + u[self.dofs]

    def _terms(self, u, tangent):
        return circle_contact(self.positions(u), self.w, self.centre, self.radius, self.penalty, self.lam,
                              self.smooth, tangent)

    def add(self, u, R, n_dofs: int, tangent: bool = True):
        """Subtract the contact forces from ``R`` (N/m); return the tangent (CSR, or None) and the touching count.

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        R : ndarray
            The residual (N/m), modified in place.
        n_dofs : int
            The tangent's size.
        tangent : bool
            Also assemble the tangent.
        """
        if self.centre is None:
            return None, 0
        t, f, K, _ = self._terms(u, tangent)
        on = t > 0.0
        if not np.any(on):
            return None, 0
        np.add.at(R, self.dofs[on], -f[on])
        if not tangent:
            return None, int(on.sum())
        d = self.dofs[on]
        rows = np.broadcast_to(d[:, :, None], K[on].shape).ravel()
        cols = np.broadcast_to(d[:, None, :], K[on].shape).ravel()
        return sp.csr_matrix((K[on].ravel(), (rows, cols)), shape=(n_dofs, n_dofs)), int(on.sum())

    def force(self, u) -> np.ndarray:
        """The circle's force on the finger (N/m): the sum of the nodal contact forces, ``(2,)``.

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        """
        if self.centre is None:
            return np.zeros(2)
        return self._terms(u, False)[1].sum(axis=0)

    def gaps(self, u) -> np.ndarray:
        """The nodes' gaps (m).

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        """
        return circle_gaps(self.positions(u), self.centre, self.radius)[0]

    def penetration(self, u) -> float:
        """The deepest penetration of a node into the circle (m; 0 if none).

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        """
        if self.centre is None:
            return 0.0
        return float(max(0.0, -self.gaps(u).min()))

    def augment(self, u) -> float:
        """Uzawa update: each node's contact pressure becomes its multiplier; returns the penetration before (m).

        The fixed point of this update overlaps by ``smooth / 2`` (the rounded corner's offset).

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        """
        pen = self.penetration(u)
        if self.centre is not None:
            self.lam = self._terms(u, False)[0]
        return pen

    def step_limit(self, u, du, allow: float) -> float:
        """The largest fraction (<= 1) of ``du`` after which no node apart at ``u`` is inside by more than ``allow`` (m).

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        du : ndarray
            The step (m).
        allow : float
            The overlap allowed (m).
        """
        if self.centre is None:
            return 1.0
        g0, g1 = self.gaps(u), self.gaps(u + du)
        new = (g0 >= 0.0) & (g1 < -allow)
        if not np.any(new):
            return 1.0
        return float(np.clip(np.min((g0[new] + allow) / (g0[new] - g1[new])), 0.0, 1.0))

    def place(self, u, node: int, normal, iterations: int = 20) -> np.ndarray:
        """Put the circle outside the boundary along ``normal`` from ``node``, touching its closest node.

        The centre starts at ``x_node + R normal`` and moves along ``normal`` until the
        smallest gap over all nodes is zero (the circle touches the boundary, nowhere
        inside it).

        Parameters
        ----------
        u : ndarray
            Displacement dofs (m).
        node : int
            The node the circle is placed against.
        normal : array_like, shape (2,)
            The direction from the node to the centre.
        iterations : int
            Corrections of the centre along ``normal``.

        Returns
        -------
        ndarray
            The centre (m).
        """
        nrm = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
        self.centre = self.positions(u)[node] + self.radius * nrm
        for _ in range(iterations):
            gmin = float(self.gaps(u).min())
            if abs(gmin) <= 1e-12 * self.radius:
                break
            self.centre = self.centre - gmin * nrm
        self.lam = np.zeros_like(self.lam)
        return self.centre.copy()


__all__ = ["circle_gaps", "smoothed_pressure", "circle_contact", "Circle"]
