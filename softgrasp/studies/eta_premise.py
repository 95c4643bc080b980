"""The eta-premise chapter: does a larger eta mean a smaller grasp force? Its computations and its claim.

The chapter ``eta_vs_force`` (built on :mod:`softgrasp.studies.eta_force`): equal-eta grasps with
different forces (:func:`cup_and_cap`, :func:`tilted`), the eta-optimal, Table 2 and force-optimal
grasps over masses and friction coefficients (:func:`optima`), eta against force over random
grasps (:func:`random_scatter`) and the claim ``eta-max-min-force`` (:func:`claims`). Lengths in
m, masses in kg, forces in N, eta in m^3, angles in rad unless a key says ``_deg``.
"""

from __future__ import annotations

import numpy as np

from softgrasp import paper, validate, verdict
from softgrasp.grasp import force, ga, matrix
from softgrasp.studies import eta_force, report, rules


def setup(radius_mm: float, alpha_range_deg, mass_g: float, masses_g, mus, n_random: int, quick: bool) -> dict:
    """The chapter's inputs in SI units, checked, with the reduced sizes of a quick run.

    Parameters
    ----------
    radius_mm : float
        Sphere radius (mm), positive.
    alpha_range_deg : sequence of two floats
        The band of every alpha (deg), within [0, 180].
    mass_g : float
        Mass of the figures and the random grasps (g).
    masses_g : sequence of float
        Masses of the grid (g).
    mus : sequence of float
        Friction coefficients of the grid (-); the first and the last when ``quick``.
    n_random : int
        Random grasps (at least 10; 300 when ``quick``).
    quick : bool
        Reduced settings.

    Returns
    -------
    dict
        ``A`` (m), ``band`` (rad), ``m`` and ``M`` (kg), ``mu_grid``, ``n_grasps``, ``force_ga``
        (the force GA's population and generations) and ``table2`` (``(alpha, beta)``, rad).
    """
    return dict(A=float(validate.positive("radius_mm", radius_mm)) / 1000.0,
                band=np.deg2rad(validate.in_range("alpha_range_deg", alpha_range_deg, 0.0, 180.0, "deg")),
                m=mass_g / 1000.0, M=np.array(masses_g) / 1000.0,
                mu_grid=np.array([mus[0], mus[-1]] if quick else mus, dtype=float),
                n_grasps=300 if quick else int(validate.integer("n_random", n_random, 10)),
                force_ga=dict(population=10, generations=3) if quick else dict(population=30, generations=10),
                table2=tuple(np.deg2rad(np.array(v)) for v in paper.table2()))


def cup_and_cap(s: dict) -> tuple:
    """A cup (four contacts at alpha = 150 deg) and its mirror image, the cap: the same eta, their forces per mu.

    Parameters
    ----------
    s : dict
        :func:`setup`.

    Returns
    -------
    tuple
        ``(grasps, rows)``: ``{name: (alpha, beta)}`` and ``[name, eta, force per mu...]`` (inf: cannot hold).
    """
    cup = eta_force.ring(np.deg2rad(150.0))
    grasps = {"cup, alpha = 150 deg": cup, "cap, alpha = 30 deg (its mirror image)": eta_force.mirrored(*cup)}
    rows = [[name, float(matrix.eta(a, b, s["A"])),
             *[force.min_grasp_force(a, b, s["A"], s["m"], k).max_normal_force for k in s["mu_grid"]]]
            for name, (a, b) in grasps.items()]
    return grasps, rows


def tilted(s: dict, eta_opt, cup, mu: float, quick: bool) -> dict:
    """The eta-optimal grasp and the cup tilted about x from 0 to 180 deg: eta stays, the force does not.

    Parameters
    ----------
    s : dict
        :func:`setup`.
    eta_opt : softgrasp.grasp.ga.GAResult
        The eta-optimal grasp of the band.
    cup : tuple
        The cup's ``(alpha, beta)`` (rad).
    mu : float
        Friction coefficient (-).
    quick : bool
        13 tilts instead of 37.

    Returns
    -------
    dict
        ``tilts`` (rad), ``curves`` (``{name: (eta, force)}``, force inf where it cannot hold) and
        ``family`` (``{name: {eta_spread, force_min, force_max, cannot_hold}}``).
    """
    tilts = np.deg2rad(np.linspace(0.0, 180.0, 13 if quick else 37))
    curves, family = {}, {}
    for name, (a, b) in (("eta-optimal grasp of the band", (eta_opt.alpha, eta_opt.beta)), ("cup, alpha = 150 deg", cup)):
        ta, tb = eta_force.tilt_family(a, b, tilts)
        e, f = matrix.eta(ta, tb, s["A"]), eta_force.min_forces(ta, tb, s["A"], s["m"], mu)
        held = f[np.isfinite(f)]
        family[name] = dict(eta_spread=float(np.ptp(e) / e.mean()), force_min=float(held.min()),
                            force_max=float(held.max()), cannot_hold=int(f.size - held.size))
        curves[name] = (e, f)
    return dict(tilts=tilts, curves=curves, family=family)


