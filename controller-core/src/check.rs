//! Numerical checks of the paper's assumptions A3–A8 and of the closed-loop identities
//! (28), (30), (35), generic over any [`PolarSystem`].
//!
//! `polar_controller!` emits into the user's crate one `#[cfg(test)]` test per check; each
//! calls a function here and asserts `Ok`. Sampling is deterministic: states ξ come from a
//! Halton sequence over a [`Region`], angles from midpoint grids clear of the boundaries
//! ∂Ω, ∂Ω′ (where γ may have poles, A11). A failed check returns a [`Violation`] naming the
//! sample and the amount: the message a user sees when a generated test fails.
//!
//! | check | samples | requires |
//! |---|---|---|
//! | [`a3_input_fields_nonvanishing`] | `n` states | g finite, g1 = [g11, 0, 0], \|g11\|, ‖g*2‖ > 1e-12 |
//! | [`a4_g2_depends_on_x1`] | `n` states | ‖∂g*2/∂x1‖ > 1e-12 (finite difference) |
//! | [`a5_beta_unique_at_target`] | `n` values of x1 | arg g*2 ⊖ β0 ≠ 0 for \|x1\| > 1e-6, no sign change on either side of 0 |
//! | [`a6_gamma_vanishes_only_on_the_diagonal`] | `n` × `n` (α, β) | sign changes of γ(·, β) only around β, β ⊕ π; γ there ≤ 1e-9 · scale |
//! | [`a7_gamma_partials_nonvanishing`] | `n` × `n` (α, β) | \|∂γ/∂α\|, \|∂γ/∂β\| > 1e-12, finite, no sign change |
//! | [`a8_sin_over_gamma_has_a_nonzero_limit`] | `n` × `n` (α, β) + diagonal | finite; = sin(β − α)/γ to 1e-9; limit cos(β − α)/γβ to 1e-6, nonzero, continuous |
//! | [`gamma_partials_match_finite_differences`] | `n` × `n` (α, β) | ∂γ/∂α, ∂γ/∂β = 4th-order differences of γ to 1e-6 |
//! | [`h1_h2_match_finite_differences`] | `n` states | h1, h2 = eqs. (14), (15) from differences of g2 to 1e-6 |
//! | [`polar_coordinates_match_definitions`] | `n` states | ρα, α, ρβ, β = eqs. (6)–(11) to 1e-12 |
//! | [`lyapunov_identity`] | `n` states | V̇2 = −c k1 γ² (35) to 1e-6 along the closed loop |
//! | [`polar_dynamics`] | `n` states | ρ̇α (28) and α̇ (30) along the closed loop to 1e-6 |
//!
//! Tolerances are relative with a floor of 1 unless stated. `n` × `n` grids sample β at `n`
//! points of Ω and α at `n` points of the circle, of which those in Ω ∪ Ω′ are used.
//!
//! # Example
//!
//! ```
//! use controller_core::check::Region;
//!
//! let region = Region::new([(1.0, 5.0), (2.5, 6.0), (4.5, 8.0)]);
//! let samples: Vec<[f64; 3]> = region.samples(100).collect();
//! assert_eq!(samples.len(), 100);
//! assert!(samples.iter().all(|xi| region.contains(xi)));
//! ```

use core::f64::consts::PI;
use core::fmt;

use crate::angle::{arg, ominus, oplus, wrap, Branch, Omega};
use crate::control::{Control, Polar};
use crate::error::ControlError;
use crate::gains::Gains;
use crate::math;
use crate::system::PolarSystem;

/// A quantity an assumption requires to be nonzero counts as vanishing at or below this.
const VANISHING: f64 = 1e-12;
/// The fraction of |Ω| that angle samples keep clear of ∂Ω and ∂Ω′.
const MARGIN: f64 = 0.02;
/// Step of the fourth-order central differences in ξ, per unit of the coordinate.
const FD_STEP: f64 = 1e-3;
/// Step of the differences in α, β, as a fraction of the margin kept from the poles of γ:
/// the truncation error relative to ∂γ is then about 4 (step/distance)⁴ ≤ 1e-10.
const ANGLE_STEP: f64 = 2e-3;
/// Analytic derivatives must match finite differences to this (relative, floor 1).
const DERIVATIVE_TOL: f64 = 1e-6;
/// `polar` must match eqs. (6)–(11) to this (relative, floor 1).
const POLAR_TOL: f64 = 1e-12;
/// `beta0` must match arg g*2(ξd) to this.
const BETA0_TOL: f64 = 1e-9;
/// A5 ignores |x1| up to this fraction of the x1-range (floor 1) around x1 = 0.
const A5_X1_TOL: f64 = 1e-6;
/// γ on the diagonal must be at most this times the scale of γ (A6).
const DIAGONAL_TOL: f64 = 1e-9;
/// `sin_over_gamma` is compared with the plain quotient where |sin(β − α)| exceeds this.
const QUOTIENT_MIN_SIN: f64 = 1e-2;
/// `sin_over_gamma` must match the plain quotient to this (relative).
const QUOTIENT_TOL: f64 = 1e-9;
/// Distance from the diagonal at which A8 probes continuity.
const CONTINUITY_OFFSET: f64 = 1e-7;
/// The diagonal value of `sin_over_gamma` must match its limit and its neighbours to this.
const LIMIT_TOL: f64 = 1e-6;
/// The closed-loop identities (28), (30), (35) must hold to this, relative to the largest
/// of 1, the expected rate and the sum of the magnitudes of its terms ∂f/∂ξi · ξ̇i.
const FLOW_TOL: f64 = 1e-6;
/// How often a step in ξ is halved before a sample counts as unusable.
const HALVINGS: usize = 16;
/// Two successive difference estimates agree when within this (relative, floor 1).
const SETTLE: f64 = 1e-8;

/// The box of states ξ the checks sample: one half-open range `[lo, hi)` per component.
///
/// Written `check: { region: [1..5, 2.5..6, 4.5..8] }` in a declaration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// `(lo, hi)` for ξ1, ξ2, ξ3.
    pub ranges: [(f64, f64); 3],
}

impl Region {
    /// The box with the given ranges.
    pub const fn new(ranges: [(f64, f64); 3]) -> Self {
        Region { ranges }
    }

    /// Whether every range is finite with `lo < hi`.
    pub fn is_valid(&self) -> bool {
        self.ranges
            .iter()
            .all(|&(lo, hi)| lo.is_finite() && hi.is_finite() && lo < hi)
    }

    /// `ξ` lies in the box.
    pub fn contains(&self, xi: &[f64; 3]) -> bool {
        self.ranges
            .iter()
            .zip(xi)
            .all(|(&(lo, hi), &x)| lo <= x && x < hi)
    }

    /// `n` deterministic quasi-random states in the box.
    pub fn samples(&self, n: usize) -> Samples {
        Samples {
            region: *self,
            next: 0,
            n,
        }
    }
}

/// `n` states in a [`Region`]: the Halton sequence in bases 2, 3, 5, from index 1.
#[derive(Clone, Debug)]
pub struct Samples {
    region: Region,
    next: usize,
    n: usize,
}

impl Iterator for Samples {
    type Item = [f64; 3];

    fn next(&mut self) -> Option<[f64; 3]> {
        if self.next == self.n {
            return None;
        }
        self.next += 1;
        let ranges = &self.region.ranges;
        Some(core::array::from_fn(|i| {
            let (lo, hi) = ranges[i];
            lo + (hi - lo) * radical_inverse(self.next, HALTON_BASES[i])
        }))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.n - self.next;
        (left, Some(left))
    }
}

impl ExactSizeIterator for Samples {}

/// One coprime base per component keeps the three coordinates uncorrelated.
const HALTON_BASES: [usize; 3] = [2, 3, 5];

/// The radical inverse of `index` in `base`: its digits mirrored about the point, in [0, 1).
fn radical_inverse(mut index: usize, base: usize) -> f64 {
    let inverse = 1.0 / base as f64;
    let (mut value, mut weight) = (0.0, inverse);
    while index > 0 {
        value += weight * (index % base) as f64;
        index /= base;
        weight *= inverse;
    }
    value
}

