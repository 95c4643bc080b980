"""The materials chapter (Table 1 and Eq. 3): the presets, Eq. (3) as printed against Yeoh, the silicone's effect.

The computations of the chapter ``table1_materials``: the silicones and the bottom layer
(:func:`silicones`), their parameters (:func:`preset_rows`), Eq. (3) as printed against the
Yeoh model it names (:func:`eq3_comparison`), the analytical finger with each top layer
(:func:`fingers`, :func:`bending_rows`, :func:`bending_findings`) and the results file's entries
(:func:`extra`). Stresses and moduli in Pa, pressures in Pa, angles in rad unless a key says
``_deg``.
"""

from __future__ import annotations

import numpy as np

from softgrasp import paper, validate
from softgrasp.finger import material as mat
from softgrasp.finger import presets
from softgrasp.finger.geometry import FingerGeometry
from softgrasp.finger.model import FingerModel
from softgrasp.finger.yeoh import Yeoh
from softgrasp.studies import report

BEYOND = "beyond the model's range"
"""The table text of a bending angle above the pressure where the finger model stops."""


def stretches(quick: bool, n_stretch: int, stretch_max: float, bottom_strain_max: float) -> tuple:
    """The stretches of the silicone curves (1 to ``stretch_max``) and of the bottom layer's (small strain).

    Parameters
    ----------
    quick : bool
        41 points instead of ``n_stretch``.
    n_stretch : int
        Points per curve (at least 3).
    stretch_max : float
        Largest stretch (-), in [1.01, 3].
    bottom_strain_max : float
        Largest bottom-layer strain (-), positive.

    Returns
    -------
    tuple
        ``(lam, lam_bottom)``.
    """
    n = 41 if quick else int(validate.integer("n_stretch", n_stretch, 3))
    lam = np.linspace(1.0, float(validate.in_range("stretch_max", stretch_max, 1.01, 3.0)), n)
    lam_b = np.linspace(1.0, 1.0 + float(validate.positive("bottom_strain_max", bottom_strain_max)), n)
    return lam, lam_b


def silicones(ecoflex_alt) -> dict:
    """The top-layer silicones: the paper's Yeoh, the Ecoflex 00-30 preset and a second Ecoflex fit.

    Parameters
    ----------
    ecoflex_alt : sequence of float
        ``C10, C20, C30`` of the second fit (Pa).

    Returns
    -------
    dict
        ``{label: Yeoh}``.
    """
    return {"paper": presets.preset("paper"), "ecoflex-00-30": presets.preset("ecoflex-00-30"),
            "ecoflex-00-30, second fit": Yeoh(tuple(ecoflex_alt), density=1070.0, name="ecoflex alt")}


def paper_rows(name: str) -> list[list]:
    """The rows of one of ``data/paper/``'s parameter files: name, value, unit, source, note.

    Parameters
    ----------
    name : str
        The file (``"table1_bottom_layer.csv"``, ``"yeoh.csv"``).

    Returns
    -------
    list of list
    """
    return [[r["name"], r["value"], r["unit"], r["source"], r["note"]] for r in paper.read_csv(name)]


def preset_rows(sil: dict, bottom) -> list[list]:
    """Each preset's model, coefficients (kPa), small-strain modulus (kPa), density and source.

    Parameters
    ----------
    sil : dict
        :func:`silicones`.
    bottom : object
        The bottom layer (``E``, ``nu`` in Pa and -, ``density``, ``source``).

    Returns
    -------
    list of list
    """
    rows = []
    for label, m in sil.items():
        c = list(m.coefficients) + [0.0] * (3 - len(m.coefficients))
        rows.append([label, "Yeoh", c[0] / 1e3, c[1] / 1e3, c[2] / 1e3, m.initial_modulus / 1e3, m.density,
                     m.source or "ecoflex_alt parameter (SOROTOKI toolbox, second fit)"])
    rows.append(["table1-bottom", "linear elastic", "", "", "", bottom.E / 1e3, bottom.density,
                 f"{bottom.source}: nu = {bottom.nu:g}"])
    return rows


def stiffness_ratios(sil: dict, bottom) -> dict:
    """How much stiffer the paper's silicone is than the Ecoflex preset, and the bottom layer than it (small strain).

    Parameters
    ----------
    sil : dict
        :func:`silicones`.
    bottom : object
        The bottom layer.

    Returns
    -------
    dict
        ``paper_over_ecoflex``, ``bottom_over_paper`` and their ``sentence`` (wrapped to :data:`~softgrasp.studies.report.LINE_WIDTH`).
    """
    e_ratio = sil["paper"].initial_modulus / sil["ecoflex-00-30"].initial_modulus
    b_ratio = bottom.E / sil["paper"].initial_modulus
    sentence = report.wrap(f"The paper's silicone is {e_ratio:.1f} times stiffer than the Ecoflex 00-30 preset at "
                             f"small strain; the bottom layer is {b_ratio:.0f} times stiffer than the paper's "
                             "silicone.")
    return dict(paper_over_ecoflex=e_ratio, bottom_over_paper=b_ratio, sentence=sentence)


