"""Host-side helpers for the TwoStageCableRobot and ShipMotion FMUs.

Shared by scripts/demo.py, the examples under examples/ and the host tests under tests/host/.
Everything here drives the real .fmu files in real FMI hosts (fmpy, libcosimpy); nothing is
mocked. Variable names follow the contract in the design notes (interface.md):

* inputs  ``rotator.north|east|down``, ``rotator.roll|pitch|yaw``, ``rotator.v_*``,
  ``rotator.*_rate``, ``rotator.a_*``, ``rotator.*_acc`` (NED frame N);
* targets ``target.spreader.*`` and ``target.effector.*`` (in the rotator frame A);
* outputs ``cable[i].tension``, ``cable[i].slack``, ``spreader.*``, ``effector.*``,
  ``effector.north|east|down``, ``rotator.force.*``, ``rotator.moment.*``,
  ``control.error_norm``, ``control.surface_norm``.

Data sets are numpy structured arrays with a ``time`` column and one column per FMU variable,
the format fmpy's ``simulate_fmu`` returns, so results from fmpy and libcosim look alike.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import os
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CABLES = 12
POSE = ("x", "y", "z", "roll", "pitch", "yaw")
RATES = ("v_x", "v_y", "v_z", "roll_rate", "pitch_rate", "yaw_rate")
ACCS = ("a_x", "a_y", "a_z", "roll_acc", "pitch_acc", "yaw_acc")
NED = ("north", "east", "down")
ANGLES = ("roll", "pitch", "yaw")

ROTATOR_POSE = [f"rotator.{a}" for a in NED + ANGLES]
ROTATOR_RATES = [f"rotator.v_{a}" for a in NED] + [f"rotator.{a}_rate" for a in ANGLES]
ROTATOR_ACCS = [f"rotator.a_{a}" for a in NED] + [f"rotator.{a}_acc" for a in ANGLES]
ROTATOR_INPUTS = ROTATOR_POSE + ROTATOR_RATES + ROTATOR_ACCS

TENSIONS = [f"cable[{i}].tension" for i in range(1, CABLES + 1)]
TENSION_CMDS = [f"cable[{i}].tension_cmd" for i in range(1, CABLES + 1)]
SLACK = [f"cable[{i}].slack" for i in range(1, CABLES + 1)]
STATES = [f"spreader.{p}" for p in POSE] + [f"effector.{p}" for p in POSE]
TARGETS = [f"target.spreader.{p}" for p in POSE] + [f"target.effector.{p}" for p in POSE]
EFFECTOR_NED = [f"effector.{a}" for a in NED]
ROTATOR_FORCE = [f"rotator.force.{a}" for a in NED]
ROTATOR_MOMENT = [f"rotator.moment.{a}" for a in NED]
NORMS = ["control.error_norm", "control.surface_norm"]

#: The outputs every run records.
RECORDED = (
    TENSIONS
    + SLACK
    + STATES
    + EFFECTOR_NED
    + ROTATOR_FORCE
    + ROTATOR_MOMENT
    + NORMS
    + TARGETS
    + ["rotator.north", "rotator.east", "rotator.down", "rotator.roll", "rotator.pitch", "rotator.yaw"]
)

#: The paper's set point (Sec. 4): z_b = 6 m, z_c = 10 m, all else 0, in A.
PAPER_SET_POINT = dict(zip(TARGETS, [0, 0, 6, 0, 0, 0, 0, 0, 10, 0, 0, 0], strict=True))
#: The paper's heave: z_A = 1 m * sin(0.5 pi t).
HEAVE_AMPLITUDE = 1.0
HEAVE_OMEGA = 0.5 * math.pi


def robot_fmu() -> Path:
    """The robot FMU: $ROBOT_FMU, or target/fmu/TwoStageCableRobot.fmu."""
    return Path(os.environ.get("ROBOT_FMU", ROOT / "target/fmu/TwoStageCableRobot.fmu")).resolve()


def ship_fmu() -> Path:
    """The ship-motion FMU: $SHIP_FMU, or target/fmu/ShipMotion.fmu."""
    return Path(os.environ.get("SHIP_FMU", ROOT / "target/fmu/ShipMotion.fmu")).resolve()


def require(path: Path) -> Path:
    """`path` if it exists; otherwise a clear error naming it and the command that builds it."""
    if not path.is_file():
        raise FileNotFoundError(f"{path} does not exist: build it with `make fmu`")
    return path


# ----------------------------------------------------------------------------------------------
# Model description


def model_variables(fmu: Path) -> dict:
    """name -> fmpy ScalarVariable of the FMU's modelDescription.xml."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    return {v.name: v for v in md.modelVariables}


