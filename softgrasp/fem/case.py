"""The inputs of one finite-element run of the finger section: :class:`Case`, its defaults and the contact settings.

A :class:`Case` names every input of :func:`softgrasp.fem.study.run` (channel, section,
chamber units, pressures, mesh, material, loads, solver mode), checks them at
construction and resolves them (:meth:`Case.inputs`) for the cache key and the record;
the self-contact's tolerance, penalty, depth and reporting distance are recorded with
them. SI units (Pa, m, N).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from softgrasp import validate
from softgrasp.fem import mesh as fmesh
from softgrasp.fem import solver
from softgrasp.fem.fits import SIDE_WALL_STIFFNESS
from softgrasp.fem.model import BULK_RATIO, GRASP_LOADS
from softgrasp.finger.geometry import CHANNELS, FingerGeometry
from softgrasp.finger.presets import as_material, preset

PAPER_PRESSURES = (25e3, 45e3, 65e3, 75e3, 80e3)
"""The paper's load cases (Pa), Section 2.2."""

SECTIONS = ("side-walls", "plane-strain", "3d")
"""The sections: the 2D section with side walls (default), the plane-strain soft bound, the 3D solid."""

QUICK_MESH = 2.0e-3
"""Element size of the quick mode (m)."""

CONTACT_TOL = 0.01e-3
"""Overlap of facing walls a reported state may show (m): the penalty's tolerance."""

CONTACT_PENALTY = 1e9
"""The contact penalty (Pa/m): 10 kPa of contact pressure overlaps 10 um before the augmented-Lagrangian updates."""

CONTACT_DEPTH = 0.5e-3
"""Deepest overlap taken as contact (m); a node further behind a wall is on the finger's far side."""

CONTACT_REPORT = 3e-3
"""Facing walls further apart than this (m) are not reported in ``min_gap_mm``."""


@dataclass(frozen=True)
class Case:
    """Every input of one finite-element run (SI units: Pa, m, N).

    ``section``: one of :data:`SECTIONS`; ``units``: chamber units (None: all);
    ``side_wall``: the side walls' thickness (m; None: the geometry's
    ``wall_thickness``; 0 gives the plane-strain section); ``side_wall_stiffness``: the
    factor on the smeared side walls' stiffness (None: :data:`softgrasp.fem.fits.SIDE_WALL_STIFFNESS`, fitted to the
    3D finger; the pressure still acts on the cavity's true width).
    """

    channel: str = "step"
    pressures: tuple = PAPER_PRESSURES
    mesh_size: float | None = None
    fillet_radius: float = fmesh.FILLET_RADIUS
    quick: bool = False
    material: str = "paper"
    bulk_ratio: float = BULK_RATIO
    grasp_force: float = 0.0
    grasp_length: float = 0.01
    grasp_load: str = "follower"
    mullins_preconditioning: float = 0.0
    blocked: bool = False
    feed_channel: float = 0.0
    geometry: tuple = ()  # (field, value) pairs changed from the default FingerGeometry
    section: str = "side-walls"
    units: int | None = None
    side_wall: float | None = None
    side_wall_stiffness: float | None = None

    def __post_init__(self):
        validate.choice("channel", self.channel, CHANNELS)
        validate.choice("section", self.section, SECTIONS)
        P = tuple(float(v) for v in np.atleast_1d(validate.check("pressure", self.pressures)))
        if list(P) != sorted(P) or not P:
            raise ValueError("pressure must be a non-empty ascending list, got " + ", ".join(f"{v:g}" for v in P))
        object.__setattr__(self, "pressures", P)
        h = self.mesh_size if self.mesh_size is not None else (QUICK_MESH if self.quick else fmesh.MESH_SIZE)
        object.__setattr__(self, "mesh_size", float(validate.positive("mesh_size", h)))
        validate.nonnegative("grasp_force", self.grasp_force)
        validate.choice("grasp_load", self.grasp_load, GRASP_LOADS)
        if self.grasp_force > 0 and len(P) != 1:
            raise ValueError(f"pressure must be one value with a grasp load (it acts at that pressure), got {len(P)}")
        validate.check("pressure", self.mullins_preconditioning, "mullins_preconditioning")
        object.__setattr__(self, "geometry", tuple(sorted(dict(self.geometry).items())))
        full = FingerGeometry(channel=self.channel, **dict(self.geometry))
        if self.units is not None:
            object.__setattr__(self, "units", full.with_units(self.units).n_chambers)
        if self.side_wall is not None:
            t = float(validate.in_range("side_wall", self.side_wall, 0.0, 0.5 * full.width * (1 - 1e-9), "m"))
            object.__setattr__(self, "side_wall", t)
        k = SIDE_WALL_STIFFNESS if self.side_wall_stiffness is None else self.side_wall_stiffness
        k = float(validate.in_range("side_wall_stiffness", k, 0.0, 1.0))
        # resolved where it acts (the side-walls section), so the other sections' keys do not hold it
        object.__setattr__(self, "side_wall_stiffness", k if self.section == "side-walls" else None)

    def finger_geometry(self):
        g = FingerGeometry(channel=self.channel, **dict(self.geometry))
        return g if self.units is None else g.with_units(self.units)

    def side_wall_thickness(self) -> float:
        """Thickness of each side wall (m): 0 in the plane-strain section."""
        if self.section == "plane-strain":
            return 0.0
        return self.finger_geometry().wall_thickness if self.side_wall is None else self.side_wall

    def side_wall_ratio(self) -> float:
        """The smeared side walls' share of the width in the section's energy: stiffness factor x ``2 t / w``."""
        t = self.side_wall_thickness()
        return self.side_wall_stiffness * 2 * t / self.finger_geometry().width if t > 0 else 0.0

    def settings(self) -> solver.NewtonSettings:
        return solver.QUICK if self.quick else solver.NewtonSettings()

    def inputs(self) -> dict:
        """Everything the result depends on, resolved (for the cache key and the record)."""
        g = self.finger_geometry()
        silicone = as_material(self.material)
        bottom = preset("table1-bottom")
        return {"case": asdict(self), "geometry": asdict(g), "silicone": list(silicone.coefficients),
                "bottom": [bottom.E, bottom.nu], "settings": asdict(self.settings()),
                "contact": [CONTACT_TOL, CONTACT_PENALTY, CONTACT_DEPTH, CONTACT_REPORT]}


__all__ = ["PAPER_PRESSURES", "SECTIONS", "QUICK_MESH", "CONTACT_TOL", "CONTACT_PENALTY", "CONTACT_DEPTH",
           "CONTACT_REPORT", "Case"]
