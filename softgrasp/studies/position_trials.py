"""The pressure-reduction chapter (Fig. 15b, simulated): optimal against random positions, and the 13.05 %.

The computations and claims of the chapter ``fig15_pressure_reduction``: the trial protocol from
the chapter's parameters (:func:`protocol`), the trials of every seed pooled with their bootstrap
interval, and the weak default finger's table (:func:`run`), the numbers the chapter shows
(:func:`table_rows`, :func:`reduction_text`, :func:`seed_rows`, :func:`height_scatter`) and the
three claims (:func:`claims`). Masses in kg, pressures in kPa where a key says so (as
:mod:`softgrasp.rig.experiments` gives them). Everything here is simulated.
"""

from __future__ import annotations

import math

import numpy as np

from softgrasp import paper, parallel, validate, verdict
from softgrasp.rig import experiments
from softgrasp.rig.pneumatics import Sensor
from softgrasp.rig.protocol import Protocol, RandomPose
from softgrasp.studies import reduction, report

POOLED_KEYS = ("ci95_pct", "per_seed_pct", "ci95_per_seed_pct", "mean_reduction_censored_pct", "ci95_censored_pct",
               "censored_is_lower_bound", "seeds", "trials_per_seed")
"""The entries of :func:`softgrasp.studies.reduction.summary` the main table carries."""


def protocol(p: dict) -> Protocol:
    """The trial protocol of the chapter's parameters (in their units: mm, deg, kPa).

    Parameters
    ----------
    p : dict
        ``mu``, ``mu_sd``, ``position_error_mm``, ``yaw_error_deg``, ``pressure_step_kpa``,
        ``sensor_noise_kpa``, ``sensor_resolution_kpa``, ``offset_mm``, ``height_mm``, ``yaw_deg``
        (:func:`softgrasp.book.results.chapter_parameters`).

    Returns
    -------
    softgrasp.rig.protocol.Protocol
    """
    return Protocol(mu=p["mu"], mu_sd=p["mu_sd"], position_error=p["position_error_mm"] / 1e3,
                    yaw_error=math.radians(p["yaw_error_deg"]), pressure_step=p["pressure_step_kpa"] * 1e3,
                    sensor=Sensor(noise=p["sensor_noise_kpa"] * 1e3, resolution=p["sensor_resolution_kpa"] * 1e3),
                    random_pose=RandomPose(p["offset_mm"] / 1e3, p["height_mm"] / 1e3, math.radians(p["yaw_deg"])))


def run(p: dict, quick: bool) -> dict:
    """Every seed's trials at both positions, pooled, with the bootstrap interval; and the default finger's table.

    Parameters
    ----------
    p : dict
        The chapter's parameters: those of :func:`protocol` and ``masses_g``, ``trials``,
        ``seed``, ``seeds``, ``resamples``, ``finger_name``, ``workers``.
    quick : bool
        8 trials per position and 2 seeds.

    Returns
    -------
    dict
        ``setup``, ``runs`` (``{seed: run}``), ``raw`` (the first seed's), ``stats``
        (:func:`softgrasp.studies.reduction.summary`), ``main`` (the pooled table with the
        interval), ``weak`` (the default finger's table), ``seed_list``, ``n_trials``, ``masses`` (kg),
        ``paper_reduction`` (the paper's 13.05 %, Section 4.3).
    """
    n_trials = 8 if quick else validate.integer("trials", p["trials"], 1)
    seed, seed_list = p["seed"], list(range(p["seed"], p["seed"] + (2 if quick else validate.integer("seeds", p["seeds"], 1))))
    masses = np.array(p["masses_g"], dtype=float) / 1e3
    prot = protocol(p)
    with parallel.executor(workers=p["workers"]) as pool:
        setup = experiments.sphere_setup(experiments.make_finger(p["finger_name"]), prot)
        runs = {s: experiments.run(setup, masses, n_trials, s, pool=pool) for s in seed_list}
        stats = reduction.summary(runs, setup.p_max, p["resamples"], seed)
        main = experiments.table(reduction.pool(runs.values()))
        main |= {k: stats[k] for k in POOLED_KEYS}
        weak = experiments.fig15b(experiments.make_finger("default"), masses, n_trials, seed, prot, pool=pool)
    return dict(setup=setup, runs=runs, raw=runs[seed], stats=stats, main=main, weak=weak, seed_list=seed_list,
                n_trials=n_trials, masses=masses, seed=seed,
                paper_reduction=paper.value("experiments.csv", "pressure_reduction"))


def table_rows(t: dict) -> list[list]:
    """A Fig. 15b table's rows: mass, both positions' means and spreads (kPa), their held fractions.

    Parameters
    ----------
    t : dict
        :func:`softgrasp.rig.experiments.table`.

    Returns
    -------
    list of list
    """
    return [[r["mass_g"], r["optimal_mean_kpa"], r["optimal_sd_kpa"], r["random_mean_kpa"], r["random_sd_kpa"],
             r["held_fraction_optimal"], r["held_fraction_random"]] for r in t["rows"]]


def reduction_text(t: dict) -> str:
    """The table's mean reduction as printed in the chapter (with its interval if any), or ``"none"``.

    Parameters
    ----------
    t : dict
        A table with ``mean_reduction_pct`` (and ``ci95_pct``).

    Returns
    -------
    str
    """
    if t["mean_reduction_pct"] is None:
        return "none"
    ci = t.get("ci95_pct")
    return f"{t['mean_reduction_pct']:.2f} %" + ("" if ci is None else f" (95 % interval {ci[0]:.2f}-{ci[1]:.2f} %)")


