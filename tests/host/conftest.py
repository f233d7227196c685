"""Fixtures for the host tests: the real FMUs (built by `make fmu`) in real hosts.

ROBOT_FMU and SHIP_FMU override the FMU paths (default target/fmu/*.fmu).
"""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import cablehost  # noqa: E402

#: The paper scenario's length in the host tests (s). The controller reaches its boundary
#: layer in about 2 s; 6 s cover the transient and one and a half heave periods.
PAPER_STOP = 6.0


@pytest.fixture(scope="session")
def robot_fmu() -> Path:
    return cablehost.require(cablehost.robot_fmu())


@pytest.fixture(scope="session")
def ship_fmu() -> Path:
    return cablehost.require(cablehost.ship_fmu())


@pytest.fixture(scope="session")
def paper_run(robot_fmu):
    """The paper's scenario in fmpy, heave given as rotator.down, v_down and a_down."""
    return cablehost.simulate(robot_fmu, PAPER_STOP, cablehost.heave_input(PAPER_STOP))
