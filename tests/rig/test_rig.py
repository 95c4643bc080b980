"""The simulated rig: gas bookkeeping, valves, settling, contacts, holding pressure, protocol, executors."""

import math

import numpy as np
import pytest

from softgrasp import paper, parallel, validate
from softgrasp.finger.model import finger_model
from softgrasp.grasp import force, hold
from softgrasp.grasp.conic import SolverError
from softgrasp.rig import control, experiments, hand, placement, pneumatics, protocol, shapes
from softgrasp.rig.system import Rig
from softgrasp.studies import reduction as red

A = 0.054
ALPHA = math.radians(91.65)


@pytest.fixture(scope="module")
def weak():
    return finger_model()


@pytest.fixture(scope="module")
def sized():
    return experiments.make_finger("sized")


# ----------------------------------------------------------------------------- pneumatics

@pytest.mark.parametrize("n", [1.0, 1.4])
def test_gas_that_enters_the_chambers_left_the_supply(weak, n):
    """Mass in the network changes only by what the pump delivered and the exhaust vented."""
    rig = Rig(weak, pneumatics=pneumatics.Pneumatics(polytropic=n))
    tr = rig.simulate(60e3, theta_block=[0.2, 0.3, 0.4, 1.0], t_end=2.5)
    assert tr.vented > 0 and tr.pumped > 0
    if n == 1.0:  # masses from p V / (R T) are exact only for the isothermal law
        assert abs(tr.mass_balance) <= 1e-5 * tr.mass_initial


def test_pump_off_the_receiver_pays_for_the_chambers(weak):
    rig = Rig(weak, pneumatics=pneumatics.Pneumatics(pump_flow=0.0))
    tr = rig.simulate(50e3, [(0.0, "ventilate")], t_end=1.0)
    assert tr.pumped == 0.0 and tr.vented == 0.0
    assert abs(tr.mass_balance) <= 1e-5 * tr.mass_initial
    assert tr.upstream[-1, 0] < tr.upstream[0, 0]  # the receiver lost what the chambers gained


def test_closed_valve_holds_pressure(weak):
    rig = Rig(weak)
    tr = rig.simulate(40e3, [(0.0, "ventilate"), (0.6, "hold")], t_end=2.0)
    i, j = np.searchsorted(tr.t, [0.7, 2.0 - 1e-9])
    np.testing.assert_allclose(tr.chambers[j], tr.chambers[i], atol=1e-6)
    assert np.all(np.abs(tr.chambers[j] - 40e3) < 100.0)


@pytest.mark.parametrize("p_set", [20e3, 70e3])
def test_chamber_settles_at_the_set_pressure(weak, p_set):
    tr = Rig(weak).simulate(p_set, [(0.0, "ventilate")], theta_block=[0.1, 0.2, 0.3, 10.0], t_end=1.0)
    np.testing.assert_allclose(tr.chambers[-1], p_set, atol=20.0)


def test_release_vents_to_the_atmosphere(weak):
    tr = Rig(weak).simulate(50e3, t_end=3.0)  # ventilate, hold at 1 s, release at 2 s
    assert np.all(np.abs(tr.chambers[-1]) < 50.0)


def test_orifice_is_choked_below_the_critical_ratio_and_continuous():
    up = 300e3
    q = pneumatics.orifice_flow(up, np.array([50e3, 100e3, 150e3]), 1e-6)
    np.testing.assert_allclose(q, q[0], rtol=1e-12)  # sonic: downstream pressure does not matter
    r = pneumatics.LAMINAR_RATIO
    lo, hi = pneumatics.orifice_flow(up, up * r * (1 - 1e-9), 1e-6), pneumatics.orifice_flow(up, up * r, 1e-6)
    assert abs(lo - hi) <= 1e-6 * abs(lo)
    assert pneumatics.orifice_flow(up, up, 1e-6) == 0.0
    assert pneumatics.orifice_flow(100e3, 200e3, 1e-6) < 0  # back flow


