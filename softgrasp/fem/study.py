"""The channel study: one finite-element finger per channel and section, ramped through the paper's pressures.

A :class:`Case` names every input (channel, section, chamber units, pressures, mesh,
material, loads, solver mode); :func:`run` meshes the section, ramps the pressure
and returns one row per pressure with the outputs of Section 2.2 (SI inside, the
row in the paper's units):

- ``section``: ``side-walls`` (the default: the chambers' side walls as plane-stress
  layers over the cavities, the pressure on the cavity's true width) or
  ``plane-strain`` (no side walls: every chamber infinitely wide, the soft bound);
  ``3d`` is the solid model's, not this module's.
- ``bending_angle_deg``: the tip face's rotation; ``bending_angle_chord_deg``: the
  turn of the base-to-tip chord (:mod:`softgrasp.fem.outputs`; Fig. 12a can be read
  either way), both followed along every load step.
- ``tip_x_mm``, ``tip_y_mm``: the end's displacement in the frame of Fig. 14a (x
  along the finger from base to tip, y perpendicular, towards the bending side),
  at the tip's bottom corner (on the bottom layer).
- ``max_von_mises_mpa``: the raw peak von Mises ("resultant") stress, over every
  quadrature point of the silicone (side walls included); ``stress_mpa``: the
  converged peak, nodal-averaged as Abaqus's default output; ``stress_p99_mpa``: the
  stress exceeded on 1 % of the silicone's area; ``bottom_von_mises_mpa`` the bottom layer's peak.
- ``min_gap_mm``: the smallest gap between facing walls (negative: overlap, at most
  the contact tolerance ``CONTACT_TOL``; None if no walls face each other within
  ``CONTACT_REPORT``); ``contact``: whether any pair of walls touches.
- ``newton_iterations``: the Newton iterations spent reaching this pressure from the one before.
- ``reached``: False for a pressure beyond the last state that Newton reached *and*
  that passed the state check (:func:`softgrasp.fem.outputs.check_state`: no inverted
  element, no walls overlapping beyond the tolerance); then the outputs are None and
  the result's ``limit_pa`` and ``stopped`` say where and why it stopped.

Every 2D section carries the frictionless penalty self-contact of its outer
boundary (:mod:`softgrasp.fem.contact`): the walls across the slots between chamber
units, and the finger with itself past a full turn.

``quick`` uses a coarse mesh (2 mm) and a looser Newton tolerance. ``units`` cuts the
finger to its first chamber units (:meth:`FingerGeometry.with_units`). The Mullins case
(``mullins_preconditioning`` > 0) first ramps the virgin finger to that pressure,
keeps the largest virgin energy every quadrature point saw, and then ramps the
Ogden-Roxburgh-softened finger through the pressures. The grasp case (``grasp_force``
> 0, one pressure) first ventilates the finger to that pressure and then, at that
pressure, ramps the object's reaction, uniform over the last ``grasp_length`` of the
grasping (bottom) face, to ``grasp_force / (width * grasp_length)``: with
``grasp_load="follower"`` (default) a contact pressure normal to the deformed face; with
``"dead"`` a load fixed in +y (softgrasp's assumptions: the paper says only "the
equivalent force 1 N is applied to the grasping surface"). The result's
``grasp_force_reached_n`` is the largest force carried. With ``grasp_load="sphere"`` the
object is a rigid circle of radius :data:`SPHERE_RADIUS` touching the face at the middle of that
length, pressed in along the face normal under displacement control until the reaction (the nodal
contact forces' sum along the travel, per unit width, times the finger's width) reaches ``grasp_force``
or the finger gives way (:mod:`softgrasp.fem.press`; ``stopped`` says why); its row adds ``grasp_force_n``,
``sphere_travel_mm``, ``sphere_penetration_mm``, the result ``grasp_path`` (mm, N). The blocked case (``blocked``)
holds the tip face in y and reports ``blocked_force_n``, the force on that support,
positive towards the bending side, times the finger's width.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from softgrasp import paper, parallel, validate
from softgrasp.fem import mesh as fmesh
from softgrasp.fem import outputs, press, solver
from softgrasp.fem.budget import check_memory
from softgrasp.fem.case import CONTACT_DEPTH, CONTACT_PENALTY, CONTACT_REPORT, CONTACT_TOL, Case
from softgrasp.fem.model import SectionModel
from softgrasp.finger.mullins import OgdenRoxburgh

SPHERE_RADIUS = paper.RADIUS
"""Radius (m) of the rigid circle of ``grasp_load="sphere"``: the paper's sphere radius, 54 mm, the circle the
finger's mid-plane cuts from the sphere when the plane runs through its centre (Fig. 4 does not size the object;
the paper grasps this sphere throughout). A smaller circle presses harder locally: with 27 mm the step finger
carries about a third of the force at the same travel. No Case field holds it (so every other case's key stays)."""

SPHERE_TRAVEL = 0.5
"""The sphere's longest travel, as a fraction of the finger's length: past it the press stops (``stopped`` says so)."""


def section_mesh(case: Case) -> fmesh.FingerMesh:
    """The meshed section of ``case``: its finger, element size, fillets, grasp length, feed channel and side walls.

    Parameters
    ----------
    case : Case
        A 2D case (``side-walls`` or ``plane-strain``).

    Returns
    -------
    softgrasp.fem.mesh.FingerMesh

    Raises
    ------
    ValueError
        A ``3d`` case (the solid model's, :mod:`softgrasp.fem.solid_study`).
    """
    if case.section == "3d":
        raise ValueError("section must be side-walls or plane-strain here (3d is the solid model's, not "
                         "available in this build), got '3d'")
    return fmesh.mesh_finger(case.finger_geometry(), case.mesh_size, case.fillet_radius, case.grasp_length,
                             case.feed_channel, side_walls=case.side_wall_thickness() > 0)


def _build(case: Case, fm, mullins=None, W_max=None, contact: bool = True):
    g, t = fm.geometry, case.side_wall_thickness()
    model = SectionModel(fm.mesh, fm.silicone, fm.bottom, fm.cavity_facets,
                         fm.grasp_facets if case.grasp_force > 0 and case.grasp_load != "sphere" else (),
                         case.material, "table1-bottom",
                         case.bulk_ratio, mullins, W_max, grasp_load=case.grasp_load, side_walls=fm.side_walls,
                         side_wall_ratio=case.side_wall_ratio(), pressure_scale=(g.width - 2 * t) / g.width,
                         contact=(fm.outer_facets, CONTACT_PENALTY, CONTACT_DEPTH, CONTACT_REPORT) if contact else None,
                         rigid=(SPHERE_RADIUS, CONTACT_PENALTY) if contact and case.grasp_load == "sphere" else None)
    fixed = model.basis().get_dofs(facets=fm.base_facets).all()
    if case.blocked:  # the tip face held in y (free to slide along the finger): the blocked tip force
        tip = model.basis().get_dofs(lambda X: X[0] > g.length * (1 - 1e-9)).all("u^2")
        fixed = np.union1d(fixed, tip)
    return model, fixed


def linear_response(case: Case, pressure: float = 10.0) -> float:
    """Largest displacement (m) of the linearised section at rest under ``pressure`` (Pa): one Newton step from zero.

    A near-mechanism (the open-channel section) shows as a displacement orders of
    magnitude above that of the closed-cell finger.

    Parameters
    ----------
    case : Case
        The section (its pressures are not used; no contact).
    pressure : float
        The small test pressure (Pa), > 0.

    Returns
    -------
    float
        The largest vertex displacement (m).
    """
    fm = section_mesh(case)
    model, fixed = _build(case, fm, contact=False)
    fixed = np.union1d(fixed, model.inactive)
    R, K, _ = model.residual(np.zeros(model.N), float(validate.positive("pressure", pressure)))
    free = np.setdiff1d(np.arange(model.N), fixed)
    x = np.zeros(model.N)
    x[free] = solver.Reduced(K, free).solve(K, -R[free])
    return float(np.max(np.linalg.norm(model.displacement(x), axis=0)))


def blocked_force(fm, model, x) -> float:
    """Force (N, over the finger's width) with which the tip face pushes on a support holding it straight.

    Positive towards the bending side (-y), as the analytical finger's blocked force.
    At the held dofs the residual ``R = f_int - f_ext`` is the support's reaction on
    the finger (+y when the finger pushes towards -y); the finger's push is its opposite.

    Parameters
    ----------
    fm : softgrasp.fem.mesh.FingerMesh
        The meshed section.
    model : SectionModel
        Its model, with the tip face held in y (a ``blocked`` case).
    x : numpy.ndarray
        A converged state ``[u, p]``.

    Returns
    -------
    float
        The blocked tip force (N): the per-width reaction (N/m) times the finger's width.
    """
    tip = model.basis().get_dofs(lambda X: X[0] > fm.geometry.length * (1 - 1e-9)).all("u^2")
    R = model.residual(x, tangent=False)[0]  # internal forces only (no load acts on the tip face)
    return float(R[tip].sum()) * fm.geometry.width


def grasp_pressure(case: Case, geometry) -> float:
    """The grasp load's contact pressure (Pa): ``grasp_force`` over the finger's width times ``grasp_length``.

    Parameters
    ----------
    case : Case
        Its ``grasp_force`` (N) and ``grasp_length`` (m).
    geometry : FingerGeometry
        The finger, for its ``width`` (m).

    Returns
    -------
    float
        The pressure (Pa).
    """
    return case.grasp_force / (geometry.width * case.grasp_length)


def _path(case, fm, model, fixed, pressures, progress):
    """Ramp the ventilation pressure through ``pressures``; with a grasp load, then ramp it at the last pressure."""
    monitor = lambda x: outputs.bending_angles(fm.mesh.p, model.displacement(x), fm.base_node, fm.tip_nodes)  # noqa: E731
    check = lambda x: outputs.check_state(model, x, CONTACT_TOL)["reason"]  # noqa: E731
    states, steps = solver.solve_path(model, fixed, pressures, case.settings(), progress=progress,
                                      scale_h=case.mesh_size, monitor=monitor, check=check)
    if case.grasp_force <= 0:
        return states, steps, None
    P, gp = pressures[-1], grasp_pressure(case, fm.geometry)
    settings = replace(case.settings(), first_step=gp / 40, max_step=gp / 10, min_step=gp / 2000,
                       max_iterations=max(case.settings().max_iterations, 25))  # on the force's scale
    if case.grasp_load == "sphere":  # a rigid circle pressed on under displacement control, at mid grasp length
        bar = (lambda dF: progress.update(dF * gp / case.grasp_force / 1e3)) if progress is not None else None
        out = press.sphere_grasp(model, fixed, states[-1], (fm.geometry.length - 0.5 * case.grasp_length, 0.0),
                                 case.grasp_force, P, fm.geometry.width, scale_h=case.mesh_size, tol=CONTACT_TOL,
                                 settings=settings, check=check, monitor=monitor, progress=bar,
                                 max_travel=SPHERE_TRAVEL * fm.geometry.length)
        return states[:-1] + [out["x"]], steps + out["steps"], out
    try:
        gs, gsteps = solver.solve_path(model, fixed, [gp], settings, x0=states[-1], progress=progress,
                                       scale_h=case.mesh_size, monitor=monitor, load=lambda s: (P, s),
                                       name="grasp pressure", check=check)
    except solver.Unreachable as exc:  # the grasp load not reached: the limit as a fraction of the force
        frac = exc.limit / gp
        raise solver.Unreachable.at(P, states[:-1], steps, f"grasp_force must be <= {frac * case.grasp_force:.3g} N "
                                    f"at {P / 1e3:g} kPa for this finger and mesh, got {case.grasp_force:g} N",
                                    grasp_limit_n=frac * case.grasp_force, reason=exc.extra.get("reason", "")) from exc
    steps = steps + [solver.Step(s.pressure and P, s.iterations, s.residuals, s.value, s.augmentations)
                     for s in gsteps]
    return states[:-1] + gs, steps, {"force_n": case.grasp_force}


def _row(case, fm, model, x, bend, chord, its, phi):
    st = model.stresses(x)
    # the full-width body only: the smeared side walls carry a fitted share of their stiffness
    # (softgrasp.studies.side_wall_fit), so their strain is not a wall's strain
    parts = {"silicone": fm.silicone}
    sm = outputs.stress_measures(st, fm.mesh, parts, phi)
    chk = outputs.check_state(model, x, CONTACT_TOL)
    U = model.displacement(x)
    b = fm.tip_nodes[0]
    row = {"channel": case.channel, "section": case.section, "pressure_kpa": None,
           "bending_angle_deg": math.degrees(bend), "bending_angle_chord_deg": math.degrees(chord),
           "tip_x_mm": float(U[0, b]) * 1e3, "tip_y_mm": -float(U[1, b]) * 1e3,
           "max_von_mises_mpa": sm["max"] / 1e6, "stress_mpa": sm["converged"] / 1e6, "stress_p99_mpa": sm["p99"] / 1e6,
           "bottom_von_mises_mpa": sm["bottom"] / 1e6,
           "min_gap_mm": None if chk["min_gap"] is None else chk["min_gap"] * 1e3, "contact": bool(chk["contact"]),
           "newton_iterations": int(its), "reached": True,
           "blocked_force_n": blocked_force(fm, model, x) if case.blocked else None}
    return row, st


OUTPUT_KEYS = ("bending_angle_deg", "bending_angle_chord_deg", "tip_x_mm", "tip_y_mm", "max_von_mises_mpa",
               "stress_mpa", "stress_p99_mpa", "bottom_von_mises_mpa", "min_gap_mm", "contact", "newton_iterations",
               "blocked_force_n")
"""The keys of a row that are None when its pressure was not reached."""


def run(case: Case, progress=False, keep_fields: bool = True) -> dict:
    """Run one :class:`Case`; returns ``{"rows", "steps", "mesh", "fields", "limit_pa", "stopped", ...}``.

    Parameters
    ----------
    case : Case
        Every input of the run.
    progress : bool or object
        True for a bar on a terminal (in kPa, advanced at every load step), or an object
        with ``update(kPa)``; False is quiet.
    keep_fields : bool
        Keep ``fields``: per pressure, the deformed vertex positions (m) and the
        element-mean von Mises stress (Pa) for plotting.

    Returns
    -------
    dict
        ``rows`` (one per pressure, the module docstring's keys); ``steps``: ``(pressure Pa,
        Newton iterations, contact iterations)`` of every converged load step (a grasp ramp's
        steps at the ventilation pressure); ``mesh``: triangles, element counts and degrees
        of freedom; ``fields``; ``limit_pa`` and ``stopped`` where Newton gave out; the grasp
        keys of a grasp case.

    Raises
    ------
    ValueError
        A case whose memory estimate exceeds the machine's share
        (:func:`softgrasp.fem.budget.check_memory`), or a ``3d`` case.
    """
    check_memory(case)
    fm = section_mesh(case)
    model, fixed = _build(case, fm)
    total = (case.mullins_preconditioning + case.pressures[-1]) / 1e3
    if case.grasp_force > 0:
        total += grasp_pressure(case, fm.geometry) / 1e3
    own = progress is True or progress is False
    bar = parallel.progress_bar(total, f"{case.channel} (kPa)", "kPa", progress) if own else progress
    W_max = None
    if case.mullins_preconditioning > 0:
        pre, _, _ = _path(case, fm, model, fixed, [case.mullins_preconditioning], bar)
        st = model.stresses(pre[-1])  # the largest energy: the virgin energy grows along the ramp
        W_max = (st["W"], st.get("W_side"))
        model, fixed = _build(case, fm, OgdenRoxburgh(), W_max)
    limit, extra, grasp = None, {}, None
    try:
        states, steps, grasp = _path(case, fm, model, fixed, list(case.pressures), bar)
    except solver.Unreachable as exc:  # keep what was reached; the rest is reported as not reached
        states, steps, limit, extra = exc.states, exc.steps, exc.limit, exc.extra
    if own:
        bar.close()
    bends, chords = outputs.unwrap_bends([s.value for s in steps]) if steps else ([], [])
    rows, fields, it_done, k = [], [], 0, 0
    phi = model.point_basis()
    for P, x in zip(case.pressures, states):
        while k + 1 < len(steps) and steps[k + 1].pressure <= P:  # the last step at P (after a grasp ramp)
            k += 1
        its = sum(s.iterations for s in steps[: k + 1]) - it_done
        it_done += its
        row, st = _row(case, fm, model, x, bends[k], chords[k], its, phi)
        row["pressure_kpa"] = P / 1e3
        if case.grasp_load == "sphere" and grasp is not None:
            row.update(grasp_force_n=grasp["force_n"], sphere_travel_mm=grasp["travel"] * 1e3,
                       sphere_penetration_mm=grasp["penetration"] * 1e3)
        rows.append(row)
        if keep_fields:
            vm = np.zeros(fm.n_elements)
            vm[fm.silicone] = st["silicone"].mean(axis=1)
            vm[fm.bottom] = st["bottom"].mean(axis=1)
            if len(fm.side_walls):
                vm[fm.side_walls] = st["side"].mean(axis=1)
            fields.append({"pressure": P, "points": fm.mesh.p + model.displacement(x), "von_mises": vm})
    for P in case.pressures[len(states):]:
        rows.append({"channel": case.channel, "section": case.section, "pressure_kpa": P / 1e3, "reached": False,
                     **{k: None for k in OUTPUT_KEYS}})
    mesh = {"triangles": fm.mesh.t, "reference": fm.mesh.p, "n_elements": fm.n_elements,
            "n_silicone": len(fm.silicone), "n_side": len(fm.side_walls), "dofs": int(model.N),
            "mesh_size": case.mesh_size}
    reached_force = grasp["force_n"] if grasp is not None and limit is None else extra.get("grasp_limit_n")
    stopped = extra.get("reason", "") if limit is not None else (grasp or {}).get("stopped", "")
    short = grasp is not None and not grasp.get("reached", True)  # the sphere fell short of the force
    out = {"rows": rows, "steps": [(float(s.pressure), s.iterations, s.augmentations) for s in steps], "mesh": mesh,
           "fields": fields, "limit_pa": limit, "stopped": stopped, "grasp_force_reached_n": reached_force,
           "grasp_limit_n": reached_force if short else extra.get("grasp_limit_n")}
    if grasp is not None and "path" in grasp:
        out["grasp_path"] = [[d * 1e3, F] for d, F in grasp["path"]]
    return out


__all__ = ["SPHERE_RADIUS", "SPHERE_TRAVEL", "OUTPUT_KEYS", "run", "section_mesh", "linear_response", "blocked_force",
           "grasp_pressure"]
