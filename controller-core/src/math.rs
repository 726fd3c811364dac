//! The elementary functions generated code calls, one `f64` function each.
//!
//! This is the contract between `controller_symbolic::emit` and the runtime: every name
//! the emitter can produce is defined here. With the `std` feature these forward to the
//! inherent `f64` methods.

macro_rules! forward {
    ($($(#[$doc:meta])* $name:ident => $method:ident;)*) => {$(
        $(#[$doc])*
        #[inline]
        pub fn $name(x: f64) -> f64 {
            x.$method()
        }
    )*};
}

forward! {
    /// Sine.
    sin => sin;
    /// Cosine.
    cos => cos;
    /// Tangent.
    tan => tan;
    /// Arcsine.
    asin => asin;
    /// Arccosine.
    acos => acos;
    /// Arctangent, in `(−π/2, π/2)`.
    atan => atan;
    /// Hyperbolic sine.
    sinh => sinh;
    /// Hyperbolic cosine.
    cosh => cosh;
    /// Hyperbolic tangent.
    tanh => tanh;
    /// Inverse hyperbolic sine.
    asinh => asinh;
    /// Inverse hyperbolic cosine.
    acosh => acosh;
    /// Inverse hyperbolic tangent.
    atanh => atanh;
    /// Exponential.
    exp => exp;
    /// Natural logarithm.
    ln => ln;
    /// Base-2 logarithm.
    log2 => log2;
    /// Base-10 logarithm.
    log10 => log10;
    /// Square root.
    sqrt => sqrt;
    /// Cube root.
    cbrt => cbrt;
    /// Absolute value.
    abs => abs;
    /// Largest integer not above `x`.
    floor => floor;
    /// `1` for `x ≥ +0`, `−1` for `x ≤ −0` (Rust's `f64::signum`).
    signum => signum;
}

/// `atan2(y, x)`: the angle of the point `(x, y)`, in `(−π, π]`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    y.atan2(x)
}

/// `xⁿ` for an integer `n`.
#[inline]
pub fn powi(x: f64, n: i32) -> f64 {
    x.powi(n)
}

/// `xʸ` for a real `y`.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    x.powf(y)
}
