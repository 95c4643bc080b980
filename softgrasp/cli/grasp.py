"""``softgrasp optimize`` and ``softgrasp quality``: the grasp position and its quality.

Units at this edge: radius in mm, mass in g, angles in degrees. JSON output
gives ``eta`` in SI (radius in metres), forces in N; a force that does not
exist (the grasp cannot hold the object) is ``null`` beside ``"feasible": false``.
Bad input exits 2 with one line naming the flag; a solver that fails exits 1
with one line carrying the solver's words.
"""

from __future__ import annotations

import functools
import sys

import numpy as np

from softgrasp import force, ga, grasp, quality as quality_metrics, validate
from softgrasp.cli import emit

DEFAULT_MU = 0.5
"""Friction coefficient assumed when ``--mu`` is not given (the paper states none)."""
RADIUS_MM = (1e3 * grasp.RADIUS_RANGE[0], 1e3 * grasp.RADIUS_RANGE[1])
MASS_G_MAX = 1e3 * grasp.MASS_MAX


def _load_flags(p):
    p.add_argument("--mass-g", type=float,
                   help=f"object mass (g, 0 to {MASS_G_MAX:g}); with it the minimum grasp force is reported")
    p.add_argument("--mu", type=float, default=None,
                   help=f"Coulomb friction coefficient, {grasp.MU_RANGE[0]:g} to {grasp.MU_RANGE[1]:g} (default {DEFAULT_MU}, an "
                        "assumption: the paper gives none)")
    p.add_argument("--cone", choices=grasp.CONES, default="exact",
                   help="friction cone of the minimum grasp force: exact (default, a second-order cone "
                        "program), inner or outer polygon (a linear program)")
    p.add_argument("--facets", type=int, default=8,
                   help=f"facets of the inner/outer polygonal cone (3 to {grasp.FACETS_MAX}; default 8)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _radius_flag(p):
    p.add_argument("--radius-mm", type=float, default=54.0,
                   help=f"sphere radius A (mm, {RADIUS_MM[0]:g} to {RADIUS_MM[1]:g}; default 54, Section 4.3)")


def register(sub) -> None:
    p = sub.add_parser("optimize", help="search the optimal grasp position with the genetic algorithm")
    _radius_flag(p)
    p.add_argument("--fingers", type=int, default=4, help="number of fingers, 2 to 8 (default 4)")
    p.add_argument("--alpha-range", type=float, nargs=2, metavar=("LO", "HI"), default=[0.0, 90.0],
                   help="search interval of every alpha (deg, within [0, 180]; default 0 90)")
    p.add_argument("--beta-range", type=float, nargs=2, metavar=("LO", "HI"), default=[0.0, 360.0],
                   help="search interval of every beta (deg, within [0, 360]; default 0 360)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--objective", choices=ga.OBJECTIVES, default="eta",
                   help="eta: maximise sqrt(det(G G^T)) (the paper's); force: minimise the minimum grasp force")
    p.add_argument("--config", choices=tuple(ga.CONFIGS), default="best",
                   help="best (default): GA + local polish; paper: the paper's settings")
    p.add_argument("--population", type=int, help="population size (default: the configuration's)")
    p.add_argument("--generations", type=int, help="generations (default: the configuration's)")
    p.add_argument("--require-hold", action="store_true",
                   help="Eq. (19)'s constraints: a grasp that cannot hold --mass-g with --mu does not count")
    p.add_argument("--variant", choices=grasp.VARIANTS, default="corrected",
                   help="cross-product matrix of Eq. (8): corrected (default) or printed")
    _load_flags(p)
    p.set_defaults(func=optimize)

    q = sub.add_parser("quality", help="quality metrics of one grasp")
    _radius_flag(q)
    q.add_argument("--alpha", type=float, nargs="+", required=True, help="alpha of each contact (deg, 0 to 180)")
    q.add_argument("--beta", type=float, nargs="+", required=True, help="beta of each contact (deg)")
    q.add_argument("--variant", choices=grasp.VARIANTS, default="corrected",
                   help="cross-product matrix of Eq. (8) used for eta")
    q.add_argument("--epsilon-facets", type=int, default=8,
                   help=f"edges of the polygonal cone of the epsilon metrics (3 to "
                        f"{quality_metrics.EPSILON_FACETS_MAX}, fewer for many contacts; default 8)")
    _load_flags(q)
    q.set_defaults(func=quality)


def _solver_failure_exits_1(command):
    """A solver that stops without an answer is a failure (exit 1, its words), never "infeasible"."""
    @functools.wraps(command)
    def run(args):
        try:
            return command(args)
        except force.SolverError as exc:
            sys.stderr.write(f"softgrasp: error: {exc}\n")
            return 1
    return run


def _radius(args) -> float:
    return grasp.check_scalar("--radius-mm", args.radius_mm, *RADIUS_MM, "mm") / 1000.0


def _check_load(args):
    mass = None
    if args.mass_g is not None:
        mass = grasp.check_scalar("--mass-g", args.mass_g, 0.0, MASS_G_MAX, "g") / 1000.0
    mu = DEFAULT_MU if args.mu is None else grasp.check_mu_value(args.mu, "--mu")
    grasp.check_facets(args.facets, "--facets")
    return mass, mu


@_solver_failure_exits_1
def optimize(args) -> int:
    radius = _radius(args)
    validate.integer("--fingers", args.fingers, grasp.MIN_FINGERS, grasp.MAX_FINGERS)
    ar = validate.interval("--alpha-range", *args.alpha_range, 0.0, 180.0, "deg")
    br = validate.interval("--beta-range", *args.beta_range, 0.0, 360.0, "deg")
    validate.integer("--seed", args.seed, 0)
    overrides = {}
    if args.population is not None:
        overrides["population"] = validate.integer("--population", args.population, 2, ga.POPULATION_MAX)
    if args.generations is not None:
        overrides["generations"] = validate.integer("--generations", args.generations, 0, ga.GENERATIONS_MAX)
    mass, mu = _check_load(args)
    if mass is None and (args.objective == "force" or args.require_hold):
        flag = "--objective force" if args.objective == "force" else "--require-hold"
        raise ValueError(f"--mass-g must be given (>= 0) with {flag}")
    cfg = ga.CONFIGS[args.config]
    if "population" in overrides and cfg.elite >= overrides["population"]:
        raise ValueError(f"--population must be > {cfg.elite} (the elite of config {args.config}), "
                         f"got {overrides['population']}")
    if "population" in overrides and cfg.tournsize > overrides["population"]:
        raise ValueError(f"--population must be >= {cfg.tournsize} (the tournament of config {args.config}), "
                         f"got {overrides['population']}")
    uses_load = args.objective == "force" or args.require_hold
    res = ga.optimize(radius, args.fingers, np.deg2rad(ar), np.deg2rad(br), args.objective, args.config,
                      args.seed, mass=mass if uses_load else None, mu=mu if uses_load else None,
                      variant=args.variant, progress=not args.json, require_hold=args.require_hold,
                      cone=args.cone, facets=args.facets, **overrides)
    out = {"alpha_deg": np.rad2deg(res.alpha), "beta_deg": np.rad2deg(res.beta),
           "eta": float(grasp.eta(res.alpha, res.beta, radius, args.variant)),
           "objective": args.objective, "fitness": res.fitness, "config": args.config, "seed": args.seed,
           "fingers": args.fingers, "radius_m": radius, "nevals": res.nevals, "variant": args.variant,
           "require_hold": args.require_hold}
    if mass is not None:
        out.update(_force(res.alpha, res.beta, radius, mass, mu, args))
    if args.objective == "force" and not out["feasible"]:
        out["fitness"] = None  # no grasp in the bounds holds the object
    lines = [f"{'contact':>7} {'alpha (deg)':>12} {'beta (deg)':>11}"]
    lines += [f"{i + 1:>7} {a:12.2f} {b:11.2f}" for i, (a, b) in enumerate(zip(out["alpha_deg"], out["beta_deg"]))]
    lines.append(f"eta = {out['eta']:.6g} (A = {radius:g} m, {args.variant} G), {res.nevals} evaluations")
    if mass is not None:
        lines.append(_force_line(out))
    emit(out, args.json, lines)
    return 0


def _force(alpha, beta, radius, mass, mu, args) -> dict:
    r = force.min_grasp_force(alpha, beta, radius, mass, mu, args.facets, args.cone)
    return {"mass_kg": mass, "mu": mu, "cone": args.cone, "feasible": r.feasible,
            "min_normal_force_n": r.max_normal_force if r.feasible else None}


def _force_line(out) -> str:
    if not out["feasible"]:
        return (f"infeasible: no forces within the friction cones (mu = {out['mu']:g}, {out['cone']} cone) "
                f"hold {out['mass_kg']:g} kg")
    return (f"minimum grasp force = {out['min_normal_force_n']:.6g} N (mass {out['mass_kg']:g} kg, "
            f"mu = {out['mu']:g}, {out['cone']} cone)")


@_solver_failure_exits_1
def quality(args) -> int:
    radius = _radius(args)
    validate.same_length("--alpha", args.alpha, "--beta", args.beta)
    n = validate.integer("number of contacts (--alpha values)", len(args.alpha), grasp.MIN_FINGERS,
                         grasp.MAX_FINGERS)
    a = np.deg2rad(validate.in_range("--alpha", args.alpha, 0.0, 180.0, "deg"))
    b = np.deg2rad(validate.finite("--beta", args.beta))
    m = validate.integer("--epsilon-facets", args.epsilon_facets, 3, quality_metrics.EPSILON_FACETS_MAX)
    quality_metrics.check_linf_cost(n, m, "--epsilon-facets")
    mass, mu = _check_load(args)
    q = quality_metrics.quality(a, b, radius, mu=mu, variant=args.variant, epsilon_facets=m)
    out = {"alpha_deg": list(args.alpha), "beta_deg": list(args.beta), **q, "radius_m": radius, "mu": mu,
           "variant": args.variant, "epsilon_facets": m}
    if mass is not None:
        out.update(_force(a, b, radius, mass, mu, args), facets=args.facets)
    lines = [f"eta = {q['eta']:.6g} (A = {radius:g} m, {args.variant} G)",
             f"Ferrari-Canny epsilon: L1 = {q['epsilon_l1']:.6g}, Linf = {q['epsilon_linf']:.6g} "
             f"(mu = {mu:g}, {m}-edge cones)",
             f"smallest singular value = {q['min_singular_value']:.6g}, isotropy = {q['isotropy']:.6g}"]
    if mass is not None:
        lines.append(_force_line(out))
    emit(out, args.json, lines)
    return 0
