//! The law at an error too small to square, and at the equilibrium.
//!
//! The law (27), (31) computes ρα = √(x2² + x3²) and, in its simplified form, squares and
//! products of x2 and x3. Once x* is below about 1e-154 those underflow, and ρα = 0 or
//! a division by it ends a run that had converged. So where 0 < max(|x2|, |x3|) <
//! [`Float::SMALL`], the law is evaluated at the error x̂ = (x1, λ x2, λ x3), λ a power
//! of two that brings x* into range: the same α and, to 1e-60 relative, the same g2 and
//! β. What depends on ρα itself is then put back: u2 (27) is ρα times a function of α
//! and the state, so u2 = û2 / λ; and u1 (31) = S − D u2, where S (the steering over
//! h1 g11) has no ρα in it and D = (h2 + h1 g21)/(h1 g11) is u2's share.
//!
//! Below the normal numbers (max(|x2|, |x3|) < [`Float::FLOOR`]) x2 and x3 keep only
//! a few bits each, and rounding turns the direction of x* — α — into noise (a run that
//! has converged then sees α jump and steers β after it). There the law's own limit as
//! ρα → 0 is used: (27) gives u2 → 0, and the controller holds x* still and drives x1 to
//! 0 by the local law (49) of Proposition 4, [`crate::hybrid::local_law`], as the hybrid
//! law does below its ε.
//!
//! At x = 0, the equilibrium, the law is u = 0.
//!
//! # Example
//!
//! ```
//! use controller_core::small_error;
//!
//! let tiny = [1e-3, 3e-300, -4e-300];
//! assert!(!small_error::direction_lost(&tiny));
//! let scaled = small_error::rescale(&tiny).expect("x* is too small to square");
//! assert_eq!(scaled.x[0], 1e-3);
//! // the direction of x* is kept exactly, its size brought into range
//! assert_eq!(scaled.x[1] * scaled.factor, 3e-300);
//! assert!(scaled.x[1] > 1e-61);
//! assert!(small_error::rescale(&[1.0, 0.5, 0.2]).is_none());
//! assert!(small_error::rescale(&[1.0, 0.0, 0.0]).is_none()); // ρα = 0: undefined
//! ```

use core::ops::{Div, Mul, Sub};

/// The number types a controller computes in.
pub trait Float:
    Copy + PartialOrd + Mul<Output = Self> + Sub<Output = Self> + Div<Output = Self>
{
    /// Zero.
    const ZERO: Self;
    /// One.
    const ONE: Self;
    /// Below this max(|x2|, |x3|) the law's squares and fourth powers lose precision:
    /// 2⁻²⁰⁰ in f64, 2⁻²⁴ in f32.
    const SMALL: Self;
    /// The factor x* is scaled by per round, exact: 2⁶⁴ in f64, 2¹⁶ in f32.
    const STEP: Self;
    /// The smallest normal number: below it x* has lost the precision of its direction.
    const FLOOR: Self;
    /// |x|.
    fn magnitude(self) -> Self;
}

macro_rules! float {
    ($t:ty, $small:expr, $step:expr) => {
        impl Float for $t {
            const ZERO: $t = 0.0;
            const ONE: $t = 1.0;
            const SMALL: $t = $small;
            const STEP: $t = $step;
            const FLOOR: $t = <$t>::MIN_POSITIVE;
            fn magnitude(self) -> $t {
                if self < 0.0 {
                    -self
                } else {
                    self
                }
            }
        }
    };
}

float!(f64, 6.223015277861142e-61, 18446744073709551616.0);
float!(f32, 5.9604645e-8, 65536.0);

/// The error x with x* scaled by a power of two λ into range, and 1/λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rescaled<S> {
    /// x̂ = (x1, λ x2, λ x3).
    pub x: [S; 3],
    /// 1/λ, exact: x* = x̂* · factor.
    pub factor: S,
}

/// max(|x2|, |x3|), or `None` if either is NaN (left to the state check).
fn largest<S: Float>(x2: S, x3: S) -> Option<S> {
    #[allow(clippy::eq_op)]
    let numbers = x2 == x2 && x3 == x3;
    let largest = if x2.magnitude() > x3.magnitude() {
        x2.magnitude()
    } else {
        x3.magnitude()
    };
    numbers.then_some(largest)
}

