//! Ω's end directions, which the macro writes out as each system's `OMEGA_DIRECTIONS`
//! for the generated `control`: (cos, sin) of each end of Ω, worked out by hand for the
//! paper's systems, the robots and arcs through ±π.

use approx::assert_abs_diff_eq;
use controller_core::angle::Directions;
use controller_macros::polar_controller;
use systems::robots::hopping::HoppingRobot;
use systems::robots::unicycle::{UnicycleCircle, UnicycleHalfPlane};
use systems::{SystemA, SystemA32, SystemB, SystemB32};

polar_controller! {
    /// System A with g2 reversed, on Ω = (π/2, −π/2) through π.
    pub struct ThroughPi {
        state: [xi1, xi2, xi3],
        g1: [1, 0, 0],
        g2: [0, -1, -xi1],
        gamma: |alpha, beta| tan(beta) - tan(alpha),
        omega: (PI / 2, -PI / 2),
    }
}

polar_controller! {
    /// System A with g2 reversed, on Ω = (3π/4, −3π/4), a narrow arc through π.
    pub struct NarrowThroughPi {
        state: [xi1, xi2, xi3],
        g1: [1, 0, 0],
        g2: [0, -1, -xi1],
        gamma: |alpha, beta| tan(beta) - tan(alpha),
        omega: (3 * PI / 4, -3 * PI / 4),
    }
}

polar_controller! {
    /// System A with g2 reversed, on Ω = (−π/4, −3π/4), an arc wider than π through π.
    pub struct WideThroughPi {
        state: [xi1, xi2, xi3],
        g1: [1, 0, 0],
        g2: [0, -1, -xi1],
        gamma: |alpha, beta| tan(beta) - tan(alpha),
        omega: (-PI / 4, -3 * PI / 4),
    }
}

const H: f64 = core::f64::consts::FRAC_1_SQRT_2;

/// The macro's directions `written` against the ends of Ω worked out by hand: `lo`, `hi`
/// as (cos, sin) of each end, and whether the arc is wider than π.
fn assert_ends(written: Directions, lo: [f64; 2], hi: [f64; 2], wide: bool) {
    for (a, b) in [(written.lo, lo), (written.hi, hi)] {
        assert_abs_diff_eq!(a[0], b[0], epsilon = 1e-15);
        assert_abs_diff_eq!(a[1], b[1], epsilon = 1e-15);
    }
    assert_eq!(written.wide, wide);
}

#[test]
fn the_papers_systems_directions_are_the_ends_of_omega() {
    // (−π/2, π/2) and (0, π/2)
    for a in [SystemA::OMEGA_DIRECTIONS, SystemA32::OMEGA_DIRECTIONS] {
        assert_ends(a, [0.0, -1.0], [0.0, 1.0], false);
    }
    for b in [SystemB::OMEGA_DIRECTIONS, SystemB32::OMEGA_DIRECTIONS] {
        assert_ends(b, [1.0, 0.0], [0.0, 1.0], false);
    }
}

#[test]
fn the_robots_directions_are_the_ends_of_omega() {
    assert_ends(
        UnicycleHalfPlane::OMEGA_DIRECTIONS,
        [0.0, -1.0],
        [0.0, 1.0],
        false,
    );
    // (−π, π): the whole circle but the direction −1 itself
    assert_ends(
        UnicycleCircle::OMEGA_DIRECTIONS,
        [-1.0, 0.0],
        [-1.0, 0.0],
        true,
    );
    // (−π/4, 0)
    assert_ends(HoppingRobot::OMEGA_DIRECTIONS, [H, -H], [1.0, 0.0], false);
}

#[test]
fn directions_of_arcs_through_pi_are_the_ends_of_omega() {
    // (π/2, −π/2), (3π/4, −3π/4) and (−π/4, −3π/4), the last 3π/2 wide
    assert_ends(ThroughPi::OMEGA_DIRECTIONS, [0.0, 1.0], [0.0, -1.0], false);
    assert_ends(NarrowThroughPi::OMEGA_DIRECTIONS, [-H, H], [-H, -H], false);
    assert_ends(WideThroughPi::OMEGA_DIRECTIONS, [H, -H], [-H, -H], true);
}
