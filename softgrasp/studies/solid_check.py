"""The 3D check of the 2D sections, and what a full 3D finger would cost: tables read from cached runs only.

:func:`solid_table` sets the 3D finger (:mod:`softgrasp.fem.solid_study`) of N chamber units
beside the ``side-walls`` and ``plane-strain`` sections of the same N units
(:data:`softgrasp.studies.channels.CHECK_UNITS`, at
:data:`softgrasp.studies.channels.CHECK_PRESSURES`): both bending angles and the stress, at
every pressure both reach, and the largest relative difference of the bending angle against
the agreement fixed in advance (:data:`AGREEMENT`). It reads only the cache
(``data/generated/``); :func:`run_check` computes what is missing (the 3D runs one after the
other, each on every core).

:func:`torsion_cost` says what a full-width 3D ramp finger of all its units would cost at 45
and 65 kPa, from a small record that :func:`measure_torsion_cost` writes: the cost per Newton
iteration and the iterations per kPa measured on the 3D check's runs, scaled to the whole
finger's degrees of freedom (:func:`softgrasp.fem.solid_budget.estimate`).
"""

from __future__ import annotations

import math

import numpy as np

from softgrasp import store
from softgrasp.fem import solid_budget, solid_cache, sweep
from softgrasp.fem.solid_study import SolidCase
from softgrasp.fem.case import Case
from softgrasp.finger.geometry import FingerGeometry
from softgrasp.studies.channels import CHECK_PRESSURES, CHECK_UNITS, study_cases

CHECK_MESH = 3e-3
"""Element edge (m) of the 3D check's runs. The 1-unit step finger's bend at 3 mm is within 1.6 % of its bend
at 2 mm (tip face; chord 1.5 %, stress 3.5 %; 5-25 kPa; :func:`mesh_sensitivity`), at under half the cost."""

FINER_MESH = 2e-3
"""The finer element edge (m) :data:`CHECK_MESH` is checked against."""

AGREEMENT = 0.30
"""Largest relative difference of the bending angle, side-walls section against the 3D finger, fixed in advance."""

TORSION_PRESSURES = (45e3, 65e3)
"""The pressures (Pa) at which the paper places the ramp channel's stress rise (torsion)."""

TORSION_BUDGET_S = 2 * 3600.0
"""The wall time (s) on 2 cores within which the full 3D ramp finger would be run once."""

FIT_UNITS = 1
"""Chamber units of the finger the side walls' stiffness is fitted on (:mod:`softgrasp.studies.side_wall_fit`);
the check's other units validate it."""

TABLE_SECTIONS = ("3d", "side-walls", "plane-strain")
"""The sections of the 3D check's table, in the table's order."""


def solid_cases(units=CHECK_UNITS, pressures=CHECK_PRESSURES, mesh_size: float = CHECK_MESH) -> list[SolidCase]:
    """The 3D check's solid runs: the step finger of each of ``units`` through ``pressures``.

    Parameters
    ----------
    units : iterable of int
        Chamber units of each finger.
    pressures : iterable of float
        Ventilation pressures (Pa), ascending.
    mesh_size : float
        Element edge (m).
    """
    return [SolidCase(channel="step", units=int(n), pressures=tuple(pressures), mesh_size=mesh_size) for n in units]


def mesh_sensitivity(units: int = 1, sizes=(CHECK_MESH, FINER_MESH), cache_dir=solid_cache.GENERATED) -> dict:
    """The 3D finger's bend and stress at ``sizes[0]`` relative to ``sizes[1]`` (the finer), from the cache.

    Parameters
    ----------
    units : int
    sizes : tuple of float
        The coarse and the finer element edge (m).
    cache_dir : str or pathlib.Path

    Returns
    -------
    dict
        ``rows`` (``pressure_kpa``, and the relative differences ``bending_angle_deg``,
        ``bending_angle_chord_deg``, ``stress_mpa``), ``largest`` (per key, the largest absolute
        relative difference; None without rows), ``missing``.
    """
    runs = [solid_cache.load(solid_cases((units,), mesh_size=h)[0], cache_dir, fields=False) for h in sizes]
    missing = [f"3d {h * 1e3:g} mm, {_units(units)}" for h, r in zip(sizes, runs) if r is None]
    keys = ("bending_angle_deg", "bending_angle_chord_deg", "stress_mpa")
    if missing:
        return {"rows": [], "largest": None, "missing": missing}
    coarse, fine = ({r["pressure_kpa"]: r for r in res["rows"] if r["reached"]} for res in runs)
    rows = [{"pressure_kpa": p, **{k: _relative(coarse[p][k], fine[p][k]) for k in keys}}
            for p in sorted(set(coarse) & set(fine))]
    largest = {k: max(abs(r[k]) for r in rows) for k in keys} if rows else None
    return {"rows": rows, "largest": largest, "missing": []}


