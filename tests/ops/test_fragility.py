"""The fragility pass rule (cableops.fragility, cableops.rules.fragility_cell) on synthetic cells
whose failure probability is known: the limit's interval covers the truth as often as it says,
a thin fit warns, complete separation gives a finite limit, the catastrophic bound is the exact
binomial one; and the campaign file's bad inputs exit 2 with the file, line and key."""

from __future__ import annotations

import math
import subprocess

import numpy as np
import pytest
from scipy import special, stats

from cableops import fragility as fr
from cableops import rules
from cableops.campaign import Criteria, PassRule

from opsbase import CABLEOPS

TARGET = 0.1
# the study's bisection: 0.5 to 4.5 m to 0.25 m, 3 seeds, then 10 near the limit
PLAN = fr.Plan(target=TARGET, base_seeds=3, hs_min=0.5, hs_max=4.5, tolerance=0.25)
RULE = PassRule("fragility", target=TARGET, bootstrap=1000)
CRIT = Criteria((("effector_error_max", 0.05),))


def record(hs: float, seed: int, failed: bool, lost: bool = False) -> dict:
    """A case's record as cableops keeps it: a completed run whose effector error passes or
    exceeds the criterion, or a run that lost control."""
    if lost:
        return {"case": {"hs": hs, "seed": seed}, "status": "control_lost",
                "summary": {"outcome": "control_lost", "control_lost": {"time": 9.0}}}
    e = 0.08 if failed else 0.01
    return {"case": {"hs": hs, "seed": seed}, "status": "completed",
            "summary": {"outcome": "completed", "tracking": {"effector": {"position": {"max": e}}}}}


def truth_of(median: float, slope: float):
    a = -slope * math.log(median)
    limit = math.exp((math.log(TARGET / (1 - TARGET)) - a) / slope)
    return (lambda h: float(special.expit(a + slope * math.log(h)))), limit


def test_the_limits_interval_covers_the_true_limit_as_often_as_it_says():
    """1000 cells, each with its own curve (median Hs 1.5-3.5 m, slope 3-8 in ln Hs: P from
    0.1 to 0.9 over a factor 1.7-4.3 in Hs), sampled by the campaign's own plan. 200 bootstrap
    draws a cell instead of the default 1000: the interval's half-width is half the spread of
    the draws' central 90 %, which 200 draws give within about 6 % (the standard error of the
    5 % and 95 % quantiles of 200 normal draws, relative to their distance), moving a 90 %
    interval's coverage by about a point; with 1000 draws the same cells cover 90.4 % against
    88.5 % (seed 1 of the measurement), and 1000 cells measure the coverage to +- 1 point (one
    standard error)."""
    rng = np.random.default_rng(20261224)
    hits = below = above = 0
    cells = 1000
    for _ in range(cells):
        truth, limit = truth_of(rng.uniform(1.5, 3.5), rng.uniform(3.0, 8.0))
        hs, y, curve = fr.simulate(PLAN, truth, rng)
        u = fr.parametric_uniforms(len(hs), 200, rng)
        lo, hi, _, _ = fr.limit_interval(hs, y, curve, TARGET, 0.9, float(hs.max()), u)
        hits += lo <= limit <= hi
        below += limit < lo
        above += limit > hi
    share = hits / cells
    assert 0.87 <= share <= 0.93, (share, below / cells, above / cells)
    # neither tail carries the misses alone
    assert below > 0.02 * cells and above > 0.02 * cells, (below, above)


