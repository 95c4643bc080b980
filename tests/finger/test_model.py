"""The PneuNet finger: geometry, profile, the constant-curvature moment balance, forces and their inverse."""

import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.path import Path

from softgrasp import validate
from softgrasp.finger import aging, kinematics, presets
from softgrasp.finger import material as M
from softgrasp.finger.forces import FingerForces
from softgrasp.finger.model import FingerModel, finger_model
from softgrasp.finger.pose import FingerPose, to_fig14
from softgrasp.finger.profile import Profile
from softgrasp.finger.stress import FingerStress
from softgrasp.finger.geometry import CHANNELS, FingerGeometry

channels = st.sampled_from(CHANNELS)
silicones = st.sampled_from(presets.SILICONES)


@pytest.fixture(scope="module")
def paper():
    return finger_model("paper", "step")


# ---------------------------------------------------------------- geometry


@pytest.mark.parametrize("changes, match", [
    ({"length": 0.0}, "length must be > 0"),
    ({"width": -0.01}, "width must be > 0"),
    ({"roof_thickness": 0.0}, "roof_thickness must be > 0"),
    ({"bottom_thickness": -1e-4}, "bottom_thickness must be > 0"),
    ({"gap": -1e-3}, "gap must be >= 0"),
    ({"n_chambers": 0}, "n_chambers must be an integer >= 1"),
    ({"n_chambers": 2.5}, "n_chambers must be an integer"),
    ({"chamber_height": 0.02}, "chamber_height must be < height - bottom_thickness - roof_thickness"),
    ({"chamber_height": 0.0159}, "chamber_height must be <"),  # leaves no floor
    ({"pitch": 0.011}, "pitch must be <= length / n_chambers"),
    ({"wall_thickness": 0.004}, "wall_thickness must be <"),
    ({"gap": 0.009}, "gap must be < pitch"),
    ({"channel": "square"}, "channel must be one of step, sine, ramp"),
    ({"height": float("nan")}, "height must be a finite number"),
])
def test_impossible_geometry_names_the_field(changes, match):
    with pytest.raises(ValueError, match=match):
        FingerGeometry(**changes)


def test_default_geometry_derived_sizes():
    g = FingerGeometry()
    assert g.floor_thickness == pytest.approx(0.018 - 0.0001 - 0.012 - 0.002)
    assert g.cavity_length == pytest.approx(0.009 - 0.001 - 0.003)
    assert g.cavity_width == pytest.approx(0.017)
    assert g.cap_length == pytest.approx(0.005)
    assert g.neutral_axis == pytest.approx(0.00005)
    assert g.with_(channel="sine").channel == "sine"


def _centroid_y(poly):
    x, y = poly.T
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cr = x * y1 - x1 * y
    return float(((y + y1) * cr).sum() / (3 * cr.sum()))


@pytest.mark.parametrize("channel", CHANNELS)
def test_profile_is_meshable_and_matches_the_mechanics(channel):
    g = FingerGeometry(channel=channel)
    pr = g.profile(n_per_chamber=400)
    assert Profile.area(pr.body) > 0 and all(Profile.area(c) > 0 for c in pr.cavities)  # counter-clockwise
    assert len(pr.cavities) == g.n_chambers
    body = Path(pr.body)
    for c in pr.cavities:  # strictly inside the body
        shrunk = c + 1e-6 * (c.mean(axis=0) - c) / np.linalg.norm(c.mean(axis=0) - c, axis=1, keepdims=True)
        assert body.contains_points(shrunk).all()
    assert pr.body[:, 0].min() == 0 and pr.body[:, 0].max() == pytest.approx(g.length)
    assert pr.body[:, 1].min() == pytest.approx(g.bottom_thickness) and pr.body[:, 1].max() == pytest.approx(g.height)
    # the same section as the quadrature: silicone volume per length and the pressure's moment arm
    A_cav = sum(Profile.area(c) for c in pr.cavities)
    s, w = g.section_nodes()
    assert w.sum() == pytest.approx((g.width * Profile.area(pr.body) - g.cavity_width * A_cav) / g.length, rel=1e-5)
    mp = g.cavity_width * sum(Profile.area(c) * (_centroid_y(c) - g.neutral_axis) for c in pr.cavities) / g.length
    assert g.pressure_arm() == pytest.approx(mp, rel=1e-5)
    assert pr.silicone_area == pytest.approx(Profile.area(pr.body) - A_cav)


