"""Fuzz the package's public functions with bad values: each refusal is a one-line ValueError naming the parameter.

Every entry of :data:`CALLS` is a public function with arguments that work (small, so each call
is quick); the fuzz replaces one argument at a time with a hostile value (wrong types, NaN,
infinities, negatives, zero, empty and wrongly shaped arrays, huge numbers). A call must then
either refuse with a ``ValueError`` of one line that names the parameter it was given, or
answer with something sane: no NaN where a number is due, nothing negative where only a
non-negative answer exists (no pressure of -462 kPa for a mass of -1). ZeroDivisionError,
KeyError, TypeError and IndexError from deep inside, or numpy's own messages, fail the test.

Two passes: every entry against the fixed list :data:`HOSTILE` (exhaustive, deterministic),
and hypothesis drawing values of any kind (floats across their whole range, huge integers,
strings, nested lists, arrays of random shapes) for random entries and parameters.
"""

from __future__ import annotations

import dataclasses
import math
import re
from concurrent.futures import Executor

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from softgrasp import parallel, validate, verdict
from softgrasp.explore import model as explore
from softgrasp.explore import static
from softgrasp.finger import aging, kinematics, presets
from softgrasp.finger.contact import wrap_angle
from softgrasp.finger.geometry import FingerGeometry
from softgrasp.finger.model import finger_model
from softgrasp.finger.yeoh import Yeoh, neo_hookean
from softgrasp.grasp import conic, force, ga, hold, matrix, quality, sphere
from softgrasp.rig import control, experiments, placement, pneumatics, protocol, shapes
from softgrasp.rig.system import Rig
from softgrasp.studies import eta_force, pressure_scan, rig as rig_studies

D = np.deg2rad
A = 0.054
SQ_A, SQ_B = np.full(4, np.pi / 2), np.arange(4) * np.pi / 2  # the equatorial square
T2_A, T2_B = experiments.table2_angles()
FINGER = finger_model()
SIZED = experiments.make_finger("sized")
SETUP = experiments.sphere_setup(SIZED)
LINE = static.finger_line(D(91.65))
GRID = {"tilt": [90.0, 100.0], "spread": [90.0], "mu": [0.5], "eta": [[1.0], [1.0]],
        "force_per_kg": [[[2.0]], [[3.0]]], "finger": [LINE, LINE]}
POINTS = matrix.contact_points(SQ_A, SQ_B, A)
NORMALS = POINTS / A
FRAMES = matrix.contact_frames(SQ_A, SQ_B)


@dataclasses.dataclass(frozen=True)
class Call:
    """One public function, the arguments that work, and what its answer must satisfy."""

    name: str
    fn: object
    kwargs: dict
    sane: object = None  # sane(result) -> True when the answer makes sense
    fuzz: tuple = ()  # the parameters to fuzz (default: every keyword that takes a value, not an object)
    aliases: dict = dataclasses.field(default_factory=dict)  # {parameter: the name its refusal may use instead}
    nan_ok: bool = False  # NaN is an answer (with its reason): ``sane`` alone judges

    @property
    def params(self):
        return self.fuzz or tuple(k for k, v in self.kwargs.items() if not _is_object(v))


def _is_object(v) -> bool:
    """A model, a setup, a grid: not a value (these are built by the package and not fuzzed)."""
    return not isinstance(v, (int, float, str, bool, tuple, list, np.ndarray, type(None)))


def nonnegative(r):
    return bool(np.all(np.asarray(r, dtype=float) >= 0))


def outcome_sane(o):
    return o.message != "" or (math.isfinite(o.eta) and (not o.feasible or o.min_force >= 0))


def evaluate(**settings):
    """The explorer's outcome; its message (a refusal, shown in the page) is raised as the refusal it is, and the
    epsilon not asked for is not computed (NaN by design), so it is left out."""
    o = explore.evaluate(explore.Settings(**settings))
    if o.message:
        raise ValueError(o.message)
    other = "epsilon_linf" if settings.get("epsilon") == "l1" else "epsilon_l1"
    return dataclasses.replace(o, **{other: 0.0})


