"""What the channel chapter (Figs. 2-5) reads off its runs: the digest, the verdicts, the tables.

:func:`digest` turns the results of :func:`softgrasp.studies.channels.collect` into the
quantities the chapter states (rankings at the pressures every channel reached, slope
ratios, the grasp at 1 N, the Mullins pair, the convergence and locking studies, the
closed-cell trap, the 2D rows of the 3D check, the calibration of the analytical
finger, the blocked force and the capacity); :func:`entries` scores them
(:mod:`softgrasp.studies.channel_claims`); :func:`saved` is what the chapter's results
file keeps. The ``*_table`` functions return ``(headers, rows)`` for
:func:`softgrasp.viz.tables.table`. Units: stresses in MPa, pressures in kPa, angles in
degrees, forces in N, lengths in mm (the chapter's display units; the runs are SI inside).
"""

from __future__ import annotations

import math

from softgrasp import paper
from softgrasp.fem import compare, study
from softgrasp.fem.case import Case
from softgrasp.finger.geometry import SIZED
from softgrasp.studies import channel_claims as claims
from softgrasp.studies import channels
from softgrasp.studies import side_wall_fit, solid_check
from softgrasp.studies.report import wrap

TABLE2_ALPHA = math.radians(91.65)
"""Table 2's contact angle (rad), where the capacity is evaluated."""

PRESSURES_KPA = (25.0, 45.0, 65.0, 75.0, 80.0)
"""The paper's pressures of Fig. 3 (kPa)."""

GRASP_ASSUMPTION = ("the grasp load is the 54 mm sphere as a rigid, frictionless circle in the finger's mid-plane, "
                    "pressed onto the middle of the grasping face under displacement control after ventilating "
                    "to 25 kPa, until it carries 1 N or the finger gives way")
"""How the chapter's grasp case loads the finger (the paper's Fig. 4 gives an equivalent 1 N)."""


def _kpa(value_pa):
    return None if value_pa is None else value_pa / 1e3


def _least(table):
    return {p: min(v, key=v.get) for p, v in table.items()}


def _most(table):
    return {p: max(v, key=v.get) for p, v in table.items()}


def digest(runs: dict, quick: bool) -> dict:
    """The chapter's quantities from its runs (see the module docstring).

    Parameters
    ----------
    runs : dict
        :func:`softgrasp.studies.channels.collect`'s results by group.
    quick : bool
        Whether the runs are the quick ones (the convergence and locking cases differ).

    Returns
    -------
    dict
        Keys ``sw``/``ps`` (results by channel, side walls / plane strain), ``common``
        (kPa reached by all), ``stress_at``, ``raw_at``, ``bend_at``, ``chord_at``
        (``{kPa: {channel: value}}``), ``ratios`` (slope ratios), ``grasp`` (dict),
        ``mullins`` (two rows), ``convergence`` (rows), ``convergence_change`` (relative),
        ``locking``, ``open``, ``check``, ``calibration``, ``blocked``, ``capacity``.
    """
    ch = runs["channels"]
    d = {"sw": channels.by_channel(ch), "ps": channels.by_channel(runs["plane_strain"]),
         "common": channels.common_pressures(ch)}
    for name, key in (("stress_at", "stress_mpa"), ("raw_at", "max_von_mises_mpa"),
                      ("bend_at", "bending_angle_deg"), ("chord_at", "bending_angle_chord_deg")):
        d[name] = channels.at_common(ch, key)
    d["ratios"] = {c: channels.slope_ratio(r) for c, r in d["sw"].items()}
    d["least_stress"], d["most_bending"] = _least(d["stress_at"]), _most(d["bend_at"])
    d["ps_common"] = channels.common_pressures(runs["plane_strain"])
    d["ps_least_stress"] = _least(channels.at_common(runs["plane_strain"], "stress_mpa"))
    sphere = d["sphere"] = channels.by_channel(runs["grasp_sphere"])
    force = channels.GRASP_FORCE
    full = {c: r for c, r in sphere.items() if r["rows"][0]["reached"]
            and (r["rows"][0].get("grasp_force_n") or 0.0) >= force * (1 - 1e-3)}
    distributed = channels.by_channel(runs["grasp"])
    d["grasp"] = {"force_n": force, "load": "sphere",
                  "reached_n": channels.sphere_forces(runs["grasp_sphere"]).get(25.0, {}),
                  "stress_mpa": {c: r["rows"][0]["stress_mpa"] for c, r in full.items()},
                  "stress_at_largest_mpa": {c: r["rows"][0]["stress_mpa"] for c, r in sphere.items()
                                            if r["rows"][0]["reached"]},
                  "stopped": {c: r["stopped"] for c, r in sphere.items() if c not in full},
                  "rows": [r["rows"][0] for r in runs["grasp_sphere"]],
                  "distributed_reached_n": {c: (r["grasp_force_reached_n"] or 0.0) for c, r in distributed.items()},
                  "distributed_rows": [r["rows"][0] for r in runs["grasp"]]}
    virgin, soft = runs["mullins"]
    d["mullins"] = [virgin["rows"][0], soft["rows"][0]]
    cases = channels.study_cases(quick)
    d["locking"] = [(c.bulk_ratio, r["rows"][0]["bending_angle_deg"]) for c, r in zip(cases["locking"], runs["locking"])]
    d["convergence"] = [dict(fillet_mm=c.fillet_radius * 1e3, mesh_mm=c.mesh_size * 1e3,
                             elements=r["mesh"]["n_elements"], **r["rows"][0])
                        for c, r in zip(cases["convergence"], runs["convergence"])]
    fillet = [r for r in d["convergence"] if r["fillet_mm"] > 0 and r["reached"]]
    d["convergence_change"] = (abs(fillet[-1]["stress_mpa"] / fillet[-2]["stress_mpa"] - 1)
                               if len(fillet) >= 2 else None)
    d["open"] = _open_channel(runs["open"], quick)
    d["check"] = channels.check_rows(runs["check_3d_2d"])
    d["solid"] = solid_check.solid_table()  # the 3D finger against both sections, from cached runs only
    d["fit"] = side_wall_fit.side_wall_fit()  # the side walls' stiffness, fitted on the 1-unit solid finger
    d["torsion"] = solid_check.torsion_cost()
    d["calibration"] = _calibration(d["sw"]["step"]["rows"])
    d["blocked"] = _blocked(runs["blocked"][0])
    d["capacity"] = _capacity(d["blocked"])
    return d


