"""DIR/report.html: a self-contained report of a finished campaign, to forward to a marine
warranty surveyor.

`write(out)` reads DIR/operability.json, DIR/limits.csv, DIR/cases.csv (and
DIR/convergence.json when it exists) and writes DIR/report.html: the summary of the campaign,
the scatter diagram coloured by pass/fail, the limiting Hs, the operability per heading and
variant, the winch power study, the convergence study, the criteria, the robot's preset and the
limits per cell. The figures are inline SVG (matplotlib, text as paths), the style is one inline
<style>: the file references nothing outside itself. Every key that a campaign may not record
is shown as "not recorded".
"""

from __future__ import annotations

import csv
import html
import io
import json
import math
import re
from collections import Counter
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap  # noqa: E402

from cableops import scatter as sc  # noqa: E402
from cableops.case import write_atomic  # noqa: E402

TOOL_FAILURES = ("crashed", "timeout", "error")
# the columns of cases.csv and limits.csv read as text (a case id may look like a number)
TEXT_COLUMNS = {"id", "status", "verdict", "why"}
POWER = "winch.power_max"
# nothing outside the file may load: a browser blocks it (and says so on its console)
CSP = "default-src 'none'; style-src 'unsafe-inline'; img-src data:"
NOT_RECORDED = '<span class="nr">not recorded</span>'
# red (no heading passes) to green (every heading passes)
PASS_CMAP = LinearSegmentedColormap.from_list("pass", ["#d7301f", "#fdd49e", "#1a9850"])
STYLE = """
body { font-family: Helvetica, Arial, sans-serif; color: #1b1b1b; margin: 0 auto;
       max-width: 1180px; padding: 1.5em 2em 4em; line-height: 1.4; font-size: 15px; }
h1 { font-size: 1.7em; margin: 0.3em 0 0.1em; }
h2 { font-size: 1.25em; margin: 1.8em 0 0.5em; padding-bottom: 0.2em;
     border-bottom: 2px solid #2b5d8a; color: #1f4566; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.4em; }
p.sub { margin: 0 0 1em; color: #555; }
.alert { background: #b71c1c; color: #fff; font-weight: bold; padding: 0.8em 1.1em;
         border-radius: 4px; margin: 0.5em 0 1em; font-size: 1.05em; }
.warn { background: #fff3cd; border: 1px solid #d9a400; padding: 0.6em 1em; margin: 0.5em 0 1em; }
p.headline { font-size: 1.3em; margin: 0.6em 0; }
.nosource { color: #b71c1c; font-style: italic; }
table { border-collapse: collapse; margin: 0.4em 0 1em; font-size: 0.92em; }
th, td { border: 1px solid #c9d1d9; padding: 0.25em 0.6em; text-align: left;
         vertical-align: top; }
th { background: #eef2f6; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
table.kv th { width: 15em; }
table.kv td { overflow-wrap: anywhere; }
table#preset td.name { border-left: 2px solid #8fa3b8; }
tr.best td { font-weight: bold; }
.nr { color: #888; font-style: italic; }
figure { margin: 1em 0 1.5em; padding: 0.6em; border: 1px solid #dde3e9; background: #fff; }
figure svg { display: block; width: 100%; height: auto; }
figure.narrow svg { max-width: 760px; margin: 0 auto; }
figcaption { font-size: 0.9em; color: #333; margin-top: 0.4em; }
details { margin: 0.5em 0 1em; }
summary { cursor: pointer; font-weight: bold; color: #1f4566; }
code { font-size: 0.95em; }
footer { margin-top: 3em; font-size: 0.85em; color: #666; }
@media print { body { max-width: none; padding: 0; } figure, table { break-inside: avoid; } }
"""


@dataclass
class Data:
    """What the report reads from DIR."""

    out: Path
    op: dict
    limits: list[dict]  # limits.csv, numbers as floats (None when empty)
    cases: list[dict]  # cases.csv, the same
    convergence: dict | None

    def variant(self, v: int) -> dict:
        return next((x for x in self.op.get("variants", []) if x.get("variant") == v), {})

    def limits_of(self, v: int = 0) -> list[dict]:
        return [l for l in self.limits if l.get("variant") == v]

    def headings(self, v: int = 0) -> list[float]:
        return sorted({l["heading_deg"] for l in self.limits_of(v)})


# ------------------------------------------------------------------------------------- input


def _value(column: str, s: str | None):
    """A CSV field: None when empty, a float when it is a number, else the text."""
    if s is None or s == "":
        return None
    if column in TEXT_COLUMNS:
        return s
    try:
        return float(s)
    except ValueError:
        return s


def _read_csv(path: Path) -> list[dict]:
    if not path.is_file():
        return []
    with open(path, newline="") as f:
        return [{k: _value(k, v) for k, v in row.items()} for row in csv.DictReader(f)]


def load(out: Path) -> Data:
    out = Path(out)
    op = json.loads((out / "operability.json").read_text())
    conv = out / "convergence.json"
    return Data(
        out=out,
        op=op,
        limits=_read_csv(out / "limits.csv"),
        cases=_read_csv(out / "cases.csv"),
        convergence=json.loads(conv.read_text()) if conv.is_file() else None,
    )


def tool_failures(data: Data) -> int:
    """operability.json's tool_failures, else the cases that crashed, timed out or erred."""
    n = data.op.get("tool_failures")
    if n is not None:
        return int(n)
    return sum(r.get("status") in TOOL_FAILURES for r in data.cases)


def load_scatter(op: dict) -> sc.Scatter | None:
    """The scatter table of operability.json's scatter.source (the package's own table for a
    cableops/data/ path, or when the recorded path is gone but names it)."""
    source = (op.get("scatter") or {}).get("source")
    if not source or source.startswith("cableops/data/"):
        return sc.load(None)
    if Path(source).is_file():
        return sc.load(source)
    if Path(source).name == sc.IACS_REC34:
        return sc.load(None)
    return None


# ---------------------------------------------------------------------------------- html bits


def esc(x) -> str:
    return html.escape(str(x), quote=True)


