#!/usr/bin/env python3
"""The crane-top design search (docs/studies/crane-top-design/README.md).

The container preset (fixtures/container.toml: the 24 t container on its 3 t frame) at its crane
top, on the published study's task (examples/operability/north-atlantic.toml: hold 2 m over a
deck 30 m abeam, lower at 0.2 m/s, land). A design changes only the levers at the crane top:

- a_outer: the spread of the rotator's anchors A_1..A_6 (the spreader's cables), x and y scaled;
- a_inner: the spread of the rotator's anchors A_7..A_12 (the pulley cables' upper ends);
- b: the spread of the spreader's anchors B_1..B_12;
- ballast: the spreader's mass as a multiple of the preset's 5.4 t (its inertias with it and
  with b squared);
- above: the spreader's set point above the end-effector's (m; the task's spreader_above).

1. Screen: `cablesim reach` (no closed loop) for every design on the hardest cells (waves from 90
   and 270 deg, Tp 8.4 and 10.9 s) at Hs 2.5 m, seeds 1-4, and the geometry's constraints on its
   set points: the cables' clearance to each other and to the spreader's outline, the largest
   tension against the wire's breaking force over a safety factor, the rotator frame's size.
2. Closed loop: `cablesim run` for the best designs on the same cells and seeds, with ideal
   drives and with the preset's drives.

    scripts/crane_top_design.py --out out/crane-top-design [--closed-loop N] [--jobs 2]

Writes DIR/screen.csv, DIR/closed-loop.csv, DIR/summary.json and DIR/scenarios/.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import csv
import io
import itertools
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python/cableops"))
from cableops import campaign as cp  # noqa: E402

CABLESIM = ROOT / "target/release/cablesim"
STUDY = ROOT / "examples/operability/north-atlantic.toml"

CELLS = [(tp, h) for tp in (8.4, 10.9) for h in (90.0, 270.0)]
SEEDS = (1, 2, 3, 4)
HS = 2.5
DURATION = 300.0

# constraints (README, "Constraints")
MBF = 360e3  # N, the 24 mm wire's minimum breaking force (fixtures/container.toml)
SAFETY = 3.0  # on the breaking force: the largest tension at most MBF / 3 = 120 kN
CLEARANCE = 0.1  # m between cables (four wire diameters)
OUTLINE_CLEARANCE = 0.02  # m between a pulley cable and the spreader's outline
FRAME_MAX = 12.0  # m: the rotator frame's footprint at most 12 m x 12 m (design assumption)

LEVERS = {
    "a_outer": (1.0, 1.25),
    "a_inner": (1.0, 2.0),
    "b": (1.0, 1.5),
    "ballast": (1.0, 2.0, 3.0),
    "above": (4.0, 6.0, 8.0),
}


def preset_params() -> dict:
    camp = cp.load(STUDY)
    return camp, camp.robot_params(0)


def design_params(base: dict, d: dict) -> dict:
    p = dict(base)
    for i in range(1, 13):
        k = d["a_outer"] if i <= 6 else d["a_inner"]
        for ax in "xy":
            p[f"anchor.rotator[{i}].{ax}"] = base[f"anchor.rotator[{i}].{ax}"] * k
            p[f"anchor.spreader[{i}].{ax}"] = base[f"anchor.spreader[{i}].{ax}"] * d["b"]
    m = base["spreader.mass"] * d["ballast"]
    p["spreader.mass"] = m
    for j in (1, 2, 3):
        p[f"spreader.inertia[{j}]"] = base[f"spreader.inertia[{j}]"] * d["ballast"] * d["b"] ** 2
    return p


def scenario(camp, params: dict, d: dict, tp: float, heading: float, hs: float, seed: int,
             drives: bool) -> str:
    s = camp.scenario(cp.Case(variant=0, tp=tp, heading=heading, hs=hs, seed=seed), DURATION)
    s["params"] = dict(sorted({**params, "winch.model": 1 if drives else 0}.items()))
    s["landing"] = {**s["landing"], "spreader_above": d["above"]}
    return "\n".join(cp.to_toml(s)) + "\n"


def frame_size(params: dict) -> float:
    xs = [params[f"anchor.rotator[{i}].x"] for i in range(1, 13)]
    ys = [params[f"anchor.rotator[{i}].y"] for i in range(1, 13)]
    return max(max(xs) - min(xs), max(ys) - min(ys))


def rotation(roll, pitch, yaw):
    cr, sr, cp_, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                               np.cos(yaw), np.sin(yaw))
    r = np.empty(roll.shape + (3, 3))
    r[..., 0, 0] = cy * cp_
    r[..., 0, 1] = cy * sp * sr - sy * cr
    r[..., 0, 2] = cy * sp * cr + sy * sr
    r[..., 1, 0] = sy * cp_
    r[..., 1, 1] = sy * sp * sr + cy * cr
    r[..., 1, 2] = sy * sp * cr - cy * sr
    r[..., 2, 0] = -sp
    r[..., 2, 1] = cp_ * sr
    r[..., 2, 2] = cp_ * cr
    return r


def seg_dist(p1, q1, p2, q2):
    """Least distance between segments p1-q1 and p2-q2 (arrays of shape (..., 3))."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a = np.sum(d1 * d1, -1)
    e = np.sum(d2 * d2, -1)
    f = np.sum(d2 * r, -1)
    c = np.sum(d1 * r, -1)
    b = np.sum(d1 * d2, -1)
    den = a * e - b * b
    s = np.where(den > 1e-12, np.clip((b * f - c * e) / np.where(den > 1e-12, den, 1), 0, 1), 0)
    t = (b * s + f) / e
    s = np.where(t < 0, np.clip(-c / a, 0, 1), np.where(t > 1, np.clip((b - c) / a, 0, 1), s))
    t = np.clip(t, 0, 1)
    return np.linalg.norm(p1 + d1 * s[..., None] - p2 - d2 * t[..., None], axis=-1)


