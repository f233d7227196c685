"""Fixtures for the host tests: the real FMUs (built by `make fmu`) in real hosts, through the
host package cablerobot_host (installed into .venv by `make venv`).

ROBOT_FMU and SHIP_FMU override the FMU paths (default target/fmu/*.fmu); CABLESIM the native
runner (default target/release/cablesim, else `cargo run`).
"""

import os
import subprocess
from pathlib import Path

import pytest

import cablerobot_host as host

ROOT = Path(__file__).resolve().parents[2]

#: The paper scenario's length in the host tests (s). The controller reaches its boundary
#: layer in about 2 s; 6 s cover the transient and one and a half heave periods.
PAPER_STOP = 6.0


def fmu_path(env: str, name: str) -> Path:
    return host.require(Path(os.environ.get(env, ROOT / "target/fmu" / name)).resolve())


def cablesim(*args, check: bool = True) -> subprocess.CompletedProcess:
    """The native runner with `args`; with `check`, its failure fails the test."""
    exe = os.environ.get("CABLESIM", str(ROOT / "target/release/cablesim"))
    cmd = [exe] if os.path.isfile(exe) else ["cargo", "run", "--locked", "--release", "--quiet", "--bin", "cablesim", "--"]
    r = subprocess.run(cmd + [str(a) for a in args], cwd=ROOT, capture_output=True, text=True)
    if check:
        assert r.returncode == 0, f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}"
    return r


@pytest.fixture
def logs_in_a_temporary_folder(tmp_path, monkeypatch):
    """A robot without `log.path` logs to <instance>.mcap in the working directory: the test's
    temporary folder, not the repository (`pytestmark = pytest.mark.usefixtures(...)`)."""
    monkeypatch.chdir(tmp_path)


@pytest.fixture(scope="session")
def robot_fmu() -> Path:
    return fmu_path("ROBOT_FMU", "TwoStageCableRobot.fmu")


@pytest.fixture(scope="session")
def ship_fmu() -> Path:
    return fmu_path("SHIP_FMU", "ShipMotion.fmu")


@pytest.fixture(scope="session")
def robot(robot_fmu) -> host.Model:
    """The robot FMU's model description."""
    return host.Model(robot_fmu)


@pytest.fixture(scope="session")
def names(robot) -> host.RobotNames:
    """The robot's name groups, found in its model description."""
    return host.RobotNames.of(robot)


@pytest.fixture(scope="session")
def paper_run(robot_fmu, names):
    """The paper's scenario in fmpy, heave given as rotator.down, v_down and a_down."""
    return host.simulate(robot_fmu, PAPER_STOP, host.heave_input(names, PAPER_STOP))