def fmt(x, digits: int = 4) -> str:
    """A value as escaped text: numbers to `digits` significant figures, None as not recorded."""
    if x is None:
        return NOT_RECORDED
    if isinstance(x, bool):
        return esc("true" if x else "false")
    if isinstance(x, float):
        if math.isnan(x):
            return NOT_RECORDED
        if x == int(x) and abs(x) < 1e15:
            return esc(f"{int(x)}")
        return esc(f"{x:.{digits}g}")
    if isinstance(x, dict):
        return esc("; ".join(f"{k}: {_plain(v)}" for k, v in x.items())) or NOT_RECORDED
    if isinstance(x, list):
        return esc(", ".join(_plain(v) for v in x))
    return esc(x)


def _plain(x) -> str:
    if isinstance(x, dict):
        return "{" + ", ".join(f"{k}: {_plain(v)}" for k, v in x.items()) + "}"
    if isinstance(x, list):
        return "[" + ", ".join(_plain(v) for v in x) + "]"
    if isinstance(x, float):
        return f"{x:.6g}"
    return "not recorded" if x is None else str(x)


def code(x) -> str:
    return NOT_RECORDED if x is None else f"<code>{esc(x)}</code>"


def pct(x) -> str:
    return NOT_RECORDED if x is None else esc(f"{x:.1f} %")


def kv_table(rows: list[tuple[str, str]], id_: str | None = None) -> str:
    """A two-column table; the values are HTML already."""
    attr = f' id="{id_}"' if id_ else ""
    body = "".join(f"<tr><th>{esc(k)}</th><td>{v}</td></tr>" for k, v in rows)
    return f'<table class="kv"{attr}>{body}</table>'


def table(header: list[str], rows: list[list[str]], id_: str | None = None,
          num: set[int] = frozenset()) -> str:
    """A table: the header is text, the cells HTML; the columns in `num` align right."""
    attr = f' id="{id_}"' if id_ else ""
    cls = lambda i: ' class="num"' if i in num else ""  # noqa: E731
    head = "".join(f"<th{cls(i)}>{esc(h)}</th>" for i, h in enumerate(header))
    body = "".join(
        "<tr>" + "".join(f"<td{cls(i)}>{c}</td>" for i, c in enumerate(r)) + "</tr>"
        for r in rows
    )
    return f"<table{attr}><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def svg(fig, prefix: str) -> str:
    """A matplotlib figure as inline SVG: text as paths, no prolog, no namespaces (an inline
    <svg> needs none), its ids prefixed so that several figures can share the page."""
    buf = io.StringIO()
    meta = {"Date": None, "Creator": None, "Format": None, "Type": None}
    with matplotlib.rc_context({"svg.fonttype": "path", "svg.hashsalt": prefix}):
        fig.savefig(buf, format="svg", metadata=meta, bbox_inches="tight")
    plt.close(fig)
    text = buf.getvalue()
    text = text[text.index("<svg"):]
    text = re.sub(r'\s(width|height)="[^"]*pt"', "", text, count=2)
    text = re.sub(r'\sxmlns(:xlink)?="[^"]*"', "", text)
    text = text.replace("xlink:href=", "href=")
    text = re.sub(r'\bid="([^"]+)"', rf'id="{prefix}-\1"', text)
    text = re.sub(r'href="#([^"]+)"', rf'href="#{prefix}-\1"', text)
    text = re.sub(r"url\(#([^)]+)\)", rf"url(#{prefix}-\1)", text)
    return text


def figure(id_: str, fig, caption: str, narrow: bool = False) -> str:
    cls = ' class="narrow"' if narrow else ""
    return (f'<figure id="{id_}"{cls}>{svg(fig, id_)}'
            f"<figcaption>{caption}</figcaption></figure>")


# ----------------------------------------------------------------------------------- sections


def banner(data: Data) -> str:
    n = tool_failures(data)
    if n <= 0:
        return ""
    text = (f"{n} case ended in a tool failure (crashed, timeout or error); it counts as a "
            "failure of the robot" if n == 1 else
            f"{n} cases ended in a tool failure (crashed, timeout or error); they count as "
            "failures of the robot")
    return f'<div id="tool-failures" class="alert">{esc(text)}</div>'


def header(data: Data) -> str:
    op = data.op
    name = op.get("campaign") or "campaign"
    written = datetime.fromtimestamp((data.out / "operability.json").stat().st_mtime,
                                     timezone.utc)
    now = datetime.now(timezone.utc)
    return (
        f"<h1>Operability of the cable robot: {esc(name)}</h1>"
        f'<p class="sub">Campaign <b>{esc(name)}</b>; results written '
        f"{esc(written.strftime('%Y-%m-%d %H:%M UTC'))}, report written "
        f"{esc(now.strftime('%Y-%m-%d %H:%M UTC'))}.</p>"
        + (f"<p>{esc(op['description'])}</p>" if op.get("description") else "")
    )


def headline_text(op: dict) -> tuple[str, str]:
    """(the figure, its interval) as the headline shows them: operability.json's
    operability_percent and operability_interval_percent, one decimal."""
    fig = op.get("operability_percent")
    iv = op.get("operability_interval_percent")
    shown = "not recorded" if fig is None else f"{fig:.1f} %"
    ivs = (f"{iv[0]:.1f}-{iv[1]:.1f} %" if isinstance(iv, list) and len(iv) == 2
           else "no interval (this pass rule gives none)")
    return shown, ivs


def headline(data: Data) -> str:
    """The one figure to sign: operability.json's, with its interval and the rule."""
    op = data.op
    fig, iv = headline_text(op)
    rule = op.get("pass_rule") or {}
    conf = rule.get("confidence")
    what = (f"{conf * 100:g} % interval" if conf is not None and rule.get("name") == "fragility"
            else "interval")
    warn = op.get("warnings") or []
    warn_html = ("" if not warn else
                 '<div id="fit-warnings" class="warn"><b>Thin fits.</b><ul>'
                 + "".join(f"<li>{esc(w)}</li>" for w in warn) + "</ul></div>")
    return (
        '<div id="headline"><p class="headline">Operability: '
        f'<b id="headline-figure">{esc(fig)}</b> of the year '
        f'({esc(what)} <span id="headline-interval">{esc(iv)}</span>), '
        f"pass rule <b>{esc(rule.get('name', 'not recorded'))}</b>"
        + (f", target P(fail) {rule['target']:g}" if rule.get("target") is not None else "")
        + ". The same figure as operability.json's <code>operability_percent</code>.</p></div>"
        + warn_html
    )


