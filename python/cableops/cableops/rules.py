"""Pass rules (docs/operability.md, "The pass rule").

The default, `fragility`, judges a cell from all its cases at once (`case_outcome`,
`fragility_cell`, and the fit itself in cableops.fragility). The two others judge one Hs level
from its seeds:

A criterion's figure for one case (the largest placement error over the operation, the least
tension over its static one, ...) is a random variable across wave seeds. With the rule
`gumbel`, each criterion's figures over a level's seeds are fitted by maximum likelihood with a
Gumbel distribution of maxima (minima for a lower bound: fitted as the maxima of the negated
figure), and the level passes when its `quantile` (0.9 by default) is within the limit for every
criterion. A seed that lost control, or whose run has no figure, is an exceedance: it is censored
beyond the limit (known to lie there, not where), and the quantile is that of the censored sample
(`fit_criterion`). More seeds then narrow the quantile's interval instead of lowering it, as a
worst-of-N rule would.

The quantile's interval (`confidence`, 0.9 by default, two-sided) is the delta method on the
inverse of the observed information of the fit. `every-seed` keeps the former rule: a level
passes when every seed meets every criterion.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import stats

from cableops.campaign import Criteria, PassRule

EULER_GAMMA = 0.5772156649015329


@dataclasses.dataclass
class Fit:
    """A Gumbel fit of one criterion over a level's seeds, in the criterion's own sign (for a
    lower bound, `quantile` is the low quantile of the figure)."""

    criterion: str
    limit: float
    seeds: int
    censored: int
    location: float | None
    scale: float | None
    quantile: float  # the statistic the rule compares with the limit
    low: float | None  # its confidence interval
    high: float | None
    passed: bool


def _nll(theta, x):
    mu, log_beta = theta
    z = (x - mu) / math.exp(log_beta)
    return -float(np.sum(-log_beta - z - np.exp(-z)))


def _hessian(f, x0, steps):
    n = len(x0)
    h = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            ei = np.eye(n)[i] * steps[i]
            ej = np.eye(n)[j] * steps[j]
            h[i, j] = (f(x0 + ei + ej) - f(x0 + ei - ej) - f(x0 - ei + ej) + f(x0 - ei - ej)) / (
                4 * steps[i] * steps[j])
    return h


def gumbel_fit(x: np.ndarray, scale_floor: float):
    """Maximum-likelihood (location, scale) of a Gumbel distribution of maxima over x, and the
    covariance of (location, log scale) from the observed information (None with fewer than
    three values). The scale is kept above scale_floor: identical seeds would make it zero."""
    if len(x) >= 2 and np.ptp(x) > scale_floor:
        mu, beta = (float(v) for v in stats.gumbel_r.fit(x))
    else:
        beta = scale_floor
        mu = float(np.mean(x)) - EULER_GAMMA * beta
    if beta < scale_floor:
        beta = scale_floor
    cov = None
    if len(x) >= 3 and beta > scale_floor:
        theta = np.array([mu, math.log(beta)])
        h = _hessian(lambda th: _nll(th, x), theta, np.array([1e-3 * beta, 1e-3]))
        try:
            cov = np.linalg.inv(h)
            if not np.all(np.isfinite(cov)) or cov[0, 0] < 0 or cov[1, 1] < 0:
                cov = None
        except np.linalg.LinAlgError:
            cov = None
    return mu, beta, cov


def _censor(name: str, bound: str, limit: float, values: list[float | None], rule: PassRule):
    """(sign, signed limit, the signed figures, the censored share p0, None), or a failed Fit
    in the last place when too many seeds have no figure (p0 >= 1 - q): the preamble of both
    rules, which judge a lower bound as the upper bound of the negated figure."""
    sign = 1.0 if bound == "max" else -1.0
    x = np.array([sign * v for v in values if v is not None and math.isfinite(v)])
    n = len(values)
    p0 = (n - len(x)) / n if n else 1.0
    lost = None
    if len(x) == 0 or p0 >= 1 - rule.quantile:
        lost = Fit(name, limit, n, n - len(x), None, None, sign * math.inf, None, None, False)
    return sign, sign * limit, x, p0, lost


def fit_criterion(name: str, bound: str, limit: float, values: list[float | None],
                  rule: PassRule) -> Fit:
    """The Gumbel pass rule for one criterion over a level's seeds (None: the seed lost control
    or has no figure).

    The seeds without a figure, a share p0, are exceedances of unknown size: censored beyond the
    limit. The others are fitted with a Gumbel distribution F. The level's statistic is the
    quantile q of that censored sample, the value x with p0 + (1 - p0) (1 - F(x)) = 1 - q:
    F^-1(q / (1 - p0)) while p0 < 1 - q, and beyond the limit (infinite) otherwise. A lost
    seed so raises the quantile the survivors are judged at: it is never dropped."""
    sign, lim, x, p0, lost = _censor(name, bound, limit, values, rule)
    if lost is not None:
        return lost
    n, n_cens = len(values), len(values) - len(x)
    floor = max(1e-6 * max(abs(lim), float(np.max(np.abs(x)))), 1e-12)
    mu, beta, cov = gumbel_fit(x, floor)
    p = rule.quantile / (1 - p0)
    y = -math.log(-math.log(p))
    q = mu + beta * y
    low = high = None
    if cov is not None:
        # d q / d (mu, log beta) = (1, beta y)
        g = np.array([1.0, beta * y])
        sd = math.sqrt(max(float(g @ cov @ g), 0.0))
        z = float(stats.norm.ppf(0.5 + rule.confidence / 2))
        low, high = q - z * sd, q + z * sd
    passed = bool(q <= lim)
    if sign < 0:
        q, mu = -q, -mu
        low, high = (None, None) if low is None else (-high, -low)
    return Fit(name, limit, n, n_cens, mu, beta, q, low, high, passed)


def empirical_criterion(name: str, bound: str, limit: float, values: list[float | None],
                        rule: PassRule) -> Fit:
    """The sample's quantile for a criterion whose figure is no extreme (a time that is zero in
    most seeds, a value at one instant, a figure held at a floor), with the same censoring as
    `fit_criterion`, and its distribution-free interval: the order statistics whose ranks cover
    the quantile with the rule's confidence (binomial)."""
    sign, lim, x, p0, lost = _censor(name, bound, limit, values, rule)
    if lost is not None:
        return lost
    x = np.sort(x)
    n, n_cens = len(values), len(values) - len(x)
    q = float(np.quantile(x, rule.quantile / (1 - p0)))
    # ranks of the whole sample, the censored ones on top (beyond every figure)
    lo_rank = int(stats.binom.ppf((1 - rule.confidence) / 2, n, rule.quantile))
    hi_rank = int(stats.binom.ppf((1 + rule.confidence) / 2, n, rule.quantile)) + 1
    full = np.concatenate([x, np.full(n_cens, math.inf)])
    low = float(full[lo_rank - 1]) if lo_rank >= 1 else None
    high = float(full[hi_rank - 1]) if hi_rank <= n else None
    passed = bool(q <= lim)
    if sign < 0:
        q = -q
        low, high = (None if high is None else -high), (None if low is None else -low)
    return Fit(name, limit, n, n_cens, None, None, q, low, high, passed)


