#!/usr/bin/env python3
"""Plots of a sea-state-5 wave group, exact against feasible allocation
(docs/studies/sea-state-5/).

    scripts/ss5_plots.py EXACT_DIR FEASIBLE_DIR [DEFAULT_WEIGHTS_DIR] --out DIR [--t0 30 --t1 45]

(the committed plots are docs/studies/sea-state-5/'s: `--out docs/studies/sea-state-5`).

Each DIR holds a `cablesim run` trajectory.csv of the same scenario. Writes
control-wave-group.png (tensions, margins, spreader attitude) and control-recovery.png
(the sliding surface and the spreader's position error: no wind-up while the bounds bind).
"""
import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(d):
    with open(pathlib.Path(d) / "trajectory.csv") as f:
        r = csv.reader(f)
        head = next(r)
        rows = np.array([[float(x) for x in row] for row in r])
    return {h: rows[:, i] for i, h in enumerate(head)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--out", default="docs")
    ap.add_argument("--t0", type=float, default=30.0)
    ap.add_argument("--t1", type=float, default=45.0)
    a = ap.parse_args()
    labels = ["exact", "feasible (attitude weight 1e4)", "feasible (first weights)"]
    runs = [(labels[i], load(d)) for i, d in enumerate(a.dirs)]
    out = pathlib.Path(a.out)
    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for k, (name, d) in enumerate(runs):
        m = (d["time"] >= a.t0) & (d["time"] <= a.t1)
        t = d["time"][m]
        style = ["-", "-", ":"][k]
        color = f"C{k}"
        for i in range(1, 7):
            ax[0].plot(t, d[f"cable[{i}].tension_cmd"][m], style, color=color, lw=0.7,
                       label=name if i == 1 else None)
        ax[1].plot(t, d["control.tension_margin_low"][m], style, color=color, label=name)
        att = np.sqrt(sum(d[f"spreader.{a_}"][m] ** 2 for a_ in ("roll", "pitch", "yaw")))
        ax[2].plot(t, np.degrees(att), style, color=color, label=name)
        ax[3].plot(t, d["control.residual_effector_force"][m], style, color=color, label=name)
    ax[0].set_ylabel("commanded T, cables 1-6 (N)")
    ax[0].axhline(0, color="k", lw=0.5)
    ax[1].set_ylabel("tension margin low (N)")
    ax[1].axhline(0, color="k", lw=0.5)
    ax[2].set_ylabel("spreader attitude |Psi_b| (deg)")
    ax[2].set_yscale("symlog", linthresh=0.1)
    ax[3].set_ylabel("effector force residual (N)")
    ax[3].set_yscale("symlog", linthresh=1e-3)
    ax[3].set_xlabel("time (s)")
    ax[0].legend(fontsize=7, loc="upper right")
    fig.suptitle("Sea state 5, heading 0 deg, seed 3: the wave group near t = 40 s")
    fig.tight_layout()
    fig.savefig(out / "control-wave-group.png", dpi=80)

    fig, ax = plt.subplots(3, 1, figsize=(8, 6.5), sharex=True)
    name, d = runs[1]
    m = (d["time"] >= a.t0) & (d["time"] <= a.t1 + 10)
    t = d["time"][m]
    ax[0].plot(t, d["control.surface_norm"][m], label="|s|")
    ax[0].axhline(0.1, color="k", lw=0.5, ls="--", label="Phi = 0.1")
    ax[0].set_ylabel("|s| (sliding surface)")
    ax[0].legend(fontsize=7)
    err = np.sqrt(sum((d[f"spreader.{c}"][m] - d[f"spreader.{c}"][m][0] * 0) ** 2 for c in ()) + 0)
    pos = np.sqrt((d["spreader.x"][m]) ** 2 + (d["spreader.y"][m]) ** 2 + (d["spreader.z"][m] - 6.0) ** 2)
    ax[1].plot(t, 1e3 * pos)
    ax[1].set_ylabel("spreader position error (mm)")
    ax[2].plot(t, d["control.allocation_active"][m].astype(float), drawstyle="steps-post")
    ax[2].set_ylabel("allocation active")
    ax[2].set_xlabel("time (s)")
    fig.suptitle(f"{name}: recovery after the wave group")
    fig.tight_layout()
    fig.savefig(out / "control-recovery.png", dpi=80)
    del err


if __name__ == "__main__":
    main()
