//! Feedback laws that park a unicycle, side by side: the paper's polar-representation
//! law by the chained-form route and declared directly, the Lyapunov-based polar law of
//! Aicardi et al. (1995) it extends, the linear polar law of the robotics textbooks
//! (Siegwart and Nourbakhsh; Corke), the VFO controller of Michałek and Kozłowski (2010),
//! and Park and Kuipers' graceful law as Nav2 runs it (2011). docs/robot.md states each
//! law's equations and gains.
//!
//! Every law sees the robot's *offset* from the goal, pose − goal componentwise in the
//! world's axes (x − xd, y − yd, θ − θd), so that nothing cancels near the goal, and
//! returns (v, ω). [`command`] is the one place every law's (v, ω) passes through on its
//! way to the robot, where an input limit applies to all of them alike ([`Actuation`];
//! a zero-order hold too).
//!
//! # Example
//!
//! ```
//! use polar_park::steering::{Law, Manoeuvre};
//! use polar_park::unicycle::Pose;
//!
//! let manoeuvre = Manoeuvre {
//!     from: Pose { x: 3.0, y: 2.0, theta: 0.0 },
//!     to: Pose { x: 0.0, y: 0.0, theta: 0.0 },
//! };
//! let run = manoeuvre.drive(Law::Aicardi, 30.0)?;
//! assert!(run.stopped.is_none());
//! assert!(run.final_error() < 1e-6);
//! # Ok::<(), polar_park::steering::SteeringError>(())
//! ```

mod aicardi;
mod compare;
mod drive;
mod gains;
mod park_kuipers;
mod polar;
mod robustness;
mod textbook;
mod tune;
mod vfo;

use std::fmt;

use controller_core::simulate::{Hold, MeasurementNoise};
use controller_core::{ConfigError, Control, ControlError, Limits};

use crate::unicycle::{Pose, PoseError, Velocity};

pub use aicardi::{Aicardi, AicardiGains};
pub use compare::{
    comparison_table, largest_separation, Law, Manoeuvre, ManoeuvreRuns, MANOEUVRES,
};
pub use drive::{drive, Run, Step, MAX_STEPS, STEP};
pub use gains::{GainsError, LawGains};
pub use park_kuipers::{egocentric, ParkKuipers, ParkKuipersGains};
pub use polar::{ChainedRoute, Direct};
pub use robustness::{
    percentile, robustness_table, Case, Outcome, Perturbation, Robustness, MAX_RUNS, NOISE_PERIOD,
    SUCCESS,
};
pub use textbook::{Textbook, TextbookGains};
pub use tune::{tune, Objective, Tuned, STOPPED};
pub use vfo::{Vfo, VfoGains};

/// A feedback law for the unicycle towards the goal it was built for.
pub trait SteeringLaw {
    /// The law's name, in tables and legends.
    fn name(&self) -> &'static str;

    /// (v, ω) at `offset` = pose − goal (world axes, θ not wrapped).
    ///
    /// # Errors
    ///
    /// [`SteeringError`] where the law is not defined.
    fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError>;
}

/// How the robot's inputs reach it: within limits on |v| and |ω|, and through a
/// zero-order hold. The default is neither.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuation {
    /// The largest |v| and |ω|, applied by one factor to both (docs/theory.md, "Input
    /// limits"), so that a law's path is kept and only re-timed.
    pub limits: Option<VelocityLimits>,
    /// (v, ω) computed at t_k = kT and held on [t_k, t_k + T).
    pub hold: Option<Hold>,
    /// What a real robot adds: a noisy pose, a delay, actuators that miss.
    pub disturbance: Disturbance,
}

/// The imperfections of a real robot's loop. The default has none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disturbance {
    /// The pose the law sees, with white Gaussian noise of this σ on x, y (m) and θ
    /// (rad), drawn anew at every sampling instant from the toolkit's seeded generator.
    pub noise: Option<MeasurementNoise>,
    /// The command computed at one sampling instant applied at the next (a one-sample
    /// delay; zero until the first command arrives).
    pub delay: bool,
    /// v and ω as the actuators deliver them: the command's, times these factors.
    pub gain: (f64, f64),
}

impl Default for Disturbance {
    fn default() -> Self {
        Disturbance {
            noise: None,
            delay: false,
            gain: (1.0, 1.0),
        }
    }
}

impl Disturbance {
    /// Whether the loop must be sampled (noise and delays act at sampling instants).
    pub fn needs_sampling(&self) -> bool {
        self.noise.is_some() || self.delay
    }
}

