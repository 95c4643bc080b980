"""The runs of the channel chapter (Figs. 2-5), gathered into one sweep so that the pool gets them all at once.

:func:`study_cases` lists every :class:`~softgrasp.fem.study.Case` of the chapter by
group; :func:`collect` runs them through :func:`softgrasp.fem.sweep.sweep` (cache
first) and returns the results by group. Groups: ``channels`` (the paper's five
pressures per channel), ``grasp`` (1 N on the grasping surface at 25 kPa),
``mullins`` (30 kPa, virgin and after preconditioning to 80 kPa), ``locking``
(the step finger at 5 kPa with ``K/mu`` from 1e2 to 1e4), ``convergence`` (the step
finger at 25 kPa over element sizes, with the default fillets and with sharp corners).
"""

from __future__ import annotations

from softgrasp.fem.study import PAPER_PRESSURES, Case

CONVERGENCE_MM = (2.0, 1.4, 1.0, 0.7)
"""Element sizes (mm) of the full mesh-convergence study."""

QUICK_CONVERGENCE_MM = (3.0, 2.0)
"""Element sizes (mm) of the quick one."""


def study_cases(quick: bool) -> dict[str, list[Case]]:
    """Every case of the chapter, by group (see the module docstring)."""
    ch = ("step", "sine", "ramp")
    levels = QUICK_CONVERGENCE_MM if quick else CONVERGENCE_MM
    return {
        "channels": [Case(channel=c, pressures=PAPER_PRESSURES, quick=quick) for c in ch],
        "grasp": [Case(channel=c, pressures=(25e3,), quick=quick, grasp_force=1.0) for c in ch],
        "mullins": [Case(pressures=(30e3,), quick=quick),
                    Case(pressures=(30e3,), quick=quick, mullins_preconditioning=80e3)],
        "locking": [Case(pressures=(5e3,), quick=True, bulk_ratio=r) for r in (1e2, 1e3, 1e4)],
        "convergence": [Case(pressures=(25e3,), quick=quick, mesh_size=h / 1e3, fillet_radius=r)
                        for r in (0.3e-3, 0.0) for h in levels],
    }


def collect(quick: bool, workers: int | None = None, progress: bool = True, **kwargs) -> dict[str, list[dict]]:
    """Run (or load) every case of :func:`study_cases`; the results by group, in order."""
    from softgrasp.fem.sweep import sweep

    groups = study_cases(quick)
    flat = [c for cs in groups.values() for c in cs]
    res = iter(sweep(flat, workers=workers, progress=progress, **kwargs))
    return {k: [next(res) for _ in cs] for k, cs in groups.items()}


__all__ = ["CONVERGENCE_MM", "QUICK_CONVERGENCE_MM", "study_cases", "collect"]
