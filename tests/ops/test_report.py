"""The HTML report (cableops.report) of real campaigns of the real cablesim, rendered by headless
Chromium (installed by scripts/chromium.sh when missing): self-contained, no console error,
every figure an inline SVG, the red banner of tool failures."""

from __future__ import annotations

import csv
import json
import re
import shutil
import struct
import subprocess
import tempfile
from pathlib import Path

import pytest

from cableops import report

from opsbase import CABLEOPS, CABLESIM, CONTROLLER, ROOT
from opsbase import cablesim  # noqa: F401  the autouse fixture

# 2 Tp x 2 headings x 2 seeds x 2 winch power limits, 10 s cases, a bisection to 1 m. The
# paper's law with its exact allocation and no spreader lean loses control in rough seas, so
# the limits fall inside the bracket.
CAMPAIGN = """name = "report"
duration = 10.0
output_interval = 0.1
tp = [8.0, 11.0]
headings = [0, 90]
seeds = [1, 2]

[hs]
min = 0.5
max = 6.0
tolerance = 1.0

[criteria]
effector_error_max = 0.05
slack_time_max = 0.5
""" + CONTROLLER
VARY = '[vary]\n"winch.power_max" = [50000.0, 100000.0]\n'

FIGURES = ["fig-scatter", "fig-limits", "fig-operability"]
TABLES = ["summary", "operability", "criteria", "preset"]
# what Chromium prints on stderr for a console message (console.error is logged at INFO, like
# console.log: `[pid:tid:MMDD/HHMMSS.us:INFO:CONSOLE:1] "x", source: file:///... (1)`; older
# builds wrote CONSOLE(1)), an uncaught exception, a failed load. The report has no script, so
# any console message at all is an error: a load its Content-Security-Policy blocked, say.
CONSOLE_ERROR = re.compile(r":CONSOLE[:(]|Uncaught|Failed to load")
EXTERNAL = [
    re.compile(r"""\b(src|href)\s*=\s*["']?\s*(https?:)?//""", re.I),
    re.compile(r"@import", re.I),
    re.compile(r"url\(\s*['\"]?\s*(https?:)?//", re.I),
    re.compile(r"<script[^>]*\bsrc\s*=", re.I),
    re.compile(r"<link\b", re.I),
    re.compile(r"""\bsrc\s*=\s*["']?(?!data:)""", re.I),  # nothing loaded, local files neither
]


@pytest.fixture(scope="session")
def chromium() -> str:
    """Chromium's path: scripts/chromium.sh installs it when missing (the test fails, never
    skips, when it cannot)."""
    proc = subprocess.run(["bash", str(ROOT / "scripts/chromium.sh")], capture_output=True,
                          text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    path = proc.stdout.strip().splitlines()[-1]
    assert Path(path).is_file(), proc.stdout
    return path


def run_campaign(tmp: Path, body: str, *extra) -> Path:
    (tmp / "c.toml").write_text(body)
    out = tmp / "out"
    run = subprocess.run([str(CABLEOPS), "run", str(tmp / "c.toml"), "--out", str(out),
                          "--workers", "2", *map(str, extra)],
                         capture_output=True, text=True, timeout=240)
    assert run.returncode == 0, run.stderr
    return out


@pytest.fixture(scope="module")
def campaign(tmp_path_factory) -> Path:
    """A real campaign's DIR (variants of winch.power_max), shared by the tests of the module:
    copy it before changing it."""
    return run_campaign(tmp_path_factory.mktemp("campaign"), CAMPAIGN + VARY)


def chrome(chromium: str, page: Path, *args: str) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory(prefix="chromium-profile-") as profile:
        return subprocess.run(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr",
             "--v=0", "--virtual-time-budget=5000", f"--user-data-dir={profile}", *args,
             page.resolve().as_uri()],
            capture_output=True, text=True, timeout=120,
        )


def console_errors(stderr: str) -> list[str]:
    return [l for l in stderr.splitlines() if CONSOLE_ERROR.search(l)]


