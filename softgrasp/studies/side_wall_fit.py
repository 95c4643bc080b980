"""The side-walls section's one fitted value: the smeared side walls' effective stiffness, fitted to the 3D finger.

The side-walls section (:mod:`softgrasp.fem.model`) smears each chamber's two side walls over
the cavity as plane-stress sheets, so they tie the slot walls to roof and floor over the whole
width of the finger. In the solid finger (:mod:`softgrasp.fem.solid_study`) they hold the slot
walls only at their two edges: between them a slot wall is a plate, about 14 mm wide and
clamped to the roof, floor and side walls, that bulges at mid-width. With its full walls the
section bends about a tenth as far as the solid; with none (plane strain) about 1.5 times as
far. One factor on the sheets' energy (``side_wall_stiffness``; the pressure still acts on the
cavity's true width) stands for the plate between the two; it is *fitted*, not derived.

:func:`fit` finds it on the one-unit step finger of the 3D check (at
:data:`softgrasp.studies.channels.CHECK_PRESSURES`): the factor at which the mean of the
logarithms of the ratios of the section's tip rotation to the solid's is zero (a root of a
monotone function, by Brent's method on the factor's logarithm). It writes a record
(``fem-side-wall-fit-<key>.json`` in ``data/generated/``, keyed by the solid run and every
input of the section's runs but the factor); :func:`side_wall_fit` reads it. The two- and
three-unit fingers are not used: they are the check (:func:`softgrasp.studies.solid_check.solid_table`),
which could disagree. :data:`softgrasp.fem.fits.SIDE_WALL_STIFFNESS` is the fitted value to
three significant digits.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from softgrasp import store
from softgrasp.fem import solid_cache, sweep
from softgrasp.fem.case import Case
from softgrasp.fem.study import run
from softgrasp.studies.channels import CHECK_PRESSURES
from softgrasp.studies.solid_check import FIT_UNITS, solid_cases

BRACKET = (1e-3, 1.0)
"""The factor's search interval: from nearly plane strain to the full side walls."""

XTOL = 1e-3
"""Brent's tolerance on the factor's natural logarithm (0.1 % of the factor)."""

PREFIX = "fem-side-wall-fit"


def section_case(stiffness: float, units: int = FIT_UNITS) -> Case:
    """The side-walls step finger of ``units`` units at the check's pressures, with side-wall stiffness ``stiffness``.

    Parameters
    ----------
    stiffness : float
        The smeared side walls' share of their plane-stress stiffness, in ``[0, 1]``.
    units : int
        Chamber units.

    Returns
    -------
    Case
    """
    return Case(pressures=CHECK_PRESSURES, units=units, section="side-walls", side_wall_stiffness=float(stiffness))


def fit_inputs(units: int = FIT_UNITS) -> dict:
    """What the fit depends on: the solid run's cache key, the section's inputs (its factor left out), the method.

    Parameters
    ----------
    units : int
        Chamber units of the fitted finger.

    Returns
    -------
    dict
    """
    doc = sweep.cache_inputs(section_case(1.0, units))
    doc["inputs"]["case"] = {k: v for k, v in doc["inputs"]["case"].items() if k != "side_wall_stiffness"}
    return {"solid": solid_cache.cache_key(solid_cases((units,))[0]), "section": doc,
            "bracket": list(BRACKET), "xtol": XTOL, "objective": "mean log ratio of the tip rotation"}


def _pairs(rows, solid_rows):
    ref = {r["pressure_kpa"]: r for r in solid_rows if r["reached"]}
    return [(r, ref[r["pressure_kpa"]]) for r in rows if r["reached"] and r["pressure_kpa"] in ref]


