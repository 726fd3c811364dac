//! Measurement noise: white Gaussian noise added to the state the controller sees.

/// Noise of standard deviation `sigma` on each component of the measured state, drawn
/// anew at every integration step and held through it (a sampled sensor), from a
/// deterministic generator seeded with `seed`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasurementNoise {
    /// Standard deviation per component.
    pub sigma: f64,
    /// Seed of the generator: equal seeds give equal runs.
    pub seed: u64,
}

/// The generator: SplitMix64 for uniform bits, Box–Muller for normal deviates. Every
/// seeded draw of the toolkit comes from it, so that a seed means one sequence
/// everywhere (`polar simulate --noise`, `polar park --robustness`, Python).
#[derive(Clone, Debug)]
pub struct NoiseSource {
    sigma: f64,
    state: u64,
}

impl NoiseSource {
    /// The generator of `noise`'s deviates.
    pub fn new(noise: MeasurementNoise) -> Self {
        NoiseSource {
            sigma: noise.sigma,
            state: noise.seed,
        }
    }

    /// The next measurement error.
    pub fn draw(&mut self) -> [f64; 3] {
        [(); 3].map(|()| self.sigma * self.normal())
    }

    fn normal(&mut self) -> f64 {
        // u1 in (0, 1], so the logarithm is finite
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        crate::math::sqrt(-2.0 * crate::math::ln(u1))
            * crate::math::cos(core::f64::consts::TAU * u2)
    }

    /// A uniform deviate in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn deviates_have_the_requested_spread_and_repeat_with_the_seed() {
        let noise = MeasurementNoise {
            sigma: 0.5,
            seed: 7,
        };
        let mut source = NoiseSource::new(noise);
        let draws: Vec<f64> = (0..20_000).flat_map(|_| source.draw()).collect();
        let mean = draws.iter().sum::<f64>() / draws.len() as f64;
        let variance =
            draws.iter().map(|d| (d - mean) * (d - mean)).sum::<f64>() / draws.len() as f64;
        assert_abs_diff_eq!(mean, 0.0, epsilon = 0.01);
        assert_abs_diff_eq!(variance.sqrt(), 0.5, epsilon = 0.01);
        let mut again = NoiseSource::new(noise);
        assert_eq!(again.draw(), [draws[0], draws[1], draws[2]]);
    }
}
