//! A system declared at run time: the `polar_controller!` language read from text, its law
//! derived and evaluated by the expression engine's interpreter, so a new system can be
//! explored without recompiling (`polar simulate --spec FILE`).

pub use controller_codegen::interpret::Interpreter;
use controller_codegen::interpret::LawValues;
use controller_core::angle::{Directions, Omega};
use controller_core::conditions::certify::Certificate;
use controller_core::conditions::{run_with_certificate, Condition, Region, Report, Violation};
use controller_core::number::Number;
use controller_core::{feasibility, hybrid, small_error};
use controller_core::{AngleQuantities, Enclosed, StateQuantities};
use controller_core::{
    ConfigError, Control, ControlError, ControlledSystem, Derived, Design, Gains, Polar,
    PolarSystem,
};

use crate::error::{BuildError, CheckError, Diagnostic, ReadError};

/// Reads a declaration: the body of a `polar_controller!` block, as in a `.polar` file.
/// Every mistake is reported, one per line, as `origin:line:column: message`.
///
/// # Errors
///
/// Text that is not a declaration, or a declaration the macro would reject.
pub fn parse(text: &str, origin: &str) -> Result<Interpreter, ReadError> {
    crate::nesting::on_deep_stack(|| read(text, origin, Interpreter::new))
}

/// The declaration in `text` exported as C99 (`polar export --lang c`): `<name>.h` and
/// `<name>.c`, the same law from the same schedule as the macro's Rust.
///
/// # Errors
///
/// As [`parse`].
pub fn export_c(text: &str, origin: &str) -> Result<controller_codegen::CExport, ReadError> {
    crate::nesting::on_deep_stack(|| read(text, origin, controller_codegen::export_c))
}

/// The law derived from the declaration in `text`, as Markdown: h1, h2, the partials of
/// γ and the law (27), (31), with their operation counts, as the generated struct's
/// documentation prints them.
///
/// # Errors
///
/// As [`parse`].
pub fn describe(text: &str, origin: &str) -> Result<String, ReadError> {
    crate::nesting::on_deep_stack(|| read(text, origin, controller_codegen::describe))
}

/// The Rust that `polar_controller! { text }` expands to, formatted.
///
/// # Errors
///
/// As [`parse`].
pub fn expand_rust(text: &str, origin: &str) -> Result<String, ReadError> {
    crate::nesting::on_deep_stack(|| {
        read(text, origin, |tokens| {
            let items = controller_codegen::try_expand(tokens)?;
            Ok(prettyplease::unparse(&syn::parse2::<syn::File>(items)?))
        })
    })
}

/// `text` as tokens, given to `stage`; its errors at `origin:line:column`.
fn read<T>(
    text: &str,
    origin: &str,
    stage: impl FnOnce(proc_macro2::TokenStream) -> syn::Result<T>,
) -> Result<T, ReadError> {
    let at = |span: proc_macro2::Span, message: String| {
        let start = span.start();
        Diagnostic {
            origin: origin.to_owned(),
            line: start.line,
            column: start.column + 1,
            message,
        }
    };
    let unreadable =
        crate::nesting::unbalanced(text, origin).or_else(|| crate::nesting::too_deep(text, origin));
    if let Some(diagnostic) = unreadable {
        return Err(ReadError::Tokens(diagnostic));
    }
    let tokens: proc_macro2::TokenStream =
        text.parse().map_err(|error: proc_macro2::LexError| {
            ReadError::Tokens(at(error.span(), error.to_string()))
        })?;
    stage(tokens).map_err(|errors| {
        let diagnostics = errors.into_iter().map(|e| at(e.span(), e.to_string()));
        ReadError::Declaration(diagnostics.collect())
    })
}

/// A condition and what checking it gave: a report per region, or the violation.
pub type Outcome = (Condition, Result<Vec<Report>, Violation>);

/// Every condition the macro's generated tests check, on a declaration read at run time:
/// at its `check` target with the paper's gains and its `check` parameter values, on its
/// `check` regions. One outcome per [`Condition`], in the order of the generated tests.
///
/// # Errors
///
/// A declaration without a `check` block, or whose `check` target is infeasible.
pub fn check(law: Interpreter) -> Result<Vec<Outcome>, CheckError> {
    certify(law).map(|(outcomes, _)| outcomes)
}

