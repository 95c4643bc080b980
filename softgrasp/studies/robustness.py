"""The sensitivity chapter: the simulated reduction under changed assumptions, Sobol' indices, eta against pressure.

The computations and claims of the chapter ``sensitivity_13pct``, built on
:mod:`softgrasp.studies.rig` (the variants, the pressure optimum), :mod:`softgrasp.studies.rig_factors`
(the Sobol' study) and :mod:`softgrasp.studies.pressure_scan`: the variants run one at a time
(:func:`variants`), what they show (:func:`variant_sentences`), the global study
(:func:`sobol`, :func:`sobol_sentences`, :func:`sobol_rows`), the two scans (:func:`scans`,
:func:`scan_rows`) and the two claims (:func:`claims`). Everything here is simulated.
"""

from __future__ import annotations

import numpy as np

from softgrasp import parallel, paper, validate, verdict
from softgrasp.fem import compare
from softgrasp.rig import experiments
from softgrasp.studies import pressure_scan, report, rig_factors
from softgrasp.studies import rig as rig_study

QUICK_VARIANTS = ("baseline", "random pose ranges x2", "random contact angles", "mu = 0.3", "default (weak) finger")
"""The variants of a quick run (and the finite-element-calibrated finger when its factor exists)."""


def variants(finger_name: str, masses_g, trials: int, seed: int, workers: int, quick: bool) -> dict:
    """The simulated Fig. 15b experiment with one assumption changed at a time (:func:`softgrasp.studies.rig.variants`).

    Parameters
    ----------
    finger_name : str
        ``"sized"`` or ``"default"``.
    masses_g : sequence of float
        Masses (g).
    trials : int
        Trials per position, mass and variant (4 when ``quick``).
    seed : int
        Seed of the trials.
    workers : int
        Local worker processes (0: this process).
    quick : bool
        Fewer trials and variants.

    Returns
    -------
    dict
        ``rows`` (one per variant), ``model``, ``factor`` (the finite-element calibration, or
        None), ``n_trials``, ``factor_text``.
    """
    n_trials = 4 if quick else validate.integer("trials", trials, 1)
    masses = np.array(masses_g, dtype=float) / 1e3
    model = experiments.make_finger(finger_name)
    factor = compare.CALIBRATION_FACTOR  # the channel chapter's fit to the side-walls section
    names = list(rig_study.variants(stiffness_factor=factor))
    if quick:
        names = list(QUICK_VARIANTS) + (["finite-element-calibrated finger"] if factor else [])
    with parallel.executor(workers=workers) as pool:
        rows = rig_study.sensitivity(model, masses, n_trials, seed, pool=pool, which=names, stiffness_factor=factor)
    text = "finite-element-calibrated finger: " + (f"silicone stiffness x {factor:.4f}" if factor else
                                                   "left out (the channel chapter has not written its calibration "
                                                   "to results_dir)")
    return dict(rows=rows, model=model, factor=factor, n_trials=n_trials, factor_text=text)


def variant_rows(rows: list) -> list[list]:
    """Per variant: the mean reduction (%), the masses compared and the held fractions.

    Parameters
    ----------
    rows : list
        :func:`variants`' rows.

    Returns
    -------
    list of list
    """
    return [[r["variant"], r["mean_reduction_pct"], r["masses_compared"], r["held_optimal"], r["held_random"]]
            for r in rows]


def variant_sentences(v: dict, fig15: dict) -> str:
    """The spread over the variants, the baseline against the pressure-reduction chapter's interval, the sign.

    Parameters
    ----------
    v : dict
        :func:`variants`.
    fig15 : dict
        The pressure-reduction chapter's ``results`` (empty if it has not run).

    Returns
    -------
    str
    """
    rows, n_trials = v["rows"], v["n_trials"]
    vals = [r["mean_reduction_pct"] for r in rows if r["mean_reduction_pct"] is not None]
    base = rows[0]["mean_reduction_pct"]
    paper_reduction = paper.value("experiments.csv", "pressure_reduction")
    lines = [f"Baseline {base:.2f} %; over the {len(vals)} variants with a result the simulated reduction spans "
             f"{min(vals):.2f} % to {max(vals):.2f} % (the paper measured {paper_reduction:g} %)."]
    if "reduction" in fig15:
        r15 = fig15["reduction"]
        lines.append(report.baseline_sentence(base, n_trials, r15["per_seed_pct"], r15["trials_per_seed"],
                                              r15["mean_reduction_pct"]))
    else:
        lines.append("The pressure-reduction chapter has not written its interval to results_dir: the baseline is "
                     "not compared with it.")
    negative = [r["variant"] for r in rows if r["mean_reduction_pct"] is not None and r["mean_reduction_pct"] <= 0]
    lines.append("The optimal position needs less pressure on average in every variant with a result." if not negative
                 else "The optimal position does NOT need less pressure on average in: " + ", ".join(negative))
    return "\n".join(report.wrap(s) for s in lines)


