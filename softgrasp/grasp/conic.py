"""The conic and linear programs behind the grasp forces (Eqs. 12-14), on checked, normalised inputs.

Second-order cone programs (the exact Coulomb cone of Eq. (14)) go to Clarabel, an
interior-point conic solver, called directly: the problems are small and dense (at most 25
variables), so a modelling layer would cost more than the solve. Linear programs (a
polyhedral cone) go to HiGHS through ``scipy.optimize.linprog``, with Clarabel deciding
when HiGHS gives no verdict. Each function returns ``(status, x)``: ``"Solved"`` with the
solution, or a status in :data:`INFEASIBLE`; a solver that stops without either answer is
the caller's :class:`SolverError`, never "infeasible". The public problems are
:mod:`softgrasp.grasp.force`'s.
"""

from __future__ import annotations

import math

import clarabel
import numpy as np
from scipy import sparse
from scipy.optimize import linprog

SOLVED = ("Solved",)
INFEASIBLE = ("PrimalInfeasible", "AlmostPrimalInfeasible")
ANSWERED = SOLVED + INFEASIBLE + ("AlmostSolved",)
"""Clarabel's statuses that answer the question (the caller judges ``AlmostSolved`` by its residual)."""

RETRIES = ({"tol": 1e-10}, {"tol": 1e-10, "equilibrate": False}, {"tol": None, "equilibrate": False})
"""The settings :func:`solve_socp` tries in turn until Clarabel answers: its 1e-10 tolerances; the same
without Ruiz equilibration (which can make a problem whose feasible set is nearly one point, a grasp
that holds only at the very top of its pressure range, numerically singular: Clarabel then stops with
``NumericalError``); and Clarabel's default tolerances without it. The first answer is taken, so a
problem solved at the first try gives exactly the numbers it gave before the retries existed. Where the
settings disagree, the problem lies within the tolerances of the edge of feasibility (the case that
showed it: a grasp whose least holding pressure is within 1e-8 of the rig's top pressure, infeasible
at 1e-10 without equilibration and solved at the defaults), so either answer is right to that
tolerance."""


class SolverError(RuntimeError):
    """The conic or linear solver stopped without an answer (not a physical infeasibility)."""


def cone_facets(mu, m, cone):
    """Facet rows ``D`` (m, 3) of the inscribed (``inner``) or circumscribed (``outer``) ``m``-gon of Eq. (14).

    Parameters
    ----------
    mu : float
        Friction coefficient.
    m : int
        Facets.
    cone : str
        ``inner`` or ``outer``.

    Returns
    -------
    numpy.ndarray
        A local force ``f`` is inside when ``D @ f <= 0``.
    """
    if cone == "inner":
        phi, mu_f = 2 * np.pi * (np.arange(m) + 0.5) / m, mu * np.cos(np.pi / m)
    else:
        phi, mu_f = 2 * np.pi * np.arange(m) / m, mu
    return np.column_stack([np.cos(phi), np.sin(phi), np.full(m, -mu_f)])



def solve_socp(Geq, mu, w, offset, slope, equal=False, s_max=math.inf):
    """min s over (f, s): Geq f = w, |f_it| <= mu_i f_in, f_in <= (or =) offset_i + slope_i s, 0 <= s <= s_max.

    Parameters
    ----------
    Geq : numpy.ndarray
        ``G R_c`` of Eq. (12), shape (6, 3n), normalised.
    mu, offset, slope : numpy.ndarray
        Per contact, shape (n,).
    w : numpy.ndarray
        The wrench to make, shape (6,).
    equal : bool
        Normal forces equal to (not at most) their affine bound.
    s_max : float
        Upper bound of ``s`` (``inf``: none).

    Returns
    -------
    tuple
        ``(status, x)`` with ``x = (f_1, ..., f_n, s)``.
    """
    n = len(mu)
    Geq, w = independent_rows(Geq, w)
    if Geq is None:
        return "PrimalInfeasible", np.zeros(0)  # no contact forces at all make this wrench
    r = len(w)
    nv = 3 * n + 1
    bounded = math.isfinite(s_max)
    rows = r + n + 1 + bounded + 3 * n
    A = np.zeros((rows, nv))
    b = np.zeros(rows)
    A[:r, :-1], b[:r] = Geq, w  # Eq. (12): zero cone
    k = r + n + bounded
    for i in range(n):
        A[r + i, 3 * i + 2], A[r + i, -1], b[r + i] = 1.0, -slope[i], offset[i]  # f_in <= offset + slope s
        A[k + 1 + 3 * i, 3 * i + 2] = -mu[i]  # Eq. (14): (mu f_n, f_t1, f_t2) in the Lorentz cone
        A[k + 2 + 3 * i, 3 * i] = -1.0
        A[k + 3 + 3 * i, 3 * i + 1] = -1.0
    A[k, -1] = -1.0  # s >= 0
    if bounded:
        A[k - 1, -1], b[k - 1] = 1.0, s_max  # s <= s_max
    q = np.zeros(nv)
    q[-1] = 1.0
    # rows: r balance (zero cone), n normal bounds (nonnegative, or zero with equal), s >= 0, n Lorentz cones
    cones = [clarabel.ZeroConeT(r + n if equal else r),
             clarabel.NonnegativeConeT((1 if equal else n + 1) + bounded)]
    cones += [clarabel.SecondOrderConeT(3)] * n
    for settings in RETRIES:  # until Clarabel answers (see RETRIES)
        status, x = solve_clarabel(q, A, b, cones, **settings)
        if status in ANSWERED:
            break
    return status, x


