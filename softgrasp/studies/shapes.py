"""The shapes chapter (Fig. 16c, simulated): sphere, cylinder and cuboid of the same weight and volume.

The computations and claims of the chapter ``fig16_shapes``: the three containers on one hand
(:func:`setups`), their trials at the optimal positions on the simulated rig (:func:`run`), the
pressures less each shape's touch pressure (:func:`above_touch`), whether the sphere needs the
least (:func:`sphere_least`) and the two claims (:func:`claims`). Masses in kg, pressures in kPa
where a key says so (as :func:`softgrasp.rig.experiments.summary` gives them), else Pa.
"""

from __future__ import annotations

from softgrasp import parallel, validate, verdict
from softgrasp.rig import experiments
from softgrasp.rig.shapes import same_volume_shapes
from softgrasp.rig.protocol import Protocol

OTHERS = ("cylinder", "cuboid")
"""The shapes compared with the sphere."""


def trial_count(quick: bool, trials: int) -> int:
    """Trials per shape: 8 when ``quick``, else ``trials`` (at least 1).

    Parameters
    ----------
    quick : bool
        Reduced settings.
    trials : int
        Trials per shape of a full run.

    Returns
    -------
    int
    """
    return 8 if quick else validate.integer("trials", trials, 1)


def setups(finger_name: str, mu: float, mu_sd: float, cylinder_aspect: float, cuboid_aspect: float) -> tuple:
    """The sphere's setup and the cylinder and cuboid of its volume on the same hand, at their optimal poses.

    The cylinder and the cuboid keep the hand and the yaw of their default proportions and are
    centred with the contacts at mid-height.

    Parameters
    ----------
    finger_name : str
        ``"sized"`` or ``"default"`` (:func:`softgrasp.rig.experiments.make_finger`).
    mu, mu_sd : float
        Mean friction coefficient and its spread (-).
    cylinder_aspect, cuboid_aspect : float
        Height over diameter, height over side of the square base (-).

    Returns
    -------
    tuple
        ``(setups, objects)``: ``{shape: Setup}`` and ``{shape: object}``.
    """
    model = experiments.make_finger(finger_name)
    protocol = Protocol(mu=mu, mu_sd=mu_sd)
    sphere = experiments.sphere_setup(model, protocol)
    objects = same_volume_shapes(sphere.obj.volume, cylinder_aspect, cuboid_aspect)
    out = {"sphere": sphere}
    for name in OTHERS:
        base = experiments.shape_setup(name, model, protocol)  # hand and yaw of the default proportions
        obj = objects[name]
        out[name] = base.with_(obj=obj, optimal=base.hand.centred_pose(obj, 0.0, base.optimal.yaw))
    return out, objects


def run(shape_setups: dict, masses, trials: int, seed: int, workers: int) -> tuple:
    """The trials of every shape at its optimal position, on a local pool of ``workers`` processes.

    Parameters
    ----------
    shape_setups : dict
        ``{shape: Setup}`` (:func:`setups`).
    masses : array_like
        Masses (kg).
    trials : int
        Trials per shape.
    seed : int
        Seed of the trials.
    workers : int
        Local worker processes (0: this process).

    Returns
    -------
    tuple
        ``(summary, touch)``: ``{shape: rows}`` (:func:`softgrasp.rig.experiments.summary`) and
        ``{shape: touch pressure (Pa)}``, the pressure at which the last finger touches.
    """
    out, touch = {}, {}
    with parallel.executor(workers=workers) as pool:
        for name, s in shape_setups.items():
            runs = experiments.run(s, masses, trials, seed, ("optimal",), pool)
            out[name] = experiments.summary(runs["optimal"])
            touch[name] = float(s.hand.contacts(s.obj, s.optimal).touch_pressure.max())
    return out, touch