def pressures_sane(r):
    p, why = r
    return all((math.isnan(v) and w) or (v >= 0 and not w) for v, w in zip(p, why))


CALLS = [
    # grasp
    Call("matrix.contact_points", matrix.contact_points, dict(alpha=SQ_A, beta=SQ_B, radius=A)),
    Call("matrix.grasp_matrix", matrix.grasp_matrix, dict(points=POINTS, variant="corrected")),
    Call("matrix.eta", matrix.eta, dict(alpha=SQ_A, beta=SQ_B, radius=A, variant="corrected"), nonnegative),
    Call("matrix.eta_upper_bound", matrix.eta_upper_bound, dict(n_contacts=4, radius=A), nonnegative),
    Call("matrix.eta_equatorial_polygon", matrix.eta_equatorial_polygon, dict(n_contacts=4, radius=A), nonnegative),
    Call("matrix.eta_optimum", matrix.eta_optimum, dict(n_contacts=4, radius=A, hemisphere=True), nonnegative),
    Call("matrix.contact_frames", matrix.contact_frames, dict(alpha=SQ_A, beta=SQ_B)),
    Call("hold.normal_frames", hold.normal_frames, dict(normal=-NORMALS)),
    Call("matrix.skew", matrix.skew, dict(r=POINTS[0])),
    Call("matrix.cross_matrix", matrix.cross_matrix, dict(r=POINTS[0], variant="printed")),
    Call("sphere.contacts", sphere.contacts, dict(alpha=SQ_A, beta=SQ_B)),
    Call("force.friction_cone", force.friction_cone, dict(mu=0.5, facets=8, cone="inner")),
    Call("force.min_grasp_force", force.min_grasp_force,
         dict(alpha=SQ_A, beta=SQ_B, radius=A, mass=0.3, mu=0.5, facets=8, cone="exact", g=9.81)),
    Call("force.min_normal_force", force.min_normal_force,
         dict(alpha=SQ_A, beta=SQ_B, radius=A, mass=0.3, mu=0.5, facets=8, cone="inner", g=9.81)),
    Call("quality.cone_edges", quality.cone_edges, dict(mu=0.5, facets=8)),
    Call("quality.primitive_wrenches", quality.primitive_wrenches, dict(alpha=SQ_A, beta=SQ_B, radius=A, mu=0.5,
                                                                       facets=6)),
    Call("quality.epsilon", quality.epsilon, dict(alpha=SQ_A, beta=SQ_B, radius=A, mu=0.5, facets=6, norm="l1"),
         nonnegative),
    Call("quality.singular_values", quality.singular_values, dict(alpha=SQ_A, beta=SQ_B, radius=A, scaled=True),
         nonnegative),
    Call("quality.quality", quality.quality, dict(alpha=SQ_A, beta=SQ_B, radius=A, mu=0.5, mass=0.3,
                                                  variant="corrected", facets=6, cone="exact", epsilon_facets=4)),
    Call("quality.linf_candidates", quality.linf_candidates, dict(n=4, m=4), nonnegative),
    Call("ga.optimize", ga.optimize, dict(radius=A, fingers=3, alpha_range=(0.0, np.pi / 2),
                                          beta_range=(0.0, 2 * np.pi), objective="eta", config="paper", seed=0,
                                          mass=None, mu=None, variant="corrected", chunks=1, progress=False,
                                          require_hold=False, cone="exact", facets=8, population=4,
                                          generations=1)),
    Call("ga.optimize(force)", ga.optimize, dict(radius=A, fingers=3, objective="force", config="paper",
                                                 mass=0.3, mu=0.5, population=4, generations=1),
         fuzz=("mass", "mu")),
    Call("hold.hold_socp", hold.hold_socp, dict(points=POINTS, frames=FRAMES, mu=0.5,
                                                wrench=np.array([0, 0, 2.943, 0, 0, 0.0]), offset=0.0, slope=1.0,
                                                normal="at_most", s_max=math.inf)),
    Call("hold.holding_pressure", hold.holding_pressure,
         dict(points=POINTS, normals=NORMALS, touched=np.ones(4, bool), touch_pressure=np.full(4, 5e3),
              slope=np.full(4, 1e-4), centre=np.zeros(3), mass=0.3, mu=0.5, p_max=80e3, g=9.81),
         lambda h: h.pressure is None or h.pressure >= 0),
    Call("hold.symmetric_holding_pressure", hold.symmetric_holding_pressure,
         dict(touch_pressure=5e3, slope=1e-4, alpha=D(100.0), mass=0.3, mu=0.5, n=4, g=9.81), nonnegative),
    # finger
    Call("kinematics.bending_angle", kinematics.bending_angle, dict(k=10.0, L=0.1)),
    Call("kinematics.chord", kinematics.chord, dict(k=10.0, L=0.1), nonnegative),
    Call("kinematics.tip_position", kinematics.tip_position, dict(k=10.0, L=0.1)),
    Call("kinematics.arc_points", kinematics.arc_points, dict(k=10.0, L=0.1, n=5)),
    Call("kinematics.rotation", kinematics.rotation, dict(k=10.0, L=0.1)),
    Call("kinematics.transform", kinematics.transform, dict(k=10.0, L=0.1)),
    Call("kinematics.curvature_from_angle", kinematics.curvature_from_angle, dict(theta=1.0, L=0.1)),
    Call("kinematics.arc_through", kinematics.arc_through, dict(x=-0.02, z=0.08)),
    Call("contact.wrap_angle", wrap_angle, dict(length=0.1, radius=A, alpha=D(100.0), mount_angle=0.0)),
    Call("model.finger_model", finger_model, dict(material="paper", channel="step", stiffness_factor=1.0)),
    Call("FingerModel.bending_angle", FINGER.bending_angle, dict(pressure=20e3), nonnegative),
    Call("FingerModel.curvature", FINGER.curvature, dict(pressure=20e3), nonnegative),
    Call("FingerModel.linear_bending_angle", FINGER.linear_bending_angle, dict(pressure=20e3), nonnegative),
    Call("FingerModel.pressure_for_angle", FINGER.pressure_for_angle, dict(theta=0.5), nonnegative),
    Call("FingerModel.tip_position", FINGER.tip_position, dict(pressure=20e3)),
    Call("FingerModel.end_displacement", FINGER.end_displacement, dict(pressure=20e3)),
    Call("FingerModel.arc", FINGER.arc, dict(pressure=20e3, n=5)),
    Call("FingerModel.top_stretch", FINGER.top_stretch, dict(pressure=20e3), nonnegative),
    Call("FingerModel.top_stress", FINGER.top_stress, dict(pressure=20e3, kind="cauchy")),
    Call("FingerModel.top_energy_density", FINGER.top_energy_density, dict(pressure=20e3), nonnegative),
    Call("FingerModel.blocked_force", FINGER.blocked_force, dict(pressure=20e3), nonnegative),
    Call("FingerModel.wrap_angle", FINGER.wrap_angle, dict(radius=A, alpha=D(100.0), mount_angle=0.0)),
    Call("FingerModel.touch_pressure", FINGER.touch_pressure, dict(radius=A, alpha=D(100.0), mount_angle=0.0),
         nonnegative),
    Call("FingerModel.contact_force", FINGER.contact_force, dict(pressure=50e3, radius=A, alpha=D(100.0),
                                                                 mount_angle=0.0), nonnegative),
    Call("FingerModel.max_contact_force", FINGER.max_contact_force, dict(radius=A, alpha=D(100.0), mount_angle=0.0),
         nonnegative),
    Call("FingerModel.pressure_for_force", FINGER.pressure_for_force, dict(force=0.1, radius=A, alpha=D(100.0),
                                                                           mount_angle=0.0), nonnegative),
    Call("FingerModel.with_material", FINGER.with_material, dict(material="ecoflex-00-30")),
    Call("FingerGeometry", FingerGeometry, dict(length=0.1, width=0.02, height=0.018, n_chambers=10, pitch=0.009,
                                                gap=0.001, chamber_height=0.012, wall_thickness=0.0015,
                                                roof_thickness=0.002, bottom_thickness=0.0001, channel="step")),
    Call("presets.preset", presets.preset, dict(name="paper"), aliases={"name": "material"}),
    Call("Yeoh", Yeoh, dict(coefficients=(110e3, 20e3), density=1130.0, variant="corrected", max_stretch=3.0)),
    Call("yeoh.neo_hookean", neo_hookean, dict(C10=100e3, density=1130.0)),
    Call("aging.life_ratio", aging.life_ratio, dict(W_new=1e4, W_ref=2e4, b=2.0), nonnegative),
    Call("aging.mullins_softened", aging.mullins_softened, dict(model=FINGER, preconditioning_pressure=30e3)),
    Call("aging.damaged", aging.damaged, dict(model=FINGER, D=0.1)),
    Call("aging.fatigue_damaged", aging.fatigue_damaged, dict(model=FINGER, cycles=1e4, pressure=30e3)),
    Call("aging.fatigue_life", aging.fatigue_life, dict(model=FINGER, pressure=30e3), nonnegative),
    Call("aging.life_extension", aging.life_extension, dict(model=FINGER, pressure=30e3, reduction=0.13, b=2.0),
         nonnegative),
    Call("aging.FatigueLaw.life", lambda N0, W0, b, W: aging.FatigueLaw(N0, W0, b).life(W),
         dict(N0=1e6, W0=1e4, b=2.0, W=5e3), nonnegative),
    Call("aging.OgdenRoxburgh", aging.OgdenRoxburgh, dict(r=2.0, m=2000.0, beta=0.1)),
    Call("aging.StiffnessLoss.damage", lambda loss_at_failure, cycles, life:
         aging.StiffnessLoss(loss_at_failure).damage(cycles, life), dict(loss_at_failure=0.15, cycles=1e3, life=1e5),
         nonnegative),
    # rig
    Call("experiments.make_finger", experiments.make_finger, dict(name="default", material="paper"),
         aliases={"name": "finger"}),
    Call("experiments.sphere_setup", experiments.sphere_setup, dict(finger=SIZED, radius=A, mount_angle=D(5.0))),
    Call("experiments.shape_setup", experiments.shape_setup, dict(shape="cuboid", finger=SIZED, radius=A,
                                                                  mount_angle=D(5.0))),
    Call("experiments.check_run", experiments.check_run, dict(masses=[0.1, 0.2], trials=2, seed=1, chunk=1)),
    Call("experiments.run", experiments.run, dict(setup=SETUP, masses=[0.1], trials=1, seed=1,
                                                  positions=("optimal",), chunk=1)),
    Call("experiments.height_scan", experiments.height_scan, dict(setup=SETUP, mass=0.1, mu=0.5, heights=[0.0]),
         lambda r: all(p is None or p >= 0 for p in r["pressure"])),
    Call("protocol.Protocol", protocol.Protocol, dict(mu=0.5, mu_sd=0.05, mu_min=0.001, position_error=5e-4,
                                                      yaw_error=0.01, pressure_step=500.0, max_redraws=10)),
    Call("protocol.RandomPose", protocol.RandomPose, dict(offset=0.005, height=0.01, yaw=0.5)),
    Call("protocol.trial_rng", protocol.trial_rng, dict(seed=1, position="random", trial=3)),
    Call("protocol.run_trial", protocol.run_trial, dict(setup=SETUP, position="optimal", masses=[0.1], seed=1,
                                                        trial=0),
         lambda r: all(p is None or p >= 0 for p in r["recorded"])),
    Call("shapes.Sphere", shapes.Sphere, dict(radius=A)),
    Call("shapes.Cylinder", shapes.Cylinder, dict(radius=0.04, height=0.1)),
    Call("shapes.Cuboid", shapes.Cuboid, dict(width=0.05, depth=0.05, height=0.1)),
    Call("shapes.same_volume_shapes", shapes.same_volume_shapes, dict(volume=6e-4, cylinder_aspect=1.0,
                                                                      cuboid_aspect=1.0)),
    Call("placement.Pose", placement.Pose, dict(x=0.0, y=0.0, z=-0.1, yaw=0.0)),
    Call("pneumatics.orifice_flow", pneumatics.orifice_flow, dict(p_up=2e5, p_down=1e5, area=1e-6)),
    Call("pneumatics.Sensor", pneumatics.Sensor, dict(noise=200.0, resolution=100.0, rate=1000.0)),
    Call("pneumatics.Pneumatics", pneumatics.Pneumatics, dict(supply_gauge=2e5, receiver_volume=1e-3)),
    Call("control.PLC", control.PLC, dict(scan_time=0.01, relay_delay=0.005)),
    Call("control.grasp_program", control.grasp_program, dict(ventilate_at=0.05, hold_at=1.0, release_at=2.0)),
    Call("Rig.simulate", Rig(SIZED).simulate, dict(set_pressure=20e3, t_end=0.2, seed=0, dt_out=0.05)),
    # explore and studies
    Call("explore.symmetric_layout", explore.symmetric_layout, dict(fingers=4, tilt=D(95.0), spread=D(90.0))),
    Call("explore.evaluate", evaluate,
         dict(fingers=4, layout="symmetric", tilt=D(95.0), spread=D(90.0), radius=A, mass=0.1, mu=0.5,
              variant="corrected", epsilon="l1"), outcome_sane),
    Call("explore.finger_pressures", explore.finger_pressures, dict(forces=[0.1, 0.2], radius=A,
                                                                    alpha=[D(100.0), D(100.0)]), pressures_sane,
         nan_ok=True),
    Call("static.axis", static.axis, dict(start=0.0, stop=1.0, step=0.25)),
    Call("static.required_pressure", static.required_pressure, dict(force=0.1, line=LINE),
         lambda p: math.isnan(p) or p >= 0, nan_ok=True),
    Call("static.lookup", static.lookup, dict(data=GRID, tilt_deg=95.0, spread_deg=90.0, mu=0.5, mass_kg=0.1),
         lambda r: all(math.isnan(r[k]) or r[k] >= 0 for k in ("force", "pressure")), nan_ok=True),
    Call("eta_force.random_grasps", eta_force.random_grasps, dict(count=3, fingers=4, alpha_range=(0.0, np.pi),
                                                                  beta_range=(0.0, 2 * np.pi), seed=0)),
    Call("eta_force.ring", eta_force.ring, dict(alpha=D(100.0), fingers=4, beta0=0.0)),
    Call("eta_force.rotated", eta_force.rotated, dict(alpha=SQ_A, beta=SQ_B, axis=(1.0, 0.0, 0.0), angle=0.3)),
    Call("eta_force.mirrored", eta_force.mirrored, dict(alpha=SQ_A, beta=SQ_B)),
    Call("eta_force.tilt_family", eta_force.tilt_family, dict(alpha=SQ_A, beta=SQ_B, tilts=[0.0, 0.2])),
    Call("eta_force.min_forces", eta_force.min_forces, dict(alpha=np.stack([SQ_A, T2_A]), beta=np.stack([SQ_B, T2_B]),
                                                            radius=A, mass=0.3, mu=0.5, chunk=1),
         lambda f: bool(np.all((np.asarray(f) >= 0) | np.isinf(f)))),
    Call("eta_force.rank_correlation", eta_force.rank_correlation, dict(eta=[1.0, 2.0, 3.0, 4.0],
                                                                        force=[4.0, 3.0, 2.5, 1.0]),
         lambda r: math.isnan(r.rho) or -1 <= r.rho <= 1, nan_ok=True),  # undefined for constant values, < 3 grasps
    Call("eta_force.force_reduction", eta_force.force_reduction,
         dict(alpha=SQ_A, beta=SQ_B, random_alpha=np.stack([T2_A, T2_A]), random_beta=np.stack([T2_B, SQ_B]),
              radius=A, mass=0.3, mu=0.5)),
    Call("pressure_scan.pressure_scan", pressure_scan.pressure_scan,
         dict(finger=SIZED, mass=0.1, mu=0.5, alphas=[D(95.0), D(100.0), D(105.0)]),
         lambda r: all(p is None or p >= 0 for p in r["pressure_kpa"])),
    Call("studies.pressure_optimum", rig_studies.pressure_optimum, dict(finger=SIZED, mass=0.1, mu=0.5,
                                                                        heights=[0.0, 0.002])),
    # foundations
    Call("verdict.within", verdict.within, dict(ours=1.0, paper=1.05, rel_tol=0.1)),
    Call("verdict.compare", verdict.compare, dict(claim_id="x", ours=1.0, paper=1.05, rel_tol=0.1), nan_ok=True),
    Call("parallel.check_scheduler", parallel.check_scheduler, dict(address="tcp://127.0.0.1:8786"),
         aliases={"address": "scheduler"}),
    Call("parallel.executor", lambda workers, jobs: parallel.executor(workers=workers, jobs=jobs).__enter__(),
         dict(workers=0, jobs=2), lambda ex: isinstance(ex, Executor)),
]

