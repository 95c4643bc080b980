"""Contact, side walls, bending angles and the converged stress of the finite-element section (physics checks)."""

import math

import numpy as np
import pytest
import skfem
import triangle

from softgrasp.fem import fits, outputs, solver
from softgrasp.fem.contact import gap_terms
from softgrasp.fem.model import SectionModel
from softgrasp.fem.case import CONTACT_DEPTH, CONTACT_PENALTY, CONTACT_REPORT, CONTACT_TOL, Case
from softgrasp.fem.study import _build, run
from softgrasp.fem.study import section_mesh


def _blocks(gap=0.2e-3, a=4e-3, b=2e-3, area=3e-7):
    """Two blocks ``b`` tall, ``gap`` (m) apart in one mesh: ``a`` wide below, ``a / 2`` above and centred
    (the meshes do not match at the faces)."""
    pts, tris = [], []
    for y0, x0, x1, area in ((0.0, 0.0, a, area), (b + gap, 0.25 * a, 0.75 * a, 1.7 * area)):
        poly = np.array([[x0, y0], [x1, y0], [x1, y0 + b], [x0, y0 + b]], float)
        seg = np.column_stack([np.arange(4), (np.arange(4) + 1) % 4])
        out = triangle.triangulate({"vertices": poly, "segments": seg}, f"pq30a{area:.12f}Q")
        tris.append(out["triangles"] + sum(len(p) for p in pts))
        pts.append(out["vertices"])
    return skfem.MeshTri(np.vstack(pts).T.copy(), np.vstack(tris).T.copy()), a, b


def test_gap_derivatives_match_finite_differences():
    z = np.random.default_rng(0).standard_normal((5, 6))
    g, _, grad, H = gap_terms(z[:, :2], z[:, 2:4], z[:, 4:])
    e = 1e-6
    for k in range(6):
        dz = np.zeros(6)
        dz[k] = e
        gp, _, gradp, _ = gap_terms(*(z + dz).reshape(5, 3, 2).transpose(1, 0, 2))
        gm, _, gradm, _ = gap_terms(*(z - dz).reshape(5, 3, 2).transpose(1, 0, 2))
        assert np.allclose((gp - gm) / (2 * e), grad[:, k], atol=1e-8)
        assert np.allclose((gradp - gradm) / (2 * e), H[:, :, k], atol=1e-7)


def test_two_blocks_pressed_together_carry_the_load_without_overlap_beyond_the_tolerance():
    gap = 0.2e-3
    mesh, a, b = _blocks(gap)
    bf = mesh.boundary_facets()
    model = SectionModel(mesh, np.arange(mesh.t.shape[1]), silicone_material="paper",
                         contact=(bf, CONTACT_PENALTY, CONTACT_DEPTH, CONTACT_REPORT))
    ub = model.basis()
    base = ub.get_dofs(lambda X: X[1] < 1e-12)
    top = ub.get_dofs(lambda X: X[1] > 2 * b + gap - 1e-12)  # the top face clamped to a plate pressed down
    fixed = np.unique(np.concatenate([base.all(), top.all(), model.inactive]))
    top = top.all("u^2")
    x = np.zeros(model.N)
    settings = solver.NewtonSettings(rtol=1e-10, max_iterations=40)
    for d in np.linspace(0.0, gap + 0.05e-3, 6)[1:]:  # the top face pressed down past the gap, by 0.05 mm
        x[top] = -d
        ok, it, hist, aug = solver.augmented(model, x, fixed, 0.0, 0.0, settings, scale_h=0.5e-3)
        assert ok
    st = outputs.check_state(model, x, CONTACT_TOL)
    assert st["ok"] and st["contact"] and abs(st["min_gap"]) <= CONTACT_TOL  # touching, overlap within tolerance
    R = model.residual(x, tangent=False)[0]
    pushed, held = -R[top].sum(), R[base.all("u^2")].sum()
    assert pushed > 10.0  # N per m of width (about 15 kPa over the 2 mm face): the blocks carry a real load
    assert held == pytest.approx(pushed, rel=1e-6)  # all of it through the contact
    h = np.array(hist)  # the Newton solves of the last step, one after each multiplier update
    last = h[np.flatnonzero(np.r_[True, h[1:] > h[:-1]])[-1]:]  # the last solve
    tail = last[(last < 1e-3) & (last > 1e-12)]  # converges quadratically near the solution
    assert len(tail) >= 2 and np.all(tail[1:] <= 1e3 * tail[:-1] ** 2)


