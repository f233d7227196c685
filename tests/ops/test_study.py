"""What an operability study is made of: a preset robot, its design sea at the crane top, the
job's criteria, the pass rule and the alpha factor as a campaign gives them, refused with the
file, line and key when wrong; `cableops converge` on the hardest cells of a real campaign of the real cablesim."""

from __future__ import annotations

import json
import subprocess
import tomllib
from pathlib import Path


from cableops import campaign as cp

from opsbase import CABLEOPS, CONTROLLER, ROOT
from opsbase import cablesim  # noqa: F401  the autouse fixture

CONTAINER = ROOT / "fixtures/container.toml"

PRESET = f"""name = "p"
preset = "{CONTAINER}"
duration = 20.0
tp = [9.5]
headings = [45]
seeds = [1, 2]

[hs]
min = 0.5
max = 2.5
tolerance = 1.0
"""
TASK = """
[receiver]
north = 0.0
east = 30.0
heading = 0.0
deck = [0.0, -8.0, -8.0]

[landing]
height = 2.0
hold = 2.0
speed = 0.5
"""


def write(tmp: Path, text: str, name: str = "c") -> Path:
    p = tmp / f"{name}.toml"
    p.write_text(text)
    return p


def cableops(*args):
    return subprocess.run([str(CABLEOPS), *map(str, args)], capture_output=True, text=True,
                          timeout=600)


def test_a_preset_campaign_starts_every_case_from_the_preset(tmp_path):
    preset = tomllib.loads(CONTAINER.read_text())
    c = cp.load(write(tmp_path, PRESET + '[params]\n"effector.mass" = 25000.0\n'
                      '[vary]\n"winch.power_max" = [80000.0, 120000.0]\n'))
    assert c.preset_path == CONTAINER and len(c.preset_sha256) == 64
    assert c.design_sea  # the default: each case's own motion at the crane top
    params = c.robot_params(1)
    # the preset's parameters, less its fixed design sea, then the campaign's and the variant's
    for k, v in preset["params"].items():
        if k.startswith("sea."):
            assert k not in params, k
        elif k not in ("effector.mass", "winch.power_max"):
            assert params[k] == v, k
    assert params["effector.mass"] == 25000.0 and params["winch.power_max"] == 120000.0
    s = c.scenario(cp.Case(variant=1, tp=9.5, heading=45.0, hs=1.0, seed=2))
    assert s["design_sea"] == "motion"
    assert s["rotator"]["point"] == preset["rotator"]["point"] == [0.0, 22.0, -25.0]
    assert s["targets"] == preset["targets"]
    assert s["rotator"]["sea"]["hs"] == 1.0 and s["rotator"]["sea"]["seed"] == 2


def test_a_campaign_that_gives_the_design_sea_keeps_it_and_a_task_replaces_the_targets(
        tmp_path):
    c = cp.load(write(tmp_path, PRESET + TASK + '[params]\n"sea.amplitude.down" = 1.2\n'))
    assert not c.design_sea
    s = c.scenario(cp.Case(variant=0, tp=9.5, heading=45.0, hs=1.0, seed=1))
    assert "design_sea" not in s and s["params"]["sea.amplitude.down"] == 1.2
    # the preset's other sea.* stay: the campaign fixed the design sea, the preset completes it
    assert s["params"]["sea.frequency.down"] == 0.714
    # the task's set point follows the deck: no targets, no initial state of the preset
    assert "targets" not in s and not any(k.startswith("initial.") for k in s["params"])
    # 2 m at a peak of 0.5 m/s: a quintic of 15/8 x 2 / 0.5 = 7.5 s
    assert s["landing"] == {"height": 2.0, "hold": 2.0, "lowering": 7.5}
    assert c.judged_in == "receiving deck frame"


