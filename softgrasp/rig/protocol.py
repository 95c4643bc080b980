"""The protocol of Section 4.3, simulated: place the hand, grasp, add water in steps, record the minimum pressure.

One **trial** (softgrasp model of the paper's four steps):

1. the hand is placed at the **optimal** position (the pose whose contacts are Table 2's,
   :meth:`Setup.optimal_pose`) or at a **random** one (a pose drawn from
   :class:`RandomPose`, an explicit distribution, because the reduction depends on it),
   each with a Gaussian **positioning error**; a placement where a straight finger
   already overlaps the object is redrawn (the operator would not place the hand there);
   ``contacts`` places four tangent-tip contacts at plain random angles instead
   (:class:`RandomContacts`, sphere only), offered beside the hand poses;
2. the fingers close (:meth:`softgrasp.rig.hand.Hand.contacts`); each contact draws its
   own friction coefficient from ``N(mu, mu_sd)`` (floored at ``mu_min``, capped at :data:`MU_MAX`);
3. water is added in steps (the masses, ascending); at each mass the operator raises the
   reducing valve's set pressure in steps of ``pressure_step`` until the object holds
   (:func:`softgrasp.grasp.hold.holding_pressure` gives the exact threshold);
4. the recorded minimum ventilation pressure is the mean of the finger sensors' readings
   (:class:`softgrasp.rig.pneumatics.Sensor`: noise, then resolution) of the chambers,
   which settle at the set pressure (the rig chapter checks this on the dynamic model).

A mass that no pressure up to ``p_max`` holds is recorded as ``None`` ("not held"),
never a number. Every trial takes its own seed, ``SeedSequence([seed, position, trial])``,
so the split of trials over workers cannot change a number.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from softgrasp import paper, validate
from softgrasp.grasp.conic import SolverError
from softgrasp.rig import hand as hand_mod
from softgrasp.rig.placement import Pose
from softgrasp.rig.shapes import Sphere
from softgrasp.rig.pneumatics import Sensor

POSITIONS = ("optimal", "random", "contacts")
"""Where a trial places the hand: optimal pose, random pose, or plain random contact angles."""

_CODE = {p: i for i, p in enumerate(POSITIONS)}

MU_MAX = validate.RANGES["mu"].hi
"""Cap of a contact's drawn friction coefficient: the top of the range of ``mu``."""


@dataclass(frozen=True)
class RandomPose:
    """The random position: the object's offset from the optimal pose, drawn uniformly (SI).

    Horizontal offset uniform over a disc of radius ``offset`` (m); height uniform in
    ``[-height, height]`` (m; positive: the object sits higher in the hand); yaw about the
    vertical uniform in ``[-yaw, yaw]`` (rad). Defaults (5 mm, 10 mm, 45 deg) are
    softgrasp's assumption: the paper does not say how its random positions were chosen.
    """

    offset: float = 0.005
    height: float = 0.010
    yaw: float = math.pi / 4

    def __post_init__(self):
        for name in ("offset", "height", "yaw"):
            object.__setattr__(self, name, validate.check("nonnegative", getattr(self, name), name, scalar=True))

    def draw(self, rng: np.random.Generator, base: Pose) -> Pose:
        """A random pose: ``base`` moved by one draw of this distribution.

        Parameters
        ----------
        rng : numpy.random.Generator
            Draws the offset (uniform over the disc), the height and the yaw.
        base : Pose
            The pose the offsets are taken from (the optimal pose).

        Returns
        -------
        Pose
        """
        r = self.offset * math.sqrt(rng.uniform())
        phi = rng.uniform(0.0, 2.0 * math.pi)
        return base.moved(r * math.cos(phi), r * math.sin(phi), rng.uniform(-self.height, self.height),
                          rng.uniform(-self.yaw, self.yaw))

    def scaled(self, factor: float) -> "RandomPose":
        """The same distribution with every range times ``factor``.

        Parameters
        ----------
        factor : float
            Scale of ``offset``, ``height`` and ``yaw``, ``>= 0`` (0: no random offset at all).

        Returns
        -------
        RandomPose

        Raises
        ------
        ParameterError
            A negative or non-finite ``factor``.
        """
        f = validate.check("nonnegative", factor, "factor", scalar=True)
        return RandomPose(self.offset * f, self.height * f, self.yaw * f)