def sobol(samples: int, trials: int, seed: int, workers: int, quick: bool, progress: bool = False) -> dict:
    """The global study of every unstated assumption at once (:func:`softgrasp.studies.rig_factors.study`), cached.

    Parameters
    ----------
    samples : int
        Base samples N (N (D + 2) evaluations).
    trials : int
        Trials per position in each evaluation.
    seed : int
        Seed of the design, its bootstrap and its trials.
    workers : int
        Local worker processes.
    quick : bool
        :data:`softgrasp.studies.rig_factors.SETTINGS`' quick size, not cached.
    progress : bool
        Show the evaluations' progress (off by default: a chapter's page shows no progress lines).

    Returns
    -------
    dict
        The study, with ``size`` (``samples``, ``trials``).
    """
    size = rig_factors.SETTINGS["quick"] if quick else {"samples": samples, "trials": trials}
    with parallel.executor(workers=workers) as pool:
        sob = rig_factors.study(size["samples"], seed, size["trials"], pool=pool, progress=progress,
                                cache_dir=None if quick else "generated")
    return dict(sob, size=size)


def sobol_sentences(sob: dict) -> str:
    """Where the study came from, the reduction's mean and spread over the design, and the leading assumptions.

    Parameters
    ----------
    sob : dict
        :func:`sobol`.

    Returns
    -------
    str
    """
    spread = sob["outputs"]["mean_reduction_pct"]
    first = (("Read from the cache in data/generated/." if sob["cached"] else f"Computed in {sob['seconds']:.0f} s.")
             + f" Over the design the held-only reduction is {spread['mean']:.2f} % on average "
             f"(sd {spread['sd']:.2f} %).")
    failed = sob.get("solver_failures")
    trials = 2 * sob["n_evaluations"] * sob["trials"] * len(sob["masses_kg"])
    first += (" No cone program of its trials went without an answer." if failed == 0 else
              f" {failed} of its {trials:,} trial masses had no answer from the cone program after its retries; "
              "they count in neither mean." if failed else "")
    lead = report.leading_sentences(sob["indices"]["mean_reduction_pct"], sob["ranges"])
    return "\n".join(report.wrap(s) for s in [first, *lead])


def sobol_rows(sob: dict) -> list[list]:
    """Per assumption, largest total index first: its range and why, S1 and ST with their half-widths, ST counted.

    Parameters
    ----------
    sob : dict
        :func:`sobol`.

    Returns
    -------
    list of list
    """
    ind, cens, ranges = sob["indices"]["mean_reduction_pct"], sob["indices"]["mean_reduction_censored_pct"], sob["ranges"]
    return [[n, f"{ranges[n]['low']:g}-{ranges[n]['high']:g} {ranges[n]['unit']}", ranges[n]["why"], ind[n]["S1"],
             ind[n]["S1_conf"], ind[n]["ST"], ind[n]["ST_conf"], cens[n]["ST"]]
            for n in sorted(ind, key=lambda n: -ind[n]["ST"])]


def scans(model, scan_mass_g: float, mu: float, scan_alpha_deg, scan_step_deg: float, quick: bool) -> tuple:
    """The pressure over the contact angle (tangent tips) and over the sphere's height in the Table 2 hand.

    Parameters
    ----------
    model : FingerModel
        The finger.
    scan_mass_g : float
        The mass (g), positive.
    mu : float
        Friction coefficient (-).
    scan_alpha_deg : sequence of two floats
        The contact angles scanned (deg), within [0, 180].
    scan_step_deg : float
        Their step (deg; 2 when ``quick``).
    quick : bool
        The coarser step.

    Returns
    -------
    tuple
        ``(scan, opt)``: :func:`softgrasp.studies.pressure_scan.pressure_scan` and
        :func:`softgrasp.studies.rig.pressure_optimum`.
    """
    m_scan = float(validate.positive("scan_mass_g", scan_mass_g)) / 1e3
    lo_a, hi_a = validate.interval("scan_alpha_deg", *scan_alpha_deg, 0.0, 180.0, "deg")
    step = float(validate.positive("scan_step_deg", 2.0 if quick else scan_step_deg))
    alphas = np.radians(np.arange(lo_a, hi_a + 1e-9, step))
    return pressure_scan.pressure_scan(model, m_scan, mu, alphas), rig_study.pressure_optimum(model, m_scan, mu)