HOSTILE = [math.nan, math.inf, -math.inf, -1.0, -1e300, 1e300, 0.0, -0.0, 10**30, "abc", "", None, True,
           1j, [], np.empty(0), np.zeros((2, 2, 2)), [math.nan, 1.0], {"a": 1}, object()]


def _finite(x, depth=0) -> bool:
    """No NaN in an answer (dataclass fields, dicts, sequences, arrays); ``residual``-like fields may be NaN."""
    if depth > 4 or x is None or isinstance(x, (str, bytes, bool)):
        return True
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        return all(_finite(getattr(x, f.name), depth + 1) for f in dataclasses.fields(x)
                   if f.name not in ("residual", "message", "reasons"))
    if isinstance(x, dict):
        return all(_finite(v, depth + 1) for v in x.values())
    if isinstance(x, (list, tuple)):
        return all(_finite(v, depth + 1) for v in x[:50])
    if isinstance(x, (float, np.floating)):
        return not math.isnan(x)
    if isinstance(x, np.ndarray) and x.dtype.kind == "f":
        return not np.any(np.isnan(x))
    return True


def _finite_number(value) -> bool:
    try:
        arr = np.asarray(value)
        return arr.dtype.kind in "iuf" and arr.size > 0 and bool(np.all(np.isfinite(arr)))
    except (TypeError, ValueError):
        return False


