//! The elementary functions generated code calls, one `f64` function each.
//!
//! This is the contract between `controller_symbolic::emit` and the runtime: every name
//! the emitter can produce is defined here. With the `std` feature they forward to the
//! inherent `f64` methods; without it, to `libm`, so generated controllers need only
//! `core`.

/// Defines each function as std's method of the same meaning, or libm's function.
macro_rules! forward {
    ($($(#[$doc:meta])* $name:ident => $method:ident, $libm:ident;)*) => {$(
        $(#[$doc])*
        #[inline]
        pub fn $name(x: f64) -> f64 {
            #[cfg(feature = "std")]
            {
                x.$method()
            }
            #[cfg(not(feature = "std"))]
            {
                libm::$libm(x)
            }
        }
    )*};
}

forward! {
    /// Sine.
    sin => sin, sin;
    /// Cosine.
    cos => cos, cos;
    /// Tangent.
    tan => tan, tan;
    /// Arcsine.
    asin => asin, asin;
    /// Arccosine.
    acos => acos, acos;
    /// Arctangent, in `(−π/2, π/2)`.
    atan => atan, atan;
    /// Hyperbolic sine.
    sinh => sinh, sinh;
    /// Hyperbolic cosine.
    cosh => cosh, cosh;
    /// Hyperbolic tangent.
    tanh => tanh, tanh;
    /// Inverse hyperbolic sine.
    asinh => asinh, asinh;
    /// Inverse hyperbolic cosine.
    acosh => acosh, acosh;
    /// Inverse hyperbolic tangent.
    atanh => atanh, atanh;
    /// Exponential.
    exp => exp, exp;
    /// Natural logarithm.
    ln => ln, log;
    /// Base-2 logarithm.
    log2 => log2, log2;
    /// Base-10 logarithm.
    log10 => log10, log10;
    /// Square root.
    sqrt => sqrt, sqrt;
    /// Cube root.
    cbrt => cbrt, cbrt;
    /// Absolute value.
    abs => abs, fabs;
    /// Largest integer not above `x`.
    floor => floor, floor;
}

/// `1` for `x ≥ +0`, `−1` for `x ≤ −0`, NaN for NaN (Rust's `f64::signum`).
#[inline]
pub fn signum(x: f64) -> f64 {
    if x.is_nan() {
        x
    } else if x.is_sign_negative() {
        -1.0
    } else {
        1.0
    }
}

/// `atan2(y, x)`: the angle of the point `(x, y)`, in `(−π, π]`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        y.atan2(x)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::atan2(y, x)
    }
}

/// `xʸ` for a real `y`.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.powf(y)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::pow(x, y)
    }
}

/// `xⁿ` for an integer `n`, by repeated squaring; the exponents of cos^m the paper uses,
/// 1 and 3, straight-line (the loop's latency sits on the control's critical path).
#[inline]
pub fn powi(x: f64, n: i32) -> f64 {
    match n {
        1 => return x,
        3 => return x * x * x,
        _ => {}
    }
    let mut base = if n < 0 { 1.0 / x } else { x };
    let mut exponent = n.unsigned_abs();
    let mut result = 1.0;
    while exponent > 0 {
        if exponent & 1 == 1 {
            result *= base;
        }
        base *= base;
        exponent >>= 1;
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powi_by_squaring_matches_std() {
        for x in [-2.5f64, -1.0, 0.0, 0.3, 1.0, 3.7] {
            for n in -7..=9 {
                let (ours, std) = (powi(x, n), x.powi(n));
                assert!(
                    ours == std || (ours - std).abs() <= 4.0 * f64::EPSILON * std.abs(),
                    "{x}^{n}: {ours} vs {std}"
                );
            }
        }
    }

    #[test]
    fn signum_is_rusts() {
        for x in [-0.0, 0.0, 2.0, -3.0, f64::INFINITY] {
            assert_eq!(signum(x), x.signum());
        }
        assert!(signum(f64::NAN).is_nan());
    }
}