def test_plc_scan_relay_and_valve_delays_add_up():
    plc = control.PLC(scan_time=0.01, relay_delay=0.005)
    sw = control.valve_switches([(0.013, "ventilate")], 2, plc, 0.015)
    assert [s[2] for s in sw] == ["supply", "supply"]
    assert sw[0][0] == pytest.approx(0.03 + 0.005 + 0.015)  # read at 0.02, written at 0.03
    with pytest.raises(ValueError, match="command must be"):
        control.check_program([(0.0, "squeeze")])


def test_sensor_noise_and_resolution():
    s = pneumatics.Sensor(noise=0.0, resolution=100.0)
    np.testing.assert_array_equal(s.read([1234.0, 1260.0], np.random.default_rng(0)), [1200.0, 1300.0])


# ----------------------------------------------------------------------------- contacts and holding

def test_tangent_tip_contact_is_the_finger_models_contact_force(weak):
    m0 = math.radians(5.0)
    h = hand.Hand.for_sphere(weak, A, ALPHA, np.radians([45, 135, 225, 315]), m0)
    c = h.contacts(shapes.Sphere(A), h.sphere_pose(A, ALPHA))
    assert c.touched.all() and not c.collides
    np.testing.assert_allclose(c.theta, weak.wrap_angle(A, ALPHA, m0), atol=1e-6)
    np.testing.assert_allclose(c.touch_pressure, weak.touch_pressure(A, ALPHA, m0), rtol=1e-4)
    P = 80e3
    np.testing.assert_allclose(c.normal_force(P), weak.contact_force(P, A, ALPHA, m0), rtol=1e-4)


def test_object_distances_and_normals_are_exact():
    sph, cyl, box = shapes.Sphere(0.05), shapes.Cylinder(0.04, 0.1), shapes.Cuboid(0.06, 0.04, 0.1)
    x = np.array([[0.08, 0.0, 0.0], [0.0, 0.0, 0.09], [0.05, 0.0, 0.08]])  # beside, above, off a rim or an edge
    np.testing.assert_allclose(sph.sdf(x), np.linalg.norm(x, axis=1) - 0.05, rtol=1e-15)
    np.testing.assert_allclose(cyl.sdf(x), [0.04, 0.04, math.hypot(0.01, 0.03)], rtol=1e-12)
    np.testing.assert_allclose(box.sdf(x), [0.05, 0.04, math.hypot(0.02, 0.03)], rtol=1e-12)
    assert sph.sdf([0.0, 0.0, 0.0]) == -0.05 and box.sdf([0.0, 0.0, 0.0]) == pytest.approx(-0.02)  # < 0 inside
    on_sphere = np.array([0.03, 0.0, 0.04])
    np.testing.assert_allclose(shapes.normals(sph, on_sphere), on_sphere / 0.05, atol=1e-6)
    np.testing.assert_allclose(shapes.normals(cyl, [[0.04, 0.0, 0.01], [0.01, 0.0, 0.05]]), [[1, 0, 0], [0, 0, 1]],
                               atol=1e-6)  # mantle and cap
    np.testing.assert_allclose(shapes.normals(box, [[0.03, 0.005, 0.01], [0.03, 0.02, 0.0]]),
                               [[1, 0, 0], [2 ** -0.5, 2 ** -0.5, 0]], atol=1e-6)  # a face; an edge bisects


def test_a_pose_is_a_rigid_motion_and_a_sphere_ignores_its_yaw(weak):
    pose = placement.Pose(0.01, -0.02, -0.1, 0.7)
    p = np.array([[0.03, 0.01, -0.05], [0.0, 0.0, 0.0]])
    q = pose.to_object(p)
    np.testing.assert_allclose(pose.to_hand_vector(q) + [pose.x, pose.y, pose.z], p, atol=1e-15)  # the inverse
    np.testing.assert_allclose(np.linalg.norm(q - q[1], axis=1), np.linalg.norm(p - p[1], axis=1), rtol=1e-14)
    np.testing.assert_allclose(pose.to_object([pose.x, pose.y, pose.z]), 0.0, atol=1e-15)  # the centre
    moved = pose.moved(0.01, 0.0, 0.02, -0.7)
    assert (moved.x, moved.y, moved.z, moved.yaw) == pytest.approx((0.02, -0.02, -0.08, 0.0))
    h = hand.Hand.for_sphere(weak, A, ALPHA, np.radians([45, 135, 225, 315]), math.radians(5.0))
    on = h.sphere_pose(A, ALPHA)
    c0, c1 = h.contacts(shapes.Sphere(A), on), h.contacts(shapes.Sphere(A), on.moved(dyaw=1.0))
    np.testing.assert_allclose(c1.touch_pressure, c0.touch_pressure, rtol=1e-9)
    np.testing.assert_allclose(c1.point, c0.point, atol=1e-12)


