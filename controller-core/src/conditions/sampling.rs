//! Where the checks look: the states ξ of a [`Region`] and the angle grid over Ω ∪ Ω′.

use core::f64::consts::PI;
use core::fmt;

use super::refine::Bounds;
use crate::angle::{ominus, oplus, Branch, Omega};
use crate::math;

/// The fraction of |Ω| that angle samples keep clear of ∂Ω and ∂Ω′.
const MARGIN: f64 = 0.02;
/// Step of the differences in α, β, as a fraction of the margin kept from the poles of γ:
/// the truncation error relative to ∂γ is then about 4 (step/distance)⁴ ≤ 1e-10.
const ANGLE_STEP: f64 = 2e-3;

/// The box of states ξ the checks sample: one half-open range `[lo, hi)` per component.
///
/// Written `check: { region: [1..5, 2.5..6, 4.5..8] }` in a declaration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// `(lo, hi)` for ξ1, ξ2, ξ3.
    pub ranges: [(f64, f64); 3],
}

impl Region {
    /// The box with the given ranges.
    pub const fn new(ranges: [(f64, f64); 3]) -> Self {
        Region { ranges }
    }

    /// Whether every range is finite with `lo < hi`.
    pub fn is_valid(&self) -> bool {
        self.ranges
            .iter()
            .all(|&(lo, hi)| lo.is_finite() && hi.is_finite() && lo < hi)
    }

    /// `ξ` lies in the box.
    pub fn contains(&self, xi: &[f64; 3]) -> bool {
        self.ranges
            .iter()
            .zip(xi)
            .all(|(&(lo, hi), &x)| lo <= x && x < hi)
    }

    /// The closed box, for refinement.
    pub(super) fn bounds(&self) -> Bounds<3> {
        Bounds {
            lo: self.ranges.map(|(lo, _)| lo),
            hi: self.ranges.map(|(_, hi)| hi),
        }
    }

    /// The ξ1-range of the box widened to hold `target`'s ξ1, as `(lo, hi)`: the line
    /// ξd + [x1, 0, 0] along which the law ends (x* = 0), checked beside the box.
    pub(super) fn target_line(&self, target: &[f64; 3]) -> (f64, f64) {
        let (lo, hi) = self.ranges[0];
        (lo.min(target[0]), hi.max(target[0]))
    }

    /// `n` deterministic quasi-random states in the box.
    pub fn samples(&self, n: usize) -> Samples {
        Samples {
            region: *self,
            next: 0,
            n,
        }
    }
}

impl fmt::Display for Region {
    /// `[1, 5] × [2.5, 6] × [4.5, 8]`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, (lo, hi)) in self.ranges.iter().enumerate() {
            let separator = if i == 0 { "" } else { " × " };
            write!(f, "{separator}[{lo}, {hi}]")?;
        }
        Ok(())
    }
}

/// `n` states in a [`Region`]: the Halton sequence in bases 2, 3, 5, from index 1.
#[derive(Clone, Debug)]
pub struct Samples {
    region: Region,
    next: usize,
    n: usize,
}

impl Iterator for Samples {
    type Item = [f64; 3];

    fn next(&mut self) -> Option<[f64; 3]> {
        if self.next == self.n {
            return None;
        }
        self.next += 1;
        let ranges = &self.region.ranges;
        Some(core::array::from_fn(|i| {
            let (lo, hi) = ranges[i];
            lo + (hi - lo) * radical_inverse(self.next, HALTON_BASES[i])
        }))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.n - self.next;
        (left, Some(left))
    }
}

impl ExactSizeIterator for Samples {}

/// One coprime base per component keeps the three coordinates uncorrelated.
const HALTON_BASES: [usize; 3] = [2, 3, 5];

/// The radical inverse of `index` in `base`: its digits mirrored about the point, in [0, 1).
fn radical_inverse(mut index: usize, base: usize) -> f64 {
    let inverse = 1.0 / base as f64;
    let (mut value, mut weight) = (0.0, inverse);
    while index > 0 {
        value += weight * (index % base) as f64;
        index /= base;
        weight *= inverse;
    }
    value
}

/// Midpoints of `n` equal cells of `[lo, hi]`: `lo + (hi − lo)(k + ½)/n`.
pub(super) fn midpoints(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let width = (hi - lo) / n as f64;
    (0..n).map(|k| lo + width * (k as f64 + 0.5)).collect()
}

