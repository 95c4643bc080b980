"""The rig chapter's study (Figs. 9-10, simulated): one grasp settles at the set pressure, gas is conserved."""

import numpy as np
import pytest

from softgrasp.studies import report, rig_trace


@pytest.fixture(scope="module")
def traced():
    rig, contacts = rig_trace.setup("sized", 1.0)
    tr = rig_trace.trace(rig, contacts, 60.0, (0.05, 1.0, 2.0), 2.5, 0, quick=True)
    return rig, contacts, tr


def test_the_chambers_settle_at_the_set_pressure_and_the_gas_balances(traced):
    rig, contacts, tr = traced
    s = rig_trace.summary(tr, rig, contacts, 60.0, 1.0, 2.0, 1.0)
    np.testing.assert_allclose(s["settled"], 60e3, rtol=0.02)  # Pa, held while the valves are closed
    assert all(0 < t < 0.9 for t in s["reach"])  # s to 95 % of the set pressure, well before the hold
    assert abs(s["balance"]) < 1e-3  # isothermal: the gas bookkeeping closes
    assert len(s["rows"]) == rig.n_fingers and s["t_switch"][0] >= 0.05
    assert all(len(line) <= report.LINE_WIDTH for line in s["sentences"].splitlines())
    extra = rig_trace.extra(s, contacts)
    assert extra["simulated"] is True and len(extra["settled_kpa"]) == 4
    with pytest.raises(ValueError, match="set_pressure_kpa"):
        rig_trace.trace(rig, contacts, -1.0, (0.05, 1.0, 2.0), 2.5, 0, quick=True)
