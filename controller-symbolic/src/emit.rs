//! Straight-line Rust from a DAG: every shared node bound once with `let`.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{quote, ToTokens};

use crate::count::OpCount;
use crate::form::Precedence;
use crate::node::{ExprId, Node, Symbol};
use crate::render::{BinaryOp, Target, Walker};
use crate::schedule::{Binding, Schedule};
use crate::Arena;

/// The module path emitted math calls go through, e.g. `::controller_core::math`.
///
/// The module must define, as `f64 -> f64` functions: `sin`, `cos`, `tan`, `asin`, `acos`,
/// `atan`, `sinh`, `cosh`, `tanh`, `asinh`, `acosh`, `atanh`, `exp`, `ln`, `log2`,
/// `log10`, `sqrt`, `cbrt`, `abs`, `signum`; and `atan2(y, x)`, `powf(x, y)`,
/// `powi(x, n: i32)`. (`cot`, `sec` and `csc` are emitted as reciprocals.)
#[derive(Clone, Debug)]
pub struct MathPath(pub TokenStream);

impl Default for MathPath {
    /// `::controller_core::math`.
    fn default() -> Self {
        MathPath(quote!(::controller_core::math))
    }
}

/// Emitted code for some expressions.
#[derive(Clone, Debug)]
pub struct Emitted {
    /// `let` statements binding every shared node, in dependency order.
    pub bindings: Vec<TokenStream>,
    /// One expression per root, in terms of the bindings and the variables.
    pub outputs: Vec<TokenStream>,
    /// Operations the emitted code performs, each shared node counted once.
    pub count: OpCount,
}

impl Emitted {
    /// `{ bindings…; (output₀, output₁, …) }`, or `{ bindings…; output₀ }` for one root.
    pub fn block(&self) -> TokenStream {
        let bindings = &self.bindings;
        let value = match self.outputs.as_slice() {
            [single] => single.clone(),
            outputs => quote!((#(#outputs),*)),
        };
        quote!({ #(#bindings)* #value })
    }
}

/// Emits `roots` as straight-line Rust.
///
/// A variable is written as an identifier with its symbol's name (call-site hygiene, so
/// it resolves to the caller's binding of that name); bound nodes are named `t0`, `t1`, …
/// with mixed-site hygiene, so they never clash with the caller's names.
///
/// # Example
///
/// ```
/// use controller_symbolic::{emit, Arena, Func, MathPath};
///
/// let mut arena = Arena::new();
/// let x = arena.var("x");
/// let sin_x = arena.call(Func::Sin, x);
/// let sin2 = arena.pow(sin_x, 2);
/// let root = arena.add(sin_x, sin2);
/// let code = emit(&arena, &[root], &MathPath::default());
/// assert_eq!(code.bindings.len(), 1); // sin(x) is computed once
/// ```
pub fn emit(arena: &Arena, roots: &[ExprId], math: &MathPath) -> Emitted {
    let schedule = Schedule::new(arena, roots, Binding::Shared);
    let mut walker = Walker {
        arena,
        schedule: &schedule,
        target: Tokens {
            math,
            names: vec![None; arena.len()],
        },
    };
    let mut bindings = Vec::new();
    for (k, id) in schedule.bound_nodes().enumerate() {
        let value = walker.definition(id);
        let name = Ident::new(&format!("t{k}"), Span::mixed_site());
        bindings.push(quote!(let #name: f64 = #value;));
        walker.target.names[id.index()] = Some(name);
    }
    let outputs = roots
        .iter()
        .map(|&root| walker.reference(root, Precedence::Sum))
        .collect();
    Emitted {
        bindings,
        outputs,
        count: OpCount::of(arena, roots),
    }
}

/// Writes Rust tokens.
struct Tokens<'a> {
    math: &'a MathPath,
    names: Vec<Option<Ident>>,
}

impl Target for Tokens<'_> {
    type Out = TokenStream;

    fn named(&mut self, arena: &Arena, id: ExprId) -> TokenStream {
        if let Some(name) = &self.names[id.index()] {
            return name.to_token_stream();
        }
        match arena.node(id) {
            Node::Var(symbol) => variable(arena, *symbol),
            Node::Const(c) => literal(c.value()),
            _ => unreachable!("bound node {id:?} emitted before its binding"),
        }
    }

    fn number(&mut self, value: f64) -> TokenStream {
        literal(value)
    }

    fn binary(&mut self, lhs: TokenStream, op: BinaryOp, rhs: TokenStream) -> TokenStream {
        match op {
            BinaryOp::Add => quote!(#lhs + #rhs),
            BinaryOp::Sub => quote!(#lhs - #rhs),
            BinaryOp::Mul => quote!(#lhs * #rhs),
            BinaryOp::Div => quote!(#lhs / #rhs),
        }
    }

    fn neg(&mut self, operand: TokenStream) -> TokenStream {
        quote!(-#operand)
    }

    fn call(&mut self, name: &'static str, args: Vec<TokenStream>) -> TokenStream {
        let path = &self.math.0;
        let name = Ident::new(name, Span::call_site());
        quote!(#path::#name(#(#args),*))
    }

    fn power(&mut self, base: TokenStream, n: u32) -> TokenStream {
        let path = &self.math.0;
        let n = Literal::i32_unsuffixed(n as i32);
        quote!(#path::powi(#base, #n))
    }

    fn reciprocal_trig(&self) -> bool {
        true
    }

    fn power_base_context(&self) -> Precedence {
        Precedence::Sum
    }

    fn repeats_small_powers(&self) -> bool {
        true
    }

    fn parenthesize(&mut self, inner: TokenStream) -> TokenStream {
        quote!((#inner))
    }
}

fn variable(arena: &Arena, symbol: Symbol) -> TokenStream {
    Ident::new(arena.name(symbol), Span::call_site()).into_token_stream()
}

/// A float literal; a negative one as `-magnitude`, which the compiler folds.
fn literal(value: f64) -> TokenStream {
    if value.is_nan() {
        return quote!(::core::f64::NAN);
    }
    if value.is_infinite() {
        let infinity = quote!(::core::f64::INFINITY);
        return if value < 0.0 {
            quote!(-#infinity)
        } else {
            infinity
        };
    }
    let magnitude = Literal::f64_unsuffixed(value.abs());
    if value < 0.0 {
        quote!(-#magnitude)
    } else {
        magnitude.into_token_stream()
    }
}