/// What a passing check evaluated and the bounds it observed.
///
/// # Example
///
/// ```
/// use controller_core::check::{Bound, Report};
///
/// let report = Report {
///     assumption: "A3",
///     samples: 1000,
///     skipped: 0,
///     bounds: vec![Bound { name: "min |g11|", value: 1.0 }],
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
    fn new(assumption: &'static str, samples: usize) -> Self {
        Report {
            assumption,
            samples,
            skipped: 0,
            bounds: Vec::new(),
        }
    }

    fn with(mut self, name: &'static str, value: f64) -> Self {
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
        write!(f, "{}: {} samples", self.assumption, self.samples)?;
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
/// use controller_core::check::Violation;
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

fn violation(assumption: &'static str, message: String) -> Violation {
    Violation {
        assumption,
        message,
    }
}

/// A number to six significant digits, trailing zeros dropped.
struct Num(f64);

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
struct Values<'a>(&'a [f64]);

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
enum At {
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
fn within(value: f64, bound: f64) -> bool {
    value <= bound
}

fn require_region(assumption: &'static str, region: &Region) -> Result<(), Violation> {
    if region.is_valid() {
        return Ok(());
    }
    let message = format!(
        "the region {:?} is not a box of finite ranges lo < hi",
        region.ranges
    );
    Err(violation(assumption, message))
}

fn require_samples(assumption: &'static str, n: usize, min: usize) -> Result<(), Violation> {
    if n >= min {
        return Ok(());
    }
    Err(violation(
        assumption,
        format!("{n} samples requested, at least {min} needed"),
    ))
}

fn require_omega(assumption: &'static str, omega: Omega) -> Result<(), Violation> {
    if omega.is_valid() {
        return Ok(());
    }
    Err(violation(
        assumption,
        format!("Ω = {omega} is not an interval inside (−π, π]"),
    ))
}

fn require_finite(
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
fn require_nonvanishing(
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
struct Compare {
    assumption: &'static str,
    /// What is checked, e.g. "`gamma_dbeta`".
    name: &'static str,
    /// Where the reference comes from, e.g. "a finite difference of `gamma`".
    source: &'static str,
    tolerance: f64,
}

impl Compare {
    /// The relative error, if within the tolerance.
    fn check(&self, value: f64, reference: f64, at: At) -> Result<f64, Violation> {
        self.check_scaled(value, reference, 0.0, at)
    }

    /// The error relative to the largest of 1, |reference| and `scale`, if within the
    /// tolerance.
    fn check_scaled(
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

/// f′(x) by the fourth-order central difference (f(x−2h) − 8f(x−h) + 8f(x+h) − f(x+2h)) / 12h.
fn central_difference<const N: usize>(f: impl Fn(f64) -> [f64; N], x: f64, h: f64) -> [f64; N] {
    let (m2, m1, p1, p2) = (f(x - 2.0 * h), f(x - h), f(x + h), f(x + 2.0 * h));
    core::array::from_fn(|i| (m2[i] - p2[i] + 8.0 * (p1[i] - m1[i])) / (12.0 * h))
}

/// The difference step for a coordinate of size `x`.
fn step(x: f64) -> f64 {
    FD_STEP * math::abs(x).max(1.0)
}

/// ∂g2/∂ξ_i at ξ by a central difference of `sys.g2` (independent of any symbolic derivative).
fn g2_partial<S: PolarSystem>(sys: &S, xi: &[f64; 3], i: usize) -> [f64; 3] {
    let along = |t: f64| {
        let mut point = *xi;
        point[i] = t;
        sys.g2(&point)
    };
    central_difference(along, xi[i], step(xi[i]))
}

fn hypot(a: f64, b: f64) -> f64 {
    math::sqrt(a * a + b * b)
}

/// cos^m φ.
fn cos_pow(phi: f64, m: u32) -> f64 {
    let c = math::cos(phi);
    (0..m).fold(1.0, |power, _| power * c)
}

/// Midpoints of `n` equal cells of `[lo, hi]`: `lo + (hi − lo)(k + ½)/n`.
fn midpoints(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let width = (hi - lo) / n as f64;
    (0..n).map(|k| lo + width * (k as f64 + 0.5)).collect()
}

/// A3: |g11(ξ)| > 0 and ‖g*2(ξ)‖ > 0 (g*2 = [g22, g23]), with g1 = [g11, 0, 0] and g1, g2
/// finite, at `n` states of `region`. Reports the minima, the M1 of A3 on the region.
pub fn a3_input_fields_nonvanishing<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const A3: &str = "A3";
    require_region(A3, region)?;
    require_samples(A3, n, 1)?;
    let (mut min_g11, mut min_g2) = (f64::INFINITY, f64::INFINITY);
    for xi in region.samples(n) {
        let (g1, g2) = (sys.g1(&xi), sys.g2(&xi));
        require_finite(A3, "g1", &g1, At::Xi(xi))?;
        require_finite(A3, "g2", &g2, At::Xi(xi))?;
        if g1[1] != 0.0 || g1[2] != 0.0 {
            let message = format!(
                "g1 = {} at ξ = {}: not [g11, 0, 0] (eq. 2)",
                Values(&g1),
                Values(&xi)
            );
            return Err(violation(A3, message));
        }
        let (g11, g2_star) = (math::abs(g1[0]), hypot(g2[1], g2[2]));
        require_nonvanishing(A3, "|g11|", g11, At::Xi(xi))?;
        require_nonvanishing(A3, "‖g*2‖", g2_star, At::Xi(xi))?;
        min_g11 = min_g11.min(g11);
        min_g2 = min_g2.min(g2_star);
    }
    Ok(Report::new(A3, n)
        .with("min |g11|", min_g11)
        .with("min ‖g*2‖", min_g2))
}

/// A4: ‖∂g*2/∂x1‖ > 0 at `n` states of `region`, the derivative a central difference of
/// `sys.g2` along ξ1. Reports the minimum.
pub fn a4_g2_depends_on_x1<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const A4: &str = "A4";
    require_region(A4, region)?;
    require_samples(A4, n, 1)?;
    let mut min_norm = f64::INFINITY;
    for xi in region.samples(n) {
        let d = g2_partial(sys, &xi, 0);
        let norm = hypot(d[1], d[2]);
        require_nonvanishing(A4, "‖∂g*2/∂x1‖", norm, At::Xi(xi))?;
        min_norm = min_norm.min(norm);
    }
    Ok(Report::new(A4, n).with("min ‖∂g*2/∂x1‖", min_norm))
}

/// β = arg g*2(ξ), from `sys.g2` directly.
fn beta_at<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> f64 {
    let g2 = sys.g2(xi);
    arg(g2[1], g2[2])
}

/// A5: x1 ↦ arg g*2(ξd + [x1, 0, 0]) ⊖ β0 vanishes only at x1 = 0 on the x1-range of
/// `region`, sampled at `n` points: nonzero for |x1| > 1e-6 (relative to the range, floor 1)
/// and of one sign on each side of 0. Also `sys.beta0()` must equal arg g*2(ξd). Reports
/// min |arg g*2 ⊖ β0| / |x1|, how fast β leaves β0.
pub fn a5_beta_unique_at_target<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const A5: &str = "A5";
    require_region(A5, region)?;
    require_samples(A5, n, 2)?;
    let (target, beta0) = (sys.target(), sys.beta0());
    let offset = |x1: f64| ominus(beta_at(sys, &[target[0] + x1, target[1], target[2]]), beta0);
    let at_target = beta_at(sys, &target);
    if !within(math::abs(ominus(at_target, beta0)), BETA0_TOL) {
        let message = format!(
            "`beta0` = {} but arg g*2(ξd) = {}",
            Num(beta0),
            Num(at_target)
        );
        return Err(violation(A5, message));
    }
    let (lo, hi) = region.ranges[0];
    let (lo, hi) = (lo - target[0], hi - target[0]);
    let tolerance = A5_X1_TOL * (hi - lo).max(1.0);
    let x1s = midpoints(lo, hi, n);
    let below: Vec<f64> = x1s.iter().copied().filter(|&x1| x1 < -tolerance).collect();
    let above: Vec<f64> = x1s.iter().copied().filter(|&x1| x1 > tolerance).collect();
    let slope = a5_side(&below, offset, target[0])?.min(a5_side(&above, offset, target[0])?);
    Ok(Report::new(A5, n).with("min |arg g*2 ⊖ β0| / |x1|", slope))
}

/// Along one side of x1 = 0: `offset` is nonzero and never crosses zero. Returns
/// min |offset(x1) / x1|.
fn a5_side(x1s: &[f64], offset: impl Fn(f64) -> f64, xi1d: f64) -> Result<f64, Violation> {
    const A5: &str = "A5";
    let mut min_slope = f64::INFINITY;
    let mut previous: Option<(f64, f64)> = None;
    for &x1 in x1s {
        let (value, at) = (offset(x1), At::X1 { x1, xi1: x1 + xi1d });
        require_nonvanishing(A5, "|arg g*2 ⊖ β0|", math::abs(value), at)?;
        if let Some((x0, v0)) = previous.filter(|&(_, v0)| crosses_zero(v0, value)) {
            let message = format!(
                "arg g*2 ⊖ β0 changes sign between x1 = {} and x1 = {} ({} to {}): \
                 a second solution besides x1 = 0",
                Num(x0),
                Num(x1),
                Num(v0),
                Num(value)
            );
            return Err(violation(A5, message));
        }
        previous = Some((x1, value));
        min_slope = min_slope.min(math::abs(value / x1));
    }
    Ok(min_slope)
}

/// Nonzero `a`, `b` of opposite signs, not a wrap of ⊖ at ±π (a jump of at least π).
fn crosses_zero(a: f64, b: f64) -> bool {
    (a < 0.0) != (b < 0.0) && math::abs(a - b) < PI
}

/// `a`, `b` differ in sign, or one is zero.
fn changes_sign(a: f64, b: f64) -> bool {
    a == 0.0 || b == 0.0 || (a < 0.0) != (b < 0.0)
}

/// A connected run of sampled α in Ω or in Ω′, in circular order, clear of the boundaries.
struct Piece {
    branch: Branch,
    alphas: Vec<f64>,
}

/// The angle samples of A6–A8: β across Ω, α across each piece of Ω ∪ Ω′, all at least
/// [`MARGIN`] · |Ω| from ∂Ω and ∂Ω′.
struct AngleGrid {
    betas: Vec<f64>,
    pieces: Vec<Piece>,
    /// The step of finite differences in α and β.
    step: f64,
}

impl AngleGrid {
    fn new(omega: Omega, n: usize) -> Self {
        let margin = MARGIN * (omega.hi - omega.lo);
        AngleGrid {
            betas: midpoints(omega.lo + margin, omega.hi - margin, n),
            pieces: pieces(omega, n, margin),
            step: ANGLE_STEP * margin,
        }
    }

    fn alphas(&self) -> impl Iterator<Item = f64> + '_ {
        self.pieces.iter().flat_map(|p| p.alphas.iter().copied())
    }

    fn len(&self) -> usize {
        self.betas.len() * self.alphas().count()
    }
}

/// The runs of `n` midpoints of the circle that lie in one of Ω, Ω′ clear of the boundaries;
/// a run through ±π is one piece.
fn pieces(omega: Omega, n: usize, margin: f64) -> Vec<Piece> {
    let ends = [omega.lo, omega.hi, oplus(omega.lo, PI), oplus(omega.hi, PI)];
    let clear = |alpha: f64| {
        ends.iter()
            .all(|&end| math::abs(ominus(alpha, end)) >= margin)
    };
    let labels: Vec<(f64, Option<Branch>)> = midpoints(-PI, PI, n)
        .into_iter()
        .map(|alpha| (alpha, omega.branch(alpha).filter(|_| clear(alpha))))
        .collect();
    let mut pieces: Vec<Piece> = Vec::new();
    let mut previous = None;
    for &(alpha, label) in &labels {
        match (label, pieces.last_mut()) {
            (Some(_), Some(last)) if previous == label => last.alphas.push(alpha),
            (Some(branch), _) => pieces.push(Piece {
                branch,
                alphas: vec![alpha],
            }),
            (None, _) => {}
        }
        previous = label;
    }
    let wraps = labels[0].1.is_some() && labels[0].1 == labels[n - 1].1;
    if wraps && pieces.len() > 1 {
        let first = pieces.remove(0);
        if let Some(last) = pieces.last_mut() {
            last.alphas.extend(first.alphas);
        }
    }
    pieces
}

/// The zero of γ(·, β) a piece may hold: β in Ω, β ⊕ π in Ω′ (A6).
fn diagonal_in(branch: Branch, beta: f64) -> f64 {
    match branch {
        Branch::Omega => beta,
        Branch::Opposite => oplus(beta, PI),
    }
}

/// The points of the diagonal for β: α = β, and α = β ⊕ π when it lies in Ω′.
fn diagonal_points(omega: Omega, beta: f64) -> impl Iterator<Item = f64> {
    let opposite = oplus(beta, PI);
    let opposite = Some(opposite).filter(|&a| omega.branch(a) == Some(Branch::Opposite));
    core::iter::once(beta).chain(opposite)
}

/// Whether the angle `p` lies on the short arc from `a` to the next sample `b`.
fn arc_contains(a: f64, b: f64, p: f64) -> bool {
    let (width, offset) = (ominus(b, a), ominus(p, a));
    -1e-12 <= offset && offset <= width + 1e-12
}

/// A6: γ(α, β) = 0 ⇒ α = β (α ∈ Ω) or α = β ⊕ π (α ∈ Ω′), on an `n` × `n` grid.
///
/// For each β, γ(·, β) is scanned along each piece of Ω ∪ Ω′; every sign change must
/// bracket β (in Ω) or β ⊕ π (in Ω′). A zero of even order would slip through, but A7
/// rules those out. γ must vanish on the diagonal: |γ(β, β)|, |γ(β ⊕ π, β)| at most 1e-9
/// times max(1, max |γ(·, β)|).
pub fn a6_gamma_vanishes_only_on_the_diagonal<S: PolarSystem>(
    sys: &S,
    n: usize,
) -> Result<Report, Violation> {
    const A6: &str = "A6";
    let omega = sys.omega();
    require_omega(A6, omega)?;
    require_samples(A6, n, 4)?;
    let grid = AngleGrid::new(omega, n);
    let mut worst = 0.0f64;
    for &beta in &grid.betas {
        let scale = a6_scan(sys, &grid, beta)?;
        for alpha in diagonal_points(omega, beta) {
            worst = worst.max(a6_vanishes_at(sys, alpha, beta, scale)?);
        }
    }
    Ok(Report::new(A6, grid.len()).with("max |γ| on the diagonal", worst))
}

/// Scans γ(·, β) along each piece, requiring sign changes only around the diagonal.
/// Returns the scale max(1, max |γ(·, β)|).
fn a6_scan<S: PolarSystem>(sys: &S, grid: &AngleGrid, beta: f64) -> Result<f64, Violation> {
    const A6: &str = "A6";
    let mut scale = 1.0f64;
    for piece in &grid.pieces {
        let zero = diagonal_in(piece.branch, beta);
        let values: Vec<f64> = piece.alphas.iter().map(|&a| sys.gamma(a, beta)).collect();
        for (&alpha, &value) in piece.alphas.iter().zip(&values) {
            require_finite(A6, "γ", &[value], At::Angles { alpha, beta })?;
            scale = scale.max(math::abs(value));
        }
        let pairs = piece.alphas.windows(2).zip(values.windows(2));
        if let Some((a, v)) = pairs
            .into_iter()
            .find(|(a, v)| changes_sign(v[0], v[1]) && !arc_contains(a[0], a[1], zero))
        {
            let message = format!(
                "γ(α, β) changes sign between α = {} and α = {} at β = {} ({} to {}), but the \
                 only zero allowed there is α = {}: a second zero (or a pole)",
                Num(a[0]),
                Num(a[1]),
                Num(beta),
                Num(v[0]),
                Num(v[1]),
                Num(zero)
            );
            return Err(violation(A6, message));
        }
    }
    Ok(scale)
}

/// |γ(α, β)| at a diagonal point is at most [`DIAGONAL_TOL`] · `scale`; returns it.
fn a6_vanishes_at<S: PolarSystem>(
    sys: &S,
    alpha: f64,
    beta: f64,
    scale: f64,
) -> Result<f64, Violation> {
    let value = math::abs(sys.gamma(alpha, beta));
    if value <= DIAGONAL_TOL * scale {
        return Ok(value);
    }
    let message = format!(
        "|γ| = {} on the diagonal at {}, more than {} times the scale {} of γ",
        Num(value),
        At::Angles { alpha, beta },
        Num(DIAGONAL_TOL),
        Num(scale)
    );
    Err(violation("A6", message))
}

/// A7: |∂γ/∂α| > 0 and |∂γ/∂β| > 0, finite, on an `n` × `n` grid (`sys.gamma_dalpha`,
/// `sys.gamma_dbeta`). Between samples a zero shows as a sign change: ∂γ/∂α must keep its
/// sign along each piece, ∂γ/∂β along Ω. Reports the minima, M2 and M3.
pub fn a7_gamma_partials_nonvanishing<S: PolarSystem>(
    sys: &S,
    n: usize,
) -> Result<Report, Violation> {
    const A7: &str = "A7";
    let omega = sys.omega();
    require_omega(A7, omega)?;
    require_samples(A7, n, 4)?;
    let grid = AngleGrid::new(omega, n);
    let (mut min_dalpha, mut min_dbeta) = (f64::INFINITY, f64::INFINITY);
    for &beta in &grid.betas {
        for alpha in grid.alphas() {
            let at = At::Angles { alpha, beta };
            let (dalpha, dbeta) = (sys.gamma_dalpha(alpha, beta), sys.gamma_dbeta(alpha, beta));
            require_nonvanishing(A7, "|∂γ/∂α|", math::abs(dalpha), at)?;
            require_nonvanishing(A7, "|∂γ/∂β|", math::abs(dbeta), at)?;
            min_dalpha = min_dalpha.min(math::abs(dalpha));
            min_dbeta = min_dbeta.min(math::abs(dbeta));
        }
        for piece in &grid.pieces {
            a7_keeps_sign("∂γ/∂α", "α", &piece.alphas, |a| {
                sys.gamma_dalpha(a, beta)
            })?;
        }
    }
    for alpha in grid.alphas() {
        a7_keeps_sign("∂γ/∂β", "β", &grid.betas, |b| {
            sys.gamma_dbeta(alpha, b)
        })?;
    }
    Ok(Report::new(A7, grid.len())
        .with("min |∂γ/∂α|", min_dalpha)
        .with("min |∂γ/∂β|", min_dbeta))
}

/// `f` keeps its sign across consecutive `points`.
fn a7_keeps_sign(
    name: &str,
    variable: &str,
    points: &[f64],
    f: impl Fn(f64) -> f64,
) -> Result<(), Violation> {
    for pair in points.windows(2) {
        let (a, b) = (f(pair[0]), f(pair[1]));
        if changes_sign(a, b) {
            let message = format!(
                "{name} changes sign between {variable} = {} and {variable} = {} ({} to {}): \
                 it vanishes in between",
                Num(pair[0]),
                Num(pair[1]),
                Num(a),
                Num(b)
            );
            return Err(violation("A7", message));
        }
    }
    Ok(())
}

/// A8: `sys.sin_over_gamma` is finite with a nonzero limit on the diagonal.
///
/// On an `n` × `n` grid it must be finite and equal sin(β − α)/γ(α, β) to 1e-9 (relative)
/// where |sin(β − α)| > 1e-2. On the diagonal (α = β, and α = β ⊕ π in Ω′) it must be
/// finite, nonzero, equal to its limit cos(β − α)/(∂γ/∂β) to 1e-6, and continuous: the
/// mean of its values at α ⊕ ±1e-7 must match it to 1e-6 (relative). Reports the minimum
/// on the diagonal (M4) and the maximum on the grid.
pub fn a8_sin_over_gamma_has_a_nonzero_limit<S: PolarSystem>(
    sys: &S,
    n: usize,
) -> Result<Report, Violation> {
    const A8: &str = "A8";
    let omega = sys.omega();
    require_omega(A8, omega)?;
    require_samples(A8, n, 4)?;
    let grid = AngleGrid::new(omega, n);
    let (mut max_grid, mut min_diagonal, mut diagonal) = (0.0f64, f64::INFINITY, 0);
    for &beta in &grid.betas {
        for alpha in grid.alphas() {
            max_grid = max_grid.max(a8_matches_quotient(sys, alpha, beta)?);
        }
        for alpha in diagonal_points(omega, beta) {
            min_diagonal = min_diagonal.min(a8_limit(sys, alpha, beta)?);
            diagonal += 1;
        }
    }
    Ok(Report::new(A8, grid.len() + diagonal)
        .with("min |sin(β − α)/γ| on the diagonal", min_diagonal)
        .with("max |sin(β − α)/γ|", max_grid))
}

/// Off the diagonal, `sin_over_gamma` is finite and equals the plain quotient. Returns
/// its magnitude.
fn a8_matches_quotient<S: PolarSystem>(sys: &S, alpha: f64, beta: f64) -> Result<f64, Violation> {
    let (value, at) = (sys.sin_over_gamma(alpha, beta), At::Angles { alpha, beta });
    require_finite("A8", "sin(β − α)/γ", &[value], at)?;
    let s = math::sin(beta - alpha);
    if math::abs(s) > QUOTIENT_MIN_SIN {
        let quotient = s / sys.gamma(alpha, beta);
        let error = math::abs(value - quotient) / math::abs(quotient);
        if !within(error, QUOTIENT_TOL) {
            let message = format!(
                "`sin_over_gamma` = {} but sin(β − α)/γ = {} at {at} (relative error {})",
                Num(value),
                Num(quotient),
                Num(error)
            );
            return Err(violation("A8", message));
        }
    }
    Ok(math::abs(value))
}

/// On the diagonal, `sin_over_gamma` is finite, nonzero, its limit, and continuous.
/// Returns its magnitude.
fn a8_limit<S: PolarSystem>(sys: &S, alpha: f64, beta: f64) -> Result<f64, Violation> {
    const A8: &str = "A8";
    let (value, at) = (sys.sin_over_gamma(alpha, beta), At::Angles { alpha, beta });
    require_nonvanishing(A8, "|sin(β − α)/γ| on the diagonal", math::abs(value), at)?;
    let limit = math::cos(beta - alpha) / sys.gamma_dbeta(alpha, beta);
    if !within(math::abs(value - limit), LIMIT_TOL * math::abs(limit)) {
        let message = format!(
            "`sin_over_gamma` = {} on the diagonal at {at}, but its limit \
             cos(β − α)/(∂γ/∂β) is {}",
            Num(value),
            Num(limit)
        );
        return Err(violation(A8, message));
    }
    let below = sys.sin_over_gamma(oplus(alpha, -CONTINUITY_OFFSET), beta);
    let above = sys.sin_over_gamma(oplus(alpha, CONTINUITY_OFFSET), beta);
    let scale = math::abs(value).max(math::abs(below)).max(math::abs(above));
    if !within(math::abs(value - 0.5 * (below + above)), LIMIT_TOL * scale) {
        let message = format!(
            "`sin_over_gamma` is discontinuous at the diagonal {at}: {} at α ⊖ 1e-7, {} at α, \
             {} at α ⊕ 1e-7",
            Num(below),
            Num(value),
            Num(above)
        );
        return Err(violation(A8, message));
    }
    Ok(math::abs(value))
}

/// `sys.gamma_dalpha`, `sys.gamma_dbeta` equal fourth-order central differences of
/// `sys.gamma` (step 4e-5 · |Ω|) to 1e-6, relative with a floor of 1, on an `n` × `n` grid.
/// Reports the largest relative errors.
pub fn gamma_partials_match_finite_differences<S: PolarSystem>(
    sys: &S,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "∂γ/∂α, ∂γ/∂β";
    const SOURCE: &str = "a finite difference of `gamma`";
    const DALPHA: Compare = Compare {
        assumption: "∂γ/∂α",
        name: "`gamma_dalpha`",
        source: SOURCE,
        tolerance: DERIVATIVE_TOL,
    };
    const DBETA: Compare = Compare {
        assumption: "∂γ/∂β",
        name: "`gamma_dbeta`",
        source: SOURCE,
        tolerance: DERIVATIVE_TOL,
    };
    let omega = sys.omega();
    require_omega(NAME, omega)?;
    require_samples(NAME, n, 4)?;
    let grid = AngleGrid::new(omega, n);
    let (mut worst_dalpha, mut worst_dbeta) = (0.0f64, 0.0f64);
    for &beta in &grid.betas {
        for alpha in grid.alphas() {
            let at = At::Angles { alpha, beta };
            let [fd_alpha] = central_difference(|t| [sys.gamma(wrap(t), beta)], alpha, grid.step);
            let [fd_beta] = central_difference(|t| [sys.gamma(alpha, t)], beta, grid.step);
            let error = DALPHA.check(sys.gamma_dalpha(alpha, beta), fd_alpha, at)?;
            worst_dalpha = worst_dalpha.max(error);
            let error = DBETA.check(sys.gamma_dbeta(alpha, beta), fd_beta, at)?;
            worst_dbeta = worst_dbeta.max(error);
        }
    }
    Ok(Report::new(NAME, grid.len())
        .with("max relative error of ∂γ/∂α", worst_dalpha)
        .with("max relative error of ∂γ/∂β", worst_dbeta))
}

/// `sys.h1`, `sys.h2` equal eqs. (14), (15) evaluated with central differences of `sys.g2`
/// to 1e-6, relative with a floor of 1, at `n` states of `region`. Reports the largest
/// relative errors.
pub fn h1_h2_match_finite_differences<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "eqs. (14), (15)";
    const H1: Compare = Compare {
        assumption: "eq. (14)",
        name: "h1",
        source: "eq. (14) with differences of `g2`",
        tolerance: DERIVATIVE_TOL,
    };
    const H2: Compare = Compare {
        assumption: "eq. (15)",
        name: "h2",
        source: "eq. (15) with differences of `g2`",
        tolerance: DERIVATIVE_TOL,
    };
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let (mut worst_h1, mut worst_h2) = (0.0f64, 0.0f64);
    for xi in region.samples(n) {
        let (h1, h2) = h_by_differences(sys, &xi);
        worst_h1 = worst_h1.max(H1.check(sys.h1(&xi), h1, At::Xi(xi))?);
        worst_h2 = worst_h2.max(H2.check(sys.h2(&xi), h2, At::Xi(xi))?);
    }
    Ok(Report::new(NAME, n)
        .with("max relative error of h1", worst_h1)
        .with("max relative error of h2", worst_h2))
}

