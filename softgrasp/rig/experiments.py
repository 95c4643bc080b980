"""The simulated experiments of Section 4.3 (Figs. 15b and 16c) and the studies beyond the paper.

- :func:`sphere_setup` / :func:`shape_setup`: the hand built for Table 2's contacts on the
  54 mm sphere, and the same hand at its optimal pose on a sphere, cylinder or cuboid;
- :func:`run` runs trials (seeded per trial) at one or more positions, on any executor
  (:mod:`softgrasp.parallel`), and :func:`table` reduces them to the Fig. 15b table:
  per mass the mean and standard deviation of the recorded minimum pressure over the
  trials that held, the fraction held, and the mean reduction
  ``100 (random - optimal) / random`` averaged over the masses where both positions held
  (softgrasp's reading of "13.05 % lower": the paper does not say how it averaged);
- :func:`height_scan`: the holding pressure of the centred hand over the object's height
  in the hand, with eta of the contacts (is the eta-optimal pose the pressure-optimal one?).

Means over held trials only are conditioned on holding: the held fractions belong beside them.
"""

from __future__ import annotations

import math

import numpy as np

from softgrasp import paper, parallel, validate
from softgrasp.fem.compare import CALIBRATION_FACTOR
from softgrasp.finger.geometry import SIZED
from softgrasp.finger.model import finger_model
from softgrasp.grasp import matrix
from softgrasp.rig.hand import Hand
from softgrasp.rig.shapes import Sphere, same_volume_shapes
from softgrasp.rig.protocol import POSITIONS, Protocol, Setup, run_trial

SHAPES = ("sphere", "cylinder", "cuboid")
"""Objects of Fig. 16."""

MOUNT_ANGLE = math.radians(5.0)
"""Outward tilt of the fingers on the palm (rad): softgrasp's assumption (the paper gives none).

With no tilt the straight fingers clear the 54 mm sphere by only 1.4 mm and any hand
offset larger than that collides; 5 deg opens the hand by about 9 mm at the tips."""


FINGERS = ("default", "sized", "calibrated")
"""Finger choices of the experiments: softgrasp's default finger, the sized one (:data:`softgrasp.finger.geometry.SIZED`),
or the default finger calibrated to the finite-element finger (:func:`softgrasp.fem.compare.calibrate`)."""


def make_finger(name: str = "default", material="paper", stiffness_factor: float | None = None):
    """A :class:`softgrasp.finger.model.FingerModel` by name (:data:`FINGERS`).

    Parameters
    ----------
    name : str
        ``default``, ``sized`` or ``calibrated``: the default geometry with the silicone's
        stiffness times ``stiffness_factor``, the one-factor fit of the analytical finger to the
        finite-element finger that the channel chapter computes (:func:`softgrasp.fem.compare.calibrate`).
    material : MaterialLaw or str
        The silicone.
    stiffness_factor : float, optional
        The calibrated finger's factor (> 0; default :data:`softgrasp.fem.compare.CALIBRATION_FACTOR`,
        the channel chapter's fit to the side-walls section); refused for the other fingers.

    Returns
    -------
    FingerModel
    """
    validate.choice("finger", name, FINGERS)
    if name == "calibrated":
        factor = CALIBRATION_FACTOR if stiffness_factor is None else stiffness_factor
        return finger_model(material, "step", factor)
    if stiffness_factor is not None:
        raise validate.ParameterError("stiffness_factor", "given for the calibrated finger only", stiffness_factor,
                                      note=f"not for {name!r}")
    return finger_model(material, **(SIZED if name == "sized" else {}))


def table2_angles():
    """Table 2's contacts ``(alpha, beta)`` (rad)."""
    a, b = paper.table2()
    return np.radians(a), np.radians(b)


