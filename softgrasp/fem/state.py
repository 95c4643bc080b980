"""What a state of the finger section holds: its vertices' displacement, stresses and energies, its volume ratio.

:class:`SectionState` gives :class:`softgrasp.fem.model.SectionModel` its queries of a state
``x = [u, p]``: the displacement of the mesh vertices, the von Mises stress and the virgin
energy at the quadrature points of the silicone, the side walls and the bottom layer (with
their weights, for :mod:`softgrasp.fem.outputs`), the smallest volume ratio ``J`` (the solver's
guard against inverted elements) and the linear basis that extrapolates quadrature values to
vertices. SI units (m, Pa, J/m^3).
"""

from __future__ import annotations

import numpy as np

from softgrasp.fem import kernels


class SectionState:
    """The state queries of :class:`~softgrasp.fem.model.SectionModel` (it supplies the bases and ``_silicone``)."""

    def min_volume_ratio(self, x) -> float:
        """Smallest ``J`` over the silicone's and the side walls' quadrature points (<= 0: an inverted element).

        Parameters
        ----------
        x : numpy.ndarray
            A state ``[u, p]``, or a trial one (the solver asks before it accepts a step).

        Returns
        -------
        float
            ``min det F`` (dimensionless).
        """
        J = float(np.min(kernels.det(self._F(x[: self.Nu], self.ub, self._G["s"]))))
        if self.sb is not None:
            J = min(J, float(np.min(kernels.det(self._F(x[: self.Nu], self.sb, self._G["w"])))))
        return J

    def stresses(self, x) -> dict:
        """Von Mises stress (Pa) at the quadrature points, with weights.

        Parameters
        ----------
        x : numpy.ndarray
            The state ``[u, p]`` (m, Pa), shape ``(N,)``.

        Returns
        -------
        dict
            ``silicone`` (Pa, per element and point), ``silicone_dx`` (areas, m^2), ``W``
            (virgin isochoric energy, J/m^3), ``J``; ``bottom`` (Pa) with a bottom layer;
            ``side`` (Pa) and ``W_side`` (J/m^3) with side walls (plane stress).
        """
        F, p, P, A, J, JG, W, s33 = self._silicone(x)
        out = {"silicone": kernels.von_mises(P, F, s33), "silicone_dx": self.ub.dx, "W": W, "J": J}
        if self.bb is not None:
            Fb = self._F(x[: self.Nu], self.bb, self._G["b"])
            Pb, _, s33b, _ = kernels.svk(Fb, self.lam_b, self.mu_b)
            out["bottom"] = kernels.von_mises(Pb, Fb, s33b)
        if self.sb is not None:
            Fw, Pw, _, Jw, Ww = self._side(x)
            out["side"] = kernels.von_mises(Pw * Jw, Fw, 0.0 * Jw)  # sigma = P F^T (J_3D = 1)
            out["W_side"] = Ww
        return out

    def point_basis(self) -> np.ndarray:
        """The linear (P1) basis at the quadrature points of the reference triangle, ``(3, nq)``."""
        return self._Phi[:, 0, :]

    def displacement(self, x) -> np.ndarray:
        """Displacement of the mesh vertices (m), shape ``(2, n_vertices)``.

        Parameters
        ----------
        x : numpy.ndarray
            The state ``[u, p]``; only ``u`` is read, at the P2 basis's vertex dofs.

        Returns
        -------
        numpy.ndarray
            ``(u_x, u_y)`` (m) per vertex of the mesh.
        """
        return x[: self.Nu][self.ub.nodal_dofs]


__all__ = ["SectionState"]
