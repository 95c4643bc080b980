"""softgrasp.studies: the reduction's bootstrap and counted failures, the Sobol' path, the cache, the verdict rules."""

import json
import math

import numpy as np
import pytest

from softgrasp import paper, verdict
from softgrasp import parallel as ex
from softgrasp.grasp import matrix
from softgrasp.rig import experiments as exp
from softgrasp.studies import pressure_scan, reduction, rig_factors, rules, sobol

MASSES = [0.1, 0.3, 0.6]


@pytest.fixture(scope="module")
def sized_runs():
    setup = exp.sphere_setup(exp.make_finger("sized"))
    return setup, {s: exp.run(setup, MASSES, 24, s) for s in (1, 2)}


def test_bootstrap_interval_contains_the_mean_and_narrows_with_more_trials(sized_runs):
    setup, runs = sized_runs
    few = {p: runs[1][p][:8] for p in ("optimal", "random")}
    b_few = reduction.bootstrap(few, 1000, seed=3)
    b_all = reduction.bootstrap(reduction.pool(runs.values()), 1000, seed=3)
    for b in (b_few, b_all):
        lo, hi = b["ci"]
        assert lo <= b["estimate"] <= hi
    assert b_all["ci"][1] - b_all["ci"][0] < b_few["ci"][1] - b_few["ci"][0]
    assert b_all["sd"] < b_few["sd"]


def test_the_point_estimate_is_the_fig15b_tables(sized_runs):
    _, runs = sized_runs
    assert reduction.bootstrap(runs[1], 50)["estimate"] == pytest.approx(exp.table(runs[1])["mean_reduction_pct"])


def test_bootstrap_is_reproducible(sized_runs):
    _, runs = sized_runs
    assert reduction.bootstrap(runs[1], 200, seed=5) == reduction.bootstrap(runs[1], 200, seed=5)


def _trials(values):
    return [{"recorded": list(v)} for v in values]


def test_censored_equals_held_only_when_every_trial_holds():
    rng = np.random.default_rng(0)
    o, r = rng.uniform(30e3, 60e3, (20, 3)), rng.uniform(40e3, 90e3, (20, 3))
    res = {"optimal": _trials(o), "random": _trials(r)}
    c = reduction.censored_reduction(res, 100e3)
    assert c["mean_reduction_censored_pct"] == pytest.approx(float(reduction.reduction_of(o, r)))
    assert c["lower_bound"] and c["held_fraction_random"] == [1.0, 1.0, 1.0]


def test_counting_failures_at_the_limit_raises_the_random_mean():
    o = [[50e3]] * 4
    r = [[60e3], [70e3], [None], [None]]
    res = {"optimal": _trials(o), "random": _trials(r)}
    held = float(reduction.reduction_of(reduction.pressures(res["optimal"]), reduction.pressures(res["random"])))
    c = reduction.censored_reduction(res, 100e3)
    assert held == pytest.approx(100 * (65 - 50) / 65)
    assert c["mean_reduction_censored_pct"] == pytest.approx(100 * (82.5 - 50) / 82.5)
    assert c["mean_reduction_censored_pct"] > held and c["held_fraction_random"] == [0.5]


def test_summary_reports_every_seed(sized_runs):
    setup, runs = sized_runs
    s = reduction.summary(runs, setup.p_max, resamples=200)
    assert set(s["per_seed_pct"]) == {"1", "2"} and s["trials_per_seed"] == 24
    assert s["ci95_pct"][0] <= s["mean_reduction_pct"] <= s["ci95_pct"][1]
    assert s["mean_reduction_censored_pct"] >= s["mean_reduction_pct"] - 1e-9 or not s["censored_is_lower_bound"]


# ------------------------------------------------------------------ Sobol'

ISHIGAMI_N = 4096
ISHIGAMI_TOL = 0.05
"""Absolute tolerance on every index with N = 4096 (20480 evaluations), fixed before the run: SALib's 95 %
bootstrap half-widths there are 0.01-0.045 (the total index of x1 is the noisiest), so each closed form should
lie within about one half-width of its estimate."""


