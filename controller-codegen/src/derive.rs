//! Derivation: from g1, g2 and γ to the polar coordinates, h1, h2, the partials of γ and
//! the control law (27), (31), all in closed form.

use controller_symbolic::{common_operands, ExprId, Func, Func2, OpCount, Symbol};

use crate::constants::controller_constants;

use crate::lower::System;

/// Where |sin(β − α)| falls below this (and γ is as small as the line γ = 0 makes it), s/γ
/// is evaluated by its series about that line instead of as a quotient (see
/// [`sin_over_gamma`]). At this distance the quotient loses about 4 digits to rounding
/// and the series' truncation error is of order 1e-12: both are good to ~1e-11.
pub(crate) const SINGULAR_GUARD: f64 = 1e-4;

/// A system with its derived law; every quantity a node of the system's arena.
pub(crate) struct Derivation {
    pub(crate) system: System,
    pub(crate) parts: Quantities,
    pub(crate) control: ControlLaw,
    /// What `control` computes from ξ.
    pub(crate) from_state: MethodRoots,
    /// What `control_from_error` computes from x: the same with ξ = x + ξd substituted,
    /// so every x = ξ − ξd in the law cancels symbolically to x itself.
    pub(crate) from_error: MethodRoots,
    /// The error variables x1, x2, x3 of `from_error`.
    pub(crate) error_vars: [ExprId; 3],
    /// u1's parts (31) = S − D u2 in x, for an error too small to square: S, the
    /// steering over h1 g11 (no ρα in it), and D = (h2 + h1 g21)/(h1 g11).
    pub(crate) small_error: [ExprId; 2],
    /// What both compute from the target and the gains alone: computed once, by `new`.
    pub(crate) constants: Vec<ExprId>,
    /// The further quantities the certified conditions bound.
    pub(crate) bounded: Bounded,
}

/// Quantities the certified conditions bound beyond [`Quantities`].
pub(crate) struct Bounded {
    /// det[g1, g2, [g1, g2]] = g11 (g22 [g1, g2]₃ − g23 [g1, g2]₂), in ξ (rank).
    pub(crate) lie_bracket_det: ExprId,
    /// ∂g*2/∂ξ1 = (∂g22/∂ξ1, ∂g23/∂ξ1), in ξ (A4).
    pub(crate) g_star_dxi1: [ExprId; 2],
    /// ∂²γ/∂α², ∂²γ/∂α∂β, ∂²γ/∂β² (A10).
    pub(crate) gamma_second: [ExprId; 3],
}

impl Derivation {
    /// What `Enclosed::state_quantities` computes, in its order: g11, g21, g22, g23, h1,
    /// h2, det[g1, g2, [g1, g2]], ∂g22/∂ξ1, ∂g23/∂ξ1.
    pub(crate) fn bounded_state_roots(&self) -> [ExprId; 9] {
        let (system, parts, bounded) = (&self.system, &self.parts, &self.bounded);
        let [g21, g22, g23] = system.g2;
        let [d22, d23] = bounded.g_star_dxi1;
        [
            system.g11,
            g21,
            g22,
            g23,
            parts.h1,
            parts.h2,
            bounded.lie_bracket_det,
            d22,
            d23,
        ]
    }

    /// What `Enclosed::angle_quantities` computes, in its order: γ, ∂γ/∂α, ∂γ/∂β and the
    /// second partials ∂²γ/∂α², ∂²γ/∂α∂β, ∂²γ/∂β².
    pub(crate) fn bounded_angle_roots(&self) -> [ExprId; 6] {
        let [aa, ab, bb] = self.bounded.gamma_second;
        let parts = &self.parts;
        [
            self.system.gamma,
            parts.gamma_dalpha,
            parts.gamma_dbeta,
            aa,
            ab,
            bb,
        ]
    }
}

