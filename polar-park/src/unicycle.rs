//! A differential-drive robot — a unicycle, ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω — as System A,
//! the first-order chained form the paper notes it maps to (Section 5.1).
//!
//! With ξ = (tan θ, x, y), u2 = v cos θ and u1 = ω / cos²θ:
//!
//! ```text
//! ξ̇1 = θ̇ / cos²θ = u1,   ξ̇2 = v cos θ = u2,   ξ̇3 = v sin θ = tan θ · u2 = ξ1 u2,
//! ```
//!
//! so a System A controller parks the robot. The chart covers the headings with cos θ ≠ 0
//! in one half-plane — facing +x (|θ| < π/2) or facing −x — and the robot never leaves
//! its half while ξ1 stays finite: a start and a goal must face the same way.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;

use controller_core::angle::wrap;
use controller_core::Control;

/// A pose of the robot: position (x, y) and heading θ, rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// x, m.
    pub x: f64,
    /// y, m.
    pub y: f64,
    /// θ, rad, from the x axis.
    pub theta: f64,
}

/// The robot's inputs: forward speed v and turning rate ω.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Velocity {
    /// v, m/s.
    pub v: f64,
    /// ω, rad/s.
    pub omega: f64,
}

/// Which way the robot faces, the half-plane of headings the chart covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Facing {
    /// cos θ > 0: θ ∈ (−π/2, π/2).
    Forward,
    /// cos θ < 0: θ ∈ (π/2, 3π/2).
    Backward,
}

/// A pose the chart does not cover.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PoseError {
    /// A coordinate is NaN or infinite.
    NotFinite(Pose),
    /// cos θ = 0 (θ = ±π/2): ξ1 = tan θ is infinite.
    Perpendicular {
        /// The heading, rad.
        theta: f64,
    },
}

impl fmt::Display for PoseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PoseError::NotFinite(pose) => write!(f, "the pose {pose:?} is not finite"),
            PoseError::Perpendicular { theta } => write!(
                f,
                "θ = {theta:.6} is perpendicular to the x axis (cos θ = 0), where the chained \
                 form ξ1 = tan θ is infinite; turn the pose or the axes"
            ),
        }
    }
}

impl std::error::Error for PoseError {}

/// Headings within this of ±π/2 count as perpendicular: tan θ beyond ~1e9 is no chart.
const PERPENDICULAR: f64 = 1e-9;

impl Pose {
    /// The pose at ξ, facing `facing`.
    pub fn from_chained(xi: &[f64; 3], facing: Facing) -> Pose {
        let theta = xi[0].atan();
        let theta = match facing {
            Facing::Forward => theta,
            Facing::Backward => wrap(theta + PI),
        };
        Pose {
            x: xi[1],
            y: xi[2],
            theta,
        }
    }

    /// ξ = (tan θ, x, y) and the way the robot faces.
    ///
    /// # Errors
    ///
    /// A non-finite pose, or a heading perpendicular to the x axis.
    pub fn to_chained(&self) -> Result<([f64; 3], Facing), PoseError> {
        if ![self.x, self.y, self.theta].iter().all(|v| v.is_finite()) {
            return Err(PoseError::NotFinite(*self));
        }
        let theta = wrap(self.theta);
        if (theta.abs() - FRAC_PI_2).abs() < PERPENDICULAR {
            return Err(PoseError::Perpendicular { theta });
        }
        let facing = if theta.cos() > 0.0 {
            Facing::Forward
        } else {
            Facing::Backward
        };
        Ok(([theta.tan(), self.x, self.y], facing))
    }
}

/// The robot's inputs for the chained form's control at ξ, facing `facing`:
/// v = u2 / cos θ, ω = u1 cos²θ, with cos θ = ±1/√(1 + ξ1²).
pub fn velocity(xi: &[f64; 3], facing: Facing, control: Control) -> Velocity {
    let secant_squared = 1.0 + xi[0] * xi[0];
    let sign = match facing {
        Facing::Forward => 1.0,
        Facing::Backward => -1.0,
    };
    Velocity {
        v: sign * control.u2 * secant_squared.sqrt(),
        omega: control.u1 / secant_squared,
    }
}

/// The pose's rate of change under `velocity`: (v cos θ, v sin θ, ω).
pub fn pose_rate(pose: &Pose, velocity: Velocity) -> [f64; 3] {
    [
        velocity.v * pose.theta.cos(),
        velocity.v * pose.theta.sin(),
        velocity.omega,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{abs_diff_eq, assert_abs_diff_eq};

    #[test]
    fn a_pose_survives_the_round_trip_through_the_chained_form() {
        for theta in [-1.4, -0.3, 0.0, 0.7, 1.5, 1.7, 3.0, -2.5] {
            let pose = Pose {
                x: 1.5,
                y: -2.0,
                theta,
            };
            let (xi, facing) = pose.to_chained().unwrap();
            let back = Pose::from_chained(&xi, facing);
            assert_abs_diff_eq!(back.x, pose.x, epsilon = 1e-15);
            assert_abs_diff_eq!(back.y, pose.y, epsilon = 1e-15);
            // the same heading, up to a turn
            assert!(
                abs_diff_eq!(wrap(back.theta - theta), 0.0, epsilon = 1e-12),
                "{theta}: {back:?}"
            );
        }
    }

    #[test]
    fn the_chained_form_moves_as_the_robot_does() {
        // ξ̇ = (u1, u2, ξ1 u2) equals d/dt (tan θ, x, y) along the unicycle, by chain rule
        for (theta, u1, u2) in [(0.4, 0.7, -1.2), (2.8, -0.3, 0.9), (-1.2, 1.1, 0.4)] {
            let pose = Pose {
                x: 0.0,
                y: 0.0,
                theta,
            };
            let (xi, facing) = pose.to_chained().unwrap();
            let velocity = velocity(&xi, facing, Control { u1, u2 });
            let [x_dot, y_dot, theta_dot] = pose_rate(&pose, velocity);
            let xi1_dot = theta_dot / (theta.cos() * theta.cos());
            assert!(
                abs_diff_eq!(xi1_dot, u1, epsilon = 1e-12),
                "ξ̇1 at θ = {theta}"
            );
            assert!(
                abs_diff_eq!(x_dot, u2, epsilon = 1e-12),
                "ξ̇2 at θ = {theta}"
            );
            assert!(
                abs_diff_eq!(y_dot, xi[0] * u2, epsilon = 1e-12),
                "ξ̇3 at θ = {theta}"
            );
        }
    }

    #[test]
    fn a_perpendicular_or_infinite_pose_is_refused() {
        let up = Pose {
            x: 0.0,
            y: 0.0,
            theta: FRAC_PI_2,
        };
        assert!(matches!(
            up.to_chained(),
            Err(PoseError::Perpendicular { .. })
        ));
        let down = Pose {
            theta: -FRAC_PI_2 + 1e-12,
            ..up
        };
        assert!(matches!(
            down.to_chained(),
            Err(PoseError::Perpendicular { .. })
        ));
        let lost = Pose { x: f64::NAN, ..up };
        assert!(matches!(lost.to_chained(), Err(PoseError::NotFinite(_))));
    }
}
