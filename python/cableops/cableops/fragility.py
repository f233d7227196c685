"""The fragility pass rule (docs/operability.md, "The pass rule"): the probability that the
operation fails, as a function of Hs, fitted per cell over every case run.

Per cell (variant, Tp, heading), each case is a Bernoulli outcome y (1: the operation failed:
a criterion exceeded, control lost, the task given up) at its Hs. The curve is logistic in
ln Hs,

    P(fail | Hs) = 1 / (1 + exp(-(a + b ln Hs))),

fitted by maximum likelihood with Firth's penalty (the likelihood times the square root of the
determinant of the Fisher information, Jeffreys' prior): near-limit sampling often gives
levels where every seed passes and levels where every seed fails, and without the penalty the
maximum-likelihood slope is then infinite (complete separation). The penalised estimate is
finite whatever the data, and equals the plain one as the cases grow.

The limit is the Hs at which the curve reaches the target probability (0.1 by default); its
interval comes from a bootstrap of the cell's cases, resampled within each Hs level (the
levels and their seed counts are the design; the outcomes are what is random). Every fit here
is vectorised over the bootstrap's draws: each draw is a weight vector (the multiplicity of each
case in the resample), so a thousand draws are one batch of Newton iterations on (draws x cases)
arrays.

Catastrophic outcomes (a loss of control) are counted separately: with n cases at or above an
Hs and k of them catastrophic, the exact (Clopper-Pearson) one-sided 95 % upper bound on the
catastrophic probability at that Hs is beta.ppf(0.95, k + 1, n - k) (1 - 0.05^(1/n), about
3/n, when k = 0). The probability only grows with Hs, so the cases above the limit bound it
from above.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import special, stats

# the sampling that makes a fit trustworthy: at least this many seeds at every level within two
# bisection steps of the limit (fewer: the fit's warning)
SEEDS_NEAR_LIMIT = 10
NEAR_STEPS = 2
MAX_STEP = 2.0  # largest Newton step per coefficient (logit units): keeps the batch stable
ITERATIONS = 60
TOLERANCE = 1e-7


@dataclasses.dataclass
class Curve:
    """A fitted curve P(fail | Hs) = expit(a + b ln Hs)."""

    a: float
    b: float
    cases: int
    failures: int
    converged: bool

    def p(self, hs) -> np.ndarray:
        hs = np.asarray(hs, float)
        with np.errstate(divide="ignore"):
            return special.expit(self.a + self.b * np.log(np.maximum(hs, 1e-300)))

    def hs_at(self, target: float) -> float:
        return float(hs_at(np.array([self.a]), np.array([self.b]), target)[0])


def fit_batch(t: np.ndarray, y: np.ndarray, w: np.ndarray, start: tuple[float, float] | None = None
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Firth-penalised logistic fits of y on t, one per row of weights w (draws x cases).

    Returns (a, b, converged), each of length draws. Newton iterations on the modified score
    U* = sum_i [w_i (y_i - p_i) + h_i (1/2 - p_i)] x_i, h_i the diagonal of the weighted hat
    matrix (Firth 1993; Heinze and Schemper 2002), with x_i = (1, t_i) and t centred for the
    conditioning; the step is bounded, and a draw stops when it moves less than TOLERANCE
    (the draws still moving are iterated on alone). `start`: (a, b) to start from (a
    bootstrap starts from the cell's own fit). t, y and w may each be one row or one per draw
    (draws x cases); a weight of 0 drops a case (padding)."""
    t = np.atleast_2d(np.asarray(t, float))
    y = np.atleast_2d(np.asarray(y, float))
    w = np.atleast_2d(np.asarray(w, float))
    draws = max(t.shape[0], y.shape[0], w.shape[0])
    n = t.shape[1]
    t, y, w = (np.broadcast_to(x, (draws, n)) for x in (t, y, w))
    wsum = np.maximum(w.sum(1), 1e-300)
    centre = (w * t).sum(1) / wsum
    s_all = t - centre[:, None]
    a0, b0 = start if start is not None else (0.0, 0.0)
    a = a0 + b0 * centre
    b = np.full(draws, float(b0))
    done = np.zeros(draws, bool)
    active = np.arange(draws)
    for _ in range(ITERATIONS):
        s, yy, ww = s_all[active], y[active], w[active]
        aa, bb = a[active], b[active]
        p = special.expit(aa[:, None] + bb[:, None] * s)
        wv = ww * p * (1.0 - p)
        i00 = wv.sum(1)
        i01 = (wv * s).sum(1)
        i11 = (wv * s * s).sum(1)
        det = np.maximum(i00 * i11 - i01 * i01, 1e-12 * np.maximum(i00 * i11, 1e-300))
        j00, j01, j11 = i11 / det, -i01 / det, i00 / det
        h = wv * (j00[:, None] + 2.0 * j01[:, None] * s + j11[:, None] * s * s)
        r = ww * (yy - p) + h * (0.5 - p)
        u0 = r.sum(1)
        u1 = (r * s).sum(1)
        da = j00 * u0 + j01 * u1
        db = j01 * u0 + j11 * u1
        big = np.maximum(np.abs(da), np.abs(db))
        big = np.where(np.isfinite(big), big, 0.0)
        scale = np.where(big > MAX_STEP, MAX_STEP / np.maximum(big, 1e-300), 1.0)
        a[active] = aa + np.nan_to_num(da * scale)
        b[active] = bb + np.nan_to_num(db * scale)
        stop = big < TOLERANCE
        done[active[stop]] = True
        active = active[~stop]
        if len(active) == 0:
            break
    # back to the uncentred intercept: a + b (t - centre) = (a - b centre) + b t
    return a - b * centre, b, done