def test_the_plan_runs_ten_seeds_near_the_limit_and_a_cell_with_three_warns():
    rng = np.random.default_rng(3)
    truth, limit = truth_of(2.5, 5.0)
    hs, y, curve = fr.simulate(PLAN, truth, rng)
    recs = [record(h, i, bool(f)) for i, (h, f) in enumerate(zip(hs, y))]
    cell = rules.fragility_cell(CRIT, RULE, PLAN, recs)
    near = [lv for lv in cell["levels"] if lv["near_limit"]]
    assert len(near) >= 2 and all(lv["cases"] >= 10 for lv in near), cell["levels"]
    assert all(abs(lv["hs"] - cell["hs_limit"]) <= 2 * 0.25 + 1e-9 or lv["hs"] in
               (max(l["hs"] for l in cell["levels"] if l["hs"] <= cell["hs_limit"]),
                min(l["hs"] for l in cell["levels"] if l["hs"] > cell["hs_limit"]))
               for lv in near)
    assert cell["warning"] is None
    assert cell["hs_limit_low"] < cell["hs_limit"] < cell["hs_limit_high"]
    assert cell["binding"] == "effector_error_max"
    # the same cell sampled with 3 seeds everywhere: the warning fires, naming the levels
    thin = fr.Plan(target=TARGET, base_seeds=3, near_seeds=3, hs_min=0.5, hs_max=4.5,
                   tolerance=0.25)
    hs3, y3, _ = fr.simulate(thin, truth, np.random.default_rng(3))
    assert max(np.unique(hs3, return_counts=True)[1]) == 3
    recs3 = [record(h, i, bool(f)) for i, (h, f) in enumerate(zip(hs3, y3))]
    cell3 = rules.fragility_cell(CRIT, RULE, thin, recs3)
    assert cell3["warning"] is not None and "fewer than 10" in cell3["warning"], cell3
    assert "(3)" in cell3["warning"]


def test_complete_separation_gives_a_finite_limit_and_a_wide_interval():
    # every case below 2 m passes, every case from 2 m fails: the plain maximum-likelihood
    # slope is infinite
    recs = [record(h, s, h >= 2.0) for h in (1.0, 1.5, 1.75, 2.0, 2.5, 3.0) for s in range(10)]
    cell = rules.fragility_cell(CRIT, RULE, PLAN, recs)
    assert math.isfinite(cell["fit"]["b"]) and cell["fit"]["b"] > 0 and cell["fit"]["converged"]
    assert 1.0 < cell["hs_limit"] < 2.0, cell["hs_limit"]
    lo, hi = cell["hs_limit_low"], cell["hs_limit_high"]
    assert math.isfinite(lo) and math.isfinite(hi) and lo < cell["hs_limit"] < hi
    # wide: the cases cannot tell where between the last passing level (1.75 m) and the first
    # failing one (2.0 m) the curve rises, and the interval spans that gap (to the profile
    # grid's step, 2 % in Hs), where a step function (or the bootstrap, whose draws are all
    # separated too) would claim an exact answer
    assert lo <= 1.75 * 1.021 and hi >= 2.0 / 1.021, (lo, hi)
    assert cell["interval_method"].startswith("profile likelihood")
    # every case passes: the limit is the highest level run, "at least", and finite
    ok = rules.fragility_cell(CRIT, RULE, PLAN, [record(h, s, False) for h in (0.5, 4.5)
                                                 for s in range(10)])
    assert ok["hs_limit"] == 4.5 and ok["at_highest_level"] and ok["binding"] is None
    # every case fails: a finite limit below the levels run
    bad = rules.fragility_cell(CRIT, RULE, PLAN, [record(h, s, True) for h in (0.5, 4.5)
                                                  for s in range(10)])
    assert 0 <= bad["hs_limit"] < 0.5 and math.isfinite(bad["hs_limit_high"])


