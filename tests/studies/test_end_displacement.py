"""The end-displacement chapter's study: y larger than x in the stated frame, never negative."""

import numpy as np
import pytest

from softgrasp.studies import end_displacement as ed
from softgrasp.studies import report


@pytest.fixture(scope="module")
def d():
    return ed.displacements("paper", "step", [25.0, 45.0, 65.0, 75.0, 80.0], 80.0, 5.0, 41)


def test_the_end_moves_sideways_more_than_along_the_finger(d):
    assert np.all(d["yp"] > 0) and np.all(d["xp"] < 0)  # towards the bending side, drawn back along it
    for p, theta, x, y, ratio in ed.rows(d):
        assert ratio == pytest.approx(abs(y / x)) and ratio > 1
        assert abs(x) / abs(y) == pytest.approx(np.radians(theta) / 3, rel=0.1)  # |x|/|y| ~ theta / 3
    swapped = ed.rows(d, swapped=True)
    assert all(r[3] < 1 for r in swapped)


def test_the_drawn_arcs_end_where_the_end_displacement_is(d):
    arcs, dev = ed.trajectory_check(d)
    assert arcs.shape[0] == len(d["P"]) and dev < 1e-9  # two routes to the same end (m)
    text = ed.trajectory_sentence(dev)
    assert f"{dev:.1e} m." in text and all(len(line) <= report.LINE_WIDTH for line in text.splitlines())


def test_the_equal_bend_solves_its_equation():
    t = ed.equal_bend()
    assert t - np.sin(t) == pytest.approx(1 - np.cos(t)) and 2.0 < t < 2.5
    # the constant-curvature end: x = (sin t - t) L / t, y = (1 - cos t) L / t, equal in size at t


def test_the_claims(d):
    claims = {c["id"]: c for c in ed.claims(d)}
    assert claims["end-y-smaller-than-x"]["verdict"] == "differs"
    assert claims["end-y-negative-start"]["verdict"] == "differs"  # y never negative in the model
    assert "holds at every pressure" in claims["end-y-smaller-than-x"]["note"]
    extra = ed.extra(d)
    assert extra["swapped_axes_claim_holds"] is True and extra["min_y_start_mm"] > 0
    assert all(len(line) <= report.LINE_WIDTH for line in ed.findings(d).splitlines())
    with pytest.raises(ValueError, match="p_start_kpa"):
        ed.displacements("paper", "step", [25.0], 80.0, -1.0, 11)
