"""RealIO, the set-step-get cycle through arrays made once, against fmpy's list calls."""

import math

import pytest
from fmpy.fmi1 import FMICallException

from cablerobot_host.slave import Slave

INPUTS = ["rotator.down", "rotator.v_down", "rotator.a_down"]
OUTPUTS = [f"cable[{i}].tension" for i in range(1, 13)] + ["spreader.z", "effector.z"]
H = 0.01
W = 0.5 * math.pi


def heave(t):
    return [-math.sin(W * t), -W * math.cos(W * t), W * W * math.sin(W * t)]


# the robot logs to <instance>.mcap in the working directory: a temporary one (conftest.py)
pytestmark = pytest.mark.usefixtures("logs_in_a_temporary_folder")


def started(path, name):
    s = Slave(path, name)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    return s


def test_real_io_gives_the_list_calls_results_bit_for_bit(robot_fmu):
    a, b = started(robot_fmu, "lists"), started(robot_fmu, "arrays")
    try:
        io = b.real_io(INPUTS, OUTPUTS)
        for k in range(200):
            t = k * H
            a.set(INPUTS, heave(t))
            a.fmu.doStep(t, H)
            y = list(io.step(t, H, heave(t)))
            assert y == a.get(OUTPUTS), f"t = {t}"
        assert 0.0 < min(y[:12]) and max(y[:12]) < 1e4
    finally:
        a.close()
        b.close()


def test_real_io_refuses_a_wrong_count_and_raises_on_an_fmi_error(robot_fmu):
    s = started(robot_fmu, "bad-io")
    try:
        io = s.real_io(INPUTS, OUTPUTS)
        with pytest.raises(ValueError, match="2 input values for 3 inputs"):
            io.step(0.0, H, [0.0, 0.0])
        with pytest.raises(FMICallException):
            io.step(0.0, H, [math.nan, 0.0, 0.0])
        assert any("rotator.down" in m for m in s.messages), s.messages
    finally:
        s.free()