@dataclass(frozen=True)
class RandomContacts:
    """Plain random contact angles on a sphere: ``alpha`` uniform in ``[alpha_lo, alpha_hi]`` (rad), ``beta`` the
    Table 2 azimuths plus a uniform jitter in ``[-beta_jitter, beta_jitter]`` (rad); each a tangent tip contact."""

    alpha_lo: float = math.pi / 2
    alpha_hi: float = math.radians(110.0)
    beta_jitter: float = math.radians(20.0)

    def draw(self, rng, n: int):
        """``n`` random contacts: polar angles and azimuth offsets (rad).

        Parameters
        ----------
        rng : numpy.random.Generator
            Draws ``alpha`` (uniform in ``[alpha_lo, alpha_hi]``), then the jitter.
        n : int
            Contacts (fingers).

        Returns
        -------
        tuple of numpy.ndarray
            ``(alpha, dbeta)``, each of shape ``(n,)`` (rad); ``dbeta`` is added to Table 2's azimuths.
        """
        return rng.uniform(self.alpha_lo, self.alpha_hi, n), rng.uniform(-self.beta_jitter, self.beta_jitter, n)


@dataclass(frozen=True)
class Protocol:
    """Parameters of the protocol (SI): friction, positioning error, sensors, set-point steps."""

    mu: float = paper.MU
    mu_sd: float = 0.05
    mu_min: float = validate.RANGES["mu"].lo
    position_error: float = 0.5e-3     # sd of the hand's placement along x, y and z (m)
    yaw_error: float = math.radians(1.0)  # sd of its yaw (rad)
    pressure_step: float = 0.5e3       # set-point step of the reducing valve (Pa); 0: continuous
    sensor: Sensor = field(default_factory=Sensor)
    random_pose: RandomPose = field(default_factory=RandomPose)
    random_contacts: RandomContacts = field(default_factory=RandomContacts)
    max_redraws: int = 100

    def __post_init__(self):
        validate.check("mu", self.mu, scalar=True)
        validate.check("mu", self.mu_min, "mu_min", scalar=True)
        for name in ("mu_sd", "position_error", "yaw_error", "pressure_step"):
            validate.check("nonnegative", getattr(self, name), name, scalar=True)
        validate.integer("max_redraws", self.max_redraws, 1, 100_000)

    def with_(self, **changes) -> "Protocol":
        """The same protocol with some fields changed (checked again).

        Parameters
        ----------
        **changes
            Fields of :class:`Protocol` and their new values (SI).

        Returns
        -------
        Protocol

        Raises
        ------
        ParameterError
            A changed value outside its range.
        """
        return replace(self, **changes)


@dataclass(frozen=True)
class Setup:
    """A hand, an object, its optimal pose and the protocol: everything one trial needs (picklable)."""

    hand: hand_mod.Hand
    obj: object
    optimal: Pose
    protocol: Protocol = field(default_factory=Protocol)
    table2: tuple | None = None        # (alpha, betas) (rad) for plain random contacts on the sphere

    @property
    def p_max(self) -> float:
        """Largest set pressure (Pa, gauge): the finger model's valid range."""
        return float(self.hand.finger.max_pressure)

    def with_(self, **changes) -> "Setup":
        """The same setup with some fields changed.

        Parameters
        ----------
        **changes
            Fields of :class:`Setup` (``hand``, ``obj``, ``optimal``, ``protocol``, ``table2``) and their new values.

        Returns
        -------
        Setup
        """
        return replace(self, **changes)


