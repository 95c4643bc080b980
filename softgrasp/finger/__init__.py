"""The soft finger: its geometry, kinematics, materials, the analytical model and its ageing.

Modules, one idea each: :mod:`~softgrasp.finger.geometry` (the PneuNet finger's dimensions
and section quadrature), :mod:`~softgrasp.finger.profile` (its mid-plane profile), :mod:`~softgrasp.finger.kinematics` (the
constant-curvature arc, Eqs. (4)-(6)), :mod:`~softgrasp.finger.material` (the material
interface and the strain-limiting layer), :mod:`~softgrasp.finger.yeoh` (the Yeoh silicone,
Eqs. (1)-(3)), :mod:`~softgrasp.finger.presets` (the named materials),
:mod:`~softgrasp.finger.model` (pressure to bend, stress and force; its methods of
:mod:`~softgrasp.finger.pose`, :mod:`~softgrasp.finger.stress` and :mod:`~softgrasp.finger.forces`),
:mod:`~softgrasp.finger.contact` (the fingertip on a sphere),
:mod:`~softgrasp.finger.mullins` (the Mullins softening of the silicone),
:mod:`~softgrasp.finger.fatigue` (its fatigue life and stiffness loss) and
:mod:`~softgrasp.finger.aging` (Mullins-softened and fatigue-damaged fingers, fatigue life).
"""
