"""Bad input from Python: a typed exception with the reason, never a crash or a NaN."""

import math
import re
import subprocess

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar_controller as pc
from conftest import PARAMETRISED, SPECS, TARGET, spec_text


@pytest.mark.parametrize(
    "system, xi, reason",
    [
        (pc.SystemA(TARGET), [1.0, 2.0, 4.0], "ρα = ‖x*‖ = 0"),
        (pc.SystemA(TARGET), [1.0, 2.0, 7.0], "neither Ω"),  # α = π/2
        (pc.SystemB(TARGET), [0.0, 4.0, 6.0], "β"),  # β = 0 ∉ Ω = (0, π/2)
        (pc.SystemA(TARGET), [math.nan, 4.0, 6.0], "not finite"),
        (pc.SystemA(TARGET), [1.0, math.inf, 6.0], "not finite"),
    ],
)
def test_an_infeasible_state_raises_control_error_with_the_reason(system, xi, reason):
    with pytest.raises(pc.ControlError, match=re.escape(reason)) as raised:
        system.control(xi)
    assert isinstance(raised.value, ValueError)


def test_the_reason_is_the_rust_sides(polar_program, tmp_path):
    # the `polar` program prints the Rust error's text for a declared system's infeasible
    # start: the Python message must be that text
    system = pc.System.from_spec(spec_text("system_b.polar"), TARGET)
    xi0 = [0.0, 4.0, 6.0]  # β = 0 ∉ Ω = (0, π/2)
    with pytest.raises(pc.ControlError) as raised:
        system.control(xi0)
    run = subprocess.run(
        [polar_program, "simulate", "--spec", str(SPECS / "system_b.polar"), "--xi0", "0,4,6"],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 2
    assert str(raised.value) in run.stderr


@pytest.mark.parametrize(
    "bad, error, message",
    [
        ("146", TypeError, "three numbers"),
        (None, TypeError, "three numbers"),
        (1.0, TypeError, "three numbers"),
        ([1.0, 2.0], ValueError, "3 entries, got 2"),
        (np.zeros(4), ValueError, "3 entries, got 4"),
        (["a", "b", "c"], TypeError, "three numbers"),
    ],
)
def test_a_malformed_state_is_a_type_or_value_error(system_a, bad, error, message):
    with pytest.raises(error, match=message):
        system_a.control(bad)


@pytest.mark.parametrize(
    "gains, message",
    [
        (dict(k1=-1.0), "k1 must be positive"),
        (dict(k2=0.0), "k2 must be positive"),
        (dict(c=math.nan), "c must be positive"),
        (dict(m=2), "m must be odd"),
        (dict(m=-3), "m must be a positive odd integer"),
    ],
)
def test_bad_gains_are_config_errors(gains, message):
    for build in (pc.SystemA, pc.SystemB):
        with pytest.raises(pc.ConfigError, match=message) as raised:
            build(TARGET, **gains)
        assert isinstance(raised.value, ValueError)


def test_a_bad_target_is_an_error():
    with pytest.raises(pc.ConfigError, match="target"):
        pc.SystemA([math.nan, 2.0, 4.0])
    with pytest.raises(ValueError, match="3 entries"):
        pc.SystemA([3.0, 2.0])
    # System B's β0 = atan ξd1² = 0 lies outside Ω = (0, π/2)
    with pytest.raises(pc.ConfigError, match="β0"):
        pc.SystemB([0.0, 2.0, 4.0])


@pytest.mark.parametrize("nested", ["(" * 3000 + "1" + ")" * 3000, "-" * 20000 + "xi1", "sin(" * 3000 + "xi1" + ")" * 3000])
def test_text_nested_too_deep_raises_instead_of_killing_the_interpreter(nested):
    text = "struct A { state: [xi1, xi2, xi3], g1: [%s, 0, 0] }" % nested
    with pytest.raises(pc.DeclarationError, match=r"<spec>:1:\d+: .* nested deeper than 2500 levels"):
        pc.System.from_spec(text, [3.0, 2.0, 4.0])


def test_a_declaration_that_is_not_one_says_where():
    with pytest.raises(pc.DeclarationError, match=r"<spec>:\d+:\d+: ") as raised:
        pc.System.from_spec("struct Broken { state: [xi1, xi2, xi3], g1: [1, 0, 0] }", TARGET)
    assert isinstance(raised.value, ValueError)
    with pytest.raises(pc.DeclarationError, match="<spec>:1:"):
        pc.System.from_spec("struct {", TARGET)




def test_parameters_missing_unknown_or_not_numbers_are_named():
    with pytest.raises(pc.DeclarationError, match="the parameter `b` of `Scaled` has no value"):
        pc.System.from_spec(PARAMETRISED, TARGET)
    with pytest.raises(pc.DeclarationError, match="declares no parameter `q`"):
        pc.System.from_spec(PARAMETRISED, TARGET, params={"b": 1.0, "q": 2.0})
    with pytest.raises(TypeError, match="`b` must be a number"):
        pc.System.from_spec(PARAMETRISED, TARGET, params={"b": "one"})
    with pytest.raises(pc.ConfigError, match="`b`"):
        pc.System.from_spec(PARAMETRISED, TARGET, params={"b": math.inf})


def test_a_declaration_without_a_check_block_cannot_be_checked():
    system = pc.System.from_spec(PARAMETRISED, TARGET, params={"b": 1.0})
    with pytest.raises(pc.DeclarationError, match="no `check` block"):
        system.check()


def test_nesting_two_thousand_deep_is_read_as_the_flat_text():
    def deep(opening, closing):
        return (
            "struct Deep { state: [xi1, xi2, xi3], g1: [1, 0, 0], g2: [0, 1, xi1 + 0.001 * %sxi1%s], "
            "gamma: |a, b| tan(b) - tan(a), omega: (-PI / 2, PI / 2) }" % (opening * 2000, closing * 2000)
        )

    nested = pc.System.from_spec(deep("(", ")"), TARGET).control([1.0, 4.0, 6.0])
    flat = pc.System.from_spec(deep("", ""), TARGET).control([1.0, 4.0, 6.0])
    assert_allclose(nested, flat, rtol=1e-14)


def test_a_truncated_declaration_names_the_bracket_left_open():
    with pytest.raises(pc.DeclarationError, match=r"<spec>:3:9: unclosed `\[` opened here"):
        pc.System.from_spec("struct Cut {\n    state: [xi1, xi2, xi3],\n    g1: [1, 0, 0", TARGET)
