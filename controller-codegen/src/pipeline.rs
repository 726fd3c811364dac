//! The stages from a parsed declaration to its law, shared by the macro and the
//! interpreter.

use crate::ast::Declaration;
use crate::derive::{self, Derivation};
use crate::errors::Errors;
use crate::{lower, spec, validate};

/// The law of a parsed declaration: resolve → lower → validate → derive. The lowering's
/// errors are reported with the first round of checks, so a mistake in an expression and
/// one in Ω are seen together.
pub(crate) fn derive_law(declaration: &Declaration) -> syn::Result<Derivation> {
    let spec = spec::resolve(declaration)?;
    let mut errors = Errors::default();
    let lowered = lower::lower(&spec, &mut errors);
    let system = validate::validate(&spec, lowered, errors)?;
    Ok(derive::derive(system))
}
