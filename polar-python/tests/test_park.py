"""The parking study from Python: one run at a time, the Rust program's numbers, and
the same study spread over a dask.distributed LocalCluster."""

import importlib.util
import json
import math
import subprocess

import pytest

import polar_controller as pc
from polar_controller import park

from conftest import WORKSPACE

EXAMPLE = WORKSPACE / "polar-python" / "examples" / "robustness_dask.py"
COMMITTED = WORKSPACE / "docs" / "figures" / "robots" / "compare.json"


def test_the_study_names_every_law_and_perturbation():
    assert park.LAWS == (
        "polar-chained",
        "polar-direct",
        "polar-circle",
        "aicardi",
        "textbook",
        "vfo",
        "park-kuipers",
    )
    assert park.PERTURBATIONS == ("noise", "hold", "delay", "gain-0.9", "gain-1.1")
    assert len(park.MANOEUVRES) == 4
    # Nav2's defaults and Siegwart's gains (docs/robot.md)
    assert park.untuned_gains("park-kuipers")["k_phi"] == 2.0
    assert park.untuned_gains("textbook") == {"k_rho": 3.0, "k_alpha": 8.0, "k_beta": -1.5}


def test_a_gain_error_has_one_seed_and_noise_as_many_as_asked():
    assert list(park.seeds("gain-1.1", 100)) == [0]
    assert list(park.seeds("noise", 3)) == [0, 1, 2]


def test_a_law_not_defined_for_a_manoeuvre_fails_without_a_path():
    # the goal heading π/2 lies on the edge of the half-plane declaration's Ω = (−π/2, π/2)
    run = park.outcome("polar-direct", (1.0, 1.0, 0.0), (0.0, 0.0, math.pi / 2), "gain-0.9")
    assert run == park.Outcome(time=None, path=None)


def test_a_study_writes_the_perturbation_as_the_program_does():
    start, goal = park.MANOEUVRES[1]
    cases = park.study({}, runs=1, laws=["aicardi"], manoeuvres=[(start, goal)], perturbations=["gain-1.0"])
    (row,) = park.rows(cases)
    assert row["perturbation"] == "gain-1"
    assert row["tuned"] is False and row["gains"] == park.untuned_gains("aicardi")


def test_seeded_noise_repeats_and_seeds_differ():
    start, goal = park.MANOEUVRES[0]
    run = lambda seed: park.outcome("aicardi", start, goal, "noise", seed, horizon=5.0)
    assert run(4) == run(4)
    assert run(4).path != run(5).path


def test_a_straight_run_takes_its_closed_form_time():
    """The textbook law with the goal dead ahead: ω = 0 and v = kρ ρ, capped at 1 m/s by
    the limits, delivered 1.1 times: ρ falls at 1.1 m/s to 1/3 m (where kρ ρ = 1), then
    as ρ̇ = −1.1 kρ ρ, to the tolerance 0.01 at t = (0.5 − 1/3)/1.1 + ln(100/3)/3.3."""
    run = park.outcome("textbook", (-0.5, 0.0, 0.0), (0.0, 0.0, 0.0), "gain-1.1", horizon=5.0)
    expected = (0.5 - 1.0 / 3.0) / 1.1 + math.log(100.0 / 3.0) / 3.3
    assert run.time == pytest.approx(expected, abs=2e-3)
    assert run.path == pytest.approx(0.5, abs=1e-6)


