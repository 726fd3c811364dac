//! The exported C against the generated Rust, both called through the same C signature
//! (`ffi_bench::Control`), over the same 10⁴ feasible states, in one run.
//!
//! `cargo bench -p ffi-bench`

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use ffi_bench::{Controller, System};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const TARGET: [f64; 3] = [3.0, 2.0, 4.0];
const STATES: usize = 10_000;

/// 10⁴ states where both controllers are defined, the same in every run.
fn feasible_states(controller: &Controller) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut states = Vec::with_capacity(STATES);
    while states.len() < STATES {
        let xi = TARGET.map(|t| t + rng.random_range(-4.0..4.0));
        if controller.control(&xi).0 == 0 {
            states.push(xi);
        }
    }
    states
}

fn bench(c: &mut Criterion) {
    for (name, system) in [("system_a", System::A), ("system_b", System::B)] {
        let exported = Controller::c(system, TARGET).unwrap();
        let generated = Controller::rust(system, TARGET).unwrap();
        let states = feasible_states(&generated);
        let mut group = c.benchmark_group(name);
        group.throughput(Throughput::Elements(STATES as u64));
        for (back_end, controller) in [("exported C", &exported), ("generated Rust", &generated)] {
            let (ctl, control) = controller.parts();
            group.bench_function(back_end, |b| {
                b.iter(|| {
                    let mut u = [0.0; 2];
                    let control = black_box(control);
                    for xi in &states {
                        // SAFETY: `ctl` is the live controller `control` belongs to; `xi`
                        // and `u` are three and two doubles.
                        let code = unsafe { control(ctl, xi.as_ptr(), u.as_mut_ptr()) };
                        black_box((code, u));
                    }
                });
            });
        }
        group.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(std::time::Duration::from_secs(1))
        .measurement_time(std::time::Duration::from_secs(4));
    targets = bench
}
criterion_main!(benches);