/// The largest magnitudes of the robot's inputs, |v| ≤ `v` and |ω| ≤ `omega`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityLimits(Limits);

impl VelocityLimits {
    /// |v| ≤ `v` (m/s), |ω| ≤ `omega` (rad/s), both positive and finite.
    ///
    /// # Errors
    ///
    /// A limit that is not positive and finite, named `v` or `omega`.
    pub fn new(v: f64, omega: f64) -> Result<Self, String> {
        for (name, value) in [("v", v), ("omega", omega)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!(
                    "the limit on |{name}| must be positive and finite, got {value}"
                ));
            }
        }
        // as the unicycle declared in its own inputs: u1 = ω, u2 = v
        Limits::new(omega, v)
            .map(VelocityLimits)
            .map_err(|e| e.to_string())
    }

    /// The largest |v|, m/s.
    pub fn v(&self) -> f64 {
        self.0.u2
    }

    /// The largest |ω|, rad/s.
    pub fn omega(&self) -> f64 {
        self.0.u1
    }

    /// `velocity` scaled by s = min(1, v_max/|v|, ω_max/|ω|).
    pub fn apply(&self, velocity: Velocity) -> Velocity {
        let limited = Control {
            u1: velocity.omega,
            u2: velocity.v,
        }
        .limited(&self.0);
        Velocity {
            v: limited.u2,
            omega: limited.u1,
        }
    }
}

/// The robot's inputs under `law` at `offset`: the law's (v, ω) within the `actuation`'s
/// limits, as the actuators deliver them (times the disturbance's gains). Every run of
/// every law goes through here, so a limit applies to each law's (v, ω) alike.
///
/// # Errors
///
/// The law's own [`SteeringError`].
pub fn command(
    law: &dyn SteeringLaw,
    offset: &Pose,
    actuation: &Actuation,
) -> Result<Velocity, SteeringError> {
    let velocity = law.velocity(offset)?;
    let limited = match actuation.limits {
        Some(limits) => limits.apply(velocity),
        None => velocity,
    };
    let (gain_v, gain_omega) = actuation.disturbance.gain;
    Ok(Velocity {
        v: gain_v * limited.v,
        omega: gain_omega * limited.omega,
    })
}

impl fmt::Display for VelocityLimits {
    /// `|v| ≤ 1 m/s, |ω| ≤ 2 rad/s`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "|v| ≤ {} m/s, |ω| ≤ {} rad/s", self.v(), self.omega())
    }
}

/// Why a law cannot steer the robot from where it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SteeringError {
    /// The chained form ξ = (tan θ, x, y) does not cover this pose.
    Chart(PoseError),
    /// The chained-form route needs a start and a goal facing the same way.
    OppositeFacing,
    /// The polar-representation controller cannot be built for this goal.
    Config(ConfigError),
    /// The polar-representation controller is not defined here.
    Control(ControlError),
    /// The robot stands on the goal's position: the polar angles are undefined (ρ = 0).
    AtGoalPosition,
}

impl fmt::Display for SteeringError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SteeringError::Chart(error) => write!(f, "{error}"),
            SteeringError::OppositeFacing => write!(
                f,
                "the start and the goal face opposite ways, which the chained form cannot \
                 join"
            ),
            SteeringError::Config(error) => write!(f, "{error}"),
            SteeringError::Control(error) => write!(f, "{error}"),
            SteeringError::AtGoalPosition => write!(
                f,
                "the robot stands on the goal's position (ρ = 0), where the polar angles \
                 are undefined"
            ),
        }
    }
}

impl std::error::Error for SteeringError {}

/// The distance and the bearing of the goal seen from the robot, in the goal's frame:
/// ρ = ‖goal − robot‖ and the angle of goal − robot from the goal's heading, with the
/// robot's heading φ = θ − θd in that frame.
fn goal_in_goal_frame(offset: &Pose, goal_heading: f64) -> Result<(f64, f64, f64), SteeringError> {
    let rho = offset.x.hypot(offset.y);
    if rho == 0.0 {
        return Err(SteeringError::AtGoalPosition);
    }
    let (sin, cos) = goal_heading.sin_cos();
    // goal − robot = −offset, turned by −θd
    let (along, across) = (
        -(cos * offset.x + sin * offset.y),
        -(-sin * offset.x + cos * offset.y),
    );
    Ok((rho, across.atan2(along), offset.theta))
}
