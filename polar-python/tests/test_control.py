"""The law from Python against the paper's closed forms, for one state at a time."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar_controller as pc
from conftest import PARAMETRISED, TARGET, XI0_OMEGA, spec_text, states_around
import paper

GAINS = [
    dict(k1=3.0, k2=1.0, m=3, c=0.5),
    dict(k1=0.7, k2=2.5, m=5, c=2.0),
    dict(k1=10.0, k2=0.3, m=1, c=0.05),
]


def feasible_a(xi):
    # α ∈ Ω ∪ Ω′ needs x2 ≠ 0 (α ≠ ±π/2)
    return abs(xi[1] - TARGET[1]) > 1e-3


@pytest.mark.parametrize("gains", GAINS)
def test_system_a_equals_the_closed_forms_62_63(gains):
    system = pc.SystemA(TARGET, **gains)
    states = [xi for xi in states_around(TARGET, 200, seed=1) if feasible_a(xi)]
    assert len(states) > 150
    for xi in states:
        assert_allclose(system.control(xi), paper.system_a(xi, TARGET, **gains), rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("gains", GAINS)
def test_system_b_equals_the_closed_forms_72_73(gains):
    system = pc.SystemB(TARGET, **gains)
    rng = np.random.default_rng(2)
    # ξ1 > 0 and α ∈ Ω ∪ Ω′ = (0, π/2) ∪ (−π, −π/2): x2, x3 of one sign
    states = [
        [rng.uniform(0.5, 5.0), TARGET[1] + sign * rng.uniform(0.1, 4), TARGET[2] + sign * rng.uniform(0.1, 4)]
        for sign in (1.0, -1.0)
        for _ in range(100)
    ]
    for xi in states:
        assert_allclose(system.control(xi), paper.system_b(xi, TARGET, **gains), rtol=1e-9, atol=1e-12)


def test_the_paper_start_takes_the_limit_of_sin_over_gamma(system_a):
    # ξ(0) = (1, 4, 6) lies on α = β, where s/γ is 0/0 in the closed form: the control
    # there is the closed form's limit, approached from either side
    u = system_a.control(XI0_OMEGA)
    for shift in (-1e-7, 1e-7):
        near = paper.system_a([XI0_OMEGA[0] + shift, XI0_OMEGA[1], XI0_OMEGA[2]], TARGET)
        assert_allclose(u, near, rtol=1e-6)


def test_a_declaration_read_at_run_time_equals_the_compiled_one():
    compiled = pc.SystemA(TARGET, k1=2.0, k2=1.5, m=5, c=0.8)
    declared = pc.System.from_spec(spec_text("system_a.polar"), TARGET, k1=2.0, k2=1.5, m=5, c=0.8)
    for xi in states_around(TARGET, 300, seed=3):
        try:
            expected = compiled.control(xi)
        except pc.ControlError:
            with pytest.raises(pc.ControlError):
                declared.control(xi)
            continue
        # the interpreter orders some sums differently: a few ulps, relative to the terms
        assert_allclose(declared.control(xi), expected, rtol=1e-12, atol=1e-13)


def test_every_form_of_a_state_gives_the_same_control(system_a):
    expected = system_a.control([1.5, 4.0, 6.0])
    for xi in ([1.5, 4, 6], (1.5, 4.0, 6.0), np.array([1.5, 4.0, 6.0]), np.array([1.5, 4.0, 6.0], dtype=np.float32)):
        assert system_a.control(xi) == expected


def test_control_from_error_is_the_law_at_the_error(system_a):
    for xi in states_around(TARGET, 50, seed=4):
        if not feasible_a(xi):
            continue
        x = np.asarray(xi) - TARGET
        assert_allclose(system_a.control_from_error(x), system_a.control(xi), rtol=1e-12, atol=1e-14)


def test_the_properties_say_what_the_controller_is():
    system = pc.SystemB([2.0, -1.0, 0.5], k1=4.0, k2=2.0, m=5, c=1.5)
    assert system.name == "SystemB"
    assert_allclose(system.target, [2.0, -1.0, 0.5])
    assert system.gains == dict(k1=4.0, k2=2.0, m=5, c=1.5)
    assert_allclose(system.omega, (0.0, math.pi / 2))
    assert_allclose(system.beta0, math.atan(4.0), rtol=1e-15)
    assert isinstance(system, pc.System) and isinstance(system, pc.SystemB)
    polar = system.polar([1.0, 2.0, 4.5])
    assert_allclose(polar["rho_alpha"], math.hypot(3.0, 4.0))
    assert_allclose(polar["alpha"], math.atan2(4.0, 3.0))
    assert_allclose(polar["beta"], math.atan(1.0))
    assert_allclose(system.gamma(0.3, 0.5), 1 / math.tan(1.0) - 1 / math.tan(0.6), rtol=1e-14)


def test_parameters_of_a_declaration_are_given_by_name():
    text = PARAMETRISED
    # with b = 1 it is System A
    scaled = pc.System.from_spec(text, TARGET, params={"b": 1.0})
    assert scaled.params == {"b": 1.0}
    assert_allclose(scaled.control([1.5, 4.0, 6.0]), paper.system_a([1.5, 4.0, 6.0], TARGET), rtol=1e-12)
    # with b = 2, β = atan(2 ξ1): System A's law at ξ1 → 2 ξ1, ξd1 → 2 ξd1, u1 halved
    doubled = pc.System.from_spec(text, TARGET, params={"b": 2.0})
    u1, u2 = paper.system_a([3.0, 4.0, 6.0], [6.0, 2.0, 4.0])
    assert_allclose(doubled.control([1.5, 4.0, 6.0]), (u1 / 2.0, u2), rtol=1e-12)
