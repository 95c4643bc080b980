"""Assembly of the finger section: Taylor-Hood silicone, side walls, St Venant-Kirchhoff bottom layer, follower pressure, contact.

Unknowns ``x = [u, p]``: the displacement ``u`` (m) on quadratic triangles
(``ElementVector(ElementTriP2)``) and the silicone's pressure-like field ``p``
(Pa) on linear triangles (``ElementTriP1``): the Taylor-Hood pair P2/P1, which is
inf-sup stable and so does not lock as the silicone approaches incompressibility
(the channel chapter shows the bending angle staying put as ``K/mu`` grows by
orders of magnitude). ``p`` lives on the silicone's elements only; the bottom
layer is displacement-only (nu = 0.2: no locking). Total Lagrangian, per unit
width of the finger (forces in N/m).

**Sections.** The full-width body (silicone and bottom layer) is in plane strain.
The *side-walls section* adds, over each cavity's footprint, the chambers' two
side walls (thickness ``t`` each, of the finger's width ``w``) as incompressible
plane-stress sheets (:func:`softgrasp.fem.kernels.yeoh_plane_stress`) whose energy
counts ``side_wall_ratio = kappa 2 t / w`` of the width (``kappa`` the side walls' effective
stiffness, fitted to the 3D finger: :data:`softgrasp.fem.fits.SIDE_WALL_STIFFNESS`), and loads the chamber walls
with ``pressure_scale = (w - 2 t) / w`` of the pressure (the cavity's true width);
the derivation is in the methods page. With ``side_wall_ratio = 0`` and
``pressure_scale = 1`` (no side-wall elements) it is the plane-strain section.

**Follower pressure** (:class:`softgrasp.fem.loads.FacetPressure`): the pressure acts
on the deformed chamber walls, with its exact load stiffness. **Contact**
(:class:`softgrasp.fem.contact.Contact`, optional): the frictionless penalty
self-contact of the outer boundary, its forces in the residual and its exact
stiffness in the tangent.

scikit-fem supplies the bases, quadrature and degrees of freedom; the element
integrals are vectorised over all elements and scattered into one sparse matrix
(:mod:`softgrasp.fem.assembly`); what a state holds, its displacement, stresses and volume
ratio, is read by :mod:`softgrasp.fem.state`.
"""

from __future__ import annotations

import math

import numpy as np
import skfem

from softgrasp import validate
from softgrasp.fem import kernels
from softgrasp.fem.assembly import SectionAssembly
from softgrasp.fem.contact import Contact, Surface
from softgrasp.fem.loads import FacetPressure
from softgrasp.fem.press import join
from softgrasp.fem.state import SectionState
from softgrasp.finger.presets import as_material


def _es(*args):
    return np.einsum(*args, optimize=True)


BULK_RATIO = 1000.0
"""Default ``K / mu`` of the silicone (nu = 0.4995): nearly incompressible, as silicone rubbers are."""


GRASP_LOADS = ("follower", "dead", "sphere")
"""How the grasp load acts: ``follower``, a contact pressure normal to the deformed grasping face
(as the held object presses on it); ``dead``, a load fixed in +y (as a point load in Abaqus);
``sphere``, a rigid circle pressed on the face under displacement control (:mod:`softgrasp.fem.rigid`,
:mod:`softgrasp.fem.press`; no load facets: the contact carries the load)."""


def mullins_eta(damage, W, W_max):
    """Ogden-Roxburgh ``eta(W, W_max)`` and ``d eta / dW`` per point (W, W_max in J/m^3).

    Parameters
    ----------
    damage : OgdenRoxburgh
        The softening law (:class:`softgrasp.finger.mullins.OgdenRoxburgh`: ``r``, ``m``, ``beta``).
    W, W_max : ndarray
        Virgin isochoric energy and its largest value so far, per quadrature point (J/m^3).

    Returns
    -------
    eta, deta : ndarray
        The softening factor (dimensionless) and its derivative in ``W`` (m^3/J, 0 on the virgin curve).
    """
    Wm = np.maximum(W, W_max)
    den = damage.m + damage.beta * Wm
    z = (Wm - W) / den
    eta = damage.eta(W, Wm)
    deta = np.where(W < W_max, 2.0 / (damage.r * math.sqrt(math.pi)) * np.exp(-z * z) / den, 0.0)
    return eta, deta


