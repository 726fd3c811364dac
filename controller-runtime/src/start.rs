//! Whether a run can start: the controller defined at ξ(0), and if not, what is wrong
//! and which initial states would do.

use controller_core::hybrid::Mode;
use controller_core::{ConfigError, ControlError, PolarSystem};

use systems::{SystemA, SystemB};

use crate::experiments::{Experiment, Simulation, SystemKind};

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

/// Whether `system`'s controller is defined at the start of `simulation`: at ξ(0), or the
/// hybrid law starts in its local mode (near ρα = 0, where the polar law is not needed).
///
/// # Errors
///
/// What is wrong at ξ(0), and which initial states are feasible.
pub fn check<S: PolarSystem>(system: &S, simulation: &Simulation) -> Result<(), StartError> {
    let xi0 = simulation.xi0;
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

/// Whether `experiment` can start: for System B, sgn ξ1(0) = sgn ξd1 (eq. 70); then the
/// controller defined at ξ(0) (see [`check`]).
///
/// # Errors
///
/// What is wrong at ξ(0) and what would do, or a gain or target out of range.
pub fn check_experiment(experiment: &Experiment) -> Result<(), StartError> {
    let (xi0, target, gains) = (
        experiment.simulation.xi0,
        experiment.target,
        experiment.gains,
    );
    let simulation = &experiment.simulation;
    match experiment.system {
        SystemKind::A => check(&SystemA::new(target, gains)?, simulation),
        SystemKind::B if xi0[0].signum() != target[0].signum() => {
            Err(StartError::Infeasible(format!(
                "{xi0:?}: System B needs sgn ξ1(0) = sgn ξd1 (eq. 70): A5 fails across \
                 ξ1 = 0; got ξ1(0) = {}, ξd1 = {}",
                xi0[0], target[0]
            )))
        }
        SystemKind::B => check(&SystemB::new(target, gains)?, simulation),
    }
}
