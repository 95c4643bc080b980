"""Values fitted to finite-element records, kept apart from the code that the cache keys.

:data:`SIDE_WALL_STIFFNESS` is resolved into every :class:`softgrasp.fem.case.Case` that uses
it, so a record's key holds the value it was computed with; keeping the constant out of
:data:`softgrasp.fem.sweep.SOURCES` lets the fit's own record (computed with explicit values)
survive a change of the constant it produced.
"""

SIDE_WALL_STIFFNESS = 0.0432
"""The smeared side walls' effective stiffness in the side-walls section (a factor on their plane-stress energy;
1: the full walls). Fitted to the 3D finger of one unit (:mod:`softgrasp.studies.side_wall_fit`)."""

__all__ = ["SIDE_WALL_STIFFNESS"]
