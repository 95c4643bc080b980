"""The channel chapter's verdicts, each through :func:`softgrasp.verdict.judge` or :func:`~softgrasp.verdict.compare`.

Every function takes what the chapter computed (by pressure and channel) and returns
one scorecard entry; the reason for the basis and the tolerance is in its note. The
rankings are scored at every pressure that all three channels reached in a state that
passed the check (no inverted element, no interpenetrating walls): a pressure one
channel did not reach is not compared.

- ``fem-step-least-stress`` and ``fem-step-most-bending`` are *conditional* at best:
  the paper gives no dimensions, so the ranking holds for softgrasp's geometry (and
  the side-walls section), an assumption the paper does not state.
- ``fem-ramp-stress-jump`` tests what the paper claims, a rise peculiar to the ramp:
  the ramp's 45-65 kPa slope is at least ``jump_factor`` times its 25-45 kPa slope
  *and* neither the step's nor the sine's is (a test that the step channel also
  passes does not single out the ramp).
"""

from __future__ import annotations

from softgrasp import verdict
from softgrasp.studies.channels import MULLINS_PRECONDITIONING

GEOMETRY = ("softgrasp's default finger (the paper gives no dimensions: 100 mm long, ten 9 mm units, "
            "12 mm chambers, one outer contour for the three channels) in the side-walls section, whose side walls' "
            "stiffness is fitted to the 3D finger of one unit at 5-25 kPa and extrapolated above")
"""The assumption under which the channel rankings hold."""


def by_pressure(values, digits=3) -> str:
    """``{kPa: {channel: value}}`` as '25 kPa: step 0.254, sine 1.44, ramp 0.298; ...'.

    Parameters
    ----------
    values : dict
        ``{kPa: {channel: value}}``.
    digits : int
        Significant digits.

    Returns
    -------
    str
    """
    return "; ".join(f"{p:g} kPa: " + ", ".join(f"{ch} {v:.{digits}g}" for ch, v in row.items())
                     for p, row in values.items())


def _ranks(values, best) -> bool | None:
    if not values:
        return None
    return all(best(row, key=row.get) == "step" for row in values.values())


def step_least_stress(stress_at: dict, note: str = "") -> dict:
    """``fem-step-least-stress`` from ``{kPa: {channel: converged peak (MPa)}}`` at the common pressures.

    Parameters
    ----------
    stress_at : dict
        ``{kPa: {channel: stress (MPa)}}`` (:func:`softgrasp.studies.channels.at_common`).
    note : str
        Appended to the entry's note.

    Returns
    -------
    dict
        The scorecard entry.
    """
    return verdict.judge("fem-step-least-stress", ours=f"converged peak (MPa): {by_pressure(stress_at)}",
                         agrees=_ranks(stress_at, min), basis="assumption",
                         tolerance="the step channel's stress the smallest of the three at every pressure "
                                   "all three channels reach",
                         assumption=GEOMETRY,
                         note=f"pressures compared: {list(stress_at)} kPa; conditional at best: the ranking "
                              "rests on a geometry the paper does not give. " + note)


def step_most_bending(bend_at: dict, note: str = "") -> dict:
    """``fem-step-most-bending`` from ``{kPa: {channel: tip rotation (deg)}}`` at the common pressures.

    Parameters
    ----------
    bend_at : dict
        ``{kPa: {channel: tip rotation (deg)}}``.
    note : str
        Appended to the entry's note.

    Returns
    -------
    dict
        The scorecard entry.
    """
    return verdict.judge("fem-step-most-bending", ours=f"tip rotation (deg): {by_pressure(bend_at, 4)}",
                         agrees=_ranks(bend_at, max), basis="assumption",
                         tolerance="the step channel's bend (tip rotation) the largest of the three at every "
                                   "pressure all three channels reach",
                         assumption=GEOMETRY,
                         note=f"pressures compared: {list(bend_at)} kPa; the chord angle ranks the same way "
                              "(it is about half the tip rotation). " + note)