/// h1 = (g22 ∂g23/∂x1 − g23 ∂g22/∂x1)/ρβ² (14) and h2 = (g22 b2 − g23 b1)/ρβ² with
/// b = (∂g*2/∂x*) g*2 (15), all derivatives central differences of `sys.g2`.
fn h_by_differences<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> (f64, f64) {
    let [_, g22, g23] = sys.g2(xi);
    let [_, d1_g22, d1_g23] = g2_partial(sys, xi, 0);
    let [_, d2_g22, d2_g23] = g2_partial(sys, xi, 1);
    let [_, d3_g22, d3_g23] = g2_partial(sys, xi, 2);
    let rho_beta_sq = g22 * g22 + g23 * g23;
    let h1 = (g22 * d1_g23 - g23 * d1_g22) / rho_beta_sq;
    let b1 = d2_g22 * g22 + d3_g22 * g23;
    let b2 = d2_g23 * g22 + d3_g23 * g23;
    (h1, (g22 * b2 - g23 * b1) / rho_beta_sq)
}

/// `sys.polar` equals eqs. (6)–(11) at `n` states of `region` to 1e-12 (relative, floor 1;
/// angles compared with ⊖): ρα = ‖x*‖, α = arg x*, ρβ = ‖g*2‖, β = arg g*2, x = ξ − ξd.
pub fn polar_coordinates_match_definitions<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "eqs. (6)–(11)";
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let target = sys.target();
    let mut worst = 0.0f64;
    for xi in region.samples(n) {
        let (x2, x3) = (xi[1] - target[1], xi[2] - target[2]);
        let [_, g22, g23] = sys.g2(&xi);
        let polar = sys.polar(&xi);
        let expected = [hypot(x2, x3), arg(x2, x3), hypot(g22, g23), arg(g22, g23)];
        let differences = [
            polar.rho_alpha - expected[0],
            ominus(polar.alpha, expected[1]),
            polar.rho_beta - expected[2],
            ominus(polar.beta, expected[3]),
        ];
        for (i, name) in ["ρα", "α", "ρβ", "β"].into_iter().enumerate() {
            let compare = Compare {
                assumption: NAME,
                name,
                source: "its definition",
                tolerance: POLAR_TOL,
            };
            // angles differ by ⊖, so α = π and α = −π agree
            let value = expected[i] + differences[i];
            worst = worst.max(compare.check(value, expected[i], At::Xi(xi))?);
        }
    }
    Ok(Report::new(NAME, n).with("max relative error", worst))
}

