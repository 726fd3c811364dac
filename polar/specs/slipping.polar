/// System A with a first field that changes sign on its check region: A3 fails, and
/// `polar check` says where (docs/dsl.md).
struct Slipping {
    state: [xi1, xi2, xi3],
    g1: [xi2 - 3, 0, 0],
    g2: [0, 1, xi1],
    gamma: |alpha, beta| tan(beta) - tan(alpha),
    omega: (-PI / 2, PI / 2),
    check: { target: [3, 2, 4], region: [1..5, 2.5..6, 4.5..8] },
}
