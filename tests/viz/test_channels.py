"""The channel chapter's figures keep the book's style (7.5 in wide at most, no text below 9 pt)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from softgrasp.studies import channel_report as report  # noqa: E402
from softgrasp.studies import channels  # noqa: E402
from softgrasp.viz import channels as figures  # noqa: E402
from softgrasp.viz import fem, style  # noqa: E402


@pytest.fixture(scope="module")
def quick():
    runs = channels.collect(True, workers=0, progress=False)
    return runs, report.digest(runs, True)


def test_every_channel_figure_fits_the_text_column(quick):
    runs, d = quick
    vmax = fem.stress_scale(runs["channels"])
    made = [figures.profiles(), figures.sections(d["sw"], vmax, "{channel}", "{channel}: not reached"),
            figures.pressure_curves(runs), figures.convergence(d), figures.open_channel(channels.FEED_CHANNEL),
            figures.calibration(d, d["sw"]["step"], d["ps"]["step"]), figures.blocked(d), figures.mullins(runs["mullins"], 45e3)]
    for fig in made:
        assert style.check(fig) == []
        plt.close(fig)


def test_the_sections_figure_says_which_runs_did_not_reach_their_load(quick):
    runs, _ = quick
    gone = {"step": {**runs["channels"][0], "fields": []}}
    fig = figures.sections(gone, 1.0, "{channel}", "{channel}: not reached")
    assert fig.axes[0].get_title() == "step: not reached"
    plt.close(fig)
