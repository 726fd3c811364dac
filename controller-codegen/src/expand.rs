//! Emission: the derived law as a struct, its constructor, its methods and an
//! implementation of `controller_core::PolarSystem`.

use controller_core::angle::{Directions, Omega};
use controller_symbolic::{Emitted, Emitter, ExprId, MathPath, OpCount, Scalar};
use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use crate::assumptions;
use crate::derive::{Derivation, POLAR_NAMES};
use crate::docs;

/// A hygienic local name: never clashes with the user's names, nor they with it.
fn local(name: &str) -> Ident {
    Ident::new(name, Span::mixed_site())
}

/// The derived law as Markdown, as the generated struct's documentation gives it.
pub(crate) fn law_text(law: &Derivation) -> String {
    let (_, per_call) = control(law, Measured::State);
    docs::law_text(law, per_call)
}

/// The generated items for `law`, named `name`.
pub(crate) fn items(
    law: &Derivation,
    attrs: &[syn::Attribute],
    vis: &syn::Visibility,
    name: &Ident,
) -> TokenStream {
    let constructor = constructor(law, name);
    let params_struct = params_struct(law, vis, name);
    let params_field = (!law.system.params.is_empty()).then(|| {
        let ty = params_name(name);
        quote!(params: #ty,)
    });
    let (control_from_state, count) = control(law, Measured::State);
    let (control_from_error, _) = control(law, Measured::Error);
    let (control_from_rescaled_error, _) = control(law, Measured::RescaledError);
    let docs = docs::law_docs(law, count);
    let accessors = accessors(law, name);
    let constant_count = law.constants.len();
    let scalar = law.system.scalar.ident();
    let (state_control, error_control) = trait_control(law, name);
    let Omega { lo, hi } = law.system.omega;
    let Directions {
        lo: [lo_cos, lo_sin],
        hi: [hi_cos, hi_sin],
        wide,
    } = Directions::of(&law.system.omega);
    let params = &law.system.params;
    let enclosed = crate::enclosed::enclosed_impl(law, name);
    let checks = law.system.check.as_ref().map(|check| {
        let constants = assumptions::check_constants(name, &params_name(name), params, check);
        let tests = assumptions::test_module(name, params);
        quote!(#constants #tests)
    });
    quote! {
        #checks

        #params_struct

        #(#attrs)*
        #docs
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq)]
        #vis struct #name {
            target: [f64; 3],
            gains: ::controller_core::Gains,
            #params_field
            beta0: f64,
            /// What the law computes from the target and the gains alone.
            constants: [#scalar; #constant_count],
        }

        // the constants are the declaration's, evaluated: a bound of π/2 is written out
        // the declaration's names are the user's: a parameter `I` is a local `param_I`
        #[allow(clippy::approx_constant, non_snake_case)]
        impl #name {
            /// The design arc Ω of β, as declared.
            pub const OMEGA: ::controller_core::angle::Omega =
                ::controller_core::angle::Omega::new(#lo, #hi);

            /// Ω by the directions of its ends, computed when the macro ran.
            pub const OMEGA_DIRECTIONS: ::controller_core::angle::Directions =
                ::controller_core::angle::Directions {
                    lo: [#lo_cos, #lo_sin],
                    hi: [#hi_cos, #hi_sin],
                    wide: #wide,
                };

            #constructor
            #control_from_state
            #control_from_error
            #control_from_rescaled_error
            #accessors
        }

        impl ::controller_core::ControlledSystem for #name {
            fn name(&self) -> &'static str { ::core::stringify!(#name) }
            fn target(&self) -> [f64; 3] { self.target }
            fn gains(&self) -> ::controller_core::Gains { self.gains }
            fn g1(&self, xi: &[f64; 3]) -> [f64; 3] { #name::g1(self, xi) }
            fn g2(&self, xi: &[f64; 3]) -> [f64; 3] { #name::g2(self, xi) }
            #[inline]
            fn control(&self, xi: &[f64; 3])
                -> ::core::result::Result<::controller_core::Control, ::controller_core::ControlError>
            {
                #state_control
            }
            #[inline]
            fn control_from_error(&self, x: &[f64; 3])
                -> ::core::result::Result<::controller_core::Control, ::controller_core::ControlError>
            {
                #error_control
            }
        }

        #enclosed

        impl ::controller_core::PolarSystem for #name {
            fn omega(&self) -> ::controller_core::angle::Omega { Self::OMEGA }
            fn beta0(&self) -> f64 { self.beta0 }
            fn polar(&self, xi: &[f64; 3]) -> ::controller_core::Polar { #name::polar(self, xi) }
            fn derived(&self, xi: &[f64; 3]) -> ::controller_core::Derived { #name::derived(self, xi) }
            fn design(&self, alpha: f64, beta: f64) -> ::controller_core::Design { #name::design(self, alpha, beta) }
        }
    }
}

/// An input of a generated function: its variable, its local name, and the tokens that
/// give its value (none for a parameter of that name).
type Input = (ExprId, Ident, Option<TokenStream>);

/// The inputs of a generated function.
struct Inputs(Vec<Input>);

impl Inputs {
    /// Defines every input in `emitter`, by its local name.
    fn define(&self, emitter: &mut Emitter<'_>) {
        for (var, name, _) in &self.0 {
            emitter.define(*var, quote!(#name));
        }
    }

    /// `let` bindings of type `scalar` for the inputs the code `emitter` wrote uses (so
    /// no binding goes unused).
    fn lets(&self, emitter: &Emitter<'_>, scalar: Scalar) -> TokenStream {
        let ty = scalar.ident();
        let used = self.0.iter().filter(|(var, ..)| emitter.is_used(*var));
        let lets = used.filter_map(|(_, name, value)| {
            value.as_ref().map(|value| quote!(let #name: #ty = #value;))
        });
        lets.collect()
    }
}

/// Defines the controller constants of `law` in `emitter`, read from `self`, and lets it
/// write sums and products with them.
fn define_constants(law: &Derivation, emitter: &mut Emitter<'_>) {
    for (i, &constant) in law.constants.iter().enumerate() {
        emitter.define(constant, quote!(self.constants[#i]));
    }
    emitter.share(&law.constants);
}

/// The three components `vars`, named `<prefix>_<i>`, read from `source[i]`.
fn components(vars: [ExprId; 3], prefix: &str, source: &TokenStream) -> Vec<Input> {
    (0..3)
        .map(|i| {
            let name = format_ident!("{}_{}", prefix, i, span = Span::mixed_site());
            (vars[i], name, Some(quote!(#source[#i])))
        })
        .collect()
}

/// The state ξ of the parameter `xi`, the target ξd and the gains of `self`, the
/// parameters (stored as `f64`) converted to `scalar`.
fn state_and_parameters(law: &Derivation, xi: &Ident, scalar: Scalar) -> Inputs {
    let parts = &law.parts;
    let mut inputs = components(law.system.state, "xi", &quote!(#xi));
    let mut parameters = components(law.system.target, "target", &quote!(self.target));
    for (var, name) in [(parts.k1, "k1"), (parts.k2, "k2"), (parts.c, "c")] {
        let field = Ident::new(name, Span::call_site());
        parameters.push((var, local(name), Some(quote!(self.gains.#field))));
    }
    parameters.extend(physical_parameters(law, &quote!(self.params)));
    if scalar == Scalar::F32 {
        for (_, _, value) in &mut parameters {
            *value = value.take().map(|value| quote!(#value as f32));
        }
    }
    inputs.extend(parameters);
    Inputs(inputs)
}

/// The declared parameters, read from the fields of `source` (a `<Name>Params`), each
/// under a local name of its own.
fn physical_parameters(law: &Derivation, source: &TokenStream) -> Vec<Input> {
    law.system
        .params
        .iter()
        .map(|(name, var)| {
            let field = Ident::new(name, Span::call_site());
            let local_name = local(&format!("param_{name}"));
            (*var, local_name, Some(quote!(#source.#field)))
        })
        .collect()
}

/// `<Name>Params`, the struct of a system's physical parameters.
fn params_name(name: &Ident) -> Ident {
    format_ident!("{}Params", name)
}

/// The `<Name>Params` struct: one documented `f64` field per declared parameter.
fn params_struct(law: &Derivation, vis: &syn::Visibility, name: &Ident) -> TokenStream {
    if law.system.params.is_empty() {
        return TokenStream::new();
    }
    let params = params_name(name);
    let doc = format!("The physical parameters of [`{name}`], in the order declared.");
    let fields = law.system.params.iter().map(|(param, _)| {
        let field = Ident::new(param, Span::call_site());
        let doc = format!("The parameter `{param}` of the declaration.");
        quote!(#[doc = #doc] pub #field: f64,)
    });
    quote! {
        #[doc = #doc]
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq)]
        #[allow(non_snake_case)]
        #vis struct #params { #(#fields)* }
    }
}

/// A function body computing `roots` from `inputs`, returning `wrap(outputs)`.
fn body(
    law: &Derivation,
    inputs: &Inputs,
    roots: &[ExprId],
    wrap: impl Fn(Vec<TokenStream>) -> TokenStream,
) -> TokenStream {
    let math = MathPath::default();
    let arena = &law.system.arena;
    let mut emitter = Emitter::new(arena, &math);
    inputs.define(&mut emitter);
    let emitted = emitter.emit(roots);
    let lets = inputs.lets(&emitter, Scalar::F64);
    let bindings = &emitted.bindings;
    let value = wrap(emitted.outputs);
    quote!(#lets #(#bindings)* #value)
}

/// `new(target, gains)` (`new(target, gains, params)` with parameters): validates them,
/// computes β0 = arg g*2(ξd), checks β0 ∈ Ω, and computes the controller constants.
fn constructor(law: &Derivation, name: &Ident) -> TokenStream {
    let [target, gains, index, value, beta0_local, constants] =
        ["target", "gains", "index", "value", "beta0", "constants"].map(local);
    let params = local("params");
    let mut inputs = components(law.system.target, "target", &quote!(#target));
    let parts = &law.parts;
    for (var, name) in [(parts.k1, "k1"), (parts.k2, "k2"), (parts.c, "c")] {
        let field = Ident::new(name, Span::call_site());
        inputs.push((var, local(name), Some(quote!(#gains.#field))));
    }
    inputs.extend(physical_parameters(law, &quote!(#params)));
    let roots: Vec<ExprId> = core::iter::once(parts.beta0_at_target)
        .chain(law.constants.iter().copied())
        .collect();
    let values = body(law, &Inputs(inputs), &roots, |out| {
        let (beta0, constants) = out.split_first().expect("β0 first");
        // bound first: an array literal of long expressions trips `possible_missing_comma`
        let names: Vec<Ident> = (0..constants.len())
            .map(|i| format_ident!("constant_{}", i, span = Span::mixed_site()))
            .collect();
        let stored = names.iter().map(|name| match law.system.scalar {
            Scalar::F64 => quote!(#name),
            Scalar::F32 => quote!(#name as f32),
        });
        quote!(#(let #names: f64 = #constants;)* (#beta0, [#(#stored),*]))
    });
    let count = law.constants.len();
    let scalar = law.system.scalar.ident();
    let (params_argument, params_check, params_field, params_doc) =
        constructor_params(law, name, &params);
    let errors_doc = if law.system.params.is_empty() {
        " A gain out of range, a non-finite target, or a target where β0 = arg g*2(ξd) lies \
         outside Ω."
    } else {
        " A gain out of range, a non-finite target or parameter, or a target where \
         β0 = arg g*2(ξd) lies outside Ω."
    };
    quote! {
        /// A controller driving the system to `target` (ξd) with `gains`.
        #params_doc
        ///
        /// # Errors
        ///
        #[doc = #errors_doc]
        pub fn new(#target: [f64; 3], #gains: ::controller_core::Gains #params_argument)
            -> ::core::result::Result<Self, ::controller_core::ConfigError>
        {
            #gains.validate()?;
            for (#index, &#value) in #target.iter().enumerate() {
                if !#value.is_finite() {
                    return ::core::result::Result::Err(
                        ::controller_core::ConfigError::NonFiniteTarget { index: #index, value: #value },
                    );
                }
            }
            #params_check
            let (#beta0_local, #constants): (f64, [#scalar; #count]) = { #values };
            if !Self::OMEGA.contains(#beta0_local) {
                return ::core::result::Result::Err(
                    ::controller_core::ConfigError::Beta0OutsideOmega { beta0: #beta0_local, omega: Self::OMEGA },
                );
            }
            ::core::result::Result::Ok(Self {
                target: #target,
                gains: #gains,
                #params_field
                beta0: #beta0_local,
                constants: #constants,
            })
        }
    }
}

/// For a system with parameters: `new`'s argument `params: <Name>Params`, the check that
/// each is finite, the field that stores them, and the line of `new`'s docs about them;
/// nothing otherwise.
fn constructor_params(
    law: &Derivation,
    name: &Ident,
    params: &Ident,
) -> (TokenStream, TokenStream, TokenStream, TokenStream) {
    if law.system.params.is_empty() {
        return Default::default();
    }
    let ty = params_name(name);
    let checks = law.system.params.iter().map(|(param, _)| {
        let field = Ident::new(param, Span::call_site());
        quote! {
            if !#params.#field.is_finite() {
                return ::core::result::Result::Err(
                    ::controller_core::ConfigError::NonFiniteParameter { name: #param, value: #params.#field },
                );
            }
        }
    });
    let doc = format!("The physical parameters are `params`, a [`{ty}`].");
    (
        quote!(, #params: #ty),
        quote!(#(#checks)*),
        quote!(params: #params,),
        quote!(#[doc = ""] #[doc = #doc]),
    )
}

/// What a control method is computed from.
#[derive(Clone, Copy, PartialEq)]
enum Measured {
    /// The state ξ: x = ξ − ξd is formed inside.
    State,
    /// The error x itself: ρα and α come from x without cancellation; ξ = x + ξd is
    /// formed only for the vector fields.
    Error,
    /// The error with x* scaled into range (`controller_core::small_error`): the law's
    /// parts S and D too, and u put back together at the true ρα.
    RescaledError,
}

/// The inputs of a control method: the measured vector, the target, the gains.
fn control_inputs(law: &Derivation, measured: Measured, input: &Ident) -> Inputs {
    let scalar = law.system.scalar;
    match measured {
        Measured::State => state_and_parameters(law, input, scalar),
        Measured::Error | Measured::RescaledError => {
            let mut inputs = components(law.error_vars, "x", &quote!(#input));
            let parameters = state_and_parameters(law, input, scalar).0;
            inputs.extend(parameters.into_iter().skip(3));
            Inputs(inputs)
        }
    }
}

/// A control method's code in two stages: the polar coordinates and the vectors the
/// feasibility checks test, then `law_roots` (computed only once the checks pass), in an
/// emitter that knows the inputs, the controller constants and the method's groups.
fn stages<'a>(
    law: &'a Derivation,
    measured: Measured,
    inputs: &Inputs,
    math: &'a MathPath,
    law_roots: &[ExprId],
) -> (Emitter<'a>, Emitted, Emitted) {
    let mut emitter = Emitter::new(&law.system.arena, math);
    emitter.scalar(law.system.scalar);
    // the angles themselves are needed only to report an infeasible state: Ω and Ω′ are
    // tested on the vectors x* and g*2, without an atan2
    let roots = match measured {
        Measured::State => &law.from_state,
        Measured::Error | Measured::RescaledError => &law.from_error,
    };
    inputs.define(&mut emitter);
    define_constants(law, &mut emitter);
    emitter.share(&roots.groups);
    let polar = emitter.emit_before(&roots.polar, law_roots);
    for (id, name) in roots.polar.iter().zip(POLAR_NAMES.map(local)) {
        emitter.define(*id, quote!(#name));
    }
    let cos_m = local("cos_m");
    emitter.define(law.parts.cos_m, quote!(#cos_m));
    let law_code = emitter.emit(law_roots);
    (emitter, polar, law_code)
}

/// `control(xi)` or `control_from_error(x)`: the polar coordinates, the feasibility
/// checks, then u1 (31), u2 (27); and the operation count of u1 and u2.
fn control(law: &Derivation, measured: Measured) -> (TokenStream, OpCount) {
    let xi = local(match measured {
        Measured::State => "xi",
        Measured::Error | Measured::RescaledError => "x",
    });
    let scalar = law.system.scalar;
    let ty = scalar.ident();
    let math = match scalar {
        Scalar::F64 => MathPath::default(),
        Scalar::F32 => MathPath(quote!(::controller_core::math::f32)),
    };
    let path = &math.0;
    let inputs = control_inputs(law, measured, &xi);
    let mut stage2 = match measured {
        Measured::State => law.from_state.law.to_vec(),
        Measured::Error | Measured::RescaledError => law.from_error.law.to_vec(),
    };
    if measured == Measured::RescaledError {
        stage2.extend(law.small_error);
    }
    let (emitter, polar, law_code) = stages(law, measured, &inputs, &math, &stage2);
    let lets = inputs.lets(&emitter, scalar);
    // the law as SymPy counts it: u1 and u2, without the values only the checks use
    let (_, polar_part, law_part) = stages(law, measured, &inputs, &math, &stage2[..2]);
    let count = polar_part.count + law_part.count;
    let names = POLAR_NAMES.map(local);
    let [rho_alpha, _, cos_beta_alpha, x2, x3, g22, g23] = &names;
    let cos_m = local("cos_m");
    let (polar_bindings, polar_values) = (&polar.bindings, &polar.outputs);
    let (law_bindings, law_values) = (&law_code.bindings, &law_code.outputs);
    let mut law_names: Vec<Ident> = ["u1", "u2", "h1_g11", "gamma_dbeta"].map(local).to_vec();
    let [u1, u2, h1_g11, gamma_dbeta] = ["u1", "u2", "h1_g11", "gamma_dbeta"].map(local);
    let error = quote!(::controller_core::ControlError);
    let feasibility = quote!(::controller_core::feasibility);
    let small_error = quote!(::controller_core::small_error);
    let rescaled = local("rescaled");
    let zero = quote!(::controller_core::Control { u1: 0.0, u2: 0.0 });
    let (signature, doc, prelude, finish) = match measured {
        Measured::State => (
            quote!(pub fn control(&self, #xi: &[#ty; 3])),
            "The control u2 (eq. 27), u1 (eq. 31) at the state `xi` (ξ); u = 0 at the \
             target itself.",
            quote! {
                if #xi.iter().zip(&self.target).all(|(&v, &t)| f64::from(v) == t) {
                    return Ok(#zero);
                }
            },
            quote!(#feasibility::control(#u1, #u2, #h1_g11, #gamma_dbeta)),
        ),
        Measured::Error => (
            quote!(pub fn control_from_error(&self, #xi: &[#ty; 3])),
            "The control u2 (eq. 27), u1 (eq. 31) at the error `x` = ξ − ξd, with ρα and α \
             computed from x itself: no cancellation when x is small, no underflow when x* \
             is too small to square, the local law (49) once x* is subnormal \
             (`controller_core::small_error`), and u = 0 at x = 0.",
            {
                let local = match scalar {
                    Scalar::F64 => quote! {
                        let xi = [0, 1, 2].map(|i| #xi[i] + self.target[i]);
                        return ::controller_core::hybrid::local_law(self.gains.k1, self.g1(&xi)[0], #xi[0]);
                    },
                    Scalar::F32 => quote! {
                        let xi = [0, 1, 2].map(|i| f64::from(#xi[i]) + self.target[i]);
                        return ::controller_core::hybrid::local_law(
                            self.gains.k1,
                            self.g1(&xi)[0],
                            f64::from(#xi[0]),
                        )
                        .map(|c| ::controller_core::Control { u1: c.u1 as f32, u2: c.u2 as f32 });
                    },
                };
                quote! {
                    if #small_error::is_equilibrium(#xi) {
                        return Ok(#zero);
                    }
                    // x* subnormal: its direction is rounding noise, the law its limit (49)
                    if #small_error::direction_lost(#xi) {
                        #local
                    }
                    if let Some(#rescaled) = #small_error::rescale(#xi) {
                        return self.control_from_rescaled_error(&#rescaled);
                    }
                }
            },
            quote!(#feasibility::control(#u1, #u2, #h1_g11, #gamma_dbeta)),
        ),
        Measured::RescaledError => {
            let [steering, drift] = ["steering", "drift"].map(local);
            law_names.extend([steering.clone(), drift.clone()]);
            (
                quote!(fn control_from_rescaled_error(
                    &self,
                    #rescaled: &#small_error::Rescaled<#ty>,
                )),
                "The control at an error whose x* is too small to square, from the law at \
                 its rescaled `x` (`controller_core::small_error`): u2 (27) scaled back, \
                 u1 (31) = S − D u2.",
                quote!(let #xi = &#rescaled.x;),
                quote! {
                    let (#u1, #u2) = #small_error::combine(#rescaled.factor, #u2, #steering, #drift);
                    #feasibility::control(#u1, #u2, #h1_g11, #gamma_dbeta)
                },
            )
        }
    };
    let code = quote! {
        #[doc = #doc]
        ///
        /// # Errors
        ///
        /// A non-finite state, ρα = 0, β ∉ Ω, α in neither Ω nor Ω′, h1 g11 = 0,
        /// ∂γ/∂β = 0, or a non-finite result: never a NaN in place of a control.
        #[inline]
        #signature
            -> ::core::result::Result<::controller_core::Control<#ty>, #error>
        {
            #prelude
            #feasibility::state(#xi)?;
            #lets
            #(#polar_bindings)*
            #(let #names: #ty = #polar_values;)*
            #feasibility::polar(&Self::OMEGA_DIRECTIONS, Self::OMEGA, #rho_alpha, [#g22, #g23], [#x2, #x3])?;
            let #cos_m: #ty = #path::powi(#cos_beta_alpha, self.gains.m as i32);
            #(#law_bindings)*
            #(let #law_names: #ty = #law_values;)*
            #finish
        }
    };
    (code, count)
}

/// The bodies of the trait's `control` and `control_from_error`: the inherent methods,
/// through `f32` where the controller computes in it.
fn trait_control(law: &Derivation, name: &Ident) -> (TokenStream, TokenStream) {
    match law.system.scalar {
        Scalar::F64 => (
            quote!(#name::control(self, xi)),
            quote!(#name::control_from_error(self, x)),
        ),
        Scalar::F32 => {
            let widen = quote!(|c| ::controller_core::Control {
                u1: f64::from(c.u1),
                u2: f64::from(c.u2)
            });
            (
                quote!(#name::control(self, &xi.map(|v| v as f32)).map(#widen)),
                quote!(#name::control_from_error(self, &x.map(|v| v as f32)).map(#widen)),
            )
        }
    }
}

/// The other methods: polar coordinates, vector fields, h1, h2, γ and its partials.
fn accessors(law: &Derivation, name: &Ident) -> TokenStream {
    let xi = local("xi");
    let parts = &law.parts;
    let system = &law.system;
    let state = |roots: &[ExprId], wrap: &dyn Fn(Vec<TokenStream>) -> TokenStream| {
        body(
            law,
            &state_and_parameters(law, &xi, Scalar::F64),
            roots,
            wrap,
        )
    };
    let array = |out: Vec<TokenStream>| {
        // bound first: an array literal of long expressions trips `possible_missing_comma`
        let names: Vec<Ident> = (0..out.len())
            .map(|i| format_ident!("g2_{}", i, span = Span::mixed_site()))
            .collect();
        quote!(#(let #names: f64 = #out;)* [#(#names),*])
    };
    let params_accessor = (!system.params.is_empty()).then(|| {
        let ty = params_name(name);
        quote! {
            /// The physical parameters.
            pub fn params(&self) -> #ty { self.params }
        }
    });
    let polar = state(
        &[parts.rho_alpha, parts.alpha, parts.rho_beta, parts.beta],
        &|out| {
            let [rho_alpha, alpha, rho_beta, beta] =
                <[TokenStream; 4]>::try_from(out).expect("four outputs");
            quote!(::controller_core::Polar { rho_alpha: #rho_alpha, alpha: #alpha, rho_beta: #rho_beta, beta: #beta })
        },
    );
    let g1 = state(&[system.g11], &|out| {
        let g11 = &out[0];
        quote!([#g11, 0.0, 0.0])
    });
    let g2 = state(&system.g2, &array);
    let derived = state(
        &[
            parts.h1,
            parts.h2,
            parts.lie_bracket[0],
            parts.lie_bracket[1],
            parts.lie_bracket[2],
        ],
        &|out| {
            // bound first: an array literal of long expressions trips `possible_missing_comma`
            let names = ["h1", "h2", "bracket_1", "bracket_2", "bracket_3"]
                .map(|name| Ident::new(name, Span::mixed_site()));
            let [h1, h2, b1, b2, b3] = &names;
            quote! {
                #(let #names: f64 = #out;)*
                ::controller_core::Derived { h1: #h1, h2: #h2, lie_bracket: [#b1, #b2, #b3] }
            }
        },
    );
    let design = design_function(law);
    quote! {
        /// The polar coordinates ρα, α, ρβ, β of the state `xi` (eqs. 6–11).
        pub fn polar(&self, #xi: &[f64; 3]) -> ::controller_core::Polar { #polar }
        /// The vector field g1 at ξ.
        pub fn g1(&self, #xi: &[f64; 3]) -> [f64; 3] { #g1 }
        /// The vector field g2 at ξ.
        pub fn g2(&self, #xi: &[f64; 3]) -> [f64; 3] { #g2 }
        /// h1 (eq. 14), h2 (eq. 15) and the Lie bracket [g1, g2] = (∂g2/∂ξ) g1 − (∂g1/∂ξ) g2
        /// at ξ: with g1, g2 the bracket spans R³ where h1 ≠ 0 (det[g1, g2, [g1, g2]] =
        /// g11² ρβ² h1).
        pub fn derived(&self, #xi: &[f64; 3]) -> ::controller_core::Derived { #derived }
        /// The target ξd.
        pub fn target(&self) -> [f64; 3] { self.target }
        /// The gains.
        pub fn gains(&self) -> ::controller_core::Gains { self.gains }
        /// β0 = arg g*2(ξd).
        pub fn beta0(&self) -> f64 { self.beta0 }
        #params_accessor
        #design
    }
}

/// `design(alpha, beta)`: γ, ∂γ/∂α, ∂γ/∂β and s/γ, one straight-line body.
fn design_function(law: &Derivation) -> TokenStream {
    let (alpha, beta) = (local("alpha"), local("beta"));
    let mut inputs = vec![
        (law.system.alpha, alpha.clone(), None),
        (law.system.beta, beta.clone(), None),
    ];
    inputs.extend(physical_parameters(law, &quote!(self.params)));
    let parts = &law.parts;
    let roots = [
        law.system.gamma,
        parts.gamma_dalpha,
        parts.gamma_dbeta,
        parts.sin_over_gamma,
    ];
    let code = body(law, &Inputs(inputs), &roots, |out| {
        let [gamma, dalpha, dbeta, sin_over_gamma] =
            <[TokenStream; 4]>::try_from(out).expect("four outputs");
        quote!(::controller_core::Design {
            gamma: #gamma,
            gamma_dalpha: #dalpha,
            gamma_dbeta: #dbeta,
            sin_over_gamma: #sin_over_gamma,
        })
    });
    quote! {
        /// The design function γ(α, β), its partials ∂γ/∂α and ∂γ/∂β, and
        /// sin(β − α)/γ(α, β) continued by its limit across γ = 0 (assumption A8).
        pub fn design(&self, #alpha: f64, #beta: f64) -> ::controller_core::Design { #code }
    }
}
