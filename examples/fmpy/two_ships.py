#!/usr/bin/env python3
"""Ship to ship with two FMUs: ShipMotion gives the crane top's motion and the set point on a
second ship's deck, the robot holds the load over that deck and lands it on it.

    python two_ships.py --stop 120 [--hs 1.0] [--tp 7.5] [--heading 30] [--seed 4] [--out two-ships.csv]

The scenario of fixtures/ship-to-ship.toml (docs/control.md, "Ship to ship"): the rotator at a
crane top 25 m up and 22 m to starboard (ship.point), a second ship 30 m abeam in the same sea
(receiver.enabled, receiver.*), the load held 2 m above the landing point on its deck for 60 s
and lowered onto it over 20 s (landing.*), the robot in its crane-top configuration (spreader
300 kg, its anchors spread 1.5 times). Each communication step (10 ms) ShipMotion's rotator.*,
target.* and deck.* outputs (the receiving deck in A; the robot's deck.connected is true) are set
on the robot's inputs of the same names. The robot starts on the first set point (initial.*
from target.* in initialization mode), moving with it (the target.*.v_* given there), as
cablesim starts a task's case.

The FMUs: --robot / --ship, else $ROBOT_FMU / $SHIP_FMU, else the FMU next to this script, else
the repository's target/fmu/. Writes a CSV (time, the end-effector and its set point in A, the
tensions, its attitude) and prints how closely the load follows the deck: the box's bottom, which
the set point aims with the contact on, against the set point. Needs fmpy and numpy.
"""

import argparse
import math
import os
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

HERE = Path(__file__).resolve().parent
STEP = 0.01
POSE = ["x", "y", "z", "roll", "pitch", "yaw"]
BODIES = ["spreader", "effector"]
# Table I's spreader anchors B_1..B_12 (x, y in m), spread 1.5 times for the crane top
ANCHORS = [(1, 2), (-1, 2), (-1, 2), (0, -2), (0, -2), (1, 2), (-1, 2), (1, 2), (-1, 2), (1, -2),
           (1, 2), (-1, -2)]


def robot_parameters():
    p = {"sea.amplitude.down": 1.0, "sea.frequency.down": 0.714, "sea.amplitude.roll": 0.05,
         "sea.frequency.roll": 0.571, "sea.amplitude.pitch": 0.03, "sea.frequency.pitch": 0.714,
         "spreader.mass": 300.0, "log.enabled": False, "deck.connected": True,
         # the reference governor, with the load held still in N over the deck (ShipMotion's
         # landing.hover = 1): fixtures/ship-to-ship.toml's choice (docs/control.md)
         "control.governor": 1,
         # contact with the receiving deck: a box that fits the end-effector's pulleys (2.06 x
         # 4.05 x 1 m, its bottom 1 m below C), which the set point aims at the deck point and
         # the set-down rests on it; the normal law's and friction's figures are assumptions
         # (fixtures/ship-to-ship.toml says why)
         "contact.model": 1, "contact.box.half_x": 1.03, "contact.box.half_y": 2.025,
         "contact.box.half_z": 0.5, "contact.box.offset_y": 1.015, "contact.box.offset_z": 0.5,
         "contact.stiffness": 3e6, "contact.exponent": 1.5, "contact.damping": 0.5,
         "contact.friction": 0.4}
    for i, (x, y) in enumerate(ANCHORS, start=1):
        p[f"anchor.spreader[{i}].x"], p[f"anchor.spreader[{i}].y"] = 1.5 * x, 1.5 * y
    return p


def box_bottom(rows, params=None):
    """The point the set point aims with the contact on: the box's bottom below C's origin,
    C + R(roll, pitch, yaw) (0, 0, offset_z + half_z) in A, from a run's rows (C's origin without
    the contact)."""
    p = robot_parameters() if params is None else params
    depth = p.get("contact.box.offset_z", 0.0) + p.get("contact.box.half_z", 0.0) if p.get("contact.model") else 0.0
    roll, pitch, yaw = rows[:, 19], rows[:, 20], rows[:, 21]
    # the third column of R_zyx: C's z axis in A
    z = np.stack([np.cos(yaw) * np.sin(pitch) * np.cos(roll) + np.sin(yaw) * np.sin(roll),
                  np.sin(yaw) * np.sin(pitch) * np.cos(roll) - np.cos(yaw) * np.sin(roll),
                  np.cos(pitch) * np.cos(roll)], axis=1)
    return rows[:, 1:4] + depth * z


