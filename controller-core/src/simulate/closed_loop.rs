//! A system closed by its law: which law, in which coordinates, through which input
//! limits and hold.

use crate::control::{Control, Limits};
use crate::error::ControlError;
use crate::hybrid::{Hybrid, Mode};
use crate::simulate::hold::Hold;
use crate::simulate::noise::MeasurementNoise;
use crate::simulate::trajectory::Sample;
use crate::system::ControlledSystem;

/// Which law closes the loop.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Law {
    /// The polar law (27), (31) everywhere.
    Original,
    /// The hybrid law of Proposition 4.
    Hybrid(Hybrid),
}

/// What the integrator carries as the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Coordinates {
    /// ξ, as measured; x = ξ − ξd is formed when the law needs it, and cancels when small.
    Original,
    /// x = ξ − ξd itself; ξ = x + ξd is formed only for the vector fields.
    Error,
}

/// A system, the law that closes it, the coordinates it is integrated in, the noise on
/// what the controller measures, the limits on its inputs, the hold between controller
/// and plant, and the levels of ‖x‖ whose first crossing a run locates.
#[derive(Clone, Copy, Debug)]
pub struct ClosedLoop<'a, S> {
    /// The system.
    pub system: &'a S,
    /// The law.
    pub law: Law,
    /// The integrated coordinates.
    pub coordinates: Coordinates,
    /// Noise added to the measured state, if any.
    pub noise: Option<MeasurementNoise>,
    /// The inputs' limits, if any: the law's control is scaled into them
    /// ([`Control::limited`]).
    pub limits: Option<Limits>,
    /// A zero-order hold, if the control is sampled; else it is continuous.
    pub hold: Option<Hold>,
    /// Thresholds whose first crossing by ‖x‖ a run locates inside its step
    /// ([`Trajectory::first_time_below`](crate::simulate::Trajectory::first_time_below)).
    pub thresholds: &'a [f64],
}

/// What the controller holds through one step: its mode, its measurement error (the
/// measured state is the true state plus `offset`), and under a zero-order hold the
/// input it computed at the last sampling instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Held {
    pub(crate) mode: Option<Mode>,
    pub(crate) offset: [f64; 3],
    pub(crate) input: Option<Control>,
}

impl<'a, S: ControlledSystem> ClosedLoop<'a, S> {
    /// `system` under its original law, integrated in ξ.
    pub fn new(system: &'a S) -> Self {
        ClosedLoop {
            system,
            law: Law::Original,
            coordinates: Coordinates::Original,
            noise: None,
            limits: None,
            hold: None,
            thresholds: &[],
        }
    }

    /// The same loop with white measurement noise of standard deviation `sigma`.
    pub fn with_noise(self, sigma: f64, seed: u64) -> Self {
        ClosedLoop {
            noise: Some(MeasurementNoise { sigma, seed }),
            ..self
        }
    }

    /// The same loop under the hybrid law.
    pub fn with_hybrid(self, hybrid: Hybrid) -> Self {
        ClosedLoop {
            law: Law::Hybrid(hybrid),
            ..self
        }
    }

    /// The same loop with its inputs scaled into `limits` ([`Control::limited`]): for this
    /// driftless system a positive time scaling, which keeps the closed-loop path.
    pub fn with_limits(self, limits: Limits) -> Self {
        ClosedLoop {
            limits: Some(limits),
            ..self
        }
    }

    /// The same loop controlled through the zero-order hold `hold`: the input computed at
    /// each sampling instant t_k = kT and held until the next.
    pub fn with_hold(self, hold: Hold) -> Self {
        ClosedLoop {
            hold: Some(hold),
            ..self
        }
    }

    /// The same loop, its runs locating the first time ‖x‖ falls below each of
    /// `thresholds`.
    pub fn watching(self, thresholds: &'a [f64]) -> Self {
        ClosedLoop { thresholds, ..self }
    }

    /// The same loop integrated in `coordinates`.
    pub fn in_coordinates(self, coordinates: Coordinates) -> Self {
        ClosedLoop {
            coordinates,
            ..self
        }
    }

    /// The integrated state for the initial condition ξ0.
    pub fn state_of(&self, xi0: [f64; 3]) -> [f64; 3] {
        match self.coordinates {
            Coordinates::Original => xi0,
            Coordinates::Error => sub(xi0, self.system.target()),
        }
    }

