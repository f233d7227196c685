"""DIR/cases.csv, DIR/limits.csv and DIR/operability.json from a finished campaign.

The cause of a failure (reach, drives or control: docs/operability.md, "The cause of a failure")
comes from `cableops.cause`: `label_case(record)` fills cases.csv's `cause`, and limits.csv's is
the cause of the lowest failing level's failed cases or, under the fragility rule,
`label_cell(records, cell)`: those of the level nearest above the fitted limit.
"""

from __future__ import annotations

import csv
import dataclasses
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
    # filled when the summary has them (empty otherwise): the loss of control's reason, the
    # reach and governor shares, the touchdown figures
    ("control_lost_reason", ("control_lost", "reason")),
    # the physical cause the simulation puts the loss down to (reach, drive, slack, geometry;
    # summary version 4) and, for a drive, its winch[i].limit bits
    ("loss_cause", ("control_lost", "cause")),
    ("loss_limit", ("control_lost", "limit")),
    ("reach_infeasible_share", ("reach", "infeasible_share")),
    ("reach_drive_band_share", ("reach", "drive_band_share")),
    ("governor_share", ("governor", "active_share")),
    ("clearance_min", ("clearance", "min")),
    ("governor_reach_time", ("governor", "reason_time", "reach")),
    ("governor_speed_time", ("governor", "reason_time", "speed")),
    ("governor_power_time", ("governor", "reason_time", "power")),
    ("impact_speed", ("contact", "impact_speed")),
    ("rehits", ("contact", "rehits")),
    ("slip", ("contact", "slip")),
    ("slack_time_real", ("slack", "real_time")),
    ("snatch_tension_max", ("snatch", "tension_max")),
    ("snatch_fraction", ("snatch", "breaking_fraction")),
    # summary version 5: strategy 1's give-up, and the placement over 30 s after seating
    ("gave_up", ("gave_up",)),
    ("seated_at", ("contact", "seated_at")),
    ("seated_along_max", ("contact", "placement", "along_max")),
    ("seated_across_max", ("contact", "placement", "across_max")),
]
TOOL_FAILURES = ("crashed", "timeout", "error")


def _csv(rows: list[dict], columns: list[str]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None else r[k]) for k in columns})
    return buf.getvalue()


def case_cause(record: dict) -> str | None:
    return cause.label_case(record)


def cell_cause(records: list[dict], cell: dict) -> str | None:
    return cause.label_cell(records, cell)


def fragility_cells(campaign: Campaign, result: dict) -> dict:
    """The fragility rule's answer per cell key, with one joint bootstrap: draw b of every
    cell comes from the same stream, so the draws' operability figures are the operability
    figure's bootstrap (the caller reads "draws")."""
    import numpy as np

    from cableops import driver, fragility as fr

    plan = driver.plan_of(campaign)
    rng = np.random.default_rng(int(campaign.sha256[:8], 16))
    out = {}
    for key in sorted(result["cells"]):
        recs = [r for (ck, _), lv in sorted(result["levels"].items()) if ck == key
                for _, r in sorted(lv.items())]
        if not recs:
            continue
        u = fr.parametric_uniforms(len(recs), campaign.pass_rule.bootstrap, rng)
        cell = rules.fragility_cell(campaign.criteria, campaign.pass_rule, plan, recs, u)
        cell["cause"] = cell_cause(recs, cell)
        out[key] = cell
    return out


def _operability(campaign: Campaign, table, limits: list[dict], key: str = "hs_limit"):
    """Per variant: the share below the limits (by heading, overall, best heading, and
    alpha-factored), and the share of the Tp outside the campaign's."""
    alpha = (campaign.alpha or {}).get("value")
    variants = []
    outside = 0.0
    for v in range(len(campaign.variants)):
        by_heading, by_heading_alpha = {}, {}
        for h in campaign.headings:
            cells = [l for l in limits if l["variant"] == v and l["heading_deg"] == h]
            tps = [l["tp"] for l in cells]
            hs = [l[key] or 0.0 for l in cells]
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
            "axes": campaign.variant_axes[v],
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
    return variants, outside


