"""Touchdown impacts of both landing strategies over many seeds of sea state 4
(docs/studies/landing/, "The impact at the touch").

The shipped ship-to-ship fixture (fixtures/ship-to-ship.toml) at Hs 1.9 m, Tp 8.8 s, 300 s,
with the constant-speed profile (`landing.profile` = 1), lowered at once (`landing.strategy`
0) and waiting for a quiet moment (1), the same changes as the test
`ship_to_ship::in_sea_state_4_both_strategies_touch_down_at_the_descent_speed` makes, on
seeds 1..N. Each run is `cablesim run`; the impact is summary.json's `contact.impact_speed`.
Prints each seed's pair and the counts: how often waiting hits harder, by how much at most,
and each strategy's mean, spread and hardest impact.

    python3 scripts/landing_impacts.py            # seeds 1-40
    python3 scripts/landing_impacts.py --seeds 10
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "target" / "release" / "cablesim"


def scenario(seed: int, strategy: int) -> str:
    text = (ROOT / "fixtures" / "ship-to-ship.toml").read_text()
    for old, new in [
        ("\nhs = 1.0\n", "\nhs = 1.9\n"),
        ("\ntp = 7.5\n", "\ntp = 8.8\n"),
        ("\nseed = 4\n", f"\nseed = {seed}\n"),
        ("stop_time = 120.0", "stop_time = 300.0"),
        ("\nhover = 1\n", f"\nhover = 1\nstrategy = {strategy}\nprofile = 1\n"),
    ]:
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=40)
    args = ap.parse_args()
    subprocess.run(
        ["cargo", "build", "--locked", "--release", "--bin", "cablesim"],
        cwd=ROOT,
        check=True,
        capture_output=True,
    )
    impacts: dict[int, list[float]] = {0: [], 1: []}
    harder = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        print("| seed | at once (m/s) | waiting (m/s) |")
        print("| --- | --- | --- |")
        for seed in range(1, args.seeds + 1):
            pair = []
            for strategy in (0, 1):
                name = f"s{seed}-{strategy}"
                path = tmp / f"{name}.toml"
                path.write_text(scenario(seed, strategy))
                subprocess.run(
                    [str(BIN), "run", "--scenario", str(path), "--out", str(tmp / name)],
                    check=True,
                    capture_output=True,
                )
                summary = json.loads((tmp / name / "summary.json").read_text())
                pair.append(summary["contact"]["impact_speed"])
                impacts[strategy].append(pair[-1])
            if pair[1] > pair[0]:
                harder.append(pair[1] - pair[0])
            print(f"| {seed} | {pair[0]:.5f} | {pair[1]:.5f} |")
    n = args.seeds
    print(
        f"waiting hits harder in {len(harder)} of {n} seeds, by at most "
        f"{max(harder, default=0.0) * 1e3:.2f} mm/s"
    )
    for strategy, name in ((0, "at once"), (1, "waiting")):
        xs = impacts[strategy]
        print(
            f"{name}: mean {statistics.mean(xs):.5f} m/s, standard deviation "
            f"{statistics.stdev(xs) * 1e3:.2f} mm/s, hardest {max(xs):.5f} m/s "
            f"(seed {xs.index(max(xs)) + 1})"
        )


if __name__ == "__main__":
    main()
