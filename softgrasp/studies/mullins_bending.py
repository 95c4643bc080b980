"""The bending-angle chapter (Figs. 5 and 12c): the analytical finger with and without Mullins softening.

The computations and claims of the chapter ``fig12_bending_angle``: the original and the
Mullins-softened finger (:func:`fingers`), their bending angles at the paper's pressures
(:func:`angle_rows`), the top fibre's stress along a ventilation history (:func:`fibre_history`),
the largest stress at Fig. 5's 30 kPa (:func:`stress_at`), the three channels through the same
model (:func:`channel_ranking`) and the six claims (:func:`claims`). Pressures in Pa, stresses
in Pa unless a key says ``_mpa``, angles in rad unless a key says ``_deg``.
"""

from __future__ import annotations

import numpy as np

from softgrasp import paper, validate, verdict
from softgrasp.finger import aging
from softgrasp.finger.geometry import CHANNELS
from softgrasp.finger.model import finger_model
from softgrasp.studies import report


def fingers(material: str, preconditioning: float, r: float, m: float, beta: float) -> dict:
    """The original finger (step channel) and the same finger softened by cycles to ``preconditioning``.

    Parameters
    ----------
    material : str
        Top-layer preset (``"paper"``, ``"ecoflex-00-30"``).
    preconditioning : float
        The highest pressure the softened finger has seen (Pa).
    r, m, beta : float
        Ogden-Roxburgh parameters: ``r`` (-), ``m`` (J/m^3), ``beta`` (-) (assumptions).

    Returns
    -------
    dict
        ``original``, ``mullins`` (:class:`softgrasp.finger.model.FingerModel`), ``damage``
        (:class:`softgrasp.finger.aging.OgdenRoxburgh`) and ``paper_stress`` (Fig. 5's maxima
        ``without`` and ``with`` the Mullins effect, MPa).
    """
    damage = aging.OgdenRoxburgh(r=r, m=m, beta=beta)
    original = finger_model(material, "step")
    return dict(original=original, mullins=aging.mullins_softened(original, preconditioning, damage),
                damage=damage, preconditioning=float(preconditioning),
                paper_stress={"without": paper.value("experiments.csv", "max_stress_without_mullins"),
                              "with": paper.value("experiments.csv", "max_stress_with_mullins")})


def curve_points(quick: bool, n_pressure: int) -> int:
    """Pressures per curve: 21 when ``quick``, else ``n_pressure`` (at least 3).

    Parameters
    ----------
    quick : bool
        Reduced settings.
    n_pressure : int
        Pressures per curve of a full run.

    Returns
    -------
    int
    """
    return 21 if quick else int(validate.integer("n_pressure", n_pressure, 3))


def angle_rows(f: dict, pressures, p_mullins: float) -> list[list]:
    """Bending angles (deg) without and with the Mullins effect at ``pressures`` and at ``p_mullins`` (Pa).

    Parameters
    ----------
    f : dict
        :func:`fingers`.
    pressures : array_like
        Pressures (Pa).
    p_mullins : float
        Fig. 5's pressure (Pa), the last row.

    Returns
    -------
    list of list
        ``[pressure (kPa), without (deg), with (deg), difference (deg), ratio]`` per pressure.
    """
    o, m = f["original"], f["mullins"]
    P = np.asarray(pressures, dtype=float)
    th0, th1 = o.bending_angle(P), m.bending_angle(P)
    rows = [[p / 1e3, np.degrees(a), np.degrees(b), np.degrees(b - a), b / a] for p, a, b in zip(P, th0, th1)]
    a, b = o.bending_angle(p_mullins), m.bending_angle(p_mullins)
    rows.append([f"{p_mullins / 1e3:g} (Fig. 5)", float(np.degrees(a)), float(np.degrees(b)),
                 float(np.degrees(b - a)), float(b / a)])
    return rows


