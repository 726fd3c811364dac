//! Sampled-data control through a zero-order hold, against an independent reference
//! (a loop over the sampling instants with RK4 fifty times finer inside each hold), with
//! input limits, the hybrid law and measurement noise.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use controller_core::hybrid::Hybrid;
use controller_core::simulate::{ClosedLoop, Coordinates, Hold, Output, Rk4, Trajectory};
use controller_core::{Gains, Limits, PolarSystem};
use polar::experiments::{Experiment, Simulation, SystemKind, XI0_OMEGA};
use polar::summary::{summarize, NORM_TIMES};
use systems::{SystemA, SystemB};
use workspace_tests::reference::{error_norms_at, Setting};
use workspace_tests::TARGET;

/// The reference's largest step inside a hold, s.
const FINE: f64 = 2e-5;

/// Sim A1 or B1 as `polar simulate` runs it by default (RK4 at 1 ms, x integrated),
/// sampled every `period` within `limits`.
fn sampled(system: SystemKind, period: f64, limits: Option<(f64, f64)>) -> Experiment {
    Experiment::paper("sampled", "", system, XI0_OMEGA).simulated(Simulation {
        hold: Some(Hold::new(period).unwrap()),
        limits: limits.map(|(l1, l2)| Limits::new(l1, l2).unwrap()),
        coordinates: Coordinates::Error,
        ..Simulation::paper(XI0_OMEGA)
    })
}

fn system(kind: SystemKind) -> Box<dyn PolarSystem> {
    match kind {
        SystemKind::A => Box::new(SystemA::new(TARGET, Gains::PAPER).unwrap()),
        SystemKind::B => Box::new(SystemB::new(TARGET, Gains::PAPER).unwrap()),
    }
}