# Table I's own arrangement crosses the C-B segments of pulley cables 7 and 8, and of 10 and 12
# (segments 7 and 9, 13 and 17 of the list below): they meet at the set point. Uncrossing them
# (B_7 with B_8, B_10 with B_12) makes J singular (condition number 7e5): the crossing is the
# arrangement's, kept and stated (README), and the rule applies to every other pair.
CROSSING = {(7, 9), (13, 17)}


def clearance(params: dict, poses: np.ndarray) -> tuple[float, float]:
    """Over the set points `poses` (n, 12): the least distance between two cables that share no
    attachment point, and the least distance of a pulley cable's A-C segment from the spreader's
    outline (the edges of the rectangle of its anchors; the spreader an open frame the segments
    may pass through, not touch)."""
    a = np.array([[params[f"anchor.rotator[{i}].{ax}"] for ax in "xy"] + [0.0] for i in range(1, 13)])
    bb = np.array([[params[f"anchor.spreader[{i}].{ax}"] for ax in "xy"] + [0.0] for i in range(1, 13)])
    cc = np.array([[params[f"anchor.effector[{i}].{ax}"] for ax in "xy"] + [0.0] for i in range(1, 7)])
    rb = rotation(poses[:, 3], poses[:, 4], poses[:, 5])
    rc = rotation(poses[:, 9], poses[:, 10], poses[:, 11])
    b_n = poses[:, None, 0:3] + np.einsum("nij,kj->nki", rb, bb)
    c_n = poses[:, None, 6:9] + np.einsum("nij,kj->nki", rc, cc)
    n = len(poses)
    segs, ends = [], []  # (start, end) arrays (n, 3) and the attachment names at each end
    for i in range(6):
        segs.append((np.broadcast_to(a[i], (n, 3)), b_n[:, i]))
        ends.append({("A", tuple(a[i])), ("B", tuple(bb[i]))})
    for j in range(6, 12):
        segs.append((np.broadcast_to(a[j], (n, 3)), c_n[:, j - 6]))
        ends.append({("A", tuple(a[j])), ("C", tuple(cc[j - 6])), ("cable", j)})
        segs.append((c_n[:, j - 6], b_n[:, j]))
        ends.append({("B", tuple(bb[j])), ("C", tuple(cc[j - 6])), ("cable", j)})
    least = math.inf
    for s1, s2 in itertools.combinations(range(len(segs)), 2):
        if ends[s1] & ends[s2] or (s1, s2) in CROSSING:
            continue
        least = min(least, float(seg_dist(*segs[s1], *segs[s2]).min()))
    between = least
    least = math.inf
    # the spreader's outline against the A-C segments (they pass by it)
    xs, ys = bb[:, 0], bb[:, 1]
    corners = np.array([[xs.min(), ys.min(), 0], [xs.max(), ys.min(), 0],
                        [xs.max(), ys.max(), 0], [xs.min(), ys.max(), 0]])
    cn = poses[:, None, 0:3] + np.einsum("nij,kj->nki", rb, corners)
    for j in range(6, 12):
        s, e = segs[2 * (j - 6) + 6]
        for k in range(4):
            least = min(least, float(seg_dist(s, e, cn[:, k], cn[:, (k + 1) % 4]).min()))
    return between, least


