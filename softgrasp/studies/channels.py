"""The runs and tables of the channel chapter (Figs. 2-5), gathered into one sweep so that the pool gets them all at once.

:func:`study_cases` lists every :class:`~softgrasp.fem.case.Case` of the chapter by
group; :func:`collect` runs them through :func:`softgrasp.fem.sweep.sweep` (cache
first) and returns the results by group. Groups (the side-walls section unless named):

- ``channels``: the paper's five pressures per channel; ``plane_strain``: the same in
  the plane-strain section (the soft bound);
- ``grasp``: 1 N on the grasping surface at 25 kPa, per channel (a distributed load);
- ``grasp_sphere``: the grasped sphere as a rigid circle pressed on the grasping surface
  under displacement control until it carries 1 N or the finger gives way, per channel,
  at each of :data:`SPHERE_PRESSURES`;
- ``blocked``: the step finger with its tip held, from 5 to 80 kPa;
- ``mullins``: 30 kPa, virgin and after preconditioning to :data:`MULLINS_PRECONDITIONING`;
- ``locking``: the step finger at 5 kPa with ``K/mu`` from 1e2 to 1e4;
- ``open``: the closed-cell trap of the plane-strain section, the step finger at
  2 kPa with its chambers joined by an open feed channel, and closed;
- ``convergence``: three chamber units of the step finger at 25 kPa over element
  sizes, with the default fillets and with sharp corners (the fillets and the
  stress they carry are those of the whole finger, at a fraction of its cost);
- ``check_3d_2d``: one, two and three chamber units of the step finger at 5-25 kPa,
  side walls and plane strain, the 2D rows of the check against the 3D model.

The table functions below read these results: :func:`reached` (a channel's row at a
pressure), :func:`common_pressures`, :func:`at_common`, :func:`slope_ratio` and
:func:`sphere_forces` (the sphere runs' ``grasp_force_reached_n`` by pressure and channel).
"""

from __future__ import annotations

from softgrasp.fem.case import PAPER_PRESSURES, Case
from softgrasp.fem.sweep import sweep
from softgrasp.finger.geometry import CHANNELS

CONVERGENCE_MM = (2.0, 1.4, 1.0, 0.7)
"""Element sizes (mm) of the full mesh-convergence study."""

QUICK_CONVERGENCE_MM = (3.0, 2.0)
"""Element sizes (mm) of the quick one."""

CONVERGENCE_UNITS = 3
"""Chamber units of the convergence study's finger."""

GRASP_FORCE = 1.0
"""The paper's equivalent grasp force (N), Section 2.2 (Fig. 4)."""

SPHERE_PRESSURES = (25e3,)
"""Pressures (Pa) of the sphere grasp: the paper's 25 kPa of Fig. 4. (At 80 kPa, the paper's highest pressure, the
frictionless sphere slides off the strongly bent finger before 0.25 N; the side-walls step finger's blocked tip
force, the ``blocked`` group, stays below 1 N up to 80 kPa, so no pressure of the paper's range gives 1 N.)"""

FEED_CHANNEL = 1e-3
"""Height (m) of the open feed channel of the closed-cell trap (the ``open`` group)."""

BLOCKED_PRESSURES = (5e3, 10e3, 15e3, 20e3, 25e3, 45e3, 65e3, 80e3)
"""Pressures (Pa) of the blocked-tip runs."""

CHECK_PRESSURES = (5e3, 10e3, 15e3, 20e3, 25e3)
"""Pressures (Pa) of the 2D rows of the 3D check."""

MULLINS_PRECONDITIONING = 45e3
"""The pressure (Pa) the Mullins case is ventilated to before 30 kPa: the highest of the paper's load cases that
the step finger reaches on the way to it in both modes (a path straight to 65 kPa stops at 51 kPa on the quick
mesh; Newton stops every path past a full turn short of 80 kPa)."""

CHECK_UNITS = (1, 2, 3)
"""Chamber units of the 3D check."""


def study_cases(quick: bool) -> dict[str, list[Case]]:
    """Every case of the chapter, by group (see the module docstring).

    Parameters
    ----------
    quick : bool
        Coarse meshes and the quick convergence levels (:data:`QUICK_CONVERGENCE_MM`).

    Returns
    -------
    dict of str to list of Case
    """
    levels = QUICK_CONVERGENCE_MM if quick else CONVERGENCE_MM
    return {
        "channels": [Case(channel=c, pressures=PAPER_PRESSURES, quick=quick) for c in CHANNELS],
        "plane_strain": [Case(channel=c, pressures=PAPER_PRESSURES, quick=quick, section="plane-strain")
                         for c in CHANNELS],
        "grasp": [Case(channel=c, pressures=(25e3,), quick=quick, grasp_force=GRASP_FORCE) for c in CHANNELS],
        "grasp_sphere": [Case(channel=c, pressures=(P,), quick=quick, grasp_force=GRASP_FORCE, grasp_load="sphere")
                         for P in SPHERE_PRESSURES for c in CHANNELS],
        "blocked": [Case(pressures=BLOCKED_PRESSURES, quick=quick, blocked=True)],
        "mullins": [Case(pressures=(30e3,), quick=quick),
                    Case(pressures=(30e3,), quick=quick, mullins_preconditioning=MULLINS_PRECONDITIONING)],
        "locking": [Case(pressures=(5e3,), quick=True, bulk_ratio=r) for r in (1e2, 1e3, 1e4)],
        "open": [Case(pressures=(2e3,), quick=quick, feed_channel=FEED_CHANNEL, section="plane-strain"),
                 Case(pressures=(2e3,), quick=quick, section="plane-strain")],
        "convergence": [Case(pressures=(25e3,), quick=quick, mesh_size=h / 1e3, fillet_radius=r,
                             units=CONVERGENCE_UNITS) for r in (0.3e-3, 0.0) for h in levels],
        "check_3d_2d": [Case(pressures=CHECK_PRESSURES, quick=quick, units=n, section=s)
                        for n in CHECK_UNITS for s in ("side-walls", "plane-strain")],
    }


