//! The law of a declaration evaluated at run time by the expression engine's interpreter,
//! without generating code: for exploring a system without recompiling, and as the
//! baseline the generated code is measured against.

use controller_core::angle::{Directions, Omega};
use controller_core::number::Number;
use controller_core::{
    feasibility, AngleQuantities, Control, ControlError, Derived, Design, Gains, Polar,
    StateQuantities,
};
use controller_symbolic::{ExprId, Tape};
use proc_macro2::TokenStream;

use crate::derive::Derivation;
use crate::lower::CheckRegion;
use crate::program::ControlPrograms;

/// A box of states: `(lo, hi)` for each component of ξ.
pub type Ranges = [(f64, f64); 3];

/// A declaration's law, flattened into interpreter tapes.
///
/// # Example
///
/// ```
/// use controller_codegen::interpret::Interpreter;
/// use controller_core::{angle::Directions, Gains};
///
/// let law = Interpreter::new(
///     "pub struct A { state: [xi1, xi2, xi3], g1: [1, 0, 0], g2: [0, 1, xi1],
///        gamma: |alpha, beta| tan(beta) - tan(alpha), omega: (-PI / 2, PI / 2) }"
///         .parse()
///         .unwrap(),
/// )?;
/// let target = [3.0, 2.0, 4.0];
/// let beta0 = law.beta0(&target);
/// let values = law.control(&[1.0, 4.0, 6.0], &target, &Gains::PAPER, beta0);
/// let u = values.checked(&Directions::of(&law.omega()), law.omega())?;
/// assert!(u.u1.is_finite() && u.u2.is_finite());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Interpreter {
    /// The declared struct's name.
    name: String,
    /// ρα, α, ρβ, β from ξ and ξd.
    polar: Tape,
    /// g11, g2, h1, h2 and the Lie bracket from ξ.
    fields: Tape,
    /// γ, ∂γ/∂α, ∂γ/∂β and s/γ from α and β.
    design: Tape,
    /// `control`'s polar stage from ξ and ξd: ρα, ρβ, cos(β − α), x2, x3, g22, g23.
    state_polar: Tape,
    /// `control`'s law from ξ, ξd, the gains, β0 and cos^m: u1, u2, h1 g11, ∂γ/∂β.
    state_law: Tape,
    /// The same polar stage from the error x and ξd (`control_from_error`).
    error_polar: Tape,
    /// The same law from x.
    error_law: Tape,
    /// The same and u1's parts S, D, for an x* rescaled into range
    /// (`controller_core::small_error`).
    rescaled_error_law: Tape,
    /// β0 from ξd.
    beta0: Tape,
    /// The state quantities of the certified conditions, from ξ (over any number type).
    bounded_states: Tape,
    /// The angle quantities of the certified conditions, from α and β.
    bounded_angles: Tape,
    slots: Slots,
    /// The law as register programs, for a back end that compiles it.
    programs: ControlPrograms,
    symbols: usize,
    omega: Omega,
    check: Option<CheckRegion>,
    /// The declared parameters' names, in order, and the values bound to them (NaN until
    /// bound).
    param_names: Vec<String>,
    param_values: Vec<f64>,
}

/// Where each input sits in the environment.
struct Slots {
    state: [usize; 3],
    target: [usize; 3],
    gains: [usize; 3],
    beta0: usize,
    cos_m: usize,
    alpha: usize,
    beta: usize,
    error: [usize; 3],
    /// The declared parameters, in order.
    params: Vec<usize>,
}

impl Interpreter {
    /// Parses, checks and derives the declaration `input` (the body of a
    /// `polar_controller!` block), reporting every mistake as the macro would.
    pub fn new(input: TokenStream) -> syn::Result<Self> {
        let declaration: crate::ast::Declaration = syn::parse2(input)?;
        let law = crate::pipeline::derive_law(&declaration)?;
        Ok(Self::from_law(declaration.name.to_string(), &law))
    }

