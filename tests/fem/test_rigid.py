"""The rigid circle's contact and the displacement-controlled press (physics checks, coarse meshes)."""

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import skfem
from skfem.models.elasticity import lame_parameters, linear_elasticity

from softgrasp.fem import press, solver, sweep
from softgrasp.fem.contact import Surface
from softgrasp.fem.model import SectionModel
from softgrasp.fem.rigid import Circle, circle_contact, circle_gaps
from softgrasp.fem.case import CONTACT_DEPTH, CONTACT_PENALTY, CONTACT_REPORT, CONTACT_TOL, Case
from softgrasp.fem.study import run

B, H = 10e-3, 5e-3  # the block (m)
FLAT = 1e4  # a circle this large (m) is flat over the block: 1e-9 m of gap variation (its gaps round off at ~2e-12 m)


def _block(nx=6, ny=3, b=B, h=H):
    return skfem.MeshTri.init_tensor(np.linspace(0.0, b, nx + 1), np.linspace(0.0, h, ny + 1))


def test_the_contact_tangent_is_the_derivative_of_the_contact_forces():
    rng = np.random.default_rng(1)
    c, R = np.array([0.1, -0.2]), 0.05
    ang = rng.uniform(0, 2 * np.pi, 8)
    x = c + (R + rng.uniform(-2e-5, 1e-6, 8))[:, None] * np.column_stack([np.cos(ang), np.sin(ang)])
    w, lam = rng.uniform(1e-4, 1e-3, 8), rng.uniform(0.0, 5e3, 8)
    _, f, K, _ = circle_contact(x, w, c, R, CONTACT_PENALTY, lam)
    e = 1e-9
    for i in range(2):
        dx = np.zeros_like(x)
        dx[:, i] = e
        fp = circle_contact(x + dx, w, c, R, CONTACT_PENALTY, lam, tangent=False)[1]
        fm = circle_contact(x - dx, w, c, R, CONTACT_PENALTY, lam, tangent=False)[1]
        assert np.allclose(-(fp - fm) / (2 * e), K[:, :, i], rtol=1e-5, atol=1e-6 * np.abs(K).max())


def test_the_section_tangent_with_the_circle_matches_a_finite_difference_of_the_residual():
    mesh = _block(3, 2)
    bf = mesh.boundary_facets()
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), contact=(bf, CONTACT_PENALTY, CONTACT_DEPTH, CONTACT_REPORT),
                         rigid=(0.027, CONTACT_PENALTY))
    circle = model.rigid
    top = int(np.argmin(np.linalg.norm(circle.X - [B / 2, H], axis=1)))
    circle.place(np.zeros(model.Nu), top, [0.0, 1.0])
    circle.centre = circle.centre - [0.0, 0.2e-3]  # 0.2 mm into the block
    x = np.zeros(model.N)
    x[: model.Nu] = 1e-6 * np.random.default_rng(2).standard_normal(model.Nu)
    R0, K, _ = model.residual(x)
    assert circle.add(x[: model.Nu], np.zeros(model.N), model.N, False)[1] >= 2  # nodes touching
    cols = np.unique(circle.dofs[circle.gaps(x[: model.Nu]) < 0].ravel())
    e = 1e-10
    for j in cols:
        dx = np.zeros(model.N)
        dx[j] = e
        fd = (model.residual(x + dx, tangent=False)[0] - model.residual(x - dx, tangent=False)[0]) / (2 * e)
        assert np.allclose(K[:, j].toarray().ravel(), fd, rtol=1e-4, atol=1e-5 * np.abs(fd).max())


def test_zero_displacement_gives_zero_force():
    mesh = _block()
    ub = skfem.Basis(mesh, skfem.ElementVector(skfem.ElementTriP2()))
    circle = Circle.on(Surface(ub, mesh, mesh.boundary_facets(), np.arange(mesh.t.shape[1])), 0.027, CONTACT_PENALTY)
    u = np.zeros(ub.N)
    assert circle.force(u).tolist() == [0.0, 0.0]  # not placed: no contact
    node = int(np.argmin(np.linalg.norm(circle.X - [B / 2, H], axis=1)))
    circle.place(u, node, [0.0, 1.0])
    assert circle.gaps(u).min() == pytest.approx(0.0, abs=1e-12)  # touching, nowhere inside
    R = np.zeros(ub.N)
    assert circle.add(u, R, ub.N)[1] == 0 and not R.any()
    assert np.all(circle.force(u) == 0.0) and circle.penetration(u) == 0.0


