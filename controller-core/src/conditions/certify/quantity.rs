//! The bounded quantities by the names the docs and certificates print, over any number
//! type, and the rule each must satisfy.

use core::f64::consts::{PI, TAU};

use crate::angle::{wrap, Directions, Omega};
use crate::enclosed::Enclosed;
use crate::number::{Interval, Number, Support};

/// What a quantity must satisfy on its set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Rule {
    /// Nonzero, of one sign on the whole set.
    OneSign,
    /// Nonzero (the sign may differ from box to box).
    NonZero,
    /// Positive.
    Positive,
    /// Finite.
    Finite,
    /// Nonnegative.
    NonNegative,
    /// γ: nonzero, except on boxes that meet the diagonal α = β (α = β ⊕ π in Ω′),
    /// where ∂γ/∂β is nonzero instead (γ vanishes on the diagonal and is monotone in β
    /// across it, so it has no other zero there).
    OffDiagonal,
}

impl Rule {
    /// Whether an enclosure over a whole box proves the rule there.
    pub fn holds(self, enclosure: Interval) -> bool {
        enclosure.is_continuous()
            && match self {
                Rule::OneSign | Rule::NonZero | Rule::OffDiagonal => enclosure.excludes_zero(),
                Rule::Positive => enclosure.lo() > 0.0,
                Rule::Finite => enclosure.lo().is_finite() && enclosure.hi().is_finite(),
                Rule::NonNegative => enclosure.lo() >= 0.0,
            }
    }

    /// Whether a point's own enclosure breaks the rule.
    pub(super) fn broken_by(self, enclosure: Interval) -> bool {
        match self {
            Rule::OneSign | Rule::NonZero => enclosure.lo() == 0.0 && enclosure.hi() == 0.0,
            Rule::Positive => enclosure.hi() <= 0.0,
            Rule::NonNegative => enclosure.hi() < 0.0,
            Rule::Finite | Rule::OffDiagonal => false,
        }
    }
}

/// The quantities over states, by name.
pub const STATE_QUANTITIES: [&str; 6] = [
    "g11",
    "g_star_norm",
    "g_star_dxi1_norm",
    "lie_bracket_det",
    "alpha_gap_clearance",
    "beta_omega_clearance",
];

/// The quantities over angles, by name.
pub const ANGLE_QUANTITIES: [&str; 6] = [
    "gamma",
    "gamma_dalpha",
    "gamma_dbeta",
    "gamma_dalpha_dalpha",
    "gamma_dalpha_dbeta",
    "gamma_dbeta_dbeta",
];

/// The state quantity `name` at `xi`, of the emitted quantities.
pub fn state_quantity<S: Enclosed, N: Number>(sys: &S, name: &str, xi: [N; 3]) -> Option<N> {
    let norm = |v: [N; 2]| (v[0] * v[0] + v[1] * v[1]).sqrt();
    let q = || sys.state_quantities(xi);
    Some(match name {
        "g11" => q().g11,
        "g_star_norm" => norm([q().g2[1], q().g2[2]]),
        "g_star_dxi1_norm" => norm(q().g_star_dxi1),
        "lie_bracket_det" => q().lie_bracket_det,
        _ => return None,
    })
}

/// The state quantity `name` over the box `xi`: [`state_quantity`], and
/// `alpha_gap_clearance`, for which intervals are needed.
pub fn enclose_state<S: Enclosed>(sys: &S, name: &str, xi: [Interval; 3]) -> Option<Interval> {
    match name {
        "alpha_gap_clearance" => Some(alpha_gap_clearance(sys, xi)),
        "beta_omega_clearance" => Some(beta_omega_clearance(sys, xi)),
        _ => state_quantity(sys, name, xi),
    }
}

/// How far x* = (ξ2 − ξd2, ξ3 − ξd3) keeps out of the gaps of Ω ∪ Ω′ (the open arcs of
/// α in neither Ω nor Ω′, each narrower than π): the least over the gaps of
/// max(−d₁ × x*, −x* × d₂) with d₁, d₂ the directions of its ends. It is ≥ 0 exactly
/// where α lies in the closure of Ω ∪ Ω′ (α on ∂Ω, like x* = 0, is where the law is
/// singular, not a violation), and negative where α lies in a gap.
pub fn alpha_gap_clearance<S: Enclosed>(sys: &S, xi: [Interval; 3]) -> Interval {
    let [x2, x3] = x_star(sys, xi);
    let direction = |angle: f64| [angle.cos(), angle.sin()].map(Interval::constant);
    let gaps = alpha_gaps(sys.omega());
    let clearance = gaps.iter().map(|&(start, end)| {
        let (d1, d2) = (direction(start), direction(end));
        let after_start = d1[0] * x3 - d1[1] * x2;
        let before_end = x2 * d2[1] - x3 * d2[0];
        max(-after_start, -before_end)
    });
    clearance.reduce(min).unwrap_or(Interval::point(f64::MAX))
}