def above_touch(summary: dict, touch: dict) -> dict:
    """Each mean pressure less its shape's touch pressure (kPa; None where no trial held): what the load costs.

    Parameters
    ----------
    summary : dict
        :func:`run`'s summary.
    touch : dict
        :func:`run`'s touch pressures (Pa).

    Returns
    -------
    dict
        ``{shape: [kPa or None per mass]}``.
    """
    return {name: [None if r["mean_kpa"] is None else r["mean_kpa"] - touch[name] / 1e3 for r in rs]
            for name, rs in summary.items()}


def size_text(name: str, obj) -> str:
    """A container's size as the chapter's table gives it (mm).

    Parameters
    ----------
    name : str
        ``"sphere"``, ``"cylinder"`` or ``"cuboid"``.
    obj : object
        The container (``radius``, ``height``, ``width``, ``depth`` in m as it has them).

    Returns
    -------
    str
    """
    if name == "sphere":
        return f"R = {obj.radius * 1e3:.1f} mm"
    if name == "cylinder":
        return f"R = {obj.radius * 1e3:.1f}, H = {obj.height * 1e3:.1f} mm"
    return f"{obj.width * 1e3:.1f} x {obj.depth * 1e3:.1f} x {obj.height * 1e3:.1f} mm"


def sphere_least(values: dict) -> tuple:
    """Is the sphere's pressure below both others' at every mass the sphere holds? (A shape not held counts higher.)

    Parameters
    ----------
    values : dict
        ``{shape: [pressure or None per mass]}``, any one unit.

    Returns
    -------
    tuple
        ``(least, compared)``: a bool (False when the sphere holds at no mass) and the number of
        masses compared.
    """
    ok = []
    for j, s in enumerate(values["sphere"]):
        if s is None:
            continue
        ok.append(all(values[k][j] is None or s < values[k][j] for k in OTHERS))
    return bool(ok) and all(ok), len(ok)


def claims(summary: dict, above: dict, masses_g) -> list[dict]:
    """The chapter's two claims: the measurement (not testable here) and the simulated comparison.

    Parameters
    ----------
    summary : dict
        :func:`run`'s summary.
    above : dict
        :func:`above_touch`.
    masses_g : sequence of float
        The masses (g) as the chapter states them.

    Returns
    -------
    list of dict
    """
    total = {k: [r["mean_kpa"] for r in rs] for k, rs in summary.items()}
    least, n_cmp = sphere_least(total)
    load_least, _ = sphere_least(above)
    j = len(masses_g) // 2
    at_mid = ", ".join(f"{k} " + ("not held" if p[j] is None else f"{p[j]:.1f} kPa") for k, p in total.items())
    return [
        verdict.judge("sphere-least-pressure", ours=f"at {masses_g[j]:g} g: " + at_mid, agrees=None,
                      basis="measurement", tolerance="none: a bench measurement",
                      note="the simulated comparison is the rig-sphere-least-model row"),
        verdict.judge("rig-sphere-least-model",
                      ours=f"sphere lowest at {n_cmp} of {n_cmp} masses it holds" if least else
                           "sphere not lowest at every mass",
                      agrees=least, basis="assumption",
                      tolerance="direction: the sphere's mean below the cylinder's and the cube's at every mass "
                                "the sphere holds (a shape that does not hold counts as higher)",
                      assumption="one hand built for the sphere; containers of the sphere's volume, as tall as wide",
                      note="less each shape's touch pressure (the hand's fit removed) the sphere is "
                           + ("still" if load_least else "no longer") + " the lowest"),
    ]


def extra(summary: dict, touch: dict, above: dict, trials: int) -> dict:
    """The chapter's extra results, as its results file records them.

    Parameters
    ----------
    summary : dict
        :func:`run`'s summary.
    touch : dict
        :func:`run`'s touch pressures (Pa).
    above : dict
        :func:`above_touch`.
    trials : int
        Trials per shape.

    Returns
    -------
    dict
    """
    return dict(simulated=True, shapes=summary, touch_pressure_kpa={k: v / 1e3 for k, v in touch.items()},
                above_touch_kpa=above, trials=trials)


__all__ = ["OTHERS", "trial_count", "setups", "run", "above_touch", "size_text", "sphere_least", "claims", "extra"]
