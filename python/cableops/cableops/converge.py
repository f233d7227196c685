"""`cableops converge CAMPAIGN.toml --out DIR`: the seed count, converged on the hardest cells of
a campaign (docs/operability.md, "Seeds: cableops converge").

The case's length is the task's (the campaign's duration), so only the seed count is studied.
The campaign runs first as it is (its cases, in DIR/cases/, are those `cableops run` would run
and reuse); the `--cells` cells with the lowest limits (4 by default) are its hardest. Each
seed count then reruns those cells with that many seeds per level (the campaign's seeds,
continued with the integers after its last one, so a larger count reruns no case of a smaller
one; under the fragility rule the levels near the limit keep at least `seeds_near_limit`).
DIR/convergence.json gives, per seed count and cell, the limit and its interval, and the chosen
count: the fewest seeds whose limit lies, in every one of those cells, within one bisection
tolerance of the most seeds' limit.
"""

from __future__ import annotations

import dataclasses
import json
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from cableops import driver, results, rules
from cableops.campaign import Campaign, CampaignError
from cableops.case import write_atomic

SEED_COUNTS = (3, 5, 10, 20)
CELLS = 4

seed_list = driver.seed_list


def check(campaign: Campaign, seed_counts, cells: int) -> None:
    """Refuses a plan that cannot run, before anything runs."""
    if not campaign.bisection:
        raise campaign.error("hs", None, "converge needs a bisection ([hs] min, max, tolerance)")
    if cells < 1:
        raise CampaignError(f"--cells {cells}: at least one")
    n_cells = len(campaign.variants) * len(campaign.tp) * len(campaign.headings)
    if cells > n_cells:
        raise CampaignError(f"--cells {cells}: the campaign has {n_cells} cells")
    if len(seed_counts) < 2:
        raise CampaignError("--seed-counts: give at least two counts to compare")


def cell_limits(campaign: Campaign, result: dict) -> dict[tuple, dict]:
    """Per cell key: the limit, its interval and the cases run, as the campaign's rule gives
    them (the fragility fit's, or the bisection's with the level rules' interval)."""
    out = {}
    if campaign.pass_rule.rule == "fragility":
        for key, f in results.fragility_cells(campaign, result).items():
            out[key] = {"hs_limit": f["hs_limit"], "hs_limit_low": f["hs_limit_low"],
                        "hs_limit_high": f["hs_limit_high"], "cases": f["cases"],
                        "warning": f["warning"]}
        return out
    for key, cell in result["cells"].items():
        limit, fail = cell.bracket()
        levels = [(hs, v) for (ck, hs), v in result["verdicts"].items() if ck == key]
        low, high = rules.limit_interval(levels)
        cases = sum(len(lv) for (ck, _), lv in result["levels"].items() if ck == key)
        out[key] = {"hs_limit": limit, "hs_limit_low": low, "hs_limit_high": high,
                    "hs_fail": fail, "cases": cases, "warning": None}
    return out


def _key_dict(key) -> dict:
    return {"variant": key[0], "tp": key[1], "heading": key[2]}


def run(campaign: Campaign, out: Path, client, cablesim: str, seed_counts=SEED_COUNTS,
        cells: int = CELLS, log=None) -> dict:
    check(campaign, seed_counts, cells)
    log = log or (lambda msg: None)
    first = driver.run(campaign, out, client, cablesim, log=lambda msg: None)
    limits = cell_limits(campaign, first)
    hardest = sorted(limits, key=lambda k: (limits[k]["hs_limit"] or 0.0, k))[:cells]
    log(f"  the {len(hardest)} hardest cells: "
        + "; ".join(f"Tp {k[1]:g} s, {k[2]:g} deg, variant {k[0]}: {limits[k]['hs_limit']}"
                    for k in hardest))

    def one(n: int) -> list[dict]:
        rows = []
        for key in hardest:
            v, tp, heading = key
            rule = campaign.pass_rule
            if rule.rule == "fragility":
                rule = dataclasses.replace(rule, seeds_near_limit=max(rule.seeds_near_limit, n))
            c = dataclasses.replace(campaign, seeds=seed_list(campaign, n), tp=[tp],
                                    headings=[heading], variants=[campaign.variants[v]],
                                    pass_rule=rule)
            result = driver.run(c, out, client, cablesim, log=lambda msg: None)
            (lim,) = cell_limits(c, result).values()
            rows.append({"cell": _key_dict(key), "seeds": n, **lim})
            log(f"  {n} seeds, Tp {tp:g} s, {heading:g} deg: limiting Hs {lim['hs_limit']}")
        return rows

    counts = sorted(int(n) for n in seed_counts)
    # the counts run side by side on the cluster (Dask's client is thread-safe; a case that two
    # counts ask for is one task, by its key)
    with ThreadPoolExecutor(max_workers=len(counts)) as pool:
        runs = [r for rows in pool.map(one, counts) for r in rows]
    tol = campaign.hs_tolerance
    reference = counts[-1]
    ref = {json.dumps(r["cell"]): r["hs_limit"] for r in runs if r["seeds"] == reference}

    def within(n: int) -> bool:
        return all(r["hs_limit"] is not None and ref[json.dumps(r["cell"])] is not None
                   and abs(r["hs_limit"] - ref[json.dumps(r["cell"])]) <= tol + 1e-9
                   for r in runs if r["seeds"] == n)

    chosen = next((n for n in counts if within(n)), reference)
    answer = {
        "version": 2,
        "campaign": campaign.name,
        "pass_rule": campaign.pass_rule.describe(),
        "duration": campaign.duration,
        "tolerance": tol,
        "seed_counts": counts,
        "seeds": seed_list(campaign, reference),
        "cells": [{**_key_dict(k), "params": campaign.variants[k[0]],
                   "campaign_limit": limits[k]["hs_limit"]} for k in hardest],
        "runs": runs,
        "reference": {"seeds": reference},
        "chosen": {"seeds": chosen},
        "rule": ("the fewest seeds whose limiting Hs lies, in every one of the hardest cells, "
                 "within one bisection tolerance of the limit with the most seeds"),
    }
    write_atomic(out / "convergence.json", json.dumps(answer, indent=1))
    return answer