def _relative(a, b):
    return None if a is None or b is None or b == 0 else (a - b) / abs(b)


def solid_table(cache_dir=solid_cache.GENERATED, cases=None) -> dict:
    """The 3D check's table from the cache: 3D, side walls and plane strain on the same N units.

    Parameters
    ----------
    cache_dir : str or pathlib.Path
        Where the records are (default ``data/generated/``).
    cases : list of SolidCase, optional
        The 3D runs (default :func:`solid_cases`); the 2D runs are the channel study's
        ``check_3d_2d`` group.

    Returns
    -------
    dict
        ``rows``: one per units, pressure and section (``units``, ``pressure_kpa``, ``section``,
        ``bending_angle_deg``, ``bending_angle_chord_deg``, ``stress_mpa``, and for the 2D
        sections ``difference`` and ``difference_chord``, relative to the 3D finger), at every
        pressure the 3D finger and both sections reached; ``largest``: the side-walls section's
        largest relative difference of the bending angle (``units``, ``pressure_kpa``,
        ``difference``, ``difference_chord``; None without rows); ``largest_unfitted``: the same over
        the units the side walls' stiffness was not fitted on (:data:`FIT_UNITS`);
        ``largest_plane_strain`` the same for plane strain; ``agreement`` (:data:`AGREEMENT`); ``agrees`` (bool, None
        without rows); ``missing``: the runs with no verified record (``"3d, 2 units"``...);
        ``sentence``: the result in words.
    """
    cases = solid_cases() if cases is None else list(cases)
    flat = {(c.units, c.section): c for c in study_cases(False)["check_3d_2d"]}
    rows, missing = [], []
    for case in cases:
        solid = solid_cache.load(case, cache_dir, fields=False)
        runs = {"3d": solid}
        for section in TABLE_SECTIONS[1:]:
            c2 = flat.get((case.units, section))
            runs[section] = None if c2 is None else sweep.load(c2, cache_dir)
        missing += [f"{s}, {_units(case.units)}" for s, r in runs.items() if r is None]
        if any(r is None for r in runs.values()):
            continue
        by = {s: {r["pressure_kpa"]: r for r in res["rows"] if r["reached"]} for s, res in runs.items()}
        for p in sorted(set.intersection(*(set(v) for v in by.values()))):
            ref = by["3d"][p]
            for s in TABLE_SECTIONS:
                r = by[s][p]
                row = {"units": case.units, "pressure_kpa": p, "section": s,
                       "bending_angle_deg": r["bending_angle_deg"], "bending_angle_chord_deg": r["bending_angle_chord_deg"],
                       "stress_mpa": r["stress_mpa"]}
                if s != "3d":
                    row["difference"] = _relative(r["bending_angle_deg"], ref["bending_angle_deg"])
                    row["difference_chord"] = _relative(r["bending_angle_chord_deg"], ref["bending_angle_chord_deg"])
                    row["difference_stress"] = _relative(r["stress_mpa"], ref["stress_mpa"])
                rows.append(row)
    largest = _largest(rows, "side-walls")
    unfitted = _largest([r for r in rows if r["units"] != FIT_UNITS], "side-walls")
    plane = _largest(rows, "plane-strain")
    agrees = None if largest is None else bool(abs(largest["difference"]) <= AGREEMENT)
    return {"rows": rows, "largest": largest, "largest_unfitted": unfitted, "largest_plane_strain": plane,
            "agreement": AGREEMENT, "agrees": agrees, "missing": missing,
            "sentence": _sentence(rows, largest, unfitted, plane, agrees, missing)}


def _largest(rows, section):
    mine = [r for r in rows if r["section"] == section and r["difference"] is not None]
    if not mine:
        return None
    r = max(mine, key=lambda r: abs(r["difference"]))
    return {k: r[k] for k in ("units", "pressure_kpa", "difference", "difference_chord", "difference_stress")}


def _units(n: int) -> str:
    return f"{n} unit{'s' if n > 1 else ''}"


