"""Polar-coordinate feedback for three-state driftless systems, from Python.

The controllers of Pazderski, Szulczyński and Kozłowski (2012): the law (27), (31)
derived at compile time for the paper's System A and System B, or at run time for a
declaration in the ``polar_controller!`` language (:meth:`System.from_spec`).

>>> import polar_controller as pc
>>> a = pc.SystemA([3.0, 2.0, 4.0])
>>> u1, u2 = a.control([1.0, 4.0, 6.0])
"""

from collections import namedtuple

import numpy as np

from ._native import (
    ConfigError,
    ControlError,
    DeclarationError,
    System,
    SystemA,
    SystemB,
    Trajectory,
    _linearization,
    _time_control_loop,
    tune,
)

__all__ = [
    "ConfigError",
    "ControlError",
    "DeclarationError",
    "Linearization",
    "System",
    "SystemA",
    "SystemB",
    "Trajectory",
    "linearization",
    "tune",
]

class Linearization(namedtuple("Linearization", ["H", "eigenvalues", "omega0", "zeta"])):
    """The linearised angle dynamics near α = β = β0 (eqs. 44–46).

    H: the 2×2 matrix acting on (α̃, β̃); eigenvalues: the roots of λ² + k1 λ + k2²/c, a
    complex array, the one with the larger real part first; omega0 = k2/√c;
    zeta = k1√c/(2k2). It unpacks as four values, and reads by attribute or by name
    (``lin.H``, ``lin["zeta"]``).
    """

    __slots__ = ()

    def __getitem__(self, key):
        if isinstance(key, str):
            try:
                return getattr(self, key)
            except AttributeError:
                raise KeyError(key) from None
        return super().__getitem__(key)

    def keys(self):
        return self._fields


def linearization(k1, k2, c):
    """H, the eigenvalues, ω0 and ζ of the gains (k1, k2, c), as a :class:`Linearization`."""
    h, eigenvalues, omega0, zeta = _linearization(k1, k2, c)
    eigenvalues = np.array([complex(re, im) for re, im in eigenvalues])
    return Linearization(h, eigenvalues, np.float64(omega0), np.float64(zeta))


def _rebuild(kind, text, target, k1, k2, m, c, params):
    """Rebuilds a pickled :class:`System` (see ``System.__reduce__``)."""
    if kind == "SystemA":
        return SystemA(target, k1=k1, k2=k2, m=m, c=c)
    if kind == "SystemB":
        return SystemB(target, k1=k1, k2=k2, m=m, c=c)
    return System.from_spec(text, target, k1=k1, k2=k2, m=m, c=c, params=dict(params))
