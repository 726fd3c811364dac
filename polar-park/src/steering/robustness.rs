//! The question after speed: does a law still park when the loop is a real robot's? Each
//! law runs, within the comparison's limits, under one perturbation at a time, seeded:
//!
//! - `noise`: the pose measured with white Gaussian noise, σ = 1 cm on x and y and
//!   0.01 rad on θ, at 20 Hz (the toolkit's seeded generator, as `polar simulate
//!   --noise`);
//! - `hold`: a zero-order hold of a period drawn uniformly in [0.01, 0.2] s;
//! - `delay`: a one-sample delay at a period drawn the same way;
//! - `gain-0.9`, `gain-1.1`: v and ω delivered at 0.9 (1.1) times the command.
//!
//! A run succeeds when it ends within 0.01 of the goal (the largest of |x − xd|,
//! |y − yd|, |θ ⊖ θd|) by the horizon; its time is the first from which it stays there.

use controller_core::simulate::{Hold, MeasurementNoise, NoiseSource};

use super::{Actuation, Disturbance, Law, LawGains, Manoeuvre, VelocityLimits};

/// The tolerance of a successful run.
pub const SUCCESS: f64 = 0.01;

/// The sampling period of the noisy measurement, s.
pub const NOISE_PERIOD: f64 = 0.05;

/// The most seeded runs per law, manoeuvre and perturbation: 7 × 4 × 3 × 10⁴ runs of
/// 60 s is about an hour of work.
pub const MAX_RUNS: usize = 10_000;

/// One perturbation of the loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Perturbation {
    /// Pose noise, σ 1 cm and 0.01 rad, at 20 Hz.
    Noise,
    /// A zero-order hold of a period up to 0.2 s.
    Hold,
    /// A one-sample delay at a period up to 0.2 s.
    Delay,
    /// v and ω both scaled by this factor at the actuators.
    Gain(f64),
}

impl Perturbation {
    /// Every perturbation of the study, in its table's order.
    pub const ALL: [Perturbation; 5] = [
        Perturbation::Noise,
        Perturbation::Hold,
        Perturbation::Delay,
        Perturbation::Gain(0.9),
        Perturbation::Gain(1.1),
    ];

    /// The key in tables and JSON.
    pub fn key(&self) -> String {
        match self {
            Perturbation::Noise => "noise".to_owned(),
            Perturbation::Hold => "hold".to_owned(),
            Perturbation::Delay => "delay".to_owned(),
            Perturbation::Gain(factor) => format!("gain-{factor}"),
        }
    }

    /// The perturbation of key `key` (as [`key`](Self::key) writes it; a gain error
    /// `gain-F` of any positive finite F), or `None`.
    pub fn from_key(key: &str) -> Option<Perturbation> {
        match key {
            "noise" => Some(Perturbation::Noise),
            "hold" => Some(Perturbation::Hold),
            "delay" => Some(Perturbation::Delay),
            _ => {
                let factor: f64 = key.strip_prefix("gain-")?.parse().ok()?;
                (factor.is_finite() && factor > 0.0).then_some(Perturbation::Gain(factor))
            }
        }
    }

    /// Whether the seed changes the run (a gain error is the same every time).
    pub fn is_random(&self) -> bool {
        !matches!(self, Perturbation::Gain(_))
    }

    /// The seeds of a study of `runs` runs: 0, 1, …, `runs` − 1, or only 0 for a
    /// perturbation no seed changes.
    pub fn seeds(&self, runs: usize) -> std::ops::Range<u64> {
        0..if self.is_random() { runs as u64 } else { 1 }
    }

