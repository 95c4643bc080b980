"""The grasp explorer for the static book: values precomputed over a grid, drawn by plotly.js.

A built book has no Python behind it: :func:`grid` computes at build time, with the same package
calls as the live explorer (:mod:`softgrasp.explore.model`), everything the page shows for a
symmetric grasp of the paper's sphere (four fingers, ``A = 54 mm``, the corrected G): eta
(Eq. 15), the minimum grasp force (Eq. 12), each finger's required pressure and the 3D geometry;
:func:`page_html` renders it as one HTML block with plotly.js loaded from the book itself, so
nothing is requested from the network, and :func:`lookup` is the page's rule in Python.
"""

from __future__ import annotations

import json
import math

import numpy as np

from softgrasp import paper, parallel, validate
from softgrasp.explore import model as explore
from softgrasp.grasp import force, matrix
from softgrasp.studies import report
from softgrasp.viz import grasp as draw

N_FINGERS = 4
ARC_POINTS = 12

#: (start, stop, step) of each gridded axis: tilt and spread in degrees, mu dimensionless.
RESOLUTION = {
    False: {"tilt": (0.0, 180.0, 5.0), "spread": (10.0, 120.0, 5.0), "mu": (0.05, 1.0, 0.05)},
    True: {"tilt": (0.0, 180.0, 15.0), "spread": (15.0, 120.0, 15.0), "mu": (0.25, 1.0, 0.25)},
}


PAPER_TILTS = (91.65,)
"""Tilts (deg) always on the grid: Table 2's contact angle, where the page opens."""


def axis(start: float, stop: float, step: float) -> np.ndarray:
    """``start, start + step, ..., stop`` (inclusive), rounded to six decimals.

    Parameters
    ----------
    start, stop, step : float
        The axis, in its unit (degrees for tilt and spread).

    Returns
    -------
    numpy.ndarray
    """
    start, stop = (validate.check("finite", v, name, scalar=True) for name, v in (("start", start), ("stop", stop)))
    step = validate.check("positive", step, "step", scalar=True)
    if not start <= stop:
        raise validate.ParameterError("stop", f">= start ({start:g})", stop)
    if (stop - start) / step > 1e6:
        raise validate.ParameterError("step", f">= (stop - start) / 10^6 = {(stop - start) / 1e6:g}", step)
    n = int(round((stop - start) / step)) + 1
    return np.round(start + step * np.arange(n), 6)


def finger_line(tilt, model=None) -> dict:
    """The finger's affine force line at ``tilt``: touch pressure, largest contact force, pressure limit.

    Above touch the contact force is linear in the pressure (:mod:`softgrasp.finger.contact`), so
    these three numbers give the pressure of any force exactly (:func:`required_pressure`).

    Parameters
    ----------
    tilt : float
        The contacts' polar angle of Eq. (16) (rad), on the paper's sphere.
    model : FingerModel, optional
        The finger (default :func:`softgrasp.explore.model.default_finger`).

    Returns
    -------
    dict
        ``p0`` (Pa), ``fmax`` (N), ``pmax`` (Pa); ``p0`` and ``fmax`` are ``None`` where the
        finger cannot touch the sphere tip-first at that tilt.
    """
    model = model or explore.default_finger()
    try:
        P0 = float(model.touch_pressure(paper.RADIUS, tilt))
        Fmax = float(model.max_contact_force(paper.RADIUS, tilt))
    except ValueError:
        return {"p0": None, "fmax": None, "pmax": float(model.max_pressure)}
    return {"p0": P0, "fmax": Fmax, "pmax": float(model.max_pressure)}


def required_pressure(force, line: dict) -> float:
    """The pressure ``P0 + F (P_max - P0) / F_max`` for a normal force on the line of :func:`finger_line`.

    Parameters
    ----------
    force : float
        Normal force (N).
    line : dict
        A finger line of :func:`finger_line`.

    Returns
    -------
    float
        The pressure (Pa); nan out of reach.
    """
    force = validate.check("nonnegative", force, "force", scalar=True)
    if line["p0"] is None or line["fmax"] <= 0 or force > line["fmax"] * (1 + 1e-12):
        return float("nan")
    return line["p0"] + force * (line["pmax"] - line["p0"]) / line["fmax"]