def _open_channel(results, quick: bool) -> dict:
    feed = channels.FEED_CHANNEL
    lin = {name: study.linear_response(Case(quick=quick, feed_channel=f, section="plane-strain"), 10.0)
           for name, f in (("open", feed), ("closed", 0.0))}
    return {"feed_channel_mm": feed * 1e3, "rows": [r["rows"][0] for r in results],
            "limits_kpa": [_kpa(r["limit_pa"]) for r in results],
            "linear_10pa_mm": {k: v * 1e3 for k, v in lin.items()}}


def _calibration(fe_rows) -> dict:
    cal = compare.calibrate(fe_rows, "step")
    analytical = compare.analytical_rows("step", [p * 1e3 for p in PRESSURES_KPA])
    ratio = {r["pressure_kpa"]: r["bending_angle_deg"] / a["bending_angle_deg"]
             for r, a in zip(fe_rows, analytical) if r["reached"]}
    return {"factor": cal["factor"], "rms_deg": cal["rms_deg"], "max_deg": cal["max_deg"],
            "points": len(cal["points"]), "section": "side-walls", "ratio_to_analytical": ratio}


def _blocked(result) -> dict:
    rows = result["rows"]
    ana = {r["pressure_kpa"]: r["blocked_force_n"]
           for r in compare.analytical_rows("step", [r["pressure_kpa"] * 1e3 for r in rows])}
    return {"rows": rows, "limit_kpa": _kpa(result["limit_pa"]), "stopped": result["stopped"], "analytical_n": ana}


def _capacity(blocked: dict) -> dict:
    fe = [r["blocked_force_n"] for r in blocked["rows"] if r["reached"]]
    return {"default_n": compare.contact_capacity(80e3, paper.RADIUS, TABLE2_ALPHA),
            "fe_blocked_n": max(fe) if fe else None, "sized": SIZED,
            "sized_n": {f"{p}_kpa": compare.contact_capacity(p * 1e3, paper.RADIUS, TABLE2_ALPHA, **SIZED)
                        for p in (25, 80)}}


def entries(d: dict, jump_factor: float, stress_rel_tol: float) -> list[dict]:
    """The chapter's scorecard entries from :func:`digest`.

    Parameters
    ----------
    d : dict
        :func:`digest`'s output.
    jump_factor : float
        Slope ratio (45-65 over 25-45 kPa) that counts as a sharp rise.
    stress_rel_tol : float
        Relative tolerance of the Mullins stresses against Fig. 5.

    Returns
    -------
    list of dict
    """
    note = ("contact states passed the check; plane strain, the soft bound, ranks least stress: "
            + str(d["ps_least_stress"]) + ". The 3D check: " + d["solid"]["sentence"])
    g = d["grasp"]
    m0, m1 = d["mullins"]
    return [
        claims.step_least_stress(d["stress_at"], note=note),
        claims.step_most_bending(d["bend_at"], note="The 3D check: " + d["solid"]["sentence"]),
        claims.ramp_stress_jump(d["ratios"], jump_factor),
        claims.grasp_step_least_stress(g["stress_mpa"], g["force_n"], g["reached_n"],
                                       GRASP_ASSUMPTION + "; " + claims.GEOMETRY),
        *claims.mullins(m0, m1, paper.value("experiments.csv", "max_stress_without_mullins"),
                        paper.value("experiments.csv", "max_stress_with_mullins"), stress_rel_tol),
    ]


