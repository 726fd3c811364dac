//! The gains of one law, by the names its paper gives them: what tuning moves, what the
//! `--json` rows print and what a caller (the Python front) passes back.

use std::fmt;

use controller_core::Gains;

use super::{AicardiGains, ParkKuipersGains, TextbookGains, VfoGains};

/// The gains of one law: what tuning moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LawGains {
    /// The paper's law, by any route.
    Polar(Gains),
    /// Aicardi et al. 1995.
    Aicardi(AicardiGains),
    /// The textbook linear law.
    Textbook(TextbookGains),
    /// VFO.
    Vfo(VfoGains),
    /// Park–Kuipers.
    ParkKuipers(ParkKuipersGains),
}

impl LawGains {
    /// The gains by the names their law gives them.
    pub fn named(&self) -> Vec<(&'static str, f64)> {
        match *self {
            LawGains::Polar(Gains { k1, k2, m, c }) => {
                vec![("k1", k1), ("k2", k2), ("m", f64::from(m)), ("c", c)]
            }
            LawGains::Aicardi(AicardiGains { gamma, h, k }) => {
                vec![("gamma", gamma), ("h", h), ("k", k)]
            }
            LawGains::Textbook(TextbookGains {
                k_rho,
                k_alpha,
                k_beta,
            }) => vec![("k_rho", k_rho), ("k_alpha", k_alpha), ("k_beta", k_beta)],
            LawGains::Vfo(VfoGains { k_p, k_a, eta }) => {
                vec![("k_p", k_p), ("k_a", k_a), ("eta", eta)]
            }
            LawGains::ParkKuipers(g) => vec![
                ("k_phi", g.k_phi),
                ("k_delta", g.k_delta),
                ("beta", g.beta),
                ("lambda", g.lambda),
                ("v_linear_max", g.v_linear_max),
                ("v_linear_min", g.v_linear_min),
                ("v_angular_max", g.v_angular_max),
                ("slowdown_radius", g.slowdown_radius),
            ],
        }
    }

    /// These gains with the ones `named` replaced, by the names of [`named`](Self::named);
    /// the rest are kept.
    ///
    /// # Errors
    ///
    /// [`GainsError`] for a name the law does not have, a value that is not a finite
    /// number (for the paper's m, not an odd whole number), or gains that break the law's
    /// published stability conditions.
    pub fn with_named<'a>(
        &self,
        named: impl IntoIterator<Item = (&'a str, f64)>,
    ) -> Result<LawGains, GainsError> {
        let mut gains = *self;
        for (name, value) in named {
            if !value.is_finite() {
                return Err(GainsError::NotFinite {
                    name: name.to_owned(),
                    value,
                });
            }
            gains.set(name, value)?;
        }
        if gains.stable() {
            Ok(gains)
        } else {
            Err(GainsError::Unstable(gains))
        }
    }

    /// The gain called `name` set to the finite `value`.
    fn set(&mut self, name: &str, value: f64) -> Result<(), GainsError> {
        let known: Vec<&'static str> = self.named().into_iter().map(|(n, _)| n).collect();
        let slot = match (self, name) {
            (LawGains::Polar(g), "m") => {
                let odd = value.rem_euclid(2.0) == 1.0;
                if !odd || !(1.0..=f64::from(u32::MAX)).contains(&value) {
                    return Err(GainsError::Exponent(value));
                }
                // a whole number within u32: the cast is exact
                g.m = value as u32;
                return Ok(());
            }
            (LawGains::Polar(g), "k1") => &mut g.k1,
            (LawGains::Polar(g), "k2") => &mut g.k2,
            (LawGains::Polar(g), "c") => &mut g.c,
            (LawGains::Aicardi(g), "gamma") => &mut g.gamma,
            (LawGains::Aicardi(g), "h") => &mut g.h,
            (LawGains::Aicardi(g), "k") => &mut g.k,
            (LawGains::Textbook(g), "k_rho") => &mut g.k_rho,
            (LawGains::Textbook(g), "k_alpha") => &mut g.k_alpha,
            (LawGains::Textbook(g), "k_beta") => &mut g.k_beta,
            (LawGains::Vfo(g), "k_p") => &mut g.k_p,
            (LawGains::Vfo(g), "k_a") => &mut g.k_a,
            (LawGains::Vfo(g), "eta") => &mut g.eta,
            (LawGains::ParkKuipers(g), "k_phi") => &mut g.k_phi,
            (LawGains::ParkKuipers(g), "k_delta") => &mut g.k_delta,
            (LawGains::ParkKuipers(g), "beta") => &mut g.beta,
            (LawGains::ParkKuipers(g), "lambda") => &mut g.lambda,
            (LawGains::ParkKuipers(g), "v_linear_max") => &mut g.v_linear_max,
            (LawGains::ParkKuipers(g), "v_linear_min") => &mut g.v_linear_min,
            (LawGains::ParkKuipers(g), "v_angular_max") => &mut g.v_angular_max,
            (LawGains::ParkKuipers(g), "slowdown_radius") => &mut g.slowdown_radius,
            (_, name) => {
                return Err(GainsError::Unknown {
                    name: name.to_owned(),
                    known,
                })
            }
        };
        *slot = value;
        Ok(())
    }