def trial_rng(seed: int, position: str, trial: int) -> np.random.Generator:
    """The generator of one trial: ``SeedSequence([seed, position code, trial])``.

    Parameters
    ----------
    seed : int
        The study's seed, ``>= 0``.
    position : str
        One of :data:`POSITIONS`; its index there is the position code.
    trial : int
        The trial's number, ``>= 0``.

    Returns
    -------
    numpy.random.Generator

    Raises
    ------
    ParameterError
        An unknown ``position``, or a ``seed`` or ``trial`` that is not a whole number ``>= 0``.
    """
    validate.choice("position", position, POSITIONS)
    seed, trial = validate.check("seed", seed), validate.integer("trial", trial, 0)
    return np.random.default_rng(np.random.SeedSequence([seed, _CODE[position], trial]))


def place(setup: Setup, position: str, rng: np.random.Generator):
    """A placement ``(pose, contacts)`` for ``position`` (redrawn while a straight finger overlaps the object).

    Parameters
    ----------
    setup : Setup
        Hand, object, optimal pose and protocol.
    position : str
        ``optimal`` (the optimal pose plus the positioning error), ``random`` (a draw of the
        protocol's :class:`RandomPose`, plus the error) or ``contacts`` (the optimal pose with
        :func:`tangent_contacts` at the protocol's :class:`RandomContacts`; not redrawn).
    rng : numpy.random.Generator
        The trial's generator.

    Returns
    -------
    tuple
        ``(pose, contacts)``: a :class:`~softgrasp.rig.placement.Pose` and its
        :class:`~softgrasp.rig.hand.Contacts`.

    Raises
    ------
    ValueError
        Every one of the protocol's ``max_redraws`` placements overlapped the object; or
        ``contacts`` for a setup that is not a sphere with Table 2's angles.
    """
    pr, h = setup.protocol, setup.hand
    if position == "contacts":
        return setup.optimal, tangent_contacts(setup, *pr.random_contacts.draw(rng, h.n_fingers))
    for _ in range(pr.max_redraws):
        base = pr.random_pose.draw(rng, setup.optimal) if position == "random" else setup.optimal
        e = pr.position_error
        pose = base.moved(*rng.normal(0.0, e, 3), rng.normal(0.0, pr.yaw_error)) if e or pr.yaw_error else base
        c = h.contacts(setup.obj, pose)
        if not c.collides:
            return pose, c
    raise ValueError(f"random_pose must allow a placement without overlap; {pr.max_redraws} draws all overlapped")


def tangent_contacts(setup: Setup, alpha, dbeta) -> hand_mod.Contacts:
    """Tangent tip contacts on the sphere at polar angles ``alpha`` and the Table 2 azimuths plus ``dbeta`` (rad).

    The touch pressure and the force slope are those of the finger model's sphere contact
    (:meth:`~softgrasp.finger.model.FingerModel.touch_pressure`, ``max_contact_force``), the lever
    ``L sinc theta_c``; a contact whose touch pressure is not below ``max_pressure`` is not touched.

    Parameters
    ----------
    setup : Setup
        A setup whose object is a :class:`~softgrasp.rig.shapes.Sphere` and whose ``table2`` is set.
    alpha : array_like
        Polar angle of each contact (rad, Eq. (16)), shape ``(n_fingers,)``.
    dbeta : array_like
        Offset of each contact's azimuth from Table 2's (rad).

    Returns
    -------
    Contacts

    Raises
    ------
    ValueError
        The object is not a sphere, or ``setup.table2`` is ``None``.
    ParameterError
        An ``alpha`` without a tip contact on this sphere (:func:`softgrasp.finger.contact.wrap_angle`).
    """
    if setup.table2 is None or not isinstance(setup.obj, Sphere):
        raise ValueError("position must be optimal or random for a non-spherical object (contacts: sphere only)")
    f, R, m0 = setup.hand.finger, setup.obj.radius, setup.hand.mount_angle
    beta = np.asarray(setup.table2[1]) + dbeta
    u = np.stack([np.sin(alpha) * np.cos(beta), np.sin(alpha) * np.sin(beta), np.cos(alpha)], -1)
    centre = np.array([setup.optimal.x, setup.optimal.y, setup.optimal.z])
    theta = f.wrap_angle(R, alpha, m0)
    pt = f.touch_pressure(R, alpha, m0)
    slope = f.max_contact_force(R, alpha, m0) / np.maximum(f.max_pressure - pt, 1e-9)
    lever = float(f.length) * np.sinc(theta / math.pi)
    ok = pt < f.max_pressure
    return hand_mod.Contacts(ok, theta, centre + R * u, u, lever, np.where(ok, pt, np.inf), np.where(ok, slope, 0.0))


