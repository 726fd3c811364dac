//! `f64` as a [`Number`]: std's methods (libm's functions without std), as the
//! generated code's `controller_core::math` computes them.

use core::ops::{Div, Mul};

use crate::Number;

/// Forwards each unary function to std's method of the same meaning, or to libm's.
macro_rules! unary {
    ($($name:ident => $method:ident, $libm:ident;)*) => {
        $(
            #[inline]
            fn $name(self) -> f64 {
                #[cfg(feature = "std")]
                {
                    f64::$method(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$libm(self)
                }
            }
        )*
    };
}

impl Number for f64 {
    #[inline]
    fn constant(value: f64) -> f64 {
        value
    }

    #[inline]
    fn powi(self, n: i32) -> f64 {
        powi(self, n)
    }

    #[inline]
    fn powf(self, exponent: f64) -> f64 {
        #[cfg(feature = "std")]
        {
            f64::powf(self, exponent)
        }
        #[cfg(not(feature = "std"))]
        {
            libm::pow(self, exponent)
        }
    }

    #[inline]
    fn atan2(self, x: f64) -> f64 {
        #[cfg(feature = "std")]
        {
            f64::atan2(self, x)
        }
        #[cfg(not(feature = "std"))]
        {
            libm::atan2(self, x)
        }
    }

    #[inline]
    fn select(a: f64, b: f64, then: f64, otherwise: f64) -> f64 {
        if a < b {
            then
        } else {
            otherwise
        }
    }

    #[inline]
    fn cot(self) -> f64 {
        1.0 / Number::tan(self)
    }

    #[inline]
    fn sec(self) -> f64 {
        1.0 / Number::cos(self)
    }

    #[inline]
    fn csc(self) -> f64 {
        1.0 / Number::sin(self)
    }

    #[inline]
    fn signum(self) -> f64 {
        if self.is_nan() {
            self
        } else if self.is_sign_negative() {
            -1.0
        } else {
            1.0
        }
    }

    unary! {
        sin => sin, sin;
        cos => cos, cos;
        tan => tan, tan;
        asin => asin, asin;
        acos => acos, acos;
        atan => atan, atan;
        sinh => sinh, sinh;
        cosh => cosh, cosh;
        tanh => tanh, tanh;
        asinh => asinh, asinh;
        acosh => acosh, acosh;
        atanh => atanh, atanh;
        exp => exp, exp;
        ln => ln, log;
        log2 => log2, log2;
        log10 => log10, log10;
        sqrt => sqrt, sqrt;
        cbrt => cbrt, cbrt;
        abs => abs, fabs;
    }
}

/// `xⁿ` for an integer `n`, by repeated squaring; the exponents of cos^m the paper
/// uses, 1 and 3, straight-line (the loop's latency sits on the control's critical
/// path). The one `powi` of the generated code, the interpreter and the JIT.
/// Generic over the float type, for `f32` controllers too.
#[inline]
pub fn powi<T>(x: T, n: i32) -> T
where
    T: Copy + Mul<Output = T> + Div<Output = T> + From<f32>,
{
    match n {
        1 => return x,
        3 => return x * x * x,
        _ => {}
    }
    let one = T::from(1.0);
    let mut base = if n < 0 { one / x } else { x };
    let mut exponent = n.unsigned_abs();
    let mut result = one;
    while exponent > 0 {
        if exponent & 1 == 1 {
            result = result * base;
        }
        base = base * base;
        exponent >>= 1;
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::relative_eq;

    #[test]
    fn powi_by_squaring_matches_std() {
        for x in [-2.5f64, -1.0, 0.0, 0.3, 1.0, 3.7] {
            for n in -7..=9 {
                let (ours, std) = (powi(x, n), x.powi(n));
                assert!(
                    relative_eq!(ours, std, epsilon = 0.0, max_relative = 4.0 * f64::EPSILON),
                    "{x}^{n}: {ours} vs {std}"
                );
            }
        }
    }

    #[test]
    fn signum_is_rusts() {
        for x in [-0.0, 0.0, 2.0, -3.0, f64::INFINITY] {
            assert_eq!(Number::signum(x), x.signum());
        }
        assert!(Number::signum(f64::NAN).is_nan());
    }

    #[test]
    fn reciprocal_trigonometry() {
        use core::f64::consts::{FRAC_PI_3, FRAC_PI_4, FRAC_PI_6};
        let close = |a: f64, b: f64| approx::relative_eq!(a, b, max_relative = 4.0 * f64::EPSILON);
        assert!(close(Number::cot(FRAC_PI_4), 1.0));
        assert!(close(Number::cot(FRAC_PI_3), 1.0 / 3f64.sqrt()));
        assert!(close(Number::sec(FRAC_PI_3), 2.0));
        assert!(close(Number::csc(FRAC_PI_6), 2.0));
        assert!(close(Number::csc(-FRAC_PI_6), -2.0));
    }
}