def optima(s: dict, eta_opt, seed: int) -> dict:
    """The force-optimal grasp per mu, and the minimum force per mass of four grasps over the grid.

    Parameters
    ----------
    s : dict
        :func:`setup`.
    eta_opt : softgrasp.grasp.ga.GAResult
        The eta-optimal grasp of the band.
    seed : int
        The GA's seed.

    Returns
    -------
    dict
        ``by_force`` (``{mu: GAResult}``), ``grasps`` (``{name: (alpha, beta)}``), ``grid``
        (``{name: force (mu, mass)}``, N), ``per_kg`` (N/kg), ``linear`` (largest relative
        spread of the force per mass over the masses), ``etas`` (m^3).
    """
    A, band, m, M, mu_grid = s["A"], s["band"], s["m"], s["M"], s["mu_grid"]
    by_force = {k: ga.optimize(A, 4, band, objective="force", config="best", seed=seed, mass=m, mu=k, **s["force_ga"])
                for k in mu_grid}
    grasps = {"eta-optimal (band)": (eta_opt.alpha, eta_opt.beta), "Table 2": s["table2"],
              "equatorial square": eta_force.ring(np.pi / 2)}
    grid = eta_force.force_grid(grasps, A, M, mu_grid)
    grid["force-optimal (band)"] = np.array(
        [[force.min_grasp_force(by_force[k].alpha, by_force[k].beta, A, mm, k).max_normal_force for mm in M]
         for k in mu_grid])
    per_kg = {name: f / M for name, f in grid.items()}
    etas = {name: float(matrix.eta(a, b, A)) for name, (a, b) in grasps.items()}
    etas["force-optimal (band)"] = float(np.mean([matrix.eta(r.alpha, r.beta, A) for r in by_force.values()]))
    return dict(by_force=by_force, grasps=grasps, grid=grid, per_kg=per_kg, etas=etas,
                linear=max(float(np.ptp(v, axis=1).max() / v.min()) for v in per_kg.values()))


def optima_rows(s: dict, o: dict) -> list[list]:
    """Per mu: each grasp's force per mass (N/kg), the force-optimal alphas (deg) and the eta-optimal's excess.

    Parameters
    ----------
    s : dict
        :func:`setup`.
    o : dict
        :func:`optima`.

    Returns
    -------
    list of list
    """
    per_kg = o["per_kg"]
    return [[k, *[per_kg[name][i, 0] for name in o["grid"]], np.round(np.sort(np.rad2deg(o["by_force"][k].alpha)), 1),
             per_kg["eta-optimal (band)"][i, 0] / per_kg["force-optimal (band)"][i, 0]]
            for i, k in enumerate(s["mu_grid"])]


def random_scatter(s: dict, eta_opt, mu: float, seed: int, progress: bool) -> dict:
    """eta and the minimum force of random grasps over the band, their rank correlation, who beats the eta optimum.

    Parameters
    ----------
    s : dict
        :func:`setup`.
    eta_opt : softgrasp.grasp.ga.GAResult
        The eta-optimal grasp.
    mu : float
        Friction coefficient (-).
    seed : int
        Seed of the random grasps.
    progress : bool
        Show the force computation's progress.

    Returns
    -------
    dict
        ``eta``, ``force`` (inf: cannot hold), ``rank`` (:func:`softgrasp.studies.eta_force.rank_correlation`),
        ``rho_all`` (those that cannot hold ranked worst), ``f_opt`` (the eta optimum's force, N),
        ``n_beat``, ``n_hold``, ``beats`` (the share that needs less force).
    """
    ra, rb = eta_force.random_grasps(s["n_grasps"], 4, s["band"], seed=seed)
    e_r, f_r = matrix.eta(ra, rb, s["A"]), eta_force.min_forces(ra, rb, s["A"], s["m"], mu, progress=progress)
    f_opt = force.min_grasp_force(eta_opt.alpha, eta_opt.beta, s["A"], s["m"], mu).max_normal_force
    n_beat, n_hold = rules.beating_share(f_r, f_opt)
    return dict(eta=e_r, force=f_r, rank=eta_force.rank_correlation(e_r, f_r),
                rho_all=rules.rank_with_failures(e_r, f_r), f_opt=f_opt, n_beat=n_beat, n_hold=n_hold,
                beats=n_beat / n_hold)


