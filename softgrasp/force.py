"""The minimum grasp force: the smallest largest normal force that holds an object (Eqs. 12-14).

The contact forces ``f_i = (f_t1, f_t2, f_n)`` (contact frames of
:func:`softgrasp.grasp.contact_frames`) must balance the load (Eq. 12), push
(``f_n >= 0``) and stay in the Coulomb cone ``sqrt(f_t1^2 + f_t2^2) <= mu f_n``
(Eq. 14). Minimising the largest normal force ``t`` over them is a
second-order cone program with the exact cone (``cone="exact"``, the default)
and a linear program with a polyhedral one (``"inner"``: inscribed polygon, an
upper bound; ``"outer"``: circumscribed, a lower bound).

The exact cone is solved with Clarabel, an interior-point conic solver, called
directly: the problems are small and dense (at most 25 variables and 39 constraint rows), so a
modelling layer such as cvxpy would cost more than the solve, and cvxpy is not
a dependency. The polyhedral LPs use HiGHS through ``scipy.optimize.linprog``.

Every problem is solved in normalised units (lengths in units of the largest
contact distance, forces in units of the load) and scaled back, so any mass in
range gives the same relative accuracy. A grasp that cannot hold the load is
*infeasible* (``feasible=False``, force ``inf``); a solver that fails raises
:class:`SolverError` with the solver's own words, never "infeasible".

Public API (shapes; SI units: m, kg, N):

- :func:`min_grasp_force` one grasp, ``alpha``, ``beta`` of shape ``(n,)``;
  returns a :class:`MinForce` with the forces;
- :func:`min_normal_force` a batch, ``(..., n)`` angles, ``mass`` and ``mu``
  scalars or broadcastable to ``(...)``; returns the forces (N), shape ``(...)``;
- :func:`hold_socp` the generic holding problem: per-contact frames, friction
  coefficients and normal bounds affine in one scalar ``s`` (a pressure, a
  force scale); returns the smallest ``s`` that holds a given wrench.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import clarabel
import numpy as np
from scipy import sparse
from scipy.optimize import linprog

from softgrasp import grasp, validate
from softgrasp.grasp import CONES, G_EARTH, G_MAX, MAX_FINGERS

SOLVED = ("Solved",)
INFEASIBLE = ("PrimalInfeasible", "AlmostPrimalInfeasible")
NORMAL_BOUNDS = ("at_most", "equal")


class SolverError(RuntimeError):
    """The conic or linear solver stopped without an answer (not a physical infeasibility)."""


@dataclass
class MinForce:
    """Result of :func:`min_grasp_force`.

    ``max_normal_force`` (N) is ``inf`` when ``feasible`` is False. ``forces``
    (N, shape ``(n, 3)``) are the contact forces in their contact frames
    ``(t1, t2, n)``, ``forces_world`` in the object frame; ``residual`` (N) is
    ``max |G f - w|`` of Eq. (12) with the torque rows divided by the radius.
    ``facets`` matters only for the polyhedral cones.
    """

    feasible: bool
    max_normal_force: float
    forces: np.ndarray | None = None
    forces_world: np.ndarray | None = None
    residual: float = float("nan")
    message: str = ""
    facets: int = 8
    cone: str = "exact"
    wrench: np.ndarray = field(default_factory=lambda: np.zeros(6))


@dataclass
class Hold:
    """Result of :func:`hold_socp`: the smallest ``s`` (``inf`` if infeasible) and the forces (N)."""

    feasible: bool
    s: float
    forces: np.ndarray | None = None
    forces_world: np.ndarray | None = None
    residual: float = float("nan")
    message: str = ""


# --------------------------------------------------------------------- kernels

def friction_cone(mu, facets: int = 8, cone: str = "inner"):
    """Polyhedral Coulomb cone of Eq. (14) in the contact frame: ``D``, shape ``(m, 3)``.

    A local force ``f = (f_t1, f_t2, f_n)`` is inside when ``D @ f <= 0``; ``D`` has
    one row per facet, ``[cos p_j, sin p_j, -mu_j]``. ``inner``: the inscribed
    polygon with vertices at ``2 pi j / m`` (an inner, conservative
    approximation; its smallest friction coefficient is ``mu cos(pi/m)``).
    ``outer``: the circumscribed polygon (facets tangent at ``2 pi j / m``; its
    largest coefficient is ``mu / cos(pi/m)``).
    """
    mu = grasp.check_mu_value(mu)
    validate.choice("cone", cone, grasp.POLYHEDRAL)
    return _friction_cone(mu, grasp.check_facets(facets), cone)


def _friction_cone(mu, m, cone):
    if cone == "inner":
        phi, mu_f = 2 * np.pi * (np.arange(m) + 0.5) / m, mu * np.cos(np.pi / m)
    else:
        phi, mu_f = 2 * np.pi * np.arange(m) / m, mu
    return np.column_stack([np.cos(phi), np.sin(phi), np.full(m, -mu_f)])



def _solve_socp(Geq, mu, w, offset, slope, equal=False):
    """min s over (f, s): Geq f = w, |f_it| <= mu_i f_in, f_in <= (or =) offset_i + slope_i s, s >= 0.

    Checked, normalised inputs: ``Geq`` (6, 3n), ``mu``, ``offset``, ``slope`` (n,).
    Returns ``(status, x)`` with ``x = (f_1, ..., f_n, s)``.
    """
    n = len(mu)
    Geq, w = _independent_rows(Geq, w)
    if Geq is None:
        return "PrimalInfeasible", np.zeros(0)  # no contact forces at all make this wrench
    r = len(w)
    nv = 3 * n + 1
    rows = r + n + 1 + 3 * n
    A = np.zeros((rows, nv))
    b = np.zeros(rows)
    A[:r, :-1], b[:r] = Geq, w  # Eq. (12): zero cone
    k = r + n
    for i in range(n):
        A[r + i, 3 * i + 2], A[r + i, -1], b[r + i] = 1.0, -slope[i], offset[i]  # f_in <= offset + slope s
        A[k + 1 + 3 * i, 3 * i + 2] = -mu[i]  # Eq. (14): (mu f_n, f_t1, f_t2) in the Lorentz cone
        A[k + 2 + 3 * i, 3 * i] = -1.0
        A[k + 3 + 3 * i, 3 * i + 1] = -1.0
    A[k, -1] = -1.0  # s >= 0
    q = np.zeros(nv)
    q[-1] = 1.0
    # rows: r balance (zero cone), n normal bounds (nonnegative, or zero with equal), s >= 0, n Lorentz cones
    cones = [clarabel.ZeroConeT(r + n if equal else r), clarabel.NonnegativeConeT(1 if equal else n + 1)]
    cones += [clarabel.SecondOrderConeT(3)] * n
    return _clarabel(q, A, b, cones, tol=1e-10)


def _clarabel(q, A, b, cones, tol=None):
    """min q.x subject to b - A x in ``cones`` (no quadratic term), by Clarabel.

    ``tol``: its feasibility and gap tolerances (``None``: Clarabel's defaults). Returns
    ``(status, x)``.
    """
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    if tol is not None:
        settings.tol_feas = settings.tol_gap_abs = settings.tol_gap_rel = tol
    nv = len(q)
    solver = clarabel.DefaultSolver(sparse.csc_matrix((nv, nv)), q, sparse.csc_matrix(A), b, cones, settings)
    sol = solver.solve()
    return str(sol.status), np.asarray(sol.x)


def _independent_rows(Geq, w, tol=1e-10):
    """Eq. (12) with its redundant rows removed (two contacts, repeated contacts: rank(G) < 6).

    Returns ``(M, v)`` with ``M f = v`` equivalent to ``Geq f = w``, or ``(None, None)``
    when ``w`` is outside the range of ``Geq`` (no contact forces make it).
    Interior-point solvers stall on rank-deficient equalities; this keeps them well posed.
    """
    U, S, Vt = np.linalg.svd(Geq, full_matrices=False)
    r = int(np.sum(S > tol * S[0]))
    if r == len(w):
        return Geq, w
    if np.linalg.norm(w - U[:, :r] @ (U[:, :r].T @ w)) > 1e-9 * max(1.0, np.linalg.norm(w)):
        return None, None
    return S[:r, None] * Vt[:r], U[:, :r].T @ w


def _solve_lp(Geq, mu, m, cone):
    """min t: Geq f = w (unit weight), D f_i <= 0 (polyhedral Eq. 14), 0 <= f_in <= t. Returns ``(status, x)``.

    The redundant rows of Eq. (12) are removed first (as for the cone program); should the
    dual simplex end without a verdict at the 1e-10 tolerances (HiGHS's "unknown" status on
    a nearly infeasible problem), it is asked again at its default 1e-7 (the vertex is
    polished afterwards in any case), then by its interior-point method, and last the same
    LP goes to Clarabel, whose infeasibility certificate decides; only then is a failure
    reported.
    """
    n = len(mu)
    nv = 3 * n + 1
    M, v = _independent_rows(Geq, np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]))
    if M is None:
        return "PrimalInfeasible", "the weight is outside the range of G"
    A_eq = np.hstack([M, np.zeros((len(v), 1))])
    A_ub = np.zeros((n * m + n, nv))
    for i in range(n):
        A_ub[i * m:(i + 1) * m, 3 * i:3 * i + 3] = _friction_cone(mu[i], m, cone)  # Eq. (14)
        A_ub[n * m + i, 3 * i + 2] = 1.0
        A_ub[n * m + i, -1] = -1.0  # f_in <= t
    bounds = [(None, None), (None, None), (0.0, None)] * n + [(0.0, None)]
    c = np.zeros(nv)
    c[-1] = 1.0
    for method, tol in (("highs-ds", 1e-10), ("highs-ds", 1e-7), ("highs-ipm", 1e-7)):
        res = linprog(c, A_ub=A_ub, b_ub=np.zeros(n * m + n), A_eq=A_eq, b_eq=v, bounds=bounds,
                      method=method, options={"primal_feasibility_tolerance": tol,
                                              "dual_feasibility_tolerance": tol})
        if res.status in (0, 2):
            break
    if res.status not in (0, 2):  # HiGHS gave no verdict: Clarabel decides with a certificate
        status, x = _solve_lp_clarabel(c, A_ub, A_eq, v, n)
        if status == "PrimalInfeasible":
            return status, "infeasible (Clarabel's certificate)"
        if status != "Solved":
            raise SolverError(f"HiGHS (linear program, {cone} cone, {m} facets) failed: {res.message}; "
                              f"Clarabel: {status}")
        return "Solved", _refine(x, A_eq, v, A_ub, bounds)
    if res.status == 2:
        return "PrimalInfeasible", res.message
    return "Solved", _refine(res.x, A_eq, v, A_ub, bounds)


def _solve_lp_clarabel(c, A_ub, A_eq, b_eq, n):
    """The same LP with Clarabel: equalities in a zero cone, ``A_ub x <= 0`` and the sign bounds
    (``f_in >= 0``, ``t >= 0``) in a nonnegative cone. Returns ``(status, x)``."""
    nv = len(c)
    sign = np.zeros((n + 1, nv))
    sign[np.arange(n), 3 * np.arange(n) + 2] = -1.0
    sign[n, -1] = -1.0
    A = np.vstack([A_eq, A_ub, sign])
    b = np.concatenate([b_eq, np.zeros(len(A_ub) + n + 1)])
    cones = [clarabel.ZeroConeT(len(b_eq)), clarabel.NonnegativeConeT(len(A_ub) + n + 1)]
    return _clarabel(c, A, b, cones)


def _refine(x, A_eq, b_eq, A_ub, bounds, tol=1e-7):
    """Polish an LP vertex: the smallest change that makes the equalities and the active
    inequalities and bounds exact (HiGHS meets them to its tolerance, ~1e-10 relative)."""
    active = A_ub[np.abs(A_ub @ x) <= tol * max(1.0, np.abs(x).max())]
    lo = np.array([b[0] if b[0] is not None else -np.inf for b in bounds])
    at_bound = np.flatnonzero(np.abs(x - lo) <= tol * max(1.0, np.abs(x).max()))
    M = np.vstack([A_eq, active, np.eye(len(x))[at_bound]])
    rhs = np.concatenate([b_eq, np.zeros(len(active)), lo[at_bound]])
    dx = np.linalg.lstsq(M, rhs - M @ x, rcond=None)[0]
    x2 = x + dx
    ok = (np.max(np.abs(A_eq @ x2 - b_eq)) <= np.max(np.abs(A_eq @ x - b_eq))
          and np.all(A_ub @ x2 <= max(1e-12, np.max(A_ub @ x))))
    return x2 if ok else x


def _unit_min_force(Geq, mu, cone, m):
    """Smallest largest normal force per unit weight of one checked grasp: ``(feasible, t, f (n, 3), words)``."""
    n = len(mu)
    if cone == "exact":
        status, x = _solve_socp(Geq, mu, np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]), np.zeros(n), np.ones(n))
        if status in INFEASIBLE:
            return False, np.inf, None, f"infeasible (Clarabel: {status})"
        resid = np.max(np.abs(Geq @ x[:-1] - [0, 0, 1, 0, 0, 0])) if len(x) else np.inf
        if status not in SOLVED and not (status == "AlmostSolved" and resid <= 1e-6):
            raise SolverError(f"Clarabel (second-order cone program, exact cone) failed: {status}")
        f = x[:-1].reshape(n, 3)
        return True, float(f[:, 2].max()), f, f"Clarabel: {status}"
    status, x = _solve_lp(Geq, mu, m, cone)
    if status in INFEASIBLE:
        return False, np.inf, None, f"infeasible (HiGHS: {x})"
    f = x[:-1].reshape(n, 3)
    return True, float(f[:, 2].max()), f, "HiGHS: optimal"


def _check_cone(cone, facets):
    validate.choice("cone", cone, CONES)
    return grasp.check_facets(facets)


def _check_g(g) -> float:
    return grasp.check_scalar("g", g, 0.0, G_MAX, "m/s^2", lo_open=True)


# ------------------------------------------------------------------ public API

def min_grasp_force(alpha, beta, radius, mass, mu, facets: int = 8, cone: str = "exact",
                    g: float = G_EARTH) -> MinForce:
    """Smallest possible largest normal force (N) that holds a sphere of ``mass`` (kg) against gravity.

    Solves::

        minimise t  over  f_1..f_n (contact frames), t
        subject to  G R_c f = w = (0, 0, m g, 0, 0, 0)      # Eq. (12): balance the weight
                    sqrt(f_it1^2 + f_it2^2) <= mu f_in     # Eq. (14), exact cone (SOCP)
                    0 <= f_in <= t                         # pushing contacts, F_jnz >= 0

    with ``G`` of Eq. (17) (corrected cross-product matrix: the physics needs
    the true torque) and ``R_c`` the contact frames; the object's centre of
    mass is the sphere's centre, so the answer does not depend on the radius
    (checked all the same) and scales exactly with ``m g``.

    ``cone="inner"`` / ``"outer"`` replace Eq. (14) by the inscribed /
    circumscribed ``facets``-gon (a linear program): the inner result is an
    upper bound on the exact one, the outer a lower bound; the inscribed
    polygon never has less than ``mu cos(pi/m)`` of friction.

    ``alpha``, ``beta`` (rad) of shape ``(n,)``; ``mass`` in ``[0, 1000]`` kg,
    ``mu`` in ``[0.001, 10]``. A grasp that cannot hold the object returns
    ``feasible=False`` and force ``inf``; a solver failure raises :class:`SolverError`.
    """
    c = grasp.contacts(alpha, beta)
    if c.alpha.ndim != 1:
        raise ValueError(f"alpha and beta must be one grasp, shape (n,), got {c.alpha.shape}; "
                         "use min_normal_force for a batch")
    grasp.check_radius(radius)
    mass = float(grasp.check_scalar("mass", mass, 0.0, grasp.MASS_MAX, "kg"))
    mu = grasp.check_mu_value(mu)
    m, weight = _check_cone(cone, facets), mass * _check_g(g)
    w = np.array([0.0, 0.0, weight, 0.0, 0.0, 0.0])
    Geq, Rc, n = c.wrench_map, c.frames, c.n
    if weight == 0.0:
        f = np.zeros((n, 3))
        return MinForce(True, 0.0, f, f.copy(), 0.0, "no load", m, cone, w)
    ok, t, f, words = _unit_min_force(Geq, np.full(n, mu), cone, m)
    if not ok:
        return MinForce(False, float("inf"), message=words, facets=m, cone=cone, wrench=w)
    f = f * weight
    resid = float(np.max(np.abs(Geq @ f.ravel() - w)))
    return MinForce(True, t * weight, f, np.einsum("nij,nj->ni", Rc, f), resid, words, m, cone, w)


def min_normal_force(alpha, beta, radius, mass, mu, facets: int = 8, cone: str = "exact",
                     g: float = G_EARTH):
    """:func:`min_grasp_force`'s ``max_normal_force`` (N) for a batch of grasps; ``inf`` where infeasible.

    ``alpha``, ``beta`` (rad): shape ``(..., n)``; ``mass`` (kg) and ``mu``: scalars
    or arrays broadcastable to the batch shape ``(...)``; returns shape ``(...)``.
    Inputs are checked once; one conic (or linear) program is solved per grasp and
    friction coefficient (the mass only scales the answer). For many masses and
    one grasp, pass ``mass=1`` and multiply: the force is exactly proportional to ``m g``.
    """
    c = grasp.contacts(alpha, beta)
    grasp.check_radius(radius)
    batch = c.alpha.shape[:-1]
    try:
        mass = np.broadcast_to(grasp.check_mass(mass), batch)
        mu = np.broadcast_to(grasp.check_mu(mu), batch)
    except ValueError as exc:
        if "broadcast" not in str(exc):
            raise
        raise ValueError(f"mass and mu must be scalars or broadcastable to the batch shape {batch}, "
                         f"got {np.shape(mass)} and {np.shape(mu)}") from None
    m, g = _check_cone(cone, facets), _check_g(g)
    n = c.n
    Geq = c.wrench_map.reshape(-1, 6, 3 * n)
    out = np.empty(Geq.shape[0])
    for k, (Gk, mk, uk) in enumerate(zip(Geq, mass.ravel(), mu.ravel())):
        out[k] = 0.0 if mk == 0.0 else _unit_min_force(Gk, np.full(n, uk), cone, m)[1] * mk * g
    return out.reshape(batch)


def hold_socp(points, frames, mu, wrench, offset=0.0, slope=1.0, normal: str = "at_most") -> Hold:
    """Smallest ``s >= 0`` at which contact forces bounded affinely in ``s`` hold a wrench (exact cones).

    Solves the second-order cone program::

        minimise s  over  f_1..f_n (contact frames), s >= 0
        subject to  sum_i [f_i; r_i x f_i] = wrench,  f_i (world) = frames[i] @ f_i     # Eq. (12)
                    sqrt(f_it1^2 + f_it2^2) <= mu_i f_in                              # Eq. (14)
                    f_in <= offset_i + slope_i s      (normal="at_most")
                    f_in  = offset_i + slope_i s      (normal="equal")

    ``points`` (m): contact points ``r_i`` about the origin, shape ``(n, 3)``;
    ``frames``: contact frames ``[t1 t2 n]`` as columns, shape ``(n, 3, 3)``
    (``n`` the inward normal, e.g. :func:`softgrasp.grasp.contact_frames`);
    ``mu``: scalar or ``(n,)``; ``wrench`` (N, N m): the net wrench the contacts
    must exert, shape ``(6,)`` (against gravity: ``(0, 0, m g, 0, 0, 0)`` with the
    centre of mass at the origin); ``offset`` (N) and ``slope`` (N per unit of
    ``s``): scalars or ``(n,)``. With ``offset=0, slope=1`` ``s`` is the largest
    normal force (:func:`min_grasp_force`); with the normal force of finger ``i``
    at pressure ``p`` fitted as ``offset_i + slope_i p``, ``s`` is the smallest
    pressure that holds (choose the unit of ``p`` so that ``s`` is of order 1).
    Solved with unit lengths and loads (Clarabel) and scaled back; returns a
    :class:`Hold` (``feasible=False``, ``s=inf`` when no ``s`` holds);
    a solver failure raises :class:`SolverError`.
    """
    points = grasp.check_points("points", points)
    n = points.shape[0]
    if points.ndim != 2 or not 1 <= n <= MAX_FINGERS:
        raise ValueError(f"points must have shape (n, 3) with 1 <= n <= {MAX_FINGERS}, got {points.shape}")
    frames = grasp.check_real("frames", frames)
    if frames.shape != (n, 3, 3):
        raise ValueError(f"frames must have shape ({n}, 3, 3), got {frames.shape}")
    if not np.allclose(frames @ np.swapaxes(frames, -1, -2), np.eye(3), atol=1e-9):
        raise ValueError("frames must be rotation matrices (orthonormal columns [t1 t2 n])")
    wrench = grasp.check_real("wrench", wrench)
    if wrench.shape != (6,):
        raise ValueError(f"wrench must have shape (6,), got {wrench.shape}")
    mu, offset, slope = (_per_contact(name, v, n) for name, v in (("mu", grasp.check_mu(mu)),
                                                                    ("offset", offset), ("slope", slope)))
    validate.choice("normal", normal, NORMAL_BOUNDS)
    L = float(np.max(np.linalg.norm(points, axis=1))) or 1.0
    W = float(max(np.max(np.abs(wrench[:3])), np.max(np.abs(wrench[3:])) / L)) or 1.0
    G = grasp.grasp_matrix(points / L)  # torque rows in units of L
    Gb = G.reshape(6, n, 3)
    Geq = np.einsum("rnj,njk->rnk", Gb, frames).reshape(6, 3 * n)
    scale = np.r_[np.ones(3), np.full(3, 1.0 / L)] / W
    status, x = _solve_socp(Geq, mu, wrench * scale, offset / W, slope / W, normal == "equal")
    if status in INFEASIBLE:
        return Hold(False, float("inf"), message=f"infeasible (Clarabel: {status})")
    f = x[:-1].reshape(n, 3) * W
    resid = float(np.max(np.abs((Geq @ f.ravel()) - wrench * scale * W)))
    if status not in SOLVED and not (status == "AlmostSolved" and resid <= 1e-6 * W):
        raise SolverError(f"Clarabel (second-order cone program) failed: {status}")
    return Hold(True, float(x[-1]), f, np.einsum("nij,nj->ni", frames, f), resid, f"Clarabel: {status}")


def _per_contact(name, value, n):
    arr = grasp.check_real(name, value)
    if arr.ndim > 1 or (arr.ndim == 1 and len(arr) != n):
        raise ValueError(f"{name} must be one number or one per contact ({n}), got shape {arr.shape}")
    return np.broadcast_to(arr, (n,)).astype(float)
