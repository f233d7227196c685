"""Campaign files: reading, checking (errors name the key and its line) and expanding into cases.

The format is documented in docs/operability.md. In short:

    name = "quick"
    duration = 40.0          # simulated seconds per case
    output_interval = 0.1    # s
    timeout = 300            # wall seconds per case before it is killed
    tp = [8.0, 11.0]         # peak periods (s)
    headings = [0, 90]       # wave direction from the bow (deg, towards starboard)
    seeds = [1, 2]

    [hs]                     # either a grid ...
    grid = [1.0, 2.0, 3.0]
    # ... or bisection bounds: min, max, tolerance (m)

    [params]                 # fixed robot parameters, by FMU variable name
    [vary]                   # robot parameters to vary: name = [values]; every combination
    [criteria]               # every criterion of CRITERIA (docs/operability.md): a number,
                             # or { value = number, source = "where it comes from" }
    [pass_rule]              # rule = "fragility" (target, target_catastrophic, confidence,
                             # seeds_near_limit, bootstrap), "gumbel" (quantile, confidence)
                             # or "every-seed"
    [sea]                    # components (default 200), gamma (default 3.3)
    [operability]            # scatter = "FILE.csv" (default: the IACS Rec. 34 North Atlantic
                             # table); alpha = a number (DNV-ST-N001's alpha factor)

A campaign may name a scenario file as its robot, `preset = "FILE.toml"` (relative to the
campaign file): every case starts from its parameters, targets and rotator point.
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import math
import re
import tomllib
from pathlib import Path
from typing import Any


class CampaignError(Exception):
    """A bad campaign file; the message names the file, the line and the key."""


TOP_KEYS = {
    "name",
    "preset",
    "design_sea",
    "pass_rule",
    "description",
    "duration",
    "output_interval",
    "timeout",
    "tp",
    "headings",
    "seeds",
    "hs",
    "params",
    "vary",
    "criteria",
    "sea",
    "operability",
    "rotator",
    "receiver",
    "landing",
    "base",
}
HS_KEYS = {"grid", "min", "max", "tolerance"}
SEA_KEYS = {"components", "gamma"}
OPERABILITY_KEYS = {"scatter", "alpha", "operation_period", "forecast"}
PASS_RULE_KEYS = {"rule", "quantile", "confidence", "target", "target_catastrophic",
                  "seeds_near_limit", "bootstrap"}
PASS_RULES = ("fragility", "gumbel", "every-seed")
FRAGILITY_KEYS = {"target", "target_catastrophic", "seeds_near_limit", "bootstrap"}
CRITERION_KEYS = {"value", "source"}
# the ship-to-ship task of the scenario files (core/src/runner/scenario.rs, fixtures/ship-to-ship.toml)
ROTATOR_KEYS = {"point"}
RECEIVER_KEYS = {"north", "east", "heading", "deck"}
LANDING_KEYS = {"height", "hold", "lowering", "speed", "spreader_above",
                # the task's choices (docs/control.md, "The landing task"), passed on as given
                "hover", "hover_clearance", "strategy", "profile", "standby", "descent_speed",
                "impact_speed_min", "impact_speed_max", "lateral_max", "wait_max"}
# the task's choices that are codes, not figures
LANDING_CODES = {"hover", "strategy", "profile"}
LANDING_OPTIONAL = LANDING_KEYS - {"height", "hold"}
# the runner's own keys of a preset scenario (core/src/runner/scenario.rs)
PRESET_KEYS = {"name", "description", "stop_time", "output_interval", "input_hold", "params",
               "rotator", "targets", "receiver", "landing", "live", "design_sea"}


def line_of(text: str, table: str | None, key: str | None) -> int | None:
    """The 1-based line where `key` is set inside `[table]` (or the table header when `key` is
    None; top level when `table` is None). tomllib gives no positions, so the source is scanned:
    enough for the flat tables of a campaign file."""
    current: str | None = None
    header = re.compile(r"^\s*\[\s*([^\]]+?)\s*\]\s*(#.*)?$")
    for n, line in enumerate(text.splitlines(), start=1):
        m = header.match(line)
        if m:
            current = m.group(1).strip().strip('"')
            if key is None and current == table:
                return n
            continue
        if key is None or current != table:
            continue
        m = re.match(r'^\s*("([^"]*)"|\'([^\']*)\'|([A-Za-z0-9_.-]+))\s*=', line)
        if m:
            name = m.group(2) if m.group(2) is not None else m.group(3) or m.group(4)
            if name == key:
                return n
    return None


@dataclasses.dataclass(frozen=True)
class Criterion:
    """One criterion of the job: `name` in [criteria], what it bounds and how it reads a case's
    summary (cablesim's summary.json, core/src/runner/summary.rs)."""

    name: str
    unit: str
    bound: str  # "max": the case's value must not exceed the limit; "min": must not fall below
    meaning: str
    path: tuple[str, ...]
    fraction: bool = False  # a share of something: the limit lies in [0, 1]
    # how the seeds' figures are judged (cableops.rules): "gumbel" for the extreme of a
    # response over the operation, "empirical" (the sample's quantile) for a figure that is
    # not one: a time (zero in most seeds), a value at one instant, a figure held at a floor
    distribution: str = "gumbel"
    # an exceedance is a catastrophic outcome (judged against target_catastrophic too)
    catastrophic: bool = False
    # what the value docs/operability.md gives for it is (None: no source known)
    guide: str | None = None
    # the figure read instead of `path` when the summary has the touchdown (`contact` a table:
    # summary version 5 with contact.model = 1)
    contact_path: tuple[str, ...] | None = None
    # the figure read instead of `path` when the summary has it (a newer summary's; an older
    # one keeps `path`)
    newer_path: tuple[str, ...] | None = None
    # the figure when the summary's table at path[0] is null in a summary of at least version
    # 5 (the snatch: none without real slack), instead of no figure
    when_null: float | None = None

    def reads(self, summary: dict) -> tuple[str, ...]:
        """The summary's figure this criterion judges for this summary (docs/operability.md,
        "Criteria"): the touchdown's with the contact on, a newer figure where it exists."""
        if self.contact_path is not None and isinstance(summary.get("contact"), dict):
            return self.contact_path
        if self.newer_path is not None and _at(summary, self.newer_path) is not None:
            return self.newer_path
        return self.path

    def value(self, summary: dict) -> float | None:
        """The case's figure (None when the summary has none, e.g. no landing)."""
        if self.name == "tension_margin_min":
            t = summary.get("tension") or {}
            return t.get("margin_fraction_min")
        path = self.reads(summary)
        if (self.when_null is not None and path[0] in summary and summary[path[0]] is None
                and (summary.get("version") or 0) >= 5):
            return self.when_null
        d = _at(summary, path)
        return None if d is None else float(d)

    def met(self, value: float | None, limit: float) -> bool:
        if value is None or not math.isfinite(value):
            return False
        return value <= limit if self.bound == "max" else value >= limit


def _at(d, path: tuple[str, ...]):
    for p in path:
        if not isinstance(d, dict) or d.get(p) is None:
            return None
        d = d[p]
    return d


# Every criterion, with its source in docs/operability.md ("Criteria"). All given apply together.
CRITERIA = {c.name: c for c in [
    Criterion("effector_error_max", "m", "max",
              "largest end-effector position error after the reaching phase, any direction",
              ("tracking", "effector", "position", "max")),
    # the time with a cable carrying no tension (summary version 5); an older summary's is the
    # commanded slack's
    Criterion("slack_time_max", "s", "max",
              "time with at least one cable carrying no tension (real slack; commanded slack in "
              "a summary older than version 5)",
              ("slack", "time"), distribution="empirical", newer_path=("slack", "real_time")),
    Criterion("least_margin_min", "N", "min",
              "least distance of a commanded tension to the winch limits",
              ("tension", "least_margin"), distribution="empirical"),
    # with the contact on, the seated placement: over the fixed window (30 s) from seating
    Criterion("effector_error_along_max", "m", "max",
              "placement error along the receiving deck (or A's x): with the contact on, over "
              "the 30 s from seating; without it, from the landing on",
              ("placement", "along_max"), contact_path=("contact", "placement", "along_max")),
    Criterion("effector_error_across_max", "m", "max",
              "placement error across the receiving deck (or A's y): with the contact on, over "
              "the 30 s from seating; without it, from the landing on",
              ("placement", "across_max"), contact_path=("contact", "placement", "across_max")),
    Criterion("effector_error_vertical_max", "m", "max",
              "placement error along the deck's normal (or A's z), from the landing on",
              ("placement", "vertical_max")),
    # with the contact on, the impact speed at the first contact; without it, the closing
    # speed where the load passes the deck's height
    Criterion("landing_speed_max", "m/s", "max",
              "impact speed at the first contact with the deck (with the contact off: the "
              "closing speed when the load comes down to the deck's height)",
              ("landing", "speed"), distribution="empirical",
              contact_path=("contact", "impact_speed")),
    Criterion("tension_margin_min", "", "min",
              "least share of cable.tension_max left free by the applied tensions",
              ("tension", "margin_fraction_min"), fraction=True),
    Criterion("tension_static_fraction_min", "", "min",
              "least applied tension as a share of its cable's static tension (slack)",
              ("tension", "static_fraction_min"), fraction=True),
    Criterion("winch_limit_time_max", "s", "max", "time with any winch drive at a limit",
              ("drives", "limit_time"), distribution="empirical"),
    # the touchdown figures (summary version 5, contact.model = 1): a summary without them
    # gives no figure, and the case fails the criterion
    Criterion("rehits_max", "count", "max",
              "re-hits after seating (seated, clear, touching again)",
              ("contact", "rehits"), distribution="empirical"),
    Criterion("slip_max", "m", "max",
              "travel of the load's bottom over the deck while seated (its path's length)",
              ("contact", "slip"), distribution="empirical"),
    # no cable really slack (snatch null in a version 5 summary): no snatch, a figure of 0; a
    # snatch without cable.breaking_force (breaking_fraction null) has no figure and fails
    Criterion("snatch_fraction_max", "", "max",
              "peak tension a cable carries after its own real slack over cable.breaking_force",
              ("snatch", "breaking_fraction"), fraction=True, catastrophic=True,
              distribution="empirical", when_null=0.0),
]}
# what the documented values are (docs/operability.md, "Criteria"): shown beside a criterion in
# the report when the campaign gives no source of its own
CELL_GUIDES = ("Lloyd's Register, Rules for Ships (July 2022), Pt 3 Ch 14, 7.2.4: 25/40 mm "
               "total clearance of a container in a hold's cell guides (a hold's guide, not a "
               "deck landing)")
# what a deck landing on corner cones or twistlocks needs (docs/operability.md, "Cell guides")
CORNER_CONES = ("a deck landing on corner cones needs each bottom corner fitting's aperture "
                "(124.5 mm by 63.5 mm across its flats, ISO 1161 as quoted by Wikipedia's "
                "'Twistlock') over its cone's tip at touchdown, about +-62 mm along and +-31 mm "
                "across the aperture; seated on a twistlock (about 104 by 56 mm) it keeps about "
                "+-10 mm and +-3.8 mm of play")
GUIDES = {
    "effector_error_along_max": f"{CELL_GUIDES}; {CORNER_CONES}",
    "effector_error_across_max": f"{CELL_GUIDES}; {CORNER_CONES}",
    "landing_speed_max": "Norwegian Dynamics, 'Landing speed reduction': 0.1-0.5 m/s with "
    "active heave compensation (a vendor's figure)",
}


@dataclasses.dataclass(frozen=True)
class Criteria:
    """What a case must meet to pass: every criterion given (a loss of control always fails)."""

    limits: tuple[tuple[str, float], ...] = ()
    # the campaign's source for each value (name -> text); a criterion without one has none
    sources: tuple[tuple[str, str], ...] = ()

    def items(self) -> list[tuple[Criterion, float]]:
        return [(CRITERIA[k], v) for k, v in self.limits]

    def as_dict(self) -> dict[str, float]:
        return dict(self.limits)

    def source_of(self, name: str) -> dict:
        """{"source": the campaign's text, or None; "guide": what the docs say the figure is}."""
        return {"source": dict(self.sources).get(name), "guide": GUIDES.get(name)}

    def values(self, summary: dict | None) -> dict[str, float | None]:
        """Each criterion's figure for a case; None for a run that lost control or has none."""
        if summary is None or summary.get("outcome") != "completed":
            return {c.name: None for c, _ in self.items()}
        return {c.name: c.value(summary) for c, _ in self.items()}

    def verdict(self, summary: dict) -> tuple[bool, str]:
        """(passed, why not) for a completed run's summary."""
        if summary.get("outcome") != "completed":
            loss = summary.get("control_lost") or {}
            if summary.get("outcome") not in (None, "control_lost"):
                return False, f"task failed: {summary.get('outcome')}"
            return False, f"control lost at t = {loss.get('time')} s"
        for c, limit in self.items():
            v = c.value(summary)
            if not c.met(v, limit):
                shown = "none" if v is None else f"{v:.4g}"
                sign = ">" if c.bound == "max" else "<"
                return False, f"{c.name}: {shown} {c.unit} {sign} {limit} {c.unit}".replace("  ", " ")
        return True, ""


@dataclasses.dataclass(frozen=True)
class PassRule:
    """How a level's seeds make its verdict (cableops.rules)."""

    rule: str = "fragility"
    quantile: float = 0.9
    confidence: float = 0.9
    target: float = 0.1
    target_catastrophic: float = 0.01
    seeds_near_limit: int = 10
    bootstrap: int = 1000

    def describe(self) -> dict:
        if self.rule == "fragility":
            return {
                "name": "fragility",
                "target": self.target,
                "target_catastrophic": self.target_catastrophic,
                "confidence": self.confidence,
                "seeds_near_limit": self.seeds_near_limit,
                "bootstrap": self.bootstrap,
                "text": (f"per cell, P(the operation fails | Hs) is fitted over every case run "
                         "(logistic in ln Hs, Firth's penalised likelihood); the limit is the Hs "
                         f"where it reaches {self.target:g}, or where the loss-of-control curve "
                         f"reaches {self.target_catastrophic:g} if lower; its "
                         f"{self.confidence:g} interval from a parametric bootstrap of the "
                         f"cell's cases ({self.bootstrap} draws, joint over the cells)"),
                "source": "docs/operability.md, 'The pass rule'",
            }
        if self.rule == "every-seed":
            return {"name": "every-seed",
                    "text": "a level passes when every seed meets every criterion"}
        return {
            "name": "gumbel",
            "quantile": self.quantile,
            "confidence": self.confidence,
            "text": (f"a level passes when, for every criterion, the {self.quantile:g} quantile "
                     "of a Gumbel distribution fitted (maximum likelihood) to the seeds' extremes "
                     "is within the limit; a seed that lost control is censored beyond the "
                     "limit (an exceedance)"),
            "source": "docs/operability.md, 'The pass rule'",
        }


@dataclasses.dataclass(frozen=True)
class Case:
    """One run of cablesim: a sea state, a seed and one variant of the robot parameters."""

    variant: int
    tp: float
    heading: float  # deg
    hs: float
    seed: int

    def cell(self) -> tuple[int, float, float]:
        return (self.variant, self.tp, self.heading)


@dataclasses.dataclass
class Campaign:
    path: Path
    text: str
    name: str
    duration: float
    output_interval: float
    timeout: float
    tp: list[float]
    headings: list[float]
    seeds: list[int]
    hs_grid: list[float] | None
    hs_min: float | None
    hs_max: float | None
    hs_tolerance: float | None
    params: dict[str, float]
    variants: list[dict[str, float]]
    criteria: Criteria
    components: int
    gamma: float
    scatter: Path | None
    # the rotator's point on the crane ship (m, ship axes), and the scenario's [receiver] and
    # [landing] tables (both or neither): the set point then follows the second ship's deck
    point: list[float] | None = None
    receiver: dict[str, Any] | None = None
    landing: dict[str, Any] | None = None
    # the robot: a scenario file's contents (its path and SHA-256), or None for the FMU defaults
    preset: dict[str, Any] | None = None
    preset_path: Path | None = None
    preset_sha256: str | None = None
    # the controller's design sea from each case's motion (cablesim's design_sea = "motion")
    design_sea: bool = False
    pass_rule: PassRule = dataclasses.field(default_factory=PassRule)
    # the alpha factor: {"mode": "number", "value": a} (plus what the campaign said of the
    # operation), or None
    alpha: dict[str, Any] | None = None
    # the text of the campaign `base` names ("" without one)
    base_text: str = ""
    # per variant, the values of its linked axes ([vary.NAME] tables: {NAME: the axis value})
    variant_axes: list[dict[str, float]] = dataclasses.field(default_factory=lambda: [{}])

    @property
    def bisection(self) -> bool:
        return self.hs_grid is None

    @property
    def judged_in(self) -> str:
        return "receiving deck frame" if self.receiver is not None else "rotator frame A"

    @property
    def sha256(self) -> str:
        return hashlib.sha256((self.text + self.base_text).encode()).hexdigest()

    def error(self, table: str | None, key: str | None, message: str) -> CampaignError:
        return _error(self.path, self.text, table, key, message)

    def variant_params(self, variant: int) -> dict[str, float]:
        p = dict(self.params)
        p.update(self.variants[variant])
        return p

    def robot_params(self, variant: int) -> dict[str, float]:
        """Every parameter a case of `variant` sets: the preset's (less the design sea when
        each case gets its own, less the initial state when a receiver sets the set point),
        then the campaign's [params] and the variant's values."""
        base = dict((self.preset or {}).get("params", {}))
        drop = [k for k in base if (self.design_sea and k.startswith("sea."))
                or (self.receiver is not None and k.startswith("initial."))]
        for k in drop:
            del base[k]
        base.update(self.variant_params(variant))
        return base

    def scenario(self, case: Case, stop_time: float | None = None) -> dict[str, Any]:
        """The scenario of a case (the schema of core/src/runner/scenario.rs) as TOML's data."""
        preset = self.preset or {}
        s: dict[str, Any] = {
            "name": f"{self.name}-v{case.variant}-tp{case.tp:g}-h{case.heading:g}"
                    f"-hs{case.hs:g}-s{case.seed}",
            "stop_time": stop_time if stop_time is not None else self.duration,
            "output_interval": self.output_interval,
        }
        if self.design_sea:
            s["design_sea"] = "motion"
        s["params"] = dict(sorted(self.robot_params(case.variant).items()))
        rotator: dict[str, Any] = {"kind": "sea"}
        base_rotator = preset.get("rotator", {})
        point = self.point if self.point is not None else base_rotator.get("point")
        if point is not None:
            rotator["point"] = list(point)
        sea = {k: v for k, v in base_rotator.get("sea", {}).items()
               if k not in ("hs", "tp", "heading", "seed", "components", "spectrum")}
        sea.update({"hs": case.hs, "tp": case.tp, "heading": math.radians(case.heading),
                    "seed": case.seed, "components": self.components})
        sea["spectrum"] = {"Jonswap": {"gamma": self.gamma}}
        rotator["sea"] = sea
        if "response" in base_rotator:
            rotator["response"] = base_rotator["response"]
        s["rotator"] = rotator
        if self.receiver is None and "targets" in preset:
            s["targets"] = preset["targets"]
        for name, table in (("receiver", self.receiver), ("landing", self.landing)):
            if table is not None:
                s[name] = dict(table)
        return s

    def scenario_toml(self, case: Case, stop_time: float | None = None) -> str:
        """The scenario file of a case."""
        return "\n".join(to_toml(self.scenario(case, stop_time))) + "\n"

    def case_id(self, case: Case) -> str:
        """Stable name of a case: a hash of its scenario less its name (the campaign's and the
        variant's, which change no result), so a rerun finds the finished cases, a changed
        campaign does not reuse stale ones, and two campaigns that run the same case (a sizing
        curve's variant that is the study) give it the same name."""
        scenario = self.scenario(case)
        scenario.pop("name", None)
        return hashlib.sha256("\n".join(to_toml(scenario)).encode()).hexdigest()[:16]


def _toml_key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k)