def write(campaign: Campaign, out: Path, result: dict) -> dict:
    varied = sorted({k for v in campaign.variants for k in v})
    axis_names = sorted({a for v in campaign.variant_axes for a in v})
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
            **{a: campaign.variant_axes[c["variant"]][a] for a in axis_names},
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
        o = rules.case_outcome(campaign.criteria, r)
        row["failed_causes"] = ";".join(o["causes"])
        row["catastrophic"] = int(o["catastrophic"])
        row["cause"] = case_cause(r) if o["failed"] else None
        rows.append(row)
    case_cols = ["id", "variant", *axis_names, *varied, "tp", "heading_deg", "hs", "seed", "status",
                 "verdict", "why", "failed_causes", "catastrophic", "cause", "exit_code",
                 "wall_time", *[n for n, _ in CASE_COLUMNS]]
    write_atomic(out / "cases.csv", _csv(rows, case_cols))

    fragile = campaign.pass_rule.rule == "fragility"
    frag = fragility_cells(campaign, result) if fragile else {}
    limits = []
    for key, cell in sorted(result["cells"].items()):
        v, tp, heading = key
        limit, fail = cell.bracket()
        level = result["levels"].get((key, fail), {}) if fail is not None else {}
        n = len(level)
        k = sum(rec["verdict"] == "fail" for rec in level.values())
        lo, hi = wilson(k, n) if n else (None, None)
        at_limit = result["levels"].get((key, limit), {}) if limit is not None else {}
        k_limit = sum(rec["verdict"] == "fail" for rec in at_limit.values())
        limit_hi = wilson(k_limit, len(at_limit))[1] if at_limit else None
        cell_levels = [(hs, v) for (ck, hs), v in result.get("verdicts", {}).items() if ck == key]
        if fragile:
            interval = (None, None)
        else:
            interval = rules.limit_interval(cell_levels) if cell_levels else (None, None)
        errors = sum(
            rec["status"] in ("crashed", "timeout", "error")
            for (ck, _), lv in result["levels"].items() if ck == key for rec in lv.values()
        )
        row = {
            "variant": v,
            **{p: campaign.variants[v][p] for p in varied},
            "tp": tp,
            "heading_deg": heading,
            "hs_limit": limit,
            "hs_limit_low": interval[0],
            "hs_limit_high": interval[1],
            "bracket_low": limit,
            "bracket_high": fail,
            "hs_fail": fail,
            "seeds": len(campaign.seeds),
            "failures_at_fail": k if n else None,
            "failure_share": k / n if n else None,
            "wilson_low": lo,
            "wilson_high": hi,
            "cases_at_limit": len(at_limit) if at_limit else None,
            "failures_at_limit": k_limit if at_limit else None,
            "limit_failure_wilson_high": limit_hi,
            "levels_run": len({hs for (ck, hs) in result["levels"] if ck == key}),
            "tool_failures": errors,
            # the lowest failing level's cause; the fragility rule's is at its fitted limit
            "cause": cause.cell_cause(level.values()),
        }
        f = frag.get(key)
        if f is not None:
            row.update({
                "hs_limit": round(f["hs_limit"], 4),
                "hs_limit_low": round(f["hs_limit_low"], 4),
                "hs_limit_high": round(f["hs_limit_high"], 4),
                "at_highest_level": int(f["at_highest_level"]),
                "binding": f["binding"],
                "cause": f["cause"],
                "fit_a": f["fit"]["a"],
                "fit_b": f["fit"]["b"],
                "fit_median_hs": f["fit"]["median_hs"],
                "cases": f["cases"],
                "failures": f["failures"],
                "catastrophic": f["catastrophic"],
                "catastrophic_upper_95": f["catastrophic_upper_95"],
                "catastrophic_target": f["catastrophic_target"],
                "cases_for_catastrophic_target": f["cases_for_catastrophic_target"],
                "warning": f["warning"],
            })
        limits.append(row)
    lim_cols = ["variant", *varied, "tp", "heading_deg", "hs_limit", "hs_limit_low",
                "hs_limit_high", "bracket_low", "bracket_high", "hs_fail", "seeds",
                "failures_at_fail", "failure_share", "wilson_low", "wilson_high",
                "cases_at_limit", "failures_at_limit",
                "limit_failure_wilson_high", "levels_run", "tool_failures", "cause"]
    if fragile:
        lim_cols += ["at_highest_level", "binding", "fit_a", "fit_b", "fit_median_hs",
                     "cases", "failures", "catastrophic", "catastrophic_upper_95",
                     "catastrophic_target", "cases_for_catastrophic_target", "warning"]
    write_atomic(out / "limits.csv", _csv(limits, lim_cols))

    table = sc.load(campaign.scatter)
    variants, outside = _operability(campaign, table, limits)
    interval = None
    if frag:
        interval = _joint_interval(campaign, table, limits, frag, variants)
    tool_failures = sum(r["status"] in TOOL_FAILURES for r in records)
    core = next((r["summary"]["core"] for r in records
                 if isinstance(r.get("summary"), dict) and r["summary"].get("core")), None)
    op = {
        "campaign": campaign.name,
        "campaign_file": shown_path(campaign.path),
        "campaign_sha256": campaign.sha256,
        "operability_percent": variants[0]["operability_percent"],
        "operability_interval_percent": interval,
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
        "criteria_sources": {k: campaign.criteria.source_of(k)
                             for k in campaign.criteria.as_dict()},
        "criteria_doc": {k: _criterion_doc(CRITERIA[k]) for k in campaign.criteria.as_dict()},
        # the summary figure each criterion judged, over the cases that have a summary (it
        # depends on the summary: the touchdown's with the contact on, docs/operability.md)
        "criteria_read": _criteria_read(campaign, records),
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
        "cases_failed_note": "every case run, at every level (the bounds included)",
        "tool_failures": tool_failures,
    }
    if frag:
        op["cells"] = [
            {"variant": k[0], "tp": k[1], "heading_deg": k[2],
             **{x: y for x, y in f.items() if x != "draws"}}
            for k, f in sorted(frag.items())
        ]
        op["warnings"] = [f"variant {k[0]}, Tp {k[1]:g} s, heading {k[2]:g} deg: {f['warning']}"
                          for k, f in sorted(frag.items()) if f["warning"]]
    write_atomic(out / "operability.json", json.dumps(op, indent=1))
    return {"rows": rows, "limits": limits, "operability": op}