def attempt(call: Call, param: str, value) -> str | None:
    """What is wrong with ``call`` given ``value`` for ``param`` (``None``: a clear refusal or a sane answer).

    A refusal must be a ValueError of one line naming ``param`` (or the name the table allows for it). A
    SolverError (the solver's own words) is an answer to extreme finite numbers only: NaN and infinities
    never reach a solver.
    """
    kwargs = {**call.kwargs, param: value}
    where = f"{call.name}({param}={validate.fmt(value)})"
    names = (param, call.aliases.get(param, param))
    try:
        with np.errstate(all="ignore"):
            result = call.fn(**kwargs)
    except ValueError as exc:
        text = str(exc)
        if "\n" in text:
            return f"{where}: a refusal of several lines: {text!r}"
        if not any(re.search(rf"(^|[^A-Za-z0-9_]){re.escape(n)}([^A-Za-z0-9_]|$)", text) for n in names):
            return f"{where}: refused without naming {param!r}: {text}"
        return None
    except force.SolverError as exc:
        return None if _finite_number(value) else f"{where}: a non-finite value reached the solver: {exc}"
    except Exception as exc:  # noqa: BLE001 - that is what the fuzz looks for
        return f"{where}: {type(exc).__name__} from inside: {exc}"
    if not call.nan_ok and not _finite(result):
        return f"{where}: accepted, and answered NaN"
    try:
        sane = call.sane is None or call.sane(result)
    except (TypeError, ValueError):
        sane = False
    if not sane:
        return f"{where}: accepted, and answered nonsense: {validate.fmt(result)}"
    return None