def scatter_sentence(r: dict, n_grasps: int) -> str:
    """What :func:`random_scatter` found, wrapped to :data:`~softgrasp.studies.report.LINE_WIDTH`.

    Parameters
    ----------
    r : dict
        :func:`random_scatter`.
    n_grasps : int
        Random grasps.

    Returns
    -------
    str
    """
    return report.wrap(
        f"{r['n_beat']} of the {r['n_hold']} random grasps that hold ({100 * r['beats']:.1f} %) need less force than "
        f"the eta-optimal grasp ({r['f_opt']:.3g} N); {r['rank'].failing} of {n_grasps} cannot hold at all. "
        f"Spearman rho = {r['rank'].rho:.2f} over the {r['n_hold']} that hold, {r['rho_all']:.2f} over all "
        f"{n_grasps} with those that cannot hold ranked worst.")


def claims(s: dict, o: dict, family: dict, r: dict, masses_g, alpha_range_deg, force_tol: float) -> list[dict]:
    """The claim ``eta-max-min-force`` on its strongest reading: the eta optimum needs no more force than the least.

    Parameters
    ----------
    s : dict
        :func:`setup`.
    o : dict
        :func:`optima`.
    family : dict
        :func:`tilted`'s ``family``.
    r : dict
        :func:`random_scatter`.
    masses_g : sequence of float
        The grid's masses (g), for the text.
    alpha_range_deg : sequence of two floats
        The band (deg), for the text.
    force_tol : float
        The eta optimum's force may exceed the least by this fraction (-).

    Returns
    -------
    list of dict
    """
    ratio = o["grid"]["eta-optimal (band)"] / o["grid"]["force-optimal (band)"]
    t, rank, band, mu_grid = family["eta-optimal grasp of the band"], r["rank"], s["band"], s["mu_grid"]
    n_grasps = s["n_grasps"]
    return [verdict.judge(
        "eta-max-min-force",
        ours=f"the eta-optimal grasp needs {ratio.min():.2f}-{ratio.max():.2f} x the force-optimal grasp's force "
             f"over {masses_g[0]:g}-{masses_g[-1]:g} g, mu {mu_grid.min():g}-{mu_grid.max():g}; Spearman rho "
             f"(eta, force) = {rank.rho:.2f} over the {rank.holding} of {n_grasps} random grasps that hold, "
             f"{r['rho_all']:.2f} with the {rank.failing} that cannot hold ranked worst",
        agrees=bool(np.all(ratio <= 1 + force_tol)), basis="independent",
        tolerance=f"eta-optimal force <= (1 + {force_tol:g}) x the least force at every mass and mu (less than "
                  "half the paper's 13.05 % effect)",
        note=f"equal-eta grasps differ in force by a factor (tilted eta optimum: {t['force_min']:.2f}-"
             f"{t['force_max']:.2f} N) and the mirrored cup cannot hold; {r['n_beat']} of the {r['n_hold']} random "
             f"grasps that hold ({100 * r['beats']:.0f} %) need less force than the eta optimum; "
             + (f"a contact at the band's upper edge can lift the sphere only for mu >= cot {alpha_range_deg[0]:g} "
                f"deg = {rules.lift_threshold(band[0]):.3f}; " if band[0] < np.pi / 2 else "")
             + f"model: rigid sphere, point contacts, gravity only, alpha in {alpha_range_deg} deg")]


def extra(s: dict, o: dict, family: dict, r: dict) -> dict:
    """The chapter's extra results, as its results file records them.

    Parameters
    ----------
    s : dict
        :func:`setup`.
    o : dict
        :func:`optima`.
    family : dict
        :func:`tilted`'s ``family``.
    r : dict
        :func:`random_scatter`.

    Returns
    -------
    dict
    """
    rank = r["rank"]
    return dict(force_per_kg={k: v[:, 0] for k, v in o["per_kg"].items()}, mus=s["mu_grid"], eta=o["etas"],
                spearman=dict(rho=rank.rho, p_value=rank.p_value, holding=rank.holding, failing=rank.failing,
                              rho_failures_ranked_worst=r["rho_all"]),
                random_beating_eta_optimum=r["beats"], tilt_families=family,
                force_optimal_alpha_deg={f"{k:g}": np.rad2deg(v.alpha) for k, v in o["by_force"].items()})


__all__ = ["setup", "cup_and_cap", "tilted", "optima", "optima_rows", "random_scatter", "scatter_sentence", "claims",
           "extra"]
