"""The pressure-reduction chapter's study (Fig. 15b, simulated): the protocol, the pooled seeds, the claims."""

import math

import pytest

from softgrasp.studies import position_trials as pt
from softgrasp.studies import report

PARAMS = dict(masses_g=[100, 300], trials=100, seed=1, seeds=10, resamples=50, finger_name="sized", mu=0.5,
              mu_sd=0.05, offset_mm=5.0, height_mm=10.0, yaw_deg=45.0, position_error_mm=0.5, yaw_error_deg=1.0,
              pressure_step_kpa=0.5, sensor_noise_kpa=0.2, sensor_resolution_kpa=0.1, workers=0)


def test_the_protocol_is_in_si_units():
    p = pt.protocol(PARAMS)
    assert p.mu == 0.5 and p.position_error == pytest.approx(5e-4) and p.pressure_step == pytest.approx(500.0)
    assert p.yaw_error == pytest.approx(math.radians(1.0))


@pytest.fixture(scope="module")
def r():
    return pt.run(PARAMS, quick=True)


def test_the_pooled_run_and_its_tables(r):
    assert r["seed_list"] == [1, 2] and r["n_trials"] == 8
    main = r["main"]
    assert set(pt.POOLED_KEYS) <= set(main)
    lo, hi = main["ci95_pct"]
    if main["mean_reduction_pct"] is not None:
        assert lo <= main["mean_reduction_pct"] <= hi
    rows = pt.table_rows(main)
    assert [row[0] for row in rows] == [100.0, 300.0] and all(0 <= row[5] <= 1 for row in rows)
    seeds = pt.seed_rows(r)
    assert [row[0] for row in seeds] == [1, 2, "pooled"]
    hs = pt.height_scatter(r)
    assert hs["mass_g"] == 300.0 and hs["height_mm"].size == r["n_trials"]
    assert all(len(line) <= report.LINE_WIDTH for line in pt.interval_text(r, PARAMS["masses_g"]).splitlines())


def test_the_claims(r):
    claims = {c["id"]: c for c in pt.claims(r, PARAMS)}
    assert claims["pressure-reduction"]["verdict"] == "not testable here" and claims["pressure-reduction"]["simulated"]
    assert claims["rig-600g-held"]["verdict"] == "not testable here"
    assert claims["rig-optimal-lower"]["verdict"] in ("conditional", "differs")
    assert pt.extra(r)["paper_reduction_pct"] == 13.05


def test_reduction_text():
    assert pt.reduction_text({"mean_reduction_pct": None}) == "none"
    assert pt.reduction_text({"mean_reduction_pct": 14.236, "ci95_pct": [12.0, 16.5]}) == (
        "14.24 % (95 % interval 12.00-16.50 %)")
    assert pt.reduction_text({"mean_reduction_pct": 3.0}) == "3.00 %"
