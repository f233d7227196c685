"""Physics checks, summaries, CSV files and figures of recorded runs.

`data` is a structured array from :mod:`cablerobot_host.runs` (or :func:`read_csv`); `names`
the :class:`~cablerobot_host.model.RobotNames` of the robot FMU that produced it.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np

from .model import Model, RobotNames


def rot_zyx(roll, pitch, yaw) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (the paper's Eq. 1), vectorised over leading dimensions."""
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    r = np.empty(np.shape(roll) + (3, 3))
    r[..., 0, 0] = cy * cp
    r[..., 0, 1] = cy * sp * sr - sy * cr
    r[..., 0, 2] = cy * sp * cr + sy * sr
    r[..., 1, 0] = sy * cp
    r[..., 1, 1] = sy * sp * sr + cy * cr
    r[..., 1, 2] = sy * sp * cr - cy * sr
    r[..., 2, 0] = -sp
    r[..., 2, 1] = cp * sr
    r[..., 2, 2] = cp * cr
    return r


def geometry(model: Model) -> dict[str, np.ndarray]:
    """The anchor points from the FMU's ``anchor.<body>[i].x|y|z`` parameters: body -> (n, 3)
    array by index (rotator 12, spreader 12, effector 6 for the paper's robot)."""
    pattern = re.compile(r"^anchor\.(\w+)\[(\d+)\]\.([xyz])$")
    points: dict[str, dict[int, list[float]]] = {}
    for n in model.parameters:
        m = pattern.match(n)
        if m:
            body, i, c = m.group(1), int(m.group(2)), "xyz".index(m.group(3))
            points.setdefault(body, {}).setdefault(i, [np.nan] * 3)[c] = model.start(n)
    return {b: np.array([p[i] for i in sorted(p)]) for b, p in points.items()}


