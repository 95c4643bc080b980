"""Assembly of the section's element integrals: vectorised over the elements, scattered into one sparse matrix.

:class:`SectionAssembly` gives :class:`softgrasp.fem.model.SectionModel` its two assembly
steps: the displacement block of a stress field (``int G : P`` and its tangent
``int G : A : G`` over a basis's elements, as batched products) and the scatter of every
element block into one CSR matrix, whose sparsity pattern is built once per set of blocks
and reused by every later Newton iteration.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


class SectionAssembly:
    """The assembly methods of :class:`~softgrasp.fem.model.SectionModel` (it supplies ``N``, ``_Gm``, ``_patterns``)."""

    def _scatter(self, blocks, R):
        """Sum the element blocks ``(row dofs, col dofs, Ke)`` into a CSR matrix; the pattern is built once per set of blocks."""
        key = tuple((id(rd), id(cd)) for rd, cd, _ in blocks)
        if key not in self._patterns:
            rows = np.concatenate([np.broadcast_to(rd.T[:, :, None], Ke.shape).ravel() for rd, cd, Ke in blocks])
            cols = np.concatenate([np.broadcast_to(cd.T[:, None, :], Ke.shape).ravel() for rd, cd, Ke in blocks])
            ij, where = np.unique(rows.astype(np.int64) * self.N + cols, return_inverse=True)
            indptr = np.searchsorted(ij // self.N, np.arange(self.N + 1)).astype(np.int32)
            self._patterns[key] = (indptr, (ij % self.N).astype(np.int32), where.ravel(), len(ij))
        indptr, indices, where, nnz = self._patterns[key]
        data = np.bincount(where, weights=np.concatenate([Ke.ravel() for _, _, Ke in blocks]), minlength=nnz)
        return sp.csr_matrix((data, indices, indptr), shape=(self.N, self.N))

    def _displacement_block(self, basis, key, P, A, scale, R, blocks, tangent):
        """Add ``int G : P`` and its tangent ``int G : A : G`` (times ``scale``) over ``basis``'s elements."""
        d, dx, Gm = basis.element_dofs, basis.dx, self._Gm[key]
        ne, nq, nb, _ = Gm.shape
        Pm = P.reshape(4, ne, nq).transpose(1, 2, 0)  # (e, q, ij)
        np.add.at(R, d, scale * np.einsum("eqak,eqk,eq->ae", Gm, Pm, dx, optimize=True))
        if tangent:
            Am = A.reshape(4, 4, ne, nq).transpose(2, 3, 0, 1)  # (e, q, ij, kl)
            B = np.matmul(Gm, Am) * (scale * dx)[:, :, None, None]  # (e, q, a, kl)
            Ke = np.matmul(B.transpose(0, 2, 1, 3).reshape(ne, nb, nq * 4),
                           Gm.transpose(0, 1, 3, 2).reshape(ne, nq * 4, nb))  # sum over q and kl
            blocks.append((d, d, Ke))


__all__ = ["SectionAssembly"]