/// Whether 0 < max(|x2|, |x3|) < [`Float::FLOOR`]: x* subnormal, its direction noise,
/// where the law is its limit, the local law (49).
#[inline]
pub fn direction_lost<S: Float>(x: &[S; 3]) -> bool {
    largest(x[1], x[2]).is_some_and(|largest| largest > S::ZERO && largest < S::FLOOR)
}

/// `x` with x* scaled into range, where [`Float::FLOOR`] ≤ max(|x2|, |x3|) <
/// [`Float::SMALL`]; `None` where the law computes as it is (and at ρα = 0, which it
/// refuses, and where [`direction_lost`]).
#[inline]
pub fn rescale<S: Float>(x: &[S; 3]) -> Option<Rescaled<S>> {
    let [x1, mut x2, mut x3] = *x;
    let mut largest = largest(x2, x3)?;
    if !(largest >= S::FLOOR && largest < S::SMALL) {
        return None;
    }
    let mut lambda = S::ONE;
    while largest < S::SMALL {
        x2 = x2 * S::STEP;
        x3 = x3 * S::STEP;
        largest = largest * S::STEP;
        lambda = lambda * S::STEP;
    }
    Some(Rescaled {
        x: [x1, x2, x3],
        factor: S::ONE / lambda,
    })
}

/// (u1, u2) at x from the law at x̂: u2 = û2 · factor (27), u1 = S − D u2 (31), with S
/// and D evaluated at x̂.
#[inline]
pub fn combine<S: Float>(factor: S, u2_rescaled: S, steering: S, drift: S) -> (S, S) {
    let u2 = u2_rescaled * factor;
    (steering - drift * u2, u2)
}

/// Whether `x` is the equilibrium x = 0, where the law is u = 0.
#[inline]
pub fn is_equilibrium<S: Float>(x: &[S; 3]) -> bool {
    x.iter().all(|&component| component == S::ZERO)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smallest_errors_are_scaled_exactly_into_range() {
        for x2 in [f64::MIN_POSITIVE, -1e-300, 1e-200, 1e-61] {
            let x = [0.5, x2, 3.0 * x2];
            let scaled = rescale(&x).expect("small");
            assert_eq!(scaled.x[0], 0.5);
            // exact: the direction of x* and x* itself are recovered bit for bit
            assert_eq!(scaled.x[1] * scaled.factor, x2);
            assert_eq!(scaled.x[2] * scaled.factor, 3.0 * x2);
            let largest = scaled.x[2].magnitude();
            assert!(
                (f64::SMALL..f64::SMALL * f64::STEP).contains(&largest),
                "{largest:e}"
            );
        }
    }

    #[test]
    fn an_error_in_range_zero_or_nan_is_left_as_it_is() {
        for x in [
            [0.0, 1e-60, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, f64::NAN, 1e-300],
            [0.0; 3],
        ] {
            assert_eq!(rescale(&x), None, "{x:?}");
        }
        assert!(rescale(&[0.0f32, 1e-30, 0.0]).is_some());
        for subnormal in [5e-324, -1e-310, f64::MIN_POSITIVE / 2.0] {
            assert_eq!(rescale(&[0.0, subnormal, 0.0]), None);
            assert!(direction_lost(&[0.0, 0.0, subnormal]));
        }
        assert!(!direction_lost(&[0.0, f64::MIN_POSITIVE, 0.0]));
        assert!(!direction_lost(&[0.0, f64::NAN, 1e-320]));
        assert!(is_equilibrium(&[0.0, -0.0, 0.0]));
        assert!(!is_equilibrium(&[0.0, 5e-324, 0.0]));
    }

    #[test]
    fn the_parts_recombine_as_31_says() {
        // u1 = S − D u2 at the true ρα, u2 scaled back
        assert_eq!(combine(0.25, 8.0, 1.0, 0.5), (0.0, 2.0));
    }
}
