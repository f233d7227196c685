"""The published North Atlantic study (docs/studies/north-atlantic/) against the code that ships:
one of its cells run again at the study's real settings (the crane-top design, drives, the
governor, contact and set-down, the fragility rule at its default sampling) gives the published
limit within one bisection step and the published binding criterion and cause; the published
reports render in headless Chromium with their headline, its interval, the cause map and the
sizing curves."""

from __future__ import annotations

import csv
import json
import re
import subprocess

from opsbase import CABLEOPS, ROOT
from opsbase import cablesim  # noqa: F401  the autouse fixture
from test_report import chromium, element, render  # noqa: F401  the fixture

STUDY = ROOT / "docs/studies/north-atlantic"
SIZING = ROOT / "docs/studies/sizing"
CAMPAIGN = ROOT / "examples/operability/north-atlantic.toml"
# the cell run again: the best heading's, at the period that carries most of the table
CELL = (8.4, 180.0)


def published_cell() -> dict:
    with open(STUDY / "limits.csv") as f:
        rows = [r for r in csv.DictReader(f)
                if (float(r["tp"]), float(r["heading_deg"])) == CELL]
    assert len(rows) == 1, rows
    return rows[0]


def test_a_published_cell_run_again_gives_its_limit_and_its_binding_cause(tmp_path):
    cell = published_cell()
    campaign = tmp_path / "cell.toml"
    campaign.write_text(f'base = "{CAMPAIGN}"\nname = "cell"\ntp = [{CELL[0]}]\n'
                        f"headings = [{CELL[1]}]\n")
    run = subprocess.run([str(CABLEOPS), "run", str(campaign), "--out", str(tmp_path / "out"),
                          "--workers", "2"], capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "out" / "limits.csv") as f:
        (mine,) = list(csv.DictReader(f))
    step = 0.25  # the study's [hs] tolerance, its bisection step
    assert abs(float(mine["hs_limit"]) - float(cell["hs_limit"])) <= step, (mine, cell)
    assert mine["binding"] == cell["binding"], (mine["binding"], cell["binding"])
    assert mine["cause"] == cell["cause"], (mine["cause"], cell["cause"])


def test_the_published_reports_render_with_their_figure_interval_causes_and_curves(
        chromium):  # noqa: F811  the fixture imported above
    op = json.loads((STUDY / "operability.json").read_text())
    dom = render(chromium, STUDY / "report.html")
    assert element(dom, "b", "headline-figure") == f"{op['operability_percent']:.1f} %"
    lo, hi = op["operability_interval_percent"]
    assert element(dom, "span", "headline-interval") == f"{lo:.1f}-{hi:.1f} %"
    # the cause map: the scatter diagram marks each cell's limit by its cause
    scatter = element(dom, "figure", "fig-scatter")
    assert scatter is not None and "<svg" in scatter
    causes = {c.get("cause") for c in op["cells"]}
    for cause in causes:
        assert f"cause: {cause or 'not labelled'}" in scatter, cause
    # the README quotes the same figure
    readme = (STUDY / "README.md").read_text()
    assert f"{op['operability_percent']:.1f} %" in readme
    # the sizing curves: operability against the power per winch and against the frame spread
    for name, fig, points in (("winch-power", "fig-power", 4), ("frame-spread", "fig-axis-0", 3)):
        page = SIZING / name / "report.html"
        sized = json.loads((SIZING / name / "operability.json").read_text())
        assert len(sized["variants"]) == points, name
        dom = render(chromium, page)
        inner = element(dom, "figure", fig)
        assert inner is not None and "<svg" in inner, (name, fig)
        # the design's variant is the study: the same figure
        design = [v for v in sized["variants"]
                  if v["params"].get("winch.power_max") == 100000.0
                  or (v.get("axes") or {}).get("spread") == 1.25]
        assert len(design) == 1, name
        assert design[0]["operability_percent"] == op["variants"][0]["operability_percent"]
        assert re.search(r"operability", inner), name