def run_reach(text: str, path: Path, keep_csv: bool) -> dict:
    path.write_text(text)
    out = path.with_suffix("")
    args = [str(CABLESIM), "reach", "--scenario", str(path), "--json"]
    if keep_csv:
        args += ["--out", str(out)]
    proc = subprocess.run(args, capture_output=True, text=True, check=True)
    r = json.loads(proc.stdout)
    if keep_csv:
        rows = np.loadtxt(out / "reach.csv", delimiter=",", skiprows=1,
                          usecols=range(7, 19))
        r["poses"] = rows[::10]  # one set point a second
    return r


def phase_share(r: dict, names) -> tuple[float, float]:
    ph = [p for p in r["phases"] if p["name"] in names and p["samples"] > 0]
    n = sum(p["samples"] for p in ph)
    share = sum(p["wrench"]["infeasible_share"] * p["samples"] for p in ph) / max(n, 1)
    short = max((p["wrench"]["spreader_shortfall_max"] for p in ph), default=0.0)
    return share, short


def screen_one(camp, base, idx, d, out: Path) -> dict:
    params = design_params(base, d)
    row = {"design": idx, **d, "frame_m": round(frame_size(params), 2)}
    lateral = 0.0
    hover, land, short, tmax, least_clear, least_outline = [], [], 0.0, 0.0, math.inf, math.inf
    for (tp, h), seed in itertools.product(CELLS, SEEDS):
        text = scenario(camp, params, d, tp, h, HS, seed, drives=False)
        r = run_reach(text, out / f"d{idx}-tp{tp:g}-h{h:g}-s{seed}.toml", keep_csv=seed == 1)
        sh, s1 = phase_share(r, ("hover",))
        sl, s2 = phase_share(r, ("lowering", "touchdown"))
        hover.append(sh)
        land.append(sl)
        short = max(short, s1, s2)
        tmax = max(tmax, max(p["wrench"]["tension_max"] for p in r["phases"]))
        lateral = max(lateral, max(p["wrench"]["lateral_max"] for p in r["phases"]
                                   if p["name"] != "seated"))
        if "poses" in r:
            c2c, c2p = clearance(params, r["poses"])
            least_clear, least_outline = min(least_clear, c2c), min(least_outline, c2p)
    row.update(hover_infeasible=float(np.mean(hover)), hover_worst=float(np.max(hover)),
               landing_infeasible=float(np.mean(land)), landing_worst=float(np.max(land)),
               shortfall_max=short, tension_max_kN=tmax / 1e3, clearance_m=least_clear,
               outline_clearance_m=least_outline, lateral_max=lateral)
    row["feasible_geometry"] = bool(least_clear >= CLEARANCE and least_outline >= OUTLINE_CLEARANCE
                                    and tmax <= MBF / SAFETY
                                    and row["frame_m"] <= FRAME_MAX)
    row["score"] = 0.5 * (row["hover_infeasible"] + row["landing_infeasible"])
    return row