    fn from_law(name: String, law: &Derivation) -> Self {
        let arena = &law.system.arena;
        let parts = &law.parts;
        let slot = |id: ExprId| arena.as_var(id).expect("a variable").index();
        let system = &law.system;
        let polar = [parts.rho_alpha, parts.alpha, parts.rho_beta, parts.beta];
        let fields = [
            [system.g11].as_slice(),
            &system.g2,
            &[parts.h1, parts.h2],
            &parts.lie_bracket,
        ]
        .concat();
        let design = [
            system.gamma,
            parts.gamma_dalpha,
            parts.gamma_dbeta,
            parts.sin_over_gamma,
        ];
        Interpreter {
            name,
            bounded_states: Tape::new(arena, &law.bounded_state_roots()),
            bounded_angles: Tape::new(arena, &law.bounded_angle_roots()),
            polar: Tape::new(arena, &polar),
            fields: Tape::new(arena, &fields),
            design: Tape::new(arena, &design),
            state_polar: Tape::new(arena, &law.from_state.polar),
            state_law: Tape::new(arena, &law.from_state.law),
            error_polar: Tape::new(arena, &law.from_error.polar),
            error_law: Tape::new(arena, &law.from_error.law),
            rescaled_error_law: Tape::new(
                arena,
                &[law.from_error.law.as_slice(), &law.small_error].concat(),
            ),
            beta0: Tape::new(arena, &[parts.beta0_at_target]),
            slots: Slots {
                state: law.system.state.map(slot),
                target: law.system.target.map(slot),
                gains: [parts.k1, parts.k2, parts.c].map(slot),
                beta0: slot(parts.beta0),
                cos_m: slot(parts.cos_m),
                alpha: slot(system.alpha),
                beta: slot(system.beta),
                error: law.error_vars.map(slot),
                params: system.params.iter().map(|(_, var)| slot(*var)).collect(),
            },
            programs: crate::program::programs(law),
            symbols: arena.symbol_count(),
            omega: law.system.omega,
            check: law.system.check.clone(),
            param_names: system.params.iter().map(|(name, _)| name.clone()).collect(),
            param_values: vec![f64::NAN; system.params.len()],
        }
    }

    /// The law as register programs, from the schedule the macro emits: what a JIT
    /// compiles (the inputs in [`slot`](crate::program::slot)'s layout).
    pub fn programs(&self) -> &ControlPrograms {
        &self.programs
    }

    /// The name of the declared struct.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The arc Ω = (lo, hi) of the declaration (through ±π when lo > hi).
    pub fn omega(&self) -> Omega {
        self.omega
    }

    /// The declaration's `check` block, if any: the target and the boxes of states, each
    /// `(lo, hi)` per component, on which its conditions are to be checked.
    pub fn check(&self) -> Option<([f64; 3], &[Ranges])> {
        let check = self.check.as_ref()?;
        Some((check.target, &check.regions))
    }

    /// The declared parameters' names, in declaration order.
    pub fn param_names(&self) -> &[String] {
        &self.param_names
    }

    /// The values bound to the parameters, in declaration order (NaN where unbound).
    pub fn param_values(&self) -> &[f64] {
        &self.param_values
    }

    /// Binds a value to each declared parameter, by name.
    ///
    /// # Errors
    ///
    /// A name the declaration does not declare, or a declared one left without a value:
    /// the message says which.
    pub fn bind_params(&mut self, values: &[(&str, f64)]) -> Result<(), String> {
        let declared = || {
            let names: Vec<String> = self.param_names.iter().map(|n| format!("`{n}`")).collect();
            if names.is_empty() {
                "none".to_owned()
            } else {
                names.join(", ")
            }
        };
        if let Some((unknown, _)) = values
            .iter()
            .find(|(name, _)| !self.param_names.iter().any(|n| n == name))
        {
            return Err(format!(
                "`{}` declares no parameter `{unknown}`; its parameters: {}",
                self.name,
                declared()
            ));
        }
        let mut bound = Vec::with_capacity(self.param_names.len());
        for name in &self.param_names {
            match values.iter().find(|(given, _)| given == name) {
                Some(&(_, value)) => bound.push(value),
                None => {
                    return Err(format!(
                        "the parameter `{name}` of `{}` has no value",
                        self.name
                    ))
                }
            }
        }
        self.param_values = bound;
        Ok(())
    }

    /// Binds the `check` block's parameter values (every declared parameter has one, the
    /// lowering checked that); returns false, binding nothing, without a `check` block.
    pub fn bind_check_params(&mut self) -> bool {
        match &self.check {
            Some(check) => {
                self.param_values.clone_from(&check.params);
                true
            }
            None => false,
        }
    }

    /// β0 = arg g*2 at the target ξd.
    pub fn beta0(&self, target: &[f64; 3]) -> f64 {
        let mut env = self.with_params();
        for (slot, value) in self.slots.target.iter().zip(target) {
            env[*slot] = *value;
        }
        self.beta0.eval(&env)[0]
    }