def test_gaps_and_normals_of_the_circle():
    g, n, r = circle_gaps([[3.0, 4.0], [0.0, 0.5]], [0.0, 0.0], 1.0)
    assert g.tolist() == [4.0, -0.5] and np.allclose(n, [[0.6, 0.8], [0.0, 1.0]]) and r.tolist() == [5.0, 0.5]


def test_a_flat_circle_compresses_a_linear_block_as_the_closed_form_and_the_support_carries_the_reaction():
    """Frictionless uniform compression, plane strain, sides free: sigma_yy = E / (1 - nu^2) * eps_yy.

    The quadratic facets' Simpson weights make a uniform pressure exact, so the plain
    penalty's closed form, t = E' (d - s / 2) / (H + E' / eps) (``s``: the rounded corner,
    past which t = eps * overlap - eps * s / 2), holds but for the two top corners,
    whose weights carry a sixth of the side facets too (within 1 %); the Uzawa updates
    then bring the penetration to s / 2 (0.5 um, the fixed point of ``lambda <- t``) and the
    reaction to E' (d - s / 2) / H, whatever the weights.
    """
    E, nu, d = 1e6, 0.3, 50e-6
    Ep = E / (1 - nu**2)
    mesh = _block()
    ub = skfem.Basis(mesh, skfem.ElementVector(skfem.ElementTriP2()))
    Klin = skfem.asm(linear_elasticity(*lame_parameters(E, nu)), ub).tocsr()
    circle = Circle.on(Surface(ub, mesh, mesh.boundary_facets(), np.arange(mesh.t.shape[1])), FLAT, CONTACT_PENALTY)
    bottom = ub.get_dofs(lambda X: X[1] < 1e-12)
    fixed = np.union1d(bottom.all("u^2"), ub.get_dofs(lambda X: (X[0] < 1e-12) & (X[1] < 1e-12)).all("u^1"))
    free = np.setdiff1d(np.arange(ub.N), fixed)
    node = int(np.argmin(np.linalg.norm(circle.X - [B / 2, H], axis=1)))
    circle.place(np.zeros(ub.N), node, [0.0, 1.0])
    circle.centre = circle.centre - [0.0, d]

    def solve(u):
        for _ in range(30):
            R = Klin @ u
            Kc = circle.add(u, R, ub.N)[0]
            if np.linalg.norm(R[free]) < 1e-6 * Ep * d / H * B:  # round-off: |x - c| ~ 1e4 m
                return R
            u[free] -= spla.spsolve((Klin + Kc)[free][:, free].tocsc(), R[free])
        raise AssertionError("Newton did not converge")

    u = np.zeros(ub.N)
    R = solve(u)
    F = circle.force(u)
    assert circle.penetration(u) > circle.smooth  # past the rounded corner
    assert -F[1] == pytest.approx(B * Ep * (d - circle.smooth / 2) / (H + Ep / CONTACT_PENALTY), rel=1e-2)
    assert abs(F[0]) < 1e-9 * abs(F[1])
    assert R[bottom.all("u^2")].sum() == pytest.approx(-F[1], rel=1e-6)  # the support balances the contact force
    for _ in range(30):  # the multipliers converge to an overlap of half the rounded corner
        circle.augment(u)
        R = solve(u)
    assert circle.penetration(u) == pytest.approx(circle.smooth / 2, rel=1e-3)
    assert -circle.force(u)[1] == pytest.approx(B * Ep * (d - circle.smooth / 2) / H, rel=1e-4)
    assert R[bottom.all("u^2")].sum() == pytest.approx(-circle.force(u)[1], rel=1e-6)


