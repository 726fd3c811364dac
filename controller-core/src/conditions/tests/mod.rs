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
/// Region samples per check, where a test calls a check itself.
const N: usize = 500;

/// `condition` on `sys` over `region` (or the angles).
fn run<S: PolarSystem>(
    condition: Condition,
    sys: &S,
    region: &Region,
) -> Result<Report, Violation> {
    super::run(condition, sys, &[*region]).map(|mut reports| reports.remove(0))
}
