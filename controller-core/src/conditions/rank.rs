//! The rank condition: g1, g2 and their Lie bracket span R³, which for this class is
//! h1 ≠ 0 — the law divides by h1 g11.
//!
//! With g1 = [g11, 0, 0], [g1, g2] = (∂g2/∂ξ) g1 − (∂g1/∂ξ) g2 has the entries
//! g11 ∂g2i/∂x1 below the first, so det[g1, g2, [g1, g2]] = g11 (g22 g11 ∂g23/∂x1 −
//! g23 g11 ∂g22/∂x1) = g11² ρβ² h1 (eq. 14).

use nalgebra::{Matrix3, Vector3};

use super::bound::Nonvanishing;
use super::difference::{central_difference, step, DERIVATIVE_TOL};
use super::fields::{describe_xi, g2_partial, region_set, TargetLine};
use super::report::{require_region, require_samples, At, Compare, Report, Violation};
use super::sampling::Region;
use crate::system::PolarSystem;

const RANK: &str = "rank";

/// ∂g1/∂ξi at ξ by a central difference of `sys.g1`.
fn g1_partial<S: PolarSystem>(sys: &S, xi: &[f64; 3], i: usize) -> [f64; 3] {
    let along = |t: f64| {
        let mut point = *xi;
        point[i] = t;
        sys.g1(&point)
    };
    central_difference(along, xi[i], step(xi[i]))
}

/// [g1, g2] = (∂g2/∂ξ) g1 − (∂g1/∂ξ) g2 from central differences of `sys.g1`, `sys.g2`.
fn bracket_by_differences<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> [f64; 3] {
    let (g1, g2) = (Vector3::from(sys.g1(xi)), Vector3::from(sys.g2(xi)));
    let jacobian = |partial: &dyn Fn(usize) -> [f64; 3]| {
        Matrix3::from_columns(&[0, 1, 2].map(|i| Vector3::from(partial(i))))
    };
    let dg1 = jacobian(&|i| g1_partial(sys, xi, i));
    let dg2 = jacobian(&|i| g2_partial(sys, xi, i));
    (dg2 * g1 - dg1 * g2).into()
}

/// The matrix [g1, g2, [g1, g2]] at ξ, the bracket the system's own (symbolic) one.
pub fn distribution_matrix<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> Matrix3<f64> {
    Matrix3::from_columns(&[
        Vector3::from(sys.g1(xi)),
        Vector3::from(sys.g2(xi)),
        Vector3::from(sys.derived(xi).lie_bracket),
    ])
}

/// rank[g1, g2, [g1, g2]] = 3 uniformly on `region` and on the line x* = 0 through the
/// target: det[g1, g2, [g1, g2]] = g11² ρβ² h1 may not change sign and its refined minimum
/// magnitude must exceed 1e-6 of its maximum (from `n` samples of each).
///
/// The system's `lie_bracket` must equal [g1, g2] by central differences of g1, g2 to 1e-6
/// (relative, floor 1), and the determinant must equal g11² ρβ² h1 with the system's h1 to
/// 1e-6. Reports min |det| and the smallest singular value of the matrix (its distance
/// from rank 2) over the samples.
pub fn rank_lie_bracket_spans<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    require_region(RANK, region)?;
    require_samples(RANK, n, 2)?;
    let samples: Vec<[f64; 3]> = region.samples(n).collect();
    let mut min_singular = f64::INFINITY;
    for xi in &samples {
        bracket_matches_differences(sys, xi)?;
        determinant_is_the_identity(sys, xi)?;
        let singular = distribution_matrix(sys, xi).singular_values().min();
        min_singular = min_singular.min(singular);
    }
    let determinant = |xi: &[f64; 3]| distribution_matrix(sys, xi).determinant();
    let set = region_set(region);
    let on_region = Nonvanishing {
        assumption: RANK,
        name: "det[g1, g2, [g1, g2]]",
        signed: true,
        set: &set,
        bounds: region.bounds(),
        describe: &describe_xi,
    }
    .check(determinant, &samples)?;
    let target = sys.target();
    let on_line = TargetLine::new(region, target, n).check(RANK, "h1", true, |xi1| {
        sys.derived(&[xi1, target[1], target[2]]).h1
    })?;
    Ok(Report::new(RANK, 2 * n)
        .with("min |det[g1, g2, [g1, g2]]|", on_region.value)
        .with("min σ3[g1, g2, [g1, g2]]", min_singular)
        .with("min |h1| on x* = 0", on_line.value))
}

/// The system's `lie_bracket` equals the bracket by differences at ξ.
fn bracket_matches_differences<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> Result<(), Violation> {
    let (derived, differences) = (sys.derived(xi).lie_bracket, bracket_by_differences(sys, xi));
    for i in 0..3 {
        let names = ["[g1, g2]1", "[g1, g2]2", "[g1, g2]3"];
        let compare = Compare {
            assumption: RANK,
            name: names[i],
            source: "differences of `g1`, `g2`",
            tolerance: DERIVATIVE_TOL,
        };
        compare.check(derived[i], differences[i], At::Xi(*xi))?;
    }
    Ok(())
}

/// det[g1, g2, [g1, g2]] = g11² ρβ² h1 at ξ, to 1e-6 of the larger side (floor 1).
fn determinant_is_the_identity<S: PolarSystem>(sys: &S, xi: &[f64; 3]) -> Result<(), Violation> {
    let [g11, ..] = sys.g1(xi);
    let [_, g22, g23] = sys.g2(xi);
    let identity = g11 * g11 * (g22 * g22 + g23 * g23) * sys.derived(xi).h1;
    let compare = Compare {
        assumption: RANK,
        name: "det[g1, g2, [g1, g2]]",
        source: "g11² ρβ² h1",
        tolerance: DERIVATIVE_TOL,
    };
    compare.check(
        distribution_matrix(sys, xi).determinant(),
        identity,
        At::Xi(*xi),
    )?;
    Ok(())
}
