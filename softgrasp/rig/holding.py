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


def _solve_piece(active, n_in, T, r, slope, pt, mu, weight, p_lo, p_hi):
    """One cone program over ``[p_lo, p_hi]`` (kPa) with the ``active`` fingers; returns (P, t) or None."""
    idx = np.flatnonzero(active)
    na = len(idx)
    nv = 1 + 2 * na
    # equality rows: [forces; torques] = (0, 0, W, 0, 0, 0)
    A_eq = np.zeros((6, nv))
    b_eq = np.array([0.0, 0.0, weight, 0.0, 0.0, 0.0])
    for j, i in enumerate(idx):
        f_p = slope[i] * _KPA * n_in[i]  # d(force)/dP per kPa
        A_eq[:3, 0] += f_p
        A_eq[3:, 0] += np.cross(r[i], f_p)
        f_0 = slope[i] * pt[i] * _KPA * n_in[i]  # the force's offset, moved to the right-hand side
        b_eq[:3] += f_0
        b_eq[3:] += np.cross(r[i], f_0)
        for a in range(2):
            A_eq[:3, 1 + 2 * j + a] = T[i, a]
            A_eq[3:, 1 + 2 * j + a] = np.cross(r[i], T[i, a])
    rows = [A_eq]
    rhs = [b_eq]
    # P >= p_lo, P <= p_hi (nonnegative cone: b - A x >= 0)
    A_nn = np.zeros((2, nv))
    A_nn[0, 0], A_nn[1, 0] = -1.0, 1.0
    rows.append(A_nn)
    rhs.append(np.array([-p_lo, p_hi]))
    cones = [clarabel.ZeroConeT(6), clarabel.NonnegativeConeT(2)]
    for j, i in enumerate(idx):  # (mu s (P - P_t), t) in the second-order cone
        A_c = np.zeros((3, nv))
        A_c[0, 0] = -mu[i] * slope[i] * _KPA
        A_c[1, 1 + 2 * j] = -1.0
        A_c[2, 2 + 2 * j] = -1.0
        rows.append(A_c)
        rhs.append(np.array([-mu[i] * slope[i] * pt[i] * _KPA, 0.0, 0.0]))
        cones.append(clarabel.SecondOrderConeT(3))
    A = sparse.csc_matrix(np.vstack(rows))
    b = np.concatenate(rhs)
    q = np.zeros(nv)
    q[0] = 1.0
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = settings.tol_gap_rel = 1e-10
    settings.tol_feas = 1e-10
    sol = clarabel.DefaultSolver(sparse.csc_matrix((nv, nv)), q, A, b, cones, settings).solve()
    if sol.status not in (clarabel.SolverStatus.Solved, clarabel.SolverStatus.AlmostSolved):
        return None
    x = np.asarray(sol.x)
    return x[0], x[1:].reshape(na, 2), idx, float(np.max(np.abs(A_eq @ x - b_eq)))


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
    r = np.asarray(contacts.point, dtype=float) - np.asarray(centre, dtype=float)
    pt = np.where(ok, contacts.touch_pressure, np.inf) / _KPA
    slope = np.where(ok, contacts.slope, 0.0)
    cuts = np.unique(pt[ok])
    edges = list(cuts) + [p_max / _KPA]
    for lo, hi in zip(edges[:-1], edges[1:]):
        if hi < lo:
            continue
        active = ok & (pt <= lo + 1e-12)
        out = _solve_piece(active, n_in, T, r, slope, pt, mu, mass * g, lo, hi)
        if out is not None:
            P, t, idx, resid = out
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
