"""The paper's closed forms (62), (63) for System A and (72), (73) for System B, written
out by hand from the paper, independently of the toolkit's derivation."""

import math


def _polar(xi, target):
    x2, x3 = xi[1] - target[1], xi[2] - target[2]
    return math.hypot(x2, x3), math.atan2(x3, x2)


def system_a(xi, target, k1=3.0, k2=1.0, m=3, c=0.5):
    """u1, u2 of System A (eqs. 61-63), β = atan ξ1, β0 = atan ξd1."""
    rho_alpha, alpha = _polar(xi, target)
    beta, beta0 = math.atan(xi[0]), math.atan(target[0])

    def gamma(a, b):
        return math.tan(b) - math.tan(a)

    s, c_m = math.sin(beta - alpha), math.cos(beta - alpha) ** m
    u1 = -k1 * gamma(alpha, beta) - k2 * (c_m / math.cos(alpha) ** 2) * (
        s + (1.0 / c) * math.cos(alpha) * math.cos(beta) * gamma(alpha, beta0)
    )
    u2 = -k2 * math.cos(beta) * c_m * rho_alpha
    return u1, u2


def system_b(xi, target, k1=3.0, k2=1.0, m=3, c=0.5):
    """u1, u2 of System B (eqs. 71-73) for ξ1 > 0, β = atan ξ1², β0 = atan ξd1²."""
    rho_alpha, alpha = _polar(xi, target)
    beta, beta0 = math.atan(xi[0] ** 2), math.atan(target[0] ** 2)

    def gamma(a, b):
        return 1.0 / math.tan(2.0 * b) - 1.0 / math.tan(2.0 * a)

    s, c_m = math.sin(beta - alpha), math.cos(beta - alpha) ** m
    bracket = -k1 * gamma(alpha, beta) + 2.0 * k2 * (s * c_m / math.sin(2.0 * alpha) ** 2) * (
        1.0 + (1.0 / c) * gamma(alpha, beta0) / gamma(alpha, beta)
    )
    u1 = -(math.sin(beta) ** 2 / math.sqrt(math.tan(beta))) * bracket
    u2 = -k2 * math.cos(beta) * c_m * rho_alpha
    return u1, u2
