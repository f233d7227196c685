#!/usr/bin/env python3
"""Drive the robot with your own ship-motion time series from a CSV file (fmpy).

CSV format (documented in examples/fmpy/README.md):
  * first column `time` in s, strictly increasing, starting at or before 0;
  * further columns named like the robot's inputs, any subset of
    rotator.north|east|down (m), rotator.roll|pitch|yaw (rad, zyx Euler angles),
    rotator.v_north|v_east|v_down (m/s), rotator.roll_rate|pitch_rate|yaw_rate (rad/s),
    rotator.a_north|a_east|a_down (m/s2), rotator.roll_acc|pitch_acc|yaw_acc (rad/s2),
    and target.spreader.* / target.effector.* set points in A;
  * lines starting with `#` are comments; missing columns keep their start values (0).
fmpy interpolates linearly between rows. If the file has poses but no rates, the script sets
rotator.derivatives to the pose-history mode, so the FMU derives rates and accelerations.

    python csv_motion.py --csv ship_motion.csv --stop 30 [--fmu TwoStageCableRobot.fmu]

The FMU: --fmu, else $ROBOT_FMU, else TwoStageCableRobot.fmu next to this script, else
target/fmu/TwoStageCableRobot.fmu. Writes csv-motion.csv (time, the FMU's outputs and the
inputs given), csv-motion.mcap and csv-motion.png, and prints a summary. Needs fmpy, numpy and
matplotlib.
"""

import argparse
import csv
import math
import os
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

HERE = Path(__file__).resolve().parent
DT = 1e-3
#: rotator.derivatives = 2: finite differences of the pose history (the parameter's documented values)
POSE_HISTORY = 2


def default_fmu() -> Path:
    here = HERE / "TwoStageCableRobot.fmu"
    return Path(os.environ.get("ROBOT_FMU", here if here.is_file() else "target/fmu/TwoStageCableRobot.fmu"))


def read_motion(path: Path, inputs: set[str]) -> np.ndarray:
    """The CSV as an fmpy input table; ValueError with the line and column of a bad cell, an
    unknown column name or a time that does not increase."""
    with open(path, newline="") as f:
        lines = [(i, line) for i, line in enumerate(f, start=1) if line.strip() and not line.lstrip().startswith("#")]
    rows = list(csv.reader(line for _, line in lines))
    if not rows:
        raise ValueError(f"{path}: empty")
    header = [h.strip() for h in rows[0]]
    if header[0] != "time":
        raise ValueError(f"{path}: the first column must be 'time', found {header[0]!r}")
    for h in header[1:]:
        if h not in inputs:
            raise ValueError(f"{path}: unknown column {h!r}; expected one of the FMU's inputs (rotator.*, target.*)")
    data = np.zeros(len(rows) - 1, dtype=[(h, float) for h in header])
    for k, ((line, _), row) in enumerate(zip(lines[1:], rows[1:], strict=True)):
        if len(row) != len(header):
            raise ValueError(f"{path}: line {line} has {len(row)} cells, the header has {len(header)}")
        for h, cell in zip(header, row, strict=True):
            try:
                x = float(cell)
            except ValueError:
                raise ValueError(f"{path}: line {line}, column {h!r}: {cell!r} is not a number") from None
            if not math.isfinite(x):
                raise ValueError(f"{path}: line {line}, column {h!r}: {cell!r} is not finite")
            data[k][h] = x
    bad = np.flatnonzero(np.diff(data["time"]) <= 0)
    if bad.size:
        raise ValueError(f"{path}: time must increase strictly (line {lines[bad[0] + 2][0]})")
    return data