/// How far g*2 keeps inside Ω, by cross products with the directions of its ends
/// (`Directions::contains`, over intervals): for |Ω| ≤ π the lesser of d_lo × g*2 and
/// g*2 × d_hi, for a wider Ω the greater (and, for the whole circle but π, −d · g*2
/// besides). Positive exactly where β = arg g*2 lies in Ω.
pub fn beta_omega_clearance<S: Enclosed>(sys: &S, xi: [Interval; 3]) -> Interval {
    let q = sys.state_quantities(xi);
    let [g22, g23] = [q.g2[1], q.g2[2]];
    let omega = sys.omega();
    let directions = Directions::of(&omega);
    let [lo, hi] = [directions.lo, directions.hi].map(|d| d.map(Interval::constant));
    let after_lo = lo[0] * g23 - lo[1] * g22;
    let before_hi = g22 * hi[1] - g23 * hi[0];
    if !directions.wide {
        return min(after_lo, before_hi);
    }
    let clearance = max(after_lo, before_hi);
    if omega.width() < TAU {
        return clearance;
    }
    max(clearance, -(lo[0] * g22 + lo[1] * g23))
}

fn max(a: Interval, b: Interval) -> Interval {
    Interval::new(a.lo().max(b.lo()), a.hi().max(b.hi()))
}

fn min(a: Interval, b: Interval) -> Interval {
    Interval::new(a.lo().min(b.lo()), a.hi().min(b.hi()))
}

/// The gaps of Ω ∪ Ω′: the arcs between consecutive ends of Ω and Ω′ that hold α in
/// neither, as (start, end) counter-clockwise.
fn alpha_gaps(omega: Omega) -> Vec<(f64, f64)> {
    let mut ends = [omega.lo, omega.hi, wrap(omega.lo + PI), wrap(omega.hi + PI)];
    ends.sort_by(f64::total_cmp);
    (0..4)
        .filter_map(|i| {
            let (start, end) = (ends[i], ends[(i + 1) % 4]);
            let width = if i == 3 {
                end + TAU - start
            } else {
                end - start
            };
            let middle = wrap(start + 0.5 * width);
            // ends that rounding set apart by a few ulps are one end, not a gap
            (width > 1e-12 && omega.branch(middle).is_none()).then_some((start, end))
        })
        .collect()
}

/// x* = (ξ2 − ξd2, ξ3 − ξd3).
fn x_star<S: Enclosed>(sys: &S, xi: [Interval; 3]) -> [Interval; 2] {
    let target = sys.target();
    [1, 2].map(|i| xi[i] - Interval::constant(target[i]))
}

/// The angle quantity `name` at `(alpha, beta)`.
pub fn angle_quantity<S: Enclosed, N: Number>(sys: &S, name: &str, angles: [N; 2]) -> Option<N> {
    let q = sys.angle_quantities(angles[0], angles[1]);
    Some(match name {
        "gamma" => q.gamma,
        "gamma_dalpha" => q.gamma_dalpha,
        "gamma_dbeta" => q.gamma_dbeta,
        "gamma_dalpha_dalpha" => q.gamma_second[0],
        "gamma_dalpha_dbeta" => q.gamma_second[1],
        "gamma_dbeta_dbeta" => q.gamma_second[2],
        _ => return None,
    })
}

/// The inputs a quantity depends on, from its expression (split only along those).
pub(super) fn state_support<S: Enclosed>(sys: &S, name: &str) -> [bool; 3] {
    match name {
        "alpha_gap_clearance" => return [false, true, true],
        "beta_omega_clearance" => {
            let xi = [0, 1, 2].map(Support::variable);
            let [_, g22, g23] = sys.state_quantities(xi).g2;
            let support = g22 + g23;
            return [0, 1, 2].map(|i| support.contains(i));
        }
        _ => {}
    }
    let xi = [0, 1, 2].map(Support::variable);
    let support = state_quantity(sys, name, xi).unwrap_or_default();
    [0, 1, 2].map(|i| support.contains(i))
}

/// As [`state_support`], over (α, β).
pub(super) fn angle_support<S: Enclosed>(sys: &S, name: &str) -> [bool; 2] {
    let angles = [0, 1].map(Support::variable);
    let support = angle_quantity(sys, name, angles).unwrap_or_default();
    [0, 1].map(|i| support.contains(i))
}
