"""A figure of a recorded run, like the paper's Fig. 2 (matplotlib, Agg backend)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .analysis import tracking_error, targets_of
from .model import Model, RobotNames


def plot(data: np.ndarray, names: RobotNames, path: Path, title: str, model: Model | None = None) -> None:
    """Write a PNG: the platforms' vertical positions with their set points, the position
    tracking errors, the attitudes, the rotator heave with the load's inertial motion, and the
    cable tensions. Targets not recorded in `data` are taken from `model`'s start values."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data["time"]
    targets = targets_of(data, names, model)
    err = tracking_error(data, names, model)
    (bx, by, bz), b_ang = names.body("spreader")
    (cx, cy, cz), c_ang = names.body("effector")
    fig = plt.figure(figsize=(14, 12), constrained_layout=True)
    gs = fig.add_gridspec(3, 2, height_ratios=[1, 1, 1.15])
    ax = [[fig.add_subplot(gs[r, c]) for c in range(2)] for r in range(2)]
    fig.suptitle(title, fontsize=14)

    a = ax[0][0]
    a.plot(t, data[bz], "C0", label="spreader $z_b$")
    a.plot(t, targets["target." + bz], "C0--", lw=1, label="set point $z_{b,d}$")
    a.plot(t, data[cz], "C1", label="effector $z_c$")
    a.plot(t, targets["target." + cz], "C1--", lw=1, label="set point $z_{c,d}$")
    a.set(title="Vertical positions in the rotator frame A", xlabel="time (s)", ylabel="z, down (m)")
    a.invert_yaxis()
    a.legend(loc="best", fontsize=8)

    a = ax[0][1]
    late = t >= min(5.0, t[-1] / 2)
    shown = []
    for k, (b, c) in enumerate(zip((bx, by, bz), (cx, cy, cz), strict=True)):
        a.plot(t, 1e3 * err[b], f"C{k}", lw=1, label=b)
        a.plot(t, 1e3 * err[c], f"C{k}--", lw=1, label=c)
        shown += [1e3 * err[b][late], 1e3 * err[c][late]]
    lo, hi = float(np.min(shown)), float(np.max(shown))
    pad = max(hi - lo, 1.0) * 0.6  # the steady error and the start of the transient
    a.set(title="Position tracking errors $x - x_d$", xlabel="time (s)", ylabel="error (mm)", ylim=(lo - pad, hi + pad))
    a.legend(loc="best", fontsize=8, ncol=2)

    a = ax[1][0]
    for k, (b, c) in enumerate(zip(b_ang, c_ang, strict=True)):
        a.plot(t, np.degrees(data[b]), f"C{k}", lw=1, label=b)
        a.plot(t, np.degrees(data[c]), f"C{k}--", lw=1, label=c)
    a.set(title="Attitudes in A", xlabel="time (s)", ylabel="angle (deg)")
    a.legend(loc="best", fontsize=8, ncol=2)

    a = ax[1][1]
    down = f"rotator.{names.ned[-1]}"
    if down in data.dtype.names:
        a.plot(t, data[down], "k", lw=1.5, label=f"rotator heave ({down})")
    for k, n in enumerate(names.effector_ned):
        a.plot(t, data[n] - data[n][late].mean(), f"C{k}", lw=1, label=f"{n} (about its settled mean)")
    a.set(title="Ship motion and the load's inertial motion in N", xlabel="time (s)", ylabel="displacement (m)")
    a.legend(loc="best", fontsize=8)

    a = fig.add_subplot(gs[2, :])
    cmap = plt.get_cmap("tab20")
    for i, n in enumerate(names.tensions):
        a.plot(t, data[n], color=cmap(i % 20), lw=0.8, label=n)
    a.set(title="Cable tensions", xlabel="time (s)", ylabel="tension (N)")
    a.set_ylim(bottom=0)
    a.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=9, ncol=1)
    for a in fig.axes:
        a.grid(True, alpha=0.3)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
