"""Every argument is read by name: a bad one raises TypeError or ValueError (the module's
errors are ValueErrors) whose message starts with the argument's name, and nothing hands
back NaN or an invented value where the quantity is undefined."""

import math
import re
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import polar_controller as pc
from conftest import PARAMETRISED, TARGET, XI0_OMEGA

A = pc.SystemA(TARGET)


def refuses(call, name, error=(TypeError, ValueError)):
    with pytest.raises(error) as raised:
        call()
    assert str(raised.value).startswith(name), f"{name!r} not first in {raised.value!r}"
    return raised.value


@pytest.mark.parametrize(
    "name, call",
    [
        ("k1", lambda: pc.SystemA(TARGET, k1="3")),
        ("k1", lambda: pc.SystemA(TARGET, k1=-1.0)),
        ("k2", lambda: pc.SystemB(TARGET, k2=math.nan)),
        ("c", lambda: pc.SystemA(TARGET, c=True)),
        ("m", lambda: pc.SystemA(TARGET, m=3.0)),
        ("m", lambda: pc.SystemA(TARGET, m=-3)),
        ("m", lambda: pc.SystemA(TARGET, m=4)),
        ("target", lambda: pc.SystemA((3.0, 2.0))),
        ("target", lambda: pc.SystemA("324")),
        ("text", lambda: pc.System.from_spec(42, TARGET)),
        ("params", lambda: pc.System.from_spec(PARAMETRISED, TARGET, params=[("b", 1.0)])),
        ("xi", lambda: A.control([1.0, 4.0])),
        ("x", lambda: A.control_from_error("abc")),
        ("alpha", lambda: A.gamma("0.1", 0.2)),
        ("beta", lambda: A.gamma(0.1, None)),
        ("xi0", lambda: A.simulate([1.0, 4.0, math.nan])),
        ("xi0", lambda: A.simulate([1.0, 4.0])),
        ("horizon", lambda: A.simulate(XI0_OMEGA, horizon="15")),
        ("horizon", lambda: A.simulate(XI0_OMEGA, horizon=math.inf)),
        ("dt", lambda: A.simulate(XI0_OMEGA, dt=1.0)),
        ("every", lambda: A.simulate(XI0_OMEGA, every=1e-9)),
        ("every", lambda: A.simulate(XI0_OMEGA, every=100.0)),
        ("rtol", lambda: A.simulate(XI0_OMEGA, integrator="dopri", rtol=1e-300, atol=1e-300)),
        ("atol", lambda: A.simulate(XI0_OMEGA, integrator="dopri", atol=-1.0)),
        ("coordinates", lambda: A.simulate(XI0_OMEGA, coordinates=3)),
        ("integrator", lambda: A.simulate(XI0_OMEGA, integrator="euler")),
        ("hybrid", lambda: A.simulate(XI0_OMEGA, hybrid="small")),
        ("hybrid", lambda: A.simulate(XI0_OMEGA, hybrid=(1e-3,))),
        ("limits", lambda: A.simulate(XI0_OMEGA, limits=(1.0,))),
        ("limits", lambda: A.simulate(XI0_OMEGA, limits=1.0)),
        ("limits", lambda: A.simulate(XI0_OMEGA, limits=[1.0, -1.0])),
        ("sample_period", lambda: A.simulate(XI0_OMEGA, sample_period=100.0)),
        ("noise", lambda: A.simulate(XI0_OMEGA, noise=-1.0)),
        ("seed", lambda: A.simulate(XI0_OMEGA, noise=1e-6, seed=-1)),
        ("seed", lambda: A.simulate(XI0_OMEGA, noise=1e-6, seed=2**64)),
        ("seed", lambda: A.simulate(XI0_OMEGA, noise=1e-6, seed=1.5)),
        ("seed", lambda: A.simulate(XI0_OMEGA, seed=3)),
        ("max_steps", lambda: A.simulate(XI0_OMEGA, max_steps=0)),
        ("k1", lambda: pc.linearization("3", 1.0, 0.5)),
        ("c", lambda: pc.linearization(3.0, 1.0, -0.5)),
        ("omega0", lambda: pc.tune(-1.0, 0.7)),
        ("zeta", lambda: pc.tune(1.0, "0.7")),
        ("m", lambda: pc.tune(1.0, 0.7, m=2.5)),
    ],
)
def test_a_bad_argument_is_named_first(name, call):
    refuses(call, name)