def start_values(fmu: Path, names: Iterable[str]) -> dict[str, float]:
    """The start values of `names` as floats (parameters such as anchor.rotator[1].x)."""
    vars_ = model_variables(fmu)
    out = {}
    for n in names:
        if n not in vars_:
            raise KeyError(f"{fmu.name} has no variable named {n!r}")
        out[n] = float(vars_[n].start)
    return out


def derivatives_mode(fmu: Path, kind: str) -> int:
    """The value of the Integer parameter ``rotator.derivatives`` that selects `kind`.

    `kind` is a word in the parameter's documented values, e.g. "history" (derive rates and
    accelerations from the pose history) or "inputs" (use the rate and acceleration inputs). The
    values are read from the description of the variable in modelDescription.xml, which lists
    them as ``<integer> = <meaning>`` (or ``<integer>: <meaning>``) pairs; an enumeration type
    with items is read too.
    """
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    var = next((v for v in md.modelVariables if v.name == "rotator.derivatives"), None)
    if var is None:
        raise KeyError(f"{fmu.name} has no variable rotator.derivatives")
    if var.declaredType is not None and getattr(var.declaredType, "items", None):
        for item in var.declaredType.items:
            if kind in (item.name + " " + (item.description or "")).lower():
                return int(item.value)
    text = var.description or ""
    for m in re.finditer(r"(-?\d+)\s*(?:=|:|->)\s*([^,;()]+)", text):
        if kind in m.group(2).lower():
            return int(m.group(1))
    raise ValueError(f"rotator.derivatives: no value for {kind!r} in its description {text!r}")


# ----------------------------------------------------------------------------------------------
# Inputs


def heave_input(stop: float, dt: float = 1e-3, pose_only: bool = False) -> np.ndarray:
    """The paper's heave as an fmpy input table: z_A = sin(0.5 pi t) sampled every `dt`.

    With `pose_only` only ``rotator.down`` is given; otherwise also ``rotator.v_down`` and
    ``rotator.a_down`` (the exact derivatives).
    """
    n = int(round(stop / dt))
    t = np.arange(n + 1) * dt
    cols = [("time", t), ("rotator.down", HEAVE_AMPLITUDE * np.sin(HEAVE_OMEGA * t))]
    if not pose_only:
        cols += [
            ("rotator.v_down", HEAVE_AMPLITUDE * HEAVE_OMEGA * np.cos(HEAVE_OMEGA * t)),
            ("rotator.a_down", -HEAVE_AMPLITUDE * HEAVE_OMEGA**2 * np.sin(HEAVE_OMEGA * t)),
        ]
    return table(cols)


def table(columns: Sequence[tuple[str, np.ndarray]]) -> np.ndarray:
    """A structured array from (name, values) pairs; booleans stay boolean."""
    dtype = [(n, np.bool_ if np.asarray(v).dtype == np.bool_ else np.float64) for n, v in columns]
    out = np.zeros(len(columns[0][1]), dtype=dtype)
    for n, v in columns:
        out[n] = v
    return out


