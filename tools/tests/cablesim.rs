//! The native runner end to end: scenario files in, trajectory.csv and a summary out; `cablesim
//! reach` on a task's scenario.

#![forbid(unsafe_code)]

use cablerobot_core::params::Method;
use cablerobot_core::runner::scenario::{output_columns, Scenario, ScenarioError};
use std::path::Path;
use std::process::Command;

// the task's scenario text, shared with the reach tests of the root package
#[path = "../../tests/task_scenario.rs"]
mod task_scenario;
use task_scenario::task;

fn tmpdir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("cablesim-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn paper_scenario_writes_the_trajectory_with_fmu_output_names() {
    let out = tmpdir("paper");
    let run = Command::new(env!("CARGO_BIN_EXE_cablesim"))
        .args(["run", "--scenario", "paper", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(stdout.contains("slack events: 0"), "{stdout}");
    assert!(stdout.contains("steady tracking error"), "{stdout}");
    // the solver's work, as the runner counts it
    let summary = Scenario::load("paper").unwrap().run(|_| {}).unwrap();
    assert!(summary.steps > 0);
    let solver = format!(
        "solver: {} steps, {} rejected",
        summary.steps, summary.rejected
    );
    assert!(stdout.contains(&solver), "{solver} not in {stdout}");

    let mut reader = csv::Reader::from_path(out.join("trajectory.csv")).unwrap();
    let headers = reader.headers().unwrap().clone();
    assert_eq!(&headers[0], "time");
    assert_eq!(headers.len(), 1 + output_columns().len());
    for name in [
        "spreader.z",
        "effector.z",
        "cable[4].tension",
        "cable[12].slack",
        "rotator.force.down",
        "control.error_norm",
    ] {
        assert!(headers.iter().any(|h| h == name), "missing column {name}");
    }
    let z_c = headers.iter().position(|h| h == "effector.z").unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 20_001);
    let last: f64 = rows.last().unwrap()[z_c].parse().unwrap();
    assert!((last - 10.0).abs() < 0.01, "z_c(20 s) = {last}");
    let t_last: f64 = rows.last().unwrap()[0].parse().unwrap();
    assert!((t_last - 20.0).abs() < 1e-9);
}

#[test]
fn built_in_paper_scenario_is_the_fixture_file() {
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/paper.toml");
    let from_file = Scenario::load(fixture.to_str().unwrap()).unwrap();
    let built_in = Scenario::load("paper").unwrap();
    assert_eq!(from_file.params, built_in.params);
    assert_eq!(from_file.stop_time, 20.0);
}

#[test]
fn csv_motion_and_overrides_are_read() {
    let dir = tmpdir("csv");
    let mut table = String::from("time,rotator.down\n");
    for k in 0..=400 {
        let t = k as f64 * 0.01;
        table += &format!("{t},{}\n", (0.5 * std::f64::consts::PI * t).sin());
    }
    std::fs::write(dir.join("ship.csv"), table).unwrap();
    std::fs::write(
        dir.join("s.toml"),
        "name = \"csv\"\nstop_time = 4.0\noutput_interval = 0.01\n[params]\n\"control.phi\" = 0.2\n\"effector.mass\" = 600\n\"solver.method\" = 2\n\"control.auto_gains\" = false\n[rotator]\nkind = \"csv\"\nfile = \"ship.csv\"\n",
    )
    .unwrap();
    let s = Scenario::load(dir.join("s.toml").to_str().unwrap()).unwrap();
    assert_eq!(s.params.control.laws.sliding_mode.phi, 0.2);
    assert_eq!(s.params.effector.mass, 600.0);
    // enumerations beyond 0 and 1 (2 was read as 1: BS 3(2) instead of DP 5(4))
    assert_eq!(s.params.solver.method, Method::Dp54);
    assert!(!s.params.control.laws.sliding_mode.auto_gains);
    let mut last = None;
    let summary = s.run(|o| last = Some(*o)).unwrap();
    let o = last.unwrap();
    // the velocity came from central differences of the table: close to 0.5 pi cos(0.5 pi t)
    let v = o.rotator.velocity.z;
    let exact = 0.5 * std::f64::consts::PI * (0.5 * std::f64::consts::PI * 4.0).cos();
    assert!((v - exact).abs() < 0.01, "{v} vs {exact}");
    assert!(summary.tension_min >= 0.0 && summary.tension_max.is_finite());
}

#[test]
fn bad_scenarios_are_refused_with_a_clear_message() {
    let dir = tmpdir("bad");
    let write = |text: &str| {
        let p = dir.join("bad.toml");
        std::fs::write(&p, text).unwrap();
        Scenario::load(p.to_str().unwrap()).unwrap_err()
    };
    let base = "name = \"b\"\nstop_time = 1.0\n[rotator]\nkind = \"sinusoids\"\n";
    match write(&format!("{base}[params]\n\"spreader.colour\" = 1\n")) {
        ScenarioError::UnknownParameter { source, .. } => assert_eq!(source.0, "spreader.colour"),
        e => panic!("{e}"),
    }
    let e = write(&format!("{base}[params]\n\"effector.mass\" = -1\n"));
    assert!(e.to_string().contains("effector.mass = -1"), "{e}");
    // an enumeration takes its options, not just 0 and 1 (2 was read as 1), a flag 0 or 1,
    // a number no flag
    for (text, said) in [
        (
            "\"solver.method\" = 3",
            "solver.method = 3 must be an integer from 0 to 2",
        ),
        (
            "\"solver.method\" = 1.5",
            "solver.method = 1.5 must be an integer",
        ),
        (
            "\"control.auto_gains\" = 0.5",
            "control.auto_gains = 0.5 must be 0 or 1",
        ),
        (
            "\"effector.mass\" = true",
            "effector.mass = true must be a number",
        ),
    ] {
        let e = write(&format!("{base}[params]\n{text}\n"));
        assert!(
            matches!(e, ScenarioError::Invalid { .. }) && e.to_string().contains(said),
            "{text}: {e}"
        );
    }
    let e = write("name = \"b\"\nstop_time = -1.0\n[rotator]\nkind = \"sinusoids\"\n");
    assert!(e.to_string().contains("stop_time = -1"), "{e}");
    let e = write(&format!("{base}surprise = 3\n"));
    assert!(matches!(e, ScenarioError::Toml { .. }), "{e}");
    let e =
        write("name = \"b\"\nstop_time = 1.0\n[rotator]\nkind = \"csv\"\nfile = \"missing.csv\"\n");
    assert!(e.to_string().contains("missing.csv"), "{e}");
}

#[test]
fn sea_state_scenarios_are_built_in_and_track_after_the_reaching_phase() {
    for name in ["sea-state-4", "sea-state-5"] {
        let mut s = Scenario::load(name).unwrap();
        s.stop_time = 30.0;
        let mut worst: f64 = 0.0;
        let mut heave: f64 = 0.0;
        let summary = s
            .run(|o| {
                if o.time > 5.0 {
                    worst = worst.max(o.error.fixed_rows::<3>(6).amax());
                }
                heave = heave.max(o.rotator.position.z.abs());
            })
            .unwrap();
        assert!(
            heave > 0.3,
            "{name}: the ship must move (max heave {heave} m)"
        );
        assert!(worst < 0.01, "{name}: end-effector error {worst} m");
        // slack only while reaching the set point from the initial state
        assert!(
            summary.last_slack.is_none_or(|t| t < 1.0),
            "{name}: {summary:?}"
        );
        assert!(summary.tension_min >= 0.0);
    }
}

fn sea_scenario(dir: &Path, name: &str, hs: f64, stop_time: f64) -> std::path::PathBuf {
    sea_scenario_with(dir, name, hs, stop_time, "")
}

/// A sea-state scenario with `extra` parameter lines (TOML, each ending in a newline).
fn sea_scenario_with(
    dir: &Path,
    name: &str,
    hs: f64,
    stop_time: f64,
    extra: &str,
) -> std::path::PathBuf {
    let p = dir.join(format!("{name}.toml"));
    std::fs::write(
        &p,
        format!(
            "name = \"{name}\"\nstop_time = {stop_time:?}\noutput_interval = 0.1\n\
             [params]\n\"sea.amplitude.down\" = 1.7\n\"sea.frequency.down\" = 0.648\n\
             \"sea.amplitude.roll\" = 0.09\n\"sea.frequency.roll\" = 0.571\n\
             \"sea.amplitude.pitch\" = 0.05\n\"sea.frequency.pitch\" = 0.648\n{extra}\
             [rotator]\nkind = \"sea\"\n[rotator.sea]\nhs = {hs:?}\ntp = 9.7\n\
             heading = 0.698\nseed = 11\n"
        ),
    )
    .unwrap();
    p
}

fn run_cablesim(scenario: &Path, out: &Path) -> (Option<i32>, serde_json::Value, String) {
    let run = Command::new(env!("CARGO_BIN_EXE_cablesim"))
        .args(["run", "--scenario"])
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr).into_owned();
    let summary = std::fs::read_to_string(out.join("summary.json"))
        .map(|t| serde_json::from_str(&t).unwrap())
        .unwrap_or(serde_json::Value::Null);
    (run.status.code(), summary, stderr)
}