def test_the_catastrophic_bound_is_the_exact_binomial_one():
    # the exact one-sided 95 % bound: with none of n failing, 1 - 0.05^(1/n), about 3/n
    for n in (10, 30, 100, 300):
        assert fr.clopper_pearson_upper(0, n) == pytest.approx(1 - 0.05 ** (1 / n), rel=1e-9)
        if n >= 30:
            assert fr.clopper_pearson_upper(0, n) == pytest.approx(3 / n, rel=0.06)
    # with k failing: the binomial tail P(X <= k | p) = 0.05 at the bound
    for k, n in ((1, 20), (3, 40)):
        p = fr.clopper_pearson_upper(k, n)
        assert stats.binom.cdf(k, n, p) == pytest.approx(0.05, abs=1e-9)
    assert fr.cases_needed(0.01) == 299 and 1 - 0.05 ** (1 / 299) <= 0.01 < 1 - 0.05 ** (1 / 298)
    # built cells: 20 cases at 1.0 m pass, 20 at 2.0 m with one loss of control, 20 at 3.0 m
    # all lost
    recs = ([record(1.0, s, False) for s in range(20)]
            + [record(2.0, s, False, lost=(s == 0)) for s in range(20)]
            + [record(3.0, s, True, lost=True) for s in range(20)])
    cell = rules.fragility_cell(CRIT, RULE, PLAN, recs)
    # the cases at the levels near the limit and at or above it (failure grows with Hs: their
    # probability is at least the limit's)
    levels = {lv["hs"] for lv in cell["levels"]
              if lv["near_limit"] and lv["hs"] >= cell["hs_limit"] - 1e-9}
    assert levels
    above = [r for r in recs if r["case"]["hs"] in levels]
    k = sum(r["status"] == "control_lost" for r in above)
    assert cell["catastrophic_cases_at_or_above_limit"] == len(above)
    assert cell["catastrophic_at_or_above_limit"] == k
    assert cell["catastrophic_upper_95"] == pytest.approx(
        float(stats.beta.ppf(0.95, k + 1, len(above) - k)), rel=1e-12)
    assert cell["cases_for_catastrophic_target"] == 299
    # the loss of control has its own, lower, target: it binds here
    assert cell["binding"] == "control_lost"
    assert cell["hs_limit"] == pytest.approx(cell["hs_limit_catastrophic"])
    assert cell["hs_limit"] < cell["hs_limit_any_failure"]


def test_the_firth_fit_matches_plain_maximum_likelihood_on_plenty_of_data():
    rng = np.random.default_rng(5)
    hs = np.repeat(np.linspace(1.0, 4.0, 13), 400)
    p = special.expit(-8.0 + 7.0 * np.log(hs))
    y = rng.random(len(hs)) < p
    curve = fr.fit(hs, y)
    # statsmodels-free check: the plain score is near zero at the penalised estimate
    q = special.expit(curve.a + curve.b * np.log(hs))
    score = np.array([np.sum(y - q), np.sum((y - q) * np.log(hs))])
    assert np.all(np.abs(score) < 2.0), score
    assert curve.b == pytest.approx(7.0, rel=0.1) and curve.a == pytest.approx(-8.0, rel=0.1)


BAD_BASE = """name = "bad"
duration = 8.0
tp = [9.7]
headings = [40]
seeds = [1, 2]
"""


@pytest.mark.parametrize("body, where, key", [
    (BAD_BASE + "[hs]\nmin = 0.5\nmax = 3.0\ntolerance = 0.5\n[pass_rule]\nrule = \"fragility\"\n"
     "target = 1.5\n", 12, "pass_rule.target"),
    (BAD_BASE + "[hs]\nmin = 0.5\nmax = 3.0\ntolerance = 0.5\n[pass_rule]\ntarget = 0\n",
     11, "pass_rule.target"),
    (BAD_BASE + "[hs]\ngrid = [2.0]\n", 7, "hs.grid"),
    (BAD_BASE + "[hs]\nmin = 0.5\nmax = 3.0\ntolerance = 0.5\n[pass_rule]\n"
     "target_catastrophic = 0.2\n", 11, "pass_rule.target_catastrophic"),
    (BAD_BASE + "[hs]\nmin = 0.5\nmax = 3.0\ntolerance = 0.5\n[criteria]\nslip_max = {}\n",
     11, "criteria.slip_max"),
])
def test_bad_fragility_input_exits_2_with_the_file_line_and_key(tmp_path, body, where, key):
    p = tmp_path / "bad.toml"
    p.write_text(body)
    # --scheduler points nowhere: the error must come before any cluster (or cablesim) starts
    proc = subprocess.run([str(CABLEOPS), "run", str(p), "--out", str(tmp_path / "out"),
                           "--scheduler", "tcp://127.0.0.1:9", "--cablesim", "/nonexistent"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert f"{p}:{where}: {key}:" in proc.stderr, proc.stderr
    assert not (tmp_path / "out").exists()
