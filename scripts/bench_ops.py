"""Benchmark of cableops: cases per minute on 1 and 2 LocalCluster workers, and the per-case
overhead of a campaign against bare cablesim runs of the same cases.

    make bench-ops            (or: .venv/bin/python scripts/bench_ops.py [--cases N] [--study])

`--study` takes the cases of the published study instead (examples/operability/north-atlantic.toml:
the container preset at its crane top, drives on, the landing task), 1800 s each unless
`--duration` says otherwise, at Hs 1 m, Tp 10.9 s, waves from 45 deg.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from distributed import Client, LocalCluster

from cableops import campaign as cp
from cableops import driver

ROOT = Path(__file__).resolve().parents[1]
CABLESIM = str(ROOT / "target/release/cablesim")
STUDY = ROOT / "examples/operability/north-atlantic.toml"


def campaign_file(tmp: Path, n: int, duration: float) -> Path:
    p = tmp / "bench.toml"
    seeds = ", ".join(str(s) for s in range(1, n + 1))
    p.write_text(
        f'name = "bench"\nduration = {duration}\noutput_interval = 0.1\ntp = [9.7]\n'
        f"headings = [40]\nseeds = [{seeds}]\n[hs]\ngrid = [1.0]\n"
        # one level, every seed once: the tool's overhead, not a pass rule's sampling
        '[pass_rule]\nrule = "every-seed"\n[params]\n'
        '"sea.amplitude.down" = 1.7\n"sea.frequency.down" = 0.648\n'
    )
    return p


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=8)
    # 200 s cases: a third of a campaign's usual 600 s, long enough that the fixed cost per case
    # (process start, temporary directory, Dask task) shows in proportion
    ap.add_argument("--duration", type=float)
    ap.add_argument("--study", action="store_true", help="the published study's cases")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-ops-") as tmp:
        tmp = Path(tmp)
        if args.study:
            duration = args.duration or 1800.0
            c = dataclasses.replace(
                cp.load(STUDY), duration=duration, seeds=list(range(1, args.cases + 1)),
                tp=[10.9], headings=[45.0], hs_grid=[1.0], hs_min=None, hs_max=None,
                hs_tolerance=None)
            cases = [cp.Case(0, 10.9, 45.0, 1.0, s) for s in c.seeds]
        else:
            duration = args.duration or 200.0
            c = cp.load(campaign_file(tmp, args.cases, duration))
            cases = [cp.Case(0, 9.7, 40.0, 1.0, s) for s in c.seeds]
        t0 = time.monotonic()
        for case in cases:
            s = tmp / "bare.toml"
            s.write_text(c.scenario_toml(case))
            subprocess.run([CABLESIM, "run", "--scenario", str(s), "--out", str(tmp / "bare")],
                           check=True, stdout=subprocess.DEVNULL)
        bare = (time.monotonic() - t0) / len(cases)
        print(f"bare cablesim: {bare:.3f} s per case ({duration:g} s simulated"
              + (", the study's case)" if args.study else ")"))
        rate = {}
        for workers in (1, 2):
            t_start = time.monotonic()
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR)
            client = Client(cluster)
            startup = time.monotonic() - t_start
            t0 = time.monotonic()
            driver.run(c, tmp / f"out{workers}", client, CABLESIM, log=lambda m: None)
            wall = time.monotonic() - t0
            client.close()
            cluster.close()
            rate[workers] = 60.0 * len(cases) / wall
            print(f"{workers} worker(s): {rate[workers]:.1f} cases/minute "
                  f"({len(cases)} cases in {wall:.2f} s; cluster start {startup:.1f} s)")
            if workers == 1:
                overhead = (wall / len(cases) - bare) / bare
                print(f"per-case overhead against bare cablesim: {100 * overhead:+.1f} % "
                      f"({wall / len(cases) - bare:+.3f} s per case)")
        print(f"speed-up on 2 workers: {rate[2] / rate[1]:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
