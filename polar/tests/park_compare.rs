//! `polar park --compare --json`: every law's rows; the Park–Kuipers rows against the law
//! integrated here afresh from the paper's formulas as Nav2 composes them, and the
//! textbook rows against PythonRobotics' `move_to_pose` as it steps, written here from
//! its published equations.

use std::process::Command;

use approx::assert_relative_eq;
use serde_json::Value;

const LAWS: [&str; 7] = [
    "polar-chained",
    "polar-direct",
    "polar-circle",
    "aicardi",
    "textbook",
    "vfo",
    "park-kuipers",
];

/// The rows of one run of the command, its files in a directory named for `test`.
fn rows(test: &str) -> Vec<Value> {
    compare_json(test, &[]).1
}

/// `polar park --compare` with `args` and `--json`, in a directory named for `test`:
/// what it printed, and every row it wrote.
fn compare_json(test: &str, args: &[&str]) -> (String, Vec<Value>) {
    let dir = std::env::temp_dir().join(format!("polar-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("rows.json");
    let output = Command::new(env!("CARGO_BIN_EXE_polar"))
        .args(["park", "--compare"])
        .args(args)
        .arg("--out")
        .arg(&dir)
        .arg("--json")
        .arg(&json)
        .output()
        .expect("polar runs");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let value: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    (stdout, value["rows"].as_array().unwrap().clone())
}

/// The unicycle under Park and Kuipers' law with Nav2's defaults, RK4 at 1 ms for 60 s
/// from `from` to `to` (x, y, θ): (time to within 1e-3 for good, path length).
fn park_kuipers_reference(from: [f64; 3], to: [f64; 3]) -> (f64, f64) {
    let (k_phi, k_delta, beta, lambda) = (2.0, 1.0, 0.4, 2.0);
    let (v_max, w_max, slowdown) = (0.5, 1.0, 1.5);
    let wrap = |a: f64| {
        (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
    };
    let law = |[x, y, theta]: [f64; 3]| -> (f64, f64) {
        let (dx, dy) = (to[0] - x, to[1] - y);
        let r = dx.hypot(dy);
        let sight = (-dy).atan2(dx); // Nav2's line_of_sight
        let (phi, delta) = (wrap(to[2] + sight), wrap(theta + sight));
        let kappa = -1.0 / r
            * (k_delta * (delta - (-k_phi * phi).atan())
                + (1.0 + k_phi / (1.0 + (k_phi * phi).powi(2))) * delta.sin());
        let v = (v_max / (1.0 + beta * kappa.abs().powf(lambda)))
            .min(v_max * r / slowdown)
            .clamp(0.0, v_max);
        let w = (kappa * v).clamp(-w_max, w_max);
        (if kappa != 0.0 { w / kappa } else { v }, w)
    };
    let rate = |q: [f64; 3]| {
        let (v, w) = law(q);
        ([v * q[2].cos(), v * q[2].sin(), w], v)
    };
    let (dt, mut q, mut t) = (1e-3, from, 0.0);
    let (mut path, mut settled, mut last_v) = (0.0, None, law(from).0);
    while t < 60.0 - 1e-9 {
        let (k1, _) = rate(q);
        let at = |k: [f64; 3], h: f64| [0, 1, 2].map(|i| q[i] + h * k[i]);
        let (k2, _) = rate(at(k1, dt / 2.0));
        let (k3, _) = rate(at(k2, dt / 2.0));
        let (k4, _) = rate(at(k3, dt));
        q = [0, 1, 2].map(|i| q[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        t += dt;
        let v = law(q).0;
        path += 0.5 * (last_v.abs() + v.abs()) * dt;
        last_v = v;
        let error = (q[0] - to[0])
            .abs()
            .max((q[1] - to[1]).abs())
            .max(wrap(q[2] - to[2]).abs());
        match (error <= 1e-3, settled) {
            (true, None) => settled = Some(t),
            (false, _) => settled = None,
            _ => {}
        }
    }
    (settled.expect("settles within 60 s"), path)
}

/// PythonRobotics' `move_to_pose` at Siegwart's gains, as it steps: ρ, α = bearing − θ and
/// β = θd − θ − α (each wrapped), α and β taken from the robot's back when |α| > π/2 and
/// v then negated, at every step; v = kρ ρ, ω = kα α − kβ β with its positive kβ (1.5,
/// Siegwart's −1.5); θ advanced first, then x and y along the new θ, at 1 ms.
/// (The time it first comes within 1e-3 of the pose, the path up to then.) Once ρ is
/// rounding noise its bearing is too and this law's heading drifts off again; the
/// comparison's law keeps the direction chosen at the start and stays.
fn move_to_pose_reference(from: [f64; 3], to: [f64; 3]) -> (f64, f64) {
    let (k_rho, k_alpha, k_beta) = (3.0, 8.0, 1.5);
    let wrap = |a: f64| {
        (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
    };
    let dt = 1e-3;
    let ([mut x, mut y, mut theta], mut path) = (from, 0.0);
    for step in 0..60_000 {
        let error = (x - to[0])
            .abs()
            .max((y - to[1]).abs())
            .max(wrap(theta - to[2]).abs());
        if error <= 1e-3 {
            return (f64::from(step) * dt, path);
        }
        let (dx, dy) = (to[0] - x, to[1] - y);
        let rho = dx.hypot(dy);
        let mut alpha = wrap(dy.atan2(dx) - theta);
        let mut v = k_rho * rho;
        if alpha.abs() > std::f64::consts::FRAC_PI_2 {
            alpha = wrap((-dy).atan2(-dx) - theta);
            v = -v;
        }
        let beta = wrap(to[2] - theta - alpha);
        theta += (k_alpha * alpha - k_beta * beta) * dt;
        let (nx, ny) = (x + v * theta.cos() * dt, y + v * theta.sin() * dt);
        path += (nx - x).hypot(ny - y);
        (x, y) = (nx, ny);
    }
    panic!("move_to_pose from {from:?} to {to:?} not within 1e-3 in 60 s");
}

#[test]
fn textbook_rows_are_pythonrobotics_move_to_pose() {
    // the bound is 1 %; both agree within 0.2 % (docs/robot.md)
    let rows = rows("textbook");
    let textbook: Vec<&Value> = (rows.iter())
        .filter(|r| r["law"] == "textbook" && r["limits"].is_null() && r["tuned"] == false)
        .collect();
    assert_eq!(textbook.len(), 4);
    for row in textbook {
        let pose = |key: &str| -> [f64; 3] { serde_json::from_value(row[key].clone()).unwrap() };
        let (time, path) = move_to_pose_reference(pose("from"), pose("to"));
        assert_relative_eq!(
            row["time_to_1e-3"].as_f64().unwrap(),
            time,
            max_relative = 0.002
        );
        assert_relative_eq!(row["path"].as_f64().unwrap(), path, max_relative = 0.002);
    }
}

#[test]
fn every_law_has_a_row_per_manoeuvre_unlimited_and_limited() {
    let rows = rows("rows");
    for law in LAWS {
        let of_law: Vec<&Value> = rows.iter().filter(|r| r["law"] == law).collect();
        assert_eq!(of_law.len(), 8, "{law}");
        let limited = of_law
            .iter()
            .filter(|r| r["limits"] == serde_json::json!([1.0, 1.0]));
        assert_eq!(limited.count(), 4, "{law}");
        assert_eq!(
            of_law.iter().filter(|r| r["limits"].is_null()).count(),
            4,
            "{law}"
        );
        for row in of_law {
            for key in [
                "from",
                "to",
                "gains",
                "tuned",
                "time_to_1e-3",
                "path",
                "max_v",
                "max_omega",
                "effort",
                "final_error",
            ] {
                assert!(row.get(key).is_some(), "{law}: no {key}");
            }
        }
    }
}

#[test]
fn park_kuipers_rows_are_the_law_integrated_afresh() {
    let rows = rows("park-kuipers");
    let manoeuvres = [
        ([3.0, 2.0, 0.0], [0.0, 0.0, 0.0]),
        ([0.0, 0.0, 0.0], [2.0, 1.0, 0.5]),
        ([-1.0, 3.0, 1.2], [1.5, 0.0, 0.0]),
        ([0.0, 0.0, 3.0], [-2.0, 1.0, -2.6]),
    ];
    for (from, to) in manoeuvres {
        let row = rows
            .iter()
            .find(|r| {
                r["law"] == "park-kuipers"
                    && r["limits"].is_null()
                    && r["from"] == serde_json::json!(from)
                    && r["to"] == serde_json::json!(to)
            })
            .expect("the manoeuvre's row");
        let (time, path) = park_kuipers_reference(from, to);
        let measured = (
            row["time_to_1e-3"].as_f64().unwrap(),
            row["path"].as_f64().unwrap(),
        );
        assert_relative_eq!(measured.0, time, max_relative = 0.01);
        assert_relative_eq!(measured.1, path, max_relative = 0.01);
        assert!(row["max_v"].as_f64().unwrap() <= 0.5 + 1e-12);
        assert!(row["max_omega"].as_f64().unwrap() <= 1.0 + 1e-12);
    }
}

#[test]
fn tune_adds_a_row_per_law_and_manoeuvre_at_stable_tuned_gains() {
    let (stdout, rows) = compare_json("tune", &["--tune", "--iterations", "2", "--horizon", "5"]);
    assert!(
        stdout.contains("| law | J untuned | J tuned | iterations | tuned gains |"),
        "{stdout}"
    );
    let tuned: Vec<&Value> = rows.iter().filter(|r| r["tuned"] == true).collect();
    assert_eq!(tuned.len(), 4 * LAWS.len());
    for row in tuned {
        assert_eq!(row["limits"], serde_json::json!([1.0, 1.0]));
        let gain = |name: &str| row["gains"][name].as_f64().unwrap();
        match row["law"].as_str().unwrap() {
            "textbook" => {
                let (k_rho, k_alpha, k_beta) = (gain("k_rho"), gain("k_alpha"), gain("k_beta"));
                assert!(k_rho > 0.0 && k_beta < 0.0 && k_alpha > k_rho, "{row}");
                assert!(k_alpha + 5.0 / 3.0 * k_beta - 2.0 / std::f64::consts::PI * k_rho > 0.0);
            }
            "vfo" => {
                assert!(gain("k_a") > gain("k_p") && (0.0..gain("k_p")).contains(&gain("eta")));
            }
            "park-kuipers" => assert!(gain("k_phi") > 0.0 && gain("k_delta") > 0.0),
            "aicardi" => assert!(gain("gamma") > 0.0 && gain("h") > 0.0 && gain("k") > 0.0),
            _ => {
                assert!(
                    gain("k1") > 0.0 && gain("k2") > 0.0 && gain("c") > 0.0 && gain("m") == 3.0
                );
            }
        }
    }
}

#[test]
fn robustness_adds_a_row_per_law_manoeuvre_and_perturbation() {
    let (stdout, all) = compare_json(
        "robustness",
        &[
            "--robustness",
            "--runs",
            "2",
            "--iterations",
            "1",
            "--horizon",
            "4",
        ],
    );
    assert!(
        stdout.contains("| law | perturbation | runs | success |"),
        "{stdout}"
    );
    let rows: Vec<&Value> = all
        .iter()
        .filter(|r| r.get("perturbation").is_some())
        .collect();
    assert_eq!(rows.len(), LAWS.len() * 4 * 5);
    for row in &rows {
        let runs = row["runs"].as_u64().unwrap();
        // a gain error is the same for every seed: one run
        let expected = if row["perturbation"].as_str().unwrap().starts_with("gain") {
            1
        } else {
            2
        };
        assert_eq!(runs, expected, "{row}");
        let rate = row["success_rate"].as_f64().unwrap();
        assert!(
            (0.0..=1.0).contains(&rate) && (rate * runs as f64).fract() == 0.0,
            "{row}"
        );
        assert_eq!(row["tuned"], true);
    }
    let perturbations: std::collections::BTreeSet<&str> = rows
        .iter()
        .map(|r| r["perturbation"].as_str().unwrap())
        .collect();
    assert_eq!(
        perturbations.into_iter().collect::<Vec<_>>(),
        ["delay", "gain-0.9", "gain-1.1", "hold", "noise"]
    );
}

/// `polar park --compare` with `args`, a horizon of 4 s, its figures in `dir`.
fn short_compare(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_polar"))
        .args(["park", "--compare", "--horizon", "4", "--out"])
        .arg(dir)
        .args(args)
        .output()
        .expect("polar runs")
}

#[test]
fn tuned_gains_are_read_back_from_an_earlier_json() {
    let dir = std::env::temp_dir().join(format!("polar-tuned-gains-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (first, second) = (dir.join("first.json"), dir.join("second.json"));
    let path = |p: &std::path::Path| p.to_str().unwrap().to_owned();
    let tuned = short_compare(
        &dir,
        &["--tune", "--iterations", "2", "--json", &path(&first)],
    );
    assert!(
        tuned.status.success(),
        "{}",
        String::from_utf8_lossy(&tuned.stderr)
    );
    let again = short_compare(
        &dir,
        &["--tuned-gains", &path(&first), "--json", &path(&second)],
    );
    assert!(
        again.status.success(),
        "{}",
        String::from_utf8_lossy(&again.stderr)
    );
    assert!(String::from_utf8_lossy(&again.stdout).contains("(gains read from"));
    let tuned_rows = |file: &std::path::Path| -> Vec<Value> {
        let value: Value = serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
        value["rows"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|row| row["tuned"] == true)
            .cloned()
            .collect()
    };
    let (before, after) = (tuned_rows(&first), tuned_rows(&second));
    assert_eq!(before.len(), LAWS.len() * 4);
    // the same gains, so the same runs: every measure equal
    assert_eq!(before, after);

    // a file without one law's tuned rows, and one whose gains break a condition
    let mut rows = tuned_rows(&first);
    rows.retain(|row| row["law"] != "vfo");
    let missing = dir.join("missing.json");
    std::fs::write(&missing, serde_json::json!({ "rows": rows }).to_string()).unwrap();
    let refused = short_compare(&dir, &["--tuned-gains", &path(&missing)]);
    assert_eq!(refused.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("no tuned row of law vfo"));
    let mut rows = tuned_rows(&first);
    for row in rows.iter_mut().filter(|row| row["law"] == "textbook") {
        row["gains"]["k_beta"] = serde_json::json!(1.0);
    }
    let unstable = dir.join("unstable.json");
    std::fs::write(&unstable, serde_json::json!({ "rows": rows }).to_string()).unwrap();
    let refused = short_compare(&dir, &["--tuned-gains", &path(&unstable)]);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(refused.status.code(), Some(3));
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("the tuned gains of textbook: k_rho = ") && stderr.contains("stability"),
        "{stderr}"
    );
}