def test_sequences_are_accepted_wherever_a_tuple_is_documented():
    tuple_run = A.simulate(XI0_OMEGA, horizon=2.0, limits=(1.0, 0.5), hybrid=(1e-3, 2e-3))
    list_run = A.simulate(list(XI0_OMEGA), horizon=2.0, limits=[1.0, 0.5], hybrid=[1e-3, 2e-3])
    array_run = A.simulate(np.array(XI0_OMEGA), horizon=2.0, limits=np.array([1.0, 0.5]), hybrid=(1e-3, 2e-3))
    assert tuple_run.summary == list_run.summary == array_run.summary
    # numpy scalars are numbers too: the same run as with Python's own
    numpy_run = A.simulate(XI0_OMEGA, horizon=np.float64(2.0), seed=np.int64(3), noise=np.float32(1e-6))
    python_run = A.simulate(XI0_OMEGA, horizon=2.0, seed=3, noise=float(np.float32(1e-6)))
    assert numpy_run.summary == python_run.summary


@pytest.mark.parametrize(
    "call, reason",
    [
        (lambda: A.gamma(math.nan, 0.1), "alpha must be finite"),
        (lambda: A.gamma(0.1, math.inf), "beta must be finite"),
        # System B's γ = cot 2β − cot 2α has a pole at α = 0
        (lambda: pc.SystemB(TARGET).gamma(0.0, 0.3), "γ is undefined there"),
        (lambda: A.polar([math.nan, 2.0, 4.0]), "not finite"),
        (lambda: A.polar([1.0, 2.0, 4.0]), re.escape("ρα = ‖x*‖ = 0")),
    ],
)
def test_undefined_quantities_raise_control_error_not_nan(call, reason):
    with pytest.raises(pc.ControlError, match=reason):
        call()


def test_a_defined_polar_and_gamma_are_numbers():
    polar = A.polar(XI0_OMEGA)
    assert polar["rho_alpha"] == pytest.approx(math.hypot(2.0, 2.0))
    assert polar["alpha"] == pytest.approx(math.atan2(6.0 - 4.0, 4.0 - 2.0))
    assert A.gamma(0.3, 0.1) == pytest.approx(math.tan(0.1) - math.tan(0.3))


# values of every kind a user may pass by mistake
BAD_VALUES = st.one_of(
    st.sampled_from([0, -1, -1e-300, 1e-300, 1e300, -1e300, math.nan, math.inf, -math.inf, True]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.text(max_size=5),
    st.lists(st.floats(allow_nan=True), max_size=4),
    st.none(),
)

KEYWORDS = [
    "horizon", "dt", "every", "hybrid", "coordinates", "integrator", "rtol", "atol",
    "hysteresis", "limits", "sample_period", "noise", "seed", "max_steps", "max_samples",
]


# derandomized: CI sees the same examples every run
@settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(keyword=st.sampled_from(KEYWORDS), value=BAD_VALUES)
def test_any_value_of_any_keyword_runs_or_is_refused_by_name(keyword, value):
    started = time.monotonic()
    arguments = {keyword: value}
    if keyword == "seed":
        arguments["noise"] = 1e-6
    if keyword in ("rtol", "atol"):
        arguments["integrator"] = "dopri"
    try:
        run = A.simulate(XI0_OMEGA, **arguments)
    except (TypeError, ValueError) as error:
        assert str(error).startswith(keyword), f"{keyword}={value!r}: {error}"
    else:
        assert run.summary["final_norm_x"] == run.summary["final_norm_x"], "NaN summary"
    assert time.monotonic() - started < 20, f"{keyword}={value!r} took too long"


@settings(max_examples=100, deadline=None, derandomize=True)
@given(name=st.sampled_from(["k1", "k2", "m", "c"]), value=BAD_VALUES)
def test_any_gain_builds_a_controller_or_is_refused_by_name(name, value):
    try:
        system = pc.SystemA(TARGET, **{name: value})
    except (TypeError, ValueError) as error:
        assert str(error).startswith(name), f"{name}={value!r}: {error}"
    else:
        # accepted as given, not silently changed (None is the paper's gain)
        paper = {"k1": 3.0, "k2": 1.0, "m": 3, "c": 0.5}
        assert system.gains[name] == (paper[name] if value is None else float(value))
