#!/usr/bin/env python3
"""The governor and the hover choices on the study's hard cells (docs/studies/governor/).

    scripts/governor_study.py [--out DIR] [--seeds 10] [--jobs 2]

Each case is the published study's task (examples/operability/north-atlantic.toml: the second
ship 30 m abeam, hold 2 m over its deck point for 60 s, lower, land, hold; 300 s) on the
crane-top design (fixtures/container-crane-top.toml: its geometry, ballast and 100 kW drives,
the spreader 6 m above the end-effector), the deck connected (`deck.connected`), in the hard
cells (waves from 90 and 270 degrees, Tp 8.4 and 10.9 s) at Hs 0.5-3.0 m, seeds 1-N, in four
configurations: the governor off or on (`control.governor`), the load following the deck in A
or held still in N (`[landing] hover` 0 or 1). Per cell and configuration the Hs steps up until
every seed loses control. Writes DIR/cases.csv and DIR/cells.md. Needs
`cargo build --release --bin cablesim` first.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python/cableops"))
from cableops import campaign as cp  # noqa: E402

CABLESIM = ROOT / "target/release/cablesim"
STUDY = ROOT / "examples/operability/north-atlantic.toml"
DESIGN = tomllib.loads((ROOT / "fixtures/container-crane-top.toml").read_text())["params"]
CELLS = [(tp, h) for tp in (8.4, 10.9) for h in (90.0, 270.0)]
HS = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
CONFIGS = {"off, follow": (0, 0), "on, follow": (1, 0), "off, still": (0, 1), "on, still": (1, 1)}
DURATION = 300.0


def scenario(camp, tp, heading, hs, seed, governor, hover) -> str:
    s = camp.scenario(cp.Case(variant=0, tp=tp, heading=heading, hs=hs, seed=seed), DURATION)
    # the design's figures; the design sea is each case's motion (the campaign's)
    p = {**s["params"], **{k: v for k, v in DESIGN.items()
                           if not k.startswith(("initial.", "sea."))}}
    p.update({"winch.model": 1, "control.governor": governor, "deck.connected": True})
    s["params"] = dict(sorted(p.items()))
    s["landing"] = {**s["landing"], "spreader_above": 6.0, "hover": hover}
    return "\n".join(cp.to_toml(s)) + "\n"


def run_case(job) -> dict:
    camp, tp, heading, hs, seed, name = job
    governor, hover = CONFIGS[name]
    with tempfile.TemporaryDirectory(prefix="governor-") as tmp:
        path = Path(tmp) / "case.toml"
        path.write_text(scenario(camp, tp, heading, hs, seed, governor, hover))
        proc = subprocess.run([str(CABLESIM), "run", "--scenario", str(path), "--out", tmp],
                              capture_output=True, text=True)
        summary = Path(tmp) / "summary.json"
        s = json.loads(summary.read_text()) if summary.exists() else {}
    lost = s.get("control_lost") or {}
    pos = ((s.get("tracking") or {}).get("effector") or {}).get("position") or {}
    gov = s.get("governor") or {}
    clearance = s.get("clearance") or {}
    return {"tp": tp, "heading": heading, "config": name, "hs": hs, "seed": seed,
            "exit": proc.returncode, "lost_time": lost.get("time"), "cause": lost.get("cause"),
            "limit": lost.get("limit"), "effector_error_max": pos.get("max"),
            "clearance_min": clearance.get("min"),
            "clearance_time": clearance.get("time"),
            "set_point_clearance_min": clearance.get("set_point_min"),
            "governor_share": gov.get("active_share"),
            "stderr": proc.stderr.strip()[-200:] if proc.returncode not in (0, 3) else ""}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs/studies/governor")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    camp = cp.load(STUDY)
    rows = []
    with cf.ThreadPoolExecutor(args.jobs) as ex:
        for tp, heading in CELLS:
            for name in CONFIGS:
                for hs in HS:
                    jobs = [(camp, tp, heading, hs, seed, name)
                            for seed in range(1, args.seeds + 1)]
                    got = list(ex.map(run_case, jobs))
                    rows += got
                    lost = sum(r["exit"] == 3 for r in got)
                    print(f"Tp {tp} {heading:g} deg, {name}, Hs {hs}: {lost}/{len(got)} lost",
                          flush=True)
                    if lost == len(got):
                        break
    with open(args.out / "cases.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    (args.out / "cells.md").write_text(table(rows, args.seeds))
    return 0


def table(rows, seeds) -> str:
    """Per cell and configuration: the seeds lost at each Hs, the causes, the least clearance."""
    out = [f"Seeds lost of {seeds} at each Hs (m), by cell and configuration (governor, hover); "
           "the causes of the losses; the least clearance of the load before touchdown over the "
           "cases that kept control (m). Cells not run above the first Hs where every seed is "
           "lost are blank.", "",
           "| cell | configuration | " + " | ".join(f"Hs {h}" for h in HS)
           + " | causes | least clearance |",
           "| --- | --- |" + " --- |" * (len(HS) + 2)]
    for tp, heading in CELLS:
        for name in CONFIGS:
            mine = [r for r in rows if (r["tp"], r["heading"], r["config"]) == (tp, heading, name)]
            cells = []
            for h in HS:
                at = [r for r in mine if r["hs"] == h]
                cells.append(f"{sum(r['exit'] == 3 for r in at)}" if at else "")
            causes = {}
            for r in mine:
                if r["exit"] == 3:
                    causes[r["cause"]] = causes.get(r["cause"], 0) + 1
            kept = [r["clearance_min"] for r in mine
                    if r["exit"] == 0 and r["clearance_min"] is not None]
            out.append(f"| Tp {tp} s, {heading:g} deg | {name} | " + " | ".join(cells) + " | "
                       + ", ".join(f"{k} {v}" for k, v in sorted(causes.items(), key=str))
                       + (f" | {min(kept):.3f} |" if kept else " | - |"))
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    sys.exit(main())