def seed_rows(r: dict) -> list[list]:
    """Per seed and pooled: the mean reduction, its interval and the reduction with failures at the limit (%).

    Parameters
    ----------
    r : dict
        :func:`run`.

    Returns
    -------
    list of list
    """
    stats = r["stats"]
    rows = [[s, stats["per_seed_pct"][str(s)], "{:.2f}-{:.2f}".format(*stats["ci95_per_seed_pct"][str(s)]),
             stats["per_seed_censored_pct"][str(s)]] for s in r["seed_list"]]
    return rows + [["pooled", stats["mean_reduction_pct"], "{:.2f}-{:.2f}".format(*stats["ci95_pct"]),
                    stats["mean_reduction_censored_pct"]]]


def height_scatter(r: dict) -> dict:
    """At the middle mass of the first seed: each random trial's height in the hand (mm) and recorded pressure (kPa).

    Parameters
    ----------
    r : dict
        :func:`run`.

    Returns
    -------
    dict
        ``height_mm``, ``pressure_kpa`` (NaN: not held), ``optimal_kpa`` (the optimal position's
        held trials), ``mass_g``.
    """
    raw, j = r["raw"], len(r["masses"]) // 2
    h = np.array([t["pose"][2] - r["setup"].optimal.z for t in raw["random"]]) * 1e3
    p = np.array([np.nan if t["recorded"][j] is None else t["recorded"][j] / 1e3 for t in raw["random"]])
    po = [t["recorded"][j] / 1e3 for t in raw["optimal"] if t["recorded"][j] is not None]
    return dict(height_mm=h, pressure_kpa=p, optimal_kpa=po, mass_g=r["masses"][j] * 1e3)


def interval_text(r: dict, masses_g) -> str:
    """:func:`softgrasp.studies.report.interval_sentence` for :func:`run`'s statistics, wrapped to :data:`~softgrasp.studies.report.LINE_WIDTH`.

    Parameters
    ----------
    r : dict
        :func:`run`.
    masses_g : sequence of float
        The masses (g).

    Returns
    -------
    str
    """
    return report.wrap(report.interval_sentence(r["stats"], masses_g))


def _at_every_mass(t):
    both = [r for r in t["rows"] if r["optimal_mean_kpa"] is not None and r["random_mean_kpa"] is not None]
    return bool(both) and all(r["optimal_mean_kpa"] < r["random_mean_kpa"] for r in both), len(both)


def claims(r: dict, p: dict) -> list[dict]:
    """The chapter's three claims: the 13.05 % (not testable here), the simulated direction, 600 g held.

    Parameters
    ----------
    r : dict
        :func:`run`.
    p : dict
        The chapter's parameters (``finger_name``, ``masses_g``, ``offset_mm``, ``height_mm``, ``yaw_deg``).

    Returns
    -------
    list of dict
    """
    main, weak, stats = r["main"], r["weak"], r["stats"]
    lower, n_both = _at_every_mass(main)
    last, name, n_trials = main["rows"][-1], p["finger_name"], r["n_trials"]
    return [
        verdict.judge("pressure-reduction", ours=main["mean_reduction_pct"], unit="%", agrees=None,
                      basis="measurement", tolerance="none: a bench measurement; the simulated value is shown as simulated",
                      note=f"simulated with the {name} finger, {len(r['seed_list'])} seeds x {n_trials} trials per "
                           f"position: 95 % bootstrap interval {main['ci95_pct'][0]:.2f}-{main['ci95_pct'][1]:.2f} %, "
                           f"per seed {min(main['per_seed_pct'].values()):.2f}-{max(main['per_seed_pct'].values()):.2f} "
                           f"%; failures counted at the 100 kPa limit: {main['mean_reduction_censored_pct']:.2f} % "
                           + f"({report.bound_text(stats, p['masses_g'])}); "
                           + f"random positions offset <= {p['offset_mm']:g} mm, height +- {p['height_mm']:g} mm, yaw "
                           f"+- {p['yaw_deg']:g} deg; default (weak) finger: " + reduction_text(weak)
                           + "; see the sensitivity chapter"),
        verdict.judge("rig-optimal-lower",
                      ours=(f"optimal < random at {n_both} of {len(r['masses'])} masses held at both" if lower
                            else f"not lower at every mass ({n_both} masses held at both)"),
                      agrees=lower, basis="assumption",
                      tolerance="direction: the optimal mean below the random mean at every mass both positions hold",
                      assumption=f"random positions drawn as stated on this page; the {name} finger; normal forces "
                                 "fixed by each finger's moment balance, friction anywhere inside the exact cones",
                      note="the sensitivity chapter shows the result without these choices"),
        verdict.judge("rig-600g-held",
                      ours=f"held in {100 * last['held_fraction_optimal']:.0f} % (optimal) and "
                           f"{100 * last['held_fraction_random']:.0f} % (random) of trials at {last['mass_g']:g} g with "
                           f"the {name} finger; default finger: {100 * weak['rows'][-1]['held_fraction_optimal']:.0f} %",
                      agrees=None, basis="measurement", tolerance="none: a bench measurement",
                      note="the sized finger was sized to hold the paper's masses, so its success says nothing about "
                           "the paper's finger"),
    ]


def extra(r: dict) -> dict:
    """The chapter's extra results, as its results file records them.

    Parameters
    ----------
    r : dict
        :func:`run`.

    Returns
    -------
    dict
    """
    return dict(simulated=True, table=r["main"], table_default_finger=r["weak"], trials=r["n_trials"],
                seeds=r["seed_list"], reduction=r["stats"],
                paper_reduction_pct=paper.value("experiments.csv", "pressure_reduction"))


__all__ = ["POOLED_KEYS", "protocol", "run", "table_rows", "reduction_text", "seed_rows", "height_scatter", "interval_text", "claims",
           "extra"]
