//! The checks along the closed loop: the Lyapunov identity (35) and the polar dynamics
//! (28), (30), with rates from settled finite differences.

use super::difference::{central_difference, step};
use super::report::{
    require_finite, require_region, require_samples, violation, within, At, Compare, Num, Report,
    Values, Violation,
};
use super::sampling::Region;
use crate::angle::ominus;
use crate::control::{Control, Polar};
use crate::enclosed::Enclosed;
use crate::error::ControlError;
use crate::gains::Gains;
use crate::math;
use crate::number::{Dual, Number};
use crate::system::PolarSystem;

/// The closed-loop identities (28), (30), (35) must hold to this, relative to the largest
/// of 1, the expected rate and the sum of the magnitudes of its terms ∂f/∂ξi · ξ̇i.
const FLOW_TOL: f64 = 1e-6;
/// How often a step in ξ is halved before a sample counts as unusable.
const HALVINGS: usize = 16;
/// Two successive difference estimates agree when within this (relative, floor 1).
const SETTLE: f64 = 1e-8;

/// cos^m φ.
pub(super) fn cos_pow(phi: f64, m: u32) -> f64 {
    let c = math::cos(phi);
    (0..m).fold(1.0, |power, _| power * c)
}

/// A state where the control law is defined, with its closed-loop velocity.
struct Flow {
    u: Control,
    polar: Polar,
    xi_dot: [f64; 3],
}

/// ξ̇ = g1(ξ) u1 + g2(ξ) u2 (eq. 1).
fn velocity<S: PolarSystem>(sys: &S, xi: &[f64; 3], u: Control) -> [f64; 3] {
    let (g1, g2) = (sys.g1(xi), sys.g2(xi));
    core::array::from_fn(|i| g1[i] * u.u1 + g2[i] * u.u2)
}

/// The rate of `f` along the closed loop, from its gradient: d/dt f = Σi ∂f/∂ξi · ξ̇i.
struct Rate<const N: usize> {
    /// d/dt f.
    value: [f64; N],
    /// Σi |∂f/∂ξi · ξ̇i|: the size of the terms that cancel in `value`.
    scale: [f64; N],
}

/// The rate of `f` at ξ along ξ̇, `None` where a partial derivative does not settle.
///
/// A gradient rather than one difference along ξ̇: where one component of ξ̇ dominates
/// (u1 is large near ∂Ω), a step along ξ̇ would barely move the others and round-off
/// would swamp their share.
fn rate_along<const N: usize>(
    f: impl Fn(&[f64; 3]) -> [f64; N],
    xi: &[f64; 3],
    xi_dot: &[f64; 3],
) -> Option<Rate<N>> {
    let mut rate = Rate {
        value: [0.0; N],
        scale: [0.0; N],
    };
    for (i, &speed) in xi_dot.iter().enumerate() {
        let partial = settled_partial(&f, xi, i)?;
        for (k, &d) in partial.iter().enumerate() {
            rate.value[k] += d * speed;
            rate.scale[k] += math::abs(d * speed);
        }
    }
    Some(rate)
}

/// ∂f/∂ξi at ξ by fourth-order central differences, halving the step from
/// 1e-3 · max(1, |ξi|) until two estimates agree to 1e-8 (relative, floor 1); `None` if
/// they never do (a pole or a branch switch within reach).
fn settled_partial<const N: usize>(
    f: &impl Fn(&[f64; 3]) -> [f64; N],
    xi: &[f64; 3],
    i: usize,
) -> Option<[f64; N]> {
    let along = |t: f64| {
        let mut point = *xi;
        point[i] = t;
        f(&point)
    };
    let mut h = step(xi[i]);
    let mut previous = central_difference(along, xi[i], h);
    for _ in 0..HALVINGS {
        h *= 0.5;
        let estimate = central_difference(along, xi[i], h);
        let settled = previous
            .iter()
            .zip(&estimate)
            .all(|(&p, &e)| within(math::abs(e - p), SETTLE * math::abs(e).max(1.0)));
        if settled {
            return Some(estimate);
        }
        previous = estimate;
    }
    None
}

/// Counts which samples a closed-loop check could use, and why others were skipped.
struct Tally {
    assumption: &'static str,
    total: usize,
    used: usize,
    control_errors: usize,
    first_error: Option<(ControlError, [f64; 3])>,
    unsettled: usize,
}

impl Tally {
    fn new(assumption: &'static str, total: usize) -> Self {
        Tally {
            assumption,
            total,
            used: 0,
            control_errors: 0,
            first_error: None,
            unsettled: 0,
        }
    }

    /// The closed loop at ξ, or `None` (counted) where `sys.control` is `Err`.
    fn flow<S: PolarSystem>(&mut self, sys: &S, xi: &[f64; 3]) -> Option<Flow> {
        match sys.control(xi) {
            Ok(u) => Some(Flow {
                u,
                polar: sys.polar(xi),
                xi_dot: velocity(sys, xi, u),
            }),
            Err(error) => {
                self.control_errors += 1;
                self.first_error.get_or_insert((error, *xi));
                None
            }
        }
    }