def test_the_summary_ranks_the_successes_only():
    stats = park.summary([(3.0, 5.0), (None, 100.0), (1.0, 4.0), (2.0, 6.0)])
    # nearest rank over the three successful runs: times 1, 2, 3; paths 4, 5, 6
    assert stats == park.Summary(runs=4, success_rate=0.75, median_time=2.0, p95_time=3.0, path=5.0)
    failed = park.summary([(None, 1.0)])
    assert failed.success_rate == 0.0 and failed.median_time is None and failed.path is None


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda: park.outcome("VFO", (1, 0, 0), (0, 0, 0), "hold"), ValueError, "law must be one of polar-chained"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "shake"), ValueError, "perturbation must be one of noise"),
        (lambda: park.outcome("vfo", (1, 0), (0, 0, 0), "hold"), ValueError, "start must have 3 entries"),
        (lambda: park.outcome("vfo", (1, 0, math.nan), (0, 0, 0), "hold"), ValueError, "start must be finite"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "hold", -1), ValueError, "seed must be a non-negative"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "hold", horizon=0.0), ValueError, "horizon must be positive"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "hold", limits=(1.0, -1.0)), pc.ConfigError, "limits:"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "hold", gains={"k1": 2.0}), pc.ConfigError, "no gain `k1`; its gains are k_p, k_a, eta"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "hold", gains={"k_a": 0.5}), pc.ConfigError, "stability conditions"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "hold", gains=[1.0]), TypeError, "gains must be a dict"),
        (lambda: park.outcome("vfo", (1, 0, 0), (0, 0, 0), "hold", None), TypeError, "seed must be an integer"),
        (lambda: park.summary([]), ValueError, "at least one run"),
        (lambda: park.summary([(math.nan, 1.0)]), ValueError, "outcomes must be"),
        (lambda: park.summary([(1.0, None)]), ValueError, "a success with a path"),
        (lambda: park.seeds("noise", 0), ValueError, "runs must be from 1 to 10000, got 0"),
        (lambda: park.seeds("noise", 10**12), ValueError, "runs must be from 1 to 10000"),
        (lambda: park.study({}, batch=0), ValueError, "batch must be at least 1"),
        (lambda: park.study({}, batch=True), TypeError, "batch must be an integer"),
    ],
)
def test_bad_arguments_are_named(call, error, message):
    with pytest.raises(error, match=message):
        call()


def polar_robustness(program, runs, out):
    """`polar park --compare --robustness` at the committed tuned gains: its printed
    robustness table and its rows."""
    json_path = out / "compare.json"
    done = subprocess.run(
        [
            program,
            "park",
            "--compare",
            "--robustness",
            "--tuned-gains",
            str(COMMITTED),
            "--runs",
            str(runs),
            "--out",
            str(out),
            "--json",
            str(json_path),
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    table = done.stdout[done.stdout.index("| law | perturbation |") :]
    table = table[: table.index("\n\n") + 1]
    rows = [row for row in json.loads(json_path.read_text())["rows"] if "perturbation" in row]
    return table, rows


def test_the_dask_study_equals_the_rust_programs(polar_program, tmp_path, capsys):
    """The example on a LocalCluster of two workers, a small study (2 seeds per case),
    against `polar park --robustness` for the same gains and seeds: the same table,
    the same rows, number for number."""
    spec = importlib.util.spec_from_file_location("robustness_dask", EXAMPLE)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    rows_path = tmp_path / "rows.json"
    cases = example.main(["--runs", "2", "--workers", "2", "--gains", str(COMMITTED), "--json", str(rows_path)])
    printed = capsys.readouterr().out
    assert len(cases) == 7 * 4 * 5

    table, rust_rows = polar_robustness(polar_program, 2, tmp_path)
    assert printed.startswith(table)
    python_rows = json.loads(rows_path.read_text())["rows"]
    assert len(python_rows) == len(rust_rows) == 7 * 4 * 5
    for ours, theirs in zip(python_rows, rust_rows):
        assert ours == theirs


def test_nav2s_minimum_speed_keeps_park_kuipers_from_settling():
    """docs/robot.md: at v_linear_min 0 the law parks every manoeuvre to 0.01; at Nav2's
    default 0.1 m/s it reaches the goal's position and spins there, parking none."""
    for start, goal in park.MANOEUVRES:
        law_alone = park.outcome("park-kuipers", start, goal, "gain-1.0")
        with_minimum = park.outcome("park-kuipers", start, goal, "gain-1.0", gains={"v_linear_min": 0.1})
        assert law_alone.time is not None and law_alone.time < 40.0
        assert with_minimum.time is None
