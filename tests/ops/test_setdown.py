"""The set-down on the published study's task (examples/operability/north-atlantic.toml: the
crane-top design, drives, the governor, contact), run by cablesim from the scenario cableops
writes for one case: once the box is set down and the ramp is over, C's six pulley cables are
commanded at least the set-down's floor (the allocation's lowest tension plus half
`control.setdown_margin`), and the cables carry tension but for a short real slack.

The case is one that the published study counted as failing slack_time_max: waves from 45
degrees, Tp 5.8 s, Hs 1.0 m, seed 1, 2.7 s of real slack after seating, when the set-down held
the six pulley cables' sum at the hold-down force and the allocation left single cables at its
lowest tension (540 N), which a drive through an elastic wire does not hold within its tension
error at sea."""

from __future__ import annotations

import csv
import json
import subprocess

from opsbase import CABLESIM, ROOT
from opsbase import cablesim  # noqa: F401  the autouse fixture

from cableops.campaign import Case, load

CAMPAIGN = ROOT / "examples/operability/north-atlantic.toml"
# cable.tension_min + control.allocation_margin of the crane-top design (its allocation's lowest)
LOWEST = 540.0
RAMP = 2.0  # control.setdown_ramp, the default


def run_case(tmp_path, case: Case) -> tuple[dict, list[dict]]:
    """The campaign's scenario of `case` run by cablesim: its summary and trajectory rows."""
    text = load(CAMPAIGN).scenario_toml(case)
    assert '"control.setdown_margin" = 1000.0' in text
    scenario = tmp_path / "case.toml"
    scenario.write_text(text)
    run = subprocess.run([str(CABLESIM), "run", "--scenario", str(scenario), "--out",
                          str(tmp_path / "out")], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    summary = json.loads((tmp_path / "out/summary.json").read_text())
    with open(tmp_path / "out/trajectory.csv") as f:
        return summary, list(csv.DictReader(f))


def test_the_set_down_keeps_every_pulley_cable_above_its_floor(tmp_path):
    summary, rows = run_case(tmp_path, Case(0, 5.8, 45.0, 1.0, 1))
    seated = summary["contact"]["seated_at"]
    assert seated is not None and summary["outcome"] == "completed", summary["outcome"]
    floor = LOWEST + 0.5 * 1000.0
    # set down from the first touch (contact.state 1), the ramp over RAMP later
    touched = next(float(r["time"]) for r in rows if float(r["contact.state"]) > 0)
    checked = 0
    for r in rows:
        if float(r["time"]) >= touched + RAMP:
            for i in range(7, 13):
                command = float(r[f"cable[{i}].tension_cmd"])
                assert command >= floor - 1e-6, (r["time"], i, command)
            checked += 1
    assert checked > 100
    # 2.7 s in the published study; the criterion is 1 s
    assert summary["slack"]["real_time"] <= 0.5, summary["slack"]


def test_a_touch_while_the_box_hovers_does_not_set_it_down_for_good(tmp_path):
    """Waves from 225 degrees, Tp 10.9 s, Hs 1.0 m, seed 5: in the first tenth of a second a
    corner of the hovering box meets the deck plane (touching, with no force). The set-down
    engages, and when the contact clears the box is given back to the law, since the task's set
    point is 2 m above the deck (a bounce keeps the box set down only while the set point aims
    it at the deck). It is seated only after the lowering, not at the start: with the bounce
    rule alone it stayed set down, fell onto the deck and was seated at 2.5 s, 0.55 m off its
    place."""
    summary, rows = run_case(tmp_path, Case(0, 10.9, 225.0, 1.0, 5))
    states = [(float(r["time"]), float(r["contact.state"])) for r in rows]
    assert any(s > 0 and t < 1.0 for t, s in states), "the early touch this test is about"
    hold = 60.0  # the campaign's [landing] hold
    assert summary["contact"]["seated_at"] > hold, summary["contact"]
    placement = summary["contact"]["placement"]
    assert placement["along_max"] < 0.025 and placement["across_max"] < 0.04, placement
