"""The fatigue chapter (Fig. 13 and the fatigue argument): damaged fingers and the life a lower pressure buys.

The computations of the chapter ``fig13_fatigue``: the original finger and fingers after a
fraction of their life at the cycling pressure (:func:`fingers`), the life extension a lower
pressure buys under the strain-energy life law (:func:`life_extension_table`,
:func:`extension_curves`), the stiffness loss after the same number of cycles
(:func:`same_cycles`) and the grasp force the optimal position saves against random positions
(:func:`force_saving`); the claims are :mod:`softgrasp.studies.fatigue_claims`'. Pressures in
Pa, energies in J/m^3, reductions and losses as fractions.
"""

from __future__ import annotations

import numpy as np

from softgrasp import paper, validate
from softgrasp.finger import aging
from softgrasp.finger.model import finger_model
from softgrasp.studies import eta_force, report, rules

ALTERNATIVE_ALPHA_DEG = (90.0, 180.0)
"""The second random-position distribution: every contact uniform over the lower hemisphere (deg)."""

BETA_SCATTER_DEG = 25.0
"""The third: Table 2's contacts with every azimuth moved by up to this (deg)."""


def pressures(pressures_kpa, p_max_kpa: float, reference_pressures_kpa, quick: bool, n_pressure: int) -> tuple:
    """The chapter's pressures in Pa, checked, and its pressures per curve (21 when ``quick``).

    Parameters
    ----------
    pressures_kpa : sequence of float
        The paper's pressures (kPa).
    p_max_kpa : float
        Top of the bending curves (kPa), positive.
    reference_pressures_kpa : sequence of float
        Pressures of the life-extension table (kPa).
    quick : bool
        Reduced settings.
    n_pressure : int
        Pressures per curve of a full run (at least 3).

    Returns
    -------
    tuple
        ``(P, p_top, P_ref, n)``: Pa, Pa, Pa and the count.
    """
    n = 21 if quick else int(validate.integer("n_pressure", n_pressure, 3))
    p_top = float(validate.positive("p_max_kpa", p_max_kpa)) * 1e3
    return (np.array(pressures_kpa, dtype=float) * 1e3, p_top,
            np.array(reference_pressures_kpa, dtype=float) * 1e3, n)


def reduction(value=None) -> tuple:
    """The pressure reduction used (a fraction), and a sentence naming it beside the paper's (Section 4.3).

    Parameters
    ----------
    value : float, optional
        A reduction in ``[0, 0.99]``; ``None``: the paper's 13.05 %.

    Returns
    -------
    tuple
        ``(used, sentence)``.
    """
    paper_pct = paper.value("experiments.csv", "pressure_reduction")
    used = paper_pct / 100 if value is None else float(validate.in_range("reduction", value, 0.0, 0.99))
    return used, f"The paper's reduction: {paper_pct:g} % (Section 4.3); used here: {100 * used:g} %"


def fingers(material: str, cycling_kpa: float, fractions, N0: float, W0: float, b: float, loss_at_failure: float,
            loss_exponent: float) -> dict:
    """The original finger (step channel), its life at the cycling pressure and the fingers after ``fractions`` of it.

    The life law is ``N_f = N0 (W / W0)^-b`` (:class:`softgrasp.finger.aging.FatigueLaw`), the
    stiffness loss ``D = D_f (n / N_f)^q`` (:class:`softgrasp.finger.aging.StiffnessLoss`).

    Parameters
    ----------
    material : str
        Top-layer preset.
    cycling_kpa : float
        Pressure of every fatigue cycle (kPa), positive.
    fractions : sequence of float
        Cycles of each damaged finger as fractions of the life at the cycling pressure.
    N0 : float
        Cycles to failure at ``W0``.
    W0 : float
        Reference energy density (J/m^3).
    b : float
        Fatigue exponent (-).
    loss_at_failure, loss_exponent : float
        ``D_f`` and ``q`` (-).

    Returns
    -------
    dict
        ``original``, ``life`` (cycles), ``damaged`` (``{fraction: FingerModel}``), ``law``, ``loss``.
    """
    cycling = float(validate.positive("cycling_kpa", cycling_kpa)) * 1e3
    law = aging.FatigueLaw(N0=N0, W0=W0, b=b)
    loss = aging.StiffnessLoss(loss_at_failure=loss_at_failure, exponent=loss_exponent)
    original = finger_model(material, "step")
    life = float(aging.fatigue_life(original, cycling, law))
    damaged = {f: aging.fatigue_damaged(original, f * life, cycling, law, loss) for f in fractions}
    return dict(original=original, life=life, damaged=damaged, law=law, loss=loss, cycling=cycling)


