"""The bent finger's loading: stretch, stress and strain energy density of its outermost silicone fibre.

:class:`FingerStress` gives :class:`softgrasp.finger.model.FingerModel` the state of the top
of the roof, the most stretched fibre of the section (``lambda = 1 + k s_max`` at the
curvature of the moment balance), through the top layer's material law: the stress the
channel chapter compares (Fig. 3a) and the energy density the fatigue models take. SI units
(Pa, J/m^3).
"""

from __future__ import annotations

import numpy as np

from softgrasp import validate


class FingerStress:
    """The stress methods of :class:`~softgrasp.finger.model.FingerModel` (it supplies ``_bend`` and ``material``)."""

    def top_stretch(self, pressure) -> np.ndarray:
        """Stretch of the outermost silicone fibre (the top of the roof) at ``pressure`` (Pa).

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), at most ``max_pressure``.

        Returns
        -------
        numpy.ndarray
            ``lambda = 1 + k s_max`` (dimensionless): 1 at 0 Pa, rising with the bend.

        Raises
        ------
        ParameterError
            ``pressure`` out of ``[0, max_pressure]``.
        """
        k, beam = self._bend(pressure)
        return 1.0 + k * beam.smax

    def top_stress(self, pressure, kind: str = "cauchy") -> np.ndarray:
        """Largest bending stress in the top layer (Pa) at ``pressure``: the outermost fibre's.

        This is a beam-fibre stress; a finite-element model's maximum (Fig. 5) sits at
        chamber corners and in ballooning walls, which this model lacks.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), in ``[0, max_pressure]``; any shape.
        kind : str
            ``cauchy`` (true stress; uniaxial, so also its von Mises stress) or ``nominal``
            (first Piola-Kirchhoff).

        Returns
        -------
        numpy.ndarray
            The top fibre's stress (Pa), of the broadcast shape of ``pressure`` and the geometries.

        Raises
        ------
        ParameterError
            A pressure outside ``[0, max_pressure]``, or a ``kind`` other than those two.
        """
        validate.choice("kind", kind, ("cauchy", "nominal"))
        lam = self.top_stretch(pressure)
        P = self.material.stress_eps(lam - 1.0, self.fibre_mode)
        if kind == "nominal":
            return P
        return lam * P / self.material.volume_ratio(lam, self.fibre_mode)

    def top_energy_density(self, pressure) -> np.ndarray:
        """Strain energy density (J/m^3) of the outermost fibre, the finger's largest (virgin if Mullins-softened).

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), in the model's range ``[0, max_pressure]``.

        Returns
        -------
        numpy.ndarray
            ``W`` (J/m^3) of the top layer's material at :meth:`top_stretch`.

        Raises
        ------
        ParameterError
            A pressure the model refuses.
        """
        return self.material.energy_eps(self.top_stretch(pressure) - 1.0, self.fibre_mode)


__all__ = ["FingerStress"]