def eq3_comparison(yeoh, lam) -> dict:
    """Eq. (3) as printed (``I2``) against the Yeoh model (``I1``), with the same coefficients.

    Parameters
    ----------
    yeoh : Yeoh
        The corrected material.
    lam : array_like
        Stretches, the first 1 (left out of the ratios).

    Returns
    -------
    dict
        ``printed`` (the material), ``ratio_minus_one`` (``{mode: printed / corrected - 1}``
        over ``lam[1:]``), ``rows`` (per mode: stresses and energies at stretch 2, MPa, and the
        largest difference, %), ``planar_gap`` (largest planar difference, Pa), ``sentence``.
    """
    printed = yeoh.as_variant("printed")
    diff = {}
    for mode in mat.MODES:
        s_c, s_p = yeoh.nominal_stress(lam[1:], mode), printed.nominal_stress(lam[1:], mode)
        diff[mode] = s_p / s_c - 1.0
    lam2 = np.array(2.0)
    rows = [[mode, float(yeoh.nominal_stress(lam2, mode)) / 1e6, float(printed.nominal_stress(lam2, mode)) / 1e6,
             float(yeoh.energy(lam2, mode)) / 1e6, float(printed.energy(lam2, mode)) / 1e6,
             100 * np.abs(diff[mode]).max()] for mode in mat.MODES]
    planar_gap = np.abs(printed.nominal_stress(lam, "planar") - yeoh.nominal_stress(lam, "planar")).max()
    sentence = report.paragraphs([
        f"Small strain: E0 = {yeoh.initial_modulus / 1e6:.4f} MPa (Yeoh) and {printed.initial_modulus / 1e6:.4f} MPa "
        f"(printed), both 6 C10 = {6 * yeoh.C10 / 1e6:.4f} MPa.",
        f"Planar tension: largest difference {planar_gap:.3g} Pa over the whole range "
        "(I1 = I2 = lambda^2 + 1 + lambda^-2)."])
    return dict(printed=printed, ratio_minus_one=diff, rows=rows, planar_gap=planar_gap, sentence=sentence,
                lam=lam, energy_lambda2=dict(corrected=float(yeoh.energy(lam2)) / 1e6,
                                             printed=float(printed.energy(lam2)) / 1e6))


def fingers(sil: dict, printed, channel: str) -> dict:
    """The analytical finger of ``channel`` with each top layer: the paper's, Eq. (3) as printed, both Ecoflex fits.

    Parameters
    ----------
    sil : dict
        :func:`silicones`.
    printed : Yeoh
        Eq. (3) as printed (:func:`eq3_comparison`).
    channel : str
        The channel.

    Returns
    -------
    dict
        ``{label: FingerModel}``.
    """
    def on_finger(top):
        return FingerModel(FingerGeometry(channel=channel), top)

    return {"paper (Yeoh, Eq. (3) corrected)": on_finger(sil["paper"]), "paper, Eq. (3) as printed": on_finger(printed),
            "ecoflex-00-30 preset": on_finger(sil["ecoflex-00-30"]),
            "ecoflex-00-30, second fit": on_finger(sil["ecoflex-00-30, second fit"])}


def angle_or_beyond(model, p: float):
    """The bending angle (deg) at ``p`` (Pa), or :data:`BEYOND` above the model's range.

    Parameters
    ----------
    model : FingerModel
        The finger.
    p : float
        Pressure (Pa).

    Returns
    -------
    float or str
    """
    return BEYOND if p > model.max_pressure else float(np.degrees(model.bending_angle(p)))


def bending_rows(models: dict, pressures, target_angle: float) -> list[list]:
    """Per top layer: valid range (kPa), its limit, the angles at ``pressures`` and the pressure for ``target_angle``.

    Parameters
    ----------
    models : dict
        :func:`fingers`.
    pressures : array_like
        Pressures (Pa).
    target_angle : float
        Bending angle (rad).

    Returns
    -------
    list of list
    """
    return [[label, m.max_pressure / 1e3, m.limit_reason, *[angle_or_beyond(m, p) for p in pressures],
             float(m.pressure_for_angle(target_angle)) / 1e3] for label, m in models.items()]


