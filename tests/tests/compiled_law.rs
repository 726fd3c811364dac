//! A declaration read at run time, its law compiled to machine code (`controller_jit`
//! from `Interpreter::programs`), against the code `polar_controller!` generates for
//! the same declaration: equal controls to 1e-14 relative and the same errors at 10⁴
//! states per system, for System A, System B and the hopping robot with parameters.

use approx::relative_eq;
use controller_core::{ControlError, ControlledSystem, Gains};
use polar::declared::{self, Declared};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use systems::robots::hopping::{HoppingRobot, HoppingRobotParams};
use systems::{SystemA, SystemB};
use workspace_tests::TARGET;

fn declared(text: &str, target: [f64; 3], gains: Gains, params: &[(&str, f64)]) -> Declared {
    let mut law = declared::parse(text, "test").expect("the declaration parses");
    law.bind_params(params).unwrap();
    let system = Declared::new(law, target, gains).expect("a valid controller");
    assert!(system.is_compiled(), "this host compiles the law");
    system
}

fn spec(file: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/../polar/specs/{file}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

/// 10⁴ states around `target`, some where the law is undefined (NaN, the target's
/// (ξ2, ξ3), x2 = 0, ξ1 = 0), and some on and near α = β for g23 = `g23(ξ1)`, where the
/// law takes the series of s/γ.
fn states(target: [f64; 3], seed: u64, g23: fn(f64) -> f64) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..10_000)
        .map(|i| {
            let mut xi = target.map(|t| t + rng.random_range(-4.0..4.0));
            match i % 50 {
                0 => xi[1] = f64::NAN,
                1 => (xi[1], xi[2]) = (target[1], target[2]),
                2 => xi[1] = target[1],
                3 => xi[0] = 0.0,
                4..=9 => {
                    let off = [0.0, 1e-12, -1e-9, 1e-6, -1e-4, 1e-3][i % 50 - 4];
                    xi[2] = target[2] + (xi[1] - target[1]) * (g23(xi[0]) + off);
                }
                _ => {}
            }
            xi
        })
        .collect()
}

/// Both controllers give the same control to 1e-14 relative, or the same error.
fn agree<S: ControlledSystem>(generated: &S, compiled: &Declared, states: &[[f64; 3]]) -> usize {
    let mut feasible = 0;
    for xi in states {
        match (generated.control(xi), compiled.control(xi)) {
            (Ok(a), Ok(b)) => {
                feasible += 1;
                for (a, b) in [(a.u1, b.u1), (a.u2, b.u2)] {
                    assert!(
                        relative_eq!(a, b, max_relative = 1e-14, epsilon = 1e-300),
                        "at {xi:?}: generated {a}, compiled {b}"
                    );
                }
            }
            (Err(a), Err(b)) => assert_eq!(
                std::mem::discriminant::<ControlError>(&a),
                std::mem::discriminant(&b),
                "at {xi:?}: {a} vs {b}"
            ),
            (a, b) => panic!("at {xi:?}: generated {a:?}, compiled {b:?}"),
        }
    }
    feasible
}

#[test]
fn system_a_compiled_at_run_time_is_the_generated_code() {
    for gains in [
        Gains::PAPER,
        Gains {
            k1: 1.7,
            k2: 0.6,
            m: 5,
            c: 2.5,
        },
    ] {
        let generated = SystemA::new(TARGET, gains).unwrap();
        let compiled = declared(&spec("system_a.polar"), TARGET, gains, &[]);
        assert!(agree(&generated, &compiled, &states(TARGET, 1, |xi1| xi1)) > 8_000);
    }
}

#[test]
fn system_b_compiled_at_run_time_is_the_generated_code() {
    let generated = SystemB::new(TARGET, Gains::PAPER).unwrap();
    let compiled = declared(&spec("system_b.polar"), TARGET, Gains::PAPER, &[]);
    assert!(agree(&generated, &compiled, &states(TARGET, 2, |xi1| xi1 * xi1)) > 3_000);
}

#[test]
fn a_system_with_parameters_compiles_with_them() {
    let path = format!(
        "{}/../systems/src/robots/hopping.rs",
        env!("CARGO_MANIFEST_DIR")
    );
    let source = std::fs::read_to_string(path).unwrap();
    let start = source.find("pub struct HoppingRobot {").unwrap();
    let text = &source[start..start + source[start..].find("\n}\n").unwrap()];
    let target = [0.5, 0.0, 0.0];
    for [m, inertia, d] in [[1.0, 1.0, 0.5], [2.5, 0.3, 0.8]] {
        let params = HoppingRobotParams { m, inertia, d };
        let generated = HoppingRobot::new(target, Gains::PAPER, params).unwrap();
        let compiled = declared(
            text,
            target,
            Gains::PAPER,
            &[("m", m), ("inertia", inertia), ("d", d)],
        );
        assert!(
            agree(
                &generated,
                &compiled,
                &states(target, 3, |l| -(l + 0.5).powi(2)
                    / (1.0 + (l + 0.5).powi(2)))
            ) > 1_000
        );
    }
}

#[test]
fn the_interpreted_law_is_still_there_and_agrees() {
    let law = declared::parse(&spec("system_a.polar"), "a").unwrap();
    let interpreted = Declared::interpreted(law, TARGET, Gains::PAPER).unwrap();
    assert!(!interpreted.is_compiled());
    let compiled = declared(&spec("system_a.polar"), TARGET, Gains::PAPER, &[]);
    for xi in states(TARGET, 4, |xi1| xi1).iter().take(2_000) {
        match (interpreted.control(xi), compiled.control(xi)) {
            (Ok(a), Ok(b)) => assert!(relative_eq!(
                a.u1,
                b.u1,
                max_relative = 1e-11,
                epsilon = 1e-12
            )),
            (Err(_), Err(_)) => {}
            (a, b) => panic!("at {xi:?}: {a:?} vs {b:?}"),
        }
    }
}
