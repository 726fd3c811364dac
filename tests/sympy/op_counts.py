"""Operation counts of SymPy's cse() on the same laws the macro generates.

    pip install sympy && python3 tests/sympy/op_counts.py

Builds System A's and B's law (31), (27) the way controller-codegen derives it: gamma and
its partials in the angle symbols, then alpha = atan2(x3, x2), beta = atan2(g23, g22),
beta0 = atan2 at the target, cos^m(beta - alpha) as the symbol C (m is a run-time gain),
and s/gamma guarded by the same series and the same two conditions as a Piecewise. Prints count_ops of cse's output.
"""
import sympy as sp

GUARD = sp.Rational(1, 10000)


def law(g2, gamma_of):
    xi1, xi2, xi3, d1, d2, d3, k1, k2, c, C = sp.symbols("xi1 xi2 xi3 d1 d2 d3 k1 k2 c C", real=True)
    a, b = sp.symbols("alpha beta", real=True)
    g21, g22, g23 = g2(xi1)
    g11 = 1
    x2, x3 = xi2 - d2, xi3 - d3
    rho_alpha = sp.sqrt(x2**2 + x3**2)
    rho_beta = sp.sqrt(g22**2 + g23**2)
    h1 = (g22 * sp.diff(g23, xi1) - g23 * sp.diff(g22, xi1)) / rho_beta**2
    gamma = gamma_of(a, b)
    ga, gb = sp.diff(gamma, a), sp.diff(gamma, b)
    gbb, gbbb = sp.diff(gb, b), sp.diff(gb, b, 2)
    s = sp.sin(b - a)
    sigma = sp.sign(sp.cos(b - a))
    series = sigma / (gb - sigma * gbb * s / 2 + (gbbb + gb) * s**2 / 6)
    ratio = sp.Piecewise(
        (s / gamma, sp.Abs(s) > GUARD), (s / gamma, sp.Abs(gamma) > 2 * GUARD * sp.Abs(gb)), (series, True)
    )
    _, d22, d23 = g2(d1)
    beta0 = sp.atan2(d23, d22)
    gamma0, gamma0a = gamma.subs(b, beta0), ga.subs(b, beta0)
    u2 = -k2 * C * rho_alpha / rho_beta
    bracket = -k1 * gamma + k2 * s * C * ga + (k2 / c) * ratio * gamma0 * gamma0a * C
    u1 = (bracket / gb + (0 + h1 * g21) * k2 * (rho_alpha / rho_beta) * C) / (h1 * g11)
    at_state = {a: sp.atan2(x3, x2), b: sp.atan2(g23, g22)}
    return [u1.subs(at_state), u2.subs(at_state)]


def count(exprs):
    replacements, reduced = sp.cse(exprs)
    return sum(sp.count_ops(e) for _, e in replacements) + sum(sp.count_ops(e) for e in reduced)


system_a = law(lambda x: (0, 1, x), lambda a, b: sp.tan(b) - sp.tan(a))
system_b = law(lambda x: (0, 1, x**2), lambda a, b: sp.cot(2 * b) - sp.cot(2 * a))
print("SymPy", sp.__version__, "cse() + count_ops of u1, u2:")
print("  System A:", count(system_a))
print("  System B:", count(system_b))
