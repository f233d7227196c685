"""The examples and the demo run headless with short stop times and leave sane outputs."""

import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT

import cablehost

ENV = {**os.environ, "MPLBACKEND": "Agg"}


def run(script, *args):
    r = subprocess.run([sys.executable, str(ROOT / script), *map(str, args)], cwd=ROOT, env=ENV,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"{script} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    return r.stdout


def load(path):
    assert path.is_file() and path.stat().st_size > 0, f"{path} missing or empty"
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="")


def check_run(out, stem, settle, bound, positive_after=0.0):
    for ext in ("csv", "mcap", "png"):
        f = out / f"{stem}.{ext}"
        assert f.is_file() and f.stat().st_size > 0, f"{f} missing or empty"
    d = load(out / f"{stem}.csv")
    tens = np.stack([d[n] for n in cablehost.TENSIONS], axis=-1)
    assert np.all(np.isfinite(tens)), f"{stem}: non-finite tensions"
    after = d["time"] >= positive_after
    assert tens[after].min() > 0.0, f"{stem}: a tension reached {tens[after].min()} N after {positive_after} s"
    err = cablehost.tracking_error(d)
    load_err = np.linalg.norm(err[:, 6:9], axis=-1)
    assert np.all(np.isfinite(load_err))
    assert load_err.max() <= load_err[0] + 0.05, f"{stem}: the load's error grew to {load_err.max()} m"
    late = d["time"] >= settle
    assert late.any()
    assert load_err[late].max() < bound, f"{stem}: load tracking error {load_err[late].max():.4f} m after {settle} s"
    return d


@pytest.mark.parametrize(
    "script, args, stem",
    [
        ("examples/fmpy/paper.py", ["--stop", 3], "paper"),
        ("examples/fmpy/ship_to_ship.py", ["--stop", 3], "ship-to-ship"),
        ("examples/fmpy/csv_motion.py", ["--stop", 3], "csv-motion"),
    ],
)
def test_fmpy_examples_run_headless(robot_fmu, tmp_path, script, args, stem):
    stdout = run(script, *args, "--out", tmp_path, "--fmu", robot_fmu)
    assert "tensions:" in stdout and "slack events:" in stdout, stdout
    check_run(tmp_path, stem, settle=2.5, bound=0.05)


def test_csv_example_without_rates_uses_the_pose_history(robot_fmu, tmp_path):
    sample = cablehost.read_motion_csv(ROOT / "examples/fmpy/ship_motion.csv")
    pose_only = tmp_path / "pose_only.csv"
    keep = ["time", *[n for n in sample.dtype.names if n in cablehost.ROTATOR_POSE]]
    cablehost.write_csv(sample[keep], pose_only)
    run("examples/fmpy/csv_motion.py", "--csv", pose_only, "--stop", 3, "--out", tmp_path, "--fmu", robot_fmu)
    # the file starts with the ship already moving: the pose history needs a few steps to
    # give its rates, and the cables may go slack in that first instant
    check_run(tmp_path, "csv-motion", settle=2.5, bound=0.05, positive_after=0.5)


def test_demo_writes_its_files_and_summary(robot_fmu, ship_fmu, tmp_path):
    stdout = run("scripts/demo.py", "--out", tmp_path, "--paper-stop", 3, "--sea-stop", 5)
    for name in ("paper", "sea-state-4"):
        check_run(tmp_path, name, settle=2.5, bound=0.05)
        assert str(tmp_path / f"{name}.png") in stdout
    for word in ("tensions:", "slack events:", "RMS", "inertial motion"):
        assert word in stdout, f"the demo's summary lacks {word!r}:\n{stdout}"


@pytest.mark.parametrize(
    "text, message",
    [
        ("t,rotator.down\n0,0\n", "first column must be 'time'"),
        ("time,rotator.heave\n0,0\n", "unknown column 'rotator.heave'"),
        ("time,rotator.down\n0,0\n0.1,abc\n", "'abc' is not a number"),
        ("time,rotator.down\n0,0\n0.1,nan\n", "is not finite"),
        ("time,rotator.down\n0,0\n0,1\n", "time must increase strictly (line 3)"),
    ],
)
def test_a_bad_motion_csv_is_refused_with_the_offending_value(tmp_path, text, message):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        cablehost.read_motion_csv(p)
