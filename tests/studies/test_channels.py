"""The channel chapter's runs: every group, every channel, the paper's grasp force."""

from softgrasp.fem.case import PAPER_PRESSURES
from softgrasp.studies import channels


def test_the_study_lists_every_group_and_channel():
    groups = channels.study_cases(quick=True)
    assert {c.channel for c in groups["channels"]} == {"step", "sine", "ramp"}
    assert all(c.pressures == PAPER_PRESSURES for c in groups["channels"])
    assert all(c.grasp_force == channels.GRASP_FORCE == 1.0 for c in groups["grasp"])
    assert [c.mesh_size * 1e3 for c in groups["convergence"]][:2] == list(channels.QUICK_CONVERGENCE_MM)
    assert all(c.quick for cs in groups.values() for c in cs)


def test_the_sphere_grasp_runs_every_channel_at_the_papers_pressure():
    cases = channels.study_cases(quick=True)["grasp_sphere"]
    assert {(c.channel, c.pressures) for c in cases} == {(ch, (p,)) for ch in ("step", "sine", "ramp")
                                                         for p in channels.SPHERE_PRESSURES}
    assert channels.SPHERE_PRESSURES == (25e3,)  # Fig. 4's 25 kPa
    assert all(c.grasp_load == "sphere" and c.grasp_force == channels.GRASP_FORCE for c in cases)
    fake = [{"rows": [{"channel": "step", "pressure_kpa": 25.0}], "grasp_force_reached_n": 0.3},
            {"rows": [{"channel": "sine", "pressure_kpa": 25.0}], "grasp_force_reached_n": None}]
    assert channels.sphere_forces(fake) == {25.0: {"step": 0.3, "sine": 0.0}}
