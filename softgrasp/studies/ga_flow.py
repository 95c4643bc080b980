"""The GA chapter (Fig. 7): a run's logbook checked against the flow chart of :func:`softgrasp.grasp.ga.optimize`.

One line for the initial population and one per pass through the loop, every individual of the
initial population evaluated, at most the offspring (all but the elite) evaluated per generation.
"""

from __future__ import annotations

from softgrasp.grasp import ga
from softgrasp.studies import report


def logbook_check(cfg, generations: int, seed: int = 1, radius: float = 0.054) -> dict:
    """Run ``cfg`` for ``generations`` on four contacts and read its logbook against the flow chart.

    Parameters
    ----------
    cfg : softgrasp.grasp.ga.GAConfig
        The configuration (``ga.CONFIGS["paper"]``).
    generations : int
        Generations of the run.
    seed : int
        The run's seed.
    radius : float
        Sphere radius (m).

    Returns
    -------
    dict
        ``gens``, ``nevals`` (per logbook line), ``matches`` (the logbook has the flow chart's
        lines and counts) and ``sentence``.
    """
    run = ga.optimize(radius, 4, config=cfg.name, seed=seed, generations=generations)
    gens, nevals = run.logbook.select("gen"), run.logbook.select("nevals")
    matches = (gens == list(range(generations + 1)) and nevals[0] == cfg.population
               and max(nevals[1:]) <= cfg.population - cfg.elite)
    sentence = report.wrap(
        f"{len(gens)} logbook lines for {generations} generations: the initial population ({nevals[0]} evaluations) "
        f"and one line per generation ({min(nevals[1:])}-{max(nevals[1:])} evaluations each, of "
        f"{cfg.population - cfg.elite} offspring)")
    return dict(gens=gens, nevals=nevals, matches=bool(matches), sentence=sentence)


__all__ = ["logbook_check"]
