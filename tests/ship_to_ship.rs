//! Ship-to-ship transfer (`fixtures/ship-to-ship.toml`, src/runner/transfer.rs): a second ship
//! in the same sea, the set point on its deck expressed in A, held above the deck and lowered.

use cablerobot::euler::rotation_zyx;
use cablerobot::runner::scenario::{Motion, Scenario};
use cablerobot::sea::{Placement, SeaState, ShipMotion, ShipResponse};
use nalgebra::Vector3;
use std::path::Path;

const FIXTURE: &str = include_str!("../fixtures/ship-to-ship.toml");

fn fixture() -> Scenario {
    Scenario::load("ship-to-ship").unwrap()
}

fn refused(text: &str) -> String {
    Scenario::parse(text, Path::new("s2s.toml"))
        .err()
        .unwrap_or_else(|| panic!("accepted:\n{text}"))
        .to_string()
}

/// A ship placed at the origin with heading 0 is the crane ship itself, bit for bit; placed
/// elsewhere, its heave is the wave surface at its own position, computed here from the
/// components' amplitudes and phases at the origin.
#[test]
fn a_placed_ship_sees_the_same_waves_at_its_own_position() {
    let sea = SeaState::sea_state_4();
    let follower = ShipResponse::wave_follower();
    let here = ShipMotion::new(&sea, &follower).unwrap();
    let origin = ShipMotion::placed(&sea, &follower, Placement::default()).unwrap();
    let at = Placement {
        north: 40.0,
        east: 30.0,
        heading: 0.3,
    };
    let there = ShipMotion::placed(&sea, &follower, at).unwrap();
    let beta = sea.heading;
    for t in [0.0, 3.7, 91.25, 600.5] {
        assert_eq!(here.at(t), origin.at(t));
        let eta: f64 = here
            .components()
            .iter()
            .map(|c| {
                let k = c.omega * c.omega / 9.81;
                c.amplitude
                    * (c.omega * t + k * (at.north * beta.cos() + at.east * beta.sin()) + c.phase)
                        .cos()
            })
            .sum();
        let m = there.at(t);
        // the wave follower's heave is the surface (heave up = -down), to its depth factor 1
        assert!(
            (-m.position.z - eta).abs() < 1e-9,
            "t = {t}: {} vs {eta}",
            -m.position.z
        );
        assert_eq!(
            (m.position.x, m.position.y, m.attitude.z),
            (40.0, 30.0, 0.3)
        );
    }
}

/// The set point in A is the deck point raised by the height, seen from the rotator: checked
/// against the receiver's own lever-arm kinematics (ShipMotion::with_point), and its rate
/// against the exact relative velocity R_A^T (v_q - v_A) - omega_A x x_c.
#[test]
fn the_set_point_is_the_deck_point_in_a_with_its_exact_rate() {
    let s = fixture();
    let transfer = s.transfer.as_ref().expect("a transfer");
    let Motion::Sea(crane) = &s.motion else {
        panic!("a sea rotator")
    };
    let deck_above = |h: f64| {
        transfer
            .receiver()
            .clone()
            .with_point(Vector3::new(0.0, -8.0, -3.0 - h))
            .unwrap()
    };
    for t in [0.0, 12.3, 45.0, 70.0, 100.0] {
        let h = transfer.height(t);
        let deck = deck_above(h).at(t);
        let a = cablerobot::rotator::RotatorFrame::new(&crane.at(t));
        let x_c = a.rotation.transpose() * (deck.position - a.motion.position);
        let sample = transfer.sample(t);
        let got = Vector3::new(sample.x[6], sample.x[7], sample.x[8]);
        assert!((got - x_c).norm() < 1e-9, "t = {t}: {got} vs {x_c}");
        // at rest the crane top is straight above the deck point, 25 - 3 - h below it in A
        assert!((x_c.z - (22.0 - h)).abs() < 3.0, "t = {t}: {x_c}");
        if !(60.0..=80.0).contains(&t) {
            // the height is constant here, so the deck point's own velocity is the target's
            let v =
                a.rotation.transpose() * (deck.velocity - a.motion.velocity) - a.omega.cross(&x_c);
            let got = Vector3::new(sample.v[6], sample.v[7], sample.v[8]);
            assert!((got - v).norm() < 1e-5, "t = {t}: {got} vs {v}");
        }
        // the spreader 4 m above the end-effector in A, level
        assert!((sample.x[8] - sample.x[2] - 4.0).abs() < 1e-12);
        assert_eq!((sample.x[3], sample.x[4]), (0.0, 0.0));
        // the end-effector turns with the deck relative to A
        let r_rel =
            a.rotation.transpose() * rotation_zyx(&transfer.receiver().reference_at(t).attitude);
        let psi = cablerobot::euler::euler_zyx(&r_rel);
        assert!((Vector3::new(sample.x[9], sample.x[10], sample.x[11]) - psi).norm() < 1e-12);
    }
}

/// The height profile: 2 m while holding, a smooth lowering over 20 s, the deck after it.
#[test]
fn the_load_holds_2_m_above_the_deck_then_lands() {
    let s = fixture();
    let t = s.transfer.as_ref().unwrap();
    assert_eq!(t.height(0.0), 2.0);
    assert_eq!(t.height(60.0), 2.0);
    assert!((t.height(70.0) - 1.0).abs() < 1e-12);
    assert_eq!(t.height(80.0), 0.0);
    assert_eq!(t.height(120.0), 0.0);
    let mut last = 2.0;
    for k in 0..=200 {
        let h = t.height(60.0 + 0.1 * k as f64);
        assert!(h <= last, "the lowering never rises");
        last = h;
    }
}