def render(chromium: str, page: Path) -> str:
    """The DOM of the page after Chromium rendered it; fails on any console error."""
    proc = chrome(chromium, page, "--dump-dom")
    assert proc.returncode == 0, proc.stderr
    assert console_errors(proc.stderr) == [], proc.stderr
    assert "</html>" in proc.stdout, proc.stdout[-2000:]
    return proc.stdout


def screenshot(chromium: str, page: Path) -> Path:
    png = page.with_name("report.png")
    proc = chrome(chromium, page, f"--screenshot={png}", "--window-size=1280,4000")
    assert proc.returncode == 0, proc.stderr
    assert console_errors(proc.stderr) == [], proc.stderr
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 50_000
    assert struct.unpack(">II", data[16:24]) == (1280, 4000)
    return png


def element(dom: str, tag: str, id_: str) -> str | None:
    m = re.search(rf'<{tag}\b[^>]*\bid="{re.escape(id_)}"[^>]*>(.*?)</{tag}>', dom, re.S)
    return m.group(1) if m else None


def check_self_contained(text: str) -> None:
    for pattern in EXTERNAL:
        m = pattern.search(text)
        assert m is None, (pattern.pattern, text[max(0, m.start() - 200):m.end() + 200])


def check_figures(dom: str, ids: list[str]) -> None:
    for id_ in ids:
        inner = element(dom, "figure", id_)
        assert inner is not None, f"no figure {id_}"
        assert "<svg" in inner and "<figcaption>" in inner, id_
    for id_ in TABLES:
        assert element(dom, "table", id_) is not None, f"no table {id_}"


def copy_of(out: Path, tmp: Path) -> Path:
    copy = tmp / "copy"
    shutil.copytree(out, copy, ignore=shutil.ignore_patterns("cases", "report*"))
    return copy


def edit_json(path: Path, change) -> None:
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data, indent=1))


def test_chromium_reports_console_errors_and_blocked_loads_so_the_check_can_fail(chromium,
                                                                                tmp_path):
    pages = {
        "console": '<script>console.error("x")</script>',
        "uncaught": "<script>undefined_function()</script>",
        # an image from outside, under the report's own Content-Security-Policy
        "external": f'<meta http-equiv="Content-Security-Policy" content="{report.CSP}">'
                    '<img src="http://example.invalid/x.png">',
        "clean": "<p>nothing to say</p>",
    }
    found = {}
    for name, body in pages.items():
        page = tmp_path / f"{name}.html"
        page.write_text(f"<!DOCTYPE html><html><head></head><body>{body}</body></html>")
        proc = chrome(chromium, page, "--dump-dom")
        assert proc.returncode == 0, proc.stderr
        found[name] = console_errors(proc.stderr)
    assert any('"x"' in l for l in found["console"]), found
    assert any("Uncaught ReferenceError" in l for l in found["uncaught"]), found
    assert any("Content Security Policy" in l for l in found["external"]), found
    assert found["clean"] == [], found