/// A state where the control law is defined, with its closed-loop velocity.
struct Flow {
    u: Control,
    polar: Polar,
    xi_dot: [f64; 3],
}

/// ξ̇ = g1(ξ) u1 + g2(ξ) u2 (eq. 1).
fn velocity<S: PolarSystem>(sys: &S, xi: &[f64; 3], u: Control) -> [f64; 3] {
    let (g1, g2) = (sys.g1(xi), sys.g2(xi));
    core::array::from_fn(|i| g1[i] * u.u1 + g2[i] * u.u2)
}

/// The rate of `f` along the closed loop, from its gradient: d/dt f = Σi ∂f/∂ξi · ξ̇i.
struct Rate<const N: usize> {
    /// d/dt f.
    value: [f64; N],
    /// Σi |∂f/∂ξi · ξ̇i|: the size of the terms that cancel in `value`.
    scale: [f64; N],
}

/// The rate of `f` at ξ along ξ̇, `None` where a partial derivative does not settle.
///
/// A gradient rather than one difference along ξ̇: where one component of ξ̇ dominates
/// (u1 is large near ∂Ω), a step along ξ̇ would barely move the others and round-off
/// would swamp their share.
fn rate_along<const N: usize>(
    f: impl Fn(&[f64; 3]) -> [f64; N],
    xi: &[f64; 3],
    xi_dot: &[f64; 3],
) -> Option<Rate<N>> {
    let mut rate = Rate {
        value: [0.0; N],
        scale: [0.0; N],
    };
    for (i, &speed) in xi_dot.iter().enumerate() {
        let partial = settled_partial(&f, xi, i)?;
        for (k, &d) in partial.iter().enumerate() {
            rate.value[k] += d * speed;
            rate.scale[k] += math::abs(d * speed);
        }
    }
    Some(rate)
}

