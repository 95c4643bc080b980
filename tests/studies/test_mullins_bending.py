"""The bending-angle chapter's study: Mullins softening bends further, the roof-fibre stress, the channels."""

import numpy as np
import pytest

from softgrasp.studies import mullins_bending as mb
from softgrasp.studies import report

P = np.array([25.0, 45.0, 65.0, 75.0, 80.0]) * 1e3  # the paper's pressures (Pa)


@pytest.fixture(scope="module")
def fingers():
    return mb.fingers("paper", 80e3, 2.0, 2.0e3, 0.1)


def test_the_softened_finger_bends_further_most_at_low_pressure(fingers):
    rows = mb.angle_rows(fingers, P, 30e3)
    ratios = [r[4] for r in rows[:-1]]
    assert all(r[2] > r[1] > 0 for r in rows)  # with > without > 0 deg
    assert all(np.diff(ratios) < 0)  # the ratio falls towards the preconditioning pressure
    assert rows[-1][0] == "30 (Fig. 5)" and rows[-1][3] == pytest.approx(rows[-1][2] - rows[-1][1])


def test_the_fibre_history_reloads_below_the_virgin_curve_and_rejoins_it(fingers):
    h = mb.fibre_history(fingers, 30e3, quick=True)
    s, seg = h["stress"], h["segments"]
    first, reload = s[seg[0]:seg[1]], s[seg[2] - 1:seg[3]]
    assert np.all(reload[1:-1] < first[1:-1] + 1e-9) and reload[-1] == pytest.approx(first[-1], rel=1e-9)
    assert np.all(np.diff(s[seg[3]:]) > 0)  # beyond: virgin loading again, rising
    assert 1.0 < h["stretch_mullins"] < h["stretch_pre"]


def test_the_stress_at_30_kpa_is_far_below_fig5_and_larger_when_softened(fingers):
    s = mb.stress_at(fingers, 30e3)
    assert s["paper"] == {"without": 0.1498, "with": 0.1752}  # MPa, Section 2.2
    assert s["cauchy"]["with"] > s["cauchy"]["without"]
    assert s["cauchy"]["without"] < 0.5 * s["paper"]["without"]  # a beam-fibre stress, not an FE peak
    assert s["nominal"]["without"] < s["cauchy"]["without"]  # stretched fibre: nominal < Cauchy
    rows = mb.stress_rows(s)
    assert rows[-1][1] == pytest.approx(0.1752 / 0.1498)


def test_the_channel_ranking_follows_the_bend(fingers):
    rank = mb.channel_ranking(mb.channel_models("paper"), P)
    assert rank["most_bending"] == "step" and rank["step_bends_most"] and rank["least_stress"] == "ramp"
    assert not rank["step_least_stress"]  # the stress follows the bend: the step is the most stressed
    per = list(rank["per_degree"].values())
    assert max(per) / min(per) == pytest.approx(1.0, rel=0.05)  # the same stress at the same bend
    assert all(len(line) <= report.LINE_WIDTH for line in mb.ranking_sentences(rank).splitlines())


def test_the_claims_and_the_curve_points(fingers):
    assert mb.curve_points(True, 161) == 21 and mb.curve_points(False, 161) == 161
    with pytest.raises(ValueError, match="n_pressure"):
        mb.curve_points(False, 2)
    s, rank = mb.stress_at(fingers, 30e3), mb.channel_ranking(mb.channel_models("paper"), P)
    claims = {c["id"]: c for c in mb.claims(fingers, s, rank, list(P / 1e3), 30.0, 80.0, 21, 0.2, (2.0, 2e3, 0.1))}
    assert claims["mullins-stress-without"]["verdict"] == "differs"
    assert claims["mullins-bends-more"]["verdict"] == "consistent"
    assert claims["bending-increases"]["verdict"] == "consistent"
    assert "[25.0, 45.0, 65.0, 75.0, 80.0] kPa" in claims["analytic-step-most-bending"]["tolerance"]
    extra = mb.extra(fingers, s, rank, P)
    assert extra["channels_analytical"]["most_bending"] == "step"
