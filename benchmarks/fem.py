"""The finite-element finger's speed: the three channels ramped to 80 kPa, at the default mesh and in quick mode.

For each mode it prints, per channel, the elements and degrees of freedom, the
Newton iterations of every load step and the wall time of the run, then the wall
time of the whole sweep (the three channels through a process pool of ``--workers``
processes, one BLAS thread each, as :func:`softgrasp.fem.sweep.sweep` runs them), against a
baseline measured in the same run: one tangent assembly and one sparse solve of
the step finger at that mesh (the cost of a single Newton iteration), so the
sweep's time is also printed as a number of such iterations. The cache is not
used (every run is computed).

Targets (softgrasp.fem): all three channels to 80 kPa in under 3 minutes together
on 2 cores at the default mesh; the quick mode under 30 seconds.

    python benchmarks/fem.py [--workers 2] [--only quick|default]
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import time

import numpy as np

from softgrasp.fem import mesh as fmesh
from softgrasp.fem.model import SectionModel
from softgrasp.fem.study import PAPER_PRESSURES, Case, run

TARGET_S = {"default": 180.0, "quick": 30.0}


def one_iteration(case: Case) -> float:
    """Wall time (s) of one tangent assembly plus one sparse solve, at the case's mesh."""
    from softgrasp.fem import solver

    fm = fmesh.mesh_finger(case.finger_geometry(), case.mesh_size)
    model = SectionModel(fm.mesh, fm.silicone, fm.bottom, fm.cavity_facets)
    x = np.zeros(model.N)
    fixed = np.union1d(model.basis().get_dofs(facets=fm.base_facets).all(), model.inactive)
    t = time.perf_counter()
    newton_settings = solver.NewtonSettings(max_iterations=1)
    solver.newton(model, x, fixed, 1e3, settings=newton_settings, scale_h=case.mesh_size)
    return time.perf_counter() - t


def timed(case: Case):
    """One uncached run and its wall time (s), in a pool worker with one BLAS thread."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        t = time.perf_counter()
        res = run(case, keep_fields=False)
        return res, time.perf_counter() - t


def bench(mode: str, workers: int) -> None:
    quick = mode == "quick"
    cases = [Case(channel=c, pressures=PAPER_PRESSURES, quick=quick) for c in ("step", "sine", "ramp")]
    base = one_iteration(cases[0])
    t = time.perf_counter()
    with cf.ProcessPoolExecutor(max_workers=workers) as ex:
        out = list(ex.map(timed, cases))
    wall = time.perf_counter() - t
    print(f"\n{mode} mesh ({cases[0].mesh_size * 1e3:g} mm), {workers} workers")
    for c, (r, secs) in zip(cases, out):
        its = [i for _, i in r["steps"]]
        reached = [row["pressure_kpa"] for row in r["rows"] if row["reached"]]
        lim = r.get("limit_pa")
        print(f"  {c.channel:>5}: {secs:.1f} s, {r['mesh']['n_elements']} elements, {r['mesh']['dofs']} dofs, "
              f"{len(its)} load steps, "
              f"Newton iterations per step {its}, reached {reached} kPa"
              + (f" (stopped at {lim / 1e3:.4g} kPa)" if lim is not None else ""))
    print(f"  sweep wall time {wall:.1f} s = {wall / base:.0f} x one Newton iteration ({base * 1e3:.0f} ms); "
          f"target {TARGET_S[mode]:g} s: {'met' if wall < TARGET_S[mode] else 'NOT met'} "
          f"(ratio {wall / TARGET_S[mode]:.2f})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", choices=("quick", "default"), default=None)
    args = ap.parse_args()
    for mode in ("quick", "default"):
        if args.only in (None, mode):
            bench(mode, args.workers)


if __name__ == "__main__":
    main()
