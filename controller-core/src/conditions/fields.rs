//! The checks over the state region: the input fields (A3, A4), the uniqueness of β0 (A5),
//! h1, h2 (14), (15) and the polar coordinates (6)–(11).

use super::bound::Nonvanishing;
use super::difference::{central_difference, step, DERIVATIVE_TOL};
use super::refine::{Bounds, Extremum};
use super::report::{
    require_finite, require_region, require_samples, violation, within, At, Compare, Num, Report,
    Values, Violation,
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
pub(super) fn g2_partial<S: PolarSystem>(sys: &S, xi: &[f64; 3], i: usize) -> [f64; 3] {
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

/// `ξ = [..]`, for messages.
pub(super) fn describe_xi(xi: &[f64; 3]) -> String {
    At::Xi(*xi).to_string()
}

/// The samples of `region` that A3 and A4 hold to a bound, as a list.
fn state_samples(region: &Region, n: usize) -> Vec<[f64; 3]> {
    region.samples(n).collect()
}

/// "the region [..]", for messages.
pub(super) fn region_set(region: &Region) -> String {
    format!("the region {region}")
}

/// A3: |g11(ξ)| > M1 > 0 and ‖g*2(ξ)‖ > M1 > 0 (g*2 = [g22, g23]) uniformly on `region`,
/// with g1 = [g11, 0, 0] and g1, g2 finite. From `n` states: g11 may not change sign (a
/// sign change proves a zero), and the minima, refined from the lowest samples, must
/// exceed 1e-6 of the maxima. Reports the minima: the M1 of A3 on the region.
pub fn a3_input_fields_nonvanishing<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const A3: &str = "A3";
    require_region(A3, region)?;
    require_samples(A3, n, 1)?;
    let samples = state_samples(region, n);
    for xi in &samples {
        let (g1, g2) = (sys.g1(xi), sys.g2(xi));
        require_finite(A3, "g1", &g1, At::Xi(*xi))?;
        require_finite(A3, "g2", &g2, At::Xi(*xi))?;
        if g1[1] != 0.0 || g1[2] != 0.0 {
            let message = format!(
                "g1 = {} at ξ = {}: not [g11, 0, 0] (eq. 2)",
                Values(&g1),
                Values(xi)
            );
            return Err(violation(A3, message));
        }
    }
    let set = region_set(region);
    let quantity = |name, signed| Nonvanishing {
        assumption: A3,
        name,
        signed,
        set: &set,
        bounds: region.bounds(),
        describe: &describe_xi,
    };
    let g11 = quantity("g11", true).check(|xi| sys.g1(xi)[0], &samples)?;
    let g2_star = quantity("‖g*2‖", false).check(|xi| g2_star_norm(sys, xi), &samples)?;
    Ok(Report::new(A3, n)
        .with("min |g11|", g11.value)
        .with("min ‖g*2‖", g2_star.value))
}

/// ‖g*2(ξ)‖.
fn g2_star_norm<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> f64 {
    let [_, g22, g23] = sys.g2(xi);
    hypot(g22, g23)
}

/// A4: ‖∂g*2/∂x1‖ > 0 uniformly on `region` and on the line ξd + [x1, 0, 0] where the law
/// ends (x* = 0; ξ1 over the region's range and ξd1), the derivative a central difference
/// of `sys.g2` along ξ1. From `n` states and `n` points of the line, the minimum refined
/// from the lowest samples must exceed 1e-6 of the maximum. Reports both minima.
pub fn a4_g2_depends_on_x1<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const A4: &str = "A4";
    require_region(A4, region)?;
    require_samples(A4, n, 2)?;
    let dependence = |xi: &[f64; 3]| {
        let d = g2_partial(sys, xi, 0);
        hypot(d[1], d[2])
    };
    let set = region_set(region);
    let on_region = Nonvanishing {
        assumption: A4,
        name: "‖∂g*2/∂x1‖",
        signed: false,
        set: &set,
        bounds: region.bounds(),
        describe: &describe_xi,
    }
    .check(dependence, &state_samples(region, n))?;
    let target = sys.target();
    let on_line =
        TargetLine::new(region, target, n).check(A4, "‖∂g*2/∂x1‖", false, |xi1| {
            dependence(&[xi1, target[1], target[2]])
        })?;
    Ok(Report::new(A4, 2 * n)
        .with("min ‖∂g*2/∂x1‖", on_region.value)
        .with("min ‖∂g*2/∂x1‖ on x* = 0", on_line.value))
}

/// The line ξd + [x1, 0, 0] through the target, ξ1 over the region's range widened to
/// hold ξd1: where the law ends, with x* = 0 and only ξ1 free.
pub(super) struct TargetLine {
    target: [f64; 3],
    lo: f64,
    hi: f64,
    samples: Vec<[f64; 1]>,
}

