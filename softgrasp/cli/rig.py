"""``softgrasp experiment``: the simulated Fig. 15b experiment on the rig (optimal against random positions).

Units at this edge: masses in g, pressures in kPa. ``--scheduler tcp://HOST:PORT`` runs the
trials on a dask.distributed cluster; otherwise a local process pool (``--workers``) runs
them. Every trial has its own seed, so the numbers do not depend on where they ran.
"""

from __future__ import annotations

from softgrasp import paper, parallel, validate
from softgrasp.cli.common import emit, flags, number
from softgrasp.rig import experiments as exp
from softgrasp.rig.protocol import MU_MAX, Protocol

RIG_FLAGS = {"masses": ("--masses-g", "g"), "trials": ("--trials", None), "seed": ("--seed", None),
         "mu": ("--mu", ""), "workers": ("--workers", None), "scheduler": ("--scheduler", None),
         "stiffness_factor": ("--stiffness-factor", "")}
"""The package's parameter names and the flags (with their units) that give them."""

RIG_EXAMPLE = """example (the sized finger, 20 trials per position; every number simulated):
  softgrasp experiment --masses-g 100 300 600 --trials 20 --seed 1"""


def register(sub) -> None:
    """Add ``experiment`` to the ``softgrasp`` command line.

    Parameters
    ----------
    sub : argparse._SubParsersAction
    """
    p = sub.add_parser("experiment", help="simulate Fig. 15b: minimum holding pressure at optimal and random positions",
                       description="The simulated rig of Figs. 9-10 runs the protocol of Section 4.3: the hand at the "
                                   "optimal (Table 2) and at random positions, water added in steps, the minimum "
                                   "ventilation pressure recorded. Everything it prints is simulated.",
                       epilog=RIG_EXAMPLE)
    p.add_argument("--shape", choices=exp.SHAPES, default="sphere", help="object: sphere (default), cylinder, cuboid")
    p.add_argument("--masses-g", type=number("mass", "g"), nargs="+", required=True, metavar="G",
                   help=f"object masses (g, {validate.RANGES['mass'].text('g')}, increasing: water is added in this order)")
    p.add_argument("--trials", type=number("trials", integer=True), required=True,
                   help=f"trials per position ({validate.RANGES['trials'].text()})")
    p.add_argument("--seed", type=number("seed", integer=True), required=True,
                   help="random seed (an integer >= 0)")
    p.add_argument("--scheduler", default=None, metavar="ADDR",
                   help="dask.distributed scheduler address tcp://HOST:PORT (default: a local process pool)")
    p.add_argument("--workers", type=number("workers", integer=True), default=None,
                   help=f"local worker processes ({validate.RANGES['workers'].text()}; default: one per CPU; 0: in this process)")
    p.add_argument("--finger", choices=exp.FINGERS, default="sized",
                   help="sized (default): a geometry sized to hold the paper's 600 g (sized, not measured); "
                        "default: softgrasp's default finger (weak: holds up to about 150 g); calibrated: the "
                        "default finger with its silicone stiffness scaled to the finite-element finger (the "
                        "channel chapter's fit unless --stiffness-factor)")
    p.add_argument("--stiffness-factor", type=number("stiffness_factor"), default=None, metavar="C",
                   help=f"silicone stiffness factor of the calibrated finger ({validate.RANGES['stiffness_factor'].text()}; only "
                        "with --finger calibrated; default the channel chapter's fit)")
    p.add_argument("--mu", type=number("mu"), default=paper.MU,
                   help=f"mean friction coefficient ({validate.RANGES['mu'].text()}; default {paper.MU:g}, assumed)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=experiment_cmd)


def _fmt(v, spec="8.2f", missing="not held"):
    width = int(spec.split(".")[0])
    return f"{v:{spec}}" if v is not None else f"{missing:>{width}}"


def experiment_cmd(args) -> int:
    """``softgrasp experiment``: the simulated Fig. 15b table, printed.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
    """
    masses = [m * 1e-3 for m in args.masses_g]
    with flags(RIG_FLAGS):
        if args.scheduler is not None:
            parallel.check_scheduler(args.scheduler)
        if args.stiffness_factor is not None and args.finger != "calibrated":
            raise validate.ParameterError("--stiffness-factor", "given with --finger calibrated only",
                                          args.stiffness_factor, note=f"not with --finger {args.finger}")
        protocol = Protocol(mu=args.mu)
        finger = exp.make_finger(args.finger, stiffness_factor=args.stiffness_factor)
        setup = exp.shape_setup(args.shape, finger, protocol)
        exp.check_run(masses, args.trials, args.seed)
        with parallel.executor(workers=args.workers, scheduler=args.scheduler) as pool:
            res = exp.run(setup, masses, args.trials, args.seed, pool=pool, progress=True)
    out = exp.table(res)
    payload = {"shape": args.shape, "finger": args.finger, "mu": protocol.mu, "mu_sd": protocol.mu_sd,
               "mu_min": protocol.mu_min, "mu_max": MU_MAX, "trials": args.trials, "seed": args.seed, "simulated": True, **out}
    lines = [f"simulated rig: {args.shape}, {args.finger} finger, mu = {protocol.mu:g} (sd {protocol.mu_sd:g}, "
             f"each contact drawn within [{protocol.mu_min:g}, {MU_MAX:g}]), {args.trials} trials per position, seed {args.seed}; "
             "minimum ventilation pressure (kPa) over the trials that held",
             f"{'mass (g)':>9} {'optimal':>8} {'sd':>6} {'random':>8} {'sd':>6} {'held opt':>9} {'held rnd':>9}"]
    for r in out["rows"]:
        none = {p: "not held" if r[f"held_fraction_{p}"] is not None else "-" for p in ("optimal", "random")}
        lines.append(f"{r['mass_g']:9.4g} {_fmt(r['optimal_mean_kpa'], missing=none['optimal'])} "
                     f"{_fmt(r['optimal_sd_kpa'], '6.2f', '-')} "
                     f"{_fmt(r['random_mean_kpa'], missing=none['random'])} {_fmt(r['random_sd_kpa'], '6.2f', '-')} "
                     f"{_fmt(r['held_fraction_optimal'], '9.2f', '-')} {_fmt(r['held_fraction_random'], '9.2f', '-')}")
    if out["solver_failures"]:
        lines.append(f"{out['solver_failures']} trial mass(es) had no answer from the cone program after its retries: "
                     "counted apart, neither held nor not held, in no mean ('-': none decided)")
    red = out["mean_reduction_pct"]
    lines.append("mean reduction at the optimal position: " + (f"{red:.2f} % (simulated; the paper measured 13.05 %)"
                                                              if red is not None else "none (no mass held at both)"))
    emit(payload, args.json, lines)
    return 0


__all__ = ["RIG_FLAGS", "register", "experiment_cmd"]
