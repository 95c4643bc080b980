"""The explorer's kept 3D view (softgrasp.explore.view)."""

import math
from dataclasses import replace

import numpy as np

from softgrasp.explore import model as explore
from softgrasp.explore.view import FACETS, GraspView, figure_png

PNG = b"\x89PNG\r\n\x1a\n"


def test_a_redraw_replaces_the_contacts_and_keeps_the_sphere():
    s = explore.Settings()
    view = GraspView()
    first = view.png(explore.evaluate(s), s.radius)
    artists = len(view.ax.get_children())
    moved = explore.evaluate(replace(s, tilt=s.tilt + math.radians(5)))
    second = view.png(moved, s.radius)
    assert first.startswith(PNG) and second.startswith(PNG) and first != second
    assert len(view.ax.get_children()) == artists  # the old contacts are gone, not drawn over
    # the contacts drawn are the grasp's: their 3D offsets are on the sphere at its angles
    xyz = np.column_stack(view.drawn[0]._offsets3d)
    assert np.allclose(np.linalg.norm(xyz, axis=1), s.radius, rtol=1e-9)
    assert np.allclose(np.arccos(xyz[:, 2] / s.radius), moved.alpha, atol=1e-9)


def test_the_kept_view_draws_what_a_fresh_figure_draws():
    s = explore.Settings()
    o = explore.evaluate(s)
    view = GraspView()
    view.png(explore.evaluate(replace(s, spread=s.spread + 0.2)), s.radius)
    assert view.png(o, s.radius) == figure_png(o, s.radius)


def test_a_new_radius_rebuilds_the_sphere_and_a_refusal_draws_nothing():
    s = explore.Settings()
    view = GraspView()
    view.png(explore.evaluate(s), s.radius)
    ax = view.ax
    view.png(explore.evaluate(replace(s, radius=0.08)), 0.08)
    assert view.ax is not ax and view.ax.get_xlim()[1] == 1.3 * 0.08
    assert view.png(explore.Outcome(message="mass must be in [1, 5000] g, got 0"), 0.08) == b""
    assert FACETS >= 8