/// [`check`], with the certificate of the conditions proved (`polar check --certificate`).
///
/// # Errors
///
/// As [`check`].
pub fn certify(law: Interpreter) -> Result<(Vec<Outcome>, Certificate), CheckError> {
    let (system, regions) = checked_system(law)?;
    let mut certificate = Certificate {
        system: system.name().to_owned(),
        conditions: Vec::new(),
    };
    let outcomes = Condition::ALL
        .iter()
        .map(|&condition| {
            let outcome = run_with_certificate(condition, &system, &regions);
            let outcome = outcome.map(|(reports, entries)| {
                certificate.conditions.extend(entries);
                reports
            });
            (condition, outcome)
        })
        .collect();
    Ok((outcomes, certificate))
}

/// Re-checks `certificate` for the declaration `law` on its `check` regions: the number
/// of boxes verified, or why it does not hold.
///
/// # Errors
///
/// As [`check`] for the declaration; the certificate's failure as
/// [`CheckError::Certificate`].
pub fn verify(law: Interpreter, certificate: &Certificate) -> Result<usize, CheckError> {
    let (system, regions) = checked_system(law)?;
    controller_core::conditions::certify::verify(&system, &regions, certificate)
        .map_err(CheckError::Certificate)
}

/// The controller the checks run on, at the `check` target with the paper's gains and
/// the `check` parameters, and the `check` regions.
fn checked_system(mut law: Interpreter) -> Result<(Declared, Vec<Region>), CheckError> {
    let Some((target, boxes)) = law.check() else {
        let name = law.name().to_owned();
        return Err(CheckError::NoCheckBlock { name });
    };
    let regions: Vec<Region> = boxes.iter().map(|ranges| Region::new(*ranges)).collect();
    law.bind_check_params();
    let system = Declared::new(law, target, Gains::PAPER)?;
    Ok((system, regions))
}

/// A declared system with a target and gains: a [`PolarSystem`] whose law is interpreted,
/// with the same feasibility checks as the generated `control` and `control_from_error`.
pub struct Declared {
    law: Interpreter,
    /// The law compiled to machine code, where this host allows (else interpreted).
    compiled: Option<CompiledLaw>,
    name: String,
    target: [f64; 3],
    gains: Gains,
    beta0: f64,
    omega: Omega,
    directions: Directions,
}

impl Declared {
    /// The controller of `law` driving it to `target` with `gains`.
    ///
    /// # Errors
    ///
    /// As the generated `new`: a gain out of range, a non-finite target or parameter
    /// (unbound parameters are NaN: see [`Interpreter::bind_params`]), or β0 outside Ω.
    pub fn new(law: Interpreter, target: [f64; 3], gains: Gains) -> Result<Self, BuildError> {
        gains.validate()?;
        if let Some(index) = target.iter().position(|value| !value.is_finite()) {
            let value = target[index];
            return Err(ConfigError::NonFiniteTarget { index, value }.into());
        }
        let params = law.param_names().iter().zip(law.param_values());
        if let Some((name, &value)) = params.into_iter().find(|(_, value)| !value.is_finite()) {
            let name = name.clone();
            return Err(BuildError::NonFiniteParameter { name, value });
        }
        let omega = law.omega();
        let beta0 = law.beta0(&target);
        if !omega.contains(beta0) {
            return Err(ConfigError::Beta0OutsideOmega { beta0, omega }.into());
        }
        let name = law.name().to_owned();
        let compiled = CompiledLaw::new(&law, &target, &gains);
        Ok(Declared {
            law,
            compiled,
            name,
            target,
            gains,
            beta0,
            omega,
            directions: Directions::of(&omega),
        })
    }

    /// The same controller with its law interpreted, not compiled: the reference the
    /// compiled law is held to, and what a host the JIT does not support runs.
    ///
    /// # Errors
    ///
    /// As [`Declared::new`].
    pub fn interpreted(
        law: Interpreter,
        target: [f64; 3],
        gains: Gains,
    ) -> Result<Self, BuildError> {
        let mut system = Self::new(law, target, gains)?;
        system.compiled = None;
        Ok(system)
    }

    /// Whether the law runs as machine code compiled for this host.
    pub fn is_compiled(&self) -> bool {
        self.compiled.is_some()
    }
}

/// A declaration's law compiled by `controller_jit` for one target, gains and parameter
/// values, built in with the constants they give: the code reads ξ alone.
struct CompiledLaw {
    jit: controller_jit::Compiled,
}

