//! Every law tuned for one job: the gains that minimise one objective on the four
//! manoeuvres, under the same input limits, by Nelder–Mead (the argmin crate).
//!
//! The objective is J = Σ (t₁₀⁻³ + w ∫(v² + ω²) dt) over the manoeuvres the law is
//! defined for, each driven within the limits for the horizon. A manoeuvre not within
//! 1e-3 of its goal by then counts the horizon times 1 + ln(e/1e-3), e its final error,
//! so that the search still sees which way is better; one the law stops on, or that
//! ends in no number, counts [`STOPPED`].
//!
//! The search runs over unconstrained parameters p, mapped to gains that meet each law's
//! published stability conditions by construction ([`LawGains::from_params`]):
//!
//! - the paper's law: k1, k2, c = exp p (positive), m = 3 kept (odd);
//! - Aicardi et al.: γ, h, k = exp p (positive);
//! - the textbook law: kρ = exp p₀ > 0, kβ = −exp p₁ < 0, and kα = max(kρ, 2/π kρ −
//!   5/3 kβ) (1 + exp p₂), above kρ (local stability) and above Siegwart's bound for
//!   keeping the direction of travel;
//! - VFO: kp = exp p₀, ka = kp (1 + exp p₁) > kp, η = kp / (1 + exp −p₂) ∈ (0, kp);
//! - Park–Kuipers: k_φ, k_δ, β, λ and the slowdown radius = exp p (positive), its speeds
//!   those of the common limits and v_min = 0.

use argmin::core::{CostFunction, Error, Executor, State};
use argmin::solver::neldermead::NelderMead;
use controller_core::simulate::Hold;
use controller_core::Gains;

use super::{
    Actuation, AicardiGains, Law, LawGains, Manoeuvre, ParkKuipersGains, TextbookGains,
    VelocityLimits, VfoGains, MANOEUVRES,
};

/// What a manoeuvre the law stops on (a control error) costs.
pub const STOPPED: f64 = 1e6;

impl LawGains {
    /// The gains of the same law at the unconstrained parameters `p` (see the module's
    /// documentation), with Park–Kuipers' speeds at `limits`.
    pub fn from_params(&self, p: &[f64], limits: &VelocityLimits) -> LawGains {
        // exp of a parameter kept within e^±20, so that a gain stays in range
        let e = |i: usize| p[i].clamp(-20.0, 20.0).exp();
        match self {
            LawGains::Polar(g) => LawGains::Polar(Gains {
                k1: e(0),
                k2: e(1),
                c: e(2),
                ..*g
            }),
            LawGains::Aicardi(_) => LawGains::Aicardi(AicardiGains {
                gamma: e(0),
                h: e(1),
                k: e(2),
            }),
            LawGains::Textbook(_) => {
                let (k_rho, k_beta) = (e(0), -e(1));
                let bound = k_rho.max(2.0 / std::f64::consts::PI * k_rho - 5.0 / 3.0 * k_beta);
                LawGains::Textbook(TextbookGains {
                    k_rho,
                    k_alpha: bound * (1.0 + e(2)),
                    k_beta,
                })
            }
            LawGains::Vfo(_) => {
                let k_p = e(0);
                LawGains::Vfo(VfoGains {
                    k_p,
                    k_a: k_p * (1.0 + e(1)),
                    eta: k_p / (1.0 + (-p[2].clamp(-20.0, 20.0)).exp()),
                })
            }
            LawGains::ParkKuipers(_) => LawGains::ParkKuipers(ParkKuipersGains {
                k_phi: e(0),
                k_delta: e(1),
                beta: e(2),
                lambda: e(3),
                slowdown_radius: e(4),
                v_linear_max: limits.v(),
                v_linear_min: 0.0,
                v_angular_max: limits.omega(),
            }),
        }
    }