    /// The loop of the run seeded `seed`, within `limits`.
    pub fn actuation(&self, seed: u64, limits: VelocityLimits) -> Actuation {
        // the period of a hold or a delay, uniform in [0.01, 0.2] s, from its own stream
        let period = || {
            let mut source = NoiseSource::new(MeasurementNoise {
                sigma: 0.0,
                seed: seed ^ 0x5eed_0f7e_410d,
            });
            Hold::new(0.01 + 0.19 * source.uniform()).expect("a positive period")
        };
        let base = Actuation {
            limits: Some(limits),
            ..Actuation::default()
        };
        match *self {
            Perturbation::Noise => Actuation {
                hold: Some(Hold::new(NOISE_PERIOD).expect("a positive period")),
                disturbance: Disturbance {
                    noise: Some(MeasurementNoise { sigma: 0.01, seed }),
                    ..Disturbance::default()
                },
                ..base
            },
            Perturbation::Hold => Actuation {
                hold: Some(period()),
                ..base
            },
            Perturbation::Delay => Actuation {
                hold: Some(period()),
                disturbance: Disturbance {
                    delay: true,
                    ..Disturbance::default()
                },
                ..base
            },
            Perturbation::Gain(factor) => Actuation {
                disturbance: Disturbance {
                    gain: (factor, factor),
                    ..Disturbance::default()
                },
                ..base
            },
        }
    }
}

/// One seeded run: its time to stay within [`SUCCESS`], `None` for a failed run, and its
/// path length, `None` where the law is not defined for the manoeuvre or the run ends in
/// no number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// The time from which the run stays within [`SUCCESS`] of the goal, if it ends there.
    pub time: Option<f64>,
    /// The path's length, m, if the run has one.
    pub path: Option<f64>,
}

impl Outcome {
    /// `law` at `gains` on `manoeuvre` under `perturbation`, seeded `seed`, `horizon`
    /// seconds within `limits`. A law not defined for the manoeuvre fails.
    pub fn of(
        law: Law,
        gains: &LawGains,
        manoeuvre: &Manoeuvre,
        perturbation: Perturbation,
        seed: u64,
        horizon: f64,
        limits: VelocityLimits,
    ) -> Self {
        let actuation = perturbation.actuation(seed, limits);
        match manoeuvre.drive_with(law, gains, horizon, &actuation) {
            Ok(run) => {
                let ends_there = run.stopped.is_none() && run.final_error() <= SUCCESS;
                Outcome {
                    time: run.settling_time(SUCCESS).filter(|_| ends_there),
                    // a run that blew up has no length
                    path: Some(run.path_length()).filter(|p| p.is_finite()),
                }
            }
            Err(_) => Outcome {
                time: None,
                path: None,
            },
        }
    }
}

/// Runs of a law on one manoeuvre (or pooled over several) under one perturbation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Robustness {
    /// Each run's outcome, seeds 0, 1, … (one for a gain error, which no seed changes).
    pub outcomes: Vec<Outcome>,
}

impl Robustness {
    /// `law` at `gains` on `manoeuvre` under `perturbation`, `runs` seeds (one for a gain
    /// error), `horizon` seconds each, within `limits`.
    pub fn of(
        law: Law,
        gains: &LawGains,
        manoeuvre: &Manoeuvre,
        perturbation: Perturbation,
        runs: usize,
        horizon: f64,
        limits: VelocityLimits,
    ) -> Self {
        let outcomes = (perturbation.seeds(runs))
            .map(|seed| Outcome::of(law, gains, manoeuvre, perturbation, seed, horizon, limits))
            .collect();
        Robustness { outcomes }
    }

    /// How many runs.
    pub fn runs(&self) -> usize {
        self.outcomes.len()
    }

    /// The share of runs that succeeded (NaN for no runs).
    pub fn success_rate(&self) -> f64 {
        self.successes().count() as f64 / self.runs() as f64
    }

    /// The median and the 95th percentile of the successful runs' times.
    pub fn time_percentiles(&self) -> Option<(f64, f64)> {
        let times: Vec<f64> = self.successes().filter_map(|o| o.time).collect();
        Some((percentile(&times, 0.5)?, percentile(&times, 0.95)?))
    }

    /// The median path length of the successful runs.
    pub fn median_path(&self) -> Option<f64> {
        let paths: Vec<f64> = self.successes().filter_map(|o| o.path).collect();
        percentile(&paths, 0.5)
    }

    fn successes(&self) -> impl Iterator<Item = &Outcome> {
        self.outcomes.iter().filter(|o| o.time.is_some())
    }
}

impl FromIterator<Outcome> for Robustness {
    fn from_iter<I: IntoIterator<Item = Outcome>>(outcomes: I) -> Self {
        Robustness {
            outcomes: outcomes.into_iter().collect(),
        }
    }
}

