"""Many finite-element runs: the one parallel map over cases, and a cache keyed by every input.

:func:`sweep` runs a list of :class:`softgrasp.fem.case.Case` through
:func:`softgrasp.parallel.map_ordered` (a process pool by default, one worker per core),
with progress over the finished cases, or with ``step_progress`` over the load steps
(kPa) of every case as they converge, from the pool's workers too. :func:`run_cached` keeps each result in
``data/generated/`` (``fem-<channel>-<key>.json`` with the rows and inputs, and
``.npz`` with the deformed meshes, a record of :func:`softgrasp.store.write_record`),
where the key is a SHA-256 of everything the result depends on: the case, the resolved
geometry, the material coefficients, the solver settings, the Mullins parameters, the
versions of softgrasp, numpy, scipy, scikit-fem and triangle, and the code of the modules
that compute it (:data:`SOURCES`: the section's modules of :mod:`softgrasp.fem` and
:mod:`softgrasp.finger.geometry` with :mod:`softgrasp.finger.profile`, as syntax trees: a moved import or an edited docstring keeps the key). A changed input gives a new key, so a stale result
is never returned; a record that does not verify on read (truncated, edited) is recomputed.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

import numpy as np

from softgrasp import fingerprint, paper, parallel, store
from softgrasp.fem import assembly, budget, contact, kernels, loads, mesh, model, outputs, press, rigid, solver, state
from softgrasp.fem import records, study
from softgrasp.fem import case as case_mod
from softgrasp.fem.case import Case
from softgrasp.fem.study import run
from softgrasp.finger import geometry, profile
from softgrasp.finger.mullins import OgdenRoxburgh

GENERATED = paper.generated_dir()
"""The cache folder (``data/generated/`` of the repository)."""

LIBRARIES = ("softgrasp", "numpy", "scipy", "scikit-fem", "triangle")
"""The libraries whose versions key the cache."""

SOURCES = (kernels, mesh, model, assembly, state, solver, study, case_mod, budget, loads, contact, outputs, rigid, press,
           geometry, profile)
"""The modules whose code keys the cache (the ones a result depends on)."""


def cache_inputs(case: Case) -> dict:
    """Everything the result of ``case`` depends on (see the module docstring).

    Parameters
    ----------
    case : Case

    Returns
    -------
    dict
    """
    doc = {"inputs": case.inputs(), "versions": fingerprint.versions(LIBRARIES), "source": fingerprint.source_digest(SOURCES)}
    if case.mullins_preconditioning > 0:
        doc["mullins"] = asdict(OgdenRoxburgh())
    return doc


def cache_key(case: Case) -> str:
    """SHA-256 of every input of ``case`` (:func:`cache_inputs`).

    Parameters
    ----------
    case : Case

    Returns
    -------
    str
    """
    return store.key(cache_inputs(case))


def cache_path(case: Case, cache_dir=None) -> Path:
    """The cache record of ``case``: ``<cache_dir>/fem-<channel>-<key>.json`` (its arrays beside, ``.npz``).

    Parameters
    ----------
    case : Case
    cache_dir : str or pathlib.Path, optional
        Default :data:`GENERATED`.

    Returns
    -------
    pathlib.Path
    """
    return store.record_path(cache_dir or GENERATED, f"fem-{case.channel}", cache_inputs(case))


def load(case: Case, cache_dir=GENERATED) -> dict | None:
    """The cached result of ``case``, or ``None`` (missing, or a record that does not verify).

    Parameters
    ----------
    case : Case
    cache_dir : str or pathlib.Path

    Returns
    -------
    dict or None
    """
    hit = store.read_record(cache_path(case, cache_dir), cache_inputs(case), arrays=True)
    if hit is None:
        return None
    doc, z = hit
    doc["fields"] = records.fields_of(z)
    doc["mesh"]["triangles"], doc["mesh"]["reference"] = z["triangles"], z["reference"]
    return doc


def save(case: Case, result: dict, cache_dir=GENERATED) -> None:
    """Write ``result`` for ``case`` to the cache (atomically, with its hashes).

    Parameters
    ----------
    case : Case
    result : dict
        :func:`softgrasp.fem.study.run`'s result.
    cache_dir : str or pathlib.Path
    """
    mesh = {k: v for k, v in result["mesh"].items() if k not in ("triangles", "reference")}
    arrays = {"triangles": result["mesh"]["triangles"].astype(np.int32), "reference": result["mesh"]["reference"],
              **records.field_arrays(result["fields"])}
    payload = {"rows": result["rows"], "steps": result["steps"], "mesh": mesh, "limit_pa": result.get("limit_pa"),
               "grasp_limit_n": result.get("grasp_limit_n"), "stopped": result.get("stopped", ""),
               "grasp_force_reached_n": result.get("grasp_force_reached_n")}
    if "grasp_path" in result:
        payload["grasp_path"] = result["grasp_path"]
    store.write_record(cache_path(case, cache_dir), cache_inputs(case), payload, arrays)


def run_cached(case: Case, cache_dir=GENERATED, progress: bool = False, use_cache: bool = True) -> dict:
    """:func:`softgrasp.fem.study.run` through the cache (``use_cache=False`` recomputes and overwrites).

    Parameters
    ----------
    case : Case
    cache_dir : str or pathlib.Path or None
        ``None``: no cache.
    progress : bool or object
        A progress bar over the load steps, or an object with ``update(kPa)``
        (:class:`softgrasp.parallel.StepReport`).
    use_cache : bool

    Returns
    -------
    dict
        The result, with ``cached`` telling whether it came from the cache.
    """
    if use_cache and cache_dir is not None:
        hit = load(case, cache_dir)
        if hit is not None:
            hit["cached"] = True
            return hit
    result = run(case, progress=progress)
    if cache_dir is not None:
        save(case, result, cache_dir)
    result["cached"] = False
    return result


def _job(case: Case, cache_dir, use_cache: bool, report=False) -> dict:
    return run_cached(case, cache_dir, report, use_cache)


def ramp_kpa(case: Case) -> float:
    """The load ramp of ``case`` in kPa (its share of a step-progress bar).

    Parameters
    ----------
    case : Case

    Returns
    -------
    float
    """
    return (case.mullins_preconditioning + case.pressures[-1]) / 1e3


def sweep(cases, workers: int | None = None, cache_dir=GENERATED, use_cache: bool = True,
          progress: bool = True, pool=None, step_progress: bool = False) -> list[dict]:
    """Run ``cases`` concurrently; results in the order of ``cases``.

    Parameters
    ----------
    cases : iterable of Case
    workers : int, optional
        Processes (``validate.RANGES["workers"]``; 0: in this process; default one per core,
        at most one per case).
    cache_dir : str or pathlib.Path or None
    use_cache : bool
    progress : bool
        Progress over the finished cases (a bar on a terminal, a line now and then in a log).
    pool : concurrent.futures.Executor, optional
        An executor to use instead (:func:`softgrasp.parallel.executor`).
    step_progress : bool
        Progress over the load steps (kPa) of every case as they converge instead.

    Returns
    -------
    list of dict
    """
    cases = list(cases)
    jobs = [(c, cache_dir, use_cache) for c in cases]
    how = dict(progress=progress, desc="finite-element runs", unit="kPa" if step_progress else "run",
               weights=[ramp_kpa(c) for c in cases] if step_progress else None, steps=step_progress)
    if pool is not None:
        return parallel.map_ordered(pool, _job, jobs, **how)
    with parallel.executor(workers, jobs=len(jobs)) as ex:
        return parallel.map_ordered(ex, _job, jobs, **how)


__all__ = ["GENERATED", "LIBRARIES", "SOURCES", "cache_inputs", "cache_key", "cache_path", "load", "save", "run_cached",
           "ramp_kpa", "sweep"]
