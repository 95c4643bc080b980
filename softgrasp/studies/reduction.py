"""The simulated Fig. 15b reduction with its uncertainty: a bootstrap over trials and seeds, and counted failures.

The mean reduction of :func:`softgrasp.rig.experiments.table` is
``mean over masses of 100 (P_random - P_optimal) / P_random``, each ``P`` the mean recorded
pressure over the trials that held. Two things this module adds:

- **An interval.** The trials are independent (each has its own seed stream), so the
  pooled trials of several seeds are resampled with replacement, each position on its
  own, and the statistic is recomputed on every resample: :func:`bootstrap` gives the
  percentile interval (Efron & Tibshirani 1993, ch. 13).
- **Counted failures.** A mass that no pressure up to the rig's limit holds is *not held*;
  the held-only mean drops it, which biases the random positions' mean down (the failures
  are the positions that need the most). :func:`censored_reduction` counts each failure
  at the limit ``p_max`` instead: a failure needs more than ``p_max``, so this is a
  **lower bound** on the mean pressure of that position. When the optimal position holds
  in every trial, its mean is exact and the random mean can only be larger, so the
  reduction with failures at the limit **bounds the reduction from below**
  (``lower_bound`` says whether that condition holds). It is not a censored-data
  estimate of the unobserved pressures; those have no value on this rig.

Pressures are in Pa; the reduction is a ratio, in %.
"""

from __future__ import annotations

import numpy as np

from softgrasp import validate

COMPARED = ("optimal", "random")
"""The two positions Fig. 15b compares."""


def pressures(trials: list) -> np.ndarray:
    """Recorded pressures (Pa) of a list of trial dicts, ``(trials, masses)``, NaN where not held.

    ``inf`` where the cone program gave no answer (``solver_failed``, absent: none failed, as in a
    measured trial): such a trial is counted
    apart, in neither mean of :func:`reduction_of` (a mean takes finite values; a failure at the
    limit replaces NaN only) and not in :func:`held_fractions`.

    Parameters
    ----------
    trials : list of dict
        Trials with ``recorded`` (one pressure in Pa, or None, per mass).

    Returns
    -------
    ndarray, shape (trials, masses)

    Raises
    ------
    ValueError
        If ``trials`` is empty.
    """
    if not trials:
        raise ValueError("trials must hold at least one trial")
    return np.array([[np.inf if bad else np.nan if v is None else v
                      for v, bad in zip(t["recorded"], t.get("solver_failed") or [False] * len(t["recorded"]))]
                     for t in trials], dtype=float)


def pool(runs) -> dict:
    """The trials of several runs (``{position: [trial, ...]}`` each, as from :func:`softgrasp.rig.experiments.run`) together.

    Parameters
    ----------
    runs : iterable of dict
        Runs' results.

    Returns
    -------
    dict
        ``{position: [trial, ...]}`` for each position of ``COMPARED``.
    """
    runs = list(runs)
    return {p: [t for r in runs for t in r[p]] for p in COMPARED}


def reduction_of(optimal, random, limit: float | None = None) -> np.ndarray:
    """The mean reduction (%) of pressure arrays ``(..., trials, masses)`` (NaN: not held; inf: no answer).

    Per mass the mean over the trials that held (``limit``: failures counted at ``limit``
    Pa instead), the reduction ``100 (r - o) / r`` where both positions have a value, and
    its mean over those masses (NaN where no mass has both). Leading axes are kept
    (a bootstrap's resamples).

    Parameters
    ----------
    optimal, random : array_like, shape (..., trials, masses)
        Holding pressures (Pa) at the optimal and the random positions.
    limit : float, optional
        Pressure (Pa, > 0) at which a failure is counted; None: failures dropped.

    Returns
    -------
    ndarray, shape (...)
    """
    o, r = np.asarray(optimal, dtype=float), np.asarray(random, dtype=float)
    if limit is not None:
        limit = float(validate.positive("limit", limit))
        o, r = np.where(np.isnan(o), limit, o), np.where(np.isnan(r), limit, r)

    def mean(a):
        n = np.sum(np.isfinite(a), axis=-2)
        return np.where(n > 0, np.sum(np.where(np.isfinite(a), a, 0.0), axis=-2) / np.maximum(n, 1), np.nan)

    mo, mr = mean(o), mean(r)
    per_mass = 100.0 * (mr - mo) / mr
    both = np.isfinite(per_mass)
    k = both.sum(axis=-1)
    return np.where(k > 0, np.where(both, per_mass, 0.0).sum(axis=-1) / np.maximum(k, 1), np.nan)


