"""Runs of the real FMUs: fmpy's ``simulate_fmu`` and libcosim (libcosimpy) executions.

Results are numpy structured arrays with a ``time`` column and one column per FMU variable,
the format fmpy's ``simulate_fmu`` returns, so runs from fmpy and libcosim look alike.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Sequence

import numpy as np

from .model import Model, RobotNames

#: The paper's heave (Sec. 4): z_A = 1 m * sin(0.5 pi t).
HEAVE_AMPLITUDE = 1.0
HEAVE_OMEGA = 0.5 * math.pi


def robot_fmu() -> Path:
    """The robot FMU: $ROBOT_FMU, or target/fmu/TwoStageCableRobot.fmu below the current folder."""
    return Path(os.environ.get("ROBOT_FMU", "target/fmu/TwoStageCableRobot.fmu")).resolve()


def ship_fmu() -> Path:
    """The ship-motion FMU: $SHIP_FMU, or target/fmu/ShipMotion.fmu below the current folder."""
    return Path(os.environ.get("SHIP_FMU", "target/fmu/ShipMotion.fmu")).resolve()


def vessel_fmu() -> Path:
    """The vessel FMU: $VESSEL_FMU, or target/fmu/Vessel.fmu below the current folder."""
    return Path(os.environ.get("VESSEL_FMU", "target/fmu/Vessel.fmu")).resolve()


def require(path: Path) -> Path:
    """`path` if it is a file; otherwise FileNotFoundError naming it and the command that builds it."""
    if not Path(path).is_file():
        raise FileNotFoundError(f"{path} does not exist: build it with `make fmu`")
    return Path(path)


def table(columns: Sequence[tuple[str, np.ndarray]]) -> np.ndarray:
    """A structured array from (name, values) pairs; booleans and integers keep their type."""
    def kind(v):
        v = np.asarray(v)
        return v.dtype if v.dtype in (np.bool_, np.int32, np.int64) else np.float64

    out = np.zeros(len(columns[0][1]), dtype=[(n, kind(v)) for n, v in columns])
    for n, v in columns:
        out[n] = v
    return out


def heave_input(names: RobotNames, stop: float, dt: float = 1e-3, pose_only: bool = False,
                axis: str = "rotator.down") -> np.ndarray:
    """The paper's heave as an fmpy input table: `axis` = sin(0.5 pi t) sampled every `dt`.

    With `pose_only` only the pose input is given; otherwise also its rate and acceleration
    inputs (the exact derivatives)."""
    n = int(round(stop / dt))
    t = np.arange(n + 1) * dt
    cols = [("time", t), (axis, HEAVE_AMPLITUDE * np.sin(HEAVE_OMEGA * t))]
    if not pose_only:
        rate, acc = names.derivatives_of(axis)
        cols += [
            (rate, HEAVE_AMPLITUDE * HEAVE_OMEGA * np.cos(HEAVE_OMEGA * t)),
            (acc, -HEAVE_AMPLITUDE * HEAVE_OMEGA**2 * np.sin(HEAVE_OMEGA * t)),
        ]
    return table(cols)


def simulate(fmu: Path, stop: float, input: np.ndarray | None, dt: float = 1e-3,
             start_values: dict | None = None, outputs: Sequence[str] | None = None,
             log_path: Path | None = None) -> np.ndarray:
    """One fmpy co-simulation with communication step and output interval `dt`.

    `outputs`: the variables to record, by default every output and input of the FMU.
    `log_path`: where the FMU writes its MCAP log (``log.path``); None turns the log off.
    The recorded inputs are those at each row's own time (fmpy records after each step the
    inputs it set at the step's start; they are re-sampled from `input` here)."""
    from fmpy import simulate_fmu

    if outputs is None:
        model = Model(fmu)
        outputs = model.outputs + model.inputs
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
            result = simulate_fmu(
                str(require(fmu)), start_time=0.0, stop_time=stop, step_size=dt, output_interval=dt,
                fmi_type="CoSimulation", input=input, output=list(outputs), start_values=sv,
                validate=False,
            )
    finally:
        for line in buf.getvalue().splitlines():
            if not line.startswith("Warning: missing input for variable"):
                print(line)
    if input is not None:
        for name in input.dtype.names:
            if name != "time" and name in result.dtype.names:
                result[name] = np.interp(result["time"], input["time"], input[name])
    return result


