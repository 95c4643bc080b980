"""The finger's geometry: one outer contour for the three channels, its minimum wall, a finger cut to N units."""

import math

import numpy as np
import pytest

from softgrasp.finger.geometry import CHANNELS, FingerGeometry, thinnest_wall
from softgrasp.finger.profile import Profile, ceiling_shape


@pytest.mark.parametrize("channel", CHANNELS)
def test_one_outer_contour_for_the_three_channels(channel):
    step, g = FingerGeometry().profile(), FingerGeometry(channel=channel).profile()
    assert Profile.area(g.body) == pytest.approx(Profile.area(step.body), rel=1e-12)  # the same outline
    assert g.body[:, 1].max() == pytest.approx(FingerGeometry().height)
    assert thinnest_wall(FingerGeometry(channel=channel)) >= FingerGeometry().min_wall_thickness
    if channel != "step":  # the ceiling follows the channel: less cavity, more roof
        assert sum(map(Profile.area, g.cavities)) < sum(map(Profile.area, step.cavities))


def test_the_minimum_wall_thickness_is_checked_and_with_units_cuts_the_finger():
    with pytest.raises(ValueError, match=r"^wall_thickness must be >= min_wall_thickness"):
        FingerGeometry(min_wall_thickness=0.0017)
    with pytest.raises(ValueError, match=r"^roof_thickness must be >= min_wall_thickness"):
        FingerGeometry(min_wall_thickness=0.0025, wall_thickness=0.003)
    g = FingerGeometry().with_units(2)
    assert g.n_chambers == 2 and g.length == pytest.approx(2 * FingerGeometry().cap_length + 2 * g.pitch)
    assert g.cap_length == pytest.approx(FingerGeometry().cap_length)
    with pytest.raises(ValueError, match="units must be"):
        FingerGeometry().with_units(11)
    assert math.isclose(thinnest_wall(FingerGeometry(channel="sine")), FingerGeometry().wall_thickness)


@pytest.mark.parametrize("channel", CHANNELS)
def test_the_ceiling_averages_to_the_cavity_area(channel):
    g = FingerGeometry(channel=channel)
    t, w = np.polynomial.legendre.leggauss(20)
    xi = 0.5 * (t + 1.0)
    mean = float(np.sum(0.5 * w * ceiling_shape(channel, xi)))  # exact for the step and ramp, to 1e-15 for the sine
    assert g.cavity_area() == pytest.approx(g.cavity_width * g.chamber_height * mean, rel=1e-13)
    np.testing.assert_array_equal(g.cavity_height(xi), g.chamber_height * ceiling_shape(channel, xi))