@pytest.mark.parametrize("workers", [0, 2])
def test_sobol_indices_of_ishigami_match_the_closed_form(workers):
    with ex.executor(workers=workers) as pool:
        out = sobol.study(sobol.ishigami, sobol.ISHIGAMI, ISHIGAMI_N, seed=1, pool=pool, block=2048)
    exact = sobol.ishigami_indices()
    got = out["indices"]["y"]
    for name, e in exact.items():
        for k in ("S1", "ST"):
            assert got[name][k] == pytest.approx(e[k], abs=ISHIGAMI_TOL), (name, k)
            assert got[name][f"{k}_conf"] < ISHIGAMI_TOL
    assert out["n_evaluations"] == ISHIGAMI_N * 5 and out["n_samples"] == ISHIGAMI_N


def test_sobol_is_reproducible_and_the_design_independent_of_the_pool():
    a = sobol.study(sobol.ishigami, sobol.ISHIGAMI, 64, seed=4, block=7)
    b = sobol.study(sobol.ishigami, sobol.ISHIGAMI, 64, seed=4, block=64)
    assert a["indices"] == b["indices"]


def _ishigami_and_a_count(rows):
    """Ishigami's function and, beside it, a count column (1 where x1 > 0)."""
    return np.column_stack([sobol.ishigami(rows), np.asarray(rows)[:, 0] > 0])


def test_a_count_column_is_summed_not_analysed_and_the_indices_stay_the_same():
    plain = sobol.study(sobol.ishigami, sobol.ISHIGAMI, 64, seed=4, block=64)
    both = sobol.study(_ishigami_and_a_count, sobol.ISHIGAMI, 64, seed=4, block=64, counts=("positive_x1",))
    X = sobol.sample(sobol.ISHIGAMI, 64, 4)
    assert both["indices"] == plain["indices"] and both["y"] == plain["y"]
    assert both["positive_x1"] == int(np.sum(X[:, 0] > 0))
    with pytest.raises(ValueError, match="outputs must name every column"):
        sobol.study(_ishigami_and_a_count, sobol.ISHIGAMI, 8, seed=4)  # the count column not named


def test_sobol_refuses_bad_sizes_and_missing_values():
    with pytest.raises(ValueError, match="samples must be a power of two"):
        sobol.sample(sobol.ISHIGAMI, 100, 0)
    with pytest.raises(ValueError, match="y must be finite"):
        sobol.indices(sobol.ISHIGAMI, np.full(5 * 8, np.nan), 0)


def test_the_rig_study_runs_through_the_same_path(tmp_path):
    out = rig_factors.study(4, 1, 1, masses=(0.1, 0.3), cache_dir=tmp_path)
    assert set(out["indices"]) == set(rig_factors.OUTPUTS)
    assert set(out["indices"]["mean_reduction_pct"]) == set(rig_factors.NAMES)
    assert out["n_evaluations"] == 4 * (len(rig_factors.FACTORS) + 2) and not out["cached"]
    again = rig_factors.study(4, 1, 1, masses=(0.1, 0.3), cache_dir=tmp_path)
    assert again["cached"] and again["indices"] == out["indices"]


def test_the_rig_model_gives_no_reduction_without_random_displacement():
    x = {"random offset": 0.0, "random height": 0.0, "random yaw": 0.0, "position error": 0.0, "yaw error": 0.0,
         "mu spread": 0.0, "sensor noise": 0.0}  # nothing random left: both positions are the same trial
    held, cens = rig_factors.reduction(x, (0.1, 0.3), 3, 1)
    assert held == pytest.approx(0.0, abs=1e-9) and cens == pytest.approx(0.0, abs=1e-9)


# ------------------------------------------------------------------ verdict rules

A = 0.054


def _table2():
    return (np.radians(np.array(v)) for v in paper.table2())


def test_t2_is_optimum_tolerance_comes_from_the_printed_rounding():
    a2, b2 = _table2()
    ring = (np.full(4, a2[0]), b2[0] + np.arange(4) * math.pi / 2)  # the square on alpha = 91.65 deg
    tol = rules.rounding_loss(*ring, A)
    assert 0 < tol < 2e-5  # 0.005 deg costs eta a few parts in a million
    e_t2, e_opt = float(matrix.eta(a2, b2, A)), float(matrix.eta(*ring, A))
    assert rules.table_is_optimum(e_t2, e_opt, 1e-3)  # the old tolerance let Table 2 pass
    assert not rules.table_is_optimum(e_t2, e_opt, tol)  # 1.5e-4 short: more than its rounding explains
    assert rules.table_is_optimum(e_opt * (1 - 0.5 * tol), e_opt, tol)


