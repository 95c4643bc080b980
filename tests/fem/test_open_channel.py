"""The open-channel trap of the 2D section: a feed channel through the floor joins the chambers into one cavity."""

import numpy as np
import pytest

from softgrasp.fem import solver
from softgrasp.fem.mesh import WEB, mesh_finger, open_cavity
from softgrasp.finger.geometry import FingerGeometry
from softgrasp.fem.model import SectionModel
from softgrasp.fem.case import QUICK_MESH  # the channel study's quick element size (m)
from softgrasp.finger.profile import Profile

CHANNEL = 1e-3  # feed channel height (m)


def _perimeter(polygon):
    return float(np.linalg.norm(np.roll(polygon, -1, axis=0) - polygon, axis=1).sum())


def _facet_length(fm, facets):
    ends = fm.mesh.p[:, fm.mesh.facets[:, facets]]  # (coordinate, end, facet)
    return float(np.linalg.norm(ends[:, 1] - ends[:, 0], axis=0).sum())


def _silicone_area(fm):
    p, t = fm.mesh.p, fm.mesh.t[:, fm.silicone]
    d1, d2 = p[:, t[1]] - p[:, t[0]], p[:, t[2]] - p[:, t[0]]
    return 0.5 * float(np.abs(d1[0] * d2[1] - d1[1] * d2[0]).sum())


@pytest.mark.parametrize("channel", ["step", "sine", "ramp"])
def test_open_channel_joins_every_chamber_into_one_cavity(channel):
    g = FingerGeometry(channel=channel)
    prof = g.profile()
    cav = open_cavity(prof.cavities, CHANNEL)
    xl, xr = prof.cavities[0][0, 0], prof.cavities[-1][1, 0]
    # the union: the chambers plus the channel's rectangle under them
    assert Profile.area(cav) == pytest.approx(sum(Profile.area(c) for c in prof.cavities) + (xr - xl) * CHANNEL,
                                              rel=1e-12)
    fm = mesh_finger(g, QUICK_MESH, feed_channel=CHANNEL)
    body, cavities = fm.polygons
    assert len(cavities) == 1 and fm.feed_channel == CHANNEL
    # Triangle cut exactly one hole, the whole merged cavity
    assert _silicone_area(fm) == pytest.approx(Profile.area(body) - Profile.area(cavities[0]), rel=1e-9)
    # the pressure acts on all of the merged cavity's walls, the channel's included
    assert _facet_length(fm, fm.cavity_facets) == pytest.approx(_perimeter(cavities[0]), rel=1e-9)
    mid = fm.mesh.p[:, fm.mesh.facets[:, fm.cavity_facets]].mean(axis=1)
    floor = np.abs(mid[1] - (g.floor_top - CHANNEL)) < 1e-9
    assert mid[0, floor].min() < xl + 0.01 and mid[0, floor].max() > xr - 0.01  # the channel's floor, end to end


def test_closed_cells_are_unchanged():
    g = FingerGeometry()
    closed, default = mesh_finger(g, QUICK_MESH, feed_channel=0.0), mesh_finger(g, QUICK_MESH)
    assert np.array_equal(closed.mesh.p, default.mesh.p) and np.array_equal(closed.mesh.t, default.mesh.t)
    assert np.array_equal(closed.cavity_facets, default.cavity_facets)
    assert len(closed.polygons[1]) == g.n_chambers and closed.feed_channel == 0.0
    assert _facet_length(closed, closed.cavity_facets) == pytest.approx(sum(map(_perimeter, closed.polygons[1])))


@pytest.mark.parametrize("bad", [-1e-4, 3.8e-3, float("nan")])
def test_bad_feed_channel_names_it_and_its_range(bad):
    hi = FingerGeometry().floor_thickness - WEB
    with pytest.raises(ValueError, match=rf"^feed_channel must be (in \[0, {hi:g}\] m|a finite number), got"):
        mesh_finger(feed_channel=bad)


def _section(feed_channel):
    fm = mesh_finger(FingerGeometry(), QUICK_MESH, feed_channel=feed_channel)
    model = SectionModel(fm.mesh, fm.silicone, fm.bottom, fm.cavity_facets)  # as the channel study builds it
    return fm, model, model.basis().get_dofs(facets=fm.base_facets).all()


def _opening(fm, model, x):
    """Change (m) of the channel's height under the back wall of the chamber before mid-length.

    The vertical distance between two silicone points just above the channel's top
    and just below its floor (in the closed finger: the same two points in the floor).
    """
    g = fm.geometry
    c = g.profile().cavities[g.n_chambers // 2 - 1]
    xw, eps = c[1, 0] + 0.5 * g.wall_thickness, 1e-5
    v = model.basis().probes(np.array([[xw, xw], [g.floor_top + eps, g.floor_top - CHANNEL - eps]])) @ x[: model.Nu]
    return float(v[2] - v[3])  # probes: (u_x, u_x, u_y, u_y) at the two points


def test_open_section_fails_at_the_first_load_step_where_the_closed_finger_converges():
    """At 2 kPa the closed-cell finger converges in a few load steps; Newton on the open one fails at the first.

    The channel cuts the chambered body off the floor: the chamber units hang on the
    thin webs over the channel and are held only at the end caps, a near-mechanism.
    """
    fm, model, fixed = _section(0.0)
    states, steps = solver.solve_path(model, fixed, [2e3], solver.QUICK, scale_h=QUICK_MESH)
    assert len(states) == 1 and steps[-1].pressure == 2e3
    fm, model, fixed = _section(CHANNEL)
    with pytest.raises(solver.Unreachable, match="^pressure must be <= 0 kPa") as exc:
        solver.solve_path(model, fixed, [2e3], solver.QUICK, scale_h=QUICK_MESH)
    assert exc.value.limit == 0.0 and exc.value.steps == []  # not even the smallest step, 100 Pa


def test_open_section_balloons_at_half_a_pascal():
    """An equilibrium of the open section at 0.5 Pa: the channel opens by millimetres; the closed floor by nanometres."""
    settings = solver.NewtonSettings(max_iterations=25, line_search=4)
    opening = {}
    for fc in (0.0, CHANNEL):
        fm, model, fixed = _section(fc)
        x = np.zeros(model.N)
        ok, _, _ = solver.newton(model, x, np.union1d(fixed, model.inactive), 0.5, settings=settings,
                                 scale_h=QUICK_MESH)
        assert ok
        opening[fc] = _opening(fm, model, x)
    assert opening[CHANNEL] > 1e-3  # about 6.8 mm: the chambered body lifts off the floor
    assert abs(opening[0.0]) < 1e-8
