//! The simulator on the paper's runs: integrators against each other, error coordinates
//! against original ones, and the hybrid law.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use controller_core::nalgebra::{Vector2, Vector3};
use controller_core::simulate::{ClosedLoop, Coordinates, DormandPrince, Output, Rk4, Trajectory};
use controller_core::{ControlledSystem, Gains, PolarSystem, PolarSystemExt};
use systems::{SystemA, SystemB};

const TARGET: [f64; 3] = [3.0, 2.0, 4.0];
const XI0_1: [f64; 3] = [1.0, 4.0, 6.0];

fn max_difference(a: &Trajectory, b: &Trajectory) -> f64 {
    assert_eq!(a.samples.len(), b.samples.len());
    a.samples
        .iter()
        .zip(&b.samples)
        .map(|(p, q)| {
            assert_abs_diff_eq!(p.t, q.t, epsilon = 1e-12);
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
            // u1 and u2 each to 1e-12 relative, absolute below magnitude one
            assert_relative_eq!(p, q, epsilon = 1e-12, max_relative = 1e-12);
        }
    }
}

#[test]
fn samples_offer_their_states_and_controls_as_vectors() {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let xi0 = Vector3::from(XI0_1);
    for coordinates in [Coordinates::Original, Coordinates::Error] {
        let closed_loop = ClosedLoop::new(&a).in_coordinates(coordinates);
        let run = Rk4 { dt: 1e-3 }.run(&closed_loop, xi0.into(), 2.0, Output::Every(0.25));
        assert_eq!(run.samples[0].xi_vector(), xi0);
        for sample in &run.samples {
            let (xi, x) = (sample.xi_vector(), sample.x_vector());
            assert_relative_eq!(x, xi - a.target_vector(), epsilon = 1e-15);
            assert_relative_eq!(x.norm(), sample.error_norm(), max_relative = 1e-15);
            // the recorded control is the law at the recorded state
            let recorded = Vector2::from(sample.control);
            let law = match coordinates {
                Coordinates::Original => a.control_vector(&xi),
                Coordinates::Error => a.control_from_error_vector(&x),
            };
            assert_relative_eq!(
                recorded,
                law.unwrap(),
                epsilon = 1e-12,
                max_relative = 1e-12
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

/// System A whose controller refuses states with ξ1 > 2, to end a run midway.
struct Fenced(SystemA);

impl ControlledSystem for Fenced {
    fn name(&self) -> &'static str {
        "Fenced"
    }
    fn target(&self) -> [f64; 3] {
        self.0.target()
    }
    fn gains(&self) -> Gains {
        self.0.gains()
    }
    fn g1(&self, xi: &[f64; 3]) -> [f64; 3] {
        self.0.g1(xi)
    }
    fn g2(&self, xi: &[f64; 3]) -> [f64; 3] {
        self.0.g2(xi)
    }
    fn control(
        &self,
        xi: &[f64; 3],
    ) -> Result<controller_core::Control, controller_core::ControlError> {
        if xi[0] > 2.0 {
            return Err(controller_core::ControlError::GammaDbetaVanishes);
        }
        self.0.control(xi)
    }
}
impl PolarSystem for Fenced {
    fn omega(&self) -> controller_core::angle::Omega {
        SystemA::OMEGA
    }
    fn beta0(&self) -> f64 {
        self.0.beta0()
    }
    fn derived(&self, xi: &[f64; 3]) -> controller_core::Derived {
        self.0.derived(xi)
    }
    fn design(&self, alpha: f64, beta: f64) -> controller_core::Design {
        self.0.design(alpha, beta)
    }
    fn polar(&self, xi: &[f64; 3]) -> controller_core::Polar {
        self.0.polar(xi)
    }
}

#[test]
fn a_control_error_mid_run_ends_it_with_the_samples_so_far() {
    let fenced = Fenced(SystemA::new(TARGET, Gains::PAPER).unwrap());
    for run in [
        Rk4 { dt: 1e-3 }.run(&ClosedLoop::new(&fenced), XI0_1, 15.0, Output::Every(0.01)),
        DormandPrince::new(1e-10, 1e-12).run(
            &ClosedLoop::new(&fenced),
            XI0_1,
            15.0,
            Output::Every(0.01),
        ),
    ] {
        let stopped = run.stopped.expect("the run crosses ξ1 = 2");
        assert_eq!(
            stopped.error.control_error(),
            Some(controller_core::ControlError::GammaDbetaVanishes)
        );
        assert!(
            stopped.t > 0.5 && stopped.t < 15.0,
            "stopped at {}",
            stopped.t
        );
        let last = run.last().unwrap();
        assert!(last.t <= stopped.t && last.xi[0] <= 2.0);
    }
}

#[test]
fn rk4_converges_at_fourth_order() {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let closed_loop = ClosedLoop::new(&a);
    let reference =
        DormandPrince::new(1e-13, 1e-15).run(&closed_loop, XI0_1, 2.0, Output::Every(0.5));
    let error = |dt: f64| {
        let run = Rk4 { dt }.run(&closed_loop, XI0_1, 2.0, Output::Every(0.5));
        max_difference(&run, &reference)
    };
    let (coarse, fine) = (error(0.02), error(0.01));
    let order = (coarse / fine).log2();
    assert!(
        (3.5..4.6).contains(&order),
        "observed order {order} ({coarse:e} → {fine:e})"
    );
}

#[test]
fn the_output_grid_and_the_steps_are_both_recorded_on_request() {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let closed_loop = ClosedLoop::new(&a);
    let steps = Rk4 { dt: 0.004 }.run(&closed_loop, XI0_1, 1.0, Output::Steps);
    assert_eq!(steps.samples.len(), 251);
    let grid = DormandPrince::new(1e-8, 1e-10).run(&closed_loop, XI0_1, 1.0, Output::Every(0.1));
    let times: Vec<f64> = grid.samples.iter().map(|s| s.t).collect();
    assert_eq!(
        times,
        (0..=10).map(|k| f64::from(k) / 10.0).collect::<Vec<_>>()
    );
    let adaptive = DormandPrince::new(1e-8, 1e-10).run(&closed_loop, XI0_1, 1.0, Output::Steps);
    // every accepted step, in order, up to the horizon itself
    let times: Vec<f64> = adaptive.samples.iter().map(|s| s.t).collect();
    assert!(times.windows(2).all(|w| w[0] < w[1]), "{times:?}");
    assert_eq!((times[0], *times.last().unwrap()), (0.0, 1.0));
}

#[test]
fn steps_at_the_largest_size_still_land_on_every_output_time() {
    // with a loose tolerance every step is max_step = 0.1, and the grid is every 0.1 s:
    // t + h lands on each output time only up to rounding
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let run =
        DormandPrince::new(1e-2, 1e-2).run(&ClosedLoop::new(&a), XI0_1, 5.0, Output::Every(0.1));
    assert!(run.stopped.is_none());
    assert_eq!(
        run.samples.len(),
        51,
        "{:?}",
        run.samples.iter().map(|s| s.t).collect::<Vec<_>>()
    );
}
