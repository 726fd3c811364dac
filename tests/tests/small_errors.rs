//! The law where the loop has converged: at errors whose x* is too small to square (down
//! to subnormal ρα) it equals (27), (31) evaluated from their definition with ρα and α
//! taken without underflow; at x = 0 it is u = 0; and runs of 10⁴ s stay finite at the
//! target, for the paper's systems, a system with g21 ≠ 0 and h2 ≠ 0, and a declaration
//! read at run time.

use approx::relative_eq;
use controller_core::simulate::{ClosedLoop, Coordinates, DormandPrince, Output};
use controller_core::{Control, ControlError, Gains, PolarSystem};
use controller_macros::polar_controller;
use polar::declared::{self, Declared};
use systems::{SystemA, SystemB};

polar_controller! {
    /// A chained system with a skewed second field and a varying first one: g21 ≠ 0 and
    /// h2 ≠ 0, so u1 (31) depends on ρα.
    pub struct SkewedChain {
        state: [q1, q2, q3],
        g1: [2 + sin(q2), 0, 0],
        g2: [0.5 * q3, 1 + 0.1 * q3.powi(2), q1 + 0.2 * q2],
        gamma: |a, b| tan(b) - tan(a),
        omega: (-FRAC_PI_2, FRAC_PI_2),
    }
}

const SKEWED: &str = "struct SkewedChain {
    state: [q1, q2, q3],
    g1: [2 + sin(q2), 0, 0],
    g2: [0.5 * q3, 1 + 0.1 * q3.powi(2), q1 + 0.2 * q2],
    gamma: |a, b| tan(b) - tan(a),
    omega: (-FRAC_PI_2, FRAC_PI_2),
}";

const SKEWED_TARGET: [f64; 3] = [1.0, 0.5, 1.0];
const PAPER_TARGET: [f64; 3] = [3.0, 2.0, 4.0];

fn systems() -> Vec<Box<dyn PolarSystem>> {
    let declared = declared::parse(SKEWED, "skewed.polar").unwrap();
    vec![
        Box::new(SystemA::new(PAPER_TARGET, Gains::PAPER).unwrap()),
        Box::new(SystemB::new(PAPER_TARGET, Gains::PAPER).unwrap()),
        Box::new(SkewedChain::new(SKEWED_TARGET, Gains::PAPER).unwrap()),
        Box::new(Declared::new(declared, SKEWED_TARGET, Gains::PAPER).unwrap()),
    ]
}

/// (27), (31) from their definition, on the system's own fields and γ: ρα and α by
/// `hypot` and `atan2`, which neither square nor underflow.
fn law_by_definition(system: &dyn PolarSystem, x: [f64; 3]) -> Control {
    let target = system.target();
    let xi = [0, 1, 2].map(|i| x[i] + target[i]);
    let Gains { k1, k2, m, c } = system.gains();
    let (rho_alpha, alpha) = (x[1].hypot(x[2]), x[2].atan2(x[1]));
    let g2 = system.g2(&xi);
    let (rho_beta, beta) = (g2[1].hypot(g2[2]), g2[2].atan2(g2[1]));
    let (s, cos_m) = ((beta - alpha).sin(), (beta - alpha).cos().powi(m as i32));
    let (h1, h2, g11) = (
        system.derived(&xi).h1,
        system.derived(&xi).h2,
        system.g1(&xi)[0],
    );
    let beta0 = system.beta0();
    let gamma = system.design(alpha, beta).gamma;
    let gamma0 = system.design(alpha, beta0).gamma;
    let steering = -k1 * gamma
        + k2 * s * cos_m * system.design(alpha, beta).gamma_dalpha
        + k2 / c * (s / gamma) * gamma0 * system.design(alpha, beta0).gamma_dalpha * cos_m;
    let compensation = (h2 + h1 * g2[0]) * k2 * (rho_alpha / rho_beta) * cos_m;
    Control {
        u1: (steering / system.design(alpha, beta).gamma_dbeta + compensation) / (h1 * g11),
        u2: -k2 * cos_m * rho_alpha / rho_beta,
    }
}