    /// Whether the gains meet their law's published stability conditions.
    pub fn stable(&self) -> bool {
        match self {
            LawGains::Polar(g) => g.validate().is_ok(),
            LawGains::Aicardi(g) => g.gamma > 0.0 && g.h > 0.0 && g.k > 0.0,
            LawGains::Textbook(g) => g.stable(),
            LawGains::Vfo(g) => g.stable(),
            LawGains::ParkKuipers(g) => g.stable(),
        }
    }
}

/// Why named gains were refused.
#[derive(Clone, Debug, PartialEq)]
pub enum GainsError {
    /// The law has no gain of this name.
    Unknown {
        /// The name given.
        name: String,
        /// The law's gains.
        known: Vec<&'static str>,
    },
    /// A gain that is not a finite number.
    NotFinite {
        /// The gain.
        name: String,
        /// Its value.
        value: f64,
    },
    /// The paper's m that is not an odd whole number of at least 1.
    Exponent(f64),
    /// Gains that break their law's stability conditions.
    Unstable(LawGains),
}

impl fmt::Display for GainsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GainsError::Unknown { name, known } => write!(
                f,
                "the law has no gain `{name}`; its gains are {}",
                known.join(", ")
            ),
            GainsError::NotFinite { name, value } => {
                write!(f, "gain `{name}` must be a finite number, got {value}")
            }
            GainsError::Exponent(m) => write!(f, "m must be an odd whole number, got {m}"),
            GainsError::Unstable(gains) => {
                let gains: Vec<String> = (gains.named().iter())
                    .map(|(name, value)| format!("{name} = {value}"))
                    .collect();
                write!(
                    f,
                    "{} break the law's stability conditions (docs/robot.md states them)",
                    gains.join(", ")
                )
            }
        }
    }
}

impl std::error::Error for GainsError {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steering::Law;

    #[test]
    fn every_law_reads_back_its_own_names() {
        for law in Law::ALL {
            let untuned = law.untuned_gains();
            // each gain moved by a tenth, in the direction its law's conditions allow
            let moved: Vec<(&str, f64)> = (untuned.named().into_iter())
                .map(|(name, value)| match name {
                    "m" => (name, 5.0),
                    "v_linear_min" => (name, 0.0),
                    _ => (name, 1.1 * value),
                })
                .collect();
            let gains = untuned.with_named(moved.iter().copied()).unwrap();
            assert_eq!(gains.named(), moved, "{law:?}");
            assert_ne!(gains, untuned, "{law:?}");
        }
    }

    #[test]
    fn a_name_of_another_law_is_refused_with_the_laws_names() {
        let error = Law::Vfo
            .untuned_gains()
            .with_named([("k1", 2.0)])
            .unwrap_err();
        assert_eq!(
            error.to_string(),
            "the law has no gain `k1`; its gains are k_p, k_a, eta"
        );
    }

    #[test]
    fn bad_values_are_refused() {
        let polar = Law::ChainedForm.untuned_gains();
        for m in [2.0, 0.0, 2.5, -1.0] {
            assert_eq!(
                polar.with_named([("m", m)]),
                Err(GainsError::Exponent(m)),
                "m = {m}"
            );
        }
        assert!(polar.with_named([("m", 5.0)]).is_ok());
        assert!(matches!(
            polar.with_named([("k1", f64::NAN)]),
            Err(GainsError::NotFinite { .. })
        ));
        assert!(matches!(
            polar.with_named([("k2", -1.0)]),
            Err(GainsError::Unstable(_))
        ));
        // the textbook law needs k_beta < 0 (Siegwart's condition)
        assert!(matches!(
            Law::Textbook.untuned_gains().with_named([("k_beta", 1.0)]),
            Err(GainsError::Unstable(_))
        ));
    }
}