def test_the_shipped_study_is_the_crane_top_design_over_eight_headings():
    c = cp.load(ROOT / "examples/operability/north-atlantic.toml")
    assert c.preset_path == ROOT / "fixtures/container-crane-top.toml" and c.design_sea
    s = c.scenario(cp.Case(variant=0, tp=8.4, heading=90.0, hs=1.0, seed=1))
    # drives, contact, the governor and the still hover (docs/studies/north-atlantic/)
    p = s["params"]
    assert p["winch.model"] == 1 and p["contact.model"] == 1 and p["control.governor"] == 1
    assert s["landing"]["hover"] == 1 and s["landing"]["spreader_above"] == 6.0
    assert c.headings == [float(h) for h in range(0, 360, 45)]
    assert c.receiver is not None and c.landing is not None
    names = dict(c.criteria.limits)
    assert names["effector_error_along_max"] == 0.025
    assert names["effector_error_across_max"] == 0.040
    assert names["landing_speed_max"] == 0.5
    assert c.pass_rule.rule == "fragility"
    assert c.alpha["value"] == 0.8
    # Tp covers the table's Tz classes 4.5 to 14.5 s (Tp = Tz / 0.7777)
    assert min(c.tp) <= 4.5 / 0.7777 + 0.1 and max(c.tp) >= 14.5 / 0.7777 - 0.1
    power = cp.load(ROOT / "examples/operability/winch-power.toml")
    # the sizing curve of the drives is this study at four powers (tests/ops/test_sizing.py)
    assert [v["winch.power_max"] for v in power.variants] == [50e3, 100e3, 200e3, 400e3]
    assert power.criteria == c.criteria and power.preset_path == c.preset_path
    quick = cp.load(ROOT / "examples/operability/quick.toml")
    assert quick.preset is None and not quick.design_sea


BAD = [
    # (appended text, the message; the line is found from the text)
    ("[criteria]\neffector_error_along_max = -0.01\n", "criteria.effector_error_along_max: -0.01"),
    ("[criteria]\ntension_margin_min = 1.5\n", "criteria.tension_margin_min: 1.5 is a share"),
    ("[criteria]\nlanding_speed_max = \"slow\"\n", "criteria.landing_speed_max: 'slow' must be"),
    ("[criteria]\nplacement_max = 0.02\n", "criteria.placement_max: unknown key"),
    ("[operability]\nalpha = \"dnv-st-n001\"\noperation_period = 12\n",
     "operability.alpha: the DNV-ST-N001 alpha table is not built in"),
    ("[operability]\nalpha = 1.2\n", "operability.alpha: 1.2 must not exceed 1"),
    ("[operability]\nalpha = -0.8\n", "operability.alpha: -0.8 must be positive"),
    ("[operability]\nalpha = 0.9\noperation_period = 96\n",
     "operability.operation_period: 96.0 h: a weather-restricted operation"),
    ("[operability]\noperation_period = 12\n", "operability.operation_period: needs alpha"),
    ("[pass_rule]\nrule = \"worst\"\n", "pass_rule.rule: 'worst' must be one of"),
    ("[pass_rule]\nquantile = 1.0\n", "pass_rule.quantile: 1.0 must lie strictly between"),
    ("[pass_rule]\nrule = \"every-seed\"\nquantile = 0.9\n",
     "pass_rule.quantile: applies to rule = \"gumbel\" only"),
    ('[params]\n"sea.amplitude.down" = 1.0\n', None),  # fine: the design sea is then fixed
    ('design_sea = "motion"\n[params]\n"sea.amplitude.down" = 1.0\n',
     "params.sea.amplitude.down: design_sea = \"motion\" sets the design sea"),
    ('[vary]\n"winch.horsepower" = [1.0, 2.0]\n', "vary.winch.horsepower"),
]


def test_bad_criteria_alpha_pass_rules_and_vary_names_exit_2_naming_file_line_and_key(
        tmp_path):
    for extra, message in BAD:
        if extra.startswith("design_sea"):
            text = extra.split("\n", 1)[0] + "\n" + PRESET + extra.split("\n", 1)[1]
        else:
            text = PRESET + extra
        p = write(tmp_path, text)
        out = tmp_path / "out"
        run = cableops("run", p, "--out", out, "--workers", 1) if message else None
        if message is None:
            cp.load(p)
            continue
        assert run.returncode == 2, (extra, run.stderr)
        key = message.split(":")[0].split(".", 1)[1]
        lines = text.splitlines()
        line = next(i for i, l in enumerate(lines, 1)
                    if l.split("=")[0].strip().strip('"') == key)
        assert f"{p}:{line}: {message}" in run.stderr, (extra, run.stderr)
        assert not (out / "cases").exists(), extra  # refused before any cluster started


