//! A small symbolic expression engine for closed-form code generation.
//!
//! Expressions live in an [`Arena`] as a hash-consed DAG: structurally equal expressions
//! are one node ([`ExprId`]), built only through canonicalising constructors (n-ary sums
//! and products with sorted operands, constant folding, like terms and like factors
//! collected, integer powers). On top of that:
//!
//! - [`Arena::diff`]: symbolic differentiation, memoised per (node, variable);
//! - [`Arena::substitute`]: replacing a variable by an expression;
//! - [`Tape`] and [`Arena::eval`]: an `f64` interpreter;
//! - [`emit()`]: straight-line Rust as a `proc_macro2::TokenStream`, every shared node bound
//!   once with `let`, math calls through a caller-chosen path;
//! - [`Arena::factor_sums`]: factors shared by terms of sums taken out of them;
//! - [`common_operands`]: sub-sums and sub-products shared by several sums (products);
//! - [`Arena::print`]: a readable printer, and [`OpCount`]: the operation count of emitted code;
//! - [`parse_expr`]: expressions from `syn::Expr`, errors spanned at the offending token.
//!
//! The engine knows nothing about control theory.
//!
//! # Example
//!
//! ```
//! use controller_symbolic::{Arena, Func};
//!
//! let mut arena = Arena::new();
//! let x = arena.var("x");
//! let tan_x = arena.call(Func::Tan, x);
//! let symbol = arena.as_var(x).unwrap();
//! let derivative = arena.diff(tan_x, symbol);
//! assert_eq!(arena.print(derivative), "1 + tan(x)^2");
//! ```

mod arena;
mod build;
pub mod c;
mod common;
mod count;
mod diff;
pub mod emit;
mod eval;
mod factor;
mod form;
pub mod func;
mod identities;
mod node;
pub mod parse;
mod print;
pub mod program;
mod render;
mod schedule;
mod stages;
mod subst;

pub use arena::Arena;
pub use common::common_operands;
pub use count::OpCount;
pub use emit::{emit, Emitted, Emitter, MathPath, Scalar};
pub use eval::Tape;
pub use func::{Func, Func2};
pub use node::{ExprId, Node, Real, Symbol};
pub use parse::{parse_expr, Scope};
