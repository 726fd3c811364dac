//! Driving the unicycle under a steering law: RK4 on the offset from the goal, every step
//! recorded, and the measures the comparison reports.

use controller_core::angle::wrap;
use controller_core::simulate::NoiseSource;

use super::{command, Actuation, SteeringError, SteeringLaw};
use crate::unicycle::{Pose, Velocity};

/// The integration step, s (under a hold, the longest step up to it that divides the
/// period).
pub const STEP: f64 = 1e-3;

/// The most steps a drive may take: 10⁴ s at [`STEP`], about 10 s of work; under limits
/// or a hold every step is kept, half a gigabyte of them.
pub const MAX_STEPS: f64 = 1e7;

/// One recorded instant.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// Time, s.
    pub t: f64,
    /// pose − goal, componentwise (world axes, θ not wrapped).
    pub offset: Pose,
    /// The law's inputs there.
    pub velocity: Velocity,
}

/// A run of one law: every step, and why it stopped early, if it did.
#[derive(Clone, Debug)]
pub struct Run {
    /// The law's name.
    pub law: &'static str,
    /// The goal pose.
    pub goal: Pose,
    /// The recorded steps, every integration step.
    pub steps: Vec<Step>,
    /// The law's error that ended the run early.
    pub stopped: Option<SteeringError>,
}

/// The unicycle's rate of change of the offset under `velocity`, heading `theta`.
fn rate(theta: f64, velocity: Velocity) -> [f64; 3] {
    [
        velocity.v * theta.cos(),
        velocity.v * theta.sin(),
        velocity.omega,
    ]
}

/// `offset` moved by `dt` along `rate`.
fn moved(offset: &Pose, rate: [f64; 3], dt: f64) -> Pose {
    Pose {
        x: offset.x + dt * rate[0],
        y: offset.y + dt * rate[1],
        theta: offset.theta + dt * rate[2],
    }
}

/// Drives from `start` (an offset from `goal`) for `horizon` seconds through
/// `actuation`, RK4 at [`STEP`] (under a hold, at the longest step up to it that divides
/// the period, with (v, ω) computed at each sampling instant and held), recording every
/// step and the end.
pub fn drive(
    law: &dyn SteeringLaw,
    goal: Pose,
    start: Pose,
    horizon: f64,
    actuation: &Actuation,
) -> Run {
    let mut run = Run {
        law: law.name(),
        goal,
        steps: Vec::new(),
        stopped: None,
    };
    let disturbance = actuation.disturbance;
    let (h, per_sample) = match actuation.hold {
        // noise and delays act at sampling instants: without a hold, every step is one
        None if disturbance.needs_sampling() => (STEP, Some(1)),
        None => (STEP, None),
        Some(hold) => {
            let substeps = (hold.period() / STEP).ceil().max(1.0);
            (hold.period() / substeps, Some(substeps as usize))
        }
    };
    let steps = (horizon / h).round() as usize;
    let mut noise = disturbance.noise.map(NoiseSource::new);
    let mut offset = start;
    let mut held = None;
    // the command of the last sampling instant, for a one-sample delay
    let mut pending = Velocity { v: 0.0, omega: 0.0 };
    for i in 0..=steps {
        let t = i as f64 * h;
        let sampling = per_sample.map_or(true, |n| i % n == 0);
        let velocity = match held.filter(|_| !sampling) {
            Some(velocity) => Ok(velocity),
            None => {
                let measured = match noise.as_mut() {
                    Some(source) => {
                        let [dx, dy, dtheta] = source.draw();
                        Pose {
                            x: offset.x + dx,
                            y: offset.y + dy,
                            theta: offset.theta + dtheta,
                        }
                    }
                    None => offset,
                };
                command(law, &measured, actuation).map(|computed| match disturbance.delay {
                    true => std::mem::replace(&mut pending, computed),
                    false => computed,
                })
            }
        };
        let velocity = match velocity {
            Ok(velocity) => velocity,
            Err(error) => {
                run.stopped = Some(error);
                break;
            }
        };
        held = Some(velocity);
        run.steps.push(Step {
            t,
            offset,
            velocity,
        });
        if i == steps {
            break;
        }
        let next = match per_sample {
            None => rk4_step(goal.theta, &offset, velocity, h, |at| {
                command(law, at, actuation)
            }),
            Some(_) => rk4_step(goal.theta, &offset, velocity, h, |_| Ok(velocity)),
        };
        match next {
            Ok(next) => offset = next,
            Err(error) => {
                run.stopped = Some(error);
                break;
            }
        }
    }
    run
}

