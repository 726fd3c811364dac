//! The rules on the design function γ: it depends on both angles, and vanishes on the
//! diagonal α = β (assumption A6).

use std::f64::consts::{PI, TAU};

use controller_symbolic::{ExprId, Tape};

use crate::errors::Errors;
use crate::lower::System;
use crate::spec::Spec;

/// Points of Ω at which γ(β, β) is evaluated.
const DIAGONAL_POINTS: usize = 7;
/// γ(β, β) counts as nonzero above this, relative to the largest |γ| at the points.
const DIAGONAL_TOL: f64 = 1e-9;

/// γ must depend on both angles, e.g. `|alpha, beta| tan(beta)` fails.
pub(super) fn check_depends_on_both(spec: &Spec<'_>, system: &System, errors: &mut Errors) {
    let arena = &system.arena;
    for (var, name) in [
        (system.alpha, spec.gamma.alpha),
        (system.beta, spec.gamma.beta),
    ] {
        let symbol = arena.as_var(var).expect("a variable");
        if !arena.depends_on(system.gamma, symbol) {
            errors.at(
                name,
                format_args!("`gamma` does not depend on `{name}`; it must depend on both angles"),
            );
        }
    }
}

/// A6 on the diagonal: γ(β, β) ≡ 0. Decided from γ with α := β when that simplifies to 0;
/// otherwise a value clearly nonzero at a point of Ω proves γ(β, β) ≢ 0, e.g.
/// `|alpha, beta| tan(beta) - tan(alpha) + 1`.
pub(super) fn check_on_diagonal(spec: &Spec<'_>, system: &mut System, errors: &mut Errors) {
    let a = &mut system.arena;
    let alpha = a.as_var(system.alpha).expect("a variable");
    let on_diagonal = a.substitute(system.gamma, alpha, system.beta);
    if a.as_constant(on_diagonal) == Some(0.0) {
        return;
    }
    let (lo, width) = (system.omega.lo, system.omega.width());
    let betas: Vec<f64> = (0..DIAGONAL_POINTS)
        .map(|k| wrap(lo + width * (k as f64 + 0.5) / DIAGONAL_POINTS as f64))
        .collect();
    let slots = [system.alpha, system.beta].map(|v| a.as_var(v).expect("a variable").index());
    let at = |expr: ExprId, alpha: f64, beta: f64| {
        let mut env = vec![0.0; a.symbol_count()];
        (env[slots[0]], env[slots[1]]) = (alpha, beta);
        Tape::new(a, &[expr]).eval(&env)[0]
    };
    // the scale of γ: its largest magnitude over pairs of the points
    let scale = betas
        .iter()
        .flat_map(|&alpha| betas.iter().map(move |&beta| (alpha, beta)))
        .map(|(alpha, beta)| at(system.gamma, alpha, beta))
        .filter(|v| v.is_finite())
        .fold(1.0f64, |m, v| m.max(v.abs()));
    let nonzero = betas
        .iter()
        .map(|&beta| (beta, at(on_diagonal, beta, beta)))
        .find(|(_, v)| v.is_finite() && v.abs() > DIAGONAL_TOL * scale);
    if let Some((beta, value)) = nonzero {
        let message = format!(
            "`gamma` does not vanish on the diagonal: γ(β, β) = {value:.6e} at β = {beta:.6}, \
             but assumption A6 requires γ = 0 on α = β (the law drives γ to 0 to bring α to β)"
        );
        errors.at(spec.gamma.body, message);
    }
}

/// `φ` wrapped into (−π, π].
fn wrap(phi: f64) -> f64 {
    let wrapped = phi - TAU * ((phi + PI) / TAU).floor();
    if wrapped <= -PI {
        wrapped + TAU
    } else {
        wrapped
    }
}
