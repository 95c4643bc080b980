"""``softgrasp experiment``: the JSON table and every bad input exiting 2 with the flag named."""

import argparse
import json
import socket
import threading

import numpy as np
import pytest

from cli_run import run
from softgrasp.grasp import conic
from softgrasp.rig import experiments
from softgrasp.rig.protocol import Protocol
from softgrasp.cli import rig as cli_rig
from softgrasp.cli import build_parser


def test_json_table_matches_the_api(capsys):
    code, out, _ = run(capsys, "experiment", "--shape", "sphere", "--finger", "default", "--masses-g", "50", "100", "2000",
                       "--trials", "3", "--seed", "4", "--workers", "0", "--json")
    assert code == 0
    doc = json.loads(out)
    keys = {"mass_g", "optimal_mean_kpa", "optimal_sd_kpa", "random_mean_kpa", "random_sd_kpa",
            "held_fraction_optimal", "held_fraction_random"}
    assert [r["mass_g"] for r in doc["rows"]] == [50, 100, 2000]
    assert all(keys == set(r) for r in doc["rows"])
    assert doc["rows"][2]["optimal_mean_kpa"] is None and doc["rows"][2]["held_fraction_optimal"] == 0
    api = experiments.table(experiments.run(experiments.sphere_setup(experiments.make_finger(), Protocol()),
                                            [0.05, 0.1, 2.0], 3, 4))
    assert doc["rows"] == api["rows"]
    assert doc["mean_reduction_pct"] == pytest.approx(api["mean_reduction_pct"])


@pytest.mark.parametrize("argv, flag", [
    (["--masses-g", "-5", "--trials", "2", "--seed", "1"], "--masses-g"),
    (["--masses-g", "200", "100", "--trials", "2", "--seed", "1"], "--masses-g"),
    (["--masses-g", "1e9", "--trials", "2", "--seed", "1"], "--masses-g"),
    (["--masses-g", "nan", "--trials", "2", "--seed", "1"], "--masses-g"),
    (["--masses-g", "100", "--trials", "0", "--seed", "1"], "--trials"),
    (["--masses-g", "100", "--trials", "two", "--seed", "1"], "--trials"),
    (["--masses-g", "100", "--trials", "2", "--seed", "-1"], "--seed"),
    (["--masses-g", "100", "--trials", "2"], "--seed"),
    (["--masses-g", "100", "--trials", "2", "--seed", "1", "--scheduler", "localhost"], "--scheduler"),
    (["--masses-g", "100", "--trials", "2", "--seed", "1", "--workers", "-1"], "--workers"),
    (["--masses-g", "100", "--trials", "2", "--seed", "1", "--mu", "0"], "--mu"),
    (["--masses-g", "100", "--trials", "2", "--seed", "1", "--shape", "torus"], "--shape"),
    (["--masses-g", "100", "--trials", "2", "--seed", "1", "--finger", "steel"], "--finger"),
    (["--trials", "2", "--seed", "1"], "--masses-g"),
])
def test_bad_input_exits_2_naming_the_flag(capsys, argv, flag):
    code, out, err = run(capsys, "experiment", *argv)
    assert code == 2
    assert flag in err and len(err.strip().splitlines()) == 1
    assert out == ""


@pytest.mark.parametrize("argv, message", [
    (["--stiffness-factor", "0.1"], "--stiffness-factor must be given with --finger calibrated only"),
    (["--finger", "calibrated", "--stiffness-factor", "0"], "--stiffness-factor must be in (0, 10], got 0"),
    (["--finger", "calibrated", "--stiffness-factor", "11"], "--stiffness-factor must be in (0, 10], got 11"),
])
def test_the_calibrated_finger_needs_its_factor(capsys, argv, message):
    code, _, err = run(capsys, "experiment", "--shape", "sphere", "--masses-g", "50", "--trials", "1",
                       "--seed", "1", "--workers", "0", *argv)
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1


def test_a_finger_that_curls_past_the_sphere_still_finds_its_first_touch():
    """The calibrated (soft) finger curls through a full turn at its limit and loops back clear of
    the sphere; the contact search scans the bends, so it still touches (and holds 50 g)."""
    import numpy as np

    f = experiments.make_finger("calibrated", stiffness_factor=0.082)  # a soft finger (stiffness x 0.082)
    setup = experiments.sphere_setup(f)
    res = experiments.run(setup, np.array([0.05]), 2, 1, ("optimal",), None, False)
    assert all(p is not None for p in res["optimal"][0])


def test_every_renamed_parameter_names_a_flag_of_the_command():
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))  # noqa: SLF001
    flags = {o for p in sub.choices.values() for a in p._actions for o in a.option_strings}  # noqa: SLF001
    for flag, _unit in cli_rig.RIG_FLAGS.values():
        for f in flag.replace("(", " ").replace(")", " ").split():
            if f.startswith("--"):
                assert f in flags, f


