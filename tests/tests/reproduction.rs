//! The paper's Section 5.3, run by run: each outcome asserted against what the paper
//! claims (and, for the long run, against what we found about precision).

use std::collections::HashMap;
use std::sync::OnceLock;

use approx::{abs_diff_eq, assert_abs_diff_eq, relative_eq};

use controller_core::angle::ominus;
use controller_core::linear::{jacobian, Linearization};
use controller_core::simulate::Trajectory;
use controller_core::{Gains, PolarSystem};
use polar::experiments::{catalogue, SystemKind, TARGET};
use polar::summary::{summarize, RunSummary};
use systems::{SystemA, SystemB};

/// Every run of the catalogue, simulated once for all tests.
fn runs() -> &'static HashMap<String, (Trajectory, RunSummary)> {
    static RUNS: OnceLock<HashMap<String, (Trajectory, RunSummary)>> = OnceLock::new();
    RUNS.get_or_init(|| {
        catalogue()
            .into_iter()
            .map(|experiment| {
                let run = experiment.run().expect("the paper's runs are feasible");
                let omega = match experiment.system {
                    SystemKind::A => SystemA::OMEGA,
                    SystemKind::B => SystemB::OMEGA,
                };
                let summary = summarize(&experiment, omega, &run);
                (experiment.name, (run, summary))
            })
            .collect()
    })
}

fn run(name: &str) -> &'static (Trajectory, RunSummary) {
    runs().get(name).unwrap_or_else(|| panic!("no run {name}"))
}

#[test]
fn every_run_completes() {
    for (name, (trajectory, _)) in runs() {
        assert!(
            trajectory.stopped.is_none(),
            "{name}: {:?}",
            trajectory.stopped
        );
    }
}

#[test]
fn the_basic_runs_reach_1e_5_by_15_s() {
    for name in ["A1", "A2", "B1", "B2"] {
        let summary = &run(name).1;
        let at_15 = summary.norm_x_at["15"].unwrap();
        assert!(at_15 < 1e-5, "{name}: ‖x(15)‖ = {at_15:e}");
        // the slowest closed-loop root is −1 for the paper's gains, so 1e-6 comes a little
        // after 15 s (the log panels of Figs 2–5 end near 1e-6)
        let below = summary.first_time_below["1e-6"];
        assert!(below.is_none(), "{name}: below 1e-6 already at {below:?}");
    }
}

#[test]
fn the_decay_rate_is_the_slowest_root_and_1e_6_comes_after_15_s() {
    // λ = −1, −2 for the paper's gains: asymptotically ‖x‖ ∝ e^(−t)
    for name in ["A1", "A2", "B1", "B2"] {
        let norm = &run(name).1.norm_x_at;
        let rate = (norm["10"].unwrap() / norm["15"].unwrap()).ln() / 5.0;
        assert!(
            abs_diff_eq!(rate, 1.0, epsilon = 0.02),
            "{name}: decay rate {rate}"
        );
    }
    let mut a1 = catalogue().into_iter().find(|e| e.name == "A1").unwrap();
    a1.simulation.horizon = 20.0;
    let crossing = a1.run().unwrap().first_time_below(1e-6).unwrap();
    assert!(
        (15.0..16.0).contains(&crossing),
        "A1 reaches 1e-6 at {crossing} s"
    );
}

#[test]
fn alpha_stays_in_its_interval_and_alpha_minus_beta_settles() {
    for (name, set, limit) in [
        ("A1", "Omega", 0.0),
        ("B1", "Omega", 0.0),
        ("A2", "Omega'", std::f64::consts::PI),
        ("B2", "Omega'", std::f64::consts::PI),
    ] {
        let summary = &run(name).1;
        assert_eq!(summary.alpha_set, set, "{name}");
        let end = summary.final_alpha_minus_beta.unwrap();
        // |α ⊖ β| = limit, up to a turn
        assert!(
            abs_diff_eq!(ominus(end.abs(), limit), 0.0, epsilon = 1e-3),
            "{name}: α ⊖ β = {end}"
        );
    }
}

#[test]
fn controls_are_bounded_and_decay() {
    for name in ["A1", "A2", "B1", "B2"] {
        let (trajectory, summary) = run(name);
        let last = trajectory.last().unwrap().control;
        assert!(
            summary.max_abs_u1 < 20.0 && summary.max_abs_u2 < 20.0,
            "{name}: {summary:?}"
        );
        assert!(
            last.u1.abs() < 1e-4 * summary.max_abs_u1,
            "{name}: u1(15) = {}",
            last.u1
        );
        assert!(
            last.u2.abs() < 1e-4 * summary.max_abs_u2,
            "{name}: u2(15) = {}",
            last.u2
        );
    }
}

