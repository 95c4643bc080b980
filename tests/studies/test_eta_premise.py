"""The eta-premise chapter's study: equal eta, different force; the force optimum; random grasps."""

import numpy as np
import pytest

from softgrasp.grasp import ga
from softgrasp.studies import eta_premise, report


@pytest.fixture(scope="module")
def s():
    return eta_premise.setup(54.0, [60.0, 120.0], 300.0, [100.0, 300.0], [0.3, 0.5, 1.0], 2000, True)


@pytest.fixture(scope="module")
def eta_opt(s):
    return ga.optimize(s["A"], 4, s["band"], config="best", seed=0)


def test_the_setup_is_si_and_shrinks_when_quick(s):
    assert s["A"] == pytest.approx(0.054) and s["m"] == pytest.approx(0.3)
    np.testing.assert_allclose(s["mu_grid"], [0.3, 1.0]) and np.testing.assert_allclose(s["band"], np.deg2rad([60, 120]))
    assert s["n_grasps"] == 300
    with pytest.raises(ValueError, match="alpha_range_deg"):
        eta_premise.setup(54.0, [60.0, 200.0], 300.0, [100.0], [0.5], 2000, False)


def test_the_cup_and_its_mirror_cap_share_eta_but_the_cap_cannot_hold(s):
    grasps, rows = eta_premise.cup_and_cap(s)
    assert rows[0][1] == pytest.approx(rows[1][1], rel=1e-12)  # eta sees only where the contacts are
    assert all(np.isfinite(rows[0][2:])) and all(np.isinf(rows[1][2:]))  # the cap needs mu > cot 30 deg = 1.73


def test_tilting_keeps_eta_and_changes_the_force(s, eta_opt):
    grasps, _ = eta_premise.cup_and_cap(s)
    t = eta_premise.tilted(s, eta_opt, grasps["cup, alpha = 150 deg"], 0.5, quick=True)
    for v in t["family"].values():
        assert v["eta_spread"] < 1e-9 and v["force_max"] > 1.2 * v["force_min"]
    assert t["family"]["cup, alpha = 150 deg"]["cannot_hold"] > 0  # tilted to a cap


def test_the_force_is_proportional_to_the_mass_and_the_eta_optimum_is_not_the_force_optimum(s, eta_opt):
    o = eta_premise.optima(s, eta_opt, 0)
    assert o["linear"] < 1e-6  # force / mass the same at every mass
    ratio = o["grid"]["eta-optimal (band)"] / o["grid"]["force-optimal (band)"]
    assert np.all(ratio > 1.05)
    np.testing.assert_allclose(np.sort(np.rad2deg(o["by_force"][0.3].alpha)), 120.0, atol=1.0)  # the band's edge
    r = eta_premise.random_scatter(s, eta_opt, 0.5, 0, progress=False)
    assert r["rank"].rho < 0 and 0 < r["beats"] < 1
    assert all(len(line) <= report.LINE_WIDTH for line in eta_premise.scatter_sentence(r, s["n_grasps"]).splitlines())
    tilt = eta_premise.tilted(s, eta_opt, eta_premise.cup_and_cap(s)[0]["cup, alpha = 150 deg"], 0.5, True)
    claims = eta_premise.claims(s, o, tilt["family"], r, [100.0, 300.0], [60.0, 120.0], 0.05)
    assert claims[0]["id"] == "eta-max-min-force" and claims[0]["verdict"] == "differs"
    assert "alpha in [60.0, 120.0] deg" in claims[0]["note"]
    assert set(eta_premise.extra(s, o, tilt["family"], r)["force_per_kg"]) == set(o["grid"])
    assert len(eta_premise.optima_rows(s, o)) == 2
