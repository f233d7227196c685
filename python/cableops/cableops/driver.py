"""The campaign loop: cells (variant x Tp x heading) ask for Hs levels, each level runs its
seeds as Dask tasks, and the campaign's pass rule judges the levels (cableops.rules).

Under the default rule, "fragility", a cell runs the bisection's bounds with the campaign's
seeds; once none of its levels is outstanding, the cell's fit over every case it ran
(cableops.fragility) judges every level, and the cell's plan asks for the middle of the bracket,
or for more seeds (to `seeds_near_limit`) at the levels near the fitted limit, or for nothing.
Under "gumbel" and "every-seed" each level is judged from its own seeds: with a grid a cell asks
for all its levels at once; with bisection it asks for the bounds first, then the middle of the
bracket [highest pass below the lowest failure, lowest failure] until the bracket is narrower
than the tolerance. Either sequence is deterministic, so a rerun asks for the same cases and
finds the finished ones in DIR/cases/.
"""

from __future__ import annotations

import json
import math
import sys
import time
from collections import defaultdict
from pathlib import Path

from distributed import as_completed

from cableops import rules
from cableops.campaign import Campaign, Case
from cableops.case import CRASHED, ERROR, TIMEOUT, read_record, run_case, write_atomic

HS_DIGITS = 3  # Hs levels are rounded to the millimetre: stable case ids


class Cell:
    """The Hs levels of one (variant, Tp, heading)."""

    def __init__(self, campaign: Campaign, key: tuple[int, float, float]):
        self.key = key
        self.campaign = campaign
        self.passes: set[float] = set()
        self.fails: set[float] = set()
        self.outstanding: set[float] = set()
        self.done = False

    def first(self) -> list[float]:
        c = self.campaign
        return list(c.hs_grid) if c.hs_grid is not None else [c.hs_min, c.hs_max]

    def bracket(self) -> tuple[float | None, float | None]:
        """(limit: highest passing Hs below the lowest failing one, lowest failing Hs)."""
        fail = min(self.fails) if self.fails else None
        below = [h for h in self.passes if fail is None or h < fail]
        return (max(below) if below else None), fail

    def record(self, hs: float, passed: bool) -> list[float]:
        """Takes a level's verdict; returns the next levels to run."""
        self.outstanding.discard(hs)
        (self.passes if passed else self.fails).add(hs)
        if self.outstanding:
            return []
        c = self.campaign
        lo, hi = self.bracket()
        if c.hs_grid is not None or hi is None or lo is None or hi - lo <= c.hs_tolerance:
            self.done = True
            return []
        mid = round(0.5 * (lo + hi), HS_DIGITS)
        if mid in (lo, hi):
            self.done = True
            return []
        return [mid]


def plan_of(campaign: Campaign):
    """The fragility rule's sampling of a cell (cableops.fragility.Plan)."""
    from cableops import fragility as fr

    r = campaign.pass_rule
    return fr.Plan(target=r.target, base_seeds=len(campaign.seeds),
                   near_seeds=max(r.seeds_near_limit, len(campaign.seeds)),
                   hs_min=campaign.hs_min, hs_max=campaign.hs_max,
                   tolerance=campaign.hs_tolerance,
                   grid=None if campaign.hs_grid is None else tuple(campaign.hs_grid),
                   digits=HS_DIGITS)


def seed_list(campaign: Campaign, n: int) -> list[int]:
    """The campaign's seeds, continued with the integers after the largest, to n."""
    seeds = list(campaign.seeds)
    nxt = max(seeds) + 1
    while len(seeds) < n:
        seeds.append(nxt)
        nxt += 1
    return seeds[:n]


def case_verdict(campaign: Campaign, record: dict) -> tuple[bool, str]:
    status = record.get("status")
    if status in (CRASHED, TIMEOUT, ERROR):
        # no answer about the robot: counted as a failure, never as a pass
        return False, f"{status}: {record.get('stderr', '').strip().splitlines()[-1:]}"
    return campaign.criteria.verdict(record["summary"])


def _earlier(cid: str, case: Case, dirs: list[Path]) -> dict | None:
    """A finished record of the case `cid` names in one of the folders `dirs` (this run's
    cases/ first): one of this campaign's, or of another campaign that ran the same scenario
    (the id is the scenario's hash, less its name), taken as this case's."""
    for i, d in enumerate(dirs):
        old = read_record(d / f"{cid}.json")
        if old is None:
            continue
        theirs = {k: v for k, v in (old.get("case") or {}).items() if k != "variant"}
        ours = {k: v for k, v in case.__dict__.items() if k != "variant"}
        if theirs == ours:
            record = {**old, "case": dict(case.__dict__)}
            if i > 0:
                # kept in this run's cases/ too, so that a rerun of it alone finds it
                write_atomic(dirs[0] / f"{cid}.json", json.dumps(record))
            return record
    return None


