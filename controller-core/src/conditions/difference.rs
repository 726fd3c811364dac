//! Fourth-order central differences: the independent reference for analytic derivatives.

use crate::math;

/// Step of the fourth-order central differences in ξ, per unit of the coordinate.
const FD_STEP: f64 = 1e-3;
/// Analytic derivatives must match finite differences to this (relative, floor 1).
pub(super) const DERIVATIVE_TOL: f64 = 1e-6;

/// f′(x) by the fourth-order central difference (f(x−2h) − 8f(x−h) + 8f(x+h) − f(x+2h)) / 12h.
pub(super) fn central_difference<const N: usize>(
    f: impl Fn(f64) -> [f64; N],
    x: f64,
    h: f64,
) -> [f64; N] {
    let (m2, m1, p1, p2) = (f(x - 2.0 * h), f(x - h), f(x + h), f(x + 2.0 * h));
    core::array::from_fn(|i| (m2[i] - p2[i] + 8.0 * (p1[i] - m1[i])) / (12.0 * h))
}

/// The difference step for a coordinate of size `x`.
pub(super) fn step(x: f64) -> f64 {
    FD_STEP * math::abs(x).max(1.0)
}
