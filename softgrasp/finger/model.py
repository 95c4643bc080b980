"""The PneuNet soft finger: a quasi-static constant-curvature model from pressure to bend, stress and force.

:class:`FingerModel` bends one circular arc (Eq. (4), ``theta = L k``) on an inextensible
bottom layer: the pressure moment ``P m_p`` on the chamber walls balances the Yeoh stress
moment ``M(k)`` of the silicone fibres about that layer, solved for ``k`` by a vectorised,
bracketed Newton iteration; the geometry and its section quadrature are
:mod:`softgrasp.finger.geometry`'s, the materials any
:class:`~softgrasp.finger.material.MaterialLaw`. It is valid for pressures in
``[0, max_pressure]`` (the smaller of ``pressure_limit`` and the pressure of a full turn or
of the material's ``max_stretch``); outside, a ``ParameterError`` names the parameter, never
NaN. Its methods come in four groups: the moment balance here (pressure to bend and back);
where the bent finger is (:mod:`softgrasp.finger.pose`, Eq. (5)); the stress of its top fibre
(:mod:`softgrasp.finger.stress`); its forces (:mod:`softgrasp.finger.forces`: the blocked tip
force ``P m_p / L`` and :mod:`softgrasp.finger.contact`'s law on a sphere). The derivation,
what the model leaves out and its frames are on the book's methods page (The analytical finger).

**What it gets wrong, and by how much.** The section counts the roof and the chamber walls
as bending fibres that run the whole length of the finger; in a PneuNet the slots between
the chamber units cut them down to the floor, and the end walls balloon into the slots,
adding to the pressure's moment. So the model is far too stiff: unscaled it bends about 20
times less than the side-walls finite-element finger of the channel chapter at 25 kPa (9.6 deg
against 188 deg, the step channel; that section's side walls are fitted to the 3D finger).
One fitted factor on the silicone's stiffness, ``stiffness_factor`` = 0.0588 of
:func:`finger_model` (``softgrasp.fem.compare.CALIBRATION_FACTOR``, RMS residual 5.3 deg over
the 25-65 kPa points below a full turn), brings the bends together; the calibrated finger then
turns fully at about 55 kPa, its ``max_pressure``. The rig's calibrated finger and the
sensitivity chapter use it (the methods page, The analytical finger's correction).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from softgrasp import validate
from softgrasp.finger.beam import Beam
from softgrasp.finger.forces import FingerForces
from softgrasp.finger.geometry import FingerGeometry
from softgrasp.finger.pose import FingerPose
from softgrasp.finger.presets import as_material
from softgrasp.finger.stress import FingerStress

FIBRE_MODES = ("uniaxial", "planar")
"""How a silicone fibre of the top layer deforms: free to contract (uniaxial) or held across the width (planar)."""


MAX_BEND = 2 * math.pi
"""Largest bending angle the model accepts (rad): a full turn, beyond which the finger would run into itself."""


def _per_geometry(geometry, v):
    """A per-geometry value: a float for one geometry, a copy of the array for a batch."""
    return float(v[0]) if isinstance(geometry, FingerGeometry) else v.copy()


def _as_geometries(geometry) -> tuple[tuple, bool]:
    if geometry is None:
        return (FingerGeometry(),), True
    if isinstance(geometry, FingerGeometry):
        return (geometry,), True
    geoms = tuple(geometry)
    if not geoms or not all(isinstance(g, FingerGeometry) for g in geoms):
        raise ValueError(f"geometry must be a FingerGeometry or a non-empty sequence of them, got {geometry!r}")
    return geoms, False


@dataclass(frozen=True)
class FingerModel(FingerPose, FingerStress, FingerForces):
    """The quasi-static constant-curvature finger (softgrasp model, module docstring).

    ``geometry``: one :class:`~softgrasp.finger.geometry.FingerGeometry` or a sequence of them
    (a batch: every method then broadcasts its arguments against an axis of geometries,
    like a numpy array of shape ``(G,)``). ``material``: the top-layer silicone (a
    :class:`softgrasp.finger.material.MaterialLaw` or a preset name). ``bottom``: the bottom
    layer (Table 1 by default). ``fibre_mode``: ``uniaxial`` (default) or ``planar``.
    ``pressure_limit`` (Pa) and ``max_bend`` (rad): the validity limits.
    """

    geometry: object = None
    material: object = "paper"
    bottom: object = "table1-bottom"
    fibre_mode: str = "uniaxial"
    pressure_limit: float = validate.RANGES["pressure"].hi
    max_bend: float = MAX_BEND
    _beam: Beam = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self):
        geoms, single = _as_geometries(self.geometry)
        object.__setattr__(self, "geometry", geoms[0] if single else geoms)
        object.__setattr__(self, "material", as_material(self.material))
        object.__setattr__(self, "bottom", as_material(self.bottom))
        validate.choice("fibre_mode", self.fibre_mode, FIBRE_MODES)
        object.__setattr__(self, "pressure_limit",
                           validate.check("positive", self.pressure_limit, "pressure_limit", scalar=True))
        object.__setattr__(self, "max_bend", validate.check("", self.max_bend, "max_bend", scalar=True,
                                                             rng=validate.Range(1e-6, MAX_BEND, "rad")))
        object.__setattr__(self, "_beam", Beam.build(geoms, single, self.material, self.bottom, self.fibre_mode,
                                                     self.pressure_limit, self.max_bend))

    def _enter(self, *arrays, pressure: bool = False, names=("pressure",)) -> tuple[list, Beam]:
        """Broadcast ``arrays`` (real numbers, refused by their ``names``) against the geometries; check the
        first as a pressure if asked (once)."""
        arrays = [validate.real(name, a) for name, a in zip(names, arrays)]
        if isinstance(self.geometry, FingerGeometry):
            out, beam = list(np.broadcast_arrays(*arrays)), self._beam.take(None)
        else:
            try:
                out = list(np.broadcast_arrays(*arrays, np.arange(len(self.geometry))))
            except ValueError:
                shapes = ", ".join(str(np.shape(a)) for a in arrays)
                raise ValueError(f"arguments of shapes {shapes} must broadcast against the "
                                 f"{len(self.geometry)} geometries") from None
            beam = self._beam.take(out.pop())
        if pressure:
            out[0] = beam.check_pressure(out[0])
        return out, beam

    def _bend(self, pressure) -> tuple[np.ndarray, Beam]:  # the curvature (1/m) and the gathered state
        (P,), beam = self._enter(pressure, pressure=True)
        return beam.curvature(P), beam

    # ------------------------------------------------------------------ properties
    @property
    def max_pressure(self):
        """The model's upper pressure limit (Pa), per geometry (float for one geometry)."""
        return _per_geometry(self.geometry, self._beam.p_max)

    @property
    def limit_reason(self) -> str:
        """What sets :attr:`max_pressure` (of the first geometry of a batch), in words."""
        first = self._beam.take(None if isinstance(self.geometry, FingerGeometry) else np.array([0]))
        return first.limit_reason(np.array([True]))

    @property
    def pressure_moment_arm(self):
        """``m_p`` (m^3): pressure times it is the pressure moment (float, or an array over geometries)."""
        return _per_geometry(self.geometry, self._beam.mp)

    @property
    def linear_stiffness(self):
        """Small-curvature bending stiffness ``K0 = E0 * sum(w s^2) + E_b I_b`` (N m^2) of the averaged section."""
        return _per_geometry(self.geometry, self._beam.K0)

    @property
    def length(self):
        """Finger length ``L`` (m), per geometry."""
        return _per_geometry(self.geometry, self._beam.L)

    def with_material(self, material) -> "FingerModel":
        """The same finger with another top-layer material (a preset name or a MaterialLaw).

        Parameters
        ----------
        material : MaterialLaw or str
            The new top-layer silicone (a preset name of :mod:`softgrasp.finger.presets`).

        Returns
        -------
        FingerModel
            Geometry, bottom layer, fibre mode and limits unchanged.
        """
        return FingerModel(self.geometry, material, self.bottom, self.fibre_mode, self.pressure_limit, self.max_bend)

    # ------------------------------------------------------------------ bending
    def curvature(self, pressure) -> np.ndarray:
        """Curvature ``k`` (1/m) of the finger at ventilation ``pressure`` (Pa): the root of ``M(k) = P m_p``.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), in ``[0, max_pressure]``; any shape that broadcasts against the geometries.

        Returns
        -------
        numpy.ndarray
            ``k`` (1/m), of the broadcast shape of ``pressure`` and the geometries.

        Raises
        ------
        ParameterError
            A pressure outside ``[0, max_pressure]``; above it, the refusal says what sets the limit.
        """
        return self._bend(pressure)[0]

    def bending_angle(self, pressure) -> np.ndarray:
        """Bending angle ``theta = L k`` (rad) at ``pressure`` (Pa): Eq. (4) with ``k`` from the moment balance.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), as in :meth:`curvature`.

        Returns
        -------
        numpy.ndarray
            ``theta`` (rad), in ``[0, max_bend]``.

        Raises
        ------
        ParameterError
            A pressure below 0 or above ``max_pressure``.
        """
        k, beam = self._bend(pressure)
        return beam.L * k  # Eq. (4)

    def linear_bending_angle(self, pressure) -> np.ndarray:
        """The small-curvature linear solution ``theta = L m_p P / K0`` (rad): :meth:`bending_angle` as P -> 0.

        Parameters
        ----------
        pressure : array_like
            Ventilation pressure (Pa), >= 0 (no upper limit: the line runs on past the model's range).

        Returns
        -------
        numpy.ndarray
            ``theta`` (rad).

        Raises
        ------
        ParameterError
            A negative or non-finite pressure.
        """
        (P,), beam = self._enter(pressure)
        return beam.L * beam.mp * validate.nonnegative("pressure", P) / beam.K0

    def pressure_for_angle(self, theta) -> np.ndarray:
        """Ventilation pressure (Pa) that bends the finger through ``theta`` (rad): explicit, ``M(theta/L) / m_p``.

        Parameters
        ----------
        theta : array_like
            Bending angle (rad), in ``[0, max_bend]`` and reached within ``[0, max_pressure]``.

        Returns
        -------
        numpy.ndarray
            The pressure (Pa), the inverse of :meth:`bending_angle`.

        Raises
        ------
        ValueError
            ``theta`` outside ``[0, max_bend]`` (a ParameterError) or beyond the bend at ``max_pressure``.
        """
        (th,), beam = self._enter(theta, names=("theta",))
        th = validate.check("", th, "theta", rng=validate.Range(0.0, self.max_bend, "rad"))
        P = beam.moment(th / beam.L) / beam.mp
        bad = ~(P <= beam.p_max * (1 + 1e-12))
        if np.any(bad):
            tmax = beam.L * beam.curvature(np.broadcast_to(beam.p_max, P.shape) * 1.0)
            raise ValueError(f"theta must be <= {np.broadcast_to(tmax, P.shape)[bad].min():g} rad (the bend at the "
                             f"model's upper pressure limit), got {validate.fmt(th[bad] if th.ndim else th)}")
        return P



