"""PNG plots of a campaign: limiting Hs against Tp, operability against heading, and the worst
end-effector error over Hs and Tp for one heading."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def write(out: Path, results: dict, heading: float | None = None) -> list[Path]:
    limits = [l for l in results["limits"] if l["variant"] == 0]
    rows = [r for r in results["rows"] if r["variant"] == 0]
    op = results["operability"]["variants"][0]["by_heading_percent"]
    paths = []

    fig, ax = plt.subplots(figsize=(6, 4))
    for h in sorted({l["heading_deg"] for l in limits}):
        cells = sorted((l for l in limits if l["heading_deg"] == h), key=lambda l: l["tp"])
        ax.plot([l["tp"] for l in cells], [l["hs_limit"] or 0.0 for l in cells], "o-",
                label=f"{h:g} deg")
    ax.set_xlabel("peak period Tp (s)")
    ax.set_ylabel("limiting Hs (m)")
    ax.set_title("Limiting significant wave height")
    ax.grid(True, alpha=0.3)
    ax.legend(title="waves from")
    paths.append(out / "limits.png")
    fig.tight_layout()
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)

    fig = plt.figure(figsize=(5, 5))
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)  # clockwise: starboard to the right
    hs = sorted(float(h) for h in op)
    th = [math.radians(h) for h in hs]
    r = [op[f"{h:g}"] for h in hs]
    ax.plot(th + th[:1], r + r[:1], "o-")
    ax.set_ylim(0, 100)
    ax.set_title("Operability (% of the year) by wave heading")
    paths.append(out / "operability-polar.png")
    fig.tight_layout()
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)

    if heading is None:
        heading = min({r["heading_deg"] for r in rows}) if rows else 0.0
    pts = {}
    for r in rows:
        if r["heading_deg"] != heading:
            continue
        e = r["effector_error_max"]
        failed_run = r["status"] != "completed"
        key = (r["tp"], r["hs"])
        worst = pts.get(key, (0.0, False))
        pts[key] = (max(worst[0], e if e is not None else 0.0), worst[1] or failed_run)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    if pts:
        tps = sorted({k[0] for k in pts})
        xs = np.array([tps.index(k[0]) for k in pts])
        ys = np.array([k[1] for k in pts])
        cs = np.array([v[0] * 1e3 for v in pts.values()])
        sc = ax.scatter(xs, ys, c=cs, marker="s", s=400, cmap="viridis")
        lost = np.array([v[1] for v in pts.values()])
        ax.scatter(xs[lost], ys[lost], marker="x", c="red", s=80, label="control lost")
        fig.colorbar(sc, ax=ax, label="worst end-effector error (mm)")
        ax.set_xticks(range(len(tps)), [f"{t:g}" for t in tps])
        if lost.any():
            ax.legend(loc="upper left")
    ax.set_xlabel("peak period Tp (s)")
    ax.set_ylabel("Hs (m)")
    ax.set_title(f"Worst end-effector error, waves from {heading:g} deg")
    paths.append(out / "effector-error.png")
    fig.tight_layout()
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)
    return paths
