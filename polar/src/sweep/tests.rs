//! Grids, outcomes and a small sweep, checked end to end.

use std::f64::consts::PI;

use approx::assert_abs_diff_eq;
use controller_core::hybrid::Hybrid;
use controller_core::simulate::Law;
use controller_core::ControlError;

use super::*;
use crate::experiments::SystemKind;
use systems::{SystemA, SystemB};

fn hybrid() -> Law {
    Law::Hybrid(Hybrid::switch(1e-3).unwrap())
}

fn quick() -> Settings {
    Settings {
        horizon: 20.0,
        ..Settings::PAPER
    }
}

#[test]
fn cells_are_centred_and_cover_the_plane() {
    let grid = Grid::new(Plane::XI1_ALPHA, 4, [3.0, 2.0, 4.0]);
    let [xi1, alpha] = grid.axes();
    assert_eq!((xi1.lo, xi1.hi), (-1.0, 7.0));
    assert_eq!(grid.point(0), (0.0, -0.75 * PI));
    assert_eq!(grid.point(15), (6.0, 0.75 * PI));
    assert_abs_diff_eq!(alpha.centre(2), PI / 4.0, epsilon = 1e-15);
    let xi0 = grid.xi0(grid.point(10));
    let (u, v) = grid.project(xi0);
    assert_abs_diff_eq!(u, 4.0, epsilon = 1e-12);
    assert_abs_diff_eq!(v, PI / 4.0, epsilon = 1e-12);
}

#[test]
fn the_xi2_xi3_plane_holds_xi1_fixed() {
    let grid = Grid::new(Plane::XI2_XI3, 8, [3.0, 2.0, 4.0]);
    assert_eq!(grid.xi0((4.0, 6.0)), [1.0, 4.0, 6.0]);
    assert_eq!(grid.axes()[1].lo, 0.0);
}

#[test]
fn system_b_needs_the_sign_of_the_target() {
    let outcome = outcome(
        SystemKind::B,
        Law::Original,
        [3.0, 2.0, 4.0],
        &quick(),
        [-1.0, 4.0, 6.0],
    );
    assert_eq!(
        outcome.unwrap(),
        Outcome::Infeasible(Infeasible::SignCondition)
    );
}

#[test]
fn the_singular_start_is_infeasible_for_the_original_law_only() {
    let at_target_plane = [1.0, 2.0, 4.0];
    let original = outcome(
        SystemKind::A,
        Law::Original,
        [3.0, 2.0, 4.0],
        &quick(),
        at_target_plane,
    );
    assert_eq!(
        original.unwrap(),
        Outcome::Infeasible(Infeasible::Control(ControlError::RhoAlphaZero))
    );
    // the hybrid law starts in its local mode and only has x1 to bring to 0
    let hybrid = outcome(
        SystemKind::A,
        hybrid(),
        [3.0, 2.0, 4.0],
        &quick(),
        at_target_plane,
    );
    assert!(matches!(hybrid.unwrap(), Outcome::Converged { t } if t < 6.0));
}

#[test]
fn the_papers_start_converges_under_both_laws() {
    for system in [SystemKind::A, SystemKind::B] {
        for law in [Law::Original, hybrid()] {
            let result = outcome(system, law, [3.0, 2.0, 4.0], &quick(), [1.0, 4.0, 6.0]);
            assert!(
                matches!(result.unwrap(), Outcome::Converged { t } if t > 5.0 && t < 20.0),
                "{system:?} {}",
                law_name(law)
            );
        }
    }
}

#[test]
fn distances_to_the_ends_of_omega_and_its_opposite() {
    let (a, b) = (SystemA::OMEGA, SystemB::OMEGA);
    assert_eq!(boundaries(a).len(), 2);
    assert_eq!(boundaries(b).len(), 4);
    // −π, π is an end of System B's Ω′ = (−π, −π/2) but inside System A's
    assert_abs_diff_eq!(distance_to_boundary(-3.0, b), PI - 3.0, epsilon = 1e-12);
    assert_abs_diff_eq!(distance_to_boundary(PI, a), PI / 2.0, epsilon = 1e-12);
    assert_abs_diff_eq!(distance_to_boundary(0.1, b), 0.1, epsilon = 1e-12);
    assert!(distance_to_boundary(f64::NAN, b).is_nan());
}

#[test]
fn a_small_sweep_sorts_its_infeasible_starts_by_reason() {
    let grid = Grid::new(Plane::XI1_ALPHA, 4, [3.0, 2.0, 4.0]);
    let result = sweep(SystemKind::B, Law::Original, &grid, &quick(), || {}).unwrap();
    let counts = result.counts();
    // α = ±3π/4 and ±π/4: only π/4 ∈ Ω and −3π/4 ∈ Ω′ are feasible, and not at ξ1 = 0
    assert_eq!(counts.infeasible, 16 - 2 * 3);
    let report = result.report();
    assert_eq!(report.infeasible_by_reason["alpha_outside_domain"], 6);
    // at ξ1 = 0 itself, on h1 g11 = 0, the law's own reason: g*2 = (1, 0), β = 0 ∉ Ω
    assert_eq!(report.infeasible_by_reason["beta_outside_omega"], 4);
    assert!(!report.infeasible_by_reason.contains_key("sign_condition"));
}