/// One law, manoeuvre and perturbation of a study, and its runs.
pub type Case = (Law, Manoeuvre, Perturbation, Robustness);

/// The study's table, one row per law and perturbation with the runs of every manoeuvre
/// pooled: runs, success rate, median and 95th-percentile time, median path. The laws
/// come in [`Law::ALL`]'s order, the perturbations in the study's.
pub fn robustness_table(study: &[Case]) -> String {
    let mut table = String::from(
        "| law | perturbation | runs | success | median t [s] | 95th pct t [s] | median path [m] |\n\
         |---|---|---|---|---|---|---|\n",
    );
    let mut perturbations: Vec<Perturbation> = Vec::new();
    for (_, _, perturbation, _) in study {
        if !perturbations.contains(perturbation) {
            perturbations.push(*perturbation);
        }
    }
    for law in Law::ALL {
        for &perturbation in &perturbations {
            let pooled: Robustness = (study.iter())
                .filter(|(l, _, p, _)| *l == law && *p == perturbation)
                .flat_map(|(.., outcome)| outcome.outcomes.iter().copied())
                .collect();
            if pooled.runs() == 0 {
                continue;
            }
            let (median, p95) = pooled
                .time_percentiles()
                .map_or(("–".to_owned(), "–".to_owned()), |(m, p)| {
                    (format!("{m:.2}"), format!("{p:.2}"))
                });
            let path = pooled
                .median_path()
                .map_or("–".to_owned(), |p| format!("{p:.2}"));
            table += &format!(
                "| {} | {} | {} | {:.1} % | {median} | {p95} | {path} |\n",
                law.name(),
                perturbation.key(),
                pooled.runs(),
                100.0 * pooled.success_rate()
            );
        }
    }
    table
}

