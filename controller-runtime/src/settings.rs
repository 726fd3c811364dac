//! The settings of one run as a user gives them — the flags of `polar simulate`, the
//! keywords of Python's `System.simulate` — with their defaults and the bounds on the
//! work they ask for, validated once for both fronts.
//!
//! Every refusal names its setting, as the command line spells it (`--every`) and as
//! Python does (`every`), and says the value, what was expected and, for a bound, the
//! estimate, the bound and how to raise it.

use core::fmt;

use controller_core::hybrid::Hybrid as HybridSwitch;
use controller_core::simulate::{Coordinates, Hold, MeasurementNoise};
use controller_core::{Limits, Readable};

use crate::experiments::{Integrator, Simulation};

/// How a run is integrated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Fixed-step RK4 at `dt`.
    Rk4,
    /// Adaptive Dormand–Prince 5(4) at `rtol`, `atol`.
    DormandPrince,
}

/// A run's settings, as given: what [`RunSettings::simulation`] validates into a
/// [`Simulation`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSettings {
    /// ξ(0).
    pub xi0: [f64; 3],
    /// The horizon, s.
    pub horizon: f64,
    /// The integrator.
    pub method: Method,
    /// RK4's step, s.
    pub dt: f64,
    /// Dormand–Prince's relative tolerance.
    pub rtol: f64,
    /// Dormand–Prince's absolute tolerance.
    pub atol: f64,
    /// The recording interval, s.
    pub every: f64,
    /// The hybrid law's dead zone ε (Proposition 4), if the law is hybrid.
    pub hybrid: Option<f64>,
    /// The ρα above which the hybrid law leaves its dead zone (hysteresis).
    pub hysteresis: Option<f64>,
    /// |u1| ≤ L1, |u2| ≤ L2, by one scaling factor.
    pub limits: Option<[f64; 2]>,
    /// The zero-order hold's period, s.
    pub sample_period: Option<f64>,
    /// What is integrated.
    pub coordinates: Coordinates,
    /// The standard deviation of the measurement noise.
    pub noise: Option<f64>,
    /// The noise's seed (only with `noise`).
    pub seed: Option<u64>,
    /// The most fixed steps (horizon / dt) or sampling instants (horizon / period).
    pub max_steps: f64,
    /// The most recorded samples (horizon / every).
    pub max_samples: f64,
}

impl RunSettings {
    /// The defaults of `polar simulate` and of Python's `System.simulate`: 15 s by RK4 at 1 ms, a sample every 10 ms, the original law on
    /// the error coordinates, no limits, hold or noise.
    pub const DEFAULT: RunSettings = RunSettings {
        xi0: [0.0; 3],
        horizon: 15.0,
        method: Method::Rk4,
        dt: 1e-3,
        rtol: 1e-10,
        atol: 1e-14,
        every: 0.01,
        hybrid: None,
        hysteresis: None,
        limits: None,
        sample_period: None,
        coordinates: Coordinates::Error,
        noise: None,
        seed: None,
        max_steps: Self::MAX_STEPS,
        max_samples: Self::MAX_SAMPLES,
    };

    /// The default bound on fixed steps: 3e7 RK4 steps of a compiled law are about 10 s
    /// of work (10⁴ s at 1 ms is 1e7).
    pub const MAX_STEPS: f64 = 3e7;

    /// The default bound on recorded samples: 2e6 samples are about 250 MB (10⁴ s every
    /// 10 ms is 1e6).
    pub const MAX_SAMPLES: f64 = 2e6;

    /// The smallest relative tolerance: below it the error estimate is rounding noise
    /// (a few hundred ulps), and the step control rejects every step.
    pub const RTOL_FLOOR: f64 = 1e-13;