def _grads(basis):
    return np.stack([basis.basis[a][0].grad for a in range(basis.Nbfun)])


def _matrix_layout(G):
    """Basis gradients ``(a, i, j, e, q)`` as ``(e, q, a, ij)``: the layout of the batched products below."""
    a, _, _, e, q = G.shape
    return np.ascontiguousarray(G.transpose(3, 4, 0, 1, 2).reshape(e, q, a, 4))


class SectionModel(SectionAssembly, SectionState):
    """Residual and tangent of a finger section (SI units).

    ``mesh``: a skfem MeshTri; ``silicone``, ``bottom``, ``side_walls``: element
    indices; ``pressure_facets``: facets on which the follower pressure acts
    (times ``pressure_scale``); ``load_facets``: facets of the grasp load.
    ``silicone_material``: a :class:`softgrasp.finger.yeoh.Yeoh` (its ``bulk_modulus`` if set,
    else ``bulk_ratio * mu``), also the side walls'; ``bottom_material``: a
    :class:`softgrasp.finger.material.LinearElastic`; ``side_wall_ratio``: ``kappa 2 t / w``.
    ``mullins``: a :class:`softgrasp.finger.mullins.OgdenRoxburgh` with ``W_max`` (J/m^3, per
    quadrature point: an array for the silicone, or ``(silicone, side walls)``).
    ``contact``: ``None``, or ``(facets, penalty, depth, report)`` for
    :class:`softgrasp.fem.contact.Contact` on those outer facets. ``rigid``: ``None``, or ``(radius,
    penalty)`` (m, Pa/m): a rigid circle on those nodes (``self.rigid``), :func:`softgrasp.fem.press.join`.
    """

    def __init__(self, mesh, silicone, bottom=(), pressure_facets=(), load_facets=(),
                 silicone_material="paper", bottom_material="table1-bottom", bulk_ratio=BULK_RATIO,
                 mullins=None, W_max=None, intorder: int = 4, grasp_load: str = "follower",
                 side_walls=(), side_wall_ratio: float = 0.0, pressure_scale: float = 1.0, contact=None, rigid=None):
        self.mesh = mesh
        self.yeoh = as_material(silicone_material)
        if not hasattr(self.yeoh, "coefficients") or getattr(self.yeoh, "variant", "") == "printed":
            raise ValueError(f"silicone_material must be a Yeoh material in its correct form, got {self.yeoh!r}")
        self.mu = self.yeoh.shear_modulus
        ratio = float(validate.in_range("bulk_ratio", bulk_ratio, 1.0, 1e8))
        self.K = float(self.yeoh.bulk_modulus) if self.yeoh.bulk_modulus is not None else ratio * self.mu
        lin = as_material(bottom_material)
        self.lam_b, self.mu_b = kernels.lame(lin.E, lin.nu)
        self.side_ratio = float(validate.in_range("side_wall_ratio", side_wall_ratio, 0.0, 1.0))
        ev = skfem.ElementVector(skfem.ElementTriP2())
        sil, bot, side = (np.asarray(e, dtype=int) for e in (silicone, bottom, side_walls))
        self.ub = skfem.Basis(mesh, ev, intorder=intorder, elements=sil)
        self.pb = skfem.Basis(mesh, skfem.ElementTriP1(), intorder=intorder, elements=sil)
        self.bb = skfem.Basis(mesh, ev, intorder=intorder, elements=bot) if len(bot) else None
        self.sb = skfem.Basis(mesh, ev, intorder=intorder, elements=side) if len(side) else None
        solid = np.concatenate([sil, bot])
        self.pressure = (FacetPressure(self.ub, mesh, pressure_facets, solid, pressure_scale)
                         if len(pressure_facets) else None)
        self.load = FacetPressure(self.ub, mesh, load_facets, solid) if len(load_facets) else None
        self.Nu, self.Np = self.ub.N, self.pb.N
        self.N = self.Nu + self.Np
        self.p_dofs = np.unique(self.pb.element_dofs) + self.Nu
        self.inactive = np.setdiff1d(np.arange(self.Nu, self.N), self.p_dofs)  # p at nodes without silicone
        self.mullins = mullins
        self.grasp_load = validate.choice("grasp_load", grasp_load, GRASP_LOADS)
        W = (W_max, None) if W_max is None or not isinstance(W_max, (tuple, list)) else W_max
        self.W_max = tuple(None if w is None else np.asarray(w, dtype=float) for w in W)
        self._G = {k: _grads(b) for k, b in (("s", self.ub), ("b", self.bb), ("w", self.sb)) if b is not None}
        self._Gm = {k: _matrix_layout(G) for k, G in self._G.items()}
        self._Phi = np.stack([self.pb.basis[c][0].value for c in range(self.pb.Nbfun)])
        self._pdofs = self.pb.element_dofs + self.Nu  # the pressure field's dofs in x, per element
        self._patterns = {}  # CSR patterns of the tangent, by the set of element blocks
        self.cache = {}  # for solvers: e.g. the ordering of the tangent's pattern
        self.contact = None
        if contact is not None:
            facets, penalty, depth, report = contact
            self.contact = Contact(Surface(self.ub, mesh, facets, solid), penalty, depth, report)
        self.contact, self.rigid = join(self.contact, rigid)

    def basis(self):
        """The silicone's displacement basis (for dof queries: ``get_dofs``, ``doflocs``)."""
        return self.ub

    def _F(self, u, basis, G):
        return np.eye(2)[:, :, None, None] + _es("ae,aijeq->ijeq", u[basis.element_dofs], G)

    def _eta(self, W0, which):
        if self.mullins is None:
            return None, None
        return mullins_eta(self.mullins, W0, self.W_max[which])

    def _silicone(self, x):
        F = self._F(x[: self.Nu], self.ub, self._G["s"])
        p = _es("ce,ceq->eq", x[self.Nu:][self.pb.element_dofs], self._Phi)
        eta = deta = None
        if self.mullins is not None:
            J = kernels.det(F)
            W0 = kernels.yeoh_energy(self.yeoh.coefficients, J ** (-2 / 3) * (kernels.ddot(F, F) + 1) - 3)[0]
            eta, deta = self._eta(W0, 0)
        P, A, J, JG, W, s33 = kernels.yeoh_mixed(F, p, self.yeoh.coefficients, eta, deta)
        return F, p, P, A, J, JG, W, s33

    def _side(self, x):
        F = self._F(x[: self.Nu], self.sb, self._G["w"])
        eta = deta = None
        if self.mullins is not None:
            J = kernels.det(F)
            eta, deta = self._eta(kernels.yeoh_energy(self.yeoh.coefficients, kernels.ddot(F, F) + J**-2.0 - 3)[0], 1)
        return (F, *kernels.yeoh_plane_stress(F, self.yeoh.coefficients, eta, deta))

    def bottom_stress_after(self, x, dx):
        """The bottom layer's stress of the linearised strain after the Newton step ``dx`` (for ``S_geo``).

        The mixed-integration-point Newton (:func:`softgrasp.fem.kernels.svk`) takes it into the
        next tangent's geometric part.

        Parameters
        ----------
        x : numpy.ndarray
            The state ``[u, p]`` before the step (m, Pa), shape ``(N,)``.
        dx : numpy.ndarray
            The Newton step, shape ``(N,)``.

        Returns
        -------
        numpy.ndarray or None
            Second Piola-Kirchhoff stress (Pa), shape ``(2, 2, ne, nq)`` over the bottom layer's
            elements; None without a bottom layer.
        """
        if self.bb is None:
            return None
        Gb = self._G["b"]
        Fb = self._F(x[: self.Nu], self.bb, Gb)
        dF = _es("ae,aijeq->ijeq", dx[: self.Nu][self.bb.element_dofs], Gb)
        return kernels.svk_linearised_stress(Fb, dF, self.lam_b, self.mu_b)

    def residual(self, x, pressure=0.0, grasp=0.0, tangent=True, S_geo=None, split=False):
        """``(R, K, f_norm)``: residual (N/m), tangent (sparse CSR, or None) and the norm of the external load.

        Contact forces, if any, are internal forces.

        Parameters
        ----------
        x : numpy.ndarray
            The state ``[u, p]`` (m, Pa), shape ``(N,)``.
        pressure : float
            Ventilation pressure (Pa) on the pressure facets, a follower load.
        grasp : float
            The grasped object's reaction (Pa) on the load facets: a follower contact pressure,
            or a dead load in +y (``grasp_load``).
        tangent : bool
            Also assemble ``K``; False leaves it None.
        S_geo : numpy.ndarray, optional
            The bottom layer's stress for its geometric tangent (:meth:`bottom_stress_after`).
        split : bool
            ``K`` is the pair ``(K_body, K_contact)`` (``K_contact`` None without touching walls),
            so that a solver can keep the body's fixed sparsity pattern.

        Returns
        -------
        tuple
            ``R`` (N/m, shape ``(N,)``), ``K`` (CSR, the pair with ``split``, None without ``tangent``)
            and ``f_norm`` (N/m).
        """
        R = np.zeros(self.N)
        blocks = []
        u = x[: self.Nu]
        F, p, P, A, J, JG, W, s33 = self._silicone(x)
        G, dx, Phi = self._G["s"], self.ub.dx, self._Phi
        ud, pd = self.ub.element_dofs, self._pdofs
        self._displacement_block(self.ub, "s", P, A, 1.0, R, blocks, tangent)
        np.add.at(R, pd, _es("ceq,eq->ce", Phi, (J - 1.0 - p / self.K) * dx))
        if tangent:
            Kup = _es("aijeq,ijeq,ceq,eq->eac", G, JG, Phi, dx)
            blocks += [(ud, pd, Kup), (pd, ud, Kup.transpose(0, 2, 1)),
                       (pd, pd, -_es("ceq,deq,eq->ecd", Phi, Phi, dx) / self.K)]
        if self.sb is not None and self.side_ratio > 0:
            Fw, Pw, Aw, _, _ = self._side(x)
            self._displacement_block(self.sb, "w", Pw, Aw, self.side_ratio, R, blocks, tangent)
        if self.bb is not None:
            Fb = self._F(u, self.bb, self._G["b"])
            Pb, Ab, _, _ = kernels.svk(Fb, self.lam_b, self.mu_b, S_geo)
            self._displacement_block(self.bb, "b", Pb, Ab, 1.0, R, blocks, tangent)
        f2 = 0.0
        if self.pressure is not None and pressure != 0.0:
            f2 += self.pressure.add(u, pressure, R, blocks, tangent)
        if self.load is not None and grasp != 0.0:
            if self.grasp_load == "follower":  # the object's contact pressure, normal to the deformed face
                f2 += self.load.add(u, grasp, R, blocks, tangent)
            else:  # a dead load, up (+y) on the grasping face, as a point load in Abaqus
                f2 += self.load.add_dead(np.array([0.0, grasp]), R)
        K = self._scatter(blocks, R) if tangent else None
        Kc = self.contact.add(u, R, self.N, tangent)[0] if self.contact is not None else None
        if split:
            return R, (K, Kc), math.sqrt(f2)
        return R, (K + Kc if Kc is not None else K), math.sqrt(f2)


__all__ = ["BULK_RATIO", "GRASP_LOADS", "SectionModel", "mullins_eta"]
