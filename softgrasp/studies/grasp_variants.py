"""Table 2's problem varied: Eq. (8) as printed, the force objective, Eq. (19)'s constraints, other finger counts.

The later sections of the chapter ``table2_optimal_grasp``: Eq. (8) as printed against
corrected (:func:`printed_vs_corrected`), the eta and the force objectives
(:func:`objectives`), Eq. (19)'s hold constraints (:func:`hold_check`) and two to eight
contacts (:func:`multi_finger`). Angles in degrees at this edge, radians inside the results
unless a key says ``_deg``; lengths in m, masses in kg, eta in m^3, forces in N.
"""

from __future__ import annotations

import numpy as np

from softgrasp import paper
from softgrasp.grasp import ga
from softgrasp.grasp import matrix as grasp_matrix
from softgrasp.studies import report, rules
from softgrasp.studies.optimal_grasp import max_normal_force

HOLD_BOUNDS_DEG = ((0.0, 90.0), (91.65, 180.0), (0.0, 180.0), (0.0, 60.0))
"""The alpha bounds (deg) where Eq. (19)'s hold constraints are tried (the first one only when quick)."""

FORCE_BOUNDS_DEG = (60.0, 120.0)
"""The alpha bounds (deg) of the eta-against-force comparison: contacts down to 30 deg below the equator."""

def lift_mu() -> float:
    """The friction coefficient (-) from which a contact 60 deg from the top pole can lift the sphere (cot 60 deg).

    Returns
    -------
    float
    """
    return rules.lift_threshold(np.deg2rad(60.0))


def printed_vs_corrected(radius: float, alpha_range_deg, beta_range_deg, seed: int, samples: int,
                         ref: dict) -> dict:
    """Eq. (8) as printed against corrected: at Table 2, the closed forms and random grasps.

    Parameters
    ----------
    radius : float
        Sphere radius (m).
    alpha_range_deg, beta_range_deg : sequence of two floats
        Bounds of the optimum with the printed G (deg).
    seed : int
        Seed of the random grasps (uniform in alpha over [0, 180] deg, beta over [0, 360] deg)
        and of the GA.
    samples : int
        Random grasps.
    ref : dict
        :func:`reference_grasps`.

    Returns
    -------
    dict
        ``eta`` (by grasp: ``(corrected, printed)``, m^3), ``rel`` (the relative difference of
        every random grasp), ``alpha``/``beta`` (the random grasps, rad), ``printed_optimum``
        (:class:`softgrasp.grasp.ga.GAResult` with the printed G).
    """
    A = radius
    rng = np.random.default_rng(seed)
    ra, rb = rng.uniform(0, np.pi, (samples, 4)), rng.uniform(0, 2 * np.pi, (samples, 4))
    e_c, e_p = grasp_matrix.eta(ra, rb, A), grasp_matrix.eta(ra, rb, A, "printed")
    t2a, t2b = (np.deg2rad(np.array(v)) for v in paper.table2())
    grasps = {"Table 2": (t2a, t2b), "square": ref["square"], "tetrahedron": ref["tetrahedron"]}
    eta = {k: (float(grasp_matrix.eta(a, b, A)), float(grasp_matrix.eta(a, b, A, "printed")))
           for k, (a, b) in grasps.items()}
    best_p = ga.optimize(A, 4, np.deg2rad(alpha_range_deg), np.deg2rad(beta_range_deg), config="best",
                         seed=seed, variant="printed")
    return dict(eta=eta, rel=(e_p - e_c) / e_c, alpha=ra, beta=rb, printed_optimum=best_p,
                eta_square=ref["eta_square"], radius=A)


def printed_sentences(cmp: dict) -> str:
    """What :func:`printed_vs_corrected` found, in sentences of at most :data:`softgrasp.studies.report.LINE_WIDTH` characters.

    Parameters
    ----------
    cmp : dict
        :func:`printed_vs_corrected`.

    Returns
    -------
    str
    """
    e, rel, bp = cmp["eta"], cmp["rel"], cmp["printed_optimum"]
    lines = [f"At Table 2: corrected {e['Table 2'][0]:.10g}, printed {e['Table 2'][1]:.10g}",
             f"At the square: {e['square'][0]:.10g} and {e['square'][1]:.10g}; at the tetrahedron: "
             f"{e['tetrahedron'][0]:.10g} and {e['tetrahedron'][1]:.10g}",
             f"Over {rel.size} uniformly random grasps the printed "
             f"eta differs by {100 * np.median(np.abs(rel)):.2f} % (median), up to "
             f"{100 * np.abs(rel).max():.1f} %.",
             f"Optimum with the printed G in the same bounds: eta = {bp.fitness:.10g} (corrected: "
             f"{cmp['eta_square']:.10g}), alphas {np.round(np.rad2deg(bp.alpha), 2)}"]
    return report.paragraphs(lines)


def objectives(radius: float, mass: float, mu: float, seed: int, size: dict,
               bounds_deg=FORCE_BOUNDS_DEG) -> dict:
    """The optimum of each objective (eta, the minimum grasp force) in the same alpha bounds.

    Parameters
    ----------
    radius : float
        Sphere radius (m).
    mass : float
        Sphere mass (kg).
    mu : float
        Friction coefficient (-).
    seed : int
        The GA's seed.
    size : dict
        :func:`sizes` (the force GA's population and generations).
    bounds_deg : (float, float)
        Alpha bounds (deg).

    Returns
    -------
    dict
        By objective (``"maximise eta"``, ``"minimise grasp force"``): ``alpha_deg`` (sorted),
        ``eta`` (m^3), ``force`` (largest normal force, N).
    """
    fb = np.deg2rad(bounds_deg)
    by_eta = ga.optimize(radius, 4, fb, config="best", seed=seed)
    by_force = ga.optimize(radius, 4, fb, objective="force", config="best", seed=seed, mass=mass, mu=mu,
                           population=size["force_population"], generations=size["force_generations"])
    return {name: dict(alpha_deg=np.round(np.sort(np.rad2deg(r.alpha)), 2),
                       eta=float(grasp_matrix.eta(r.alpha, r.beta, radius)),
                       force=max_normal_force(r.alpha, r.beta, radius, mass, mu))
            for name, r in (("maximise eta", by_eta), ("minimise grasp force", by_force))}