def grid(quick: bool = False, progress: bool = False) -> dict:
    """Every value of the static page, precomputed over (tilt, spread, mu).

    The minimum grasp force is computed per kilogram: the force problem (Eq. 12) is linear and
    homogeneous in the weight, so the force for a mass ``m`` is exactly ``m`` times it (the page
    multiplies; the mass is not gridded).

    Parameters
    ----------
    quick : bool
        The coarse grid of :data:`RESOLUTION` (tests, quick builds).
    progress : bool
        Show progress over the tilts.

    Returns
    -------
    dict
        JSON-ready: the axes (degrees; mu), ``eta`` (m^3) over (tilt, spread), ``force_per_kg``
        (N/kg; ``None`` where it cannot hold) over (tilt, spread, mu), per tilt the ``finger``
        line of :func:`finger_line` (Pa, N), the 3D ``geometry`` (contacts and
        constant-curvature fingers, mm), ``radius_mm`` and ``g`` (m/s^2).
    """
    res = RESOLUTION[bool(quick)]
    tilts, spreads, mus = (axis(*res[k]) for k in ("tilt", "spread", "mu"))
    tilts = np.union1d(tilts, PAPER_TILTS)  # Table 2's angle on the grid, whatever the step
    eta = np.zeros((tilts.size, spreads.size))
    per_kg = np.full((tilts.size, spreads.size, mus.size), np.nan)
    geometry = []
    bar = parallel.progress_bar(tilts.size, "static explorer grid", "tilt", progress)
    for i in range(tilts.size):
        row = []
        for j, s in enumerate(spreads):
            a, b = explore.symmetric_layout(N_FINGERS, math.radians(tilts[i]), math.radians(s))
            eta[i, j] = matrix.eta(a, b, paper.RADIUS)  # Eq. (15)
            for k, mu in enumerate(mus):
                r = force.min_grasp_force(a, b, paper.RADIUS, 1.0, float(mu))  # per kg: Eq. (12) is linear in m g
                per_kg[i, j, k] = r.max_normal_force if r.feasible else np.nan
            arcs = draw.fingers_to_contacts(a, b, paper.RADIUS, n=ARC_POINTS)
            row.append({"contacts": _mm(matrix.contact_points(a, b, paper.RADIUS)), "fingers": _mm(arcs)})
        geometry.append(row)
        bar.update(1)
    bar.close()
    lines = [finger_line(math.radians(t)) for t in tilts]
    return {"radius_mm": paper.RADIUS * 1e3, "fingers": N_FINGERS, "resolution": res, "tilt": tilts.tolist(),
            "spread": spreads.tolist(), "mu": mus.tolist(), "eta": eta.tolist(),
            "force_per_kg": [[[None if math.isnan(v) else round(v, 6) for v in r] for r in p] for p in per_kg],
            "finger": lines, "geometry": geometry, "g": paper.G_EARTH}


def grid_sentence(data: dict) -> str:
    """Where :func:`grid` computed ``data`` and how many force problems it solved, wrapped.

    Parameters
    ----------
    data : dict
        :func:`grid`.

    Returns
    -------
    str
        Lines of at most :data:`softgrasp.studies.report.LINE_WIDTH` characters.
    """
    res = data["resolution"]
    spans = [f"{key} {res[key][0]:g}-{res[key][1]:g}{unit} in steps of {res[key][2]:g}"
             for key, unit in (("tilt", " deg"), ("spread", " deg"), ("mu", ""))]
    n = len(data["tilt"]) * len(data["spread"]) * len(data["mu"])
    return report.wrap(f"Precomputed at build time by softgrasp.explore.static.grid over {spans[0]}, "
                       f"{spans[1]}, {spans[2]} ({n} force problems).")


