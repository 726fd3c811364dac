//! The numbers a run reports — first crossings of ‖x‖, max |u|, the hybrid switch —
//! against an independent reference: classical RK4 at a step fifty times finer, written
//! out here on the system's own law and vector fields, with each event located by
//! bisection on the size of the last fine step (so on the fine solution itself).

use approx::{assert_abs_diff_eq, assert_relative_eq};
use controller_core::simulate::{ClosedLoop, DormandPrince, Output};
use controller_core::PolarSystem;
use polar::experiments::{catalogue, Experiment, Simulation, SystemKind, XI0_OMEGA};
use systems::{SystemA, SystemB};

/// The reference step, s: RK4's error, 1e-8 at 1 ms, is ~1e-15 here.
const FINE: f64 = 2e-5;

/// ξ̇ under the original law.
fn rate(system: &dyn PolarSystem, xi: &[f64; 3]) -> [f64; 3] {
    let u = system
        .control(xi)
        .expect("the reference stays where the law is defined");
    let (g1, g2) = (system.g1(xi), system.g2(xi));
    [0, 1, 2].map(|i| g1[i] * u.u1 + g2[i] * u.u2)
}

/// One classical RK4 step of size `h`.
fn rk4(system: &dyn PolarSystem, xi: &[f64; 3], h: f64) -> [f64; 3] {
    let shifted = |k: &[f64; 3], by: f64| [0, 1, 2].map(|i| xi[i] + by * k[i]);
    let k1 = rate(system, xi);
    let k2 = rate(system, &shifted(&k1, 0.5 * h));
    let k3 = rate(system, &shifted(&k2, 0.5 * h));
    let k4 = rate(system, &shifted(&k3, h));
    [0, 1, 2].map(|i| xi[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]))
}

