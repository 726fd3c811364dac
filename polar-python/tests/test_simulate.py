"""`simulate`: the run `polar simulate` makes, as numpy arrays and the same summary."""

import json
import subprocess

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import polar_controller as pc
from conftest import SPECS, TARGET, XI0_OMEGA, XI0_OPPOSITE, spec_text

RUNS = [
    # (system flags, Python system, xi0, simulate keywords, the same as flags)
    (["--system", "a"], lambda: pc.SystemA(TARGET), XI0_OMEGA, {}, []),
    (["--system", "b"], lambda: pc.SystemB(TARGET), XI0_OPPOSITE, {}, []),
    (
        ["--system", "b", "--k1", "2", "--c", "1"],
        lambda: pc.SystemB(TARGET, k1=2.0, c=1.0),
        XI0_OMEGA,
        dict(hybrid=1e-3, horizon=20.0, coordinates="error"),
        ["--hybrid", "1e-3", "--horizon", "20", "--coordinates", "error"],
    ),
    (
        ["--system", "a"],
        lambda: pc.SystemA(TARGET),
        XI0_OMEGA,
        dict(integrator="dopri", rtol=1e-9, atol=1e-12, every=0.05),
        ["--integrator", "dopri", "--rtol", "1e-9", "--atol", "1e-12", "--every", "0.05"],
    ),
    (
        ["--system", "a"],
        lambda: pc.SystemA(TARGET),
        XI0_OMEGA,
        dict(limits=(1.0, 0.5), sample_period=0.1, dt=2e-3),
        ["--limit-u1", "1", "--limit-u2", "0.5", "--sample-period", "0.1", "--dt", "2e-3"],
    ),
    (
        ["--spec", str(SPECS / "system_b.polar")],
        lambda: pc.System.from_spec(spec_text("system_b.polar"), TARGET),
        XI0_OMEGA,
        dict(noise=1e-4, seed=7),
        ["--noise", "1e-4", "--seed", "7"],
    ),
]


def polar_simulate(program, system_flags, xi0, flags, tmp_path):
    """`polar simulate` with these flags and no others: its defaults are Python's."""
    out = tmp_path / "run.json"
    command = [program, "simulate", *system_flags, "--xi0", ",".join(map(str, xi0)), "--json", str(out)]
    done = subprocess.run(command + flags, capture_output=True, text=True)
    # 0: the run reached its horizon; 1: it stopped early, its samples written all the same
    assert done.returncode in (0, 1), done.stderr
    return json.loads(out.read_text())


@pytest.mark.parametrize("run", RUNS, ids=["A1", "B2", "B1-hybrid", "A1-dopri", "A1-held-limited", "spec-noise"])
def test_simulate_equals_polar_simulate(polar_program, tmp_path, run):
    system_flags, make, xi0, keywords, flags = run
    trajectory = make().simulate(xi0, **keywords)
    reference = polar_simulate(polar_program, system_flags, xi0, flags, tmp_path)
    assert trajectory.summary == reference["summary"]
    samples = reference["samples"]
    assert len(trajectory) == len(samples)
    assert_allclose(trajectory.t, [s["t"] for s in samples], rtol=1e-15, atol=0)
    assert_allclose(trajectory.xi, [s["xi"] for s in samples], rtol=1e-15, atol=1e-300)
    assert_allclose(trajectory.x, [s["x"] for s in samples], rtol=1e-15, atol=1e-300)
    assert_allclose(trajectory.u, [[s["u1"], s["u2"]] for s in samples], rtol=1e-15, atol=1e-300)
    assert_allclose(trajectory.alpha, [s["alpha"] for s in samples], rtol=1e-15, atol=1e-300)
    assert_allclose(trajectory.beta, [s["beta"] for s in samples], rtol=1e-15, atol=1e-300)
    modes = [s["mode"] or "polar" for s in samples]
    assert_array_equal(trajectory.mode, modes)