def closed_one(camp, base, idx, d, tp, h, seed, drives, out: Path) -> dict:
    params = design_params(base, d)
    text = scenario(camp, params, d, tp, h, HS, seed, drives)
    name = f"cl-d{idx}-{'drives' if drives else 'ideal'}-tp{tp:g}-h{h:g}-s{seed}"
    path = out / f"{name}.toml"
    path.write_text(text)
    run_dir = out / name
    started = time.monotonic()
    kept = run_dir / "run.json"
    if kept.exists() and json.loads(kept.read_text())["scenario"] == text:
        # the same scenario run before (a rerun of the script): its record
        old = json.loads(kept.read_text())
        code, wall = old["exit"], old["wall_s"]
    else:
        proc = subprocess.run([str(CABLESIM), "run", "--scenario", str(path), "--out",
                               str(run_dir)], capture_output=True, text=True)
        code, wall = proc.returncode, time.monotonic() - started
        kept.write_text(json.dumps({"scenario": text, "exit": code, "wall_s": wall}))
    s = json.loads((run_dir / "summary.json").read_text())
    (run_dir / "trajectory.csv").unlink(missing_ok=True)
    pos = ((s.get("tracking") or {}).get("effector") or {}).get("position") or {}
    return {"design": idx, "drives": drives, "tp": tp, "heading": h, "seed": seed,
            "exit": code, "effector_error_max": pos.get("max"),
            "placement_along_max": (s.get("placement") or {}).get("along_max"),
            "placement_across_max": (s.get("placement") or {}).get("across_max"),
            "control_lost": (s.get("control_lost") or {}).get("time"),
            "tension_max_kN": ((s.get("tension") or {}).get("max") or 0.0) / 1e3,
            "drive_limit_time": (s.get("drives") or {}).get("limit_time"),
            "wall_s": round(wall, 2)}


def lateral_analysis(scen: Path, rows: list[dict]) -> dict:
    """From the seed-1 samples of every design: the largest sideways share of the end-effector's
    needed force ([TaskSample::lateral]) at a sample within reach, and for the best design and
    the preset the share out of reach per band of that share (hover, lowering, touchdown)."""
    feasible_max, bands = 0.0, {}
    edges = [0.0, 0.05, 0.1, 0.15, 0.2, 0.3]
    for r in rows:
        d = int(r["design"])
        for f in scen.glob(f"d{d}-tp*-s1/reach.csv"):
            with open(f) as fh:
                samples = [x for x in csv.DictReader(fh) if x["phase"] != "seated"]
            for x in samples:
                if x["infeasible"] == "0":
                    feasible_max = max(feasible_max, float(x["lateral"]))
            if d in (int(rows[0]["design"]), 0):
                b = bands.setdefault(str(d), [[0, 0] for _ in edges[1:]])
                for x in samples:
                    lat = float(x["lateral"])
                    for k, (lo, hi) in enumerate(zip(edges, edges[1:])):
                        if lo <= lat < hi:
                            b[k][0] += x["infeasible"] == "1"
                            b[k][1] += 1
    return {"edges": edges, "feasible_lateral_max": feasible_max,
            "out_of_reach_by_band": {d: [[k, n] for k, n in b] for d, b in bands.items()}}


def hs_sweep(camp, base, designs, which, scen: Path) -> list[dict]:
    """Reach (no closed loop) of `which` designs over Hs on the hardest cells, seeds 1-4."""
    out = []
    for d in which:
        params = design_params(base, designs[d])
        for hs in (1.0, 1.5, 2.0, 2.5, 3.0):
            for tp, h in CELLS:
                shares, lateral = [], 0.0
                for seed in SEEDS:
                    text = scenario(camp, params, designs[d], tp, h, hs, seed, drives=False)
                    r = run_reach(text, scen / f"sweep-d{d}-hs{hs:g}-tp{tp:g}-h{h:g}-s{seed}.toml",
                                  keep_csv=False)
                    shares.append(phase_share(r, ("hover", "lowering", "touchdown"))[0])
                    lateral = max(lateral, max(p["wrench"]["lateral_max"] for p in r["phases"]
                                               if p["name"] != "seated"))
                out.append({"design": d, "hs": hs, "tp": tp, "heading": h,
                            "infeasible_mean": float(np.mean(shares)),
                            "infeasible_max": float(np.max(shares)), "lateral_max": lateral})
    return out