    /// The run the settings describe, each checked in turn.
    ///
    /// # Errors
    ///
    /// The first setting out of range: not finite, not positive, longer than what it
    /// divides, or asking for more work than its bound.
    pub fn simulation(&self) -> Result<Simulation, SettingError> {
        use Setting::*;
        for (index, value) in self.xi0.iter().enumerate() {
            if !value.is_finite() {
                return Err(SettingError::new(
                    Xi0,
                    format!("must be finite; component {} is {value}", index + 1),
                ));
            }
        }
        positive(MaxSteps, self.max_steps)?;
        positive(MaxSamples, self.max_samples)?;
        let horizon = positive(Horizon, self.horizon)?;
        let every = positive(Every, self.every)?;
        within_horizon(Every, every, Some(Self::DEFAULT.every), horizon)?;
        Work {
            interval: (Every, every, Some(Self::DEFAULT.every)),
            what: "samples",
            bound: (self.max_samples, MaxSamples, Self::MAX_SAMPLES),
        }
        .check(horizon)?;
        let hold = match self.sample_period {
            Some(period) => {
                positive(SamplePeriod, period)?;
                within_horizon(SamplePeriod, period, None, horizon)?;
                Work {
                    interval: (SamplePeriod, period, None),
                    what: "sampling instants",
                    bound: (self.max_steps, MaxSteps, Self::MAX_STEPS),
                }
                .check(horizon)?;
                Some(Hold::new(period).map_err(|e| SettingError::new(SamplePeriod, e)))
            }
            None => None,
        }
        .transpose()?;
        let integrator = match self.method {
            Method::Rk4 => {
                let dt = positive(Dt, self.dt)?;
                let shortest = [(every, Every), (period_of(hold), SamplePeriod)]
                    .into_iter()
                    .filter(|(interval, _)| interval.is_finite())
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                if let Some((interval, setting)) = shortest.filter(|(i, _)| dt > *i) {
                    // the default step refused: what was given is the short interval
                    let default_step = dt == Self::DEFAULT.dt;
                    let (dt, interval) = (Readable(dt), Readable(interval));
                    return Err(if default_step {
                        SettingError::new(
                            setting,
                            format!(
                                "{interval} s is shorter than the step dt = {dt} s: give a \
                                 step of at most {interval} s too"
                            ),
                        )
                    } else {
                        SettingError::new(
                            Dt,
                            format!(
                                "{dt} s is longer than {} = {interval} s: every step ends \
                                 there, so the step would be cut to it; give a step of at \
                                 most that",
                                setting.keyword()
                            ),
                        )
                    });
                }
                Work {
                    interval: (Dt, dt, Some(Self::DEFAULT.dt)),
                    what: "steps",
                    bound: (self.max_steps, MaxSteps, Self::MAX_STEPS),
                }
                .check(horizon)?;
                Integrator::Rk4 { dt }
            }
            Method::DormandPrince => {
                let rtol = positive(Rtol, self.rtol)?;
                if !(Self::RTOL_FLOOR..=1.0).contains(&rtol) {
                    return Err(SettingError::new(
                        Rtol,
                        format!(
                            "must lie in [{:e}, 1], got {}: below the floor the error \
                             estimate is rounding noise",
                            Self::RTOL_FLOOR,
                            Readable(rtol)
                        ),
                    ));
                }
                let atol = positive(Atol, self.atol)?;
                Integrator::DormandPrince { rtol, atol }
            }
        };
        let hybrid = match (self.hybrid, self.hysteresis) {
            (Some(eps), out) => {
                positive(Hybrid, eps)?;
                Some(
                    HybridSwitch::with_hysteresis(eps, out.unwrap_or(eps))
                        .map_err(|e| SettingError::new(Hysteresis, e))?,
                )
            }
            (None, Some(_)) => {
                return Err(SettingError::new(
                    Hysteresis,
                    "needs the hybrid law: give its dead zone too".to_owned(),
                ))
            }
            (None, None) => None,
        };
        let limits = match self.limits {
            Some([u1, u2]) => {
                positive(LimitU1, u1)?;
                positive(LimitU2, u2)?;
                Some(Limits::new(u1, u2).map_err(|e| SettingError::new(LimitU1, e))?)
            }
            None => None,
        };
        let noise = match (self.noise, self.seed) {
            (Some(sigma), seed) => {
                if !(sigma.is_finite() && sigma >= 0.0) {
                    return Err(SettingError::new(
                        Noise,
                        format!(
                            "must be a finite standard deviation, at least 0, got {}",
                            Readable(sigma)
                        ),
                    ));
                }
                Some(MeasurementNoise {
                    sigma,
                    seed: seed.unwrap_or(0),
                })
            }
            (None, Some(_)) => {
                return Err(SettingError::new(
                    Seed,
                    "seeds the measurement noise: give the noise too".to_owned(),
                ))
            }
            (None, None) => None,
        };
        Ok(Simulation {
            xi0: self.xi0,
            horizon,
            hybrid,
            limits,
            hold,
            coordinates: self.coordinates,
            integrator,
            every,
            noise,
        })
    }
}

fn period_of(hold: Option<Hold>) -> f64 {
    hold.map_or(f64::INFINITY, |hold| hold.period())
}

/// `value` if positive and finite; else what is wrong, to follow the setting's name
/// (the one rule for every positive setting, here and in the app's other commands).
///
/// # Errors
///
/// `must be positive and finite, got …`.
pub fn must_be_positive(value: f64) -> Result<f64, String> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(format!(
            "must be positive and finite, got {}",
            Readable(value)
        ))
    }
}

