//! The derived quantities held to forward-mode derivatives: h1, h2 (eqs. 14, 15) and the
//! partials of γ against dual numbers carried through the declaration's own g2 and γ.
//! Dual numbers are exact to rounding, so a steep but valid field passes, where finite
//! differences would not; and their rules are written apart from the symbolic ones, so
//! a wrong derivative rule shows.

use super::report::{require_region, require_samples, violation, At, Num, Report, Violation};
use super::sampling::{AngleGrid, Region};
use crate::enclosed::Enclosed;
use crate::number::Dual;

/// The agreement required, relative to the magnitude of the terms compared.
const DUAL_TOL: f64 = 1e-9;

/// h1 = (g22 ∂g23/∂x1 − g23 ∂g22/∂x1)/ρβ² (14) and h2 = (g22 b2 − g23 b1)/ρβ² with
/// b = (∂g*2/∂x*) g*2 (15), the derivatives of g2 by dual numbers, against `derived(ξ).h1`,
/// `.h2` at `n` states of `region`.
pub fn h1_h2_match_dual_numbers<S: Enclosed>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "eqs. (14), (15)";
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let (mut worst_h1, mut worst_h2) = (0.0f64, 0.0f64);
    for xi in region.samples(n) {
        let duals: [Dual<f64, 3>; 3] = core::array::from_fn(|i| Dual::variable(xi[i], i));
        let [_, g22, g23] = sys.state_quantities(duals).g2;
        let (d22, d23) = (g22.gradient, g23.gradient);
        let (g22, g23) = (g22.value, g23.value);
        let rho_beta_sq = g22 * g22 + g23 * g23;
        let h1_terms = [g22 * d23[0], -g23 * d22[0]];
        let b1 = d22[1] * g22 + d22[2] * g23;
        let b2 = d23[1] * g22 + d23[2] * g23;
        let h2_terms = [g22 * b2, -g23 * b1];
        let at = At::Xi(xi);
        let derived = sys.derived(&xi);
        worst_h1 = worst_h1.max(agree("h1", derived.h1, h1_terms, rho_beta_sq, &at)?);
        worst_h2 = worst_h2.max(agree("h2", derived.h2, h2_terms, rho_beta_sq, &at)?);
    }
    Ok(Report::new(NAME, n)
        .with("max relative error of h1", worst_h1)
        .with("max relative error of h2", worst_h2))
}

/// ∂γ/∂α, ∂γ/∂β and the second partials against dual numbers (nested for the second)
/// carried through γ, on the angle grid of Ω ∪ Ω′ × Ω.
pub fn gamma_partials_match_dual_numbers<S: Enclosed>(
    sys: &S,
    grid_points: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "∂γ/∂α, ∂γ/∂β, ∂²γ";
    let grid = AngleGrid::new(sys.omega(), grid_points);
    let mut worst = 0.0f64;
    for alpha in grid.alphas() {
        for beta in grid.beta_values() {
            let at = At::Angles { alpha, beta };
            let inner = |v: f64, i: usize| Dual::<f64, 2>::variable(v, i);
            let outer = |v: f64, i: usize| Dual::<Dual<f64, 2>, 2> {
                value: inner(v, i),
                gradient: core::array::from_fn(|j| {
                    let one = f64::from(u8::from(i == j));
                    Dual::<f64, 2> {
                        value: one,
                        gradient: [0.0; 2],
                    }
                }),
            };
            let gamma = sys.angle_quantities(outer(alpha, 0), outer(beta, 1)).gamma;
            let q = sys.angle_quantities(alpha, beta);
            let first = gamma.value.gradient;
            let second = [
                gamma.gradient[0].gradient[0],
                gamma.gradient[0].gradient[1],
                gamma.gradient[1].gradient[1],
            ];
            worst = worst.max(agree(
                "gamma_dalpha",
                q.gamma_dalpha,
                [first[0], 0.0],
                1.0,
                &at,
            )?);
            worst = worst.max(agree(
                "gamma_dbeta",
                q.gamma_dbeta,
                [first[1], 0.0],
                1.0,
                &at,
            )?);
            for (name, (symbolic, dual)) in [
                "gamma_dalpha_dalpha",
                "gamma_dalpha_dbeta",
                "gamma_dbeta_dbeta",
            ]
            .into_iter()
            .zip(q.gamma_second.into_iter().zip(second))
            {
                worst = worst.max(agree(name, symbolic, [dual, 0.0], 1.0, &at)?);
            }
        }
    }
    Ok(Report::new(NAME, grid.len()).with("max relative error", worst))
}

/// `value` = (terms₀ + terms₁)/`divisor` to [`DUAL_TOL`] relative to the terms'
/// magnitude (so cancellation between them does not count as error): the error.
fn agree(
    name: &'static str,
    value: f64,
    terms: [f64; 2],
    divisor: f64,
    at: &At,
) -> Result<f64, Violation> {
    let reference = (terms[0] + terms[1]) / divisor;
    let scale = (terms[0].abs() + terms[1].abs()) / divisor.abs();
    let error = (value - reference).abs() / scale.max(value.abs()).max(f64::MIN_POSITIVE);
    if error <= DUAL_TOL || value == reference {
        return Ok(if value == reference { 0.0 } else { error });
    }
    let message = format!(
        "{name} = {} but dual numbers through the declaration give {} at {at} (relative error {}, tolerance {})",
        Num(value),
        Num(reference),
        Num(error),
        Num(DUAL_TOL)
    );
    Err(violation(name, message))
}