def write_csv(path: Path, rows: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    path.write_text(buf.getvalue())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--closed-loop", type=int, default=3, help="best designs to run (default 3)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--also", default="0",
                    help="comma-separated designs to run in closed loop too (default 0, the preset)")
    ap.add_argument("--designs", help="comma-separated design indices to screen (default all)")
    ap.add_argument("--reuse-screen", action="store_true",
                    help="read DIR/screen.csv instead of screening again")
    args = ap.parse_args()
    scen = args.out / "scenarios"
    scen.mkdir(parents=True, exist_ok=True)
    camp, base = preset_params()
    keys = list(LEVERS)
    designs = [dict(zip(keys, v)) for v in itertools.product(*LEVERS.values())]
    chosen = range(len(designs)) if not args.designs else map(int, args.designs.split(","))
    started = time.monotonic()
    if args.reuse_screen:
        with open(args.out / "screen.csv") as f:
            rows = [{k: (v == "True" if k == "feasible_geometry" else float(v))
                     for k, v in r.items()} for r in csv.DictReader(f)]
        for r in rows:
            r["design"] = int(r["design"])
        screen_wall = json.loads((args.out / "summary.json").read_text())["screen_wall_s"] \
            if (args.out / "summary.json").exists() else None
    else:
        with cf.ThreadPoolExecutor(args.jobs) as ex:
            rows = list(ex.map(lambda i: screen_one(camp, base, i, designs[i], scen), chosen))
        screen_wall = time.monotonic() - started
        rows.sort(key=lambda r: (not r["feasible_geometry"], r["score"]))
        write_csv(args.out / "screen.csv", rows)
        (args.out / "summary.json").write_text(json.dumps({"screen_wall_s": screen_wall}))
    print(f"screened {len(rows)} designs x {len(CELLS) * len(SEEDS)} cases in {screen_wall} s",
          file=sys.stderr)
    best = [r for r in rows if r["feasible_geometry"]][: args.closed_loop]
    extra = [r for r in rows if str(int(r["design"])) in args.also.split(",") and r not in best]
    jobs = [(r["design"], tp, h, seed, drives) for r in best + extra for drives in (False, True)
            for (tp, h) in CELLS for seed in SEEDS]
    started = time.monotonic()
    with cf.ThreadPoolExecutor(args.jobs) as ex:
        closed = list(ex.map(lambda j: closed_one(camp, base, j[0], designs[j[0]], *j[1:], scen),
                             jobs))
    closed_wall = time.monotonic() - started
    if closed:
        write_csv(args.out / "closed-loop.csv", closed)
    summary = {"designs": len(rows), "screen_wall_s": screen_wall, "closed_loop_runs": len(closed),
               "closed_loop_wall_s": closed_wall, "hs": HS, "cells": CELLS, "seeds": SEEDS,
               "levers": LEVERS, "best": best,
               "constraints": {"mbf_N": MBF, "safety_factor": SAFETY, "clearance_m": CLEARANCE,
                               "outline_clearance_m": OUTLINE_CLEARANCE,
                               "frame_max_m": FRAME_MAX}}
    summary["lateral"] = lateral_analysis(scen, rows)
    summary["hs_sweep"] = hs_sweep(camp, base, designs, [r["design"] for r in best[:1] + extra],
                                   scen)
    for r in best + extra:
        for drives in (False, True):
            sel = [c for c in closed if c["design"] == r["design"] and c["drives"] == drives]
            held = [c for c in sel if c["control_lost"] is None
                    and (c["effector_error_max"] or 1e9) <= 0.04]
            summary.setdefault("held", []).append(
                {"design": r["design"], "drives": drives, "held": len(held), "of": len(sel),
                 "lost": sum(c["control_lost"] is not None for c in sel),
                 "worst_m": max((c["effector_error_max"] or 0.0 for c in sel), default=None)})
    (args.out / "summary.json").write_text(json.dumps(summary, indent=1, default=list))
    print(json.dumps(summary.get("held", []), indent=1), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
