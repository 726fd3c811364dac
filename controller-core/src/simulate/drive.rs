//! The loop every integrator shares: modes, recording, the output grid, stopping on an
//! error. An integrator supplies only its step.

use crate::control::Control;
use crate::error::ControlError;
use crate::simulate::closed_loop::{add, Held};
use crate::simulate::noise::NoiseSource;
use crate::simulate::{ClosedLoop, Output, SimulationError, Trajectory};
use crate::system::PolarSystem;

/// One step of an integrator.
pub(crate) trait Step {
    /// Advances `state` by at most `h_max`, where the control at `state` is `control` and
    /// the mode and measurement error are `held`; returns the new state and the step
    /// taken, and counts rejected attempts in `rejected`.
    fn step<S: PolarSystem>(
        &mut self,
        closed_loop: &ClosedLoop<'_, S>,
        state: &[f64; 3],
        control: Control,
        held: Held,
        h_max: f64,
        rejected: &mut usize,
    ) -> Result<([f64; 3], f64), ControlError>;
}

/// Runs `closed_loop` from ξ0 to `horizon` with `stepper`.
///
/// # Panics
///
/// If `horizon` is negative or not finite, or an output interval is not positive and
/// finite: such a run would never end.
pub(crate) fn drive<S: PolarSystem>(
    closed_loop: &ClosedLoop<'_, S>,
    xi0: [f64; 3],
    horizon: f64,
    output: Output,
    stepper: &mut impl Step,
) -> Trajectory {
    assert!(
        horizon.is_finite() && horizon >= 0.0,
        "the horizon must be finite and non-negative, got {horizon}"
    );
    if let Output::Every(interval) = output {
        assert!(
            interval.is_finite() && interval > 0.0,
            "the output interval must be positive, got {interval}"
        );
    }
    let mut run = Trajectory::default();
    let mut noise = closed_loop.noise.map(NoiseSource::new);
    let mut draw = || noise.as_mut().map_or([0.0; 3], NoiseSource::draw);
    let mut state = closed_loop.state_of(xi0);
    let mut offset = draw();
    let mut mode = closed_loop.initial_mode(&add(state, offset));
    let (mut t, mut on_grid, mut grid_index) = (0.0, true, 0u64);
    loop {
        let held = Held { mode, offset };
        let control = match closed_loop.control_held(&state, held) {
            Ok(control) => control,
            Err(error) => return stop(run, t, error),
        };
        if on_grid || output == Output::Steps {
            run.samples
                .push(closed_loop.sample(t, &state, control, mode));
        }
        if t >= horizon {
            return run;
        }
        let target = next_stop(t, horizon, output, &mut grid_index);
        match stepper.step(
            closed_loop,
            &state,
            control,
            held,
            target - t,
            &mut run.rejected,
        ) {
            Ok((next, h)) => {
                state = next;
                // a step equal to the remainder up to rounding lands on the output time
                on_grid = h >= (target - t) * (1.0 - 1e-9);
                t = if on_grid { target } else { t + h };
                run.steps += 1;
            }
            Err(error) => return stop(run, t, error),
        }
        offset = draw();
        mode = closed_loop.next_mode(&add(state, offset), mode);
    }
}

fn stop(mut run: Trajectory, t: f64, error: ControlError) -> Trajectory {
    run.stopped = Some(SimulationError { t, error });
    run
}

/// The next instant to stop at after `t`: the next grid time or the horizon, whichever
/// comes first.
fn next_stop(t: f64, horizon: f64, output: Output, grid_index: &mut u64) -> f64 {
    match output {
        Output::Steps => horizon,
        Output::Every(interval) => {
            while grid_time(*grid_index, interval) <= t {
                *grid_index += 1;
            }
            grid_time(*grid_index, interval).min(horizon)
        }
    }
}

/// The `index`-th output time: `index / rate` when the rate 1/interval is a whole number,
/// so 837 × 0.01 s is written 8.37, not 8.370000000000001.
fn grid_time(index: u64, interval: f64) -> f64 {
    let rate = 1.0 / interval;
    if rate.fract() == 0.0 {
        index as f64 / rate
    } else {
        index as f64 * interval
    }
}

/// `a + h b`.
pub(crate) fn axpy(a: &[f64; 3], h: f64, b: &[f64; 3]) -> [f64; 3] {
    [a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]]
}