#[test]
fn a_completed_run_writes_its_summary_and_exits_0() {
    let dir = tmpdir("summary-calm");
    let s = sea_scenario(&dir, "calm", 1.0, 12.0);
    let (code, v, stderr) = run_cablesim(&s, &dir.join("out"));
    assert_eq!(code, Some(0), "{stderr}");
    // no progress bar when stderr is not a terminal
    assert!(stderr.is_empty(), "{stderr}");
    assert_eq!(v["outcome"], "completed");
    assert!(v["control_lost"].is_null());
    assert_eq!(v["time_completed"], 12.0);
    assert_eq!(v["seed"], 11);
    assert_eq!(v["samples"], 121);
    let e = v["tracking"]["effector"]["position"]["max"]
        .as_f64()
        .unwrap();
    let rms = v["tracking"]["effector"]["position"]["rms"]
        .as_f64()
        .unwrap();
    assert!(
        e > 0.0 && e < 0.05 && rms <= e,
        "effector error {e} m, rms {rms}"
    );
    let t_min = v["tension"]["min"].as_f64().unwrap();
    let t_max = v["tension"]["max"].as_f64().unwrap();
    assert!(0.0 < t_min && t_min < t_max && t_max < 10_000.0);
    let margin = v["tension"]["least_margin"].as_f64().unwrap();
    assert!(margin > 0.0 && margin <= t_min, "{margin}");
    let down = &v["ship_load"]["force"]["down"];
    // the hanging robot (600 kg) pulls the rotator down by about its weight
    let (lo, hi) = (down["min"].as_f64().unwrap(), down["max"].as_f64().unwrap());
    assert!(lo < 600.0 * 9.81 && 600.0 * 9.81 < hi, "{lo} {hi}");
    // the allocation (feasible, the default) binds only in the first output interval, where the
    // run starts at rest and the spreader's lean (control.spreader_lean_x) steps its set point
    // sideways; its least margin is the tensions'
    assert_eq!(v["allocation_active_time"], 0.1);
    assert!(v["allocation"]["evaluations"].as_u64().unwrap() > 0);
    assert_eq!(v["allocation"]["margin_low_min"].as_f64().unwrap(), margin);
    assert_eq!(v["params"]["sea.amplitude.down"], 1.7);
    assert_eq!(v["params"]["cable.tension_max"], 10_000.0);
}

