//! The loop every integrator shares: modes and their switches, the zero-order hold's
//! sampling instants, recording, the output grid, the run statistics, stopping on an
//! error. An integrator supplies only its step.

use crate::control::Control;
use crate::error::ControlError;
use crate::simulate::closed_loop::{add, Held};
use crate::simulate::dense::{End, Segment};
use crate::simulate::noise::NoiseSource;
use crate::simulate::statistics::Watcher;
use crate::simulate::stops::Stops;
use crate::simulate::{ClosedLoop, Output, SimulationError, StopReason, Trajectory};
use crate::system::ControlledSystem;

/// The width in time to which a hybrid switch is located inside a step, s.
const SWITCH_TOLERANCE: f64 = 1e-11;

/// One step of an integrator.
pub(crate) trait Step {
    /// Advances `state` by at most `h_max`, where the control at `state` is `control` and
    /// the mode and measurement error are `held`; returns the new state and the step
    /// taken, and counts rejected attempts in `rejected`.
    fn step<S: ControlledSystem>(
        &mut self,
        closed_loop: &ClosedLoop<'_, S>,
        state: &[f64; 3],
        control: Control,
        held: Held,
        h_max: f64,
        rejected: &mut usize,
    ) -> Result<([f64; 3], f64), StopReason>;

    /// Advances `state` by exactly `h`, no longer than a step [`Step::step`] accepted from
    /// it (so without error control): the state there.
    fn step_exactly<S: ControlledSystem>(
        &mut self,
        closed_loop: &ClosedLoop<'_, S>,
        state: &[f64; 3],
        control: Control,
        held: Held,
        h: f64,
    ) -> Result<[f64; 3], ControlError>;
}

/// Runs `closed_loop` from ξ0 to `horizon` with `stepper`.
///
/// Without a hold the controller measures at every step's start; under a zero-order hold
/// only at the sampling instants t_k, where a step always ends, and in between the
/// stepper integrates with the held input.
///
/// # Panics
///
/// If `horizon` is negative or not finite, or an output interval is not positive and
/// finite: such a run would never end.
pub(crate) fn drive<S: ControlledSystem>(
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
    let offset = draw();
    let mode = closed_loop.initial_mode(&add(state, offset));
    let mut watcher = Watcher::start(closed_loop, &state);
    let first = Held {
        mode,
        offset,
        input: None,
    };
    let (mut held, mut control) = match closed_loop
        .hold_at(&state, first)
        .and_then(|held| Ok((held, closed_loop.control_held(&state, held)?)))
    {
        Ok(start) => start,
        Err(error) => return finish(run, watcher, closed_loop, (0.0, error.into())),
    };
    watcher.applied(control);
    let mut stops = Stops::new(horizon, output, closed_loop.hold);
    let (mut t, mut recorded) = (0.0, true);
    loop {
        if recorded || output == Output::Steps {
            run.samples
                .push(closed_loop.sample(t, &state, control, held.mode));
        }
        if t >= horizon {
            return finish(run, watcher, closed_loop, None);
        }
        let stop = stops.next(t);
        let start = End {
            state,
            rate: closed_loop.velocity_under(&state, control),
            control,
        };
        let stepped = stepper
            .step(
                closed_loop,
                &state,
                control,
                held,
                stop.time - t,
                &mut run.rejected,
            )
            .and_then(|taken| cut_at_switch(closed_loop, stepper, &start, held, taken));
        let (next, h, switched) = match stepped {
            Ok(stepped) => stepped,
            Err(error) => return finish(run, watcher, closed_loop, (t, error)),
        };
        run.steps += 1;
        // a step equal to the remainder up to rounding lands on the stop
        let landed = h >= (stop.time - t) * (1.0 - 1e-9);
        let t1 = if landed { stop.time } else { t + h };
        recorded = landed && stop.recorded;
        if switched {
            watcher.switch(t1);
        }
        let mut measured = held;
        if switched {
            measured.mode = closed_loop.next_mode(&add(next, held.offset), held.mode);
        }
        if closed_loop.hold.is_none() || (landed && stop.sampling) {
            let offset = draw();
            let mode = closed_loop.next_mode(&add(next, offset), measured.mode);
            measured = Held {
                mode,
                offset,
                input: None,
            };
        }
        if switched != (measured.mode != held.mode) {
            // the new measurement moved the mode again
            watcher.switch(t1);
        }
        let end = match end_of_step(closed_loop, &next, held, measured) {
            Ok(end) => end,
            Err(error) => return finish(run, watcher, closed_loop, (t1, error.into())),
        };
        watcher.observe(
            closed_loop,
            Segment {
                t0: t,
                t1,
                held,
                start,
                end: end.2,
            },
        );
        (state, held, control, t) = (next, end.0, end.1, t1);
    }
}

/// The step's end at `next`: what the controller holds for the next step after
/// `measured` there, with its control, and the end of this step, in `held` (one
/// evaluation when the two are the same).
fn end_of_step<S: ControlledSystem>(
    closed_loop: &ClosedLoop<'_, S>,
    next: &[f64; 3],
    held: Held,
    measured: Held,
) -> Result<(Held, Control, End), ControlError> {
    let next_held = closed_loop.hold_at(next, measured)?;
    let next_control = closed_loop.control_held(next, next_held)?;
    let control = if next_held == held {
        next_control
    } else {
        closed_loop.control_held(next, held)?
    };
    let end = End {
        state: *next,
        rate: closed_loop.velocity_under(next, control),
        control,
    };
    Ok((next_held, next_control, end))
}

/// The step taken from `start` (to `next` after `h`), cut back to where the hybrid mode
/// changes if it does inside it (Proposition 4: ρα reaching ε, or the hysteresis band's
/// edge): the switch is an event of the continuous path, located by bisection on the
/// step size to [`SWITCH_TOLERANCE`], the state returned on the new mode's side. Under a
/// zero-order hold the controller sees the state only at the sampling instants, so the
/// mode changes only there and a step is never cut.
fn cut_at_switch<S: ControlledSystem>(
    closed_loop: &ClosedLoop<'_, S>,
    stepper: &mut impl Step,
    start: &End,
    held: Held,
    (next, h): ([f64; 3], f64),
) -> Result<([f64; 3], f64, bool), StopReason> {
    let switches =
        |state: &[f64; 3]| closed_loop.next_mode(&add(*state, held.offset), held.mode) != held.mode;
    if closed_loop.hold.is_some() || !switches(&next) {
        return Ok((next, h, false));
    }
    let (mut lo, mut hi, mut at_hi) = (0.0, h, next);
    while hi - lo > SWITCH_TOLERANCE {
        let mid = 0.5 * (lo + hi);
        let state = stepper.step_exactly(closed_loop, &start.state, start.control, held, mid)?;
        if switches(&state) {
            (hi, at_hi) = (mid, state);
        } else {
            lo = mid;
        }
    }
    Ok((at_hi, hi, true))
}

/// The run with its statistics, and the time and error that stopped it early, if any.
fn finish<S: ControlledSystem>(
    mut run: Trajectory,
    watcher: Watcher,
    closed_loop: &ClosedLoop<'_, S>,
    stopped: impl Into<Option<(f64, StopReason)>>,
) -> Trajectory {
    run.stopped = stopped
        .into()
        .map(|(t, error)| SimulationError { t, error });
    run.statistics = watcher.finish(closed_loop);
    run
}

/// `a + h b`.
pub(crate) fn axpy(a: &[f64; 3], h: f64, b: &[f64; 3]) -> [f64; 3] {
    [a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]]
}