/// The `q` quantile of `values` by the nearest rank (the smallest value with at least a
/// share `q` of the values at or below it); `None` for no values.
pub fn percentile(values: &[f64], q: f64) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let rank = (q * sorted.len() as f64).ceil().max(1.0) as usize;
    sorted.get(rank - 1).copied()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steering::MANOEUVRES;

    fn limits() -> VelocityLimits {
        VelocityLimits::new(1.0, 1.0).unwrap()
    }

    #[test]
    fn nearest_rank_percentiles() {
        let values = [5.0, 1.0, 4.0, 2.0, 3.0];
        assert_eq!(percentile(&values, 0.5), Some(3.0));
        assert_eq!(percentile(&values, 0.95), Some(5.0));
        assert_eq!(percentile(&values, 0.2), Some(1.0));
        assert_eq!(percentile(&[], 0.5), None);
    }

    #[test]
    fn keys_read_back() {
        for perturbation in Perturbation::ALL {
            assert_eq!(
                Perturbation::from_key(&perturbation.key()),
                Some(perturbation)
            );
        }
        assert_eq!(
            Perturbation::from_key("gain-1.25"),
            Some(Perturbation::Gain(1.25))
        );
        for bad in [
            "", "gain-", "gain-0", "gain--1", "gain-inf", "gain-NaN", "Noise",
        ] {
            assert_eq!(Perturbation::from_key(bad), None, "{bad}");
        }
    }

    #[test]
    fn pooled_runs_count_and_rank_only_the_successes() {
        let outcome = |time, path| Outcome {
            time,
            path: Some(path),
        };
        let study: Robustness = [
            outcome(Some(3.0), 5.0),
            outcome(None, 100.0),
            outcome(Some(1.0), 4.0),
            outcome(Some(2.0), 6.0),
        ]
        .into_iter()
        .collect();
        assert_eq!(study.runs(), 4);
        assert_eq!(study.success_rate(), 0.75);
        assert_eq!(study.time_percentiles(), Some((2.0, 3.0)));
        assert_eq!(study.median_path(), Some(5.0));
        assert_eq!(Robustness::default().time_percentiles(), None);
    }

    #[test]
    fn the_table_pools_the_manoeuvres_of_each_law_and_perturbation() {
        let outcome = |time| Outcome {
            time,
            path: Some(2.0),
        };
        let runs = |times: &[Option<f64>]| times.iter().map(|&t| outcome(t)).collect();
        let study = vec![
            (
                Law::Vfo,
                MANOEUVRES[0],
                Perturbation::Hold,
                runs(&[Some(1.0), None]),
            ),
            (
                Law::Vfo,
                MANOEUVRES[1],
                Perturbation::Hold,
                runs(&[Some(3.0), Some(2.0)]),
            ),
            (
                Law::Aicardi,
                MANOEUVRES[0],
                Perturbation::Hold,
                runs(&[None]),
            ),
        ];
        let table = robustness_table(&study);
        let rows: Vec<&str> = table.lines().skip(2).collect();
        // Aicardi comes before VFO in Law::ALL; 3 of VFO's 4 runs succeed, median 2 s
        assert_eq!(
            rows,
            [
                "| Aicardi et al. 1995 | hold | 1 | 0.0 % | – | – | – |",
                "| VFO (Michałek, Kozłowski 2010) | hold | 4 | 75.0 % | 2.00 | 3.00 | 2.00 |",
            ]
        );
    }

    #[test]
    fn seeds_draw_periods_within_their_range_and_repeat() {
        for seed in 0..50 {
            let hold = Perturbation::Hold.actuation(seed, limits()).hold.unwrap();
            assert!((0.01..=0.2).contains(&hold.period()), "{}", hold.period());
            let again = Perturbation::Hold.actuation(seed, limits()).hold.unwrap();
            assert_eq!(hold.period(), again.period());
        }
        let periods: Vec<f64> = (0..2)
            .map(|seed| {
                Perturbation::Delay
                    .actuation(seed, limits())
                    .hold
                    .unwrap()
                    .period()
            })
            .collect();
        assert_ne!(periods[0], periods[1]);
    }

    #[test]
    fn a_delay_applies_the_previous_samples_command() {
        let manoeuvre = MANOEUVRES[1];
        let actuation = Perturbation::Delay.actuation(3, limits());
        let period = actuation.hold.unwrap().period();
        let law = Law::Aicardi;
        let delayed = manoeuvre
            .drive_with(law, &law.untuned_gains(), 2.0, &actuation)
            .unwrap();
        let prompt = Actuation {
            disturbance: Disturbance::default(),
            ..actuation
        };
        let held = manoeuvre
            .drive_with(law, &law.untuned_gains(), period, &prompt)
            .unwrap();
        // nothing arrives in the first period, then the command computed at t = 0
        let per = (period / delayed.steps[1].t).round() as usize;
        assert_eq!(delayed.steps[0].velocity.v, 0.0);
        assert_eq!(delayed.steps[per].velocity, held.steps[0].velocity);
    }

    #[test]
    fn a_gain_error_scales_what_reaches_the_robot() {
        let manoeuvre = MANOEUVRES[0];
        let law = Law::Textbook;
        let slow = Perturbation::Gain(0.9).actuation(0, limits());
        let exact = Actuation {
            disturbance: Disturbance::default(),
            ..slow
        };
        let start = manoeuvre.start();
        let steering = manoeuvre.build_with(law, &law.untuned_gains()).unwrap();
        let commanded = super::super::command(steering.as_ref(), &start, &exact).unwrap();
        let delivered = super::super::command(steering.as_ref(), &start, &slow).unwrap();
        approx::assert_relative_eq!(delivered.v, 0.9 * commanded.v);
        approx::assert_relative_eq!(delivered.omega, 0.9 * commanded.omega);
    }

    #[test]
    fn noise_makes_seeded_runs_differ_and_repeat() {
        let manoeuvre = MANOEUVRES[1];
        let law = Law::ChainedForm;
        let run = |seed| {
            manoeuvre
                .drive_with(
                    law,
                    &law.untuned_gains(),
                    3.0,
                    &Perturbation::Noise.actuation(seed, limits()),
                )
                .unwrap()
        };
        let (a, b, again) = (run(1), run(2), run(1));
        assert_ne!(a.steps[40].velocity, b.steps[40].velocity);
        assert_eq!(a.steps[40].velocity, again.steps[40].velocity);
    }
}