def sphere_setup(finger, protocol: Protocol | None = None, radius: float = paper.RADIUS,
                 mount_angle: float = MOUNT_ANGLE, angles=None) -> Setup:
    """The hand whose fingers touch the sphere at Table 2's contacts, at that (optimal) pose.

    The palm's mounts sit at Table 2's azimuths, tilted out by ``mount_angle`` (rad), at
    the radius where a finger's tip is tangent to the sphere at Table 2's alpha
    (:meth:`Hand.for_sphere`).

    Parameters
    ----------
    finger : FingerModel
        The fingers' model (:func:`make_finger`).
    protocol : Protocol, optional
        The protocol of the trials (default :class:`~softgrasp.rig.protocol.Protocol`).
    radius, mount_angle : float
        Sphere radius (m) and the fingers' outward tilt (rad), in ``validate.RANGES``.
    angles : tuple, optional
        Another optimum ``(alpha, betas)`` (rad; one polar angle for all fingers, e.g. the
        optimiser's, and one azimuth per finger) in place of Table 2's (``None``).

    Returns
    -------
    Setup
        With the sphere, its optimal pose and the contact angles (``table2``).

    Raises
    ------
    ParameterError
        ``radius`` or ``mount_angle`` out of range, or an alpha without a tip contact on this sphere.
    """
    radius = validate.check("radius", radius, scalar=True)
    mount_angle = validate.check("mount_angle", mount_angle, scalar=True)
    a, b = table2_angles() if angles is None else (np.full(len(angles[1]), float(angles[0])),
                                                     np.asarray(angles[1], dtype=float))
    h = Hand.for_sphere(finger, radius, float(a[0]), b, mount_angle)
    return Setup(h, Sphere(radius), h.sphere_pose(radius, float(a[0])), protocol or Protocol(), (a, b))


def shape_setup(shape: str, finger, protocol: Protocol | None = None, radius: float = paper.RADIUS,
                mount_angle: float = MOUNT_ANGLE) -> Setup:
    """The Table 2 hand on ``shape`` (sphere, cylinder, cuboid) of the sphere's volume, at its optimal pose.

    Sphere: Table 2's contacts. Cylinder and cuboid (upright, proportions of
    :func:`softgrasp.rig.shapes.same_volume_shapes`): centred, contacts at mid-height (the
    analogue of Table 2's near-equator contacts), the cuboid turned so that its faces
    face the fingers.

    Parameters
    ----------
    shape : str
        One of :data:`SHAPES`.
    finger : FingerModel
        The fingers' model (:func:`make_finger`).
    protocol : Protocol, optional
        The protocol of the trials (default :class:`~softgrasp.rig.protocol.Protocol`).
    radius, mount_angle : float
        The sphere's radius (m), whose hand and volume every shape takes, and the fingers' tilt (rad).

    Returns
    -------
    Setup
        ``table2`` is set for the sphere only (plain random contacts are for the sphere).

    Raises
    ------
    ParameterError
        An unknown ``shape``, or an input :func:`sphere_setup` refuses.
    ValueError
        No depth of the object gives a mid-height contact (:meth:`~softgrasp.rig.hand.Hand.centred_pose`).
    """
    validate.choice("shape", shape, SHAPES)
    base = sphere_setup(finger, protocol, radius, mount_angle)
    if shape == "sphere":
        return base
    obj = same_volume_shapes(base.obj.volume)[shape]
    az = np.asarray(base.hand.mount_azimuths)
    yaw = float(np.angle(np.mean(np.exp(4j * az))) / 4.0) if shape == "cuboid" else 0.0
    return Setup(base.hand, obj, base.hand.centred_pose(obj, 0.0, yaw), base.protocol, None)


def _chunk(setup, position, masses, seed, trials):
    return [run_trial(setup, position, masses, seed, t) for t in trials]


def check_run(masses, trials: int, seed: int, chunk: int = 25):
    """The inputs of :func:`run`, checked: ``(masses (kg, array), trials, seed, chunk)``.

    Parameters
    ----------
    masses : array_like
        Object masses (kg), in ``validate.RANGES["mass"]``, strictly increasing (water is added in steps).
    trials : int
        Trials per position, in ``validate.RANGES["trials"]``.
    seed : int
        ``>= 0``.
    chunk : int
        Trials per job, ``>= 1``.

    Returns
    -------
    tuple
    """
    masses = np.atleast_1d(validate.check("mass", masses, "masses"))
    if masses.ndim != 1 or np.any(np.diff(masses) <= 0):
        raise validate.ParameterError("masses", "a list of masses, strictly increasing (water is added in steps)",
                                      masses, si=masses, rule_of=lambda u: "strictly increasing")
    return (masses, validate.check("trials", trials), validate.check("seed", seed),
            validate.integer("chunk", chunk, 1))