@pytest.mark.parametrize("call", CALLS, ids=[c.name for c in CALLS])
def test_the_good_arguments_work(call):
    result = call.fn(**call.kwargs)
    assert _finite(result) and (call.sane is None or call.sane(result))


@pytest.mark.parametrize("call", CALLS, ids=[c.name for c in CALLS])
def test_every_hostile_value_is_refused_by_name_or_answered_sanely(call):
    problems = [p for param in call.params for value in HOSTILE if (p := attempt(call, param, value))]
    assert not problems, "\n".join(problems)


def anything():
    """Any value a hostile caller might pass."""
    scalars = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**40, 10**40),
                        st.text(max_size=4), st.none(), st.booleans(), st.complex_numbers(allow_nan=True))
    arrays = st.tuples(st.lists(st.integers(0, 4), max_size=3), st.floats(allow_nan=True, allow_infinity=True)).map(
        lambda t: np.full(t[0], t[1]))
    return st.one_of(scalars, arrays, st.lists(scalars, max_size=5), st.lists(st.lists(scalars, max_size=3),
                                                                              max_size=3))


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(CALLS).flatmap(lambda c: st.tuples(st.just(c), st.sampled_from(c.params))), anything())
def test_any_value_is_refused_by_name_or_answered_sanely(call_param, value):
    call, param = call_param
    problem = attempt(call, param, value)
    assert problem is None, problem


