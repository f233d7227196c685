#!/usr/bin/env python3
"""OspSystemStructure.xml in libcosim (libcosimpy): ShipMotion (sea state 4) drives the robot.

    python run_osp.py --stop 60 --out out/osp [--robot TwoStageCableRobot.fmu] [--ship ShipMotion.fmu]

The FMUs: --robot / --ship, else $ROBOT_FMU / $SHIP_FMU, else the .fmu files next to this
script, else the sources the system structure names (the repository's target/fmu/). The system
structure and the *_OspModelDescription.xml files are taken from this script's folder and
copied with the FMU paths filled in. Writes osp.csv (time and the robot's cable tensions, load
on the ship and rotator heave, one row per 10 ms step) and prints a summary. Needs libcosimpy
and numpy.
"""

import argparse
import os
import shutil
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

HERE = Path(__file__).resolve().parent
NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"


def fmu(arg, env, name, fallback):
    """The FMU path: the argument, the environment variable, next to this script, the fallback."""
    if arg is not None:
        return Path(arg).resolve()
    if env in os.environ:
        return Path(os.environ[env]).resolve()
    here = HERE / name
    return here if here.is_file() else (HERE / fallback).resolve()


def config(folder: Path, robot: Path, ship: Path) -> Path:
    """OspSystemStructure.xml and the OSP model descriptions copied into `folder`, the
    Simulators' sources pointing at `robot` and `ship`."""
    tree = ET.parse(HERE / "OspSystemStructure.xml")
    ET.register_namespace("", NS)
    for sim in tree.getroot().iter(f"{{{NS}}}Simulator"):
        source = sim.get("source")
        given = {"TwoStageCableRobot.fmu": robot, "ShipMotion.fmu": ship}.get(Path(source).name)
        sim.set("source", str(given if given is not None else fmu(None, "-", Path(source).name, source)))
    for md in HERE.glob("*_OspModelDescription.xml"):
        shutil.copy(md, folder / md.name)
    out = folder / "OspSystemStructure.xml"
    tree.write(out, xml_declaration=True, encoding="utf-8")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=60.0, help="stop time (s), default 60")
    ap.add_argument("--out", type=Path, default=Path("out/osp"), help="output folder")
    ap.add_argument("--robot", help="the robot FMU")
    ap.add_argument("--ship", help="the ShipMotion FMU")
    a = ap.parse_args(argv)
    robot = fmu(a.robot, "ROBOT_FMU", "TwoStageCableRobot.fmu", "../../target/fmu/TwoStageCableRobot.fmu")
    ship = fmu(a.ship, "SHIP_FMU", "ShipMotion.fmu", "../../target/fmu/ShipMotion.fmu")
    a.out.mkdir(parents=True, exist_ok=True)
    log_output_level(CosimLogLevel.WARNING)
    with tempfile.TemporaryDirectory() as tmp:
        execution = CosimExecution.from_osp_config_file(str(config(Path(tmp), robot, ship)))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = execution.slave_index_from_instance_name("robot")
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    tensions = sorted((n for n in refs if n.startswith("cable[") and n.endswith("].tension")),
                      key=lambda n: int(n[6:n.index("]")]))
    names = tensions + ["rotator.force.north", "rotator.force.east", "rotator.force.down", "rotator.down"]
    step = 0.01  # the system's BaseStepSize
    rows = []
    for _ in range(int(round(a.stop / step))):
        if not execution.step(1):
            raise SystemExit("run_osp.py: libcosim step failed")
        rows.append([execution.status().current_time * 1e-9, *observer.last_real_values(index, [refs[n] for n in names])])
    data = np.array(rows)
    np.savetxt(a.out / "osp.csv", data, delimiter=",", header=",".join(["time", *names]), comments="", fmt="%.17g")
    late = data[:, 0] >= min(5.0, a.stop / 2)
    col = {n: data[:, i + 1] for i, n in enumerate(names)}
    t = data[:, 1:1 + len(tensions)]
    print(f"osp: {data[-1, 0]:.1f} s simulated in libcosim")
    print(f"  tensions: {t.min():.1f} .. {t.max():.1f} N")
    print(f"  rotator heave (peak to peak after {late.argmax() * step:.0f} s): {np.ptp(col['rotator.down'][late]):.3f} m")
    print(f"  load on the ship, down: mean {col['rotator.force.down'][late].mean():.1f} N")
    print(f"  file: {a.out / 'osp.csv'}")


if __name__ == "__main__":
    main()