def curve_models(fm: dict) -> dict:
    """The original and the damaged fingers, labelled with their cycles and stiffness loss.

    Parameters
    ----------
    fm : dict
        :func:`fingers`.

    Returns
    -------
    dict
        ``{label: FingerModel}``.
    """
    models = {"original": fm["original"]}
    models.update({f"after n = {f:g} N_f (D = {m.material.D:.3f})": m for f, m in fm["damaged"].items()})
    return models


def damaged_rows(fm: dict, pressures) -> list[list]:
    """One row per finger: cycles, life fraction, stiffness loss, bending angles (deg) and the increase at the last.

    Parameters
    ----------
    fm : dict
        :func:`fingers`.
    pressures : array_like
        Pressures (Pa).

    Returns
    -------
    list of list
    """
    P, original = np.asarray(pressures, dtype=float), fm["original"]
    rows = [["original", 0, 0.0, 0.0, *np.degrees(original.bending_angle(P)), 0.0]]
    for f, m in fm["damaged"].items():
        th, th0 = m.bending_angle(P), original.bending_angle(P)
        rows.append(["damaged", f * fm["life"], f, m.material.D, *np.degrees(th), np.degrees(th[-1] - th0[-1])])
    return rows


def life_extension_table(original, reference, r: float, bs) -> dict:
    """The life extension from a ``r`` lower pressure at each reference pressure, for each exponent b.

    Parameters
    ----------
    original : FingerModel
        The finger.
    reference : array_like
        Pressures before the reduction (Pa).
    r : float
        The reduction (fraction).
    bs : array_like
        Fatigue exponents (-).

    Returns
    -------
    dict
        ``extension`` (shape ``(pressures, b)``, fractions), ``energy_ratio`` (``W((1-r)P) / W(P)``
        per pressure), ``reference`` (Pa), ``b``.
    """
    P_ref, bs = np.asarray(reference, dtype=float), np.asarray(bs, dtype=float)
    W_ratio = original.top_energy_density(P_ref * (1 - r)) / original.top_energy_density(P_ref)
    ext = np.array([aging.life_extension(original, p, reduction=r, b=bs) for p in P_ref])  # (pressures, b)
    return dict(extension=ext, energy_ratio=W_ratio, reference=P_ref, b=bs, r=r)


def extension_rows(t: dict) -> list[list]:
    """:func:`life_extension_table` as rows (%, one per b), with the linear finger's ``(1 - r)^(-2b)`` beside.

    Parameters
    ----------
    t : dict
        :func:`life_extension_table`.

    Returns
    -------
    list of list
    """
    r = t["r"]
    rows = [[f"b = {bv:g}", *(100 * t["extension"][:, j]), 100 * ((1 - r) ** (-2 * bv) - 1)]
            for j, bv in enumerate(t["b"])]
    rows.append(["energy ratio W((1-r)P) / W(P)", *t["energy_ratio"], (1 - r) ** 2])
    return rows


def extension_curves(original, reference: float, references, r: float, bs, b: float, quick: bool) -> dict:
    """The life extension against the reduction (for each b) and against b (for each reference pressure).

    Parameters
    ----------
    original : FingerModel
        The finger.
    reference : float
        The pressure before the reduction of the first curves (Pa).
    references : array_like
        Pressures of the second curves (Pa).
    r : float
        The reduction of the second curves (fraction).
    bs : array_like
        Exponents of the first curves (-).
    b : float
        The default exponent, marked (-).
    quick : bool
        Fewer points.

    Returns
    -------
    dict
        ``reductions``, ``by_b`` (``{b: extension per reduction}``), ``b_values``, ``by_pressure``
        (``{pressure (Pa): extension per b}``), and the inputs.
    """
    rs = np.linspace(0.0, 0.3, 16 if quick else 61)[1:]
    b_cont = np.linspace(0.5, 6.0, 12 if quick else 56)
    return dict(reductions=rs, by_b={float(bv): aging.life_extension(original, reference, reduction=rs, b=bv)
                                     for bv in bs},
                b_values=b_cont, by_pressure={float(p): aging.life_extension(original, p, reduction=r, b=b_cont)
                                              for p in references},
                reference=reference, r=r, b=b)


