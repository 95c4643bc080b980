"""The finite-element finger's speed: the three channels ramped to 80 kPa per section, at the default mesh and quick,
and the 3D check of 2 units at 25 kPa.

For each mode and section it prints, per channel, the elements and degrees of
freedom, the Newton iterations and the contact (augmented-Lagrangian) iterations of
every load step and the wall time of the run, then the wall time of the whole sweep
(the three channels through a process pool of ``--workers`` processes, one BLAS
thread each, as :func:`softgrasp.fem.sweep.sweep` runs them), against a baseline
measured in the same run: the cost of one Newton iteration of the step finger at
that mesh and section (a run to 1 kPa, less its meshing, over its Newton iterations),
so every time is also printed as a number of such iterations. The cache is not used.

The 3D check (``--only 3d``): the solid step finger of 2 units
(:mod:`softgrasp.fem.solid_study`) at the 3D check's mesh
(:data:`softgrasp.studies.solid_check.CHECK_MESH`), ramped to 25 kPa with contact of the
facing walls: elements, degrees of freedom, the Newton iterations of every load step, the
contact iterations (the times the pairs were found) per reported pressure, and the wall
time, against a baseline measured in the same run: the 1-unit finger at the same mesh to
1 kPa (before its slots close), per Newton iteration. Target: under 10 minutes on 2 cores.

Targets (softgrasp.fem): the three channels to 80 kPa in the default section
(side walls) at the default mesh in under 3 minutes together on 2 cores; the quick
mode under 30 seconds. The machine may be shared: the ratios to the baseline say
more than the seconds.

Then, per mode, the sphere grasp of the channel study (the step finger at 25 kPa, a
rigid circle pressed on its grasping face under displacement control towards 1 N,
:mod:`softgrasp.fem.press`): its travel steps, Newton and contact iterations, the
force reached and why it stopped, and its wall time (no target: it is reported).

    python benchmarks/fem.py [--workers 2] [--only quick|default|3d] [--section side-walls|plane-strain|both]
                             [--no-sphere]
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import os
import time


from softgrasp.fem import solid_study
from softgrasp.fem.case import PAPER_PRESSURES, Case
from softgrasp.fem.study import run, section_mesh
from softgrasp.studies import solid_check

TARGET_S = {"default": 180.0, "quick": 30.0, "3d": 600.0}


def one_iteration(case: Case) -> float:
    """Wall time (s) of one Newton iteration at the case's mesh and section: a run to 1 kPa, less its meshing,
    over its Newton iterations."""
    small = Case(channel=case.channel, pressures=(1e3,), quick=case.quick, section=case.section)
    t = time.perf_counter()
    section_mesh(small)
    mesh_s = time.perf_counter() - t
    t = time.perf_counter()
    res = run(small, keep_fields=False)
    wall = time.perf_counter() - t - mesh_s
    return wall / max(1, sum(s[1] for s in res["steps"]))


def bench_3d(threads: int = 2) -> float:
    """The 3D check of 2 units at 25 kPa against the 1-unit finger's Newton iteration at the same mesh."""
    h = solid_check.CHECK_MESH
    base_run = solid_study.run(solid_study.SolidCase(units=1, pressures=(1e3,), mesh_size=h), keep_fields=False,
                               threads=threads)
    base = base_run["timing"]["path_s"] / max(1, sum(i for _, i in base_run["steps"]))
    case = solid_study.SolidCase(units=2, pressures=(5e3, 10e3, 15e3, 20e3, 25e3), mesh_size=h)
    t = time.perf_counter()
    r = solid_study.run(case, keep_fields=False, progress=True, threads=threads)
    wall = time.perf_counter() - t
    its = [i for _, i in r["steps"]]
    reached = [row["pressure_kpa"] for row in r["rows"] if row["reached"]]
    contact = {row["pressure_kpa"]: row["contact_iterations"] for row in r["rows"] if row["reached"]}
    print(f"\n3D check, step finger of 2 units to 25 kPa, {h * 1e3:g} mm mesh, {threads} threads; baseline: one Newton "
          f"iteration of the 1-unit finger at 1 kPa = {base:.2f} s ({base_run['mesh']['dofs']} dofs)")
    print(f"  {r['mesh']['n_elements']} elements, {r['mesh']['dofs']} dofs, {len(its)} load steps, {sum(its)} Newton "
          f"iterations (per step {its}), contact iterations per reported pressure {contact}, reached {reached} kPa"
          + (f" (stopped at {r['limit_pa'] / 1e3:.4g} kPa)" if r.get("limit_pa") is not None else ""))
    print(f"  wall time {wall:.1f} s (meshing {r['timing']['build_s']:.1f} s) = {wall / base:.0f} x the baseline "
          f"iteration; {r['timing']['path_s'] / max(1, sum(its)):.2f} s per Newton iteration = "
          f"{r['timing']['path_s'] / max(1, sum(its)) / base:.2f} x the baseline; target {TARGET_S['3d']:g} s: "
          f"{'met' if wall < TARGET_S['3d'] else 'NOT met'} (ratio {wall / TARGET_S['3d']:.2f})")
    return wall