impl TargetLine {
    pub(super) fn new(region: &Region, target: [f64; 3], n: usize) -> Self {
        let (lo, hi) = region.target_line(&target);
        let mut samples: Vec<[f64; 1]> = midpoints(lo, hi, n).into_iter().map(|x| [x]).collect();
        samples.push([target[0]]);
        TargetLine {
            target,
            lo,
            hi,
            samples,
        }
    }

    /// `f` of ξ1 held away from zero along the line.
    pub(super) fn check(
        &self,
        assumption: &'static str,
        name: &str,
        signed: bool,
        f: impl Fn(f64) -> f64,
    ) -> Result<Extremum<1>, Violation> {
        let [_, xi2, xi3] = self.target;
        let describe = move |p: &[f64; 1]| At::Xi([p[0], xi2, xi3]).to_string();
        let set = format!(
            "the line x* = 0 through the target, ξ1 ∈ [{}, {}]",
            Num(self.lo),
            Num(self.hi)
        );
        Nonvanishing {
            assumption,
            name,
            signed,
            set: &set,
            bounds: Bounds {
                lo: [self.lo],
                hi: [self.hi],
            },
            describe: &describe,
        }
        .check(|p| f(p[0]), &self.samples)
    }
}

/// β = arg g*2(ξ), from `sys.g2` directly.
fn beta_at<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> f64 {
    let g2 = sys.g2(xi);
    arg(g2[1], g2[2])
}

/// A5: x1 ↦ arg g*2(ξd + [x1, 0, 0]) ⊖ β0 vanishes only at x1 = 0, on the region's
/// ξ1-range, which must hold ξd1 (A5 is a statement about a neighbourhood of x1 = 0).
/// On each side of 0 (|x1| above 1e-6 of the range, floor 1) the slope
/// (arg g*2 ⊖ β0)/x1 is held away from zero as a uniform bound from `n` points: a sign
/// change or a refined minimum near zero is a second solution. Also `sys.beta0()` must
/// equal arg g*2(ξd). Reports min |arg g*2 ⊖ β0| / |x1|, how fast β leaves β0.
pub fn a5_beta_unique_at_target<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const A5: &str = "A5";
    require_region(A5, region)?;
    require_samples(A5, n, 2)?;
    let (target, beta0) = (sys.target(), sys.beta0());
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
    if !(lo <= target[0] && target[0] <= hi) {
        let message = format!(
            "the target's ξ1 = {} lies outside the region's ξ1-range [{}, {}]: A5 concerns \
             x1 near 0, so the region must hold ξd1",
            Num(target[0]),
            Num(lo),
            Num(hi)
        );
        return Err(violation(A5, message));
    }
    let (lo, hi) = (lo - target[0], hi - target[0]);
    let tolerance = A5_X1_TOL * (hi - lo).max(1.0);
    let slope = |x1: f64| {
        let xi = [target[0] + x1, target[1], target[2]];
        ominus(beta_at(sys, &xi), beta0) / x1
    };
    let mut min_slope = f64::INFINITY;
    for (side, lo, hi) in [("x1 < 0", lo, -tolerance), ("x1 > 0", tolerance, hi)] {
        if lo < hi {
            min_slope = min_slope.min(a5_side(side, slope, (lo, hi), target, n)?);
        }
    }
    Ok(Report::new(A5, n).with("min |arg g*2 ⊖ β0| / |x1|", min_slope))
}

/// On one side of x1 = 0, the slope (arg g*2 ⊖ β0)/x1 held away from zero; returns its
/// refined minimum magnitude.
fn a5_side(
    side: &str,
    slope: impl Fn(f64) -> f64,
    (lo, hi): (f64, f64),
    target: [f64; 3],
    n: usize,
) -> Result<f64, Violation> {
    let describe = |p: &[f64; 1]| {
        At::X1 {
            x1: p[0],
            xi1: p[0] + target[0],
        }
        .to_string()
    };
    let set = format!("the side {side} of the line x* = 0 through the target");
    let samples: Vec<[f64; 1]> = midpoints(lo, hi, n).into_iter().map(|x| [x]).collect();
    let margin = Nonvanishing {
        assumption: "A5",
        name: "(arg g*2 ⊖ β0)/x1",
        signed: true,
        set: &set,
        bounds: Bounds { lo: [lo], hi: [hi] },
        describe: &describe,
    }
    .check(|p| slope(p[0]), &samples)
    .map_err(|mut violation| {
        violation.message += ": arg g*2 returns to β0 away from x1 = 0, a second solution";
        violation
    })?;
    Ok(margin.value)
}

/// `derived(ξ).h1`, `.h2` equal eqs. (14), (15) evaluated with central differences of `sys.g2`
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
        let derived = sys.derived(&xi);
        worst_h1 = worst_h1.max(H1.check(derived.h1, h1, At::Xi(xi))?);
        worst_h2 = worst_h2.max(H2.check(derived.h2, h2, At::Xi(xi))?);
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
