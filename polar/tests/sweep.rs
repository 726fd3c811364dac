//! `polar sweep` and the library behind it, on grids small enough for a debug build.

use std::f64::consts::PI;
use std::path::PathBuf;
use std::process::Command;

use controller_core::angle::Branch;
use controller_core::hybrid::Hybrid;
use controller_core::simulate::Law;
use polar::experiments::{SystemKind, TARGET};
use polar::sweep::{sweep, Category, Grid, Outcome, Plane, Settings, Sweep};

/// The paper's settings over a 20 s horizon: long enough for the paper's region.
fn quick() -> Settings {
    Settings {
        horizon: 20.0,
        ..Settings::PAPER
    }
}

fn hybrid() -> Law {
    Law::Hybrid(Hybrid::switch(1e-3).unwrap())
}

fn run(system: SystemKind, law: Law, plane: Plane, n: usize) -> Sweep {
    sweep(system, law, &Grid::new(plane, n, TARGET), &quick(), || {}).unwrap()
}

/// A fresh directory for one test's files.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polar-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn the_papers_region_converges_under_both_laws() {
    // α(0) ∈ Ω near π/4 and ξ1(0) near the paper's 1, as in Sim A1 and B1
    for system in [SystemKind::A, SystemKind::B] {
        for law in [Law::Original, hybrid()] {
            let result = run(system, law, Plane::XI1_ALPHA, 8);
            let near_paper = result.cells.iter().filter(|c| {
                (c.alpha0 - PI / 4.0).abs() < PI / 4.0 && (0.0..2.0).contains(&c.xi0[0])
            });
            let mut count = 0;
            for cell in near_paper {
                count += 1;
                assert!(
                    matches!(cell.outcome, Outcome::Converged { .. }),
                    "{system:?} from {:?}: {:?}",
                    cell.xi0,
                    cell.outcome
                );
            }
            assert_eq!(count, 4, "two α and two ξ1 cells");
        }
    }
}

#[test]
fn system_b_is_infeasible_outside_omega_and_its_opposite() {
    let result = run(SystemKind::B, Law::Original, Plane::XI1_ALPHA, 8);
    let omega = SystemKind::B.omega();
    for cell in &result.cells {
        let neither = omega.branch(cell.alpha0).is_none();
        let wrong_sign = cell.xi0[0] <= 0.0;
        let infeasible = cell.outcome.category() == Category::Infeasible;
        assert_eq!(infeasible, neither || wrong_sign, "{:?}", cell.xi0);
    }
    let report = result.report();
    assert_eq!(report.infeasible_by_reason["alpha_outside_domain"], 4 * 7);
    assert_eq!(report.infeasible_by_reason["sign_condition"], 8);
}

#[test]
fn the_xi2_xi3_plane_reaches_the_papers_both_branches() {
    let result = run(SystemKind::A, Law::Original, Plane::XI2_XI3, 4);
    let omega = SystemKind::A.omega();
    let branches: Vec<_> = result
        .cells
        .iter()
        .map(|c| omega.branch(c.alpha0))
        .collect();
    assert!(branches.contains(&Some(Branch::Omega)));
    assert!(branches.contains(&Some(Branch::Opposite)));
    assert!(result.cells.iter().all(|c| c.xi0[0] == 1.0));
}

#[test]
fn the_heat_map_and_the_report_are_written() {
    let dir = scratch("library");
    let result = run(SystemKind::B, hybrid(), Plane::XI1_ALPHA, 8);
    let svg = dir.join("B_hybrid.svg");
    polar::plot::heatmap(&svg, &result, 5.0..20.0).unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"));
    for label in [
        "ξ1(0)",
        "α(0) [rad]",
        "not converged",
        "infeasible at t = 0",
        "π/2",
    ] {
        assert!(text.contains(label), "{label}");
    }
    let json = serde_json::to_value(result.report()).unwrap();
    assert_eq!(json["law"], "hybrid");
    assert_eq!(json["grid"]["resolution"], 8);
    assert!(json["goal"].as_str().unwrap().contains("‖x*‖ ≤ ε"));
    assert_eq!(
        json["failures"]["alpha0_to_boundary"]
            .as_array()
            .unwrap()
            .len(),
        5
    );
}

