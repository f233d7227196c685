#!/usr/bin/env python3
"""SystemStructure.ssd in libcosim (libcosimpy) or fmpy's SSP simulator: packed with the two FMUs
into an .ssp archive and run; ShipMotion (sea state 4) drives the robot.

    python run_ssp.py --stop 60 --out out/ssp [--host libcosim|fmpy] [--robot ...] [--ship ...]

fmpy's `simulate_ssp` does not apply the .ssd's inline parameter bindings by itself: it applies
only the `parameter_set` it is given, whose parameter names carry the component's name
(`ship.sea.hs`). `fmpy_parameter_set` builds that set from the bindings fmpy's own `read_ssd`
parses, with typed values (fmpy would set the Boolean "false" as true). fmpy passes the ship's
outputs to the robot from the second step on (zeros at the first); the robot binds its initial
state to the first rotator motion it is given (docs/coupling.md).

The FMUs: --robot / --ship, else $ROBOT_FMU / $SHIP_FMU, else the .fmu files next to this
script, else the repository's target/fmu/. Writes ship-and-robot.ssp (SystemStructure.ssd and
resources/*.fmu) and ssp.csv (time and the robot's cable tensions, load on the ship and rotator
heave, one row per 10 ms step), and prints a summary. Needs libcosimpy and numpy.
"""

import argparse
import os
import re
import zipfile
from pathlib import Path

import numpy as np
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

HERE = Path(__file__).resolve().parent


def fmu(arg, env, name):
    """The FMU path: the argument, the environment variable, next to this script, target/fmu/."""
    if arg is not None:
        return Path(arg).resolve()
    if env in os.environ:
        return Path(os.environ[env]).resolve()
    here = HERE / name
    return here if here.is_file() else (HERE / "../../target/fmu" / name).resolve()


def fmpy_parameter_set(archive):
    """The .ssd's inline parameter bindings as the ParameterSet fmpy's simulate_ssp applies."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

    typed = {"Real": float, "Integer": int, "Boolean": lambda v: v.strip().lower() in ("true", "1")}
    out = ParameterSet(name="bindings")
    for component in find_components(read_ssd(str(archive)).system):
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    q = Parameter(name=f"{component.name}.{p.name}")
                    q.type, q.value = p.type, typed.get(p.type, str)(p.value)
                    out.parameters.append(q)
    return out


def run_fmpy(archive, stop, step, names):
    """The archive in fmpy's SSP simulator; columns time and the robot's `names`."""
    from fmpy.ssp.simulation import simulate_ssp

    r = simulate_ssp(str(archive), stop_time=stop, step_size=step, parameter_set=fmpy_parameter_set(archive))
    # a row holds the connectors' values after the step from its time: the robot at time + step
    return np.column_stack([r["time"] + step, *[r[f"robot.{n}"] for n in names]])


def run_libcosim(archive, stop, step):
    """The archive in libcosim; the tension names, the column names and the rows."""
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(archive))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = execution.slave_index_from_instance_name("robot")
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    tensions = sorted((n for n in refs if n.startswith("cable[") and n.endswith("].tension")),
                      key=lambda n: int(n[6:n.index("]")]))
    names = tensions + ["rotator.force.north", "rotator.force.east", "rotator.force.down", "rotator.down"]
    rows = []
    for _ in range(int(round(stop / step))):
        if not execution.step(1):
            raise SystemExit("run_ssp.py: libcosim step failed")
        rows.append([execution.status().current_time * 1e-9, *observer.last_real_values(index, [refs[n] for n in names])])
    return tensions, names, np.array(rows)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=60.0, help="stop time (s), default 60")
    ap.add_argument("--out", type=Path, default=Path("out/ssp"), help="output folder")
    ap.add_argument("--robot", help="the robot FMU")
    ap.add_argument("--ship", help="the ShipMotion FMU")
    ap.add_argument("--host", choices=("libcosim", "fmpy"), default="libcosim", help="the simulator, default libcosim")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    archive = a.out / "ship-and-robot.ssp"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(HERE / "SystemStructure.ssd", "SystemStructure.ssd")
        z.write(fmu(a.ship, "SHIP_FMU", "ShipMotion.fmu"), "resources/ShipMotion.fmu")
        z.write(fmu(a.robot, "ROBOT_FMU", "TwoStageCableRobot.fmu"), "resources/TwoStageCableRobot.fmu")
    step = 0.01  # the system's base step (the .ssd's OSP annotation)
    if a.host == "fmpy":
        with zipfile.ZipFile(archive) as z:
            ssd = z.read("SystemStructure.ssd").decode()
        tensions = sorted({n for n in re.findall(r'name="(cable\[\d+\]\.tension)"', ssd)},
                          key=lambda n: int(n[6:n.index("]")]))
        names = tensions + ["rotator.force.north", "rotator.force.east", "rotator.force.down", "rotator.down"]
        data = run_fmpy(archive, a.stop, step, names)
    else:
        tensions, names, data = run_libcosim(archive, a.stop, step)
    np.savetxt(a.out / "ssp.csv", data, delimiter=",", header=",".join(["time", *names]), comments="", fmt="%.17g")
    late = data[:, 0] >= min(5.0, a.stop / 2)
    col = {n: data[:, i + 1] for i, n in enumerate(names)}
    t = data[:, 1:1 + len(tensions)]
    print(f"ssp: {data[-1, 0]:.1f} s simulated in {a.host}")
    print(f"  tensions: {t.min():.1f} .. {t.max():.1f} N")
    print(f"  rotator heave (peak to peak, settled): {np.ptp(col['rotator.down'][late]):.3f} m")
    print(f"  load on the ship, down: mean {col['rotator.force.down'][late].mean():.1f} N")
    print(f"  files: {archive}, {a.out / 'ssp.csv'}")


if __name__ == "__main__":
    main()
