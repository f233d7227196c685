"""The robot FMU in fmpy: validation, the paper's scenario, pose-only coupling, the ship load."""

import numpy as np
from conftest import PAPER_STOP, ROOT, cablesim
from fmpy.validation import validate_fmu

import cablerobot_host as host

G = 9.81
M_B, M_C = 100.0, 500.0


def test_validate_fmu_reports_no_problems(robot_fmu):
    problems = validate_fmu(str(robot_fmu))
    assert problems == [], "\n".join(problems)


def test_ship_fmu_validates_too(ship_fmu):
    problems = validate_fmu(str(ship_fmu))
    assert problems == [], "\n".join(problems)


def test_paper_scenario_tracks_with_positive_finite_tensions(paper_run, names):
    d = paper_run
    tens = host.tensions(d, names)
    assert np.all(np.isfinite(tens))
    assert tens.min() > 0.0, f"a cable went slack: min tension {tens.min()} N"
    late = d["time"] >= 4.0
    err = host.tracking_error(d, names)
    e_z = max(np.abs(err[n][late]).max() for n in ("spreader.z", "effector.z"))
    assert e_z < 0.02, f"|e_z| = {e_z} m after 4 s"
    # steady state: the tensions swing around the static values by about 1 +- 2.47/9.81
    assert 300.0 < tens[late].min() and tens[late].max() < 1300.0, (tens[late].min(), tens[late].max())


def test_paper_scenario_is_reproducible_bit_for_bit(robot_fmu, names, paper_run):
    again = host.simulate(robot_fmu, PAPER_STOP, host.heave_input(names, PAPER_STOP))
    for n in paper_run.dtype.names:
        assert np.array_equal(paper_run[n], again[n]), f"{n} differs between two identical fmpy runs"


def native_trajectory(tmp_path):
    """The native runner's paper trajectory (time plus FMU output names), with the rotator
    motion sampled once per 1 ms interval and extrapolated with its rates and accelerations
    (input_hold = "taylor"): what the FMU does with the inputs fmpy sets."""
    paper = (ROOT / "fixtures/paper.toml").read_text()
    assert "stop_time = 20.0" in paper, "fixtures/paper.toml changed: update this test"
    scenario = tmp_path / "paper-taylor.toml"
    scenario.write_text(paper.replace("stop_time = 20.0", f'stop_time = {PAPER_STOP}\ninput_hold = "taylor"'))
    out = tmp_path / "native"
    cablesim("run", "--scenario", scenario, "--out", out)
    return host.read_csv(out / "trajectory.csv")


def test_paper_scenario_reproduces_the_native_runner(paper_run, names, tmp_path):
    ref = native_trajectory(tmp_path)
    common = [n for n in paper_run.dtype.names if n in ref.dtype.names and n != "time"]
    assert set(names.tensions) <= set(common), f"the runner's CSV lacks tensions: {ref.dtype.names}"
    idx = np.searchsorted(ref["time"], paper_run["time"] - 1e-9)
    assert np.allclose(ref["time"][idx], paper_run["time"], atol=1e-9, rtol=0)
    for n in common:
        a, b = paper_run[n].astype(float), ref[n][idx].astype(float)
        tol = 1e-9 * max(1.0, np.abs(b).max())
        worst = np.abs(a - b).max()
        assert worst <= tol, f"{n}: fmpy and the native runner differ by {worst:.3e} (tol {tol:.1e})"


def test_pose_only_coupling_is_within_one_percent_in_tensions(robot_fmu, names, paper_run):
    # rotator.derivatives at its default (auto): no rate or acceleration input is set, so the
    # FMU derives them from the pose history
    pose_only = host.simulate(robot_fmu, PAPER_STOP, host.heave_input(names, PAPER_STOP, pose_only=True))
    late = paper_run["time"] >= 3.0
    assert not np.array_equal(pose_only["effector.z"], paper_run["effector.z"])
    for n in names.tensions:
        full, pose = paper_run[n][late], pose_only[n][late]
        rel = np.abs(pose - full) / np.abs(full)
        assert rel.max() <= 0.01, f"{n}: pose-only differs by {100 * rel.max():.3f} % at t = {paper_run['time'][late][rel.argmax()]:.3f} s"


def test_load_on_the_ship_is_the_sum_of_cable_forces(robot, names, paper_run):
    d = paper_run
    force, moment = host.cable_load_on_rotator(d, names, host.geometry(robot))
    reported = np.stack([d[n] for n in names.rotator_force], axis=-1)
    reported_m = np.stack([d[n] for n in names.rotator_moment], axis=-1)
    scale = np.abs(force).max()
    assert np.abs(reported - force).max() <= 1e-9 * scale, np.abs(reported - force).max()
    assert np.abs(reported_m - moment).max() <= 1e-9 * scale * 5.0, np.abs(reported_m - moment).max()
    # in NED the load pulls the ship down: about (m_b + m_c) (g - a_down) once settled
    late = d["time"] >= 4.0
    a_down = -host.HEAVE_AMPLITUDE * host.HEAVE_OMEGA**2 * np.sin(host.HEAVE_OMEGA * d["time"][late])
    quasi_static = (M_B + M_C) * (G - a_down)
    assert np.abs(d["rotator.force.down"][late] - quasi_static).max() < 0.05 * (M_B + M_C) * G
    assert np.abs(d["rotator.force.north"][late]).max() < 0.02 * (M_B + M_C) * G