/// One RK4 step of size `h` from `offset`, where the robot's inputs are `velocity` and,
/// at the intermediate stages, `velocity_at` (the law's command, or the held value).
fn rk4_step(
    goal_heading: f64,
    offset: &Pose,
    velocity: Velocity,
    h: f64,
    velocity_at: impl Fn(&Pose) -> Result<Velocity, SteeringError>,
) -> Result<Pose, SteeringError> {
    let slope = |offset: &Pose| {
        velocity_at(offset).map(|velocity| rate(goal_heading + offset.theta, velocity))
    };
    let k1 = rate(goal_heading + offset.theta, velocity);
    let k2 = slope(&moved(offset, k1, 0.5 * h))?;
    let k3 = slope(&moved(offset, k2, 0.5 * h))?;
    let k4 = slope(&moved(offset, k3, h))?;
    let average = [0, 1, 2].map(|i| (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]) / 6.0);
    Ok(moved(offset, average, h))
}

impl Run {
    /// The pose at `step`.
    pub fn pose(&self, step: &Step) -> Pose {
        Pose {
            x: self.goal.x + step.offset.x,
            y: self.goal.y + step.offset.y,
            theta: self.goal.theta + step.offset.theta,
        }
    }

    /// The poses about every 10 ms, for a figure.
    pub fn poses(&self) -> Vec<Pose> {
        let step = match self.steps.as_slice() {
            [first, second, ..] => second.t - first.t,
            _ => STEP,
        };
        let stride = ((0.01 / step).round() as usize).max(1);
        self.steps
            .iter()
            .step_by(stride)
            .map(|s| self.pose(s))
            .collect()
    }

    /// The largest of |x − xd|, |y − yd| and |θ ⊖ θd| at `step`.
    pub fn error(step: &Step) -> f64 {
        let offset = step.offset;
        offset
            .x
            .abs()
            .max(offset.y.abs())
            .max(wrap(offset.theta).abs())
    }

    /// The error at the last step (infinite for a run with none).
    pub fn final_error(&self) -> f64 {
        self.steps.last().map_or(f64::INFINITY, Run::error)
    }

    /// The first time from which the error stays within `tolerance` to the end of a run
    /// that did not stop early.
    pub fn settling_time(&self, tolerance: f64) -> Option<f64> {
        if self.stopped.is_some() {
            return None;
        }
        match self.steps.iter().rposition(|s| Run::error(s) > tolerance) {
            None => self.steps.first().map(|s| s.t),
            Some(i) => self.steps.get(i + 1).map(|s| s.t),
        }
    }

    /// ∫ |v| dt, the length of the path (trapezoidal rule over the steps).
    pub fn path_length(&self) -> f64 {
        self.integral(|v| v.v.abs())
    }

    /// ∫ (v² + ω²) dt, the control effort.
    pub fn effort(&self) -> f64 {
        self.integral(|v| v.v * v.v + v.omega * v.omega)
    }

    /// max |v| and max |ω| over the run.
    pub fn peak_inputs(&self) -> (f64, f64) {
        self.steps.iter().fold((0.0, 0.0), |(v, omega), s| {
            (v.max(s.velocity.v.abs()), omega.max(s.velocity.omega.abs()))
        })
    }

    fn integral(&self, f: impl Fn(&Velocity) -> f64) -> f64 {
        self.steps
            .windows(2)
            .map(|pair| {
                0.5 * (pair[1].t - pair[0].t) * (f(&pair[0].velocity) + f(&pair[1].velocity))
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Straight ahead at v = 1 − t/2 for 2 s: the measures have closed forms.
    struct Braking;

    impl SteeringLaw for Braking {
        fn name(&self) -> &'static str {
            "braking"
        }

        fn velocity(&self, offset: &Pose) -> Result<Velocity, SteeringError> {
            // x(t) = −1 + t − t²/4, so v = 1 − t/2 = √(−x) along the run
            Ok(Velocity {
                v: (-offset.x).max(0.0).sqrt(),
                omega: 0.0,
            })
        }
    }

    #[test]
    fn the_measures_of_a_run_are_its_integrals() {
        let start = Pose {
            x: -1.0,
            y: 0.0,
            theta: 0.0,
        };
        let goal = Pose {
            x: 0.0,
            y: 0.0,
            theta: 0.0,
        };
        let run = drive(&Braking, goal, start, 1.0, &Actuation::default());
        assert!(run.stopped.is_none());
        let last = run.steps.last().unwrap();
        // x(1) = −1/4, ∫|v| = 3/4, ∫v² = ∫(1 − t/2)² = 7/12
        assert_relative_eq!(last.offset.x, -0.25, max_relative = 1e-4);
        assert_relative_eq!(run.path_length(), 0.75, max_relative = 1e-4);
        assert_relative_eq!(run.effort(), 7.0 / 12.0, max_relative = 1e-4);
        assert_relative_eq!(run.peak_inputs().0, 1.0);
        // the error 1/4 is never within 0.1: no settling time; within 1 from the start
        assert_eq!(run.settling_time(0.1), None);
        assert_eq!(run.settling_time(1.0), Some(0.0));
    }
}
