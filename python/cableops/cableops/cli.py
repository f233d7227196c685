"""`cableops run CAMPAIGN.toml --out DIR [--reuse DIR2] [--scheduler ADDRESS] [--workers N]`,
`cableops converge CAMPAIGN.toml --out DIR [...]` and `cableops report DIR`."""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from cableops import campaign as cp

EXIT_OK, EXIT_FAILURE, EXIT_BAD_INPUT = 0, 1, 2


def find_cablesim(explicit: str | None) -> str:
    """--cablesim, then $CABLESIM, then target/release/cablesim of the repository this package
    lives in or of the current directory, then `cablesim` on PATH."""
    candidates = [explicit, os.environ.get("CABLESIM")]
    here = Path(__file__).resolve()
    candidates += [str(p / "target/release/cablesim") for p in [*here.parents, Path.cwd()]]
    candidates.append(shutil.which("cablesim"))
    for c in candidates:
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return str(Path(c).resolve())
    if explicit:
        raise cp.CampaignError(f"--cablesim {explicit}: not an executable file")
    raise cp.CampaignError(
        "cablesim not found: build it (cargo build --release --bin cablesim), or pass "
        "--cablesim PATH or set CABLESIM"
    )


def check_variants(campaign: cp.Campaign, cablesim: str) -> None:
    """Runs one output interval of each variant so that a parameter cablesim refuses is
    reported at the campaign's line before any cluster starts."""
    with tempfile.TemporaryDirectory(prefix="cableops-check-") as tmp:
        for v in range(len(campaign.variants)):
            case = cp.Case(v, campaign.tp[0], campaign.headings[0], 0.0, campaign.seeds[0])
            scenario = Path(tmp) / "check.toml"
            scenario.write_text(campaign.scenario_toml(case, stop_time=campaign.output_interval))
            proc = subprocess.run(
                [cablesim, "run", "--scenario", str(scenario), "--out", tmp],
                capture_output=True, text=True, timeout=120,
            )
            if proc.returncode == 2:
                msg = proc.stderr.strip().removeprefix("cablesim: ")
                msg = msg.replace(f"{scenario}: ", "")
                raise cp.param_error(campaign, v, msg)


def start_client(args):
    from distributed import Client, LocalCluster

    if args.scheduler:
        return Client(args.scheduler), None
    n = args.workers or os.cpu_count() or 1
    cluster = LocalCluster(
        n_workers=n,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
        # workers are recycled: each restarts after its lifetime (staggered)
        lifetime=args.worker_lifetime,
        lifetime_stagger="1 minute",
        lifetime_restart=True,
    )
    return Client(cluster), cluster


@contextlib.contextmanager
def cluster_for(args, campaign):
    """(client, cablesim, DIR) of a command that runs cases: cablesim found and the campaign's
    variants checked by it (bad names exit 2 before any cluster starts), DIR made, the cluster
    started, and closed again on the way out."""
    cablesim = find_cablesim(args.cablesim)
    check_variants(campaign, cablesim)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    client, cluster = start_client(args)
    try:
        yield client, cablesim, out
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def cmd_run(args) -> int:
    campaign = cp.load(args.campaign)
    started = time.monotonic()
    with cluster_for(args, campaign) as (client, cablesim, out):
        # once the campaign and its variants are checked: a refused file exits 2 without
        # importing SciPy and Matplotlib (a refusal took 1.7 s, now 0.11 s: farm-bench medians)
        from cableops import driver, plots, report, results

        n_workers = len(client.scheduler_info()["workers"])
        print(f"cableops: {campaign.name}: {n_workers} workers, cablesim {cablesim}",
              file=sys.stderr, flush=True)
        reuse = tuple(Path(d) for d in args.reuse)
        result = driver.run(campaign, out, client, cablesim, reuse=reuse)
    written = results.write(campaign, out, result)
    pngs = plots.write(out, written)
    html = report.write(out)
    op = written["operability"]
    wall = time.monotonic() - started
    print(f"cableops: {op['cases']} cases ({op['cases_failed']} failed) in {wall:.1f} s; "
          f"operability {op['operability_percent']:.1f} % of the year "
          f"(scatter: {Path(op['scatter']['source']).name})")
    if op.get("operability_interval_percent"):
        lo, hi = op["operability_interval_percent"]
        print(f"cableops: {op['pass_rule'].get('confidence', 0.9) * 100:g} % interval "
              f"{lo:.1f}-{hi:.1f} % (the fragility rule's joint bootstrap)")
    for w in op.get("warnings") or []:
        print(f"cableops: warning: {w}", file=sys.stderr)
    if op["tool_failures"]:
        print(f"cableops: {op['tool_failures']} cases ended in a tool failure (crashed, timeout "
              "or error); they count as failures", file=sys.stderr)
    for p in ["cases.csv", "limits.csv", "operability.json", *[x.name for x in pngs], html.name]:
        print(f"  wrote {out / p}")
    return EXIT_OK


