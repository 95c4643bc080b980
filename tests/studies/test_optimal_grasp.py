"""Table 2's chapter studies: the closed forms, the bounds that reproduce Table 2, the variants, the claims."""

import numpy as np
import pytest

from softgrasp import paper
from softgrasp.grasp import matrix
from softgrasp.studies import grasp_variants, optimal_grasp, optimal_grasp_claims, report

A = paper.RADIUS


@pytest.fixture(scope="module")
def quick_optimum():
    size = optimal_grasp.sizes(True, 10)
    return optimal_grasp.optimum(A, 4, [0.0, 90.0], [0.0, 360.0], "eta", 0, size, 0.3, 0.5)


def test_sizes_shrink_when_quick_and_check_the_seed_count():
    full, quick = optimal_grasp.sizes(False, 10), optimal_grasp.sizes(True, 10)
    assert full["runs"] == 10 and quick["runs"] == 2
    assert all(quick[k] <= full[k] for k in full)
    with pytest.raises(ValueError, match="seeds"):
        optimal_grasp.sizes(False, 0)
    with pytest.raises(ValueError, match="radius_mm"):
        optimal_grasp.radius_m(-54.0)
    assert optimal_grasp.radius_m(54.0) == pytest.approx(0.054)


def test_the_closed_forms_are_the_square_and_the_tetrahedron():
    ref = optimal_grasp.reference_grasps(A)
    assert ref["eta_square"] == pytest.approx(32 * A ** 3, rel=1e-12)  # det(G G^T) = n^3 det J
    assert ref["eta_tetrahedron"] == pytest.approx(8 * (8 / 3) ** 1.5 * A ** 3, rel=1e-12)
    for key, eta in (("square", ref["eta_square"]), ("tetrahedron", ref["eta_tetrahedron"])):
        assert float(matrix.eta(*ref[key], A)) == pytest.approx(eta, rel=1e-9)


def test_aligned_turns_about_z_without_changing_eta():
    beta = np.deg2rad([190.0, 10.0, 100.0, 280.0])
    alpha = np.full(4, np.pi / 2)
    turned = optimal_grasp.aligned(beta, np.deg2rad(47.34))
    assert np.rad2deg(turned[0]) == pytest.approx(47.34)
    np.testing.assert_allclose(optimal_grasp.beta_gaps_deg(turned), [90.0, 90.0, 90.0])
    assert float(matrix.eta(alpha, turned, A)) == pytest.approx(float(matrix.eta(alpha, beta, A)), rel=1e-12)


def test_the_hemisphere_optimum_is_the_equatorial_square(quick_optimum):
    ref = optimal_grasp.reference_grasps(A)
    gaps = optimal_grasp.optimum_gaps(quick_optimum, ref)
    assert abs(gaps["best"]) < 1e-9  # the best configuration reaches 32 A^3
    np.testing.assert_allclose(np.rad2deg(quick_optimum["best"].alpha), 90.0, atol=1e-3)
    assert 0 < gaps["table2_square"] < 0.01 and gaps["table2_tetrahedron"] > gaps["table2_square"]
    assert max(len(line) for line in optimal_grasp.gap_sentences(gaps).splitlines()) <= report.LINE_WIDTH
    assert optimal_grasp.square_bound(quick_optimum, ref) == ref["eta_square"]


def test_only_a_lower_bound_at_91_65_deg_reproduces_table_2():
    sweep = optimal_grasp.bounds_sweep(A, [0.0, 360.0], 0, sweep=((0.0, 90.0), (91.65, 180.0)))
    assert not sweep["0-90"]["reproduces"] and sweep["91.65-180"]["reproduces"]
    np.testing.assert_allclose(sweep["91.65-180"]["alpha_deg"], 91.65, atol=1e-6)  # the square on that circle
    record = optimal_grasp.sweep_record(sweep)
    assert set(record["0-90"]) == {"eta", "alpha_deg", "beta_deg", "reproduces"}


def test_the_printed_g_agrees_where_all_alphas_are_equal_and_not_elsewhere():
    ref = optimal_grasp.reference_grasps(A)
    cmp = grasp_variants.printed_vs_corrected(A, [0.0, 90.0], [0.0, 360.0], 0, 200, ref)
    for corrected, printed in cmp["eta"].values():  # Table 2, the square, the tetrahedron
        assert printed == pytest.approx(corrected, rel=1e-9)
    assert np.max(np.abs(cmp["rel"])) > 0.01  # general grasps differ
    assert all(len(line) <= report.LINE_WIDTH for line in grasp_variants.printed_sentences(cmp).splitlines())


def test_eq19_leaves_the_hemisphere_optimum_unchanged_and_the_lift_threshold_is_cot_60():
    hold = grasp_variants.hold_check(A, 0.3, 0.5, 0, quick=True)
    assert list(hold) == ["0-90"] and hold["0-90"]["holds"] and hold["0-90"]["same"]
    assert grasp_variants.lift_mu() == pytest.approx(1 / np.tan(np.deg2rad(60.0)))
    assert "no grasp of the bound [0, 60]" in grasp_variants.hold_sentences(hold, 0.5)


def test_two_contacts_have_eta_zero_and_four_reach_the_closed_form():
    multi = grasp_variants.multi_finger(A, 0, 50, counts=(4,))
    v = multi["by_count"][4]
    assert v["ga_sphere"] == pytest.approx(v["closed_sphere"], rel=1e-6)
    assert multi["two"] == pytest.approx(0.0, abs=1e-12) and multi["two_max"] == pytest.approx(0.0, abs=1e-12)


def test_the_claims_follow_from_the_numbers(quick_optimum):
    ref = optimal_grasp.reference_grasps(A)
    sweep = optimal_grasp.bounds_sweep(A, [0.0, 360.0], 0, sweep=((91.65, 180.0),))
    free = optimal_grasp_claims.unbounded_optimum(A, [0.0, 360.0], 0)
    np.testing.assert_allclose(free["gaps_deg"], 120.0, atol=0.5)  # the tetrahedron's three lower contacts
    multi = grasp_variants.multi_finger(A, 0, 50, counts=(3, 4, 5))
    claims = {c["id"]: c for c in optimal_grasp_claims.claims(quick_optimum, ref, sweep, free, multi, 54.0)}
    assert claims["eta-range"]["verdict"] == "differs"  # with A = 54 mm in mm, eta is of order 5e6, not <= 1
    assert claims["t2-alpha"]["verdict"] == "differs"  # the hemisphere's optimum sits on the equator, not at 91.65
    assert claims["t2-beta-spacing"]["verdict"] == "conditional"
    assert claims["t2-beta-absolute"]["verdict"] == "consistent"
    assert claims["t2-is-optimum"]["verdict"] == "differs"  # short of the optimum by more than its rounding
    assert claims["multi-finger"]["verdict"] == "differs"  # eta = 0 for every two-contact grasp
    extra = optimal_grasp_claims.extra(quick_optimum, ref, sweep, grasp_variants.lift_mu())
    assert extra["paper_generations"] == 25 and extra["eta_square"] == ref["eta_square"]
