"""The Vessel FMU in real hosts: every shipped OSP system in libcosim, the two-way coupling in a
plain fmpy loop (examples/fmpy/vessel_coupling.py) against the statics and natural periods of
the vessel's parameters, a 24 t payload, and refused parameters and capsizing loads."""

import importlib.util

import numpy as np
import pytest
from conftest import ROOT, fmu_path
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from cablerobot_host.slave import Slave

import cablerobot_host as host


# the robot logs to <instance>.mcap in the working directory: a temporary one (conftest.py)
pytestmark = pytest.mark.usefixtures("logs_in_a_temporary_folder")


RHO, G = 1025.0, 9.81  # the vessel's defaults: vessel.water_density, the robot's gravity
MASS, A_WP, GM_T = 8.0e6, 1373.0, 1.95  # vessel.mass, vessel.waterplane_area, vessel.gm_transverse
C44 = RHO * G * (MASS / RHO) * GM_T
Y, Z = 8.0, -10.0  # crane point 8 m to starboard, 10 m above the waterline


def _example():
    spec = importlib.util.spec_from_file_location("vessel_coupling", ROOT / "examples/fmpy/vessel_coupling.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


vc = _example()


@pytest.fixture(scope="session")
def vessel_fmu():
    return fmu_path("VESSEL_FMU", "Vessel.fmu")


@pytest.mark.parametrize("config", sorted(p.relative_to(ROOT) for p in (ROOT / "examples").rglob("OspSystemStructure.xml")),
                         ids=str)
def test_every_shipped_osp_system_runs_in_libcosim(config, robot_fmu, ship_fmu, vessel_fmu, names, tmp_path):
    cfg = host.osp_config(ROOT / config, tmp_path, {"TwoStageCableRobot.fmu": robot_fmu, "ShipMotion.fmu": ship_fmu,
                                                     "Vessel.fmu": vessel_fmu})
    run = host.OspRun(cfg)
    assert "robot" in run.slaves
    d = run.run(5.0, 0.01, list(names.tensions) + ["rotator.down"])
    tens = np.stack([d[n] for n in names.tensions], -1)
    assert np.all(np.isfinite(tens)) and tens[d["time"] >= 0.1].min() > 0.0, f"{config}: min tension {tens.min()} N"
    assert np.ptp(d["rotator.down"]) > 0.1, f"{config}: the rotator did not move"


def statics(d, y, z, since):
    """Mean load, heave and roll after `since`, and the predicted heave and heel."""
    late = d["time"] >= since
    f_down, f_east = d["rotator.force.down"][late].mean(), d["rotator.force.east"][late].mean()
    m_roll = d["rotator.moment.north"][late].mean() + y * f_down - z * f_east  # about the reference point
    return {
        "heave": d["vessel.down"][late].mean(), "roll": d["vessel.roll"][late].mean(),
        "heave_pred": f_down / (RHO * G * A_WP),
        "roll_pred": m_roll / (C44 - f_down * (-z)),  # the hanging load's W h lowers the stiffness
        "roll_plain": m_roll / C44,
    }


def test_a_steady_load_offsets_heave_and_heel_as_the_statics_say(robot_fmu, vessel_fmu):
    # calm water, the vessel starts unloaded; roll damping raised to 0.5 so 30 s settle it
    d = vc.couple(robot_fmu, vessel_fmu, 40.0, vessel_start={
        "sea.hs": 0.0, "vessel.settle": False, "vessel.damping_ratio.roll": 0.5,
        "vessel.crane_point.y": Y, "vessel.crane_point.z": Z})
    s = statics(d, Y, Z, 30.0)
    assert abs(s["heave"] / s["heave_pred"] - 1) < 0.02, s
    assert abs(s["roll"] / s["roll_pred"] - 1) < 0.02, s
    # 600 kg at 10 m: W h is 0.04 % of rho g V GM_T, so the plain formula holds as well
    assert abs(s["roll"] / s["roll_plain"] - 1) < 0.02, s
    assert s["heave"] > 0 and s["roll"] > 0, "the load pulls the starboard crane side down"


def period(t, x):
    x = x - x[len(x) // 2:].mean()
    up = np.where((x[:-1] < 0) & (x[1:] >= 0))[0]
    tc = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    assert len(tc) >= 4, "too few oscillations"
    return np.diff(tc).mean()


def test_a_payload_step_rings_at_the_natural_heave_and_roll_periods(robot_fmu, vessel_fmu):
    # the load appears at t = 0 on an unloaded vessel; light damping so the ringing is clear
    zeta = 0.05
    d = vc.couple(robot_fmu, vessel_fmu, 60.0, vessel_start={
        "sea.hs": 0.0, "vessel.settle": False, "vessel.damping_ratio.roll": zeta, "vessel.damping_ratio.heave": zeta,
        "vessel.crane_point.y": Y, "vessel.crane_point.z": Z})
    md = host.Model(vessel_fmu)
    # the undamped periods 2 pi sqrt((M + A) / C) from the hull's parameters, computed here:
    # C33 = rho g A_wp, C44 = rho g V GM_T = m g GM_T, M44 = m k_xx^2
    p = {n: md.start(f"vessel.{n}") for n in ("mass", "water_density", "waterplane_area", "gm_transverse",
                                              "gyradius.roll", "added_mass.heave", "added_mass.roll")}
    assert p["mass"] == MASS
    m = p["mass"]
    t_heave = 2 * np.pi * np.sqrt((m + p["added_mass.heave"]) / (p["water_density"] * G * p["waterplane_area"]))
    t_roll = 2 * np.pi * np.sqrt((m * p["gyradius.roll"] ** 2 + p["added_mass.roll"]) / (m * G * p["gm_transverse"]))
    # the FMU's own period outputs say the same
    s = Slave(vessel_fmu, "periods")
    try:
        s.fmu.setReal([s.vr["vessel.damping_ratio.heave"], s.vr["vessel.damping_ratio.roll"]], [zeta, zeta])
        s.fmu.enterInitializationMode()
        reported = s.get(["vessel.period.heave", "vessel.period.roll"])
        s.fmu.exitInitializationMode()
    finally:
        s.close()
    assert np.allclose(reported, [t_heave, t_roll], rtol=1e-9), (reported, t_heave, t_roll)
    damped = 1.0 / np.sqrt(1 - zeta**2)
    for name, measured, natural in (("heave", period(d["time"], d["vessel.down"]), t_heave),
                                    ("roll", period(d["time"], d["vessel.roll"]), t_roll)):
        assert abs(measured / (natural * damped) - 1) < 0.05, f"{name}: {measured:.3f} s vs {natural * damped:.3f} s"


def test_a_24_t_payload_moves_the_vessel_by_the_statics_and_the_robot_still_holds(robot_fmu, vessel_fmu, robot):
    k = 24000.0 / robot.start("effector.mass")
    robot_start = {"effector.mass": 24000.0, "cable.tension_max": robot.start("cable.tension_max") * k,
                   **{f"effector.inertia[{i}]": robot.start(f"effector.inertia[{i}]") * k for i in (1, 2, 3)}}
    z = -12.0
    vessel_start = {"sea.hs": 0.0, "vessel.damping_ratio.roll": 0.5, "vessel.crane_point.y": Y,
                    "vessel.crane_point.z": z}
    runs = {ow: vc.couple(robot_fmu, vessel_fmu, 30.0, robot_start=robot_start, vessel_start=vessel_start, one_way=ow)
            for ow in (True, False)}
    for ow, d in runs.items():
        late = d["time"] >= 0.1
        assert d["tensions"][late].min() > 0.0, f"one_way={ow}: a cable went slack"
        assert d["tensions"].max() < robot_start["cable.tension_max"], f"one_way={ow}: a cable saturated"
        assert d["rotator.force.down"][-1] > 0.9 * 24100 * G
    one, two = (statics(runs[ow], Y, z, 20.0) for ow in (True, False))
    dh, dr = two["heave"] - one["heave"], two["roll"] - one["roll"]
    assert abs(dh / two["heave_pred"] - 1) < 0.02, (dh, two)
    assert abs(dr / two["roll_pred"] - 1) < 0.02, (dr, two)
    # 24 t at 12 m: W h is 1.9 % of rho g V GM_T; the plain M / (rho g V GM_T) is that much low
    assert 0.01 < dr / two["roll_plain"] - 1 < 0.03, (dr, two)


def test_without_load_the_vessel_moves_as_shipmotion(vessel_fmu, ship_fmu):
    out = ["rotator.down", "rotator.roll", "rotator.pitch"]
    kw = dict(start_time=0.0, stop_time=600.0, step_size=0.1, output_interval=0.1, output=out, validate=False)
    v = simulate_fmu(str(vessel_fmu), **kw)
    s = simulate_fmu(str(ship_fmu), **kw)
    for n in out:
        ratio = v[n].std() / s[n].std()
        assert abs(ratio - 1) < 0.05, f"{n}: std ratio {ratio:.4f}"


@pytest.mark.parametrize("name,value", [("vessel.gm_transverse", 0.0), ("vessel.gm_longitudinal", -1.0),
                                        ("vessel.mass", 0.0), ("vessel.waterplane_area", -5.0),
                                        ("vessel.damping_ratio.roll", -0.1)])
def test_a_vessel_that_cannot_float_upright_is_refused_by_name(vessel_fmu, name, value):
    s = Slave(vessel_fmu, "bad")
    try:
        s.set([name], [value])
        s.fmu.enterInitializationMode()
        with pytest.raises(FMICallException) as e:
            s.fmu.exitInitializationMode()
        assert e.value.status == 3, "fmi2Error expected"
        assert any(name in m for m in s.messages), s.messages
    finally:
        s.free()


def test_a_capsizing_load_discards_the_step_and_says_why(vessel_fmu):
    s = Slave(vessel_fmu, "capsize")
    try:
        s.set(["sea.hs"], [0.0])
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        before = s.get(["vessel.roll"])[0]
        s.set(["rotator.moment.north"], [5e7])  # a static heel of 19 deg, past the 15 deg limit
        with pytest.raises(FMICallException) as e:
            for k in range(1000):
                s.fmu.doStep(k * 0.01, 0.01)
        assert e.value.status == 2, "fmi2Discard expected"
        assert any("capsize" in m for m in s.messages), s.messages[-3:]
        roll = s.get(["vessel.roll"])[0]
        assert np.isfinite(roll) and abs(roll) < np.radians(15.0) and roll != before
    finally:
        s.close()


def test_the_fmpy_coupling_example_runs_as_a_script(robot_fmu, vessel_fmu, tmp_path):
    import subprocess
    import sys

    out = tmp_path / "vessel.csv"
    r = subprocess.run([sys.executable, str(ROOT / "examples/fmpy/vessel_coupling.py"), "--stop", "3", "--robot",
                        robot_fmu, "--vessel", vessel_fmu, "--out", out], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "two-way" in r.stdout and "vessel heave" in r.stdout, r.stdout
    header = out.read_text().splitlines()[0].split(",")
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    assert rows.shape == (300, len(header)) and "rotator.force.down" in header
