//! Both back ends behind the harness answer alike: the harness compares controllers, so
//! it must hold the same law on both sides.

use approx::relative_eq;
use ffi_bench::{Controller, System};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn both_back_ends_give_the_same_controls_and_codes() {
    let target = [3.0, 2.0, 4.0];
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for system in [System::A, System::B] {
        let c = Controller::c(system, target).unwrap();
        let rust = Controller::rust(system, target).unwrap();
        let mut feasible = 0;
        for _ in 0..2_000 {
            let mut xi = target.map(|t| t + rng.random_range(-4.0..4.0));
            if rng.random_bool(0.05) {
                xi[1] = target[1];
                xi[2] = target[2];
            }
            let (c_code, c_u) = c.control(&xi);
            let (rust_code, rust_u) = rust.control(&xi);
            assert_eq!(c_code, rust_code, "{system:?} at {xi:?}");
            if c_code == 0 {
                feasible += 1;
                for (a, b) in c_u.iter().zip(rust_u) {
                    assert!(
                        relative_eq!(*a, b, max_relative = 1e-13, epsilon = 1e-300),
                        "{system:?} at {xi:?}: {c_u:?} {rust_u:?}"
                    );
                }
            }
        }
        assert!(feasible > 500, "{system:?}: {feasible} feasible states");
    }
}

#[test]
fn a_target_the_init_refuses_gives_no_controller() {
    // System B at ξd1 = 0: β0 = 0 is the end of Ω = (0, π/2)
    assert!(Controller::c(System::B, [0.0, 2.0, 4.0]).is_none());
    assert!(Controller::rust(System::B, [0.0, 2.0, 4.0]).is_none());
}
