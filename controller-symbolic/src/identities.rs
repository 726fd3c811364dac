//! Exact identities applied on construction, one function per identity.
//!
//! Each returns `Some(simplified)` when it applies. Only identities that hold wherever
//! the original expression is defined over the reals are used, so a defined value never
//! changes; where the original is undefined (a NaN, e.g. `(√a)²` for a < 0 or
//! `sin(asin a)` for |a| > 1) the simplified form may have a value, as in every CAS.
//! One exception the caller must guard: the trigonometry of `atan2(0, 0)` (an angle of 0
//! by convention) becomes 0/0.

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
        .or_else(|| trig_of_an_algebraic_angle(arena, f, a))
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

/// `sin`, `cos`, `tan`, `cot`, `sec`, `csc` of an angle whose sine and cosine are
/// algebraic: `atan2(y, x)` (sine y/r, cosine x/r with r = √(x² + y²)), or a sum of
/// integer multiples of such angles and constants. E.g. `tan(atan2(y, x)) = y/x`,
/// `cot(2 atan2(y, x)) = (x² − y²)/(2xy)` and
/// `sin(atan2(b, a) − atan2(d, c)) = (b c − a d) / (√(a² + b²) √(c² + d²))`.
fn trig_of_an_algebraic_angle(arena: &mut Arena, f: Func, a: ExprId) -> Option<ExprId> {
    if !matches!(
        f,
        Func::Sin | Func::Cos | Func::Tan | Func::Cot | Func::Sec | Func::Csc
    ) {
        return None;
    }
    let Unscaled { sin, cos, radius } = sin_cos(arena, a)?;
    Some(match f {
        Func::Sin => arena.div(sin, radius),
        Func::Cos => arena.div(cos, radius),
        Func::Tan => arena.div(sin, cos),
        Func::Cot => arena.div(cos, sin),
        Func::Sec => arena.div(radius, cos),
        _ => arena.div(radius, sin),
    })
}

/// The largest multiple of an angle expanded by [`sin_cos`].
const MAX_MULTIPLE: f64 = 4.0;

/// sin θ = `sin` / `radius`, cos θ = `cos` / `radius`: keeping the common radius apart
/// lets it cancel from tan, cot and from sums of angles.
#[derive(Clone, Copy)]
struct Unscaled {
    sin: ExprId,
    cos: ExprId,
    radius: ExprId,
}

/// sin and cos of `a` as algebraic expressions over a common radius, if `a` is built
/// from `atan2` angles (at least one), constants, integer multiples and sums.
fn sin_cos(arena: &mut Arena, a: ExprId) -> Option<Unscaled> {
    match arena.node(a).clone() {
        Node::Call2(Func2::Atan2, [y, x]) => Some(Unscaled {
            sin: y,
            cos: x,
            radius: arena.hypot(x, y),
        }),
        Node::Mul(factors) => {
            let [n, angle] = *factors else { return None };
            let n = arena.as_constant(n)?;
            if n.fract() != 0.0 || n.abs() > MAX_MULTIPLE {
                return None;
            }
            let base = sin_cos(arena, angle)?;
            Some(multiple(arena, n as i32, base))
        }
        Node::Add(terms) => {
            let mut parts = Vec::with_capacity(terms.len());
            for &term in terms.iter() {
                parts.push(match arena.as_constant(term) {
                    Some(c) => {
                        let one = arena.constant(1.0);
                        Unscaled {
                            sin: arena.constant(c.sin()),
                            cos: arena.constant(c.cos()),
                            radius: one,
                        }
                    }
                    None => sin_cos(arena, term)?,
                });
            }
            parts.into_iter().reduce(|p, q| angle_sum(arena, p, q))
        }
        _ => None,
    }
}

/// sin nθ, cos nθ from sin θ, cos θ, by repeated angle sums.
fn multiple(arena: &mut Arena, n: i32, base: Unscaled) -> Unscaled {
    let base = if n < 0 {
        Unscaled {
            sin: arena.neg(base.sin),
            ..base
        }
    } else {
        base
    };
    (1..n.abs()).fold(base, |acc, _| angle_sum(arena, acc, base))
}

/// sin(p + q) = sin p cos q + cos p sin q, cos(p + q) = cos p cos q − sin p sin q, over
/// the product of the radii.
fn angle_sum(arena: &mut Arena, p: Unscaled, q: Unscaled) -> Unscaled {
    let (a, b) = (arena.mul(p.sin, q.cos), arena.mul(p.cos, q.sin));
    let sin = arena.add(a, b);
    let (c, d) = (arena.mul(p.cos, q.cos), arena.mul(p.sin, q.sin));
    let cos = arena.sub(c, d);
    Unscaled {
        sin,
        cos,
        radius: arena.mul(p.radius, q.radius),
    }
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
