#!/usr/bin/env python3
"""Ship-to-ship transfer against the sea: `fixtures/ship-to-ship.toml` with the sea state,
heading, seed and robot varied, run with `cablesim`.

    scripts/ship_to_ship_study.py [--out DIR] [--stop 300] [--jobs 2]
                                  [--seas 1.0:7.5,1.5:8.0,1.9:8.8,2.5:9.0]
                                  [--headings 0,30,45,90,135,180] [--seeds 4,7]

Each case is the fixture (the crane top [0, 22, -25], the receiver 30 m abeam, the load held
2 m above its deck for 60 s, lowered over 20 s, kept on the deck) with Hs, Tp, the wave heading
(relative to both bows: the ships lie parallel) and the seed set, for two robots: "crane-top"
(the fixture's: spreader 300 kg, its anchors spread 1.5 times) and "default" (Table I). For each
it reports whether control was kept, the end-effector's worst position error from the moving
set point after 5 s (summary.json), and how far the deck point moves in A while holding (the
range of the end-effector's position in A over the first 60 s: what a set point fixed in A would
miss by; shown only where the end-effector follows within 5 cm). Writes DIR/study.csv and
DIR/study.md (the tables of docs/studies/ship-to-ship/). Needs
`cargo build --release --bin cablesim` first.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
CABLESIM = pathlib.Path(os.environ.get("CABLESIM", ROOT / "target" / "release" / "cablesim"))
FIXTURE = (ROOT / "fixtures" / "ship-to-ship.toml").read_text()
HOLD = 60.0  # s, the fixture's [landing] hold


def default_robot(text):
    """The fixture with the crane-top configuration's parameter lines removed."""
    keep = [l for l in text.splitlines() if not re.match(r'"(spreader\.mass|anchor\.spreader)', l)]
    return "\n".join(keep) + "\n"


def scenario(hs, tp, heading, seed, robot, stop):
    t = FIXTURE if robot == "crane-top" else default_robot(FIXTURE)
    t = t.replace("stop_time = 120.0", f"stop_time = {stop!r}")
    t = t.replace("hs = 1.0", f"hs = {hs!r}").replace("tp = 7.5", f"tp = {tp!r}")
    t = t.replace("heading = 0.5235987755982988", f"heading = {math.radians(heading)!r}")
    t = t.replace("seed = 4", f"seed = {seed}")
    return t


def run(case, stop):
    hs, tp, heading, seed, robot = case
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / "case.toml"
        path.write_text(scenario(hs, tp, heading, seed, robot, stop))
        out = pathlib.Path(d) / "out"
        p = subprocess.run([str(CABLESIM), "run", "--scenario", str(path), "--out", str(out)],
                           capture_output=True, text=True)
        summary = json.loads((out / "summary.json").read_text())
        lo, hi = [math.inf] * 3, [-math.inf] * 3
        with open(out / "trajectory.csv", newline="") as f:
            r = csv.reader(f)
            ix = {n: i for i, n in enumerate(next(r))}
            cols = [ix[f"effector.{a}"] for a in "xyz"]
            for row in r:
                if float(row[0]) > HOLD:
                    break
                for k, c in enumerate(cols):
                    lo[k], hi[k] = min(lo[k], float(row[c])), max(hi[k], float(row[c]))
    lost = summary.get("control_lost")
    err = summary["tracking"]["effector"]["position"]["max"]
    return {
        "hs": hs, "tp": tp, "heading": heading, "seed": seed, "robot": robot,
        "outcome": summary["outcome"], "lost_at": lost["time"] if lost else "",
        "effector_error_max_mm": round(1e3 * err, 2),
        "deck_range_x_m": round(hi[0] - lo[0], 3), "deck_range_y_m": round(hi[1] - lo[1], 3),
        "deck_range_z_m": round(hi[2] - lo[2], 3), "returncode": p.returncode,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="out/ship-to-ship-study")
    ap.add_argument("--stop", type=float, default=300.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seas", default="1.0:7.5,1.5:8.0,1.9:8.8,2.5:9.0")
    ap.add_argument("--headings", default="0,30,45,90,135,180")
    ap.add_argument("--seeds", default="4,7")
    a = ap.parse_args()
    if not CABLESIM.exists():
        sys.exit(f"{CABLESIM} not found: cargo build --release --bin cablesim")
    seas = [tuple(float(x) for x in s.split(":")) for s in a.seas.split(",")]
    cases = [(hs, tp, float(h), int(s), robot)
             for robot in ("crane-top", "default") for hs, tp in seas
             for h in a.headings.split(",") for s in a.seeds.split(",")]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(lambda c: run(c, a.stop), cases))
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "study.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    headings = a.headings.split(",")
    lines = ["| robot | Hs (m) / Tp (s) | " + " | ".join(f"{h} deg" for h in headings) + " |",
             "|---|---|" + "---|" * len(headings)]
    for robot in ("crane-top", "default"):
        for hs, tp in seas:
            cells = []
            for h in headings:
                got = [r for r in rows if (r["robot"], r["hs"], r["tp"], r["heading"]) == (robot, hs, tp, float(h))]
                worst = max(got, key=lambda r: (r["outcome"] != "completed", r["effector_error_max_mm"]))
                cells.append(f"lost at {worst['lost_at']:.0f} s" if worst["outcome"] != "completed"
                             else f"{worst['effector_error_max_mm']:g}")
            lines.append(f"| {robot} | {hs:g} / {tp:g} | " + " | ".join(cells) + " |")
    lines += ["", "| Hs (m) / Tp (s) | heading | deck point's range in A while holding, x / y / z (m, worst seed) |",
              "|---|---|---|"]
    for hs, tp in seas:
        for h in headings:
            got = [r for r in rows if (r["robot"], r["hs"], r["tp"], r["heading"]) == ("crane-top", hs, tp, float(h))]
            if any(r["outcome"] != "completed" or r["effector_error_max_mm"] > 50.0 for r in got):
                # the end-effector's own range stands for the deck's only while it follows
                lines.append(f"| {hs:g} / {tp:g} | {h} | not followed |")
                continue
            rx, ry, rz = (max(r[k] for r in got) for k in ("deck_range_x_m", "deck_range_y_m", "deck_range_z_m"))
            lines.append(f"| {hs:g} / {tp:g} | {h} | {rx:.2f} / {ry:.2f} / {rz:.2f} |")
    (out / "study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
