"""Variance-based global sensitivity: Sobol' first-order and total indices, through SALib.

A study is a list of :class:`Factor` (each an input with the uniform range it is drawn
from and the reason for that range) and a model ``fn(rows, *args) -> (len(rows), k)``
that evaluates a block of input rows. :func:`sample` draws Saltelli's design (SALib's
``sample.sobol``: a scrambled Sobol' sequence, ``N (D + 2)`` rows for ``D`` factors, no
second-order terms), :func:`evaluate` runs the model over it in blocks through one
ordered parallel map (:func:`softgrasp.parallel.map_ordered`: a local process pool,
a dask.distributed cluster or this process), and :func:`indices` estimates ``S1`` and
``ST`` with SALib's ``analyze.sobol`` (Saltelli 2010 / Jansen estimators) and their
bootstrap confidence half-widths ``S1_conf`` and ``ST_conf``.

The same seed gives the same design, the same bootstrap and so the same indices; the
blocks are put back in submission order, so where they ran changes nothing.

References: Saltelli et al. (2010), *Variance based sensitivity analysis of model output*,
Comput. Phys. Commun. 181, 259-270; Herman & Usher (2017), SALib, JOSS 2(9), 97.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from SALib.analyze import sobol as sa_analyze
from SALib.sample import sobol as sa_sample

from softgrasp import parallel, validate


@dataclass(frozen=True)
class Factor:
    """One input of a study, drawn uniformly from ``[low, high]`` (SI), shown times ``scale`` in ``unit``."""

    name: str
    low: float
    high: float
    default: float
    unit: str = "-"
    scale: float = 1.0
    why: str = ""

    def __post_init__(self):
        validate.finite("low", self.low)
        validate.finite("high", self.high)
        if not self.low < self.high:
            raise ValueError(f"high must exceed low for factor {self.name!r}, got [{self.low}, {self.high}]")

    def shown(self) -> dict:
        """The range in display units: ``low``, ``high``, ``default``, ``unit``, ``why``."""
        return {"low": self.low * self.scale, "high": self.high * self.scale,
                "default": self.default * self.scale, "unit": self.unit, "why": self.why}


def problem(factors) -> dict:
    """SALib's problem dictionary for ``factors``.

    Parameters
    ----------
    factors : iterable of Factor
        At least two, with distinct names.

    Returns
    -------
    dict
        ``num_vars``, ``names`` and ``bounds`` (SI).

    Raises
    ------
    ValueError
        If there are fewer than two factors or two share a name.
    """
    factors = list(factors)
    names = [f.name for f in factors]
    if len(set(names)) != len(names) or len(names) < 2:
        raise ValueError(f"factors must be at least two with distinct names, got {names}")
    return {"num_vars": len(factors), "names": names, "bounds": [[f.low, f.high] for f in factors]}


def check_samples(n: int, name: str = "samples") -> int:
    """``n`` base samples: a power of two >= 4 (the scrambled Sobol' sequence is balanced only then).

    Parameters
    ----------
    n : int
        Base samples, a power of two in [4, 1048576].
    name : str
        The parameter's name in the error message.

    Returns
    -------
    int

    Raises
    ------
    ParameterError
        If ``n`` is not a power of two in that range.
    """
    n = validate.check("samples", n, name)
    if n & (n - 1):
        raise validate.ParameterError(name, "a power of two in [4, 1048576]", n)
    return n


def evaluations(n: int, d: int) -> int:
    """Model evaluations of a study with ``n`` base samples and ``d`` factors: ``n (d + 2)``.

    Parameters
    ----------
    n : int
        Base samples.
    d : int
        Factors.

    Returns
    -------
    int
    """
    return n * (d + 2)


def sample(factors, n: int, seed: int) -> np.ndarray:
    """Saltelli's design for ``factors``: ``n (D + 2)`` rows (SI), scrambled with ``seed``.

    Parameters
    ----------
    factors : iterable of Factor
        The ``D`` inputs and their ranges.
    n : int
        Base samples (see :func:`check_samples`).
    seed : int
        Scrambling seed (>= 0).

    Returns
    -------
    ndarray, shape (n (D + 2), D)

    Raises
    ------
    ParameterError
        If ``n`` or ``seed`` is out of range.
    """
    n = check_samples(n)
    seed = validate.integer("seed", seed, 0)
    return sa_sample.sample(problem(factors), n, calc_second_order=False, scramble=True, seed=seed)


def _block(fn, rows, args):
    return np.asarray(fn(rows, *args), dtype=float).reshape(len(rows), -1)


def evaluate(fn, X, pool=None, args=(), block: int = 16, progress: bool = False) -> np.ndarray:
    """``fn(rows, *args)`` over ``X`` in blocks of ``block`` rows on ``pool`` (default: this process), in order.

    ``fn`` must be picklable (a module-level function) when ``pool`` is a process pool or
    a dask cluster. Returns ``(len(X), k)``.

    Parameters
    ----------
    fn : callable
        ``fn(rows, *args) -> (len(rows), k)`` values.
    X : array_like, shape (m, D)
        Input rows (SI).
    pool : concurrent.futures.Executor, optional
        Where the blocks run (:func:`softgrasp.parallel.executor`: local processes or a dask cluster's);
        None: this process.
    args : tuple
        Further arguments of ``fn``.
    block : int
        Rows per job (>= 1).
    progress : bool
        Show a progress bar on a terminal.

    Returns
    -------
    ndarray, shape (m, k)
    """
    X = np.asarray(X, dtype=float)
    block = validate.integer("block", block, 1)
    jobs = [(fn, X[i:i + block], tuple(args)) for i in range(0, len(X), block)]
    out = parallel.map_ordered(pool or parallel.InlineExecutor(), _block, jobs, progress, desc="model evaluations",
                               unit="evaluation", weights=[len(j[1]) for j in jobs])
    return np.concatenate(out, axis=0)


def indices(factors, y, seed: int, resamples: int = 1000, conf: float = 0.95) -> dict:
    """Sobol' indices of output ``y`` (one value per row of :func:`sample`'s design).

    Returns ``{name: {"S1", "ST", "S1_conf", "ST_conf"}}``; a ``*_conf`` is the half-width
    of the ``conf`` bootstrap interval over ``resamples`` resamples. Raises ValueError if
    ``y`` has a non-finite value (the model gave no result for some input).

    Parameters
    ----------
    factors : iterable of Factor
        The design's factors.
    y : array_like, shape (N (D + 2),)
        The model's output on the design.
    seed : int
        Bootstrap seed.
    resamples : int
        Bootstrap resamples (>= 10).
    conf : float
        Confidence level, in [0.5, 0.999].

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If ``y`` is not finite or not of ``N (D + 2)`` values, or ``resamples`` or ``conf`` is out of range.
    """
    y = np.asarray(y, dtype=float).ravel()
    bad = np.flatnonzero(~np.isfinite(y))
    if bad.size:
        raise ValueError(f"y must be finite: the model gave no value for {bad.size} of {y.size} inputs "
                         f"(first at row {bad[0]}); narrow the factors' ranges")
    p = problem(factors)
    if y.size % (p["num_vars"] + 2):
        raise ValueError(f"y must have N (D + 2) values for D = {p['num_vars']}, got {y.size}")
    res = sa_analyze.analyze(p, y, calc_second_order=False, num_resamples=validate.integer("resamples", resamples, 10),
                             conf_level=float(validate.in_range("conf", conf, 0.5, 0.999)), seed=seed)
    return {name: {k: float(res[k][i]) for k in ("S1", "ST", "S1_conf", "ST_conf")}
            for i, name in enumerate(p["names"])}


def study(fn, factors, n: int, seed: int, pool=None, args=(), outputs=("y",), block: int = 16,
          progress: bool = False, resamples: int = 1000, counts=()) -> dict:
    """Sample, evaluate and analyse: the whole study for a model with one column per name of ``outputs``.

    Returns ``{"indices": {output: {name: {...}}}, "n_samples": n, "n_evaluations": N (D + 2),
    "ranges": {name: Factor.shown()}, "factors": [asdict(f)], "outputs": {output: {"mean", "sd"}}}``,
    and ``"y"``: the model's values (one list per output); and per name of ``counts`` the total of
    that column over the design (a count the model reports beside its outputs, not analysed).

    Parameters
    ----------
    fn : callable
        The model, ``fn(rows, *args) -> (len(rows), len(outputs) + len(counts))`` (see :func:`evaluate`).
    factors : iterable of Factor
        The inputs.
    n, seed : int
        Base samples (a power of two) and the seed of the design and the bootstrap.
    pool, args, block, progress
        As in :func:`evaluate`.
    outputs : sequence of str
        A name for each column of the model's result.
    resamples : int
        Bootstrap resamples (>= 10).
    counts : sequence of str
        A name for each column after the outputs' that is a count, summed over the design.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If ``outputs`` and ``counts`` do not name every column, or an input is out of range (see :func:`indices`).
    """
    factors = list(factors)
    X = sample(factors, n, seed)
    Y = evaluate(fn, X, pool, args, block, progress)
    k = len(outputs)
    if Y.shape[1] != k + len(counts):
        raise ValueError(f"outputs must name every column of the model's result, got {k + len(counts)} names "
                         f"for {Y.shape[1]} columns")
    return summarise(factors, n, seed, Y[:, :k], outputs, resamples) | {
        c: int(Y[:, k + i].sum()) for i, c in enumerate(counts)}


def summarise(factors, n: int, seed: int, Y, outputs=("y",), resamples: int = 1000) -> dict:
    """:func:`study`'s result from the model values ``Y`` (``(N (D + 2), k)``) of :func:`sample`'s design.

    Parameters
    ----------
    factors : iterable of Factor
        The design's factors.
    n, seed : int
        Base samples and seed of the design.
    Y : array_like, shape (n (D + 2), k)
        The model's values.
    outputs : sequence of str
        A name for each column of ``Y``.
    resamples : int
        Bootstrap resamples (>= 10).

    Returns
    -------
    dict
        As :func:`study` returns.
    """
    factors = list(factors)
    Y = np.asarray(Y, dtype=float).reshape(evaluations(n, len(factors)), -1)
    return {"indices": {o: indices(factors, Y[:, j], seed, resamples) for j, o in enumerate(outputs)},
            "n_samples": int(n), "n_evaluations": evaluations(n, len(factors)), "seed": int(seed),
            "ranges": {f.name: f.shown() for f in factors}, "factors": [asdict(f) for f in factors],
            "outputs": {o: {"mean": float(np.mean(Y[:, j])), "sd": float(np.std(Y[:, j], ddof=1))}
                        for j, o in enumerate(outputs)},
            "y": {o: Y[:, j].tolist() for j, o in enumerate(outputs)}}


def leading(ind: dict, k: int = 3) -> list[str]:
    """The ``k`` factors of ``ind`` (``{name: {...}}``) with the largest total index ``ST``, largest first.

    Parameters
    ----------
    ind : dict
        One output's indices, as :func:`indices` returns them.
    k : int
        Factors to return (>= 1).

    Returns
    -------
    list of str
    """
    return sorted(ind, key=lambda name: -ind[name]["ST"])[:validate.integer("k", k, 1)]


# ------------------------------------------------------------------ a function with known indices

ISHIGAMI = (Factor("x1", -math.pi, math.pi, 0.0), Factor("x2", -math.pi, math.pi, 0.0),
            Factor("x3", -math.pi, math.pi, 0.0))
"""The Ishigami function's three inputs, each uniform on ``[-pi, pi]``."""


def ishigami(rows, a: float = 7.0, b: float = 0.1) -> np.ndarray:
    """Ishigami & Homma (1990): ``sin x1 + a sin^2 x2 + b x3^4 sin x1`` for each row ``(x1, x2, x3)``.

    Parameters
    ----------
    rows : array_like, shape (m, 3)
        Inputs (rad).
    a, b : float
        The function's constants.

    Returns
    -------
    ndarray, shape (m,)
    """
    x = np.asarray(rows, dtype=float)
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_indices(a: float = 7.0, b: float = 0.1) -> dict:
    """The Ishigami function's exact ``S1`` and ``ST`` (Sobol' & Levitan 1999; Saltelli et al. 2008).

    ``V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2``; ``V1 = (1 + b pi^4/5)^2 / 2``,
    ``V2 = a^2/8``, ``V3 = 0``, ``V13 = b^2 pi^8 (1/18 - 1/50)`` and no other term.

    Parameters
    ----------
    a, b : float
        The function's constants.

    Returns
    -------
    dict
        ``{name: {"S1", "ST"}}`` for ``x1``, ``x2``, ``x3``.
    """
    pi = math.pi
    V = a ** 2 / 8 + b * pi ** 4 / 5 + b ** 2 * pi ** 8 / 18 + 0.5
    V1, V2, V13 = 0.5 * (1 + b * pi ** 4 / 5) ** 2, a ** 2 / 8, b ** 2 * pi ** 8 * (1 / 18 - 1 / 50)
    return {"x1": {"S1": V1 / V, "ST": (V1 + V13) / V}, "x2": {"S1": V2 / V, "ST": V2 / V},
            "x3": {"S1": 0.0, "ST": V13 / V}}


__all__ = ["Factor", "problem", "check_samples", "evaluations", "sample", "evaluate", "indices", "study",
           "summarise", "leading", "ISHIGAMI", "ishigami", "ishigami_indices"]
