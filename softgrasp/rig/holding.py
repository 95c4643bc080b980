"""The smallest ventilation pressure that holds the object: a second-order cone program (clarabel).

Above its touch pressure ``P_t,i`` a finger's normal force is affine in the common
ventilation pressure ``P`` (one reducing valve feeds every finger, Fig. 10):
``N_i = s_i (P - P_t,i)`` (:class:`softgrasp.rig.hand.Contacts`). The tangential
(friction) forces ``t_i`` are whatever equilibrium needs inside the exact friction cones.
The holding pressure is::

    minimise P  over  P, t_1..t_n
    subject to  sum_i (N_i(P) n_i + T_i t_i) = (0, 0, m g)          # Eq. (12): forces
                sum_i r_i x (N_i(P) n_i + T_i t_i) = 0                # Eq. (12): torques about the centre of mass
                ||t_i|| <= mu_i N_i(P)                                # Eq. (14), the exact cone
                P_lo <= P <= P_hi

with ``n_i`` the inward normals, ``T_i`` the two tangent directions and ``r_i`` the contact
points relative to the object's centre (its centre of mass). Which fingers touch changes
at each touch pressure, so the range of ``P`` is split at the sorted touch pressures and
one program is solved per piece, from the lowest up: the first feasible piece gives the
exact minimum.

**What is assumed about how the normal forces share the load** (softgrasp model): the
normal forces are not unknowns. Each is fixed by its finger's moment balance at the
pressure (so they do not grow with the load, and unequal contacts press unequally); only
the friction forces adapt, and the object is held if *any* friction distribution inside
the cones balances the weight and the normal forces' own resultant. This is the most
favourable case for the statically indeterminate friction (a real grasp may slip sooner);
the object does not move as the forces rise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import clarabel
import numpy as np
from scipy import sparse

from softgrasp import validate

G_EARTH = 9.81
"""Gravitational acceleration (m/s^2)."""

_KPA = 1e3  # the program's pressure unit (kPa) keeps it well scaled


@dataclass(frozen=True)
class Holding:
    """Result of :func:`holding_pressure`: ``pressure`` (Pa, gauge) or ``None`` when ``held`` is False."""

    held: bool
    pressure: float | None
    normal_forces: np.ndarray | None = None
    friction_forces: np.ndarray | None = None
    residual: float = float("nan")
    fingers: int = 0


def _tangents(normal):
    """Two unit tangents (nf, 2, 3) orthogonal to each normal."""
    ref = np.where(np.abs(normal[:, 2:3]) < 0.9, np.array([[0.0, 0.0, 1.0]]), np.array([[1.0, 0.0, 0.0]]))
    t1 = np.cross(normal, ref)
    t1 /= np.linalg.norm(t1, axis=-1, keepdims=True)
    t2 = np.cross(normal, t1)
    return np.stack([t1, t2], 1)


def _wrench_columns(n_in, T, r):
    """Unit wrenches (6, nf) of the normals and (6, nf, 2) of the tangents: ``[f; r x f]`` (Eq. (12)'s G)."""
    wn = np.concatenate([n_in, np.cross(r, n_in)], axis=1).T
    wt = np.concatenate([T, np.cross(r[:, None, :], T)], axis=2).transpose(2, 0, 1)
    return wn, wt


def _solve_piece(idx, wn, wt, slope, pt, mu, weight, p_lo, p_hi):
    """One cone program over ``[p_lo, p_hi]`` (kPa) with the fingers ``idx``; returns (P, t, residual) or None."""
    na = len(idx)
    nv = 1 + 2 * na
    A = np.zeros((6 + 2 + 3 * na, nv))
    b = np.zeros(6 + 2 + 3 * na)
    # Eq. (12): sum_i s_i (P - P_t,i) w_n,i + W_t,i t_i = (0, 0, m g, 0, 0, 0)
    A[:6, 0] = wn[:, idx] @ (slope[idx] * _KPA)
    A[:6, 1:] = wt[:, idx, :].reshape(6, 2 * na)
    b[:6] = wn[:, idx] @ (slope[idx] * pt[idx] * _KPA)
    b[2] += weight
    A[6, 0], b[6] = -1.0, -p_lo  # P >= p_lo (nonnegative cone: b - A x >= 0)
    A[7, 0], b[7] = 1.0, p_hi    # P <= p_hi
    rows = 8 + 3 * np.arange(na)  # (mu s (P - P_t), t) in the second-order cone, Eq. (14)
    A[rows, 0] = -mu[idx] * slope[idx] * _KPA
    b[rows] = -mu[idx] * slope[idx] * pt[idx] * _KPA
    A[rows + 1, 1 + 2 * np.arange(na)] = -1.0
    A[rows + 2, 2 + 2 * np.arange(na)] = -1.0
    cones = [clarabel.ZeroConeT(6), clarabel.NonnegativeConeT(2)] + [clarabel.SecondOrderConeT(3)] * na
    q = np.zeros(nv)
    q[0] = 1.0
    sol = clarabel.DefaultSolver(sparse.csc_matrix((nv, nv)), q, sparse.csc_matrix(A), b, cones, _SETTINGS).solve()
    if sol.status not in (clarabel.SolverStatus.Solved, clarabel.SolverStatus.AlmostSolved):
        return None
    x = np.asarray(sol.x)
    return x[0], x[1:].reshape(na, 2), float(np.max(np.abs(A[:6] @ x - b[:6])))


def _settings():
    st = clarabel.DefaultSettings()
    st.verbose = False
    st.tol_gap_abs = st.tol_gap_rel = 1e-10
    st.tol_feas = 1e-10
    return st


_SETTINGS = _settings()


def holding_pressure(contacts, centre, mass: float, mu, p_max: float, g: float = G_EARTH) -> Holding:
    """Smallest gauge pressure (Pa) in ``[0, p_max]`` at which the ``contacts`` hold ``mass`` (kg) (module docstring).

    ``centre`` (m, hand frame) is the object's centre of mass; ``mu`` the friction
    coefficient, one value or one per finger. A mass that no pressure in range holds
    returns ``Holding(held=False, pressure=None)``, never a number.
    """
    mass = float(validate.nonnegative("mass", mass))
    p_max = float(validate.positive("p_max", p_max))
    nf = len(contacts.touched)
    mu = np.broadcast_to(validate.positive("mu", mu), (nf,)).astype(float)
    ok = contacts.touched & (contacts.touch_pressure <= p_max)
    if not np.any(ok):
        return Holding(False, None)
    n_in = -np.asarray(contacts.normal, dtype=float)
    T = _tangents(n_in)
    wn, wt = _wrench_columns(n_in, T, np.asarray(contacts.point, dtype=float) - np.asarray(centre, dtype=float))
    pt = np.where(ok, contacts.touch_pressure, np.inf) / _KPA
    slope = np.where(ok, contacts.slope, 0.0)
    cuts = np.unique(pt[ok])
    edges = list(cuts) + [p_max / _KPA]
    for lo, hi in zip(edges[:-1], edges[1:]):
        if hi < lo:
            continue
        idx = np.flatnonzero(ok & (pt <= lo + 1e-12))
        out = _solve_piece(idx, wn, wt, slope, pt, mu, mass * g, lo, hi)
        if out is not None:
            P, t, resid = out
            N = np.zeros(nf)
            N[idx] = slope[idx] * (P - pt[idx]) * _KPA
            F = np.zeros((nf, 3))
            F[idx] = np.einsum("ja,jak->jk", t, T[idx])
            return Holding(True, float(P * _KPA), N, F, resid, len(idx))
    return Holding(False, None)


def symmetric_holding_pressure(touch_pressure: float, slope: float, alpha: float, mass: float, mu: float,
                               n: int = 4, g: float = G_EARTH) -> float:
    """Closed form for ``n`` equal fingers at polar angle ``alpha`` (rad) around a sphere, equally spaced in azimuth.

    The normal forces' horizontal parts cancel; each contact lifts at most
    ``N (mu sin(alpha) - cos(alpha))`` (friction along the meridian plus the normal's
    vertical part), so ``P = P_t + m g / (n s (mu sin alpha - cos alpha))`` (Pa), or ``inf``
    when the contacts cannot lift at all.
    """
    lift = mu * math.sin(alpha) - math.cos(alpha)
    return touch_pressure + mass * g / (n * slope * lift) if lift > 0 else math.inf


__all__ = ["G_EARTH", "Holding", "holding_pressure", "symmetric_holding_pressure"]
