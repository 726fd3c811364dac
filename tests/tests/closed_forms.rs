//! The generated laws of System A and System B against the paper's closed forms (62),
//! (63), (72), (73), written out by hand here, at random feasible states in Ω and Ω′.

use controller_core::angle::Branch;
use controller_core::{Control, Gains, PolarSystem};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use systems::{SystemA, SystemB};

const TARGET: [f64; 3] = [3.0, 2.0, 4.0];

/// `C = cos^m(β − α)`, `s = sin(β − α)`.
fn sc(alpha: f64, beta: f64, m: u32) -> (f64, f64) {
    ((beta - alpha).sin(), (beta - alpha).cos().powi(m as i32))
}

/// System A, eqs. (61)–(63).
fn paper_a(xi: &[f64; 3], g: &Gains, beta0: f64) -> Control {
    let (x2, x3) = (xi[1] - TARGET[1], xi[2] - TARGET[2]);
    let rho_alpha = x2.hypot(x3);
    let alpha = x3.atan2(x2);
    let beta = xi[0].atan();
    let gamma = |a: f64, b: f64| b.tan() - a.tan();
    let (s, c_m) = sc(alpha, beta, g.m);
    let u1 = -g.k1 * gamma(alpha, beta)
        - g.k2
            * (c_m / alpha.cos().powi(2))
            * (s + (1.0 / g.c) * alpha.cos() * beta.cos() * gamma(alpha, beta0));
    let u2 = -g.k2 * beta.cos() * c_m * rho_alpha;
    Control { u1, u2 }
}

/// System B, eqs. (71)–(73).
fn paper_b(xi: &[f64; 3], g: &Gains, beta0: f64) -> Control {
    let (x2, x3) = (xi[1] - TARGET[1], xi[2] - TARGET[2]);
    let rho_alpha = x2.hypot(x3);
    let alpha = x3.atan2(x2);
    let beta = (xi[0] * xi[0]).atan();
    let gamma = |a: f64, b: f64| 1.0 / (2.0 * b).tan() - 1.0 / (2.0 * a).tan();
    let (s, c_m) = sc(alpha, beta, g.m);
    let bracket = -g.k1 * gamma(alpha, beta)
        + 2.0
            * g.k2
            * (s * c_m / (2.0 * alpha).sin().powi(2))
            * (1.0 + (1.0 / g.c) * gamma(alpha, beta0) / gamma(alpha, beta));
    let u1 = -(beta.sin().powi(2) / beta.tan().sqrt()) * bracket;
    let u2 = -g.k2 * beta.cos() * c_m * rho_alpha;
    Control { u1, u2 }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

/// Draws states until `wanted` of them are feasible, off the singular line γ = 0 (where
/// the closed forms (72) divide by zero), and compares; returns how many were in Ω′.
fn compare<S: PolarSystem>(
    system: &S,
    paper: fn(&[f64; 3], &Gains, f64) -> Control,
    xi1_range: (f64, f64),
    wanted: usize,
) -> usize {
    let mut rng = StdRng::seed_from_u64(0x5eed);
    let (mut compared, mut opposite) = (0, 0);
    while compared < wanted {
        let xi = [
            rng.random_range(xi1_range.0..xi1_range.1),
            TARGET[1] + rng.random_range(-4.0..4.0),
            TARGET[2] + rng.random_range(-4.0..4.0),
        ];
        let polar = system.polar(&xi);
        let Some(branch) = system.omega().branch(polar.alpha) else {
            continue;
        };
        if (polar.beta - polar.alpha).sin().abs() < 1e-3 {
            continue;
        }
        let generated = system.control(&xi).expect("a feasible state");
        let expected = paper(&xi, &system.gains(), system.beta0());
        assert!(
            close(generated.u1, expected.u1) && close(generated.u2, expected.u2),
            "{} at {xi:?} ({branch:?}): generated {generated:?}, paper {expected:?}",
            system.name()
        );
        compared += 1;
        opposite += usize::from(branch == Branch::Opposite);
    }
    opposite
}

#[test]
fn system_a_matches_eqs_62_63() {
    for gains in [
        Gains::PAPER,
        Gains {
            k1: 1.5,
            k2: 0.7,
            m: 1,
            c: 2.0,
        },
        Gains {
            m: 9,
            ..Gains::PAPER
        },
    ] {
        let system = SystemA::new(TARGET, gains).unwrap();
        let opposite = compare(&system, paper_a, (-3.0, 6.0), 1000);
        assert!(opposite > 100, "only {opposite} states with α ∈ Ω′");
    }
}

#[test]
fn system_b_matches_eqs_72_73() {
    for gains in [
        Gains::PAPER,
        Gains {
            k1: 1.5,
            k2: 0.7,
            m: 1,
            c: 2.0,
        },
        Gains {
            m: 9,
            ..Gains::PAPER
        },
    ] {
        let system = SystemB::new(TARGET, gains).unwrap();
        // ξ1 > 0: the closed form (72) takes √(tan β) = ξ1, the sign condition (70)
        let opposite = compare(&system, paper_b, (0.3, 6.0), 1000);
        assert!(opposite > 100, "only {opposite} states with α ∈ Ω′");
    }
}
