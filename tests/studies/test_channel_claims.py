"""The channel chapter's corrected verdicts: each fails on the old logic."""

from softgrasp.studies import channel_claims as claims

OLD_STRESS = {25.0: {"step": 0.254, "sine": 1.44, "ramp": 0.298}}  # the plane-strain chapter's numbers
OLD_RATIOS = {"step": 1.65, "sine": None, "ramp": 1.71}


def test_step_least_stress_is_at_most_conditional_with_the_geometry_as_the_assumption():
    entry = claims.step_least_stress(OLD_STRESS)
    old = "reproduced"  # the old logic scored it on basis 'independent'
    assert entry["verdict"] == "conditional" != old
    assert "geometry" in entry["assumption"] or "finger" in entry["assumption"]
    assert claims.step_least_stress({25.0: {"step": 0.3, "sine": 0.2, "ramp": 0.4}})["verdict"] == "differs"


def test_the_ramp_rise_must_single_out_the_ramp():
    # the old test (ramp's ratio >= 1.5) passes on these numbers although the step rises as sharply
    assert OLD_RATIOS["ramp"] >= 1.5
    with_sine = dict(OLD_RATIOS, sine=1.1)
    assert claims.ramp_stress_jump(with_sine, 1.5)["verdict"] == "differs"  # the step's 1.65 rises too
    assert claims.ramp_stress_jump({"step": 1.1, "sine": 1.2, "ramp": 1.8}, 1.5)["verdict"] == "reproduced"
    assert claims.ramp_stress_jump(OLD_RATIOS, 1.5)["verdict"] == "pending"  # a channel short of 65 kPa


def test_grasp_and_mullins_verdicts_name_their_basis():
    g = claims.grasp_step_least_stress({"step": 0.1, "sine": 0.2, "ramp": 0.3}, 1.0, {"step": 1.0}, "assumed load")
    assert g["verdict"] == "conditional" and g["assumption"] == "assumed load"
    assert claims.grasp_step_least_stress({}, 1.0, {"step": 0.2}, "assumed load")["verdict"] == "pending"
    part = claims.grasp_step_least_stress({"step": 0.1}, 1.0, {"step": 1.0, "sine": 0.0, "ramp": 0.0}, "assumed load")
    assert part["verdict"] == "pending" and "step 0.1; not carried by sine, ramp" in part["our_value"]
    row = {"stress_mpa": 0.15, "max_von_mises_mpa": 0.2, "bending_angle_deg": 20.0}
    without, with_ = claims.mullins(row, dict(row, stress_mpa=0.17), 0.1498, 0.1752, 0.5)
    assert without["verdict"] == with_["verdict"] == "conditional"
    assert without["our_value"] == 0.15  # the converged peak is scored, the raw one is in the note
    assert "raw peak 0.2000" in without["note"]