def read_motion_csv(path: Path) -> np.ndarray:
    """A ship-motion CSV as an fmpy input table (format: examples/fmpy/README.md).

    The first column is ``time`` (s, strictly increasing); every other column is named like a
    robot input (``rotator.down``, ``rotator.v_down``, ..., also ``target.*``). Unknown names
    are refused with the name, non-numeric or non-finite cells with their row and column.
    """
    with open(path, newline="") as f:
        rows = list(csv.reader(row for row in f if not row.lstrip().startswith("#")))
    if not rows:
        raise ValueError(f"{path}: empty")
    header = [h.strip() for h in rows[0]]
    if header[0] != "time":
        raise ValueError(f"{path}: the first column must be 'time', found {header[0]!r}")
    allowed = set(ROTATOR_INPUTS) | {f"target.{b}.{q}" for b in ("spreader", "effector") for q in POSE + RATES + ACCS}
    for h in header[1:]:
        if h not in allowed:
            raise ValueError(f"{path}: unknown column {h!r}; expected rotator.* or target.* input names")
    data = np.zeros((len(rows) - 1, len(header)))
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}: line {r} has {len(row)} cells, the header has {len(header)}")
        for c, cell in enumerate(row):
            try:
                x = float(cell)
            except ValueError:
                raise ValueError(f"{path}: line {r}, column {header[c]!r}: {cell!r} is not a number") from None
            if not math.isfinite(x):
                raise ValueError(f"{path}: line {r}, column {header[c]!r}: {cell!r} is not finite")
            data[r - 2, c] = x
    if np.any(np.diff(data[:, 0]) <= 0):
        bad = int(np.argmax(np.diff(data[:, 0]) <= 0)) + 3
        raise ValueError(f"{path}: time must increase strictly (line {bad})")
    return table([(h, data[:, i]) for i, h in enumerate(header)])


# ----------------------------------------------------------------------------------------------
# fmpy runs


def simulate(
    fmu: Path,
    stop: float,
    input: np.ndarray | None,
    dt: float = 1e-3,
    start_values: dict | None = None,
    outputs: Sequence[str] = RECORDED,
    log_path: Path | None = None,
) -> np.ndarray:
    """One fmpy co-simulation with communication step and output interval `dt`.

    `log_path`: where the FMU writes its MCAP log (``log.path``); None turns the log off.
    """
    from fmpy import simulate_fmu

    sv = dict(start_values or {})
    if log_path is None:
        sv.setdefault("log.enabled", False)
    else:
        sv.setdefault("log.enabled", True)
        sv.setdefault("log.path", str(log_path))
    # fmpy prints a warning for every input the table leaves out; those keep their start
    # values on purpose here, so only other messages are passed on
    buf = io.StringIO()
    try:
        with contextlib.redirect_stdout(buf):
            return _simulate(simulate_fmu, fmu, stop, input, dt, sv, outputs)
    finally:
        for line in buf.getvalue().splitlines():
            if not line.startswith("Warning: missing input for variable"):
                print(line)


def _simulate(simulate_fmu, fmu, stop, input, dt, sv, outputs):
    result = simulate_fmu(
        str(require(fmu)),
        start_time=0.0,
        stop_time=stop,
        step_size=dt,
        output_interval=dt,
        fmi_type="CoSimulation",
        input=input,
        output=list(outputs),
        start_values=sv,
        validate=False,
    )
    # fmpy records after each step the inputs it set at the step's start; put the inputs'
    # values at each row's own time instead, so that they line up with the outputs
    if input is not None:
        for name in input.dtype.names:
            if name != "time" and name in result.dtype.names:
                result[name] = np.interp(result["time"], input["time"], input[name])
    return result


# ----------------------------------------------------------------------------------------------
# libcosim runs


def osp_config(src: Path, dst_dir: Path, fmus: dict[str, Path]) -> Path:
    """Copy the OSP system structure `src` into `dst_dir`, pointing each Simulator's source at
    the given FMU (by its file name, e.g. "TwoStageCableRobot.fmu"), with the
    *_OspModelDescription.xml files next to it. Returns the new OspSystemStructure.xml."""
    dst_dir.mkdir(parents=True, exist_ok=True)
    tree = ET.parse(src)
    ns = {"osp": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}
    ET.register_namespace("", ns["osp"])
    for sim in tree.getroot().iterfind(".//osp:Simulator", ns):
        name = Path(sim.get("source")).name
        if name in fmus:
            sim.set("source", str(require(fmus[name])))
    for md in src.parent.glob("*_OspModelDescription.xml"):
        shutil.copy(md, dst_dir / md.name)
    out = dst_dir / src.name
    tree.write(out, xml_declaration=True, encoding="utf-8")
    return out