/// The quantities of [`Bounded`], from the system and its first partials of γ.
fn bounded(system: &mut System, parts: &Quantities) -> Bounded {
    let a = &mut system.arena;
    let xi1 = a.as_var(system.state[0]).expect("a variable");
    let [_, g22, g23] = system.g2;
    let [_, bracket2, bracket3] = parts.lie_bracket;
    let along = cross(a, [g22, g23], [bracket2, bracket3]);
    let lie_bracket_det = a.mul(system.g11, along);
    let g_star_dxi1 = [g22, g23].map(|g| a.diff(g, xi1));
    let alpha = a.as_var(system.alpha).expect("a variable");
    let beta = a.as_var(system.beta).expect("a variable");
    let gamma_second = [
        a.diff(parts.gamma_dalpha, alpha),
        a.diff(parts.gamma_dalpha, beta),
        a.diff(parts.gamma_dbeta, beta),
    ];
    Bounded {
        lie_bracket_det,
        g_star_dxi1,
        gamma_second,
    }
}

/// The names of a control method's polar stage, in the order of
/// [`MethodRoots::polar`]: the local names the Rust and C emitters give them.
pub(crate) const POLAR_NAMES: [&str; 7] = [
    "rho_alpha",
    "rho_beta",
    "cos_beta_alpha",
    "x2",
    "x3",
    "g22",
    "g23",
];

/// The roots a control method computes: first the polar coordinates and the vectors
/// the feasibility checks need, then the law.
pub(crate) struct MethodRoots {
    /// ρα, ρβ, cos(β − α), x2, x3, g22, g23: named by [`POLAR_NAMES`].
    pub(crate) polar: [ExprId; 7],
    /// u1, u2, h1 g11, ∂γ/∂β.
    pub(crate) law: [ExprId; 4],
    /// Sums and products of operands that several of its sums (products) share.
    pub(crate) groups: Vec<ExprId>,
}

impl MethodRoots {
    /// Every root: the polar stage, then the law.
    pub(crate) fn roots(&self) -> Vec<ExprId> {
        self.polar.iter().chain(&self.law).copied().collect()
    }
}

/// The quantities the law is built from.
pub(crate) struct Quantities {
    /// Run-time parameters: the gains, β0 and cos^m(β − α) (m is a run-time integer).
    pub(crate) k1: ExprId,
    pub(crate) k2: ExprId,
    pub(crate) c: ExprId,
    pub(crate) beta0: ExprId,
    pub(crate) cos_m: ExprId,
    /// ρα, ρβ as variables, for the documented form of the law.
    pub(crate) rho_alpha_var: ExprId,
    pub(crate) rho_beta_var: ExprId,
    /// The error x = ξ − ξd (eq. 54), component by component.
    pub(crate) error: [ExprId; 3],
    /// The polar representation in ξ (eqs. 6–11): ρα, α, ρβ, β and cos(β − α).
    pub(crate) rho_alpha: ExprId,
    pub(crate) alpha: ExprId,
    pub(crate) rho_beta: ExprId,
    pub(crate) beta: ExprId,
    pub(crate) cos_beta_alpha: ExprId,
    /// β0 = arg g*2(ξd), in the target variables.
    pub(crate) beta0_at_target: ExprId,
    /// h1 (eq. 14) and h2 (eq. 15), in ξ.
    pub(crate) h1: ExprId,
    pub(crate) h2: ExprId,
    /// The Lie bracket [g1, g2] = (∂g2/∂ξ) g1 − (∂g1/∂ξ) g2, in ξ.
    pub(crate) lie_bracket: [ExprId; 3],
    /// ∂γ/∂α, ∂γ/∂β and the guarded s/γ, in the angle variables.
    pub(crate) gamma_dalpha: ExprId,
    pub(crate) gamma_dbeta: ExprId,
    pub(crate) sin_over_gamma: ExprId,
}

/// The control law (27), (31).
pub(crate) struct ControlLaw {
    /// u1 (31), u2 (27) in the angle and ρ variables, as documented.
    pub(crate) u1_display: ExprId,
    pub(crate) u2_display: ExprId,
    /// u1, u2, h1 g11 and ∂γ/∂β at the state, in ξ: what `control` computes.
    pub(crate) u1: ExprId,
    pub(crate) u2: ExprId,
    pub(crate) h1_g11: ExprId,
    pub(crate) gamma_dbeta_at_state: ExprId,
    /// u1 = S − D u2 with S the steering over h1 g11 and D = (h2 + h1 g21)/(h1 g11),
    /// in ξ: the compensation of (31) is −D u2 exactly.
    pub(crate) steering: ExprId,
    pub(crate) drift: ExprId,
}

