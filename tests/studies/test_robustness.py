"""The sensitivity chapter's study: the variants' sign, the scans' optima, the sentences fit the page."""

import numpy as np
import pytest

from softgrasp.rig import experiments
from softgrasp.studies import report, robustness


def test_the_scans_find_three_different_optima():
    scan, opt = robustness.scans(experiments.make_finger("sized"), 300.0, 0.5, [78.0, 110.0], 0.5, quick=True)
    assert scan["step_deg"] == pytest.approx(2.0)  # quick: the coarser step
    a = scan["optimal_alpha_deg"]
    assert a["eta"] == pytest.approx(90.0, abs=2.0)  # eta is best at the equator for four equal contacts
    rows = robustness.scan_rows(scan, opt)
    assert rows[0][1] == a["eta"] and rows[1][2] is None
    assert all(len(line) <= report.LINE_WIDTH for line in robustness.scan_sentence(scan).splitlines())
    with pytest.raises(ValueError, match="scan_mass_g"):
        robustness.scans(experiments.make_finger("sized"), -1.0, 0.5, [78.0, 110.0], 0.5, quick=True)


def test_the_claims_and_sentences_from_variant_rows():
    rows = [dict(variant="baseline", mean_reduction_pct=14.0, masses_compared=6, held_optimal=1.0, held_random=0.9),
            dict(variant="mu = 0.3", mean_reduction_pct=-2.0, masses_compared=3, held_optimal=0.5, held_random=0.4),
            dict(variant="default (weak) finger", mean_reduction_pct=None, masses_compared=0, held_optimal=0.0,
                 held_random=0.0)]
    text = robustness.variant_sentences(dict(rows=rows, n_trials=4), {})
    assert "-2.00 % to 14.00 %" in text and "does NOT need less pressure on average in: mu = 0.3" in text
    assert all(len(line) <= report.LINE_WIDTH for line in text.splitlines())
    assert robustness.variant_rows(rows)[1] == ["mu = 0.3", -2.0, 3, 0.5, 0.4]
    scan, opt = robustness.scans(experiments.make_finger("sized"), 300.0, 0.5, [78.0, 110.0], 0.5, quick=True)
    claims = {c["id"]: c for c in robustness.claims(rows, scan, opt)}
    assert claims["rig-reduction-robust"]["verdict"] == "differs"  # one variant turns the sign
    assert "1 variant(s) held no mass" in claims["rig-reduction-robust"]["note"]
    assert np.isfinite(scan["lowest_pressure_kpa"])