class OspRun:
    """A libcosim execution of an OspSystemStructure.xml (or, with `ssp`, an .ssp archive or
    SystemStructure.ssd), with a last-value observer."""

    def __init__(self, config: Path, ssp: bool = False):
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimObserver import CosimObserver

        # libcosim prints every FMI Library call at its default level; keep warnings and errors
        log_output_level(CosimLogLevel.WARNING)
        if ssp:
            self.execution = CosimExecution.from_ssp_file(str(config))
        else:
            self.execution = CosimExecution.from_osp_config_file(str(config))
        self.observer = CosimObserver.create_last_value()
        if not self.execution.add_observer(self.observer):
            raise RuntimeError("libcosim: cannot add an observer")
        self.slaves = {s.name.decode(): s.index for s in self.execution.slave_infos()}
        self.refs = {
            name: {v.name.decode(): (v.reference, v.type) for v in self.execution.slave_variables(idx)}
            for name, idx in self.slaves.items()
        }
        self.base_step = None

    def ref(self, slave: str, var: str) -> int:
        try:
            return self.refs[slave][var][0]
        except KeyError:
            raise KeyError(f"libcosim: simulator {slave!r} has no variable {var!r}") from None

    def set_initial(self, slave: str, var: str, value) -> None:
        """Set a start value before the first step (Real, Integer, Boolean or String)."""
        idx, ref = self.slaves[slave], self.ref(slave, var)
        if isinstance(value, bool):
            ok = self.execution.boolean_initial_value(idx, ref, value)
        elif isinstance(value, int):
            ok = self.execution.integer_initial_value(idx, ref, value)
        elif isinstance(value, str):
            ok = self.execution.string_initial_value(idx, ref, value)
        else:
            ok = self.execution.real_initial_value(idx, ref, float(value))
        if not ok:
            raise RuntimeError(f"libcosim: cannot set {slave}.{var} = {value!r}")

    def run(self, stop: float, slave: str, outputs: Sequence[str], step: float, every: int = 1,
            boolean: Iterable[str] = ()) -> np.ndarray:
        """Step to `stop` in steps of `step` (the system's base step), recording `outputs` of
        `slave` every `every` steps. Names in `boolean` are read as Booleans."""
        idx = self.slaves[slave]
        boolean = [n for n in outputs if n in set(boolean)]
        reals = [n for n in outputs if n not in set(boolean)]
        rrefs = [self.ref(slave, n) for n in reals]
        brefs = [self.ref(slave, n) for n in boolean]
        n_steps = int(round(stop / step))
        rows = []
        t = 0.0
        done = 0
        while done < n_steps:
            k = min(every, n_steps - done)
            if not self.execution.step(k):
                raise RuntimeError(f"libcosim: step failed at t = {t}: {self._error()}")
            done += k
            t = self.execution.status().current_time * 1e-9
            rows.append((t, self.observer.last_real_values(idx, rrefs),
                         self.observer.last_boolean_values(idx, brefs) if brefs else []))
        cols = [("time", np.array([r[0] for r in rows]))]
        cols += [(n, np.array([r[1][i] for r in rows])) for i, n in enumerate(reals)]
        cols += [(n, np.array([bool(r[2][i]) for r in rows])) for i, n in enumerate(boolean)]
        order = {n: i for i, n in enumerate(["time", *outputs])}
        return table(sorted(cols, key=lambda c: order[c[0]]))

    @staticmethod
    def _error() -> str:
        from libcosimpy._internal import get_last_error_message

        return get_last_error_message()