/// ∂f/∂ξi at ξ by fourth-order central differences, halving the step from
/// 1e-3 · max(1, |ξi|) until two estimates agree to 1e-8 (relative, floor 1); `None` if
/// they never do (a pole or a branch switch within reach).
fn settled_partial<const N: usize>(
    f: &impl Fn(&[f64; 3]) -> [f64; N],
    xi: &[f64; 3],
    i: usize,
) -> Option<[f64; N]> {
    let along = |t: f64| {
        let mut point = *xi;
        point[i] = t;
        f(&point)
    };
    let mut h = step(xi[i]);
    let mut previous = central_difference(along, xi[i], h);
    for _ in 0..HALVINGS {
        h *= 0.5;
        let estimate = central_difference(along, xi[i], h);
        let settled = previous
            .iter()
            .zip(&estimate)
            .all(|(&p, &e)| within(math::abs(e - p), SETTLE * math::abs(e).max(1.0)));
        if settled {
            return Some(estimate);
        }
        previous = estimate;
    }
    None
}

/// Counts which samples a closed-loop check could use, and why others were skipped.
struct Tally {
    assumption: &'static str,
    total: usize,
    used: usize,
    control_errors: usize,
    first_error: Option<(ControlError, [f64; 3])>,
    unsettled: usize,
}

impl Tally {
    fn new(assumption: &'static str, total: usize) -> Self {
        Tally {
            assumption,
            total,
            used: 0,
            control_errors: 0,
            first_error: None,
            unsettled: 0,
        }
    }

    /// The closed loop at ξ, or `None` (counted) where `sys.control` is `Err`.
    fn flow<S: PolarSystem>(&mut self, sys: &S, xi: &[f64; 3]) -> Option<Flow> {
        match sys.control(xi) {
            Ok(u) => Some(Flow {
                u,
                polar: sys.polar(xi),
                xi_dot: velocity(sys, xi, u),
            }),
            Err(error) => {
                self.control_errors += 1;
                self.first_error.get_or_insert((error, *xi));
                None
            }
        }
    }

    /// Counts a sample whose check passed with `errors`, or whose difference did not settle.
    fn record<const K: usize>(&mut self, worst: &mut [f64; K], errors: Option<[f64; K]>) {
        match errors {
            Some(errors) => {
                self.used += 1;
                for (worst, error) in worst.iter_mut().zip(errors) {
                    *worst = worst.max(error);
                }
            }
            None => self.unsettled += 1,
        }
    }

    /// At least half the samples were used.
    fn finish(&self, report: Report) -> Result<Report, Violation> {
        if 2 * self.used >= self.total {
            return Ok(Report {
                samples: self.used,
                skipped: self.total - self.used,
                ..report
            });
        }
        let mut message = format!(
            "only {} of {} samples were usable, at least half are needed",
            self.used, self.total
        );
        if let Some((error, xi)) = &self.first_error {
            message += &format!(
                "; the control law returned Err at {} (first: {error}, at ξ = {})",
                self.control_errors,
                Values(xi)
            );
        }
        if self.unsettled > 0 {
            message += &format!(
                "; a finite difference did not settle at {} (a pole or branch switch within \
                 reach)",
                self.unsettled
            );
        }
        Err(violation(self.assumption, message))
    }
}

/// eq. (35): V̇2 = −c k1 γ² along the true closed loop ξ̇ = g1 u1 + g2 u2, at the states of
/// `region` where `sys.control` is `Ok` (at least half of the `n`).
///
/// V2 = ½ c γ(α, β)² + ½ γ(α, β0)² (32) with (α, β) from `sys.polar`; V̇2 = c γ γ̇ + γ0 γ̇0
/// with γ̇ = Σi ∂γ/∂ξi ξ̇i, ∂γ/∂ξi by differences of `gamma ∘ polar` (likewise γ̇0).
/// Tolerance 1e-6 · max(1, c k1 γ², Σi |c γ ∂γ/∂ξi ξ̇i| + |γ0 ∂γ0/∂ξi ξ̇i|). Reports the
/// largest relative error.
pub fn lyapunov_identity<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "eq. (35)";
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let (mut tally, mut worst) = (Tally::new(NAME, n), [0.0]);
    for xi in region.samples(n) {
        if let Some(flow) = tally.flow(sys, &xi) {
            tally.record(&mut worst, lyapunov_at(sys, &xi, &flow)?);
        }
    }
    tally.finish(Report::new(NAME, 0).with("max relative error", worst[0]))
}

/// The relative error of V̇2 = −c k1 γ² at ξ, or `None` where a difference does not settle.
fn lyapunov_at<S: PolarSystem>(
    sys: &S,
    xi: &[f64; 3],
    flow: &Flow,
) -> Result<Option<[f64; 1]>, Violation> {
    const NAME: &str = "eq. (35)";
    let (Gains { k1, c, .. }, beta0) = (sys.gains(), sys.beta0());
    let gammas = |xi: &[f64; 3]| {
        let p = sys.polar(xi);
        [sys.gamma(p.alpha, p.beta), sys.gamma(p.alpha, beta0)]
    };
    let [gamma, gamma0] = gammas(xi);
    require_finite(NAME, "[γ, γ0]", &[gamma, gamma0], At::Xi(*xi))?;
    let Some(Rate { value, scale }) = rate_along(gammas, xi, &flow.xi_dot) else {
        return Ok(None);
    };
    // V̇2 = c γ γ̇ + γ0 γ̇0
    let v2_dot = c * gamma * value[0] + gamma0 * value[1];
    let scale = math::abs(c * gamma) * scale[0] + math::abs(gamma0) * scale[1];
    let expected = -c * k1 * gamma * gamma;
    let error = math::abs(v2_dot - expected) / math::abs(expected).max(scale).max(1.0);
    if within(error, FLOW_TOL) {
        return Ok(Some([error]));
    }
    let message = format!(
        "V̇2 = {} but −c k1 γ² = {} at ξ = {} (γ = {}, γ0 = {}, u1 = {}, u2 = {}; relative \
         error {}, tolerance {})",
        Num(v2_dot),
        Num(expected),
        Values(xi),
        Num(gamma),
        Num(gamma0),
        Num(flow.u.u1),
        Num(flow.u.u2),
        Num(error),
        Num(FLOW_TOL)
    );
    Err(violation(NAME, message))
}

/// eqs. (28), (30): along the true closed loop, ρ̇α = −k2 ρα cos^(m+1)(β − α) and
/// α̇ = −k2 sin(β − α) cos^m(β − α), at the states of `region` where `sys.control` is `Ok`
/// (at least half of the `n`). The rates are Σi ∂/∂ξi · ξ̇i with partials by differences of
/// `polar`; tolerance 1e-6 · max(1, |expected|, Σi |∂/∂ξi · ξ̇i|). Reports the largest errors.
pub fn polar_dynamics<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "eqs. (28), (30)";
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let (mut tally, mut worst) = (Tally::new(NAME, n), [0.0; 2]);
    for xi in region.samples(n) {
        if let Some(flow) = tally.flow(sys, &xi) {
            tally.record(&mut worst, polar_rates_at(sys, &xi, &flow)?);
        }
    }
    let report = Report::new(NAME, 0)
        .with("max relative error of ρ̇α", worst[0])
        .with("max relative error of α̇", worst[1]);
    tally.finish(report)
}

