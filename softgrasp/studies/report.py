"""Sentences the chapters print, built from the numbers they describe (never typed beside them)."""

from __future__ import annotations

import math
import textwrap

import numpy as np

from softgrasp import validate
from softgrasp.studies import sobol


LINE_WIDTH = 80
"""Widest line of a sentence a chapter prints (characters): the book does not wrap printed output."""


def wrap(sentence: str, width: int = LINE_WIDTH) -> str:
    """``sentence`` broken into lines of at most ``width`` characters (at spaces).

    Parameters
    ----------
    sentence : str
        The text.
    width : int
        Widest line (characters).

    Returns
    -------
    str
    """
    return textwrap.fill(sentence, width)


def paragraphs(sentences, width: int = LINE_WIDTH) -> str:
    """Each of ``sentences`` wrapped by :func:`wrap`, one after the other on new lines.

    Parameters
    ----------
    sentences : iterable of str
        The sentences (each starts a new line).
    width : int
        Widest line (characters).

    Returns
    -------
    str
    """
    return "\n".join(wrap(s, width) for s in sentences)


def pct(v: float) -> str:
    """``v`` as a whole percentage, '42 %'.

    Parameters
    ----------
    v : float
        A fraction.

    Returns
    -------
    str
    """
    return f"{100 * v:.0f} %"


def leading_sentences(ind: dict, ranges: dict, k: int = 3) -> list[str]:
    """One sentence per leading factor (largest total index ``ST``) of Sobol' indices ``ind``, with its range.

    Parameters
    ----------
    ind : dict
        ``{name: {"S1", "ST", "S1_conf", "ST_conf"}}`` (:func:`softgrasp.studies.sobol.indices`).
    ranges : dict
        ``{name: Factor.shown()}``.
    k : int
        Leading factors described (>= 1).

    Returns
    -------
    list of str
        The ``k`` sentences and one on the indices' sum.
    """
    out = []
    for name in sobol.leading(ind, k):
        s, r = ind[name], ranges[name]
        unit = "" if r["unit"] == "-" else " " + r["unit"]
        out.append(f"{name[0].upper() + name[1:]} ({r['low']:g}-{r['high']:g}{unit}) accounts for "
                   f"{pct(s['S1'])} (+- {pct(s['S1_conf'])}) of the variance of the simulated reduction on its "
                   f"own (S1) and {pct(s['ST'])} (+- {pct(s['ST_conf'])}) with its interactions (ST).")
    total = sum(v["S1"] for v in ind.values())
    negligible = [n for n, v in ind.items() if v["ST"] < 0.01]
    out.append(f"The first-order indices add up to {pct(total)}: the rest of the variance is interaction between "
               "the assumptions and the trials' sampling noise"
               + (f"; {', '.join(negligible)} move{'s' if len(negligible) == 1 else ''} it by less than 1 % "
                  "of its variance (ST < 0.01)." if negligible else "."))
    return out


def bound_text(s: dict, masses_g) -> str:
    """Whether the reduction with failures counted at the limit bounds the reduction from below, and why.

    Parameters
    ----------
    s : dict
        :func:`softgrasp.studies.reduction.summary`.
    masses_g : sequence of float
        The masses (g) of its held fractions.

    Returns
    -------
    str
    """
    if s["censored_is_lower_bound"]:
        return "a lower bound on the reduction, since the optimal position held in every trial"
    where = [f"{100 * (1 - h):.1f} % of the trials at {m:g} g"
             for m, h in zip(masses_g, s["held_fraction_optimal"]) if h < 1]
    return ("not strictly a bound, since the optimal position failed too, in " + ", ".join(where)
            + ", where a failure has no finite pressure")


def interval_sentence(s: dict, masses_g) -> str:
    """The reduction with its interval, the per-seed values and the counted failures (:func:`reduction.summary`).

    ``masses_g``: the masses (g) of the held fractions.

    Parameters
    ----------
    s : dict
        :func:`softgrasp.studies.reduction.summary`.
    masses_g : sequence of float
        The masses (g).

    Returns
    -------
    str
    """
    lo, hi = s["ci95_pct"]
    seeds = list(s["per_seed_pct"].values())
    widths = [b - a for a, b in s["ci95_per_seed_pct"].values()]
    clo, chi = s["ci95_censored_pct"]
    bound = bound_text(s, masses_g)
    return (f"Pooled over {len(seeds)} seeds of {s['trials_per_seed']} trials per position, the simulated reduction "
            f"is {s['mean_reduction_pct']:.2f} % (95 % bootstrap interval {lo:.2f}-{hi:.2f} %, "
            f"{s['bootstrap_resamples']} resamples); one seed's {s['trials_per_seed']} trials give "
            f"{min(seeds):.2f}-{max(seeds):.2f} %, each with an interval about {np.mean(widths):.1f} points wide. "
            f"Counting every failure at the {s['limit_kpa']:g} kPa limit instead of dropping it gives "
            f"{s['mean_reduction_censored_pct']:.2f} % ({clo:.2f}-{chi:.2f} %), {bound}.")


def baseline_sentence(value: float, trials: int, per_seed: dict, per_seed_trials: int, pooled: float) -> str:
    """Is a baseline of ``trials`` trials within the sampling spread of the per-seed values of ``per_seed_trials``?

    The per-seed values' sd, scaled by ``sqrt(per_seed_trials / trials)``, is the spread
    expected of a run of ``trials`` trials; the sentence says whether ``value`` lies within
    two such sd of the ``pooled`` mean.

    Parameters
    ----------
    value : float
        The baseline reduction (%).
    trials : int
        Its trials per position (>= 1).
    per_seed : dict
        ``{seed: reduction (%)}``.
    per_seed_trials : int
        Trials per position of each seed's value.
    pooled : float
        The pooled reduction (%).

    Returns
    -------
    str

    Raises
    ------
    ParameterError
        If ``trials`` is below 1.
    """
    v = np.array(list(per_seed.values()), dtype=float)
    if v.size < 2:
        return f"The baseline ({value:.2f} %, {trials} trials) has no per-seed spread to be compared with."
    sd = float(np.std(v, ddof=1)) * math.sqrt(per_seed_trials / validate.integer("trials", trials, 1))
    d = value - pooled
    inside = abs(d) <= 2 * sd
    return (f"The baseline here ({value:.2f} %, {trials} trials per position) differs from the pressure-reduction "
            f"chapter's pooled {pooled:.2f} % by {d:+.2f} points; runs of {trials} trials spread with an sd of "
            f"about {sd:.2f} points (the chapter's per-seed values, scaled to {trials} trials), so the difference "
            + ("is the trials' sampling noise." if inside else "is more than their sampling noise explains."))


__all__ = ["LINE_WIDTH", "wrap", "paragraphs", "pct", "leading_sentences", "bound_text", "interval_sentence", "baseline_sentence"]