/// `value` if positive and finite.
fn positive(setting: Setting, value: f64) -> Result<f64, SettingError> {
    must_be_positive(value).map_err(|message| SettingError::new(setting, message))
}

/// An interval that fits the horizon at least once, the refusal naming the horizon when
/// the interval is its default (so what was given is the short horizon).
fn within_horizon(
    setting: Setting,
    interval: f64,
    default: Option<f64>,
    horizon: f64,
) -> Result<(), SettingError> {
    if interval <= horizon {
        return Ok(());
    }
    let at_default = default == Some(interval);
    let (interval, horizon) = (Readable(interval), Readable(horizon));
    Err(match default {
        Some(_) if at_default => SettingError::new(
            Setting::Horizon,
            format!(
                "{horizon} s is shorter than {} = {interval} s",
                setting.keyword()
            ),
        ),
        _ => SettingError::new(
            setting,
            format!("{interval} s is longer than the horizon {horizon} s"),
        ),
    })
}

/// The work of a horizon cut into intervals within its bound, the refusal naming the
/// horizon when the interval is its default (so what was given is the long horizon).
struct Work {
    /// The setting that cuts the horizon, its value and its default.
    interval: (Setting, f64, Option<f64>),
    /// What the pieces are, plural.
    what: &'static str,
    /// The most pieces, the setting that raises it, and its default.
    bound: (f64, Setting, f64),
}

impl Work {
    fn check(&self, horizon: f64) -> Result<(), SettingError> {
        let (setting, interval, default) = self.interval;
        let (bound, raised_by, default_bound) = self.bound;
        let count = horizon / interval;
        if count <= bound {
            return Ok(());
        }
        let what = self.what;
        // a bound lowered below what the run needs: the bound was what was given
        if bound != default_bound {
            return Err(SettingError::new(
                raised_by,
                format!(
                    "{} is fewer than the {count:.3e} {what} the run asks for",
                    Readable(bound)
                ),
            ));
        }
        let (setting, message) = match default {
            Some(default) if default == interval => (
                Setting::Horizon,
                format!(
                    "{} s asks for {count:.3e} {what} of {} = {} s, more than the bound \
                     {bound:e}",
                    Readable(horizon),
                    setting.keyword(),
                    Readable(interval)
                ),
            ),
            _ => (
                setting,
                format!(
                    "asks for {count:.3e} {what} over the horizon, more than the bound {bound:e}"
                ),
            ),
        };
        Err(SettingError {
            setting,
            message,
            raise_with: Some(raised_by),
        })
    }
}

/// One setting of a run, with its names on each front.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Setting {
    Xi0,
    Horizon,
    Dt,
    Rtol,
    Atol,
    Every,
    Hybrid,
    Hysteresis,
    LimitU1,
    LimitU2,
    SamplePeriod,
    Noise,
    Seed,
    MaxSteps,
    MaxSamples,
}

impl Setting {
    /// The flag of `polar simulate`, with its dashes.
    pub fn flag(self) -> &'static str {
        match self {
            Setting::Xi0 => "--xi0",
            Setting::Horizon => "--horizon",
            Setting::Dt => "--dt",
            Setting::Rtol => "--rtol",
            Setting::Atol => "--atol",
            Setting::Every => "--every",
            Setting::Hybrid => "--hybrid",
            Setting::Hysteresis => "--hysteresis",
            Setting::LimitU1 => "--limit-u1",
            Setting::LimitU2 => "--limit-u2",
            Setting::SamplePeriod => "--sample-period",
            Setting::Noise => "--noise",
            Setting::Seed => "--seed",
            Setting::MaxSteps => "--max-steps",
            Setting::MaxSamples => "--max-samples",
        }
    }

    /// The keyword of Python's `System.simulate`.
    pub fn keyword(self) -> &'static str {
        match self {
            Setting::LimitU1 | Setting::LimitU2 => "limits",
            Setting::SamplePeriod => "sample_period",
            Setting::MaxSteps => "max_steps",
            Setting::MaxSamples => "max_samples",
            other => other.flag().trim_start_matches("--"),
        }
    }
}

/// A setting out of range. [`fmt::Display`] names it as Python does; [`Self::for_cli`]
/// as the command line does.
#[derive(Clone, Debug, PartialEq)]
pub struct SettingError {
    /// Which setting.
    pub setting: Setting,
    /// What is wrong with it, after its name.
    pub message: String,
    /// The setting that raises the bound this one exceeds, if it is a bound.
    pub raise_with: Option<Setting>,
}

impl SettingError {
    fn new(setting: Setting, message: impl ToString) -> Self {
        SettingError {
            setting,
            message: message.to_string(),
            raise_with: None,
        }
    }

