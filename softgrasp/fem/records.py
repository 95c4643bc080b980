"""The arrays of a finite-element record: the deformed fields of every load step, packed for ``.npz``.

Both caches (the 2D section's, :mod:`softgrasp.fem.sweep`, and the 3D check's,
:mod:`softgrasp.fem.solid_cache`) store a run's fields the same way beside the JSON record
(:func:`softgrasp.store.write_record`): ``n_fields`` and, per field ``i``, ``pressure_i`` (Pa),
``points_i`` (deformed node positions, m) and ``von_mises_i`` (Pa, float32).
"""

from __future__ import annotations

import numpy as np


def field_arrays(fields, points_dtype=None) -> dict:
    """The arrays of ``fields`` (each ``{"pressure", "points", "von_mises"}``) for a record's ``.npz``.

    Parameters
    ----------
    fields : list of dict
        The run's fields, one per load step kept.
    points_dtype : numpy dtype, optional
        Type the node positions are stored in (``None``: as they are; the 3D check stores float32).

    Returns
    -------
    dict
        ``n_fields``, ``pressure_i``, ``points_i``, ``von_mises_i`` (float32).
    """
    out = {"n_fields": len(fields)}
    for i, f in enumerate(fields):
        out[f"pressure_{i}"] = f["pressure"]
        out[f"points_{i}"] = f["points"] if points_dtype is None else np.asarray(f["points"], dtype=points_dtype)
        out[f"von_mises_{i}"] = np.asarray(f["von_mises"]).astype(np.float32)
    return out


def fields_of(z) -> list[dict]:
    """The fields stored by :func:`field_arrays`, read back (positions and stresses as float64).

    Parameters
    ----------
    z : mapping
        The record's arrays (an open ``.npz``).

    Returns
    -------
    list of dict
        ``{"pressure": Pa, "points": m, "von_mises": Pa}`` per field.
    """
    return [{"pressure": float(z[f"pressure_{i}"]), "points": z[f"points_{i}"].astype(float),
             "von_mises": z[f"von_mises_{i}"].astype(float)} for i in range(int(z["n_fields"]))]


__all__ = ["field_arrays", "fields_of"]
