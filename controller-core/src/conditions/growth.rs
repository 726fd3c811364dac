//! How γ grows: its first (A9) and second (A10) partials bounded on the checked set, and
//! γ itself unbounded as α approaches the ends of Ω and Ω′ (A11), which keeps α inside
//! them along the closed loop (V2 is bounded and decreasing, eq. 35).

use super::angles::{describe_angles, piece_bounds, piece_name, piece_samples};
use super::difference::central_difference;
use super::refine::{lowest, minimize, Extremum, STARTS};
use super::report::{require_omega, require_samples, violation, Num, Report, Violation};
use super::sampling::{domain_ends, AngleGrid};
use crate::angle::{wrap, Omega};
use crate::math;
use crate::system::{Design, PolarSystem};

/// A partial is unbounded when refinement raises its largest sampled magnitude this much.
const BLOW_UP: f64 = 1e3;
/// The distances from an end of Ω at which A11 evaluates γ, as fractions of |Ω|.
const APPROACH: [f64; 7] = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8];
/// γ grows without bound when its growth per decade of distance does not die out: the
/// last growth at least this fraction of the one before (a bounded smooth γ has ~0.1).
const GROWTH_KEPT: f64 = 0.5;
/// The values of β at which A11 approaches the ends.
const A11_BETAS: usize = 7;

/// A partial of γ at (α, β), by name.
struct Partial<'a> {
    name: &'static str,
    f: &'a dyn Fn(f64, f64) -> f64,
}