@pytest.mark.parametrize("mass, mu", [(0.05, 0.5), (0.12, 0.8), (0.1, 0.3)])
def test_symmetric_grasp_matches_the_closed_form(weak, mass, mu):
    h = hand.Hand.for_sphere(weak, A, ALPHA, np.radians([45, 135, 225, 315]))
    pose = h.sphere_pose(A, ALPHA)
    c = h.contacts(shapes.Sphere(A), pose)
    res = c.holding_pressure([pose.x, pose.y, pose.z], mass, mu, weak.max_pressure)
    closed = hold.symmetric_holding_pressure(c.touch_pressure[0], c.slope[0], ALPHA, mass, mu)
    assert res.held
    assert res.pressure == pytest.approx(closed, rel=1e-6)
    assert res.residual < 1e-9
    # the friction stays inside the exact cone
    assert np.all(np.linalg.norm(res.friction_forces, axis=1) <= mu * res.normal_forces * (1 + 1e-6))


def test_a_mass_no_pressure_holds_is_not_held(weak):
    s = experiments.sphere_setup(weak)
    c = s.hand.contacts(s.obj, s.optimal)
    res = c.holding_pressure([s.optimal.x, s.optimal.y, s.optimal.z], 2.0, 0.5, weak.max_pressure)
    assert not res.held and res.pressure is None
    trial = protocol.run_trial(s, "optimal", [0.05, 2.0], seed=3, trial=0)
    assert trial["recorded"][0] is not None and trial["recorded"][1] is None
    row = experiments.table(experiments.run(s, [2.0], 2, 0))["rows"][0]
    assert row["optimal_mean_kpa"] is None and row["held_fraction_optimal"] == 0.0


def test_a_solver_without_an_answer_is_counted_apart_never_as_not_held(sized, monkeypatch):
    """A cone program that stops without an answer: neither held nor not held, in no mean, counted."""
    s = experiments.sphere_setup(sized)
    masses = [0.1, 0.3, 0.6]
    base = experiments.run(s, masses, 4, 2)
    real = hand.Contacts.holding_pressure

    def flaky(self, centre, mass, mu, p_max):
        if mass == 0.3 and self.point[0, 0] > -1.0:  # every trial at 300 g
            raise SolverError("Clarabel (second-order cone program) failed: NumericalError")
        return real(self, centre, mass, mu, p_max)

    monkeypatch.setattr(hand.Contacts, "holding_pressure", flaky)
    res = experiments.run(s, masses, 4, 2)
    for position in ("optimal", "random"):
        for t, b in zip(res[position], base[position]):
            assert t["solver_failed"] == [False, True, False]
            assert t["recorded"][1] is None and t["recorded"][0] == b["recorded"][0]
    tab = experiments.table(res)
    assert tab["solver_failures"] == 8
    assert tab["rows"][1]["held_fraction_optimal"] is None and tab["rows"][1]["optimal_mean_kpa"] is None
    assert tab["rows"][0] == {**experiments.table(base)["rows"][0]}
    # not counted at the limit either: the censored mean is over the other two masses only
    cens = red.censored_reduction(res, s.p_max)
    o, r = red.pressures(res["optimal"]), red.pressures(res["random"])
    keep = [0, 2]
    assert cens["mean_reduction_censored_pct"] == pytest.approx(
        float(red.reduction_of(o[:, keep], r[:, keep], s.p_max)), rel=1e-12)
    assert cens["held_fraction_optimal"][1] is None