def _numbers(text: str, kind=float) -> list:
    try:
        values = [kind(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise cp.CampaignError(f"{text!r}: a comma-separated list of numbers") from None
    if not values or any(v <= 0 for v in values):
        raise cp.CampaignError(f"{text!r}: positive numbers")
    return values


def cmd_converge(args) -> int:
    campaign = cp.load(args.campaign)
    from cableops import converge, report  # after the file is read, as in cmd_run

    counts = _numbers(args.seed_counts, int)
    # the plan is checked before anything runs (a grid campaign, too many cells, ...)
    converge.check(campaign, counts, args.cells)
    started = time.monotonic()
    with cluster_for(args, campaign) as (client, cablesim, out):
        answer = converge.run(campaign, out, client, cablesim, counts, args.cells,
                              log=lambda m: print(m, file=sys.stderr, flush=True))
    print(f"cableops: converged in {time.monotonic() - started:.1f} s: "
          f"{answer['chosen']['seeds']} seeds (within {answer['tolerance']:g} m of "
          f"{answer['reference']['seeds']} seeds on the {len(answer['cells'])} hardest cells)")
    print(f"  wrote {out / 'convergence.json'}")
    if (out / "operability.json").is_file():
        print(f"  wrote {report.write(out)}")
    return EXIT_OK


def cmd_report(args) -> int:
    from cableops import report

    out = Path(args.out)
    if not (out / "operability.json").is_file():
        raise cp.CampaignError(f"{out}: no operability.json (run the campaign first)")
    print(f"  wrote {report.write(out)}")
    return EXIT_OK


def _cluster_args(p) -> None:
    p.add_argument("--scheduler", help="address of a running Dask scheduler")
    p.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    p.add_argument("--cablesim", help="the cablesim binary (default: $CABLESIM, "
                   "target/release/cablesim, PATH)")
    p.add_argument("--worker-lifetime", default="1 hour",
                   help="LocalCluster workers restart after this long (default 1 hour)")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cableops", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a campaign")
    run.add_argument("campaign", help="campaign file (TOML)")
    run.add_argument("--out", required=True, help="output directory (reruns resume in it)")
    run.add_argument("--reuse", action="append", default=[], metavar="DIR",
                     help="another run's output directory whose finished cases this campaign "
                          "shares (the same scenario) are taken, not run again; repeatable")
    _cluster_args(run)
    conv = sub.add_parser("converge", help="the seed count, converged on the hardest cells")
    conv.add_argument("campaign", help="campaign file (TOML)")
    conv.add_argument("--out", required=True, help="output directory (reruns resume in it)")
    conv.add_argument("--seed-counts", default="3,5,10,20", help="numbers of seeds per level")
    conv.add_argument("--cells", type=int, default=4,
                      help="how many of the hardest cells (lowest limits) to converge on "
                           "(default 4)")
    _cluster_args(conv)
    rep = sub.add_parser("report", help="write DIR/report.html again from DIR's results")
    rep.add_argument("out", help="the campaign's output directory")
    args = parser.parse_args(argv)
    commands = {"run": cmd_run, "converge": cmd_converge, "report": cmd_report}
    try:
        return commands[args.command](args)
    except cp.CampaignError as e:
        print(f"cableops: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    raise SystemExit(main())
