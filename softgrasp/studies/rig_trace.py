"""The rig chapter (Figs. 9-10, simulated): one grasp through the simulated bench, and what it shows.

The computations of the chapter ``fig09_10_rig``: the rig and the hand at the optimal position
on the sphere (:func:`setup`), one ventilate-hold-release program through it (:func:`trace`)
and the numbers the chapter reads from the trace (:func:`summary`). Pressures in Pa, times in s,
masses of gas in kg. Everything here is simulated.
"""

from __future__ import annotations

import numpy as np

from softgrasp import validate
from softgrasp.rig import experiments
from softgrasp.rig.pneumatics import Pneumatics
from softgrasp.rig.system import Rig
from softgrasp.studies import report


def setup(finger_name: str, polytropic: float) -> tuple:
    """The rig of four ``finger_name`` fingers with the gas law's ``polytropic`` exponent, and the hand's contacts.

    Parameters
    ----------
    finger_name : str
        ``"default"`` or ``"sized"`` (:func:`softgrasp.rig.experiments.make_finger`).
    polytropic : float
        The polytropic exponent n (1 isothermal, 1.4 adiabatic).

    Returns
    -------
    tuple
        ``(rig, contacts)``: :class:`softgrasp.rig.system.Rig` and the contacts of the hand at
        the optimal position on the 54 mm sphere (bends and touch pressures).
    """
    model = experiments.make_finger(finger_name)
    rig = Rig(model, pneumatics=Pneumatics(polytropic=polytropic))
    sphere = experiments.sphere_setup(model)
    return rig, sphere.hand.contacts(sphere.obj, sphere.optimal)


def trace(rig, contacts, set_pressure_kpa: float, times_s, t_end_s: float, seed: int, quick: bool):
    """One grasp: ventilate, hold and release at ``times_s``, each chamber blocked where its finger touches.

    Parameters
    ----------
    rig : softgrasp.rig.system.Rig
        The rig.
    contacts : object
        :func:`setup`'s contacts (``theta``, rad).
    set_pressure_kpa : float
        The reducing valve's set pressure (kPa), positive.
    times_s : sequence of three floats
        When the program ventilates, holds and releases (s).
    t_end_s : float
        End of the simulation (s).
    seed : int
        Seed of the sensor noise.
    quick : bool
        Output every 5 ms.

    Returns
    -------
    Traces
        :meth:`softgrasp.rig.system.Rig.simulate`'s.
    """
    program = list(zip(times_s, ("ventilate", "hold", "release")))
    p_set = float(validate.positive("set_pressure_kpa", set_pressure_kpa)) * 1e3
    return rig.simulate(p_set, program, theta_block=contacts.theta, t_end=t_end_s, seed=seed,
                        dt_out=0.005 if quick else None)


def summary(tr, rig, contacts, set_pressure_kpa: float, hold_s: float, release_s: float, polytropic: float) -> dict:
    """What the trace shows: the pressures while held, the time to 95 % of the set pressure, the gas balance.

    Parameters
    ----------
    tr : Traces
        :func:`trace`.
    rig : softgrasp.rig.system.Rig
        The rig.
    contacts : object
        :func:`setup`'s contacts.
    set_pressure_kpa : float
        The set pressure (kPa).
    hold_s, release_s : float
        When the program holds and releases (s).
    polytropic : float
        The gas law's exponent (the balance is exact only for 1).

    Returns
    -------
    dict
        ``settled`` (Pa per finger), ``reach`` (s per finger), ``t_switch`` (s), ``balance``
        (relative), ``rows`` (the chapter's table) and ``sentences``.
    """
    p_set = set_pressure_kpa * 1e3
    hold = (tr.t > hold_s + 0.1) & (tr.t < release_s)
    settled = tr.chambers[hold].mean(axis=0)
    t_switch = [t for t, i, s in tr.switches if i == 0]
    reach = [float(tr.t[np.argmax(tr.chambers[:, i] >= 0.95 * p_set)] - t_switch[0]) for i in range(rig.n_fingers)]
    rows = [[f"finger {i + 1}", np.degrees(contacts.theta[i]), contacts.touch_pressure[i] / 1e3, reach[i] * 1e3,
             settled[i] / 1e3, tr.readings[hold, i].mean() / 1e3] for i in range(rig.n_fingers)]
    balance = tr.mass_balance / tr.mass_initial
    lines = [f"Gas bookkeeping: {tr.mass_initial * 1e3:.4f} g in the network at the start, {tr.pumped * 1e3:.4f} g "
             f"pumped, {tr.vented * 1e3:.4f} g vented; the final content differs from the balance by {balance:.1e} "
             "of the start" + (" (exact only for the isothermal law)" if polytropic != 1.0 else ""),
             f"While the valves are closed the chambers hold {settled.min() / 1e3:.3f}-{settled.max() / 1e3:.3f} kPa "
             f"for a set pressure of {p_set / 1e3:g} kPa."]
    return dict(settled=settled, reach=reach, t_switch=t_switch, balance=balance, rows=rows,
                sentences=report.paragraphs(lines))


def extra(s: dict, contacts) -> dict:
    """The chapter's results (it checks no claim), as its results file records them.

    Parameters
    ----------
    s : dict
        :func:`summary`.
    contacts : object
        :func:`setup`'s contacts.

    Returns
    -------
    dict
    """
    return dict(settled_kpa=s["settled"] / 1e3, time_to_95pct_ms=np.array(s["reach"]) * 1e3,
                mass_balance_relative=s["balance"], touch_pressure_kpa=contacts.touch_pressure / 1e3,
                switch_times_s=s["t_switch"], simulated=True)


__all__ = ["setup", "trace", "summary", "extra"]