def bootstrap(results: dict, resamples: int = 2000, seed: int = 0, conf: float = 0.95,
              limit: float | None = None) -> dict:
    """Percentile bootstrap of the mean reduction over the trials of ``results`` (``{position: trials}``).

    Each position's trials are resampled with replacement on their own (``resamples``
    times, generator seeded by ``seed``). Returns ``{"estimate", "ci", "sd", "resamples",
    "conf"}`` (%), ``ci`` the central ``conf`` interval of the resampled values.

    Parameters
    ----------
    results : dict
        ``{"optimal": trials, "random": trials}``.
    resamples : int
        Bootstrap resamples (>= 10).
    seed : int
        Random seed (>= 0).
    conf : float
        Confidence level, in [0.5, 0.999].
    limit : float, optional
        As in :func:`reduction_of` (Pa).

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If an input is out of range, or no resample has a mass held at both positions.
    """
    resamples = validate.integer("resamples", resamples, 10)
    conf = float(validate.in_range("conf", conf, 0.5, 0.999))
    o, r = pressures(results["optimal"]), pressures(results["random"])
    rng = np.random.default_rng(np.random.SeedSequence([validate.integer("seed", seed, 0), 15]))
    out = []
    for start in range(0, resamples, 200):  # blocks keep the resampled arrays small
        b = min(200, resamples - start)
        io = rng.integers(0, len(o), (b, len(o)))
        ir = rng.integers(0, len(r), (b, len(r)))
        out.append(reduction_of(o[io], r[ir], limit))
    vals = np.concatenate(out)
    vals = vals[np.isfinite(vals)]
    if vals.size == 0:
        raise ValueError("results must hold a mass held at both positions in some resample")
    lo, hi = np.percentile(vals, [50 * (1 - conf), 50 * (1 + conf)])
    return {"estimate": float(reduction_of(o, r, limit)), "ci": [float(lo), float(hi)],
            "sd": float(np.std(vals, ddof=1)), "resamples": resamples, "conf": conf}


def held_fractions(results: dict) -> dict:
    """Per position, the fraction of trials that held at each mass.

    Parameters
    ----------
    results : dict
        ``{position: trials}``.

    Returns
    -------
    dict of str to list of float
    """
    def fraction(a):
        decided = np.sum(~np.isinf(a), axis=0)
        return [float(h / d) if d else None for h, d in zip(np.sum(np.isfinite(a), axis=0), decided)]

    return {p: fraction(pressures(results[p])) for p in COMPARED}


def censored_reduction(results: dict, p_max: float) -> dict:
    """The mean reduction (%) with every failure counted at the pressure limit ``p_max`` (Pa).

    Returns ``mean_reduction_censored_pct`` (over every mass), ``held_fraction_optimal`` and
    ``held_fraction_random`` (per mass) and ``lower_bound``: True when the optimal position
    held in every trial, so that the value bounds the reduction from below (module docstring).

    Parameters
    ----------
    results : dict
        ``{position: trials}``.
    p_max : float
        The pressure limit (Pa).

    Returns
    -------
    dict
    """
    o, r = pressures(results["optimal"]), pressures(results["random"])
    held = held_fractions(results)
    return {"mean_reduction_censored_pct": float(reduction_of(o, r, p_max)),
            "held_fraction_optimal": held["optimal"], "held_fraction_random": held["random"],
            "lower_bound": bool(np.all(np.isfinite(o)))}


def summary(runs: dict, p_max: float, resamples: int = 2000, seed: int = 0, conf: float = 0.95) -> dict:
    """The reduction over several seeds: ``runs`` is ``{seed: run result}`` (each ``{position: trials}``).

    Returns the pooled ``mean_reduction_pct`` and its bootstrap ``ci95_pct`` (over all
    trials of all seeds), ``per_seed_pct`` with each seed's own bootstrap interval
    (``ci95_per_seed_pct``: what one experiment of that many trials would show), the
    same with failures counted at ``p_max`` (``mean_reduction_censored_pct``,
    ``ci95_censored_pct``, ``per_seed_censored_pct``), the pooled held fractions,
    ``censored_is_lower_bound``, and the counts.

    Parameters
    ----------
    runs : dict
        ``{seed: {position: trials}}``.
    p_max : float
        The pressure limit (Pa).
    resamples, seed, conf
        As in :func:`bootstrap`.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If ``runs`` is empty or an input is out of range.
    """
    if not runs:
        raise ValueError("runs must hold at least one seed's results")
    both = pool(runs.values())
    main, cens = bootstrap(both, resamples, seed, conf), bootstrap(both, resamples, seed, conf, p_max)
    each = {s: bootstrap(r, resamples, seed, conf) for s, r in runs.items()}
    c = censored_reduction(both, p_max)
    return {"mean_reduction_pct": main["estimate"], "ci95_pct": main["ci"],
            "mean_reduction_censored_pct": cens["estimate"], "ci95_censored_pct": cens["ci"],
            "censored_is_lower_bound": c["lower_bound"],
            "per_seed_pct": {str(s): e["estimate"] for s, e in each.items()},
            "ci95_per_seed_pct": {str(s): e["ci"] for s, e in each.items()},
            "per_seed_censored_pct": {str(s): float(censored_reduction(r, p_max)["mean_reduction_censored_pct"])
                                      for s, r in runs.items()},
            "held_fraction_optimal": c["held_fraction_optimal"], "held_fraction_random": c["held_fraction_random"],
            "seeds": [int(s) for s in runs], "trials_per_seed": len(next(iter(runs.values()))["optimal"]),
            "bootstrap_resamples": int(resamples), "conf": conf, "limit_kpa": float(p_max) / 1e3}


__all__ = ["COMPARED", "pressures", "pool", "reduction_of", "bootstrap", "held_fractions", "censored_reduction",
           "summary"]
