"""Fixtures for the platform tests: the packaged FMUs (built by `make fmu`), unpacked.

ROBOT_FMU and SHIP_FMU override the FMU paths (default target/fmu/*.fmu), as in tests/host.
"""

import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
from cablerobot_host import runs as cablehost

#: (model identifier, FMU path) of every packaged model
MODELS = {
    "TwoStageCableRobot": cablehost.robot_fmu,
    "ShipMotion": cablehost.ship_fmu,
    "Vessel": cablehost.vessel_fmu,
}


@pytest.fixture(scope="session", params=sorted(MODELS))
def packaged(request, tmp_path_factory):
    """(model identifier, folder of the unpacked .fmu) for each model."""
    ident = request.param
    fmu = cablehost.require(MODELS[ident]())
    out = tmp_path_factory.mktemp(ident)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(out)
    return ident, out