    /// Parameters p that [`from_params`](Self::from_params) maps to these gains, or to
    /// the nearest gains it reaches (the textbook's kα raised to at least 1.001 times its
    /// bound, Park–Kuipers' β to at least 1e-3).
    pub fn to_params(&self) -> Vec<f64> {
        match *self {
            LawGains::Polar(g) => vec![g.k1.ln(), g.k2.ln(), g.c.ln()],
            LawGains::Aicardi(g) => vec![g.gamma.ln(), g.h.ln(), g.k.ln()],
            LawGains::Textbook(g) => {
                let bound = g
                    .k_rho
                    .max(2.0 / std::f64::consts::PI * g.k_rho - 5.0 / 3.0 * g.k_beta);
                let above = (g.k_alpha / bound - 1.0).max(1e-3);
                vec![g.k_rho.ln(), (-g.k_beta).ln(), above.ln()]
            }
            LawGains::Vfo(g) => {
                let share = g.eta / g.k_p;
                vec![
                    g.k_p.ln(),
                    (g.k_a / g.k_p - 1.0).ln(),
                    (share / (1.0 - share)).ln(),
                ]
            }
            LawGains::ParkKuipers(g) => vec![
                g.k_phi.ln(),
                g.k_delta.ln(),
                g.beta.max(1e-3).ln(),
                g.lambda.ln(),
                g.slowdown_radius.ln(),
            ],
        }
    }
}

/// The job every law is tuned for.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    /// The manoeuvres.
    pub manoeuvres: Vec<Manoeuvre>,
    /// The weight w of the effort ∫(v² + ω²) dt against the time.
    pub weight: f64,
    /// How long each manoeuvre is driven, s.
    pub horizon: f64,
    /// The limits on |v| and |ω| every law runs under.
    pub limits: VelocityLimits,
    /// A zero-order hold every law runs through, if any.
    pub hold: Option<Hold>,
}

impl Objective {
    /// The comparison's job: the four manoeuvres, 60 s each, within |v| ≤ 1 m/s and
    /// |ω| ≤ 1 rad/s, the effort weighted by `weight`.
    ///
    /// # Panics
    ///
    /// Never: the limits are constants.
    pub fn comparison(weight: f64) -> Self {
        Objective {
            manoeuvres: MANOEUVRES.to_vec(),
            weight,
            horizon: 60.0,
            limits: VelocityLimits::new(1.0, 1.0).expect("positive limits"),
            hold: None,
        }
    }

    /// J of `law` at `gains`, over the manoeuvres `law` is defined for at its untuned
    /// gains (a goal outside a declaration's Ω is outside it at any gains).
    pub fn cost(&self, law: Law, gains: &LawGains) -> f64 {
        let actuation = Actuation {
            limits: Some(self.limits),
            hold: self.hold,
            ..Actuation::default()
        };
        let mut total = 0.0;
        for manoeuvre in self.defined_for(law) {
            let term = match manoeuvre.drive_with(law, gains, self.horizon, &actuation) {
                Ok(run) if run.stopped.is_none() => {
                    let time = run.settling_time(1e-3).unwrap_or_else(|| {
                        self.horizon * (1.0 + (run.final_error() / 1e-3).ln().max(0.0))
                    });
                    time + self.weight * run.effort()
                }
                _ => STOPPED,
            };
            // a run that ends in NaN (gains that blow the state up) is as bad as a stop
            total += if term.is_finite() {
                term.min(STOPPED)
            } else {
                STOPPED
            };
        }
        total
    }

    /// The manoeuvres `law` is defined for at its untuned gains.
    pub fn defined_for(&self, law: Law) -> impl Iterator<Item = &Manoeuvre> + '_ {
        let untuned = law.untuned_gains();
        self.manoeuvres
            .iter()
            .filter(move |m| m.build_with(law, &untuned).is_ok())
    }
}

/// A law's gains tuned for an [`Objective`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tuned {
    /// The law.
    pub law: Law,
    /// Its untuned gains and their J.
    pub untuned: (LawGains, f64),
    /// The best gains found and their J.
    pub tuned: (LawGains, f64),
    /// How many Nelder–Mead iterations ran.
    pub iterations: u64,
}

impl Tuned {
    /// `law` at `gains` found before (an earlier run's tuned gains), with J of both for
    /// `objective` and no iterations.
    pub fn given(law: Law, gains: LawGains, objective: &Objective) -> Tuned {
        let untuned = law.untuned_gains();
        Tuned {
            law,
            untuned: (untuned, objective.cost(law, &untuned)),
            tuned: (gains, objective.cost(law, &gains)),
            iterations: 0,
        }
    }
}

