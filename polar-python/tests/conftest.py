"""Shared fixtures: the paper's setting, the workspace's files and the `polar` program."""

import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import polar_controller as pc

WORKSPACE = pathlib.Path(__file__).resolve().parents[2]
SPECS = WORKSPACE / "polar" / "specs"
GALLERY = WORKSPACE / "tests" / "gallery" / "src" / "lib.rs"

# the paper's target and initial states (Section 5.3)
TARGET = [3.0, 2.0, 4.0]
XI0_OMEGA = [1.0, 4.0, 6.0]
XI0_OPPOSITE = [1.0, -1.0, 2.0]


# System A with the third field scaled by a parameter: System A itself at b = 1
PARAMETRISED = """
struct Scaled {
    params: [b],
    state: [xi1, xi2, xi3],
    g1: [1, 0, 0],
    g2: [0, 1, b * xi1],
    gamma: |alpha, beta| tan(beta) - tan(alpha),
    omega: (-PI / 2, PI / 2),
}
"""


def spec_text(name):
    return (SPECS / name).read_text()


@pytest.fixture
def system_a():
    return pc.SystemA(TARGET)


@pytest.fixture
def system_b():
    return pc.SystemB(TARGET)


@pytest.fixture(scope="session")
def polar_program():
    """The `polar` program of this workspace: $POLAR, else built (or found up to date)
    by cargo."""
    given = os.environ.get("POLAR")
    if given:
        return given
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.fail("no `polar` program: set $POLAR or put cargo on the PATH")
    subprocess.run([cargo, "build", "--quiet", "-p", "polar"], cwd=WORKSPACE, check=True)
    return str(WORKSPACE / "target" / "debug" / "polar")


def states_around(target, count, seed=0, spread=4.0):
    """`count` states drawn uniformly in a box around `target`."""
    rng = np.random.default_rng(seed)
    return np.asarray(target) + rng.uniform(-spread, spread, (count, 3))