def fit(cache_dir=solid_cache.GENERATED, units: int = FIT_UNITS, progress: bool = False) -> dict:
    """Fit the side walls' effective stiffness to the cached solid finger of ``units`` units, and record it.

    Parameters
    ----------
    cache_dir : str or pathlib.Path
        Where the solid run is and the record goes.
    units : int
        Chamber units of the fitted finger.
    progress : bool
        Print each evaluated factor.

    Returns
    -------
    dict
        The record's payload (see :func:`side_wall_fit`).

    Raises
    ------
    ValueError
        If the solid run is not cached, or the objective does not change sign over :data:`BRACKET`.
    """
    solid = solid_cache.load(solid_cases((units,))[0], cache_dir, fields=False)
    if solid is None:
        raise ValueError(f"units: no cached 3D run of {units} unit(s) to fit on (run softgrasp.studies.solid_check.run_check)")
    evaluated, paired = [], {}  # every run once: Brent's method asks for the bracket's ends again, and its root

    def pairs_at(log_k):
        if log_k not in paired:
            paired[log_k] = _pairs(run(section_case(math.exp(log_k), units))["rows"], solid["rows"])
        return paired[log_k]

    def objective(log_k):
        fresh = log_k not in paired
        value = float(np.mean([math.log(a["bending_angle_deg"] / b["bending_angle_deg"]) for a, b in pairs_at(log_k)]))
        if fresh:
            evaluated.append({"stiffness": math.exp(log_k), "mean_log_ratio": value, "pressures": len(paired[log_k])})
            if progress:
                print(f"side-wall stiffness {math.exp(log_k):.5g}: mean log ratio {value:+.4f}", flush=True)
        return value

    lo, hi = (math.log(v) for v in BRACKET)
    if objective(lo) * objective(hi) > 0:
        raise ValueError("side_wall_stiffness: the section does not cross the solid finger's bend over "
                         f"[{BRACKET[0]:g}, {BRACKET[1]:g}]")
    log_k = brentq(objective, lo, hi, xtol=XTOL)
    k, pairs = math.exp(log_k), pairs_at(log_k)
    rows = [{"pressure_kpa": a["pressure_kpa"], "bending_angle_deg": a["bending_angle_deg"],
             "solid_deg": b["bending_angle_deg"], "difference": a["bending_angle_deg"] / b["bending_angle_deg"] - 1,
             "difference_chord": a["bending_angle_chord_deg"] / b["bending_angle_chord_deg"] - 1,
             "stress_ratio": a["stress_mpa"] / b["stress_mpa"]} for a, b in pairs]
    payload = {"units": units, "stiffness": k, "rows": rows, "evaluated": evaluated,
               "largest": max((r["difference"] for r in rows), key=abs)}
    inputs = fit_inputs(units)
    store.write_record(store.record_path(cache_dir, PREFIX, inputs), inputs, payload)
    return payload


def side_wall_fit(cache_dir=solid_cache.GENERATED, units: int = FIT_UNITS) -> dict:
    """The recorded fit, or ``{}`` when it is missing, with a ``sentence``.

    Parameters
    ----------
    cache_dir : str or pathlib.Path
        Where the record is.
    units : int
        Chamber units of the fitted finger.

    Returns
    -------
    dict
        ``units``, ``stiffness`` (the fitted factor), ``rows`` (``pressure_kpa``,
        ``bending_angle_deg``, ``solid_deg``, ``difference``, ``difference_chord``, ``stress_ratio``
        at the fitted factor), ``evaluated`` (Brent's steps), ``largest`` (the largest relative
        difference of the tip rotation over the fitted finger's pressures), ``sentence``.
    """
    inputs = fit_inputs(units)
    rec = store.read_record(store.record_path(cache_dir, PREFIX, inputs), inputs)
    if not rec:
        return {"sentence": "The side walls' stiffness has not been fitted on this build "
                            "(softgrasp.studies.side_wall_fit.fit)."}
    rec = dict(rec)
    lo, hi = min(r["difference"] for r in rec["rows"]), max(r["difference"] for r in rec["rows"])
    rec["sentence"] = (f"Fitted on the {units}-unit step finger: the smeared side walls carry "
                       f"{rec['stiffness']:.3g} of their plane-stress stiffness (a fit, not derived), "
                       f"and the section's tip rotation then lies {lo:+.0%} to {hi:+.0%} from the solid's at "
                       f"{rec['rows'][0]['pressure_kpa']:g}-{rec['rows'][-1]['pressure_kpa']:g} kPa.")
    return rec


__all__ = ["BRACKET", "XTOL", "PREFIX", "section_case", "fit_inputs", "fit", "side_wall_fit"]