/// Derives the law of `system`.
pub(crate) fn derive(mut system: System) -> Derivation {
    let a = &mut system.arena;
    let [k1, k2, c, beta0, cos_m, rho_alpha_var, rho_beta_var] =
        ["k1", "k2", "c", "beta0", "cos_m", "rho_alpha", "rho_beta"].map(|name| a.var(name));
    let error = [0, 1, 2].map(|i| a.sub(system.state[i], system.target[i]));
    let [rho_alpha, alpha, rho_beta, beta, cos_beta_alpha, beta0_at_target] =
        polar(&mut system, error);
    let (h1, h2) = h1_h2(&mut system);
    let lie_bracket = lie_bracket(&mut system);
    let a = &mut system.arena;
    let alpha_s = a.as_var(system.alpha).expect("a variable");
    let beta_s = a.as_var(system.beta).expect("a variable");
    let gamma_dalpha = a.diff(system.gamma, alpha_s);
    let gamma_dbeta = a.diff(system.gamma, beta_s);
    let sin_over_gamma = sin_over_gamma(&mut system, gamma_dbeta);
    let parts = Quantities {
        k1,
        k2,
        c,
        beta0,
        cos_m,
        rho_alpha_var,
        rho_beta_var,
        error,
        rho_alpha,
        alpha,
        rho_beta,
        beta,
        cos_beta_alpha,
        beta0_at_target,
        h1,
        h2,
        lie_bracket,
        gamma_dalpha,
        gamma_dbeta,
        sin_over_gamma,
    };
    let bounded = bounded(&mut system, &parts);
    let control = control_law(&mut system, &parts);
    let mut from_state = MethodRoots {
        polar: [
            parts.rho_alpha,
            parts.rho_beta,
            parts.cos_beta_alpha,
            parts.error[1],
            parts.error[2],
            system.g2[1],
            system.g2[2],
        ],
        law: [
            control.u1,
            control.u2,
            control.h1_g11,
            control.gamma_dbeta_at_state,
        ],
        groups: Vec::new(),
    };
    let (error_vars, pairs, mut from_error) = in_error(&mut system, &from_state);
    let small_error =
        [control.steering, control.drift].map(|root| system.arena.substitute_all(root, &pairs));
    let constants = factor_and_share(&mut system, &parts, [&mut from_state, &mut from_error]);
    Derivation {
        system,
        parts,
        control,
        from_state,
        from_error,
        error_vars,
        small_error,
        constants,
        bounded,
    }
}

/// The roots of both methods with their sums factored, their controller constants, and
/// the groups of operands each method's
/// sums and products share (with the constants available).
fn factor_and_share(
    system: &mut System,
    parts: &Quantities,
    mut methods: [&mut MethodRoots; 2],
) -> Vec<ExprId> {
    // what the law computes from these alone is computed once, by `new`
    let parameters: Vec<ExprId> = system
        .target
        .iter()
        .chain(&[parts.k1, parts.k2, parts.c])
        .copied()
        .chain(system.params.iter().map(|(_, var)| *var))
        .collect();
    let a = &mut system.arena;
    let roots: Vec<ExprId> = methods.iter().flat_map(|method| method.roots()).collect();
    let factored = a.factor_sums(&roots);
    // factoring may unshare a product used elsewhere: kept only where it saves
    if OpCount::of(a, &factored).total() < OpCount::of(a, &roots).total() {
        let mut factored = factored.into_iter();
        for method in &mut methods {
            for root in method.polar.iter_mut().chain(method.law.iter_mut()) {
                *root = factored.next().expect("one per root");
            }
        }
    }
    let roots: Vec<ExprId> = methods.iter().flat_map(|method| method.roots()).collect();
    let constants = controller_constants(a, &roots, |var| parameters.contains(&var));
    for method in methods {
        method.groups = common_operands(a, &method.roots(), &constants);
    }
    constants
}

/// The roots of `from_state` with ξ = x + ξd, in new variables x (named so that no
/// declaration can use the names); and the substitution, for further roots.
fn in_error(
    system: &mut System,
    from_state: &MethodRoots,
) -> ([ExprId; 3], Vec<(Symbol, ExprId)>, MethodRoots) {
    let a = &mut system.arena;
    let error_vars = ["x₁", "x₂", "x₃"].map(|name| a.var(name));
    let pairs: Vec<(Symbol, ExprId)> = (0..3)
        .map(|i| {
            let xi = a.add(error_vars[i], system.target[i]);
            (a.as_var(system.state[i]).expect("a variable"), xi)
        })
        .collect();
    let polar = from_state.polar.map(|root| a.substitute_all(root, &pairs));
    let law = from_state.law.map(|root| a.substitute_all(root, &pairs));
    let groups = Vec::new();
    (error_vars, pairs, MethodRoots { polar, law, groups })
}