    /// The message with the setting named as its flag: `--every must be positive …`.
    pub fn for_cli(&self) -> String {
        let raise = self
            .raise_with
            .map_or(String::new(), |s| format!(" (raise it with {})", s.flag()));
        format!("{} {}{raise}", self.setting.flag(), self.message)
    }
}

impl fmt::Display for SettingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.setting.keyword(), self.message)?;
        match self.raise_with {
            Some(setting) => write!(f, " (raise it with {}=)", setting.keyword()),
            None => Ok(()),
        }
    }
}

impl std::error::Error for SettingError {}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(xi0: [f64; 3]) -> RunSettings {
        RunSettings {
            xi0,
            ..RunSettings::DEFAULT
        }
    }

    fn refused(settings: RunSettings) -> SettingError {
        settings.simulation().expect_err("out of range")
    }

    #[test]
    fn the_defaults_make_the_papers_run_in_error_coordinates() {
        let simulation = run([1.0, 4.0, 6.0]).simulation().unwrap();
        assert_eq!(
            simulation,
            Simulation {
                coordinates: Coordinates::Error,
                ..Simulation::paper([1.0, 4.0, 6.0])
            }
        );
    }

    #[test]
    fn each_refusal_names_its_setting_on_both_fronts() {
        let error = refused(RunSettings {
            every: 1e-9,
            ..run([1.0, 4.0, 6.0])
        });
        assert_eq!(error.setting, Setting::Every);
        assert_eq!(
            error.for_cli(),
            "--every asks for 1.500e10 samples over the horizon, more than the bound 2e6 \
             (raise it with --max-samples)"
        );
        assert!(error.to_string().starts_with("every asks for"), "{error}");
        let error = refused(RunSettings {
            limits: Some([1.0, -2.0]),
            ..run([1.0, 4.0, 6.0])
        });
        assert_eq!(
            error.for_cli(),
            "--limit-u2 must be positive and finite, got -2"
        );
        assert!(error.to_string().starts_with("limits "), "{error}");
    }

    #[test]
    fn a_step_longer_than_what_it_lands_on_is_refused() {
        let error = refused(RunSettings {
            dt: 1.0,
            ..run([1.0, 4.0, 6.0])
        });
        assert_eq!(error.setting, Setting::Dt);
        assert!(
            error.message.contains("longer than every = 0.01 s"),
            "{error}"
        );
        let error = refused(RunSettings {
            dt: 0.005,
            sample_period: Some(0.002),
            ..run([1.0, 4.0, 6.0])
        });
        assert!(error.message.contains("sample_period = 0.002 s"), "{error}");
        // the default step against a short interval: the interval was what was given
        let error = refused(RunSettings {
            every: 1e-4,
            ..run([1.0, 4.0, 6.0])
        });
        assert_eq!(error.setting, Setting::Every, "{error}");
        let error = refused(RunSettings {
            horizon: 1e-3,
            ..run([1.0, 4.0, 6.0])
        });
        assert_eq!(error.setting, Setting::Horizon, "{error}");
    }

    #[test]
    fn work_past_its_bound_is_refused_until_the_bound_is_raised() {
        let long = RunSettings {
            horizon: 1e6,
            every: 1.0,
            ..run([1.0, 4.0, 6.0])
        };
        let error = refused(long);
        assert_eq!(
            (error.setting, error.raise_with),
            (Setting::Horizon, Some(Setting::MaxSteps))
        );
        assert!(
            error.message.contains("1.000e9 steps of dt = 0.001 s"),
            "{error}"
        );
        let raised = RunSettings {
            max_steps: 1e10,
            ..long
        };
        assert!(raised.simulation().is_ok());
    }

    #[test]
    fn tolerances_have_a_floor_and_a_seed_needs_noise() {
        let dopri = RunSettings {
            method: Method::DormandPrince,
            ..run([1.0, 4.0, 6.0])
        };
        for rtol in [1e-300, 0.0, f64::NAN, 2.0] {
            let error = refused(RunSettings { rtol, ..dopri });
            assert_eq!(error.setting, Setting::Rtol, "{rtol}: {error}");
        }
        assert!(dopri.simulation().is_ok());
        let error = refused(RunSettings {
            seed: Some(3),
            ..run([1.0, 4.0, 6.0])
        });
        assert_eq!(error.setting, Setting::Seed);
    }

    #[test]
    fn tiny_and_huge_values_print_in_scientific_notation() {
        let error = refused(RunSettings {
            horizon: -1e-300,
            ..run([1.0, 4.0, 6.0])
        });
        assert_eq!(
            error.to_string(),
            "horizon must be positive and finite, got -1e-300"
        );
    }
}
