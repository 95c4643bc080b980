"""The cone program's retries (softgrasp.grasp.conic.RETRIES) on a grasp at the edge of holding."""

import numpy as np
import pytest
from scipy.optimize import linprog

from softgrasp.grasp import conic, hold, matrix

# A trial of the rig's Monte Carlo (the global sensitivity study's design, row 2783): four contacts
# just below the equator, friction 0.38-0.51, the finger forces affine in the pressure (kPa), whose
# least holding pressure lies within 1e-8 of the rig's top pressure (s_max). With its 1e-10
# tolerances and Ruiz equilibration Clarabel stops here with NumericalError.
EDGE = dict(
    points=[[0.036148225126212026, 0.040090752273844774, -0.0014273760338130853],
            [-0.03892347560347541, 0.03740220365369937, -0.0014276585000806558],
            [-0.03719281223348906, -0.039147780992508555, -0.0003820491159689937],
            [0.040991572162849245, -0.035123525542110755, -0.0014244174636027646]],
    frames=[[[-0.7426808384190712, -0.01770066703134724, -0.669411576410052],
             [0.669645557175694, -0.01963120055162062, -0.7424213384054613],
             [0.0, -0.9996505901321459, 0.02643288952143849]],
            [[-0.6928755943796828, 0.019063395675109562, 0.7208051037959814],
             [-0.7210571480215706, -0.01831832836763096, -0.6926334009653408],
             [0.0, -0.9996504518036042, 0.02643812037286575]],
            [[0.7249770519919914, 0.004873057839341503, 0.6887557821116974],
             [-0.6887730207296171, 0.005129200767489285, 0.7249589072592221],
             [0.0, -0.9999749719901901, 0.0070749836196828285]],
            [[0.6506620643043229, -0.02003067061452922, -0.7591031881832465],
             [0.7593674196824862, 0.01716322975365349, 0.6504356582085473],
             [-0.0, -0.9996520373505751, 0.026378101160706408]]],
    mu=[0.42414294893531823, 0.37922946449891726, 0.5137862635052403, 0.4379600381454222],
    wrench=[0.0, 0.0, 5.886, 0.0, 0.0, 0.0],
    offset=[0.0, 0.008073155283097018, 0.19732844634892022, 0.18399597268263207],
    slope=[0.042355234487888326, 0.04235620732871012, 0.042782826818069344, 0.04237063159478944],
    s_max=80.35480687865685)


def polygon_bound(cone, m=256):
    """Least s of the same problem with each Lorentz cone replaced by an m-gon (HiGHS); None if infeasible."""
    e = {k: np.asarray(v, dtype=float) for k, v in EDGE.items()}
    n = len(e["mu"])
    Geq = np.einsum("rnj,njk->rnk", matrix.grasp_matrix(e["points"]).reshape(6, n, 3), e["frames"]).reshape(6, 3 * n)
    nv = 3 * n + 1
    A_ub = np.zeros((n * m, nv))
    for i in range(n):
        A_ub[i * m:(i + 1) * m, 3 * i:3 * i + 3] = conic.cone_facets(e["mu"][i], m, cone)
    A_eq = np.zeros((6 + n, nv))
    A_eq[:6, :-1] = Geq
    for i in range(n):
        A_eq[6 + i, 3 * i + 2], A_eq[6 + i, -1] = 1.0, -e["slope"][i]
    c = np.zeros(nv)
    c[-1] = 1.0
    res = linprog(c, A_ub=A_ub, b_ub=np.zeros(n * m), A_eq=A_eq, b_eq=np.r_[e["wrench"], e["offset"]],
                  bounds=[(None, None)] * 3 * n + [(0.0, float(e["s_max"]))], method="highs")
    return res.x[-1] if res.status == 0 else None


def test_the_first_setting_alone_stops_without_an_answer(monkeypatch):
    """The case the retries exist for: with only the first setting Clarabel gives no answer."""
    e = {k: np.asarray(v, dtype=float) for k, v in EDGE.items()}
    n = len(e["mu"])
    L = float(np.max(np.linalg.norm(e["points"], axis=1)))
    W = float(e["wrench"][2])
    Geq = np.einsum("rnj,njk->rnk", matrix.grasp_matrix(e["points"] / L).reshape(6, n, 3),
                    e["frames"]).reshape(6, 3 * n)
    monkeypatch.setattr(conic, "RETRIES", conic.RETRIES[:1])
    status, _ = conic.solve_socp(Geq, e["mu"], e["wrench"] / W, e["offset"] / W, e["slope"] / W, True,
                                 float(e["s_max"]))
    assert status not in conic.ANSWERED


def test_a_grasp_at_the_edge_of_holding_gets_an_answer_inside_the_polygon_bracket():
    """The retries answer; the answer lies between the inscribed and circumscribed 256-gon cones."""
    outer, inner = polygon_bound("outer"), polygon_bound("inner")
    assert outer is not None and inner is None  # the exact cone sits between: feasible only at the very edge
    h = hold.hold_socp(EDGE["points"], EDGE["frames"], EDGE["mu"], EDGE["wrench"], EDGE["offset"], EDGE["slope"],
                       normal="equal", s_max=EDGE["s_max"])
    if h.feasible:
        assert outer - 1e-6 <= h.s <= EDGE["s_max"] + 1e-9
        assert h.residual <= 1e-6 * EDGE["wrench"][2]
    else:  # infeasible is right to the solver's tolerance only because the minimum is at the bound
        assert EDGE["s_max"] - outer < 1e-3 * EDGE["s_max"]


def test_retries_start_with_the_settings_every_other_problem_was_solved_with():
    assert conic.RETRIES[0] == {"tol": 1e-10}
    assert all(s.get("equilibrate", True) is False for s in conic.RETRIES[1:])


@pytest.mark.parametrize("settings", conic.RETRIES)
def test_every_retry_setting_solves_a_plain_grasp_to_the_closed_form(settings, monkeypatch):
    """Four equal contacts on the equator lifting a weight: s = W / (4 mu) for every setting."""
    alpha, beta = np.full(4, np.pi / 2), np.arange(4) * np.pi / 2
    p = matrix.contact_points(alpha, beta, 1.0)
    frames = matrix.contact_frames(alpha, beta)
    Geq = np.einsum("rnj,njk->rnk", matrix.grasp_matrix(p).reshape(6, 4, 3), frames).reshape(6, 12)
    monkeypatch.setattr(conic, "RETRIES", (settings,))
    status, x = conic.solve_socp(Geq, np.full(4, 0.5), np.array([0, 0, 1.0, 0, 0, 0]), np.zeros(4), np.ones(4))
    assert status == "Solved"
    assert x[-1] == pytest.approx(1.0 / (4 * 0.5), rel=1e-6)
