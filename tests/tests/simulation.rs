//! The simulator on the paper's runs: integrators against each other, error coordinates
//! against original ones, and the hybrid law.

use controller_core::simulate::{ClosedLoop, Coordinates, DormandPrince, Output, Rk4, Trajectory};
use controller_core::{Gains, PolarSystem};
use systems::{SystemA, SystemB};

const TARGET: [f64; 3] = [3.0, 2.0, 4.0];
const XI0_1: [f64; 3] = [1.0, 4.0, 6.0];

fn max_difference(a: &Trajectory, b: &Trajectory) -> f64 {
    assert_eq!(a.samples.len(), b.samples.len());
    a.samples
        .iter()
        .zip(&b.samples)
        .map(|(p, q)| {
            assert!((p.t - q.t).abs() < 1e-12, "{} vs {}", p.t, q.t);
            (0..3)
                .map(|i| (p.xi[i] - q.xi[i]).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

fn rk4_and_dopri_agree<S: PolarSystem>(system: &S) -> f64 {
    let closed_loop = ClosedLoop::new(system);
    let rk4 = Rk4 { dt: 1e-3 }.run(&closed_loop, XI0_1, 15.0, Output::Every(0.01));
    let dopri =
        DormandPrince::new(1e-10, 1e-12).run(&closed_loop, XI0_1, 15.0, Output::Every(0.01));
    assert!(
        rk4.stopped.is_none() && dopri.stopped.is_none(),
        "{:?} {:?}",
        rk4.stopped,
        dopri.stopped
    );
    assert_eq!(rk4.samples.len(), 1501);
    println!(
        "{}: RK4 {} steps, DP5 {} steps ({} rejected)",
        system.name(),
        rk4.steps,
        dopri.steps,
        dopri.rejected
    );
    max_difference(&rk4, &dopri)
}

#[test]
fn rk4_and_dormand_prince_agree_on_a1_and_b1() {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let b = SystemB::new(TARGET, Gains::PAPER).unwrap();
    for (name, difference) in [
        ("A1", rk4_and_dopri_agree(&a)),
        ("B1", rk4_and_dopri_agree(&b)),
    ] {
        println!("{name}: max |ξ_RK4 − ξ_DP5| = {difference:e}");
        assert!(difference < 1e-7, "{name}: {difference}");
    }
}

#[test]
fn control_from_error_equals_control_from_state() {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let b = SystemB::new(TARGET, Gains::PAPER).unwrap();
    for xi in [
        [1.0, 4.0, 6.0],
        [2.5, 1.0, 5.5],
        [1.0, -1.0, 2.0],
        [4.0, 3.0, 3.9],
    ] {
        let x = [xi[0] - TARGET[0], xi[1] - TARGET[1], xi[2] - TARGET[2]];
        for (p, q) in [
            (a.control(&xi), a.control_from_error(&x)),
            (b.control(&xi), b.control_from_error(&x)),
        ] {
            assert_eq!(p.is_ok(), q.is_ok(), "{p:?} {q:?}");
            let (Ok(p), Ok(q)) = (p, q) else { continue };
            assert!(
                (p.u1 - q.u1).abs() <= 1e-12 * p.u1.abs().max(1.0),
                "{p:?} {q:?}"
            );
            assert!(
                (p.u2 - q.u2).abs() <= 1e-12 * p.u2.abs().max(1.0),
                "{p:?} {q:?}"
            );
        }
    }
}

#[test]
fn a1_converges_in_either_coordinates() {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    for coordinates in [Coordinates::Original, Coordinates::Error] {
        let closed_loop = ClosedLoop::new(&a).in_coordinates(coordinates);
        let run = Rk4 { dt: 1e-3 }.run(&closed_loop, XI0_1, 15.0, Output::Every(0.1));
        let last = run.last().unwrap();
        println!("{coordinates:?}: ‖x(15)‖ = {:e}", last.error_norm());
        assert!(last.error_norm() < 1e-5);
    }
}