def run(setup: Setup, masses, trials: int, seed: int, positions=("optimal", "random"), pool=None,
        progress: bool = False, chunk: int = 25) -> dict:
    """Trials ``0..trials-1`` at each position, on ``pool`` (an executor; default: this process).

    Parameters
    ----------
    setup : Setup
        The hand, the object and the protocol (:func:`sphere_setup`, :func:`shape_setup`).
    masses : array_like
        Object masses (kg), strictly increasing.
    trials : int
        Trials per position.
    seed : int
        Seed of the trials (each trial has its own stream).
    positions : tuple of str
        Of :data:`softgrasp.rig.protocol.POSITIONS`.
    pool : concurrent.futures.Executor, optional
        Where to run (:func:`softgrasp.parallel.executor`; default: this process).
    progress : bool
        Show progress.
    chunk : int
        Trials per job.

    Returns
    -------
    dict
        ``{position: [trial dict, ...]}`` (see :func:`softgrasp.rig.protocol.run_trial`).
    """
    masses, trials, seed, chunk = check_run(masses, trials, seed, chunk)
    if isinstance(positions, str) or not isinstance(positions, (tuple, list)) or not positions:
        raise validate.ParameterError("positions", f"a list of {', '.join(POSITIONS)}", positions)
    for p in positions:
        validate.choice("positions", p, POSITIONS)
    jobs, owner = [], []
    for p in positions:
        for s in range(0, trials, chunk):
            jobs.append((setup, p, masses, seed, list(range(s, min(s + chunk, trials)))))
            owner.append(p)
    out = parallel.map_ordered(pool or parallel.InlineExecutor(), _chunk, jobs, progress, desc="trials", unit="trial",
                               weights=[len(j[-1]) for j in jobs])
    res = {p: [] for p in positions}
    for p, part in zip(owner, out):
        res[p].extend(part)
    return res


def summary(trials: list) -> list[dict]:
    """Per mass: ``mass_g``, ``mean_kpa``, ``sd_kpa`` (over held trials; ``None`` if none held), ``held_fraction``.

    Parameters
    ----------
    trials : list of dict
        At least one trial of one position (:func:`softgrasp.rig.protocol.run_trial`), same masses.

    Returns
    -------
    list of dict
        Per mass: mass (g), mean and sample sd (``ddof=1``; 0 for one held trial) of the recorded pressure
        (kPa), ``held_fraction`` of the other trials than the ``solver_failures`` (no solver answer).
    """
    masses = trials[0]["masses"]
    rows = []
    for j, m in enumerate(masses):
        v = np.array([t["recorded"][j] for t in trials if t["recorded"][j] is not None], dtype=float)
        failed = sum(bool((t.get("solver_failed") or [False] * len(masses))[j]) for t in trials)
        decided = len(trials) - failed
        rows.append({"mass_g": m * 1e3, "mean_kpa": float(v.mean() / 1e3) if len(v) else None,
                     "sd_kpa": float(v.std(ddof=1) / 1e3) if len(v) > 1 else (0.0 if len(v) else None),
                     "held_fraction": len(v) / decided if decided else None, "solver_failures": failed})
    return rows


def table(results: dict) -> dict:
    """The Fig. 15b table from :func:`run`'s optimal and random trials, with ``mean_reduction_pct``.

    Parameters
    ----------
    results : dict
        :func:`run`'s result with the positions ``optimal`` and ``random``.

    Returns
    -------
    dict
        ``rows`` (per mass: ``mass_g``, ``{optimal,random}_{mean,sd}_kpa``, ``held_fraction_{optimal,random}``),
        ``mean_reduction_pct`` (the mean of ``100 (random - optimal) / random`` over the masses where
        both positions held; ``None`` if none), ``masses_compared`` (how many masses it takes), ``solver_failures``.
    """
    opt, rnd = summary(results["optimal"]), summary(results["random"])
    rows, red = [], []
    for o, r in zip(opt, rnd):
        rows.append({"mass_g": o["mass_g"], "optimal_mean_kpa": o["mean_kpa"], "optimal_sd_kpa": o["sd_kpa"],
                     "random_mean_kpa": r["mean_kpa"], "random_sd_kpa": r["sd_kpa"],
                     "held_fraction_optimal": o["held_fraction"], "held_fraction_random": r["held_fraction"]})
        if o["mean_kpa"] is not None and r["mean_kpa"] is not None:
            red.append(100.0 * (r["mean_kpa"] - o["mean_kpa"]) / r["mean_kpa"])
    return {"rows": rows, "mean_reduction_pct": float(np.mean(red)) if red else None, "masses_compared": len(red),
            "solver_failures": sum(x["solver_failures"] for x in opt + rnd)}