/// Each partial is finite on every piece of the checked set (Ω ∪ Ω′ × Ω, clear of the
/// ends by 2 % of |Ω|), and its largest magnitude, refined from the largest samples, is at
/// most 1e3 times the largest sampled: a pole inside the set fails. Returns the maxima.
fn bounded(
    assumption: &'static str,
    omega: Omega,
    grid: &AngleGrid,
    partials: &[Partial<'_>],
) -> Result<Vec<f64>, Violation> {
    let mut maxima = vec![0.0f64; partials.len()];
    for piece in &grid.pieces {
        let samples = piece_samples(omega, grid, piece);
        for (partial, maximum) in partials.iter().zip(&mut maxima) {
            let negated = |p: &[f64; 2]| -math::abs((partial.f)(wrap(p[0]), wrap(p[1])));
            let mut starts = lowest(samples.iter().copied(), negated, STARTS);
            let sampled = -starts[0].value;
            // a pole between samples shows as a peak, lower than the set's edges may be
            starts.extend(peaks(&negated, &piece.unwrapped(), &grid.betas));
            let found = minimize(negated, &starts, &piece_bounds(grid, piece)).expect("a start");
            let refined = -found.value;
            if !(sampled.is_finite() && refined.is_finite() && refined <= BLOW_UP * sampled) {
                let message = format!(
                    "|{}| = {} at {} on {} × Ω, above the bound {} = {} · its largest sampled \
                     value {}: it is unbounded there (a pole or an infinite slope)",
                    partial.name,
                    Num(refined),
                    describe_angles(&found.at),
                    piece_name(piece),
                    Num(BLOW_UP * sampled),
                    Num(BLOW_UP),
                    Num(sampled)
                );
                return Err(violation(assumption, message));
            }
            *maximum = maximum.max(refined);
        }
    }
    Ok(maxima)
}

/// The highest interior local maxima of −`negated` along the rows (in α) and columns (in β)
/// of the grid `alphas` × `betas`.
fn peaks(negated: &impl Fn(&[f64; 2]) -> f64, alphas: &[f64], betas: &[f64]) -> Vec<Extremum<2>> {
    let values: Vec<Vec<f64>> = betas
        .iter()
        .map(|&b| alphas.iter().map(|&a| negated(&[a, b])).collect())
        .collect();
    let mut found: Vec<Extremum<2>> = Vec::new();
    let mut keep = |i: usize, j: usize| {
        found.push(Extremum {
            at: [alphas[j], betas[i]],
            value: values[i][j],
        });
    };
    for i in 0..betas.len() {
        for j in 0..alphas.len() {
            let v = values[i][j];
            let row =
                j > 0 && j + 1 < alphas.len() && v < values[i][j - 1] && v <= values[i][j + 1];
            let column =
                i > 0 && i + 1 < betas.len() && v < values[i - 1][j] && v <= values[i + 1][j];
            if row || column {
                keep(i, j);
            }
        }
    }
    found.sort_by(|a, b| a.value.total_cmp(&b.value));
    found.truncate(STARTS);
    found
}

/// A9: ∂γ/∂α and ∂γ/∂β (`design(α, β).gamma_dalpha`, `.gamma_dbeta`) bounded on the checked
/// set, from an `n` × `n` grid and the diagonal, refined from the largest. Reports the
/// maxima.
pub fn a9_gamma_partials_bounded<S: PolarSystem>(sys: &S, n: usize) -> Result<Report, Violation> {
    const A9: &str = "A9";
    let omega = sys.omega();
    require_omega(A9, omega)?;
    require_samples(A9, n, 4)?;
    let grid = AngleGrid::new(omega, n);
    let dalpha = |a, b| sys.design(a, b).gamma_dalpha;
    let dbeta = |a, b| sys.design(a, b).gamma_dbeta;
    let partials = [
        Partial {
            name: "∂γ/∂α",
            f: &dalpha,
        },
        Partial {
            name: "∂γ/∂β",
            f: &dbeta,
        },
    ];
    let maxima = bounded(A9, omega, &grid, &partials)?;
    Ok(Report::new(A9, grid.len())
        .with("max |∂γ/∂α|", maxima[0])
        .with("max |∂γ/∂β|", maxima[1]))
}

/// A10: the second partials ∂²γ/∂α², ∂²γ/∂α∂β, ∂²γ/∂β² bounded on the checked set, each
/// a central difference of the derived first partials, from an `n` × `n` grid and the
/// diagonal, refined from the largest. Reports the maxima.
pub fn a10_gamma_second_partials_bounded<S: PolarSystem>(
    sys: &S,
    n: usize,
) -> Result<Report, Violation> {
    const A10: &str = "A10";
    let omega = sys.omega();
    require_omega(A10, omega)?;
    require_samples(A10, n, 4)?;
    let grid = AngleGrid::new(omega, n);
    let h = grid.step;
    let in_alpha = |f: fn(Design) -> f64| {
        move |a: f64, b: f64| central_difference(|t| [f(sys.design(wrap(t), b))], a, h)[0]
    };
    let dalpha2 = in_alpha(|d| d.gamma_dalpha);
    let dalpha_dbeta = in_alpha(|d| d.gamma_dbeta);
    let dbeta2 =
        |a: f64, b: f64| central_difference(|t| [sys.design(a, wrap(t)).gamma_dbeta], b, h)[0];
    let partials = [
        Partial {
            name: "∂²γ/∂α²",
            f: &dalpha2,
        },
        Partial {
            name: "∂²γ/∂α∂β",
            f: &dalpha_dbeta,
        },
        Partial {
            name: "∂²γ/∂β²",
            f: &dbeta2,
        },
    ];
    let maxima = bounded(A10, omega, &grid, &partials)?;
    Ok(Report::new(A10, grid.len())
        .with("max |∂²γ/∂α²|", maxima[0])
        .with("max |∂²γ/∂α∂β|", maxima[1])
        .with("max |∂²γ/∂β²|", maxima[2]))
}

/// A11: |γ(α, β)| → ∞ as α approaches each end of Ω, and of Ω′, from inside (the ends of
/// the domain Ω ∪ Ω′, where α would change branch), at seven
/// values of β across Ω. |γ| is evaluated at distances 1e-2 … 1e-8 · |Ω| from the end: it
/// must be finite, and grow with every decade, the growth not dying out (the last at least
/// half the one before: 1/δ and ln(1/δ) pass, a bounded γ shrinks its growth tenfold).
/// Reports the smallest |γ| found at the closest approach.
pub fn a11_gamma_unbounded_at_the_ends_of_omega<S: PolarSystem>(
    sys: &S,
    n: usize,
) -> Result<Report, Violation> {
    const A11: &str = "A11";
    let omega = sys.omega();
    require_omega(A11, omega)?;
    require_samples(A11, n, 4)?;
    let grid = AngleGrid::new(omega, A11_BETAS.min(n));
    let width = omega.width();
    let mut smallest = f64::INFINITY;
    let mut approaches = 0;
    for (end, side) in approaches_of(omega) {
        for beta in grid.beta_values() {
            let values: Vec<f64> = APPROACH
                .iter()
                .map(|&d| math::abs(sys.design(wrap(end + side * d * width), beta).gamma))
                .collect();
            a11_grows(&values, end, side, beta)?;
            smallest = smallest.min(values[values.len() - 1]);
            approaches += 1;
        }
    }
    Ok(Report::new(A11, approaches * APPROACH.len())
        .with("min |γ| at 1e-8 · |Ω| from an end", smallest))
}

/// Each end of the domain Ω ∪ Ω′ of α with each side from which α approaches it.
fn approaches_of(omega: Omega) -> Vec<(f64, f64)> {
    domain_ends(omega)
        .into_iter()
        .flat_map(|(end, sides)| sides.into_iter().map(move |side| (end, side)))
        .collect()
}

/// `values`, |γ| at decreasing distances from an end, are finite and grow without bound.
fn a11_grows(values: &[f64], end: f64, side: f64, beta: f64) -> Result<(), Violation> {
    let growth: Vec<f64> = values.windows(2).map(|w| w[1] - w[0]).collect();
    let (last, before) = (growth[growth.len() - 1], growth[growth.len() - 2]);
    let finite = values.iter().all(|v| v.is_finite());
    if finite && growth.iter().all(|&g| g > 0.0) && last >= GROWTH_KEPT * before {
        return Ok(());
    }
    let from = if side > 0.0 { "above" } else { "below" };
    let listed: Vec<String> = values.iter().map(|v| Num(*v).to_string()).collect();
    let message = format!(
        "|γ(α, β)| does not grow without bound as α → {} from {from} at β = {}: at 1e-2 … 1e-8 \
         · |Ω| from it, |γ| = {}",
        Num(end),
        Num(beta),
        listed.join(", ")
    );
    Err(violation("A11", message))
}
