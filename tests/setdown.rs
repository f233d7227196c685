//! The set-down on touchdown (core/src/control/setdown.rs; docs/control.md, "Set-down"), tested as
//! physics, for both laws: a box set down on a still deck rests with the cables at the
//! hold-down force and the deck carrying the rest of the weight; a constant-speed descent hits
//! at its speed; a deck that falls away is followed down (the stated rule) and the box set down
//! again; super-twisting's integrator does not wind up while friction holds the box; the
//! snapshot round-trips the mode; bad figures are refused by name, value and range.
//!
//! The contact's figures are the test's assumptions, as in tests/contact.rs (no source for a
//! steel deck with timber dunnage could be cited): the paper's end-effector with a 2 x 4 x 1 m
//! box, k = 3e6 N/m^1.5, e = 1.5, c = 0.5 s/m, mu = 0.4.

use cablerobot::control::setdown::SetDownMode;
use cablerobot::control::LawId;
use cablerobot::deck::DeckMotion;
use cablerobot::params::{paper_set_point, ContactConfig, ContactModel, Params};
use cablerobot::plant::contact::ContactState;
use cablerobot::plant::kinematics::{structure_matrix, Configuration, Vector12};
use cablerobot::rotator::RotatorMotion;
use cablerobot::{Simulation, Targets};

/// The box of tests/contact.rs: 2 x 4 x 1 m, its top at C's origin, centred on the pulleys
/// along y (1 m off C), its bottom 1 m below C's origin.
fn paper_box() -> ContactConfig {
    ContactConfig {
        model: ContactModel::Deck,
        half: [1.0, 2.0, 0.5],
        offset: [0.0, 1.0, 0.5],
        stiffness: 3e6,
        exponent: 1.5,
        damping: 0.5,
        friction: 0.4,
        stick_speed: 0.01,
    }
}

/// The paper's robot with the box, law `law`, C at its set point at z = 10 (the box's bottom
/// at 11, where the set point aims it) and a still deck connected at `deck_z`.
fn robot(law: LawId, deck_z: f64) -> (Simulation, Targets) {
    let mut p = Params {
        initial: paper_set_point(),
        contact: paper_box(),
        ..Params::default()
    };
    p.control.law = law;
    p.deck.connected = true;
    let mut aimed = paper_set_point();
    aimed[8] += 1.0;
    let targets = Targets::set_point(aimed);
    let still = RotatorMotion::at_rest();
    let mut sim = Simulation::new(p, 0.0, &still, &targets).unwrap();
    sim.set_deck(Some(DeckMotion::at_rest([0.0, 0.0, deck_z, 0.0, 0.0, 0.0])));
    (sim, targets)
}

fn run(sim: &mut Simulation, targets: &Targets, seconds: f64) {
    let still = RotatorMotion::at_rest();
    for _ in 0..(seconds / 0.01).round() as usize {
        sim.step(0.01, &still, targets).unwrap();
    }
}

/// The pulley cables' pull up on C (N) at the outputs' state, from the tensions they carry, and
/// the hold-down force H = T_h sum_i J_8i (up, N).
fn pulls(sim: &Simulation) -> (f64, f64) {
    let o = sim.outputs();
    let j = structure_matrix(
        &sim.params().geometry,
        &Configuration::from_coordinates(&o.x),
    )
    .unwrap();
    let up: f64 = (0..6).map(|i| -j.lower[(2, i)] * o.tension[6 + i]).sum();
    let hold = -sim.hold_tension() * j.lower.row(2).sum();
    (up, hold)
}

