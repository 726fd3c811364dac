//! Expressions from Rust syntax (`syn::Expr`).

use std::collections::BTreeMap;

use crate::node::ExprId;
use crate::Arena;

/// The names an expression may use, each bound to an expression of the arena.
#[derive(Clone, Debug, Default)]
pub struct Scope {
    names: BTreeMap<String, ExprId>,
}

/// Parses `expr` into `arena`.
pub fn parse_expr(arena: &mut Arena, scope: &Scope, expr: &syn::Expr) -> syn::Result<ExprId> {
    let _ = (arena, scope);
    Err(syn::Error::new_spanned(expr, "not yet implemented"))
}