def lookup(data: dict, tilt_deg: float, spread_deg: float, mu: float, mass_kg: float) -> dict:
    """What the static page shows for these inputs: the nearest grid values (the page's rule).

    Parameters
    ----------
    data : dict
        The grid of :func:`grid`.
    tilt_deg, spread_deg : float
        Tilt and spread (degrees).
    mu : float
        Friction coefficient.
    mass_kg : float
        Object mass (kg), >= 0.

    Returns
    -------
    dict
        The grid point's ``tilt``, ``spread`` (degrees) and ``mu``, and ``eta`` (m^3), ``force``
        (N) and ``pressure`` (Pa; nan out of reach).

    Raises
    ------
    ParameterError
        A negative mass.
    """
    tilt_deg, spread_deg = (validate.check("finite", v, name, scalar=True)
                            for name, v in (("tilt_deg", tilt_deg), ("spread_deg", spread_deg)))
    mu = validate.check("mu", mu, scalar=True)
    mass_kg = validate.check("mass", mass_kg, "mass_kg", scalar=True)
    i = int(np.argmin(np.abs(np.array(data["tilt"]) - tilt_deg)))
    j = int(np.argmin(np.abs(np.array(data["spread"]) - spread_deg)))
    k = int(np.argmin(np.abs(np.array(data["mu"]) - mu)))
    f1 = data["force_per_kg"][i][j][k]
    force = float("nan") if f1 is None else f1 * mass_kg
    return {"tilt": data["tilt"][i], "spread": data["spread"][j], "mu": data["mu"][k], "eta": data["eta"][i][j],
            "force": force, "pressure": required_pressure(force, data["finger"][i]) if f1 is not None else float("nan")}


def _mm(x) -> list:
    return np.round(np.asarray(x) * 1e3, 1).tolist()


def page_html(data: dict, plotly_src: str = "../_static/vendor/plotly/plotly.min.js") -> str:
    """The static explorer as one HTML block: range controls, the numbers, a plotly 3D figure.

    Each control change is a table look-up and one ``Plotly.react``.

    Parameters
    ----------
    data : dict
        The grid of :func:`grid`.
    plotly_src : str
        Where plotly.js is, relative to the page (the book's own ``_static/vendor/plotly``).

    Returns
    -------
    str
        HTML with the grid as JSON and the page's script.
    """
    controls = "".join(
        f'<label>{label} <input type="range" id="sg-static-{key}" min="0" max="{len(data[key]) - 1}" step="1" '
        f'value="{_nearest(data[key], start)}"> <span id="sg-static-{key}-value"></span></label><br>'
        for key, label, start in (("tilt", "tilt alpha (deg)", PAPER_TILTS[0]), ("spread", "spread (deg)", 90.0),
                                  ("mu", "friction mu", paper.MU)))
    controls += ('<label>mass (g) <input type="range" id="sg-static-mass" min="0" max="1000" step="10" value="300">'
                 ' <span id="sg-static-mass-value"></span></label>')
    outputs = "".join(f'<tr><th>{label}</th><td id="sg-static-{key}-out"></td></tr>' for key, label in (
        ("eta", "eta (m^3, Eq. 15)"), ("force", "minimum grasp force (N)"),
        ("pressure", "required pressure (kPa)"), ("holds", "holds")))
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False)
    return (f'<div class="sg-static-explorer" id="sg-static-explorer">'
            f'<div class="sg-static-controls">{controls}</div>'
            f'<table class="sg-static-outputs">{outputs}</table>'
            f'<div id="sg-static-plot" style="width:100%;max-width:560px;height:460px"></div></div>'
            f'<script type="application/json" id="sg-static-data">{payload}</script>'
            f'<script>var SG_PLOTLY_SRC = {json.dumps(plotly_src)};\n{_SCRIPT}</script>')


def _nearest(values, target) -> int:
    return int(np.argmin(np.abs(np.asarray(values) - target)))


