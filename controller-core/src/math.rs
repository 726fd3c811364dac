//! The elementary functions generated code calls, one `f64` function each, and the same
//! for `f32` in [`f32`](mod@f32) (a declaration with `scalar: f32`).
//!
//! This is the contract between `controller_symbolic::emit` and the runtime: every name
//! the emitter can produce is defined here. With the `std` feature they forward to the
//! inherent methods; without it, to `libm`, so generated controllers need only `core`.

/// Defines, for the float type `$t`, each unary function as std's method of the same
/// meaning or libm's function, and `signum`, `atan2`, `powf`.
macro_rules! elementary {
    ($t:ident, atan2: $atan2:ident, pow: $pow:ident,
     $($(#[$doc:meta])* $name:ident => $method:ident, $libm:ident;)*) => {
        $(
            $(#[$doc])*
            #[inline]
            pub fn $name(x: $t) -> $t {
                #[cfg(feature = "std")]
                {
                    x.$method()
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$libm(x)
                }
            }
        )*

        /// `1` for `x ≥ +0`, `−1` for `x ≤ −0`, NaN for NaN (Rust's `signum`).
        #[inline]
        pub fn signum(x: $t) -> $t {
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
        pub fn atan2(y: $t, x: $t) -> $t {
            #[cfg(feature = "std")]
            {
                y.atan2(x)
            }
            #[cfg(not(feature = "std"))]
            {
                libm::$atan2(y, x)
            }
        }

        /// `xʸ` for a real `y`.
        #[inline]
        pub fn powf(x: $t, y: $t) -> $t {
            #[cfg(feature = "std")]
            {
                x.powf(y)
            }
            #[cfg(not(feature = "std"))]
            {
                libm::$pow(x, y)
            }
        }

    };
}

/// `xⁿ` for an integer `n`: [`controller_number::powi`], the one `powi` of the generated
/// code, the interpreter and the compiled programs.
#[inline]
pub fn powi(x: f64, n: i32) -> f64 {
    controller_number::powi(x, n)
}

elementary! {
    f64, atan2: atan2, pow: pow,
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

/// The same functions in single precision, for microcontroller FPUs.
pub mod f32 {
    /// `xⁿ` for an integer `n`: [`controller_number::powi`] in single precision.
    #[inline]
    pub fn powi(x: f32, n: i32) -> f32 {
        controller_number::powi(x, n)
    }

    elementary! {
        f32, atan2: atan2f, pow: powf,
        /// Sine.
        sin => sin, sinf;
        /// Cosine.
        cos => cos, cosf;
        /// Tangent.
        tan => tan, tanf;
        /// Arcsine.
        asin => asin, asinf;
        /// Arccosine.
        acos => acos, acosf;
        /// Arctangent, in `(−π/2, π/2)`.
        atan => atan, atanf;
        /// Hyperbolic sine.
        sinh => sinh, sinhf;
        /// Hyperbolic cosine.
        cosh => cosh, coshf;
        /// Hyperbolic tangent.
        tanh => tanh, tanhf;
        /// Inverse hyperbolic sine.
        asinh => asinh, asinhf;
        /// Inverse hyperbolic cosine.
        acosh => acosh, acoshf;
        /// Inverse hyperbolic tangent.
        atanh => atanh, atanhf;
        /// Exponential.
        exp => exp, expf;
        /// Natural logarithm.
        ln => ln, logf;
        /// Base-2 logarithm.
        log2 => log2, log2f;
        /// Base-10 logarithm.
        log10 => log10, log10f;
        /// Square root.
        sqrt => sqrt, sqrtf;
        /// Cube root.
        cbrt => cbrt, cbrtf;
        /// Absolute value.
        abs => abs, fabsf;
        /// Largest integer not above `x`.
        floor => floor, floorf;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_precision_takes_known_values() {
        use core::f32::consts::{FRAC_PI_4, SQRT_2};
        // with std these are std's, without it libm's: both must round to these
        assert_eq!(super::f32::powi(1.5, 3), 3.375);
        assert_eq!(super::f32::sqrt(2.0), SQRT_2);
        let atan2 = super::f32::atan2;
        approx::assert_relative_eq!(
            atan2(1.0, -1.0),
            3.0 * FRAC_PI_4,
            max_relative = 2.0 * f32::EPSILON
        );
        approx::assert_relative_eq!(
            atan2(-1.0, 0.0),
            -2.0 * FRAC_PI_4,
            max_relative = 2.0 * f32::EPSILON
        );
    }

    #[test]
    fn signum_is_rusts() {
        for x in [-0.0, 0.0, 2.0, -3.0, f64::INFINITY] {
            assert_eq!(signum(x), x.signum());
        }
        assert!(signum(f64::NAN).is_nan());
    }
}