def finger_model(material="paper", channel: str = "step", stiffness_factor: float = 1.0, **geometry) -> FingerModel:
    """A :class:`FingerModel` of the default finger with ``channel`` and any geometry field changed.

    Parameters
    ----------
    material : MaterialLaw or str
        The top-layer silicone (a preset name of :mod:`softgrasp.finger.presets`).
    channel : str
        One of :data:`softgrasp.finger.geometry.CHANNELS`.
    stiffness_factor : float
        Every Yeoh coefficient of the silicone times this (the finger calibrated to the
        finite-element finger, :func:`softgrasp.fem.compare.calibrate`); 1 keeps it.
    **geometry
        :class:`~softgrasp.finger.geometry.FingerGeometry` fields changed from the defaults (m).

    Returns
    -------
    FingerModel
    """
    silicone = as_material(material)
    f = validate.check("stiffness_factor", stiffness_factor, scalar=True)
    if f != 1.0 and not hasattr(silicone, "scaled"):
        raise validate.ParameterError("stiffness_factor", "1 for a material that cannot be scaled", f)
    return FingerModel(FingerGeometry(channel=channel, **geometry), silicone.scaled(f) if f != 1.0 else silicone)


__all__ = ["FIBRE_MODES", "MAX_BEND", "FingerModel", "finger_model"]