def hold_check(radius: float, mass: float, mu: float, seed: int, quick: bool = False) -> dict:
    """The exact eta optimum with and without Eq. (19)'s hold constraints, for each alpha bound.

    Parameters
    ----------
    radius : float
        Sphere radius (m).
    mass : float
        Sphere mass (kg).
    mu : float
        Friction coefficient (-).
    seed : int
        The GA's seed.
    quick : bool
        Only the first bound of :data:`HOLD_BOUNDS_DEG`.

    Returns
    -------
    dict
        By ``"lo-hi"``: ``eta`` (without), ``eta_hold`` (with; 0 when no grasp holds), m^3;
        ``same`` (the same optimum, relative 1e-6), ``holds`` (some grasp holds), ``force``
        (the largest normal force at the unconstrained optimum, N).
    """
    out = {}
    for lo, hi in HOLD_BOUNDS_DEG[:1] if quick else HOLD_BOUNDS_DEG:
        free = ga.optimize(radius, 4, np.deg2rad([lo, hi]), config="best", seed=seed)
        held = ga.optimize(radius, 4, np.deg2rad([lo, hi]), config="best", seed=seed, require_hold=True,
                           mass=mass, mu=mu)
        holds = held.fitness > 0
        same = bool(holds and abs(held.fitness / free.fitness - 1) <= 1e-6)
        out[f"{lo:g}-{hi:g}"] = dict(eta=free.fitness, eta_hold=held.fitness, same=same, holds=bool(holds),
                                     force=max_normal_force(free.alpha, free.beta, radius, mass, mu))
    return out


def hold_sentences(hold: dict, mu: float) -> str:
    """What :func:`hold_check` found and the friction threshold of the bound [0, 60] deg, wrapped.

    Parameters
    ----------
    hold : dict
        :func:`hold_check`.
    mu : float
        The friction coefficient it ran with (-).

    Returns
    -------
    str
    """
    changed = [k for k, v in hold.items() if v["holds"] and not v["same"]]
    if changed:
        first = "Eq. (19)'s constraints change the optimum for alpha bounds " + ", ".join(changed)
    else:
        no_hold = ", ".join(k for k, v in hold.items() if not v["holds"]) or "none"
        first = ("Eq. (19)'s constraints leave the eta optimum unchanged wherever some grasp holds: "
                 "the optimum holds the sphere already; bounds where no grasp holds: " + no_hold)
    mu_lift = lift_mu()
    second = (f"With every contact within 60 deg of the top pole a contact can lift the sphere only for "
              f"mu >= cot 60 deg = {mu_lift:.3f}: at mu = {mu:g} "
              + ("no grasp of the bound [0, 60] satisfies Eq. (19); the finding holds for every "
                 f"mu < {mu_lift:.3f}, and from mu = {mu_lift:.3f} on such grasps can hold."
                 if mu < mu_lift else f"grasps of the bound [0, 60] can hold (mu >= {mu_lift:.3f})."))
    return report.paragraphs((first, second))


def multi_finger(radius: float, seed: int, two_samples: int, counts=range(3, 9)) -> dict:
    """The GA's optimum for three to eight contacts against the closed forms, and two contacts.

    Parameters
    ----------
    radius : float
        Sphere radius (m).
    seed : int
        The GA's seed and the random two-contact grasps' seed.
    two_samples : int
        Random two-contact grasps.
    counts : iterable of int
        Contact counts.

    Returns
    -------
    dict
        ``by_count`` (``{n: {ga_sphere, closed_sphere, ga_hemisphere, equatorial_polygon}}``,
        m^3; ``closed_sphere`` None where no closed form exists), ``two`` (the GA's eta for two
        contacts), ``two_max`` (the largest eta over the random two-contact grasps) and
        ``two_samples``.
    """
    multi = {}
    for k in counts:
        r_free = ga.optimize(radius, k, (0.0, np.pi), config="best", seed=seed)
        r_hemi = ga.optimize(radius, k, (0.0, np.pi / 2), config="best", seed=seed)
        closed = grasp_matrix.eta_optimum(k, radius, False) if k in (4, 6, 7, 8) else None
        multi[k] = dict(ga_sphere=r_free.fitness, closed_sphere=closed, ga_hemisphere=r_hemi.fitness,
                        equatorial_polygon=grasp_matrix.eta_equatorial_polygon(k, radius))
    two = ga.optimize(radius, 2, (0.0, np.pi), config="best", seed=seed)
    rng = np.random.default_rng(seed)
    two_alpha = rng.uniform(0.0, np.pi, (two_samples, 2))
    two_beta = rng.uniform(0.0, 2 * np.pi, (two_samples, 2))
    return dict(by_count=multi, two=two.fitness, two_samples=int(two_samples),
                two_max=float(np.max(grasp_matrix.eta(two_alpha, two_beta, radius))))




__all__ = ["HOLD_BOUNDS_DEG", "FORCE_BOUNDS_DEG", "lift_mu", "printed_vs_corrected", "printed_sentences",
           "objectives", "hold_check", "hold_sentences", "multi_finger"]
