//! Uniform bounds: a quantity an assumption requires to stay away from zero (|g11| > M1,
//! |∂γ/∂α| > M2, h1 ≠ 0, …) is held to that on its whole set, not at samples. A signed
//! quantity that takes both signs on a connected set vanishes in between; otherwise the
//! smallest magnitude, refined from the lowest samples, must exceed a bound relative to
//! the largest.

use super::refine::{lowest, minimize, zero_between, Bounds, Extremum, STARTS};
use super::report::{violation, Num, Violation};

/// The refined minimum of |f| must exceed this times its maximum over the samples...
pub(super) const RELATIVE_BOUND: f64 = 1e-6;
/// ...and this, absolutely.
pub(super) const ABSOLUTE_BOUND: f64 = 1e-12;

/// A quantity that must not vanish on a set, and how to name it.
pub(super) struct Nonvanishing<'a, const N: usize> {
    /// The assumption it belongs to, e.g. `"A3"`.
    pub(super) assumption: &'static str,
    /// Its name in messages, e.g. `"g11"`.
    pub(super) name: &'a str,
    /// Whether it has a sign (a sign change proves a zero), or is a magnitude.
    pub(super) signed: bool,
    /// The set it must not vanish on, in words, e.g. `"region 1"`.
    pub(super) set: &'a str,
    /// The closed box the refinement stays in.
    pub(super) bounds: Bounds<N>,
    /// Writes a point for messages, e.g. `ξ = [1, 2, 3]`.
    pub(super) describe: &'a dyn Fn(&[f64; N]) -> String,
}

impl<const N: usize> Nonvanishing<'_, N> {
    /// Checks `f` at `samples` and refines its smallest magnitude over the bounds: the
    /// M of the assumption, where it is attained.
    pub(super) fn check(
        &self,
        f: impl Fn(&[f64; N]) -> f64,
        samples: &[[f64; N]],
    ) -> Result<Extremum<N>, Violation> {
        let values: Vec<f64> = samples.iter().map(&f).collect();
        if let Some(index) = values.iter().position(|v| !v.is_finite()) {
            let at = (self.describe)(&samples[index]);
            let message = format!("{} = {} is not finite at {at}", self.name, values[index]);
            return Err(violation(self.assumption, message));
        }
        if self.signed {
            self.require_one_sign(&f, samples, &values)?;
        }
        let max = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let magnitude = |p: &[f64; N]| f(p).abs();
        let starts = lowest(samples.iter().copied(), magnitude, STARTS);
        let min = minimize(magnitude, &starts, &self.bounds).expect("at least one sample");
        let bound = (RELATIVE_BOUND * max).max(ABSOLUTE_BOUND);
        if min.value > bound {
            return Ok(min);
        }
        let magnitude = if self.signed {
            format!("|{}|", self.name)
        } else {
            self.name.to_owned()
        };
        let message = format!(
            "min {magnitude} = {} at {} on {}, not above the bound {} = {} · max {magnitude} \
             (it must stay away from zero)",
            Num(min.value),
            (self.describe)(&min.at),
            self.set,
            Num(bound),
            Num(RELATIVE_BOUND),
        );
        Err(violation(self.assumption, message))
    }

    /// Samples of both signs: the zero between the first pair, located by bisection.
    fn require_one_sign(
        &self,
        f: &impl Fn(&[f64; N]) -> f64,
        samples: &[[f64; N]],
        values: &[f64],
    ) -> Result<(), Violation> {
        let positive = values.iter().position(|&v| v > 0.0);
        let negative = values.iter().position(|&v| v < 0.0);
        let (Some(p), Some(q)) = (positive, negative) else {
            return Ok(());
        };
        let zero = zero_between(f, samples[p], samples[q]);
        let message = format!(
            "{name} changes sign on {set}: {name} = {} at {} and {} at {}, so it vanishes in \
             between, at {} ({name} = {}); it must stay away from zero",
            Num(values[p]),
            (self.describe)(&samples[p]),
            Num(values[q]),
            (self.describe)(&samples[q]),
            (self.describe)(&zero.at),
            Num(zero.value),
            name = self.name,
            set = self.set,
        );
        Err(violation(self.assumption, message))
    }
}
