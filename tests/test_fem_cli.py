"""``softgrasp fem`` and the finite-element cache: JSON rows, VTU output, bad input, a cache that is never stale."""

import concurrent.futures as cf
import json

import pytest

from softgrasp.cli import main
from softgrasp.fem import sweep
from softgrasp.fem.study import Case


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setattr(sweep, "GENERATED", tmp_path / "generated")
    return tmp_path / "generated"


def test_json_rows_and_vtu(cache, tmp_path, capsys):
    assert main(["fem", "--channel", "step", "--pressure-kpa", "0", "2", "--quick", "--json", "--workers", "1",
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
                                        (["--workers", "0"], "--workers")])
def test_bad_input_exits_2_naming_the_flag(argv, flag, capsys, cache):
    with pytest.raises(SystemExit) as exc:
        main(["fem", "--quick"] + argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert flag in err and len(err.strip().splitlines()) == 1


def test_cache_returns_the_same_result_and_a_changed_input_recomputes(tmp_path):
    a = Case(pressures=(1e3,), quick=True)
    first = sweep.run_cached(a, tmp_path)
    again = sweep.run_cached(a, tmp_path)
    assert not first["cached"] and again["cached"] and again["rows"] == json.loads(json.dumps(first["rows"]))
    for changed in (Case(pressures=(1e3,), quick=True, fillet_radius=0.2e-3), Case(pressures=(1.5e3,), quick=True),
                    Case(pressures=(1e3,), quick=True, bulk_ratio=500.0)):
        assert sweep.cache_key(changed) != sweep.cache_key(a)


def test_sweep_runs_cases_through_an_executor_in_order(tmp_path):
    cases = [Case(channel=c, pressures=(1e3,), quick=True) for c in ("ramp", "step")]
    with cf.ThreadPoolExecutor(2) as ex:
        res = sweep.sweep(cases, cache_dir=tmp_path, executor=ex, progress=False)
    assert [r["rows"][0]["channel"] for r in res] == ["ramp", "step"]