def ramp_stress_jump(ratios: dict, jump_factor: float, note: str = "") -> dict:
    """``fem-ramp-stress-jump`` from each channel's slope ratio (45-65 kPa over 25-45 kPa; None if not reached).

    Parameters
    ----------
    ratios : dict
        ``{channel: ratio or None}`` (:func:`softgrasp.studies.channels.slope_ratio`) for step, sine and ramp.
    jump_factor : float
        The ratio from which the rise counts as a jump (fixed beforehand).
    note : str
        Appended to the entry's note.

    Returns
    -------
    dict
        The scorecard entry.
    """
    known = all(ratios.get(ch) is not None for ch in ("step", "sine", "ramp"))
    agrees = (bool(ratios["ramp"] >= jump_factor and ratios["step"] < jump_factor and ratios["sine"] < jump_factor)
              if known else None)
    shown = ", ".join(f"{ch} {'n/a' if v is None else f'{v:.2f}'}" for ch, v in ratios.items())
    return verdict.judge("fem-ramp-stress-jump", ours=f"slope 45-65 over 25-45 kPa (converged peak): {shown}",
                         agrees=agrees, basis="independent",
                         tolerance=f"the ramp's ratio at least {jump_factor:g} and the step's and the sine's below "
                                   "it (fixed beforehand): a rise peculiar to the ramp",
                         note="the paper attributes the rise to torsion, which a 2D section cannot show; the test "
                              "asks whether the ramp's stress alone steepens. " + note)


def grasp_step_least_stress(grasp_stress: dict, force_n: float, reached_n: dict, assumption: str) -> dict:
    """``fem-grasp-step-least-stress`` from the channels' converged peaks under the grasp load ``force_n`` (N).

    Parameters
    ----------
    grasp_stress : dict
        ``{channel: converged peak (MPa)}`` of the channels that carried the load (compared only when all
        three did).
    force_n : float
        The grasp force (N).
    reached_n : dict
        ``{channel: largest grasp force reached (N)}``.
    assumption : str
        How the load acts (stated in the entry).

    Returns
    -------
    dict
        The scorecard entry.
    """
    agrees = (min(grasp_stress, key=grasp_stress.get) == "step") if len(grasp_stress) == 3 else None
    missing = [ch for ch in reached_n if ch not in grasp_stress]
    shown = (", ".join(f"{ch} {v:.3g}" for ch, v in grasp_stress.items()) or "no channel reached it") + (
        f"; not carried by {', '.join(missing)}, so not compared" if grasp_stress and missing else "")
    return verdict.judge("fem-grasp-step-least-stress", ours=f"converged peak under {force_n:g} N at 25 kPa (MPa): "
                         f"{shown}", agrees=agrees, basis="assumption",
                         tolerance="the step channel's stress the smallest of the three",
                         assumption=assumption,
                         note="largest grasp force reached at 25 kPa (N): "
                              + ", ".join(f"{ch} {v:.3g}" for ch, v in reached_n.items()))


def mullins(virgin: dict, soft: dict, paper_without: float, paper_with: float, rel_tol: float) -> list[dict]:
    """``mullins-stress-without`` and ``-with`` on the converged peak (the raw peak in the note).

    Parameters
    ----------
    virgin, soft : dict
        The rows at 30 kPa of the virgin and the preconditioned finger.
    paper_without, paper_with : float
        The paper's stresses (MPa).
    rel_tol : float
        Relative tolerance (fixed beforehand).

    Returns
    -------
    list of dict
        The two scorecard entries.
    """
    ratio = soft["stress_mpa"] / virgin["stress_mpa"]
    reason = "the paper gives no dimensions: within a factor of about 1.5 is agreement in magnitude"
    return [
        verdict.compare("mullins-stress-without", virgin["stress_mpa"], paper_without, rel_tol=rel_tol,
                        basis="assumption", unit="MPa", reason=reason,
                        assumption=GEOMETRY + ", 0.3 mm fillets; the converged (nodal-averaged) peak",
                        note=f"raw peak {virgin['max_von_mises_mpa']:.4f} MPa"),
        verdict.compare("mullins-stress-with", soft["stress_mpa"], paper_with, rel_tol=rel_tol, basis="assumption",
                        unit="MPa", reason="as without; the direction is in the note",
                        assumption=f"as without, plus preconditioning to {MULLINS_PRECONDITIONING / 1e3:g} kPa (the "
                                   "highest of the paper's load cases the step finger reaches on the way in both "
                                   "modes) and the assumed Ogden-Roxburgh parameters",
                        note=f"raw peak {soft['max_von_mises_mpa']:.4f} MPa; with/without = {ratio:.3f} (paper "
                             f"{paper_with / paper_without:.3f}); bend {soft['bending_angle_deg']:.1f} vs "
                             f"{virgin['bending_angle_deg']:.1f} deg"),
    ]


__all__ = ["GEOMETRY", "by_pressure", "step_least_stress", "step_most_bending", "ramp_stress_jump",
           "grasp_step_least_stress", "mullins"]
