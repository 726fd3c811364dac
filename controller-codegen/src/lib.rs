//! The front end and code generator behind `polar_controller!`, as a library, so it can be
//! tested, fuzzed and benchmarked outside a macro expansion.
//!
//! The stages, one module each: [`ast`] parses the tokens; `spec` resolves the keys;
//! `lower` turns the expressions into `controller-symbolic` nodes and evaluates the
//! constants; `check` checks the rules a declaration must satisfy, those that can be
//! decided symbolically among them; `derive` derives the polar representation, h1, h2,
//! the partials of γ and the law (27), (31), and `constants` what of it `new` computes
//! once; `expand`, `docs` and `assumptions` emit the struct, its documentation and its
//! tests. Every stage reports all of its errors, each at the user's token. `pipeline`
//! runs the stages up to the law, for the macro and the [`interpret`]er alike.

mod assumptions;
pub mod ast;
mod constants;
mod derive;
mod docs;
mod enclosed;
mod errors;
mod expand;
mod export_c;
pub mod interpret;
mod lower;
mod pipeline;
pub mod program;
mod spec;
mod validate;

pub use export_c::CExport;

use proc_macro2::TokenStream;
use quote::quote;

/// Expands a `polar_controller!` block: the generated items, or compile errors spanned
/// at the user's tokens (with a stub struct, so one mistake is not followed by a cascade
/// of "cannot find type" errors). Never panics.
pub fn polar_controller(input: TokenStream) -> TokenStream {
    let declaration: ast::Declaration = match syn::parse2(input) {
        Ok(declaration) => declaration,
        Err(error) => return error.to_compile_error(),
    };
    match expand(&declaration) {
        Ok(items) => items,
        Err(error) => fallback(&declaration, &error),
    }
}

/// The generated items, or every error found (iterate the `syn::Error` for each one,
/// with its span).
pub fn try_expand(input: TokenStream) -> syn::Result<TokenStream> {
    expand(&syn::parse2(input)?)
}

/// The declaration `input` (the body of a `polar_controller!` block) exported as C99:
/// `<name>.h` and `<name>.c` computing the same law from the same schedule as the
/// generated Rust, in `double` and `float`.
///
/// # Errors
///
/// Every error the macro would report.
pub fn export_c(input: TokenStream) -> syn::Result<CExport> {
    let declaration: ast::Declaration = syn::parse2(input)?;
    let law = pipeline::derive_law(&declaration)?;
    Ok(export_c::export(&law, &declaration.name.to_string()))
}

/// The law derived from the declaration `input`, as Markdown: the fields, h1 (eq. 14),
/// h2 (eq. 15), the partials of γ, the law (27), (31) and the operation counts, as the
/// generated struct's documentation prints them.
///
/// # Errors
///
/// Every error the macro would report.
pub fn describe(input: TokenStream) -> syn::Result<String> {
    let declaration: ast::Declaration = syn::parse2(input)?;
    let law = pipeline::derive_law(&declaration)?;
    Ok(expand::law_text(&law))
}

/// The items for a parsed declaration.
fn expand(declaration: &ast::Declaration) -> syn::Result<TokenStream> {
    let law = pipeline::derive_law(declaration)?;
    Ok(expand::items(
        &law,
        &declaration.attrs,
        &declaration.vis,
        &declaration.name,
    ))
}

/// The errors, and a unit struct of the declared name in place of the system.
fn fallback(declaration: &ast::Declaration, error: &syn::Error) -> TokenStream {
    let errors = error.to_compile_error();
    let (attrs, vis, name) = (&declaration.attrs, &declaration.vis, &declaration.name);
    quote! {
        #errors
        #(#attrs)*
        #vis struct #name;
    }
}