/// J over the parameters of one law, for argmin.
struct Problem<'a> {
    law: Law,
    untuned: LawGains,
    objective: &'a Objective,
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, p: &Self::Param) -> Result<f64, Error> {
        let gains = self.untuned.from_params(p, &self.objective.limits);
        Ok(self.objective.cost(self.law, &gains))
    }
}

/// Tunes `law` for `objective` by at most `iterations` Nelder–Mead iterations from its
/// untuned gains (the simplex: them and a step of 0.5 in each parameter, a factor of
/// e^0.5 in each gain).
///
/// # Errors
///
/// The optimiser's own error, as text.
pub fn tune(law: Law, objective: &Objective, iterations: u64) -> Result<Tuned, String> {
    let untuned = law.untuned_gains();
    // the search starts from the untuned gains as the parametrisation reaches them
    let start = untuned.to_params();
    let mut simplex = vec![start.clone()];
    for i in 0..start.len() {
        let mut vertex = start.clone();
        vertex[i] += 0.5;
        simplex.push(vertex);
    }
    let problem = Problem {
        law,
        untuned,
        objective,
    };
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-6)
        .map_err(|e| e.to_string())?;
    let result = Executor::new(problem, solver)
        .configure(|state| state.max_iters(iterations))
        .run()
        .map_err(|e| e.to_string())?;
    let state = result.state();
    let best = state.get_best_param().cloned().unwrap_or(start);
    let tuned = untuned.from_params(&best, &objective.limits);
    Ok(Tuned {
        law,
        untuned: (untuned, objective.cost(law, &untuned)),
        tuned: (tuned, state.get_best_cost()),
        iterations: state.get_iter(),
    })
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    fn limits() -> VelocityLimits {
        VelocityLimits::new(1.0, 1.0).unwrap()
    }

    proptest! {
        /// Whatever the parameters, the gains meet their law's stability conditions.
        #[test]
        fn every_parameter_maps_to_stable_gains(p in prop::collection::vec(-30.0..30.0f64, 5)) {
            for law in Law::ALL {
                let gains = law.untuned_gains().from_params(&p, &limits());
                prop_assert!(gains.stable(), "{law:?} at {p:?}: {gains:?}");
            }
        }
    }

    #[test]
    fn the_untuned_gains_are_reached_from_their_parameters() {
        for law in Law::ALL {
            let untuned = law.untuned_gains();
            let back = untuned.from_params(&untuned.to_params(), &limits());
            let (named, back) = (untuned.named(), back.named());
            for ((name, value), (_, again)) in named.iter().zip(&back) {
                // Park–Kuipers' speeds are the limits', not Nav2's; all else comes back
                if !name.starts_with("v_") {
                    approx::assert_relative_eq!(*value, *again, max_relative = 1e-12);
                }
            }
        }
    }

    #[test]
    fn a_manoeuvre_missed_costs_more_the_farther_it_ends() {
        let objective = Objective {
            manoeuvres: vec![MANOEUVRES[0]],
            horizon: 2.0,
            ..Objective::comparison(0.0)
        };
        // 2 s is too short for any law: J = 2 (1 + ln(e/1e-3)) from its final error
        let law = Law::Aicardi;
        let run = MANOEUVRES[0]
            .drive_through(
                law,
                2.0,
                &Actuation {
                    limits: Some(limits()),
                    hold: None,
                    ..Actuation::default()
                },
            )
            .unwrap();
        let expected = 2.0 * (1.0 + (run.final_error() / 1e-3).ln());
        approx::assert_relative_eq!(
            objective.cost(law, &law.untuned_gains()),
            expected,
            max_relative = 1e-12
        );
    }

    #[test]
    fn tuning_lowers_the_objective() {
        // one manoeuvre, 20 s, a few iterations: enough to move off the untuned gains
        let objective = Objective {
            manoeuvres: vec![MANOEUVRES[1]],
            horizon: 20.0,
            ..Objective::comparison(0.1)
        };
        let tuned = tune(Law::Aicardi, &objective, 8).unwrap();
        assert!(tuned.tuned.0.stable());
        assert!(
            tuned.tuned.1 < tuned.untuned.1,
            "{:?} vs {:?}",
            tuned.tuned,
            tuned.untuned
        );
        // the reported J is the gains' own
        approx::assert_relative_eq!(
            objective.cost(Law::Aicardi, &tuned.tuned.0),
            tuned.tuned.1,
            max_relative = 1e-12
        );
    }
}