def fragility_section(data: Data) -> str:
    """Per cell under the fragility rule: the limit with its bootstrap interval beside the
    bisection's bracket, the binding criterion and its cause, the fit, the catastrophic
    bound against its target."""
    cells = data.op.get("cells")
    if not isinstance(cells, list) or not cells:
        return ""
    cols = ["variant", "Tp (s)", "heading", "limit Hs (m)", "interval (m)", "bracket (m)",
            "binding", "cause", "fit a, b", "cases (failed)", "P(lost) 95 % bound",
            "target", "cases needed", "warning"]
    limits = {(int(l.get("variant") or 0), l.get("tp"), l.get("heading_deg")): l
              for l in data.limits}
    rows = []
    for c in cells:
        l = limits.get((c.get("variant"), c.get("tp"), c.get("heading_deg")), {})
        br = ("" if not l else
              f"{fmt(l.get('bracket_low')) if l.get('bracket_low') is not None else 'none'} to "
              f"{fmt(l.get('bracket_high')) if l.get('bracket_high') is not None else 'none'}"
              " (passing to failing level)")
        fit = c.get("fit") or {}
        rows.append([
            fmt(c.get("variant")), fmt(c.get("tp")), fmt(c.get("heading_deg")),
            fmt(c.get("hs_limit"), 3) + (" (at least: the highest level run)"
                                         if c.get("at_highest_level") else ""),
            f"{fmt(c.get('hs_limit_low'), 3)}-{fmt(c.get('hs_limit_high'), 3)}", br,
            esc(c.get("binding") or "none failed"),
            esc(c.get("cause") or "not labelled"),
            f"{fmt(fit.get('a'), 3)}, {fmt(fit.get('b'), 3)}",
            f"{fmt(c.get('cases'))} ({fmt(c.get('failures'))})",
            fmt(c.get("catastrophic_upper_95"), 3)
            + f" ({fmt(c.get('catastrophic_at_or_above_limit'))} of "
              f"{fmt(c.get('catastrophic_cases_at_or_above_limit'))} near and above the limit)",
            fmt(c.get("catastrophic_target")), fmt(c.get("cases_for_catastrophic_target")),
            esc(c.get("warning") or ""),
        ])
    return ("<h2>The fragility fit per cell</h2><p>P(the operation fails | Hs), logistic in "
            "ln Hs with Firth's penalty, over every case of the cell. The limit is where it "
            "reaches the target (or where the loss-of-control curve reaches its own target, "
            "if lower); its interval is the joint bootstrap's; the bracket is the bisection's, "
            "shown beside it. The catastrophic bound is the exact one-sided 95 % upper bound on "
            "P(loss of control) from the cases at the levels near and above the limit: with "
            "none lost in n it "
            "is about 3/n, so a target of 1 % needs the number of cases shown.</p>"
            + table(cols, rows, "fragility", num={0, 1, 2, 3}) + _near_levels(cells))


def _near_levels(cells: list[dict]) -> str:
    """The levels near each cell's limit: their cases, failures by cause and fitted P."""
    rows = []
    for c in cells:
        for lv in c.get("levels") or []:
            if not lv.get("near_limit"):
                continue
            causes = ", ".join(f"{k} {v}" for k, v in (lv.get("causes") or {}).items())
            rows.append([fmt(c.get("variant")), fmt(c.get("tp")), fmt(c.get("heading_deg")),
                         fmt(lv.get("hs")), fmt(lv.get("cases")), fmt(lv.get("failures")),
                         esc(causes or "none"), fmt(lv.get("p_fit"), 3)])
    if not rows:
        return ""
    return ("<details><summary>The levels near each limit (the cases the fit rests on)"
            "</summary>"
            + table(["variant", "Tp (s)", "heading", "Hs (m)", "cases", "failed",
                     "failures by cause", "fitted P(fail)"], rows, "near-levels",
                    num={0, 1, 2, 3, 4, 5, 7})
            + "</details>")


def _pass_rule(rule) -> str:
    """'<b>name</b> (key: value; ...): text'."""
    if not rule:
        return NOT_RECORDED
    if not isinstance(rule, dict):
        return fmt(rule)
    rest = {k: v for k, v in rule.items() if k not in ("name", "text")}
    return (f"<b>{esc(rule.get('name', 'unnamed'))}</b>" + (f" ({fmt(rest)})" if rest else "")
            + (f": {esc(rule['text'])}" if rule.get("text") else ""))


def _statuses(data: Data) -> str:
    counts = Counter(r.get("status") or "unknown" for r in data.cases)
    if not counts:
        return NOT_RECORDED
    return esc(", ".join(f"{k} {v}" for k, v in sorted(counts.items())))


def summary(data: Data) -> str:
    op = data.op
    core = op.get("core") or {}
    scat = op.get("scatter") or {}
    v0 = data.variant(0)
    conv = op.get("tz_to_tp") or {}
    tz_tp = (f"Tp = Tz / {conv['tz_over_tp']:.4f} (gamma {conv.get('gamma', 3.3):g}; "
             f"{conv.get('formula', '')})" if "tz_over_tp" in conv else None)
    rows = [
        ("cases", fmt(op.get("cases", len(data.cases) or None))),
        ("failed cases", fmt(op.get("cases_failed"))),
        ("tool failures", esc(tool_failures(data))
         + ("" if "tool_failures" in op else " (counted from cases.csv)")),
        ("cases by status", _statuses(data)),
        ("operability (variant 0)",
         pct(v0.get("operability_percent", op.get("operability_percent")))
         + (f", alpha-factored {pct(v0['operability_alpha_percent'])}"
            if v0.get("operability_alpha_percent") is not None else "")),
        ("definition", fmt(op.get("definition"))),
        ("campaign file", fmt(op.get("campaign_file"))),
        ("campaign file SHA-256", code(op.get("campaign_sha256"))),
        ("simulated duration per case",
         NOT_RECORDED if op.get("duration") is None else esc(f"{op['duration']:g} s")),
        ("wave seeds", fmt(op.get("seeds"))),
        ("design sea of the controller", fmt(op.get("design_sea"))),
        ("core version", fmt(core.get("version"))),
        ("core GUID", code(core.get("guid"))),
        ("placement judged in", fmt(op.get("judged_in"))),
        ("pass rule", _pass_rule(op.get("pass_rule"))),
        ("scatter diagram", fmt(scat.get("source"))
         + (f" (total {scat['total']:g} sea states)" if scat.get("total") else "")),
        ("Tz to Tp", fmt(tz_tp)),
        ("sea states outside the Tp range studied",
         pct(op.get("tp_outside_range_percent"))
         + " (the limit is held constant beyond the range)"),
    ]
    return "<h2>Summary</h2>" + kv_table(rows, "summary") + _tool_failure_cases(data)