    /// (ξ, x) for an integrated state.
    pub fn xi_and_x(&self, state: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
        let target = self.system.target();
        match self.coordinates {
            Coordinates::Original => (*state, sub(*state, target)),
            Coordinates::Error => (add(*state, target), *state),
        }
    }

    /// The mode at the start of a run (`None` under the original law).
    pub fn initial_mode(&self, state: &[f64; 3]) -> Option<Mode> {
        match self.law {
            Law::Original => None,
            Law::Hybrid(hybrid) => Some(hybrid.initial_mode(rho_alpha(&self.xi_and_x(state).1))),
        }
    }

    /// The mode for the next step after `mode`, from the state measured at its start.
    pub fn next_mode(&self, measured: &[f64; 3], mode: Option<Mode>) -> Option<Mode> {
        match (self.law, mode) {
            (Law::Hybrid(hybrid), Some(mode)) => {
                Some(hybrid.next_mode(mode, rho_alpha(&self.xi_and_x(measured).1)))
            }
            _ => mode,
        }
    }

    /// The control the law computes at an integrated state in `mode`, measured without
    /// noise, within the limits if there are any.
    pub fn control(&self, state: &[f64; 3], mode: Option<Mode>) -> Result<Control, ControlError> {
        self.control_held(
            state,
            Held {
                mode,
                offset: [0.0; 3],
                input: None,
            },
        )
    }

    /// The control applied at `state`: the held input if there is one, else the law's
    /// at `state` as measured with the error `held.offset`, in `held.mode`, within the
    /// limits.
    #[inline]
    pub(crate) fn control_held(
        &self,
        state: &[f64; 3],
        held: Held,
    ) -> Result<Control, ControlError> {
        if let Some(input) = held.input {
            return Ok(input);
        }
        let control = self.law_at(state, held)?;
        Ok(match &self.limits {
            Some(limits) => control.limited(limits),
            None => control,
        })
    }

    /// What the controller holds after measuring at `state`: under a zero-order hold, a
    /// fresh measurement (`held.input` empty) fixes the input until the next sampling
    /// instant; otherwise `held` is kept.
    pub(crate) fn hold_at(&self, state: &[f64; 3], held: Held) -> Result<Held, ControlError> {
        match (self.hold, held.input) {
            (Some(_), None) => Ok(Held {
                input: Some(self.control_held(state, held)?),
                ..held
            }),
            _ => Ok(held),
        }
    }

    /// The law (27), (31) or (49) at `state` as measured with the error `held.offset`, in
    /// `held.mode`.
    #[inline]
    fn law_at(&self, state: &[f64; 3], held: Held) -> Result<Control, ControlError> {
        let (xi, x) = self.xi_and_x(&add(*state, held.offset));
        let mode = held.mode;
        let polar = || match self.coordinates {
            Coordinates::Original => self.system.control(&xi),
            Coordinates::Error => self.system.control_from_error(&x),
        };
        match mode {
            None => polar(),
            Some(mode) => Hybrid::control_in_mode(self.system, mode, &xi, &x, polar),
        }
    }

    /// The state's rate of change ẋ = g1 u1 + g2 u2 (the same in both coordinates): the
    /// vector fields at the true state, the control at the measured one.
    #[inline]
    pub(crate) fn velocity(&self, state: &[f64; 3], held: Held) -> Result<[f64; 3], ControlError> {
        let control = self.control_held(state, held)?;
        Ok(self.velocity_under(state, control))
    }

    /// ẋ under a given control.
    pub fn velocity_under(&self, state: &[f64; 3], control: Control) -> [f64; 3] {
        let (xi, _) = self.xi_and_x(state);
        let (g1, g2) = (self.system.g1(&xi), self.system.g2(&xi));
        [0, 1, 2].map(|i| g1[i] * control.u1 + g2[i] * control.u2)
    }

    /// The record of time `t` at `state`, with the control applied there.
    pub fn sample(&self, t: f64, state: &[f64; 3], control: Control, mode: Option<Mode>) -> Sample {
        let (xi, x) = self.xi_and_x(state);
        let g2 = self.system.g2(&xi);
        Sample {
            t,
            xi,
            x,
            control,
            alpha: crate::angle::arg(x[1], x[2]),
            beta: crate::angle::arg(g2[1], g2[2]),
            rho_alpha: rho_alpha(&x),
            mode,
        }
    }
}

/// ρα = ‖x*‖.
fn rho_alpha(x: &[f64; 3]) -> f64 {
    crate::math::sqrt(x[1] * x[1] + x[2] * x[2])
}

/// `a + b`.
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
