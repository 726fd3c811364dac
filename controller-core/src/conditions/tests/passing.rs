//! The reference systems pass every check.

use approx::{assert_abs_diff_eq, relative_eq};

use super::systems::{law_31, Skewed, SystemA, SystemB, SKEWED_REGIONS};
use super::{run, N, REGION};
use crate::conditions::{lyapunov_identity, polar_dynamics, Region};
use crate::conditions::{Condition, REGION_SAMPLES};
use crate::{ControlledSystem, PolarSystem};

/// Runs every check on `sys` over `region`, panicking with the first violation.
fn assert_all_pass<S: PolarSystem>(sys: &S, region: &Region) {
    for &check in Condition::ALL {
        let report = run(check, sys, region).unwrap_or_else(|v| panic!("{}: {v}", sys.name()));
        eprintln!("{}: {report}", sys.name());
    }
}

#[test]
fn system_a_passes_every_check() {
    assert_all_pass(&SystemA, &REGION);
    let a3 = run(Condition::A3, &SystemA, &REGION).unwrap();
    assert_eq!(a3.bound("min |g11|"), Some(1.0));
    // ‖g*2‖ = √(1 + ξ1²) ≥ √2 on ξ1 ≥ 1
    assert_abs_diff_eq!(a3.bound("min ‖g*2‖").unwrap(), 2f64.sqrt(), epsilon = 1e-2);
    // |∂γ/∂α| = 1/cos²α ≥ 1
    let a7 = run(Condition::A7, &SystemA, &REGION).unwrap();
    assert_abs_diff_eq!(a7.bound("min |∂γ/∂α|").unwrap(), 1.0, epsilon = 1e-3);
    // x2 > 0 on the region, so α ∈ Ω and the law is defined everywhere
    let lyapunov = run(Condition::Lyapunov, &SystemA, &REGION).unwrap();
    assert_eq!((lyapunov.samples, lyapunov.skipped), (REGION_SAMPLES, 0));
}

#[test]
fn system_b_passes_every_check() {
    assert_all_pass(&SystemB, &REGION);
    // x2, x3 < 0: α ∈ Ω′ = (−π, −π/2)
    assert_all_pass(&SystemB, &OPPOSITE_B);
}

/// States of System B with α ∈ Ω′.
const OPPOSITE_B: Region = Region::new([(1.0, 5.0), (-2.0, 1.5), (0.0, 3.5)]);

#[test]
fn the_closed_forms_are_the_general_law() {
    // (62) and (72) are (31) simplified by hand for Systems A and B
    for xi in REGION.samples(N) {
        for (closed, general) in [
            (SystemA.control(&xi), law_31(&SystemA, &xi)),
            (SystemB.control(&xi), law_31(&SystemB, &xi)),
        ] {
            let (closed, general) = (closed.unwrap(), general.unwrap());
            // u1 and u2 each to 1e-9 relative, absolute below magnitude one
            assert!(
                relative_eq!(closed, general, epsilon = 1e-9, max_relative = 1e-9),
                "{xi:?}: {closed:?} vs {general:?}"
            );
        }
    }
}

#[test]
fn a_system_beyond_the_paper_passes_every_check() {
    for region in &SKEWED_REGIONS {
        assert_all_pass(&Skewed, region);
        // close to x2 = 0, u1 is huge and a difference along ξ̇ alone would drown in
        // round-off: more samples land near it
        let lyapunov = lyapunov_identity(&Skewed, region, 8 * N);
        let dynamics = polar_dynamics(&Skewed, region, 8 * N);
        for report in [lyapunov, dynamics] {
            eprintln!("{}", report.unwrap_or_else(|v| panic!("Skewed: {v}")));
        }
    }
}
