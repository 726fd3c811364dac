//! Parking a differential-drive robot with System A's controller: the goal pose is the
//! target of the chained form (see [`unicycle`]), the closed loop is
//! integrated in the error coordinates, and the run is mapped back to poses and the
//! robot's inputs (v, ω). The steering laws it is compared with live in [`steering`].

pub mod steering;
pub mod unicycle;

use std::fmt;

use controller_core::angle::wrap;
use controller_core::simulate::{Coordinates, Trajectory};
use controller_core::{ConfigError, ControlError, Gains};

use crate::steering::Run;
use crate::unicycle::{velocity, Facing, Pose, PoseError, Velocity};
use controller_runtime::experiments::{Integrator, Simulation};
use systems::SystemA;

/// A parking manoeuvre: where from, where to, for how long.
#[derive(Clone, Copy, Debug)]
pub struct Manoeuvre {
    /// The start pose.
    pub from: Pose,
    /// The goal pose.
    pub to: Pose,
    /// The gains of the chained form's controller.
    pub gains: Gains,
    /// How long to drive, s.
    pub horizon: f64,
}

/// One recorded instant of a parking run.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// Time, s.
    pub t: f64,
    /// The robot's pose.
    pub pose: Pose,
    /// Its inputs there.
    pub velocity: Velocity,
}

/// A parking run: the robot's poses and inputs over time.
#[derive(Clone, Debug)]
pub struct Parking {
    /// The recorded instants, every 10 ms.
    pub steps: Vec<Step>,
    /// The goal.
    pub goal: Pose,
    /// Why the run stopped early, if it did.
    pub stopped: Option<String>,
}

/// Why a manoeuvre cannot be driven.
#[derive(Debug)]
pub enum ParkError {
    /// A pose the chained form does not cover.
    Pose(&'static str, PoseError),
    /// The start and the goal face opposite ways (cos θ of opposite signs): the chart
    /// cannot turn the robot across θ = ±π/2.
    OppositeFacing,
    /// The gains, or a goal the controller cannot take as its target.
    Config(ConfigError),
    /// The controller is not defined at the start.
    Start(ControlError),
    /// The horizon is not positive.
    Horizon(f64),
}

impl fmt::Display for ParkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParkError::Pose(which, error) => write!(f, "the {which} pose: {error}"),
            ParkError::OppositeFacing => write!(
                f,
                "the start and the goal face opposite ways (one has cos θ > 0, the other \
                 cos θ < 0): the chained form ξ1 = tan θ cannot turn the robot across \
                 θ = ±π/2; park in two manoeuvres"
            ),
            ParkError::Config(error) => write!(f, "{error}"),
            ParkError::Start(ControlError::RhoAlphaZero) => write!(
                f,
                "the start has the goal's position (ρα = 0): the law turns the robot only \
                 while it drives towards the goal; start elsewhere"
            ),
            ParkError::Start(ControlError::AlphaOutsideDomain { .. }) => write!(
                f,
                "the start has the goal's x (α = ±π/2, the boundary of Ω and Ω′): the \
                 controller needs x ≠ x of the goal at the start"
            ),
            ParkError::Start(error) => {
                write!(f, "the controller is not defined at the start: {error}")
            }
            ParkError::Horizon(horizon) => write!(f, "the horizon must be positive, got {horizon}"),
        }
    }
}

impl std::error::Error for ParkError {}

impl Manoeuvre {
    /// Drives the robot from the start towards the goal.
    ///
    /// # Errors
    ///
    /// [`ParkError`]: a pose outside the chart, opposite headings, bad gains, a start
    /// where the controller is not defined, or a non-positive horizon.
    pub fn drive(&self) -> Result<Parking, ParkError> {
        if !(self.horizon.is_finite() && self.horizon > 0.0) {
            return Err(ParkError::Horizon(self.horizon));
        }
        let (xi0, facing) = self
            .from
            .to_chained()
            .map_err(|e| ParkError::Pose("start", e))?;
        let (target, goal_facing) = self
            .to
            .to_chained()
            .map_err(|e| ParkError::Pose("goal", e))?;
        if facing != goal_facing {
            return Err(ParkError::OppositeFacing);
        }
        let system = SystemA::new(target, self.gains).map_err(ParkError::Config)?;
        system.control(&xi0).map_err(ParkError::Start)?;
        let simulation = Simulation {
            xi0,
            horizon: self.horizon,
            hybrid: None,
            limits: None,
            hold: None,
            // x itself is integrated: no cancellation in ξ − ξd near the goal
            coordinates: Coordinates::Error,
            integrator: Integrator::Rk4 { dt: 1e-3 },
            every: 0.01,
            noise: None,
        };
        Ok(Parking::of(&simulation.run(&system), facing, self.to))
    }
}

