"""The host package's own logic: names found in the real model description, and the motion
CSV reader accepting and refusing what the native runner's reader (cablesim) does."""

import numpy as np
import pytest
from conftest import ROOT, cablesim

import cablerobot_host as host

COMMITTED_XML = ROOT / "modelDescription/modelDescription.xml"


def test_names_from_the_fmu_equal_those_from_the_committed_xml(names):
    assert host.RobotNames.of(host.Model(COMMITTED_XML)) == names


def test_the_groups_are_consistent_with_the_model_description(robot, names):
    cables = {n.split("]")[0] for n in robot.outputs if n.startswith("cable[")}
    assert len(names.tensions) == len(names.slack) == len(cables) > 0
    assert all(robot.variable(n).type == "Boolean" for n in names.slack)
    for group, order in ((names.rotator_pose, 0), (names.rotator_rates, -1), (names.rotator_accs, -2)):
        assert len(group) == 6 and all(robot.time_exponent(n) == order for n in group), group
        assert all(robot.variable(n).causality == "input" for n in group)
    for pose in names.rotator_pose:
        rate, acc = names.derivatives_of(pose)
        axis = pose.removeprefix("rotator.")
        assert axis in rate and axis in acc and robot.variable(rate).unit.startswith(robot.variable(pose).unit)
    assert len(names.tracked) == 12
    for state, target in names.tracked:
        assert robot.variable(state).unit == robot.variable(target).unit
    assert set(names.recorded) == set(robot.outputs) | set(robot.inputs)
    geo = host.geometry(robot)
    assert {b: g.shape for b, g in geo.items()} == {"rotator": (12, 3), "spreader": (12, 3), "effector": (6, 3)}
    assert np.all(np.isfinite(geo["rotator"]))


def with_extra(tmp_path, extra, types=""):
    xml = COMMITTED_XML.read_text()
    xml = xml.replace("</ModelVariables>", extra + "\n  </ModelVariables>")
    if types:
        xml = xml.replace("<ModelVariables>", types + "\n  <ModelVariables>")
    p = tmp_path / "modelDescription.xml"
    p.write_text(xml)
    return host.Model(p)


def test_an_output_the_fmu_adds_is_found_without_an_edit(tmp_path, names):
    model = with_extra(tmp_path, """    <ScalarVariable name="cable[13].tension" valueReference="9999" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="control.new_count" valueReference="9998" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>""")
    more = host.RobotNames.of(model)
    assert more.tensions == names.tensions + ("cable[13].tension",)
    assert {"cable[13].tension", "control.new_count"} <= set(more.recorded)
    assert more.rotator_inputs == names.rotator_inputs and more.tracked == names.tracked


def test_enumeration_items_are_read_from_the_type_definitions(tmp_path):
    types = """  <TypeDefinitions>
    <SimpleType name="Modes"><Enumeration><Item name="inputs" value="0"/><Item name="history" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>"""
    model = with_extra(tmp_path, """    <ScalarVariable name="test.mode" valueReference="9997" causality="parameter" variability="fixed">
      <Enumeration declaredType="Modes" start="2"/>
    </ScalarVariable>""", types)
    assert model.enumeration("test.mode") == {"inputs": 0, "history": 2}
    assert model.start("test.mode") == 2
    with pytest.raises(LookupError, match="spreader.mass"):
        model.enumeration("spreader.mass")


HEADER = "time,rotator.down,rotator.v_down"

#: (file text, what the reader says: None = accepted, else a part of the message)
CASES = [
    (f"{HEADER}\n0,0,0\n0.1,1,2\n", None),
    (f"# comment\n{HEADER}\n\n0,0,0\n#c\n 0.1 , 1 ,2\n", None),
    ("rotator.down,junk,time\n0,abc,0\n1,nan,0.5\n", None),  # unknown columns are ignored
    ('time,"rotator.down"\n0,.5\n1e-1,+1.\n', None),
    ("rotator.down\n0\n1\n", "no `time` column"),
    ("", "no `time` column"),
    (f"{HEADER}\n0,0,0\n", "needs at least two rows"),
    (f"{HEADER}\n0,0,0\n0.1,abc,0\n", 'row 3: column "rotator.down" = "abc" is not a number'),
    (f"{HEADER}\n0,0,0\n0.1,1_0,0\n", 'row 3: column "rotator.down" = "1_0" is not a number'),
    (f"{HEADER}\n# c\n0,0,0\n0.1,0,inf\n", 'row 3: column "rotator.v_down" is not finite'),
    (f"{HEADER}\n0,0,0\n0,1,1\n", "row 3: time 0 does not increase (previous 0)"),
    (f"{HEADER}\n0.5,0,0\n1e-7,1,1\n", "row 3: time 0.0000001 does not increase (previous 0.5)"),
    (f"{HEADER}\n0,0,0\n0.1,abc,nan\n", 'column "rotator.down" = "abc" is not a number'),
    (f"{HEADER}\n0,0,0\n0.1,1\n", "found record with 2 fields, but the previous record has 3 fields"),
]


@pytest.mark.parametrize("text, message", CASES)
def test_the_motion_reader_agrees_with_the_native_runner(names, tmp_path, text, message):
    table = tmp_path / "motion.csv"
    table.write_text(text)
    scenario = tmp_path / "s.toml"
    scenario.write_text('name = "csv"\nstop_time = 0.002\noutput_interval = 0.001\n'
                        '[rotator]\nkind = "csv"\nfile = "motion.csv"\n')
    native = cablesim("run", "--scenario", scenario, "--out", tmp_path / "out", check=False)

    def read():
        return host.read_motion_table(table, names.rotator_pose, names.rotator_rates, names.rotator_accs)

    if message is None:
        assert native.returncode == 0, native.stderr
        assert len(read()) >= 2
    else:
        assert native.returncode != 0, "the native runner accepted it"
        assert message in native.stderr, native.stderr
        with pytest.raises(host.MotionCsvError) as e:
            read()
        assert message in str(e.value) and str(e.value).startswith(str(table))


def test_missing_derivatives_are_central_differences(names, tmp_path):
    t = np.linspace(0.0, 1.0, 11)
    p = tmp_path / "quadratic.csv"
    p.write_text("time,rotator.down,rotator.v_roll_is_ignored\n" + "".join(f"{float(a)!r},{float(a * a)!r},0\n" for a in t))
    m = host.read_motion_table(p, names.rotator_pose, names.rotator_rates, names.rotator_accs)
    rate, acc = names.derivatives_of("rotator.down")
    assert np.allclose(m[rate][1:-1], 2 * t[1:-1], rtol=0, atol=1e-12)  # exact for a parabola
    assert m[rate][0] == pytest.approx(t[1]) and m[rate][-1] == pytest.approx(2 - t[1])
    assert np.allclose(m[acc][2:-2], 2.0, rtol=0, atol=1e-9)
    assert np.all(m["rotator.north"] == 0.0) and np.all(m["rotator.v_north"] == 0.0)