#[test]
fn a_larger_m_is_slightly_slower() {
    let norm = |name: &str| run(name).1.norm_x_at["15"].unwrap();
    assert!(norm("A3_m1") < norm("A1") && norm("A1") < norm("A3_m9"));
    assert!(norm("A3_m9") < 3.0 * norm("A3_m1"), "only slightly");
}

#[test]
fn small_c_oscillates_and_large_c_does_not() {
    let changes = |name: &str| run(name).1.x1_sign_changes;
    assert!(
        changes("B3_c0.05") >= 10,
        "c = 0.05: {} sign changes of x1",
        changes("B3_c0.05")
    );
    assert_eq!(changes("B3_c1"), 0, "c = 1");
    assert_eq!(changes("B3_c2"), 0, "c = 2");
    // c = 0.5 crosses once (an overshoot of x1 at ~2.9 s), without oscillating
    assert!(changes("B1") <= 1, "c = 0.5: {}", changes("B1"));
    // and u spikes for c = 0.05
    assert!(run("B3_c0.05").1.max_abs_u1 > 5.0 * run("B1").1.max_abs_u1);
    // and c = 1 is slower than c = 0.5
    assert!(run("B3_c1").1.norm_x_at["15"] > run("B1").1.norm_x_at["15"]);
}

#[test]
fn the_hybrid_long_run_switches_once_and_x1_converges() {
    let (trajectory, summary) = run("B1_long_hybrid");
    assert_eq!(summary.switches, 1, "{:?}", trajectory.switch_times());
    let switch = summary.switch_time.unwrap();
    assert!(
        (5.0..15.0).contains(&switch),
        "switch at {switch} s (paper: after ~10 s)"
    );
    let last = trajectory.last().unwrap();
    assert!(last.rho_alpha <= 1e-3, "‖x*‖ = {}", last.rho_alpha);
    assert!(last.x[0].abs() < 1e-12, "x1(60) = {}", last.x[0]);
}

#[test]
fn the_long_original_run_destabilises_in_xi_but_not_in_x() {
    let (in_xi, _) = run("B1_long_original");
    let (in_x, _) = run("B1_long_original_error");
    let norm = |t: &Trajectory, time: f64| t.at(time).unwrap().error_norm();
    // both agree while ρα is large against the rounding of ξ
    assert_abs_diff_eq!(norm(in_xi, 15.0) / norm(in_x, 15.0), 1.0, epsilon = 0.05);
    // carrying ξ: the error grows again after ~18 s, to order one
    let minimum = in_xi
        .samples
        .iter()
        .map(controller_core::simulate::Sample::error_norm)
        .fold(f64::INFINITY, f64::min);
    assert!(minimum > 1e-8, "min ‖x‖ = {minimum:e}");
    assert!(
        norm(in_xi, 60.0) > 1e-2,
        "‖x(60)‖ = {:e}",
        norm(in_xi, 60.0)
    );
    // carrying x: it keeps converging to the rounding of ξd itself
    assert!(
        norm(in_x, 30.0) < 1e-11 && norm(in_x, 60.0) < 1e-13,
        "{:e}",
        norm(in_x, 60.0)
    );
}

/// The numerical Jacobian of the closed-loop angle dynamics at α = β = β0 against H.
fn assert_jacobian_matches<S: PolarSystem>(system: &S) {
    let beta0 = system.beta0();
    let numeric = jacobian(system, beta0, beta0);
    let linear = Linearization::of(&system.gains());
    // entrywise, to 1e-5 relative (absolute below magnitude one)
    assert!(
        relative_eq!(numeric, linear.h, epsilon = 1e-5, max_relative = 1e-5),
        "{}: J = {numeric}, H = {}",
        system.name(),
        linear.h
    );
    let eigenvalues = controller_core::linear::eigenvalues(&numeric);
    let Gains { k1, k2, c, .. } = system.gains();
    for z in eigenvalues {
        // a root of λ² + k1 λ + k2²/c
        let (re, im) = (
            z.re * z.re - z.im * z.im + k1 * z.re + k2 * k2 / c,
            2.0 * z.re * z.im + k1 * z.im,
        );
        assert!(re.hypot(im) < 1e-5, "{}: {z:?}", system.name());
    }
}

#[test]
fn the_jacobian_at_the_converged_point_is_h() {
    for gains in [
        Gains::PAPER,
        Gains {
            c: 0.05,
            ..Gains::PAPER
        },
        Gains {
            k1: 1.0,
            k2: 2.0,
            m: 5,
            c: 1.5,
        },
    ] {
        assert_jacobian_matches(&SystemA::new(TARGET, gains).unwrap());
        assert_jacobian_matches(&SystemB::new(TARGET, gains).unwrap());
    }
}