def _tool_failure_cases(data: Data) -> str:
    bad = [r for r in data.cases if r.get("status") in TOOL_FAILURES]
    if not bad:
        return ""
    cols = ["id", "variant", "tp", "heading_deg", "hs", "seed", "status", "exit_code", "why"]
    rows = [[fmt(r.get(c)) for c in cols] for r in bad]
    return (f"<details><summary>The {len(bad)} cases that ended in a tool failure</summary>"
            + table(cols, rows, num={1, 2, 3, 4, 5, 7}) + "</details>")


# the scatter diagram


def _edges(centres: np.ndarray) -> np.ndarray:
    mid = (centres[1:] + centres[:-1]) / 2
    first = centres[0] - (mid[0] - centres[0]) if len(mid) else centres[0] - 0.5
    last = centres[-1] + (centres[-1] - mid[-1]) if len(mid) else centres[-1] + 0.5
    return np.concatenate([[first], mid, [last]])


def heading_limits(data: Data, table_: sc.Scatter, gamma: float) -> dict[float, np.ndarray]:
    """Per heading, the limiting Hs at each Tz class's Tp (interpolated over Tp and held
    constant beyond the campaign's range, as scatter.operable_share does)."""
    tp_cells = table_.tz / sc.tz_over_tp(gamma)
    out = {}
    for h in data.headings():
        cells = sorted((l for l in data.limits_of() if l["heading_deg"] == h),
                       key=lambda l: l["tp"])
        tps = [l["tp"] for l in cells]
        lim = [l["hs_limit"] or 0.0 for l in cells]
        out[h] = np.interp(tp_cells, tps, lim)
    return out


def pass_share(table_: sc.Scatter, limits: dict[float, np.ndarray]) -> np.ndarray:
    """(rows, cols): the share of the headings for which each cell lies below the limit; a
    class the limit cuts counts for the fraction of it below (as in the operability)."""
    width = (table_.hs_hi - table_.hs_lo)[:, None]
    fracs = [np.clip((lim[None, :] - table_.hs_lo[:, None]) / width, 0.0, 1.0)
             for lim in limits.values()]
    return np.mean(fracs, axis=0)


def scatter_section(data: Data) -> str:
    op = data.op
    table_ = load_scatter(op)
    head = "<h2>Scatter diagram and limits</h2>"
    if table_ is None or not data.limits_of():
        return head + (f'<figure id="fig-scatter"><figcaption>The scatter diagram '
                       f"{fmt((op.get('scatter') or {}).get('source'))} or the limits could not "
                       "be read: no figure.</figcaption></figure>")
    gamma = float((op.get("tz_to_tp") or {}).get("gamma", 3.3))
    r = sc.tz_over_tp(gamma)
    limits = heading_limits(data, table_, gamma)
    share = pass_share(table_, limits)
    fig = _scatter_figure(table_, share, limits, r, data.limits_of())
    caption = (
        f"Scatter diagram ({fmt(op.get('scatter', {}).get('source'))}): occurrences per "
        f"{table_.total:g} sea states by Hs class and Tz class. Each cell is coloured by the "
        "share of the headings for which it lies below the limiting Hs at its Tp (green: every "
        "heading, red: none; a class the limit cuts counts for the part of it below; pale: no "
        f"occurrences). Tp = Tz / {r:.4f} (JONSWAP, gamma {gamma:g}). Thick black: the "
        "heading-averaged limit; dashed: each heading's (coloured as in the limits figure). "
        "Dotted: the Tp range of the campaign, beyond which the limit is held constant. "
        "Markers: each campaign cell's limit at its Tp, shaped by what limits it (square: "
        "reach, the cables cannot give the wrench the set point asks; triangle: the drives; "
        "circle: control; cross: not labelled, as when no case failed; docs/operability.md, "
        "\"The cause of a failure\"). Variant 0."
    )
    return head + figure("fig-scatter", fig, caption)


#: the marker of each cause on the scatter diagram (None: not labelled)
CAUSE_MARKERS = {"reach": "s", "drives": "^", "control": "o", None: "x"}


def _scatter_figure(table_, share, limits, r, cells):
    tps = [c["tp"] for c in cells]
    x_edges = _edges(table_.tz)
    y_edges = np.concatenate([table_.hs_lo, table_.hs_hi[-1:]])
    fig, ax = plt.subplots(figsize=(11, 7.5))
    occupied = table_.counts > 0
    mesh = ax.pcolormesh(x_edges, y_edges, np.where(occupied, share, np.nan), cmap=PASS_CMAP,
                         vmin=0, vmax=1, edgecolors="white", linewidth=0.5)
    ax.pcolormesh(x_edges, y_edges, np.where(occupied, np.nan, share), cmap=PASS_CMAP,
                  vmin=0, vmax=1, alpha=0.25, edgecolors="white", linewidth=0.5)
    for i, j in zip(*np.nonzero(occupied)):
        n = table_.counts[i, j]
        ax.text(table_.tz[j], (y_edges[i] + y_edges[i + 1]) / 2, f"{n:g}", ha="center",
                va="center", fontsize=6.5, color="#111")
    xs = np.repeat(x_edges, 2)[1:-1]
    for n, (h, lim) in enumerate(limits.items()):
        ax.plot(xs, np.repeat(lim, 2), color=f"C{n % 10}", lw=1.1, ls=(0, (4, 2)),
                label=f"limit, waves from {h:g} deg")
    # each cell's limit at its Tp, its marker the cause, its colour the heading's
    colour = {h: f"C{n % 10}" for n, h in enumerate(limits)}
    for c in cells:
        hs = c.get("hs_limit")
        if hs is None:
            continue
        cause = c.get("cause") or None
        ax.plot(c["tp"] * r, hs, CAUSE_MARKERS.get(cause, "x"), ms=8, mew=1.6, zorder=3,
                mfc="none" if cause is None else "white",
                mec=colour.get(c["heading_deg"], "#333"))
    for cause, m in CAUSE_MARKERS.items():
        ax.plot([], [], m, ms=8, mew=1.6, mfc="white" if cause else "none", mec="#333",
                label=f"cause: {cause or 'not labelled'}")
    mean = np.mean(list(limits.values()), axis=0)
    ax.plot(xs, np.repeat(mean, 2), color="black", lw=2.4, label="limit, heading average")
    for tp in (min(tps), max(tps)):
        ax.axvline(tp * r, color="#444", ls=":", lw=1.2, zorder=1.5)
    ax.set_xlim(x_edges[0], x_edges[-1])
    ax.set_ylim(y_edges[0], y_edges[-1])
    ax.set_xlabel("mean zero-up-crossing period Tz (s)")
    ax.set_ylabel("significant wave height Hs (m)")
    ax.set_xticks(table_.tz, [f"{t:g}" for t in table_.tz], fontsize=8)
    ax.set_yticks(y_edges, [f"{h:g}" for h in y_edges], fontsize=8)
    top = ax.secondary_xaxis("top", functions=(lambda tz: tz / r, lambda tp: tp * r))
    top.set_xlabel("peak period Tp (s)")
    ax.legend(loc="upper left", fontsize=8, framealpha=0.95)
    fig.colorbar(mesh, ax=ax, label="share of the headings operable", fraction=0.035, pad=0.02)
    return fig


