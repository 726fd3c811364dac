//! The hopping robot in flight (systems::robots::hopping): its generated law held against
//! (27), (31) evaluated by hand for this robot, its closed loop against the angular
//! momentum law it was declared from, and the end of its region of validity, l + d = 0.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use controller_core::simulate::{ClosedLoop, Coordinates, Output, Rk4};
use controller_core::{ControlError, Gains};
use controller_macros::polar_controller;
use systems::robots::hopping::{HoppingRobot, HoppingRobotParams};

polar_controller! {
    /// The hopping robot on the wider Ω = (−π/2, π/2), γ = tan β − tan α, which holds
    /// β ∈ (−π/4, 0] but not α.
    pub struct HoppingRobotWideOmega {
        state: [l, psi, theta],
        params: [m, inertia, d],
        g1: [1, 0, 0],
        g2: [0, 1, -m * (l + d).powi(2) / (inertia + m * (l + d).powi(2))],
        gamma: |alpha, beta| tan(beta) - tan(alpha),
        omega: (-PI / 2, PI / 2),
    }
}

/// The goal (l, ψ, θ): the leg at 0.5 m, leg and body at 0 rad.
const GOAL: [f64; 3] = [0.5, 0.0, 0.0];

fn robot(m: f64, inertia: f64, d: f64) -> HoppingRobot {
    HoppingRobot::new(GOAL, Gains::PAPER, HoppingRobotParams { m, inertia, d }).unwrap()
}

/// g23 = −m (l + d)² / (I + m (l + d)²), the body's turn per unit leg turn, and its
/// derivative in l, −2 m I (l + d) / (I + m (l + d)²)².
fn body_turn(m: f64, inertia: f64, d: f64, l: f64) -> (f64, f64) {
    let arm = m * (l + d) * (l + d);
    let total = inertia + arm;
    (-arm / total, -2.0 * m * inertia * (l + d) / (total * total))
}

/// (31) and (27) by hand: g11 = 1, g21 = 0, β = atan g23, ρβ = √(1 + g23²),
/// h1 = g23′ / (1 + g23²), h2 = 0, γ = cot 4β − cot 4α, ∂γ/∂α = 4 csc² 4α,
/// ∂γ/∂β = −4 csc² 4β (at states off the line α = β, where s/γ is a plain quotient).
fn by_hand(m: f64, inertia: f64, d: f64, xi: &[f64; 3]) -> [f64; 2] {
    let Gains {
        k1,
        k2,
        m: exponent,
        c,
    } = Gains::PAPER;
    let (g23, g23_dl) = body_turn(m, inertia, d, xi[0]);
    let (x2, x3) = (xi[1] - GOAL[1], xi[2] - GOAL[2]);
    let (rho_alpha, alpha) = (x2.hypot(x3), x3.atan2(x2));
    let (rho_beta, beta) = ((1.0 + g23 * g23).sqrt(), g23.atan());
    let beta0 = body_turn(m, inertia, d, GOAL[0]).0.atan();
    let h1 = g23_dl / (rho_beta * rho_beta);
    let s = (beta - alpha).sin();
    let cos_m = (beta - alpha).cos().powi(exponent as i32);
    let gamma = |alpha: f64, beta: f64| 1.0 / (4.0 * beta).tan() - 1.0 / (4.0 * alpha).tan();
    let gamma_dalpha = 4.0 / (4.0 * alpha).sin().powi(2);
    let gamma_dbeta = -4.0 / (4.0 * beta).sin().powi(2);
    let bracket = -k1 * gamma(alpha, beta)
        + k2 * s * cos_m * gamma_dalpha
        + k2 / c * s / gamma(alpha, beta) * gamma(alpha, beta0) * gamma_dalpha * cos_m;
    [
        bracket / gamma_dbeta / h1,
        -k2 * cos_m * rho_alpha / rho_beta,
    ]
}

#[test]
fn the_generated_law_is_31_for_this_robot() {
    for (m, inertia, d) in [(1.0, 1.0, 0.5), (0.3, 2.0, 0.2), (5.0, 0.5, 1.0)] {
        let robot = robot(m, inertia, d);
        for xi in [[1.0, 0.8, -0.3], [0.2, -0.6, 0.25], [1.4, 1.1, -0.7]] {
            let u = robot.control(&xi).unwrap();
            let [u1, u2] = by_hand(m, inertia, d, &xi);
            assert_relative_eq!(u.u1, u1, max_relative = 1e-10);
            assert_relative_eq!(u.u2, u2, max_relative = 1e-10);
        }
    }
}

