//! Parsing: the tokens of a `polar_controller!` block into a syntax tree that keeps the
//! user's tokens (for spans), with no interpretation yet.
//!
//! ```text
//! polar_controller! {
//!     /// docs and attributes pass through
//!     pub struct NAME {
//!         state: [x1, x2, x3],
//!         g1: [g11, 0, 0],
//!         g2: [g21, g22, g23],
//!         gamma: |alpha, beta| EXPR,
//!         omega: (LO, HI),
//!         check: { target: [t1, t2, t3], region: [a1..b1, a2..b2, a3..b3] },  // optional
//!     }
//! }
//! ```
//!
//! Only the shape is checked here (`key: value` entries, a braced `check`); which keys
//! are known, missing or repeated, and what the values mean, is the next stage's.

use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::{braced, Attribute, Expr, Ident, Token, Visibility};

/// A parsed `polar_controller!` block.
pub struct Declaration {
    /// Doc comments and attributes, passed to the generated struct.
    pub attrs: Vec<Attribute>,
    /// Visibility of the generated struct.
    pub vis: Visibility,
    /// The `struct` keyword, where "missing key" errors point.
    pub struct_token: Token![struct],
    /// Name of the generated struct.
    pub name: Ident,
    /// The `key: value` entries, in order.
    pub entries: Vec<Entry>,
    /// Span of the whole braced body.
    pub body_span: Span,
}

/// One `key: value` entry.
pub struct Entry {
    /// The key as written.
    pub key: Ident,
    /// The value.
    pub value: Value,
}

/// The value of an entry.
pub enum Value {
    /// Any Rust expression: `[…]`, `|a, b| …`, `(lo, hi)`.
    Expr(Box<Expr>),
    /// A braced list of entries: the `check` block.
    Block(Vec<Entry>, Span),
}

impl Parse for Declaration {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis = input.parse()?;
        let struct_token = input.parse()?;
        let name = input.parse()?;
        let content;
        let brace = braced!(content in input);
        let entries = parse_entries(&content)?;
        Ok(Declaration {
            attrs,
            vis,
            struct_token,
            name,
            entries,
            body_span: brace.span.join(),
        })
    }
}

/// `key: value, …` with an optional trailing comma.
fn parse_entries(input: ParseStream<'_>) -> syn::Result<Vec<Entry>> {
    let entries: Punctuated<Entry, Token![,]> = Punctuated::parse_terminated(input)?;
    Ok(entries.into_iter().collect())
}

impl Parse for Entry {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let key: Ident = input.parse()?;
        input.parse::<Token![:]>()?;
        let value = if input.peek(syn::token::Brace) {
            let content;
            let brace = braced!(content in input);
            Value::Block(parse_entries(&content)?, brace.span.join())
        } else {
            Value::Expr(Box::new(input.parse()?))
        };
        Ok(Entry { key, value })
    }
}