/// The relative errors of ρ̇α (28) and α̇ (30) at ξ, or `None` where a difference does not
/// settle.
fn polar_rates_at<S: PolarSystem>(
    sys: &S,
    xi: &[f64; 3],
    flow: &Flow,
) -> Result<Option<[f64; 2]>, Violation> {
    const RHO_ALPHA_DOT: Compare = Compare {
        assumption: "eq. (28)",
        name: "ρ̇α",
        source: "−k2 ρα cos^(m+1)(β − α)",
        tolerance: FLOW_TOL,
    };
    const ALPHA_DOT: Compare = Compare {
        assumption: "eq. (30)",
        name: "α̇",
        source: "−k2 sin(β − α) cos^m(β − α)",
        tolerance: FLOW_TOL,
    };
    let Gains { k2, m, .. } = sys.gains();
    let Polar {
        rho_alpha,
        alpha,
        beta,
        ..
    } = flow.polar;
    // α relative to its value at ξ, so a flow through α = π does not jump by 2π
    let coordinates = |p: &[f64; 3]| {
        let q = sys.polar(p);
        [q.rho_alpha, ominus(q.alpha, alpha)]
    };
    let Some(Rate { value, scale }) = rate_along(coordinates, xi, &flow.xi_dot) else {
        return Ok(None);
    };
    let (phi, cos_m) = (beta - alpha, cos_pow(beta - alpha, m));
    let at = At::Xi(*xi);
    let rho_alpha_dot = -k2 * rho_alpha * cos_m * math::cos(phi);
    let rho_error = RHO_ALPHA_DOT.check_scaled(value[0], rho_alpha_dot, scale[0], at)?;
    let alpha_dot = -k2 * math::sin(phi) * cos_m;
    let alpha_error = ALPHA_DOT.check_scaled(value[1], alpha_dot, scale[1], at)?;
    Ok(Some([rho_error, alpha_error]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::{FRAC_PI_2, TAU};

    const TARGET: [f64; 3] = [3.0, 2.0, 4.0];
    const REGION: Region = Region::new([(1.0, 5.0), (2.5, 6.0), (4.5, 8.0)]);
    /// Region samples per check.
    const N: usize = 500;
    /// Angles per axis of the (α, β) grids.
    const GRID: usize = 150;

    /// The polar coordinates (6)–(11) about [`TARGET`] for g*2 = [g22, g23].
    fn polar_about_target(xi: &[f64; 3], g22: f64, g23: f64) -> Polar {
        let (x2, x3) = (xi[1] - TARGET[1], xi[2] - TARGET[2]);
        Polar {
            rho_alpha: x2.hypot(x3),
            alpha: x3.atan2(x2),
            rho_beta: g22.hypot(g23),
            beta: g23.atan2(g22),
        }
    }

    /// `sys.polar(ξ)` where the law is defined: ρα > 0, β ∈ Ω, α ∈ Ω ∪ Ω′.
    fn admissible<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> Result<Polar, ControlError> {
        let (p, omega) = (sys.polar(xi), sys.omega());
        if p.rho_alpha == 0.0 {
            return Err(ControlError::RhoAlphaZero);
        }
        if !omega.contains(p.beta) {
            return Err(ControlError::BetaOutsideOmega {
                beta: p.beta,
                omega,
            });
        }
        if omega.branch(p.alpha).is_none() {
            return Err(ControlError::AlphaOutsideDomain {
                alpha: p.alpha,
                omega,
            });
        }
        Ok(p)
    }

    /// System A (52): g1 = [1, 0, 0], g2 = [0, 1, ξ1], γ = tan β − tan α (61).
    struct SystemA;

    impl PolarSystem for SystemA {
        fn name(&self) -> &'static str {
            "SystemA"
        }
        fn target(&self) -> [f64; 3] {
            TARGET
        }
        fn gains(&self) -> Gains {
            Gains::PAPER
        }
        fn omega(&self) -> Omega {
            Omega::new(-FRAC_PI_2, FRAC_PI_2)
        }
        fn beta0(&self) -> f64 {
            TARGET[0].atan()
        }
        fn g1(&self, _: &[f64; 3]) -> [f64; 3] {
            [1.0, 0.0, 0.0]
        }
        fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
            [0.0, 1.0, xi[0]]
        }
        fn h1(&self, xi: &[f64; 3]) -> f64 {
            1.0 / (1.0 + xi[0] * xi[0])
        }
        fn h2(&self, _: &[f64; 3]) -> f64 {
            0.0
        }
        fn gamma(&self, alpha: f64, beta: f64) -> f64 {
            beta.tan() - alpha.tan()
        }
        fn gamma_dalpha(&self, alpha: f64, _: f64) -> f64 {
            -1.0 / alpha.cos().powi(2)
        }
        fn gamma_dbeta(&self, _: f64, beta: f64) -> f64 {
            1.0 / beta.cos().powi(2)
        }
        fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
            alpha.cos() * beta.cos()
        }
        fn polar(&self, xi: &[f64; 3]) -> Polar {
            polar_about_target(xi, 1.0, xi[0])
        }
        /// The closed forms (62), (63).
        fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
            let Polar {
                rho_alpha,
                alpha,
                beta,
                ..
            } = admissible(self, xi)?;
            let Gains { k1, k2, m, c } = self.gains();
            let (s, cos_m) = ((beta - alpha).sin(), cos_pow(beta - alpha, m));
            let (gamma, gamma0) = (self.gamma(alpha, beta), self.gamma(alpha, self.beta0()));
            let inner = s + alpha.cos() * beta.cos() * gamma0 / c;
            Ok(Control {
                u1: -k1 * gamma - k2 * cos_m / alpha.cos().powi(2) * inner,
                u2: -k2 * beta.cos() * cos_m * rho_alpha,
            })
        }
    }

    /// System B (53): g1 = [1, 0, 0], g2 = [0, 1, ξ1²], γ = cot 2β − cot 2α (71).
    struct SystemB;

    impl PolarSystem for SystemB {
        fn name(&self) -> &'static str {
            "SystemB"
        }
        fn target(&self) -> [f64; 3] {
            TARGET
        }
        fn gains(&self) -> Gains {
            Gains::PAPER
        }
        fn omega(&self) -> Omega {
            Omega::new(0.0, FRAC_PI_2)
        }
        fn beta0(&self) -> f64 {
            (TARGET[0] * TARGET[0]).atan()
        }
        fn g1(&self, _: &[f64; 3]) -> [f64; 3] {
            [1.0, 0.0, 0.0]
        }
        fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
            [0.0, 1.0, xi[0] * xi[0]]
        }
        fn h1(&self, xi: &[f64; 3]) -> f64 {
            2.0 * xi[0] / (1.0 + xi[0].powi(4))
        }
        fn h2(&self, _: &[f64; 3]) -> f64 {
            0.0
        }
        fn gamma(&self, alpha: f64, beta: f64) -> f64 {
            1.0 / (2.0 * beta).tan() - 1.0 / (2.0 * alpha).tan()
        }
        fn gamma_dalpha(&self, alpha: f64, _: f64) -> f64 {
            2.0 / (2.0 * alpha).sin().powi(2)
        }
        fn gamma_dbeta(&self, _: f64, beta: f64) -> f64 {
            -2.0 / (2.0 * beta).sin().powi(2)
        }
        /// cot 2β − cot 2α = sin 2(α − β)/(sin 2α sin 2β), so s/γ = −sin 2α sin 2β / 2cos(β − α).
        fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
            -(2.0 * alpha).sin() * (2.0 * beta).sin() / (2.0 * (beta - alpha).cos())
        }
        fn polar(&self, xi: &[f64; 3]) -> Polar {
            polar_about_target(xi, 1.0, xi[0] * xi[0])
        }
        /// The closed forms (72), (73), with s γ0/γ written (s/γ) γ0.
        fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
            let Polar {
                rho_alpha,
                alpha,
                beta,
                ..
            } = admissible(self, xi)?;
            let Gains { k1, k2, m, c } = self.gains();
            let (s, cos_m) = ((beta - alpha).sin(), cos_pow(beta - alpha, m));
            let gamma0 = self.gamma(alpha, self.beta0());
            let inner = s + self.sin_over_gamma(alpha, beta) * gamma0 / c;
            let bracket = -k1 * self.gamma(alpha, beta)
                + 2.0 * k2 * cos_m / (2.0 * alpha).sin().powi(2) * inner;
            Ok(Control {
                u1: -(beta.sin().powi(2) / beta.tan().sqrt()) * bracket,
                u2: -k2 * beta.cos() * cos_m * rho_alpha,
            })
        }
    }

    /// The general law (27), (31) from a system's own h1, h2, γ and its partials.
    fn law_31<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> Result<Control, ControlError> {
        let Polar {
            rho_alpha,
            alpha,
            rho_beta,
            beta,
        } = admissible(sys, xi)?;
        let (Gains { k1, k2, m, c }, beta0) = (sys.gains(), sys.beta0());
        let (s, cos_m) = ((beta - alpha).sin(), cos_pow(beta - alpha, m));
        let (g11, g21) = (sys.g1(xi)[0], sys.g2(xi)[0]);
        let (h1, h2) = (sys.h1(xi), sys.h2(xi));
        let gamma0 = sys.gamma(alpha, beta0);
        let bracket = -k1 * sys.gamma(alpha, beta)
            + k2 * s * cos_m * sys.gamma_dalpha(alpha, beta)
            + k2 / c
                * sys.sin_over_gamma(alpha, beta)
                * gamma0
                * sys.gamma_dalpha(alpha, beta0)
                * cos_m;
        let drift = (h2 + h1 * g21) * k2 * rho_alpha / rho_beta * cos_m;
        Ok(Control {
            u1: (bracket / sys.gamma_dbeta(alpha, beta) + drift) / (h1 * g11),
            u2: -k2 * cos_m * rho_alpha / rho_beta,
        })
    }

    const SKEWED_TARGET: [f64; 3] = [1.0, 0.5, 1.0];
    const SKEWED_REGION: Region = Region::new([(-1.0, 3.0), (-1.5, 2.5), (-1.0, 3.0)]);

    /// Beyond the paper: g11 = 2 + sin ξ2, g2 = [0.5 ξ3, 1 + 0.1 ξ3², ξ1 + 0.2 ξ2], so g21 ≠ 0
    /// and h2 ≠ 0, with System A's γ and the general law (31). Its region reaches x2 = 0,
    /// where α crosses ∂Ω and u1 grows without bound.
    struct Skewed;

    impl Skewed {
        /// (g22, g23).
        fn g2_star(xi: &[f64; 3]) -> (f64, f64) {
            (1.0 + 0.1 * xi[2] * xi[2], xi[0] + 0.2 * xi[1])
        }
    }

    impl PolarSystem for Skewed {
        fn name(&self) -> &'static str {
            "Skewed"
        }
        fn target(&self) -> [f64; 3] {
            SKEWED_TARGET
        }
        fn gains(&self) -> Gains {
            Gains::PAPER
        }
        fn omega(&self) -> Omega {
            SystemA.omega()
        }
        fn beta0(&self) -> f64 {
            let (g22, g23) = Skewed::g2_star(&SKEWED_TARGET);
            g23.atan2(g22)
        }
        fn g1(&self, xi: &[f64; 3]) -> [f64; 3] {
            [2.0 + xi[1].sin(), 0.0, 0.0]
        }
        fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
            let (g22, g23) = Skewed::g2_star(xi);
            [0.5 * xi[2], g22, g23]
        }
        /// ∂g*2/∂x1 = [0, 1].
        fn h1(&self, xi: &[f64; 3]) -> f64 {
            let (g22, g23) = Skewed::g2_star(xi);
            g22 / (g22 * g22 + g23 * g23)
        }
        /// ∂g*2/∂x* = [[0, 0.2 ξ3], [0.2, 0]], so b = [0.2 ξ3 g23, 0.2 g22].
        fn h2(&self, xi: &[f64; 3]) -> f64 {
            let (g22, g23) = Skewed::g2_star(xi);
            0.2 * (g22 * g22 - xi[2] * g23 * g23) / (g22 * g22 + g23 * g23)
        }
        fn gamma(&self, alpha: f64, beta: f64) -> f64 {
            SystemA.gamma(alpha, beta)
        }
        fn gamma_dalpha(&self, alpha: f64, beta: f64) -> f64 {
            SystemA.gamma_dalpha(alpha, beta)
        }
        fn gamma_dbeta(&self, alpha: f64, beta: f64) -> f64 {
            SystemA.gamma_dbeta(alpha, beta)
        }
        fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
            SystemA.sin_over_gamma(alpha, beta)
        }
        fn polar(&self, xi: &[f64; 3]) -> Polar {
            let (g22, g23) = Skewed::g2_star(xi);
            let (x2, x3) = (xi[1] - SKEWED_TARGET[1], xi[2] - SKEWED_TARGET[2]);
            Polar {
                rho_alpha: x2.hypot(x3),
                alpha: x3.atan2(x2),
                rho_beta: g22.hypot(g23),
                beta: g23.atan2(g22),
            }
        }
        fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
            law_31(self, xi)
        }
    }

    /// One deliberate mistake in System A.
    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Defect {
        G11Zero,
        G2IndependentOfX1,
        BetaReturnsToBeta0,
        WrongBeta0,
        GammaExtraZero,
        GammaNotMonotone,
        NaiveSinOverGamma,
        WrongDiagonalLimit,
        GammaDbetaSign,
        WrongH2,
        WrongPolar,
        PerturbedU1,
        PerturbedU2,
    }

    /// System A with one [`Defect`]; every other method is System A's.
    struct Broken(Defect);

    impl PolarSystem for Broken {
        fn name(&self) -> &'static str {
            "Broken"
        }
        fn target(&self) -> [f64; 3] {
            SystemA.target()
        }
        fn gains(&self) -> Gains {
            SystemA.gains()
        }
        fn omega(&self) -> Omega {
            SystemA.omega()
        }
        fn beta0(&self) -> f64 {
            match self.0 {
                Defect::WrongBeta0 => SystemA.beta0() + 1e-3,
                _ => SystemA.beta0(),
            }
        }
        fn g1(&self, xi: &[f64; 3]) -> [f64; 3] {
            match self.0 {
                Defect::G11Zero => [0.0, 0.0, 0.0],
                _ => SystemA.g1(xi),
            }
        }
        fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
            match self.0 {
                Defect::G2IndependentOfX1 => [0.0, 1.0, TARGET[0]],
                // g23 = 3 again at ξ1 = 2: β = β0 at x1 = −1 too
                Defect::BetaReturnsToBeta0 => [0.0, 1.0, 3.0 + (xi[0] - 3.0) * (xi[0] - 2.0)],
                _ => SystemA.g2(xi),
            }
        }
        fn h1(&self, xi: &[f64; 3]) -> f64 {
            SystemA.h1(xi)
        }
        fn h2(&self, xi: &[f64; 3]) -> f64 {
            match self.0 {
                Defect::WrongH2 => 0.1 * xi[0],
                _ => SystemA.h2(xi),
            }
        }
        fn gamma(&self, alpha: f64, beta: f64) -> f64 {
            match self.0 {
                Defect::GammaExtraZero => SystemA.gamma(alpha, beta) * (alpha - 0.2),
                Defect::GammaNotMonotone => SystemA.gamma(alpha, beta) + 2.0 * alpha,
                _ => SystemA.gamma(alpha, beta),
            }
        }
        fn gamma_dalpha(&self, alpha: f64, beta: f64) -> f64 {
            match self.0 {
                Defect::GammaNotMonotone => SystemA.gamma_dalpha(alpha, beta) + 2.0,
                _ => SystemA.gamma_dalpha(alpha, beta),
            }
        }
        fn gamma_dbeta(&self, alpha: f64, beta: f64) -> f64 {
            match self.0 {
                Defect::GammaDbetaSign => -SystemA.gamma_dbeta(alpha, beta),
                _ => SystemA.gamma_dbeta(alpha, beta),
            }
        }
        fn sin_over_gamma(&self, alpha: f64, beta: f64) -> f64 {
            let exact = SystemA.sin_over_gamma(alpha, beta);
            match self.0 {
                Defect::NaiveSinOverGamma => (beta - alpha).sin() / self.gamma(alpha, beta),
                Defect::WrongDiagonalLimit if alpha == beta => -exact,
                _ => exact,
            }
        }
        fn polar(&self, xi: &[f64; 3]) -> Polar {
            let polar = SystemA.polar(xi);
            match self.0 {
                Defect::WrongPolar => Polar {
                    alpha: xi[2].atan2(xi[1]),
                    ..polar
                },
                _ => polar,
            }
        }
        fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
            let u = SystemA.control(xi)?;
            Ok(match self.0 {
                Defect::PerturbedU1 => Control {
                    u1: u.u1 * (1.0 + 1e-3),
                    ..u
                },
                Defect::PerturbedU2 => Control {
                    u2: u.u2 * (1.0 + 1e-3),
                    ..u
                },
                _ => u,
            })
        }
    }

    /// The checks, to run by name on any system.
    #[derive(Clone, Copy, Debug)]
    enum Check {
        A3,
        A4,
        A5,
        A6,
        A7,
        A8,
        GammaPartials,
        H1H2,
        Polar,
        Lyapunov,
        PolarDynamics,
    }

    const EVERY_CHECK: [Check; 11] = [
        Check::A3,
        Check::A4,
        Check::A5,
        Check::A6,
        Check::A7,
        Check::A8,
        Check::GammaPartials,
        Check::H1H2,
        Check::Polar,
        Check::Lyapunov,
        Check::PolarDynamics,
    ];

    /// `check` on `sys` with [`N`] samples of `region` or [`GRID`] angles per axis.
    fn run<S: PolarSystem>(check: Check, sys: &S, region: &Region) -> Result<Report, Violation> {
        match check {
            Check::A3 => a3_input_fields_nonvanishing(sys, region, N),
            Check::A4 => a4_g2_depends_on_x1(sys, region, N),
            Check::A5 => a5_beta_unique_at_target(sys, region, N),
            Check::A6 => a6_gamma_vanishes_only_on_the_diagonal(sys, GRID),
            Check::A7 => a7_gamma_partials_nonvanishing(sys, GRID),
            Check::A8 => a8_sin_over_gamma_has_a_nonzero_limit(sys, GRID),
            Check::GammaPartials => gamma_partials_match_finite_differences(sys, GRID),
            Check::H1H2 => h1_h2_match_finite_differences(sys, region, N),
            Check::Polar => polar_coordinates_match_definitions(sys, region, N),
            Check::Lyapunov => lyapunov_identity(sys, region, N),
            Check::PolarDynamics => polar_dynamics(sys, region, N),
        }
    }

    /// Runs every check on `sys` over `region`, panicking with the first violation.
    fn assert_all_pass<S: PolarSystem>(sys: &S, region: &Region) {
        for check in EVERY_CHECK {
            let report = run(check, sys, region).unwrap_or_else(|v| panic!("{}: {v}", sys.name()));
            eprintln!("{}: {report}", sys.name());
        }
    }

    #[test]
    fn system_a_passes_every_check() {
        assert_all_pass(&SystemA, &REGION);
        let a3 = run(Check::A3, &SystemA, &REGION).unwrap();
        assert_eq!(a3.bound("min |g11|"), Some(1.0));
        // ‖g*2‖ = √(1 + ξ1²) ≥ √2 on ξ1 ≥ 1
        assert!((a3.bound("min ‖g*2‖").unwrap() - 2f64.sqrt()).abs() < 1e-2);
        // |∂γ/∂α| = 1/cos²α ≥ 1
        let a7 = run(Check::A7, &SystemA, &REGION).unwrap();
        assert!((a7.bound("min |∂γ/∂α|").unwrap() - 1.0).abs() < 1e-3);
        // x2 > 0 on the region, so α ∈ Ω and the law is defined everywhere
        let lyapunov = run(Check::Lyapunov, &SystemA, &REGION).unwrap();
        assert_eq!((lyapunov.samples, lyapunov.skipped), (N, 0));
    }

    #[test]
    fn system_b_passes_every_check() {
        assert_all_pass(&SystemB, &REGION);
        // x2 < 0 < x3 puts α in (π/2, π), in neither Ω nor Ω′ of System B: those samples
        // are skipped
        let wider = Region::new([(1.0, 5.0), (1.0, 6.0), (4.5, 8.0)]);
        for report in [
            lyapunov_identity(&SystemB, &wider, N),
            polar_dynamics(&SystemB, &wider, N),
        ] {
            let report = report.unwrap_or_else(|v| panic!("{v}"));
            eprintln!("{report}");
            assert!(
                report.skipped > N / 10 && report.samples + report.skipped == N,
                "{report}"
            );
        }
    }

    #[test]
    fn the_closed_forms_are_the_general_law() {
        // (62) and (72) are (31) simplified by hand for Systems A and B
        for xi in REGION.samples(N) {
            let (a, a31) = (
                SystemA.control(&xi).unwrap(),
                law_31(&SystemA, &xi).unwrap(),
            );
            let (b, b31) = (
                SystemB.control(&xi).unwrap(),
                law_31(&SystemB, &xi).unwrap(),
            );
            for (closed, general) in [
                (a.u1, a31.u1),
                (a.u2, a31.u2),
                (b.u1, b31.u1),
                (b.u2, b31.u2),
            ] {
                assert!(
                    (closed - general).abs() <= 1e-9 * general.abs().max(1.0),
                    "{xi:?}"
                );
            }
        }
    }

    #[test]
    fn a_system_beyond_the_paper_passes_every_check() {
        assert_all_pass(&Skewed, &SKEWED_REGION);
        // the region reaches x2 = 0, where u1 is huge and a difference along ξ̇ alone would
        // drown in round-off: more samples land near it
        let lyapunov = lyapunov_identity(&Skewed, &SKEWED_REGION, 8 * N);
        let dynamics = polar_dynamics(&Skewed, &SKEWED_REGION, 8 * N);
        for report in [lyapunov, dynamics] {
            eprintln!("{}", report.unwrap_or_else(|v| panic!("Skewed: {v}")));
        }
    }

    /// `check` fails on System A with `defect`, blaming `assumption`; returns the message.
    fn fails(defect: Defect, check: Check, assumption: &str) -> String {
        let violation = run(check, &Broken(defect), &REGION).expect_err("the check should fail");
        eprintln!("{defect:?}, {check:?}: {violation}");
        assert_eq!(violation.assumption, assumption, "{violation}");
        violation.to_string()
    }

    #[test]
    fn a3_fails_where_g11_vanishes() {
        let message = fails(Defect::G11Zero, Check::A3, "A3");
        assert!(
            message.starts_with("A3 violated: |g11| = 0 at ξ = ["),
            "{message}"
        );
    }

    #[test]
    fn a4_fails_where_g2_ignores_x1() {
        let message = fails(Defect::G2IndependentOfX1, Check::A4, "A4");
        assert!(message.contains("‖∂g*2/∂x1‖ = 0"), "{message}");
    }

    #[test]
    fn a5_fails_where_beta_returns_to_beta0() {
        let message = fails(Defect::BetaReturnsToBeta0, Check::A5, "A5");
        assert!(
            message.contains("changes sign between x1 = -1."),
            "{message}"
        );
        fails(Defect::G2IndependentOfX1, Check::A5, "A5");
    }

    #[test]
    fn a5_fails_on_a_wrong_beta0() {
        let message = fails(Defect::WrongBeta0, Check::A5, "A5");
        assert!(message.contains("`beta0` = 1.25"), "{message}");
    }

    #[test]
    fn a6_fails_on_an_extra_zero_of_gamma() {
        let message = fails(Defect::GammaExtraZero, Check::A6, "A6");
        assert!(message.contains("a second zero"), "{message}");
        fails(Defect::GammaNotMonotone, Check::A6, "A6");
    }

    #[test]
    fn a7_fails_where_gamma_dalpha_changes_sign() {
        let message = fails(Defect::GammaNotMonotone, Check::A7, "A7");
        assert!(message.contains("∂γ/∂α"), "{message}");
    }

    #[test]
    fn a8_fails_on_the_naive_quotient() {
        let message = fails(Defect::NaiveSinOverGamma, Check::A8, "A8");
        assert!(message.contains("NaN"), "{message}");
    }

    #[test]
    fn a8_fails_on_a_wrong_limit() {
        let message = fails(Defect::WrongDiagonalLimit, Check::A8, "A8");
        assert!(message.contains("its limit"), "{message}");
    }

    #[test]
    fn derivative_checks_fail_on_wrong_derivatives() {
        let message = fails(Defect::GammaDbetaSign, Check::GammaPartials, "∂γ/∂β");
        assert!(message.contains("`gamma_dbeta` = -"), "{message}");
        fails(Defect::WrongH2, Check::H1H2, "eq. (15)");
        // γ itself changed, `gamma_dalpha` did not
        fails(Defect::GammaExtraZero, Check::GammaPartials, "∂γ/∂α");
    }

    #[test]
    fn polar_check_fails_on_a_wrong_alpha() {
        fails(Defect::WrongPolar, Check::Polar, "eqs. (6)–(11)");
    }

    #[test]
    fn lyapunov_identity_fails_on_a_perturbed_law() {
        let message = fails(Defect::PerturbedU1, Check::Lyapunov, "eq. (35)");
        assert!(message.contains("V̇2 = "), "{message}");
        fails(Defect::PerturbedU2, Check::Lyapunov, "eq. (35)");
        // u1 does not enter ρ̇α, α̇; u2 does
        assert!(polar_dynamics(&Broken(Defect::PerturbedU1), &REGION, N).is_ok());
        fails(Defect::PerturbedU2, Check::PolarDynamics, "eq. (28)");
    }

    #[test]
    fn closed_loop_checks_fail_when_too_few_samples_are_usable() {
        // x2 < 0 < x3 puts α in (π/2, π), in neither Ω nor Ω′ of System B
        let left = Region::new([(1.0, 5.0), (-3.0, 1.5), (4.5, 8.0)]);
        let violation = lyapunov_identity(&SystemB, &left, 50).unwrap_err();
        assert!(
            violation.message.starts_with("only 0 of 50 samples"),
            "{violation}"
        );
        assert!(
            violation.message.contains("lies in neither Ω"),
            "{violation}"
        );
    }

    #[test]
    fn invalid_inputs_are_reported() {
        let empty = Region::new([(1.0, 1.0), (0.0, 1.0), (0.0, 1.0)]);
        assert_eq!(
            a3_input_fields_nonvanishing(&SystemA, &empty, N)
                .unwrap_err()
                .assumption,
            "A3"
        );
        let message = a6_gamma_vanishes_only_on_the_diagonal(&SystemA, 0)
            .unwrap_err()
            .message;
        assert_eq!(message, "0 samples requested, at least 4 needed");
    }

    #[test]
    fn samples_are_deterministic_and_inside_the_region() {
        let samples: Vec<[f64; 3]> = REGION.samples(N).collect();
        assert_eq!(samples.len(), N);
        assert_eq!(samples, REGION.samples(N).collect::<Vec<_>>());
        assert!(samples.iter().all(|xi| REGION.contains(xi)));
        // Halton index 1 is (1/2, 1/3, 1/5) of the way across
        let first = [1.0 + 4.0 / 2.0, 2.5 + 3.5 / 3.0, 4.5 + 3.5 / 5.0];
        assert!(samples[0]
            .iter()
            .zip(first)
            .all(|(a, b)| (a - b).abs() < 1e-15));
        assert_eq!(REGION.samples(7).len(), 7);
    }

    #[test]
    fn samples_fill_the_region_evenly() {
        // each eighth of the box holds close to an eighth of the samples
        let mut counts = [0usize; 8];
        for xi in REGION.samples(800) {
            let octant = (0..3).fold(0, |acc, i| {
                let (lo, hi) = REGION.ranges[i];
                2 * acc + usize::from(xi[i] > 0.5 * (lo + hi))
            });
            counts[octant] += 1;
        }
        assert!(
            counts.iter().all(|&c| (90..=110).contains(&c)),
            "{counts:?}"
        );
    }

    #[test]
    fn pieces_follow_omega_and_its_opposite() {
        // System A: Ω and one Ω′ through ±π
        let grid = AngleGrid::new(SystemA.omega(), 100);
        let branches: Vec<Branch> = grid.pieces.iter().map(|p| p.branch).collect();
        assert_eq!(branches, [Branch::Omega, Branch::Opposite]);
        let opposite = &grid.pieces[1].alphas;
        let contiguous = opposite
            .windows(2)
            .all(|w| (ominus(w[1], w[0]) - TAU / 100.0).abs() < 1e-12);
        assert!(contiguous, "{opposite:?}");
        // System B: the rest of the circle is in neither
        let grid = AngleGrid::new(SystemB.omega(), 100);
        assert_eq!(grid.pieces.len(), 2);
        assert!(grid
            .alphas()
            .all(|a| (0.0 < a && a < FRAC_PI_2) || a < -FRAC_PI_2));
    }

    #[test]
    fn numbers_print_with_six_significant_digits() {
        let printed: Vec<String> = [
            1.0,
            2f64.sqrt(),
            0.0,
            1e-13,
            -2.5,
            123_456.7,
            1.5e7,
            f64::NAN,
        ]
        .iter()
        .map(|&x| Num(x).to_string())
        .collect();
        assert_eq!(
            printed,
            ["1", "1.41421", "0", "1e-13", "-2.5", "123457", "1.5e7", "NaN"]
        );
        assert_eq!(At::Xi([1.0, 2.5, 4.5]).to_string(), "ξ = [1, 2.5, 4.5]");
    }
}
