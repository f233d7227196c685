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

    .venv/bin/python examples/fmpy/csv_motion.py --csv examples/fmpy/ship_motion.csv --stop 30
"""

import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "scripts"))
import cablehost  # noqa: E402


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
    ap.add_argument("--fmu", type=Path, default=cablehost.robot_fmu(), help="the robot FMU")
    ap.add_argument("--write-sample", action="store_true", help="(re)write the sample CSV at --csv and exit")
    a = ap.parse_args(argv)
    if a.write_sample:
        write_sample(a.csv)
        return None
    motion = cablehost.read_motion_csv(a.csv)
    stop = a.stop if a.stop is not None else float(motion["time"][-1])
    start = {}
    names = set(motion.dtype.names)
    if names & set(cablehost.ROTATOR_POSE) and not names & set(cablehost.ROTATOR_RATES):
        start["rotator.derivatives"] = cablehost.derivatives_mode(a.fmu, "history")
    a.out.mkdir(parents=True, exist_ok=True)
    data = cablehost.simulate(a.fmu, stop, motion, start_values=start, log_path=a.out / "csv-motion.mcap")
    cablehost.write_csv(data, a.out / "csv-motion.csv")
    cablehost.plot(data, a.out / "csv-motion.png", f"Ship motion from {a.csv.name} (fmpy)")
    print(cablehost.format_summary("csv-motion", cablehost.summary(data)))
    print(f"  files: {a.out / 'csv-motion.csv'}, {a.out / 'csv-motion.mcap'}, {a.out / 'csv-motion.png'}")
    return data


if __name__ == "__main__":
    main()
