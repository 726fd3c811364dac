//! What a check returns: a [`Report`] of the bounds it observed or the [`Violation`] it
//! found, with the number formatting and the small requirements every check shares.

use core::fmt;

use super::sampling::Region;
use crate::angle::Omega;
use crate::math;

/// A quantity an assumption requires to be nonzero counts as vanishing at or below this.
const VANISHING: f64 = 1e-12;

/// What a passing check evaluated and the bounds it observed.
///
/// # Example
///
/// ```
/// use controller_core::conditions::{Bound, Report};
///
/// let report = Report {
///     assumption: "A3",
///     samples: 1000,
///     skipped: 0,
///     bounds: vec![Bound { name: "min |g11|", value: 1.0 }],
///     proved: false,
/// };
/// assert_eq!(report.to_string(), "A3: 1000 samples, min |g11| = 1");
/// assert_eq!(report.bound("min |g11|"), Some(1.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The assumption or equation checked, e.g. `"A3"` or `"eq. (35)"`.
    pub assumption: &'static str,
    /// How many samples were evaluated.
    pub samples: usize,
    /// How many samples were skipped because the control law is undefined there.
    pub skipped: usize,
    /// The extremes observed, e.g. `min |g11|` (a lower bound M1 of A3 on the region).
    pub bounds: Vec<Bound>,
    /// Whether the condition is proved on the whole set, by interval enclosures over
    /// the boxes of a tiling of it; `samples` then counts the boxes.
    pub proved: bool,
}

/// A named extreme over the samples of a check.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    /// What was measured, e.g. `"min |g11|"`.
    pub name: &'static str,
    /// The extreme value.
    pub value: f64,
}

impl Report {
    pub(super) fn new(assumption: &'static str, samples: usize) -> Self {
        Report {
            assumption,
            samples,
            skipped: 0,
            bounds: Vec::new(),
            proved: false,
        }
    }

    pub(super) fn with(mut self, name: &'static str, value: f64) -> Self {
        self.bounds.push(Bound { name, value });
        self
    }

    /// The value of the bound called `name`, if reported.
    pub fn bound(&self, name: &str) -> Option<f64> {
        self.bounds.iter().find(|b| b.name == name).map(|b| b.value)
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.proved {
            write!(f, "{}: proved on {} boxes", self.assumption, self.samples)?;
        } else {
            write!(f, "{}: {} samples", self.assumption, self.samples)?;
        }
        if self.skipped > 0 {
            write!(f, " ({} skipped)", self.skipped)?;
        }
        for bound in &self.bounds {
            write!(f, ", {} = {}", bound.name, Num(bound.value))?;
        }
        Ok(())
    }
}

/// A failed check: which assumption, at which sample, by how much.
///
/// # Example
///
/// ```
/// use controller_core::conditions::Violation;
///
/// let violation = Violation { assumption: "A3", message: "|g11| = 0 at ξ = [1, 2, 3]".into() };
/// assert_eq!(violation.to_string(), "A3 violated: |g11| = 0 at ξ = [1, 2, 3]");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    /// The assumption or equation that fails, e.g. `"A3"` or `"eq. (35)"`.
    pub assumption: &'static str,
    /// What failed, where and by how much.
    pub message: String,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} violated: {}", self.assumption, self.message)
    }
}

impl std::error::Error for Violation {}

pub(super) fn violation(assumption: &'static str, message: String) -> Violation {
    Violation {
        assumption,
        message,
    }
}

/// A number to six significant digits, trailing zeros dropped.
pub(super) struct Num(pub(super) f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if !x.is_finite() || x == 0.0 {
            return write!(f, "{x}");
        }
        let exponent = math::floor(math::log10(math::abs(x))) as i32;
        if !(-4..6).contains(&exponent) {
            let text = format!("{x:.5e}");
            let (mantissa, power) = text.split_once('e').unwrap_or((&text, "0"));
            return write!(f, "{}e{power}", trim_zeros(mantissa));
        }
        let decimals = (5 - exponent).max(0) as usize;
        f.write_str(trim_zeros(&format!("{x:.decimals$}")))
    }
}

/// `1.50000` as `1.5`, `2.000` as `2`.
fn trim_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

/// A list of numbers, `[1, 2.5, 4.5]`, or one number bare.
pub(super) struct Values<'a>(pub(super) &'a [f64]);

