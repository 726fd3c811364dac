// Mistake: both angles of `gamma` share a name.
use controller_macros::polar_controller;

polar_controller! {
    pub struct S {
        state: [xi1, xi2, xi3],
        g1: [1, 0, 0],
        g2: [0, 1, xi1],
        gamma: |beta, beta| tan(beta) - tan(beta),
        omega: (-PI / 2, PI / 2),
        check: { target: [3, 2, 4], region: [1..5, 2.5..6, 4.5..8] },
    }
}

fn main() {}