def cable_load_on_rotator(data: np.ndarray, names: RobotNames, geo: dict[str, np.ndarray],
                          hold: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The cables' force (N) and moment about O_A (N m) on the rotator in N, shape (n, 3) each,
    from the recorded tensions, poses and rotator attitude: for each cable i, T_i times the
    unit vector from its rotator point A_i to the far end of its first segment (the spreader
    point B_i for the upper cables, the pulley at effector point C_j for the last
    len(effector) cables); the moment is (R_A a_i) x f_i.

    `hold` (s): the recorded rotator inputs are the sample the FMU got at the start of the
    communication step that ends at each row (libcosim reports an input's value as set before
    the step); the FMU extrapolates that sample over the step with its rates and accelerations,
    so the attitude at the row's time is angle + rate h + acc h^2 / 2. fmpy rows need hold = 0
    (their inputs are re-sampled at the row's time)."""
    att = []
    for a in names.angles:
        pose = f"rotator.{a}"
        x = np.asarray(data[pose], dtype=float)
        if hold:
            rate, acc = names.derivatives_of(pose)
            x = x + data[rate] * hold + 0.5 * data[acc] * hold**2
        att.append(x)
    r_a = rot_zyx(*att)

    def pose_of(body):
        pos, ang = names.body(body)
        return np.stack([data[n] for n in pos], axis=-1), rot_zyx(*(data[n] for n in ang))

    x_b, r_b = pose_of("spreader")
    x_c, r_c = pose_of("effector")
    n_cables = len(names.tensions)
    upper = n_cables - len(geo["effector"])
    force = np.zeros((len(data), 3))
    moment = np.zeros((len(data), 3))
    for i, tension in enumerate(names.tensions):
        a = geo["rotator"][i]
        if i < upper:
            far = x_b + np.einsum("nij,j->ni", r_b, geo["spreader"][i])
        else:
            far = x_c + np.einsum("nij,j->ni", r_c, geo["effector"][i - upper])
        d = far - a  # in A
        u_a = d / np.linalg.norm(d, axis=-1, keepdims=True)
        f_n = data[tension][:, None] * np.einsum("nij,nj->ni", r_a, u_a)
        force += f_n
        moment += np.cross(np.einsum("nij,j->ni", r_a, a), f_n)
    return force, moment


def targets_of(data: np.ndarray, names: RobotNames, model: Model | None = None) -> dict[str, np.ndarray]:
    """target input -> values on `data`'s time grid: the recorded target.* columns, else the
    inputs' start values in `model`."""
    out = {}
    for t in names.targets:
        if t in data.dtype.names:
            out[t] = np.asarray(data[t], dtype=float)
        elif model is not None:
            out[t] = np.full(len(data), model.start(t))
        else:
            raise KeyError(f"{t} is not recorded; pass the model for its start value")
    return out


def tracking_error(data: np.ndarray, names: RobotNames, model: Model | None = None) -> dict[str, np.ndarray]:
    """x - x_d for each tracked output (``spreader.x`` ... ``effector.yaw``), by output name."""
    targets = targets_of(data, names, model)
    return {s: np.asarray(data[s], dtype=float) - targets[t] for s, t in names.tracked}


def effector_position_error(data: np.ndarray, names: RobotNames, model: Model | None = None) -> np.ndarray:
    """|x_c - x_c,d|: the load's position error in A (m), shape (n,)."""
    err = tracking_error(data, names, model)
    pos, _ = names.body("effector")
    return np.linalg.norm(np.stack([err[n] for n in pos], axis=-1), axis=-1)


def tensions(data: np.ndarray, names: RobotNames) -> np.ndarray:
    """The cable tensions (N), shape (n, cables)."""
    return np.stack([np.asarray(data[n], dtype=float) for n in names.tensions], axis=-1)


def slack_events(data: np.ndarray, names: RobotNames) -> int:
    """How many times a cable went slack (a false-to-true edge of cable[i].slack, or slack in
    the first row)."""
    n = 0
    for s in names.slack:
        v = np.asarray(data[s], dtype=bool)
        n += int(np.count_nonzero(v[1:] & ~v[:-1])) + int(v[0])
    return n


def summary(data: np.ndarray, names: RobotNames, model: Model | None = None, settle: float = 5.0) -> dict:
    """Figures a user wants first: tension range, slack events, RMS tracking error of the load
    after `settle` s (or half the run if shorter), and the load's inertial motion."""
    t = data["time"]
    tens = tensions(data, names)
    late = t >= min(settle, t[-1] / 2)
    pos_err = effector_position_error(data, names, model)[late]
    ned = np.stack([data[n] for n in names.effector_ned], axis=-1)[late]
    down = f"rotator.{names.ned[-1]}"
    out = {
        "duration_s": float(t[-1]),
        "tension_min_N": float(tens.min()),
        "tension_max_N": float(tens.max()),
        "tension_min_after_settle_N": float(tens[late].min()),
        "tension_max_after_settle_N": float(tens[late].max()),
        "slack_events": slack_events(data, names),
        "rms_effector_position_error_m": float(np.sqrt(np.mean(pos_err**2))),
        "max_effector_position_error_m": float(pos_err.max()),
        "effector_ned_peak_to_peak_m": [float(x) for x in ned.max(axis=0) - ned.min(axis=0)],
        "rotator_heave_peak_to_peak_m": float(np.ptp(data[down][late])) if down in data.dtype.names else None,
    }
    return out


def format_summary(title: str, s: dict) -> str:
    """:func:`summary` as a few lines of text."""
    ptp = s["effector_ned_peak_to_peak_m"]
    heave = s["rotator_heave_peak_to_peak_m"]
    return "\n".join(
        [
            f"{title}: {s['duration_s']:.1f} s simulated",
            f"  tensions: {s['tension_min_N']:.1f} .. {s['tension_max_N']:.1f} N "
            f"({s['tension_min_after_settle_N']:.1f} .. {s['tension_max_after_settle_N']:.1f} N after settling)",
            f"  slack events: {s['slack_events']}",
            f"  load tracking error (in A): RMS {1e3 * s['rms_effector_position_error_m']:.2f} mm, "
            f"max {1e3 * s['max_effector_position_error_m']:.2f} mm after settling",
            f"  load inertial motion (peak to peak): north {ptp[0]:.3f} m, east {ptp[1]:.3f} m, down {ptp[2]:.3f} m"
            + (f"; rotator heave {heave:.3f} m" if heave is not None else ""),
        ]
    )


def write_csv(data: np.ndarray, path: Path) -> None:
    """All columns of `data`: header = variable names, booleans as 0/1, floats round-trip."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    names = data.dtype.names
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        cols = [np.asarray(data[n], dtype=float) for n in names]
        for row in zip(*cols, strict=True):
            w.writerow([repr(float(x)) for x in row])


def read_csv(path: Path) -> np.ndarray:
    """A CSV with a header of variable names (as :func:`write_csv` or ``cablesim`` write it)
    as a structured array of floats."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    data = np.array(rows[1:], dtype=float).reshape(len(rows) - 1, len(header))
    out = np.zeros(len(data), dtype=[(h, np.float64) for h in header])
    for i, h in enumerate(header):
        out[h] = data[:, i]
    return out
