"""``softgrasp fem``: the finite-element finger of each channel at the chosen pressures.

Units at this edge: pressure in kPa, lengths in mm, angles in degrees, stresses in
MPa. The finger is the default geometry with the chosen channel (cut to ``--units``
chamber units) and the paper's Yeoh silicone (:mod:`softgrasp.fem`), in the chosen
section: ``side-walls`` (default), ``plane-strain`` (the soft bound) or ``3d`` (the solid
finger of :mod:`softgrasp.fem.solid_study`, NGSolve; ``--units`` defaults to 1 there, and a
mesh too fine for the machine's memory is refused with an estimate before any work).
``tip_x_mm`` / ``tip_y_mm`` are the end displacement in the frame of Fig. 14a. Every
input, the ``--vtu`` folder and the planned memory are checked before any work.
Results come from (and go to) the cache in ``data/generated/`` unless ``--no-cache``;
a bar on a terminal shows the load steps (kPa) as they converge.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from softgrasp import validate
from softgrasp.cli.common import emit, number
from softgrasp.fem import budget, solid_budget, solid_cache, solid_contact, solid_study
from softgrasp.fem.case import SECTIONS, Case
from softgrasp.fem import sweep as fsweep
from softgrasp.finger.geometry import CHANNELS, FingerGeometry
from softgrasp.store import atomic_path

CHOICES = CHANNELS + ("all",)
"""``--channel``: one channel or all three."""

ROW_KEYS = ("channel", "section", "pressure_kpa", "bending_angle_deg", "bending_angle_chord_deg", "tip_x_mm",
            "tip_y_mm", "max_von_mises_mpa", "stress_mpa", "min_gap_mm", "contact", "newton_iterations", "reached")
"""The keys of a row of ``--json``."""

SOLID_KEYS = ("units", "twist_deg", "unstable_modes", "contact_iterations")
"""The keys a row of ``--section 3d`` adds: units, the tip's twist (deg), the tangent's negative eigenvalues
beyond the pressure field's, the times the contact pairs were found."""

SOLID_UNITS = 1
"""``--units`` of ``--section 3d`` when not given (a 1-unit solid finger costs a few minutes on 2 cores)."""


def register(sub) -> None:
    """Add ``fem`` to the ``softgrasp`` command line.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The ``softgrasp`` parser's sub-commands.
    """
    p = sub.add_parser("fem", help="finite-element bending angle, tip displacement and stress per channel",
                       description="The finite-element finger section of each channel (scikit-fem) ramped through the "
                                   "ventilation pressures: bending angle, end displacement (Fig. 14a frame), stresses.",
                       epilog="example (the three channels at the paper's pressures, coarse mesh):\n"
                              "  softgrasp fem --channel all --pressure-kpa 25 45 65 75 80 --quick --json")
    p.add_argument("--channel", choices=CHOICES, default="all", help="channel shape, or all three (default)")
    p.add_argument("--pressure-kpa", type=number("pressure", "kPa"), nargs="+", default=[25.0, 45.0, 65.0, 75.0, 80.0],
                   metavar="P", help=f"ventilation pressures (kPa, {validate.RANGES['pressure'].text('kPa')}, ascending; "
                                     "default: the paper's 25 45 65 75 80)")
    p.add_argument("--section", choices=SECTIONS, default="side-walls",
                   help="side-walls (default: the chambers' side walls as plane-stress layers), plane-strain "
                        "(no side walls: the soft bound) or 3d")
    p.add_argument("--units", type=number("positive", integer=True), default=None, metavar="N",
                   help=f"chamber units of the finger (1 to the geometry's {FingerGeometry().n_chambers}; default all, "
                        f"or {SOLID_UNITS} with --section 3d)")
    p.add_argument("--mesh-size-mm", type=number("positive", "mm"), default=None, metavar="H",
                   help=f"element size (mm, 0.2-3; default 1, or 2 with --quick; with --section 3d the tetrahedra's "
                        f"edge, default {solid_study.SOLID_MESH_SIZE * 1e3:g}, or {solid_study.SOLID_QUICK_MESH * 1e3:g} with "
                        "--quick, refused with an estimate when it would not fit in memory)")
    p.add_argument("--quick", action="store_true", help="coarse mesh and looser Newton tolerance")
    p.add_argument("--vtu", metavar="DIR", default=None,
                   help="write the deformed mesh with its von Mises stress per pressure (VTU, for ParaView) "
                        "into DIR (created if missing)")
    p.add_argument("--workers", type=number("workers", integer=True), default=None,
                   help=f"processes ({validate.RANGES['workers'].text()}; default: one per core; 0: in this process)")
    p.add_argument("--no-cache", action="store_true", help="recompute even if a cached result exists")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=fem_cmd)


