"""The finger's forces: the blocked tip force and the tip's normal force on a sphere, and their inverses.

:class:`FingerForces` gives :class:`softgrasp.finger.model.FingerModel` its force methods: the
straight finger held at its tip pushes with ``P m_p / L``; a finger closing on a sphere
touches it at the wrap angle and presses with :mod:`softgrasp.finger.contact`'s linear law
above the touch pressure, whose inverse (the pressure for a wanted force) is closed-form.
Like every method of the model they broadcast their arguments against the geometries.
SI units (Pa, m, rad, N).
"""

from __future__ import annotations

import numpy as np

from softgrasp import validate
from softgrasp.finger import contact

_CONTACT = ("radius", "alpha", "mount_angle")  # the arguments of a contact with a sphere


class FingerForces:
    """The force methods of :class:`~softgrasp.finger.model.FingerModel` (it supplies ``_enter`` and the beam)."""

    def blocked_force(self, pressure) -> np.ndarray:
        """Blocked tip force (N) at ``pressure`` (Pa): the straight finger held at its tip, ``P m_p / L``.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa) of the held finger, in ``[0, max_pressure]``.

        Returns
        -------
        numpy.ndarray
            The force (N), normal to the straight finger at its tip.

        Raises
        ------
        ParameterError
            A pressure below 0 or beyond ``max_pressure``.
        """
        (P,), beam = self._enter(pressure, pressure=True)
        return P * beam.mp / beam.L  # softgrasp model: base-section moment balance

    def wrap_angle(self, radius, alpha, mount_angle=0.0) -> np.ndarray:
        """Bend ``theta_c = alpha - pi/2 + mount_angle`` (rad) at which the tip touches a sphere of ``radius`` (m).

        Parameters
        ----------
        radius : array_like
            Sphere radius (m).
        alpha : array_like
            The contact's polar angle of Eq. (16) (rad).
        mount_angle : array_like
            Outward tilt of the finger's base from straight down (rad).

        Returns
        -------
        numpy.ndarray
            ``theta_c`` (rad), of the arguments' shape broadcast against the geometries.

        Raises
        ------
        ParameterError
            A contact the tip cannot make (:func:`softgrasp.finger.contact.wrap_angle` checks the ranges).
        """
        (R, a, m0), beam = self._enter(radius, alpha, mount_angle, names=_CONTACT)
        return contact.wrap_angle(beam.L, R, a, m0)

    def touch_pressure(self, radius, alpha, mount_angle=0.0) -> np.ndarray:
        """Pressure (Pa) at which the freely closing finger first touches the sphere: ``M(k_c) / m_p``.

        Parameters
        ----------
        radius, alpha, mount_angle : array_like
            The sphere's radius (m), the contact's polar angle (rad) and the mount's tilt (rad), as in
            :meth:`wrap_angle`.

        Returns
        -------
        numpy.ndarray
            The touch pressure (Pa); it may exceed ``max_pressure`` (a contact out of reach).

        Raises
        ------
        ParameterError
            No tip contact at ``alpha`` (the refusal gives its range).
        """
        (R, a, m0), beam = self._enter(radius, alpha, mount_angle, names=_CONTACT)
        return beam.contact_terms(R, a, m0)[0] / beam.mp

    def contact_force(self, pressure, radius, alpha, mount_angle=0.0) -> np.ndarray:
        """Normal contact force (N) of the tip on a sphere of ``radius`` (m) at contact angle ``alpha`` (rad).

        Zero below the touch pressure; ``(P m_p - M(k_c)) / (L sinc theta_c)`` above (softgrasp model).

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), in ``[0, max_pressure]``; 0 N below the touch pressure.
        radius, alpha, mount_angle : array_like
            The contact (m, rad, rad), as in :meth:`wrap_angle`.

        Returns
        -------
        numpy.ndarray
            The normal force (N), >= 0.

        Raises
        ------
        ParameterError
            A pressure outside ``[0, max_pressure]`` or a contact the tip cannot make.
        """
        (P, R, a, m0), beam = self._enter(pressure, radius, alpha, mount_angle, pressure=True,
                                          names=("pressure", *_CONTACT))
        return contact.force(P * beam.mp, *beam.contact_terms(R, a, m0))

    def max_contact_force(self, radius, alpha, mount_angle=0.0) -> np.ndarray:
        """Largest contact force (N) the finger reaches at this contact within its valid pressure range.

        Parameters
        ----------
        radius, alpha, mount_angle : array_like
            The contact, as in :meth:`wrap_angle` (m, rad, rad).

        Returns
        -------
        numpy.ndarray
            :meth:`contact_force` at ``max_pressure`` (N); 0 where the touch pressure is beyond it.

        Raises
        ------
        ParameterError
            A contact the tip cannot make (:meth:`wrap_angle`).
        """
        (R, a, m0), beam = self._enter(radius, alpha, mount_angle, names=_CONTACT)
        return contact.force(beam.p_max * beam.mp, *beam.contact_terms(R, a, m0))

    def pressure_for_force(self, force, radius, alpha, mount_angle=0.0) -> np.ndarray:
        """Ventilation pressure (Pa) at which the finger presses on the sphere with normal ``force`` (N, > 0).

        Closed form, batched: ``P = (F L sinc theta_c + M(k_c)) / m_p``, the inverse of
        :meth:`contact_force`.

        Parameters
        ----------
        force : array_like
            Normal tip force (N), > 0.
        radius, alpha, mount_angle : array_like
            Where the tip presses, as in :meth:`wrap_angle` (m, rad, rad).

        Returns
        -------
        numpy.ndarray
            The pressure (Pa), <= ``max_pressure`` (the largest reachable force maps onto it).

        Raises
        ------
        ParameterError
            A force out of range or beyond reach within the valid pressure range (the refusal
            gives the largest reachable force), or a contact the tip cannot make.
        """
        (F, R, a, m0), beam = self._enter(force, radius, alpha, mount_angle, names=("force", *_CONTACT))
        F = validate.check("force", F)
        return contact.pressure_for_force(F, *beam.contact_terms(R, a, m0), beam.mp, beam.p_max)


__all__ = ["FingerForces"]