    /// Counts a sample whose check passed with `errors`, or whose difference did not settle.
    fn record<const K: usize>(&mut self, worst: &mut [f64; K], errors: Option<[f64; K]>) {
        match errors {
            Some(errors) => {
                self.used += 1;
                for (worst, error) in worst.iter_mut().zip(errors) {
                    *worst = worst.max(error);
                }
            }
            None => self.unsettled += 1,
        }
    }

    /// Every sample was in the law's domain, and at least half gave settled differences
    /// (the others, near a pole or a branch switch of the differences, are reported).
    fn finish(&self, report: Report) -> Result<Report, Violation> {
        if let Some((error, xi)) = &self.first_error {
            let message = format!(
                "the control law returned Err at {} of {} states of the region, first at \
                 ξ = {}: {error}; the region leaves the law's domain there",
                self.control_errors,
                self.total,
                Values(xi)
            );
            return Err(violation(self.assumption, message));
        }
        if 2 * self.used >= self.total {
            return Ok(Report {
                samples: self.used,
                skipped: self.total - self.used,
                ..report
            });
        }
        let message = format!(
            "only {} of {} samples gave settled finite differences, at least half are \
             needed (a pole or branch switch within reach of the others)",
            self.used, self.total
        );
        Err(violation(self.assumption, message))
    }
}

/// eq. (35): V̇2 = −c k1 γ² along the true closed loop ξ̇ = g1 u1 + g2 u2, at the states of
/// `region`; the law must be defined at every one (an `Err` fails), and at least half
/// must give settled differences.
///
/// V2 = ½ c γ(α, β)² + ½ γ(α, β0)² (32) with (α, β) from `sys.polar`; V̇2 = c γ γ̇ + γ0 γ̇0
/// with γ̇ = Σi ∂γ/∂ξi ξ̇i, ∂γ/∂ξi by differences of `gamma ∘ polar` (likewise γ̇0).
/// Tolerance 1e-6 · max(1, c k1 γ², Σi |c γ ∂γ/∂ξi ξ̇i| + |γ0 ∂γ0/∂ξi ξ̇i|). Reports the
/// largest relative error.
pub fn lyapunov_identity<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    let gammas = |xi: &[f64; 3]| {
        let p = sys.polar(xi);
        [
            sys.design(p.alpha, p.beta).gamma,
            sys.design(p.alpha, sys.beta0()).gamma,
        ]
    };
    let rates = |xi: &[f64; 3], xi_dot: &[f64; 3]| rate_along(gammas, xi, xi_dot);
    lyapunov_with(sys, region, n, rates)
}

/// [`lyapunov_identity`] with the rates of γ and γ0 by dual numbers carried through
/// the declaration's g2 and γ ([`Enclosed`]): exact to rounding, so a steep but valid
/// field passes, and every sample is used.
pub fn lyapunov_identity_exact<S: Enclosed>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    let rates = |xi: &[f64; 3], xi_dot: &[f64; 3]| Some(gamma_rates(sys, xi, xi_dot));
    lyapunov_with(sys, region, n, rates)
}

/// The Lyapunov identity at `n` states of `region`, with the rates of [γ, γ0] from
/// `rates(ξ, ξ̇)`.
fn lyapunov_with<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
    rates: impl Fn(&[f64; 3], &[f64; 3]) -> Option<Rate<2>>,
) -> Result<Report, Violation> {
    const NAME: &str = "eq. (35)";
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let (mut tally, mut worst) = (Tally::new(NAME, n), [0.0]);
    for xi in region.samples(n) {
        if let Some(flow) = tally.flow(sys, &xi) {
            let rate = rates(&xi, &flow.xi_dot);
            tally.record(&mut worst, lyapunov_at(sys, &xi, &flow, rate)?);
        }
    }
    tally.finish(Report::new(NAME, 0).with("max relative error", worst[0]))
}

/// d/dt of γ(α(ξ), β(ξ)) and γ(α(ξ), β0) along ξ̇, by dual numbers: ∂/∂ξi of each
/// through x* (α = arg x*) and g*2 (β = arg g*2), times ξ̇i.
fn gamma_rates<S: Enclosed>(sys: &S, xi: &[f64; 3], xi_dot: &[f64; 3]) -> Rate<2> {
    let state: [Dual<f64, 3>; 3] = core::array::from_fn(|i| Dual::variable(xi[i], i));
    let target = sys.target();
    let x = |i: usize| state[i] - Dual::constant(target[i]);
    let alpha = x(2).atan2(x(1));
    let [_, g22, g23] = sys.state_quantities(state).g2;
    let beta = g23.atan2(g22);
    let gamma = sys.angle_quantities(alpha, beta).gamma;
    let gamma0 = sys
        .angle_quantities(alpha, Dual::constant(sys.beta0()))
        .gamma;
    let mut rate = Rate {
        value: [0.0; 2],
        scale: [0.0; 2],
    };
    for (k, f) in [gamma, gamma0].iter().enumerate() {
        for (d, speed) in f.gradient.iter().zip(xi_dot) {
            rate.value[k] += d * speed;
            rate.scale[k] += math::abs(d * speed);
        }
    }
    rate
}

