"""The 2D run's memory before it is meshed: an estimate from the section's area, and a refusal when it would not fit.

:func:`memory_estimate` plans the peak memory of :func:`softgrasp.fem.study.run` (the sparse
LU of the banded tangent dominates); :func:`check_memory` refuses a case that would plan more
than :data:`MEMORY_FRACTION` of the machine's memory, naming the smallest element size that
fits. The 3D finger's budget is :mod:`softgrasp.fem.solid_budget`'s.
"""

from __future__ import annotations

import math
import os

from softgrasp.fem.case import Case

MEMORY_FRACTION = 0.5
"""Largest share of the machine's memory a run may plan to use (the estimate of :func:`memory_estimate`)."""


def memory_estimate(case: Case) -> float:
    """Planned memory (bytes) of a run: the sparse LU of the banded tangent dominates.

    About 2.3 triangles per equilateral triangle of edge ``mesh_size`` over the section
    (Triangle's quality refinement and the fillets), 4 displacement dofs per triangle,
    and a band of about 5 dofs per element across the finger's height (RCM order).

    Parameters
    ----------
    case : Case
        The run: its finger, section (the side walls add the cavities' area) and ``mesh_size`` (m).

    Returns
    -------
    float
        Bytes: 16 per entry of the LU's band (dofs times band), plus 2 kB per element.
    """
    g = case.finger_geometry()
    prof = g.profile()
    area = prof.silicone_area + (sum(prof.area(c) for c in prof.cavities) if case.side_wall_thickness() else 0.0)
    n_el = 2.3 * area / (math.sqrt(3) / 4 * case.mesh_size**2)
    band = 5.0 * 4.0 * g.height / case.mesh_size
    return 16.0 * (4.0 * n_el) * band + 2e3 * n_el


def _memory_limit() -> float:
    try:
        return MEMORY_FRACTION * os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not on POSIX
        return MEMORY_FRACTION * 8 * 2**30


def check_memory(case: Case, name: str = "mesh_size", scale: float = 1.0, unit: str = "m") -> None:
    """Refuse a case whose :func:`memory_estimate` exceeds ``MEMORY_FRACTION`` of the machine's memory.

    Parameters
    ----------
    case : Case
        The run to plan.
    name : str
        The element size's name in the refusal (``--mesh-size-mm`` from the command line).
    scale : float
        Units of ``unit`` per metre, for the sizes the refusal quotes.
    unit : str
        Their unit's symbol.

    Raises
    ------
    ValueError
        The estimate is above the share; the refusal asks for ``h sqrt(need / have)`` (the
        estimate falls like ``1 / h^3``, so the square root leaves a margin).
    """
    need, have = memory_estimate(case), _memory_limit()
    if need > have:
        h = case.mesh_size * math.sqrt(need / have)  # the estimate scales like 1 / h^3; sqrt leaves margin
        raise ValueError(f"{name} must be >= {h * scale:.3g} {unit} for this finger on this machine (a mesh of "
                         f"{case.mesh_size * scale:g} {unit} needs about {need / 2**30:.1f} GiB, more than the "
                         f"{have / 2**30:.1f} GiB a run may use), got {case.mesh_size * scale:g}")


__all__ = ["MEMORY_FRACTION", "memory_estimate", "check_memory"]