def same_cycles(fm: dict, reference_kpa: float, r: float, quick: bool) -> dict:
    """Stiffness loss with cycles at ``reference`` and at ``(1 - r)`` of it, and the fingers after the same cycles.

    Parameters
    ----------
    fm : dict
        :func:`fingers` (its law and loss).
    reference_kpa : float
        The higher cycling pressure (kPa), positive.
    r : float
        The reduction (fraction).
    quick : bool
        Fewer points.

    Returns
    -------
    dict
        ``x`` (cycles over the life at ``reference``), ``D_high``, ``D_low``, ``life_high``,
        ``life_low`` (cycles), ``models`` (``{label: FingerModel}``: original and both after
        ``life_high`` cycles), ``p_high``, ``p_low`` (Pa).
    """
    original, law, loss = fm["original"], fm["law"], fm["loss"]
    reference = float(validate.positive("reference_kpa", reference_kpa)) * 1e3
    P_low = reference * (1 - r)
    life_hi = float(aging.fatigue_life(original, reference, law))
    life_lo = float(aging.fatigue_life(original, P_low, law))
    x = np.linspace(0.0, 1.0, 21 if quick else 101)
    D_hi, D_lo = loss.damage(x * life_hi, life_hi), loss.damage(x * life_hi, life_lo)
    models = {"original": original,
              f"after N_f({reference / 1e3:g} kPa) cycles at {reference / 1e3:g} kPa": aging.damaged(original,
                                                                                               float(D_hi[-1])),
              f"after the same cycles at {P_low / 1e3:.1f} kPa": aging.damaged(original, float(D_lo[-1]))}
    return dict(x=x, D_high=D_hi, D_low=D_lo, life_high=life_hi, life_low=life_lo, models=models,
                p_high=reference, p_low=P_low, r=r)


def same_cycles_sentence(c: dict, b: float, width: int = report.LINE_WIDTH) -> str:
    """The lives at both pressures and the losses after the same cycles, wrapped to ``width`` characters.

    Parameters
    ----------
    c : dict
        :func:`same_cycles`.
    b : float
        The exponent the lives were computed with (-).
    width : int
        Widest line (characters).

    Returns
    -------
    str
    """
    hi, lo = c["life_high"], c["life_low"]
    return report.wrap(
        f"Life at {c['p_high'] / 1e3:g} kPa: {hi:.3g} cycles, at {c['p_low'] / 1e3:.2f} kPa: {lo:.3g} cycles "
        f"(illustrative N0, W0; ratio {lo / hi:.3f} for b = {b:g}). After {hi:.3g} cycles: "
        f"D = {c['D_high'][-1]:.3f} at the higher pressure, {c['D_low'][-1]:.3f} at the lower.", width)


def force_saving(random_alpha_deg, mass: float, mu: float, seed: int, quick: bool) -> dict:
    """The grasp force Table 2 saves against random positions: the assumed distribution and two others.

    Parameters
    ----------
    random_alpha_deg : sequence of two floats
        Alpha range of the assumed random grasps, contacts uniform by area (deg).
    mass : float
        Sphere mass (kg).
    mu : float
        Friction coefficient (-).
    seed : int
        Seed of the random grasps.
    quick : bool
        200 random grasps instead of 2000.

    Returns
    -------
    dict
        ``saved`` (:class:`softgrasp.studies.eta_force.ForceReduction` under the assumption),
        ``alternatives`` (``{description: reduction}``).
    """
    A_t2 = paper.value("experiments.csv", "sphere_radius_used") / 1e3
    a_t2, b_t2 = (np.deg2rad(np.array(v)) for v in paper.table2())
    count = 200 if quick else 2000
    ra, rb = eta_force.random_grasps(count, 4, np.deg2rad(random_alpha_deg), seed=seed)
    saved = eta_force.force_reduction(a_t2, b_t2, ra, rb, A_t2, mass, mu)
    others = {"contacts uniform over alpha in [90, 180] deg":
              eta_force.random_grasps(count, 4, np.deg2rad(ALTERNATIVE_ALPHA_DEG), seed=seed),
              "Table 2's contacts with every beta scattered by up to +-25 deg":
              rules.scattered_grasps(a_t2, b_t2, count, np.deg2rad(BETA_SCATTER_DEG), seed=seed)}
    alt = {k: eta_force.force_reduction(a_t2, b_t2, *g, A_t2, mass, mu).reduction for k, g in others.items()}
    return dict(saved=saved, alternatives=alt)


__all__ = ["ALTERNATIVE_ALPHA_DEG", "BETA_SCATTER_DEG", "pressures", "reduction", "fingers", "curve_models", "damaged_rows",
           "life_extension_table", "extension_rows", "extension_curves", "same_cycles", "same_cycles_sentence",
           "force_saving"]
