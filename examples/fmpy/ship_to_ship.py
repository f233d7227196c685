#!/usr/bin/env python3
"""Ship to ship: the load follows a deck point on a second ship (a moving target).

The robot's ship (the rotator) heaves h1(t) = 0.5 m sin(2 pi t / 8 s). The second ship's deck
point, 10 m below the rotator on average, heaves h2(t) = 0.8 m sin(2 pi t / 9 s + 0.7) and
sways (east) s2(t) = 0.3 m sin(2 pi t / 11 s). The robot regulates in the rotator frame A, so
the target in A is the second ship's motion relative to the first (erratum 11):

    target.effector.z = 10 m + h2 - h1,    target.effector.y = s2,

with the feed-forward rates target.effector.v_z, v_y and accelerations a_z, a_y, as a relative
motion sensor would give them. The spreader keeps its set point (z_b = 6 m). The run starts
from the paper's initial state (z_b = 5 m, z_c = 8 m at rest); the relative motion is faded in
over the first RAMP = 6 s (a smooth cosine window w(t), its rates and accelerations included)
so that the reaching phase and the moving target do not add up to slack cables.

    python ship_to_ship.py --stop 30 --out out/examples [--fmu TwoStageCableRobot.fmu]

The FMU: --fmu, else $ROBOT_FMU, else TwoStageCableRobot.fmu next to this script, else
target/fmu/TwoStageCableRobot.fmu. Writes ship-to-ship.csv (time, the FMU's outputs and the
inputs given), ship-to-ship.mcap and ship-to-ship.png, and prints how closely the load follows
the second ship's deck in the inertial frame N. Needs fmpy, numpy and matplotlib.
"""

import argparse
import os
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

HERE = Path(__file__).resolve().parent
DT = 1e-3

W1, A1 = 2 * np.pi / 8.0, 0.5
W2, A2, P2 = 2 * np.pi / 9.0, 0.8, 0.7
WS, AS = 2 * np.pi / 11.0, 0.3
RAMP = 6.0


def sine(a, w, p, t):
    """a sin(w t + p) and its first two derivatives."""
    return a * np.sin(w * t + p), a * w * np.cos(w * t + p), -a * w * w * np.sin(w * t + p)


def window(t):
    """w(t) = (1 - cos(pi t / RAMP)) / 2 up to RAMP, then 1; and its two derivatives."""
    on = t < RAMP
    k = np.pi / RAMP
    w = np.where(on, 0.5 * (1 - np.cos(k * t)), 1.0)
    dw = np.where(on, 0.5 * k * np.sin(k * t), 0.0)
    ddw = np.where(on, 0.5 * k * k * np.cos(k * t), 0.0)
    return w, dw, ddw


def faded(w, r):
    """w r with its first two derivatives (product rule)."""
    return w[0] * r[0], w[1] * r[0] + w[0] * r[1], w[2] * r[0] + 2 * w[1] * r[1] + w[0] * r[2]


def default_fmu() -> Path:
    here = HERE / "TwoStageCableRobot.fmu"
    return Path(os.environ.get("ROBOT_FMU", here if here.is_file() else "target/fmu/TwoStageCableRobot.fmu"))


def inputs(stop, dt=DT):
    t = np.arange(int(round(stop / dt)) + 1) * dt
    h1, h2, s2 = sine(A1, W1, 0, t), sine(A2, W2, P2, t), sine(AS, WS, 0, t)
    w = window(t)
    z = faded(w, [a - b for a, b in zip(h2, h1, strict=True)])
    y = faded(w, s2)
    cols = {
        "time": t,
        "rotator.down": h1[0], "rotator.v_down": h1[1], "rotator.a_down": h1[2],
        "target.effector.z": 10.0 + z[0], "target.effector.v_z": z[1], "target.effector.a_z": z[2],
        "target.effector.y": y[0], "target.effector.v_y": y[1], "target.effector.a_y": y[2],
    }
    table = np.zeros(len(t), dtype=[(n, float) for n in cols])
    for n, v in cols.items():
        table[n] = v
    return table


def deck_error(data):
    """The load's position minus the second ship's deck point, in N (m), shape (n, 2): east, down."""
    t = data["time"]
    return np.stack([data["effector.east"] - sine(AS, WS, 0, t)[0],
                     data["effector.down"] - (10.0 + sine(A2, W2, P2, t)[0])], axis=-1)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=30.0, help="stop time (s), default 30")
    ap.add_argument("--out", type=Path, default=Path("out/examples"), help="output folder")
    ap.add_argument("--fmu", type=Path, default=default_fmu(), help="the robot FMU")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    md = read_model_description(str(a.fmu))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    given = inputs(a.stop)
    data = simulate_fmu(str(a.fmu), stop_time=a.stop, step_size=DT, output_interval=DT, input=given,
                        output=outputs + list(given.dtype.names[1:]),
                        start_values={"log.enabled": True, "log.path": str((a.out / "ship-to-ship.mcap").resolve())})
    np.savetxt(a.out / "ship-to-ship.csv", np.column_stack([data[n].astype(float) for n in data.dtype.names]),
               delimiter=",", header=",".join(data.dtype.names), comments="", fmt="%.17g")
    tensions = np.column_stack([data[n] for n in outputs if n.endswith(".tension")])
    late = data["time"] >= min(RAMP, a.stop / 2)
    e = np.abs(deck_error(data)[late])
    print(f"ship-to-ship: {data['time'][-1]:.1f} s simulated")
    print(f"  tensions: {tensions.min():.1f} .. {tensions.max():.1f} N")
    print(f"  load vs the second ship's deck in N after the fade-in: max |east| {1e3 * e[:, 0].max():.2f} mm, "
          f"max |down| {1e3 * e[:, 1].max():.2f} mm")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 8), sharex=True, constrained_layout=True)
    top.plot(data["time"], data["effector.down"], label="load (effector.down)")
    top.plot(data["time"], 10.0 + sine(A2, W2, P2, data["time"])[0], "--", label="second ship's deck")
    top.plot(data["time"], data["rotator.down"], "k", lw=1, label="rotator.down")
    top.set(title="Ship to ship: the load follows a second ship's deck (fmpy)", ylabel="m (down, in N)")
    top.legend()
    bottom.plot(data["time"], tensions, lw=0.8)
    bottom.set(xlabel="time (s)", ylabel="cable tensions (N)", ylim=(0, None))
    fig.savefig(a.out / "ship-to-ship.png", dpi=100)
    print(f"  files: {a.out / 'ship-to-ship.csv'}, {a.out / 'ship-to-ship.mcap'}, {a.out / 'ship-to-ship.png'}")


if __name__ == "__main__":
    main()