def test_step_section_second_moment_by_hand():
    g = FingerGeometry()
    s, w = g.section_nodes()
    yn, yf, H, t = g.neutral_axis, g.floor_top, g.height, g.wall_thickness
    I3 = lambda a, b: ((b - yn) ** 3 - (a - yn) ** 3) / 3  # noqa: E731
    L, n, W = g.length, g.n_chambers, g.width
    f_cav = n * g.cavity_length / L
    I = (W * I3(g.bottom_thickness, yf) + W * 2 * g.cap_length / L * I3(yf, H) + W * 2 * n * t / L * I3(yf, H)
         + f_cav * (2 * t * I3(yf, yf + g.chamber_height) + W * I3(yf + g.chamber_height, H)))
    assert np.sum(w * s * s) == pytest.approx(I, rel=1e-12)


# ---------------------------------------------------------------- bending


def test_zero_pressure_zero_bend(paper):
    assert float(paper.bending_angle(0.0)) == 0.0
    np.testing.assert_array_equal(paper.tip_position(0.0), [-0.1, 0.0, 0.0])
    assert float(paper.blocked_force(0.0)) == 0.0


@settings(max_examples=25, deadline=None)
@given(material=silicones, channel=channels, f=st.lists(st.floats(0.0, 1.0), min_size=2, max_size=8))
def test_bending_angle_grows_with_pressure(material, channel, f):
    m = finger_model(material, channel)
    P = np.sort(np.array(f)) * m.max_pressure
    th = m.bending_angle(P)
    assert np.all(np.isfinite(th)) and np.all(np.diff(th) >= 0)
    distinct = np.diff(P) > 1e-6 * m.max_pressure
    assert np.all(np.diff(th)[distinct] > 0)


@pytest.mark.parametrize("channel", CHANNELS)
def test_small_curvature_limit_is_the_linear_solution(channel):
    m = finger_model("paper", channel)
    errs = [abs(float(m.bending_angle(P) / m.linear_bending_angle(P)) - 1) for P in (1e3, 1e2, 1e1, 1.0)]
    assert errs[-1] < 1e-5 and all(b < a for a, b in zip(errs, errs[1:]))
    E0 = presets.preset("paper").initial_modulus
    s, w = m.geometry.section_nodes()
    K0 = E0 * np.sum(w * s * s) + m.bottom.modulus("planar") * m.geometry.width * m.geometry.bottom_thickness**3 / 12
    assert m.linear_stiffness == pytest.approx(K0, rel=1e-12)


@settings(max_examples=25, deadline=None)
@given(f=st.floats(0.01, 1.0), channel=channels)
def test_softer_material_bends_more(f, channel):
    m = finger_model("paper", channel)
    P = f * 80e3
    th = float(m.bending_angle(P))
    softer_fingers = (m.with_material(presets.preset("paper").scaled(0.7)), aging.damaged(m, 0.1),
                      aging.mullins_softened(m, 80e3))
    for softer in softer_fingers:
        assert float(softer.bending_angle(P)) > th
    eco = finger_model("ecoflex-00-30", channel)
    P2 = min(P, eco.max_pressure)
    assert float(eco.bending_angle(P2)) > float(m.bending_angle(P2))


def test_mullins_and_fatigue_damage_grow_with_their_causes(paper):
    P = 30e3
    angles = [float(aging.mullins_softened(paper, p).bending_angle(P)) for p in (10e3, 30e3, 80e3)]
    assert float(paper.bending_angle(P)) < angles[0] < angles[1] < angles[2]
    life = float(aging.fatigue_life(paper, 80e3))
    bends = [float(aging.fatigue_damaged(paper, n * life, 80e3).bending_angle(P)) for n in (0.0, 0.3, 1.0)]
    assert bends[0] == pytest.approx(float(paper.bending_angle(P))) and bends[0] < bends[1] < bends[2]


def test_aged_fingers_are_functions_of_a_model(paper):
    batch = FingerModel([FingerGeometry(), FingerGeometry(channel="sine")], "paper")
    for make in (lambda: aging.mullins_softened(batch, 30e3), lambda: aging.fatigue_damaged(batch, 10.0, 30e3)):
        with pytest.raises(ValueError, match="geometry must be a single FingerGeometry"):
            make()
    with pytest.raises(TypeError):
        aging.life_extension(paper, 80e3)  # the reduction is the caller's (the paper's value lives in data/paper)
    assert aging.damaged(paper, 0.0).bending_angle(30e3) == pytest.approx(float(paper.bending_angle(30e3)), rel=1e-14)
    soft = aging.mullins_softened(paper, 1e9)  # clipped to the model's limit
    assert soft.material.W_max == pytest.approx(float(paper.top_energy_density(paper.max_pressure)), rel=1e-14)