def run(campaign: Campaign, out: Path, client, cablesim: str, log=None,
        reuse: tuple[Path, ...] = ()) -> dict:
    """Runs the campaign to the end; returns {"records": [...], "cells": {key: Cell}}. Cases
    found finished in `out`/cases, or in the cases/ of a folder of `reuse` (another campaign's
    run: a sizing curve's variant that is the study), are not run again."""
    reuse_dirs = [Path(d) / "cases" for d in reuse]
    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    cases_dir = out / "cases"
    cases_dir.mkdir(parents=True, exist_ok=True)
    cells = {
        (v, tp, h): Cell(campaign, (v, tp, h))
        for v in range(len(campaign.variants))
        for tp in campaign.tp
        for h in campaign.headings
    }
    levels: dict[tuple, dict[int, dict]] = defaultdict(dict)  # (cell key, hs) -> seed -> record
    verdicts: dict[tuple, dict] = {}  # (cell key, hs) -> the pass rule's verdict
    records: dict[str, dict] = {}
    specs: dict[str, dict] = {}
    futures = as_completed([], with_results=True, raise_errors=False)
    submitted = 0
    stats = {"done": 0, "reused": 0, "failed": 0, "running": 0}
    started = time.monotonic()
    ready: list[tuple] = []
    last_report = [0.0]

    def report(force=False):
        now = time.monotonic()
        if not force and now - last_report[0] < 1.0:
            return
        last_report[0] = now
        cells_done = sum(c.done for c in cells.values())
        log(
            f"[{now - started:6.1f} s] cases: {stats['done']} done"
            f" ({stats['reused']} from an earlier run), {stats['failed']} failed,"
            f" {stats['running']} remaining; cells {cells_done}/{len(cells)} resolved"
        )

    fragile = campaign.pass_rule.rule == "fragility"
    plan = plan_of(campaign) if fragile else None
    wanted: dict[tuple, list[int]] = {}  # (cell key, hs) -> the seeds the level runs

    def finish(record: dict, reused: bool):
        records[(record["id"], record["case"]["variant"])] = record
        case = Case(**record["case"])
        passed, why = case_verdict(campaign, record)
        record["verdict"] = "pass" if passed else "fail"
        record["why"] = why
        stats["done"] += 1
        stats["reused"] += reused
        stats["failed"] += not passed
        level = levels[(case.cell(), case.hs)]
        level[case.seed] = record
        want = wanted.get((case.cell(), case.hs), campaign.seeds)
        if case.seed in want and all(s in level for s in want):
            ready.append((case.cell(), case.hs))

    def request(cell: Cell, hs: float, seeds: list[int] | None = None):
        nonlocal submitted
        hs = round(float(hs), HS_DIGITS)
        if seeds is None:
            if hs in cell.outstanding or hs in cell.passes or hs in cell.fails:
                return
            seeds = list(campaign.seeds)
        have = wanted.get((cell.key, hs), [])
        new = [s for s in seeds if s not in have]
        if not new:
            return
        wanted[(cell.key, hs)] = have + new
        cell.outstanding.add(hs)
        v, tp, heading = cell.key
        for seed in new:
            case = Case(variant=v, tp=tp, heading=heading, hs=hs, seed=seed)
            cid = campaign.case_id(case)
            if (cid, v) in records:
                finish(records[(cid, v)], True)
                continue
            old = _earlier(cid, case, [cases_dir, *reuse_dirs])
            if old is not None:
                finish(old, True)
                continue
            spec = {
                "id": cid,
                "case": case.__dict__,
                "scenario": campaign.scenario_toml(case),
                "cablesim": cablesim,
                "timeout": campaign.timeout,
                "cases_dir": str(cases_dir.resolve()),
            }
            # two variants may share a scenario (and its id): the task's key names the variant
            task = f"cableops-{cid}-v{v}"
            specs[task] = spec
            futures.add(client.submit(run_case, spec, key=task, pure=False))
            submitted += 1
            stats["running"] += 1

    def fragility_step(cell: Cell, hs: float):
        """A level of a cell is complete: once none is outstanding, fit the cell's cases,
        judge every level by the fit and ask the plan what to run next."""
        from cableops import fragility as fr

        cell.outstanding.discard(hs)
        if cell.outstanding:
            return
        recs = [r for (ck, _), lv in levels.items() if ck == cell.key for r in lv.values()]
        counts = {h: len(lv) for (ck, h), lv in levels.items() if ck == cell.key}
        outs = [rules.case_outcome(campaign.criteria, r) for r in recs]
        curve = fr.fit([r["case"]["hs"] for r in recs], [o["failed"] for o in outs])
        cell.passes.clear()
        cell.fails.clear()
        for h in counts:
            p = float(curve.p(h))
            passed = p <= campaign.pass_rule.target
            (cell.passes if passed else cell.fails).add(h)
            verdicts[(cell.key, h)] = {"passed": passed, "p_fit": p, "fits": {}}
        want = plan.next(counts, curve)
        if not want:
            cell.done = True
            return
        for h, n in want.items():
            request(cell, h, seed_list(campaign, n))

    for cell in cells.values():
        for hs in cell.first():
            request(cell, hs)

    while True:
        while ready:
            key, hs = ready.pop()
            if fragile:
                fragility_step(cells[key], hs)
                continue
            level = levels[(key, hs)]
            seeds = [level[s] for s in sorted(level)]
            verdict = rules.level_verdict(campaign.criteria, campaign.pass_rule, seeds)
            verdicts[(key, hs)] = verdict
            for nxt in cells[key].record(hs, verdict["passed"]):
                request(cells[key], nxt)
        report()
        if futures.is_empty():
            break
        future, record = next(futures)
        stats["running"] -= 1
        if isinstance(record, BaseException):
            # the task itself failed (e.g. its worker died too often): kept in memory only,
            # so that a rerun tries the case again
            spec = specs[future.key]
            record = {"id": spec["id"], "case": spec["case"], "status": CRASHED,
                      "exit_code": None, "summary": None, "stderr": repr(record)}
        finish(record, False)
    report(force=True)
    return {"records": list(records.values()), "cells": cells, "levels": levels,
            "verdicts": verdicts}


def wilson(failures: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """The Wilson score interval of a binomial share (95 % by default)."""
    if n == 0:
        return (0.0, 1.0)
    p = failures / n
    d = 1 + z * z / n
    center = (p + z * z / (2 * n)) / d
    half = z / d * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, center - half), min(1.0, center + half))