/// The relative error of V̇2 = −c k1 γ² at ξ, or `None` where a difference does not settle.
fn lyapunov_at<S: PolarSystem>(
    sys: &S,
    xi: &[f64; 3],
    flow: &Flow,
    rate: Option<Rate<2>>,
) -> Result<Option<[f64; 1]>, Violation> {
    const NAME: &str = "eq. (35)";
    let (Gains { k1, c, .. }, beta0) = (sys.gains(), sys.beta0());
    let gammas = |xi: &[f64; 3]| {
        let p = sys.polar(xi);
        [
            sys.design(p.alpha, p.beta).gamma,
            sys.design(p.alpha, beta0).gamma,
        ]
    };
    let [gamma, gamma0] = gammas(xi);
    require_finite(NAME, "[γ, γ0]", &[gamma, gamma0], At::Xi(*xi))?;
    let Some(Rate { value, scale }) = rate else {
        return Ok(None);
    };
    // V̇2 = c γ γ̇ + γ0 γ̇0
    let v2_dot = c * gamma * value[0] + gamma0 * value[1];
    let scale = math::abs(c * gamma) * scale[0] + math::abs(gamma0) * scale[1];
    let expected = -c * k1 * gamma * gamma;
    let error = math::abs(v2_dot - expected) / math::abs(expected).max(scale).max(1.0);
    if within(error, FLOW_TOL) {
        return Ok(Some([error]));
    }
    let message = format!(
        "V̇2 = {} but −c k1 γ² = {} at ξ = {} (γ = {}, γ0 = {}, u1 = {}, u2 = {}; relative \
         error {}, tolerance {})",
        Num(v2_dot),
        Num(expected),
        Values(xi),
        Num(gamma),
        Num(gamma0),
        Num(flow.u.u1),
        Num(flow.u.u2),
        Num(error),
        Num(FLOW_TOL)
    );
    Err(violation(NAME, message))
}

/// eqs. (28), (30): along the true closed loop, ρ̇α = −k2 ρα cos^(m+1)(β − α) and
/// α̇ = −k2 sin(β − α) cos^m(β − α), at `n` states of `region`; the law must be defined
/// at every one (an `Err` fails), and at least half must give settled differences. The
/// rates are Σi ∂/∂ξi · ξ̇i with partials by differences of
/// `polar`; tolerance 1e-6 · max(1, |expected|, Σi |∂/∂ξi · ξ̇i|). Reports the largest errors.
pub fn polar_dynamics<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "eqs. (28), (30)";
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let (mut tally, mut worst) = (Tally::new(NAME, n), [0.0; 2]);
    for xi in region.samples(n) {
        if let Some(flow) = tally.flow(sys, &xi) {
            tally.record(&mut worst, polar_rates_at(sys, &xi, &flow)?);
        }
    }
    let report = Report::new(NAME, 0)
        .with("max relative error of ρ̇α", worst[0])
        .with("max relative error of α̇", worst[1]);
    tally.finish(report)
}

/// The relative errors of ρ̇α (28) and α̇ (30) at ξ, or `None` where a difference does not
/// settle.
fn polar_rates_at<S: PolarSystem>(
    sys: &S,
    xi: &[f64; 3],
    flow: &Flow,
) -> Result<Option<[f64; 2]>, Violation> {
    const RHO_ALPHA_DOT: Compare = Compare {
        assumption: "eq. (28)",
        name: "ρ̇α",
        source: "−k2 ρα cos^(m+1)(β − α)",
        tolerance: FLOW_TOL,
    };
    const ALPHA_DOT: Compare = Compare {
        assumption: "eq. (30)",
        name: "α̇",
        source: "−k2 sin(β − α) cos^m(β − α)",
        tolerance: FLOW_TOL,
    };
    let Gains { k2, m, .. } = sys.gains();
    let Polar {
        rho_alpha,
        alpha,
        beta,
        ..
    } = flow.polar;
    // α relative to its value at ξ, so a flow through α = π does not jump by 2π
    let coordinates = |p: &[f64; 3]| {
        let q = sys.polar(p);
        [q.rho_alpha, ominus(q.alpha, alpha)]
    };
    let Some(Rate { value, scale }) = rate_along(coordinates, xi, &flow.xi_dot) else {
        return Ok(None);
    };
    let (phi, cos_m) = (beta - alpha, cos_pow(beta - alpha, m));
    let at = At::Xi(*xi);
    let rho_alpha_dot = -k2 * rho_alpha * cos_m * math::cos(phi);
    let rho_error = RHO_ALPHA_DOT.check_scaled(value[0], rho_alpha_dot, scale[0], at)?;
    let alpha_dot = -k2 * math::sin(phi) * cos_m;
    let alpha_error = ALPHA_DOT.check_scaled(value[1], alpha_dot, scale[1], at)?;
    Ok(Some([rho_error, alpha_error]))
}
