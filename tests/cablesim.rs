//! The native runner end to end: scenario files in, trajectory.csv and a summary out.

use cablerobot::runner::scenario::{output_columns, Scenario, ScenarioError};
use std::path::Path;
use std::process::Command;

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
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/paper.toml");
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
        "name = \"csv\"\nstop_time = 4.0\noutput_interval = 0.01\n[params]\n\"control.phi\" = 0.2\n\"effector.mass\" = 600\n[rotator]\nkind = \"csv\"\nfile = \"ship.csv\"\n",
    )
    .unwrap();
    let s = Scenario::load(dir.join("s.toml").to_str().unwrap()).unwrap();
    assert_eq!(s.params.control.phi, 0.2);
    assert_eq!(s.params.effector.mass, 600.0);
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