def collect(quick: bool, workers: int | None = None, progress: bool = True, **kwargs) -> dict[str, list[dict]]:
    """Run (or load) every case of :func:`study_cases`; the results by group, in order.

    Parameters
    ----------
    quick : bool
        As in :func:`study_cases`.
    workers : int, optional
        Processes (None: one per core; 0: in this process).
    progress : bool
        Show progress on a terminal.
    **kwargs
        Further options of :func:`softgrasp.fem.sweep.sweep` (``cache_dir``, ``use_cache``, ``pool``, ...).

    Returns
    -------
    dict of str to list of dict
    """
    groups = study_cases(quick)
    flat = [c for cs in groups.values() for c in cs]
    res = iter(sweep(flat, workers=workers, progress=progress, **kwargs))
    return {k: [next(res) for _ in cs] for k, cs in groups.items()}


def by_channel(results) -> dict[str, dict]:
    """The results of a group keyed by channel.

    Parameters
    ----------
    results : list of dict
        Results of one group, one channel each.

    Returns
    -------
    dict of str to dict
    """
    return {r["rows"][0]["channel"]: r for r in results}


def reached(result, pressure_kpa):
    """The reached row of ``result`` at ``pressure_kpa``, or None.

    Parameters
    ----------
    result : dict
        One case's result.
    pressure_kpa : float
        Ventilation pressure (kPa).

    Returns
    -------
    dict or None
    """
    rows = [r for r in result["rows"] if r["pressure_kpa"] == pressure_kpa and r["reached"]]
    return rows[0] if rows else None


def common_pressures(results, pressures_kpa=tuple(p / 1e3 for p in PAPER_PRESSURES)) -> list[float]:
    """The pressures (kPa) that every result of ``results`` reached (state checked).

    Parameters
    ----------
    results : list of dict
        Cases' results.
    pressures_kpa : sequence of float
        Pressures to look at (kPa); the paper's five by default.

    Returns
    -------
    list of float
    """
    return [p for p in pressures_kpa if all(reached(r, p) for r in results)]


def at_common(results, key) -> dict[float, dict[str, float]]:
    """``{kPa: {channel: row[key]}}`` at every pressure all channels reached.

    Parameters
    ----------
    results : list of dict
        One group's results, one channel each.
    key : str
        The row's column (e.g. ``stress_mpa``).

    Returns
    -------
    dict
    """
    ch = by_channel(results)
    return {p: {c: reached(r, p)[key] for c, r in ch.items()} for p in common_pressures(results)}


def slope_ratio(result, key="stress_mpa", pressures_kpa=(25.0, 45.0, 65.0)):
    """The 45-65 kPa slope of ``key`` over its 25-45 kPa slope (None if a pressure was not reached).

    Parameters
    ----------
    result : dict
        One case's result.
    key : str
        The row's column.
    pressures_kpa : tuple of three float
        The pressures (kPa) bounding the two slopes.

    Returns
    -------
    float or None
    """
    rows = [reached(result, p) for p in pressures_kpa]
    if not all(rows):
        return None
    (p0, p1, p2), (s0, s1, s2) = pressures_kpa, [r[key] for r in rows]
    return ((s2 - s1) / (p2 - p1)) / ((s1 - s0) / (p1 - p0))


def sphere_forces(results) -> dict[float, dict[str, float]]:
    """The sphere runs' largest grasp force reached: ``{kPa: {channel: grasp_force_reached_n}}`` (N; 0 if none).

    Parameters
    ----------
    results : list of dict
        The ``grasp_sphere`` group's results (any order).

    Returns
    -------
    dict
    """
    out = {}
    for r in results:
        row = r["rows"][0]
        out.setdefault(row["pressure_kpa"], {})[row["channel"]] = float(r.get("grasp_force_reached_n") or 0.0)
    return out


def check_rows(results) -> list[dict]:
    """The 2D rows of the 3D check: units, section, pressure, both bending angles and stresses.

    Parameters
    ----------
    results : list of dict
        The ``check_3d_2d`` group's results, in :func:`study_cases`' order.

    Returns
    -------
    list of dict
    """
    out = []
    for case, res in zip(study_cases(False)["check_3d_2d"], results):
        for r in res["rows"]:
            out.append({"units": case.units, "section": case.section, "pressure_kpa": r["pressure_kpa"],
                        "reached": r["reached"], "bending_angle_deg": r["bending_angle_deg"],
                        "bending_angle_chord_deg": r["bending_angle_chord_deg"], "stress_mpa": r["stress_mpa"],
                        "max_von_mises_mpa": r["max_von_mises_mpa"], "min_gap_mm": r["min_gap_mm"]})
    return out


__all__ = ["CHANNELS", "CONVERGENCE_MM", "QUICK_CONVERGENCE_MM", "CONVERGENCE_UNITS", "GRASP_FORCE", "SPHERE_PRESSURES",
           "FEED_CHANNEL", "sphere_forces",
           "BLOCKED_PRESSURES", "MULLINS_PRECONDITIONING", "CHECK_PRESSURES", "CHECK_UNITS", "study_cases", "collect", "by_channel", "reached",
           "common_pressures", "at_common", "slope_ratio", "check_rows"]
