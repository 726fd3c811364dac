//! The paper's law (27), (31) as a steering law, by two routes: System A through the
//! chained-form map of [`crate::unicycle`], and the unicycle declared directly in
//! (θ, x, y) ([`systems::robots::unicycle`]), where u1 = ω and u2 = v.

use controller_core::{Gains, PolarSystem};

use super::{SteeringError, SteeringLaw};
use crate::unicycle::{velocity, Facing, Pose, Velocity};
use systems::SystemA;

/// System A's controller through ξ = (tan θ, x, y), u2 = v cos θ, u1 = ω / cos²θ.
#[derive(Clone, Copy, Debug)]
pub struct ChainedRoute {
    system: SystemA,
    goal: Pose,
    facing: Facing,
}

impl ChainedRoute {
    /// The route from `from` to `to`, with the chained form's gains.
    ///
    /// # Errors
    ///
    /// A pose the chart does not cover, a start and a goal facing opposite ways, or a
    /// goal the controller cannot take.
    pub fn new(from: &Pose, to: &Pose, gains: Gains) -> Result<Self, SteeringError> {
        let (target, facing) = to.to_chained().map_err(SteeringError::Chart)?;
        let (_, start_facing) = from.to_chained().map_err(SteeringError::Chart)?;
        if start_facing != facing {
            return Err(SteeringError::OppositeFacing);
        }
        let system = SystemA::new(target, gains).map_err(SteeringError::Config)?;
        Ok(ChainedRoute {
            system,
            goal: *to,
            facing,
        })
    }
}

impl SteeringLaw for ChainedRoute {
    fn name(&self) -> &'static str {
        "polar, chained form (System A)"
    }

    fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError> {
        let pose = Pose {
            x: self.goal.x + offset.x,
            y: self.goal.y + offset.y,
            theta: self.goal.theta + offset.theta,
        };
        let (xi, facing) = pose.to_chained().map_err(SteeringError::Chart)?;
        if facing != self.facing {
            return Err(SteeringError::OppositeFacing);
        }
        let target = self.system.target();
        let error = [xi[0] - target[0], offset.x, offset.y];
        let control = self
            .system
            .control_from_error(&error)
            .map_err(SteeringError::Control)?;
        Ok(velocity(&xi, facing, control))
    }
}

/// A unicycle declared directly in (θ, x, y) with inputs (u1, u2) = (ω, v).
#[derive(Clone, Copy, Debug)]
pub struct Direct<S> {
    system: S,
    name: &'static str,
}

impl<S: PolarSystem> Direct<S> {
    /// The declared `system`, built for the goal, shown as `name`.
    pub fn new(system: S, name: &'static str) -> Self {
        Direct { system, name }
    }
}

impl<S: PolarSystem> SteeringLaw for Direct<S> {
    fn name(&self) -> &'static str {
        self.name
    }

    fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError> {
        let control = self
            .system
            .control_from_error(&[offset.theta, offset.x, offset.y])
            .map_err(SteeringError::Control)?;
        Ok(Velocity {
            v: control.u2,
            omega: control.u1,
        })
    }
}
