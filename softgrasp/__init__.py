"""softgrasp: a reproducible companion to the four-finger pneumatic soft-gripper paper.

A house grouped by concept; dependencies flow one way, from the foundations up
(``tests/test_architecture.py`` holds the order):

- foundations: :mod:`softgrasp.validate` (every check and every range, once),
  :mod:`softgrasp.ranges` (how a range and a refusal read: units, ranges, ``ParameterError``),
  :mod:`softgrasp.paper` (the paper's published values and the assumed defaults),
  :mod:`softgrasp.verdict` (the scorecard's verdict scale and its rule),
  :mod:`softgrasp.parallel` (one ordered parallel map: process pool, dask, or in-process),
  :mod:`softgrasp.store` (atomic writes and verified cache records), :mod:`softgrasp.fingerprint`
  (library versions and code digests of a cached result)
- :mod:`softgrasp.finger` the soft finger: :mod:`softgrasp.finger.geometry`, :mod:`softgrasp.finger.profile`,
  :mod:`softgrasp.finger.kinematics` (Eqs. 4-6), :mod:`softgrasp.finger.material`,
  :mod:`softgrasp.finger.yeoh` (Eqs. 1-3), :mod:`softgrasp.finger.presets`,
  :mod:`softgrasp.finger.beam`, :mod:`softgrasp.finger.model` (its methods in :mod:`softgrasp.finger.pose`,
  :mod:`softgrasp.finger.stress`, :mod:`softgrasp.finger.forces`), :mod:`softgrasp.finger.contact`, :mod:`softgrasp.finger.mullins`,
  :mod:`softgrasp.finger.fatigue`, :mod:`softgrasp.finger.aging`
- :mod:`softgrasp.grasp` the grasp: :mod:`softgrasp.grasp.inputs`, :mod:`softgrasp.grasp.matrix` (Eqs. 7-18),
  :mod:`softgrasp.grasp.inertia` (Eq. 15's closed form), :mod:`softgrasp.grasp.sphere`,
  :mod:`softgrasp.grasp.conic`, :mod:`softgrasp.grasp.force` (Eqs. 12-14), :mod:`softgrasp.grasp.hold`,
  :mod:`softgrasp.grasp.quality`, :mod:`softgrasp.grasp.ga` (Section 2.3.4),
  :mod:`softgrasp.grasp.polish` (the GA's local polish)
- :mod:`softgrasp.fem` the finite-element finger: :mod:`softgrasp.fem.kernels`,
  :mod:`softgrasp.fem.mesh`, :mod:`softgrasp.fem.loads`, :mod:`softgrasp.fem.contact`,
  :mod:`softgrasp.fem.rigid`, :mod:`softgrasp.fem.press`,
  :mod:`softgrasp.fem.model`, :mod:`softgrasp.fem.assembly`, :mod:`softgrasp.fem.state`,
  :mod:`softgrasp.fem.solver`, :mod:`softgrasp.fem.outputs`, :mod:`softgrasp.fem.case`, :mod:`softgrasp.fem.budget`,
  :mod:`softgrasp.fem.study`, :mod:`softgrasp.fem.sweep`, :mod:`softgrasp.fem.records`, :mod:`softgrasp.fem.compare`,
  :mod:`softgrasp.fem.fits`; its 3D check:
  :mod:`softgrasp.fem.solid_mesh`, :mod:`softgrasp.fem.solid`, :mod:`softgrasp.fem.solid_contact`, :mod:`softgrasp.fem.solid_solver`,
  :mod:`softgrasp.fem.solid_probe`, :mod:`softgrasp.fem.solid_study`, :mod:`softgrasp.fem.solid_budget`,
  :mod:`softgrasp.fem.solid_cache`
- :mod:`softgrasp.rig` the test rig, simulated: :mod:`softgrasp.rig.control`,
  :mod:`softgrasp.rig.pneumatics`, :mod:`softgrasp.rig.hand`, :mod:`softgrasp.rig.shapes`,
  :mod:`softgrasp.rig.placement`, :mod:`softgrasp.rig.system`,
  :mod:`softgrasp.rig.protocol`, :mod:`softgrasp.rig.experiments`
- :mod:`softgrasp.studies` the computations behind the chapters: :mod:`softgrasp.studies.eta_force`,
  :mod:`softgrasp.studies.channels`, :mod:`softgrasp.studies.channel_claims`,
  :mod:`softgrasp.studies.channel_report`, :mod:`softgrasp.studies.channel_tables`, :mod:`softgrasp.studies.solid_check`, :mod:`softgrasp.studies.side_wall_fit`, :mod:`softgrasp.studies.rig`, :mod:`softgrasp.studies.reduction`
  (the reduction's interval and counted failures), :mod:`softgrasp.studies.sobol` (Sobol' indices
  through SALib), :mod:`softgrasp.studies.rig_factors` (the rig's unstated assumptions),
  :mod:`softgrasp.studies.pressure_scan`, :mod:`softgrasp.studies.rules` (verdict rules),
  :mod:`softgrasp.studies.report` (sentences from numbers); the chapters':
  :mod:`softgrasp.studies.optimal_grasp`, :mod:`softgrasp.studies.grasp_variants` and
  :mod:`softgrasp.studies.optimal_grasp_claims` (Table 2),
  :mod:`softgrasp.studies.mullins_bending` (Figs. 5 and 12c), :mod:`softgrasp.studies.fatigue_life` and
  :mod:`softgrasp.studies.fatigue_claims` (Fig. 13), :mod:`softgrasp.studies.shapes` (Fig. 16c),
  :mod:`softgrasp.studies.materials` (Table 1, Eq. 3), :mod:`softgrasp.studies.eta_premise` (eta against force),
  :mod:`softgrasp.studies.kinematics_check` (Fig. 6a, Eqs. 4-6), :mod:`softgrasp.studies.end_displacement` (Fig. 14),
  :mod:`softgrasp.studies.rig_trace` (Figs. 9-10), :mod:`softgrasp.studies.bench` (Figs. 12c and 13 on the rig),
  :mod:`softgrasp.studies.position_trials` (Fig. 15b), :mod:`softgrasp.studies.robustness` (the sensitivity
  chapter), :mod:`softgrasp.studies.ga_flow` (Fig. 7)
- :mod:`softgrasp.viz` the presentation layer: :mod:`softgrasp.viz.grasp`,
  :mod:`softgrasp.viz.finger`, :mod:`softgrasp.viz.fem`, :mod:`softgrasp.viz.channels`, :mod:`softgrasp.viz.rig`,
  :mod:`softgrasp.viz.sensitivity`, :mod:`softgrasp.viz.tables`, :mod:`softgrasp.viz.axes`,
  :mod:`softgrasp.viz.style`; the chapters' figures :mod:`softgrasp.viz.bending` (Figs. 5 and 12c),
  :mod:`softgrasp.viz.fatigue` (Fig. 13), :mod:`softgrasp.viz.materials` (Table 1, Eq. 3),
  :mod:`softgrasp.viz.eta_force` (eta against force), :mod:`softgrasp.viz.kinematics` (Fig. 6a),
  :mod:`softgrasp.viz.end_displacement` (Fig. 14), :mod:`softgrasp.viz.ga_flow` (Fig. 7),
  :mod:`softgrasp.viz.optimal_grasp` (Table 2), :mod:`softgrasp.viz.rig_figures` (Figs. 12c, 13, 15b on the rig),
  and tables :mod:`softgrasp.viz.grasp_tables`,
  :mod:`softgrasp.viz.finger_tables`, :mod:`softgrasp.viz.rig_tables`
- :mod:`softgrasp.explore` the grasp explorer: :mod:`softgrasp.explore.model`,
  :mod:`softgrasp.explore.view` (the kept 3D view), :mod:`softgrasp.explore.widgets`, :mod:`softgrasp.explore.static`
- :mod:`softgrasp.book` the book's machinery: :mod:`softgrasp.book.chapter`,
  :mod:`softgrasp.book.runner`, :mod:`softgrasp.book.results`, :mod:`softgrasp.book.findings`,
  :mod:`softgrasp.book.scorecard`
- :mod:`softgrasp.cli` the ``softgrasp`` command: :mod:`softgrasp.cli.common`,
  :mod:`softgrasp.cli.grasp`, :mod:`softgrasp.cli.finger`, :mod:`softgrasp.cli.fem`,
  :mod:`softgrasp.cli.rig`, :mod:`softgrasp.cli.sensitivity`, :mod:`softgrasp.cli.explore`,
  :mod:`softgrasp.cli.book`

SI units inside (m, Pa, N, kg, rad); conversion happens at the edges.
"""

__version__ = "0.1.0"
