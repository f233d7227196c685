"""Scatter diagrams (occurrences of sea states by Hs class and Tz class) and the share of the
year within a robot's limits.

Tz to Tp: DNV-RP-C205 (sec. 3.5.5, JONSWAP) relates the mean zero-up-crossing period to the
peak period by Tz / Tp = 0.6673 + 0.05037 gamma - 0.006230 gamma^2 + 0.0003341 gamma^3; for
gamma = 3.3 that is 0.7777, i.e. Tp = 1.286 Tz. The test suite checks the fit against
Tz = 2 pi sqrt(m0 / m2) integrated from the JONSWAP spectrum itself.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

IACS_REC34 = "iacs-rec34-north-atlantic.csv"


def tz_over_tp(gamma: float) -> float:
    """Tz / Tp of a JONSWAP spectrum (DNV-RP-C205's fit, valid for 1 <= gamma < 7)."""
    return 0.6673 + 0.05037 * gamma - 0.006230 * gamma**2 + 0.0003341 * gamma**3


@dataclass
class Scatter:
    source: str
    comments: list[str]
    hs_lo: np.ndarray  # (rows,)
    hs_hi: np.ndarray
    tz: np.ndarray  # class centres (cols,)
    counts: np.ndarray  # (rows, cols)

    @property
    def total(self) -> float:
        return float(self.counts.sum())


def load(path: str | Path | None = None) -> Scatter:
    """Reads a scatter diagram: '#' comment lines, then hs_lo,hs_hi,<Tz centres...> and one
    row per Hs class. Default: the IACS Rec. 34 North Atlantic table shipped with the package."""
    if path is None:
        text = resources.files("cableops").joinpath("data", IACS_REC34).read_text()
        source = f"cableops/data/{IACS_REC34}"
    else:
        text = Path(path).read_text()
        source = str(path)
    comments = [l[1:].strip() for l in text.splitlines() if l.startswith("#")]
    rows = list(csv.reader(l for l in text.splitlines() if l.strip() and not l.startswith("#")))
    header, body = rows[0], rows[1:]
    if header[:2] != ["hs_lo", "hs_hi"] or len(header) < 3:
        raise ValueError(f"{source}: the header must be hs_lo,hs_hi,<Tz class centres>")
    tz = np.array([float(x) for x in header[2:]])
    data = np.array([[float(x) for x in r] for r in body])
    if data.shape[1] != len(header):
        raise ValueError(f"{source}: every row needs {len(header)} values")
    if (data[:, 2:] < 0).any():
        raise ValueError(f"{source}: negative occurrences")
    return Scatter(source, comments, data[:, 0], data[:, 1], tz, data[:, 2:])


def operable_share(
    scatter: Scatter, tp: list[float], hs_limit: list[float], gamma: float = 3.3
) -> dict:
    """Share of the sea states (percent of the table's total) below the limiting Hs.

    Each Tz class becomes Tp = Tz / tz_over_tp(gamma); the limit at that Tp is interpolated
    linearly between the campaign's Tp values and held constant beyond them (the share of
    sea states outside the studied Tp range is reported). Within an Hs class the occurrences
    are taken as uniform: the class counts for the fraction of it below the limit.
    """
    order = np.argsort(tp)
    tps = np.asarray(tp, float)[order]
    lim = np.asarray(hs_limit, float)[order]
    tp_cells = scatter.tz / tz_over_tp(gamma)
    limit_at = np.interp(tp_cells, tps, lim)  # (cols,)
    width = scatter.hs_hi - scatter.hs_lo
    frac = np.clip((limit_at[None, :] - scatter.hs_lo[:, None]) / width[:, None], 0.0, 1.0)
    total = scatter.total
    outside = (tp_cells < tps[0] - 1e-9) | (tp_cells > tps[-1] + 1e-9)
    return {
        "percent": 100.0 * float((frac * scatter.counts).sum()) / total,
        "tp_outside_range_percent": 100.0 * float(scatter.counts[:, outside].sum()) / total,
    }


def describe_conversion(gamma: float) -> dict:
    r = tz_over_tp(gamma)
    return {
        "gamma": gamma,
        "tz_over_tp": r,
        "formula": "Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3 (DNV-RP-C205)",
        "tp_of_tz_class_centres": "Tp = Tz / (Tz/Tp)",
        "check": math.isfinite(r),
    }
