"""Sizing curves: a campaign that changes only what it sets of another (`base`), a linked axis
(`[vary.NAME]`: parameters moved together, drawn against one value), and the cases a sizing run
shares with its base's run taken from it (`--reuse`), not run again."""

from __future__ import annotations

import csv
import json
import subprocess
from pathlib import Path

import pytest

from cableops import campaign as cp

from opsbase import CABLEOPS, ROOT
from opsbase import cablesim  # noqa: F401  the autouse fixture

OPS = ROOT / "examples/operability"
CONTAINER = ROOT / "fixtures/container.toml"


def cableops(*args):
    return subprocess.run([str(CABLEOPS), *map(str, args)], capture_output=True, text=True,
                          timeout=600)


def write(tmp: Path, name: str, text: str) -> Path:
    p = tmp / f"{name}.toml"
    p.write_text(text)
    return p


def test_the_shipped_sizing_campaigns_are_the_study_with_one_axis_varied():
    study = cp.load(OPS / "north-atlantic.toml")
    power = cp.load(OPS / "winch-power.toml")
    spread = cp.load(OPS / "frame-spread.toml")
    for c in (power, spread):
        for field in ("tp", "headings", "seeds", "duration", "output_interval", "params",
                      "receiver", "landing", "preset", "pass_rule", "alpha", "hs_min",
                      "hs_max", "hs_tolerance"):
            assert getattr(c, field) == getattr(study, field), (c.name, field)
        assert c.criteria.limits == study.criteria.limits
        # the base's text is part of the campaign's hash: a change to the study changes them
        assert c.sha256 != cp.load(OPS / "north-atlantic.toml").sha256
    assert [v["winch.power_max"] for v in power.variants] == [50e3, 100e3, 200e3, 400e3]
    assert spread.variant_axes == [{"spread": 1.0}, {"spread": 1.25}, {"spread": 1.5}]
    preset = study.preset["params"]
    for scale, v in zip((1.0, 1.25, 1.5), spread.variants):
        assert len(v) == 10
        for name, x in v.items():
            # the container preset's frame, scaled
            assert x / scale == pytest.approx(spread.variants[0][name])
        if scale == 1.25:
            assert all(preset[k] == x for k, x in v.items())
    # the variant that is the design runs the study's very cases (the same ids)
    for hs, seed in ((0.5, 1), (2.0, 3)):
        case = cp.Case(variant=0, tp=10.9, heading=90.0, hs=hs, seed=seed)
        assert power.case_id(cp.Case(**{**case.__dict__, "variant": 1})) == study.case_id(case)
        assert spread.case_id(cp.Case(**{**case.__dict__, "variant": 1})) == study.case_id(case)
        assert spread.case_id(case) != study.case_id(case)


def test_a_bad_base_or_linked_axis_is_refused_with_the_file_line_and_key(tmp_path):
    base = write(tmp_path, "b", f'name = "b"\npreset = "{CONTAINER}"\nduration = 8.0\n'
                 "tp = [9.7]\nheadings = [40]\nseeds = [1]\n[hs]\ngrid = [0.5, 1.0]\n")
    cases = [
        ('base = "nowhere.toml"\n', "s.toml:1: base: "),
        ('base = 3\n', "s.toml:1: base: 3 must be a campaign file's name"),
        ('base = "b.toml"\n[vary.scale]\naxis = [1.0, 2.0]\n"winch.power_max" = [1e5]\n',
         "s.toml:4: vary.scale.winch.power_max: [100000.0] must be a list of 2 values"),
        ('base = "b.toml"\n[vary.scale]\n"winch.power_max" = [1e5, 2e5]\n',
         "s.toml:2: vary.scale: needs axis = "),
        ('base = "b.toml"\n[vary.scale]\naxis = [1.0]\n', "vary.scale: names no parameter"),
        ('base = "b.toml"\n[vary]\n"winch.power_max" = [1e5]\n[vary.scale]\naxis = [1.0]\n'
         '"winch.power_max" = [2e5]\n', "winch.power_max is varied by more than one axis"),
        # a key the file takes from its base is reported where the base sets it
        ('base = "b.toml"\nseeds = [1]\n', None),
    ]
    for text, expected in cases:
        p = write(tmp_path, "s", text)
        if expected is None:
            assert cp.load(p).tp == [9.7]
            continue
        with pytest.raises(cp.CampaignError) as e:
            cp.load(p)
        assert expected in str(e.value), (text, str(e.value))
    write(tmp_path, "b", base.read_text().replace("tp = [9.7]", "tp = [-1.0]"))
    with pytest.raises(cp.CampaignError, match=r"b\.toml:4: tp"):
        cp.load(write(tmp_path, "s", 'base = "b.toml"\n'))
    write(tmp_path, "b", 'base = "c.toml"\n' + base.read_text())
    with pytest.raises(cp.CampaignError, match="a base campaign has no base"):
        cp.load(write(tmp_path, "s", 'base = "b.toml"\n'))


def test_a_sizing_run_takes_the_cases_it_shares_with_its_base_run_and_draws_its_axis(tmp_path):
    write(tmp_path, "b", f'name = "b"\npreset = "{CONTAINER}"\nduration = 8.0\n'
          'output_interval = 0.1\ntp = [9.7]\nheadings = [40]\nseeds = [1]\n'
          'pass_rule = { rule = "gumbel" }\n[hs]\ngrid = [0.5, 1.0]\n'
          "[criteria]\neffector_error_max = 0.05\n")
    s = write(tmp_path, "s", 'base = "b.toml"\nname = "s"\n[vary.scale]\naxis = [1.0, 2.0]\n'
              '"winch.power_max" = [100000.0, 200000.0]\n')
    first = cableops("run", tmp_path / "b.toml", "--out", tmp_path / "base", "--workers", 2)
    assert first.returncode == 0, first.stderr
    run = cableops("run", s, "--out", tmp_path / "sizing", "--reuse", tmp_path / "base",
                   "--workers", 2)
    assert run.returncode == 0, run.stderr
    final = [line for line in run.stderr.splitlines() if "cases:" in line][-1]
    # the preset's 100 kW: the base's two cases, taken; the 200 kW variant's two, run
    assert "4 done (2 from an earlier run)" in final, final
    with open(tmp_path / "sizing" / "cases.csv") as f:
        rows = list(csv.DictReader(f))
    with open(tmp_path / "base" / "cases.csv") as f:
        base_rows = {r["id"]: r for r in csv.DictReader(f)}
    assert sorted({r["scale"] for r in rows}) == ["1.0", "2.0"]
    for r in rows:
        if r["scale"] == "1.0":
            theirs = base_rows[r["id"]]
            assert r["effector_error_max"] == theirs["effector_error_max"]
            assert r["variant"] == "0"
        else:
            assert r["id"] not in base_rows and r["variant"] == "1"
    # the taken records are this campaign's: written with its case, the base's untouched
    for r in rows:
        record = json.loads((tmp_path / "sizing" / "cases" / f"{r['id']}.json").read_text())
        assert record["case"]["variant"] == int(r["variant"])
    again = cableops("run", s, "--out", tmp_path / "sizing", "--workers", 2)
    assert again.returncode == 0, again.stderr
    assert "4 done (4 from an earlier run)" in again.stderr
    op = json.loads((tmp_path / "sizing" / "operability.json").read_text())
    assert [v["axes"] for v in op["variants"]] == [{"scale": 1.0}, {"scale": 2.0}]
    html = (tmp_path / "sizing" / "report.html").read_text()
    assert 'id="fig-axis-0"' in html and "operability against scale" in html
