"""The grasp explorer's model, with no widget: one grasp of a sphere in, the numbers a reader wants out.

:func:`evaluate` takes one grasp (the contacts of Eq. 16, the object, the friction; SI units) and
returns eta (Eq. 15), Ferrari-Canny epsilon, the minimum grasp force (Eqs. 12-14), the
ventilation pressure each finger needs to press with its share of it, and whether the grasp
holds; :func:`optimise` moves a grasp to the GA's eta optimum. The live page
(:mod:`softgrasp.explore.widgets`) and the static one (:mod:`softgrasp.explore.static`) show them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from softgrasp import paper, validate
from softgrasp.finger.geometry import SIZED
from softgrasp.finger.model import FingerModel, finger_model
from softgrasp.grasp import force, ga, inputs, matrix, quality
from softgrasp.rig.experiments import SHAPES
from softgrasp.studies import report

LAYOUTS = ("symmetric", "free")
EPSILON_NORMS = ("l1", "l1+linf")
LINF_FACETS = 4


@dataclass(frozen=True)
class Settings:
    """One grasp to evaluate, SI units: angles in rad, radius in m, mass in kg.

    ``layout='symmetric'``: every contact at polar angle ``tilt`` (Eq. 16's alpha), the
    azimuths ``spread`` apart and centred on the x axis (:func:`symmetric_layout`).
    ``layout='free'``: ``alpha`` and ``beta`` give each contact.
    """

    fingers: int = 4
    layout: str = "symmetric"
    tilt: float = math.radians(91.65)
    spread: float = math.radians(90.0)
    alpha: tuple = ()
    beta: tuple = ()
    shape: str = "sphere"
    radius: float = paper.RADIUS
    mass: float = 0.3  # kg: the paper's Table 2 grasp of a 300 g sphere, which the sized finger holds
    mu: float = paper.MU
    variant: str = "corrected"
    epsilon: str = "l1"

    def angles(self) -> tuple[np.ndarray, np.ndarray]:
        """The contacts' ``(alpha, beta)`` (rad), checked."""
        n = validate.check("fingers", self.fingers)
        validate.choice("layout", self.layout, LAYOUTS)
        if self.layout == "symmetric":
            return symmetric_layout(n, self.tilt, self.spread)
        a, b = np.asarray(self.alpha, dtype=float), np.asarray(self.beta, dtype=float)
        if a.shape != (n,) or b.shape != (n,):
            raise ValueError(f"alpha and beta must give {n} angles each (one per finger), "
                             f"got {a.size} and {b.size}")
        return inputs.check_angles(a, b)


def symmetric_layout(fingers: int, tilt, spread) -> tuple[np.ndarray, np.ndarray]:
    """``n`` contacts at polar angle ``tilt`` and azimuths ``(i - (n-1)/2) spread``.

    ``spread = 2 pi / n`` is the evenly spaced grasp (Table 2's pattern for four fingers); a
    smaller spread gathers the fingers on the +x side.

    Parameters
    ----------
    fingers : int
        Contacts ``n``, 2 to 8.
    tilt : float
        Polar angle of every contact, Eq. (16)'s alpha (rad), in ``[0, pi]``.
    spread : float
        Azimuth between neighbours (rad), in ``[0, 2 pi / (n - 1)]`` so that no two fingers pass
        each other.

    Returns
    -------
    alpha, beta : numpy.ndarray
        Angles (rad), shape ``(n,)``.

    Raises
    ------
    ParameterError
        A value out of range.
    """
    n = validate.check("fingers", fingers)
    tilt = validate.check("alpha", tilt, "tilt", scalar=True)
    spread = validate.check("", spread, "spread", scalar=True, rng=validate.Range(0.0, 2 * math.pi / (n - 1), "rad"))
    beta = (np.arange(n) - 0.5 * (n - 1)) * spread
    return np.full(n, tilt), beta


@dataclass
class Outcome:
    """What :func:`evaluate` found (SI units); ``message`` is non-empty when the input was invalid."""

    alpha: np.ndarray = field(default_factory=lambda: np.zeros(0))
    beta: np.ndarray = field(default_factory=lambda: np.zeros(0))
    eta: float = float("nan")  # m^3, Eq. (15)
    epsilon_l1: float = float("nan")
    epsilon_linf: float = float("nan")
    feasible: bool = False
    min_force: float = float("inf")  # N, largest normal force of the best force distribution
    normal_forces: np.ndarray = field(default_factory=lambda: np.zeros(0))  # N per contact
    pressures: np.ndarray = field(default_factory=lambda: np.zeros(0))  # Pa per finger, nan if unreachable
    reasons: tuple = ()  # why each nan pressure is unreachable
    holds: bool = False
    message: str = ""

    @property
    def pressure(self) -> float:
        """The largest finger pressure (Pa): the supply pressure the grasp needs; nan if any is unreachable."""
        p = self.pressures
        return float(np.max(p)) if p.size and np.all(np.isfinite(p)) else float("nan")


_MODEL = None


def default_finger() -> FingerModel:
    """The step-channel finger of the sized geometry (:data:`softgrasp.finger.geometry.SIZED`: sized to hold
    the paper's 600 g with the analytical finger, not measured), built once: the explorer opens on Table 2's
    grasp of 300 g, which softgrasp's default finger is too weak to hold."""
    global _MODEL
    if _MODEL is None:
        _MODEL = finger_model(**SIZED)
    return _MODEL


def finger_pressures(forces, radius, alpha, model=None) -> tuple[np.ndarray, tuple]:
    """The pressure at which each finger presses on the sphere with its force; nan where it cannot.

    A zero force needs the touch pressure (the finger just reaches the sphere). The finger hangs
    straight down from the palm (:meth:`softgrasp.finger.model.FingerModel.pressure_for_force`).

    Parameters
    ----------
    forces : array_like
        Normal force of each finger (N).
    radius : float
        Sphere radius (m).
    alpha : array_like
        Each contact's polar angle of Eq. (16) (rad).
    model : FingerModel, optional
        The finger (default :func:`default_finger`).

    Returns
    -------
    pressures : numpy.ndarray
        Pa per finger; nan where unreachable (a contact above the equator, or a force beyond the
        finger's valid pressure range).
    reasons : tuple of str
        Per finger, the one-line reason for a nan (``""`` where reachable).
    """
    model = model or default_finger()
    forces, alpha = np.atleast_1d(validate.nonnegative("forces", forces)), np.atleast_1d(validate.check("alpha", alpha))
    validate.same_length("forces", forces, "alpha", alpha)
    radius = validate.check("radius", radius, scalar=True)
    out, why = [], []
    for F, a in zip(forces, alpha):
        try:
            P = model.touch_pressure(radius, a) if F <= 0 else model.pressure_for_force(F, radius, a)
            out.append(float(P))
            why.append("")
        except ValueError as exc:
            out.append(float("nan"))
            why.append(str(exc))
    return np.array(out), tuple(why)


def evaluate(settings: Settings, model=None) -> Outcome:
    """Every output of the explorer for one grasp of a sphere.

    The outputs: ``eta`` (Eq. 15, the chosen ``G`` variant: ``corrected`` or Eq. (8) as
    ``printed``); Ferrari-Canny ``epsilon`` (L1, and L-infinity on request with
    :data:`LINF_FACETS` cone facets to stay fast); the minimum grasp force
    (:func:`softgrasp.grasp.force.min_grasp_force`: the smallest largest normal force that holds
    the weight, Eq. 12, inside the exact Coulomb cones of Eq. 14); the ventilation pressure each
    finger needs to press with its share of that force (:func:`finger_pressures`); and whether
    the grasp holds: the force problem is feasible *and* every finger reaches its force. The
    contact forces and torques always use the corrected cross-product matrix (the physics needs
    the true torque); only ``eta`` follows the chosen variant.

    Parameters
    ----------
    settings : Settings
        The grasp (SI units).
    model : FingerModel, optional
        The finger (default :func:`default_finger`).

    Returns
    -------
    Outcome
        The outputs (SI units); an invalid input (or a failed solver) gives an ``Outcome`` whose
        ``message`` is its one-line refusal, never an exception.
    """
    try:
        validate.choice("shape", settings.shape, SHAPES)
        if settings.shape != "sphere":
            raise ValueError(f"shape must be 'sphere' for the grasp model of Section 2.3.3 (the cylinder and "
                             f"cuboid of Fig. 16 have no grasp matrix here), got '{settings.shape}'")
        validate.choice("epsilon", settings.epsilon, EPSILON_NORMS)
        alpha, beta = settings.angles()
        R = validate.check("radius", settings.radius, scalar=True)
        out = Outcome(alpha=alpha, beta=beta)
        out.eta = float(matrix.eta(alpha, beta, R, settings.variant))  # Eq. (15)
        out.epsilon_l1 = quality.epsilon(alpha, beta, R, settings.mu, norm="l1")
        if settings.epsilon == "l1+linf":
            out.epsilon_linf = quality.epsilon(alpha, beta, R, settings.mu, facets=LINF_FACETS, norm="linf")
        res = force.min_grasp_force(alpha, beta, R, settings.mass, settings.mu)  # Eqs. (12)-(14)
    except (ValueError, force.SolverError) as exc:
        return Outcome(message=str(exc))
    out.feasible, out.min_force = res.feasible, res.max_normal_force
    if res.feasible:
        out.normal_forces = res.forces[:, 2]
        out.pressures, out.reasons = finger_pressures(out.normal_forces, R, alpha, model)
        out.holds = bool(np.all(np.isfinite(out.pressures)))
    return out


def optimise(settings: Settings, seed: int = 1, on_generation=None, **overrides) -> Settings:
    """The settings moved to the GA's eta optimum (free layout, every contact below the equator).

    Runs :func:`softgrasp.grasp.ga.optimize` (objective ``eta``, the ``best`` configuration,
    ``alpha`` in ``[pi/2, pi]``, ``beta`` in ``[0, 2 pi]``); for four contacts the optimum is the
    equatorial square, ``eta = 32 A^3`` (:func:`softgrasp.grasp.matrix.eta_optimum`).

    Parameters
    ----------
    settings : Settings
        The grasp to start from (its fingers, radius and variant).
    seed : int
        The GA's seed.
    on_generation : callable, optional
        ``on_generation(done, total)``, called after each batch of evaluations (the GA's
        generations, then the local polish as one last step).
    **overrides
        Fields of the ``best`` :class:`~softgrasp.grasp.ga.GAConfig` to replace.

    Returns
    -------
    Settings
        Free layout, the optimum's angles (rad; ``beta`` in ``(-pi, pi]``).

    Raises
    ------
    ParameterError
        ``fingers`` or ``radius`` out of range.
    """
    n = validate.check("fingers", settings.fingers)
    R = validate.check("radius", settings.radius, scalar=True)
    cfg = replace(ga.CONFIGS["best"], **overrides)
    total = cfg.generations + 2  # the initial population, each generation, the polish
    calls = 0

    def counting_map(fn, parts):
        nonlocal calls
        calls += 1
        if on_generation is not None and calls <= total:
            on_generation(min(calls, total - 1), total)
        return map(fn, parts)

    res = ga.optimize(R, n, alpha_range=(math.pi / 2, math.pi), beta_range=(0.0, 2 * math.pi),
                      objective="eta", config=cfg, seed=seed, variant=settings.variant, map=counting_map)
    if on_generation is not None:
        on_generation(total, total)
    beta = np.mod(res.beta + math.pi, 2 * math.pi) - math.pi  # shown in (-180, 180] degrees
    return replace(settings, layout="free", alpha=tuple(res.alpha), beta=tuple(beta))


def summary_html(outcome: Outcome) -> str:
    """The outputs as a small HTML table in the paper's units (N, kPa), each value in an element with an id.

    Parameters
    ----------
    outcome : Outcome
        What :func:`evaluate` found.

    Returns
    -------
    str
        HTML: the table and a note on what does not hold, or the refusal's message.
    """
    if outcome.message:
        return f'<div class="sg-explore-error" id="sg-message">{_esc(outcome.message)}</div>'
    kpa = ", ".join("unreachable" if not np.isfinite(p) else f"{p / 1e3:.1f}" for p in outcome.pressures)
    rows = [
        ("eta", "eta (m^3, Eq. 15)", f"{outcome.eta:.6g}"),
        ("epsilon", "epsilon L1", f"{outcome.epsilon_l1:.4f}"),
        ("epsilon-linf", "epsilon L-inf (4 facets)",
         "-" if math.isnan(outcome.epsilon_linf) else f"{outcome.epsilon_linf:.4f}"),
        ("force", "minimum grasp force (N)", f"{outcome.min_force:.4f}" if outcome.feasible else "infeasible"),
        ("pressures", "pressure per finger (kPa)", kpa or "-"),
        ("pressure", "required pressure (kPa)",
         f"{outcome.pressure / 1e3:.1f}" if np.isfinite(outcome.pressure) else "unreachable"),
        ("holds", "holds", "yes" if outcome.holds else "no"),
    ]
    body = "".join(f'<tr><th>{label}</th><td id="sg-{key}">{value}</td></tr>' for key, label, value in rows)
    notes = [r for r in outcome.reasons if r]
    note = f'<div class="sg-explore-note" id="sg-reason">{_esc(notes[0])}</div>' if notes else ""
    if not outcome.feasible:
        note = ('<div class="sg-explore-note" id="sg-reason">no force distribution inside the friction '
                'cones holds the weight (not force-closure at this friction)</div>')
    return f'<table class="sg-explore">{body}</table>{note}'


def summary_text(outcome: Outcome) -> str:
    """The outputs of :func:`summary_html` as printed lines, in the paper's units (N, kPa).

    Parameters
    ----------
    outcome : Outcome
        What :func:`evaluate` found.

    Returns
    -------
    str
        eta, epsilon L1, the minimum grasp force and whether it holds, then the pressure per
        finger, in lines of at most :data:`softgrasp.studies.report.LINE_WIDTH` characters; or
        the refusal's message.
    """
    if outcome.message:
        return report.wrap(outcome.message)
    kpa = ", ".join("unreachable" if not np.isfinite(p) else f"{p / 1e3:.1f}" for p in outcome.pressures)
    force_text = f"{outcome.min_force:.4f} N" if outcome.feasible else "infeasible"
    return report.paragraphs([f"eta = {outcome.eta:.6g} m^3, epsilon (L1) = {outcome.epsilon_l1:.4f}, "
                              f"minimum grasp force = {force_text}, holds: {outcome.holds}",
                              f"pressure per finger (kPa): {kpa or '-'}"])


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


__all__ = ["LAYOUTS", "Settings", "Outcome", "symmetric_layout", "default_finger", "finger_pressures",
           "evaluate", "optimise", "summary_html", "summary_text"]
