"""The side walls' fitted stiffness: Brent's root on a known power law, the record, and the committed value."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softgrasp.fem import fits, solid_cache
from softgrasp.studies import side_wall_fit, solid_check


def _solid(case, angles):
    rows = [{"pressure_kpa": p / 1e3, "reached": True, "bending_angle_deg": a, "bending_angle_chord_deg": a / 2,
             "stress_mpa": 0.01 * a} for p, a in zip(case.pressures, angles)]
    mesh = {"tets": np.zeros((1, 4), int), "reference": np.zeros((4, 3)), "n_elements": 1, "n_vertices": 4,
            "dofs": 10}
    return {"rows": rows, "steps": [[p, 3] for p in case.pressures], "mesh": mesh, "fields": [], "limit_pa": None}


def test_the_fit_finds_the_stiffness_at_which_the_section_bends_like_the_solid(tmp_path, monkeypatch):
    solid_case = solid_check.solid_cases((1,))[0]
    angles = [4.0, 9.0, 13.0, 16.5, 20.0]
    solid_cache.save(solid_case, _solid(solid_case, angles), tmp_path)
    k0 = 0.05  # the section's bend falls as a power of the stiffness, through the solid's at k0

    def fake_run(case, **_):
        f = (k0 / case.side_wall_stiffness) ** 0.3
        return {"rows": [{"pressure_kpa": p / 1e3, "reached": True, "bending_angle_deg": a * f,
                          "bending_angle_chord_deg": a * f / 2, "stress_mpa": 0.02 * a}
                         for p, a in zip(case.pressures, angles)]}

    monkeypatch.setattr(side_wall_fit, "run", fake_run)
    assert "has not been fitted" in side_wall_fit.side_wall_fit(tmp_path)["sentence"]
    rec = side_wall_fit.fit(tmp_path)
    assert rec["stiffness"] == pytest.approx(k0, rel=2 * side_wall_fit.XTOL)
    assert max(abs(r["difference"]) for r in rec["rows"]) < 1e-3
    assert all(r["stress_ratio"] == pytest.approx(2.0) for r in rec["rows"])
    back = side_wall_fit.side_wall_fit(tmp_path)
    assert back["stiffness"] == pytest.approx(rec["stiffness"]) and "a fit, not derived" in back["sentence"]
    assert math.log(side_wall_fit.BRACKET[0]) < math.log(back["stiffness"]) < math.log(side_wall_fit.BRACKET[1])


def test_the_fit_needs_the_solid_finger_and_a_crossing(tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="^units: no cached 3D run of 1 unit"):
        side_wall_fit.fit(tmp_path)
    solid_case = solid_check.solid_cases((1,))[0]
    solid_cache.save(solid_case, _solid(solid_case, [1.0] * 5), tmp_path)
    monkeypatch.setattr(side_wall_fit, "run", lambda case, **_: {"rows": [
        {"pressure_kpa": p / 1e3, "reached": True, "bending_angle_deg": 2.0, "bending_angle_chord_deg": 1.0,
         "stress_mpa": 1.0} for p in case.pressures]})
    with pytest.raises(ValueError, match="^side_wall_stiffness: the section does not cross"):
        side_wall_fit.fit(tmp_path)


def test_the_committed_stiffness_is_the_recorded_fit_to_three_digits():
    rec = side_wall_fit.side_wall_fit()
    assert rec.get("stiffness") is not None, rec["sentence"]
    assert float(f"{rec['stiffness']:.3g}") == fits.SIDE_WALL_STIFFNESS
    assert rec["units"] == solid_check.FIT_UNITS and max(abs(r["difference"]) for r in rec["rows"]) < 0.3
