"""The cost per state of System A's law (62), (63) over 10^5 states, side by side in one
run: the Rust loop (the generated code called in a plain Rust loop), `control_batch`,
a Python loop of `control`, SymPy's `lambdify` with numpy, and CasADi's `map`.

    pip install './polar-python[bench]'
    python polar-python/bench/control_batch.py [--states 100000] [--repeats 7]

Prints a Markdown table (docs/performance.md holds one) and checks that every back end
evaluates the same law (the largest relative difference from `control_batch`).
"""

import argparse
import platform
import time

import numpy as np

import polar_controller as pc

TARGET = (3.0, 2.0, 4.0)
K1, K2, M, C = 3.0, 1.0, 3, 0.5


def states(count, seed=0):
    """States around the target with x2 ≠ 0, where System A's law is defined."""
    rng = np.random.default_rng(seed)
    xi = np.asarray(TARGET) + rng.uniform(-4.0, 4.0, (count, 3))
    xi[:, 1] = np.where(np.abs(xi[:, 1] - TARGET[1]) < 1e-2, TARGET[1] + 0.5, xi[:, 1])
    return xi


def best(function, repeats):
    """The fastest of `repeats` calls, s."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def sympy_law():
    """System A's law (eqs. 61-63) in SymPy, lambdified for numpy arrays."""
    import sympy as sp

    xi1, xi2, xi3 = sp.symbols("xi1 xi2 xi3", real=True)
    x2, x3 = xi2 - TARGET[1], xi3 - TARGET[2]
    rho_alpha, alpha = sp.sqrt(x2**2 + x3**2), sp.atan2(x3, x2)
    beta, beta0 = sp.atan(xi1), sp.atan(TARGET[0])

    def gamma(a, b):
        return sp.tan(b) - sp.tan(a)

    s, c_m = sp.sin(beta - alpha), sp.cos(beta - alpha) ** M
    u1 = -K1 * gamma(alpha, beta) - K2 * (c_m / sp.cos(alpha) ** 2) * (
        s + (1 / C) * sp.cos(alpha) * sp.cos(beta) * gamma(alpha, beta0)
    )
    u2 = -K2 * sp.cos(beta) * c_m * rho_alpha
    return sp.lambdify((xi1, xi2, xi3), (u1, u2), modules="numpy", cse=True)


def casadi_law(count):
    """System A's law in CasADi's SX, as a Function mapped over `count` columns."""
    import casadi as ca

    xi = ca.SX.sym("xi", 3)
    x2, x3 = xi[1] - TARGET[1], xi[2] - TARGET[2]
    rho_alpha, alpha = ca.sqrt(x2**2 + x3**2), ca.atan2(x3, x2)
    beta, beta0 = ca.atan(xi[0]), np.arctan(TARGET[0])

    def gamma(a, b):
        return ca.tan(b) - ca.tan(a)

    s, c_m = ca.sin(beta - alpha), ca.cos(beta - alpha) ** M
    u1 = -K1 * gamma(alpha, beta) - K2 * (c_m / ca.cos(alpha) ** 2) * (
        s + (1 / C) * ca.cos(alpha) * ca.cos(beta) * gamma(alpha, beta0)
    )
    u2 = -K2 * ca.cos(beta) * c_m * rho_alpha
    law = ca.Function("law", [xi], [ca.vertcat(u1, u2)])
    return law.map(count, "serial")


def relative_difference(u, reference):
    scale = np.maximum(np.abs(reference), 1.0)
    return float(np.max(np.abs(u - reference) / scale))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=100_000)
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    n, repeats = args.states, args.repeats
    system = pc.SystemA(list(TARGET), k1=K1, k2=K2, m=M, c=C)
    xi = states(n)

    u_batch, ok = system.control_batch(xi)
    assert ok.all(), "every benchmark state is feasible"
    rows = []

    rust = pc._time_control_loop(system, xi, repeats)
    rows.append(("Rust loop over `control` (generated code)", rust, 0.0))
    batch = best(lambda: system.control_batch(xi), repeats) / n
    rows.append(("`control_batch` (one call, GIL released)", batch, 0.0))

    subset = xi[: max(n // 20, 1)]
    loop = best(lambda: [system.control(row) for row in subset], max(repeats // 2, 1)) / len(subset)
    rows.append(("Python loop of `control`", loop, 0.0))

    try:
        law = sympy_law()
        columns = (xi[:, 0], xi[:, 1], xi[:, 2])
        u_sympy = np.column_stack(law(*columns))
        rows.append(("SymPy `lambdify` (numpy, cse)", best(lambda: law(*columns), repeats) / n,
                     relative_difference(u_sympy, u_batch)))
    except ImportError:
        print("(SymPy not installed: pip install sympy)")
    try:
        mapped = casadi_law(n)
        columns = xi.T.copy()
        u_casadi = np.asarray(mapped(columns)).T
        rows.append(("CasADi `Function.map` (serial)", best(lambda: mapped(columns), repeats) / n,
                     relative_difference(u_casadi, u_batch)))
    except ImportError:
        print("(CasADi not installed: pip install casadi)")

    print(f"System A, {n} states, best of {repeats}; {platform.processor() or platform.machine()}, "
          f"Python {platform.python_version()}, numpy {np.__version__}\n")
    print("| back end | ns per state | × Rust loop | max rel. difference from `control_batch` |")
    print("| --- | ---: | ---: | ---: |")
    for name, seconds, difference in rows:
        print(f"| {name} | {seconds * 1e9:.1f} | {seconds / rust:.2f} | {difference:.1e} |")


if __name__ == "__main__":
    main()