def write_sample(path: Path, stop: float = 40.0, rate: float = 20.0) -> None:
    """The shipped sample: irregular heave (five wave components, 0.7 m significant height),
    2 deg roll and 1 deg pitch, with exact rates and accelerations, sampled at `rate` Hz."""
    t = np.arange(int(stop * rate) + 1) / rate
    rng = np.random.default_rng(4)
    cols = {"time": t}
    for name, amps, periods in (
        ("down", [0.22, 0.15, 0.12, 0.08, 0.05], [9.0, 7.5, 11.0, 6.2, 13.0]),
        ("roll", np.radians([1.5, 0.8, 0.4]), [10.0, 8.0, 12.5]),
        ("pitch", np.radians([0.7, 0.4]), [7.0, 9.5]),
    ):
        x = v = a = 0.0
        for amp, per in zip(amps, periods, strict=True):
            w, p = 2 * np.pi / per, rng.uniform(0, 2 * np.pi)
            x = x + amp * np.sin(w * t + p)
            v = v + amp * w * np.cos(w * t + p)
            a = a - amp * w * w * np.sin(w * t + p)
        if name == "down":
            cols.update({"rotator.down": x, "rotator.v_down": v, "rotator.a_down": a})
        else:
            cols.update({f"rotator.{name}": x, f"rotator.{name}_rate": v, f"rotator.{name}_acc": a})
    with open(path, "w") as f:
        f.write("# Sample ship motion for examples/fmpy/csv_motion.py: NED, SI units, zyx Euler angles.\n")
        f.write(",".join(cols) + "\n")
        for row in zip(*cols.values(), strict=True):
            f.write(",".join(f"{x:.9g}" for x in row) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", type=Path, default=HERE / "ship_motion.csv", help="ship-motion CSV")
    ap.add_argument("--stop", type=float, default=None, help="stop time (s); default: the CSV's last time")
    ap.add_argument("--out", type=Path, default=Path("out/examples"), help="output folder")
    ap.add_argument("--fmu", type=Path, default=default_fmu(), help="the robot FMU")
    ap.add_argument("--write-sample", action="store_true", help="(re)write the sample CSV at --csv and exit")
    a = ap.parse_args(argv)
    if a.write_sample:
        write_sample(a.csv)
        return None
    md = read_model_description(str(a.fmu))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    try:
        motion = read_motion(a.csv, {v.name for v in md.modelVariables if v.causality == "input"})
    except ValueError as e:
        sys.exit(f"csv_motion.py: {e}")
    stop = a.stop if a.stop is not None else float(motion["time"][-1])
    a.out.mkdir(parents=True, exist_ok=True)
    start = {"log.enabled": True, "log.path": str((a.out / "csv-motion.mcap").resolve())}
    given = set(motion.dtype.names[1:])
    # a rate or acceleration input has a unit with "/s" (m/s, rad/s2, ...)
    units = {v.name: v.unit or "" for v in md.modelVariables}
    if not any("/s" in units[n] for n in given if n.startswith("rotator.")):
        start["rotator.derivatives"] = POSE_HISTORY
    data = simulate_fmu(str(a.fmu), stop_time=stop, step_size=DT, output_interval=DT, input=motion,
                        output=outputs + sorted(given), start_values=start)
    np.savetxt(a.out / "csv-motion.csv", np.column_stack([data[n].astype(float) for n in data.dtype.names]),
               delimiter=",", header=",".join(data.dtype.names), comments="", fmt="%.17g")
    tensions = np.column_stack([data[n] for n in outputs if n.endswith(".tension")])
    late = data["time"] >= min(5.0, stop / 2)
    print(f"csv-motion: {data['time'][-1]:.1f} s simulated from {a.csv.name}")
    print(f"  tensions: {tensions.min():.1f} .. {tensions.max():.1f} N "
          f"({tensions[late].min():.1f} .. {tensions[late].max():.1f} N after settling)")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 8), sharex=True, constrained_layout=True)
    for n in [m for m in ("effector.north", "effector.east", "effector.down", "rotator.down") if m in data.dtype.names]:
        top.plot(data["time"], data[n] - data[n][late].mean(), lw=1, label=f"{n} (about its settled mean)")
    top.set(title=f"Ship motion from {a.csv.name} (fmpy)", ylabel="m")
    top.legend()
    bottom.plot(data["time"], tensions, lw=0.8)
    bottom.set(xlabel="time (s)", ylabel="cable tensions (N)", ylim=(0, None))
    fig.savefig(a.out / "csv-motion.png", dpi=100)
    print(f"  files: {a.out / 'csv-motion.csv'}, {a.out / 'csv-motion.mcap'}, {a.out / 'csv-motion.png'}")


if __name__ == "__main__":
    main()