def test_pressure_for_angle_round_trip(paper):
    th = np.linspace(0.0, float(paper.bending_angle(paper.max_pressure)), 40)
    P = paper.pressure_for_angle(th)
    np.testing.assert_allclose(paper.bending_angle(P), th, rtol=1e-11, atol=1e-15)
    with pytest.raises(ValueError, match="theta must be <="):
        paper.pressure_for_angle(3.0)


def test_tip_follows_the_kinematics_and_fig14_frame(paper):
    P = np.linspace(0, 80e3, 9)
    k = paper.curvature(P)
    np.testing.assert_allclose(paper.tip_position(P), kinematics.tip_position(k, 0.1), rtol=1e-14)
    x, y = paper.end_displacement(P)
    th = paper.bending_angle(P)
    np.testing.assert_allclose(x, 0.1 * (np.sinc(th / np.pi) - 1), atol=1e-15)
    np.testing.assert_allclose(y, 0.1 * (1 - np.cos(th)) / np.where(th > 0, th, 1), atol=1e-15)
    # the model's answer to Fig. 14b: the tip draws back (x <= 0) and moves to the bending side (y >= 0) from
    # the first kPa on; no negative y at the start of ventilation, and y exceeds |x| over tens of degrees
    assert np.all(x <= 0) and np.all(y >= 0) and np.all(y[1:] > np.abs(x[1:]))
    assert paper.arc(P, 20).shape == (9, 20, 3)
    np.testing.assert_array_equal(to_fig14(paper.tip_position(0.0), paper.length), (0.0, 0.0))  # the origin of Fig. 14a
    np.testing.assert_allclose(paper.arc(P, 20)[:, -1], paper.tip_position(P), atol=1e-17)


def test_the_model_pickles_with_every_group_of_methods(paper):
    """The rig ships fingers to worker processes: the copy is equal and answers bit for bit."""
    twin = pickle.loads(pickle.dumps(paper))
    assert twin == paper and all(isinstance(twin, g) for g in (FingerPose, FingerStress, FingerForces))
    P, a = np.array([10e3, 30e3]), math.radians(100)
    for answer in (lambda m: m.bending_angle(P), lambda m: m.end_displacement(P)[1], lambda m: m.top_stress(P),
                   lambda m: m.contact_force(P, 0.054, a), lambda m: m.pressure_for_force(0.01, 0.054, a)):
        np.testing.assert_array_equal(answer(twin), answer(paper))


def test_batched_geometries_match_one_by_one():
    gs = [FingerGeometry(roof_thickness=r, channel=c) for r, c in zip((1e-3, 2e-3, 3e-3), CHANNELS)]
    batch = FingerModel(gs, "paper")
    P = np.linspace(0, 80e3, 7)[:, None]
    th = batch.bending_angle(P)
    assert th.shape == (7, 3)
    for j, g in enumerate(gs):
        np.testing.assert_allclose(th[:, j], FingerModel(g, "paper").bending_angle(P[:, 0]), rtol=1e-12)
    assert batch.max_pressure.shape == (3,)
    with pytest.raises(ValueError, match="broadcast against the 3 geometries"):
        batch.bending_angle(np.ones(4))


@pytest.mark.parametrize("P, match", [(-5.0, r"pressure must be in \[0, 100000\] Pa, got -5"),
                                      (120e3, r"pressure must be in \[0, 100000\] Pa"),
                                      (float("nan"), "pressure must be a finite number")])
def test_pressure_outside_validity(paper, P, match):
    for f in (paper.bending_angle, paper.tip_position, paper.blocked_force, paper.top_stress):
        with pytest.raises(ValueError, match=match):
            f(P)


def test_ecoflex_limit_is_a_full_turn():
    eco = finger_model("ecoflex-00-30")
    assert eco.max_pressure < 80e3 and "360 deg" in eco.limit_reason
    assert float(eco.bending_angle(eco.max_pressure)) == pytest.approx(2 * math.pi, rel=1e-10)
    with pytest.raises(ValueError, match="curls through 360 deg"):
        eco.bending_angle(80e3)


def test_stress_and_energy(paper):
    P = np.array([0.0, 30e3, 80e3])
    lam = paper.top_stretch(P)
    assert lam[0] == 1.0 and np.all(np.diff(lam) > 0)
    np.testing.assert_allclose(paper.top_stress(P), lam * presets.preset("paper").nominal_stress(lam), rtol=1e-14)
    np.testing.assert_allclose(paper.top_stress(P, "nominal"), presets.preset("paper").nominal_stress(lam), rtol=1e-14)
    np.testing.assert_allclose(paper.top_energy_density(P), presets.preset("paper").energy(lam), rtol=1e-14)