def _criterion_doc(c) -> str:
    bound = "at most" if c.bound == "max" else "at least"
    unit = ", a share" if c.fraction or not c.unit else (
        ", a count" if c.unit == "count" else " " + c.unit)
    return f"{c.meaning} ({bound}{unit})"


def _criteria_read(campaign: Campaign, records: list[dict]) -> dict[str, list[str]]:
    """Per criterion, the summary's figures it read (dotted paths), over the completed cases."""
    out: dict[str, set[str]] = {k: set() for k in campaign.criteria.as_dict()}
    for r in records:
        s = r.get("summary")
        if not isinstance(s, dict) or s.get("outcome") != "completed":
            continue
        for c, _ in campaign.criteria.items():
            out[c.name].add(".".join(c.reads(s)))
    return {k: sorted(v) for k, v in out.items()}


def _joint_interval(campaign: Campaign, table, limits: list[dict], frag: dict,
                    variants: list[dict]) -> list[float]:
    """The operability figure's interval (variant 0's, and each variant's under
    "operability_interval_percent"): the figure of every joint bootstrap draw (each cell's
    limit of that draw), then the same normal interval as the limits' (no log)."""
    import numpy as np

    from cableops import fragility as fr

    draws = campaign.pass_rule.bootstrap
    figures = np.zeros((len(campaign.variants), draws))
    for b in range(draws):
        rows = []
        for l in limits:
            key = (l["variant"], l["tp"], l["heading_deg"])
            f = frag.get(key)
            rows.append({**l, "hs_draw": float(f["draws"][b]) if f is not None else 0.0})
        vs, _ = _operability(dataclasses.replace(campaign, alpha=None), table, rows, "hs_draw")
        figures[:, b] = [v["operability_percent"] for v in vs]
    out = None
    for v, entry in zip(range(len(variants)), variants):
        lo, hi = fr.normal_interval(entry["operability_percent"], figures[v],
                                    campaign.pass_rule.confidence, log=False)
        iv = [max(0.0, min(lo, entry["operability_percent"])),
              min(100.0, max(hi, entry["operability_percent"]))]
        entry["operability_interval_percent"] = iv
        if v == 0:
            out = iv
    return out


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
