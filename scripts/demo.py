#!/usr/bin/env python3
"""`make demo`: the paper's scenario in fmpy and a sea-state-4 run in libcosim with ShipMotion.

Writes under out/ (or --out):
  paper.csv, paper.mcap, paper.png                 the paper's Sec. 4 scenario, fmpy, 20 s
  sea-state-4.csv, sea-state-4.mcap, sea-state-4.png
                                                   examples/osp/OspSystemStructure.xml in
                                                   libcosim: ShipMotion (sea state 4) drives
                                                   the robot, 300 s
and prints where they are and a summary of each run.
"""

import argparse
import os
import sys
import time
from pathlib import Path

import cablerobot_host as host

ROOT = Path(__file__).resolve().parent.parent
OSP = ROOT / "examples/osp/OspSystemStructure.xml"
ROBOT_FMU = Path(os.environ.get("ROBOT_FMU", ROOT / "target/fmu/TwoStageCableRobot.fmu"))
SHIP_FMU = Path(os.environ.get("SHIP_FMU", ROOT / "target/fmu/ShipMotion.fmu"))


def paper(out: Path, stop: float, names: host.RobotNames) -> dict:
    (out / "paper.mcap").unlink(missing_ok=True)  # the FMU never writes over a file
    t0 = time.perf_counter()
    data = host.simulate(ROBOT_FMU, stop, host.heave_input(names, stop), log_path=out / "paper.mcap")
    wall = time.perf_counter() - t0
    host.write_csv(data, out / "paper.csv")
    host.plot(data, names, out / "paper.png", "Paper scenario (Sec. 4): 1 m rotator heave at 0.25 Hz, in fmpy")
    return {"name": "paper (fmpy)", "data": data, "wall": wall,
            "files": [out / "paper.csv", out / "paper.mcap", out / "paper.png"]}


def sea_state_4(out: Path, stop: float, names: host.RobotNames) -> dict:
    t0 = time.perf_counter()
    config = host.osp_config(OSP, out / "osp", {"TwoStageCableRobot.fmu": ROBOT_FMU, "ShipMotion.fmu": SHIP_FMU})
    run = host.OspRun(config)
    run.set_initial("robot", "log.enabled", True)
    (out / "sea-state-4.mcap").unlink(missing_ok=True)  # the FMU never writes over a file
    run.set_initial("robot", "log.path", str((out / "sea-state-4.mcap").resolve()))
    data = run.run(stop, 0.01, names.recorded)
    del run  # frees the instances, which finishes the MCAP file
    wall = time.perf_counter() - t0
    host.write_csv(data, out / "sea-state-4.csv")
    host.plot(data, names, out / "sea-state-4.png", "Sea state 4 from the ShipMotion FMU, in libcosim (OSP)")
    return {"name": "sea state 4 (libcosim)", "data": data, "wall": wall,
            "files": [out / "sea-state-4.csv", out / "sea-state-4.mcap", out / "sea-state-4.png"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "out", help="output folder (default out/)")
    ap.add_argument("--paper-stop", type=float, default=20.0, help="paper scenario length (s)")
    ap.add_argument("--sea-stop", type=float, default=300.0, help="sea-state-4 run length (s)")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    names = host.RobotNames.of(host.Model(host.require(ROBOT_FMU)))
    runs = [paper(a.out, a.paper_stop, names), sea_state_4(a.out, a.sea_stop, names)]
    print()
    for r in runs:
        print(host.format_summary(r["name"], host.summary(r["data"], names)))
        print(f"  wall time: {r['wall']:.1f} s")
        for f in r["files"]:
            if not f.is_file():
                print(f"  MISSING: {f}")
                return 1
            print(f"  {f}  ({f.stat().st_size / 1e6:.2f} MB)")
        print()
    layouts = sorted((ROOT / "examples/foxglove").glob("*.json"))
    print("Open the .mcap files in Foxglove (drag and drop)"
          + (f" with the layout {layouts[0].relative_to(ROOT)}" if layouts else "") + ";")
    print("the .png files are the figures, the .csv files the data (a time column, FMU variable names).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
