//! The checks over the angle grid: the zeros of γ (A6), its partials (A7) and their
//! finite differences, and sin(β − α)/γ on the diagonal (A8).

use core::f64::consts::{PI, TAU};

use super::bound::{Nonvanishing, ABSOLUTE_BOUND, RELATIVE_BOUND};
use super::difference::{central_difference, DERIVATIVE_TOL};
use super::refine::{minimize, Bounds, Extremum};
use super::report::{
    require_finite, require_nonvanishing, require_omega, require_samples, violation, within, At,
    Compare, Num, Report, Violation,
};
use super::sampling::{AngleGrid, Piece};
use crate::angle::{ominus, oplus, wrap, Branch, Omega};
use crate::math;
use crate::system::PolarSystem;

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

/// `a`, `b` differ in sign, or one is zero.
fn changes_sign(a: f64, b: f64) -> bool {
    a == 0.0 || b == 0.0 || (a < 0.0) != (b < 0.0)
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
    for beta in grid.beta_values() {
        let scale = a6_scan(sys, &grid, beta)?;
        for alpha in diagonal_points(omega, beta) {
            worst = worst.max(a6_vanishes_at(sys, alpha, beta, scale)?);
        }
    }
    for piece in &grid.pieces {
        a6_no_even_zero(sys, &grid, piece)?;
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
        let values: Vec<f64> = piece
            .alphas
            .iter()
            .map(|&a| sys.design(a, beta).gamma)
            .collect();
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

/// γ has no zero away from the diagonal that keeps its sign (an even-order zero, which a
/// scan for sign changes cannot see): every local minimum of |γ| along a row or a column
/// of the piece's grid, clear of the diagonal, is refined over its neighbouring cells and
/// must stay above 1e-6 of the largest |γ| sampled on the piece.
fn a6_no_even_zero<S: PolarSystem>(
    sys: &S,
    grid: &AngleGrid,
    piece: &Piece,
) -> Result<(), Violation> {
    let (alphas, betas) = (piece.unwrapped(), &grid.betas);
    let magnitude = |p: &[f64; 2]| math::abs(sys.design(wrap(p[0]), wrap(p[1])).gamma);
    let values: Vec<Vec<f64>> = betas
        .iter()
        .map(|&b| alphas.iter().map(|&a| magnitude(&[a, b])).collect())
        .collect();
    let largest = values.iter().flatten().fold(0.0f64, |m, v| m.max(*v));
    let bound = (RELATIVE_BOUND * largest).max(ABSOLUTE_BOUND);
    let cell = (alphas[1] - alphas[0]).max(betas[1] - betas[0]);
    let near_diagonal = |p: &[f64; 2]| math::abs(math::sin(p[1] - p[0])) < 10.0 * cell;
    for (i, row) in values.iter().enumerate() {
        for (j, &value) in row.iter().enumerate() {
            let at = [alphas[j], betas[i]];
            let at_most = |neighbour: Option<f64>| neighbour.map_or(true, |v| value <= v);
            let lowest_in_row =
                at_most(j.checked_sub(1).map(|k| row[k])) && at_most(row.get(j + 1).copied());
            let lowest_in_column = at_most(i.checked_sub(1).map(|k| values[k][j]))
                && at_most(values.get(i + 1).map(|next| next[j]));
            if !(lowest_in_row || lowest_in_column) || near_diagonal(&at) {
                continue;
            }
            let bounds = Bounds {
                lo: [at[0] - cell, at[1] - cell],
                hi: [at[0] + cell, at[1] + cell],
            };
            let found = minimize(magnitude, &[Extremum { at, value }], &bounds).expect("a start");
            if found.value <= bound && !near_diagonal(&found.at) {
                let message = format!(
                    "|γ| = {} at {} off the diagonal (a local minimum of |γ| refined), not \
                     above the bound {} = {} · max |γ|: γ vanishes there without changing sign",
                    Num(found.value),
                    describe_angles(&found.at),
                    Num(bound),
                    Num(RELATIVE_BOUND)
                );
                return Err(violation("A6", message));
            }
        }
    }
    Ok(())
}

/// |γ(α, β)| at a diagonal point is at most [`DIAGONAL_TOL`] · `scale`; returns it.
fn a6_vanishes_at<S: PolarSystem>(
    sys: &S,
    alpha: f64,
    beta: f64,
    scale: f64,
) -> Result<f64, Violation> {
    let value = math::abs(sys.design(alpha, beta).gamma);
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

/// A7: |∂γ/∂α| > M2 > 0 and |∂γ/∂β| > M3 > 0 uniformly on each piece of Ω ∪ Ω′ × Ω
/// (`design(α, β).gamma_dalpha`, `.gamma_dbeta`), on the diagonal too: sampled on an `n` × `n`
/// grid and at the diagonal points α = β, α = β ⊕ π, neither may change sign on a piece
/// (a sign change proves a zero), and their minima, refined from the lowest samples, must
/// exceed 1e-6 of their maxima. A zero of γ of order above 1 on the diagonal fails here.
/// Reports the minima, M2 and M3.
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
    for piece in &grid.pieces {
        let samples = piece_samples(omega, &grid, piece);
        let set = format!("{} × Ω", piece_name(piece));
        let quantity = |name| Nonvanishing {
            assumption: A7,
            name,
            signed: true,
            set: &set,
            bounds: piece_bounds(&grid, piece),
            describe: &describe_angles,
        };
        let dalpha = quantity("∂γ/∂α").check(
            |p| sys.design(wrap(p[0]), wrap(p[1])).gamma_dalpha,
            &samples,
        )?;
        let dbeta = quantity("∂γ/∂β")
            .check(|p| sys.design(wrap(p[0]), wrap(p[1])).gamma_dbeta, &samples)?;
        min_dalpha = min_dalpha.min(dalpha.value);
        min_dbeta = min_dbeta.min(dbeta.value);
    }
    Ok(Report::new(A7, grid.len())
        .with("min |∂γ/∂α|", min_dalpha)
        .with("min |∂γ/∂β|", min_dbeta))
}

/// `(α, β) = (.., ..)` for a point (α unwrapped), for messages.
pub(super) fn describe_angles(p: &[f64; 2]) -> String {
    At::Angles {
        alpha: wrap(p[0]),
        beta: wrap(p[1]),
    }
    .to_string()
}

/// "Ω" or "Ω′ (around α = ..)", for messages.
pub(super) fn piece_name(piece: &Piece) -> String {
    match piece.branch {
        Branch::Omega => "Ω".to_owned(),
        Branch::Opposite => {
            let middle = piece.alphas[piece.alphas.len() / 2];
            format!("the part of Ω′ around α = {}", Num(middle))
        }
    }
}

/// The box of a piece in (unwrapped α, β).
pub(super) fn piece_bounds(grid: &AngleGrid, piece: &Piece) -> Bounds<2> {
    let alphas = piece.unwrapped();
    Bounds {
        lo: [alphas[0], grid.betas[0]],
        hi: [alphas[alphas.len() - 1], grid.betas[grid.betas.len() - 1]],
    }
}

/// The grid points of a piece (α unwrapped) and its diagonal points: α = β in Ω, α = β ⊕ π
/// in Ω′, where they fall inside the piece.
pub(super) fn piece_samples(omega: Omega, grid: &AngleGrid, piece: &Piece) -> Vec<[f64; 2]> {
    let alphas = piece.unwrapped();
    let (first, last) = (alphas[0], alphas[alphas.len() - 1]);
    let mut samples: Vec<[f64; 2]> = Vec::with_capacity(alphas.len() * grid.betas.len());
    for &beta in &grid.betas {
        samples.extend(alphas.iter().map(|&alpha| [alpha, beta]));
        for zero in diagonal_points(omega, wrap(beta)) {
            let unwrapped = first + ominus(zero, first);
            let unwrapped = if unwrapped < first {
                unwrapped + TAU
            } else {
                unwrapped
            };
            if unwrapped <= last && omega.branch(zero) == Some(piece.branch) {
                samples.push([unwrapped, beta]);
            }
        }
    }
    samples
}

/// A8: `design(α, β).sin_over_gamma` is finite with a nonzero limit on the diagonal.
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
    for beta in grid.beta_values() {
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
    let (design, at) = (sys.design(alpha, beta), At::Angles { alpha, beta });
    let value = design.sin_over_gamma;
    require_finite("A8", "sin(β − α)/γ", &[value], at)?;
    let s = math::sin(beta - alpha);
    if math::abs(s) > QUOTIENT_MIN_SIN {
        let quotient = s / design.gamma;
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
    let (design, at) = (sys.design(alpha, beta), At::Angles { alpha, beta });
    let value = design.sin_over_gamma;
    require_nonvanishing(A8, "|sin(β − α)/γ| on the diagonal", math::abs(value), at)?;
    let limit = math::cos(beta - alpha) / design.gamma_dbeta;
    if !within(math::abs(value - limit), LIMIT_TOL * math::abs(limit)) {
        let message = format!(
            "`sin_over_gamma` = {} on the diagonal at {at}, but its limit \
             cos(β − α)/(∂γ/∂β) is {}",
            Num(value),
            Num(limit)
        );
        return Err(violation(A8, message));
    }
    let below = sys
        .design(oplus(alpha, -CONTINUITY_OFFSET), beta)
        .sin_over_gamma;
    let above = sys
        .design(oplus(alpha, CONTINUITY_OFFSET), beta)
        .sin_over_gamma;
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

/// `design(α, β).gamma_dalpha`, `.gamma_dbeta` equal fourth-order central differences of
/// `design(α, β).gamma` (step 4e-5 · |Ω|) to 1e-6, relative with a floor of 1, on an `n` × `n` grid.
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
    for beta in grid.beta_values() {
        for alpha in grid.alphas() {
            let at = At::Angles { alpha, beta };
            let [fd_alpha] =
                central_difference(|t| [sys.design(wrap(t), beta).gamma], alpha, grid.step);
            let [fd_beta] =
                central_difference(|t| [sys.design(alpha, wrap(t)).gamma], beta, grid.step);
            let design = sys.design(alpha, beta);
            let error = DALPHA.check(design.gamma_dalpha, fd_alpha, at)?;
            worst_dalpha = worst_dalpha.max(error);
            let error = DBETA.check(design.gamma_dbeta, fd_beta, at)?;
            worst_dbeta = worst_dbeta.max(error);
        }
    }
    Ok(Report::new(NAME, grid.len())
        .with("max relative error of ∂γ/∂α", worst_dalpha)
        .with("max relative error of ∂γ/∂β", worst_dbeta))
}