def _sentence(rows, largest, unfitted, plane, agrees, missing) -> str:
    gap = f" No verified cached run for: {'; '.join(missing)}." if missing else ""
    if largest is None:
        return "The 3D check has no pressure that the 3D finger and both sections reached." + gap
    units = sorted({r["units"] for r in rows})
    kpa = sorted({r["pressure_kpa"] for r in rows})
    verdict = "within" if agrees else "outside"
    n = f"{', '.join(map(str, units))} chamber unit{'s' if len(units) > 1 or units[0] > 1 else ''}"
    return (f"Over {n} at {kpa[0]:g}-{kpa[-1]:g} kPa, the side-walls "
            f"section's bending angle (tip face) differs from the 3D finger's by at most "
            f"{100 * abs(largest['difference']):.0f} % ({_units(largest['units'])}, {largest['pressure_kpa']:g} kPa; "
            f"{'stiffer' if largest['difference'] < 0 else 'softer'}; the chord angle there by "
            f"{100 * abs(largest['difference_chord']):.0f} %), {verdict} the {100 * AGREEMENT:.0f} % fixed in "
            f"advance; plane strain by up to {100 * abs(plane['difference']):.0f} % ({_units(plane['units'])}, "
            f"{plane['pressure_kpa']:g} kPa). The side walls' stiffness is fitted on the {FIT_UNITS}-unit "
            f"finger" + ("" if unfitted is None else
                          f"; on the others, which it was not fitted on, the section is within "
                          f"{100 * abs(unfitted['difference']):.0f} % ({_units(unfitted['units'])}, "
                          f"{unfitted['pressure_kpa']:g} kPa)") + "." + gap)


def run_check(cache_dir=solid_cache.GENERATED, cases=None, progress: bool = True, threads: int | None = None) -> list:
    """Compute (or read) every run of the 3D check: the 3D fingers one after the other, then the 2D sections.

    Parameters
    ----------
    cache_dir : str or pathlib.Path
    cases : list of SolidCase, optional
        Default :func:`solid_cases`.
    progress : bool
        Bars over the load steps on a terminal.
    threads : int, optional
        NGSolve's and PARDISO's threads (default every core).

    Returns
    -------
    list of dict
        The 3D results, in the order of ``cases``.
    """
    cases = solid_cases() if cases is None else list(cases)
    out = [solid_cache.run_cached(c, cache_dir, progress=progress, threads=threads) for c in cases]
    sweep.sweep(study_cases(False)["check_3d_2d"], cache_dir=cache_dir, progress=progress)
    return out


def torsion_inputs(cases=None, channel: str = "ramp", pressures=TORSION_PRESSURES) -> dict:
    """What the torsion-cost record depends on: the measured runs' cache keys, the target finger and mesh.

    Parameters
    ----------
    cases : list of SolidCase, optional
        The timed runs (default :func:`solid_cases`).
    channel : str
        The full finger's channel.
    pressures : tuple of float
        The full finger's pressures (Pa).
    """
    cases = solid_cases() if cases is None else list(cases)
    return {"runs": [solid_cache.cache_key(c) for c in cases], "channel": channel, "pressures": list(pressures),
            "mesh_size": CHECK_MESH, "budget_s": TORSION_BUDGET_S,
            "estimate": {k: getattr(solid_budget, k) for k in ("DOFS_PER_H3", "THIN_WALL", "SHORT_EDGE_DOFS",
                                                               "MEMORY_PER_DOF", "MEMORY_EXPONENT")}}