def check_vtu_dir(value) -> Path:
    """The ``--vtu`` folder, checked before any work: a writable directory, or one that can be made.

    Refuses an empty path, a path that is (or lies under) a file, and a folder that
    cannot be written (a temporary file is tried in it); a missing folder is created.

    Parameters
    ----------
    value : str

    Returns
    -------
    pathlib.Path
    """
    if value is None or not str(value).strip():
        raise validate.ParameterError("--vtu", "a directory path", value, shown=repr(value))
    path = Path(value).expanduser()
    probe = path
    while not probe.exists() and probe.parent != probe:  # the nearest existing ancestor
        probe = probe.parent
    if probe.exists() and not probe.is_dir():
        where = "a file" if probe == path else f"under the file {str(probe)!r}"
        raise validate.ParameterError("--vtu", "a directory", value, note=where, shown=repr(value))
    if not os.access(probe, os.W_OK | os.X_OK):
        raise validate.ParameterError("--vtu", "a writable directory", value, note=f"{str(probe)!r} is not writable",
                                      shown=repr(value))
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=path):
            pass
    except OSError as exc:
        raise validate.ParameterError("--vtu", "a writable directory", value, note=exc.strerror or str(exc),
                                      shown=repr(value)) from None
    return path


def _cases(args):
    P = [float(validate.check("pressure", v, "--pressure-kpa", unit="kPa", scalar=True)) / 1e3 for v in args.pressure_kpa]
    if P != sorted(P):
        raise ValueError("--pressure-kpa must be ascending, got " + " ".join(f"{v:g}" for v in P))
    h = None
    if args.mesh_size_mm is not None:
        h = float(validate.in_range("--mesh-size-mm", args.mesh_size_mm, 0.2, 3.0, "mm")) / 1e3
    if args.workers is not None:
        validate.check("workers", args.workers, "--workers")
    units = None
    if args.units is not None:
        units = validate.integer("--units", args.units, 1, FingerGeometry().n_chambers)
    channels = CHANNELS if args.channel == "all" else (args.channel,)
    if args.section == "3d":
        cases = [solid_study.SolidCase(channel=c, units=units or SOLID_UNITS, pressures=tuple(p * 1e3 for p in P),
                                       mesh_size=h, quick=args.quick) for c in channels]
        for c in cases:  # the memory guard, before any work: a ValueError naming --mesh-size-mm, with the estimate
            solid_budget.check(c.finger_geometry(), c.mesh_size)
        return cases
    cases = [Case(channel=c, pressures=tuple(p * 1e3 for p in P), mesh_size=h, quick=args.quick,
                  section=args.section, units=units) for c in channels]
    for c in cases:
        budget.check_memory(c, "--mesh-size-mm", 1e3, "mm")
    return cases


def write_vtu(result: dict, directory, stem: str) -> list[Path]:
    """One VTU file per pressure: the deformed mesh (triangles, or tetrahedra in 3D), its displacement (m) and
    von Mises stress (MPa).

    Each file is written atomically as ``<directory>/<stem>-<P>kPa.vtu``.

    Parameters
    ----------
    result : dict
        A run's result with ``fields`` (points, von Mises stress per element, pressure) and ``mesh``.
    directory : str or pathlib.Path
        An existing folder (see :func:`check_vtu_dir`).
    stem : str
        The files' name stem.

    Returns
    -------
    list of pathlib.Path
    """
    import meshio

    out = []
    solid = "tets" in result["mesh"]
    ref = np.asarray(result["mesh"]["reference"])
    for f in result["fields"]:
        pts = np.asarray(f["points"])
        if solid:  # (n, 3) vertices and (m, 4) tetrahedra
            cells, xyz, disp = [("tetra", np.asarray(result["mesh"]["tets"]))], pts, pts - ref
        else:  # (2, n) vertices and (3, m) triangles of the section
            cells = [("triangle", np.asarray(result["mesh"]["triangles"]).T)]
            xyz = np.column_stack([pts.T, np.zeros(pts.shape[1])])
            disp = np.column_stack([(pts - ref).T, np.zeros(pts.shape[1])])
        m = meshio.Mesh(xyz, cells, point_data={"displacement": disp},
                        cell_data={"von_mises_mpa": [np.asarray(f["von_mises"]) / 1e6]})
        path = Path(directory) / f"{stem}-{f['pressure'] / 1e3:g}kPa.vtu"
        with atomic_path(path, suffix=".vtu") as tmp:
            meshio.write(tmp, m, file_format="vtu")
        out.append(path)
    return out