/// The fixture as shipped: control kept, and the end-effector follows the deck point within
/// 5 cm after the first 10 s, and lands on it (within 5 cm of the deck point at the end).
#[test]
fn the_fixture_follows_the_deck_and_lands() {
    let s = fixture();
    let transfer = s.transfer.clone().unwrap();
    let mut worst = 0.0f64;
    let mut last = None;
    s.run(|o| {
        if o.time >= 10.0 {
            worst = worst.max(o.error.fixed_rows::<3>(6).norm());
        }
        last = Some(*o);
    })
    .unwrap();
    assert!(worst < 0.05, "worst effector error {worst} m");
    let o = last.unwrap();
    assert_eq!(o.time, 120.0);
    // the effector's position in N against the deck point
    let Motion::Sea(crane) = &s.motion else {
        panic!()
    };
    let a = cablerobot::rotator::RotatorFrame::new(&crane.at(o.time));
    let c = a.motion.position + a.rotation * Vector3::new(o.x[6], o.x[7], o.x[8]);
    let deck = transfer.target_in_n(o.time);
    assert!(
        (c - deck).norm() < 0.05,
        "landed {} m off",
        (c - deck).norm()
    );
}

/// Refused with the file's line and the key: unknown and missing keys, values that are not
/// finite, sections that need each other.
#[test]
fn bad_receiver_and_landing_sections_are_refused_by_line_and_key() {
    let e = refused(&FIXTURE.replace("east = 30.0", "east = 30.0\nbeam = 19.0"));
    assert!(e.contains("beam") && e.contains("line"), "{e}");
    let e = refused(&FIXTURE.replace("east = 30.0\n", ""));
    assert!(e.contains("east") && e.contains("receiver"), "{e}");
    let e = refused(&FIXTURE.replace("east = 30.0", "east = nan"));
    assert!(
        e.contains("east") && e.contains("line") && e.contains("finite"),
        "{e}"
    );
    let e = refused(&FIXTURE.replace("hold = 60.0", "hold = inf"));
    assert!(
        e.contains("hold") && e.contains("line") && e.contains("finite"),
        "{e}"
    );
    let e = refused(&FIXTURE.replace("deck = [0.0, -8.0, -3.0]", "deck = [0.0, -8.0, nan]"));
    assert!(e.contains("deck") && e.contains("finite"), "{e}");
    let e = refused(&FIXTURE.replace("lowering = 20.0", "lowering = 0.0"));
    assert!(e.contains("lowering = 0"), "{e}");
    let text = FIXTURE.replace(
        "heading = 0.0\n",
        "heading = 0.0\nresponse = { heave_period = 7.0, heave_damping = -0.5, roll_period = 11.0, roll_damping = 0.08, roll_slope_factor = 0.75, pitch_period = 6.5, pitch_damping = 0.5, draft = 6.0 }\n",
    );
    let line = 1 + text
        .lines()
        .position(|l| l.starts_with("response"))
        .unwrap();
    let e = refused(&text);
    assert!(
        e.contains("heave_damping") && e.contains(&format!("line {line}:")),
        "{e}"
    );
    let at = FIXTURE.find("[landing]").unwrap();
    let e = refused(&FIXTURE[..at]);
    assert!(e.contains("[receiver] needs a [landing]"), "{e}");
    let e = refused(
        &(FIXTURE.to_owned()
            + "\n[targets]\nspreader = [0, 0, 6, 0, 0, 0]\neffector = [0, 0, 10, 0, 0, 0]\n"),
    );
    assert!(e.contains("[targets] and [receiver]"), "{e}");
}

/// `design_sea = "motion"`: the controller's design sea is the crane top's own motion, and a
/// scenario that also gives it, or has no sea, is refused by name.
#[test]
fn the_design_sea_follows_the_crane_tops_motion() {
    let mut text = String::from("design_sea = \"motion\"\n");
    for line in FIXTURE.lines().filter(|l| !l.starts_with("\"sea.")) {
        text.push_str(line);
        text.push('\n');
    }
    let s = Scenario::parse(&text, Path::new("t.toml")).unwrap();
    let Motion::Sea(ship) = &s.motion else {
        panic!("a sea rotator")
    };
    let d = ship.design_sea();
    let sea = &s.params.control.laws.sliding_mode.sea;
    assert_eq!(sea.amplitude, d.amplitude);
    assert_eq!(sea.frequency, d.frequency);
    // lateral motion included: 25 m up, roll and pitch move the crane top sideways
    assert!(
        sea.amplitude[0] > 0.05 && sea.amplitude[1] > 0.05,
        "{sea:?}"
    );
    let e = refused(&format!("design_sea = \"motion\"\n{FIXTURE}"));
    assert!(e.contains("sea.") && e.contains("design_sea"), "{e}");
    let e = refused(&text.replace("\"motion\"", "\"fixed\""));
    assert!(e.contains("design_sea") && e.contains("line 1"), "{e}");
}