def saved(runs: dict, d: dict) -> dict:
    """What the chapter's results file keeps besides its claims (display units, see the module docstring).

    Parameters
    ----------
    runs : dict
        The chapter's runs by group.
    d : dict
        :func:`digest`'s output.

    Returns
    -------
    dict
    """
    return dict(
        rows=[r for res in runs["channels"] for r in res["rows"]],
        plane_strain=[r for res in runs["plane_strain"] for r in res["rows"]],
        common_pressures_kpa=d["common"], slope_ratios=d["ratios"],
        grasp=d["grasp"]["rows"], grasp_force_n=d["grasp"]["force_n"], grasp_force_reached_n=d["grasp"]["reached_n"],
        grasp_load=d["grasp"]["load"], grasp_distributed=d["grasp"]["distributed_rows"],
        grasp_distributed_reached_n=d["grasp"]["distributed_reached_n"],
        mullins=d["mullins"], convergence=d["convergence"], convergence_change=d["convergence_change"],
        locking=d["locking"], open_channel=d["open"], check_3d_2d=d["check"], calibration=d["calibration"],
        solid_check={k: d["solid"][k] for k in ("rows", "largest", "largest_unfitted", "largest_plane_strain",
                                                "agreement", "agrees", "missing", "sentence")},
        side_wall_fit={k: d["fit"].get(k) for k in ("units", "stiffness", "rows", "largest", "sentence")},
        torsion=d["torsion"],
        blocked=d["blocked"], capacity=d["capacity"],
        limits_kpa={c: _kpa(r["limit_pa"]) for c, r in d["sw"].items()},
        limits_plane_strain_kpa={c: _kpa(r["limit_pa"]) for c, r in d["ps"].items()})


def sentences(d: dict) -> dict[str, str]:
    """The chapter's findings in words, from :func:`digest`: one sentence per key.

    Parameters
    ----------
    d : dict
        :func:`digest`'s output.

    Returns
    -------
    dict
        ``convergence``, ``locking``, ``open``, ``calibration``, ``capacity``, each wrapped to the
        book's output width (:data:`softgrasp.studies.report.LINE_WIDTH`).
    """
    change, cal, cap, op = d["convergence_change"], d["calibration"], d["capacity"], d["open"]
    opened = []
    for name, row, lim in zip(("open", "closed"), op["rows"], op["limits_kpa"]):
        opened.append(f"{name}: 2 kPa reached, bend {row['bending_angle_deg']:.1f} deg" if row["reached"]
                      else f"{name}: 2 kPa not reached (stopped at {lim:.3g} kPa)")
    lin = ", ".join(f"{k} {v:.4g} mm" for k, v in op["linear_10pa_mm"].items())
    ratio = ", ".join(f"{p:g} kPa {v:.2f}" for p, v in cal["ratio_to_analytical"].items())
    fe = "n/a" if cap["fe_blocked_n"] is None else f"{cap['fe_blocked_n']:.3f} N"
    return {k: wrap(v) for k, v in {
        "convergence": "The converged peak changes by " + ("n/a" if change is None else f"{100 * change:.2f} %")
                       + " between the two finest convergence levels.",
        "locking": "Tip rotation at 5 kPa (2 mm mesh) for K/mu = "
                   + ", ".join(f"{k:g}: {t:.4f} deg" for k, t in d["locking"]) + ".",
        "open": "; ".join(opened) + f". Largest displacement of the linearised section at 10 Pa: {lin}.",
        "calibration": f"Side-walls over analytical tip rotation (step): {ratio}. Calibrated: silicone stiffness "
                       f"x {cal['factor']:.4f}, RMS residual {cal['rms_deg']:.2f} deg, largest "
                       f"{cal['max_deg']:.2f} deg over {cal['points']} points.",
        "capacity": f"The analytical default finger presses {cap['default_n']:.3f} N on the 54 mm sphere at "
                    f"alpha = 91.65 deg at 80 kPa; the finite-element default finger's largest blocked force is "
                    f"{fe}; the sized geometry (softgrasp.finger.geometry.SIZED), analytical: "
                    f"{cap['sized_n']['25_kpa']:.2f} N at 25 kPa, {cap['sized_n']['80_kpa']:.2f} N at 80 kPa.",
    }.items()}


__all__ = ["TABLE2_ALPHA", "PRESSURES_KPA", "GRASP_ASSUMPTION", "digest",
           "entries", "saved", "sentences"]