/// `[ρα, α, ρβ, β, cos(β − α), β0]` from the error x: ρα = ‖x*‖, α = arg x*,
/// ρβ = ‖g*2‖, β = arg g*2 (eqs. 6–11), and β0 = β at ξ = ξd.
fn polar(system: &mut System, [_, x2, x3]: [ExprId; 3]) -> [ExprId; 6] {
    let a = &mut system.arena;
    let rho_alpha = a.hypot(x2, x3);
    let alpha = a.call2(Func2::Atan2, x3, x2);
    let [_, g22, g23] = system.g2;
    let rho_beta = a.hypot(g22, g23);
    let beta = a.call2(Func2::Atan2, g23, g22);
    let difference = a.sub(beta, alpha);
    let cos_beta_alpha = a.call(Func::Cos, difference);
    let to_target: Vec<(Symbol, ExprId)> = (0..3)
        .map(|i| {
            (
                a.as_var(system.state[i]).expect("a variable"),
                system.target[i],
            )
        })
        .collect();
    let beta0 = a.substitute_all(beta, &to_target);
    [rho_alpha, alpha, rho_beta, beta, cos_beta_alpha, beta0]
}

/// h1 = (g22 ∂g23/∂x1 − g23 ∂g22/∂x1) / ρβ² (eq. 14) and
/// h2 = (g22 b2 − g23 b1) / ρβ² with b = (∂g*2/∂x*) g*2 (eq. 15), in ξ (∂/∂x = ∂/∂ξ).
fn h1_h2(system: &mut System) -> (ExprId, ExprId) {
    let a = &mut system.arena;
    let [xi1, xi2, xi3] = system.state.map(|v| a.as_var(v).expect("a variable"));
    let [_, g22, g23] = system.g2;
    let g22_2 = a.pow(g22, 2);
    let g23_2 = a.pow(g23, 2);
    let rho_beta_squared = a.add(g22_2, g23_2);
    let dg22_dx1 = a.diff(g22, xi1);
    let dg23_dx1 = a.diff(g23, xi1);
    let h1_numerator = cross(a, [g22, g23], [dg22_dx1, dg23_dx1]);
    let h1 = a.div(h1_numerator, rho_beta_squared);
    // b = (∂g*2/∂x*) g*2, row by row
    let mut b = [g22; 2];
    for (row, g) in [g22, g23].into_iter().enumerate() {
        let d2 = a.diff(g, xi2);
        let d3 = a.diff(g, xi3);
        let t2 = a.mul(d2, g22);
        let t3 = a.mul(d3, g23);
        b[row] = a.add(t2, t3);
    }
    let h2_numerator = cross(a, [g22, g23], b);
    let h2 = a.div(h2_numerator, rho_beta_squared);
    (h1, h2)
}

/// [g1, g2] = (∂g2/∂ξ) g1 − (∂g1/∂ξ) g2 with g1 = [g11, 0, 0]: g11 ∂g2/∂ξ1, less
/// (∇g11 · g2) in the first entry. Its determinant with g1, g2 is g11² ρβ² h1.
pub(crate) fn lie_bracket(system: &mut System) -> [ExprId; 3] {
    let a = &mut system.arena;
    let state = system.state.map(|v| a.as_var(v).expect("a variable"));
    let along_g1 = system.g2.map(|g| {
        let d = a.diff(g, state[0]);
        a.mul(system.g11, d)
    });
    let terms: Vec<ExprId> = (0..3)
        .map(|i| {
            let d = a.diff(system.g11, state[i]);
            a.mul(d, system.g2[i])
        })
        .collect();
    let g1_along_g2 = a.sum(terms);
    let first = a.sub(along_g1[0], g1_along_g2);
    [first, along_g1[1], along_g1[2]]
}

/// `uᵀ J v = u1 v2 − u2 v1` with J = [[0, 1], [−1, 0]].
fn cross(a: &mut controller_symbolic::Arena, u: [ExprId; 2], v: [ExprId; 2]) -> ExprId {
    let first = a.mul(u[0], v[1]);
    let second = a.mul(u[1], v[0]);
    a.sub(first, second)
}