def run_trial(setup: Setup, position: str, masses, seed: int, trial: int) -> dict:
    """One trial (module docstring): recorded minimum pressures (Pa, gauge; ``None``: not held) per mass (kg).

    Parameters
    ----------
    setup : Setup
        Hand, object, optimal pose and protocol.
    position : str
        One of :data:`POSITIONS`.
    masses : array_like
        Object masses (kg), one list; taken in ascending order.
    seed : int
        The study's seed, ``>= 0``.
    trial : int
        The trial's number, ``>= 0``; with ``seed`` and ``position`` it seeds the trial (:func:`trial_rng`).

    Returns
    -------
    dict
        ``position``, ``trial``, ``masses`` (kg, sorted), ``pose`` (``[x, y, z]`` in m, yaw in
        rad), ``fingers_touching``, ``mu`` (per finger), ``recorded`` (the sensors' mean at the
        set pressure reached, Pa) and ``exact`` (the holding pressure, Pa), ``None`` where not held,
        and ``solver_failed`` (per mass: the cone program stopped without an answer after its retries,
        :data:`softgrasp.grasp.conic.RETRIES`; then ``recorded`` is ``None`` too, and the trial counts
        neither as held nor as not held).

    Raises
    ------
    ParameterError
        An unknown ``position``; a bad ``seed`` or ``trial``; a mass outside its range, or
        ``masses`` not one list.
    ValueError
        No placement without overlap (see :func:`place`).
    """
    rng = trial_rng(seed, position, trial)
    masses = np.atleast_1d(validate.check("mass", masses, "masses"))
    if masses.ndim != 1:
        raise validate.ParameterError("masses", "a list of masses", masses, shown=f"an array of shape {masses.shape}")
    pr = setup.protocol
    pose, c = place(setup, position, rng)
    nf = setup.hand.n_fingers
    # floored at mu_min, capped at the top of the one range (mu = 10 with a spread stays in range)
    mu = np.clip(rng.normal(pr.mu, pr.mu_sd, nf) if pr.mu_sd else np.full(nf, pr.mu), pr.mu_min, MU_MAX)
    centre = [pose.x, pose.y, pose.z]
    recorded, exact = [], []
    failed = []
    for m in np.sort(np.asarray(masses, dtype=float)):
        try:
            h = c.holding_pressure(centre, m, mu, setup.p_max)
        except SolverError:  # neither held nor not held: counted apart, never as a failure to hold
            h = None
        failed.append(h is None)
        if h is None or not h.held:
            recorded.append(None)
            exact.append(None)
            continue
        step = pr.pressure_step
        p_set = min(math.ceil(h.pressure / step - 1e-9) * step, setup.p_max) if step else h.pressure
        recorded.append(float(np.mean(pr.sensor.read(np.full(nf, p_set), rng))))
        exact.append(h.pressure)
    return {"position": position, "trial": int(trial), "masses": np.sort(np.asarray(masses, dtype=float)).tolist(),
            "pose": [pose.x, pose.y, pose.z, pose.yaw],
            "fingers_touching": int(np.sum(c.touched)), "mu": mu.tolist(), "recorded": recorded, "exact": exact,
            "solver_failed": failed}


__all__ = ["POSITIONS", "MU_MAX", "RandomPose", "RandomContacts", "Protocol", "Setup", "trial_rng", "place",
           "tangent_contacts", "run_trial"]
