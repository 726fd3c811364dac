//! The `polar` program, run as a user would.

use std::path::PathBuf;

use approx::assert_abs_diff_eq;
use std::process::{Command, Output};

fn polar(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polar"))
        .args(args)
        .output()
        .expect("polar runs")
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A fresh directory for one test's files.
/// The command exited with `code`, its stderr holding `fragment`.
fn assert_exit(output: &Output, code: i32, fragment: &str) {
    let text = stderr(output);
    assert_eq!(output.status.code(), Some(code), "{text}");
    assert!(text.contains(fragment), "no `{fragment}` in: {text}");
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polar-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn analyze_shows_the_papers_roots() {
    let output = polar(&["analyze"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.contains("λ = -1.000000, -2.000000"), "{text}");
    assert!(text.contains("ω0 = k2/√c = 1.414214"), "{text}");
}

#[test]
fn analyze_tunes_gains_for_a_frequency_and_damping() {
    let output = polar(&["analyze", "--omega0", "2", "--zeta", "0.7"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.contains("k1 = 2 ζ ω0 = 2.8"), "{text}");
    assert!(text.contains("c = (k2/ω0)² = 0.25"), "{text}");
    assert!(text.contains("ζ = k1 √c / (2 k2) = 0.700000"), "{text}");
}

#[test]
fn simulate_writes_csv_json_and_svg() {
    let dir = scratch("simulate");
    let (csv, json, svg) = (
        dir.join("run.csv"),
        dir.join("run.json"),
        dir.join("run.svg"),
    );
    let output = polar(&[
        "simulate",
        "--system",
        "a",
        "--xi0",
        "1,4,6",
        "--horizon",
        "2",
        "--csv",
        csv.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let csv = std::fs::read_to_string(csv).unwrap();
    assert!(csv.starts_with("t,xi1,xi2,xi3,x1,x2,x3,u1,u2,alpha,beta,rho_alpha,mode\n"));
    assert_eq!(csv.lines().count(), 1 + 201, "a header and 201 samples");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    assert_eq!(json["samples"].as_array().unwrap().len(), 201);
    assert_eq!(json["summary"]["system"], "A");
    assert!(std::fs::read_to_string(svg).unwrap().starts_with("<svg"));
}

#[test]
fn simulate_with_the_hybrid_law_switches() {
    let output = polar(&[
        "simulate",
        "--system",
        "b",
        "--xi0",
        "1,4,6",
        "--horizon",
        "12",
        "--hybrid",
        "1e-3",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(summary["switches"], 1);
    assert_eq!(summary["hybrid_eps"], 1e-3);
}

#[test]
fn an_initial_state_on_the_target_line_is_explained() {
    let output = polar(&["simulate", "--system", "a", "--xi0", "1,2,4"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).starts_with("error: --xi0 "),
        "{}",
        stderr(&output)
    );
    let text = stderr(&output);
    assert!(text.contains("ρα(0) = 0"), "{text}");
    assert!(
        text.contains("feasible initial states have ρα(0) > 0"),
        "{text}"
    );
}

#[test]
fn system_b_across_its_sign_condition_is_explained() {
    let output = polar(&["simulate", "--system", "b", "--xi0", "-1,4,6"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("opposite sides of h1 g11 = 0")
            && stderr(&output).contains("eq. 70, sgn ξ1(0) = sgn ξd1"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn alpha_outside_both_intervals_is_explained() {
    // System B: α(0) = −π/4 is in neither (0, π/2) nor (−π, −π/2)
    let output = polar(&["simulate", "--system", "b", "--xi0", "1,3,3"]);
    assert_eq!(output.status.code(), Some(2));
    let text = stderr(&output);
    assert!(text.contains("lies in neither Ω"), "{text}");
    assert!(text.contains("α(0) ∈ Ω ∪ Ω′"), "{text}");
}

#[test]
fn bad_flags_are_usage_errors() {
    for args in [
        &["simulate", "--system", "c", "--xi0", "1,4,6"][..],
        &["simulate", "--system", "a", "--xi0", "1,4"],
        &["simulate", "--system", "a", "--xi0", "1,4,x"],
        &["simulate", "--system", "a"],
        &["analyze", "--omega0", "1"],
        &[
            "simulate",
            "--system",
            "a",
            "--xi0",
            "1,4,6",
            "--integrator",
            "euler",
        ],
        &["simulate", "--system", "a", "--xi0", "1,4,6", "--seed", "1"],
        &["sweep", "--jobs", "0"],
        &["reproduce", "--csv"],
    ] {
        let output = polar(args);
        assert_eq!(
            output.status.code(),
            Some(2),
            "{args:?}: {}",
            stderr(&output)
        );
    }
    let output = polar(&["simulate", "--system", "a", "--xi0", "1,4,6", "--m", "2"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("m must be odd"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn reproduce_writes_every_figure_and_the_summaries() {
    let dir = scratch("reproduce");
    let output = polar(&["reproduce", "--out", dir.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let names: Vec<&str> = json["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["name"].as_str().unwrap())
        .collect();
    for name in [
        "A1",
        "A2",
        "A3_m1",
        "A3_m9",
        "B1",
        "B2",
        "B3_c0.05",
        "B3_c1",
        "B3_c2",
        "B1_long_original",
        "B1_long_hybrid",
    ] {
        assert!(names.contains(&name), "{name} missing from {names:?}");
        assert!(dir.join(format!("{name}.svg")).exists(), "{name}.svg");
    }
    let a1 = &json["runs"][0];
    for key in [
        "xi0",
        "target",
        "gains",
        "hybrid_eps",
        "norm_x_at",
        "first_time_below",
        "max_abs_u1",
        "max_abs_u2",
        "alpha_set",
        "final_alpha_minus_beta",
        "switch_time",
    ] {
        assert!(a1.get(key).is_some(), "{key}");
    }
    assert!(a1["norm_x_at"]["15"].as_f64().unwrap() < 1e-5);
    for figure in [
        "paths_A1_A2.svg",
        "paths_B1_B2.svg",
        "paths_A3_m.svg",
        "paths_B3_c.svg",
        "summary.md",
    ] {
        assert!(dir.join(figure).exists(), "{figure}");
    }
    assert!(
        stdout(&output).contains("| A1 |"),
        "the summary table is printed"
    );
}

#[test]
fn simulate_a_system_declared_in_a_file() {
    let spec = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/system_b.polar");
    let output = polar(&["simulate", "--spec", spec, "--xi0", "1,4,6"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(summary["system"], "SystemB");
    // the paper's B1, interpreted: ‖x(15)‖ as the generated law's, below 1e-5
    let norm = summary["final_norm_x"].as_f64().unwrap();
    assert!(norm < 1e-5, "{summary}");
}

#[test]
fn a_mistake_in_a_spec_file_is_shown_at_its_line_and_column() {
    let dir = scratch("bad-spec");
    let path = dir.join("bad.polar");
    std::fs::write(
        &path,
        "struct Bad {\n    state: [xi1, xi2, xi3],\n    g1: [1, 0, 0],\n    g2: [0, 1, xi1 +],\n}\n",
    )
    .unwrap();
    let output = polar(&[
        "simulate",
        "--spec",
        path.to_str().unwrap(),
        "--xi0",
        "1,4,6",
    ]);
    assert!(!output.status.success());
    let text = stderr(&output);
    assert!(text.contains("bad.polar:4:"), "{text}");
    let output = polar(&["simulate", "--spec", "/nonexistent.polar", "--xi0", "1,4,6"]);
    assert!(
        stderr(&output).contains("cannot read /nonexistent.polar"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn park_drives_the_robot_to_the_goal_and_draws_it() {
    let dir = scratch("park");
    let output = polar(&[
        "park",
        "--from",
        "3,2,0",
        "--to",
        "0,0,0",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let error: f64 = text
        .split("final pose error ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|number| number.parse().ok())
        .unwrap_or_else(|| panic!("{text}"));
    assert!(error < 1e-4, "{text}");
    for file in ["path.svg", "inputs.svg"] {
        let svg = std::fs::read_to_string(dir.join(file)).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("<polyline"),
            "{file}"
        );
    }
    // the last row of the CSV is the goal
    let csv = std::fs::read_to_string(dir.join("parking.csv")).unwrap();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    // columns t, x, y, θ, v, ω: the pose (0, 0, 0) of the goal
    assert_abs_diff_eq!(last[1..4], [0.0; 3][..], epsilon = 1e-4);
}

#[test]
fn park_explains_an_infeasible_pose() {
    let output = polar(&["park", "--from", "0,0,1.5707963267948966", "--to", "1,1,0"]);
    assert!(!output.status.success());
    assert!(
        stderr(&output).contains("perpendicular to the x axis"),
        "{}",
        stderr(&output)
    );
    let output = polar(&["park", "--from", "0,0,0", "--to", "1,1,3.1"]);
    assert!(
        stderr(&output).contains("opposite ways"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn check_holds_the_conditions_of_a_declaration() {
    let spec = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/system_a.polar");
    let output = polar(&["check", "--spec", spec]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(
        text.contains("ok      a3_input_fields_nonvanishing: A3: proved on "),
        "{text}"
    );
    assert!(text.contains("17 conditions hold"), "{text}");
}

#[test]
fn check_fails_naming_the_condition_that_fails() {
    let dir = scratch("check");
    let spec = dir.join("slipping.polar");
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/specs/system_a.polar"))
            .unwrap()
            .replace("g1: [1, 0, 0]", "g1: [xi2 - 3, 0, 0]");
    std::fs::write(&spec, text).unwrap();
    let output = polar(&["check", "--spec", spec.to_str().unwrap()]);
    assert_eq!(
        output.status.code(),
        Some(1),
        "a failing condition misses the aim"
    );
    let text = stdout(&output);
    assert!(
        text.contains("FAILED  a3_input_fields_nonvanishing: A3 violated: g11 changes sign"),
        "{text}"
    );
    assert!(
        stderr(&output).contains("a3_input_fields_nonvanishing"),
        "{}",
        stderr(&output)
    );
}

/// A declaration with parameters, with its `check` block.
const SCALED: &str = "struct Scaled {
    state: [xi1, xi2, xi3],
    params: [a, b],
    g1: [a, 0, 0],
    g2: [0, 1, b * xi1],
    gamma: |alpha, beta| tan(beta) - tan(alpha),
    omega: (-PI / 2, PI / 2),
    check: { target: [3, 2, 4], region: [1..5, 2.5..6, 4.5..8], params: { a: 2, b: 0.5 } },
}";

#[test]
fn simulate_takes_parameters_by_name() {
    let dir = scratch("params");
    let spec = dir.join("scaled.polar");
    std::fs::write(&spec, SCALED).unwrap();
    let spec = spec.to_str().unwrap();
    let run = |params: &[&str]| {
        let mut args = vec!["simulate", "--spec", spec, "--xi0", "1,4,6"];
        args.extend(params.iter().flat_map(|p| ["--param", p]));
        polar(&args)
    };
    let output = run(&["a=2", "b=0.5"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let missing = run(&["a=2"]);
    assert!(!missing.status.success());
    assert!(
        stderr(&missing).contains("the parameter `b` of `Scaled` has no value"),
        "{}",
        stderr(&missing)
    );
    let unknown = run(&["a=2", "b=0.5", "mass=3"]);
    assert!(
        stderr(&unknown).contains("declares no parameter `mass`"),
        "{}",
        stderr(&unknown)
    );
    let malformed = run(&["a:2"]);
    assert!(
        stderr(&malformed).contains("expected NAME=VALUE"),
        "{}",
        stderr(&malformed)
    );
    let checked = polar(&["check", "--spec", spec]);
    assert!(checked.status.success(), "{}", stdout(&checked));
}

#[test]
fn simulate_through_a_hold_within_limits_reports_both() {
    let output = polar(&[
        "simulate",
        "--system",
        "a",
        "--xi0",
        "1,4,6",
        "--sample-period",
        "0.05",
        "--limit-u1",
        "1",
        "--limit-u2",
        "0.5",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(summary["sample_period"], 0.05);
    assert_eq!(summary["limits"], serde_json::json!([1.0, 0.5]));
    assert_eq!(summary["coordinates"], "error");
    assert_eq!(summary["max_abs_u1"], 1.0);
    assert_eq!(summary["max_abs_u2"], 0.5);
    assert!(summary["norm_x_at"]["15"].as_f64().unwrap() < 1e-4);
}

#[test]
fn a_bad_period_or_limit_is_refused_by_name() {
    for (args, message) in [
        (
            &["--sample-period", "0"][..],
            "--sample-period must be positive",
        ),
        (
            &["--sample-period", "inf"],
            "--sample-period must be positive",
        ),
        (
            &["--limit-u1", "-1", "--limit-u2", "1"],
            "--limit-u1 must be positive",
        ),
        (
            &["--limit-u1", "1", "--limit-u2", "0"],
            "--limit-u2 must be positive",
        ),
        (&["--limit-u1", "1"], "--limit-u2"),
    ] {
        let mut all = vec!["simulate", "--system", "b", "--xi0", "1,4,6"];
        all.extend_from_slice(args);
        let output = polar(&all);
        assert!(!output.status.success(), "{args:?}");
        assert!(
            stderr(&output).contains(message),
            "{args:?}: {}",
            stderr(&output)
        );
    }
}

#[test]
fn sampled_writes_the_sweep() {
    let dir = scratch("sampled");
    let output = polar(&["sampled", "--out", dir.to_str().unwrap(), "--count", "3"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(
        text.contains("| 0.0010 |") && text.contains("| 0.5000 |"),
        "{text}"
    );
    assert!(
        text.contains("Longest period reaching ‖x‖ < 1e-3 by 15 s: A1"),
        "{text}"
    );
    for file in ["sampled.svg", "sampled.md", "sampled.json"] {
        assert!(dir.join(file).exists(), "{file}");
    }
}

#[test]
fn park_compare_tabulates_every_law_and_draws_their_paths() {
    let dir = scratch("park-compare");
    let output = polar(&["park", "--compare", "--out", dir.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    // two tables, unlimited and limited: a header, a separator and 4 manoeuvres × 7 laws
    assert_eq!(
        text.lines().filter(|l| l.starts_with('|')).count(),
        60,
        "{text}"
    );
    assert!(
        text.contains("Within |v| ≤ 1 m/s, |ω| ≤ 1 rad/s:"),
        "{text}"
    );
    for law in [
        "| Aicardi et al. 1995 |",
        "| VFO (Michałek, Kozłowski 2010) |",
        "| Park–Kuipers (Nav2 graceful) |",
    ] {
        assert!(text.contains(law), "{law} in {text}");
    }
    assert!(text.contains("not defined: β0"), "{text}");
    let svg = std::fs::read_to_string(dir.join("compare.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("<polyline"));
}

#[test]
fn park_needs_a_manoeuvre_or_compare() {
    let output = polar(&["park", "--from", "0,0,0"]);
    assert!(!output.status.success());
    assert!(stderr(&output).contains("--to"), "{}", stderr(&output));
}

#[test]
fn park_within_limits_and_through_a_hold() {
    let dir = scratch("park-limits");
    let output = polar(&[
        "park",
        "--from",
        "3,2,0",
        "--to",
        "0,0,0",
        "--limit-v",
        "0.5",
        "--limit-omega",
        "0.8",
        "--sample-period",
        "0.05",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(
        text.contains("max |v| = 0.500 m/s, max |ω| = 0.800 rad/s"),
        "{text}"
    );
    let bad = polar(&[
        "park",
        "--from",
        "3,2,0",
        "--to",
        "0,0,0",
        "--limit-v",
        "-1",
        "--limit-omega",
        "1",
    ]);
    assert!(!bad.status.success());
    assert!(
        stderr(&bad).contains("the limit on |v| must be positive"),
        "{}",
        stderr(&bad)
    );
}

#[test]
fn a_negative_number_is_a_value_answered_by_its_own_check() {
    let output = polar(&["simulate", "--system", "a", "--xi0", "1,4,6", "--k1", "-1"]);
    assert!(!output.status.success());
    assert!(
        stderr(&output).contains("k1 must be positive, in [1e-100, 1e100], got -1"),
        "{}",
        stderr(&output)
    );
    let analyzed = polar(&["analyze", "--c", "-0.5"]);
    assert!(
        stderr(&analyzed).contains("c must be positive"),
        "{}",
        stderr(&analyzed)
    );
}

#[test]
fn a_run_of_too_many_steps_is_refused_with_the_count() {
    let output = polar(&[
        "simulate",
        "--system",
        "a",
        "--xi0",
        "1,4,6",
        "--dt",
        "1e-12",
        "--horizon",
        "1e9",
        "--every",
        "1e3",
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains(
            "--dt asks for 1.000e21 steps over the horizon, more than the bound 3e7 \
             (raise it with --max-steps)"
        ),
        "{}",
        stderr(&output)
    );
}

#[test]
fn a_run_that_stops_early_exits_with_1() {
    // noise of σ = 2 puts the measured α of System B outside Ω and Ω′ at once
    let output = polar(&[
        "simulate", "--system", "b", "--xi0", "1,4,6", "--noise", "2", "--seed", "1",
    ]);
    assert_exit(&output, 1, "the run stopped early");
}

#[test]
fn unreadable_input_and_unwritable_output_exit_with_3() {
    let dir = scratch("exit-3");
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    let inside_a_file = file.join("run.csv");
    for args in [
        &["simulate", "--spec", "/nonexistent.polar", "--xi0", "1,4,6"][..],
        &[
            "simulate",
            "--system",
            "a",
            "--xi0",
            "1,4,6",
            "--horizon",
            "0.1",
            "--csv",
            inside_a_file.to_str().unwrap(),
        ],
        &["reproduce", "--out", file.to_str().unwrap()],
    ] {
        let output = polar(args);
        assert_eq!(
            output.status.code(),
            Some(3),
            "{args:?}: {}",
            stderr(&output)
        );
        assert!(stderr(&output).starts_with("error: "), "{args:?}");
    }
}

#[test]
fn measurement_noise_is_seeded() {
    let run = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            "--system",
            "a",
            "--xi0",
            "1,4,6",
            "--horizon",
            "2",
        ];
        args.extend_from_slice(extra);
        let output = polar(&args);
        assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
        let summary: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
        summary["final_norm_x"].as_f64().unwrap()
    };
    let exact = run(&[]);
    let seeded = run(&["--noise", "0.01", "--seed", "7"]);
    assert_eq!(
        seeded,
        run(&["--noise", "0.01", "--seed", "7"]),
        "equal seeds, equal runs"
    );
    assert_ne!(seeded, run(&["--noise", "0.01", "--seed", "8"]));
    assert_ne!(seeded, exact);
    // noise of σ = 0.01 moves ‖x(2)‖ by about that much, not by orders of magnitude
    assert_abs_diff_eq!(seeded, exact, epsilon = 0.1);
}

#[test]
fn analyze_prints_json() {
    let output = polar(&["analyze", "--json"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    let number = |value: &serde_json::Value| value.as_f64().unwrap();
    let roots = json["eigenvalues"].as_array().unwrap();
    assert_abs_diff_eq!(number(&roots[0]["re"]), -1.0, epsilon = 1e-12);
    assert_abs_diff_eq!(number(&roots[1]["re"]), -2.0, epsilon = 1e-12);
    assert_abs_diff_eq!(number(&roots[0]["im"]), 0.0, epsilon = 1e-12);
    assert_abs_diff_eq!(number(&json["omega0"]), 2f64.sqrt(), epsilon = 1e-12);
    // ζ = k1 √c / (2 k2) = 3 √0.5 / 2
    assert_abs_diff_eq!(number(&json["zeta"]), 1.5 * 0.5f64.sqrt(), epsilon = 1e-12);
    let h = &json["h"];
    // trace H = λ1 + λ2 and det H = λ1 λ2 (eq. 44)
    let (a, b, c, d) = (
        number(&h[0][0]),
        number(&h[0][1]),
        number(&h[1][0]),
        number(&h[1][1]),
    );
    assert_abs_diff_eq!(a + d, -3.0, epsilon = 1e-12);
    assert_abs_diff_eq!(a * d - b * c, 2.0, epsilon = 1e-12);
    assert_eq!(json["gains"]["m"], 3);
    let tuned = polar(&["analyze", "--omega0", "2", "--zeta", "0.7", "--json"]);
    let json: serde_json::Value = serde_json::from_str(&stdout(&tuned)).unwrap();
    assert_abs_diff_eq!(number(&json["zeta"]), 0.7, epsilon = 1e-12);
    assert_abs_diff_eq!(number(&json["gains"]["k1"]), 2.8, epsilon = 1e-12);
}

#[test]
fn reproduce_writes_every_run_as_csv_quietly() {
    let dir = scratch("reproduce-csv");
    let (out, csv) = (dir.join("out"), dir.join("csv"));
    let output = polar(&[
        "reproduce",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert_eq!(stderr(&output), "", "--quiet prints no progress");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let runs = summary["runs"].as_array().unwrap();
    assert_eq!(runs.len(), std::fs::read_dir(&csv).unwrap().count());
    for run in runs {
        let name = run["name"].as_str().unwrap();
        let text = std::fs::read_to_string(csv.join(format!("{name}.csv"))).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(header[..3], ["t", "xi1", "xi2"]);
        assert_eq!(header.last(), Some(&"mode"));
        let rows: Vec<&str> = lines.collect();
        let horizon = run["horizon"].as_f64().unwrap();
        assert_eq!(rows.len(), (horizon / 0.01).round() as usize + 1, "{name}");
        for row in &rows {
            assert!(!row.ends_with(','), "{name}: {row}");
            let cells: Vec<&str> = row.split(',').collect();
            assert_eq!(cells.len(), header.len(), "{name}: {row}");
            for cell in &cells[..cells.len() - 1] {
                cell.parse::<f64>().unwrap();
            }
        }
        let last: Vec<f64> = rows[rows.len() - 1]
            .split(',')
            .take(7)
            .map(|c| c.parse().unwrap())
            .collect();
        assert_abs_diff_eq!(last[0], horizon, epsilon = 1e-9);
        let norm = (last[4] * last[4] + last[5] * last[5] + last[6] * last[6]).sqrt();
        assert_abs_diff_eq!(norm, run["final_norm_x"].as_f64().unwrap(), epsilon = 1e-12);
        let modes: std::collections::BTreeSet<&str> = rows
            .iter()
            .map(|row| row.rsplit(',').next().unwrap())
            .collect();
        let expected: &[&str] = if run["hybrid_eps"].is_null() {
            &["\"\""]
        } else {
            &["local", "polar"]
        };
        assert_eq!(modes.into_iter().collect::<Vec<_>>(), expected, "{name}");
    }
}

#[test]
fn export_writes_the_header_and_source_of_a_system_or_a_file() {
    let dir = scratch("export");
    let by_name = polar(&[
        "export",
        "--system",
        "b",
        "--lang",
        "c",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(by_name.status.success(), "{}", stderr(&by_name));
    let header = std::fs::read_to_string(dir.join("system_b.h")).unwrap();
    assert!(header
        .contains("int system_b_control(const system_b_t *ctl, const double xi[3], double u[2]);"));
    assert!(header.contains("int system_b_init_f32(system_b_f32_t *ctl, const float target[3]"));
    let spec = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/system_b.polar");
    let from_file = polar(&[
        "export",
        "--spec",
        spec,
        "--lang",
        "c",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(from_file.status.success(), "{}", stderr(&from_file));
    // the file declares System B: the same export
    assert_eq!(
        std::fs::read_to_string(dir.join("system_b.h")).unwrap(),
        header
    );
    assert!(std::fs::read_to_string(dir.join("system_b.c"))
        .unwrap()
        .contains("system_b_law_check"));
}

#[test]
fn export_of_a_bad_declaration_says_where() {
    let dir = scratch("export-bad");
    let spec = dir.join("broken.polar");
    std::fs::write(&spec, "struct Broken { state: [a, b, c], g1: [0, 0, 0] }").unwrap();
    let output = polar(&[
        "export",
        "--spec",
        spec.to_str().unwrap(),
        "--lang",
        "c",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(3));
    assert!(
        stderr(&output).contains("broken.polar:1:"),
        "{}",
        stderr(&output)
    );
    let unknown = polar(&[
        "export",
        "--system",
        "a",
        "--lang",
        "fortran",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(unknown.status.code(), Some(2));
}

#[test]
fn check_writes_a_certificate_that_verify_accepts_and_a_forged_one_it_refuses() {
    let spec = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/system_b.polar");
    let dir = scratch("certificate");
    let certificate = dir.join("system_b.json");
    let path = certificate.to_str().unwrap();
    let output = polar(&["check", "--spec", spec, "--certificate", path]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stdout(&output).contains("certificate: "),
        "{}",
        stdout(&output)
    );
    let output = polar(&["check", "--spec", spec, "--verify", path]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stdout(&output).contains("verified"), "{}", stdout(&output));
    // one box of the first entry moved: the boxes no longer tile its set
    let text = std::fs::read_to_string(&certificate).unwrap();
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["conditions"][0]["set"]["hi"][0] = serde_json::json!(4.0);
    let forged = dir.join("forged.json");
    std::fs::write(&forged, json.to_string()).unwrap();
    let output = polar(&[
        "check",
        "--spec",
        spec,
        "--verify",
        forged.to_str().unwrap(),
    ]);
    // a proof that does not hold is a failed check (1), not unreadable input (3)
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("the certificate does not hold"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn every_bad_value_is_a_usage_error_naming_its_flag() {
    let out = scratch("bad-values");
    let out = out.to_str().unwrap();
    let simulate = |extra: &[&'static str]| {
        let mut args = vec!["simulate", "--system", "a", "--xi0", "1,4,6"];
        args.extend_from_slice(extra);
        args
    };
    let park = |extra: &[&'static str]| {
        let mut args = vec!["park", "--from", "3,2,0", "--to", "0,0,0"];
        args.extend_from_slice(extra);
        args
    };
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (simulate(&["--every", "1e-9"]), "--every"),
        (simulate(&["--every", "100"]), "--every"),
        (simulate(&["--every", "0"]), "--every"),
        (simulate(&["--dt", "1"]), "--dt"),
        (simulate(&["--dt", "-0.001"]), "--dt"),
        (simulate(&["--dt", "1e-9"]), "--max-steps"),
        (simulate(&["--horizon", "-1"]), "--horizon"),
        (simulate(&["--horizon", "nan"]), "--horizon"),
        (simulate(&["--horizon", "1e300"]), "--max-samples"),
        (
            simulate(&["--integrator", "dopri", "--rtol", "1e-300"]),
            "--rtol",
        ),
        (
            simulate(&["--integrator", "dopri", "--atol", "0"]),
            "--atol",
        ),
        (simulate(&["--sample-period", "100"]), "--sample-period"),
        (simulate(&["--sample-period", "1e-12"]), "--sample-period"),
        (simulate(&["--noise", "-1"]), "--noise"),
        (simulate(&["--noise", "inf"]), "--noise"),
        (simulate(&["--hybrid", "-1"]), "--hybrid"),
        (
            simulate(&["--hybrid", "1e-3", "--hysteresis", "1e-4"]),
            "--hysteresis",
        ),
        (simulate(&["--max-steps", "0"]), "--max-steps"),
        (simulate(&["--k1", "nan"]), "k1"),
        (simulate(&["--c", "1e400"]), "c must be positive"),
        (simulate(&["--m", "4"]), "m must be odd"),
        (simulate(&["--seed", "-1", "--noise", "0.1"]), "--seed"),
        (simulate(&["--xi0", "1,2"]), "--xi0"),
        (
            vec![
                "simulate", "--system", "b", "--xi0", "1,4,6", "--target", "0,2,4",
            ],
            "target",
        ),
        (
            vec!["sweep", "--resolution", "0", "--out", out],
            "--resolution",
        ),
        (
            vec!["sweep", "--resolution", "100000", "--out", out],
            "--max-cells",
        ),
        (vec!["sweep", "--horizon", "0", "--out", out], "--horizon"),
        (
            vec!["sweep", "--horizon", "1e300", "--out", out],
            "--horizon",
        ),
        (vec!["sweep", "--span", "-1", "--out", out], "--span"),
        (vec!["sweep", "--eps", "0", "--out", out], "--eps"),
        (
            vec!["sweep", "--threshold", "nan", "--out", out],
            "--threshold",
        ),
        (vec!["sampled", "--count", "1", "--out", out], "--count"),
        (
            vec!["sampled", "--count", "100000000", "--out", out],
            "--count",
        ),
        (park(&["--horizon", "0"]), "--horizon"),
        (park(&["--horizon", "1e9"]), "--horizon"),
        (park(&["--sample-period", "0"]), "--sample-period"),
        (park(&["--sample-period", "1e-12"]), "--sample-period"),
        (
            park(&["--limit-v", "-1", "--limit-omega", "1"]),
            "--limit-v",
        ),
        (
            park(&["--limit-v", "1", "--limit-omega", "nan"]),
            "--limit-omega",
        ),
        (
            // the goal's position with another heading: ρα = 0, x1 ≠ 0
            vec!["park", "--from", "0,0,0", "--to", "0,0,0.5", "--out", out],
            "--from",
        ),
        (
            vec!["park", "--compare", "--horizon", "-5", "--out", out],
            "--horizon",
        ),
        (vec!["analyze", "--k2", "0"], "k2"),
        (vec!["analyze", "--omega0", "-1", "--zeta", "1"], "omega0"),
    ];
    for (args, flag) in &cases {
        let started = std::time::Instant::now();
        let output = polar(args);
        let text = stderr(&output);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {text}");
        assert!(text.contains(flag), "{args:?} does not name {flag}: {text}");
        assert!(!text.contains("panicked"), "{args:?}: {text}");
        assert!(
            started.elapsed().as_secs() < 20,
            "{args:?} took {:?}",
            started.elapsed()
        );
    }
}

#[test]
fn a_goal_not_reached_by_the_horizon_misses_the_aim() {
    let out = scratch("park-short");
    let output = polar(&[
        "park",
        "--from",
        "3,2,0",
        "--to",
        "0,0,0",
        "--horizon",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_exit(&output, 1, "not within 1e-3 of the goal by the horizon");
}

#[test]
fn a_truncated_declaration_names_the_bracket_left_open() {
    let dir = scratch("truncated");
    let spec = dir.join("cut.polar");
    std::fs::write(
        &spec,
        "struct Cut {\n    state: [xi1, xi2, xi3],\n    g1: [1, 0, 0",
    )
    .unwrap();
    let path = spec.to_str().unwrap();
    for command in ["check", "simulate"] {
        let mut args = vec![command, "--spec", path];
        if command == "simulate" {
            args.extend(["--xi0", "1,4,6"]);
        }
        let output = polar(&args);
        let expected =
            format!("{path}:3:9: unclosed `[` opened here: the text ends before its `]`");
        assert_exit(&output, 3, &expected);
    }
}
