//! Time per call of the generated controllers against the paper's hand-written closed
//! forms, the same law interpreted at run time, and a hand-written law with no
//! trigonometric call; and the cost of derivation and of simulation.
//!
//! A declaration read at run time is measured both ways, compiled to machine code
//! (`run_time_compiled`) and interpreted (`run_time_interpreted`), feasibility checks
//! included as in `generated`.
//!
//! `cargo bench -p workspace-tests --bench control`

use std::hint::black_box;

use controller_codegen::interpret::Interpreter;
use controller_core::simulate::{ClosedLoop, Output, Rk4};
use controller_core::{Control, ControlledSystem, Gains, PolarSystem};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use polar::declared::Declared;
use polar::experiments::{catalogue, XI0_OMEGA};
use proc_macro2::TokenStream;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use systems::{SystemA, SystemB};
use workspace_tests::{algebraic, paper, TARGET};

const STATES: usize = 10_000;

/// A hand-written law: state, target, gains to the control.
type HandWritten = fn(&[f64; 3], &[f64; 3], &Gains) -> Control;

/// System A's and B's declarations, as the macro reads them.
const SYSTEM_A: &str =
    "pub struct SystemA { state: [xi1, xi2, xi3], g1: [1, 0, 0], g2: [0, 1, xi1],
    gamma: |alpha, beta| tan(beta) - tan(alpha), omega: (-PI / 2, PI / 2) }";
const SYSTEM_B: &str =
    "pub struct SystemB { state: [xi1, xi2, xi3], g1: [1, 0, 0], g2: [0, 1, xi1.powi(2)],
    gamma: |alpha, beta| cot(2 * beta) - cot(2 * alpha), omega: (0, PI / 2) }";

/// 10,000 feasible states off the singular line, the same in every run.
fn feasible_states<S: PolarSystem>(system: &S, xi1: (f64, f64)) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut states = Vec::with_capacity(STATES);
    while states.len() < STATES {
        let xi = [
            rng.random_range(xi1.0..xi1.1),
            TARGET[1] + rng.random_range(-4.0..4.0),
            TARGET[2] + rng.random_range(-4.0..4.0),
        ];
        let polar = system.polar(&xi);
        if system.control(&xi).is_ok() && (polar.beta - polar.alpha).sin().abs() > 1e-3 {
            states.push(xi);
        }
    }
    states
}

fn bench_system<S: PolarSystem>(
    c: &mut Criterion,
    name: &str,
    system: &S,
    declaration: &str,
    states: &[[f64; 3]],
    hand: [HandWritten; 2],
) {
    let gains = Gains::PAPER;
    let interpreter = Interpreter::new(declaration.parse().unwrap()).unwrap();
    let beta0 = interpreter.beta0(&TARGET);
    let mut group = c.benchmark_group(format!("control/{name}"));
    group.throughput(Throughput::Elements(states.len() as u64));
    group.bench_function("generated", |b| {
        b.iter(|| {
            states
                .iter()
                .map(|xi| black_box(system.control(black_box(xi)).unwrap()).u1)
                .sum::<f64>()
        });
    });
    group.bench_function("hand_written", |b| {
        b.iter(|| {
            states
                .iter()
                .map(|xi| black_box(hand[0](black_box(xi), &TARGET, &gains)).u1)
                .sum::<f64>()
        });
    });
    group.bench_function("no_trig", |b| {
        b.iter(|| {
            states
                .iter()
                .map(|xi| black_box(hand[1](black_box(xi), &TARGET, &gains)).u1)
                .sum::<f64>()
        });
    });
    // a declaration read at run time, its feasibility checks included, as `generated`:
    // the law compiled to machine code, and interpreted
    let read = || polar::declared::parse(declaration, name).unwrap();
    let compiled = Declared::new(read(), TARGET, gains).unwrap();
    assert!(compiled.is_compiled());
    let declared_interpreted = Declared::interpreted(read(), TARGET, gains).unwrap();
    for (label, declared) in [
        ("run_time_compiled", &compiled),
        ("run_time_interpreted", &declared_interpreted),
    ] {
        group.bench_function(label, |b| {
            b.iter(|| {
                states
                    .iter()
                    .map(|xi| black_box(declared.control(black_box(xi)).unwrap()).u1)
                    .sum::<f64>()
            });
        });
    }
    group.bench_function("interpreted", |b| {
        b.iter(|| {
            states
                .iter()
                .map(|xi| black_box(interpreter.control(black_box(xi), &TARGET, &gains, beta0)).u1)
                .sum::<f64>()
        });
    });
    group.finish();
}

fn controls(c: &mut Criterion) {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let b = SystemB::new(TARGET, Gains::PAPER).unwrap();
    let states_a = feasible_states(&a, (-3.0, 6.0));
    let states_b = feasible_states(&b, (0.3, 6.0));
    bench_system(
        c,
        "system_a",
        &a,
        SYSTEM_A,
        &states_a,
        [paper::system_a, algebraic::system_a],
    );
    bench_system(
        c,
        "system_b",
        &b,
        SYSTEM_B,
        &states_b,
        [paper::system_b, algebraic::system_b],
    );
}

fn derivation(c: &mut Criterion) {
    let tokens: TokenStream = SYSTEM_B.parse().unwrap();
    c.bench_function("derive_and_emit/system_b", |b| {
        b.iter(|| controller_codegen::polar_controller(black_box(tokens.clone())));
    });
}

fn simulation(c: &mut Criterion) {
    let a = SystemA::new(TARGET, Gains::PAPER).unwrap();
    let closed_loop = ClosedLoop::new(&a);
    c.bench_function("simulate/a1_rk4_1ms_15s", |b| {
        b.iter(|| {
            Rk4 { dt: 1e-3 }.run(
                &closed_loop,
                black_box(XI0_OMEGA),
                15.0,
                Output::Every(0.01),
            )
        });
    });
    let experiments = catalogue();
    let mut group = c.benchmark_group("simulate");
    group.sample_size(10);
    group.bench_function("reproduce_catalogue", |b| {
        b.iter(|| {
            experiments
                .iter()
                .map(|e| e.run().unwrap().steps)
                .sum::<usize>()
        });
    });
    group.finish();
}

criterion_group!(benches, controls, derivation, simulation);
criterion_main!(benches);
