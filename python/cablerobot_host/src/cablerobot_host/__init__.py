"""Host-side helpers for the TwoStageCableRobot and ShipMotion FMUs.

Used by the repository's host tests (tests/host), ``make demo`` and the scripts; everything
drives the real .fmu files in real FMI hosts (fmpy, libcosimpy). Variable names come from the
FMU's modelDescription.xml (:mod:`cablerobot_host.model`), never from a list typed here.

    from cablerobot_host import Model, RobotNames, simulate, heave_input, summary
    model = Model("target/fmu/TwoStageCableRobot.fmu")
    names = RobotNames.of(model)
    data = simulate(model.source, 6.0, heave_input(names, 6.0))
    print(format_summary("paper", summary(data, names)))
"""

from .analysis import (
    cable_load_on_rotator,
    effector_position_error,
    format_summary,
    geometry,
    read_csv,
    rot_zyx,
    slack_events,
    summary,
    targets_of,
    tensions,
    tracking_error,
    write_csv,
)
from .model import Model, RobotNames
from .motion import MotionCsvError, read_motion_table
from .plots import plot
from .runs import (
    HEAVE_AMPLITUDE,
    HEAVE_OMEGA,
    OspRun,
    heave_input,
    osp_config,
    require,
    robot_fmu,
    ship_fmu,
    vessel_fmu,
    simulate,
    table,
)

__all__ = [
    "HEAVE_AMPLITUDE", "HEAVE_OMEGA", "Model", "MotionCsvError", "OspRun", "RobotNames",
    "cable_load_on_rotator", "effector_position_error", "format_summary", "geometry", "heave_input",
    "osp_config", "plot", "read_csv", "read_motion_table", "require", "robot_fmu", "rot_zyx",
    "ship_fmu", "simulate", "slack_events", "summary", "table", "targets_of", "tensions",
    "vessel_fmu",
    "tracking_error", "write_csv",
]