def fit(hs, failed, weights=None, start: tuple[float, float] | None = None) -> Curve:
    """The penalised curve of one set of cases (Hs, failed)."""
    hs = np.asarray(hs, float)
    y = np.asarray(failed, float)
    w = np.ones((1, len(hs))) if weights is None else np.atleast_2d(weights)
    a, b, ok = fit_batch(np.log(hs), y, w, start)
    return Curve(float(a[0]), float(b[0]), int(len(hs)), int(y.sum()), bool(ok[0]))


def hs_at(a: np.ndarray, b: np.ndarray, target: float, cap: float | None = None) -> np.ndarray:
    """The Hs where expit(a + b ln Hs) = target. A curve that does not rise (b <= 0: no sign in
    the cases that failure grows with Hs) has no such point: it is taken as +inf when it lies
    below the target, 0 when above. `cap` bounds the answer (the data say nothing beyond the
    highest level run)."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    z = math.log(target / (1.0 - target))
    rising = b > 1e-9
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        x = np.where(rising, np.exp(np.clip((z - a) / np.where(rising, b, 1.0), -700, 700)),
                     np.where(a < z, np.inf, 0.0))
    if cap is not None:
        x = np.minimum(x, cap)
    return x


def level_weights(levels: np.ndarray, draws: int, rng: np.random.Generator) -> np.ndarray:
    """Bootstrap weights (draws x cases): each draw resamples every level's cases with
    replacement, the level's seed count kept (a multinomial over its cases)."""
    n = len(levels)
    w = np.zeros((draws, n))
    for lv in np.unique(levels):
        idx = np.flatnonzero(levels == lv)
        m = len(idx)
        w[:, idx] = rng.multinomial(m, np.full(m, 1.0 / m), size=draws)
    return w


def clopper_pearson_upper(k: int, n: int, confidence: float = 0.95) -> float:
    """The exact one-sided upper bound on a binomial probability from k events in n trials."""
    if n <= 0:
        return 1.0
    if k >= n:
        return 1.0
    return float(stats.beta.ppf(confidence, k + 1, n - k))


def cases_needed(target: float, confidence: float = 0.95) -> int:
    """The cases, none of them failing, whose exact upper bound reaches `target`:
    the least n with 1 - (1 - confidence)^(1/n) <= target."""
    return int(math.ceil(math.log(1.0 - confidence) / math.log(1.0 - target)))


