// System B (eq. 53), as `polar simulate --spec` reads it: the body of a
// `polar_controller!` block. The same declaration as in systems/src/lib.rs.
struct SystemB {
    state: [xi1, xi2, xi3],
    g1: [1, 0, 0],
    g2: [0, 1, xi1.powi(2)],
    gamma: |alpha, beta| cot(2 * beta) - cot(2 * alpha),
    omega: (0, PI / 2),
}