def _fmt(v, spec):
    return "n/a" if v is None else format(v, spec)


def fem_cmd(args) -> int:
    """``softgrasp fem``: the rows of each channel, printed (or ``--json``), VTU files with ``--vtu``.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
    """
    cases = _cases(args)
    vdir = check_vtu_dir(args.vtu) if args.vtu is not None else None
    solid = args.section == "3d"
    if solid:  # one solid finger at a time: each uses every core
        results = [solid_cache.run_cached(c, solid_cache.GENERATED, progress=True, use_cache=not args.no_cache)
                   for c in cases]
    else:
        results = fsweep.sweep(cases, workers=args.workers, cache_dir=fsweep.GENERATED, use_cache=not args.no_cache,
                               progress=True, step_progress=True)
    keys = ROW_KEYS + (SOLID_KEYS if solid else ())
    rows = [{k: r.get(k) for k in keys} for res in results for r in res["rows"]]
    files = []
    if vdir is not None:
        for c, res in zip(cases, results):
            stem = f"fem3d-{c.channel}-u{c.units}" if solid else f"fem-{c.channel}"
            files += [str(p) for p in write_vtu(res, vdir, stem)]
    meta = {"section": args.section, "units": cases[0].finger_geometry().n_chambers,
            **({"contact_penalty_pa_per_m": solid_contact.WALL_PENALTY,
                "overlap_tolerance_mm": solid_contact.OVERLAP_TOLERANCE * 1e3} if solid else {}),
            "mesh_size_mm": cases[0].mesh_size * 1e3, "quick": bool(args.quick),
            "elements": {c.channel: r["mesh"]["n_elements"] for c, r in zip(cases, results)},
            "dofs": {c.channel: r["mesh"]["dofs"] for c, r in zip(cases, results)}}
    limits = {c.channel: r["limit_pa"] / 1e3 for c, r in zip(cases, results) if r.get("limit_pa") is not None}
    stopped = {c.channel: r.get("stopped") or ("Newton failed, or its state had walls overlapping beyond the "
                                               "tolerance, beyond it" if solid else "Newton failed beyond it")
               for c, r in zip(cases, results) if r.get("limit_pa") is not None}
    payload = {"rows": rows, **meta, "unreached_beyond_kpa": limits, "stopped": stopped}
    if files:
        payload["vtu"] = files
    lines = [f"finite-element finger ({args.section} section, {meta['units']} chamber units, paper's Yeoh "
             f"silicone), mesh {meta['mesh_size_mm']:g} mm{' (quick)' if args.quick else ''}; tip displacement "
             "in the Fig. 14a frame; stress = converged "
             + ("(1 % volume percentile of the) von Mises stress" if solid else "(nodal-averaged) peak von Mises")
             + "; gap = smallest gap between facing walls",
             f"{'channel':>7} {'P (kPa)':>8} {'tip (deg)':>10} {'chord':>7} {'x (mm)':>8} {'y (mm)':>8} "
             f"{'peak (MPa)':>11} {'stress (MPa)':>13} {'gap (mm)':>9} {'contact':>8} {'Newton':>7}"]
    for r in rows:
        if r["reached"]:
            lines.append(f"{r['channel']:>7} {r['pressure_kpa']:8.4g} {r['bending_angle_deg']:10.2f} "
                         f"{r['bending_angle_chord_deg']:7.2f} {r['tip_x_mm']:8.2f} {r['tip_y_mm']:8.2f} "
                         f"{r['max_von_mises_mpa']:11.4f} {r['stress_mpa']:13.4f} {_fmt(r['min_gap_mm'], '9.4f')} "
                         f"{str(r['contact']):>8} {r['newton_iterations']:7d}")
        else:
            lines.append(f"{r['channel']:>7} {r['pressure_kpa']:8.4g}   not reached (stopped at "
                         f"{limits[r['channel']]:.4g} kPa: {stopped[r['channel']]})")
    lines += [f"wrote {f}" for f in files]
    emit(payload, args.json, lines)
    return 0
