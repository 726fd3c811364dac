//! Every check on hand-written reference systems that pass and on System A with one
//! deliberate defect each, then the sampling and the number formatting underneath.

mod failures;
mod passing;
mod report;
mod sampling;
mod systems;

use super::*;
use crate::PolarSystem;

const REGION: Region = Region::new([(1.0, 5.0), (2.5, 6.0), (4.5, 8.0)]);
/// Region samples per check.
const N: usize = 500;
/// Angles per axis of the (α, β) grids.
const GRID: usize = 150;

/// The checks, to run by name on any system.
#[derive(Clone, Copy, Debug)]
enum Check {
    A3,
    A4,
    A5,
    A6,
    A7,
    A8,
    GammaPartials,
    H1H2,
    Polar,
    Lyapunov,
    PolarDynamics,
}

/// `check` on `sys` with [`N`] samples of `region` or [`GRID`] angles per axis.
fn run<S: PolarSystem>(check: Check, sys: &S, region: &Region) -> Result<Report, Violation> {
    match check {
        Check::A3 => a3_input_fields_nonvanishing(sys, region, N),
        Check::A4 => a4_g2_depends_on_x1(sys, region, N),
        Check::A5 => a5_beta_unique_at_target(sys, region, N),
        Check::A6 => a6_gamma_vanishes_only_on_the_diagonal(sys, GRID),
        Check::A7 => a7_gamma_partials_nonvanishing(sys, GRID),
        Check::A8 => a8_sin_over_gamma_has_a_nonzero_limit(sys, GRID),
        Check::GammaPartials => gamma_partials_match_finite_differences(sys, GRID),
        Check::H1H2 => h1_h2_match_finite_differences(sys, region, N),
        Check::Polar => polar_coordinates_match_definitions(sys, region, N),
        Check::Lyapunov => lyapunov_identity(sys, region, N),
        Check::PolarDynamics => polar_dynamics(sys, region, N),
    }
}