#[test]
fn the_law_at_errors_too_small_to_square_is_the_law_by_its_definition() {
    // off the line α = β, in Ω; down to the smallest normal scale
    for system in systems() {
        for scale in [1e-40, 1e-100, 1e-200, 1e-300, f64::MIN_POSITIVE] {
            let x = [0.2, 0.75 * scale, 1.25 * scale];
            let law = system
                .control_from_error(&x)
                .unwrap_or_else(|e| panic!("{} at {x:?}: {e}", system.name()));
            let reference = law_by_definition(system.as_ref(), x);
            // a subnormal u2 keeps fewer digits
            let tolerance = if scale < 1e-300 { 1e-4 } else { 1e-12 };
            for (name, got, expected) in
                [("u1", law.u1, reference.u1), ("u2", law.u2, reference.u2)]
            {
                assert!(
                    relative_eq!(got, expected, max_relative = tolerance, epsilon = 0.0),
                    "{} at x = {x:?}: {name} = {got:e}, by (27), (31) {expected:e}",
                    system.name()
                );
            }
            assert!(
                law.u2 != 0.0,
                "{}: u2 underflowed at {scale:e}",
                system.name()
            );
        }
    }
}

#[test]
fn below_the_normal_numbers_the_law_is_its_limit_and_at_zero_it_is_zero() {
    for system in systems() {
        let target = system.target();
        // x* subnormal: u2 = 0 and the local law (49) on x1, whatever x*'s direction
        for x in [[0.2, 5e-324, 0.0], [-0.1, -1e-310, 3e-315]] {
            let xi = [0, 1, 2].map(|i| x[i] + target[i]);
            let law = system.control_from_error(&x).unwrap();
            let local = -(system.gains().k1 / system.g1(&xi)[0]) * x[0];
            assert_eq!(law.u2, 0.0, "{}", system.name());
            assert!(
                relative_eq!(law.u1, local, max_relative = 1e-15),
                "{}",
                system.name()
            );
        }
        let zero = Control { u1: 0.0, u2: 0.0 };
        assert_eq!(
            system.control_from_error(&[0.0; 3]),
            Ok(zero),
            "{}",
            system.name()
        );
        assert_eq!(system.control(&target), Ok(zero), "{}", system.name());
        // ρα = 0 elsewhere is still the singularity
        assert_eq!(
            system.control_from_error(&[0.1, 0.0, 0.0]),
            Err(ControlError::RhoAlphaZero)
        );
    }
}

/// 10⁴ s from an offset of the target, in the error coordinates (x kept to full relative
/// precision, down to subnormal): the run never stops, and x and u end at 0.
fn holds_the_target<S: PolarSystem>(system: &S) {
    let target = system.target();
    let closed_loop = ClosedLoop::new(system).in_coordinates(Coordinates::Error);
    let xi0 = [0, 1, 2].map(|i| target[i] + [-0.5, 0.5, 1.0][i]);
    let run = DormandPrince::new(1e-10, 1e-14).run(&closed_loop, xi0, 1e4, Output::Every(100.0));
    assert!(
        run.stopped.is_none(),
        "{}: {:?}",
        system.name(),
        run.stopped
    );
    let last = run.last().unwrap();
    assert_eq!(last.t, 1e4);
    assert!(
        last.x.iter().all(|x| x.abs() < 1e-12),
        "{} ends at x = {:?}",
        system.name(),
        last.x
    );
    let u = last.control;
    assert!(
        u.u1.abs() < 1e-10 && u.u2.abs() < 1e-10,
        "{} ends at u = {u:?}",
        system.name()
    );
}

#[test]
fn runs_of_ten_thousand_seconds_stay_finite_at_the_target() {
    holds_the_target(&SystemA::new(PAPER_TARGET, Gains::PAPER).unwrap());
    holds_the_target(&SystemB::new(PAPER_TARGET, Gains::PAPER).unwrap());
    holds_the_target(&SkewedChain::new(SKEWED_TARGET, Gains::PAPER).unwrap());
    let declared = declared::parse(SKEWED, "skewed.polar").unwrap();
    holds_the_target(&Declared::new(declared, SKEWED_TARGET, Gains::PAPER).unwrap());
}
