"""Real-time factor of the robot FMU in fmpy with 10 ms communication steps (`make bench-fmpy`).

The paper's 20 s scenario, the heave set as inputs (position, rate, acceleration) at every
communication point, the log off, median of 5 runs, for the error-controlled BS 3(2) and the
fixed 1 ms RK4:

- an FMU2Slave loop: set 3 inputs, fmi2DoStep, read 30 outputs per step, through fmpy's
  setReal/getReal (new ctypes arrays from lists at every call);
- the same loop through `cablerobot_host.slave.RealIO` (the same FMI calls, arrays made once);
- fmpy's simulate_fmu with the heave as an input table and every output recorded.

Usage: python scripts/bench_fmpy.py [path/to/TwoStageCableRobot.fmu]
"""

from __future__ import annotations

import contextlib
import io
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

from cablerobot_host.slave import Slave

FMU = Path(sys.argv[1] if len(sys.argv) > 1 else "target/fmu/TwoStageCableRobot.fmu")
STOP = 20.0
H = 0.01
RUNS = 5
W = 0.5 * math.pi
INPUTS = ["rotator.down", "rotator.v_down", "rotator.a_down"]
OUTPUTS = [f"cable[{i}].{q}" for i in range(1, 13) for q in ("tension", "length")] + [
    "spreader.z", "effector.z", "effector.north", "effector.east", "effector.down",
    "control.error_norm",
]


def heave(t: float) -> list[float]:
    # the paper's heave, z up = 1 m sin(0.5 pi t), as the rotator's down coordinate
    return [-math.sin(W * t), -W * math.cos(W * t), W * W * math.sin(W * t)]


@contextlib.contextmanager
def started(method: int, name: str):
    """The robot FMU in a Slave with `method`, the log off, initialized at t = 0."""
    s = Slave(FMU, name)
    try:
        fmu = s.fmu
        fmu.setInteger([s.vr["solver.method"]], [method])
        fmu.setBoolean([s.vr["log.enabled"]], [False])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        yield s
    finally:
        s.close()


def slave_loop(method: int) -> float:
    with started(method, f"bench{method}") as s:
        fmu = s.fmu
        vin = [s.vr[n] for n in INPUTS]
        vout = [s.vr[n] for n in OUTPUTS]
        t0 = time.perf_counter()
        for k in range(round(STOP / H)):
            t = k * H
            fmu.setReal(vin, heave(t))
            fmu.doStep(t, H)
            fmu.getReal(vout)
        return time.perf_counter() - t0


def real_io_loop(method: int) -> float:
    with started(method, f"benchio{method}") as s:
        io = s.real_io(INPUTS, OUTPUTS)
        t0 = time.perf_counter()
        for k in range(round(STOP / H)):
            t = k * H
            io.step(t, H, heave(t))
        return time.perf_counter() - t0


def simulate(method: int) -> float:
    t = np.arange(0.0, STOP + H / 2, H)
    rows = [(ti, *heave(ti)) for ti in t]
    table = np.array(rows, dtype=[("time", np.float64)] + [(n, np.float64) for n in INPUTS])
    # fmpy prints a warning for every input the table leaves out (they keep their start values)
    with contextlib.redirect_stdout(io.StringIO()):
        t0 = time.perf_counter()
        simulate_fmu(
            str(FMU), stop_time=STOP, step_size=H, output_interval=H, input=table,
            start_values={"solver.method": method, "log.enabled": False},
        )
        return time.perf_counter() - t0


def main() -> None:
    if not FMU.exists():
        sys.exit(f"{FMU} not found: run `make fmu` first")
    print(f"fmpy: paper scenario, {STOP} s, communication steps of {H * 1e3:.0f} ms, "
          f"median of {RUNS} runs")
    for label, method in (("BS 3(2)", 1), ("fixed RK4 1 ms", 0)):
        for what, run in (("FMU2Slave loop, 3 in / 30 out", slave_loop),
                          ("RealIO loop, 3 in / 30 out", real_io_loop),
                          ("simulate_fmu, all outputs", simulate)):
            wall = statistics.median(run(method) for _ in range(RUNS))
            print(f"  {label:15} {what:32}: {wall * 1e3:7.1f} ms, {STOP / wall:5.0f}x real time")


if __name__ == "__main__":
    main()