# the limits


def _limits_figure(data: Data):
    limits = data.limits_of()
    bounds = any(l.get("hs_limit_low") is not None or l.get("hs_limit_high") is not None
                 for l in limits)
    fig, ax = plt.subplots(figsize=(8, 4.8))
    unbounded = False
    for n, h in enumerate(data.headings()):
        colour = f"C{n % 10}"  # as in the scatter diagram
        cells = sorted((l for l in limits if l["heading_deg"] == h), key=lambda l: l["tp"])
        tp = [l["tp"] for l in cells]
        hs = [l["hs_limit"] or 0.0 for l in cells]
        ax.plot(tp, hs, "o-", color=colour, label=f"{h:g} deg")
        open_ = [(t, y) for t, y, l in zip(tp, hs, cells) if l.get("hs_fail") is None]
        if open_:
            ax.plot(*zip(*open_), "^", ms=11, mfc="none", mec=colour, mew=1.5)
            unbounded = True
        if bounds:
            low = [max(0.0, y - l["hs_limit_low"]) if l.get("hs_limit_low") is not None else 0.0
                   for y, l in zip(hs, cells)]
            high = [max(0.0, l["hs_limit_high"] - y) if l.get("hs_limit_high") is not None else 0.0
                    for y, l in zip(hs, cells)]
            ax.errorbar(tp, hs, yerr=[low, high], fmt="none", ecolor=colour, capsize=4, lw=1)
    if unbounded:
        ax.plot([], [], "^", ms=9, mfc="none", mec="#555", mew=1.5,
                label="no failure up to\nthe highest Hs run")
    top = max(max(l["hs_limit"] or 0.0, l.get("hs_limit_high") or 0.0) for l in limits)
    ax.set_xlabel("peak period Tp (s)")
    ax.set_ylabel("limiting Hs (m)")
    ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)
    ax.grid(True, alpha=0.3)
    ax.legend(title="waves from", loc="lower left", fontsize=8)
    return fig, bounds


def limits_section(data: Data) -> str:
    if not data.limits_of():
        return f"<h2>Limiting Hs</h2><p>{NOT_RECORDED}</p>"
    fig, bounds = _limits_figure(data)
    rule = data.op.get("pass_rule")
    rule = rule.get("name") if isinstance(rule, dict) else rule
    caption = (
        "Limiting significant wave height against the peak period, one line per wave heading "
        "(from the bow, towards starboard), variant 0: "
        + ("the Hs where the fitted probability that the operation fails reaches the target "
           "(pass rule fragility). " if rule == "fragility" else
           "the highest Hs that passed ("
           + (f"pass rule {esc(rule)}" if rule else "pass rule not recorded")
           + "); 0 where the lowest Hs failed. ")
        + "Open triangles: nothing failed up to the highest Hs run, so the limit lies at or "
        "above it. "
        + ("Error bars: the interval of the limit (hs_limit_low to hs_limit_high"
           + (", the joint bootstrap's" if rule == "fragility" else "") + ")."
           if bounds else "No interval of the limit recorded (hs_limit_low/high).")
        + " Headings whose limits agree draw one line over the other."
    )
    return "<h2>Limiting Hs</h2>" + figure("fig-limits", fig, caption, narrow=True)


# the operability


def _heading_keys(variant: dict) -> list[str]:
    return sorted((variant.get("by_heading_percent") or {}), key=float)


def _deg(heading) -> str:
    try:
        return f"{float(heading):g} deg"
    except (TypeError, ValueError):
        return str(heading)


def _best(variant: dict, alpha: bool) -> str:
    """'X % at H deg': the best heading, raw or alpha-factored."""
    by = variant.get("by_heading_alpha_percent" if alpha else "by_heading_percent") or {}
    if not by:
        return NOT_RECORDED
    key = max(by, key=by.get)
    value = variant.get("best_heading_alpha_percent" if alpha else "best_heading_percent")
    value = by[key] if value is None else value
    if not alpha and variant.get("best_heading") is not None:
        key = variant["best_heading"]
    return f"{pct(value)} at {esc(_deg(key))}"