def test_converge_runs_the_hardest_cells_at_every_seed_count_and_picks_the_fewest(tmp_path):
    # 2 Tp x 2 headings of the paper's law (it loses control in rough seas: opsbase), 8 s cases
    body = ("name = \"conv\"\nduration = 8.0\ntp = [8.0, 11.0]\nheadings = [0, 90]\n"
            "seeds = [1, 2]\n[hs]\nmin = 0.5\nmax = 6.0\ntolerance = 1.0\n"
            "[criteria]\neffector_error_max = 0.05\n" + CONTROLLER)
    p = write(tmp_path, body)
    out = tmp_path / "conv"
    run = cableops("converge", p, "--out", out, "--workers", 2, "--seed-counts", "2,3",
                   "--cells", 4)
    assert run.returncode == 0, run.stderr
    conv = json.loads((out / "convergence.json").read_text())
    assert conv["version"] == 2 and conv["seed_counts"] == [2, 3]
    assert "durations" not in conv and conv["duration"] == 8.0  # the task's length, not varied
    assert len(conv["cells"]) == 4
    # the hardest first: the campaign's own limits, lowest first
    firsts = [c["campaign_limit"] for c in conv["cells"]]
    assert firsts == sorted(firsts)
    assert [(r["seeds"]) for r in conv["runs"]] == [2] * 4 + [3] * 4
    assert conv["reference"] == {"seeds": 3} and conv["seeds"] == [1, 2, 3]
    ref = {json.dumps(r["cell"]): r["hs_limit"] for r in conv["runs"] if r["seeds"] == 3}
    chosen = conv["chosen"]["seeds"]
    for r in conv["runs"]:
        assert r["hs_limit_low"] <= r["hs_limit"] <= r["hs_limit_high"]
        if r["seeds"] == chosen:
            assert abs(r["hs_limit"] - ref[json.dumps(r["cell"])]) <= conv["tolerance"] + 1e-9
    if chosen == 3:  # 2 seeds missed somewhere by more than the tolerance
        assert any(abs(r["hs_limit"] - ref[json.dumps(r["cell"])]) > conv["tolerance"]
                   for r in conv["runs"] if r["seeds"] == 2)
    # more cells than the campaign has, or a grid, are refused before anything runs
    bad = cableops("converge", p, "--out", tmp_path / "bad", "--cells", "5")
    assert bad.returncode == 2 and "--cells 5: the campaign has 4 cells" in bad.stderr
    assert not (tmp_path / "bad").exists()
    old = cableops("converge", p, "--out", tmp_path / "bad", "--durations", "300,600")
    assert old.returncode == 2 and not (tmp_path / "bad").exists()


def test_the_task_s_choices_pass_to_every_case_and_bad_ones_exit_2(tmp_path):
    """[landing] hover, strategy, profile (codes) and their figures go to each case's scenario
    as given; a code that is not a number is refused with the file, line and key."""
    choices = TASK + "hover = 1\nstrategy = 1\nprofile = 1\nhover_clearance = 0.8\nwait_max = 90.0\n"
    c = cp.load(write(tmp_path, PRESET + choices))
    s = c.scenario(cp.Case(variant=0, tp=9.5, heading=45.0, hs=1.0, seed=1))
    assert s["landing"]["hover"] == 1 and isinstance(s["landing"]["hover"], int)
    assert s["landing"]["strategy"] == 1 and s["landing"]["profile"] == 1
    assert s["landing"]["hover_clearance"] == 0.8 and s["landing"]["wait_max"] == 90.0
    assert "hover = 1\n" in c.scenario_toml(cp.Case(variant=0, tp=9.5, heading=45.0, hs=1.0, seed=1))
    p = write(tmp_path, PRESET + TASK + 'hover = "still"\n', name="bad")
    run = cableops("run", p, "--out", tmp_path / "out")
    assert run.returncode == 2, run.stderr
    assert "landing.hover" in run.stderr and "bad.toml:" in run.stderr, run.stderr
