//! Whether a run can start: the controller defined at ξ(0), and if not, what is wrong
//! and which initial states would do.

use controller_core::hybrid::Mode;
use controller_core::{ConfigError, ControlError, PolarSystem, Readable};

use crate::experiments::{Experiment, Simulation};

/// Why a run cannot start.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StartError {
    /// A gain or the target is out of range.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The controller is not defined at ξ(0): what is wrong, and which states would do.
    #[error("xi0 {0}")]
    Infeasible(String),
}

/// ξ(0) and ξd on opposite sides of the surface h1 g11 = 0, where u1 (31) divides by
/// zero: a run from ξ(0) would have to cross it.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "ξ(0) and ξd lie on opposite sides of h1 g11 = 0, where u1 (31) is singular: \
     h1 g11 = {} at ξ(0), {} at ξd (for System B this is eq. 70, sgn ξ1(0) = sgn ξd1)",
    Readable(*at_start),
    Readable(*at_target)
)]
pub struct OppositeSide {
    /// h1 g11 at ξ(0).
    pub at_start: f64,
    /// h1 g11 at ξd.
    pub at_target: f64,
}

/// Whether ξ(0) lies on the target's side of h1 g11 = 0 (a ξ(0) on the surface is left
/// to the law, which is undefined there and says why). The
/// rule comes from the declaration: for System B, h1 g11 = 2ξ1/(1 + ξ1⁴), and it is
/// eq. 70, sgn ξ1(0) = sgn ξd1; for System A, h1 g11 = 1/(1 + ξ1²) never vanishes.
///
/// # Errors
///
/// [`OppositeSide`] with both values.
pub fn target_side<S: PolarSystem>(system: &S, xi0: &[f64; 3]) -> Result<(), OppositeSide> {
    let h1_g11 = |xi: &[f64; 3]| system.derived(xi).h1 * system.g1(xi)[0];
    let (at_start, at_target) = (h1_g11(xi0), h1_g11(&system.target()));
    let same = (at_start > 0.0 && at_target > 0.0) || (at_start < 0.0 && at_target < 0.0);
    // a target on the surface (or a NaN there) is the rank condition's failure, not ξ(0)'s;
    // a ξ(0) on the surface itself (or a NaN there) is where the law is undefined, and its
    // own error, which `check` reports, says more
    let on_the_surface = at_start == 0.0 || at_start.is_nan();
    if same || on_the_surface || at_target == 0.0 || at_target.is_nan() {
        Ok(())
    } else {
        Err(OppositeSide {
            at_start,
            at_target,
        })
    }
}

/// Whether `system`'s controller is defined at the start of `simulation`: ξ(0) on the
/// target's side of h1 g11 = 0 ([`target_side`]), and the law defined at ξ(0) or the
/// hybrid law starting in its local mode (near ρα = 0, where the polar law is not
/// needed).
///
/// # Errors
///
/// What is wrong at ξ(0), and which initial states are feasible.
pub fn check<S: PolarSystem>(system: &S, simulation: &Simulation) -> Result<(), StartError> {
    let xi0 = simulation.xi0;
    target_side(system, &xi0).map_err(|side| StartError::Infeasible(format!("{xi0:?}: {side}")))?;
    let target = system.target();
    let rho_alpha = (xi0[1] - target[1]).hypot(xi0[2] - target[2]);
    let hybrid_start = simulation.hybrid.map(|h| h.initial_mode(rho_alpha));
    match control_at(system, xi0) {
        Err(_) if hybrid_start == Some(Mode::Local) => Ok(()),
        other => other.map_err(StartError::Infeasible),
    }
}