#[test]
fn a_loss_of_control_is_a_result_with_exit_code_3_and_bad_input_is_2() {
    let dir = tmpdir("summary-rough");
    // the paper's exact law: the feasible allocation holds this sea for the 60 s
    let s = sea_scenario_with(&dir, "rough", 6.0, 60.0, "\"control.allocation\" = 0\n");
    let out = dir.join("out");
    let (code, v, stderr) = run_cablesim(&s, &out);
    assert_eq!(code, Some(3), "{stderr}");
    assert!(stderr.contains("control lost"), "{stderr}");
    assert_eq!(v["outcome"], "control_lost");
    let t = v["time_completed"].as_f64().unwrap();
    assert!(t > 0.0 && t < 60.0, "{t}");
    assert_eq!(v["control_lost"]["time"].as_f64().unwrap(), t);
    assert!(
        v["control_lost"]["reason"]
            .as_str()
            .unwrap()
            .contains("t = "),
        "{v}"
    );
    // the trajectory up to the loss is kept
    let rows = std::fs::read_to_string(out.join("trajectory.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows as u64, 1 + v["samples"].as_u64().unwrap());

    std::fs::write(
        dir.join("bad.toml"),
        "name = \"b\"\nstop_time = -1.0\n[rotator]\nkind = \"sinusoids\"\n",
    )
    .unwrap();
    let (code, v, stderr) = run_cablesim(&dir.join("bad.toml"), &dir.join("bad"));
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("stop_time = -1"), "{stderr}");
    assert!(v.is_null());
    let run = Command::new(env!("CARGO_BIN_EXE_cablesim"))
        .arg("fly")
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
}

/// The task's choices on the command line's side: a `[landing] hover` outside {0, 1} in a
/// scenario is bad input, exit 2, named by line, key, value and range.
#[test]
fn a_landing_hover_outside_its_list_is_bad_input() {
    let dir = tmpdir("landing-hover");
    let text =
        include_str!("../../fixtures/ship-to-ship.toml").replace("hover = 1\n", "hover = 2\n");
    std::fs::write(dir.join("hover.toml"), text).unwrap();
    let (code, v, stderr) = run_cablesim(&dir.join("hover.toml"), &dir.join("out"));
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("[landing] hover = 2: must be an integer from 0 to 1"),
        "{stderr}"
    );
    assert!(v.is_null());
}

