"""python-control as a client: the plant ξ' = g1 u1 + g2 u2 and our controller in its
feedback path, simulated by python-control's own integrator (SciPy's solve_ivp), against
our simulator."""

import control as ct
import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar_controller as pc
from conftest import TARGET, XI0_OMEGA, XI0_OPPOSITE

TIMES = np.array([0.0, 5.0, 10.0, 15.0])


def closed_loop(system, g2_3, undefined):
    """The plant with g1 = [1, 0, 0], g2 = [0, 1, g2_3(ξ1)], closed by `system.control`;
    the states where the law is undefined are appended to `undefined`."""
    plant = ct.nlsys(
        lambda t, x, u, params: [u[0], u[1], g2_3(x[0]) * u[1]],
        None,
        inputs=["u1", "u2"],
        outputs=["xi1", "xi2", "xi3"],
        states=["xi1", "xi2", "xi3"],
        name="plant",
    )
    def law(t, x, xi, params):
        # python-control resolves the loop's static outputs starting from zero inputs,
        # where the law may be undefined (ξ = 0 for System B): answer 0 there, and keep
        # every state where it was undefined, for the test to see none but that one
        try:
            return np.array(system.control(xi))
        except pc.ControlError:
            undefined.append(np.array(xi))
            return np.zeros(2)

    controller = ct.nlsys(
        None,
        law,
        inputs=["xi1", "xi2", "xi3"],
        outputs=["u1", "u2"],
        name="controller",
    )
    return ct.interconnect([plant, controller], inputs=[], outputs=["xi1", "xi2", "xi3"])


@pytest.mark.parametrize(
    "make, g2_3, xi0",
    [
        (lambda: pc.SystemA(TARGET), lambda xi1: xi1, XI0_OMEGA),  # Sim A1
        (lambda: pc.SystemA(TARGET), lambda xi1: xi1, XI0_OPPOSITE),  # Sim A2
        (lambda: pc.SystemB(TARGET), lambda xi1: xi1**2, XI0_OMEGA),  # Sim B1
    ],
    ids=["A1", "A2", "B1"],
)
def test_python_control_agrees_with_our_simulator(make, g2_3, xi0):
    system = make()
    undefined = []
    response = ct.input_output_response(
        closed_loop(system, g2_3, undefined),
        TIMES,
        0,
        X0=xi0,
        t_eval=TIMES,
        solve_ivp_method="DOP853",
        solve_ivp_kwargs=dict(rtol=1e-12, atol=1e-14),
    )
    assert all(not xi.any() for xi in undefined), undefined
    ours = system.simulate(xi0, horizon=15.0, every=0.01, coordinates="error")
    at = [int(np.argmin(np.abs(ours.t - t))) for t in TIMES]
    assert_allclose(ours.t[at], TIMES, atol=1e-12)
    assert_allclose(response.outputs.T, ours.xi[at], rtol=0, atol=1e-6)
    # and the error has decayed as the paper's runs do: the comparison is not of two
    # runs that both went nowhere
    assert np.linalg.norm(response.outputs[:, -1] - TARGET) < 1e-3