def test_mu_is_bounded_to_the_one_range_and_the_value_used_is_reported(capsys):
    code, out, err = run(capsys, "experiment", "--masses-g", "100", "--trials", "1", "--seed", "1", "--mu", "1e20")
    assert code == 2 and out == "" and "--mu must be in [0.001, 10], got 1e+20" in err
    # at the top of the range the drawn per-contact coefficients are capped, not refused
    code, out, err = run(capsys, "experiment", "--masses-g", "100", "--trials", "2", "--seed", "1", "--mu", "10",
                         "--workers", "0", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert (doc["mu"], doc["mu_sd"], doc["mu_min"], doc["mu_max"]) == (10, 0.05, 0.001, 10)
    assert doc["rows"][0]["held_fraction_optimal"] == 1.0
    trial = experiments.run(experiments.sphere_setup(experiments.make_finger("sized"), Protocol(mu=10.0)),
                            [0.1], 1, 1, ("optimal",))["optimal"][0]
    assert max(trial["mu"]) == 10.0 and min(trial["mu"]) > 9.8
    trial = experiments.run(experiments.sphere_setup(experiments.make_finger("sized"), Protocol(mu=0.001)),
                            [0.1], 1, 1, ("optimal",))["optimal"][0]
    assert min(trial["mu"]) == 0.001  # floored at mu_min (the bottom of the range), as the JSON says


def test_a_solver_failure_in_the_holding_problem_is_counted_apart_never_as_not_held(capsys, monkeypatch):
    monkeypatch.setattr(conic, "solve_socp", lambda Geq, *a, **k: ("MaxIterations", np.zeros(Geq.shape[1] + 1)))
    code, out, err = run(capsys, "experiment", "--masses-g", "100", "--trials", "1", "--seed", "1", "--workers", "0")
    assert code == 0, err
    assert "2 trial mass(es) had no answer from the cone program" in out and "not held" not in out.split("\n")[2]
    code, out, err = run(capsys, "experiment", "--masses-g", "100", "--trials", "1", "--seed", "1", "--workers", "0",
                         "--json")
    doc = json.loads(out)
    assert doc["solver_failures"] == 2 and doc["mean_reduction_pct"] is None
    row = doc["rows"][0]
    assert row["held_fraction_optimal"] is None and row["held_fraction_random"] is None  # none decided, none "not held"


def _no_trials(*args, **kwargs):
    raise AssertionError("trials ran before the scheduler was checked")


@pytest.mark.parametrize("address, says", [
    ("tls://127.0.0.1:8786", "--scheduler must be an address tcp://HOST:PORT"),
    ("inproc://x", "--scheduler must be an address tcp://HOST:PORT"),
    ("udp://127.0.0.1:8786", "--scheduler must be an address tcp://HOST:PORT"),
    ("tcp://127.0.0.1:99999", "--scheduler must be an address tcp://HOST:PORT"),
    ("tcp://127.0.0.1", "--scheduler must be an address tcp://HOST:PORT"),
])
def test_a_scheduler_address_of_another_form_exits_2_before_any_work(capsys, monkeypatch, address, says):
    monkeypatch.setattr(experiments, "run", _no_trials)
    code, out, err = run(capsys, "experiment", "--masses-g", "100", "--trials", "1", "--seed", "1",
                         "--scheduler", address)
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1 and says in err


def test_a_scheduler_that_does_not_answer_or_is_not_dask_exits_2_before_any_work(capsys, monkeypatch):
    monkeypatch.setattr(experiments, "run", _no_trials)
    with socket.socket() as closed:  # a port nobody listens on
        closed.bind(("127.0.0.1", 0))
        port = closed.getsockname()[1]
    code, out, err = run(capsys, "experiment", "--masses-g", "100", "--trials", "1", "--seed", "1",
                         "--scheduler", f"tcp://127.0.0.1:{port}")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "--scheduler must be a reachable dask scheduler" in err

    with socket.socket() as liar:  # something answers, with bytes a dask scheduler would never send
        liar.bind(("127.0.0.1", 0))
        liar.listen()

        def answer():
            conn, _ = liar.accept()
            with conn:
                conn.sendall(b"\xff" * 64)
                conn.recv(1)

        threading.Thread(target=answer, daemon=True).start()
        code, out, err = run(capsys, "experiment", "--masses-g", "100", "--trials", "1", "--seed", "1",
                             "--scheduler", f"tcp://127.0.0.1:{liar.getsockname()[1]}")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1, err
    assert "--scheduler must be a reachable dask scheduler" in err