def test_the_report_of_a_real_campaign_is_self_contained_and_renders_cleanly(campaign, chromium):
    page = report.write(campaign)
    assert page == campaign / "report.html"
    text = page.read_text()
    check_self_contained(text)
    assert text.count("<svg") == len(FIGURES) + 1  # and fig-power: the campaign varies the power
    dom = render(chromium, page)
    check_figures(dom, [*FIGURES, "fig-power"])
    assert 'id="tool-failures"' not in dom
    assert "fig-convergence" not in dom  # no convergence.json
    op = json.loads((campaign / "operability.json").read_text())
    # one figure to sign: the headline is operability.json's, with its interval
    assert op["pass_rule"]["name"] == "fragility"
    assert element(dom, "b", "headline-figure") == f"{op['operability_percent']:.1f} %"
    lo, hi = op["operability_interval_percent"]
    assert lo <= op["operability_percent"] <= hi
    assert element(dom, "span", "headline-interval") == f"{lo:.1f}-{hi:.1f} %"
    # every cell shows its binding criterion (or that none failed) and its cause's column
    frag = element(dom, "table", "fragility")
    assert frag is not None
    frag_rows = re.findall(r"<tr>(.*?)</tr>", frag, re.S)[1:]
    assert len(frag_rows) == len(op["cells"]) == 8
    for row, cell in zip(frag_rows, op["cells"]):
        shown = cell["binding"] or "none failed"
        assert f"<td>{shown}</td>" in row, row
        assert "<td>not labelled</td>" in row or f"<td>{cell['cause']}</td>" in row
    # the scatter diagram draws each cell's cause, and its caption says how
    scatter = element(dom, "figure", "fig-scatter")
    assert scatter is not None and "<svg" in scatter
    for shape in ("square: reach", "triangle: the drives", "circle: control", "cross: not labelled"):
        assert shape in scatter, shape
    # criteria without a source say so
    crit = element(dom, "table", "criteria")
    assert crit.count("no source") == len(op["criteria"]), crit
    summary = element(dom, "table", "summary")
    assert f"<td>{op['cases']}</td>" in summary
    ops = element(dom, "table", "operability")
    for v in op["variants"]:
        assert f"{v['operability_percent']:.1f} %" in ops
    assert "effector_error_max" in element(dom, "table", "criteria")
    with open(campaign / "limits.csv") as f:
        cells = list(csv.DictReader(f))
    assert len(re.findall(r"<tr>", element(dom, "table", "limits"))) == len(cells) + 1
    screenshot(chromium, page)


def enrich(op: dict) -> None:
    """Every key the campaign may record (the other engineer's new outputs)."""
    op["tool_failures"] = 0
    op["campaign_sha256"] = "ab" * 32
    op["core"] = {"version": "9.8.7", "guid": "{01234567-89ab-cdef-0123-456789abcdef}"}
    op["judged_in"] = "receiver deck <frame>"
    op["pass_rule"] = {"name": "quantile", "quantile": 0.9, "confidence": 0.95,
                       "source": "DNV-ST-N001 & co"}
    op["alpha"] = {"mode": "dnv-st-n001", "operation_period": 12, "forecast": "level B",
                   "source": "DNV-ST-N001 table 4-3"}
    op["criteria"] = {"effector_error_max": 0.05, "slack_time_max": 0.5}
    op["criteria_doc"] = {k: f"unit and meaning of {k}" for k in op["criteria"]}
    op["preset"] = {"path": "fixtures/container.toml", "sha256": "cd" * 32,
                    "params": {f"param.number_{i}": i * 1.5 for i in range(120)}}
    for v in op["variants"]:
        v["operability_alpha_percent"] = 0.8 * v["operability_percent"]
        v["by_heading_alpha_percent"] = {k: 0.8 * x for k, x in v["by_heading_percent"].items()}
        best = max(v["by_heading_percent"], key=v["by_heading_percent"].get)
        v["best_heading"] = float(best)
        v["best_heading_alpha_percent"] = 0.8 * v["best_heading_percent"]


CONVERGENCE = {
    "version": 2,
    "tolerance": 0.25,
    "seed_counts": [3, 5, 10],
    "cells": [{"variant": 0, "tp": 11.0, "heading": h} for h in (90.0, 270.0, 0.0, 180.0)],
    "runs": [
        {"cell": {"variant": 0, "tp": 11.0, "heading": h}, "seeds": n,
         "hs_limit": 2.0 + 0.1 * n - 0.001 * h, "hs_limit_low": 1.8 + 0.1 * n - 0.001 * h,
         "hs_limit_high": 2.3 + 0.1 * n - 0.001 * h, "cases": 10 * n}
        for h in (90.0, 270.0, 0.0, 180.0) for n in (3, 5, 10)
    ],
    "reference": {"seeds": 10},
    "chosen": {"seeds": 5},
    "rule": "the fewest seeds within the tolerance on every one of the hardest cells",
}