def scan_rows(scan: dict, opt: dict) -> list[list]:
    """Where eta, the grasp force and the rig's pressure are optimal, in both scans.

    Parameters
    ----------
    scan, opt : dict
        :func:`scans`.

    Returns
    -------
    list of list
    """
    t2, p_min, a_opt = opt["table2"], opt["pressure_optimal"], scan["optimal_alpha_deg"]
    return [["tangent tips, over alpha (deg)", a_opt["eta"], a_opt["force"], a_opt["pressure"],
             scan["table2"]["pressure_kpa"], scan["lowest_pressure_kpa"]],
            ["Table 2 hand, over height (mm)", opt["eta_optimal"]["height"] * 1e3, None,
             None if p_min is None else p_min["height"] * 1e3, t2["pressure"] / 1e3,
             None if p_min is None else p_min["pressure"] / 1e3]]


def scan_sentence(scan: dict) -> str:
    """:func:`softgrasp.studies.pressure_scan.sentence`, wrapped to :data:`softgrasp.studies.report.LINE_WIDTH`.

    Parameters
    ----------
    scan : dict
        :func:`scans`' first.

    Returns
    -------
    str
    """
    return report.wrap(pressure_scan.sentence(scan))


def claims(rows: list, scan: dict, opt: dict) -> list[dict]:
    """The chapter's two claims: the reduction's sign under every variant, and eta's optimum against the pressure's.

    Parameters
    ----------
    rows : list
        :func:`variants`' rows.
    scan, opt : dict
        :func:`scans`.

    Returns
    -------
    list of dict
    """
    vals = [r["mean_reduction_pct"] for r in rows if r["mean_reduction_pct"] is not None]
    base = rows[0]["mean_reduction_pct"]
    signs = [r["mean_reduction_pct"] > 0 for r in rows if r["mean_reduction_pct"] is not None]
    agree = pressure_scan.agreement(scan) if pressure_scan.spans_both_sides(scan) else None
    t2, p_min, a_opt = opt["table2"], opt["pressure_optimal"], scan["optimal_alpha_deg"]
    raised = ("no height holds" if p_min is None else
              f"{p_min['pressure'] / 1e3:.1f} kPa with the sphere raised {p_min['height'] * 1e3:.0f} mm (contacts up "
              "the fingers; eta nearly unchanged)")
    return [
        verdict.judge("rig-reduction-robust",
                      ours=f"{min(vals):.2f} % to {max(vals):.2f} % over {len(vals)} variants (baseline {base:.2f} %); "
                           f"positive in {sum(signs)} of {len(signs)}",
                      agrees=bool(signs) and all(signs), basis="assumption",
                      tolerance="direction: a positive reduction in every variant with a mass held at both positions",
                      assumption="the rig's contact and load-sharing model and the stated variants; the size of the "
                                 "reduction is not robust (see the table)",
                      note=f"{len(rows) - len(vals)} variant(s) held no mass at both positions"),
        verdict.judge("rig-eta-min-pressure",
                      ours=f"tangent tips over {scan['alpha_deg'][0]:g}-{scan['alpha_deg'][-1]:g} deg: eta best at "
                           f"{a_opt['eta']:.1f} deg, pressure at "
                           + ("none" if a_opt["pressure"] is None else
                              f"{a_opt['pressure']:.1f} deg ({scan['lowest_pressure_kpa']:.1f} kPa, against "
                              f"{scan['pressure_at_eta_optimum_kpa']:.1f} kPa at the eta optimum)")
                           + f", force at {a_opt['force']:.1f} deg",
                      agrees=agree, basis="assumption",
                      tolerance=f"the pressure-optimal alpha within one scan step ({scan['step_deg']:.2f} deg) of the "
                                "eta-optimal one, on a scan that reaches past the eta optimum on both sides",
                      assumption="every finger touches with its tip, tangentially, with the hand built for the contact "
                                 "angle (the rig's 5 deg tilt, or the least tilt that reaches a contact above 85 deg)",
                      note=("without it: the Table 2 hand holds the sphere at " + f"{t2['pressure'] / 1e3:.1f} kPa, and "
                            + raised)),
    ]


def extra(rows: list, scan: dict, opt: dict, n_trials: int, sob: dict) -> dict:
    """The chapter's extra results, as its results file records them.

    Parameters
    ----------
    rows : list
        :func:`variants`' rows.
    scan, opt : dict
        :func:`scans`.
    n_trials : int
        Trials per variant.
    sob : dict
        :func:`sobol`.

    Returns
    -------
    dict
    """
    ind, cens = sob["indices"]["mean_reduction_pct"], sob["indices"]["mean_reduction_censored_pct"]
    return dict(simulated=True, variants=[{k: v for k, v in r.items() if k != "rows"} for r in rows],
                pressure_scan=scan, height_scan=opt["scan"], trials=n_trials,
                sobol={k: v for k, v in sob.items() if k not in ("y", "indices", "cached", "size")} | {"indices": ind},
                sobol_censored={"indices": cens, "n_samples": sob["n_samples"]})


__all__ = ["QUICK_VARIANTS", "variants", "variant_rows", "variant_sentences", "sobol", "sobol_sentences", "sobol_rows",
           "scans", "scan_rows", "scan_sentence", "claims", "extra"]