fn control_at<S: PolarSystem>(system: &S, xi0: [f64; 3]) -> Result<(), String> {
    let omega = system.omega();
    let suggestion = format!(
        "feasible initial states have ρα(0) > 0, α(0) ∈ Ω ∪ Ω′ with Ω = {omega} and \
         Ω′ = (Ω ⊕ π) − Ω, and β(0) ∈ Ω"
    );
    match system.control(&xi0) {
        Ok(_) => Ok(()),
        Err(ControlError::RhoAlphaZero) => Err(format!(
            "{xi0:?}: ρα(0) = 0: (ξ2, ξ3) equals the target's, so α(0) is undefined; \
             {suggestion}"
        )),
        Err(error) => Err(format!(
            "{xi0:?}: the controller is not defined at ξ(0): {error}; {suggestion}"
        )),
    }
}

/// Whether `experiment` can start (see [`check`]).
///
/// # Errors
///
/// What is wrong at ξ(0) and what would do, or a gain or target out of range.
pub fn check_experiment(experiment: &Experiment) -> Result<(), StartError> {
    let simulation = &experiment.simulation;
    check(
        &experiment
            .system
            .build(experiment.target, experiment.gains)?,
        simulation,
    )
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;
    use controller_core::Gains;

    use super::*;
    use crate::declared::{self, Declared};
    use crate::experiments::SystemKind;

    const TARGET: [f64; 3] = [3.0, 2.0, 4.0];

    #[test]
    fn system_b_starts_only_on_the_side_of_its_target_eq_70() {
        let system = SystemKind::B.build(TARGET, Gains::PAPER).unwrap();
        assert_eq!(target_side(&system, &[0.5, 4.0, 6.0]), Ok(()));
        let side = target_side(&system, &[-0.5, 4.0, 6.0]).unwrap_err();
        // h1 g11 = 2ξ1/(1 + ξ1⁴), the closed form below eq. 70
        assert_relative_eq!(side.at_start, -1.0 / (1.0 + 0.0625), max_relative = 1e-14);
        assert_relative_eq!(side.at_target, 6.0 / 82.0, max_relative = 1e-14);
        // ξ1 = 0 lies on the surface itself: the law's own error says why, β = 0 ∉ Ω
        assert_eq!(target_side(&system, &[0.0, 4.0, 6.0]), Ok(()));
        let simulation = Simulation {
            xi0: [0.0, 4.0, 6.0],
            ..crate::experiments::catalogue()[0].simulation
        };
        let error = check(&system, &simulation).unwrap_err().to_string();
        assert!(error.contains("lies outside Ω"), "{error}");
    }

    #[test]
    fn system_a_has_no_side_to_miss() {
        let system = SystemKind::A.build(TARGET, Gains::PAPER).unwrap();
        for xi1 in [-1e6, -3.0, 0.0, 2.0, 1e6] {
            assert_eq!(target_side(&system, &[xi1, 4.0, 6.0]), Ok(()));
        }
    }

    #[test]
    fn the_rule_comes_from_the_declaration_not_the_system_name() {
        // h1 g11 = 2(ξ1 − 1)/(1 + (ξ1 − 1)⁴) changes sign at ξ1 = 1, not at 0
        let law = declared::parse(
            "struct Shifted { state: [xi1, xi2, xi3], g1: [1, 0, 0], g2: [0, 1, (xi1 - 1).powi(2)],
             gamma: |alpha, beta| cot(2 * beta) - cot(2 * alpha), omega: (0, PI / 2) }",
            "shifted.polar",
        )
        .unwrap();
        let system = Declared::new(law, TARGET, Gains::PAPER).unwrap();
        assert_eq!(target_side(&system, &[1.5, 4.0, 6.0]), Ok(()));
        assert!(target_side(&system, &[0.5, 4.0, 6.0]).unwrap_err().at_start < 0.0);
        let simulation = Simulation {
            xi0: [0.5, 4.0, 6.0],
            ..crate::experiments::catalogue()[0].simulation
        };
        let error = check(&system, &simulation).unwrap_err().to_string();
        assert!(error.contains("opposite sides of h1 g11 = 0"), "{error}");
    }
}
