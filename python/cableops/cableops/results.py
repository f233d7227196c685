"""DIR/cases.csv, DIR/limits.csv and DIR/operability.json from a finished campaign."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from cableops import cause, rules
from cableops import scatter as sc
from cableops.campaign import CRITERIA, Campaign
from cableops.case import write_atomic
from cableops.driver import wilson


def shown_path(path) -> str:
    """A file's path as the results record it: relative to the working directory when the file
    lies below it (a report forwarded from a clone does not name the machine's folders), else
    absolute. A path that names no file (a package resource's name) stays as it is."""
    p = Path(path)
    if not p.exists():
        return str(path)
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(p.resolve())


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
    ("placement_along_max", ("placement", "along_max")),
    ("placement_across_max", ("placement", "across_max")),
    ("placement_vertical_max", ("placement", "vertical_max")),
    ("landing_time", ("landing", "time")),
    ("landing_speed", ("landing", "speed")),
    ("tension_margin_fraction_min", ("tension", "margin_fraction_min")),
    ("tension_static_fraction_min", ("tension", "static_fraction_min")),
    ("winch_limit_time", ("drives", "limit_time")),
]
TOOL_FAILURES = ("crashed", "timeout", "error")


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
            "cause": cause.case_cause(r),
            "exit_code": r.get("exit_code"),
            "wall_time": round(r.get("wall_time") or 0.0, 3),
        }
        for name, path in CASE_COLUMNS:
            row[name] = _get(r.get("summary"), *path)
        rows.append(row)
    case_cols = ["id", "variant", *varied, "tp", "heading_deg", "hs", "seed", "status",
                 "verdict", "why", "cause", "exit_code", "wall_time", *[n for n, _ in CASE_COLUMNS]]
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
        cell_levels = [(hs, v) for (ck, hs), v in result.get("verdicts", {}).items() if ck == key]
        interval = rules.limit_interval(cell_levels) if cell_levels else (None, None)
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
            "hs_limit_low": interval[0],
            "hs_limit_high": interval[1],
            "hs_fail": fail,
            "seeds": len(campaign.seeds),
            "failures_at_fail": k if n else None,
            "failure_share": k / n if n else None,
            "wilson_low": lo,
            "wilson_high": hi,
            "limit_failure_wilson_high": limit_hi,
            "levels_run": len(cell.passes) + len(cell.fails),
            "tool_failures": errors,
            "cause": cause.cell_cause(level.values()),
        })
    lim_cols = ["variant", *varied, "tp", "heading_deg", "hs_limit", "hs_limit_low",
                "hs_limit_high", "hs_fail", "seeds",
                "failures_at_fail", "failure_share", "wilson_low", "wilson_high",
                "limit_failure_wilson_high", "levels_run", "tool_failures", "cause"]
    write_atomic(out / "limits.csv", _csv(limits, lim_cols))

    table = sc.load(campaign.scatter)
    alpha = (campaign.alpha or {}).get("value")
    variants = []
    outside = 0.0
    for v in range(len(campaign.variants)):
        by_heading, by_heading_alpha = {}, {}
        for h in campaign.headings:
            cells = [l for l in limits if l["variant"] == v and l["heading_deg"] == h]
            tps = [l["tp"] for l in cells]
            hs = [l["hs_limit"] or 0.0 for l in cells]
            share = sc.operable_share(table, tps, hs, campaign.gamma)
            by_heading[f"{h:g}"] = share["percent"]
            outside = share["tp_outside_range_percent"]
            if alpha is not None:
                # the forecast limit OP_WF = alpha OP_LIM (DNV-ST-N001): the sea states below it
                factored = sc.operable_share(table, tps, [alpha * x for x in hs], campaign.gamma)
                by_heading_alpha[f"{h:g}"] = factored["percent"]
        best = max(by_heading, key=by_heading.get)
        entry = {
            "variant": v,
            "params": campaign.variants[v],
            "operability_percent": sum(by_heading.values()) / len(by_heading),
            "best_heading": float(best),
            "best_heading_percent": by_heading[best],
            "by_heading_percent": by_heading,
        }
        if alpha is not None:
            entry["operability_alpha_percent"] = (
                sum(by_heading_alpha.values()) / len(by_heading_alpha))
            entry["best_heading_alpha_percent"] = by_heading_alpha[best]
            entry["by_heading_alpha_percent"] = by_heading_alpha
        variants.append(entry)
    tool_failures = sum(r["status"] in TOOL_FAILURES for r in records)
    core = next((r["summary"]["core"] for r in records
                 if isinstance(r.get("summary"), dict) and r["summary"].get("core")), None)
    op = {
        "campaign": campaign.name,
        "campaign_file": shown_path(campaign.path),
        "campaign_sha256": campaign.sha256,
        "operability_percent": variants[0]["operability_percent"],
        "operability_alpha_percent": variants[0].get("operability_alpha_percent"),
        "definition": (
            "share of the sea states of the scatter diagram below the limiting Hs, averaged "
            "over the campaign's headings (each heading equally likely); best_heading_percent: "
            "the ship keeps its best heading; *_alpha_*: below alpha times the limit, the "
            "forecast limit of DNV-ST-N001"
        ),
        "variants": variants,
        "scatter": {"source": shown_path(table.source), "total": table.total, "notes": table.comments},
        "tz_to_tp": sc.describe_conversion(campaign.gamma),
        "tp_outside_range_percent": outside,
        "criteria": campaign.criteria.as_dict(),
        "criteria_doc": {
            k: f"{CRITERIA[k].meaning} ({'at most' if CRITERIA[k].bound == 'max' else 'at least'}"
               f"{' ' + CRITERIA[k].unit if CRITERIA[k].unit else ', a share'})"
            for k in campaign.criteria.as_dict()
        },
        "judged_in": campaign.judged_in,
        "pass_rule": campaign.pass_rule.describe(),
        "alpha": campaign.alpha,
        "design_sea": ("from each case's motion at the rotator's point (cablesim design_sea = "
                       "\"motion\")" if campaign.design_sea else "fixed by the campaign"),
        "seeds": list(campaign.seeds),
        "duration": campaign.duration,
        "preset": _preset(campaign),
        "core": core,
        "cases": len(records),
        "cases_failed": sum(r["verdict"] == "fail" for r in records),
        "tool_failures": tool_failures,
    }
    write_atomic(out / "operability.json", json.dumps(op, indent=1))
    return {"rows": rows, "limits": limits, "operability": op}


def _preset(campaign: Campaign) -> dict:
    """The robot the campaign studies: the preset's file and every parameter a case sets
    (variant 0; the sea's own keys, set per case, left out), its rotator point and targets."""
    case_params = campaign.robot_params(0)
    preset = campaign.preset or {}
    rotator = preset.get("rotator", {})
    point = campaign.point if campaign.point is not None else rotator.get("point", [0, 0, 0])
    return {
        "path": shown_path(campaign.preset_path) if campaign.preset_path else None,
        "sha256": campaign.preset_sha256,
        "params": dict(sorted(case_params.items())),
        "rotator_point": point,
        "targets": None if campaign.receiver else preset.get("targets"),
        "receiver": campaign.receiver,
        "landing": campaign.landing,
    }