@dataclasses.dataclass
class Plan:
    """The sampling of one cell under the fragility rule: the bisection's bounds and tolerance
    (or the grid), the base seed count and the near-limit one, the target."""

    target: float
    base_seeds: int
    near_seeds: int = SEEDS_NEAR_LIMIT
    hs_min: float | None = None
    hs_max: float | None = None
    tolerance: float | None = None
    grid: tuple[float, ...] | None = None
    digits: int = 3

    def step(self, limit: float, levels: list[float]) -> float:
        if self.grid is None:
            return float(self.tolerance)
        g = sorted(self.grid)
        gaps = [hi - lo for lo, hi in zip(g, g[1:])]
        near = [gap for (lo, hi), gap in zip(zip(g, g[1:]), gaps) if lo <= limit <= hi]
        return max(near) if near else max(gaps)

    def near(self, limit: float, levels: list[float]) -> list[float]:
        """The levels run within two steps of the limit (and at least the bracket's ends)."""
        if not levels:
            return []
        step = self.step(limit, levels)
        out = {h for h in levels if abs(h - limit) <= NEAR_STEPS * step + 1e-9}
        below = [h for h in levels if h <= limit]
        above = [h for h in levels if h > limit]
        if below:
            out.add(max(below))
        if above:
            out.add(min(above))
        return sorted(out)

    def next(self, counts: dict[float, int], curve: Curve | None) -> dict[float, int]:
        """What to run next: {Hs: seeds wanted in all} (new levels, or more seeds at a level
        run), or {} when the cell is done. `counts`: the seeds run per level; `curve`: the fit
        over them (None before any)."""
        if not counts:
            first = self.grid if self.grid is not None else (self.hs_min, self.hs_max)
            return {round(float(h), self.digits): self.base_seeds for h in first}
        levels = sorted(counts)
        limit = curve.hs_at(self.target)
        if self.grid is None:
            p = curve.p(levels)
            passes = [h for h, q in zip(levels, p) if q <= self.target]
            fails = [h for h, q in zip(levels, p) if q > self.target]
            hi = min(fails) if fails else None
            below = [h for h in passes if hi is None or h < hi]
            lo = max(below) if below else None
            if lo is not None and hi is not None and hi - lo > self.tolerance + 1e-9:
                mid = round(0.5 * (lo + hi), self.digits)
                if mid not in counts and mid not in (lo, hi):
                    return {mid: self.base_seeds}
        want = {h: self.near_seeds for h in self.near(limit, levels)
                if counts[h] < self.near_seeds}
        return want


def simulate(plan: Plan, truth, rng: np.random.Generator, rounds: int = 60):
    """Runs `plan` on a synthetic cell whose cases fail with probability truth(hs): the levels
    and outcomes it samples (hs, failed), as the campaign's driver would. For the tests and the
    docs' coverage figure."""
    hs_list: list[float] = []
    y_list: list[int] = []
    counts: dict[float, int] = {}
    curve = None
    for _ in range(rounds):
        want = plan.next(counts, curve)
        if not want:
            break
        for h, n in want.items():
            more = n - counts.get(h, 0)
            if more <= 0:
                continue
            ys = rng.random(more) < truth(h)
            hs_list += [h] * more
            y_list += [int(v) for v in ys]
            counts[h] = n
        curve = fit(hs_list, y_list, start=None if curve is None else (curve.a, curve.b))
    return np.array(hs_list), np.array(y_list), curve


def normal_interval(estimate: float, draws: np.ndarray, confidence: float,
                    log: bool = True) -> tuple[float, float]:
    """The interval centred on the estimate whose half-width is half the spread of the
    draws' central `confidence` share (for normal draws: the estimate +- z sd), on ln Hs when
    `log` (a limit is positive and its error relative). Centred on the estimate, not on the
    draws: Firth's penalty pulls the fitted limit low (a flatter curve), and the draws, fitted
    the same way, carry that pull twice."""
    v = np.asarray(draws, float)
    if log:
        v = np.log(np.maximum(v, 1e-6))
        est = math.log(max(estimate, 1e-6))
    else:
        est = estimate
    tail = (1.0 - confidence) / 2.0
    q_lo, q_hi = np.quantile(v, [tail, 1.0 - tail])
    half = float(q_hi - q_lo) / 2.0
    lo, hi = est - half, est + half
    return (math.exp(lo), math.exp(hi)) if log else (lo, hi)


def parametric_uniforms(cases: int, draws: int, rng: np.random.Generator) -> np.ndarray:
    """One uniform per case and draw: a case fails in a draw when its uniform lies below the
    fitted probability at its Hs, catastrophically when below the catastrophic one too (the
    bootstrap of the cell's cases: every case redrawn at its own level from the fit)."""
    return rng.random((draws, cases))


def bootstrap_limits(hs: np.ndarray, curve: Curve, target: float, u: np.ndarray,
                     cap: float | None = None, p=None) -> np.ndarray:
    """The limit of each parametric bootstrap draw of one cell's cases: the outcomes redrawn
    from `curve` (or the probabilities p) with the uniforms u (draws x cases), refitted."""
    hs = np.asarray(hs, float)
    p = curve.p(hs) if p is None else p
    y = (u < p[None, :]).astype(float)
    a, b, _ = fit_batch(np.log(hs), y, np.ones((1, len(hs))), (curve.a, curve.b))
    return hs_at(a, b, target, cap)


def separated(hs, failed) -> bool:
    """Whether the cases are separated by Hs: every passing case at or below every failing one
    (or no case of one kind). The bootstrap's draws of such cases are separated too, and its
    interval then collapses onto the fit: `profile_interval` takes over."""
    hs = np.asarray(hs, float)
    f = np.asarray(failed, bool)
    if f.all() or not f.any():
        return True
    return bool(hs[~f].max() <= hs[f].min())


