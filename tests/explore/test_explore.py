"""The grasp explorer without a browser: set the widgets' values, check the outputs' physics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softgrasp import paper, validate
from softgrasp.explore import model as explore
from softgrasp.explore import static as explore_static
from softgrasp.explore import widgets
from softgrasp.grasp import force, matrix
from softgrasp.studies import report

A = 0.054
G = paper.G_EARTH


@pytest.fixture(scope="module")
def ex():
    return widgets.Explorer()


def test_symmetric_layout_is_evenly_spaced_at_90_degrees():
    a, b = explore.symmetric_layout(4, math.radians(91.65), math.pi / 2)
    assert np.allclose(a, math.radians(91.65))
    assert np.allclose(np.degrees(b), [-135, -45, 45, 135])
    with pytest.raises(ValueError, match="spread must be"):
        explore.symmetric_layout(4, 1.0, math.radians(200))


def test_moving_the_tilt_slider_gives_the_package_values(ex):
    ex.layout.value = "symmetric"
    ex.mass.value, ex.mu.value = 200.0, 0.6
    ex.tilt.value = 97.5
    a, b = explore.symmetric_layout(4, math.radians(97.5), math.radians(ex.spread.value))
    out = ex.outcome
    assert out.message == ""
    assert out.eta == pytest.approx(float(matrix.eta(a, b, A)), rel=1e-12)
    assert out.min_force == pytest.approx(force.min_grasp_force(a, b, A, 0.2, 0.6).max_normal_force, rel=1e-9)
    assert 'id="sg-eta"' in ex.summary.value and f"{out.eta:.6g}" in ex.summary.value
    assert ex.view.value[:8] == b"\x89PNG\r\n\x1a\n"


def test_equatorial_square_reaches_the_closed_form_optimum_and_the_friction_limit(ex):
    with ex.hold():
        ex.layout.value = "symmetric"
        ex.tilt.value, ex.spread.value = 90.0, 90.0
        ex.mass.value, ex.mu.value = 300.0, 0.5
    out = ex.outcome
    assert out.eta == pytest.approx(matrix.eta_optimum(4, A, hemisphere=True), rel=1e-9)  # 32 A^3
    # equatorial contacts hold the weight by friction alone: 4 mu N = m g
    assert out.min_force == pytest.approx(0.3 * G / (4 * 0.5), rel=1e-6)


def test_pressures_are_the_finger_models_and_invert_to_the_contact_forces():
    out = explore.evaluate(explore.Settings(tilt=math.radians(95), mass=0.1, mu=0.8))
    assert out.holds and np.all(np.isfinite(out.pressures))
    model = explore.default_finger()
    back = model.contact_force(out.pressures, A, out.alpha)
    assert np.allclose(back, out.normal_forces, rtol=1e-9, atol=1e-12)
    assert out.pressure == pytest.approx(out.pressures.max())


def test_the_force_scales_with_the_mass_and_eta_ignores_it():
    light = explore.evaluate(explore.Settings(tilt=math.radians(100), mass=0.1))
    heavy = explore.evaluate(explore.Settings(tilt=math.radians(100), mass=0.3))
    assert heavy.min_force == pytest.approx(3 * light.min_force, rel=1e-7)
    assert heavy.eta == light.eta


def test_eta_and_force_do_not_change_when_the_grasp_turns_about_z():
    a = tuple(np.radians([95, 100, 92, 110]))
    b = np.radians([10, 100, 200, 290])
    one = explore.evaluate(explore.Settings(layout="free", alpha=a, beta=tuple(b), mass=0.1))
    turned = explore.evaluate(explore.Settings(layout="free", alpha=a, beta=tuple(b + 0.7), mass=0.1))
    assert turned.eta == pytest.approx(one.eta, rel=1e-10)
    assert turned.min_force == pytest.approx(one.min_force, rel=1e-6)


def test_a_force_beyond_the_finger_is_unreachable_not_an_error():
    out = explore.evaluate(explore.Settings(tilt=math.radians(100), mass=0.6, mu=0.3))
    assert out.feasible and not out.holds
    assert np.all(np.isnan(out.pressures)) and math.isnan(out.pressure)
    assert "force must be <=" in out.reasons[0]
    assert "unreachable" in explore.summary_html(out)


def test_contacts_above_the_equator_do_not_hold(ex):
    ex.layout.value = "symmetric"
    ex.tilt.value = 60.0
    assert not ex.outcome.feasible and not ex.outcome.holds
    assert "infeasible" in ex.summary.value


@pytest.mark.parametrize("name, value, expected", [
    ("radius", -5.0, "radius must be"),
    ("mass", -1.0, "mass must be"),
    ("shape", "cylinder", "shape must be 'sphere'"),
])
def test_an_invalid_input_shows_one_line_in_the_page(ex, name, value, expected):
    good = getattr(ex, name).value
    getattr(ex, name).value = value
    try:
        assert expected in ex.outcome.message and "\n" not in ex.outcome.message
        assert 'id="sg-message"' in ex.summary.value and expected in ex.summary.value
        assert ex.view.layout.display == "none"
    finally:
        getattr(ex, name).value = good
    assert ex.outcome.message == ""


def test_free_layout_starts_where_the_symmetric_one_was(ex):
    with ex.hold():
        ex.layout.value = "symmetric"
        ex.tilt.value, ex.spread.value = 100.0, 80.0
    before = ex.outcome.eta
    ex.layout.value = "free"
    assert ex.outcome.eta == pytest.approx(before, rel=1e-6)
    ex.alphas[0].value = 120.0
    assert ex.outcome.alpha[0] == pytest.approx(math.radians(120.0))
    ex.layout.value = "symmetric"


def test_optimise_moves_the_controls_to_the_equatorial_square():
    e = widgets.Explorer()
    out = e.optimise()
    assert e.layout.value == "free"
    assert e.progress.value == e.progress.max > 2
    assert out.eta == pytest.approx(matrix.eta_optimum(4, A, hemisphere=True), rel=1e-6)
    assert np.allclose([s.value for s in e.alphas[:4]], 90.0, atol=0.01)


def test_the_static_page_values_are_the_live_values_at_grid_points():
    data = explore_static.grid(quick=True)
    for tilt, spread, mu, mass in ((90, 90, 0.5, 0.3), (105, 75, 0.75, 0.2), (135, 60, 1.0, 0.05)):
        got = explore_static.lookup(data, tilt, spread, mu, mass)
        live = explore.evaluate(explore.Settings(tilt=math.radians(got["tilt"]), spread=math.radians(got["spread"]),
                                                 mu=got["mu"], mass=mass))
        assert got["eta"] == pytest.approx(live.eta, rel=1e-9)
        assert got["force"] == pytest.approx(live.min_force, rel=1e-5)
        if live.holds:
            assert got["pressure"] == pytest.approx(live.pressure, rel=1e-5)
        else:
            assert math.isnan(got["pressure"]) or not np.all(np.isfinite(live.pressures))
    html = explore_static.page_html(data)
    assert "../_static/vendor/plotly/plotly.min.js" in html and "http" not in html
    text = explore_static.grid_sentence(data)
    n = len(data["tilt"]) * len(data["spread"]) * len(data["mu"])
    assert f"({n} force problems)" in text and "softgrasp.explore.static.grid" in text
    assert all(len(line) <= report.LINE_WIDTH for line in text.splitlines())


def test_the_static_pressure_line_is_the_finger_model():
    line = explore_static.finger_line(math.radians(100))
    model = explore.default_finger()
    for F in (0.05, 0.3, 0.9 * line["fmax"]):
        assert explore_static.required_pressure(F, line) == pytest.approx(
            float(model.pressure_for_force(F, A, math.radians(100))), rel=1e-9)
    assert math.isnan(explore_static.required_pressure(1.01 * line["fmax"], line))
    assert explore_static.finger_line(math.radians(60))["p0"] is None  # above the equator


def test_the_explorer_opens_on_table2s_grasp_that_holds_its_300_g():
    s = explore.Settings()
    assert s.mass == pytest.approx(0.3) and math.degrees(s.tilt) == pytest.approx(91.65)
    out = explore.evaluate(s)
    assert out.holds and out.feasible and np.all(np.isfinite(out.pressures))
    assert out.pressure <= explore.default_finger().max_pressure
    text = explore.summary_text(out)
    assert f"minimum grasp force = {out.min_force:.4f} N" in " ".join(text.split())
    assert all(len(line) <= report.LINE_WIDTH for line in text.splitlines())
    assert "infeasible" in explore.summary_text(explore.evaluate(explore.Settings(tilt=math.radians(30))))