    /// The vector fields and the [`Derived`] quantities at ξ (the target does not enter
    /// them; the parameters as bound).
    pub fn fields(&self, xi: &[f64; 3]) -> Fields {
        let out = self
            .fields
            .eval(&self.environment(xi, &[0.0; 3], &Gains::PAPER, 0.0));
        Fields {
            g1: [out[0], 0.0, 0.0],
            g2: [out[1], out[2], out[3]],
            derived: Derived {
                h1: out[4],
                h2: out[5],
                lie_bracket: [out[6], out[7], out[8]],
            },
        }
    }

    /// γ, its partials and s/γ at the angles α, β.
    pub fn design(&self, alpha: f64, beta: f64) -> Design {
        let mut env = self.with_params();
        env[self.slots.alpha] = alpha;
        env[self.slots.beta] = beta;
        let out = self.design.eval(&env);
        Design {
            gamma: out[0],
            gamma_dalpha: out[1],
            gamma_dbeta: out[2],
            sin_over_gamma: out[3],
        }
    }

    /// The quantities of the certified conditions at ξ, over any number type (the
    /// parameters as bound, constants).
    pub fn state_quantities<N: Number>(&self, xi: [N; 3]) -> StateQuantities<N> {
        let mut env = self.constants_env();
        for (slot, value) in self.slots.state.iter().zip(xi) {
            env[*slot] = value;
        }
        let q = self.bounded_states.eval(&env);
        StateQuantities {
            g11: q[0],
            g2: [q[1], q[2], q[3]],
            h1: q[4],
            h2: q[5],
            lie_bracket_det: q[6],
            g_star_dxi1: [q[7], q[8]],
        }
    }

    /// The quantities of the certified conditions at (α, β), over any number type.
    pub fn angle_quantities<N: Number>(&self, alpha: N, beta: N) -> AngleQuantities<N> {
        let mut env = self.constants_env();
        env[self.slots.alpha] = alpha;
        env[self.slots.beta] = beta;
        let q = self.bounded_angles.eval(&env);
        AngleQuantities {
            gamma: q[0],
            gamma_dalpha: q[1],
            gamma_dbeta: q[2],
            gamma_second: [q[3], q[4], q[5]],
        }
    }

    /// An environment over `N`: the parameters' values as constants, every other input 0.
    fn constants_env<N: Number>(&self) -> Vec<N> {
        self.with_params().into_iter().map(N::constant).collect()
    }

    /// The polar coordinates of ξ (eqs. 6–11) about the target ξd.
    pub fn polar(&self, xi: &[f64; 3], target: &[f64; 3]) -> Polar {
        let out = self
            .polar
            .eval(&self.environment(xi, target, &Gains::PAPER, 0.0));
        Polar {
            rho_alpha: out[0],
            alpha: out[1],
            rho_beta: out[2],
            beta: out[3],
        }
    }

    /// The law at ξ for the target ξd, the gains and β0, with what the generated
    /// `control` checks before it returns it, unchecked: [`LawValues::checked`] checks.
    pub fn control(
        &self,
        xi: &[f64; 3],
        target: &[f64; 3],
        gains: &Gains,
        beta0: f64,
    ) -> LawValues {
        let env = self.environment(xi, target, gains, beta0);
        let (polar, law) = self.eval_method(&self.state_polar, &self.state_law, env, gains);
        LawValues::new(&polar, &law)
    }

    /// The same from the error x = ξ − ξd itself, with no cancellation.
    pub fn control_from_error(
        &self,
        x: &[f64; 3],
        target: &[f64; 3],
        gains: &Gains,
        beta0: f64,
    ) -> LawValues {
        let env = self.error_environment(x, target, gains, beta0);
        let (polar, law) = self.eval_method(&self.error_polar, &self.error_law, env, gains);
        LawValues::new(&polar, &law)
    }

    /// [`control_from_error`](Self::control_from_error) at an x* rescaled into range,
    /// with u1's parts S and D (u1 = S − D u2, `controller_core::small_error`).
    pub fn control_from_rescaled_error(
        &self,
        x: &[f64; 3],
        target: &[f64; 3],
        gains: &Gains,
        beta0: f64,
    ) -> RescaledLaw {
        let env = self.error_environment(x, target, gains, beta0);
        let (polar, law) =
            self.eval_method(&self.error_polar, &self.rescaled_error_law, env, gains);
        RescaledLaw {
            values: LawValues::new(&polar, &law),
            steering: law[4],
            drift: law[5],
        }
    }