def _toml_value(v: Any) -> str:
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, str):
        return json.dumps(v)
    return _num(v)


def to_toml(d: dict[str, Any], prefix: str = "") -> list[str]:
    """TOML lines of nested tables of numbers, strings, lists and tables (scalars first)."""
    lines = [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in d.items() if not isinstance(v, dict)]
    for k, v in d.items():
        if isinstance(v, dict):
            name = f"{prefix}.{_toml_key(k)}" if prefix else _toml_key(k)
            inner = to_toml(v, name)
            # a table of tables only needs no header of its own
            header = [] if inner and inner[0] == "" else ["", f"[{name}]"]
            lines += [*header, *inner]
    return lines


def _num(v: float) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    return repr(float(v))


def _error(path: Path, text: str, table: str | None, key: str | None, message: str):
    line = line_of(text, table, key) or (line_of(text, table, None) if table else None)
    where = f"{path}:{line}" if line else f"{path}"
    name = ".".join(x for x in (table, key) if x)
    return CampaignError(f"{where}: {name}: {message}" if name else f"{where}: {message}")


def _number(check, table, key, value, *, positive=False, non_negative=False, integer=False):
    ok_type = isinstance(value, int) if integer else isinstance(value, (int, float))
    if isinstance(value, bool) or not ok_type:
        kind = "an integer" if integer else "a number"
        raise check(table, key, f"{value!r} must be {kind}")
    if not math.isfinite(value):
        raise check(table, key, f"{value!r} must be finite")
    if positive and not value > 0:
        raise check(table, key, f"{value!r} must be positive")
    if non_negative and value < 0:
        raise check(table, key, f"{value!r} must be >= 0")
    return value


