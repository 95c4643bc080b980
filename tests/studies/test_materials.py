"""The materials chapter's study: the presets, Eq. (3) printed against Yeoh, the silicone and the bend."""

import numpy as np
import pytest

from softgrasp.finger import presets
from softgrasp.studies import materials, report

P = np.array([25.0, 45.0, 65.0, 75.0, 80.0]) * 1e3


@pytest.fixture(scope="module")
def sil():
    return materials.silicones([17.0e3, -0.2e3, 0.023e3])


def test_the_stretches_are_checked(sil):
    lam, lam_b = materials.stretches(True, 301, 3.0, 0.01)
    assert lam.size == 41 and lam[-1] == 3.0 and lam_b[-1] == pytest.approx(1.01)
    with pytest.raises(ValueError, match="stretch_max"):
        materials.stretches(False, 301, 4.0, 0.01)


def test_the_presets_and_their_moduli(sil):
    bottom = presets.preset("table1-bottom")
    rows = materials.preset_rows(sil, bottom)
    assert rows[0][2] == pytest.approx(110.0) and rows[0][5] == pytest.approx(660.0)  # C10 0.11 MPa, E0 = 6 C10
    assert rows[-1][5] == pytest.approx(6.5e6)  # Table 1: 6.5 GPa in kPa
    r = materials.stiffness_ratios(sil, bottom)
    assert r["paper_over_ecoflex"] == pytest.approx(0.11e6 / 8.4e3, rel=1e-9)
    assert max(len(line) for line in r["sentence"].splitlines()) <= report.LINE_WIDTH
    names = [row[0] for row in materials.paper_rows("table1_bottom_layer.csv")]
    assert len(names) == 3


def test_eq3_as_printed_agrees_in_planar_tension_and_at_small_strain(sil):
    lam = np.linspace(1.0, 3.0, 41)
    eq3 = materials.eq3_comparison(sil["paper"], lam)
    assert eq3["planar_gap"] < 1e-6  # I1 = I2 in planar tension
    assert np.all(eq3["ratio_minus_one"]["uniaxial"] < 1e-12)  # printed softer uniaxially
    assert np.all(eq3["ratio_minus_one"]["equibiaxial"] > -1e-12)  # stiffer equibiaxially
    assert eq3["energy_lambda2"]["corrected"] == pytest.approx(0.300, abs=5e-4)  # the errata's numbers
    assert eq3["energy_lambda2"]["printed"] == pytest.approx(0.251, abs=5e-4)
    assert all(len(line) <= report.LINE_WIDTH for line in eq3["sentence"].splitlines())


def test_the_ecoflex_finger_curls_below_the_papers_pressures(sil):
    eq3 = materials.eq3_comparison(sil["paper"], np.linspace(1.0, 3.0, 11))
    models = materials.fingers(sil, eq3["printed"], "step")
    rows = materials.bending_rows(models, P, np.deg2rad(30.0))
    eco = rows[2]
    assert eco[1] < 50.0 and materials.BEYOND in eco  # curls a full turn below 50 kPa
    f = materials.bending_findings(models, P, 80e3, np.deg2rad(30.0))
    assert f["gap_printed_deg"] < 1.0  # the erratum is immaterial to the bend
    extra = materials.extra(sil, presets.preset("table1-bottom"), materials.stiffness_ratios(
        sil, presets.preset("table1-bottom")), eq3, models, f, P)
    assert extra["bending_angle_deg"]["ecoflex-00-30 preset"]["80 kPa"] == materials.BEYOND
    assert materials.summary_rows(materials.stiffness_ratios(sil, presets.preset("table1-bottom")), f)[0][1] == "none"