def level_verdict(criteria: Criteria, rule: PassRule, seeds: list[dict]) -> dict:
    """The verdict of one Hs level from its seeds' records (each with "status", "summary" and
    the per-case "verdict"). Returns passed, the rule, and per criterion the fit."""
    if rule.rule == "every-seed":
        return {"passed": all(r["verdict"] == "pass" for r in seeds), "fits": {}}
    fits = {}
    ok = True
    for c, limit in criteria.items():
        values = []
        for r in seeds:
            v = criteria.values(r.get("summary") if r.get("status") == "completed" else None)
            values.append(v.get(c.name))
        judge = fit_criterion if c.distribution == "gumbel" else empirical_criterion
        f = judge(c.name, c.bound, limit, values, rule)
        fits[c.name] = {**dataclasses.asdict(f), "bound": c.bound,
                        "distribution": c.distribution}
        ok &= f.passed
    if not criteria.items():
        # no criterion: a level passes when no seed lost control (nor failed as a tool)
        ok = all(r.get("status") == "completed" for r in seeds)
    return {"passed": bool(ok), "fits": fits}


def _ends(fit: dict) -> dict[str, float | None]:
    """The fit's statistic and its interval's pessimistic and optimistic ends, as margins."""
    lim = fit["limit"]
    scale = abs(lim) if lim != 0 else 1.0
    upper = fit["bound"] == "max"

    def m(v):
        if v is None:
            return None
        if not math.isfinite(v):
            return -math.inf
        return (lim - v) / scale if upper else (v - lim) / scale

    q = m(fit["quantile"])
    lo, hi = m(fit.get("low")), m(fit.get("high"))
    worse, better = (hi, lo) if upper else (lo, hi)
    return {"statistic": q, "pessimistic": q if worse is None else worse,
            "optimistic": q if better is None else better}


