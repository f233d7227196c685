"""DIR/cases.csv, DIR/limits.csv and DIR/operability.json from a finished campaign."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from cableops import scatter as sc
from cableops.campaign import Campaign
from cableops.case import write_atomic
from cableops.driver import wilson


def _get(d, *path):
    for p in path:
        if not isinstance(d, dict) or d.get(p) is None:
            return None
        d = d[p]
    return d


CASE_COLUMNS = [
    ("effector_error_max", ("tracking", "effector", "position", "max")),
    ("effector_error_rms", ("tracking", "effector", "position", "rms")),
    ("effector_attitude_max", ("tracking", "effector", "attitude", "max")),
    ("spreader_error_max", ("tracking", "spreader", "position", "max")),
    ("time_completed", ("time_completed",)),
    ("control_lost_time", ("control_lost", "time")),
    ("tension_min", ("tension", "min")),
    ("tension_max", ("tension", "max")),
    ("least_margin", ("tension", "least_margin")),
    ("slack_events", ("slack", "events")),
    ("slack_time", ("slack", "time")),
    ("allocation_active_time", ("allocation_active_time",)),
    ("ship_force_max", ("ship_load", "force_norm_max")),
    ("ship_moment_max", ("ship_load", "moment_norm_max")),
]


def _csv(rows: list[dict], columns: list[str]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None else r[k]) for k in columns})
    return buf.getvalue()


def write(campaign: Campaign, out: Path, result: dict) -> dict:
    varied = sorted({k for v in campaign.variants for k in v})
    records = sorted(
        result["records"],
        key=lambda r: tuple(r["case"][k] for k in ("variant", "tp", "heading", "hs", "seed")),
    )
    rows = []
    for r in records:
        c = r["case"]
        row = {
            "id": r["id"],
            "variant": c["variant"],
            **{k: campaign.variants[c["variant"]][k] for k in varied},
            "tp": c["tp"],
            "heading_deg": c["heading"],
            "hs": c["hs"],
            "seed": c["seed"],
            "status": r["status"],
            "verdict": r["verdict"],
            "why": r.get("why", ""),
            "exit_code": r.get("exit_code"),
            "wall_time": round(r.get("wall_time") or 0.0, 3),
        }
        for name, path in CASE_COLUMNS:
            row[name] = _get(r.get("summary"), *path)
        rows.append(row)
    case_cols = ["id", "variant", *varied, "tp", "heading_deg", "hs", "seed", "status",
                 "verdict", "why", "exit_code", "wall_time", *[n for n, _ in CASE_COLUMNS]]
    write_atomic(out / "cases.csv", _csv(rows, case_cols))

    limits = []
    for key, cell in sorted(result["cells"].items()):
        v, tp, heading = key
        limit, fail = cell.bracket()
        level = result["levels"].get((key, fail), {}) if fail is not None else {}
        n = len(level)
        k = sum(rec["verdict"] == "fail" for rec in level.values())
        lo, hi = wilson(k, n) if n else (None, None)
        at_limit = result["levels"].get((key, limit), {}) if limit is not None else {}
        limit_hi = wilson(0, len(at_limit))[1] if at_limit else None
        errors = sum(
            rec["status"] in ("crashed", "timeout", "error")
            for (ck, _), lv in result["levels"].items() if ck == key for rec in lv.values()
        )
        limits.append({
            "variant": v,
            **{p: campaign.variants[v][p] for p in varied},
            "tp": tp,
            "heading_deg": heading,
            "hs_limit": limit,
            "hs_fail": fail,
            "seeds": len(campaign.seeds),
            "failures_at_fail": k if n else None,
            "failure_share": k / n if n else None,
            "wilson_low": lo,
            "wilson_high": hi,
            "limit_failure_wilson_high": limit_hi,
            "levels_run": len(cell.passes) + len(cell.fails),
            "tool_failures": errors,
        })
    lim_cols = ["variant", *varied, "tp", "heading_deg", "hs_limit", "hs_fail", "seeds",
                "failures_at_fail", "failure_share", "wilson_low", "wilson_high",
                "limit_failure_wilson_high", "levels_run", "tool_failures"]
    write_atomic(out / "limits.csv", _csv(limits, lim_cols))

    table = sc.load(campaign.scatter)
    variants = []
    for v in range(len(campaign.variants)):
        by_heading = {}
        outside = 0.0
        for h in campaign.headings:
            cells = [l for l in limits if l["variant"] == v and l["heading_deg"] == h]
            share = sc.operable_share(
                table,
                [l["tp"] for l in cells],
                [l["hs_limit"] or 0.0 for l in cells],
                campaign.gamma,
            )
            by_heading[f"{h:g}"] = share["percent"]
            outside = share["tp_outside_range_percent"]
        variants.append({
            "variant": v,
            "params": campaign.variants[v],
            "operability_percent": sum(by_heading.values()) / len(by_heading),
            "best_heading_percent": max(by_heading.values()),
            "by_heading_percent": by_heading,
        })
    op = {
        "campaign": campaign.name,
        "operability_percent": variants[0]["operability_percent"],
        "definition": (
            "share of the sea states of the scatter diagram below the limiting Hs, averaged "
            "over the campaign's headings (each heading equally likely); best_heading_percent: "
            "the ship keeps its best heading"
        ),
        "variants": variants,
        "scatter": {"source": table.source, "total": table.total, "notes": table.comments},
        "tz_to_tp": sc.describe_conversion(campaign.gamma),
        "tp_outside_range_percent": outside,
        "criteria": {k: v for k, v in campaign.criteria.__dict__.items() if v is not None},
        "cases": len(records),
        "cases_failed": sum(r["verdict"] == "fail" for r in records),
    }
    write_atomic(out / "operability.json", json.dumps(op, indent=1))
    return {"rows": rows, "limits": limits, "operability": op}