def operability_figure(variant: dict) -> str:
    keys = _heading_keys(variant)
    raw = [variant["by_heading_percent"][k] for k in keys]
    alpha = variant.get("by_heading_alpha_percent")
    fig, ax = plt.subplots(figsize=(8, 4.2))
    x = np.arange(len(keys))
    w = 0.38 if alpha else 0.6
    bars = ax.bar(x - (w / 2 if alpha else 0), raw, w, label="raw", color="#2b6ca3")
    ax.bar_label(bars, fmt="%.1f", fontsize=8)
    if alpha:
        vals = [alpha.get(k, 0.0) for k in keys]
        bars = ax.bar(x + w / 2, vals, w, label="alpha-factored", color="#e08a1e")
        ax.bar_label(bars, fmt="%.1f", fontsize=8)
    ax.axhline(variant.get("operability_percent", 0.0), color="#2b6ca3", ls="--", lw=1,
               label="heading average (raw)")
    if variant.get("operability_alpha_percent") is not None:
        ax.axhline(variant["operability_alpha_percent"], color="#e08a1e", ls="--", lw=1,
                   label="heading average (alpha-factored)")
    ax.set_xticks(x, [f"{float(k):g} deg" for k in keys])
    ax.set_xlabel("waves from (relative to the bow, towards starboard)")
    ax.set_ylabel("operability (% of the year)")
    ax.set_ylim(0, 112)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(loc="upper center", ncols=2, fontsize=8, bbox_to_anchor=(0.5, -0.2))
    return fig


def _operability_head(keys: list[str], alpha: bool) -> str:
    sub = ["raw", "alpha"] if alpha else []
    span = f' colspan="{len(sub)}"' if alpha else ""
    rows = ' rowspan="2"' if alpha else ""
    top = [f"<th{rows}>variant</th>", f"<th{rows}>parameters</th>"]
    top += [f'<th class="num"{span}>{esc(_deg(k))}</th>' for k in keys]
    top += [f'<th class="num"{span}>heading average</th>', f"<th{span}>best heading</th>"]
    second = "".join(f'<th class="num">{s}</th>' for _ in range(len(keys) + 2) for s in sub)
    return f"<tr>{''.join(top)}</tr>" + (f"<tr>{second}</tr>" if alpha else "")


def _operability_row(v: dict, keys: list[str], alpha: bool, best: bool) -> str:
    by, by_a = v.get("by_heading_percent") or {}, v.get("by_heading_alpha_percent") or {}
    cells = []
    for k in keys:
        cells += [pct(by.get(k))] + ([pct(by_a.get(k))] if alpha else [])
    cells += [pct(v.get("operability_percent"))]
    cells += [pct(v.get("operability_alpha_percent"))] if alpha else []
    cells += [_best(v, False)] + ([_best(v, True)] if alpha else [])
    params = v.get("params")
    return (
        f"<tr{' class=best' if best else ''}><td class=num>{fmt(v.get('variant'))}</td>"
        f"<td>{fmt(params) if params else esc('(the campaign parameters)')}</td>"
        + "".join(f"<td class=num>{c}</td>" for c in cells) + "</tr>"
    )


def operability_table(data: Data) -> str:
    """Per variant: the operability per heading, averaged and at the best heading (raw and
    alpha-factored when recorded); the best variant in bold when the variants differ."""
    variants = data.op.get("variants") or []
    keys = sorted({k for v in variants for k in _heading_keys(v)}, key=float)
    alpha = any(v.get("by_heading_alpha_percent") for v in variants)
    overall = [v.get("operability_percent") or 0.0 for v in variants]
    best = max(overall) if len(set(overall)) > 1 else None
    rows = "".join(_operability_row(v, keys, alpha, x == best) for v, x in zip(variants, overall))
    return (f'<table id="operability"><thead>{_operability_head(keys, alpha)}</thead>'
            f"<tbody>{rows}</tbody></table>")


def _alpha_text(alpha) -> str:
    if not alpha:
        return NOT_RECORDED
    if isinstance(alpha, dict):
        return kv_table([(k, fmt(v)) for k, v in alpha.items()])
    return fmt(alpha)


def operability_section(data: Data) -> str:
    v0 = data.variant(0)
    out = ["<h2>Operability</h2>"]
    if v0.get("by_heading_percent"):
        caption = (
            "Operability of variant 0 per wave heading: the share of the year (of the scatter "
            "diagram's sea states) below the limiting Hs"
            + (", raw and alpha-factored (the limits reduced by the alpha factor below)"
               if v0.get("by_heading_alpha_percent") else "")
            + ". Dashed: the average over the headings, each taken as equally likely."
        )
        out.append(figure("fig-operability", operability_figure(v0), caption, narrow=True))
    variants = data.op.get("variants") or []
    notes = []
    if any(v.get("by_heading_alpha_percent") for v in variants):
        notes.append("Raw: the limits as found; alpha: the limits reduced by the alpha factor "
                     "of the weather-restricted operation.")
    if len({v.get("operability_percent") for v in variants}) > 1:
        notes.append("In bold: the variant of the highest heading-averaged operability.")
    out.append("<h3>Per variant and heading</h3>"
               + (f"<p>{esc(' '.join(notes))}</p>" if notes else ""))
    out.append(operability_table(data))
    out.append("<h3>Alpha factor</h3>" + _alpha_text(data.op.get("alpha")))
    return "".join(out)


# the winch power study


def _power_varied(data: Data) -> bool:
    values = {(v.get("params") or {}).get(POWER) for v in data.op.get("variants", [])}
    values.discard(None)
    return len(values) > 1


def _power_groups(data: Data) -> dict[tuple, list[dict]]:
    """The variants that set winch.power_max, by the values of the other varied parameters,
    each group sorted by the power."""
    groups: dict[tuple, list[dict]] = {}
    for v in data.op.get("variants", []):
        params = v.get("params") or {}
        if params.get(POWER) is not None:
            other = tuple(sorted((k, x) for k, x in params.items() if k != POWER))
            groups.setdefault(other, []).append(v)
    return {k: sorted(vs, key=lambda v: v["params"][POWER]) for k, vs in groups.items()}


