"""``softgrasp fem``: JSON rows, VTU output, bad input."""

import json

import pytest

from softgrasp.cli import main
from softgrasp.fem import budget, solid_cache, sweep
from softgrasp.cli import fem as cli_fem


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setattr(sweep, "GENERATED", tmp_path / "generated")
    return tmp_path / "generated"


def test_json_rows_and_vtu(cache, tmp_path, capsys):
    assert main(["fem", "--channel", "step", "--pressure-kpa", "0", "2", "--quick", "--json", "--workers", "0",
                 "--vtu", str(tmp_path / "vtu")]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [r["pressure_kpa"] for r in out["rows"]] == [0.0, 2.0]
    keys = {"channel", "pressure_kpa", "bending_angle_deg", "tip_x_mm", "tip_y_mm", "max_von_mises_mpa",
            "stress_mpa", "newton_iterations"}
    assert keys <= set(out["rows"][0])
    zero, two = out["rows"]
    assert zero["bending_angle_deg"] == 0.0 and two["bending_angle_deg"] > 0 and two["tip_y_mm"] > 0
    assert len(list((tmp_path / "vtu").glob("*.vtu"))) == 2
    assert len(list(cache.glob("*.json"))) == 1


@pytest.mark.parametrize("argv, flag", [(["--pressure-kpa", "-1"], "--pressure-kpa"),
                                        (["--pressure-kpa", "50", "20"], "--pressure-kpa"),
                                        (["--mesh-size-mm", "0"], "--mesh-size-mm"),
                                        (["--channel", "zigzag"], "--channel"),
                                        (["--workers", "-1"], "--workers")])
def test_bad_input_exits_2_naming_the_flag(argv, flag, capsys, cache):
    with pytest.raises(SystemExit) as exc:
        main(["fem", "--quick"] + argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert flag in err and len(err.strip().splitlines()) == 1


def test_the_flags_are_the_packages_parameters_renamed():
    assert {c for c in cli_fem.CHOICES} == {"step", "sine", "ramp", "all"}


@pytest.mark.parametrize("argv, message", [
    (["--section", "solid"], "--section"),
    (["--units", "0"], "--units must be"),
    (["--units", "11"], "--units must be"),
    (["--vtu", ""], "--vtu must be a directory path"),
    (["--mesh-size-mm", "0.1"], "--mesh-size-mm must be in [0.2, 3] mm"),
])
def test_new_flags_refuse_bad_input_naming_the_flag(argv, message, capsys, cache):
    with pytest.raises(SystemExit) as exc:
        main(["fem", "--quick", "--pressure-kpa", "1"] + argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not cache.exists() or not list(cache.glob("*.json"))  # refused before any work


def test_vtu_under_a_file_or_where_it_cannot_be_made_is_refused_before_any_work(tmp_path, capsys, cache):
    afile = tmp_path / "a-file"
    afile.write_text("x")
    for target in (afile, afile / "sub", "/proc/softgrasp-vtu"):
        with pytest.raises(SystemExit) as exc:
            main(["fem", "--quick", "--pressure-kpa", "1", "--channel", "step", "--vtu", str(target)])
        assert exc.value.code == 2
        err = capsys.readouterr().err
        assert "--vtu must be a" in err and len(err.strip().splitlines()) == 1
    assert not cache.exists() or not list(cache.glob("*.json"))


def test_a_mesh_too_fine_for_the_machine_is_refused_with_an_estimate(capsys, cache, monkeypatch):
    monkeypatch.setattr(budget, "MEMORY_FRACTION", 1e-3)  # a machine with a few tens of MB to spare
    with pytest.raises(SystemExit) as exc:
        main(["fem", "--channel", "step", "--mesh-size-mm", "1", "--pressure-kpa", "1"])
    assert exc.value.code == 2
    assert "--mesh-size-mm must be >=" in capsys.readouterr().err


def test_json_rows_carry_the_section_both_angles_and_the_contact(cache, capsys):
    assert main(["fem", "--channel", "step", "--units", "2", "--section", "plane-strain", "--pressure-kpa", "5",
                 "--quick", "--json", "--workers", "0"]) == 0
    out = json.loads(capsys.readouterr().out)
    row = out["rows"][0]
    assert {"section", "bending_angle_chord_deg", "min_gap_mm", "contact"} <= set(row)
    assert row["section"] == "plane-strain" and out["units"] == 2 and row["contact"] is True
    assert row["min_gap_mm"] >= -0.01 and 0 < row["bending_angle_chord_deg"] < row["bending_angle_deg"]


def test_3d_mesh_too_fine_for_the_machine_is_refused_with_an_estimate(capsys, cache):
    """``--section 3d`` with a mesh that would not fit in memory: exit 2 before any work, naming --mesh-size-mm."""
    with pytest.raises(SystemExit) as exc:
        main(["fem", "--section", "3d", "--units", "3", "--channel", "step", "--mesh-size-mm", "0.2",
              "--pressure-kpa", "5"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "--mesh-size-mm" in err and "GiB" in err and "degrees of freedom" in err
    assert len(err.strip().splitlines()) == 1


def test_3d_quick_run_gives_the_2d_rows_keys(tmp_path, capsys, monkeypatch):
    """A tiny quick 3D run (1 unit, 1 kPa): the JSON rows carry the 2D rows' keys and the 3D ones, cached."""
    monkeypatch.setattr(solid_cache, "GENERATED", tmp_path / "generated")
    assert main(["fem", "--section", "3d", "--channel", "step", "--quick", "--pressure-kpa", "1", "--json",
                 "--vtu", str(tmp_path / "vtu")]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["section"] == "3d" and out["units"] == 1 and out["mesh_size_mm"] == 2.5
    row = out["rows"][0]
    assert set(cli_fem.ROW_KEYS) | set(cli_fem.SOLID_KEYS) == set(row)
    assert row["section"] == "3d" and row["reached"] and row["bending_angle_deg"] > 0
    assert row["bending_angle_chord_deg"] > 0 and row["min_gap_mm"] > 0 and row["contact"] is False
    assert len(list((tmp_path / "generated").glob("fem3d-step-u1-*.json"))) == 1
    assert len(list((tmp_path / "vtu").glob("fem3d-step-u1-*.vtu"))) == 1