def measure_torsion_cost(cache_dir=solid_cache.GENERATED, cases=None, channel: str = "ramp",
                         pressures=TORSION_PRESSURES) -> dict | None:
    """Estimate the full 3D finger's cost from the timed 3D check runs and record it (a cache record).

    Per timed run: seconds per Newton iteration (the load path's wall time over its iterations)
    and Newton iterations per kPa. The seconds per iteration are fitted as a power law in the
    degrees of freedom over the runs (at least linear: one run, or a fit below 1 because the
    shared machine's load changed between the runs, gives 1, a lower bound for a 3D
    factorisation), each run's cost is scaled with it to the full finger's degrees of freedom (the
    memory guard's estimate times the runs' measured over estimated counts) and the dearest is
    kept (the range is recorded); the iterations per kPa are the runs' largest, times the
    highest pressure. The times are wall times on the machine of the runs.

    Parameters
    ----------
    cache_dir : str or pathlib.Path
    cases : list of SolidCase, optional
        The timed runs (default :func:`solid_cases`).
    channel : str
        The full finger's channel (default the ramp).
    pressures : tuple of float
        Its pressures (Pa).

    Returns
    -------
    dict or None
        The record's payload (see :func:`torsion_cost`), None when no timed run is cached.
    """
    cases = solid_cases() if cases is None else list(cases)
    runs = []
    for c in cases:
        r = solid_cache.load(c, cache_dir, fields=False)
        if r is None or not r.get("timing"):
            continue
        its = sum(i for _, i in r["steps"])
        reached = max([row["pressure_kpa"] for row in r["rows"] if row["reached"]] or [0.0])
        runs.append({"units": c.units, "dofs": r["mesh"]["dofs"], "iterations": its, "reached_kpa": reached,
                     "estimated_dofs": solid_budget.estimate(c.finger_geometry(), c.mesh_size)["dofs"],
                     "path_s": r["timing"]["path_s"], "s_per_iteration": r["timing"]["path_s"] / max(its, 1),
                     "iterations_per_kpa": its / max(reached, 1e-9)})
    if not runs:
        return None
    full = FingerGeometry(channel=channel)
    est = solid_budget.estimate(full, CHECK_MESH)
    est["dofs"] = int(est["dofs"] * np.mean([r["dofs"] / r["estimated_dofs"] for r in runs]))  # less the guard's margin
    d = np.log([r["dofs"] for r in runs])
    s = np.log([r["s_per_iteration"] for r in runs])
    fit = float(np.polyfit(d, s, 1)[0]) if len(runs) > 1 and np.ptp(d) > 0 else 1.0
    slope = max(1.0, fit)  # at least linear: a smaller fit means the machine's load changed between the runs
    s_range = np.exp(s - slope * d) * est["dofs"] ** slope  # each run's cost scaled to the full finger
    iterations = max(r["iterations_per_kpa"] for r in runs) * max(pressures) / 1e3
    s_it = float(s_range.max())  # the dearest run's: the machine was loaded differently during each
    total = s_it * iterations
    payload = {"channel": channel, "units": full.n_chambers, "pressures_kpa": [p / 1e3 for p in pressures],
               "mesh_size_mm": CHECK_MESH * 1e3, "dofs": est["dofs"], "memory_gib": est["memory"] / 2**30,
               "runs": runs, "fitted_exponent": fit, "exponent": slope, "s_per_iteration": s_it,
               "s_per_iteration_range": [float(s_range.min()), s_it], "iterations": iterations,
               "wall_s": total, "wall_s_range": [float(s_range.min()) * iterations, total],
               "budget_s": TORSION_BUDGET_S, "fits": bool(total <= TORSION_BUDGET_S),
               "s_per_unit": total / full.n_chambers}
    store.write_record(store.record_path(cache_dir, "fem3d-torsion-cost", torsion_inputs(cases, channel, pressures)),
                       torsion_inputs(cases, channel, pressures), payload)
    return payload


def torsion_cost(cache_dir=solid_cache.GENERATED, cases=None) -> dict:
    """The measured cost of the full 3D ramp finger at 45 and 65 kPa, and why torsion stays not testable here.

    Parameters
    ----------
    cache_dir : str or pathlib.Path
    cases : list of SolidCase, optional
        The timed runs the record was measured on (default :func:`solid_cases`).

    Returns
    -------
    dict
        The record (``dofs``, ``memory_gib``, ``s_per_iteration``, ``iterations``, ``wall_s``,
        ``s_per_unit``, ``fits``, ``runs``...) or ``{}`` when it is missing, and ``sentence``.
    """
    inputs = torsion_inputs(cases)
    rec = store.read_record(store.record_path(cache_dir, "fem3d-torsion-cost", inputs), inputs) or {}
    if not rec:
        return {"sentence": "The full 3D ramp finger's cost has not been measured on this build "
                            "(softgrasp.studies.solid_check.measure_torsion_cost); torsion stays not testable here."}
    h = rec["wall_s"] / 3600.0
    why = (f"{'within' if rec['fits'] else 'beyond'} the {TORSION_BUDGET_S / 3600:g}-hour budget, and not run "
           "(the estimate scales the time per iteration linearly with the degrees of freedom, a lower bound for a "
           "3D factorisation, from wall times on a shared machine, an upper bound for an idle one), so torsion "
           "stays not testable here")
    rec = dict(rec)
    rec["sentence"] = (f"A full-width 3D ramp finger of {rec['units']} units ramped to "
                       f"{max(rec['pressures_kpa']):g} kPa at the {rec['mesh_size_mm']:g} mm mesh has about "
                       f"{rec['dofs']:,} degrees of freedom ({rec['memory_gib']:.1f} GiB) and would take about "
                       f"{rec['iterations']:.0f} Newton iterations of {rec['s_per_iteration_range'][0]:.0f}-"
                       f"{rec['s_per_iteration']:.0f} s: {rec['wall_s_range'][0] / 3600:.1f}-{h:.1f} h on 2 cores "
                       f"(up to {rec['s_per_unit'] / 60:.0f} min per unit), scaled from the wall time "
                       f"of the 3D check's runs on a shared machine; {why}.")
    if not math.isfinite(rec["wall_s"]):
        rec["sentence"] = "The full 3D ramp finger's cost could not be estimated; torsion stays not testable here."
    return rec


__all__ = ["CHECK_MESH", "FINER_MESH", "AGREEMENT", "TORSION_PRESSURES", "TORSION_BUDGET_S", "FIT_UNITS", "TABLE_SECTIONS",
           "solid_cases", "mesh_sensitivity", "solid_table", "run_check", "torsion_inputs", "measure_torsion_cost", "torsion_cost"]
