"""The channel chapter's tables: ``(headers, rows)`` for :func:`softgrasp.viz.tables.table`, from its runs.

Each function reads :func:`softgrasp.studies.channel_report.digest`'s digest (or one group's
runs by channel) and returns the headers and the rows of one table; values in the chapter's
display units (stresses in MPa, pressures in kPa, angles in degrees, forces in N, lengths in mm).
"""

from __future__ import annotations

from softgrasp import paper
from softgrasp.studies import channels

SHOWN_DIGITS = 4
"""Significant digits of the numbers the tables show (the results file keeps all of them)."""


def _shown(rows):
    """``rows`` with every float at :data:`SHOWN_DIGITS` significant digits (ints, text and None as they are)."""
    return [[float(f"{v:.{SHOWN_DIGITS}g}") if isinstance(v, float) else v for v in row] for row in rows]


RUN_HEADERS = ("channel", "P (kPa)", "tip rotation (deg)", "chord angle (deg)", "tip x (mm)", "tip y (mm)",
               "raw peak (MPa)", "converged peak (MPa)", "smallest gap (mm)", "walls touch")


def run_table(by_channel: dict) -> tuple:
    """One row per channel and pressure of a group's results; a pressure not reached says where it stopped.

    Parameters
    ----------
    by_channel : dict
        A group's runs keyed by channel (:func:`softgrasp.studies.channels.by_channel`).

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    rows = []
    for c, res in by_channel.items():
        for r in res["rows"]:
            if r["reached"]:
                rows.append([c, r["pressure_kpa"], r["bending_angle_deg"], r["bending_angle_chord_deg"],
                             r["tip_x_mm"], r["tip_y_mm"], r["max_von_mises_mpa"], r["stress_mpa"],
                             r["min_gap_mm"], "yes" if r["contact"] else "no"])
            else:
                why = f"not reached: stopped at {res['limit_pa'] / 1e3:.4g} kPa ({res['stopped'] or 'Newton failed'})"
                rows.append([c, r["pressure_kpa"], why] + [""] * (len(RUN_HEADERS) - 3))
    return RUN_HEADERS, _shown(rows)


def ranking_table(d: dict) -> tuple:
    """At each pressure all channels reached: the converged peak and tip rotation per channel, and the ranks.

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s output.

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    heads = ["P (kPa)"] + [f"{c} stress (MPa)" for c in channels.CHANNELS] + \
            [f"{c} rotation (deg)" for c in channels.CHANNELS] + ["least stress", "most bending"]
    least, most = d["least_stress"], d["most_bending"]
    rows = [[p] + [d["stress_at"][p][c] for c in channels.CHANNELS] + [d["bend_at"][p][c] for c in channels.CHANNELS]
            + [least[p], most[p]] for p in d["common"]]
    return heads, _shown(rows)


def grasp_table(d: dict) -> tuple:
    """Per channel at 25 kPa: the largest force the sphere reached, the stress there, why it stopped, and the
    largest force the distributed load reached.

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s output.

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    g = d["grasp"]
    rows = [[c, g["reached_n"][c], g["stress_at_largest_mpa"].get(c), g["stopped"].get(c, "") or "",
             g["distributed_reached_n"].get(c)] for c in g["reached_n"]]
    return ("channel", "sphere: largest force (N)", "sphere: converged peak there (MPa)", "sphere: stopped",
            "distributed load: largest force (N)"), _shown(rows)


def mullins_table(d: dict) -> tuple:
    """The 30 kPa finger without and with the Mullins effect, beside Fig. 5's stresses.

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s output.

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    pv = (paper.value("experiments.csv", "max_stress_without_mullins"),
          paper.value("experiments.csv", "max_stress_with_mullins"))
    names = ("without Mullins", f"with Mullins (after {channels.MULLINS_PRECONDITIONING / 1e3:g} kPa)")
    rows = [[name, r["bending_angle_deg"], r["max_von_mises_mpa"], r["stress_mpa"], p]
            for name, r, p in zip(names, d["mullins"], pv)]
    return ("finger at 30 kPa", "tip rotation (deg)", "raw peak (MPa)", "converged peak (MPa)", "paper (MPa)"), _shown(rows)


def convergence_table(d: dict) -> tuple:
    """The convergence study's rows: fillet, element size, elements, bend, raw and converged peaks.

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s output.

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    rows = [[r["fillet_mm"], r["mesh_mm"], r["elements"]] +
            ([r["bending_angle_deg"], r["max_von_mises_mpa"], r["stress_mpa"]] if r["reached"] else
             ["not reached", "", ""]) for r in d["convergence"]]
    return ("fillet (mm)", "element (mm)", "elements", "tip rotation (deg)", "raw peak (MPa)",
            "converged peak (MPa)"), _shown(rows)


def check_table(d: dict) -> tuple:
    """The 2D rows of the 3D check: units, pressure, both sections' tip rotations, the side walls' stress.

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s output.

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    rows = []
    for n, p in sorted({(r["units"], r["pressure_kpa"]) for r in d["check"]}):
        row = {r["section"]: r for r in d["check"] if r["units"] == n and r["pressure_kpa"] == p}

        def cell(sec, key):
            r = row.get(sec)
            return r[key] if r and r["reached"] else "not reached"

        rows.append([n, p, cell("side-walls", "bending_angle_deg"), cell("plane-strain", "bending_angle_deg"),
                     cell("side-walls", "stress_mpa")])
    return ("units", "P (kPa)", "side walls (deg)", "plane strain (deg)", "side walls (MPa)"), _shown(rows)


def solid_table(d: dict) -> tuple:
    """The 3D check: per units and pressure, the tip rotation of the 3D finger and of both sections (their
    difference from 3D), and the stresses (3D: 1 % volume percentile; side walls: converged peak).

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s output.

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    by = {}
    for r in d["solid"]["rows"]:
        by.setdefault((r["units"], r["pressure_kpa"]), {})[r["section"]] = r
    rows = []
    for (n, p), sec in sorted(by.items()):
        s3, sw, ps = sec["3d"], sec["side-walls"], sec["plane-strain"]
        rows.append([n, p, s3["bending_angle_deg"], sw["bending_angle_deg"], f"{100 * sw['difference']:+.0f}%",
                     ps["bending_angle_deg"], f"{100 * ps['difference']:+.0f}%", s3["stress_mpa"], sw["stress_mpa"]])
    return ("units", "P (kPa)", "3D (deg)", "side walls (deg)", "vs 3D", "plane strain (deg)", "vs 3D",
            "3D stress (MPa)", "side-walls stress (MPa)"), _shown(rows)


def blocked_table(d: dict) -> tuple:
    """The blocked tip force of the finite-element and the analytical finger per pressure, and their ratio.

    Parameters
    ----------
    d : dict
        :func:`softgrasp.studies.channel_report.digest`'s output.

    Returns
    -------
    tuple
        ``(headers, rows)``.
    """
    b = d["blocked"]
    rows = [[r["pressure_kpa"], r["blocked_force_n"], b["analytical_n"][r["pressure_kpa"]],
             r["blocked_force_n"] / b["analytical_n"][r["pressure_kpa"]]] for r in b["rows"] if r["reached"]]
    return ("P (kPa)", "finite element (N)", "analytical (N)", "ratio"), _shown(rows)


__all__ = ["SHOWN_DIGITS", "RUN_HEADERS", "run_table", "ranking_table", "grasp_table", "mullins_table", "convergence_table", "check_table", "solid_table", "blocked_table"]
