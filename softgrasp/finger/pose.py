"""Where the bent finger is: its tip, its end displacement in the frame of Fig. 14a, points along its arc.

:class:`FingerPose` gives :class:`softgrasp.finger.model.FingerModel` its forward kinematics:
the curvature of the moment balance at a pressure, put through the constant-curvature arc
of :mod:`softgrasp.finger.kinematics` (Eqs. (4)-(5)). :func:`to_fig14` turns points of the
Eq. (5) base frame into the frame of the paper's Fig. 14a. SI units (Pa, m).
"""

from __future__ import annotations

import numpy as np

from softgrasp.finger import kinematics


def to_fig14(points, length):
    """Points of the Eq. (5) base frame (m, ``(..., 3)``) in the frame of Fig. 14a: ``(x, y)`` in m.

    Origin at the finger's end before ventilation: ``x = -(x_base + L)`` along the
    finger from base to tip, ``y = z_base`` perpendicular, towards the bending side.
    ``length`` (m) broadcasts against ``points[..., 0]``.

    Parameters
    ----------
    points : array_like
        Points in the base frame of Eq. (5) (m), shape ``(..., 3)``.
    length : float or array_like
        Finger length ``L`` (m).

    Returns
    -------
    tuple of numpy.ndarray
        ``(x, y)`` (m), each of shape ``points.shape[:-1]``.
    """
    p = np.asarray(points, dtype=float)
    return -(p[..., 0] + length), p[..., 2]


class FingerPose:
    """The kinematics methods of :class:`~softgrasp.finger.model.FingerModel` (it supplies ``_bend``)."""

    def tip_position(self, pressure) -> np.ndarray:
        """Tip position (m) in the base frame of Eq. (5) (finger along -x, curling to +z); shape ``(..., 3)``.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), up to ``max_pressure``.

        Returns
        -------
        numpy.ndarray
            ``(x', y', z')`` (m), shape ``pressure.shape + (3,)`` (broadcast against the geometries);
            ``(-L, 0, 0)`` at 0 Pa.

        Raises
        ------
        ParameterError
            A pressure outside the model's range ``[0, max_pressure]``.
        """
        k, beam = self._bend(pressure)
        return kinematics.tip_position(k, beam.L)  # Eq. (5)

    def end_displacement(self, pressure) -> tuple[np.ndarray, np.ndarray]:
        """End displacement ``(x, y)`` (m) in the frame of Fig. 14a (:func:`to_fig14`).

        ``x = L (sinc theta - 1) <= 0`` (the tip draws back), ``y = L (1 - cos theta) / theta >= 0``:
        neither changes sign, so the model has no negative y at the start of ventilation.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), ``0 <= P <= max_pressure``.

        Returns
        -------
        tuple of numpy.ndarray
            ``(x, y)`` (m), each of the broadcast shape of ``pressure`` and the geometries; ``(0, 0)`` at 0 Pa.

        Raises
        ------
        ParameterError
            A negative pressure, or one past ``max_pressure``.
        """
        k, beam = self._bend(pressure)
        return to_fig14(kinematics.tip_position(k, beam.L), beam.L)  # Eq. (5), then the Fig. 14a frame

    def arc(self, pressure, n: int = 50) -> np.ndarray:
        """``n`` points (m) along the bent finger from base to tip in the Eq. (5) frame; shape ``(..., n, 3)``.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), in ``[0, max_pressure]``, shape ``S``.
        n : int
            Number of points, >= 2, evenly spaced in arc length.

        Returns
        -------
        numpy.ndarray
            Points (m), shape ``S + (n, 3)`` (broadcast against the geometries): the base first, the tip last.

        Raises
        ------
        ParameterError
            A pressure outside ``[0, max_pressure]`` or ``n`` < 2.
        """
        k, beam = self._bend(pressure)
        return kinematics.arc_points(k, beam.L, n)


__all__ = ["FingerPose", "to_fig14"]