def _curve_figure(groups: dict[tuple, list[dict]], x_of, xlabel: str):
    """Operability, raw (solid) and alpha-factored (dashed), against `x_of(variant)`: one line
    per group of variants (its key: the other varied values, (name, value) pairs)."""
    fig, ax = plt.subplots(figsize=(8, 4.6))
    for other, vs in groups.items():
        xs = [x_of(v) for v in vs]
        name = ", ".join(f"{k} = {_plain(x)}" for k, x in other)
        raw = [np.nan if v.get("operability_percent") is None else v["operability_percent"]
               for v in vs]
        line, = ax.plot(xs, raw, "o-", label=f"{name} (raw)" if name else "raw")
        alpha = [v.get("operability_alpha_percent") for v in vs]
        if any(a is not None for a in alpha):
            ax.plot(xs, [np.nan if a is None else a for a in alpha], "s--",
                    color=line.get_color(),
                    label=f"{name} (alpha-factored)" if name else "alpha-factored")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("operability (% of the year)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def _power_figure(groups: dict[tuple, list[dict]]):
    return _curve_figure(groups, lambda v: v["params"][POWER] / 1e3,
                         "winch power limit winch.power_max (kW)")


def power_section(data: Data) -> str:
    if not _power_varied(data):
        return ""
    groups = _power_groups(data)
    caption = ("Heading-averaged operability against the winch power limit"
               + (", one line per value of the other varied parameters" if len(groups) > 1
                  else "") + "; solid: raw, dashed: alpha-factored.")
    return "<h2>Winch power</h2>" + figure("fig-power", _power_figure(groups), caption,
                                           narrow=True)


# a linked axis ([vary.NAME]: several parameters moved together, drawn against one value)


def _axes(data: Data) -> list[str]:
    names: list[str] = []
    for v in data.op.get("variants", []):
        for a in v.get("axes") or {}:
            if a not in names:
                names.append(a)
    return names


def _axis_figure(data: Data, name: str):
    groups: dict[tuple, list[dict]] = {}
    for v in data.op.get("variants", []):
        axes = v.get("axes") or {}
        if name in axes:
            other = tuple(sorted((k, x) for k, x in axes.items() if k != name))
            groups.setdefault(other, []).append(v)
    groups = {k: sorted(vs, key=lambda v: v["axes"][name]) for k, vs in groups.items()}
    return _curve_figure(groups, lambda v: v["axes"][name], name)


def axis_section(data: Data) -> str:
    out = []
    for i, name in enumerate(_axes(data)):
        caption = (f"Heading-averaged operability against {name} (the [vary.{name}] table: "
                   "each value sets its parameters together); solid: raw, dashed: "
                   "alpha-factored.")
        out.append(f"<h2>{esc(name)}</h2>" + figure(f"fig-axis-{i}", _axis_figure(data, name),
                                                      caption, narrow=True))
    return "".join(out)


# the convergence study


def _nan(runs: list[dict], key: str) -> list[float]:
    return [np.nan if r.get(key) is None else r[key] for r in runs]


def _cell_label(cell: dict) -> str:
    return (f"Tp {_plain(cell.get('tp'))} s, {_plain(cell.get('heading'))} deg"
            + (f", variant {cell['variant']}" if cell.get("variant") else ""))


def convergence_figure(conv: dict):
    """Limiting Hs (its interval as a band) against the seed count, one line per hardest cell;
    the chosen count marked, the most seeds' limit plus and minus the tolerance dotted."""
    fig, ax = plt.subplots(figsize=(8.5, 4.6))
    runs_all = [r for r in conv.get("runs", []) if r.get("seeds") is not None]
    cells = []
    for r in runs_all:
        if r.get("cell") not in cells:
            cells.append(r.get("cell"))
    ref = (conv.get("reference") or {}).get("seeds")
    for cell in cells:
        runs = sorted((r for r in runs_all if r.get("cell") == cell), key=lambda r: r["seeds"])
        x = [r["seeds"] for r in runs]
        line, = ax.plot(x, _nan(runs, "hs_limit"), "o-", label=_cell_label(cell or {}))
        ax.fill_between(x, _nan(runs, "hs_limit_low"), _nan(runs, "hs_limit_high"),
                        color=line.get_color(), alpha=0.12, lw=0)
        top = next((r for r in runs if r["seeds"] == ref), None)
        if top is not None and top.get("hs_limit") is not None and conv.get("tolerance"):
            for y in (top["hs_limit"] - conv["tolerance"], top["hs_limit"] + conv["tolerance"]):
                ax.axhline(y, color=line.get_color(), ls=":", lw=0.8)
    chosen = (conv.get("chosen") or {}).get("seeds")
    if chosen is not None:
        ax.axvline(chosen, color="black", lw=1.2, ls="--", label=f"chosen: {chosen} seeds")
    ax.set_ylabel("limiting Hs (m)")
    ax.set_xlabel("wave seeds per level")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    if runs_all:
        ax.set_xticks(sorted({r["seeds"] for r in runs_all}))
    return fig


def convergence_section(data: Data) -> str:
    conv = data.convergence
    if conv is None:
        return ""
    if any("duration" in r for r in conv.get("runs", [])) or conv.get("version") != 2:
        return ("<h2>Convergence</h2><p>DIR/convergence.json is of the former format (one "
                "cell at several case durations and seed counts), which this version no "
                "longer draws: run <code>cableops converge</code> again.</p>")
    rule = f" Chosen: {conv['rule']}." if conv.get("rule") else ""
    cells = "; ".join(_cell_label(c) for c in conv.get("cells", [])) or "not recorded"
    caption = (f"Limiting Hs against the wave seeds per level on the hardest cells ({cells}), "
               "one line per cell. Band: the limit's interval; dotted: the limit with the most "
               f"seeds plus and minus the tolerance ({fmt(conv.get('tolerance'))} m); dashed: "
               f"the chosen count ({fmt((conv.get('chosen') or {}).get('seeds'))} seeds)."
               + rule)
    return ("<h2>Convergence</h2>"
            + figure("fig-convergence-seeds", convergence_figure(conv), esc(caption),
                     narrow=True))


# criteria, preset, limits


def criteria_items(criteria) -> list[tuple[str, object]]:
    """(name, limit) of operability.json's criteria (name -> value)."""
    return list(criteria.items()) if isinstance(criteria, dict) else []


def _meaning(doc) -> str:
    """criteria_doc's entry: a text, or {"unit": .., "meaning": ..}."""
    if isinstance(doc, dict) and ("unit" in doc or "meaning" in doc):
        unit = doc.get("unit") or "dimensionless"
        return esc(f"{unit}: {doc.get('meaning', '')}".rstrip(": "))
    return fmt(doc)


def known_criteria() -> dict:
    """name -> unit and meaning of the criteria the campaign format knows (campaign.CRITERIA),
    for results that recorded no criteria_doc."""
    from cableops import campaign

    return {k: {"unit": c.unit, "meaning": c.meaning} for k, c in campaign.CRITERIA.items()}


def criteria_section(data: Data) -> str:
    items = criteria_items(data.op.get("criteria"))
    doc = data.op.get("criteria_doc")
    head = ("<h2>Pass criteria</h2><p>A case passes when it keeps control and meets every "
            "criterion.</p>")
    if not items:
        return head + table(["criterion", "value"], [[NOT_RECORDED, ""]], "criteria")
    meaning = doc if isinstance(doc, dict) else known_criteria()
    sources = data.op.get("criteria_sources") or {}
    read = data.op.get("criteria_read") or {}

    def reads(k):
        paths = read.get(k) or []
        if not paths:
            return ""
        return " (read from summary.json's " + ", ".join(
            f"<code>{esc(x)}</code>" for x in paths) + ")"

    rows = [[f"<code>{esc(k)}</code>", fmt(v), _meaning(meaning.get(k)) + reads(k),
             _source(sources.get(k))] for k, v in items]
    note = "" if isinstance(doc, dict) else (
        "<p>The campaign recorded no criteria_doc: the meanings are those of the campaign "
        "format (docs/operability.md).</p>")
    return head + table(["criterion", "value", "unit and meaning", "source of the value"],
                        rows, "criteria", num={1}) + note


def _source(entry) -> str:
    """A criterion's source: the campaign's, else what the documented figure is (labelled as
    such, not as this value's source), else "no source"."""
    if not isinstance(entry, dict):
        return '<span class="nosource">no source recorded</span>'
    out = []
    if entry.get("source"):
        out.append(esc(entry["source"]))
    else:
        out.append('<span class="nosource">no source</span>')
    if entry.get("guide"):
        out.append(f"(the documented figure: {esc(entry['guide'])})")
    return " ".join(out)


def _param_value(v) -> tuple[str, str]:
    """(value, unit) of a preset parameter: a number, or {"value": .., "unit": ..}."""
    if isinstance(v, dict) and "value" in v:
        return fmt(v["value"], 6), esc(v.get("unit", ""))
    return fmt(v, 6), ""


def varied_params(data: Data) -> dict[str, list]:
    varied: dict[str, list] = {}
    for v in data.op.get("variants", []):
        for k, x in (v.get("params") or {}).items():
            if x not in varied.setdefault(k, []):
                varied[k].append(x)
    return varied


def _natural(name: str) -> list:
    """Sort key: cable[2] before cable[10]."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]


def preset_table(params: dict, varied: dict, per_column: int = 30) -> str:
    """The preset's parameters in one table of up to three (parameter, value, unit) column
    groups, read downwards."""
    if not params:
        return f'<table id="preset"><tr><td>{NOT_RECORDED}</td></tr></table>'
    names = sorted(params, key=_natural)
    groups = min(3, max(1, math.ceil(len(names) / per_column)))
    rows = math.ceil(len(names) / groups)
    cells = [_param_value(params[k]) for k in names]
    units = any(unit for _, unit in cells)
    head = ("<th>parameter</th><th class=num>value</th>" + ("<th>unit</th>" if units else ""))
    body = []
    for i in range(rows):
        tds = []
        for g in range(groups):
            j = g * rows + i
            if j >= len(names):
                tds.append("<td></td><td></td>" + ("<td></td>" if units else ""))
                continue
            mark = " *" if names[j] in varied else ""
            value, unit = cells[j]
            tds.append(f'<td class="name"><code>{esc(names[j])}</code>{mark}</td>'
                       f"<td class=num>{value}</td>" + (f"<td>{unit}</td>" if units else ""))
        body.append("<tr>" + "".join(tds) + "</tr>")
    return (f'<table id="preset"><thead><tr>{head * groups}</tr></thead>'
            f"<tbody>{''.join(body)}</tbody></table>")


def preset_section(data: Data) -> str:
    preset = data.op.get("preset")
    out = ["<h2>Robot parameters</h2>"]
    varied = varied_params(data)
    out.append("<h3>Varied by the campaign</h3>")
    out.append(table(["parameter", "values"], [[f"<code>{esc(k)}</code>", fmt(v)]
                                               for k, v in varied.items()])
               if varied else "<p>None: one variant.</p>")
    out.append("<h3>Preset</h3>")
    preset = preset or {}
    params = preset.get("params") or {}
    if preset:
        rest = [(k, fmt(v)) for k, v in preset.items() if k not in ("path", "sha256", "params")]
        out.append(kv_table([("file", fmt(preset.get("path"))),
                             ("SHA-256", code(preset.get("sha256"))), *rest]))
    out.append(preset_table(params, varied))
    if any(k in varied for k in params):
        out.append("<p>* varied by the campaign: the preset's value is that of no variant "
                   "in particular.</p>")
    return "".join(out)


def limits_table_section(data: Data) -> str:
    if not data.limits:
        return ""
    cols = list(data.limits[0])
    num = {i for i, c in enumerate(cols)
           if all(isinstance(l.get(c), float) or l.get(c) is None for l in data.limits)}
    rows = [[fmt(l.get(c)) if l.get(c) is not None else "" for c in cols] for l in data.limits]
    return ("<h2>Limits per cell</h2><details><summary>limits.csv: "
            f"{len(rows)} cells (variant, Tp, heading)</summary>"
            + table(cols, rows, "limits", num=num) + "</details>")


# ------------------------------------------------------------------------------------- page


SECTIONS = [
    banner, header, headline, summary, fragility_section, scatter_section, limits_section, operability_section,
    power_section, axis_section, convergence_section, criteria_section, preset_section, limits_table_section,
]


def render(data: Data) -> str:
    name = data.op.get("campaign") or "campaign"
    body = "\n".join(s(data) for s in SECTIONS)
    return (
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        f'<meta http-equiv="Content-Security-Policy" content="{CSP}">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>Operability: {esc(name)}</title><style>{STYLE}</style></head>"
        f"<body>\n{body}\n<footer>Written by cableops from {esc(data.out.name)}/"
        "operability.json, limits.csv and cases.csv. Self-contained: every figure is inline "
        "SVG.</footer></body></html>\n"
    )


def write(out: Path) -> Path:
    """Writes DIR/report.html from the campaign's results in DIR; returns its path."""
    data = load(Path(out))
    path = data.out / "report.html"
    write_atomic(path, render(data))
    path.chmod(0o644)  # to be forwarded
    return path