impl From<&Run> for Parking {
    /// A steering law's run as a parking run (its steps, as poses and inputs).
    fn from(run: &Run) -> Self {
        let steps = run
            .steps
            .iter()
            .map(|s| Step {
                t: s.t,
                pose: run.pose(s),
                velocity: s.velocity,
            })
            .collect();
        Parking {
            steps,
            goal: run.goal,
            stopped: run.stopped.map(|e| e.to_string()),
        }
    }
}

impl Parking {
    fn of(run: &Trajectory, facing: Facing, goal: Pose) -> Self {
        let steps = run
            .samples
            .iter()
            .map(|s| Step {
                t: s.t,
                pose: Pose::from_chained(&s.xi, facing),
                velocity: velocity(&s.xi, facing, s.control),
            })
            .collect();
        Parking {
            steps,
            goal,
            stopped: run.stopped.map(|e| e.to_string()),
        }
    }

    /// The largest of |x − xd|, |y − yd| and |θ ⊖ θd| at the end.
    pub fn final_error(&self) -> f64 {
        self.steps
            .last()
            .map_or(f64::INFINITY, |s| self.error(&s.pose))
    }

    /// The first time the pose stays within `tolerance` of the goal to the end.
    pub fn settling_time(&self, tolerance: f64) -> Option<f64> {
        let outside = self
            .steps
            .iter()
            .rposition(|s| self.error(&s.pose) > tolerance);
        match outside {
            None => self.steps.first().map(|s| s.t),
            Some(i) => self.steps.get(i + 1).map(|s| s.t),
        }
    }

    /// max |v| and max |ω| over the run.
    pub fn peak_inputs(&self) -> (f64, f64) {
        self.steps.iter().fold((0.0, 0.0), |(v, omega), s| {
            (v.max(s.velocity.v.abs()), omega.max(s.velocity.omega.abs()))
        })
    }

    fn error(&self, pose: &Pose) -> f64 {
        let goal = self.goal;
        (pose.x - goal.x)
            .abs()
            .max((pose.y - goal.y).abs())
            .max(wrap(pose.theta - goal.theta).abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::abs_diff_eq;

    fn park(from: [f64; 3], to: [f64; 3]) -> Result<Parking, ParkError> {
        let pose = |[x, y, theta]: [f64; 3]| Pose { x, y, theta };
        Manoeuvre {
            from: pose(from),
            to: pose(to),
            gains: Gains::PAPER,
            horizon: 30.0,
        }
        .drive()
    }

    #[test]
    fn the_robot_reaches_the_goal_pose() {
        for (from, to) in [
            ([0.0, 0.0, 0.0], [2.0, 1.0, 0.5]),
            ([-1.0, 3.0, 1.2], [1.5, 0.0, 0.0]),
            ([3.0, 2.0, 0.0], [0.0, 0.0, 0.0]),
            // facing −x all along
            ([0.0, 0.0, 3.0], [-2.0, 1.0, -2.6]),
        ] {
            let parking = park(from, to).unwrap();
            assert!(
                parking.stopped.is_none(),
                "{from:?} → {to:?}: {:?}",
                parking.stopped
            );
            let error = parking.final_error();
            println!(
                "{from:?} → {to:?}: final pose error {error:.1e}, within 1e-3 from {:?} s",
                parking.settling_time(1e-3)
            );
            assert!(error < 1e-4, "{from:?} → {to:?}: error {error:e}");
            // the path it drove is the robot's: dx/dt = v cos θ along the record
            for pair in parking.steps.windows(2).step_by(97) {
                let (a, b) = (pair[0], pair[1]);
                let dt = b.t - a.t;
                let predicted = a.pose.x + dt * a.velocity.v * a.pose.theta.cos();
                let tolerance = 1e-3 * (1.0 + a.velocity.v.abs());
                assert!(
                    abs_diff_eq!(predicted, b.pose.x, epsilon = tolerance),
                    "{a:?} {b:?}"
                );
            }
        }
    }

    #[test]
    fn infeasible_manoeuvres_say_why() {
        let message = |from, to| park(from, to).unwrap_err().to_string();
        let up = std::f64::consts::FRAC_PI_2;
        assert!(message([0.0, 0.0, up], [1.0, 1.0, 0.0]).contains("perpendicular"));
        assert!(message([0.0, 0.0, 0.0], [1.0, 1.0, 3.0]).contains("opposite ways"));
        assert!(message([1.0, 1.0, 0.0], [1.0, 1.0, 0.5]).contains("goal's position"));
        assert!(message([1.0, 0.0, 0.0], [1.0, 2.0, 0.0]).contains("goal's x"));
    }
}