def solve_clarabel(q, A, b, cones, tol=None, equilibrate=True):
    """min q.x subject to b - A x in ``cones`` (no quadratic term), by Clarabel.

    Parameters
    ----------
    q : numpy.ndarray
        The linear cost.
    A : numpy.ndarray
        The constraint matrix (dense).
    b : numpy.ndarray
        Its right-hand side.
    cones : list
        Clarabel cones, in the order of the rows.
    tol : float, optional
        Feasibility and gap tolerances (``None``: Clarabel's defaults).
    equilibrate : bool
        Clarabel's Ruiz equilibration of the data (its default: on).

    Returns
    -------
    tuple
        ``(status, x)``.
    """
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    if tol is not None:
        settings.tol_feas = settings.tol_gap_abs = settings.tol_gap_rel = tol
    settings.equilibrate_enable = bool(equilibrate)
    nv = len(q)
    solver = clarabel.DefaultSolver(sparse.csc_matrix((nv, nv)), q, sparse.csc_matrix(A), b, cones, settings)
    sol = solver.solve()
    return str(sol.status), np.asarray(sol.x)


def independent_rows(Geq, w, tol=1e-10):
    """Eq. (12) with its redundant rows removed (two contacts, repeated contacts: rank(G) < 6).

    Interior-point solvers stall on rank-deficient equalities; this keeps them well posed.

    Parameters
    ----------
    Geq : numpy.ndarray
        Shape (6, m).
    w : numpy.ndarray
        Shape (6,).
    tol : float
        Relative singular-value cut.

    Returns
    -------
    tuple
        ``(M, v)`` with ``M f = v`` equivalent to ``Geq f = w``, or ``(None, None)`` when ``w``
        is outside the range of ``Geq`` (no contact forces make it).
    """
    U, S, Vt = np.linalg.svd(Geq, full_matrices=False)
    r = int(np.sum(S > tol * S[0]))
    if r == len(w):
        return Geq, w
    if np.linalg.norm(w - U[:, :r] @ (U[:, :r].T @ w)) > 1e-9 * max(1.0, np.linalg.norm(w)):
        return None, None
    return S[:r, None] * Vt[:r], U[:, :r].T @ w


def solve_lp(Geq, mu, m, cone):
    """min t: Geq f = w (unit weight), D f_i <= 0 (polyhedral Eq. 14), 0 <= f_in <= t.

    The redundant rows of Eq. (12) are removed first (as for the cone program); should the
    dual simplex end without a verdict at the 1e-10 tolerances (HiGHS's "unknown" status on
    a nearly infeasible problem), it is asked again at its default 1e-7 (the vertex is
    polished afterwards in any case), then by its interior-point method, and last the same
    LP goes to Clarabel, whose infeasibility certificate decides; only then is a failure
    reported.

    Parameters
    ----------
    Geq : numpy.ndarray
        ``G R_c``, shape (6, 3n).
    mu : numpy.ndarray
        Per contact, shape (n,).
    m : int
        Facets per cone.
    cone : str
        ``inner`` or ``outer``.

    Returns
    -------
    tuple
        ``(status, x)`` with ``x = (f_1, ..., f_n, t)``, or ``(status, words)`` when infeasible.

    Raises
    ------
    SolverError
        Neither HiGHS nor Clarabel gave an answer.
    """
    n = len(mu)
    nv = 3 * n + 1
    M, v = independent_rows(Geq, np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]))
    if M is None:
        return "PrimalInfeasible", "the weight is outside the range of G"
    A_eq = np.hstack([M, np.zeros((len(v), 1))])
    A_ub = np.zeros((n * m + n, nv))
    for i in range(n):
        A_ub[i * m:(i + 1) * m, 3 * i:3 * i + 3] = cone_facets(mu[i], m, cone)  # Eq. (14)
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
        status, x = _lp_clarabel(c, A_ub, A_eq, v, n)
        if status == "PrimalInfeasible":
            return status, "infeasible (Clarabel's certificate)"
        if status != "Solved":
            raise SolverError(f"HiGHS (linear program, {cone} cone, {m} facets) failed: {res.message}; "
                              f"Clarabel: {status}")
        return "Solved", _refine(x, A_eq, v, A_ub, bounds)
    if res.status == 2:
        return "PrimalInfeasible", res.message
    return "Solved", _refine(res.x, A_eq, v, A_ub, bounds)


def _lp_clarabel(c, A_ub, A_eq, b_eq, n):
    """The same LP with Clarabel: equalities in a zero cone, ``A_ub x <= 0`` and the sign bounds
    (``f_in >= 0``, ``t >= 0``) in a nonnegative cone. Returns ``(status, x)``."""
    nv = len(c)
    sign = np.zeros((n + 1, nv))
    sign[np.arange(n), 3 * np.arange(n) + 2] = -1.0
    sign[n, -1] = -1.0
    A = np.vstack([A_eq, A_ub, sign])
    b = np.concatenate([b_eq, np.zeros(len(A_ub) + n + 1)])
    cones = [clarabel.ZeroConeT(len(b_eq)), clarabel.NonnegativeConeT(len(A_ub) + n + 1)]
    return solve_clarabel(c, A, b, cones)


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



__all__ = ["SOLVED", "INFEASIBLE", "ANSWERED", "RETRIES", "SolverError", "cone_facets", "solve_socp", "solve_clarabel", "independent_rows",
           "solve_lp"]