def _loglik(t, y, a, b, penalised: bool = False):
    """The log-likelihood l (penalised: l + 1/2 ln det I, Firth's) at every (a, b) of the
    arrays a and b (any shape), for cases (t, y)."""
    eta = a[..., None] + b[..., None] * t
    logp = -np.logaddexp(0.0, -eta)
    log1p = -np.logaddexp(0.0, eta)
    ll = (y * logp + (1.0 - y) * log1p).sum(-1)
    if not penalised:
        return ll
    v = np.exp(logp + log1p)
    i00 = v.sum(-1)
    i01 = (v * t).sum(-1)
    i11 = (v * t * t).sum(-1)
    det = np.maximum(i00 * i11 - i01 * i01, 1e-300)
    return ll + 0.5 * np.log(det)


def profile_interval(hs, failed, target: float, confidence: float, cap: float,
                     curve: Curve | None = None) -> tuple[float, float]:
    """The profile-likelihood interval of the limit, for separated cases: the limits L whose
    best curve through P(L) = target has a log-likelihood within chi2_1(confidence) / 2 of the
    best curve's (the plain likelihood: Firth's penalty, which keeps the estimate finite,
    would also keep the interval off the steep curves that separated cases cannot exclude).
    Searched on a grid of ln L (from 1/20 of the lowest level to the cap) and of slopes up to
    a step (a slope of 2000 in ln Hs); an end beyond the grid is the grid's end."""
    hs = np.asarray(hs, float)
    y = np.asarray(failed, float)
    t = np.log(hs)
    curve = curve or fit(hs, y)
    z = math.log(target / (1.0 - target))
    drop = float(stats.chi2.ppf(confidence, 1)) / 2.0
    lnl = np.linspace(math.log(hs.min() / 20.0), math.log(cap), 201)
    slopes = np.geomspace(0.05, 2000.0, 120)
    bb = slopes[None, :]
    aa = z - bb * lnl[:, None]
    prof = _loglik(t, y, aa, np.broadcast_to(bb, aa.shape)).max(1)
    best = max(float(prof.max()),
               float(_loglik(t, y, np.array(curve.a), np.array(curve.b))))
    inside = lnl[prof >= best - drop]
    if len(inside) == 0:
        lim = curve.hs_at(target)
        return lim, lim
    return float(math.exp(inside.min())), float(math.exp(inside.max()))


def limit_interval(hs, failed, curve: Curve, target: float, confidence: float, cap: float,
                   u: np.ndarray) -> tuple[float, float, str, np.ndarray]:
    """The limit's interval: (low, high, how, the bootstrap draws' limits). The parametric
    bootstrap's (the estimate +- half the draws' central spread, on ln Hs); the profile
    likelihood's when no case failed or every case did (the draws then come from a flat curve
    and scatter from 0 to the cap); and the wider of the two when the cases are separated by Hs
    (every pass below every failure: the draws are separated too and collapse onto the fit) or
    the fit does not rise."""
    hs = np.asarray(hs, float)
    failed = np.asarray(failed, float)
    limit = min(curve.hs_at(target), cap)
    draws = bootstrap_limits(hs, curve, target, u, cap)
    lo, hi = normal_interval(limit, draws, confidence)
    how = "parametric bootstrap: the estimate +- half the draws' central spread, on ln Hs"
    if not failed.any() or failed.all():
        # the draws come from a flat curve fitted to no trend at all: their limits scatter
        # between 0 and the cap, and only the likelihood says what the cases exclude
        lo, hi = profile_interval(hs, failed, target, confidence, cap, curve)
        how = "profile likelihood (no case failed, or every case: the bootstrap is degenerate)"
    elif separated(hs, failed) or curve.b <= 1e-9:
        # separated cases give separated draws, whose spread collapses onto the fit: the
        # interval reaches as far as the profile likelihood's too
        plo, phi = profile_interval(hs, failed, target, confidence, cap, curve)
        lo, hi = min(lo, plo), max(hi, phi)
        how = ("profile likelihood (the cases are separated by Hs), or the bootstrap's where "
               "wider")
    return min(lo, limit), min(max(hi, limit), cap), how, draws


def interval(values: np.ndarray, confidence: float) -> tuple[float, float]:
    """The equal-tailed percentile interval of bootstrap values."""
    lo = (1.0 - confidence) / 2.0
    v = np.asarray(values, float)
    return (float(np.quantile(v, lo, method="lower")),
            float(np.quantile(v, 1.0 - lo, method="higher")))
