"""The finite-element finger: element, material, follower load, Newton (physics checks, quick meshes)."""

import math

import numpy as np
import pytest
import skfem
import triangle

from softgrasp.finger import presets
from softgrasp.fem import budget, kernels
from softgrasp.fem.assembly import SectionAssembly
from softgrasp.fem.budget import check_memory, memory_estimate
from softgrasp.fem.mesh import mesh_finger
from softgrasp.finger.geometry import FingerGeometry
from softgrasp.fem.model import SectionModel
from softgrasp.fem.solver import NewtonSettings, Unreachable, newton, solve_path
from softgrasp.fem.state import SectionState
from softgrasp.fem.case import Case
from softgrasp.fem.study import run

YEOH = presets.preset("paper")


def _mesh(polygon, area):
    seg = np.column_stack([np.arange(len(polygon)), (np.arange(len(polygon)) + 1) % len(polygon)])
    out = triangle.triangulate({"vertices": polygon, "segments": seg}, f"pq30a{area:.15f}Q")
    return skfem.MeshTri(out["vertices"].T.copy(), out["triangles"].T.copy())


def _fix(model, mask_x=None, mask_y=None):
    ub = model.basis()
    parts = [model.inactive]
    if mask_x is not None:
        parts.append(ub.get_dofs(mask_x).all("u^1"))
    if mask_y is not None:
        parts.append(ub.get_dofs(mask_y).all("u^2"))
    return np.unique(np.concatenate(parts))


def test_kernel_tangents_match_finite_differences():
    rng = np.random.default_rng(1)
    F = np.eye(2)[:, :, None, None] + 0.3 * rng.standard_normal((2, 2, 3, 2))
    p, dF, e = 2e4 * rng.standard_normal((3, 2)), rng.standard_normal((2, 2, 3, 2)), 1e-7
    for f in (lambda G: kernels.yeoh_mixed(G, p, YEOH.coefficients)[:2], lambda G: kernels.svk(G, 1e9, 2e9)[:2]):
        P, A = f(F)
        fd = (f(F + e * dF)[0] - f(F - e * dF)[0]) / (2 * e)
        assert np.allclose(fd, np.einsum("ijkl...,kl...->ij...", A, dF), rtol=1e-6, atol=1e-8 * np.abs(P).max())


def test_patch_test_reproduces_a_homogeneous_deformation():
    poly = np.array([[0, 0], [0.01, 0], [0.012, 0.008], [0.003, 0.011]], float)
    mesh = _mesh(poly, 2e-6)
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), silicone_material=YEOH)
    Fbar = np.array([[1.15, 0.08], [-0.05, 0.93]])
    ub = model.basis()
    x = np.zeros(model.N)
    X = ub.doflocs
    u = (Fbar - np.eye(2)) @ X
    bnd = ub.get_dofs(mesh.boundary_facets())
    exact = np.where(np.arange(model.Nu) % 2 == 0, u[0], u[1])  # dofs alternate x, y
    x[: model.Nu] = exact + 2e-5 * np.random.default_rng(0).standard_normal(model.Nu)  # perturbed inside
    x[bnd.all()] = exact[bnd.all()]
    ok, it, _ = newton(model, x, np.union1d(bnd.all(), model.inactive), 0.0,
                       settings=NewtonSettings(rtol=1e-12, max_iterations=20))
    assert ok and it >= 2
    assert np.allclose(x[: model.Nu], exact, atol=1e-12)
    J = np.linalg.det(Fbar)
    assert np.allclose(x[model.p_dofs], model.K * (J - 1), rtol=1e-8)  # p = K (J - 1): uniform


def test_the_assembled_tangent_is_the_residuals_derivative_and_the_state_reads_a_homogeneous_stretch():
    poly = np.array([[0, 0], [0.01, 0], [0.012, 0.008], [0.003, 0.011]], float)
    mesh = _mesh(poly, 4e-6)
    bottom = mesh.boundary_facets()[:3]
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), pressure_facets=bottom, silicone_material=YEOH)
    assert isinstance(model, SectionAssembly) and isinstance(model, SectionState)
    rng = np.random.default_rng(2)
    x, d, e = 1e-4 * rng.standard_normal(model.N), rng.standard_normal(model.N), 1e-7
    x[model.Nu:] *= 1e8  # p on the scale of a stress (Pa)
    d[model.Nu:] *= 1e8
    R, K, _ = model.residual(x, 2e3)
    fd = (model.residual(x + e * d, 2e3, tangent=False)[0] - model.residual(x - e * d, 2e3, tangent=False)[0]) / (2 * e)
    np.testing.assert_allclose(K @ d, fd, rtol=1e-5, atol=1e-6 * np.abs(fd).max())
    K0 = model.residual(x, 0.0)[1]  # no follower load: a hyperelastic body's tangent is symmetric
    assert abs(K0 - K0.T).max() <= 1e-9 * abs(K0).max()
    Fbar = np.diag([1.1, 0.95])  # a homogeneous stretch, read back by the state queries
    y = np.zeros(model.N)
    X = model.basis().doflocs
    y[: model.Nu] = np.where(np.arange(model.Nu) % 2 == 0, ((Fbar - np.eye(2)) @ X)[0], ((Fbar - np.eye(2)) @ X)[1])
    np.testing.assert_allclose(model.displacement(y), (Fbar - np.eye(2)) @ mesh.p, atol=1e-15)
    assert model.min_volume_ratio(y) == pytest.approx(1.1 * 0.95, rel=1e-12)
    np.testing.assert_allclose(model.stresses(y)["J"], 1.1 * 0.95, rtol=1e-12)


