"""The cause rule (cableops/cause.py, docs/operability.md "The cause of a failure"): a cell
limited by the cables' reach is labelled reach and one limited by its drives drives, both run
through cableops and cablesim (cablesim run for the verdict, cablesim reach for the cause)."""

from __future__ import annotations

import csv
import json
import subprocess
from pathlib import Path

from cableops import cause

from opsbase import CABLEOPS, ROOT
from opsbase import cablesim  # noqa: F401  the autouse fixture

# the study's robot and task (examples/operability/north-atlantic.toml), short
CAMPAIGN = """name = "{name}"
preset = "{preset}"
duration = {duration}
output_interval = 0.1
timeout = 300
tp = [{tp}]
headings = [{heading}]
seeds = [1]

[hs]
grid = [{hs}]

[params]
{params}

[receiver]
north = 0.0
east = 30.0
heading = 0.0
deck = [0.0, -8.0, -8.0]

[landing]
height = 2.0
hold = {hold}
speed = 0.2

[criteria]
effector_error_max = 0.05
effector_error_along_max = 0.025
effector_error_across_max = 0.040
winch_limit_time_max = 1.0

# one level: the every-seed rule (the fragility rule needs two); the cause does not depend on it
[pass_rule]
rule = "every-seed"
"""


def run_cell(tmp_path: Path, name: str, **kw) -> tuple[dict, dict, dict]:
    p = tmp_path / f"{name}.toml"
    p.write_text(CAMPAIGN.format(name=name, preset=ROOT / "fixtures/container.toml", **kw))
    out = tmp_path / name
    run = subprocess.run([str(CABLEOPS), "run", str(p), "--out", str(out), "--workers", "1"],
                         capture_output=True, text=True, timeout=240)
    assert run.returncode == 0, run.stderr
    with open(out / "cases.csv") as f:
        (case,) = list(csv.DictReader(f))
    with open(out / "limits.csv") as f:
        (cell,) = list(csv.DictReader(f))
    (record,) = [json.loads(r.read_text()) for r in (out / "cases").glob("*.json")]
    return case, cell, record


def test_a_reach_limited_cell_is_labelled_reach_and_a_drive_limited_one_drives(tmp_path):
    # beam seas from starboard at Hs 2 m, ideal drives: the set point's wrench leaves the cables'
    # reach (the spreader's cables slack) and the load is lost by metres
    case, cell, record = run_cell(tmp_path, "reach", duration=40.0, tp=10.9, heading=90, hs=2.0,
                                  hold=20.0, params='"winch.model" = 0')
    assert case["verdict"] == "fail", case
    j = cause.judged(record["reach"])
    assert j["infeasible_share"] > cause.SHARE and j["spreader_shortfall_max"] > cause.SHORTFALL
    assert j["drive_infeasible_share"] is None
    assert case["cause"] == cause.REACH and cell["cause"] == cause.REACH, (case, cell)

    # a calm sea and drives whose line speed limit (0.15 m/s) is below the lowering's 0.195 m/s:
    # within the cables' reach everywhere, out of the drive band while lowering, at the limit
    case, cell, record = run_cell(tmp_path, "drives", duration=30.0, tp=8.4, heading=90, hs=0.01,
                                  hold=5.0, params='"winch.speed_max" = 0.15')
    assert case["verdict"] == "fail" and float(case["winch_limit_time"]) > 1.0, case
    j = cause.judged(record["reach"])
    assert j["infeasible_share"] == 0.0 and j["drive_infeasible_share"] > cause.SHARE, j
    assert record["reach"]["phases"]["lowering"]["drive_binding"], record["reach"]
    assert case["cause"] == cause.DRIVES and cell["cause"] == cause.DRIVES, (case, cell)


def test_a_passing_case_and_a_tool_failure_have_no_cause():
    figures = {"phases": {"hover": {"samples": 10, "infeasible_share": 0.5,
                                    "spreader_shortfall_max": 0.9,
                                    "drive_infeasible_share": None}}}
    assert cause.case_cause({"verdict": "pass", "status": "completed", "reach": figures}) is None
    assert cause.case_cause({"verdict": "fail", "status": "timeout", "reach": figures}) is None
    assert cause.case_cause({"verdict": "fail", "status": "control_lost",
                             "reach": figures}) == cause.REACH
    # a failed case within reach and band: the closed loop's
    figures["phases"]["hover"].update(infeasible_share=0.0, drive_infeasible_share=0.0)
    assert cause.case_cause({"verdict": "fail", "status": "completed",
                             "reach": figures}) == cause.CONTROL
