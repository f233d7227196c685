#!/usr/bin/env python3
"""Limiting Hs against the rotator's height: a bisection on Hs per (height, heading, variant)
with `cablesim`.

    scripts/crane_top_study.py [--out DIR] [--heights 0,10,20,30] [--headings 0,45,90]
                               [--y 8] [--tp 8.8] [--seed 4] [--stop 600] [--jobs 2]
                               [--hs-min 0.5] [--hs-max 4.0] [--tolerance 0.25]
                               [--variant NAME:PARAM=VALUE,...]

Each case is sea state 4's scenario (fixtures/sea-state-4.toml: its controller, Tp and JONSWAP
spectrum) with the rotator at `point = [0, y, -height]` and Hs set; a case passes when it keeps
control and the end-effector stays within 5 cm of its set point after the first 10 s (the
largest |x_c - x_c,d| of the trajectory). The bisection assumes a case that fails at some Hs
fails above it. Variants default to "old" (control.spreader_lean_x = 0) and "lean" (the
defaults). Writes DIR/study.csv and DIR/study.md (the tables of docs/studies/crane-top/). Needs
`cargo build --release --bin cablesim` first.
"""
import argparse
import concurrent.futures as cf
import csv
import math
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CABLESIM = pathlib.Path(os.environ.get("CABLESIM", ROOT / "target" / "release" / "cablesim"))
FIXTURE = (ROOT / "fixtures" / "sea-state-4.toml").read_text()
CRITERION = 0.05  # m
SETTLE = 10.0  # s


def scenario(hs, heading, height, args, params):
    t = FIXTURE
    t = t.replace("stop_time = 300.0", f"stop_time = {args.stop!r}")
    t = t.replace("output_interval = 0.01", "output_interval = 0.1")
    t = t.replace("hs = 1.9", f"hs = {hs!r}").replace("tp = 8.8", f"tp = {args.tp!r}")
    t = t.replace("heading = 0.6981317007977318", f"heading = {math.radians(heading)!r}")
    t = t.replace("seed = 4", f"seed = {args.seed}")
    t = t.replace("[rotator.sea]", f"point = [0.0, {args.y!r}, {-float(height)!r}]\n\n[rotator.sea]")
    t = t.replace("[params]\n", "[params]\n" + "".join(f'"{k}" = {v}\n' for k, v in params))
    return t


def worst_error(trajectory):
    """Largest end-effector position error after SETTLE s, from the trajectory CSV."""
    with open(trajectory, newline="") as f:
        r = csv.reader(f)
        head = next(r)
        ix = {n: i for i, n in enumerate(head)}
        cols = [ix[f"effector.{a}"] for a in "xyz"]
        worst = 0.0
        for row in r:
            if float(row[0]) < SETTLE:
                continue
            e = math.dist([float(row[c]) for c in cols], (0.0, 0.0, 10.0))
            worst = max(worst, e)
    return worst


def run_case(out, hs, heading, height, variant, args):
    name, params = variant
    case = out / "cases" / f"{name}-z{height}-h{heading}-hs{hs:.3f}"
    case.mkdir(parents=True, exist_ok=True)
    path = case / "scenario.toml"
    path.write_text(scenario(hs, heading, height, args, params))
    run = subprocess.run(["nice", str(CABLESIM), "run", "--scenario", str(path), "--out", str(case)],
                         capture_output=True, text=True)
    traj = case / "trajectory.csv"
    err = worst_error(traj) if traj.exists() else float("nan")
    traj.unlink(missing_ok=True)
    kept = run.returncode == 0
    return kept and err <= CRITERION, err, kept


def limit(out, heading, height, variant, args):
    """Bisection: the highest passing Hs (None when hs_min fails) and the lowest failing one."""
    lo, hi = args.hs_min, args.hs_max
    ok, _, _ = run_case(out, lo, heading, height, variant, args)
    if not ok:
        return None, lo
    ok, _, _ = run_case(out, hi, heading, height, variant, args)
    if ok:
        return hi, None
    while hi - lo > args.tolerance:
        mid = round(0.5 * (lo + hi), 4)
        ok, _, _ = run_case(out, mid, heading, height, variant, args)
        lo, hi = (mid, hi) if ok else (lo, mid)
    return lo, hi


def parse_variant(text):
    name, _, rest = text.partition(":")
    params = [tuple(p.split("=", 1)) for p in rest.split(",") if p]
    return name, params


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/crane-top"))
    ap.add_argument("--heights", default="0,10,20,30")
    ap.add_argument("--headings", default="0,45,90")
    ap.add_argument("--y", type=float, default=8.0, help="the rotator's offset to starboard (m)")
    ap.add_argument("--tp", type=float, default=8.8)
    ap.add_argument("--seed", type=int, default=4)
    ap.add_argument("--stop", type=float, default=600.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--hs-min", type=float, default=0.5)
    ap.add_argument("--hs-max", type=float, default=4.0)
    ap.add_argument("--tolerance", type=float, default=0.25)
    ap.add_argument("--variant", action="append", type=parse_variant,
                    help="NAME:PARAM=VALUE,... (repeatable; default old and lean)")
    args = ap.parse_args()
    if not CABLESIM.exists():
        sys.exit(f"{CABLESIM} not found: cargo build --release --bin cablesim")
    variants = args.variant or [("old", [("control.spreader_lean_x", "0.0")]), ("lean", [])]
    heights = [int(h) for h in args.heights.split(",")]
    headings = [int(h) for h in args.headings.split(",")]
    cells = [(v, z, h) for v in variants for z in heights for h in headings]
    with cf.ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(lambda c: limit(args.out, c[2], c[1], c[0], args), cells))
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "study.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant", "height_m", "heading_deg", "hs_limit_m", "hs_fail_m"])
        for (v, z, h), (ok, bad) in zip(cells, results):
            w.writerow([v[0], z, h, "" if ok is None else ok, "" if bad is None else bad])
    fmt = lambda ok, bad: (f"< {bad:.2f}" if ok is None else (f">= {ok:.2f}" if bad is None else f"{ok:.2f}"))
    lines = ["| height (m) | " + " | ".join(f"{v[0]}, {h} deg" for v in variants for h in headings) + " |",
             "|---|" + "---|" * (len(variants) * len(headings))]
    by = {(v[0], z, h): r for (v, z, h), r in zip(cells, results)}
    for z in heights:
        lines.append(f"| {z} | " + " | ".join(fmt(*by[(v[0], z, h)]) for v in variants for h in headings) + " |")
    (args.out / "study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
