//! The controller gains k1, k2, m, c of the law (27), (31).

use crate::error::ConfigError;

/// Gains of the control law: `k1, k2, c > 0` and `m = 2k + 1` odd (eqs. 27, 31).
///
/// A plain value; a system's constructor validates it.
///
/// # Example
///
/// ```
/// use controller_core::Gains;
///
/// assert!(Gains::PAPER.validate().is_ok());
/// assert!(Gains { m: 2, ..Gains::PAPER }.validate().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Gains {
    /// Convergence rate of γ: V̇2 = −c k1 γ² (eq. 35).
    pub k1: f64,
    /// Convergence rate of ρα and α (eqs. 28, 30).
    pub k2: f64,
    /// Exponent of cos(β − α) in the law, odd and at least 1.
    pub m: u32,
    /// Weight of γ against γ0 in V2 = ½ c γ² + ½ γ0² (eq. 32).
    pub c: f64,
}

impl Gains {
    /// The gains of the paper's experiments (Section 5.3): k1 = 3, k2 = 1, m = 3, c = 0.5.
    pub const PAPER: Gains = Gains {
        k1: 3.0,
        k2: 1.0,
        m: 3,
        c: 0.5,
    };

    /// The range a gain must lie in: the law multiplies and divides by them (k2/c in
    /// (31), k2²/c in (46)), so a gain far outside it overflows the control itself.
    pub const RANGE: (f64, f64) = (1e-100, 1e100);

    /// Checks `k1, k2, c` in [`Self::RANGE`] (positive and finite), and `m` odd.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let (lo, hi) = Self::RANGE;
        for (name, value) in [("k1", self.k1), ("k2", self.k2), ("c", self.c)] {
            if !(lo..=hi).contains(&value) {
                return Err(ConfigError::Gain { name, value });
            }
        }
        if self.m % 2 == 0 || i32::try_from(self.m).is_err() {
            return Err(ConfigError::Exponent { m: self.m });
        }
        Ok(())
    }
}

impl Default for Gains {
    /// [`Gains::PAPER`].
    fn default() -> Self {
        Gains::PAPER
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invalid_gains_say_which_and_why() {
        let cases = [
            (
                Gains {
                    k1: 0.0,
                    ..Gains::PAPER
                },
                "k1 must be positive, in [1e-100, 1e100], got 0",
            ),
            (
                Gains {
                    k2: -1.0,
                    ..Gains::PAPER
                },
                "k2 must be positive, in [1e-100, 1e100], got -1",
            ),
            (
                Gains {
                    c: f64::NAN,
                    ..Gains::PAPER
                },
                "c must be positive, in [1e-100, 1e100], got NaN",
            ),
            (
                Gains {
                    k1: f64::INFINITY,
                    ..Gains::PAPER
                },
                "k1 must be positive, in [1e-100, 1e100], got inf",
            ),
            (
                Gains {
                    m: 0,
                    ..Gains::PAPER
                },
                "m must be odd (m = 2k + 1) and below 2³¹, got 0",
            ),
            (
                Gains {
                    m: 4,
                    ..Gains::PAPER
                },
                "m must be odd (m = 2k + 1) and below 2³¹, got 4",
            ),
            (
                Gains {
                    m: u32::MAX,
                    ..Gains::PAPER
                },
                "m must be odd (m = 2k + 1) and below 2³¹, got 4294967295",
            ),
        ];
        for (gains, message) in cases {
            assert_eq!(gains.validate().unwrap_err().to_string(), message);
        }
    }

    #[test]
    fn odd_exponents_are_valid() {
        for m in [1, 3, 9, 101] {
            assert!(Gains { m, ..Gains::PAPER }.validate().is_ok());
        }
    }
}