def test_the_press_reaches_the_force_of_a_nearly_incompressible_block_with_the_closed_form_travel():
    """A Yeoh block (mu = 2 C10, K / mu = 1000) compressed by 0.2 %: sigma_yy ~ 4 mu eps (plane strain, nu -> 1/2)."""
    h, b, width = 20e-3, 10e-3, 0.02
    mesh = _block(4, 4, b, h)
    bf = mesh.boundary_facets()
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), contact=(bf, CONTACT_PENALTY, CONTACT_DEPTH, CONTACT_REPORT),
                         rigid=(FLAT, CONTACT_PENALTY))
    ub = model.basis()
    bottom = ub.get_dofs(lambda X: X[1] < 1e-12)
    fixed = np.union1d(bottom.all("u^2"), ub.get_dofs(lambda X: (X[0] < 1e-12) & (X[1] < 1e-12)).all("u^1"))
    strain = 2e-3
    Ep = 4 * model.mu / (1 + model.mu / model.K)  # plane strain E / (1 - nu^2) at nu from K / mu, to first order
    target = Ep * strain * b * width
    node = int(np.argmin(np.linalg.norm(model.rigid.X - [b / 2, h], axis=1)))
    model.rigid.place(np.zeros(model.Nu), node, [0.0, 1.0])
    out = press.press(model, fixed, model.rigid, [0.0, -1.0], target, np.zeros(model.N), 0.0, width,
                      solver.NewtonSettings(rtol=1e-6), scale_h=5e-3, first_travel=5e-6, tol=CONTACT_TOL)
    assert out["reached"] and out["stopped"] == "", out["stopped"]
    assert out["force_n"] == pytest.approx(target, rel=2e-3)
    assert 0.0 <= out["penetration"] <= CONTACT_TOL
    travel = strain * h + Ep * strain / CONTACT_PENALTY  # the block's shortening and the penalty's overlap
    assert out["travel"] == pytest.approx(travel, rel=0.02)
    assert out["path"][0] == (0.0, 0.0) and all(f1 > f0 for (_, f0), (_, f1) in zip(out["path"], out["path"][1:]))
    x = out["x"]
    R = model.residual(x, tangent=False)[0]  # internal forces minus the contact's
    free = np.setdiff1d(np.arange(model.N), np.union1d(fixed, model.inactive))
    assert np.linalg.norm(R[free]) < 1e-6 * target / width
    F = model.rigid.force(x[: model.Nu])  # the sum of the nodal contact forces (N/m)
    assert -F[1] * width == pytest.approx(out["force_n"], rel=1e-12)
    assert R[bottom.all("u^2")].sum() == pytest.approx(-F[1], rel=1e-6)  # the support balances it


def test_a_one_unit_finger_carries_a_small_grasp_force_from_the_sphere_and_reports_it(tmp_path):
    case = Case(pressures=(5e3,), quick=True, mesh_size=3e-3, units=1, grasp_force=0.002, grasp_load="sphere")
    assert "sphere_radius" not in case.inputs()["case"]  # no new Case field: the other cases' keys stay
    res = sweep.run_cached(case, tmp_path)
    again = sweep.run_cached(case, tmp_path)
    assert again["cached"] and again["grasp_path"] == res["grasp_path"] and again["stopped"] == res["stopped"]
    row = res["rows"][0]
    assert row["reached"] and res["stopped"] == "" and res["limit_pa"] is None
    assert res["grasp_force_reached_n"] == pytest.approx(0.002, rel=1e-3) == row["grasp_force_n"]
    assert 0.0 <= row["sphere_penetration_mm"] <= CONTACT_TOL * 1e3 and row["sphere_travel_mm"] > 0
    assert res["grasp_path"][0] == [0.0, 0.0] and res["grasp_path"][-1][1] == row["grasp_force_n"]
    assert [s[0] for s in res["steps"]][-1] == 5e3  # pressed at the ventilation pressure
    free = run(Case(pressures=(5e3,), quick=True, mesh_size=3e-3, units=1), keep_fields=False)["rows"][0]
    assert row["bending_angle_deg"] < free["bending_angle_deg"]  # the object unbends the finger


def test_a_press_that_cannot_reach_its_force_within_its_travel_says_so_and_keeps_the_largest_force():
    mesh = _block(2, 2)
    bf = mesh.boundary_facets()
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), contact=(bf, CONTACT_PENALTY, CONTACT_DEPTH, CONTACT_REPORT),
                         rigid=(FLAT, CONTACT_PENALTY))
    ub = model.basis()
    fixed = np.union1d(ub.get_dofs(lambda X: X[1] < 1e-12).all("u^2"),
                       ub.get_dofs(lambda X: (X[0] < 1e-12) & (X[1] < 1e-12)).all("u^1"))
    node = int(np.argmin(np.linalg.norm(model.rigid.X - [B / 2, H], axis=1)))
    model.rigid.place(np.zeros(model.Nu), node, [0.0, 1.0])
    out = press.press(model, fixed, model.rigid, [0.0, -1.0], 1e3, np.zeros(model.N), 0.0, 0.02,
                      scale_h=5e-3, first_travel=5e-6, max_travel=20e-6)
    assert not out["reached"] and "travelled 0.02 mm" in out["stopped"]
    assert out["force_n"] == out["max_force_n"] == max(f for _, f in out["path"]) > 0
    with pytest.raises(ValueError, match="grasp_force"):
        press.press(model, fixed, model.rigid, [0.0, -1.0], -1.0, np.zeros(model.N), 0.0, 0.02)
