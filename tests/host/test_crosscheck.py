"""The cross-check fixtures in fmpy: fixtures/TwoStageCableRobot_in.csv fed at the step size of
_ref.opt reproduces _ref.csv (written by the native runner, `tests/fixtures.rs`) within RelTol."""

import numpy as np
from conftest import ROOT

import cablerobot_host as host

FIXTURES = ROOT / "fixtures"


def test_fmpy_reproduces_the_cross_check_reference(robot_fmu):
    opt = dict(line.strip().split(",") for line in open(FIXTURES / "TwoStageCableRobot_ref.opt"))
    stop, step, rtol = float(opt["StopTime"]), float(opt["StepSize"]), float(opt["RelTol"])
    inputs = host.read_csv(FIXTURES / "TwoStageCableRobot_in.csv")
    ref = host.read_csv(FIXTURES / "TwoStageCableRobot_ref.csv")
    names = [n for n in ref.dtype.names if n != "time"]
    run = host.simulate(robot_fmu, stop, inputs, dt=step, outputs=names)
    assert len(run) == len(ref)
    assert np.allclose(run["time"], ref["time"], rtol=0, atol=1e-9)
    for n in names:
        scale = max(1.0, float(np.max(np.abs(ref[n]))))
        err = float(np.max(np.abs(run[n] - ref[n])))
        assert err <= rtol * scale, f"{n}: max difference {err:.3e} (scale {scale:.3e})"