/// The first time `holds(ξ)` on the fine path from ξ0 within `horizon`, to 1e-13 s.
fn first_time(
    system: &dyn PolarSystem,
    xi0: [f64; 3],
    horizon: f64,
    holds: impl Fn(&[f64; 3]) -> bool,
) -> Option<f64> {
    let mut xi = xi0;
    for k in 0..(horizon / FINE).ceil() as u64 {
        let next = rk4(system, &xi, FINE);
        if holds(&next) {
            let (mut lo, mut hi) = (0.0, FINE);
            while hi - lo > 1e-13 {
                let mid = 0.5 * (lo + hi);
                if holds(&rk4(system, &xi, mid)) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(k as f64 * FINE + hi);
        }
        xi = next;
    }
    None
}

/// max |u1|, max |u2| over the fine path, and when each was reached.
fn peaks(system: &dyn PolarSystem, xi0: [f64; 3], horizon: f64) -> [(f64, f64); 2] {
    let mut xi = xi0;
    let mut peaks = [(0.0, 0.0); 2];
    for k in 0..=(horizon / FINE).round() as u64 {
        let u = system.control(&xi).unwrap();
        for (peak, value) in peaks.iter_mut().zip([u.u1.abs(), u.u2.abs()]) {
            if value > peak.1 {
                *peak = (k as f64 * FINE, value);
            }
        }
        xi = rk4(system, &xi, FINE);
    }
    peaks
}

fn error_norm_below(target: [f64; 3], threshold: f64) -> impl Fn(&[f64; 3]) -> bool {
    move |xi| {
        (0..3)
            .map(|i| (xi[i] - target[i]).powi(2))
            .sum::<f64>()
            .sqrt()
            < threshold
    }
}

fn experiment(name: &str) -> Experiment {
    catalogue()
        .into_iter()
        .find(|e| e.name == name)
        .unwrap_or_else(|| panic!("no run {name}"))
}

/// The experiment's system.
fn system(experiment: &Experiment) -> Box<dyn PolarSystem> {
    let (target, gains) = (experiment.target, experiment.gains);
    match experiment.system {
        SystemKind::A => Box::new(SystemA::new(target, gains).unwrap()),
        SystemKind::B => Box::new(SystemB::new(target, gains).unwrap()),
    }
}

#[test]
fn crossing_times_agree_with_the_reference_to_a_microsecond() {
    for name in ["A1", "B1", "B3_c0.05"] {
        let experiment = experiment(name);
        let (system, run) = (system(&experiment), experiment.run().unwrap());
        for threshold in [1e-2, 1e-3] {
            let reported = run.first_time_below(threshold).unwrap();
            let below = error_norm_below(experiment.target, threshold);
            let expected = first_time(
                &*system,
                experiment.simulation.xi0,
                experiment.simulation.horizon,
                below,
            )
            .unwrap();
            println!("{name}: ‖x‖ < {threshold:e} at {reported} s (reference {expected} s)");
            assert_abs_diff_eq!(reported, expected, epsilon = 1e-6);
        }
    }
}

#[test]
fn a_crossing_between_two_recorded_samples_is_not_reported_late() {
    let a1 = experiment("A1");
    let system = SystemA::new(a1.target, a1.gains).unwrap();
    let expected = first_time(&system, XI0_OMEGA, 15.0, error_norm_below(a1.target, 1e-3)).unwrap();
    let closed_loop = ClosedLoop::new(&system).watching(&[1e-3]);
    // recorded every second, and integrated with adaptive steps of up to 0.1 s
    for run in [
        Simulation {
            every: 1.0,
            ..a1.simulation
        }
        .run(&system),
        DormandPrince::new(1e-10, 1e-12).run(&closed_loop, XI0_OMEGA, 15.0, Output::Every(1.0)),
    ] {
        let reported = run.first_time_below(1e-3).unwrap();
        println!("A1: ‖x‖ < 1e-3 at {reported} s (reference {expected} s)");
        assert!(
            run.samples.iter().all(|s| s.t == s.t.round()),
            "samples every second"
        );
        assert_abs_diff_eq!(reported, expected, epsilon = 1e-6);
    }
}

#[test]
fn max_u_is_the_peak_between_steps() {
    for name in ["A1", "B1", "B3_c0.05"] {
        let experiment = experiment(name);
        let statistics = experiment.run().unwrap().statistics;
        let [u1, u2] = peaks(
            &*system(&experiment),
            experiment.simulation.xi0,
            experiment.simulation.horizon,
        );
        println!(
            "{name}: max |u1| = {} (reference {u1:?}), max |u2| = {} (reference {u2:?})",
            statistics.max_abs_u1, statistics.max_abs_u2
        );
        assert_relative_eq!(statistics.max_abs_u1, u1.1, max_relative = 1e-4);
        assert_relative_eq!(statistics.max_abs_u2, u2.1, max_relative = 1e-4);
    }
}

#[test]
fn b3_with_c_0_05_peaks_in_u2_at_5_ms() {
    let experiment = experiment("B3_c0.05");
    let [_, (t, peak)] = peaks(&*system(&experiment), experiment.simulation.xi0, 0.05);
    assert!((4e-3..6e-3).contains(&t), "the reference peaks at {t} s");
    let run = experiment.run().unwrap();
    let reported = run.statistics.max_abs_u2;
    assert_relative_eq!(reported, peak, max_relative = 1e-4);
    assert_abs_diff_eq!(reported, 2.21, epsilon = 5e-3);
    // the 10 ms recording grid misses it
    let recorded = run.samples.iter().map(|s| s.control.u2.abs());
    assert!(recorded.fold(0.0, f64::max) < reported - 0.05);
}

#[test]
fn the_hybrid_switch_is_located_where_rho_alpha_reaches_epsilon() {
    let experiment = experiment("B1_long_hybrid");
    let eps = experiment.simulation.hybrid.unwrap().eps_in;
    let target = experiment.target;
    let expected = first_time(
        &*system(&experiment),
        experiment.simulation.xi0,
        15.0,
        |xi| (xi[1] - target[1]).hypot(xi[2] - target[2]) < eps,
    )
    .unwrap();
    let run = experiment.run().unwrap();
    println!(
        "switch at {:?} s (reference {expected} s)",
        run.switch_times()
    );
    assert_eq!(run.switch_times().len(), 1);
    assert_abs_diff_eq!(run.switch_times()[0], expected, epsilon = 1e-7);
}

#[test]
fn a_threshold_the_run_did_not_watch_is_interpolated_between_samples() {
    let a1 = experiment("A1");
    let system = SystemA::new(a1.target, a1.gains).unwrap();
    let expected = first_time(&system, XI0_OMEGA, 15.0, error_norm_below(a1.target, 2e-3)).unwrap();
    let run = Simulation {
        every: 0.01,
        ..a1.simulation
    }
    .run(&system);
    // 2e-3 is not among the watched thresholds: log ‖x‖ is interpolated over 10 ms
    let interpolated = run.first_time_below(2e-3).unwrap();
    println!("A1: ‖x‖ < 2e-3 at {interpolated} s (reference {expected} s)");
    assert_abs_diff_eq!(interpolated, expected, epsilon = 1e-4);
    let first_recorded_below = run
        .samples
        .iter()
        .find(|s| s.error_norm() < 2e-3)
        .unwrap()
        .t;
    assert!(interpolated < first_recorded_below);
}