def test_a_pressurised_pair_of_neighbouring_chambers_stops_at_contact():
    case = Case(units=2, section="plane-strain", pressures=(5e3,), quick=True)
    row = run(case, keep_fields=False)["rows"][0]
    assert row["reached"] and row["contact"] and row["min_gap_mm"] >= -CONTACT_TOL * 1e3
    fm = section_mesh(case)
    free, fixed = _build(case, fm, contact=False)  # the same section with no contact: the walls pass through
    (x,), _ = solver.solve_path(free, fixed, [5e3], case.settings(), scale_h=case.mesh_size)
    probe, _ = _build(case, fm)
    assert probe.contact.state(x[: probe.Nu])["penetration"] > 0.1e-3


def test_zero_side_wall_thickness_is_the_plane_strain_section_and_thin_ones_approach_it():
    P = (1e3, 5e3)  # apart at 1 kPa, the walls touching at 5 kPa
    strain = run(Case(units=2, section="plane-strain", pressures=P, quick=True), keep_fields=False)["rows"]
    zero = run(Case(units=2, side_wall=0.0, pressures=P, quick=True), keep_fields=False)["rows"]
    thin = run(Case(units=2, side_wall=1e-9, pressures=P, quick=True), keep_fields=False)["rows"]
    walls = run(Case(units=2, pressures=P, quick=True), keep_fields=False)["rows"]  # the fitted stiffness
    full = run(Case(units=2, pressures=P, quick=True, side_wall_stiffness=1.0), keep_fields=False)["rows"]
    for s, z, w, f in zip(strain, zero, walls, full):
        assert z["bending_angle_deg"] == pytest.approx(s["bending_angle_deg"], rel=1e-12)
        assert z["stress_mpa"] == pytest.approx(s["stress_mpa"], rel=1e-12)
        # the side walls stiffen the section, the more the stiffer they are
        assert f["bending_angle_deg"] < 0.5 * w["bending_angle_deg"] and w["bending_angle_deg"] < s["bending_angle_deg"]
    # continuous in the thickness: side walls of 1 nm (the side-wall elements present) change the bend by ~1e-5
    assert thin[0]["bending_angle_deg"] == pytest.approx(strain[0]["bending_angle_deg"], rel=1e-4)


def test_the_side_walls_stiffness_is_checked_and_resolved_only_where_it_acts():
    assert Case().side_wall_stiffness == fits.SIDE_WALL_STIFFNESS
    assert Case(section="plane-strain").side_wall_stiffness is None
    assert Case(side_wall_stiffness=0.5).side_wall_ratio() == pytest.approx(0.5 * 2 * 1.5e-3 / 20e-3)
    assert Case(side_wall=0.0).side_wall_ratio() == 0.0
    for bad in (-0.1, 1.5, float("nan")):
        with pytest.raises(ValueError, match="side_wall_stiffness"):
            Case(side_wall_stiffness=bad)


@pytest.mark.parametrize("turn_deg", [30.0, 200.0, 350.0])  # past a full turn the chord points back
def test_the_chord_turns_by_half_the_tip_rotation_on_a_constant_curvature_arc(turn_deg):
    fm = section_mesh(Case(units=1, quick=True))
    X = fm.mesh.p
    L = fm.geometry.length
    values = []
    for phi in np.linspace(0.0, math.radians(turn_deg), 25)[1:]:  # the finger curled towards its bottom layer
        R = L / phi
        r, ang = R + X[1], X[0] / R
        x = np.vstack([r * np.sin(ang), -R + r * np.cos(ang)])
        values.append(outputs.bending_angles(X, x - X, fm.base_node, fm.tip_nodes))
    tip, chord = outputs.unwrap_bends(values)
    assert math.degrees(tip[-1]) == pytest.approx(turn_deg, rel=1e-9)
    assert chord == pytest.approx(0.5 * tip, rel=1e-9)


def test_the_converged_stress_changes_by_less_than_5_percent_between_the_two_finest_levels():
    levels = (2.0e-3, 1.4e-3, 1.0e-3)
    peaks = [run(Case(units=1, pressures=(10e3,), mesh_size=h, quick=True), keep_fields=False)["rows"][0]
             for h in levels]
    assert all(r["reached"] for r in peaks)
    assert abs(peaks[-1]["stress_mpa"] / peaks[-2]["stress_mpa"] - 1) < 0.05
    # the fillets are refined with the mesh: more elements at every level
    assert peaks[-1]["stress_mpa"] > 0 and peaks[0]["max_von_mises_mpa"] > 0


def test_a_memory_bound_mesh_is_refused_with_an_estimate_naming_the_parameter():
    with pytest.raises(ValueError, match=r"^mesh_size must be >= .* needs about [0-9.]+ GiB"):
        run(Case(mesh_size=1e-4))


def test_the_3d_section_is_named_and_not_available_here():
    with pytest.raises(ValueError, match="section must be side-walls or plane-strain"):
        run(Case(section="3d", quick=True))
    with pytest.raises(ValueError, match="section must be one of"):
        Case(section="solid")
    with pytest.raises(ValueError, match="units must be"):
        Case(units=11)
