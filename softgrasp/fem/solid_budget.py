"""The 3D finger's cost before it is meshed: degrees of freedom and memory, and a refusal when they would not fit.

The estimate counts the P2/P1 degrees of freedom (``3 (vertices + edges) + vertices``)
from the silicone's volume and the element edge ``h``: gmsh's Delaunay meshes of the
finger carry up to ``DOFS_PER_H3`` of them per ``h^3`` of volume, more where the walls
are thinner than ``h``, and a graded band along every profile edge shorter than ``h``
(fitted to the step, sine and ramp fingers of 1 to 10 units at 0.8-3 mm: never below
the mesh's count, at most 40 % above it). The peak memory of a Newton iteration
(assembly plus PARDISO's factor) is a power law in the degrees of freedom, fitted to
peak resident sizes measured on this machine (the 3D benchmark prints them again).
"""

from __future__ import annotations

import math

import numpy as np
import psutil

from softgrasp import validate
from softgrasp.finger.geometry import FingerGeometry
from softgrasp.finger.profile import Profile

DOFS_PER_H3 = 14.4
"""P2/P1 degrees of freedom per ``h^3`` of silicone in the bulk (gmsh, Delaunay, optimised)."""

THIN_WALL = 2.4
"""Excess where the walls are thin: the count is ``(1 + THIN_WALL h / t)`` times the bulk's, ``t`` the thinnest wall."""

SHORT_EDGE_DOFS = 13.0
"""Degrees of freedom added per ``width / s`` of every profile edge of length ``s < h`` (gmsh grades the mesh
down to the short edges that sample a curved ceiling: the sine channel's 24 per chamber)."""

DOFS_PER_TET = 5.6
"""Degrees of freedom per tetrahedron of these meshes (``3 (vertices + edges) + vertices`` over the tetrahedra)."""

MEMORY_BASE = 0.3e9
"""Resident memory of the process before the finger (bytes): Python, NGSolve, MKL."""

MEMORY_PER_DOF = 9.8e3
"""Peak memory per degree of freedom at ``MEMORY_REF_DOFS`` (bytes): the tangent, PARDISO's factor, the work arrays."""

MEMORY_REF_DOFS = 1e5
"""Degrees of freedom at which ``MEMORY_PER_DOF`` is measured."""

MEMORY_EXPONENT = 1.35
"""Growth of the peak memory with the degrees of freedom (a 3D factor fills in faster than linearly)."""

SAFETY = 0.8
"""Fraction of the available memory a run may plan to use."""


def estimate(geometry: FingerGeometry, mesh_size: float) -> dict:
    """Expected ``tets``, ``dofs`` and peak ``memory`` (bytes) of the 3D finger at ``mesh_size`` (m).

    Parameters
    ----------
    geometry : FingerGeometry
        The finger.
    mesh_size : float
        Element size (m, > 0).

    Returns
    -------
    dict

    Raises
    ------
    ParameterError
        If ``mesh_size`` is not positive.
    """
    h = float(validate.positive("mesh_size", mesh_size))
    g = geometry
    prof = g.profile()
    volume = Profile.area(prof.body) * g.width - sum(Profile.area(c) for c in prof.cavities) * g.cavity_width
    t = min(g.wall_thickness, g.roof_thickness)
    dofs = DOFS_PER_H3 * volume / h**3 * (1.0 + THIN_WALL * h / t)
    for polygon, width in [(prof.body, g.width)] + [(c, g.cavity_width) for c in prof.cavities]:
        edges = np.linalg.norm(np.diff(np.vstack([polygon, polygon[:1]]), axis=0), axis=1)
        dofs += SHORT_EDGE_DOFS * float(np.sum(width / edges[edges < h]))
    tets = dofs / DOFS_PER_TET
    memory = MEMORY_BASE + MEMORY_PER_DOF * MEMORY_REF_DOFS * (dofs / MEMORY_REF_DOFS) ** MEMORY_EXPONENT
    return {"tets": int(tets), "dofs": int(dofs), "memory": float(memory)}


def available_memory() -> int:
    """Memory this process can still use (bytes): the machine's available memory."""
    return int(psutil.virtual_memory().available)


def check(geometry: FingerGeometry, mesh_size: float, available: float | None = None) -> dict:
    """:func:`estimate`, or a ValueError naming ``mesh_size`` (``--mesh-size-mm``) when it would not fit in memory.

    Parameters
    ----------
    geometry : FingerGeometry
        The finger.
    mesh_size : float
        Element size (m, > 0).
    available : float, optional
        Memory the run may use (bytes); None: :func:`available_memory`.

    Returns
    -------
    dict
        As :func:`estimate`.

    Raises
    ------
    ValueError
        If the run would need more than ``SAFETY`` of the available memory (it names the coarsest mesh that fits).
    """
    est = estimate(geometry, mesh_size)
    avail = float(available_memory() if available is None else available)
    if est["memory"] > SAFETY * avail:
        # the coarsest mesh that fits: memory is monotone in h, bisect on it
        lo, hi = float(mesh_size), 0.5 * geometry.height
        for _ in range(40):
            mid = math.sqrt(lo * hi)
            lo, hi = (mid, hi) if estimate(geometry, mid)["memory"] > SAFETY * avail else (lo, mid)
        raise ValueError(
            f"mesh_size (--mesh-size-mm) must be >= {hi * 1e3:.3g} mm for this 3D finger on this machine, got "
            f"{mesh_size * 1e3:g} mm: about {est['dofs']:,} degrees of freedom and {est['memory'] / 2**30:.1f} GiB "
            f"of memory, against {avail / 2**30:.1f} GiB available")
    return est


__all__ = ["estimate", "available_memory", "check"]
