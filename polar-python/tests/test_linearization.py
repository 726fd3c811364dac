"""`linearization`: H of eq. (44), its eigenvalues, ω0 and ζ (eqs. 45, 46)."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar_controller as pc


@pytest.mark.parametrize("k1, k2, c", [(3.0, 1.0, 0.5), (1.0, 2.0, 0.05), (10.0, 0.5, 4.0), (1e4, 1.0, 1.0)])
def test_the_linearisation_is_eqs_44_to_46(k1, k2, c):
    lin = pc.linearization(k1, k2, c)
    H, eigenvalues, omega0, zeta = lin  # unpacks as four values
    assert lin.H is H and lin.eigenvalues is eigenvalues and lin["zeta"] == zeta
    assert dict(lin)["omega0"] == omega0
    assert_allclose(H, [[k2, -k2], [k1 + k2 * (1 + 1 / c), -k1 - k2]], rtol=1e-15)
    # the eigenvalues of H itself, computed by LAPACK, and the roots of λ² + k1 λ + k2²/c
    by_lapack = sorted(np.linalg.eigvals(H), key=lambda z: (-z.real, -z.imag))
    assert_allclose(eigenvalues, by_lapack, rtol=1e-8, atol=1e-12)
    assert_allclose(np.polyval([1.0, k1, k2 * k2 / c], eigenvalues), 0.0, atol=1e-9 * k1 * k1)
    assert eigenvalues.dtype == np.complex128 and eigenvalues[0].real >= eigenvalues[1].real
    assert_allclose(omega0, k2 / math.sqrt(c), rtol=1e-15)
    assert_allclose(zeta, k1 * math.sqrt(c) / (2 * k2), rtol=1e-15)


def test_an_underdamped_pair_is_complex():
    _, eigenvalues, _, zeta = pc.linearization(0.5, 1.0, 1.0)
    assert zeta < 1
    assert_allclose(eigenvalues, [complex(-0.25, math.sqrt(0.9375)), complex(-0.25, -math.sqrt(0.9375))], rtol=1e-14)


def test_tune_inverts_omega0_and_zeta():
    gains = pc.tune(2.0, 0.7, k2=1.5, m=5)
    lin = pc.linearization(gains["k1"], gains["k2"], gains["c"])
    assert_allclose([lin.omega0, lin.zeta], [2.0, 0.7], rtol=1e-14)
    assert gains["m"] == 5 and gains["k2"] == 1.5


@pytest.mark.parametrize("k1, k2, c", [(-1.0, 1.0, 0.5), (3.0, 0.0, 0.5), (3.0, 1.0, math.inf)])
def test_bad_gains_are_refused(k1, k2, c):
    with pytest.raises(pc.ConfigError, match="must be positive"):
        pc.linearization(k1, k2, c)