/// Resting: on a still deck, 6 s after touching it (the ramp is 2 s), the box is seated, the
/// pulley cables pull C up with the hold-down force H within 1 %, each carries at least the
/// allocation's lowest tension, and the deck carries the rest of the weight, m g - H, within
/// 1 %. Both laws.
#[test]
fn set_down_on_a_still_deck_the_cables_hold_down_and_the_deck_carries_the_rest() {
    for law in [LawId::SlidingMode, LawId::SuperTwisting] {
        let (mut sim, targets) = robot(law, 10.9999);
        run(&mut sim, &targets, 6.0);
        assert_eq!(sim.setdown().mode, SetDownMode::SetDown, "{law:?}");
        assert_eq!(sim.contact().state, ContactState::Seated, "{law:?}");
        let (up, hold) = pulls(&sim);
        let p = sim.params();
        let weight = p.effector.mass * p.gravity;
        let deck = sim.outputs().contact.force.z;
        println!(
            "{law:?}: hold-down tension {:.1} N, H = {hold:.1} N, the cables pull {up:.1} N, \
             the deck carries {deck:.1} N of {weight:.1} N",
            sim.hold_tension()
        );
        assert!((up - hold).abs() < 0.01 * hold, "{law:?}: {up} vs {hold}");
        let rest = weight - hold;
        assert!(
            (deck - rest).abs() < 0.01 * rest,
            "{law:?}: {deck} vs {rest}"
        );
        let lowest = sim.hold_tension() - p.control.setdown.margin;
        for (i, &t) in sim.outputs().tension.iter().enumerate() {
            assert!(t >= lowest - 1e-6, "{law:?}: cable {} at {t} N", i + 1);
        }
        assert!(sim.outputs().drive.carries.iter().all(|&c| c));
    }
}

/// Constant-speed landing: the set point comes down at 0.1 m/s from 0.3 m above a still deck
/// (aimed 0.3 m below it: a constant-speed final descent whose end lies past the touch), and
/// the box hits at that speed: `contact.impact_speed` within 1 % of it. Both laws.
#[test]
fn a_constant_speed_descent_hits_the_deck_at_its_speed() {
    let v = 0.1;
    for law in [LawId::SlidingMode, LawId::SuperTwisting] {
        // the box's bottom at 11, the deck 0.3 m below it
        let (mut sim, _) = robot(law, 11.3);
        let mut x = paper_set_point();
        x[8] += 1.0;
        let mut targets = Targets::set_point(x);
        let still = RotatorMotion::at_rest();
        // 2 s at rest, then the descent
        run(&mut sim, &targets, 2.0);
        let mut vel = Vector12::zeros();
        vel[8] = v;
        vel[2] = v;
        let t0 = sim.time();
        let start = x;
        for k in 0..600 {
            let t = sim.time();
            let mut s = start;
            s[2] += v * (t - t0);
            s[8] += v * (t - t0);
            targets = Targets {
                t0: t,
                sample: cablerobot::control::TargetSample {
                    x: s,
                    v: vel,
                    a: Vector12::zeros(),
                },
            };
            sim.step(0.01, &still, &targets).unwrap();
            if sim.contact().impacted && k > 0 && sim.setdown().mode == SetDownMode::SetDown {
                break;
            }
        }
        let impact = sim.contact().impact_speed;
        println!("{law:?}: impact {impact:.5} m/s at a descent of {v} m/s");
        assert!((impact - v).abs() < 0.01 * v, "{law:?}: {impact}");
    }
}

/// Contact lost after seating: set down and seated, the deck drops 0.5 m at once (the box
/// falls with the hold-down force only, longer than the clear time): the monitor reads clear,
/// the set-down gives the load back to the law (follow down: a loss counted), the law brings
/// the box down to the set point on the lowered deck, and the box is set down and seated
/// again, one re-hit. Both laws.
#[test]
fn a_deck_that_falls_away_is_followed_down_and_the_box_set_down_again() {
    for law in [LawId::SlidingMode, LawId::SuperTwisting] {
        let (mut sim, targets) = robot(law, 10.9999);
        run(&mut sim, &targets, 4.0);
        assert_eq!(sim.contact().state, ContactState::Seated);
        assert_eq!(sim.setdown().losses, 0);
        sim.set_deck(Some(DeckMotion::at_rest([
            0.0, 0.0, 11.4999, 0.0, 0.0, 0.0,
        ])));
        let mut x = paper_set_point();
        x[8] += 1.5;
        x[2] += 0.5;
        let lowered = Targets::set_point(x);
        let mut modes = Vec::new();
        let still = RotatorMotion::at_rest();
        for _ in 0..800 {
            sim.step(0.01, &still, &lowered).unwrap();
            modes.push(sim.setdown().mode);
        }
        assert!(modes.contains(&SetDownMode::Tracking), "{law:?}");
        assert_eq!(sim.setdown().losses, 1, "{law:?}");
        assert_eq!(sim.setdown().mode, SetDownMode::SetDown, "{law:?}");
        assert_eq!(sim.contact().state, ContactState::Seated, "{law:?}");
        assert_eq!(sim.contact().rehits, 1, "{law:?}");
        let bottom = sim.outputs().x[8] + 1.0;
        assert!((bottom - 11.4999).abs() < 0.01, "{law:?}: {bottom}");
    }
}

