//! Declaring a new system works beyond the paper's two: a system with a state-dependent
//! g11, g21 ≠ 0 and h2 ≠ 0, whose generated assumption tests run in this test binary
//! (module `skewed_chain_assumptions`), and whose law satisfies the Lyapunov identity
//! V̇2 = −c k1 γ² (eq. 35) along the true closed loop.

use approx::{assert_abs_diff_eq, assert_relative_eq, relative_eq};
use controller_core::nalgebra::{Matrix3x2, Vector2, Vector3};
use controller_core::{conditions, Gains, PolarSystemExt};
use controller_macros::polar_controller;

polar_controller! {
    /// A chained system with a skewed second field and a varying first one.
    pub struct SkewedChain {
        state: [q1, q2, q3],
        g1: [2 + sin(q2), 0, 0],
        g2: [0.5 * q3, 1 + 0.1 * q3.powi(2), q1 + 0.2 * q2],
        gamma: |a, b| tan(b) - tan(a),
        omega: (-FRAC_PI_2, FRAC_PI_2),
        // α ∈ Ω (x2 > 0) and α ∈ Ω′ (x2 < 0), clear of x2 = 0 where α crosses ∂Ω
        check: {
            target: [1, 0.5, 1],
            region: [[-1..3, 0.75..2.5, -1..3], [-1..3, -1.5..0.25, -1..3]],
        },
    }
}

const TARGET: [f64; 3] = [1.0, 0.5, 1.0];
const REGION: conditions::Region = conditions::Region::new([(-1.0, 3.0), (-1.5, 2.5), (-1.0, 3.0)]);

fn system() -> SkewedChain {
    SkewedChain::new(TARGET, Gains::PAPER).unwrap()
}

#[test]
fn the_declared_fields_are_state_dependent() {
    let s = system();
    let xi = [0.3, 1.2, -0.4];
    assert_abs_diff_eq!(s.g1(&xi)[0], 2.0 + 1.2f64.sin(), epsilon = 1e-15);
    assert!(s.g2(&xi)[0] != 0.0);
    assert!(s.derived(&xi).h2.abs() > 1e-3, "h2 = {}", s.derived(&xi).h2);
}

#[test]
fn h2_matches_eq_15_by_hand() {
    // g22 = 1 + 0.1 q3², g23 = q1 + 0.2 q2: ∂g*2/∂x* = [[0, 0.2 q3], [0.2, 0]], so
    // b = [0.2 q3 g23, 0.2 g22] and h2 = (g22 b2 − g23 b1) / ρβ² = 0.2 (g22² − q3 g23²) / ρβ²
    let s = system();
    for xi in REGION.samples(50) {
        let (g22, g23) = (1.0 + 0.1 * xi[2] * xi[2], xi[0] + 0.2 * xi[1]);
        let expected = 0.2 * (g22 * g22 - xi[2] * g23 * g23) / (g22 * g22 + g23 * g23);
        assert!(
            relative_eq!(
                s.derived(&xi).h2,
                expected,
                epsilon = 1e-13,
                max_relative = 1e-13
            ),
            "{xi:?}: {} vs {expected}",
            s.derived(&xi).h2
        );
    }
}

#[test]
fn the_lyapunov_identity_holds_along_the_closed_loop() {
    let report =
        conditions::lyapunov_identity(&system(), &REGION, 4000).unwrap_or_else(|v| panic!("{v}"));
    println!("{report}");
}

#[test]
fn the_vector_forms_are_the_fields_and_the_law() {
    // a state-dependent g1 and a full g2: G(ξ) = [g1 g2], and ξ̇ = g1 u1 + g2 u2 entrywise
    let s = system();
    let mut compared = 0;
    for xi in REGION.samples(50) {
        let Ok(u) = s.control(&xi) else { continue };
        let (g1, g2, v) = (s.g1(&xi), s.g2(&xi), Vector3::from(xi));
        assert_eq!(
            s.input_matrix(&v),
            Matrix3x2::new(g1[0], g2[0], g1[1], g2[1], g1[2], g2[2])
        );
        assert_eq!(s.control_vector(&v), Ok(Vector2::new(u.u1, u.u2)));
        let rate = Vector3::from([0, 1, 2].map(|i| g1[i] * u.u1 + g2[i] * u.u2));
        assert_relative_eq!(s.closed_loop_rate(&v).unwrap(), rate);
        compared += 1;
    }
    assert!(compared > 25, "{compared} feasible samples");
}

#[test]
fn the_closed_loop_converges() {
    // a plain RK4 run on ξ̇ = G(ξ) u(ξ) from a state inside Ω: the errors shrink
    let s = system();
    let mut xi = Vector3::new(0.2, 1.5, 2.0);
    let error = |xi: &Vector3<f64>| (xi - s.target_vector()).norm();
    let start = error(&xi);
    let field = |xi: &Vector3<f64>| s.closed_loop_rate(xi).unwrap();
    let dt = 1e-3;
    for _ in 0..20_000 {
        let k1 = field(&xi);
        let k2 = field(&(xi + 0.5 * dt * k1));
        let k3 = field(&(xi + 0.5 * dt * k2));
        let k4 = field(&(xi + dt * k3));
        xi += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    assert!(
        error(&xi) < 1e-3 * start,
        "‖x‖ went from {start} to {}",
        error(&xi)
    );
}