impl CompiledLaw {
    /// The law of `law` at `target` with `gains`, compiled; `None` where the JIT cannot
    /// (an unsupported host).
    fn new(law: &Interpreter, target: &[f64; 3], gains: &Gains) -> Option<Self> {
        use controller_codegen::program::slot;
        let programs = law.programs();
        let first_constant = programs.first_constant();
        let mut inputs = vec![0.0; programs.control.inputs];
        inputs[slot::TARGET..slot::TARGET + 3].copy_from_slice(target);
        inputs[slot::K1] = gains.k1;
        inputs[slot::K2] = gains.k2;
        inputs[slot::C] = gains.c;
        inputs[slot::M] = f64::from(gains.m);
        inputs[slot::PARAMS..first_constant].copy_from_slice(law.param_values());
        // as the generated `new`: the constants once, from the target, gains, parameters
        let constants = programs.constants.eval(&inputs);
        inputs[first_constant..].copy_from_slice(&constants[1..]);
        let fixed: Vec<(u32, f64)> = (slot::TARGET..inputs.len())
            .map(|slot| (u32::try_from(slot).expect("few inputs"), inputs[slot]))
            .collect();
        let jit = controller_jit::Compiled::specialized(&programs.control, &fixed).ok()?;
        Some(CompiledLaw { jit })
    }

    /// The program's outputs at `xi`.
    fn run(&self, xi: &[f64; 3]) -> LawValues {
        let mut outputs = [0.0; 9];
        self.jit.run(xi, &mut outputs);
        LawValues::from_program(outputs)
    }
}

impl ControlledSystem for Declared {
    fn name(&self) -> &str {
        &self.name
    }

    fn target(&self) -> [f64; 3] {
        self.target
    }

    fn gains(&self) -> Gains {
        self.gains
    }

    fn g1(&self, xi: &[f64; 3]) -> [f64; 3] {
        self.law.fields(xi).g1
    }

    fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
        self.law.fields(xi).g2
    }

    /// The checks of the generated `control`, in its order, and the law, compiled or
    /// interpreted.
    fn control(&self, xi: &[f64; 3]) -> Result<Control, ControlError> {
        feasibility::state(xi)?;
        if xi == &self.target {
            return Ok(Control { u1: 0.0, u2: 0.0 });
        }
        let values = match &self.compiled {
            Some(compiled) => compiled.run(xi),
            None => self.law.control(xi, &self.target, &self.gains, self.beta0),
        };
        values.checked(&self.directions, self.omega)
    }

    /// As the generated `control_from_error`: the law with ρα and α from x itself, an x*
    /// too small to square scaled into range first, and u = 0 at x = 0.
    fn control_from_error(&self, x: &[f64; 3]) -> Result<Control, ControlError> {
        feasibility::state(x)?;
        if small_error::is_equilibrium(x) {
            return Ok(Control { u1: 0.0, u2: 0.0 });
        }
        // x* subnormal: its direction is rounding noise, the law its limit (49)
        if small_error::direction_lost(x) {
            let xi = [0, 1, 2].map(|i| x[i] + self.target[i]);
            return hybrid::local_law(self.gains.k1, self.g1(&xi)[0], x[0]);
        }
        let (target, gains) = (&self.target, &self.gains);
        match small_error::rescale(x) {
            None => self
                .law
                .control_from_error(x, target, gains, self.beta0)
                .checked(&self.directions, self.omega),
            Some(rescaled) => {
                let law =
                    self.law
                        .control_from_rescaled_error(&rescaled.x, target, gains, self.beta0);
                let mut values = law.values;
                (values.u1, values.u2) =
                    small_error::combine(rescaled.factor, values.u2, law.steering, law.drift);
                values.checked(&self.directions, self.omega)
            }
        }
    }
}

impl Enclosed for Declared {
    fn state_quantities<N: Number>(&self, xi: [N; 3]) -> StateQuantities<N> {
        self.law.state_quantities(xi)
    }

    fn angle_quantities<N: Number>(&self, alpha: N, beta: N) -> AngleQuantities<N> {
        self.law.angle_quantities(alpha, beta)
    }
}

impl PolarSystem for Declared {
    fn omega(&self) -> Omega {
        self.omega
    }

    fn beta0(&self) -> f64 {
        self.beta0
    }

    fn polar(&self, xi: &[f64; 3]) -> Polar {
        self.law.polar(xi, &self.target)
    }

    fn derived(&self, xi: &[f64; 3]) -> Derived {
        self.law.fields(xi).derived
    }

    fn design(&self, alpha: f64, beta: f64) -> Design {
        self.law.design(alpha, beta)
    }
}