/// The largest relative difference of the summary's ‖x‖ at 5, 10 and 15 s from the
/// reference's.
fn largest_relative_error(kind: SystemKind, period: f64, limits: Option<(f64, f64)>) -> f64 {
    let experiment = sampled(kind, period, limits);
    let trajectory = experiment.run().unwrap();
    assert!(trajectory.stopped.is_none(), "{:?}", trajectory.stopped);
    let summary = summarize(&experiment, SystemA::OMEGA, &trajectory);
    let setting = Setting {
        limits,
        period: Some(period),
        step: FINE,
    };
    let reference = error_norms_at(&*system(kind), XI0_OMEGA, &setting, &NORM_TIMES);
    NORM_TIMES
        .iter()
        .zip(reference)
        .map(|(t, expected)| {
            let reported = summary.norm_x_at[&format!("{t}")].unwrap();
            ((reported - expected) / expected).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn sampled_runs_match_an_independent_zero_order_hold() {
    for kind in [SystemKind::A, SystemKind::B] {
        for period in [1e-3, 1.5e-3, 0.05, 0.2] {
            let error = largest_relative_error(kind, period, None);
            println!("{kind:?}1, T = {period} s: ‖x‖ at 5, 10, 15 s within {error:e} relative");
            // with long holds ‖x(15)‖ is ill-conditioned: the loop amplifies the law's
            // rounding (β = atan ξ1 holds x1 only to ulp(ξd1)/|x1|) until two references
            // at steps 1e-4 and 2e-5 differ by 1e-6 themselves
            let tolerance = if period > 0.1 { 1e-5 } else { 1e-6 };
            assert!(error < tolerance, "{kind:?}1, T = {period} s: {error:e}");
        }
    }
}

#[test]
fn sampled_and_limited_runs_match_the_reference() {
    for kind in [SystemKind::A, SystemKind::B] {
        for period in [0.01, 0.05] {
            let error = largest_relative_error(kind, period, Some((1.0, 0.5)));
            println!("{kind:?}1, T = {period} s, limited: within {error:e} relative");
            assert!(error < 1e-6, "{kind:?}1, T = {period} s: {error:e}");
        }
    }
}

/// The recorded controls, one list per hold [t_k, t_k + T), of a run recording every step.
fn controls_per_hold(run: &Trajectory, period: f64) -> Vec<Vec<[f64; 2]>> {
    let mut holds: Vec<Vec<[f64; 2]>> = Vec::new();
    for sample in &run.samples {
        let k = (sample.t / period + 1e-9).floor() as usize;
        holds.resize(holds.len().max(k + 1), Vec::new());
        holds[k].push([sample.control.u1, sample.control.u2]);
    }
    holds
}

#[test]
fn the_control_is_held_between_samples_and_max_u_is_over_the_held_values() {
    let b = SystemB::new(TARGET, Gains::PAPER).unwrap();
    let period = 0.0125;
    let closed_loop = ClosedLoop::new(&b).with_hold(Hold::new(period).unwrap());
    let run = Rk4 { dt: 1e-3 }.run(&closed_loop, XI0_OMEGA, 3.0, Output::Steps);
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    // 1 ms divides 12.5 ms into 13 steps of 0.96 ms
    assert_eq!(run.steps, 240 * 13);
    let holds = controls_per_hold(&run, period);
    assert_eq!(holds.len(), 241);
    for (k, hold) in holds.iter().enumerate() {
        assert!(hold.iter().all(|u| u == &hold[0]), "hold {k}: {hold:?}");
    }
    // each held value is the law at the state of its sampling instant
    for sample in run.samples.iter().step_by(13) {
        assert_eq!(
            sample.control,
            b.control(&sample.xi).unwrap(),
            "t = {}",
            sample.t
        );
    }
    let held = holds.iter().map(|hold| hold[0]);
    let [u1, u2] = held.fold([0.0f64; 2], |m, u| {
        [m[0].max(u[0].abs()), m[1].max(u[1].abs())]
    });
    assert_eq!(
        [run.statistics.max_abs_u1, run.statistics.max_abs_u2],
        [u1, u2]
    );
}

#[test]
fn a_crossing_is_located_inside_a_hold() {
    let (period, threshold) = (0.2, 1e-2);
    let run = sampled(SystemKind::B, period, None).run().unwrap();
    let reported = run.first_time_below(threshold).unwrap();
    // the reference on a 1 ms grid, log ‖x‖ interpolated between its two points around it
    let times: Vec<f64> = (1..=15_000).map(|k| f64::from(k) * 1e-3).collect();
    let setting = Setting {
        limits: None,
        period: Some(period),
        step: FINE,
    };
    let norms = error_norms_at(&*system(SystemKind::B), XI0_OMEGA, &setting, &times);
    let i = norms.iter().position(|&n| n < threshold).unwrap();
    let (a, b) = (norms[i - 1].ln(), norms[i].ln());
    let expected = times[i - 1] + (a - threshold.ln()) / (a - b) * 1e-3;
    println!("B1, T = {period} s: ‖x‖ < {threshold:e} at {reported} s (reference {expected} s)");
    assert!(
        (reported / period).fract() > 1e-3,
        "not at a sampling instant"
    );
    assert_abs_diff_eq!(reported, expected, epsilon = 1e-6);
}

#[test]
fn the_hybrid_mode_is_decided_at_the_sampling_instants() {
    let b = SystemB::new(TARGET, Gains::PAPER).unwrap();
    let period = 0.05;
    let closed_loop = ClosedLoop::new(&b)
        .in_coordinates(Coordinates::Error)
        .with_hybrid(Hybrid::switch(1e-3).unwrap())
        .with_hold(Hold::new(period).unwrap());
    let run = Rk4 { dt: 1e-3 }.run(&closed_loop, XI0_OMEGA, 30.0, Output::Every(0.01));
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    let switches = run.switch_times();
    println!("B1 hybrid, T = {period} s: switches at {switches:?}");
    assert_eq!(switches.len(), 1);
    let k = switches[0] / period;
    assert_relative_eq!(k, k.round(), max_relative = 1e-12);
    // the first sample at which ρα < ε
    let at_switch = run.at(switches[0]).unwrap();
    assert!(at_switch.rho_alpha < 1e-3);
    let before = run.at(switches[0] - period).unwrap();
    assert!(
        before.rho_alpha >= 1e-3,
        "ρα = {} a sample earlier",
        before.rho_alpha
    );
    // then x1 → 0 under the held local law, x* still
    let last = run.last().unwrap();
    assert!(last.x[0].abs() < 1e-6, "x1(30) = {}", last.x[0]);
    assert_abs_diff_eq!(last.rho_alpha, at_switch.rho_alpha, epsilon = 1e-15);
}

#[test]
fn under_noise_the_measurement_is_drawn_once_per_sample() {
    let b = SystemB::new(TARGET, Gains::PAPER).unwrap();
    let period = 0.01;
    let closed_loop = ClosedLoop::new(&b)
        .with_noise(1e-3, 5)
        .with_hold(Hold::new(period).unwrap());
    let run = Rk4 { dt: 1e-3 }.run(&closed_loop, XI0_OMEGA, 2.0, Output::Steps);
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    let holds = controls_per_hold(&run, period);
    for (k, hold) in holds.iter().enumerate() {
        assert!(hold.iter().all(|u| u == &hold[0]), "hold {k}: {hold:?}");
    }
    // the measurement is noisy: the held value is not the law at the true state
    let first_hold_end = &run.samples[10];
    assert_ne!(
        first_hold_end.control,
        b.control(&first_hold_end.xi).unwrap()
    );
    let differs = run
        .samples
        .iter()
        .step_by(10)
        .filter(|s| s.control != b.control(&s.xi).unwrap());
    assert!(differs.count() > 150);
}
