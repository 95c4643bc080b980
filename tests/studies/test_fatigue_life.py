"""The fatigue chapter's study: damaged fingers bend more, the life ratio, the same cycles, the force saving."""

import numpy as np
import pytest

from softgrasp.studies import fatigue_claims, fatigue_life, report


@pytest.fixture(scope="module")
def fm():
    return fatigue_life.fingers("paper", 80.0, [0.25, 0.5, 1.0], 1.0e6, 10.0e3, 2.0, 0.15, 1.0)


def test_the_inputs_are_checked_and_converted():
    P, p_top, P_ref, n = fatigue_life.pressures([25.0, 80.0], 80.0, [25.0], True, 161)
    np.testing.assert_allclose(P, [25e3, 80e3]) and np.testing.assert_allclose(P_ref, [25e3])
    assert p_top == 80e3 and n == 21
    with pytest.raises(ValueError, match="p_max_kpa"):
        fatigue_life.pressures([25.0], -1.0, [25.0], False, 161)
    with pytest.raises(ValueError, match="cycling_kpa"):
        fatigue_life.fingers("paper", 0.0, [0.5], 1e6, 1e4, 2.0, 0.15, 1.0)
    r, note = fatigue_life.reduction(None)
    assert r == pytest.approx(0.1305) and "13.05 %" in note
    with pytest.raises(ValueError, match="reduction"):
        fatigue_life.reduction(1.5)


def test_the_stiffness_loss_grows_with_the_life_fraction_and_the_finger_bends_more(fm):
    D = [m.material.D for m in fm["damaged"].values()]
    np.testing.assert_allclose(D, [0.15 * 0.25, 0.15 * 0.5, 0.15])  # D = D_f (n / N_f)^q, q = 1
    rows = fatigue_life.damaged_rows(fm, np.array([25e3, 80e3]))
    increases = [r[-1] for r in rows]
    assert increases[0] == 0.0 and all(np.diff(increases) > 0)
    assert fm["life"] > 0 and rows[-1][1] == pytest.approx(fm["life"])


def test_the_life_ratio_is_close_to_the_linear_fingers(fm):
    t = fatigue_life.life_extension_table(fm["original"], [25e3, 80e3], 0.1305, [1.0, 2.0])
    linear = (1 - 0.1305) ** (-2 * np.array([1.0, 2.0])) - 1
    np.testing.assert_allclose(t["extension"], np.tile(linear, (2, 1)), rtol=0.05)  # W ~ P^2 nearly
    assert np.all(t["extension"][:, 1] > t["extension"][:, 0])  # a larger b buys more life
    rows = fatigue_life.extension_rows(t)
    assert rows[-1][-1] == pytest.approx((1 - 0.1305) ** 2)


def test_after_the_same_cycles_the_lower_pressure_has_lost_less(fm):
    c = fatigue_life.same_cycles(fm, 80.0, 0.1305, quick=True)
    assert c["life_low"] > c["life_high"] and c["D_high"][-1] == pytest.approx(0.15)
    assert c["D_low"][-1] == pytest.approx(0.15 * c["life_high"] / c["life_low"])  # linear accumulation
    assert all(len(line) <= report.LINE_WIDTH for line in fatigue_life.same_cycles_sentence(c, 2.0).splitlines())
    curves = fatigue_life.extension_curves(fm["original"], 80e3, [25e3], 0.1305, [2.0], 2.0, quick=True)
    assert np.all(np.diff(curves["by_b"][2.0]) > 0)  # more reduction, more life


def test_the_claims_rest_on_the_models_force_saving(fm):
    saving = fatigue_life.force_saving([60.0, 120.0], 0.3, 0.5, 0, quick=True)
    assert 0 < saving["saved"].reduction < 1 and len(saving["alternatives"]) == 2
    params = dict(pressures_kpa=[25.0, 80.0], p_max_kpa=80.0, reference_kpa=80.0, life_fractions=[0.25, 0.5, 1.0],
                  loss_at_failure=0.15, loss_exponent=1.0, b=2.0, b_values=[1.0, 2.0], random_alpha_deg=[60.0, 120.0],
                  grasp_mass_g=300.0, grasp_mu=0.5)
    claims = {c["id"]: c for c in fatigue_claims.claims(fm, saving, params, 21)}
    assert claims["fatigue-bends-more"]["verdict"] == "consistent"
    assert claims["fatigue-mitigated"]["verdict"] == "conditional"
    assert "[60.0, 120.0] deg" in claims["fatigue-mitigated"]["assumption"]
    c = fatigue_life.same_cycles(fm, 80.0, 0.1305, quick=True)
    t = fatigue_life.life_extension_table(fm["original"], [80e3], 0.1305, [2.0])
    extra = fatigue_claims.extra(fm, np.array([25e3, 80e3]), t, saving, c)
    assert extra["force_reduction"]["assumed"] == saving["saved"].reduction
