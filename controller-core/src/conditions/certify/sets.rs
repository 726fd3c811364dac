//! The sets the certified conditions hold on: the `check` region, the line x* = 0
//! through the target, and the angle boxes of Ω ∪ Ω′ × Ω clear of the ends.

use core::f64::consts::PI;

use super::search::Cell;
use crate::angle::{wrap, Branch, Omega};
use crate::conditions::Region;

/// The ends of Ω and Ω′ are kept clear by this fraction of |Ω|, as in the sampled checks
/// (γ has its poles there, A11).
pub(super) const ANGLE_MARGIN: f64 = 0.02;

/// The half-width of the tube around the line x* = 0 (the law's singular set, where α is
/// undefined) that the conditions on α leave out, relative to the region's extent in ξ2
/// and ξ3.
pub const TUBE_WIDTH: f64 = 1e-9;

/// The region as a box.
pub(super) fn region_cell(region: &Region) -> Cell<3> {
    let bounds = region.bounds();
    Cell {
        lo: bounds.lo,
        hi: bounds.hi,
    }
}

/// The segment of the line x* = 0 through `target` (where the law ends) over the
/// region's ξ1 range widened to hold ξd1, as the sampled checks take it.
pub(super) fn target_line(region: &Region, target: [f64; 3]) -> Cell<3> {
    let (lo, hi) = region.target_line(&target);
    Cell {
        lo: [lo, target[1], target[2]],
        hi: [hi, target[1], target[2]],
    }
}

/// The tube's half-width for `region`.
pub(super) fn tube_width(region: &Region) -> f64 {
    let cell = region_cell(region);
    let extent = (1..3).map(|i| cell.hi[i] - cell.lo[i]).fold(0.0, f64::max);
    TUBE_WIDTH * extent.max(f64::MIN_POSITIVE)
}

/// Whether `cell` lies inside the tube max(|x2|, |x3|) ≤ `width` around the line.
pub(super) fn in_tube(cell: &Cell<3>, target: [f64; 3], width: f64) -> bool {
    (1..3).all(|i| cell.lo[i] - target[i] >= -width && cell.hi[i] - target[i] <= width)
}

/// The α pieces of Ω ∪ Ω′ and the β pieces of Ω, in (−π, π], each clear of the ends of
/// Ω and Ω′ by [`ANGLE_MARGIN`] · |Ω|, and cut at ±π: boxes (α, β) with the branch of α.
pub(super) fn angle_cells(omega: Omega) -> Vec<(Branch, Cell<2>)> {
    let margin = ANGLE_MARGIN * omega.width();
    let ends = [omega.lo, omega.hi, wrap(omega.lo + PI), wrap(omega.hi + PI)];
    let alphas = arcs(&ends, margin)
        .into_iter()
        .filter_map(|(lo, hi)| omega.branch(0.5 * (lo + hi)).map(|b| (b, lo, hi)));
    let betas: Vec<(f64, f64)> = arcs(&[omega.lo, omega.hi], margin)
        .into_iter()
        .filter(|&(lo, hi)| omega.contains(0.5 * (lo + hi)))
        .collect();
    alphas
        .flat_map(|(branch, a_lo, a_hi)| {
            betas.iter().map(move |&(b_lo, b_hi)| {
                let cell = Cell {
                    lo: [a_lo, b_lo],
                    hi: [a_hi, b_hi],
                };
                (branch, cell)
            })
        })
        .collect()
}

/// The arcs of (−π, π] between consecutive `ends` (and ±π), each shrunk by `margin` at
/// a real end.
fn arcs(ends: &[f64], margin: f64) -> Vec<(f64, f64)> {
    let mut cuts: Vec<(f64, bool)> = ends.iter().map(|&e| (e, true)).collect();
    // ±π are one angle: an end there is a real end at both sides of the range
    let at_pi = ends.iter().any(|e| e.abs() == PI);
    cuts.push((-PI, at_pi));
    cuts.push((PI, at_pi));
    cuts.sort_by(|a, b| a.0.total_cmp(&b.0));
    cuts.dedup_by(|later, kept| {
        let same = later.0 == kept.0;
        kept.1 |= same && later.1;
        same
    });
    cuts.windows(2)
        .filter_map(|pair| {
            let lo = pair[0].0 + if pair[0].1 { margin } else { 0.0 };
            let hi = pair[1].0 - if pair[1].1 { margin } else { 0.0 };
            (lo < hi).then_some((lo, hi))
        })
        .collect()
}

/// Whether `cell` meets the diagonal of `branch`: α = β in Ω, α = β ⊕ π in Ω′.
pub(super) fn meets_diagonal(branch: Branch, cell: &Cell<2>) -> bool {
    let (lo, hi) = (cell.lo[0] - cell.hi[1], cell.hi[0] - cell.lo[1]);
    let holds = |d: f64| lo <= d && d <= hi;
    match branch {
        Branch::Omega => holds(0.0),
        Branch::Opposite => holds(PI) || holds(-PI),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_omega_gives_omega_and_both_halves_of_its_opposite() {
        let cells = angle_cells(Omega::new(-PI / 2.0, PI / 2.0));
        let omega = cells.iter().filter(|(b, _)| *b == Branch::Omega).count();
        let opposite = cells.iter().filter(|(b, _)| *b == Branch::Opposite).count();
        assert_eq!((omega, opposite), (1, 2));
        let margin = ANGLE_MARGIN * PI;
        for (branch, cell) in &cells {
            let mid = cell.midpoint();
            assert_eq!(
                Omega::new(-PI / 2.0, PI / 2.0).branch(mid[0]),
                Some(*branch)
            );
            assert!((cell.lo[1] - (-PI / 2.0 + margin)).abs() < 1e-15);
        }
    }

    #[test]
    fn an_omega_through_pi_is_cut_there() {
        let omega = Omega::new(3.0 * PI / 4.0, -3.0 * PI / 4.0);
        let betas: Vec<Cell<2>> = angle_cells(omega)
            .into_iter()
            .filter(|(b, _)| *b == Branch::Opposite)
            .map(|(_, c)| c)
            .collect();
        // β ∈ Ω splits at ±π into two pieces
        assert!(betas.iter().any(|c| c.hi[1] == PI));
        assert!(betas.iter().any(|c| c.lo[1] == -PI));
    }
}
