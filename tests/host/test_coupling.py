"""One-way coupling ShipMotion -> robot in the hosts people use: a plain fmpy loop that passes
the ship's outputs in initialization mode or only from the first step, and the shipped SSP
system in fmpy's SSP simulator."""

import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT
from cablerobot_host.slave import Slave

STEP = 0.01
STOP = 30.0


# the robot logs to <instance>.mcap in the working directory: a temporary one (conftest.py)
pytestmark = pytest.mark.usefixtures("logs_in_a_temporary_folder")


def couple(robot_fmu, ship_fmu, names, seed, in_initialization, stop=STOP):
    """The ship (sea state 4, `seed`) drives the robot at 10 ms steps; the rows (time, tensions)
    and the robot's logger messages. Raises on a discard or error status."""
    ship = Slave(ship_fmu, "ship")
    try:
        robot = Slave(robot_fmu, "robot")
    except BaseException:
        ship.close()
        raise
    try:
        ship.fmu.setInteger([ship.vr["sea.seed"]], [seed])
        robot.fmu.setBoolean([robot.vr["log.enabled"]], [False])
        rot = list(names.rotator_inputs)
        for s in (ship, robot):
            s.fmu.enterInitializationMode()
        if in_initialization:
            robot.set(rot, ship.get(rot))
        for s in (ship, robot):
            s.fmu.exitInitializationMode()
        rows, t = [], 0.0
        for k in range(int(round(stop / STEP))):
            t = k * STEP
            robot.set(rot, ship.get(rot))
            ship.fmu.doStep(t, STEP)
            robot.fmu.doStep(t, STEP)
            rows.append([t + STEP, *robot.get(names.tensions)])
        return np.array(rows), robot.messages
    finally:
        ship.close()
        robot.close()


def assert_holds(rows, what):
    """Finite tensions all through, positive after the controller's start transient (a cable or
    two may go slack for the first 30 ms when the ship moves at the start, either way)."""
    tens = rows[:, 1:]
    assert np.all(np.isfinite(tens)), f"{what}: non-finite tension"
    late = rows[:, 0] >= 0.1
    assert tens[late].min() > 0.0, f"{what}: min tension {tens[late].min():.1f} N after 0.1 s"


@pytest.mark.parametrize("seed", [0, 2, 4])
def test_the_robot_holds_when_the_ship_outputs_arrive_only_from_the_first_step(robot_fmu, ship_fmu, names, seed):
    rows, messages = couple(robot_fmu, ship_fmu, names, seed, in_initialization=False)
    assert len(rows) == int(round(STOP / STEP)), "a step failed"
    assert_holds(rows, f"seed {seed}")
    assert any("binds to the rotator motion of the first step" in m for m in messages), messages[:5]


def test_the_robot_holds_when_the_ship_outputs_are_passed_in_initialization(robot_fmu, ship_fmu, names):
    rows, messages = couple(robot_fmu, ship_fmu, names, 0, in_initialization=True)
    assert_holds(rows, "seed 0")
    assert not any("binds to the rotator motion" in m for m in messages), "bound although set in initialization"


def test_both_ways_agree_once_bound(robot_fmu, ship_fmu, names):
    """The bound start is the start the host would have given in initialization mode."""
    a, _ = couple(robot_fmu, ship_fmu, names, 1, in_initialization=False, stop=5.0)
    b, _ = couple(robot_fmu, ship_fmu, names, 1, in_initialization=True, stop=5.0)
    assert np.array_equal(a, b), f"the bound run differs by up to {np.abs(a - b).max()} N"


