"""The simulated Fig. 15b reduction as a function of every assumption the paper leaves unstated.

:data:`FACTORS` lists them, each with the uniform range a global sensitivity study
(:mod:`softgrasp.studies.sobol`) draws it from and the reason for that range (SI inside;
``Factor.shown`` gives display units). :func:`reduction` evaluates one assignment: the
Fig. 15b experiment on the simulated rig (sized finger, Table 2's hand on the 54 mm
sphere, :func:`softgrasp.rig.experiments.run`) with ``trials`` trials per position, and
returns the held-only mean reduction (:func:`softgrasp.rig.experiments.table`) and the
reduction with failures counted at the rig's pressure limit
(:func:`softgrasp.studies.reduction.censored_reduction`). :func:`reduction_rows` is the
block form the study evaluates in parallel.

Every evaluation uses the same trial seeds (common random numbers): the trials' random
draws are the same at every input, so differences between inputs come from the inputs.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import asdict

import numpy as np

from softgrasp import fingerprint, paper, store, validate
from softgrasp.finger import forces, geometry, material, pose, presets, profile, stress
from softgrasp.finger import model as finger_mod
from softgrasp.grasp import conic, hold, matrix
from softgrasp.rig import experiments as exp
from softgrasp.rig import hand, placement, pneumatics, protocol, shapes
from softgrasp.rig.pneumatics import Sensor
from softgrasp.rig.protocol import Protocol, RandomPose
from softgrasp.studies import sobol
from softgrasp.studies import reduction as red
from softgrasp.studies.sobol import Factor

_DEG, _MM, _KPA = math.pi / 180.0, 1e-3, 1e3

FACTORS = (
    Factor("random offset", 0.0, 10 * _MM, 5 * _MM, "mm", 1e3,
           "radius of the random positions' horizontal offset: the paper does not say how its random positions "
           "were chosen; 0 to twice softgrasp's 5 mm"),
    Factor("random height", 0.0, 20 * _MM, 10 * _MM, "mm", 1e3,
           "half-range of the random positions' height in the hand: unstated; 0 to twice softgrasp's 10 mm"),
    Factor("random yaw", 0.0, 90 * _DEG, 45 * _DEG, "deg", 1 / _DEG,
           "half-range of the random positions' yaw: unstated; 0 to twice softgrasp's 45 deg (a sphere is "
           "symmetric about the vertical, so this should hardly matter: a check of the study)"),
    Factor("mu", 0.3, 0.8, 0.5, "-", 1.0,
           "mean friction coefficient of silicone on the container: the paper gives none; the one-at-a-time "
           "study's 0.3 and 0.8"),
    Factor("mu spread", 0.0, 0.15, 0.05, "-", 1.0,
           "sd of mu between contacts and trials: unstated; 0 to three times softgrasp's 0.05"),
    Factor("position error", 0.0, 2 * _MM, 0.5 * _MM, "mm", 1e3,
           "sd of the hand's placement per axis: unstated; 0 to 2 mm, a hand-placed or loosely fixtured sphere"),
    Factor("yaw error", 0.0, 3 * _DEG, 1 * _DEG, "deg", 1 / _DEG,
           "sd of the hand's yaw placement: unstated; 0 to 3 deg"),
    Factor("sensor noise", 0.0, 1 * _KPA, 0.2 * _KPA, "kPa", 1e-3,
           "sd of the pressure sensors' noise: the sensors are not specified; 0 to 1 kPa (1 % of 100 kPa)"),
    Factor("sensor resolution", 0.0, 1 * _KPA, 0.1 * _KPA, "kPa", 1e-3,
           "the sensors' resolution: unspecified; 0 to 1 kPa"),
    Factor("pressure step", 0.0, 2 * _KPA, 0.5 * _KPA, "kPa", 1e-3,
           "set-point step of the reducing valve while the operator raises the pressure: unstated; 0 "
           "(continuous) to 2 kPa"),
    Factor("finger stiffness", 0.75, 1.25, 1.0, "x", 1.0,
           "factor on the silicone's stiffness of the sized finger, which is sized, not measured: +-25 %, "
           "softgrasp's allowance for cure and batch"),
    Factor("mount angle", 2.5 * _DEG, 7.5 * _DEG, 5 * _DEG, "deg", 1 / _DEG,
           "outward tilt of the fingers on the palm: unstated; softgrasp's 5 deg +- 2.5 deg (untilted fingers "
           "clear the sphere by 1.4 mm only)"),
)
"""The unstated assumptions of the simulated Fig. 15b experiment, with their ranges and reasons."""

NAMES = tuple(f.name for f in FACTORS)

OUTPUTS = ("mean_reduction_pct", "mean_reduction_censored_pct")
"""The two outputs of :func:`reduction`: held-only, and failures counted at the pressure limit (%)."""

MODULES = (finger_mod, forces, pose, stress, geometry, profile, material, presets, exp, hand, placement, shapes, hold,
           conic, matrix, pneumatics, protocol, red)
"""The modules whose source a result of :func:`reduction` depends on (the cache key of a study)."""


def defaults() -> dict:
    """``{name: default}`` (SI): the assignment of the pressure-reduction chapter."""
    return {f.name: f.default for f in FACTORS}


def setup_for(x: dict) -> protocol.Setup:
    """The Table 2 hand on the 54 mm sphere, sized finger, with the assignment ``x`` (``{name: value}``, SI).

    Parameters
    ----------
    x : dict
        Values (SI) of some factors of :data:`FACTORS`, by name; the others at their defaults.

    Returns
    -------
    softgrasp.rig.protocol.Setup

    Raises
    ------
    ValueError
        If ``x`` names an unknown factor or a value lies outside its factor's range.
    """
    unknown = set(x) - set(NAMES)
    if unknown:
        raise ValueError(f"x must name factors of {', '.join(NAMES)}, got {', '.join(sorted(unknown))}")
    v = defaults() | {k: float(val) for k, val in x.items()}
    for f in FACTORS:
        validate.in_range(f.name, v[f.name], f.low, f.high)
    f = finger_mod.finger_model("paper", "step", v["finger stiffness"], **geometry.SIZED)
    pr = Protocol(mu=v["mu"], mu_sd=v["mu spread"], position_error=v["position error"], yaw_error=v["yaw error"],
                  pressure_step=v["pressure step"], sensor=Sensor(noise=v["sensor noise"],
                                                                  resolution=v["sensor resolution"]),
                  random_pose=RandomPose(v["random offset"], v["random height"], v["random yaw"]))
    return exp.sphere_setup(f, pr, mount_angle=v["mount angle"])


def reduction(x: dict, masses, trials: int, seed: int) -> tuple[float, float]:
    """(held-only, censored) mean reduction (%) of the Fig. 15b experiment under the assignment ``x``.

    ``masses`` (kg), ``trials`` per position, ``seed`` of the trials (the same for every ``x``).
    The held-only value is NaN when no mass held at both positions.

    Parameters
    ----------
    x : dict
        The assignment (see :func:`setup_for`).
    masses : sequence of float
        The spheres' masses (kg).
    trials, seed : int
        Trials per position and their seed.

    Returns
    -------
    tuple of float
    """
    held, censored, _ = _outcome(x, masses, trials, seed)
    return held, censored


def _outcome(x: dict, masses, trials: int, seed: int) -> tuple[float, float, int]:
    """:func:`reduction`'s two values and the trials' solver failures (counted apart, in neither)."""
    setup = setup_for(x)
    res = exp.run(setup, masses, trials, seed)
    tab = exp.table(res)
    held = tab["mean_reduction_pct"]
    return (np.nan if held is None else float(held),
            float(red.censored_reduction(res, setup.p_max)["mean_reduction_censored_pct"]), tab["solver_failures"])


def reduction_rows(rows, masses, trials: int, seed: int) -> np.ndarray:
    """:func:`reduction` for every row of ``rows`` (columns in :data:`FACTORS`' order), and its solver failures.

    The third column counts the trial masses whose cone program gave no answer after its
    retries (:data:`softgrasp.grasp.conic.RETRIES`); they are in neither mean.

    Parameters
    ----------
    rows : array_like, shape (m, D)
        Assignments (SI), one per row.
    masses : sequence of float
        The spheres' masses (kg).
    trials, seed : int
        Trials per position and their seed.

    Returns
    -------
    ndarray, shape (m, 3)
        Held-only and censored reduction (%), solver failures.
    """
    return np.array([_outcome(dict(zip(NAMES, r)), masses, trials, seed) for r in np.atleast_2d(rows)], dtype=float)


SETTINGS = {"full": {"samples": 256, "trials": 20}, "quick": {"samples": 8, "trials": 3}}
"""The study's sizes: ``full`` for the book (``256 x 14 = 3584`` evaluations of 2 x 20 trials), ``quick`` for tests."""

MASSES = tuple(m / 1e3 for m in (100, 200, 300, 400, 500, 600))
"""The masses of Fig. 15b (kg)."""


def cache_inputs(samples: int, seed: int, trials: int, masses=MASSES) -> dict:
    """Everything a study's result depends on: sizes, seed, masses, factors, versions and source (the cache key).

    Parameters
    ----------
    samples, seed, trials : int
        As in :func:`study`.
    masses : sequence of float
        The spheres' masses (kg).

    Returns
    -------
    dict
    """
    return {"study": "rig-reduction-sobol", "samples": int(samples), "seed": int(seed), "trials": int(trials),
            "masses": [float(m) for m in masses], "factors": [asdict(f) for f in FACTORS],
            "outputs": list(OUTPUTS),
            "versions": fingerprint.versions(("softgrasp", "SALib", "numpy", "scipy", "clarabel")),
            "source": fingerprint.source_digest(MODULES + (sobol, sys.modules[__name__]))}


def study(samples: int, seed: int, trials: int, masses=MASSES, pool=None, progress: bool = False,
          cache_dir="generated", use_cache: bool = True) -> dict:
    """The Sobol' study of :data:`OUTPUTS` over :data:`FACTORS` (:func:`softgrasp.studies.sobol.study`), cached.

    ``samples`` base samples (a power of two: ``samples (D + 2)`` evaluations), ``seed`` of
    the design, the bootstrap and the trials, ``trials`` per position and evaluation, on
    ``pool``. The result is stored in ``cache_dir`` under a hash of :func:`cache_inputs`
    (``None``: no cache; ``"generated"``: :func:`softgrasp.paper.generated_dir`); ``cached`` says
    whether it was read from there, ``seconds`` is
    the computation's wall time when it ran.

    Parameters
    ----------
    samples : int
        Base samples (a power of two, see :func:`softgrasp.studies.sobol.check_samples`).
    seed, trials : int
        As above.
    masses : sequence of float
        The spheres' masses (kg, > 0).
    pool : concurrent.futures.Executor, optional
        Where the evaluations run (default: this process).
    progress : bool
        Show progress on a terminal.
    cache_dir : str, pathlib.Path or None
        As above.
    use_cache : bool
        Read a stored result when there is one.

    Returns
    -------
    dict
        :func:`softgrasp.studies.sobol.study`'s result plus ``seconds``, ``trials``, ``masses_kg``,
        ``solver_failures`` (trial masses without a solver's answer over the whole design, counted apart)
        and ``cached``.

    Raises
    ------
    ParameterError
        If ``samples``, ``seed``, ``trials`` or ``masses`` is out of range.
    """
    samples = sobol.check_samples(samples)
    seed = validate.check("seed", seed)
    trials = validate.check("trials", trials)
    masses = tuple(float(m) for m in validate.positive("masses", masses))

    def compute():
        t0 = time.perf_counter()
        out = sobol.study(reduction_rows, FACTORS, samples, seed, pool, (masses, trials, seed), OUTPUTS,
                          block=8, progress=progress, counts=("solver_failures",))
        return out | {"seconds": time.perf_counter() - t0, "trials": trials, "masses_kg": list(masses)}

    folder = paper.generated_dir() if cache_dir == "generated" else cache_dir
    out, hit = store.cached(folder, "sobol-rig", cache_inputs(samples, seed, trials, masses), compute, use_cache)
    return out | {"cached": hit}


__all__ = ["FACTORS", "NAMES", "OUTPUTS", "MODULES", "SETTINGS", "MASSES", "defaults", "setup_for", "reduction",
           "reduction_rows", "cache_inputs", "study"]
