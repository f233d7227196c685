#!/usr/bin/env python3
"""Stability of the two-way co-simulation loop (Vessel <-> robot, examples/fmpy/vessel_coupling.py)
against the communication step: the load reaches the vessel one step late.

    .venv/bin/python scripts/coupling_steps.py [--stop 60] [--steps 0.01,0.02,...]

For the paper's 500 kg end-effector and a 24 t container (inertias and cable.tension_max scaled),
in sea state 4 and in calm water with the crane 8 m to starboard and 12 m up, each step size:
whether the run ends (a discard is the robot losing its geometry), the tension range, and the
vessel's mean heel and heave std against the 10 ms run. docs/coupling.md quotes the table.
"""

import argparse
import importlib.util
from pathlib import Path


ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("vc", ROOT / "examples/fmpy/vessel_coupling.py")
vc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(vc)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=60.0)
    ap.add_argument("--steps", default="0.01,0.1,0.5,1.0,1.5")
    ap.add_argument("--robot", default=ROOT / "target/fmu/TwoStageCableRobot.fmu")
    ap.add_argument("--vessel", default=ROOT / "target/fmu/Vessel.fmu")
    a = ap.parse_args(argv)
    k = 24000.0 / 500.0
    heavy = {"effector.mass": 24000.0, "cable.tension_max": 10000.0 * k, "effector.inertia[1]": 1550 * k,
             "effector.inertia[2]": 180 * k, "effector.inertia[3]": 1727 * k}
    print("| payload | sea | step (ms) | result | tensions (kN) | mean heel (mrad) | heave std (m) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for payload, rs in (("500 kg", {}), ("24 t", heavy)):
        for sea, hs in (("calm", 0.0), ("SS4", 1.9)):
            vs = {"sea.hs": hs, "vessel.crane_point.y": 8.0, "vessel.crane_point.z": -12.0}
            for h in [float(x) for x in a.steps.split(",")]:
                try:
                    d = vc.couple(a.robot, a.vessel, a.stop, h, robot_start=rs, vessel_start=vs)
                    late = d["time"] >= 0.1
                    t = d["tensions"][late]
                    res = "holds" if t.min() > 0 else f"slack ({(t.min(axis=1) <= 0).mean() * 100:.1f} % of steps)"
                    row = (f"{res} | {t.min() / 1e3:.2f}..{t.max() / 1e3:.2f} | {d['vessel.roll'].mean() * 1e3:.3f} | "
                           f"{d['vessel.down'].std():.4f}")
                except Exception as e:  # a discard or an error ends the run
                    row = f"fails ({e}) | | |"
                print(f"| {payload} | {sea} | {h * 1e3:.0f} | {row} |", flush=True)


if __name__ == "__main__":
    main()