/// Super-twisting's integrator does not wind up while friction holds the box: set down, the
/// set point moved 5 cm sideways (more than the hold-down lets the law pull against mu F_n),
/// the integrator's end-effector rows stay where the set-down found them while the error
/// persists; the box stays seated.
#[test]
fn super_twistings_integrator_holds_while_friction_holds_the_box() {
    let (mut sim, targets) = robot(LawId::SuperTwisting, 10.9999);
    run(&mut sim, &targets, 3.0);
    assert_eq!(sim.setdown().mode, SetDownMode::SetDown);
    let before = sim.loop_state().memory.encode();
    let mut x = targets.at(0.0).x;
    x[7] += 0.05;
    let shifted = Targets::set_point(x);
    run(&mut sim, &shifted, 3.0);
    let after = sim.loop_state().memory.encode();
    assert_eq!(&before[6..], &after[6..]);
    assert!(
        sim.outputs().error[7].abs() > 0.01,
        "{}",
        sim.outputs().error[7]
    );
    assert_eq!(sim.contact().state, ContactState::Seated);
}

/// The set-down's mode is part of the snapshot: a snapshot taken mid-ramp, restored into a
/// twin that ran elsewhere, continues bit for bit.
#[test]
fn the_set_down_round_trips_through_the_snapshot() {
    let (mut sim, targets) = robot(LawId::SuperTwisting, 10.9999);
    run(&mut sim, &targets, 1.0);
    assert_eq!(sim.setdown().mode, SetDownMode::SetDown);
    let snap = sim.snapshot();
    let mut twin = sim.clone();
    run(&mut sim, &targets, 1.0);
    run(&mut twin, &targets, 0.37);
    twin.restore(&snap, &RotatorMotion::at_rest(), &targets)
        .unwrap();
    run(&mut twin, &targets, 1.0);
    assert_eq!(twin.snapshot(), sim.snapshot());
    assert_eq!(twin.outputs(), sim.outputs());
}

/// Bad figures are refused with the name, the value and the range: a ramp of 0, below 0 or
/// not finite, a negative margin, and a margin whose hold-down would carry the whole load.
#[test]
fn bad_set_down_figures_are_refused_with_name_value_and_range() {
    for (ramp, margin, what) in [
        (0.0, 100.0, "control.setdown_ramp = 0"),
        (-1.0, 100.0, "control.setdown_ramp = -1"),
        (f64::NAN, 100.0, "control.setdown_ramp = NaN"),
        (f64::INFINITY, 100.0, "control.setdown_ramp = inf"),
        (2.0, -1.0, "control.setdown_margin = -1"),
    ] {
        let mut p = Params {
            contact: paper_box(),
            ..Params::default()
        };
        p.control.setdown.ramp = ramp;
        p.control.setdown.margin = margin;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains(what), "{what}: {e}");
        // the range: finite and positive (the ramp), finite and at least 0 (the margin)
        assert!(e.contains("finite and"), "{e}");
    }
    let mut p = Params {
        contact: paper_box(),
        ..Params::default()
    };
    p.deck.connected = true;
    p.control.setdown.margin = 1e4;
    let still = RotatorMotion::at_rest();
    let e = Simulation::new(p, 0.0, &still, &Targets::set_point(paper_set_point()))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("control.setdown_margin = 10000") && e.contains("[0, ") && e.contains("weight"),
        "{e}"
    );
    // with the contact off nothing asks for it
    p.contact.model = ContactModel::None;
    assert!(Simulation::new(p, 0.0, &still, &Targets::set_point(paper_set_point())).is_ok());
}