def test_life_extension_of_a_pressure_reduction(paper):
    b = np.array([1.0, 2.0, 3.0, 4.0, 6.0])
    ext = aging.life_extension(paper, 80e3, 0.1305, b)
    assert np.all(ext > 0) and np.all(np.diff(ext) > 0)
    W1, W0 = paper.top_energy_density(80e3 * 0.8695), paper.top_energy_density(80e3)
    np.testing.assert_allclose(ext, (W1 / W0) ** -b - 1, rtol=1e-12)
    assert float(aging.life_extension(paper, 80e3, 0.0)) == 0.0


# ---------------------------------------------------------------- forces

R = 0.054  # the sphere of Section 4.3


def test_blocked_force_is_the_contact_at_the_equator(paper):
    P = np.linspace(0, 80e3, 5)
    np.testing.assert_allclose(paper.blocked_force(P), P * paper.pressure_moment_arm / 0.1, rtol=1e-14)
    np.testing.assert_allclose(paper.contact_force(P, R, math.pi / 2), paper.blocked_force(P), rtol=1e-14)


def test_contact_force_zero_until_touch_then_linear(paper):
    a = math.radians(110)
    Pt = float(paper.touch_pressure(R, a))
    theta_c = float(paper.wrap_angle(R, a))
    assert theta_c == pytest.approx(math.radians(20))
    assert float(paper.bending_angle(Pt)) == pytest.approx(theta_c, rel=1e-10)  # the free finger just reaches it
    assert float(paper.contact_force(0.9 * Pt, R, a)) == 0.0
    assert float(paper.contact_force(Pt, R, a)) == pytest.approx(0.0, abs=1e-12)
    F = paper.contact_force(np.linspace(Pt, paper.max_pressure, 5), R, a)
    assert np.all(np.diff(F) > 0) and np.allclose(np.diff(F, 2), 0, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(f=st.floats(1e-6, 1.0), alpha=st.floats(90.0, 125.0), radius=st.floats(0.02, 0.08), channel=channels)
def test_inverse_round_trips(f, alpha, radius, channel):
    m = finger_model("paper", channel)
    a = math.radians(alpha)
    if a - math.pi / 2 > m.length / radius:
        return
    Fmax = float(m.max_contact_force(radius, a))
    if Fmax <= 0:
        return
    F = f * Fmax
    P = m.pressure_for_force(F, radius, a)
    assert 0 <= float(P) <= m.max_pressure
    assert float(m.contact_force(P, radius, a)) == pytest.approx(F, rel=1e-9)


def test_inverse_is_batched(paper):
    rng = np.random.default_rng(0)
    a = np.radians(rng.uniform(90, 110, 1000))
    F = rng.uniform(0.01, 1.0, 1000) * paper.max_contact_force(R, a)
    P = paper.pressure_for_force(F, R, a)
    assert P.shape == (1000,)
    np.testing.assert_allclose(paper.contact_force(P, R, a), F, rtol=1e-9)


def test_unreachable_force_and_bad_contacts(paper):
    Fmax = float(paper.max_contact_force(R, math.radians(91.65)))
    with pytest.raises(ValueError, match=f"force must be <= {Fmax:.6g} N, the largest contact force"):
        paper.pressure_for_force(2 * Fmax, R, math.radians(91.65))
    with pytest.raises(ValueError, match="force must be in \\(0, 1000\\] N"):
        paper.pressure_for_force(0.0, R, math.radians(100))
    with pytest.raises(ValueError, match="radius must be in \\[0.001, 10\\] m"):
        paper.contact_force(10e3, -R, math.radians(100))
    with pytest.raises(ValueError, match=r"alpha must be in \[1.5707963"):
        paper.pressure_for_force(0.1, R, math.radians(80))  # above the equator: the finger cannot reach it tip-first
    with pytest.raises(ValueError, match="alpha must be in"):
        paper.pressure_for_force(0.1, 0.02, math.radians(90 + 2 * math.degrees(0.1 / 0.02)))  # tighter than the sphere
    # a tilted palm reaches above the equator
    assert float(paper.contact_force(50e3, R, math.radians(80), mount_angle=math.radians(15))) > 0


def test_models_never_return_nan():
    for material in presets.SILICONES:
        for channel in CHANNELS:
            m = finger_model(material, channel)
            P = np.linspace(0, m.max_pressure, 33)
            for v in (m.bending_angle(P), m.top_stress(P), m.blocked_force(P), *m.end_displacement(P),
                      m.contact_force(P, R, math.radians(95))):
                assert np.all(np.isfinite(v))
