#!/usr/bin/env python3
"""The paper's Sec. 4 scenario in fmpy.

The rotator heaves z_A = 1 m * sin(0.5 pi t); the robot starts at z_b = 5 m, z_c = 8 m at rest
and regulates to its set point z_b = 6 m, z_c = 10 m (the FMU's target start values). The heave
and its exact derivatives are given as the inputs rotator.down, rotator.v_down and
rotator.a_down, sampled every 1 ms, the communication step.

    .venv/bin/python examples/fmpy/paper.py --stop 20 --out out/examples

writes paper.csv (time plus the FMU's output names), paper.mcap (the FMU's own log; open it in
Foxglove) and paper.png, and prints a summary.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
import cablehost  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=20.0, help="stop time (s), default 20")
    ap.add_argument("--out", type=Path, default=Path("out/examples"), help="output folder")
    ap.add_argument("--fmu", type=Path, default=cablehost.robot_fmu(), help="the robot FMU")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    data = cablehost.simulate(a.fmu, a.stop, cablehost.heave_input(a.stop), log_path=a.out / "paper.mcap")
    cablehost.write_csv(data, a.out / "paper.csv")
    cablehost.plot(data, a.out / "paper.png", "Paper scenario (Sec. 4): 1 m heave at 0.25 Hz, fmpy")
    print(cablehost.format_summary("paper", cablehost.summary(data)))
    print(f"  files: {a.out / 'paper.csv'}, {a.out / 'paper.mcap'}, {a.out / 'paper.png'}")
    return data


if __name__ == "__main__":
    main()