#[test]
fn the_closed_loop_reorients_the_body_and_keeps_the_angular_momentum_zero() {
    let (m, inertia, d) = (1.0, 1.0, 0.5);
    let robot = robot(m, inertia, d);
    let start = [1.0, 1.2, -0.6];
    let run = Rk4 { dt: 1e-3 }.run(
        &ClosedLoop::new(&robot).in_coordinates(Coordinates::Error),
        start,
        15.0,
        Output::Every(0.01),
    );
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    let last = run.last().unwrap();
    assert!(
        last.error_norm() < 1e-6,
        "‖x(15)‖ = {:e}",
        last.error_norm()
    );
    // the declared fields conserve I θ̇ + m (l + d)² (θ̇ + ψ̇) = 0 at every state the run
    // visits (a check of g23, whatever the controls), and l stays clear of the end of the
    // region, l + d = 0
    for sample in &run.samples {
        let [l, _, _] = sample.xi;
        assert!(l + d > 0.1, "l + d = {} at t = {}", l + d, sample.t);
        let (g1, g2, u) = (robot.g1(&sample.xi), robot.g2(&sample.xi), sample.control);
        let rate = [0, 1, 2].map(|i| g1[i] * u.u1 + g2[i] * u.u2);
        let momentum = inertia * rate[2] + m * (l + d).powi(2) * (rate[2] + rate[1]);
        assert_abs_diff_eq!(momentum, 0.0, epsilon = 1e-12 * (1.0 + rate[1].abs()));
    }
    // and the body's angle is the integral of that law: θ(t) − θ(0) against a
    // trapezoidal sum of −m (l + d)² / (I + m (l + d)²) ψ̇ over the record
    let turned: f64 = run
        .samples
        .windows(2)
        .map(|pair| {
            let turn = |s: &controller_core::simulate::Sample| body_turn(m, inertia, d, s.xi[0]).0;
            0.5 * (turn(&pair[0]) + turn(&pair[1])) * (pair[1].xi[1] - pair[0].xi[1])
        })
        .sum();
    assert_abs_diff_eq!(last.xi[2] - start[2], turned, epsilon = 1e-3);
}

#[test]
fn at_l_plus_d_zero_the_controller_answers_a_typed_error() {
    let robot = robot(1.0, 1.0, 0.5);
    // the foot at the hip: h1 = 0, u1 = l̇ no longer turns β, and β = 0 is the end of Ω
    assert_abs_diff_eq!(robot.derived(&[-0.5, 0.8, -0.3]).h1, 0.0);
    assert!(matches!(
        robot.control(&[-0.5, 0.8, -0.3]),
        Err(ControlError::BetaOutsideOmega { beta, .. }) if beta == 0.0
    ));
    // beyond it β = atan g23 repeats its values: g23 is even in l + d
    let (g23_before, _) = body_turn(1.0, 1.0, 0.5, 0.5);
    assert_relative_eq!(
        robot.g2(&[-1.5, 0.0, 0.0])[2],
        g23_before,
        max_relative = 1e-15
    );
}

#[test]
fn on_a_wider_omega_the_law_drives_the_leg_to_the_end_of_the_region() {
    let params = HoppingRobotWideOmegaParams {
        m: 1.0,
        inertia: 1.0,
        d: 0.5,
    };
    let robot = HoppingRobotWideOmega::new(GOAL, Gains::PAPER, params).unwrap();
    // α(0) = atan(0.6 / 1.2) > 0, outside β's range (−π/4, 0]: steering β towards α
    // pushes it to its largest value, 0, at l + d = 0
    let run = Rk4 { dt: 1e-3 }.run(
        &ClosedLoop::new(&robot).in_coordinates(Coordinates::Error),
        [1.0, 1.2, 0.6],
        15.0,
        Output::Every(0.01),
    );
    let crossing = run
        .samples
        .iter()
        .find(|s| s.xi[0] + params.d <= 0.0)
        .expect("the leg reaches l + d = 0");
    // u1 ∝ 1/h1 is unbounded there: l runs away until h1 underflows to 0
    let stopped = run.stopped.expect("the run stops past l + d = 0");
    println!(
        "l + d ≤ 0 from t = {:.2} s; stopped at t = {:.3} s: {}",
        crossing.t, stopped.t, stopped.error
    );
    assert!(matches!(
        stopped.error.control_error(),
        Some(ControlError::InputGainVanishes { .. })
    ));
    assert!(stopped.t >= crossing.t);
}