def load(path: str | Path) -> Campaign:
    """Reads and checks a campaign file."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise CampaignError(f"{path}: {e.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise CampaignError(f"{path}: {e}") from None
    base_path, base_text, base = _base(path, text, data)

    def check(table, key, message):
        # a key the file takes from its base is reported where the base sets it
        if base and line_of(text, table, key) is None and _has(base, table, key):
            return _error(base_path, base_text, table, key, message)
        return _error(path, text, table, key, message)

    data = _merged(base, data) if base else data

    for key in data:
        if key not in TOP_KEYS:
            raise check(None, key, f"unknown key (known: {', '.join(sorted(TOP_KEYS))})")

    def table(name: str, known: set[str] | None) -> dict:
        t = data.get(name, {})
        if not isinstance(t, dict):
            raise check(None, name, "must be a table")
        if known is not None:
            for key in t:
                if key not in known:
                    raise check(name, key, f"unknown key (known: {', '.join(sorted(known))})")
        return t

    def required(key):
        if key not in data:
            raise check(None, None, f"missing key {key!r}")
        return data[key]

    def number_list(key, **kw):
        v = required(key)
        if not isinstance(v, list) or not v:
            raise check(None, key, f"{v!r} must be a non-empty list")
        for x in v:
            _number(check, None, key, x, **kw)
        if len(set(v)) != len(v):
            raise check(None, key, f"{v!r} has repeated values")
        return v

    name = data.get("name", path.stem)
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        raise check(None, "name", f"{name!r} must be letters, digits, '_', '.' or '-'")
    duration = _number(check, None, "duration", required("duration"), positive=True)
    interval = _number(
        check, None, "output_interval", data.get("output_interval", 0.1), positive=True
    )
    if interval > duration:
        raise check(None, "output_interval", f"{interval} must not exceed duration {duration}")
    timeout = _number(check, None, "timeout", data.get("timeout", 600), positive=True)
    tp = [float(x) for x in number_list("tp", positive=True)]
    headings = [float(x) for x in number_list("headings")]
    seeds = number_list("seeds", integer=True, non_negative=True)

    hs = table("hs", HS_KEYS)
    if not hs:
        raise check(None, "hs", "missing table [hs]: give grid = [...] or min, max, tolerance")
    grid = hs_min = hs_max = tol = None
    if "grid" in hs:
        if set(hs) - {"grid"}:
            extra = sorted(set(hs) - {"grid"})[0]
            raise check("hs", extra, "give either grid or min/max/tolerance, not both")
        grid = hs["grid"]
        if not isinstance(grid, list) or not grid:
            raise check("hs", "grid", f"{grid!r} must be a non-empty list")
        for x in grid:
            _number(check, "hs", "grid", x, non_negative=True)
        if sorted(set(grid)) != list(grid):
            raise check("hs", "grid", f"{grid!r} must increase")
        grid = [float(x) for x in grid]
    else:
        for key in ("min", "max", "tolerance"):
            if key not in hs:
                raise check("hs", None, f"missing key {key!r} (or give grid = [...])")
        hs_min = float(_number(check, "hs", "min", hs["min"], non_negative=True))
        hs_max = float(_number(check, "hs", "max", hs["max"], positive=True))
        tol = float(_number(check, "hs", "tolerance", hs["tolerance"], positive=True))
        if not hs_min < hs_max:
            raise check("hs", "max", f"{hs_max} must exceed min = {hs_min}")

    params = {}
    for key, v in table("params", None).items():
        if isinstance(v, bool):
            v = int(v)
        params[key] = _number(check, "params", key, v)
    vary = table("vary", None)
    axes = []
    for key, values in vary.items():
        if isinstance(values, dict):
            axes.append(_linked_axis(check, params, key, values))
            continue
        if not isinstance(values, list) or not values:
            raise check("vary", key, f"{values!r} must be a non-empty list of values")
        if key in params:
            raise check("vary", key, "is also set in [params]")
        axes.append([({key: v}, {}) for v in _numbers(check, "vary", key, values)])
    named = [name for a in axes for name in a[0][0]]
    for name in {n for n in named if named.count(n) > 1}:
        raise check("vary", None, f"{name} is varied by more than one axis")
    variants, variant_axes = [{}], [{}]
    if axes:
        combos = list(itertools.product(*axes))
        variants = [{k: v for p, _ in combo for k, v in p.items()} for combo in combos]
        variant_axes = [{k: v for _, a in combo for k, v in a.items()} for combo in combos]

    crit = table("criteria", set(CRITERIA))
    limits = []
    sources = []
    for k, v in crit.items():
        c = CRITERIA[k]
        if isinstance(v, dict):
            for key in v:
                if key not in CRITERION_KEYS:
                    raise check("criteria", k, f"unknown key {key!r} (known: value, source)")
            src = v.get("source")
            if src is not None and (not isinstance(src, str) or not src.strip()):
                raise check("criteria", k, f"source = {src!r} must be a non-empty text")
            if "value" not in v:
                raise check("criteria", k, "no value" + ("" if src else " and no source")
                            + ": give value = a number (and source = where it comes from)")
            if src:
                sources.append((k, src.strip()))
            v = v["value"]
        v = float(_number(check, "criteria", k, v, non_negative=(k != "least_margin_min")))
        if c.fraction and v > 1:
            raise check("criteria", k, f"{v!r} is a share: it must lie between 0 and 1")
        limits.append((k, v))
    criteria = Criteria(tuple(limits), tuple(sources))

    rule = table("pass_rule", PASS_RULE_KEYS)
    name_ = rule.get("rule", "fragility")
    if name_ not in PASS_RULES:
        raise check("pass_rule", "rule", f"{name_!r} must be one of {', '.join(PASS_RULES)}")
    share: dict[str, Any] = {}
    for key in ("quantile", "confidence", "target", "target_catastrophic"):
        if key in rule:
            v = float(_number(check, "pass_rule", key, rule[key]))
            if not 0 < v < 1:
                raise check("pass_rule", key, f"{v!r} must lie strictly between 0 and 1")
            share[key] = v
    for key, least in (("seeds_near_limit", 2), ("bootstrap", 100)):
        if key in rule:
            v = _number(check, "pass_rule", key, rule[key], integer=True)
            if v < least:
                raise check("pass_rule", key, f"{v!r} must be at least {least}")
            share[key] = int(v)
    for key in share:
        if name_ != "fragility" and key in FRAGILITY_KEYS:
            raise check("pass_rule", key, "applies to rule = \"fragility\" only")
        if name_ != "gumbel" and key == "quantile":
            raise check("pass_rule", key, "applies to rule = \"gumbel\" only")
        if name_ == "every-seed" and key == "confidence":
            raise check("pass_rule", key, "does not apply to rule = \"every-seed\"")
    pass_rule = PassRule(name_, **share)
    if name_ == "fragility" and not pass_rule.target_catastrophic < pass_rule.target:
        raise check("pass_rule", "target_catastrophic" if "target_catastrophic" in share
                    else "target", f"target_catastrophic = {pass_rule.target_catastrophic:g} "
                    f"must lie below target = {pass_rule.target:g} (a catastrophic outcome is "
                    "a failure too)")
    if name_ == "fragility" and grid is not None and len(grid) < 2:
        raise check("hs", "grid", f"{grid!r}: the fragility rule fits P(fail | Hs) over the "
                    "levels of a cell and needs at least two (or a bisection)")
    sea = table("sea", SEA_KEYS)
    components = _number(check, "sea", "components", sea.get("components", 200), integer=True)
    if not 1 <= components <= 100_000:
        raise check("sea", "components", f"{components} must be between 1 and 100000")
    gamma = float(_number(check, "sea", "gamma", sea.get("gamma", 3.3), positive=True))
    op = table("operability", OPERABILITY_KEYS)
    alpha = _alpha(check, op)
    scatter = None
    if "scatter" in op:
        if not isinstance(op["scatter"], str):
            raise check("operability", "scatter", f"{op['scatter']!r} must be a file name")
        scatter = (path.parent / op["scatter"]).resolve()
        if not scatter.is_file():
            raise check("operability", "scatter", f"{scatter} does not exist")

    def vector(tbl, key, v):
        if not isinstance(v, list) or len(v) != 3:
            raise check(tbl, key, f"{v!r} must be a list of 3 numbers")
        return [float(_number(check, tbl, key, x)) for x in v]

    point = None
    rot = table("rotator", ROTATOR_KEYS)
    if "point" in rot:
        point = vector("rotator", "point", rot["point"])
    ship_to_ship = {}
    for section, known in (("receiver", RECEIVER_KEYS), ("landing", LANDING_KEYS)):
        if section not in data:
            continue
        t = table(section, known)
        optional = LANDING_OPTIONAL if section == "landing" else set()
        for key in sorted(known - optional):
            if key not in t:
                raise check(section, None, f"missing key {key!r}")
        given = {
            k: vector(section, k, v) if k == "deck"
            else int(_number(check, section, k, v)) if section == "landing" and k in LANDING_CODES
            else float(_number(check, section, k, v))
            for k, v in t.items()
        }
        if section == "landing":
            given = _landing(check, given)
        ship_to_ship[section] = given
    if len(ship_to_ship) == 1:
        (given,) = ship_to_ship
        other = "landing" if given == "receiver" else "receiver"
        raise check(given, None, f"needs a [{other}] table too")

    preset = preset_path = preset_sha = None
    if "preset" in data:
        preset_path, preset, preset_sha = _preset(check, path, data["preset"])
        if "receiver" in preset and "receiver" not in ship_to_ship:
            for section in ("receiver", "landing"):
                ship_to_ship[section] = preset.get(section)
    design = data.get("design_sea")
    if design is None:
        # the campaign fixes the design sea when its own [params] or [vary] give it
        design = "fixed" if any(k.startswith("sea.") for k in [*params, *named]) else "motion"
    if design not in ("motion", "fixed"):
        raise check(None, "design_sea", f"{design!r} must be \"motion\" or \"fixed\"")
    if design == "motion":
        for tbl, keys in (("params", params), ("vary", named)):
            for k in keys:
                if k.startswith("sea."):
                    raise check(tbl, k, "design_sea = \"motion\" sets the design sea: "
                                "remove it, or set design_sea = \"fixed\"")

    return Campaign(
        path=path,
        text=text,
        base_text=base_text,
        name=name,
        duration=float(duration),
        output_interval=float(interval),
        timeout=float(timeout),
        tp=tp,
        headings=headings,
        seeds=list(seeds),
        hs_grid=grid,
        hs_min=hs_min,
        hs_max=hs_max,
        hs_tolerance=tol,
        params=params,
        variants=variants,
        variant_axes=variant_axes,
        criteria=criteria,
        components=int(components),
        gamma=gamma,
        scatter=scatter,
        point=point,
        receiver=ship_to_ship.get("receiver"),
        landing=ship_to_ship.get("landing"),
        preset=preset,
        preset_path=preset_path,
        preset_sha256=preset_sha,
        design_sea=design == "motion",
        pass_rule=pass_rule,
        alpha=alpha,
    )


def _base(path: Path, text: str, data: dict) -> tuple[Path | None, str, dict | None]:
    """The campaign `base = "FILE.toml"` names (relative to this file's folder), its path, text
    and data: the file then changes only what it sets (`_merged`). The base's own file paths
    (`preset`, `[operability] scatter`) are read from the base's folder. A base has no base of
    its own."""
    if "base" not in data:
        return None, "", None
    given = data["base"]
    if not isinstance(given, str) or not given:
        raise _error(path, text, None, "base", f"{given!r} must be a campaign file's name")
    base_path = path.parent / given
    try:
        base_text = base_path.read_text()
        base = tomllib.loads(base_text)
    except OSError as e:
        raise _error(path, text, None, "base", f"{base_path}: {e.strerror}") from None
    except tomllib.TOMLDecodeError as e:
        raise _error(path, text, None, "base", f"{base_path}: {e}") from None
    if "base" in base:
        raise _error(base_path, base_text, None, "base", "a base campaign has no base")
    # the base's paths, from its folder
    if isinstance(base.get("preset"), str):
        base["preset"] = str((base_path.parent / base["preset"]).resolve())
    op = base.get("operability")
    if isinstance(op, dict) and isinstance(op.get("scatter"), str):
        op["scatter"] = str((base_path.parent / op["scatter"]).resolve())
    return base_path, base_text, base


def _merged(base: dict, own: dict) -> dict:
    """The base's settings with the file's own over them, table by table (a table the file
    sets replaces none of the base's other keys; `[vary]` is the file's alone)."""
    out = {k: v for k, v in base.items() if k != "vary"}
    for k, v in own.items():
        if k == "base":
            continue
        if isinstance(v, dict) and isinstance(out.get(k), dict) and k != "vary":
            out[k] = {**out[k], **v}
        else:
            out[k] = v
    return out


def _has(data: dict, table: str | None, key: str | None) -> bool:
    """Whether `data` has the table `table` (dotted; None: the top level) and, given, `key`
    in it."""
    t = data
    for part in (table.split(".") if table else []):
        t = t.get(part) if isinstance(t, dict) else None
    return isinstance(t, dict) and (key is None or key in t)


def _numbers(check, table: str, key: str, values) -> list[float]:
    out = []
    for v in values:
        if isinstance(v, bool):
            v = int(v)
        out.append(_number(check, table, key, v))
    return out


def _linked_axis(check, params: dict, name: str, given: dict) -> list[tuple[dict, dict]]:
    """A [vary.NAME] table: one axis whose i-th variant sets every parameter to its i-th value,
    drawn against `axis` (its i-th value, say a scale factor of a geometry). Returns the axis's
    steps as (parameters, {NAME: axis value})."""
    table = f"vary.{name}"
    axis = given.get("axis")
    if not isinstance(axis, list) or not axis:
        raise check(table, "axis" if "axis" in given else None,
                    "needs axis = [the value of each step], the values the report draws against")
    xs = _numbers(check, table, "axis", axis)
    lists = {}
    for key, values in given.items():
        if key == "axis":
            continue
        if not isinstance(values, list) or len(values) != len(xs):
            raise check(table, key, f"{values!r} must be a list of {len(xs)} values, one per "
                        "value of axis")
        if key in params:
            raise check(table, key, "is also set in [params]")
        lists[key] = _numbers(check, table, key, values)
    if not lists:
        raise check(table, None, "names no parameter: give \"NAME\" = [one value per axis step]")
    return [({k: v[i] for k, v in lists.items()}, {name: x}) for i, x in enumerate(xs)]


def _preset(check, path: Path, value) -> tuple[Path, dict, str]:
    """The preset scenario file: read, parsed and checked for a sea rotator."""
    if not isinstance(value, str):
        raise check(None, "preset", f"{value!r} must be a file name")
    p = (path.parent / value).resolve()
    try:
        raw = p.read_bytes()
        data = tomllib.loads(raw.decode())
    except OSError as e:
        raise check(None, "preset", f"{p}: {e.strerror}") from None
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise check(None, "preset", f"{p}: {e}") from None
    for key in data:
        if key not in PRESET_KEYS:
            raise check(None, "preset", f"{p}: unknown key {key!r}")
    rot = data.get("rotator", {})
    if rot.get("kind", "sea") != "sea":
        raise check(None, "preset", f"{p}: [rotator] kind = {rot.get('kind')!r}: a campaign "
                    "needs a \"sea\" rotator")
    return p, data, hashlib.sha256(raw).hexdigest()


def _landing(check, given: dict) -> dict:
    """[landing] with `lowering` (s) or `speed` (m/s, the lowering's peak speed): one of them."""
    if ("lowering" in given) == ("speed" in given):
        raise check("landing", None, "give either lowering (s) or speed (m/s)")
    if "speed" in given:
        speed = given.pop("speed")
        if not speed > 0:
            raise check("landing", "speed", f"{speed!r} must be positive")
        # the quintic smoothstep's peak rate is 15/8 of height / lowering
        given["lowering"] = 15.0 / 8.0 * given["height"] / speed if given["height"] > 0 else 1.0
    return given


def _alpha(check, op: dict) -> dict | None:
    """[operability] alpha: a number in (0, 1]. The DNV-ST-N001 table by name is refused: its
    values could not be confirmed from the standard's text (docs/operability.md)."""
    if "alpha" not in op:
        for key in ("operation_period", "forecast"):
            if key in op:
                raise check("operability", key, "needs alpha")
        return None
    a = op["alpha"]
    if isinstance(a, str):
        if a.lower() == "dnv-st-n001":
            raise check("operability", "alpha", "the DNV-ST-N001 alpha table is not built in: "
                        "its values could not be confirmed from the standard's text "
                        "(docs/operability.md, 'Alpha factors'); give alpha as the number "
                        "your copy of the standard gives for the operation's period, forecast "
                        "and design Hs")
        raise check("operability", "alpha", f"{a!r} must be a number in (0, 1]")
    a = float(_number(check, "operability", "alpha", a, positive=True))
    if a > 1:
        raise check("operability", "alpha", f"{a!r} must not exceed 1 (OP_WF = alpha OP_LIM)")
    out: dict[str, Any] = {"mode": "number", "value": a}
    if "operation_period" in op:
        out["operation_period"] = float(
            _number(check, "operability", "operation_period", op["operation_period"],
                    positive=True))
        if out["operation_period"] >= 72:
            raise check("operability", "operation_period",
                        f"{out['operation_period']!r} h: a weather-restricted operation's "
                        "planned period is under 72 h (DNV-ST-N001)")
    if "forecast" in op:
        if not isinstance(op["forecast"], str):
            raise check("operability", "forecast", f"{op['forecast']!r} must be text")
        out["forecast"] = op["forecast"]
    return out


def param_error(campaign: Campaign, variant: int, message: str) -> CampaignError:
    """Turns cablesim's refusal of a variant's parameters into an error at the campaign line
    that set the parameter cablesim names."""
    for name in campaign.variant_params(variant):
        if name in message:
            tables = ["params"]
            if name in campaign.variants[variant]:
                tables = ["vary", *(f"vary.{a}" for a in campaign.variant_axes[variant])]
            table = next((t for t in tables if line_of(campaign.text, t, name) is not None),
                         tables[0])
            return campaign.error(table, name, message.strip())
    return campaign.error("params", None, message.strip())


def describe(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)