def bending_findings(models: dict, pressures, p_max: float, target_angle: float) -> dict:
    """The top fibre's stretch at the top pressure, the printed form's largest effect, the Ecoflex finger's range.

    Parameters
    ----------
    models : dict
        :func:`fingers`.
    pressures : array_like
        The paper's pressures (Pa).
    p_max : float
        Top of the comparison (Pa).
    target_angle : float
        Bending angle for the pressure comparison (rad).

    Returns
    -------
    dict
        ``gap_printed_deg`` (the largest change of the bending angle at the paper's pressures),
        ``ecoflex_max_pressure`` (Pa) and ``sentence``.
    """
    P = np.asarray(pressures, dtype=float)
    m_paper, m_print = models["paper (Yeoh, Eq. (3) corrected)"], models["paper, Eq. (3) as printed"]
    m_eco = models["ecoflex-00-30 preset"]
    p_top = min(p_max, m_paper.max_pressure)
    P_in = P[P <= p_top]
    gap = float(np.degrees(np.abs(m_print.bending_angle(P_in) - m_paper.bending_angle(P_in))).max())
    lines = [f"At the paper's top pressure the top fibre of the paper-silicone finger is stretched to lambda = "
             f"{float(m_paper.top_stretch(p_top)):.3f}; printed vs corrected Eq. (3) changes the bending angle by at "
             f"most {gap:.3f} deg at the paper's pressures.",
             f"The Ecoflex 00-30 preset finger curls a full turn at {m_eco.max_pressure / 1e3:.1f} kPa, below the "
             f"paper's 65-80 kPa; it bends through {np.degrees(target_angle):g} deg at "
             f"{float(m_eco.pressure_for_angle(target_angle)) / 1e3:.2f} kPa, against "
             f"{float(m_paper.pressure_for_angle(target_angle)) / 1e3:.1f} kPa with the paper's silicone."]
    return dict(gap_printed_deg=gap, ecoflex_max_pressure=m_eco.max_pressure,
                sentence=report.paragraphs(lines))


def summary_rows(ratios: dict, findings: dict) -> list[list]:
    """The chapter's results in four rows: no claim checked, the modulus ratio, the printed form's effect, Ecoflex's range.

    Parameters
    ----------
    ratios : dict
        :func:`stiffness_ratios`.
    findings : dict
        :func:`bending_findings`.

    Returns
    -------
    list of list
    """
    return [["claims of claims.csv checked here", "none"],
            ["paper silicone / Ecoflex 00-30 preset, small-strain modulus", ratios["paper_over_ecoflex"]],
            ["Eq. (3) printed vs corrected: largest bending-angle change at the paper's pressures (deg)",
             findings["gap_printed_deg"]],
            ["Ecoflex 00-30 preset finger: valid to (kPa)", findings["ecoflex_max_pressure"] / 1e3]]


def extra(sil: dict, bottom, ratios: dict, eq3: dict, models: dict, findings: dict, pressures) -> dict:
    """The chapter's results (it checks no claim of the claims list), as its results file records them.

    Parameters
    ----------
    sil : dict
        :func:`silicones`.
    bottom : object
        The bottom layer.
    ratios : dict
        :func:`stiffness_ratios`.
    eq3 : dict
        :func:`eq3_comparison`.
    models : dict
        :func:`fingers`.
    findings : dict
        :func:`bending_findings`.
    pressures : array_like
        The paper's pressures (Pa).

    Returns
    -------
    dict
    """
    P = np.asarray(pressures, dtype=float)
    return dict(
        initial_modulus_kpa={label: m.initial_modulus / 1e3 for label, m in sil.items()},
        bottom_layer=dict(E_pa=bottom.E, nu=bottom.nu, density=bottom.density),
        paper_over_ecoflex_modulus=ratios["paper_over_ecoflex"],
        eq3_printed_vs_corrected=dict(
            planar_max_abs_difference_pa=float(eq3["planar_gap"]),
            max_rel_difference_percent={m: 100 * float(np.abs(eq3["ratio_minus_one"][m]).max()) for m in mat.MODES},
            energy_uniaxial_lambda2_mpa=eq3["energy_lambda2"],
            max_bending_difference_deg=findings["gap_printed_deg"]),
        bending_angle_deg={label: {f"{p / 1e3:g} kPa": angle_or_beyond(m, p) for p in P} for label, m in models.items()},
        valid_to_kpa={label: m.max_pressure / 1e3 for label, m in models.items()},
    )


__all__ = ["BEYOND", "stretches", "silicones", "paper_rows", "preset_rows", "stiffness_ratios", "eq3_comparison",
           "fingers", "angle_or_beyond", "bending_rows", "bending_findings", "summary_rows", "extra"]