/// s/γ with s = sin(β − α), finite across γ = 0 (assumption A8).
///
/// Away from the line (|s| ≥ [`SINGULAR_GUARD`]) it is the quotient. Near it, with
/// σ = sgn cos(β − α) (+1 near α = β, −1 near α = β ⊕ π) and δ = asin(σ s) the distance of
/// β from the zero of γ(α, ·), expanding γ about the current β gives
/// γ = γβ δ − γββ δ²/2 + γβββ δ³/6 + O(δ⁴), so
///
/// ```text
/// s/γ = σ / (γβ − σ γββ s/2 + (γβββ + γβ) s²/6) + O(s³)
/// ```
///
/// whose value at s = 0 is the limit σ/γβ (L'Hôpital along β).
fn sin_over_gamma(system: &mut System, gamma_dbeta: ExprId) -> ExprId {
    let a = &mut system.arena;
    let beta_s = a.as_var(system.beta).expect("a variable");
    let difference = a.sub(system.beta, system.alpha);
    let s = a.call(Func::Sin, difference);
    let cos = a.call(Func::Cos, difference);
    let sigma = a.call(Func::Signum, cos);
    let quotient = a.div(s, system.gamma);
    let gamma_dbeta2 = a.diff(gamma_dbeta, beta_s);
    let gamma_dbeta3 = a.diff(gamma_dbeta2, beta_s);
    let linear = {
        let product = a.product([sigma, gamma_dbeta2, s]);
        a.scale(-0.5, product)
    };
    let quadratic = {
        let sum = a.add(gamma_dbeta3, gamma_dbeta);
        let s2 = a.pow(s, 2);
        let product = a.mul(sum, s2);
        a.scale(1.0 / 6.0, product)
    };
    let denominator = a.sum([gamma_dbeta, linear, quadratic]);
    let series = a.div(sigma, denominator);
    // the series only where γ vanishes too: s = 0 with γ ≠ 0 (β = α ⊕ π inside a wide Ω)
    // is an ordinary zero of the quotient
    let guard = a.constant(SINGULAR_GUARD);
    let abs_s = a.call(Func::Abs, s);
    let abs_gamma = a.call(Func::Abs, system.gamma);
    let abs_gamma_dbeta = a.call(Func::Abs, gamma_dbeta);
    let near_zero_of_gamma = a.scale(2.0 * SINGULAR_GUARD, abs_gamma_dbeta);
    let on_the_line = a.select(near_zero_of_gamma, abs_gamma, quotient, series);
    a.select(guard, abs_s, quotient, on_the_line)
}

