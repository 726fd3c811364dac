//! Numbers in messages: plain where they read so, scientific where tiny or huge.

use core::fmt;

/// `x` printed as `{}` when 1e-4 ≤ |x| < 1e6 (or x is 0, ±∞ or NaN) and as `{:e}`
/// otherwise, so that a subnormal prints as `1.96e-163`, not as 300 digits.
///
/// ```
/// use controller_number::Readable;
///
/// assert_eq!(Readable(0.25).to_string(), "0.25");
/// assert_eq!(Readable(-1.5e-300).to_string(), "-1.5e-300");
/// assert_eq!(Readable(8e11).to_string(), "8e11");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readable(pub f64);

impl fmt::Display for Readable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let magnitude = if x < 0.0 { -x } else { x };
        if x == 0.0 || !x.is_finite() || (1e-4..1e6).contains(&magnitude) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}
