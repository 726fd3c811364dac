//! The region against the law's domain (48): β ∈ Ω at every state of the region, and
//! ρα > 0 with α ∈ Ω ∪ Ω′. A region that leaves the domain is a failure naming where it
//! leaves; the closed-loop checks then need skip nothing.

use core::f64::consts::PI;

use super::fields::describe_xi;
use super::refine::{lowest, minimize, Extremum, STARTS};
use super::report::{require_omega, require_region, require_samples, violation, Num, Report};
use super::report::{Values, Violation};
use super::sampling::{domain_ends, Region};
use crate::angle::{arg, ominus, wrap};
use crate::math;
use crate::system::PolarSystem;

/// How close to ∂Ω (as a fraction of |Ω|) the range of β may come.
const EDGE: f64 = 1e-9;

/// β(ξ) = arg g*2(ξ) ∈ Ω at every state of `region`: the extremes of β over the region,
/// from `n` states refined from the most extreme, lie inside Ω. Reports the range of β.
pub fn beta_in_omega<S: PolarSystem>(
    sys: &S,
    region: &Region,
    n: usize,
) -> Result<Report, Violation> {
    const NAME: &str = "β ∈ Ω";
    require_region(NAME, region)?;
    require_samples(NAME, n, 1)?;
    let omega = sys.omega();
    require_omega(NAME, omega)?;
    let (middle, half) = (omega.middle(), 0.5 * omega.width());
    // β relative to the middle of Ω: inside Ω exactly when within its half-width
    let offset = |xi: &[f64; 3]| {
        let [_, g22, g23] = sys.g2(xi);
        ominus(arg(g22, g23), middle)
    };
    let samples: Vec<[f64; 3]> = region.samples(n).collect();
    let extreme = |sign: f64| {
        let f = |xi: &[f64; 3]| sign * offset(xi);
        let starts = lowest(samples.iter().copied(), f, STARTS);
        let found = minimize(f, &starts, &region.bounds()).expect("at least one sample");
        Extremum {
            at: found.at,
            value: sign * found.value,
        }
    };
    let (low, high) = (extreme(1.0), extreme(-1.0));
    let edge = EDGE * omega.width();
    for (found, end) in [(low, omega.lo), (high, omega.hi)] {
        let beta = wrap(middle + found.value);
        if math::abs(found.value) >= half - edge || found.value.is_nan() {
            let message = format!(
                "β = arg g*2 = {} at {} leaves Ω = {omega} (its end {}) on the region {region}: \
                 the law is undefined there",
                Num(beta),
                describe_xi(&found.at),
                Num(end)
            );
            return Err(violation(NAME, message));
        }
    }
    Ok(Report::new(NAME, n)
        .with("min β", wrap(middle + low.value))
        .with("max β", wrap(middle + high.value)))
}

/// ρα > 0 and α ∈ Ω ∪ Ω′ at every state of `region`, decided exactly: x* = [ξ2 − ξd2,
/// ξ3 − ξd3] ranges over a rectangle, which must not hold 0 (ρα = 0) and whose directions,
/// an arc narrower than π, must hold no end of Ω ∪ Ω′ (an end of Ω or Ω ⊕ π across which
/// α changes branch). Reports the arc of α, counter-clockwise.
pub fn alpha_in_omega_or_opposite<S: PolarSystem>(
    sys: &S,
    region: &Region,
) -> Result<Report, Violation> {
    const NAME: &str = "α ∈ Ω ∪ Ω′";
    require_region(NAME, region)?;
    let omega = sys.omega();
    require_omega(NAME, omega)?;
    let target = sys.target();
    let [_, (x2_lo, x2_hi), (x3_lo, x3_hi)] = region.ranges;
    let (x2, x3) = (
        (x2_lo - target[1], x2_hi - target[1]),
        (x3_lo - target[2], x3_hi - target[2]),
    );
    if x2.0 <= 0.0 && 0.0 <= x2.1 && x3.0 <= 0.0 && 0.0 <= x3.1 {
        let message = format!(
            "the region {region} holds states with x* = 0, e.g. ξ = {}, where ρα = 0 and α is \
             undefined",
            Values(&[region.ranges[0].0, target[1], target[2]])
        );
        return Err(violation(NAME, message));
    }
    let corners = [[x2.0, x3.0], [x2.1, x3.0], [x2.0, x3.1], [x2.1, x3.1]];
    let (start, width) = arc_of(&corners);
    if let Some((end, _)) = domain_ends(omega)
        .into_iter()
        .find(|&(end, _)| (0.0..=width).contains(&angle_after(end, start)))
    {
        let message = format!(
            "α ranges over [{}, {}] on the region {region}, across {}, an end of Ω or of \
             Ω ⊕ π = ∂Ω′ (Ω = {omega}): the law is undefined there",
            Num(start),
            Num(start + width),
            Num(end)
        );
        return Err(violation(NAME, message));
    }
    if omega.branch(start).is_none() {
        let message = format!(
            "α ranges over [{}, {}] on the region {region}, outside Ω ∪ Ω′ (Ω = {omega})",
            Num(start),
            Num(start + width)
        );
        return Err(violation(NAME, message));
    }
    Ok(Report::new(NAME, 4)
        .with("α from", start)
        .with("counter-clockwise to", wrap(start + width)))
}

/// How far counter-clockwise `angle` lies from `start`, in [0, 2π).
fn angle_after(angle: f64, start: f64) -> f64 {
    let offset = ominus(angle, start);
    if offset < 0.0 {
        offset + 2.0 * PI
    } else {
        offset
    }
}

/// The arc of directions of a convex set clear of 0 from its corners: `(start, width)`.
fn arc_of(corners: &[[f64; 2]; 4]) -> (f64, f64) {
    let first = arg(corners[0][0], corners[0][1]);
    let offsets = corners.map(|c| ominus(arg(c[0], c[1]), first));
    let low = offsets.iter().copied().fold(f64::INFINITY, f64::min);
    let high = offsets.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (crate::angle::wrap(first + low), high - low)
}