def level_margins(verdict: dict) -> dict[str, float | None]:
    """A level's least margin over its criteria (> 0 passes): the statistic's, and those of its
    interval's pessimistic and optimistic ends."""
    out: dict[str, float | None] = {}
    for end in ("statistic", "pessimistic", "optimistic"):
        vals = [_ends(f)[end] for f in verdict.get("fits", {}).values()]
        out[end] = min(vals) if vals else None
    return out


def limit_interval(levels: list[tuple[float, dict]]) -> tuple[float | None, float | None]:
    """The limiting Hs's interval from a cell's levels (hs, verdict), on the levels run:
    low, the highest level below the first failing one whose pessimistic end passes too (and
    every level below it); high, the lowest level whose optimistic end fails too. The
    bisection's limit lies between them. None where no level qualifies (or the rule keeps no
    interval: every-seed)."""
    pts = sorted(levels, key=lambda p: p[0])
    margins = [(hs, level_margins(v)) for hs, v in pts]
    if any(m["statistic"] is None for _, m in margins):
        return None, None
    low = None
    for hs, m in margins:
        if m["statistic"] < 0 or m["pessimistic"] < 0:
            break
        low = hs
    high = next((hs for hs, m in margins if m["optimistic"] < 0), None)
    return low, high


# ---------------------------------------------------------------------------------------------
# the fragility rule (cableops.fragility): per cell, over every case run

TOOL_STATUSES = ("crashed", "timeout", "error")


def case_outcome(criteria: Criteria, record: dict) -> dict:
    """A case as the fragility rule sees it: failed (a criterion exceeded, control lost, the
    task given up, or no answer from the tool), catastrophic (control lost, or a catastrophic
    criterion exceeded) and its causes (the criteria it missed, "control_lost", "task:OUTCOME"
    or "tool:STATUS")."""
    status = record.get("status")
    summary = record.get("summary")
    causes: list[str] = []
    catastrophic = False
    if status in TOOL_STATUSES:
        causes = [f"tool:{status}"]
    elif not isinstance(summary, dict) or summary.get("outcome") != "completed":
        outcome = (summary or {}).get("outcome") if isinstance(summary, dict) else None
        outcome = outcome or status
        if outcome == "control_lost":
            causes, catastrophic = ["control_lost"], True
        else:
            causes = [f"task:{outcome}"]
    else:
        for c, limit in criteria.items():
            if not c.met(c.value(summary), limit):
                causes.append(c.name)
                catastrophic |= c.catastrophic
    return {"failed": bool(causes), "catastrophic": catastrophic, "causes": causes}


def _cap(x: float, cap: float) -> float:
    return float(min(x, cap))


