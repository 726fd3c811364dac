//! Each check fails on the defect it guards against, naming the assumption and the sample.

use super::systems::{Broken, Defect, SystemA, SystemB};
use super::{run, N, REGION};
use crate::conditions::Condition;
use crate::conditions::{
    a3_input_fields_nonvanishing, a6_gamma_vanishes_only_on_the_diagonal, lyapunov_identity,
    polar_dynamics, Region,
};

/// `check` fails on System A with `defect`, blaming `assumption`; returns the message.
fn fails(defect: Defect, check: Condition, assumption: &str) -> String {
    let violation = run(check, &Broken(defect), &REGION).expect_err("the check should fail");
    eprintln!("{defect:?}, {check:?}: {violation}");
    assert_eq!(violation.assumption, assumption, "{violation}");
    violation.to_string()
}

#[test]
fn a3_fails_where_g11_vanishes() {
    let message = fails(Defect::G11Zero, Condition::A3, "A3");
    assert!(
        message.starts_with("A3 violated: min |g11| = 0 at ξ = ["),
        "{message}"
    );
}

#[test]
fn a4_fails_where_g2_ignores_x1() {
    let message = fails(Defect::G2IndependentOfX1, Condition::A4, "A4");
    assert!(message.contains("‖∂g*2/∂x1‖ = 0"), "{message}");
}

#[test]
fn a5_fails_where_beta_returns_to_beta0() {
    let message = fails(Defect::BetaReturnsToBeta0, Condition::A5, "A5");
    assert!(
        message.contains("vanishes in between, at x1 = -1 ("),
        "{message}"
    );
    fails(Defect::G2IndependentOfX1, Condition::A5, "A5");
}

#[test]
fn a5_fails_on_a_wrong_beta0() {
    let message = fails(Defect::WrongBeta0, Condition::A5, "A5");
    assert!(message.contains("`beta0` = 1.25"), "{message}");
}

#[test]
fn a6_fails_on_an_extra_zero_of_gamma() {
    let message = fails(Defect::GammaExtraZero, Condition::A6, "A6");
    assert!(message.contains("a second zero"), "{message}");
    fails(Defect::GammaNotMonotone, Condition::A6, "A6");
}

#[test]
fn a7_fails_where_gamma_dalpha_changes_sign() {
    let message = fails(Defect::GammaNotMonotone, Condition::A7, "A7");
    assert!(message.contains("∂γ/∂α"), "{message}");
}

#[test]
fn a8_fails_on_the_naive_quotient() {
    let message = fails(Defect::NaiveSinOverGamma, Condition::A8, "A8");
    assert!(message.contains("NaN"), "{message}");
}

#[test]
fn a8_fails_on_a_wrong_limit() {
    let message = fails(Defect::WrongDiagonalLimit, Condition::A8, "A8");
    assert!(message.contains("its limit"), "{message}");
}

#[test]
fn derivative_checks_fail_on_wrong_derivatives() {
    let message = fails(Defect::GammaDbetaSign, Condition::GammaPartials, "∂γ/∂β");
    assert!(message.contains("`gamma_dbeta` = -"), "{message}");
    fails(Defect::WrongH2, Condition::H1H2, "eq. (15)");
    // γ itself changed, `gamma_dalpha` did not
    fails(Defect::GammaExtraZero, Condition::GammaPartials, "∂γ/∂α");
}

#[test]
fn polar_check_fails_on_a_wrong_alpha() {
    fails(Defect::WrongPolar, Condition::Polar, "eqs. (6)–(11)");
}

#[test]
fn lyapunov_identity_fails_on_a_perturbed_law() {
    let message = fails(Defect::PerturbedU1, Condition::Lyapunov, "eq. (35)");
    assert!(message.contains("V̇2 = "), "{message}");
    fails(Defect::PerturbedU2, Condition::Lyapunov, "eq. (35)");
    // u1 does not enter ρ̇α, α̇; u2 does
    assert!(polar_dynamics(&Broken(Defect::PerturbedU1), &REGION, N).is_ok());
    fails(Defect::PerturbedU2, Condition::PolarDynamics, "eq. (28)");
}

#[test]
fn closed_loop_checks_fail_where_the_region_leaves_the_domain() {
    // x2 < 0 < x3 puts α in (π/2, π), in neither Ω nor Ω′ of System B: no sample is
    // skipped silently
    let wider = Region::new([(1.0, 5.0), (1.0, 6.0), (4.5, 8.0)]);
    for violation in [
        lyapunov_identity(&SystemB, &wider, N).unwrap_err(),
        polar_dynamics(&SystemB, &wider, N).unwrap_err(),
    ] {
        let message = violation.message;
        assert!(
            message.contains("the control law returned Err at "),
            "{message}"
        );
        assert!(message.contains("lies in neither Ω"), "{message}");
    }
    let message = run(Condition::AlphaInOmegaOrOpposite, &SystemB, &wider)
        .unwrap_err()
        .message;
    assert!(message.contains("across 1.5708, an end of Ω"), "{message}");
}

#[test]
fn invalid_inputs_are_reported() {
    let empty = Region::new([(1.0, 1.0), (0.0, 1.0), (0.0, 1.0)]);
    assert_eq!(
        a3_input_fields_nonvanishing(&SystemA, &empty, N)
            .unwrap_err()
            .assumption,
        "A3"
    );
    let message = a6_gamma_vanishes_only_on_the_diagonal(&SystemA, 0)
        .unwrap_err()
        .message;
    assert_eq!(message, "0 samples requested, at least 4 needed");
}