def osp_config(src: Path, dst_dir: Path, fmus: dict[str, Path]) -> Path:
    """Copy the OSP system structure `src` into `dst_dir`, pointing each Simulator's source at
    the given FMU (keyed by file name, e.g. "TwoStageCableRobot.fmu"), with the
    *_OspModelDescription.xml files next to it. Returns the new OspSystemStructure.xml."""
    dst_dir.mkdir(parents=True, exist_ok=True)
    tree = ET.parse(src)
    ns = {"osp": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}
    ET.register_namespace("", ns["osp"])
    for sim in tree.getroot().iterfind(".//osp:Simulator", ns):
        name = Path(sim.get("source")).name
        if name in fmus:
            sim.set("source", str(require(fmus[name]).resolve()))
    for md in Path(src).parent.glob("*_OspModelDescription.xml"):
        shutil.copy(md, dst_dir / md.name)
    out = dst_dir / Path(src).name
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
        #: simulator name -> index
        self.slaves = {s.name.decode(): s.index for s in self.execution.slave_infos()}
        #: simulator name -> variable name -> (reference, CosimVariableType)
        self.refs = {
            name: {v.name.decode(): (v.reference, _vtype(v.type)) for v in self.execution.slave_variables(idx)}
            for name, idx in self.slaves.items()
        }

    def ref(self, slave: str, var: str) -> int:
        """The value reference of `var` in simulator `slave`; KeyError naming both if none."""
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

    def run(self, stop: float, step: float, outputs: Sequence[str], slave: str = "robot",
            every: int = 1) -> np.ndarray:
        """Step to `stop` in steps of `step` (the system's base step), recording the Real,
        Integer and Boolean variables `outputs` of `slave` every `every` steps (e.g.
        ``RobotNames.of(Model(fmu)).recorded``). Types are libcosim's."""
        from libcosimpy.CosimEnums import CosimVariableType as T

        idx = self.slaves[slave]
        groups = {t: [n for n in outputs if self.refs[slave][n][1] == t] for t in (T.REAL, T.INTEGER, T.BOOLEAN)}
        for n in outputs:
            self.ref(slave, n)
        read = {
            T.REAL: self.observer.last_real_values,
            T.INTEGER: self.observer.last_integer_values,
            T.BOOLEAN: self.observer.last_boolean_values,
        }
        refs = {t: [self.ref(slave, n) for n in ns] for t, ns in groups.items()}
        n_steps = int(round(stop / step))
        times, values = [], {t: [] for t in groups}
        done = 0
        while done < n_steps:
            k = min(every, n_steps - done)
            if not self.execution.step(k):
                raise RuntimeError(f"libcosim: step failed at t = {times[-1] if times else 0.0}: {_error()}")
            done += k
            times.append(self.execution.status().current_time * 1e-9)
            for t, r in refs.items():
                values[t].append(list(read[t](idx, r)) if r else [])
        cols = {"time": np.array(times)}
        for t, ns in groups.items():
            dtype = {T.REAL: np.float64, T.INTEGER: np.int64, T.BOOLEAN: np.bool_}[t]
            for i, n in enumerate(ns):
                cols[n] = np.array([row[i] for row in values[t]], dtype=dtype)
        return table([("time", cols["time"])] + [(n, cols[n]) for n in outputs])


def _vtype(t):
    from libcosimpy.CosimEnums import CosimVariableType

    return t if isinstance(t, CosimVariableType) else CosimVariableType(t)


def _error() -> str:
    from libcosimpy._internal import get_last_error_message

    return get_last_error_message()
