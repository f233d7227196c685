#!/usr/bin/env python3
"""The paper's Sec. 4 scenario in fmpy.

The rotator heaves z_A = 1 m * sin(0.5 pi t); the robot starts at z_b = 5 m, z_c = 8 m at rest
and regulates to its set point z_b = 6 m, z_c = 10 m (the FMU's target start values). The heave
and its exact derivatives are given as the inputs rotator.down, rotator.v_down and
rotator.a_down, sampled every 1 ms, the communication step.

    python paper.py --stop 20 --out out/examples [--fmu TwoStageCableRobot.fmu]

The FMU: --fmu, else $ROBOT_FMU, else TwoStageCableRobot.fmu next to this script, else
target/fmu/TwoStageCableRobot.fmu (the repository's build). Writes paper.csv (time plus the
FMU's outputs and the inputs given), paper.mcap (the FMU's own log; open it in Foxglove) and
paper.png, and prints a summary. Needs fmpy, numpy and matplotlib.
"""

import argparse
import os
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

HERE = Path(__file__).resolve().parent
DT = 1e-3


def default_fmu() -> Path:
    here = HERE / "TwoStageCableRobot.fmu"
    return Path(os.environ.get("ROBOT_FMU", here if here.is_file() else "target/fmu/TwoStageCableRobot.fmu"))


def heave(stop):
    t = np.arange(int(round(stop / DT)) + 1) * DT
    w = 0.5 * np.pi
    table = np.zeros(len(t), dtype=[(n, float) for n in ("time", "rotator.down", "rotator.v_down", "rotator.a_down")])
    table["time"], table["rotator.down"] = t, np.sin(w * t)
    table["rotator.v_down"], table["rotator.a_down"] = w * np.cos(w * t), -w * w * np.sin(w * t)
    return table


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=20.0, help="stop time (s), default 20")
    ap.add_argument("--out", type=Path, default=Path("out/examples"), help="output folder")
    ap.add_argument("--fmu", type=Path, default=default_fmu(), help="the robot FMU")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    md = read_model_description(str(a.fmu))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    inputs = heave(a.stop)
    data = simulate_fmu(str(a.fmu), stop_time=a.stop, step_size=DT, output_interval=DT, input=inputs,
                        output=outputs + list(inputs.dtype.names[1:]),
                        start_values={"log.enabled": True, "log.path": str((a.out / "paper.mcap").resolve())})
    np.savetxt(a.out / "paper.csv", np.column_stack([data[n].astype(float) for n in data.dtype.names]),
               delimiter=",", header=",".join(data.dtype.names), comments="", fmt="%.17g")

    tensions = np.column_stack([data[n] for n in outputs if n.endswith(".tension")])
    slack = np.column_stack([data[n] for n in outputs if n.endswith(".slack")])
    late = data["time"] >= min(5.0, a.stop / 2)
    target = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("target.effector.")}
    err = np.linalg.norm([data[f"effector.{c}"] - target[f"target.effector.{c}"] for c in "xyz"], axis=0)[late]
    print(f"paper: {data['time'][-1]:.1f} s simulated")
    print(f"  tensions: {tensions.min():.1f} .. {tensions.max():.1f} N")
    print(f"  slack events: {int(np.count_nonzero(slack[1:] & ~slack[:-1]) + np.count_nonzero(slack[0]))}")
    print(f"  load tracking error after settling: max {1e3 * np.abs(err).max():.2f} mm")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 8), sharex=True, constrained_layout=True)
    for n in ("spreader.z", "effector.z"):
        top.plot(data["time"], data[n], label=n)
    top.plot(data["time"], data["rotator.down"], "k", lw=1, label="rotator.down")
    top.set(title="Paper scenario (Sec. 4) in fmpy", ylabel="m (down)")
    top.legend()
    bottom.plot(data["time"], tensions, lw=0.8)
    bottom.set(xlabel="time (s)", ylabel="cable tensions (N)", ylim=(0, None))
    fig.savefig(a.out / "paper.png", dpi=100)
    print(f"  files: {a.out / 'paper.csv'}, {a.out / 'paper.mcap'}, {a.out / 'paper.png'}")


if __name__ == "__main__":
    main()
