"""The live explorer's redraw: the kept 3D view against drawing the figure anew.

Each control change of the explorer (softgrasp.explore.widgets) evaluates the grasp
(softgrasp.explore.model.evaluate) and redraws its 3D view. Measured here, for a run of grasps
moving away from Table 2's (the tilt stepped by 0.5 deg, the azimuths by 1 deg):

1. ``evaluate`` alone (the numbers: eta, epsilon, the minimum grasp force, the pressures);
2. the 3D view drawn from scratch for every grasp (``softgrasp.explore.view.figure_png``), the
   baseline measured in the same run;
3. the kept view (``softgrasp.explore.view.GraspView.png``): the sphere and the axes built once,
   only the contacts, normals and fingers redrawn.

Median and worst wall time per redraw (ms) and the ratio to the baseline. Target: the 3D view
redraws in under 0.1 s (median) on this machine.

    python benchmarks/explore.py [--grasps 40]
"""

from __future__ import annotations

import argparse
import math
import time
from dataclasses import replace

import numpy as np

from softgrasp.explore import model as explore
from softgrasp.explore.view import GraspView, figure_png

TARGET_S = 0.1


def settings_run(count):
    """``count`` grasps of four fingers stepping away from the explorer's opening grasp (Table 2's)."""
    s0 = explore.Settings()
    return [replace(s0, tilt=s0.tilt + math.radians(0.5 * (i % 10)), spread=s0.spread + math.radians(i % 7))
            for i in range(count)]


def timed(fn, items):
    out = []
    for x in items:
        t = time.perf_counter()
        fn(x)
        out.append(time.perf_counter() - t)
    return np.array(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grasps", type=int, default=40)
    args = ap.parse_args()
    settings = settings_run(args.grasps)
    outcomes = [explore.evaluate(s) for s in settings]
    radius = settings[0].radius
    figure_png(outcomes[0], radius)  # warm up matplotlib's fonts and caches
    view = GraspView()
    view.png(outcomes[0], radius)
    t_eval = timed(explore.evaluate, settings)
    t_new = timed(lambda o: figure_png(o, radius), outcomes)
    t_kept = timed(lambda o: view.png(o, radius), outcomes)
    base = float(np.median(t_new))
    print(f"{args.grasps} grasps stepping away from Table 2's; times per redraw")
    print(f"{'':<36} {'median ms':>10} {'worst ms':>9} {'x baseline':>11} {'target':>7}")
    for name, t in (("evaluate (numbers only)", t_eval), ("3D view drawn anew (baseline)", t_new),
                    ("3D view kept, contacts redrawn", t_kept)):
        med = float(np.median(t))
        target = f"{'ok' if med < TARGET_S else 'SLOW':>7}" if "kept" in name else f"{'':>7}"
        print(f"{name:<36} {1e3 * med:>10.1f} {1e3 * t.max():>9.1f} {med / base:>11.2f} {target}")
    print(f"target: the kept 3D view under {1e3 * TARGET_S:.0f} ms (median)")


if __name__ == "__main__":
    main()