def test_the_memory_estimate_grows_like_the_cube_of_the_refinement_and_names_the_flag(monkeypatch):
    coarse, fine = Case(mesh_size=2e-3), Case(mesh_size=1e-3)
    assert 7.0 < memory_estimate(fine) / memory_estimate(coarse) < 8.0  # the banded LU's 1/h^3 over the assembly's 1/h^2
    check_memory(coarse)  # fits
    monkeypatch.setattr(budget, "MEMORY_FRACTION", 1e-6)
    with pytest.raises(ValueError, match=r"^--mesh-size-mm must be >= [0-9.]+ mm for this finger .* got 1$"):
        check_memory(fine, "--mesh-size-mm", 1e3, "mm")


@pytest.mark.parametrize("stretch", [1.3, 2.0])
def test_block_in_plane_strain_tension_matches_yeoh_planar_nominal_stress(stretch):
    a, b = 0.01, 0.004
    mesh = _mesh(np.array([[0, 0], [a, 0], [a, b], [0, b]], float), 1e-6)
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), silicone_material=YEOH, bulk_ratio=1e4)
    ub = model.basis()
    left, right = ub.get_dofs(lambda X: X[0] < 1e-12), ub.get_dofs(lambda X: X[0] > a - 1e-12)
    corner = ub.get_dofs(lambda X: (X[0] < 1e-12) & (X[1] < 1e-12))
    fixed = np.unique(np.concatenate([left.all("u^1"), right.all("u^1"), corner.all("u^2"), model.inactive]))
    x = np.zeros(model.N)
    settings = NewtonSettings(rtol=1e-10, max_iterations=30)
    X, even = ub.doflocs, np.arange(model.Nu) % 2 == 0
    for s in np.linspace(1.0, stretch, 6)[1:]:  # stretch in steps, from the homogeneous guess
        x[: model.Nu] = np.where(even, (s - 1.0) * X[0], (1.0 / s - 1.0) * X[1])
        ok, *_ = newton(model, x, fixed, 0.0, settings=settings)
        assert ok
    R = model.residual(x, tangent=False)[0]
    force = R[right.all("u^1")].sum()  # N per m of thickness
    # plane strain, free faces: the planar (pure shear) test of softgrasp.material
    assert force / b == pytest.approx(float(YEOH.nominal_stress(stretch, "planar")), rel=2e-3)


def _quarter_ring(ra, rb, n, area, **model_kwargs):
    """A quarter of a thick ring (radii ``ra`` < ``rb``, m), pressurised inside, on symmetry rollers: model, fixed dofs."""
    th = np.linspace(0, np.pi / 2, n + 1)
    poly = np.vstack([np.column_stack([rb * np.cos(th), rb * np.sin(th)]),
                      np.column_stack([ra * np.cos(th[::-1]), ra * np.sin(th[::-1])])])
    mesh = _mesh(poly, area)
    bf = mesh.boundary_facets()
    inner = bf[np.hypot(*mesh.p[:, mesh.facets[:, bf]].mean(axis=1)) < 1.01 * ra]
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), pressure_facets=inner, silicone_material=YEOH,
                         **model_kwargs)
    return model, _fix(model, lambda X: X[0] < 1e-12, lambda X: X[1] < 1e-12)


def test_follower_pressure_on_a_thick_cylinder_matches_lame():
    ra, rb = 0.01, 0.02
    model, fixed = _quarter_ring(ra, rb, 48, 2e-6, bulk_ratio=100.0)
    mesh = model.mesh
    x, P = np.zeros(model.N), 200.0  # small strain: 0.2 kPa on mu = 0.22 MPa
    assert newton(model, x, fixed, P)[0]
    U, X = model.displacement(x), mesh.p
    r = np.hypot(*X)
    ur = (U * X).sum(axis=0) / r
    mu, K = model.mu, model.K
    E, nu = 9 * K * mu / (3 * K + mu), (3 * K - 2 * mu) / (2 * (3 * K + mu))
    A, B = P * ra**2 / (rb**2 - ra**2), P * ra**2 * rb**2 / (rb**2 - ra**2)
    exact = (1 + nu) / E * ((1 - 2 * nu) * A * r + B / r)  # Lame, plane strain
    assert np.max(np.abs(ur - exact)) < 5e-3 * exact.max()


def test_newton_converges_quadratically_near_the_solution():
    model, fixed = _quarter_ring(0.01, 0.02, 24, 4e-6)
    x = np.zeros(model.N)
    ok, it, hist = newton(model, x, fixed, 40e3, settings=NewtonSettings(rtol=1e-13, max_iterations=20))
    assert ok and it >= 3
    r = np.array(hist)
    tail = r[(r < 1e-2) & (r > 1e-11)]  # near the solution, above round-off
    assert len(tail) >= 2
    assert np.all(tail[1:] <= 50 * tail[:-1] ** 2)


