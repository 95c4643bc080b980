"""Table 2's chapter: the optimal grasp position beside the exact optimum, the bounds that reproduce it.

Every function is one section of the chapter ``table2_optimal_grasp``: the GA's optimum with
softgrasp's and with the paper's settings (:func:`optimum`), the closed-form optima it is
measured against (:func:`reference_grasps`) and the sweep over search bounds on alpha
(:func:`bounds_sweep`); the problem varied is :mod:`softgrasp.studies.grasp_variants`'. Angles are given in
degrees at this edge (the chapter's parameters) and returned in radians inside each result
unless a key says ``_deg``; lengths in m, masses in kg, eta in m^3, forces in N.
"""

from __future__ import annotations

import numpy as np

from softgrasp import paper, validate
from softgrasp.grasp import force as grasp_force
from softgrasp.grasp import ga
from softgrasp.grasp import matrix as grasp_matrix
from softgrasp.studies import report

SWEEP_DEG = ((0.0, 90.0), (0.0, 180.0), (0.0, 91.65), (91.65, 180.0), (90.0, 180.0), (80.0, 100.0))
"""The alpha bounds (deg) of the bounds sweep: which of them reproduces Table 2?"""

MATCH_ALPHA_DEG = 0.05
"""An optimum reproduces Table 2 when every alpha is within this of 91.65 deg (deg) ..."""

MATCH_GAP_DEG = 2.0
"""... and every beta gap within this of 90 deg (deg)."""


def radius_m(radius_mm: float) -> float:
    """The sphere's radius in m from the chapter's ``radius_mm``, checked (positive).

    Parameters
    ----------
    radius_mm : float
        Radius (mm).

    Returns
    -------
    float
        m.
    """
    return float(validate.positive("radius_mm", radius_mm)) / 1000.0


def bounds_text(alpha_range_deg) -> str:
    """``"alpha in [lo, hi] deg"``, the way the chapter names a search bound.

    Parameters
    ----------
    alpha_range_deg : sequence of two floats
        Bounds (deg).

    Returns
    -------
    str
    """
    return f"alpha in [{alpha_range_deg[0]:g}, {alpha_range_deg[1]:g}] deg"


def fitness_label(objective: str) -> str:
    """The axis label of an objective's fitness, with its unit.

    Parameters
    ----------
    objective : str
        ``"eta"`` or ``"force"``.

    Returns
    -------
    str
    """
    return "eta (m$^3$)" if objective == "eta" else "min grasp force (N)"


def sizes(quick: bool, seeds: int) -> dict:
    """The chapter's sample sizes: GA runs, generations, random grasps; reduced when ``quick``.

    Parameters
    ----------
    quick : bool
        Reduced settings (tests, CI).
    seeds : int
        GA runs with the paper's settings in a full run.

    Returns
    -------
    dict
        ``runs`` (GA runs with the paper's settings), ``generations`` (theirs), ``random``
        (random grasps of the printed-against-corrected comparison), ``two`` (random two-contact
        grasps), ``force_population`` and ``force_generations`` (the force objective's GA).
    """
    quick = bool(quick)
    return dict(runs=2 if quick else int(validate.integer("seeds", seeds, 1)),
                generations=25 if quick else 100, random=2_000 if quick else 50_000,
                two=500 if quick else 10_000, force_population=20 if quick else 60,
                force_generations=5 if quick else 20)


def aligned(beta, beta1: float) -> np.ndarray:
    """``beta`` (rad) sorted and turned about z so that the first sits at ``beta1`` (rad).

    eta does not change when the contacts turn about z (Eq. 15), so the turn only lines a
    grasp up with Table 2 for the eye.

    Parameters
    ----------
    beta : array_like
        Azimuths (rad).
    beta1 : float
        Where the first azimuth (in increasing order) goes (rad).

    Returns
    -------
    numpy.ndarray
        The turned azimuths in [0, 2 pi), sorted (rad).
    """
    b = np.sort(np.mod(beta, 2 * np.pi))
    return np.sort(np.mod(b - b[0] + beta1, 2 * np.pi))


def beta_gaps_deg(beta) -> np.ndarray:
    """The gaps between neighbouring azimuths (deg), ``beta`` in rad, in increasing order.

    Parameters
    ----------
    beta : array_like
        Azimuths (rad).

    Returns
    -------
    numpy.ndarray
        ``len(beta) - 1`` gaps (deg).
    """
    return np.diff(np.sort(np.rad2deg(np.mod(beta, 2 * np.pi))))


