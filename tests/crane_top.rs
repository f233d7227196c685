//! The crane top (docs/control.md, "The crane top"; the figures: docs/studies/crane-top/): sea
//! state 4 (fixtures/sea-state-4.toml) with the rotator 25 m up and 8 m to starboard of the
//! ship's reference point, `[rotator] point = [0, 8, -25]`.
//!
//! There the set point in A needs up to 0.16 g sideways on the end-effector where its cables
//! give 0.06 g along x; the spreader's lean (`control.spreader_lean_x`, on by default) and the
//! crane-top configuration of docs/control.md (the spreader ballasted to 300 kg, its anchors
//! spread 1.5 times, the levers that sea state 5 asks for at the reference point) bring it back
//! within 5 cm. Without the lean the same configuration misses by decimetres at the first wave
//! group.

use cablerobot::runner::scenario::Scenario;
use std::path::Path;

/// The spreader's anchors B_1..B_12 of Table I (x, y in m).
const SPREADER_ANCHORS: [(f64, f64); 12] = [
    (1.0, 2.0),
    (-1.0, 2.0),
    (-1.0, 2.0),
    (0.0, -2.0),
    (0.0, -2.0),
    (1.0, 2.0),
    (-1.0, 2.0),
    (1.0, 2.0),
    (-1.0, 2.0),
    (1.0, -2.0),
    (1.0, 2.0),
    (-1.0, -2.0),
];

/// Sea state 4 at heading `heading` (degrees) and `seed`, for `stop_time` s at 0.1 s, the
/// rotator at the crane top, the crane-top configuration and `extra` parameter lines.
fn crane_top(heading: f64, seed: u64, stop_time: f64, extra: &str) -> Scenario {
    let fixture = include_str!("../fixtures/sea-state-4.toml");
    let mut params = String::from("[params]\n\"spreader.mass\" = 300.0\n");
    for (i, (x, y)) in SPREADER_ANCHORS.iter().enumerate() {
        params += &format!(
            "\"anchor.spreader[{0}].x\" = {1:?}\n\"anchor.spreader[{0}].y\" = {2:?}\n",
            i + 1,
            1.5 * x,
            1.5 * y
        );
    }
    params += extra;
    let text = fixture
        .replace("[params]\n", &params)
        .replace("stop_time = 300.0", &format!("stop_time = {stop_time:?}"))
        .replace("output_interval = 0.01", "output_interval = 0.1")
        .replace(
            "[rotator.sea]",
            "point = [0.0, 8.0, -25.0]\n\n[rotator.sea]",
        )
        .replace(
            "heading = 0.6981317007977318",
            &format!("heading = {:?}", heading.to_radians()),
        )
        .replace("seed = 4", &format!("seed = {seed}"));
    assert!(text.contains("point = [0.0, 8.0, -25.0]") && text.contains("\"spreader.mass\""));
    Scenario::parse(&text, Path::new("crane-top.toml")).unwrap()
}

/// The largest end-effector position error from its set point after the first 10 s (m), or
/// the loss of control.
fn worst_effector_error(s: &Scenario) -> Result<f64, String> {
    let mut worst = 0.0f64;
    s.run(|o| {
        if o.time >= 10.0 {
            worst = worst.max(o.error.fixed_rows::<3>(6).norm());
        }
    })
    .map_err(|e| e.to_string())?;
    Ok(worst)
}

/// The first wave group of heading 0, seed 4 (at 20-30 s): within 5 cm with the lean, out by
/// decimetres without it.
#[test]
fn the_lean_holds_the_first_wave_group_at_the_crane_top() {
    let with = worst_effector_error(&crane_top(0.0, 4, 60.0, "")).unwrap();
    assert!(with < 0.05, "with the lean: {with} m");
    let without = worst_effector_error(&crane_top(
        0.0,
        4,
        60.0,
        "\"control.spreader_lean_x\" = 0.0\n",
    ))
    .unwrap();
    assert!(without > 0.2, "without the lean: {without} m");
}

/// Headings 0, 45, 90 and 135 degrees, seeds 4 and 7, 1200 s: control kept and the
/// end-effector within 5 cm of its set point after the first 10 s.
#[test]
#[ignore = "long study: run by make test"]
fn sea_state_4_at_the_crane_top_holds_within_5_cm() {
    let mut failures = Vec::new();
    for heading in [0.0, 45.0, 90.0, 135.0] {
        for seed in [4, 7] {
            match worst_effector_error(&crane_top(heading, seed, 1200.0, "")) {
                Ok(e) if e < 0.05 => {}
                Ok(e) => failures.push(format!("heading {heading}, seed {seed}: {e} m")),
                Err(e) => failures.push(format!("heading {heading}, seed {seed}: {e}")),
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