    /// A control method's two stages: its polar stage, cos^m(β − α), then its law.
    fn eval_method(
        &self,
        polar: &Tape,
        law: &Tape,
        mut env: Vec<f64>,
        gains: &Gains,
    ) -> (Vec<f64>, Vec<f64>) {
        let polar = polar.eval(&env);
        env[self.slots.cos_m] = polar[2].powi(gains.m as i32);
        let law = law.eval(&env);
        (polar, law)
    }

    /// The environment of the law at the error x.
    fn error_environment(
        &self,
        x: &[f64; 3],
        target: &[f64; 3],
        gains: &Gains,
        beta0: f64,
    ) -> Vec<f64> {
        let mut env = self.environment(&[0.0; 3], target, gains, beta0);
        for (slot, value) in self.slots.error.iter().zip(x) {
            env[*slot] = *value;
        }
        env
    }

    fn environment(&self, xi: &[f64; 3], target: &[f64; 3], gains: &Gains, beta0: f64) -> Vec<f64> {
        let mut env = self.with_params();
        for i in 0..3 {
            env[self.slots.state[i]] = xi[i];
            env[self.slots.target[i]] = target[i];
        }
        for (slot, value) in self.slots.gains.iter().zip([gains.k1, gains.k2, gains.c]) {
            env[*slot] = value;
        }
        env[self.slots.beta0] = beta0;
        env
    }

    /// An environment with the parameters' values bound, every other input 0.
    fn with_params(&self) -> Vec<f64> {
        let mut env = vec![0.0; self.symbols];
        for (slot, value) in self.slots.params.iter().zip(&self.param_values) {
            env[*slot] = *value;
        }
        env
    }
}

/// The vector fields g1 = [g11, 0, 0], g2 and the [`Derived`] quantities at one ξ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fields {
    /// g1(ξ).
    pub g1: [f64; 3],
    /// g2(ξ).
    pub g2: [f64; 3],
    /// h1, h2 and the Lie bracket at ξ.
    pub derived: Derived,
}

/// What a control method computes, by name: the values its feasibility checks test and
/// the law u1 (31), u2 (27), before the checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawValues {
    /// ρα.
    pub rho_alpha: f64,
    /// g*2 = (g22, g23), whose argument is β.
    pub g_star2: [f64; 2],
    /// x* = (x2, x3), whose argument is α.
    pub x_star: [f64; 2],
    /// u1 (eq. 31).
    pub u1: f64,
    /// u2 (eq. 27).
    pub u2: f64,
    /// h1 g11, the gain of u1 in β̇ (eq. 13).
    pub h1_g11: f64,
    /// ∂γ/∂β at the state's angles.
    pub gamma_dbeta: f64,
}

impl LawValues {
    /// From a method's polar stage `[ρα, ρβ, cos(β − α), x2, x3, g22, g23]` and law
    /// `[u1, u2, h1 g11, ∂γ/∂β, ..]`.
    fn new(polar: &[f64], law: &[f64]) -> Self {
        LawValues {
            rho_alpha: polar[0],
            x_star: [polar[3], polar[4]],
            g_star2: [polar[5], polar[6]],
            u1: law[0],
            u2: law[1],
            h1_g11: law[2],
            gamma_dbeta: law[3],
        }
    }

    /// From the outputs of the compiled control program, in
    /// [`CONTROL_OUTPUTS`](crate::program::CONTROL_OUTPUTS)'s order.
    pub fn from_program(
        [rho_alpha, g22, g23, x2, x3, u1, u2, h1_g11, gamma_dbeta]: [f64; 9],
    ) -> Self {
        LawValues {
            rho_alpha,
            g_star2: [g22, g23],
            x_star: [x2, x3],
            u1,
            u2,
            h1_g11,
            gamma_dbeta,
        }
    }

    /// The checks of the generated `control`, in its order, then the control.
    ///
    /// # Errors
    ///
    /// ρα = 0, β ∉ Ω, α in neither Ω nor Ω′, h1 g11 = 0, ∂γ/∂β = 0 or a non-finite
    /// control.
    pub fn checked(&self, directions: &Directions, omega: Omega) -> Result<Control, ControlError> {
        feasibility::polar(directions, omega, self.rho_alpha, self.g_star2, self.x_star)?;
        feasibility::control(self.u1, self.u2, self.h1_g11, self.gamma_dbeta)
    }
}

/// The law at a rescaled error: its values and u1's parts, u1 = S − D u2
/// (`controller_core::small_error`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RescaledLaw {
    /// The law's values at the rescaled x.
    pub values: LawValues,
    /// S, the steering part of u1.
    pub steering: f64,
    /// D, the factor of u2 in u1.
    pub drift: f64,
}