def osp_data(run: OspRun, stop: float, step: float, slave: str = "robot", every: int = 1,
             outputs: Sequence[str] | None = None) -> np.ndarray:
    """The robot's recorded outputs (and its rotator inputs) from a libcosim run."""
    outputs = list(outputs or RECORDED + ROTATOR_RATES + ROTATOR_ACCS)
    return run.run(stop, slave, outputs, step, every, boolean=SLACK)


# ----------------------------------------------------------------------------------------------
# Physics checks


def rot_zyx(roll, pitch, yaw) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (Eq. 1), vectorised over leading dimensions."""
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


def geometry(fmu: Path) -> dict[str, np.ndarray]:
    """The anchor points (rotator 12x3, spreader 12x3, effector 6x3) from the FMU's parameters."""
    vars_ = model_variables(fmu)

    def pts(body, n):
        return np.array([[float(vars_[f"anchor.{body}[{i}].{c}"].start) for c in "xyz"] for i in range(1, n + 1)])

    return {"rotator": pts("rotator", 12), "spreader": pts("spreader", 12), "effector": pts("effector", 6)}


def cable_load_on_rotator(data: np.ndarray, geo: dict[str, np.ndarray], hold: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The cables' force (N) and moment about O_A (N m) on the rotator, in N, from the recorded
    tensions, poses and rotator attitude: for each cable i, T_i times the unit vector from its
    rotator point A_i to the far end of its first segment (spreader point B_i for cables 1-6, the
    pulley at effector point C_(i-6) for cables 7-12); the moment is (R_A a_i) x f_i.
    Returns arrays of shape (n, 3).

    `hold` (s): the recorded rotator inputs are the sample the FMU got at the start of the
    communication step that ends at each row (libcosim reports an input's value as set before
    the step); the FMU extrapolates that sample over the step with its rates and accelerations
    (a second-order hold), so the attitude at the row's time is angle + rate h + acc h^2 / 2.
    fmpy rows need hold = 0 only when the rotator does not rotate."""
    att = []
    for a in ANGLES:
        x = np.asarray(data[f"rotator.{a}"], dtype=float)
        if hold:
            x = x + data[f"rotator.{a}_rate"] * hold + 0.5 * data[f"rotator.{a}_acc"] * hold**2
        att.append(x)
    r_a = rot_zyx(*att)
    x_b = np.stack([data[f"spreader.{c}"] for c in "xyz"], axis=-1)
    x_c = np.stack([data[f"effector.{c}"] for c in "xyz"], axis=-1)
    r_b = rot_zyx(data["spreader.roll"], data["spreader.pitch"], data["spreader.yaw"])
    r_c = rot_zyx(data["effector.roll"], data["effector.pitch"], data["effector.yaw"])
    force = np.zeros((len(data), 3))
    moment = np.zeros((len(data), 3))
    for i in range(CABLES):
        a = geo["rotator"][i]
        if i < 6:
            far = x_b + np.einsum("nij,j->ni", r_b, geo["spreader"][i])
        else:
            far = x_c + np.einsum("nij,j->ni", r_c, geo["effector"][i - 6])
        d = far - a  # in A
        u_a = d / np.linalg.norm(d, axis=-1, keepdims=True)
        f_n = data[TENSIONS[i]][:, None] * np.einsum("nij,nj->ni", r_a, u_a)
        force += f_n
        moment += np.cross(np.einsum("nij,j->ni", r_a, a), f_n)
    return force, moment


# ----------------------------------------------------------------------------------------------
# Summaries and plots


def tracking_error(data: np.ndarray, targets: dict[str, float] | np.ndarray | None = None) -> np.ndarray:
    """x - x_d for the 12 coordinates, shape (n, 12). `targets` is a dict of constants or a
    structured array with target.* columns on the same time grid; None takes the target.*
    columns recorded in `data` (the FMU's target inputs), or the paper's set point."""
    targets = _targets(data, targets)
    cols = []
    for s, t in zip(STATES, TARGETS, strict=True):
        xd = targets[t]
        cols.append(data[s] - xd)
    return np.stack(cols, axis=-1)


def _targets(data, targets):
    if targets is not None:
        return targets
    if all(n in data.dtype.names for n in TARGETS):
        return data
    return PAPER_SET_POINT


def slack_events(data: np.ndarray) -> int:
    """How many times a cable went slack (a false-to-true edge of cable[i].slack)."""
    n = 0
    for s in SLACK:
        v = np.asarray(data[s], dtype=bool)
        n += int(np.count_nonzero(v[1:] & ~v[:-1])) + int(v[0])
    return n


def summary(data: np.ndarray, targets=None, settle: float = 5.0) -> dict:
    """Figures a user wants first: tension range, slack events, RMS tracking error of the
    load after `settle` s, and the load's inertial motion (effector.north|east|down)."""
    t = data["time"]
    tens = np.stack([data[n] for n in TENSIONS], axis=-1)
    err = tracking_error(data, targets)
    late = t >= min(settle, t[-1] / 2)
    pos_err = np.linalg.norm(err[late][:, 6:9], axis=-1)
    ned = np.stack([data[n] for n in EFFECTOR_NED], axis=-1)[late]
    return {
        "duration_s": float(t[-1]),
        "tension_min_N": float(tens.min()),
        "tension_max_N": float(tens.max()),
        "tension_min_after_settle_N": float(tens[late].min()),
        "tension_max_after_settle_N": float(tens[late].max()),
        "slack_events": slack_events(data),
        "rms_effector_position_error_m": float(np.sqrt(np.mean(pos_err**2))),
        "max_effector_position_error_m": float(pos_err.max()),
        "rms_error_norm": float(np.sqrt(np.mean(data["control.error_norm"][late] ** 2))),
        "effector_ned_peak_to_peak_m": [float(x) for x in ned.max(axis=0) - ned.min(axis=0)],
        "rotator_down_peak_to_peak_m": float(np.ptp(data["rotator.down"][late])),
    }


def format_summary(name: str, s: dict) -> str:
    ptp = s["effector_ned_peak_to_peak_m"]
    return "\n".join(
        [
            f"{name}: {s['duration_s']:.1f} s simulated",
            f"  tensions: {s['tension_min_N']:.1f} .. {s['tension_max_N']:.1f} N "
            f"({s['tension_min_after_settle_N']:.1f} .. {s['tension_max_after_settle_N']:.1f} N after settling)",
            f"  slack events: {s['slack_events']}",
            f"  load tracking error (in A): RMS {1e3 * s['rms_effector_position_error_m']:.2f} mm, "
            f"max {1e3 * s['max_effector_position_error_m']:.2f} mm after settling",
            f"  load inertial motion (peak to peak): north {ptp[0]:.3f} m, east {ptp[1]:.3f} m, "
            f"down {ptp[2]:.3f} m; rotator heave {s['rotator_down_peak_to_peak_m']:.3f} m",
        ]
    )


def write_csv(data: np.ndarray, path: Path) -> None:
    """All columns of `data`, header = variable names, booleans as 0/1."""
    path.parent.mkdir(parents=True, exist_ok=True)
    names = data.dtype.names
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        cols = [np.asarray(data[n], dtype=float) for n in names]
        for row in zip(*cols, strict=True):
            w.writerow([repr(float(x)) for x in row])


def plot(data: np.ndarray, path: Path, title: str, targets=None) -> None:
    """A figure like the paper's Fig. 2: the platforms' states with their set points, the
    tracking errors, the rotator motion and the load's inertial motion, and the 12 tensions."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data["time"]
    targets = _targets(data, targets)
    err = tracking_error(data, targets)
    fig = plt.figure(figsize=(14, 12), constrained_layout=True)
    gs = fig.add_gridspec(3, 2, height_ratios=[1, 1, 1.15])
    ax = [[fig.add_subplot(gs[r, c]) for c in range(2)] for r in range(2)]
    fig.suptitle(title, fontsize=14)

    def target_of(name):
        v = targets[name]
        return np.full_like(t, v) if np.isscalar(v) else v

    a = ax[0][0]
    a.plot(t, data["spreader.z"], "C0", label="spreader $z_b$")
    a.plot(t, target_of("target.spreader.z"), "C0--", lw=1, label="set point $z_{b,d}$")
    a.plot(t, data["effector.z"], "C1", label="effector $z_c$")
    a.plot(t, target_of("target.effector.z"), "C1--", lw=1, label="set point $z_{c,d}$")
    a.set(title="Vertical positions in the rotator frame A", xlabel="time (s)", ylabel="z, down (m)")
    a.invert_yaxis()
    a.legend(loc="best", fontsize=8)

    a = ax[0][1]
    for k, p in enumerate(("x", "y", "z")):
        a.plot(t, 1e3 * err[:, k], f"C{k}", lw=1, label=f"spreader {p}")
        a.plot(t, 1e3 * err[:, 6 + k], f"C{k}--", lw=1, label=f"effector {p}")
    a.set(title="Position tracking errors $x - x_d$", xlabel="time (s)", ylabel="error (mm)")
    a.set_ylim(*_robust_limits(1e3 * err[:, [0, 1, 2, 6, 7, 8]], t))
    a.legend(loc="best", fontsize=8, ncol=2)

    a = ax[1][0]
    for k, p in enumerate(ANGLES):
        a.plot(t, np.degrees(data[f"spreader.{p}"]), f"C{k}", lw=1, label=f"spreader {p}")
        a.plot(t, np.degrees(data[f"effector.{p}"]), f"C{k}--", lw=1, label=f"effector {p}")
    a.set(title="Attitudes in A (set point 0)", xlabel="time (s)", ylabel="angle (deg)")
    a.legend(loc="best", fontsize=8, ncol=2)

    a = ax[1][1]
    late = t >= min(5.0, t[-1] / 2)
    a.plot(t, data["rotator.down"], "k", lw=1.5, label="rotator heave $z_A$ (down)")
    for k, n in enumerate(EFFECTOR_NED):
        a.plot(t, data[n] - data[n][late].mean(), f"C{k}", lw=1, label=f"load {n.split('.')[1]} (about its settled mean)")
    a.set(title="Ship motion and the load's inertial motion in N", xlabel="time (s)", ylabel="displacement (m)")
    a.legend(loc="best", fontsize=8)

    a = fig.add_subplot(gs[2, :])
    cmap = plt.get_cmap("tab20")
    for i, n in enumerate(TENSIONS):
        a.plot(t, data[n], color=cmap(i), lw=0.8, label=f"$T_{{{i + 1}}}$")
    pairs = [(i, j) for i in range(CABLES) for j in range(i + 1, CABLES)
             if np.max(np.abs(data[TENSIONS[i]] - data[TENSIONS[j]])) < 1e-6 * max(1.0, np.max(data[TENSIONS[i]]))]
    note = ""
    if pairs:
        note = " (equal by symmetry, drawn on top of each other: " + ", ".join(
            f"$T_{{{i + 1}}} = T_{{{j + 1}}}$" for i, j in pairs) + ")"
    a.set(title="Cable tensions" + note, xlabel="time (s)", ylabel="tension (N)")
    a.set_ylim(bottom=0)
    a.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=9, ncol=1, title="cable")
    for a in fig.axes:
        a.grid(True, alpha=0.3)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _robust_limits(y: np.ndarray, t: np.ndarray) -> tuple[float, float]:
    """Limits that show the steady error and the start of the transient (the first second of a
    5 m reaching phase would otherwise flatten everything)."""
    late = y[t >= min(5.0, t[-1] / 2)]
    lo, hi = float(late.min()), float(late.max())
    pad = max(hi - lo, 1.0) * 0.6
    return lo - pad, hi + pad


def scratch_dir(prefix: str) -> Path:
    return Path(tempfile.mkdtemp(prefix=prefix))