def test_an_aligned_comparison_is_consistent_not_conditional():
    e = rules.aligned_entry("t2-beta-absolute", ours="47.34, ...", agrees=True,
                            aligned_to="our optimum turned about z onto Table 2's beta_1", tolerance="2 deg")
    assert e["verdict"] == "consistent" and e["basis"] == "construction"
    old = verdict.judge("t2-beta-absolute", ours="47.34, ...", agrees=True, basis="assumption",
                        assumption="turned onto beta_1, and the search bound")
    assert old["verdict"] == "conditional"  # the old entry counted the aligned agreement as a finding


def test_fatigue_note_shows_the_result_without_the_assumption():
    note = rules.alternatives_note(0.508, {"contacts over 90-180 deg": -0.056, "Table 2 +-25 deg": 0.15})
    assert "Table 2 needs 5.6 % more force" in note and "Table 2 needs 15.0 % less force" in note
    assert "turns under contacts over 90-180 deg" in note


def test_scattered_grasps_keep_alpha_and_jitter_beta():
    a2, b2 = _table2()
    a, b = rules.scattered_grasps(a2, b2, 500, math.radians(25), seed=1)
    assert np.all(a == a2) and np.all(np.abs(b - b2) <= math.radians(25)) and np.ptp(b - b2) > math.radians(40)


def test_rank_with_failures_ranks_the_non_holders_worst():
    eta = np.array([1.0, 2.0, 3.0, 4.0])
    force = np.array([4.0, 3.0, 2.0, np.inf])  # the largest eta cannot hold
    assert rules.rank_with_failures(eta, force) < 0.5
    assert rules.beating_share(force, 2.5) == (1, 3)  # one of the three that hold
    assert np.mean(force < 2.5) == 0.25  # the old share counted the grasp that cannot hold as a grasp


def test_lift_threshold_is_cot_alpha():
    assert rules.lift_threshold(math.radians(60)) == pytest.approx(1 / math.sqrt(3))


def test_pressure_scan_spans_both_sides_and_the_rule_follows_it():
    f = exp.make_finger("sized")
    scan = pressure_scan.pressure_scan(f, 0.3, 0.5, np.radians(np.arange(80.0, 100.01, 1.0)))
    assert pressure_scan.spans_both_sides(scan) and scan["optimal_alpha_deg"]["eta"] == pytest.approx(90.0)
    p = dict(zip(scan["alpha_deg"], scan["pressure_kpa"]))
    assert p[85.0] < p[90.0]  # the pressure still falls below the equator's 90 deg
    old = np.radians(np.arange(90.0, 100.01, 1.0))  # the old scan started at the eta optimum
    assert pressure_scan.agreement(pressure_scan.pressure_scan(f, 0.3, 0.5, old))
    assert not pressure_scan.agreement(scan)
    assert "do not agree" in pressure_scan.sentence(scan)


def test_the_bound_text_names_where_the_optimal_position_failed():
    from softgrasp.studies import report  # noqa: PLC0415

    s = {"censored_is_lower_bound": False, "held_fraction_optimal": [1.0, 0.994]}
    assert "0.6 % of the trials at 600 g" in report.bound_text(s, [100, 600])
    assert "lower bound" in report.bound_text({"censored_is_lower_bound": True}, [100, 600])


def test_a_dask_cluster_gives_the_same_indices():
    from distributed import Client, LocalCluster

    ref = sobol.study(sobol.ishigami, sobol.ISHIGAMI, 64, seed=2, block=32)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster, \
            Client(cluster) as client, ex.executor(client=client) as pool:
        out = sobol.study(sobol.ishigami, sobol.ISHIGAMI, 64, seed=2, pool=pool, block=32)
    assert out["indices"] == ref["indices"]
