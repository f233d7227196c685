"""The examples, each copied on its own into an empty folder with the .fmu files, and the demo:
they run headless with short stop times, and their results are checked here."""

import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT

import cablerobot_host as host

ENV = {k: v for k, v in {**os.environ, "MPLBACKEND": "Agg"}.items() if k not in ("ROBOT_FMU", "SHIP_FMU")}


def run(script, *args, cwd=ROOT, env=ENV, ok=True):
    r = subprocess.run([sys.executable, str(script), *map(str, args)], cwd=cwd, env=env,
                       capture_output=True, text=True, timeout=600)
    if ok:
        assert r.returncode == 0, f"{script} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    return r


def copied(tmp_path, example, *fmus, extra=()):
    """`example` (a path under examples/) and `extra` files of its folder copied alone into
    tmp_path/work with the given FMUs; returns the copy of the script."""
    work = tmp_path / "work"
    work.mkdir()
    src = ROOT / "examples" / example
    for f in (src, *(src.parent / e for e in extra), *fmus):
        shutil.copy(f, work / f.name)
    return work / src.name


def check_run(out, stem, names, robot, settle, bound, positive_after=0.0):
    for ext in ("csv", "mcap", "png"):
        f = out / f"{stem}.{ext}"
        assert f.is_file() and f.stat().st_size > 0, f"{f} missing or empty"
    d = host.read_csv(out / f"{stem}.csv")
    assert set(names.outputs) <= set(d.dtype.names), "the CSV lacks outputs"
    tens = host.tensions(d, names)
    assert np.all(np.isfinite(tens)), f"{stem}: non-finite tensions"
    after = d["time"] >= positive_after
    assert tens[after].min() > 0.0, f"{stem}: a tension reached {tens[after].min()} N after {positive_after} s"
    load_err = host.effector_position_error(d, names, robot)
    assert np.all(np.isfinite(load_err))
    assert load_err.max() <= load_err[0] + 0.05, f"{stem}: the load's error grew to {load_err.max()} m"
    late = d["time"] >= settle
    assert late.any()
    assert load_err[late].max() < bound, f"{stem}: load tracking error {load_err[late].max():.4f} m after {settle} s"
    return d


@pytest.mark.parametrize(
    "script, stem, extra",
    [("fmpy/paper.py", "paper", ()), ("fmpy/ship_to_ship.py", "ship-to-ship", ()),
     ("fmpy/csv_motion.py", "csv-motion", ("ship_motion.csv",))],
)
def test_fmpy_examples_run_copied_out_with_the_fmu(robot_fmu, robot, names, tmp_path, script, stem, extra):
    copy = copied(tmp_path, script, robot_fmu, extra=extra)
    # no --fmu: the example finds TwoStageCableRobot.fmu next to itself
    stdout = run(copy, "--stop", 3, "--out", "out", cwd=copy.parent).stdout
    assert "tensions:" in stdout, stdout
    d = check_run(copy.parent / "out", stem, names, robot, settle=2.5, bound=0.05)
    if stem == "ship-to-ship":
        # the moving target reached the FMU: the load's error against the moving target is small
        assert np.ptp(d["target.effector.z"]) > 0.05
    if stem == "csv-motion":
        assert np.ptp(d["rotator.down"]) > 0.1 and np.ptp(d["rotator.roll"]) > 0.005


def test_csv_example_without_rates_uses_the_pose_history(robot_fmu, robot, names, tmp_path):
    sample = host.read_motion_table(ROOT / "examples/fmpy/ship_motion.csv", names.rotator_pose,
                                    names.rotator_rates, names.rotator_accs)
    pose_only = tmp_path / "pose_only.csv"
    host.write_csv(sample[["time", *names.rotator_pose]], pose_only)
    copy = copied(tmp_path, "fmpy/csv_motion.py", robot_fmu)
    run(copy, "--csv", pose_only, "--stop", 3, "--out", "out", cwd=copy.parent)
    # the file starts with the ship already moving: the pose history needs a few steps to
    # give its rates, and the cables may go slack in that first instant
    d = check_run(copy.parent / "out", "csv-motion", names, robot, settle=2.5, bound=0.05, positive_after=0.5)
    assert not {"rotator.v_down", "rotator.roll_rate"} & set(d.dtype.names)


@pytest.mark.parametrize(
    "text, message",
    [
        ("t,rotator.down\n0,0\n", "first column must be 'time'"),
        ("time,rotator.heave\n0,0\n", "unknown column 'rotator.heave'"),
        ("time,rotator.down\n0,0\n0.1,abc\n", "line 3, column 'rotator.down': 'abc' is not a number"),
        ("# c\ntime,rotator.down\n0,0\n0.1,nan\n", "line 4, column 'rotator.down': 'nan' is not finite"),
        ("time,rotator.down\n0,0\n0,1\n", "time must increase strictly (line 3)"),
    ],
)
def test_the_csv_example_refuses_a_bad_file_naming_the_value(robot_fmu, tmp_path, text, message):
    bad = tmp_path / "bad.csv"
    bad.write_text(text)
    r = run(ROOT / "examples/fmpy/csv_motion.py", "--csv", bad, "--fmu", robot_fmu, "--out", tmp_path, ok=False)
    assert r.returncode != 0 and message in r.stderr, r.stderr
    assert not (tmp_path / "csv-motion.csv").exists()


@pytest.mark.parametrize("script, extra", [
    ("osp/run_osp.py", ("OspSystemStructure.xml", "TwoStageCableRobot_OspModelDescription.xml",
                        "ShipMotion_OspModelDescription.xml")),
    ("ssp/run_ssp.py", ("SystemStructure.ssd",)),
])
def test_libcosim_examples_run_copied_out_with_the_fmus(robot_fmu, ship_fmu, names, tmp_path, script, extra):
    copy = copied(tmp_path, script, robot_fmu, ship_fmu, extra=extra)
    stem = copy.stem.removeprefix("run_")
    stdout = run(copy, "--stop", 10, "--out", "out", cwd=copy.parent).stdout
    assert "tensions:" in stdout, stdout
    d = host.read_csv(copy.parent / "out" / f"{stem}.csv")
    assert d["time"][-1] == pytest.approx(10.0)
    late = d["time"] >= 5.0
    tens = host.tensions(d, names)
    assert np.all(np.isfinite(tens)) and tens.min() > 0.0, tens.min()
    assert np.ptp(d["rotator.down"][late]) > 0.3, "the ship's heave did not reach the robot"
    weight = 600.0 * 9.81  # spreader and load hang from the ship
    assert abs(d["rotator.force.down"][late].mean() - weight) < 0.03 * weight


def test_demo_writes_its_files_and_summary(robot_fmu, ship_fmu, robot, names, tmp_path):
    env = {**ENV, "ROBOT_FMU": str(robot_fmu), "SHIP_FMU": str(ship_fmu)}
    stdout = run(ROOT / "scripts/demo.py", "--out", tmp_path, "--paper-stop", 3, "--sea-stop", 5, env=env).stdout
    for name in ("paper", "sea-state-4"):
        check_run(tmp_path, name, names, robot, settle=2.5, bound=0.05)
        assert str(tmp_path / f"{name}.png") in stdout
    for word in ("tensions:", "slack events:", "RMS", "inertial motion"):
        assert word in stdout, f"the demo's summary lacks {word!r}:\n{stdout}"