impl fmt::Display for Values<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let [x] = self.0 {
            return write!(f, "{}", Num(*x));
        }
        f.write_str("[")?;
        for (i, &x) in self.0.iter().enumerate() {
            let separator = if i == 0 { "" } else { ", " };
            write!(f, "{separator}{}", Num(x))?;
        }
        f.write_str("]")
    }
}

/// Where a sample was taken, for messages.
#[derive(Clone, Copy)]
pub(super) enum At {
    Xi([f64; 3]),
    Angles { alpha: f64, beta: f64 },
    X1 { x1: f64, xi1: f64 },
}

impl fmt::Display for At {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            At::Xi(xi) => write!(f, "ξ = {}", Values(xi)),
            At::Angles { alpha, beta } => write!(f, "(α, β) = ({}, {})", Num(*alpha), Num(*beta)),
            At::X1 { x1, xi1 } => write!(f, "x1 = {} (ξ1 = {})", Num(*x1), Num(*xi1)),
        }
    }
}

/// `value ≤ bound`, false when either is NaN.
pub(super) fn within(value: f64, bound: f64) -> bool {
    value <= bound
}

pub(super) fn require_region(assumption: &'static str, region: &Region) -> Result<(), Violation> {
    if region.is_valid() {
        return Ok(());
    }
    let message = format!(
        "the region {:?} is not a box of finite ranges lo < hi",
        region.ranges
    );
    Err(violation(assumption, message))
}

pub(super) fn require_samples(
    assumption: &'static str,
    n: usize,
    min: usize,
) -> Result<(), Violation> {
    if n >= min {
        return Ok(());
    }
    Err(violation(
        assumption,
        format!("{n} samples requested, at least {min} needed"),
    ))
}

pub(super) fn require_omega(assumption: &'static str, omega: Omega) -> Result<(), Violation> {
    if omega.is_valid() {
        return Ok(());
    }
    Err(violation(
        assumption,
        format!("Ω = {omega} is not an interval inside (−π, π]"),
    ))
}

pub(super) fn require_finite(
    assumption: &'static str,
    name: &str,
    values: &[f64],
    at: At,
) -> Result<(), Violation> {
    if values.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    let message = format!("{name} = {} is not finite at {at}", Values(values));
    Err(violation(assumption, message))
}

/// `value` (a magnitude) is finite and above [`VANISHING`].
pub(super) fn require_nonvanishing(
    assumption: &'static str,
    name: &str,
    value: f64,
    at: At,
) -> Result<(), Violation> {
    require_finite(assumption, name, &[value], at)?;
    if value > VANISHING {
        return Ok(());
    }
    let message = if value == 0.0 {
        format!("{name} = 0 at {at}")
    } else {
        format!(
            "{name} = {} at {at}, at most {}",
            Num(value),
            Num(VANISHING)
        )
    };
    Err(violation(assumption, message))
}

/// A computed value held against an independent reference:
/// `|value − reference| / max(1, |reference|)` must not exceed `tolerance`.
pub(super) struct Compare {
    pub(super) assumption: &'static str,
    /// What is checked, e.g. "`gamma_dbeta`".
    pub(super) name: &'static str,
    /// Where the reference comes from, e.g. "a finite difference of `gamma`".
    pub(super) source: &'static str,
    pub(super) tolerance: f64,
}

impl Compare {
    /// The relative error, if within the tolerance.
    pub(super) fn check(&self, value: f64, reference: f64, at: At) -> Result<f64, Violation> {
        self.check_scaled(value, reference, 0.0, at)
    }

    /// The error relative to the largest of 1, |reference| and `scale`, if within the
    /// tolerance.
    pub(super) fn check_scaled(
        &self,
        value: f64,
        reference: f64,
        scale: f64,
        at: At,
    ) -> Result<f64, Violation> {
        let error = math::abs(value - reference) / math::abs(reference).max(scale).max(1.0);
        if within(error, self.tolerance) {
            return Ok(error);
        }
        let message = format!(
            "{} = {} but {} gives {} at {at} (relative error {}, tolerance {})",
            self.name,
            Num(value),
            self.source,
            Num(reference),
            Num(error),
            Num(self.tolerance)
        );
        Err(violation(self.assumption, message))
    }
}