/// u2 (27), u1 (31): first in the angle and ρ variables, then in ξ.
fn control_law(system: &mut System, law: &Quantities) -> ControlLaw {
    let a = &mut system.arena;
    let (alpha, beta) = (system.alpha, system.beta);
    let beta_s = a.as_var(beta).expect("a variable");
    let (rho_alpha, rho_beta, cos_m) = (law.rho_alpha_var, law.rho_beta_var, law.cos_m);
    let (k1, k2, c) = (law.k1, law.k2, law.c);
    let difference = a.sub(beta, alpha);
    let s = a.call(Func::Sin, difference);
    let gamma0 = a.substitute(system.gamma, beta_s, law.beta0);
    let gamma0_dalpha = a.substitute(law.gamma_dalpha, beta_s, law.beta0);
    // u2 = −k2 ρβ⁻¹ cos^m(β−α) ρα                                          (27)
    let u2 = {
        let product = a.product([k2, cos_m, rho_alpha]);
        let quotient = a.div(product, rho_beta);
        a.neg(quotient)
    };
    // (1/γβ)(−k1 γ + k2 s C γα + (k2/c)(s/γ) γ0 γ0α C)                     (31)
    let bracket = {
        let decay = a.mul(k1, system.gamma);
        let decay = a.neg(decay);
        let coupling = a.product([k2, s, cos_m, law.gamma_dalpha]);
        let k2_over_c = a.div(k2, c);
        let singular = a.product([k2_over_c, law.sin_over_gamma, gamma0, gamma0_dalpha, cos_m]);
        a.sum([decay, coupling, singular])
    };
    let steering = a.div(bracket, law.gamma_dbeta);
    // (h2 + h1 g21) k2 (ρα/ρβ) C, the compensation of u2's effect on β
    let compensation = {
        let h1_g21 = a.mul(law.h1, system.g2[0]);
        let drift = a.add(law.h2, h1_g21);
        let ratio = a.div(rho_alpha, rho_beta);
        a.product([drift, k2, ratio, cos_m])
    };
    let h1_g11 = a.mul(law.h1, system.g11);
    let numerator = a.add(steering, compensation);
    let u1 = a.div(numerator, h1_g11);
    let steering_part = a.div(steering, h1_g11);
    let drift_part = {
        let h1_g21 = a.mul(law.h1, system.g2[0]);
        let drift = a.add(law.h2, h1_g21);
        a.div(drift, h1_g11)
    };
    // β0 as the expression in ξd it is, so that its trigonometry becomes algebra too
    let in_state = [
        (
            a.as_var(law.beta0).expect("a variable"),
            law.beta0_at_target,
        ),
        (beta_s, law.beta),
        (a.as_var(alpha).expect("a variable"), law.alpha),
        (a.as_var(rho_alpha).expect("a variable"), law.rho_alpha),
        (a.as_var(rho_beta).expect("a variable"), law.rho_beta),
    ];
    ControlLaw {
        u1_display: u1,
        u2_display: u2,
        u1: a.substitute_all(u1, &in_state),
        u2: a.substitute_all(u2, &in_state),
        h1_g11,
        gamma_dbeta_at_state: a.substitute_all(law.gamma_dbeta, &in_state),
        steering: a.substitute_all(steering_part, &in_state),
        drift: a.substitute_all(drift_part, &in_state),
    }
}

#[cfg(test)]
mod tests {
    use super::{h1_h2, lie_bracket};
    use crate::errors::Errors;
    use crate::{ast, lower, spec, validate};

    /// det[g1, g2, [g1, g2]] − g11² ρβ² h1, for the declaration `body`, as the engine
    /// simplifies it (with common factors taken out of sums).
    fn rank_identity_residual(body: &str) -> Option<f64> {
        let declaration: ast::Declaration = syn::parse_str(body).unwrap();
        let spec = spec::resolve(&declaration).unwrap();
        let mut errors = Errors::default();
        let lowered = lower::lower(&spec, &mut errors);
        let mut system = validate::validate(&spec, lowered, errors).unwrap();
        let (h1, _) = h1_h2(&mut system);
        let bracket = lie_bracket(&mut system);
        let a = &mut system.arena;
        let [_, g22, g23] = system.g2;
        // with g1 = [g11, 0, 0], the determinant expands along its first column
        let minor = {
            let first = a.mul(g22, bracket[2]);
            let second = a.mul(g23, bracket[1]);
            a.sub(first, second)
        };
        let det = a.mul(system.g11, minor);
        let rho_beta_squared = {
            let (p, q) = (a.pow(g22, 2), a.pow(g23, 2));
            a.add(p, q)
        };
        let g11_squared = a.pow(system.g11, 2);
        let identity = a.product([g11_squared, rho_beta_squared, h1]);
        let residual = a.sub(det, identity);
        let factored = a.factor_sums(&[residual]);
        a.as_constant(factored[0])
    }

    #[test]
    fn the_rank_determinant_is_g11_squared_rho_beta_squared_h1() {
        let systems = [
            "pub struct A { state: [x, y, z], g1: [1, 0, 0], g2: [0, 1, x], \
             gamma: |a, b| tan(b) - tan(a), omega: (-PI / 2, PI / 2) }",
            "pub struct B { state: [x, y, z], g1: [1, 0, 0], g2: [0, 1, x.powi(2)], \
             gamma: |a, b| tan(b) - tan(a), omega: (-PI / 2, PI / 2) }",
            "pub struct Skewed { state: [x, y, z], g1: [2 + sin(y), 0, 0], \
             g2: [0.5 * z, 1 + 0.1 * z.powi(2), x + 0.2 * y], \
             gamma: |a, b| tan(b) - tan(a), omega: (-PI / 2, PI / 2) }",
        ];
        for body in systems {
            assert_eq!(rank_identity_residual(body), Some(0.0), "{body}");
        }
    }
}