def test_every_key_a_campaign_may_record_is_shown(campaign, chromium, tmp_path):
    out = copy_of(campaign, tmp_path)
    edit_json(out / "operability.json", enrich)
    with open(out / "limits.csv") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        limit = float(r["hs_limit"] or 0.0)
        r["hs_limit_low"], r["hs_limit_high"] = f"{max(limit - 0.4, 0):g}", f"{limit + 0.6:g}"
    with open(out / "limits.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    (out / "convergence.json").write_text(json.dumps(CONVERGENCE))
    page = report.write(out)
    text = page.read_text()
    check_self_contained(text)
    dom = render(chromium, page)
    check_figures(dom, [*FIGURES, "fig-power", "fig-convergence-seeds"])
    assert "fig-convergence-duration" not in dom  # the case length is the task's
    assert 'id="tool-failures"' not in dom  # 0 recorded
    summary = element(dom, "table", "summary")
    for shown in ["ab" * 32, "9.8.7", "{01234567-89ab-cdef-0123-456789abcdef}",
                  "receiver deck &lt;frame&gt;", "quantile", "0.95", "DNV-ST-N001 &amp; co"]:
        assert shown in summary, shown
    assert "not recorded" not in summary
    ops = element(dom, "table", "operability")
    v0 = json.loads((out / "operability.json").read_text())["variants"][0]
    assert f"{v0['operability_alpha_percent']:.1f} %" in ops
    assert "dnv-st-n001" in dom and "level B" in dom
    assert "unit and meaning of effector_error_max" in element(dom, "table", "criteria")
    preset = element(dom, "table", "preset")
    assert preset.count("param.number_") == 120 and "cd" * 32 in dom
    screenshot(chromium, page)


def test_a_campaign_that_recorded_none_of_the_new_keys_reports_them_as_not_recorded(
        campaign, chromium, tmp_path):
    out = copy_of(campaign, tmp_path)
    optional = ["tool_failures", "campaign_sha256", "core", "judged_in", "pass_rule", "alpha",
                "criteria_doc", "preset"]
    edit_json(out / "operability.json", lambda op: [op.pop(k, None) for k in optional])
    page = report.write(out)
    dom = render(chromium, page)
    check_figures(dom, [*FIGURES, "fig-power"])
    summary = element(dom, "table", "summary")
    assert summary.count("not recorded") >= 5
    assert "not recorded" in element(dom, "table", "preset")


def test_tool_failures_raise_the_red_banner_with_their_count(chromium, tmp_path):
    wrapper = tmp_path / "cablesim"
    wrapper.write_text(
        "#!/bin/sh\n"
        "# dies by SIGKILL on both seeds of Hs 6 m at Tp 8 s, 0 deg; the real cablesim otherwise\n"
        "if grep -q '^name = \".*-tp8-h0-hs6-s' \"$3\"; then kill -KILL $$; fi\n"
        f"exec {CABLESIM} \"$@\"\n")
    wrapper.chmod(0o755)
    out = run_campaign(tmp_path, CAMPAIGN, "--cablesim", wrapper)
    with open(out / "cases.csv") as f:
        crashed = [r for r in csv.DictReader(f) if r["status"] == "crashed"]
    # every seed run at Hs 6 m of that cell: the bound's 2, and the fragility rule's top-up to
    # 10 seeds there (the level lies within two bisection steps of the cell's limit)
    assert len(crashed) >= 2 and {(r["tp"], r["heading_deg"], r["hs"]) for r in crashed} == {
        ("8.0", "0.0", "6.0")}, crashed
    page = report.write(out)
    dom = render(chromium, page)
    body = dom[dom.index("<body>") + len("<body>"):].lstrip()
    assert body.startswith('<div id="tool-failures" class="alert">'), body[:300]
    banner = element(dom, "div", "tool-failures")
    assert (f"{len(crashed)} cases ended in a tool failure (crashed, timeout or error); they "
            "count as failures of the robot") in banner
    check_figures(dom, FIGURES)
    screenshot(chromium, page)
    # operability.json's count, when recorded, is the one shown
    edit_json(out / "operability.json", lambda op: op.update(tool_failures=3))
    assert "3 cases ended in a tool failure" in element(render(chromium, report.write(out)),
                                                        "div", "tool-failures")
    edit_json(out / "operability.json", lambda op: op.update(tool_failures=0))
    assert 'id="tool-failures"' not in report.write(out).read_text()
