#!/usr/bin/env python3
"""Two-way coupling in a plain fmpy loop: the Vessel FMU (a supply vessel that feels the load)
moves the robot's rotator, the robot's load on the crane point goes back to the vessel.

    python vessel_coupling.py --stop 30 [--step 0.01] [--hs 1.9] [--one-way] [--out vessel.csv]

Each communication step: the vessel's crane-point motion (rotator.*) is set on the robot, the
robot's load (rotator.force.*, rotator.moment.*) on the vessel, then both step from t to t + h
(a Jacobi scheme: each model sees the other's outputs of time t, so the load reaches the vessel
one step late). In initialization mode the same values are exchanged (three passes, to a fixed point), and the
vessel starts settled under the robot's initial load (vessel.settle). --one-way leaves the load unconnected:
the vessel moves as ShipMotion would. The FMUs: --robot / --vessel, else $ROBOT_FMU /
$VESSEL_FMU, else the repository's target/fmu/. Needs fmpy and numpy.
"""

import argparse
import os
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

HERE = Path(__file__).resolve().parent
LOAD = [f"rotator.{k}.{a}" for k in ("force", "moment") for a in ("north", "east", "down")]


class Slave:
    """An FMU in fmpy's FMU2Slave, variables by name."""

    def __init__(self, path, name):
        self.md = read_model_description(str(path))
        self.var = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)

    def names(self, causality):
        return [v.name for v in self.md.modelVariables if v.causality == causality]

    def get(self, names):
        return self.fmu.getReal([self.var[n].valueReference for n in names])

    def set(self, names, values):
        self.fmu.setReal([self.var[n].valueReference for n in names], list(values))

    def set_start(self, values):
        """Parameters by name, of their FMI types."""
        for name, value in values.items():
            v = self.var[name]
            if v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            else:
                self.fmu.setReal([v.valueReference], [float(value)])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def couple(robot_fmu, vessel_fmu, stop, step=0.01, robot_start=None, vessel_start=None, one_way=False,
           record=("vessel.down", "vessel.roll", "vessel.pitch")):
    """Run the loop; returns a dict of arrays: time, the vessel's `record`, the robot's
    tensions and load, one row per step (values at the step's end)."""
    robot, vessel = Slave(robot_fmu, "robot"), Slave(vessel_fmu, "vessel")
    try:
        robot.set_start({"log.enabled": False, **(robot_start or {})})
        vessel.set_start(vessel_start or {})
        rot = [n for n in vessel.names("output") if n in robot.var and robot.var[n].causality == "input"]
        tensions = sorted((n for n in robot.names("output") if n.startswith("cable[") and n.endswith("].tension")),
                          key=lambda n: int(n[6:n.index("]")]))
        for s in (vessel, robot):
            s.fmu.enterInitializationMode()
        # a few fixed-point passes: the settled vessel's pose changes the robot's load a little
        for _ in range(1 if one_way else 3):
            robot.set(rot, vessel.get(rot))
            if not one_way:
                vessel.set(LOAD, robot.get(LOAD))
        robot.set(rot, vessel.get(rot))
        for s in (vessel, robot):
            s.fmu.exitInitializationMode()
        cols = {n: [] for n in ("time", *record, *tensions, *LOAD)}
        for k in range(int(round(stop / step))):
            t = k * step
            robot.set(rot, vessel.get(rot))
            if not one_way:
                vessel.set(LOAD, robot.get(LOAD))
            vessel.fmu.doStep(t, step)
            robot.fmu.doStep(t, step)
            cols["time"].append(t + step)
            for n, x in zip(record, vessel.get(list(record))):
                cols[n].append(x)
            for n, x in zip(tensions + LOAD, robot.get(tensions + LOAD)):
                cols[n].append(x)
        out = {n: np.array(v) for n, v in cols.items()}
        out["tensions"] = np.stack([out[n] for n in tensions], axis=-1)
        return out
    finally:
        robot.close()
        vessel.close()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--hs", type=float, default=1.9, help="significant wave height (m), 0 = calm")
    ap.add_argument("--one-way", action="store_true", help="do not feed the load back")
    ap.add_argument("--robot", default=os.environ.get("ROBOT_FMU", HERE / "../../target/fmu/TwoStageCableRobot.fmu"))
    ap.add_argument("--vessel", default=os.environ.get("VESSEL_FMU", HERE / "../../target/fmu/Vessel.fmu"))
    ap.add_argument("--out", type=Path, help="CSV of the run")
    a = ap.parse_args(argv)
    d = couple(a.robot, a.vessel, a.stop, a.step, vessel_start={"sea.hs": a.hs}, one_way=a.one_way)
    print(f"{a.stop:.1f} s at {a.step * 1e3:.0f} ms steps, {'one' if a.one_way else 'two'}-way")
    print(f"  tensions: {d['tensions'].min():.1f} .. {d['tensions'].max():.1f} N")
    print(f"  vessel heave: mean {d['vessel.down'].mean():.5f} m, std {d['vessel.down'].std():.4f} m")
    print(f"  vessel roll: mean {d['vessel.roll'].mean():.6f} rad, std {d['vessel.roll'].std():.5f} rad")
    if a.out:
        names = [n for n in d if n != "tensions"]
        np.savetxt(a.out, np.column_stack([d[n] for n in names]), delimiter=",", header=",".join(names),
                   comments="", fmt="%.17g")


if __name__ == "__main__":
    main()