def test_the_defects_the_hostile_user_found_are_refused_by_name():
    with pytest.raises(ValueError, match=r"^chunk must be an integer >= 1, got -1$"):
        experiments.run(SETUP, [0.1], 1, 1, chunk=-1)  # it returned no trials
    with pytest.raises(ValueError, match=r"^mass_kg must be in \[0, 1000\] kg, got -1$"):
        static.lookup(GRID, 95.0, 90.0, 0.5, -1.0)  # a negative mass read as a negative pressure
    with pytest.raises(ValueError, match=r"^force must be >= 0, got -1$"):
        static.required_pressure(-1.0, LINE)
    with pytest.raises(ValueError, match=r"^mass must be in \[0, 1000\] kg, got -1$"):
        hold.symmetric_holding_pressure(5e3, 1e-4, D(100.0), -1.0, 0.5)
    with pytest.raises(ValueError, match=r"^generations must be"):
        ga.optimize(A, 3, population=4, generations=-1)
    assert ga.optimize(A, 3, population=4.0, generations=1.0).nevals > 0  # whole numbers as floats are whole


def test_a_solver_failure_in_the_rigs_holding_problem_is_raised_never_not_held(monkeypatch):
    call = next(c for c in CALLS if c.name == "hold.holding_pressure")
    assert call.fn(**call.kwargs).held  # it holds with a working solver
    monkeypatch.setattr(conic, "solve_socp", lambda Geq, *a, **k: ("InsufficientProgress", np.zeros(Geq.shape[1] + 1)))
    with pytest.raises(force.SolverError, match="InsufficientProgress"):
        call.fn(**call.kwargs)