def fragility_cell(criteria: Criteria, rule: PassRule, plan, records: list[dict],
                   u: np.ndarray | None = None) -> dict:
    """The fragility rule's answer for one cell from its records (each with case.hs): the
    limit, its bootstrap interval, the fit, the binding cause, the catastrophic bound and the
    cases near the limit. `u`: the bootstrap's uniforms (draws x cases, in the records' order),
    shared with the other cells' draws by the caller for the joint interval; the limit of every
    draw is returned under "draws" (not for the JSON)."""
    from cableops import fragility as fr

    hs = np.array([float(r["case"]["hs"]) for r in records])
    outs = [case_outcome(criteria, r) for r in records]
    failed = np.array([o["failed"] for o in outs], float)
    cat = np.array([o["catastrophic"] for o in outs], float)
    cap = float(hs.max())
    curve = fr.fit(hs, failed)
    lim_fail = _cap(curve.hs_at(rule.target), cap)
    cat_curve = fr.fit(hs, cat) if cat.any() else None
    lim_cat = (_cap(cat_curve.hs_at(rule.target_catastrophic), cap)
               if cat_curve is not None else math.inf)
    limit = min(lim_fail, lim_cat)

    # one curve per cause, to name the one that binds (they do not decide)
    causes = sorted({c for o in outs for c in o["causes"]})
    per_cause = {}
    for c in causes:
        y = np.array([c in o["causes"] for o in outs], float)
        cc = fr.fit(hs, y)
        per_cause[c] = {"a": cc.a, "b": cc.b, "failures": int(y.sum()),
                        "hs_at_target": _cap(cc.hs_at(rule.target), cap)}
    if lim_cat < lim_fail:
        binding = "control_lost"
        binding_note = "the loss-of-control curve reaches target_catastrophic first"
    elif per_cause:
        binding = min(per_cause, key=lambda c: (per_cause[c]["hs_at_target"], c))
        binding_note = "the cause whose own curve reaches the target at the lowest Hs"
    else:
        binding, binding_note = None, "no case failed"

    if u is None:
        u = fr.parametric_uniforms(len(hs), rule.bootstrap, np.random.default_rng(0))
    lo, hi, method, draws = fr.limit_interval(hs, failed, curve, rule.target, rule.confidence,
                                              cap, u)
    if not failed.any() or failed.all():
        # degenerate draws (a flat curve's): held within the profile interval the cell reports,
        # so that the operability figure's joint draws agree with the cell's interval
        draws = np.clip(draws, lo, hi)
    if cat_curve is not None:
        p_cat = np.minimum(cat_curve.p(hs), curve.p(hs))
        d_cat = fr.bootstrap_limits(hs, cat_curve, rule.target_catastrophic, u, cap, p=p_cat)
        draws = np.minimum(draws, d_cat)
        if lim_cat < lim_fail:
            # the catastrophic curve binds: the interval of the draws' lower limit
            lo, hi = fr.normal_interval(limit, draws, rule.confidence)
            lo, hi = min(lo, limit), min(max(hi, limit), cap)
            method = ("parametric bootstrap of both curves (the loss-of-control one binds): "
                      "the estimate +- half the draws' central spread, on ln Hs")

    levels = sorted(set(hs.tolist()))
    near = plan.near(limit, levels)
    per_level = []
    for h in levels:
        idx = np.flatnonzero(hs == h)
        per_level.append({
            "hs": h, "cases": int(len(idx)), "failures": int(failed[idx].sum()),
            "catastrophic": int(cat[idx].sum()), "p_fit": float(curve.p(h)),
            "near_limit": h in near,
            "causes": {c: sum(c in outs[i]["causes"] for i in idx) for c in causes
                       if any(c in outs[i]["causes"] for i in idx)},
        })
    thin = [lv for lv in per_level if lv["near_limit"] and lv["cases"] < fr.SEEDS_NEAR_LIMIT]
    warning = None
    if thin:
        warning = (f"the fit rests on fewer than {fr.SEEDS_NEAR_LIMIT} cases at "
                   + ", ".join(f"Hs {lv['hs']:g} m ({lv['cases']})" for lv in thin)
                   + f", within {fr.NEAR_STEPS} bisection steps of the limit")
    # the catastrophic bound: the cases at the levels near the limit and at or above it (their
    # probability is at least the limit's, failure growing with Hs), else all above it
    near_above = [h for h in near if h >= limit - 1e-9]
    above = (np.isin(hs, near_above) if near_above else hs >= limit - 1e-9)
    n_above, k_above = int(above.sum()), int(cat[above].sum())
    return {
        "hs_limit": limit,
        "hs_limit_low": lo,
        "hs_limit_high": hi,
        "interval_method": method,
        "at_highest_level": bool(limit >= cap - 1e-9),
        "hs_limit_any_failure": lim_fail,
        "hs_limit_catastrophic": None if cat_curve is None else lim_cat,
        "fit": {"model": "logistic in ln Hs, Firth", "a": curve.a, "b": curve.b,
                "median_hs": (math.exp(-curve.a / curve.b) if curve.b > 1e-9 else None),
                "converged": curve.converged},
        "fit_catastrophic": (None if cat_curve is None else
                             {"a": cat_curve.a, "b": cat_curve.b,
                              "converged": cat_curve.converged}),
        "binding": binding,
        "binding_note": binding_note,
        "per_cause": per_cause,
        "cases": int(len(hs)),
        "failures": int(failed.sum()),
        "catastrophic": int(cat.sum()),
        "catastrophic_cases_at_or_above_limit": n_above,
        "catastrophic_at_or_above_limit": k_above,
        "catastrophic_upper_95": fr.clopper_pearson_upper(k_above, n_above, 0.95),
        "catastrophic_p_fit_at_limit": (None if cat_curve is None
                                        else float(cat_curve.p(limit))),
        "catastrophic_target": rule.target_catastrophic,
        "cases_for_catastrophic_target": fr.cases_needed(rule.target_catastrophic, 0.95),
        "levels": per_level,
        "warning": warning,
        "draws": draws,
    }
