//! Exact identities applied on construction, one function per identity.
//!
//! Each returns `Some(simplified)` when it applies. Only identities that hold wherever
//! both sides are defined (over the reals) are used, so evaluation never changes.

use crate::func::{Func, Func2};
use crate::node::{ExprId, Node};
use crate::Arena;

/// Simplifies `baseⁿ`, if an identity applies.
pub(crate) fn power(arena: &mut Arena, base: ExprId, n: i32) -> Option<ExprId> {
    even_power_of_sqrt(arena, base, n).or_else(|| even_power_of_abs(arena, base, n))
}

/// Simplifies `f(a)`, if an identity applies.
pub(crate) fn call(arena: &mut Arena, f: Func, a: ExprId) -> Option<ExprId> {
    inverse_pair(arena, f, a)
        .or_else(|| sqrt_of_square(arena, f, a))
        .or_else(|| idempotent(arena, f, a))
        .or_else(|| even_function_of_negation(arena, f, a))
}

/// Simplifies `f(a, b)`, if an identity applies.
pub(crate) fn call2(arena: &mut Arena, f: Func2, a: ExprId, b: ExprId) -> Option<ExprId> {
    powf_of_constant(arena, f, a, b)
}

/// `(√a)²ᵏ = aᵏ` (√a is real only for a ≥ 0).
fn even_power_of_sqrt(arena: &mut Arena, base: ExprId, n: i32) -> Option<ExprId> {
    match arena.node(base) {
        Node::Call(Func::Sqrt, a) if n % 2 == 0 => {
            let a = *a;
            Some(arena.pow(a, n / 2))
        }
        _ => None,
    }
}

/// `|a|²ᵏ = a²ᵏ`.
fn even_power_of_abs(arena: &mut Arena, base: ExprId, n: i32) -> Option<ExprId> {
    match arena.node(base) {
        Node::Call(Func::Abs, a) if n % 2 == 0 => {
            let a = *a;
            Some(arena.pow(a, n))
        }
        _ => None,
    }
}

/// `tan(atan a) = a`, `sin(asin a) = a`, `cos(acos a) = a`, `exp(ln a) = a`,
/// `ln(exp a) = a`: an outer function that inverts the inner one on its whole range.
fn inverse_pair(arena: &mut Arena, f: Func, a: ExprId) -> Option<ExprId> {
    let Node::Call(inner, x) = *arena.node(a) else {
        return None;
    };
    let inverts = matches!(
        (f, inner),
        (Func::Tan, Func::Atan)
            | (Func::Sin, Func::Asin)
            | (Func::Cos, Func::Acos)
            | (Func::Exp, Func::Ln)
            | (Func::Ln, Func::Exp)
            | (Func::Sinh, Func::Asinh)
    );
    inverts.then_some(x)
}

/// `√(a²) = |a|`.
fn sqrt_of_square(arena: &mut Arena, f: Func, a: ExprId) -> Option<ExprId> {
    match *arena.node(a) {
        Node::Pow(x, 2) if f == Func::Sqrt => Some(arena.call(Func::Abs, x)),
        _ => None,
    }
}

/// `|(|a|)| = |a|`, `sgn(sgn a) = sgn a`.
fn idempotent(arena: &mut Arena, f: Func, a: ExprId) -> Option<ExprId> {
    let same = matches!(arena.node(a), Node::Call(inner, _) if *inner == f);
    (same && matches!(f, Func::Abs | Func::Signum)).then_some(a)
}

/// `cos(−a) = cos a`, `sec(−a) = sec a`, `cosh(−a) = cosh a`, `|−a| = |a|`.
fn even_function_of_negation(arena: &mut Arena, f: Func, a: ExprId) -> Option<ExprId> {
    if !matches!(f, Func::Cos | Func::Sec | Func::Cosh | Func::Abs) {
        return None;
    }
    let Node::Mul(factors) = arena.node(a) else {
        return None;
    };
    if arena.as_constant(factors[0]) != Some(-1.0) {
        return None;
    }
    let negated = arena.neg(a);
    Some(arena.call(f, negated))
}

/// `powf(a, n) = aⁿ` for an integer constant `n`, `powf(a, ½) = √a`.
fn powf_of_constant(arena: &mut Arena, f: Func2, a: ExprId, b: ExprId) -> Option<ExprId> {
    let exponent = arena.as_constant(b).filter(|_| f == Func2::Powf)?;
    if exponent == 0.5 {
        return Some(arena.call(Func::Sqrt, a));
    }
    let integer = exponent as i32;
    (f64::from(integer) == exponent).then(|| arena.pow(a, integer))
}