def test_a_run_has_its_samples_as_arrays(system_a):
    run = system_a.simulate(XI0_OMEGA, horizon=15.0, every=0.01)
    assert run.t.shape == (1501,) and run.xi.shape == (1501, 3) and run.x.shape == (1501, 3)
    assert run.u.shape == (1501, 2) and run.alpha.shape == run.beta.shape == run.mode.shape == (1501,)
    assert_allclose(run.t[[0, -1]], [0.0, 15.0])
    assert_array_equal(run.xi[0], XI0_OMEGA)
    assert_allclose(run.x, run.xi - np.asarray(TARGET), atol=1e-15)
    assert_array_equal(run.u[0], system_a.control(XI0_OMEGA))
    assert run.stopped is None and run.summary["stopped"] is None
    # the paper's A1: ‖x‖ decays to ~1e-6 by 15 s (Fig. 2)
    assert 1e-7 < run.summary["final_norm_x"] < 1e-5


def test_a_hysteresis_band_is_a_pair_or_two_keywords(system_b):
    pair = system_b.simulate(XI0_OMEGA, horizon=20.0, hybrid=(1e-3, 2e-3))
    keywords = system_b.simulate(XI0_OMEGA, horizon=20.0, hybrid=1e-3, hysteresis=2e-3)
    assert pair.summary == keywords.summary
    assert_array_equal(pair.xi, keywords.xi)
    with pytest.raises(ValueError, match="twice"):
        system_b.simulate(XI0_OMEGA, hybrid=(1e-3, 2e-3), hysteresis=3e-3)


def test_the_hybrid_run_switches_to_its_local_law(system_b):
    run = system_b.simulate(XI0_OMEGA, horizon=30.0, hybrid=1e-3)
    assert set(run.mode) == {"polar", "local"}
    switch = run.summary["switch_time"]
    assert run.mode[run.t < switch].tolist() == ["polar"] * int((run.t < switch).sum())
    assert (run.mode[run.t > switch + 0.01] == "local").all()


@pytest.mark.parametrize(
    "keywords, error, message",
    [
        (dict(coordinates="polar"), ValueError, "coordinates must be"),
        (dict(integrator="euler"), ValueError, "integrator must be"),
        (dict(dt=0.0), pc.ConfigError, "dt must be positive"),
        (dict(horizon=-1.0), pc.ConfigError, "horizon must be positive"),
        (dict(dt=1e-12, horizon=1e9, every=1e3), pc.ConfigError, "more than the bound 3e7 .raise it with max_steps=."),
        (dict(hybrid=-1.0), pc.ConfigError, "hybrid"),
        (dict(limits=(1.0, -1.0)), pc.ConfigError, "limits must be positive"),
        (dict(sample_period=0.0), pc.ConfigError, "sample_period must be positive"),
        (dict(noise=-1.0), pc.ConfigError, "noise"),
        (dict(hysteresis=2e-3), ValueError, "hysteresis needs the hybrid law"),
    ],
)
def test_bad_settings_are_refused_before_the_run(system_a, keywords, error, message):
    with pytest.raises(error, match=message):
        system_a.simulate(XI0_OMEGA, **keywords)


def test_an_infeasible_start_raises_control_error(system_a, system_b):
    with pytest.raises(pc.ControlError, match="^xi0 .*ρα"):
        system_a.simulate([1.0, 2.0, 4.0])
    with pytest.raises(pc.ControlError, match="eq. 70"):
        system_b.simulate([-1.0, 4.0, 6.0])


@pytest.mark.parametrize("make", [lambda: pc.SystemA(TARGET), lambda: pc.System.from_spec(spec_text("system_b.polar"), TARGET)], ids=["A", "spec-B"])
def test_a_run_of_ten_thousand_seconds_ends_at_the_target(make):
    run = make().simulate(XI0_OMEGA, horizon=1e4, every=100.0)
    assert run.stopped is None
    assert np.abs(run.x[-1]).max() < 1e-12, run.x[-1]
    assert np.abs(run.u[-1]).max() < 1e-10, run.u[-1]


def test_the_law_is_zero_at_the_equilibrium(system_a):
    assert system_a.control(TARGET) == (0.0, 0.0)
    assert system_a.control_from_error([0.0, 0.0, 0.0]) == (0.0, 0.0)
