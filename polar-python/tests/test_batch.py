"""`control_batch`: one call over an (N, 3) array, equal to a loop of `control`."""

import numpy as np
import pytest
from numpy.testing import assert_array_equal

import polar_controller as pc
from conftest import TARGET, spec_text, states_around


def loop_of_control(system, states):
    u = np.full((len(states), 2), np.nan)
    ok = np.zeros(len(states), dtype=bool)
    for i, xi in enumerate(states):
        try:
            u[i] = system.control(xi)
            ok[i] = True
        except pc.ControlError:
            pass
    return u, ok


SYSTEMS = {
    "A": lambda: pc.SystemA(TARGET),
    "B": lambda: pc.SystemB(TARGET, k1=2.0, m=5),
    "spec": lambda: pc.System.from_spec(spec_text("system_b.polar"), TARGET),
}


@pytest.mark.parametrize("name", SYSTEMS)
def test_control_batch_equals_a_loop_of_control(name):
    system = SYSTEMS[name]()
    states = states_around(TARGET, 2000, seed=5)
    # rows where the law is not defined: the target's (ξ2, ξ3), ξ1 = 0, NaN
    states[:3] = [[1.0, 2.0, 4.0], [0.0, 4.0, 6.0], [np.nan, 1.0, 1.0]]
    u, ok = system.control_batch(states)
    expected_u, expected_ok = loop_of_control(system, states)
    assert u.shape == (2000, 2) and u.dtype == np.float64
    assert ok.shape == (2000,) and ok.dtype == np.bool_
    assert_array_equal(ok, expected_ok)
    assert_array_equal(u, expected_u)  # NaN where not ok, equal bits elsewhere
    assert not ok[0] and not ok[2] and ok.sum() > 500
    assert ok[1] == (name == "A")  # β = atan ξ1 = 0 ∈ Ω for System A only


def test_any_layout_or_number_type_is_read_as_float64(system_a):
    states = states_around(TARGET, 64, seed=6)
    expected = system_a.control_batch(states)
    wide = np.zeros((64, 6))
    wide[:, ::2] = states
    for layout in (np.asfortranarray(states), wide[:, ::2], states.tolist()):
        u, ok = system_a.control_batch(layout)
        assert_array_equal(u, expected[0])
        assert_array_equal(ok, expected[1])
    u, _ = system_a.control_batch(np.array([[1, 4, 6]]))
    assert_array_equal(u[0], system_a.control([1, 4, 6]))


def test_an_empty_batch_is_empty(system_a):
    u, ok = system_a.control_batch(np.zeros((0, 3)))
    assert u.shape == (0, 2) and ok.shape == (0,)


@pytest.mark.parametrize(
    "bad, message",
    [(np.zeros((4, 2)), r"shape \(N, 3\), got \(4, 2\)"), (np.zeros(3), "2-D"), ([["a", "b", "c"]], "numbers")],
)
def test_a_batch_of_the_wrong_shape_says_so(system_a, bad, message):
    with pytest.raises((ValueError, TypeError), match=message):
        system_a.control_batch(bad)


def test_batches_run_in_threads_give_the_same_answers(system_a):
    from concurrent.futures import ThreadPoolExecutor

    chunks = [states_around(TARGET, 5000, seed=s) for s in range(8)]
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(system_a.control_batch, chunks))
    for chunk, (u, ok) in zip(chunks, results):
        expected_u, expected_ok = system_a.control_batch(chunk)
        assert_array_equal(u, expected_u)
        assert_array_equal(ok, expected_ok)