def test_zero_pressure_gives_zero_displacement():
    res = run(Case(pressures=(0.0,), quick=True))
    row = res["rows"][0]
    assert row["bending_angle_deg"] == 0.0 and row["tip_x_mm"] == 0.0 and row["tip_y_mm"] == 0.0
    assert np.all(res["fields"][0]["points"] == res["mesh"]["reference"])


@pytest.mark.parametrize("channel", ["step", "sine", "ramp"])
def test_every_channel_meshes_and_bends_towards_the_bottom_layer(channel):
    res = run(Case(channel=channel, pressures=(100.0,), quick=True))  # one load step of 0.1 kPa
    row = res["rows"][0]
    assert row["reached"] and row["bending_angle_deg"] > 0.01 and row["tip_y_mm"] > 0 and row["tip_x_mm"] < 0
    assert 0 < row["stress_p99_mpa"] <= row["max_von_mises_mpa"] and row["stress_mpa"] > 0


@pytest.mark.parametrize("changes, match", [({"mesh_size": -1.0}, "mesh_size"),
                                            ({"pressures": (300e3,)}, "pressure"),
                                            ({"pressures": (20e3, 10e3)}, "pressure"),
                                            ({"channel": "zigzag"}, "channel")])
def test_bad_input_names_the_parameter(changes, match):
    with pytest.raises(ValueError, match=match):
        Case(**changes)


def test_bad_geometry_names_the_parameter():
    with pytest.raises(ValueError, match="fillet_radius"):
        mesh_finger(FingerGeometry(), 1e-3, fillet_radius=5e-3)
    with pytest.raises(ValueError, match="mesh_size"):
        mesh_finger(FingerGeometry(), 0.0)


def test_unreachable_pressure_names_the_parameter():
    fm = mesh_finger(FingerGeometry(), 3e-3)
    model = SectionModel(fm.mesh, fm.silicone, fm.bottom, fm.cavity_facets)
    fixed = model.basis().get_dofs(facets=fm.base_facets).all()
    with pytest.raises(Unreachable, match="pressure must be <="):
        solve_path(model, fixed, [50e3], NewtonSettings(max_iterations=1, min_step=500.0))


def test_blocked_tip_pushes_towards_the_bending_side_in_balance_with_the_base():
    case = Case(pressures=(50.0, 100.0, 1e3), quick=True, mesh_size=3e-3, blocked=True, section="plane-strain")
    f_a, f_b, f1 = (row["blocked_force_n"] for row in run(case, keep_fields=False)["rows"])
    free = run(Case(pressures=(1e3,), quick=True, mesh_size=3e-3, section="plane-strain"), keep_fields=False)["rows"][0]
    assert free["tip_y_mm"] > 0 and f1 > 0  # the free tip moves to the bending side; held, it pushes there
    assert f_b / f_a == pytest.approx(2.0, rel=0.01)  # linear at small pressure
    assert f1 < 10 * f_b  # softening beyond: the held finger's S-shape grows (it buckles near 23 kPa)
    # the pressure on closed cavities has no resultant: the base holds exactly what the tip support does
    from softgrasp.fem import mesh as fmesh, solver
    from softgrasp.fem.study import _build

    fm = fmesh.mesh_finger(case.finger_geometry(), case.mesh_size)
    model, fixed = _build(case, fm)
    (x,), _ = solver.solve_path(model, fixed, [1e3], NewtonSettings(rtol=1e-8), scale_h=case.mesh_size)
    R = model.residual(x, 1e3, tangent=False)[0]
    base = model.basis().get_dofs(facets=fm.base_facets).all("u^2")
    tip = model.basis().get_dofs(lambda X: X[0] > fm.geometry.length * (1 - 1e-9)).all("u^2")
    assert R[base].sum() == pytest.approx(-R[tip].sum(), rel=1e-6)
    assert R[tip].sum() * fm.geometry.width == pytest.approx(f1, rel=1e-3)


def test_the_grasp_load_unbends_the_ventilated_finger_and_a_force_it_cannot_carry_is_named():
    free = run(Case(pressures=(5e3,), quick=True, mesh_size=3e-3), keep_fields=False)
    held = run(Case(pressures=(5e3,), quick=True, mesh_size=3e-3, grasp_force=0.002), keep_fields=False)
    assert held["rows"][0]["reached"] and held["grasp_limit_n"] is None
    assert 0 < held["rows"][0]["bending_angle_deg"] < free["rows"][0]["bending_angle_deg"]
    assert [s[0] for s in held["steps"]][-1] == 5e3  # the force is ramped in at the ventilation pressure
    with pytest.raises(ValueError, match="pressure must be one value"):
        Case(pressures=(5e3, 10e3), grasp_force=1.0)
    with pytest.raises(ValueError, match="grasp_load"):
        Case(pressures=(5e3,), grasp_force=1.0, grasp_load="sideways")