def test_the_shipped_ssp_runs_in_fmpy(robot_fmu, ship_fmu, tmp_path):
    r = subprocess.run([sys.executable, str(ROOT / "examples/ssp/run_ssp.py"), "--host", "fmpy", "--stop", "10",
                        "--out", tmp_path, "--robot", robot_fmu, "--ship", ship_fmu],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    header = (tmp_path / "ssp.csv").read_text().splitlines()[0].split(",")
    rows = np.loadtxt(tmp_path / "ssp.csv", delimiter=",", skiprows=1)
    data = {n: rows[:, i] for i, n in enumerate(header)}
    tens = np.stack([data[n] for n in header if n.startswith("cable[") and n.endswith("].tension")], -1)
    assert tens.shape[1] == 12 and data["time"][-1] >= 9.99
    assert np.all(np.isfinite(tens)), "non-finite tension in fmpy's SSP run"
    settled = data["time"] >= 0.1
    assert tens[settled].min() > 0.0, f"min tension {tens[settled].min():.1f} N in fmpy's SSP run"
    # the .ssd's parameters reached the ship: sea state 4 (Hs 1.9 m) heaves the crane point
    late = data["time"] >= 5.0
    assert np.ptp(data["rotator.down"][late]) > 0.3
    assert not list(tmp_path.glob("*.mcap")), "log.enabled = false did not reach the robot"


def test_a_pose_record_coarser_than_the_step_gives_the_exact_rate_tensions(robot_fmu, names, paper_run):
    """The paper's heave as a 10 ms table of rotator.down alone, 1 ms communication steps (fmpy
    interpolates the table linearly: a kink every 10 ms), derivatives from a 40 ms pose window."""
    from conftest import PAPER_STOP

    import cablerobot_host as host

    table = host.heave_input(names, PAPER_STOP, dt=0.01, pose_only=True)
    run = host.simulate(robot_fmu, PAPER_STOP, table, start_values={"rotator.window": 0.04},
                        outputs=names.tensions)
    late = paper_run["time"] >= 3.0
    assert np.allclose(run["time"], paper_run["time"])
    for n in names.tensions:
        exact, coarse = paper_run[n][late], run[n][late]
        rel = np.abs(coarse - exact) / np.abs(exact)
        assert rel.max() <= 0.02, (
            f"{n}: differs from the exact-rate run by {100 * rel.max():.2f} % at "
            f"t = {paper_run['time'][late][rel.argmax()]:.3f} s"
        )


def test_a_pose_record_coarser_than_the_step_needs_no_parameter(robot_fmu, names, paper_run, tmp_path,
                                                                monkeypatch):
    """The same 10 ms record of the six poses through fmpy's simulate_fmu with every parameter
    at its default (rotator.window = -1 chooses the window from how often the poses change):
    cable 4's least and greatest tension after the start within 2 % of the exact-rate run's.
    With the former default (window 0, three points) they were 352 and 1462 N against 678 and
    1136 N."""
    from conftest import PAPER_STOP
    from fmpy import simulate_fmu

    import cablerobot_host as host

    t = np.arange(int(round(PAPER_STOP / 0.01)) + 1) * 0.01
    table = host.table([("time", t)] + [(n, np.zeros_like(t)) for n in names.rotator_pose])
    table["rotator.down"] = host.HEAVE_AMPLITUDE * np.sin(host.HEAVE_OMEGA * t)
    monkeypatch.chdir(tmp_path)  # the default step log goes to the working directory
    run = simulate_fmu(str(robot_fmu), start_time=0.0, stop_time=PAPER_STOP, step_size=1e-3,
                       output_interval=1e-3, fmi_type="CoSimulation", input=table,
                       output=["cable[4].tension"])
    assert np.allclose(run["time"], paper_run["time"])
    # the first steps estimate the rates from one or two poses (both runs start with the
    # transient to the set point): compare from 2 s on
    late = paper_run["time"] >= 2.0
    coarse, exact = run["cable[4].tension"][late], paper_run["cable[4].tension"][late]
    for what, got, want in (("least", coarse.min(), exact.min()), ("greatest", coarse.max(), exact.max())):
        assert abs(got - want) <= 0.02 * want, (
            f"cable 4's {what} tension {got:.1f} N, exact rates {want:.1f} N ({100 * (got / want - 1):+.2f} %)"
        )


SLAVE_THEN_DEFAULT = """
import gc, sys
from cablerobot_host.slave import Slave
from fmpy import simulate_fmu
fmu = sys.argv[1]
for k in range(5):
    s = Slave(fmu, f"slave{k}")
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.fmu.doStep(0.0, 0.01)
    s.close()
    assert any("initialized" in m for m in s.messages), s.messages
    del s
    gc.collect()
    junk = [bytes(64) for _ in range(10000)]  # reuse what was freed
simulate_fmu(fmu, stop_time=0.05, step_size=0.01, start_values={"log.enabled": False},
             debug_logging=True, validate=False)
"""


def test_fmpy_logging_outlives_a_closed_slave(robot_fmu, tmp_path):
    """fmpy's native logger proxy keeps one Python logger per process: a Slave's messages are
    routed to it while open, and an FMU run later with fmpy's default callbacks still logs
    (through fmpy's printer) instead of calling a freed logger."""
    # the slaves log to <instance>.mcap in the working directory: a temporary one
    r = subprocess.run([sys.executable, "-c", SLAVE_THEN_DEFAULT, str(robot_fmu)],
                       capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "initialized at t = 0 s" in r.stdout, r.stdout[-2000:]
    assert "slave" not in r.stdout, "a closed Slave's name still routed to fmpy's printer"