def fibre_history(f: dict, p_mullins: float, quick: bool) -> dict:
    """The top fibre's nominal stress along first loading, unloading, reloading and loading beyond.

    The history runs to the top fibre's stretch at the preconditioning pressure and then 40 %
    further (Ogden-Roxburgh, uniaxial).

    Parameters
    ----------
    f : dict
        :func:`fingers`.
    p_mullins : float
        Fig. 5's pressure (Pa): its top-fibre stretch is marked.
    quick : bool
        Fewer points.

    Returns
    -------
    dict
        ``stretch``, ``stress`` (Pa), ``segments`` (indices where each branch starts, and the
        end), ``stretch_pre`` and ``stretch_mullins`` (-).
    """
    o = f["original"]
    lam_pre, lam_m = float(o.top_stretch(f["preconditioning"])), float(o.top_stretch(p_mullins))
    k = 15 if quick else 80
    up = np.linspace(1.0, lam_pre, k)
    beyond = np.linspace(lam_pre, 1.0 + 1.4 * (lam_pre - 1.0), k // 2)
    history = np.concatenate([up, up[::-1][1:], up[1:], beyond[1:]])
    stress = f["damage"].path(f["mullins"].material.base, history, "uniaxial")
    return dict(stretch=history, stress=stress, segments=[0, k, 2 * k - 1, 3 * k - 2, history.size],
                stretch_pre=lam_pre, stretch_mullins=lam_m)


def stress_at(f: dict, p_mullins: float) -> dict:
    """The largest (roof-fibre) stress of both fingers at ``p_mullins``, Cauchy and nominal (MPa).

    Parameters
    ----------
    f : dict
        :func:`fingers`.
    p_mullins : float
        Pressure (Pa).

    Returns
    -------
    dict
        ``cauchy`` and ``nominal``: ``{"without": MPa, "with": MPa}``; ``paper`` (Fig. 5's).
    """
    o, m = f["original"], f["mullins"]
    return dict(cauchy={"without": float(o.top_stress(p_mullins)) / 1e6, "with": float(m.top_stress(p_mullins)) / 1e6},
                nominal={"without": float(o.top_stress(p_mullins, "nominal")) / 1e6,
                         "with": float(m.top_stress(p_mullins, "nominal")) / 1e6},
                paper=f["paper_stress"])


def stress_rows(s: dict) -> list[list]:
    """:func:`stress_at` as table rows: paper, ours (Cauchy, nominal) and ours over the paper.

    Parameters
    ----------
    s : dict
        :func:`stress_at`.

    Returns
    -------
    list of list
    """
    ours, nom, pap = s["cauchy"], s["nominal"], s["paper"]
    rows = [[f"{case} Mullins", pap[case], ours[case], nom[case], ours[case] / pap[case]] for case in ("without", "with")]
    rows.append(["with / without", pap["with"] / pap["without"], ours["with"] / ours["without"],
                 nom["with"] / nom["without"], ""])
    return rows


def channel_models(material: str) -> dict:
    """The analytical finger of each channel of :data:`softgrasp.finger.geometry.CHANNELS`.

    Parameters
    ----------
    material : str
        Top-layer preset.

    Returns
    -------
    dict
        ``{channel: FingerModel}``.
    """
    return {ch: finger_model(material, ch) for ch in CHANNELS}


def channel_ranking(channels: dict, pressures) -> dict:
    """Which channel bends most and which is least stressed, at the last and at every pressure.

    Parameters
    ----------
    channels : dict
        :func:`channel_models`.
    pressures : array_like
        Pressures (Pa).

    Returns
    -------
    dict
        ``bend_deg`` and ``stress_mpa`` (``{channel: array}``), ``most_bending`` and
        ``least_stress`` (at the last pressure), ``step_bends_most`` and ``step_least_stress``
        (at every pressure), ``per_degree`` (mean stress per degree, MPa/deg) and ``p_compare`` (Pa).
    """
    P = np.asarray(pressures, dtype=float)
    p_cmp = P[-1]
    bend = {ch: float(m.bending_angle(p_cmp)) for ch, m in channels.items()}
    strs = {ch: float(m.top_stress(p_cmp)) for ch, m in channels.items()}
    bend_deg = {ch: np.degrees(m.bending_angle(P)) for ch, m in channels.items()}
    stress_mpa = {ch: m.top_stress(P) / 1e6 for ch, m in channels.items()}
    per_degree = {ch: float(np.mean(m.top_stress(P) / np.degrees(m.bending_angle(P))) / 1e6)
                  for ch, m in channels.items()}
    return dict(bend_deg=bend_deg, stress_mpa=stress_mpa, p_compare=p_cmp,
                most_bending=max(bend, key=bend.get), least_stress=min(strs, key=strs.get),
                step_bends_most=bool(all(bend_deg["step"][k] >= max(v[k] for v in bend_deg.values())
                                         for k in range(P.size))),
                step_least_stress=bool(all(stress_mpa["step"][k] <= min(v[k] for v in stress_mpa.values())
                                           for k in range(P.size))),
                per_degree=per_degree)


def ranking_sentences(rank: dict) -> str:
    """What :func:`channel_ranking` found, in lines of at most :data:`softgrasp.studies.report.LINE_WIDTH` characters.

    Parameters
    ----------
    rank : dict
        :func:`channel_ranking`.

    Returns
    -------
    str
    """
    per = ", ".join(f"{ch} {v:.4f}" for ch, v in rank["per_degree"].items())
    lines = [f"At {rank['p_compare'] / 1e3:g} kPa, analytically: the {rank['most_bending']} channel bends most "
             f"and the {rank['least_stress']} channel has the lowest roof-fibre stress. Fig. 3 (FE): the step "
             "channel does both.",
             "Roof-fibre stress per degree of bend at the paper's pressures (MPa/deg): " + per]
    return report.paragraphs(lines)


def _at(model, p) -> float:
    return float(np.degrees(model.bending_angle(p)))


def claims(f: dict, s: dict, rank: dict, pressures_kpa, mullins_kpa: float, p_max_kpa: float, n: int,
           stress_rel_tol: float, mullins_parameters: tuple) -> list[dict]:
    """The chapter's six claims.

    Parameters
    ----------
    f : dict
        :func:`fingers`.
    s : dict
        :func:`stress_at`.
    rank : dict
        :func:`channel_ranking`.
    pressures_kpa : list of float
        The paper's pressures (kPa, as the chapter states them).
    mullins_kpa : float
        Fig. 5's pressure (kPa).
    p_max_kpa : float
        Top of the curves (kPa).
    n : int
        Pressures per curve (the direction is checked at ``max(n, 41) - 1`` pressures).
    stress_rel_tol : float
        Relative tolerance of the stresses against Fig. 5 (-).
    mullins_parameters : tuple
        ``(r, m, beta)`` of the softening, for the notes.

    Returns
    -------
    list of dict
    """
    original, mullins, pap, ours = f["original"], f["mullins"], f["paper_stress"], s["cauchy"]
    P = np.array(pressures_kpa, dtype=float) * 1e3
    p_mullins, p_top = mullins_kpa * 1e3, p_max_kpa * 1e3
    Pg = np.linspace(0.0, p_top, max(n, 41))[1:]
    th_o, th_m = original.bending_angle(Pg), mullins.bending_angle(Pg)
    more = bool(np.all(th_m > th_o))
    monotone = bool(np.all(np.diff(th_o) > 0) and np.all(np.diff(th_m) > 0))
    pre_kpa, (r, m, beta) = f["preconditioning"] / 1e3, mullins_parameters
    p_kpa, top_kpa = mullins_kpa, p_max_kpa
    pressures_kpa = [v.item() if hasattr(v, "item") else v for v in pressures_kpa]  # plain numbers in the text

    def ranking(d):
        return ", ".join(f"{ch} {v[-1]:.4g}" for ch, v in d.items())

    reason = (f"{100 * stress_rel_tol:g} %, fixed before the computation: a beam-fibre stress "
              "and a finite-element peak may differ by tens of per cent even for a matched "
              "geometry, not by a factor")
    return [
        verdict.compare("mullins-stress-without", ours["without"], pap["without"], rel_tol=stress_rel_tol,
                        unit="MPa", reason=reason,
                        note="analytical roof-fibre Cauchy stress at 30 kPa, not the FE peak at chamber corners "
                             "of Fig. 5; softgrasp's assumed geometry (the paper gives none)"),
        verdict.compare("mullins-stress-with", ours["with"], pap["with"], rel_tol=stress_rel_tol, unit="MPa",
                        reason=reason,
                        note=f"as above, finger softened by cycles to {pre_kpa:g} kPa "
                             f"(assumed Ogden-Roxburgh r={r:g}, m={m:g} J/m^3, beta={beta:g}); the direction "
                             f"agrees: ours with/without = {ours['with'] / ours['without']:.3f}, paper "
                             f"{pap['with'] / pap['without']:.3f}"),
        verdict.judge("mullins-bends-more",
                      ours=f"{_at(mullins, p_mullins):.1f} vs {_at(original, p_mullins):.1f} deg at {p_kpa:g} kPa; "
                           f"{_at(mullins, P[-1]):.1f} vs {_at(original, P[-1]):.1f} deg at {P[-1] / 1e3:g} kPa",
                      agrees=more, basis="construction",
                      tolerance=f"direction, at all {Pg.size} pressures in (0, {top_kpa:g}] kPa",
                      assumption="Mullins softening lowers the silicone's stiffness, and in the analytical model "
                                 "a softer silicone bends further at every pressure; the amount rests on the "
                                 "assumed Ogden-Roxburgh parameters and preconditioning",
                      note="Fig. 12c's measurements are not published (the rig chapter simulates them)"),
        verdict.judge("bending-increases",
                      ours=f"monotone over (0, {top_kpa:g}] kPa: {_at(original, P[0]):.1f} deg at {P[0] / 1e3:g} "
                           f"kPa to {_at(original, P[-1]):.1f} deg at {P[-1] / 1e3:g} kPa (with Mullins "
                           f"{_at(mullins, P[0]):.1f} to {_at(mullins, P[-1]):.1f} deg)",
                      agrees=monotone, basis="construction",
                      tolerance=f"strictly increasing at all {Pg.size} pressures",
                      assumption="the analytical model's pressure moment grows with the pressure and its bending "
                                 "stiffness stays positive, so its bending angle increases with the pressure by "
                                 "construction",
                      note="the claim is about Fig. 12c's experiment, whose numbers are not published"),
        verdict.judge("analytic-step-least-stress",
                      ours=f"least roof-fibre stress: {rank['least_stress']} channel at "
                           f"{rank['p_compare'] / 1e3:g} kPa ({ranking(rank['stress_mpa'])} MPa)",
                      agrees=rank["step_least_stress"], basis="independent",
                      tolerance=f"the step channel's stress is the smallest of the three at every pressure of "
                                f"{pressures_kpa} kPa",
                      note="the analytical model's outermost-fibre stress follows the bend alone, so it ranks "
                           "the channels by their bend; the finite-element ranking (fem-step-least-stress) is "
                           "the finite-element chapter's"),
        verdict.judge("analytic-step-most-bending",
                      ours=f"most bending: {rank['most_bending']} channel at {rank['p_compare'] / 1e3:g} kPa "
                           f"({ranking(rank['bend_deg'])} deg)",
                      agrees=rank["step_bends_most"], basis="independent",
                      tolerance=f"the step channel's bend is the largest of the three at every pressure of "
                                f"{pressures_kpa} kPa",
                      note="same analytical model and default geometry for the three ceilings; the "
                           "finite-element ranking (fem-step-most-bending) is the finite-element chapter's"),
    ]


def extra(f: dict, s: dict, rank: dict, pressures) -> dict:
    """The chapter's extra results, as its results file records them.

    Parameters
    ----------
    f : dict
        :func:`fingers`.
    s : dict
        :func:`stress_at`.
    rank : dict
        :func:`channel_ranking`.
    pressures : array_like
        The paper's pressures (Pa).

    Returns
    -------
    dict
    """
    P = np.asarray(pressures, dtype=float)
    return dict(bending_angle_deg=dict(pressures_kpa=P / 1e3, without=np.degrees(f["original"].bending_angle(P)),
                                       with_mullins=np.degrees(f["mullins"].bending_angle(P))),
                stress_30kpa_mpa=dict(cauchy=s["cauchy"], nominal=s["nominal"], paper=s["paper"]),
                channels_analytical=dict(pressures_kpa=P / 1e3, bending_angle_deg=rank["bend_deg"],
                                         roof_stress_mpa=rank["stress_mpa"], most_bending=rank["most_bending"],
                                         least_stress=rank["least_stress"]))


__all__ = ["fingers", "curve_points", "angle_rows", "fibre_history", "stress_at", "stress_rows",
           "channel_models", "channel_ranking", "ranking_sentences", "claims", "extra"]