def ship_parameters(hs, tp, heading, seed):
    return {"sea.hs": hs, "sea.tp": tp, "sea.heading": math.radians(heading), "sea.seed": seed,
            "ship.point.x": 0.0, "ship.point.y": 22.0, "ship.point.z": -25.0,
            "receiver.enabled": True, "receiver.north": 0.0, "receiver.east": 30.0,
            "receiver.heading": 0.0, "receiver.deck.x": 0.0, "receiver.deck.y": -8.0,
            "receiver.deck.z": -3.0, "landing.height": 2.0, "landing.hold": 60.0,
            "landing.lowering": 20.0, "landing.hover": 1}


class Slave:
    """An FMU in fmpy's FMU2Slave, variables by name."""

    def __init__(self, path, name):
        self.md = read_model_description(str(path))
        self.var = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)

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


def default_fmu(env, name):
    here = HERE / name
    if env in os.environ:
        return Path(os.environ[env])
    return here if here.is_file() else HERE.parents[1] / "target/fmu" / name


def run(robot_fmu, ship_fmu, stop, hs, tp, heading, seed):
    """The coupled run: rows of time, end-effector x, y, z and its set point x, y, z in A, the
    twelve tensions, then the end-effector's roll, pitch and yaw in A."""
    ship, robot = Slave(ship_fmu, "ship"), Slave(robot_fmu, "robot")
    try:
        ship.set_start(ship_parameters(hs, tp, heading, seed))
        robot.set_start(robot_parameters())
        links = [n for n, v in ship.var.items()
                 if v.causality == "output" and n.startswith(("rotator.", "target.", "deck."))]
        tensions = [f"cable[{i}].tension" for i in range(1, 13)]
        pose = [f"target.{b}.{a}" for b in BODIES for a in POSE]
        for s in (ship, robot):
            s.fmu.enterInitializationMode()
        robot.set(["initial." + n[len("target."):] for n in pose], ship.get(pose))
        robot.set(links, ship.get(links))
        for s in (ship, robot):
            s.fmu.exitInitializationMode()
        effector = ["effector.x", "effector.y", "effector.z"]
        attitude = ["effector.roll", "effector.pitch", "effector.yaw"]
        rows = []
        for k in range(int(round(stop / STEP))):
            t = k * STEP
            robot.set(links, ship.get(links))
            ship.fmu.doStep(t, STEP)
            robot.fmu.doStep(t, STEP)
            rows.append([t + STEP, *robot.get(effector), *ship.get(["target." + n for n in effector]),
                         *robot.get(tensions), *robot.get(attitude)])
        return np.array(rows)
    finally:
        ship.close()
        robot.close()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=120.0)
    ap.add_argument("--hs", type=float, default=1.0)
    ap.add_argument("--tp", type=float, default=7.5)
    ap.add_argument("--heading", type=float, default=30.0, help="waves from the bows (deg)")
    ap.add_argument("--seed", type=int, default=4)
    ap.add_argument("--robot", type=Path, default=default_fmu("ROBOT_FMU", "TwoStageCableRobot.fmu"))
    ap.add_argument("--ship", type=Path, default=default_fmu("SHIP_FMU", "ShipMotion.fmu"))
    ap.add_argument("--out", type=Path, default=Path("two-ships.csv"))
    a = ap.parse_args(argv)
    rows = run(a.robot, a.ship, a.stop, a.hs, a.tp, a.heading, a.seed)
    head = ["time", "effector.x", "effector.y", "effector.z", "target.effector.x", "target.effector.y",
            "target.effector.z"] + [f"cable[{i}].tension" for i in range(1, 13)] + [
                "effector.roll", "effector.pitch", "effector.yaw"]
    a.out.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(a.out, rows, delimiter=",", header=",".join(head), comments="", fmt="%.17g")
    late = rows[:, 0] >= min(10.0, a.stop / 2)
    error = np.linalg.norm(box_bottom(rows)[late] - rows[late, 4:7], axis=1)
    print(f"two ships: {rows[-1, 0]:.1f} s simulated, Hs {a.hs} m, Tp {a.tp} s, {a.heading} deg")
    print(f"  the deck's set point moved in A by {np.ptp(rows[:, 4:7], axis=0).round(3).tolist()} m (x, y, z)")
    print(f"  the box's bottom (the end-effector's aimed point) from its set point after 10 s: max "
          f"{1e3 * error.max():.2f} mm")
    print(f"  tensions: {rows[:, 7:19].min():.1f} .. {rows[:, 7:19].max():.1f} N")
    print(f"  wrote {a.out}")


if __name__ == "__main__":
    main()
