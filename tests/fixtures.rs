//! Cross-check style fixtures of the paper's scenario (FMI cross-check layout):
//! `fixtures/TwoStageCableRobot_in.csv` (the inputs a host sets at each communication point),
//! `fixtures/TwoStageCableRobot_ref.csv` (reference outputs from the native runner, fed the
//! same way) and `fixtures/TwoStageCableRobot_ref.opt` (start, stop, step, tolerance).
//!
//! The committed files must equal a fresh generation. `UPDATE_FIXTURES=1 cargo test --release
//! --test suite fixtures::` rewrites the files that differ and then fails, naming them (the
//! run checked nothing); run it again without the variable to check them.

use cablerobot::rotator::RotatorTrajectory;
use cablerobot::runner::scenario::{InputHold, Scenario};
use std::path::Path;

const STEP: f64 = 0.01;
const REF_COLUMNS: [&str; 16] = [
    "spreader.z",
    "effector.z",
    "cable[1].tension",
    "cable[2].tension",
    "cable[3].tension",
    "cable[4].tension",
    "cable[5].tension",
    "cable[6].tension",
    "cable[7].tension",
    "cable[8].tension",
    "cable[9].tension",
    "cable[10].tension",
    "cable[11].tension",
    "cable[12].tension",
    "rotator.force.down",
    "control.error_norm",
];

fn generate() -> (String, String, String) {
    let mut s = Scenario::load("paper").unwrap();
    // the committed references are the default integrator's (BS 3(2) at the default
    // tolerance): what a host running the FMU with its defaults reproduces
    s.input_hold = InputHold::Taylor;
    s.output_interval = STEP;
    let names = cablerobot::runner::scenario::output_columns();
    let cols: Vec<usize> = REF_COLUMNS
        .iter()
        .map(|c| names.iter().position(|n| n == c).expect(c))
        .collect();
    let mut input = String::from("time,rotator.down,rotator.v_down,rotator.a_down\n");
    let mut reference = String::from("time");
    for c in REF_COLUMNS {
        reference += ",";
        reference += c;
    }
    reference += "\n";
    let mut values = Vec::new();
    let mut buf = ryu::Buffer::new();
    let motion = s.motion.clone();
    s.run(|o| {
        // the sample the runner hands to the second-order hold at this communication point
        let r = motion.at(o.time);
        for (k, v) in [o.time, r.position.z, r.velocity.z, r.acceleration.z]
            .into_iter()
            .enumerate()
        {
            if k > 0 {
                input += ",";
            }
            input += buf.format(v);
        }
        input += "\n";
        cablerobot::runner::scenario::output_values(o, &mut values);
        reference += buf.format(o.time);
        for &c in &cols {
            reference += ",";
            reference += buf.format(values[c]);
        }
        reference += "\n";
    })
    .unwrap();
    let opt = format!(
        "StartTime,0.0\nStopTime,{:.1}\nStepSize,{STEP}\nRelTol,1e-6\n",
        s.stop_time
    );
    (input, reference, opt)
}

fn numbers(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

#[test]
fn cross_check_fixtures_match_a_fresh_run() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures");
    let (input, reference, opt) = generate();
    let files = [
        ("TwoStageCableRobot_in.csv", input),
        ("TwoStageCableRobot_ref.csv", reference),
        ("TwoStageCableRobot_ref.opt", opt),
    ];
    let regenerate =
        "regenerate with `UPDATE_FIXTURES=1 cargo test --release --test suite fixtures::`";
    // the committed files, read before any rewrite: the comparison is always against them
    let mut stale = Vec::new();
    for (name, fresh) in &files {
        let committed = std::fs::read_to_string(dir.join(name));
        if std::env::var_os("UPDATE_FIXTURES").is_some() {
            if committed.as_ref().ok() != Some(fresh) {
                std::fs::write(dir.join(name), fresh).unwrap();
                stale.push(*name);
            }
            continue;
        }
        let committed = committed.unwrap_or_else(|e| panic!("fixtures/{name}: {e}; {regenerate}"));
        compare(name, &committed, fresh, regenerate);
    }
    // with UPDATE_FIXTURES, a run that rewrote a file checked nothing: it fails, naming them
    // (one that found every file equal, byte for byte, passes)
    assert!(
        stale.is_empty(),
        "UPDATE_FIXTURES: rewrote {stale:?} (the others were equal); unset it and run again to check them"
    );
}

/// Fails unless the committed fixture `name` equals the fresh generation (numbers within 1e-9
/// relative).
fn compare(name: &str, committed: &str, fresh: &str, regenerate: &str) {
    assert_eq!(
        committed.lines().next(),
        fresh.lines().next(),
        "fixtures/{name}: header differs; {regenerate}"
    );
    if name.ends_with(".opt") {
        assert_eq!(committed, fresh, "fixtures/{name} differs; {regenerate}");
        return;
    }
    let (a, b) = (numbers(committed), numbers(fresh));
    assert_eq!(a.len(), b.len(), "fixtures/{name}: row count; {regenerate}");
    for (k, (ra, rb)) in a.iter().zip(&b).enumerate() {
        for (x, y) in ra.iter().zip(rb) {
            assert!(
                (x - y).abs() <= 1e-9 * x.abs().max(1.0),
                "fixtures/{name} row {}: {x} vs {y}; {regenerate}",
                k + 2
            );
        }
    }
}
