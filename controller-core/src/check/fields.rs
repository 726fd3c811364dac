//! The checks over the state region: the input fields (A3, A4), the uniqueness of β0 (A5),
//! h1, h2 (14), (15) and the polar coordinates (6)–(11).

use core::f64::consts::PI;

use super::difference::{central_difference, step, DERIVATIVE_TOL};
use super::report::{
    require_finite, require_nonvanishing, require_region, require_samples, violation, within, At,
    Compare, Num, Report, Values, Violation,
};
use super::sampling::{midpoints, Region};
use crate::angle::{arg, ominus};
use crate::math;
use crate::system::PolarSystem;

/// `polar` must match eqs. (6)–(11) to this (relative, floor 1).
const POLAR_TOL: f64 = 1e-12;
/// `beta0` must match arg g*2(ξd) to this.
const BETA0_TOL: f64 = 1e-9;
/// A5 ignores |x1| up to this fraction of the x1-range (floor 1) around x1 = 0.
const A5_X1_TOL: f64 = 1e-6;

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
