"""The kinematics chapter's check of Eqs. (4)-(6): every deviation at rounding level, the straight finger."""

import numpy as np
import pytest

from softgrasp.finger.model import finger_model
from softgrasp.studies import kinematics_check, report

L = 0.1


def test_eq6_is_a_consistent_rigid_transform_at_rounding_level():
    model = finger_model("paper", "step", length=L)
    P = np.array([25e3, 80e3])
    ks = kinematics_check.curvatures(L, 2001, quick=True)
    assert ks.size == 1 + 4 + 201 and ks[0] == 0.0 and ks[-1] == pytest.approx(2 * np.pi / L)
    checks = kinematics_check.eq6_checks(ks, L, model.curvature(P), model, P)
    assert len(checks) == 12
    assert max(checks.values()) < 1e-12  # m for positions, - for rotations
    text = kinematics_check.straight_finger_sentences(checks, ks.size, L)
    assert "x' = nan" in text and all(len(line) <= report.LINE_WIDTH for line in text.splitlines())
    assert kinematics_check.summary_rows(checks)[1][1] == 12


def test_eq45_at_the_papers_pressures():
    model = finger_model("paper", "step", length=L)
    P = np.array([25e3, 80e3])
    rows = kinematics_check.eq45_rows(model.curvature(P), L, P)
    for p_kpa, k, theta_deg, radius_mm, chord_mm, x_mm, z_mm in rows:
        assert theta_deg == pytest.approx(np.degrees(k * L))  # Eq. (4): theta = L k
        assert chord_mm == pytest.approx(np.hypot(x_mm, z_mm))  # the chord is the tip's distance
        assert radius_mm > 1e3 * L and chord_mm < 1e3 * L  # gentle bends: radius longer than the finger
    extra = kinematics_check.extra({"a": 1e-17}, model.curvature(P), L, 5)
    assert extra["n_curvatures_checked"] == 5 and extra["model_tip_mm"].shape == (2, 3)
    with pytest.raises(ValueError, match="n_check"):
        kinematics_check.curvatures(L, 2, quick=False)
