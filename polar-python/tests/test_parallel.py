"""Systems cross process boundaries (pickle) and studies spread over a process pool
give the answers of a serial loop."""

import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from numpy.testing import assert_array_equal

import polar_controller as pc
from conftest import PARAMETRISED, TARGET, spec_text, states_around



@pytest.mark.parametrize(
    "make",
    [
        lambda: pc.SystemA(TARGET, k1=2.0, k2=0.5, m=5, c=1.5),
        lambda: pc.SystemB([2.0, 1.0, -1.0]),
        lambda: pc.System.from_spec(spec_text("system_b.polar"), TARGET, k1=4.0),
        lambda: pc.System.from_spec(PARAMETRISED, TARGET, params={"b": 2.5}),
    ],
    ids=["A", "B", "spec", "params"],
)
def test_a_pickled_system_is_the_same_controller(make):
    system = make()
    copy = pickle.loads(pickle.dumps(system))
    assert type(copy) is type(system) and repr(copy) == repr(system)
    assert copy.params == system.params
    states = states_around(list(system.target), 500, seed=9)
    assert_array_equal(copy.control_batch(states)[0], system.control_batch(states)[0])


def final_error(xi0):
    return pc.SystemA(TARGET).simulate(xi0, horizon=5.0).summary["final_norm_x"]


def test_a_study_over_a_process_pool_equals_the_serial_one():
    starts = [[1.0, 4.0 + 0.5 * i, 6.0] for i in range(6)]
    with ProcessPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(final_error, starts))
    assert parallel == [final_error(xi0) for xi0 in starts]