/// The ends of the domain Ω ∪ Ω′ of α: the ends of Ω, and those of Ω ⊕ π across which α
/// changes branch (the end 0 of Ω ⊕ π for Ω = (−π, π) lies inside Ω), each with the sides
/// (+1 above, −1 below) that lie in a branch.
pub(super) fn domain_ends(omega: Omega) -> Vec<(f64, Vec<f64>)> {
    let offset = 1e-9 * omega.width();
    let candidates = [omega.lo, omega.hi, oplus(omega.lo, PI), oplus(omega.hi, PI)];
    let mut ends: Vec<(f64, Vec<f64>)> = Vec::new();
    for end in candidates {
        let (below, above) = (
            omega.branch(oplus(end, -offset)),
            omega.branch(oplus(end, offset)),
        );
        let seen = ends
            .iter()
            .any(|(e, _)| math::abs(ominus(*e, end)) < offset);
        let of_omega = end == omega.lo || end == omega.hi;
        if (of_omega || below != above) && !seen {
            let sides = [(-1.0, below), (1.0, above)];
            let sides = sides.iter().filter(|(_, b)| b.is_some()).map(|(s, _)| *s);
            ends.push((end, sides.collect()));
        }
    }
    ends
}

/// A connected run of sampled α in Ω or in Ω′, in circular order, clear of the boundaries.
pub(super) struct Piece {
    pub(super) branch: Branch,
    pub(super) alphas: Vec<f64>,
}

impl Piece {
    /// The sampled α unwrapped into one increasing run (a piece through ±π continues past
    /// π); evaluate at `wrap(α)`.
    pub(super) fn unwrapped(&self) -> Vec<f64> {
        let mut run = Vec::with_capacity(self.alphas.len());
        for &alpha in &self.alphas {
            let next = match run.last() {
                Some(&previous) => previous + ominus(alpha, previous),
                None => alpha,
            };
            run.push(next);
        }
        run
    }
}

/// The angle samples of A6–A8: β across Ω, α across each piece of Ω ∪ Ω′, all at least
/// [`MARGIN`] · |Ω| from ∂Ω and ∂Ω′.
pub(super) struct AngleGrid {
    /// β across Ω, increasing from its lower end: past π where Ω straddles ±π, so that
    /// a refinement in β moves along Ω; evaluate at `wrap(β)`.
    pub(super) betas: Vec<f64>,
    pub(super) pieces: Vec<Piece>,
    /// The step of finite differences in α and β.
    pub(super) step: f64,
}

impl AngleGrid {
    pub(super) fn new(omega: Omega, n: usize) -> Self {
        let margin = MARGIN * omega.width();
        AngleGrid {
            betas: midpoints(omega.lo + margin, omega.lo + omega.width() - margin, n),
            pieces: pieces(omega, n, margin),
            step: ANGLE_STEP * margin,
        }
    }

    /// The sampled β, each in (−π, π].
    pub(super) fn beta_values(&self) -> impl Iterator<Item = f64> + '_ {
        self.betas.iter().map(|&beta| crate::angle::wrap(beta))
    }

    pub(super) fn alphas(&self) -> impl Iterator<Item = f64> + '_ {
        self.pieces.iter().flat_map(|p| p.alphas.iter().copied())
    }

    pub(super) fn len(&self) -> usize {
        self.betas.len() * self.alphas().count()
    }
}

/// The runs of `n` midpoints of the circle that lie in one of Ω, Ω′ clear of the boundaries;
/// a run through ±π is one piece.
fn pieces(omega: Omega, n: usize, margin: f64) -> Vec<Piece> {
    let ends = [omega.lo, omega.hi, oplus(omega.lo, PI), oplus(omega.hi, PI)];
    let clear = |alpha: f64| {
        ends.iter()
            .all(|&end| math::abs(ominus(alpha, end)) >= margin)
    };
    let labels: Vec<(f64, Option<Branch>)> = midpoints(-PI, PI, n)
        .into_iter()
        .map(|alpha| (alpha, omega.branch(alpha).filter(|_| clear(alpha))))
        .collect();
    let mut pieces: Vec<Piece> = Vec::new();
    let mut previous = None;
    for &(alpha, label) in &labels {
        match (label, pieces.last_mut()) {
            (Some(_), Some(last)) if previous == label => last.alphas.push(alpha),
            (Some(branch), _) => pieces.push(Piece {
                branch,
                alphas: vec![alpha],
            }),
            (None, _) => {}
        }
        previous = label;
    }
    let wraps = labels[0].1.is_some() && labels[0].1 == labels[n - 1].1;
    if wraps && pieces.len() > 1 {
        let first = pieces.remove(0);
        if let Some(last) = pieces.last_mut() {
            last.alphas.extend(first.alphas);
        }
    }
    pieces
}
