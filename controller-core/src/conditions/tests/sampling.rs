//! Region samples and the angle grid.

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use approx::{abs_diff_eq, assert_abs_diff_eq};

use super::systems::{SystemA, SystemB};
use super::{N, REGION};
use crate::angle::Omega;
use crate::angle::{ominus, Branch};
use crate::conditions::sampling::{domain_ends, AngleGrid};
use crate::PolarSystem;

#[test]
fn samples_are_deterministic_and_inside_the_region() {
    let samples: Vec<[f64; 3]> = REGION.samples(N).collect();
    assert_eq!(samples.len(), N);
    assert_eq!(samples, REGION.samples(N).collect::<Vec<_>>());
    assert!(samples.iter().all(|xi| REGION.contains(xi)));
    // Halton index 1 is (1/2, 1/3, 1/5) of the way across
    let first = [1.0 + 4.0 / 2.0, 2.5 + 3.5 / 3.0, 4.5 + 3.5 / 5.0];
    assert_abs_diff_eq!(samples[0][..], first[..], epsilon = 1e-15);
    assert_eq!(REGION.samples(7).len(), 7);
}

#[test]
fn samples_fill_the_region_evenly() {
    // each eighth of the box holds close to an eighth of the samples
    let mut counts = [0usize; 8];
    for xi in REGION.samples(800) {
        let octant = (0..3).fold(0, |acc, i| {
            let (lo, hi) = REGION.ranges[i];
            2 * acc + usize::from(xi[i] > 0.5 * (lo + hi))
        });
        counts[octant] += 1;
    }
    assert!(
        counts.iter().all(|&c| (90..=110).contains(&c)),
        "{counts:?}"
    );
}

#[test]
fn pieces_follow_omega_and_its_opposite() {
    // System A: Ω and one Ω′ through ±π
    let grid = AngleGrid::new(SystemA.omega(), 100);
    let branches: Vec<Branch> = grid.pieces.iter().map(|p| p.branch).collect();
    assert_eq!(branches, [Branch::Omega, Branch::Opposite]);
    let opposite = &grid.pieces[1].alphas;
    let contiguous = opposite
        .windows(2)
        .all(|w| abs_diff_eq!(ominus(w[1], w[0]), TAU / 100.0, epsilon = 1e-12));
    assert!(contiguous, "{opposite:?}");
    // System B: the rest of the circle is in neither
    let grid = AngleGrid::new(SystemB.omega(), 100);
    assert_eq!(grid.pieces.len(), 2);
    assert!(grid
        .alphas()
        .all(|a| (0.0 < a && a < FRAC_PI_2) || a < -FRAC_PI_2));
}

#[test]
fn the_domain_of_alpha_ends_where_it_changes_branch() {
    let ends = |lo: f64, hi: f64| -> Vec<(f64, Vec<f64>)> {
        domain_ends(Omega::new(lo, hi))
            .into_iter()
            .map(|(end, sides)| ((end * 1e6).round() / 1e6, sides))
            .collect()
    };
    let half = (FRAC_PI_2 * 1e6).round() / 1e6;
    let pi = (PI * 1e6).round() / 1e6;
    // System A: ±π/2, each approached from Ω and from Ω′
    assert_eq!(
        ends(-FRAC_PI_2, FRAC_PI_2),
        vec![(-half, vec![-1.0, 1.0]), (half, vec![-1.0, 1.0])]
    );
    // System B: Ω = (0, π/2), Ω′ = (−π, −π/2)
    assert_eq!(
        ends(0.0, FRAC_PI_2),
        vec![
            (0.0, vec![1.0]),
            (half, vec![-1.0]),
            (pi, vec![1.0]),
            (-half, vec![-1.0])
        ]
    );
    // Ω = (−π, π): only ±π; the end 0 of Ω ⊕ π lies inside Ω
    assert_eq!(ends(-PI, PI), vec![(-pi, vec![-1.0, 1.0])]);
}