def fig15b(finger, masses, trials: int, seed: int, protocol: Protocol | None = None, pool=None,
           progress: bool = False) -> dict:
    """Fig. 15b simulated: the sphere at the optimal and at random positions; :func:`table`'s result.

    Parameters
    ----------
    finger : FingerModel
        The fingers' model (:func:`make_finger`).
    masses, trials, seed, pool, progress
        As for :func:`run`: masses (kg, strictly increasing), trials per position, seed (``>= 0``).
    protocol : Protocol, optional
        The protocol (default :class:`~softgrasp.rig.protocol.Protocol`).

    Returns
    -------
    dict

    Raises
    ------
    ParameterError
        An input :func:`check_run` or :func:`sphere_setup` refuses.
    """
    return table(run(sphere_setup(finger, protocol), masses, trials, seed, pool=pool, progress=progress))


def fig16c(finger, masses, trials: int, seed: int, protocol: Protocol | None = None, pool=None,
           progress: bool = False) -> dict:
    """Fig. 16c simulated: sphere, cylinder and cuboid of the same volume at their optimal poses.

    Parameters
    ----------
    finger : FingerModel
        The fingers' model (:func:`make_finger`).
    masses, trials, seed, pool, progress
        As for :func:`run`; trials per shape, all at the optimal position, with the same seeds.
    protocol : Protocol, optional
        The protocol (default :class:`~softgrasp.rig.protocol.Protocol`).

    Returns
    -------
    dict
        ``{shape: summary rows}`` (:func:`summary`) for every shape of :data:`SHAPES`.

    Raises
    ------
    ParameterError
        An input :func:`check_run` refuses.
    ValueError
        A shape the hand cannot be placed on (see :func:`shape_setup`).
    """
    out = {}
    for shape in SHAPES:
        res = run(shape_setup(shape, finger, protocol), masses, trials, seed, ("optimal",), pool, progress)
        out[shape] = summary(res["optimal"])
    return out


HEIGHTS = validate.Range(-1.0, 1.0, "m")
"""Offsets of the object in the hand a height scan takes (m): a hand spans a decimetre."""


def height_scan(setup: Setup, mass: float, mu: float, heights) -> dict:
    """Exact holding pressure (Pa; ``None``: not held) of the centred hand with the object raised by ``heights`` (m).

    Also the mean contact polar angle (rad, on a sphere) and eta (Eq. 15, m^3) of the contacts.

    Parameters
    ----------
    setup : Setup
        The hand, the object and its optimal pose, from which the object is raised.
    mass, mu : float
        Object mass (kg) and every contact's friction coefficient, in ``validate.RANGES``.
    heights : array_like
        Offsets of the object along the vertical (m, positive up), in :data:`HEIGHTS`; one list.

    Returns
    -------
    dict
        Lists over the heights: ``height`` (m), ``pressure`` (Pa, gauge; ``None``: not held or a straight
        finger overlaps), ``alpha`` (rad, the mean polar angle of the contact points about the centre),
        ``eta`` (m^3, Eq. (15) on a sphere of their mean distance; 0 unless every finger touches).

    Raises
    ------
    ParameterError
        ``heights``, ``mass`` or ``mu`` out of range, or ``heights`` not one non-empty list.
    """
    heights = np.atleast_1d(validate.check("", heights, "heights", rng=HEIGHTS))
    if heights.ndim != 1 or not heights.size:
        raise validate.ParameterError("heights", "a list of offsets (m)", heights, shown=f"shape {heights.shape}")
    mass, mu = validate.check("mass", mass, scalar=True), validate.check("mu", mu, scalar=True)
    out = {"height": [], "pressure": [], "alpha": [], "eta": []}
    for dz in heights:
        pose = setup.optimal.moved(dz=float(dz))
        c = setup.hand.contacts(setup.obj, pose)
        centre = np.array([pose.x, pose.y, pose.z])
        h = c.holding_pressure(centre, mass, mu, setup.p_max) if not c.collides else None
        r = c.point - centre
        alpha = np.arccos(np.clip(r[:, 2] / np.linalg.norm(r, axis=1), -1, 1))
        beta = np.arctan2(r[:, 1], r[:, 0])
        rad = float(np.mean(np.linalg.norm(r, axis=1)))
        out["height"].append(float(dz))
        out["pressure"].append(h.pressure if h is not None and h.held else None)
        out["alpha"].append(float(np.mean(alpha)))
        out["eta"].append(float(matrix.eta(alpha, beta, rad)) if c.touched.all() else 0.0)
    return out


__all__ = ["SHAPES", "MOUNT_ANGLE", "FINGERS", "make_finger", "check_run", "table2_angles", "sphere_setup", "shape_setup", "run", "summary", "table", "fig15b",
           "fig16c", "height_scan"]