def max_normal_force(alpha, beta, radius: float, mass: float, mu: float) -> float:
    """The largest contact normal force (N) of the minimum grasp force (Eqs. 12-14, the exact cone).

    Parameters
    ----------
    alpha, beta : array_like
        Contact angles (rad).
    radius : float
        Sphere radius (m).
    mass : float
        Sphere mass (kg).
    mu : float
        Friction coefficient (-).

    Returns
    -------
    float
        N.
    """
    return grasp_force.min_grasp_force(alpha, beta, radius, mass, mu).max_normal_force


def optimum(radius: float, fingers: int, alpha_range_deg, beta_range_deg, objective: str, seed: int,
            size: dict, mass: float, mu: float) -> dict:
    """The GA's optimum: ``config="best"`` once, ``config="paper"`` with ``size["runs"]`` seeds.

    Parameters
    ----------
    radius : float
        Sphere radius A (m).
    fingers : int
        Number of contacts.
    alpha_range_deg, beta_range_deg : sequence of two floats
        Search bounds (deg).
    objective : str
        ``"eta"`` (Eq. 15) or ``"force"`` (the minimum grasp force, with ``mass`` and ``mu``).
    seed : int
        Seed of the best run and of the first paper run (the others ``seed + i``).
    size : dict
        :func:`sizes`.
    mass : float
        Sphere mass (kg), for the force objective and the force column.
    mu : float
        Friction coefficient (-).

    Returns
    -------
    dict
        ``best`` and ``runs`` (:class:`softgrasp.grasp.ga.GAResult`), ``median_run`` (the
        paper run of median fitness), ``bounds`` (rad), ``table2`` (Table 2's ``alpha``,
        ``beta`` in rad, ``eta`` in m^3), and the inputs.
    """
    A = float(validate.positive("radius", radius))
    bounds = dict(alpha_range=np.deg2rad(alpha_range_deg), beta_range=np.deg2rad(beta_range_deg))
    load = dict(mass=mass, mu=mu) if objective == "force" else {}
    best = ga.optimize(A, fingers, objective=objective, config="best", seed=seed, **bounds, **load)
    runs = [ga.optimize(A, fingers, objective=objective, config="paper", seed=seed + i,
                        generations=size["generations"], **bounds, **load) for i in range(size["runs"])]
    median_run = sorted(runs, key=lambda r: r.fitness)[len(runs) // 2]
    t2_alpha, t2_beta = (np.deg2rad(np.array(v)) for v in paper.table2())
    table2 = dict(alpha=t2_alpha, beta=t2_beta, eta=float(grasp_matrix.eta(t2_alpha, t2_beta, A)))
    return dict(radius=A, fingers=int(fingers), objective=objective, seed=int(seed), mass=mass, mu=mu,
                alpha_range_deg=list(alpha_range_deg), beta_range_deg=list(beta_range_deg),
                bounds=bounds, best=best, runs=runs, median_run=median_run, table2=table2, size=size)


def runs_title(opt: dict) -> str:
    """``"N runs with the paper's settings, seeds a..b"`` for :func:`optimum`'s paper runs.

    Parameters
    ----------
    opt : dict
        :func:`optimum`.

    Returns
    -------
    str
    """
    n, seed = len(opt["runs"]), opt["seed"]
    return f"{n} runs with the paper's settings, seeds {seed}..{seed + n - 1}"


def square_bound(opt: dict, ref: dict):
    """The exact optimum (m^3) when :func:`optimum` searched the hemisphere for eta with four contacts, else None.

    Parameters
    ----------
    opt : dict
        :func:`optimum`.
    ref : dict
        :func:`reference_grasps`.

    Returns
    -------
    float or None
    """
    ok = opt["objective"] == "eta" and opt["fingers"] == 4 and opt["alpha_range_deg"][1] <= 90
    return ref["eta_square"] if ok else None


def reference_grasps(radius: float) -> dict:
    """The closed-form optima of four contacts: the equatorial square and the regular tetrahedron.

    Parameters
    ----------
    radius : float
        Sphere radius (m).

    Returns
    -------
    dict
        ``square`` and ``tetrahedron``: ``(alpha, beta)`` (rad); ``eta_square`` (the optimum
        with every alpha <= 90 deg, 32 A^3) and ``eta_tetrahedron`` (without bounds,
        8 (8/3)^(3/2) A^3), m^3.
    """
    th = np.arccos(-1 / 3)
    return dict(square=(np.full(4, np.pi / 2), np.arange(4) * np.pi / 2),
                tetrahedron=(np.array([0.0, th, th, th]), np.deg2rad([0.0, 0.0, 120.0, 240.0])),
                eta_square=grasp_matrix.eta_optimum(4, radius, True),
                eta_tetrahedron=grasp_matrix.eta_optimum(4, radius, False))


def optimum_gaps(opt: dict, ref: dict) -> dict:
    """How far Table 2 and our optima fall short of the closed forms (relative).

    Parameters
    ----------
    opt : dict
        :func:`optimum`.
    ref : dict
        :func:`reference_grasps`.

    Returns
    -------
    dict
        ``table2_square`` and ``table2_tetrahedron`` (Table 2's eta below each optimum),
        ``best`` (our best run below the square; NaN unless eta with four contacts),
        ``paper`` (the median over the paper runs), ``best_nevals``, ``paper_nevals``.
    """
    eta_t2, sq = opt["table2"]["eta"], ref["eta_square"]
    best = opt["best"]
    four_eta = opt["objective"] == "eta" and opt["fingers"] == 4
    return dict(table2_square=1 - eta_t2 / sq, table2_tetrahedron=1 - eta_t2 / ref["eta_tetrahedron"],
                best=1 - best.fitness / sq if four_eta else float("nan"),
                paper=float(np.median([1 - r.fitness / sq for r in opt["runs"]])),
                best_nevals=best.nevals, paper_nevals=opt["median_run"].nevals)


def gap_sentences(gaps: dict) -> str:
    """The two sentences of :func:`optimum_gaps`, wrapped to :data:`softgrasp.studies.report.LINE_WIDTH` characters.

    Parameters
    ----------
    gaps : dict
        :func:`optimum_gaps`.

    Returns
    -------
    str
    """
    lines = [f"Table 2's eta is {100 * gaps['table2_square']:.3f} % below the hemisphere optimum "
             f"and {100 * gaps['table2_tetrahedron']:.2f} % below the unconstrained one.",
             f"Our best configuration: relative gap {gaps['best']:.1e} to the square "
             f"after {gaps['best_nevals']} evaluations; the paper's settings: median gap "
             f"{gaps['paper']:.1e} after {gaps['paper_nevals']} evaluations."]
    return report.paragraphs(lines)


def bounds_sweep(radius: float, beta_range_deg, seed: int, sweep=SWEEP_DEG) -> dict:
    """The exact optimum (``config="best"``) of four contacts for each alpha bound of ``sweep``.

    Parameters
    ----------
    radius : float
        Sphere radius (m).
    beta_range_deg : sequence of two floats
        Bounds of every beta (deg).
    seed : int
        The GA's seed.
    sweep : sequence of (float, float)
        Alpha bounds (deg).

    Returns
    -------
    dict
        By ``"lo-hi"``: ``eta`` (m^3), ``alpha_deg``, ``beta_deg``, ``gaps_deg`` and
        ``reproduces`` (every alpha within :data:`MATCH_ALPHA_DEG` of 91.65 deg and every beta
        gap within :data:`MATCH_GAP_DEG` of 90 deg).
    """
    out = {}
    for lo, hi in sweep:
        r = ga.optimize(radius, 4, np.deg2rad([lo, hi]), np.deg2rad(beta_range_deg), config="best", seed=seed)
        gaps = beta_gaps_deg(r.beta)
        match = bool(np.all(np.abs(np.rad2deg(r.alpha) - 91.65) < MATCH_ALPHA_DEG)
                     and np.all(np.abs(gaps - 90) < MATCH_GAP_DEG))
        out[f"{lo:g}-{hi:g}"] = dict(eta=r.fitness, alpha_deg=np.rad2deg(r.alpha), beta_deg=np.rad2deg(r.beta),
                                     reproduces=match, gaps_deg=gaps, bounds_deg=(lo, hi))
    return out


def sweep_record(sweep: dict) -> dict:
    """:func:`bounds_sweep` as the chapter's results file records it (without the gaps and bounds).

    Parameters
    ----------
    sweep : dict
        :func:`bounds_sweep`.

    Returns
    -------
    dict
    """
    keys = ("eta", "alpha_deg", "beta_deg", "reproduces")
    return {k: {key: v[key] for key in keys} for k, v in sweep.items()}


__all__ = ["SWEEP_DEG", "MATCH_ALPHA_DEG", "MATCH_GAP_DEG", "radius_m", "bounds_text",
           "fitness_label", "sizes", "aligned", "beta_gaps_deg", "max_normal_force", "optimum", "runs_title",
           "square_bound", "reference_grasps", "optimum_gaps", "gap_sentences", "bounds_sweep", "sweep_record"]