def test_recorded_minimum_pressure_rises_with_mass(sized):
    quiet = protocol.Protocol(sensor=pneumatics.Sensor(noise=0.0, resolution=0.0), pressure_step=0.0)
    s = experiments.sphere_setup(sized, quiet)
    masses = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    for position in ("optimal", "random"):
        for t in range(3):
            rec = protocol.run_trial(s, position, masses, seed=5, trial=t)["recorded"]
            held = [r for r in rec if r is not None]
            assert held == sorted(held) and len(set(held)) == len(held)
            assert rec[:len(held)] == held  # once not held, heavier masses are not held either


def test_shapes_of_the_same_volume(weak):
    objects = shapes.same_volume_shapes(shapes.Sphere(A).volume)
    for obj in objects.values():
        assert obj.volume == pytest.approx(4 / 3 * math.pi * A ** 3, rel=1e-12)
    for name in ("cylinder", "cuboid"):
        s = experiments.shape_setup(name, weak)
        c = s.hand.contacts(s.obj, s.optimal)
        assert c.touched.all()
        np.testing.assert_allclose(c.point[:, 2], s.optimal.z, atol=1e-4)  # contacts at mid-height
        np.testing.assert_allclose(c.normal[:, 2], 0.0, atol=1e-6)  # upright faces


# ----------------------------------------------------------------------------- reproducibility and executors

def test_same_seed_same_table(weak):
    s = experiments.sphere_setup(weak)
    a = experiments.table(experiments.run(s, [0.05, 0.1], 4, seed=7, chunk=3))
    b = experiments.table(experiments.run(s, [0.05, 0.1], 4, seed=7, chunk=1))
    c = experiments.table(experiments.run(s, [0.05, 0.1], 4, seed=8))
    assert a == b
    assert a != c


def test_dask_local_cluster_gives_the_local_numbers(weak):
    distributed = pytest.importorskip("distributed")
    s = experiments.sphere_setup(weak)
    local = experiments.run(s, [0.05, 0.1], 4, seed=11, chunk=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp", host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        with parallel.executor(client=client) as pool:
            remote = experiments.run(s, [0.05, 0.1], 4, seed=11, pool=pool, chunk=1)
    assert remote == local


def test_process_pool_gives_the_local_numbers(weak):
    s = experiments.sphere_setup(weak)
    local = experiments.run(s, [0.1], 3, seed=2, chunk=1)
    with parallel.executor(workers=2) as pool:
        assert experiments.run(s, [0.1], 3, seed=2, pool=pool, chunk=1) == local


def test_scheduler_address_is_checked():
    assert parallel.check_scheduler("tcp://127.0.0.1:8786") == "tcp://127.0.0.1:8786"
    for bad in ("127.0.0.1:8786", "tcp://host", "tcp://:80", "tcp://h:0"):
        with pytest.raises(ValueError, match="scheduler must be"):
            parallel.check_scheduler(bad)


def test_holding_program_agrees_with_force_hold_socp(sized):
    """Once every finger touches, the holding pressure is hold.hold_socp's with the normal forces pinned."""
    s = experiments.sphere_setup(sized)
    pose, c = protocol.place(s, "random", protocol.trial_rng(3, "random", 1))
    centre = np.array([pose.x, pose.y, pose.z])
    mass, mu = 0.4, 0.5
    mine = c.holding_pressure(centre, mass, mu, sized.max_pressure)
    assert mine.held and mine.pressure > c.touch_pressure.max()
    n_in = -c.normal
    ref = np.where(np.abs(n_in[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    t1 = np.cross(n_in, ref)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    frames = np.stack([t1, np.cross(n_in, t1), n_in], axis=-1)
    kpa = 1e3  # s in kPa keeps hold_socp's program of order 1
    other = hold.hold_socp(c.point - centre, frames, mu, [0, 0, mass * paper.G_EARTH, 0, 0, 0],
                            offset=-c.slope * c.touch_pressure, slope=c.slope * kpa, normal="equal")
    assert other.feasible
    assert mine.pressure == pytest.approx(other.s * kpa, rel=1e-6)