/// Bad input exits 2 naming the file, the line and the key: an unknown phase, a negative
/// margin, `[reach]` on a set point fixed in A, a `[landing]` without a `[receiver]`.
#[test]
fn bad_reach_input_exits_2_with_the_file_line_and_key() {
    let dir = std::env::temp_dir().join(format!("cablesim-reach-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = task((1.0, 8.4, 90.0, 1), 10.0, 0, (5.0, 5.0), "");
    let paper = include_str!("../../fixtures/paper.toml");
    let no_receiver = good.replace(
        "[receiver]\nnorth = 0.0\neast = 30.0\nheading = 0.0\ndeck = [0.0, -8.0, -8.0]\n",
        "",
    );
    let cases = [
        (
            "phase",
            format!("{good}\n[reach]\nphases = [\"hover\", \"landing\"]\n"),
            "phases: unknown phase \"landing\"",
        ),
        (
            "margin",
            format!("{good}\n[reach]\nmargin = -1.0\n"),
            "[reach] margin = -1",
        ),
        (
            "fixed",
            format!("{paper}\n[reach]\nmargin = 10.0\n"),
            "[reach] needs a task",
        ),
        ("landing", no_receiver, "[landing] needs a [receiver]"),
    ];
    for (name, text, says) in cases {
        let path = dir.join(format!("{name}.toml"));
        std::fs::write(&path, &text).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_cablesim"))
            .args(["reach", "--scenario", path.to_str().unwrap(), "--json"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(
            err.contains(path.to_str().unwrap()) && err.contains(says),
            "{name}: {err}"
        );
        // the line named is the one that holds the key
        let line: usize = err
            .split("line ")
            .nth(1)
            .and_then(|r| r.split(':').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("{name}: no line in {err}"));
        let key = match name {
            "phase" => "phases",
            "margin" => "margin",
            "fixed" => "[reach]",
            _ => "[landing]",
        };
        assert!(
            text.lines().nth(line - 1).unwrap().contains(key),
            "{name}: line {line} of {text}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--out DIR` writes the figures, the samples and the plot; `--json` prints the same figures.
#[test]
fn reach_along_a_task_writes_json_csv_and_a_plot() {
    let dir = std::env::temp_dir().join(format!("cablesim-reach-out-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("task.toml");
    std::fs::write(&path, task((2.0, 10.9, 90.0, 1), 40.0, 1, (20.0, 10.0), "")).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cablesim"))
        .args([
            "reach",
            "--scenario",
            path.to_str().unwrap(),
            "--json",
            "--out",
        ])
        .arg(dir.join("r"))
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("r/reach.json")).unwrap()).unwrap();
    assert_eq!(printed["judged"], written["judged"]);
    let names: Vec<&str> = printed["phases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["hover", "lowering", "touchdown", "seated"]);
    assert!(
        printed["judged"]["drives"]["speed_ratio_max"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    let csv = std::fs::read_to_string(dir.join("r/reach.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 401);
    assert!(csv.lines().next().unwrap().ends_with("drive_infeasible"));
    let svg = std::fs::read_to_string(dir.join("r/reach.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("polyline") && svg.contains("touchdown"));
    let _ = std::fs::remove_dir_all(&dir);
}