# The page's behaviour: read the grid, look the inputs up (nearest grid point), draw with plotly.
# plotly.js is loaded with the page's AMD loader (RequireJS, present when the page has widgets)
# hidden, so that it defines the global ``Plotly`` instead of an anonymous AMD module.
_SCRIPT = """
(function () {
  var D = JSON.parse(document.getElementById("sg-static-data").textContent);
  var $ = function (id) { return document.getElementById("sg-static-" + id); };
  function fmt(x, d) { return (x === null || !isFinite(x)) ? null : x.toFixed(d); }
  function state() {
    var i = +$("tilt").value, j = +$("spread").value, k = +$("mu").value, m = +$("mass").value / 1000;
    var f1 = D.force_per_kg[i][j][k], F = f1 === null ? null : f1 * m, L = D.finger[i], P = null;
    if (F !== null && L.p0 !== null && L.fmax > 0 && F <= L.fmax * (1 + 1e-12)) {
      P = L.p0 + F * (L.pmax - L.p0) / L.fmax;
    }
    return {i: i, j: j, k: k, m: m, eta: D.eta[i][j], F: F, P: P};
  }
  var sphere = (function () {  // built once: Plotly.react redraws only the traces that change
    var R = D.radius_mm, x = [], y = [], z = [], n = 24, a, b, r, c;
    for (a = 0; a <= n; a++) {
      x.push([]); y.push([]); z.push([]);
      for (b = 0; b <= 2 * n; b++) {
        r = Math.PI * a / n; c = Math.PI * b / n;
        x[a].push(R * Math.sin(r) * Math.cos(c)); y[a].push(R * Math.sin(r) * Math.sin(c)); z[a].push(R * Math.cos(r));
      }
    }
    return {type: "surface", x: x, y: y, z: z, opacity: 0.3, showscale: false, hoverinfo: "skip",
            colorscale: [[0, "#bbbbbb"], [1, "#bbbbbb"]]};
  })();
  function traces(s) {
    var g = D.geometry[s.i][s.j], out = [sphere];
    g.fingers.forEach(function (arc, q) {
      out.push({type: "scatter3d", mode: "lines", name: "finger " + (q + 1), line: {width: 8, color: "#1f77b4"},
                x: arc.map(function (p) { return p[0]; }), y: arc.map(function (p) { return p[1]; }),
                z: arc.map(function (p) { return p[2]; })});
    });
    out.push({type: "scatter3d", mode: "markers", name: "contacts", marker: {size: 5, color: "#d62728"},
              x: g.contacts.map(function (p) { return p[0]; }), y: g.contacts.map(function (p) { return p[1]; }),
              z: g.contacts.map(function (p) { return p[2]; })});
    return out;
  }
  var lim = 1.6 * D.radius_mm;
  var layout = {margin: {l: 0, r: 0, t: 0, b: 0}, showlegend: false, uirevision: "keep",
                scene: {aspectmode: "cube", xaxis: {range: [-lim, lim], title: "x (mm)"},
                        yaxis: {range: [-lim, lim], title: "y (mm)"}, zaxis: {range: [-lim, lim], title: "z (mm)"}}};
  function render() {
    var s = state();
    $("tilt-value").textContent = D.tilt[s.i];
    $("spread-value").textContent = D.spread[s.j];
    $("mu-value").textContent = D.mu[s.k];
    $("mass-value").textContent = Math.round(s.m * 1000);
    $("eta-out").textContent = s.eta.toPrecision(6);
    $("force-out").textContent = s.F === null ? "infeasible" : s.F.toFixed(4);
    $("pressure-out").textContent = s.P === null ? "unreachable" : (s.P / 1000).toFixed(1);
    $("holds-out").textContent = (s.F !== null && s.P !== null) ? "yes" : "no";
    document.getElementById("sg-static-explorer").dataset.rendered = String(Date.now());
    var key = s.i + "," + s.j;  // the 3D view depends on tilt and spread only
    if (window.Plotly && key !== drawn && !pending) {
      pending = true;
      window.requestAnimationFrame(function () {  // numbers first, the WebGL redraw on the next frame
        pending = false;
        var now = state(), t = traces(now), idx = [];
        if (drawn === null) {
          window.Plotly.react($("plot"), t, layout, {displaylogo: false});
        } else {  // move the fingers and contacts only; the sphere stays
          for (var q = 1; q < t.length; q++) { idx.push(q); }
          window.Plotly.restyle($("plot"), {x: idx.map(function (q) { return t[q].x; }),
                                            y: idx.map(function (q) { return t[q].y; }),
                                            z: idx.map(function (q) { return t[q].z; })}, idx);
        }
        drawn = now.i + "," + now.j;
      });
    }
  }
  var drawn = null, pending = false;
  ["tilt", "spread", "mu", "mass"].forEach(function (k) { $(k).addEventListener("input", render); });
  var amd = window.define, el = document.createElement("script");
  window.define = undefined;
  el.src = SG_PLOTLY_SRC;
  el.onload = el.onerror = function () { window.define = amd; render(); };
  document.head.appendChild(el);
  render();
})();
"""
