"""The open-channel trap of the 2D section: a feed channel through the floor joins the chambers into one cavity."""

import numpy as np
import pytest

from softgrasp.fem import solver
from softgrasp.fem.mesh import WEB, FingerGeometry, mesh_finger, open_cavity
from softgrasp.fem.model import SectionModel
from softgrasp.geometry import Profile

QUICK_MESH = 2e-3  # the channel study's quick element size (m)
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
    with pytest.raises(ValueError, match=rf"^feed_channel must be (in \[0, {hi:g}\] m|finite), got"):
        mesh_finger(feed_channel=bad)


def _section(feed_channel):
    fm = mesh_finger(FingerGeometry(), QUICK_MESH, feed_channel=feed_channel)
    model = SectionModel(fm.mesh, fm.silicone, fm.bottom, fm.cavity_facets)  # as the channel study builds it
    return fm, model, model.basis().get_dofs(facets=fm.base_facets).all()


def _first_newton_step(model, fixed, pressure):
    """The linearised response to ``pressure`` (Pa) from the undeformed section: displacement (m) per vertex."""
    fixed = np.union1d(fixed, model.inactive)
    free = np.setdiff1d(np.arange(model.N), fixed)
    R, K, _ = model.residual(np.zeros(model.N), pressure, 0.0)
    x = np.zeros(model.N)
    x[free] = solver.Reduced(K, free).solve(K, -R[free])
    return model.displacement(x)


def test_open_section_comes_apart_where_the_closed_finger_converges():
    """At 2 kPa the closed-cell finger converges in a few steps; the open one has no stiffness to follow.

    The channel cuts the chambered body off the floor: the chamber units hang on the
    thin webs over the channel, held only at the end caps. Its linearised response is
    thousands of times the closed finger's, and Newton fails at the first load step,
    even cut to 100 Pa.
    """
    fm, model, fixed = _section(0.0)
    states, steps = solver.solve_path(model, fixed, [2e3], solver.QUICK, scale_h=QUICK_MESH)
    assert len(states) == 1 and steps[-1].pressure == 2e3
    closed = np.abs(_first_newton_step(model, fixed, 10.0)).max()
    fm, model, fixed = _section(CHANNEL)
    with pytest.raises(solver.Unreachable) as exc:
        solver.solve_path(model, fixed, [2e3], solver.QUICK, scale_h=QUICK_MESH)
    assert exc.value.limit == 0.0 and exc.value.steps == []
    opened = np.abs(_first_newton_step(model, fixed, 10.0)).max()
    assert opened > 100 * closed  # 10 Pa: about 0.06 mm closed, 0.2 m open
