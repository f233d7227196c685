"""The ship-motion CSV reader, with the rules of the native runner's motion table.

The native runner (``cablesim``, a scenario with ``[rotator] kind = "csv"``) reads the same
files; this reader accepts and refuses the same inputs with the same messages, and gives the
same table:

* the file is read as UTF-8 CSV (quotes ``"``, doubled to escape); lines that start with ``#``
  are comments and empty lines are skipped; every field is trimmed of surrounding whitespace;
* the first record is the header; a record with another number of fields than the header is
  refused;
* a ``time`` column is required (anywhere); the rotator's pose, rate and acceleration input
  names are read where present; other columns are ignored, whatever they hold;
* each row's cells are numbers in Rust's syntax (``1``, ``-2.5e3``, ``.5``, ``inf``, ``NaN``,
  no underscores) and finite; the time first, then the rotator columns in input order;
* time increases strictly; at least two rows;
* a missing rate is the central difference of its pose (one-sided at the ends); a missing
  acceleration the central difference of its rate, given or derived.

Messages name the row as ``row N``: the header is row 1 and the data rows follow, comment and
empty lines not counted.
"""

from __future__ import annotations

import csv
import math
import re
from decimal import Decimal
from pathlib import Path
from typing import Sequence

import numpy as np

_NUMBER = re.compile(r"[+-]?(?:inf|infinity|nan|(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:e[+-]?[0-9]+)?)", re.IGNORECASE)


class MotionCsvError(ValueError):
    """A motion CSV the reader refuses; the message starts with the file's path."""


def _debug(text: str) -> str:
    """`text` quoted as Rust's `{:?}` writes a string."""
    out = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\r", "\\r").replace("\t", "\\t")
    return f'"{out}"'


def _display(x: float) -> str:
    """`x` as Rust's `{}` writes an f64: the shortest round-trip digits, no exponent, no ".0"."""
    s = format(Decimal(repr(x)), "f")
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return s


def _records(f):
    """The trimmed records of an open file, skipping comment and empty lines at record starts."""
    at_start = True

    def lines():
        nonlocal at_start
        for line in f:
            if at_start:
                if line.startswith("#") or line in ("\n", "\r\n", "\r"):
                    continue
                at_start = False
            yield line

    reader = csv.reader(lines(), strict=False)
    while True:
        at_start = True
        try:
            record = next(reader)
        except StopIteration:
            return
        yield reader.line_num, [c.strip() for c in record]


def read_motion_table(path: str | Path, rotator_pose: Sequence[str], rotator_rates: Sequence[str],
                      rotator_accs: Sequence[str]) -> np.ndarray:
    """The motion table in `path` as a structured array: ``time`` and the 18 rotator inputs
    (pose, rates, accelerations; the k-th rate and acceleration belong to the k-th pose name),
    missing derivatives derived (module doc). MotionCsvError on a refused file."""
    path = Path(path)

    def fail(message: str) -> MotionCsvError:
        return MotionCsvError(f"{path}: {message}")

    names = [*rotator_pose, *rotator_rates, *rotator_accs]
    n_axes = len(rotator_pose)
    try:
        with open(path, encoding="utf-8", newline="") as f:
            records = _records(f)
            header = next(records, (0, []))[1]
            find = {}
            for i, h in enumerate(header):
                find.setdefault(h, i)
            if "time" not in find:
                raise fail("no `time` column")
            time_col = find["time"]
            cols = [find.get(n) for n in names]
            time: list[float] = []
            rows: list[list[float]] = []
            for index, (line, record) in enumerate(records):
                row_no = index + 2
                if len(record) != len(header):
                    raise fail(f"record {index + 1} (line: {line}): found record with {len(record)} fields, "
                               f"but the previous record has {len(header)} fields")

                def value(col: int) -> float:
                    text = record[col]
                    if not _NUMBER.fullmatch(text):
                        raise fail(f"row {row_no}: column {_debug(header[col])} = {_debug(text)} is not a number")
                    v = float(text)
                    if not math.isfinite(v):
                        raise fail(f"row {row_no}: column {_debug(header[col])} is not finite")
                    return v

                t = value(time_col)
                if time and t <= time[-1]:
                    raise fail(f"row {row_no}: time {_display(t)} does not increase (previous {_display(time[-1])})")
                rows.append([value(c) if c is not None else 0.0 for c in cols])
                time.append(t)
    except UnicodeDecodeError as e:
        raise fail(f"invalid UTF-8: {e}") from None
    except OSError as e:
        raise fail(str(e)) from None
    if len(time) < 2:
        raise fail("needs at least two rows")
    t = np.array(time)
    data = np.array(rows)
    n = len(t)
    lo = np.maximum(np.arange(n) - 1, 0)
    hi = np.minimum(np.arange(n) + 1, n - 1)
    for order in (1, 2):
        for i in range(n_axes):
            col = n_axes * order + i
            if cols[col] is None:
                src = col - n_axes
                data[:, col] = (data[hi, src] - data[lo, src]) / (t[hi] - t[lo])
    out = np.zeros(n, dtype=[("time", np.float64)] + [(name, np.float64) for name in names])
    out["time"] = t
    for k, name in enumerate(names):
        out[name] = data[:, k]
    return out


def columns_given(path: str | Path) -> list[str]:
    """The header of a motion CSV as the reader sees it (trimmed, comments skipped)."""
    with open(path, encoding="utf-8", newline="") as f:
        return next(_records(f), (0, []))[1]
