//! The number types an expression is evaluated over, behind one trait, [`Number`]:
//!
//! - `f64`, the value itself;
//! - [`Dual`], forward-mode derivatives (a value and its gradient, exact to rounding);
//! - [`Interval`], an enclosure of the value over a box, rounded outward;
//! - [`Support`], the set of inputs the value depends on.
//!
//! An expression written once over `N: Number` (the emitted code, or a walk of the
//! expression DAG) gives all three. Builds without std (`libm` for the math).
//!
//! # Example
//!
//! ```
//! use controller_number::{Dual, Interval, Number};
//!
//! fn f<N: Number>(x: N) -> N {
//!     x.sin() * x + N::constant(1.0)
//! }
//!
//! assert_eq!(f(0.5), 0.5f64.sin() * 0.5 + 1.0);
//! let dual = f(Dual::<f64, 1>::variable(0.5, 0));
//! assert!((dual.gradient[0] - (0.5f64.cos() * 0.5 + 0.5f64.sin())).abs() < 1e-15);
//! let enclosure = f(Interval::new(0.0, 1.0));
//! assert!(enclosure.contains(f(0.25)) && enclosure.contains(f(1.0)));
//! ```
#![cfg_attr(not(feature = "std"), no_std)]

mod dual;
mod float;
mod interval;
mod readable;
mod support;

pub use dual::Dual;
pub use float::powi;
pub use interval::Interval;
pub use readable::Readable;
pub use support::Support;

use core::ops::{Add, Div, Mul, Neg, Sub};

/// A number an expression can be evaluated over: the four operations, integer and real
/// powers, the elementary functions of the expression engine's table, and `select`.
///
/// Each method has the meaning of `f64`'s method of the same name (`ln` is the natural
/// logarithm, `cot`, `sec`, `csc` the reciprocals of `tan`, `cos`, `sin`).
pub trait Number:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The constant `value` (exact: a double is its own enclosure).
    fn constant(value: f64) -> Self;
    /// `xⁿ` for an integer `n`.
    fn powi(self, n: i32) -> Self;
    /// `selfᵉ` for a real exponent.
    fn powf(self, exponent: Self) -> Self;
    /// `atan2(self, x)`: the angle of the point `(x, self)`, in `(−π, π]`.
    fn atan2(self, x: Self) -> Self;
    /// `if a < b { then } else { otherwise }`.
    fn select(a: Self, b: Self, then: Self, otherwise: Self) -> Self;
    #[allow(missing_docs)]
    fn sin(self) -> Self;
    #[allow(missing_docs)]
    fn cos(self) -> Self;
    #[allow(missing_docs)]
    fn tan(self) -> Self;
    #[allow(missing_docs)]
    fn cot(self) -> Self;
    #[allow(missing_docs)]
    fn sec(self) -> Self;
    #[allow(missing_docs)]
    fn csc(self) -> Self;
    #[allow(missing_docs)]
    fn asin(self) -> Self;
    #[allow(missing_docs)]
    fn acos(self) -> Self;
    #[allow(missing_docs)]
    fn atan(self) -> Self;
    #[allow(missing_docs)]
    fn sinh(self) -> Self;
    #[allow(missing_docs)]
    fn cosh(self) -> Self;
    #[allow(missing_docs)]
    fn tanh(self) -> Self;
    #[allow(missing_docs)]
    fn asinh(self) -> Self;
    #[allow(missing_docs)]
    fn acosh(self) -> Self;
    #[allow(missing_docs)]
    fn atanh(self) -> Self;
    #[allow(missing_docs)]
    fn exp(self) -> Self;
    #[allow(missing_docs)]
    fn ln(self) -> Self;
    #[allow(missing_docs)]
    fn log2(self) -> Self;
    #[allow(missing_docs)]
    fn log10(self) -> Self;
    #[allow(missing_docs)]
    fn sqrt(self) -> Self;
    #[allow(missing_docs)]
    fn cbrt(self) -> Self;
    #[allow(missing_docs)]
    fn abs(self) -> Self;
    /// `1` for `x ≥ +0`, `−1` for `x ≤ −0` (Rust's `signum`).
    fn signum(self) -> Self;
}
