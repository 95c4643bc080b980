"""The 3D check's results kept in ``data/generated/``: cache records keyed by every input, as the 2D sweep's.

:func:`run_cached` returns :func:`softgrasp.fem.solid_study.run`'s result for a
:class:`~softgrasp.fem.solid_study.SolidCase`, computing it only when no verified record
holds it. A record (:func:`softgrasp.store.write_record`) is
``fem3d-<channel>-u<N>-<key>.json`` (the rows, the load steps, the mesh's sizes, the
timings, and every input) with ``.npz`` beside it (the reference mesh, and per pressure
the deformed vertices and the element-mean von Mises stress). The key is a SHA-256 of
:func:`cache_inputs`: the case's resolved inputs, the versions of softgrasp, numpy,
NGSolve, netgen, gmsh and MKL, and the code of the modules that compute the result
(:data:`SOLID_SOURCES`, as syntax trees: :func:`softgrasp.fingerprint.source_digest`), so a changed
input never returns a stale result; a record that does not verify on read (truncated,
edited) is recomputed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from softgrasp import fingerprint, store
from softgrasp.fem import records, solid, solid_contact, solid_mesh, solid_probe, solid_solver, solid_study, solver
from softgrasp.fem.solid_study import SolidCase, run
from softgrasp.fem.sweep import GENERATED
from softgrasp.finger import geometry, profile


SOLID_LIBRARIES = ("softgrasp", "numpy", "ngsolve", "netgen-mesher", "gmsh", "mkl")
"""The libraries whose versions key the cache."""

SOLID_SOURCES = (solid, solid_contact, solid_mesh, solid_probe, solid_solver, solid_study, solver, geometry, profile)
"""The modules whose code keys the cache."""


def cache_inputs(case: SolidCase) -> dict:
    """Everything the result of ``case`` depends on (see the module docstring).

    Parameters
    ----------
    case : SolidCase

    Returns
    -------
    dict
    """
    return {"inputs": case.inputs(), "versions": fingerprint.versions(SOLID_LIBRARIES), "source": fingerprint.source_digest(SOLID_SOURCES)}


def cache_key(case: SolidCase) -> str:
    """SHA-256 of :func:`cache_inputs` of ``case``.

    Parameters
    ----------
    case : SolidCase
        The 3D run.

    Returns
    -------
    str
        Hex digest.
    """
    return store.key(cache_inputs(case))


def cache_path(case: SolidCase, cache_dir=None) -> Path:
    """The record of ``case``: ``<cache_dir>/fem3d-<channel>-u<N>-<key>.json`` (its arrays beside, ``.npz``).

    Parameters
    ----------
    case : SolidCase
    cache_dir : str or pathlib.Path, optional
        Default :data:`GENERATED`.

    Returns
    -------
    pathlib.Path
    """
    return store.record_path(cache_dir or GENERATED, f"fem3d-{case.channel}-u{case.units}", cache_inputs(case))


def load(case: SolidCase, cache_dir=GENERATED, fields: bool = True) -> dict | None:
    """The cached result of ``case``, or None (missing, or a record that does not verify).

    Parameters
    ----------
    case : SolidCase
    cache_dir : str or pathlib.Path
    fields : bool
        Also read the mesh and the deformed fields (the ``.npz``).

    Returns
    -------
    dict or None
    """
    hit = store.read_record(cache_path(case, cache_dir), cache_inputs(case), arrays=fields)
    if hit is None or not fields:
        return hit
    doc, z = hit
    doc["mesh"]["tets"], doc["mesh"]["reference"] = z["tets"], z["reference"]
    doc["fields"] = records.fields_of(z)
    return doc


def save(case: SolidCase, result: dict, cache_dir=GENERATED) -> Path:
    """Write ``result`` for ``case`` as a record (atomically, with its hashes); the JSON file's path.

    Parameters
    ----------
    case : SolidCase
    result : dict
        :func:`softgrasp.fem.solid_study.run`'s result (with its fields).
    cache_dir : str or pathlib.Path

    Returns
    -------
    pathlib.Path
    """
    arrays = {"tets": np.asarray(result["mesh"]["tets"], dtype=np.int32),
              "reference": np.asarray(result["mesh"]["reference"]), **records.field_arrays(result["fields"], np.float32)}
    mesh = {k: v for k, v in result["mesh"].items() if k not in ("tets", "reference")}
    payload = {"rows": result["rows"], "steps": result["steps"], "mesh": mesh, "limit_pa": result.get("limit_pa"),
               "timing": result.get("timing")}
    path = cache_path(case, cache_dir)
    store.write_record(path, cache_inputs(case), payload, arrays)
    return path


def run_cached(case: SolidCase, cache_dir=GENERATED, progress: bool = False, use_cache: bool = True,
               threads: int | None = None) -> dict:
    """:func:`softgrasp.fem.solid_study.run` through the cache (``use_cache=False`` recomputes and overwrites).

    Parameters
    ----------
    case : SolidCase
    cache_dir : str or pathlib.Path or None
        ``None``: no cache.
    progress : bool
        A bar over the load steps (kPa) on a terminal.
    use_cache : bool
    threads : int, optional
        NGSolve's and PARDISO's threads.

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
    result = run(case, progress=progress, threads=threads)
    if cache_dir is not None:
        save(case, result, cache_dir)
    result["cached"] = False
    return result


__all__ = ["SOLID_LIBRARIES", "SOLID_SOURCES", "cache_inputs", "cache_key", "cache_path",
           "load", "save", "run_cached"]
