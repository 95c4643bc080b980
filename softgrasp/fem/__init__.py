"""The finite-element finger: a 2D plane-strain, total-Lagrangian, finite-strain section in scikit-fem.

Modules, one idea each: :mod:`~softgrasp.fem.kernels` (Yeoh mixed and St Venant-Kirchhoff
stresses and tangents from the deformation gradient), :mod:`~softgrasp.fem.mesh` (the
finger's filleted section meshed by Triangle, the bottom layer as a strip),
:mod:`~softgrasp.fem.model` (Taylor-Hood P2/P1 assembly with the follower pressure),
:mod:`~softgrasp.fem.solver` (Newton with load stepping and step cutting),
:mod:`~softgrasp.fem.study` (one run per channel and its outputs),
:mod:`~softgrasp.fem.sweep` (channels and mesh levels in a process pool, with a cache)
and :mod:`~softgrasp.fem.compare` (the analytical finger against this one).
"""

from softgrasp.fem.mesh import FILLET_RADIUS, MESH_SIZE, FingerMesh, mesh_finger
from softgrasp.fem.model import BULK_RATIO, SectionModel
from softgrasp.fem.solver import NewtonSettings, Unreachable, solve_path
from softgrasp.fem.study import PAPER_PRESSURES, Case, run

__all__ = ["FILLET_RADIUS", "MESH_SIZE", "FingerMesh", "mesh_finger", "BULK_RATIO", "SectionModel",
           "NewtonSettings", "Unreachable", "solve_path", "PAPER_PRESSURES", "Case", "run"]
