"""The contact's cost on the study's task (docs/performance.md, "Contact and set-down").

One case of the published study (examples/operability/north-atlantic.toml: the crane-top
design, drives on, the governor, the load held still over a deck 30 m abeam, lowered and set
down), its scenario written by cableops' `Campaign.scenario_toml`, run for a fixed 100 s (a
task's case otherwise ends 30 s after seating, so contact on and off would simulate different
spans) with the contact off and on at several deck stiffnesses. Each variant runs RUNS times in
turn with the contact-off run, each timed as a whole process (its CPU time, user + sys, from
the kernel's accounting), after a warm-up; prints the solver's steps and rejections (`cablesim
run`'s "solver:" line), the median CPU time, the median and range of the pairwise ratio to
contact off, and the touchdown's figures from summary.json.

    .venv/bin/python scripts/bench_contact.py            # RUNS=7
    RUNS=11 .venv/bin/python scripts/bench_contact.py --stiffness 1e7 1e9
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from cableops.campaign import Case, load

ROOT = Path(__file__).resolve().parent.parent
CAMPAIGN = ROOT / "examples" / "operability" / "north-atlantic.toml"
BIN = ROOT / "target" / "release" / "cablesim"
STOP = 100.0


def cpu_seconds(cmd: list[str]) -> float:
    """One run of `cmd`, its output thrown away: its user + system CPU seconds."""
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, ru = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"{' '.join(cmd)} failed ({status})")
    return ru.ru_utime + ru.ru_stime


def variant(text: str, stiffness: float | None) -> str:
    """The case's scenario with the contact off (None) or on at `stiffness` (N/m^1.5)."""
    if stiffness is None:
        out = text.replace('"contact.model" = 1', '"contact.model" = 0')
    else:
        out = re.sub(
            r'^"contact\.stiffness" = .*$',
            f'"contact.stiffness" = {stiffness!r}',
            text,
            flags=re.M,
        )
    assert out != text or stiffness is not None
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tp", type=float, default=5.8)
    ap.add_argument("--heading", type=float, default=45.0)
    ap.add_argument("--hs", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument(
        "--stiffness", type=float, nargs="+", default=[1e7, 1e9, 1e10, 1e11, 1e12]
    )
    args = ap.parse_args()
    runs = int(os.environ.get("RUNS", "7"))
    subprocess.run(
        ["cargo", "build", "--locked", "--release", "--bin", "cablesim"],
        cwd=ROOT,
        check=True,
        capture_output=True,
    )
    case = Case(0, args.tp, args.heading, args.hs, args.seed)
    text = load(str(CAMPAIGN)).scenario_toml(case)
    text = re.sub(r"^stop_time = .*$", f"stop_time = {STOP}", text, flags=re.M)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)

        def write(name: str, stiffness: float | None) -> list[str]:
            path = tmp / f"{name}.toml"
            path.write_text(variant(text, stiffness))
            return [str(BIN), "run", "--scenario", str(path), "--out", str(tmp / name)]

        def solver(cmd: list[str]) -> str:
            out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
            return re.search(r"solver: (\d+) steps, (\d+) rejected", out).group(0)[8:]

        off = write("off", None)
        print(
            f"case: Tp {args.tp} s, {args.heading:g} deg, Hs {args.hs} m, seed {args.seed}, "
            f"{STOP:g} s; {runs} runs each in turn with contact off"
        )
        print(f"contact off: {solver(off)}")
        print(
            "| k (N/m^1.5) | steps, rejected | cpu s, median | ratio to off, median "
            "(min-max) | seated at (s) | impact (m/s) | slip (m) |"
        )
        print("| --- | --- | --- | --- | --- | --- | --- |")
        for k in args.stiffness:
            on = write(f"k{k:g}", k)
            steps = solver(on)
            summary = json.loads((tmp / f"k{k:g}" / "summary.json").read_text())
            c = summary["contact"]
            cpu_seconds(on)
            cpu_seconds(off)
            a, ratios = [], []
            for _ in range(runs):
                ta, tb = cpu_seconds(on), cpu_seconds(off)
                a.append(ta)
                ratios.append(ta / tb)
            print(
                f"| {k:g} | {steps} | {statistics.median(a):.3f} | "
                f"{statistics.median(ratios):.3f} ({min(ratios):.3f}-{max(ratios):.3f}) | "
                f"{c['seated_at']:.1f} | {c['impact_speed']:.5f} | {c['slip']:.4f} |"
            )


if __name__ == "__main__":
    main()
