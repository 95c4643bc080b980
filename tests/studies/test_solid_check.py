"""The 3D check's table and the full finger's cost, read from cache records only (synthetic records here)."""

from __future__ import annotations

import numpy as np
import pytest

from softgrasp.fem import solid_cache, sweep
from softgrasp.studies import channels, solid_check


def _solid_result(case, angles):
    rows = [{"pressure_kpa": p / 1e3, "reached": True, "bending_angle_deg": a, "bending_angle_chord_deg": a / 2,
             "stress_mpa": 0.01 * a} for p, a in zip(case.pressures, angles)]
    mesh = {"tets": np.zeros((1, 4), int), "reference": np.zeros((4, 3)), "n_elements": 1, "n_vertices": 4,
            "dofs": 10000 * case.units}
    return {"rows": rows, "steps": [[p, 10] for p in case.pressures], "mesh": mesh, "fields": [],
            "limit_pa": None, "timing": {"build_s": 1.0, "path_s": 50.0 * case.units * len(case.pressures)}}


def _section_result(case, angles):
    rows = [{"pressure_kpa": p / 1e3, "reached": True, "bending_angle_deg": a, "bending_angle_chord_deg": a / 2,
             "stress_mpa": 0.01 * a} for p, a in zip(case.pressures, angles)]
    mesh = {"triangles": np.zeros((3, 1), int), "reference": np.zeros((2, 3)), "n_elements": 1, "dofs": 9}
    return {"rows": rows, "steps": [], "mesh": mesh, "fields": [], "limit_pa": None}


@pytest.fixture
def records(tmp_path):
    """3D angles 10, 20, ... deg; side walls 20 % stiffer than 3D at 2 units, 10 % elsewhere; plane strain 3x."""
    cases = solid_check.solid_cases(units=(1, 2))
    for c in cases:
        solid_cache.save(c, _solid_result(c, [10.0 * (i + 1) for i in range(len(c.pressures))]), tmp_path)
    for c in channels.study_cases(False)["check_3d_2d"]:
        if c.units > 2:
            continue
        base = np.array([10.0 * (i + 1) for i in range(len(c.pressures))])
        factor = 3.0 if c.section == "plane-strain" else (0.8 if c.units == 2 else 0.9)
        res = _section_result(c, base * factor)
        if c.units == 2 and c.section == "side-walls":
            res["rows"][-1]["reached"] = False  # not reached: not compared
        sweep.save(c, res, tmp_path)
    return tmp_path, cases


def test_the_table_compares_the_sections_at_the_pressures_all_reach(records):
    folder, cases = records
    out = solid_check.solid_table(folder, cases)
    assert {r["section"] for r in out["rows"]} == {"3d", "side-walls", "plane-strain"}
    assert set(out["rows"][0]) >= {"units", "pressure_kpa", "section", "bending_angle_deg",
                                   "bending_angle_chord_deg", "stress_mpa"}
    two = [r for r in out["rows"] if r["units"] == 2]
    assert max(r["pressure_kpa"] for r in two) == 20.0  # 25 kPa was not reached by the side walls
    assert out["largest"]["difference"] == pytest.approx(-0.2) and out["largest"]["units"] == 2
    assert out["largest_plane_strain"]["difference"] == pytest.approx(2.0)
    assert out["agrees"] is True and out["agreement"] == 0.3
    assert "at most 20 %" in out["sentence"] and "within the 30 %" in out["sentence"]
    assert out["missing"] == []


def test_a_missing_run_is_named_not_computed(records, tmp_path_factory):
    folder, cases = records
    out = solid_check.solid_table(folder, solid_check.solid_cases(units=(1, 2, 3)))
    assert out["missing"] == ["3d, 3 units", "side-walls, 3 units", "plane-strain, 3 units"]
    assert "No verified cached run for: 3d, 3 units" in out["sentence"]
    empty = solid_check.solid_table(tmp_path_factory.mktemp("empty"), cases)
    assert empty["rows"] == [] and empty["largest"] is None and empty["agrees"] is None


def test_the_torsion_cost_is_measured_from_the_timed_runs_and_read_back(records):
    folder, cases = records
    assert "has not been measured" in solid_check.torsion_cost(folder, cases)["sentence"]
    rec = solid_check.measure_torsion_cost(folder, cases)
    # s per iteration = 50 s x units / 10 iterations: linear in the dofs (10 000 per unit)
    assert rec["exponent"] == pytest.approx(1.0)
    assert rec["s_per_iteration"] == pytest.approx(5.0 * rec["dofs"] / 1e4, rel=1e-6)
    assert rec["iterations"] == pytest.approx(50 / 25 * 65)  # 10 iterations per step, 5 steps to 25 kPa
    back = solid_check.torsion_cost(folder, cases)
    assert back["wall_s"] == pytest.approx(rec["wall_s"]) and "not testable here" in back["sentence"]
    assert back["units"] == 10 and back["pressures_kpa"] == [45.0, 65.0]


def test_the_side_walls_section_bends_like_the_cached_3d_finger_within_the_agreement():
    """The committed 3D check: the fitted section against the solid on 1-3 units, the unfitted units included."""
    out = solid_check.solid_table()
    assert out["missing"] == [] and {r["units"] for r in out["rows"]} == {1, 2, 3}
    assert out["agrees"] is True and abs(out["largest"]["difference"]) <= solid_check.AGREEMENT
    assert out["largest_unfitted"]["units"] != solid_check.FIT_UNITS
    assert abs(out["largest_unfitted"]["difference"]) <= solid_check.AGREEMENT
    # the soft bound stays the soft bound: plane strain bends further than the solid at every row
    assert all(r["difference"] > 0 for r in out["rows"] if r["section"] == "plane-strain")


def test_the_mesh_sensitivity_compares_the_check_mesh_with_the_finer_one(records):
    folder, _ = records
    assert solid_check.mesh_sensitivity(1, cache_dir=folder)["missing"] == ["3d 2 mm, 1 unit"]
    fine = solid_check.solid_cases((1,), mesh_size=solid_check.FINER_MESH)[0]
    solid_cache.save(fine, _solid_result(fine, [10.5 * (i + 1) for i in range(5)]), folder)
    out = solid_check.mesh_sensitivity(1, cache_dir=folder)
    assert out["largest"]["bending_angle_deg"] == pytest.approx(0.5 / 10.5)
    assert len(out["rows"]) == 5