def timed(case: Case):
    """One uncached run and its wall time (s), in a pool worker with one BLAS thread."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        t = time.perf_counter()
        res = run(case, keep_fields=False)
        return res, time.perf_counter() - t


def bench(mode: str, section: str, workers: int) -> float:
    quick = mode == "quick"
    cases = [Case(channel=c, pressures=PAPER_PRESSURES, quick=quick, section=section) for c in ("step", "sine", "ramp")]
    base = one_iteration(cases[0])
    t = time.perf_counter()
    with cf.ProcessPoolExecutor(max_workers=workers) as ex:
        out = list(ex.map(timed, cases))
    wall = time.perf_counter() - t
    print(f"\n{mode} mesh ({cases[0].mesh_size * 1e3:g} mm), {section} section, {workers} workers; baseline: one "
          f"Newton iteration of the step finger = {base * 1e3:.0f} ms")
    for c, (r, secs) in zip(cases, out):
        its = [s[1] for s in r["steps"]]
        aug = [s[2] for s in r["steps"]]
        reached = [row["pressure_kpa"] for row in r["rows"] if row["reached"]]
        lim = r.get("limit_pa")
        print(f"  {c.channel:>5}: {secs:.1f} s = {secs / base:.0f} iterations' worth, {r['mesh']['n_elements']} "
              f"elements, {r['mesh']['dofs']} dofs, {len(its)} load steps, {sum(its)} Newton iterations "
              f"(per step {its}), {sum(aug)} contact iterations (per step {aug}), reached {reached} kPa"
              + (f" (stopped at {lim / 1e3:.4g} kPa: {r.get('stopped') or 'Newton failed'})" if lim is not None
                 else ""))
    print(f"  sweep wall time {wall:.1f} s = {wall / base:.0f} x one Newton iteration; target "
          f"{TARGET_S[mode]:g} s: {'met' if wall < TARGET_S[mode] else 'NOT met'} (ratio {wall / TARGET_S[mode]:.2f})")
    return wall


def bench_sphere(mode: str) -> float:
    """The step finger's sphere grasp at 25 kPa towards 1 N, in this process: iterations, force, wall time."""
    case = Case(channel="step", pressures=(25e3,), quick=mode == "quick", grasp_force=1.0, grasp_load="sphere")
    base = one_iteration(Case(channel="step", pressures=(25e3,), quick=mode == "quick"))
    t = time.perf_counter()
    r = run(case, keep_fields=False)
    secs = time.perf_counter() - t
    n_press = len(r["grasp_path"]) - 1  # the accepted travel steps (the path starts at first touch)
    press_steps = r["steps"][len(r["steps"]) - n_press:]
    row = r["rows"][0]
    print(f"\n{mode} mesh ({case.mesh_size * 1e3:g} mm), sphere grasp (step, 25 kPa, target 1 N): {secs:.1f} s = "
          f"{secs / base:.0f} x one Newton iteration ({base * 1e3:.0f} ms), {r['mesh']['dofs']} dofs; "
          f"{len(press_steps)} travel steps, {sum(s[1] for s in press_steps)} Newton iterations "
          f"(per step {[s[1] for s in press_steps]}), {sum(s[2] for s in press_steps)} contact iterations; "
          f"force reached {r['grasp_force_reached_n']:.4g} N at {row['sphere_travel_mm']:.3g} mm of travel, "
          f"penetration {row['sphere_penetration_mm'] * 1e3:.2g} um"
          + (f"; stopped: {r['stopped']}" if r["stopped"] else ""))
    return secs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", choices=("quick", "default", "3d"), default=None)
    ap.add_argument("--section", choices=("side-walls", "plane-strain", "both"), default="both")
    ap.add_argument("--no-sphere", action="store_true", help="skip the sphere grasp")
    args = ap.parse_args()
    print(f"{os.cpu_count()} cores; load average {os.getloadavg()[0]:.1f} at the start (a shared machine is slower)")
    sections = ("side-walls", "plane-strain") if args.section == "both" else (args.section,)
    for mode in ("quick", "default"):
        if args.only in (None, mode):
            for section in sections:
                bench(mode, section, args.workers)
            if not args.no_sphere:
                bench_sphere(mode)
    if args.only in (None, "3d"):
        bench_3d(threads=args.workers)


if __name__ == "__main__":
    main()
