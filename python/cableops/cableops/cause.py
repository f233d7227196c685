"""The cause of a failed case and of a cell's limit: reach, drives or control
(docs/operability.md, "The cause of a failure").

Each case also runs `cablesim reach --scenario FILE --json` (no closed loop: the wrench the task's
moving set point needs against the twelve cables' reach and, drives on, the quasi-static drive
band; core/src/runner/reach_task.rs). Its figures over the judged phases label a failed case:

- **reach**: more than SHARE of the judged samples are out of the cables' reach, and at the worst
  of them the spreader's cables are short of more than SHORTFALL of its weight: no law can hold
  the set point there, whatever the drives;
- **drives**: not reach, and more than SHARE of the judged samples lie outside the drive band
  (line speed, torque or power beyond the drive's limits): within the cables' reach with ideal
  drives, beyond these drives;
- **control**: neither: the set point was within reach of the cables and of the drives' band, and
  the closed loop still failed (the law, its gains, the drives' inner loop and lag).

A passing case, a case without reach figures (a tool failure, a record from before this rule)
has no cause. A cell's limit takes the cause most of the failed seeds have at its lowest failing
Hs (ties: reach before drives before control).
"""

from __future__ import annotations

import json
import subprocess
from collections import Counter
from typing import Iterable

REACH, DRIVES, CONTROL = "reach", "drives", "control"
ORDER = (REACH, DRIVES, CONTROL)

SHARE = 0.01  # of the judged samples: out of reach, or outside the drive band
SHORTFALL = 0.25  # of the spreader's weight its cables cannot give, at the worst sample
# the phases judged (all of the task's: a case fails on control lost in any of them)
PHASES = ("hover", "lowering", "touchdown", "seated")


def reach_figures(cablesim: str, scenario: str, timeout: float) -> dict | None:
    """`cablesim reach --json` on a case's scenario, kept to what the rule reads: per phase and
    for the judged phases, the share out of reach, the spreader's shortfall, the least margin,
    the share outside the drive band and the binding cables. None when it does not answer."""
    try:
        proc = subprocess.run([cablesim, "reach", "--scenario", scenario, "--json"],
                              stdin=subprocess.DEVNULL, capture_output=True, text=True,
                              timeout=timeout)
        if proc.returncode != 0:
            return {"error": proc.stderr.strip()[-500:]}
        full = json.loads(proc.stdout)
    except (OSError, ValueError, subprocess.TimeoutExpired) as e:
        return {"error": str(e)[-500:]}

    def brief(p: dict) -> dict:
        w, d = p["wrench"], p.get("drives")
        return {
            "samples": p["samples"],
            "infeasible_share": w["infeasible_share"],
            "first_infeasible": w["first_infeasible"],
            "least_margin": w["least_margin"],
            "spreader_shortfall_max": w["spreader_shortfall_max"],
            "binding": [f"{b['cable']} {b['limit']}" for b in w["binding"][:4]],
            "drive_infeasible_share": None if d is None else d["infeasible_share"],
            "drive_binding": None if d is None else [f"{b['cable']} {b['limit']}"
                                                     for b in d["binding"][:4]],
        }

    return {"phases": {p["name"]: brief(p) for p in full["phases"]},
            "seconds": full.get("compute_seconds")}


def judged(figures: dict, phases: Iterable[str] = PHASES) -> dict | None:
    """The reach figures summed over `phases`: samples, the shares out of reach and outside the
    drive band, the largest shortfall."""
    rows = [figures["phases"][p] for p in phases if p in figures.get("phases", {})]
    rows = [r for r in rows if r["samples"] > 0]
    n = sum(r["samples"] for r in rows)
    if n == 0:
        return None
    drive = [r["drive_infeasible_share"] for r in rows]
    return {
        "samples": n,
        "infeasible_share": sum(r["infeasible_share"] * r["samples"] for r in rows) / n,
        "spreader_shortfall_max": max(r["spreader_shortfall_max"] for r in rows),
        "drive_infeasible_share": None if any(d is None for d in drive)
        else sum(d * r["samples"] for d, r in zip(drive, rows)) / n,
    }


def label(figures: dict | None, phases: Iterable[str] = PHASES) -> str | None:
    """The cause the reach figures give a failed case (None without figures)."""
    if not figures or "phases" not in figures:
        return None
    j = judged(figures, phases)
    if j is None:
        return None
    if j["infeasible_share"] > SHARE and j["spreader_shortfall_max"] > SHORTFALL:
        return REACH
    if (j["drive_infeasible_share"] or 0.0) > SHARE:
        return DRIVES
    return CONTROL


def case_cause(record: dict) -> str | None:
    """A case's cause: None when it passed or has no reach figures, or when the tool failed."""
    if record.get("verdict") != "fail" or record.get("status") not in ("completed", "control_lost"):
        return None
    return label(record.get("reach"))


def cell_cause(records: Iterable[dict]) -> str | None:
    """A cell's limit's cause from the seeds at its lowest failing Hs: the most common cause of
    the failed ones (ties in ORDER); None when none has one."""
    counts = Counter(c for c in map(case_cause, records) if c is not None)
    if not counts:
        return None
    top = max(counts.values())
    return next(c for c in ORDER if counts.get(c) == top)


def label_case(record: dict) -> str | None:
    """The cause cases.csv shows for a case (results.py): [`case_cause`]."""
    return case_cause(record)


def label_cell(records: Iterable[dict], cell: dict) -> str | None:
    """The fragility rule's cell cause: that of the failed cases at the lowest level at or above
    the fitted limit `cell["hs_limit"]` where a case failed with a cause (the highest failing
    level when none lies above it); None when no failed case has one."""
    records = list(records)
    limit = cell.get("hs_limit")
    failing = sorted({r["case"]["hs"] for r in records if case_cause(r) is not None})
    if not failing:
        return None
    above = [hs for hs in failing if limit is None or hs >= limit - 1e-9]
    hs = above[0] if above else failing[-1]
    return cell_cause(r for r in records if r["case"]["hs"] == hs)
