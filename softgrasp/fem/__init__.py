"""The finite-element finger: a 2D total-Lagrangian, finite-strain section in scikit-fem, with side walls and contact.

Modules, one idea each: :mod:`~softgrasp.fem.kernels` (Yeoh mixed, plane-stress Yeoh and
St Venant-Kirchhoff stresses and tangents from the deformation gradient),
:mod:`~softgrasp.fem.mesh` (the finger's filleted section meshed by Triangle, the
cavities for the side walls, the bottom layer as a strip), :mod:`~softgrasp.fem.loads`
(the follower pressure on facets), :mod:`~softgrasp.fem.contact` (the outer
boundary's frictionless self-contact), :mod:`~softgrasp.fem.rigid` (node-to-rigid-circle
frictionless contact: the grasped sphere's section), :mod:`~softgrasp.fem.press` (the circle
pressed in under displacement control, joined to the self-contact), :mod:`~softgrasp.fem.model` (Taylor-Hood P2/P1
assembly of the side-walls and plane-strain sections; its sparse assembly :mod:`~softgrasp.fem.assembly` and its
state's queries :mod:`~softgrasp.fem.state`), :mod:`~softgrasp.fem.solver`
(Newton with load stepping, step cutting and augmented-Lagrangian updates),
:mod:`~softgrasp.fem.outputs` (bending angles, stress measures, the state check),
:mod:`~softgrasp.fem.case` (a run's inputs), :mod:`~softgrasp.fem.budget` (its memory guard),
:mod:`~softgrasp.fem.study` (one run per channel and its rows),
:mod:`~softgrasp.fem.sweep` (many runs through the one parallel map, with a verified cache)
and :mod:`~softgrasp.fem.compare` (the analytical finger against this one).
The 3D check is :mod:`~softgrasp.fem.solid` and its ``solid_*`` modules; the channel
chapter's runs, tables and verdicts are :mod:`softgrasp.studies.channels`'.
"""
