"""The finite-element runs and their cache: the same result again, never stale, healed when damaged."""

import concurrent.futures as cf
import json

from softgrasp.fem import sweep
from softgrasp.fem.case import Case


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
        res = sweep.sweep(cases, cache_dir=tmp_path, pool=ex, progress=False)
    assert [r["rows"][0]["channel"] for r in res] == ["ramp", "step"]


def test_a_damaged_cache_record_is_recomputed_and_equals_the_clean_result(tmp_path, capsys):
    a = Case(pressures=(1e3,), quick=True)
    clean = sweep.run_cached(a, tmp_path)
    path = sweep.cache_path(a, tmp_path)
    path.write_text(path.read_text().replace('"reached": true', '"reached": false', 1))  # edited, still valid JSON
    healed = sweep.run_cached(a, tmp_path)
    assert not healed["cached"] and healed["rows"] == json.loads(json.dumps(clean["rows"]))
    assert "unusable" in capsys.readouterr().err
    assert sweep.run_cached(a, tmp_path)["cached"]  # and the rewritten record verifies again


def test_sweep_reports_load_steps_from_its_workers(tmp_path):
    cases = [Case(channel=c, pressures=(1e3,), quick=True, units=1) for c in ("ramp", "step")]
    with cf.ThreadPoolExecutor(2) as ex:
        res = sweep.sweep(cases, cache_dir=tmp_path, pool=ex, progress=True, step_progress=True)
    assert [r["rows"][0]["channel"] for r in res] == ["ramp", "step"]
    again = sweep.sweep(cases, cache_dir=tmp_path, workers=0, progress=True, step_progress=True)  # cached, in process
    assert all(r["cached"] for r in again) and again[1]["rows"] == json.loads(json.dumps(res[1]["rows"]))