#[test]
fn polar_sweep_runs_end_to_end() {
    let dir = scratch("cli");
    let output = Command::new(env!("CARGO_BIN_EXE_polar"))
        .args(["sweep", "--resolution", "6", "--out"])
        .arg(&dir)
        .output()
        .expect("polar runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(stdout.contains("| B | hybrid |"), "{stdout}");
    assert!(stderr.contains("System A, original law: 36/36"), "{stderr}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sweep.json")).unwrap()).unwrap();
    let sweeps = json["sweeps"].as_array().unwrap();
    assert_eq!(sweeps.len(), 4);
    for report in sweeps {
        let stem = format!(
            "{}_{}",
            report["system"].as_str().unwrap(),
            report["law"].as_str().unwrap()
        );
        assert!(dir.join(format!("{stem}.svg")).exists(), "{stem}");
        // the CSV's rows, tallied by category, are the JSON's counts
        let csv = std::fs::read_to_string(dir.join(format!("{stem}.csv"))).unwrap();
        let mut tally = std::collections::BTreeMap::<String, u64>::new();
        for row in csv.lines().skip(1) {
            *tally
                .entry(row.split(',').nth(7).unwrap().to_owned())
                .or_default() += 1;
        }
        let counts = report["counts"].as_object().unwrap();
        for (category, count) in counts {
            let rows = tally.get(category).copied().unwrap_or(0);
            assert_eq!(rows, count.as_u64().unwrap(), "{stem}: {category}");
        }
    }
    assert!(json["wall_time_s"].as_f64().unwrap() > 0.0);
}

#[test]
fn polar_sweep_on_one_thread_quietly() {
    let dir = scratch("cli-jobs");
    let output = Command::new(env!("CARGO_BIN_EXE_polar"))
        .args([
            "sweep",
            "--resolution",
            "3",
            "--jobs",
            "1",
            "--quiet",
            "--out",
        ])
        .arg(&dir)
        .output()
        .expect("polar runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stderr}");
    assert_eq!(stderr, "", "--quiet prints no progress");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(json["threads"], 1);
}

/// System B read from polar/specs, derived and interpreted at run time.
fn declared_system_b() -> polar::declared::Declared {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/system_b.polar");
    let law = polar::declared::parse(&std::fs::read_to_string(path).unwrap(), path).unwrap();
    polar::declared::Declared::new(law, TARGET, Settings::PAPER.gains).unwrap()
}

#[test]
fn a_declared_system_sweeps_as_the_compiled_one() {
    let grid = Grid::new(
        Plane::Xi2Xi3 {
            xi1: 1.0,
            half_width: 4.0,
        },
        7,
        TARGET,
    );
    for law in [Law::Original, hybrid()] {
        let compiled = sweep(SystemKind::B, law, &grid, &quick(), || {}).unwrap();
        let declared = declared_system_b();
        let interpreted =
            polar::sweep::sweep_system(&declared, "SystemB", law, &grid, &quick(), || {});
        assert_eq!(interpreted.system, "SystemB");
        assert_eq!(interpreted.omega, compiled.omega);
        for (c, d) in compiled.cells.iter().zip(&interpreted.cells) {
            assert_eq!(c.outcome.category(), d.outcome.category(), "at {:?}", c.xi0);
            if let (Outcome::Converged { t: tc }, Outcome::Converged { t: td }) =
                (&c.outcome, &d.outcome)
            {
                approx::assert_abs_diff_eq!(*tc, *td, epsilon = 1e-6);
            }
        }
    }
}

#[test]
fn sweep_takes_a_declaration_from_a_file() {
    let dir = scratch("spec");
    let spec = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/system_a.polar");
    let output = Command::new(env!("CARGO_BIN_EXE_polar"))
        .args([
            "sweep",
            "--spec",
            spec,
            "--resolution",
            "4",
            "--horizon",
            "5",
            "--quiet",
            "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sweep.json")).unwrap()).unwrap();
    let systems: Vec<&str> = json["sweeps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["system"].as_str().unwrap())
        .collect();
    assert_eq!(systems, ["SystemA", "SystemA"]);
    assert!(dir.join("SystemA_original.svg").exists() && dir.join("SystemA_hybrid.csv").exists());
}
