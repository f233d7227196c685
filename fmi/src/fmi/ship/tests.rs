//! ShipMotion's unit tests.

use super::*;
use crate::fmi::variables::Causality;
use cablerobot_core::names::{BODIES, POSE, POSE_ACCS};
use cablerobot_core::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot_core::sea::{Placement, SeaState, ShipResponse};
use cablerobot_core::transfer::Landing;
use nalgebra::Vector3;

fn ctx() -> InstanceContext {
    InstanceContext {
        instance_name: "ship".into(),
        resource_dir: None,
        instantiated_at_ns: 0,
    }
}

fn vr(name: &str) -> u32 {
    tables().info.table.vr(name)
}

fn run(m: &mut ShipMotionFmu, steps: usize, h: f64) {
    let mut log = Vec::new();
    m.enter_initialization(&Experiment::default(), &mut log)
        .unwrap();
    m.exit_initialization(&mut log).unwrap();
    for i in 0..steps {
        m.do_step(i as f64 * h, h, &mut log).unwrap();
    }
}

#[test]
fn every_variable_has_a_slot_and_the_outputs_match_the_robot_inputs() {
    let t = tables();
    assert_eq!(t.slots.len(), t.info.table.len());
    for v in t.info.table.variables() {
        if let Some(u) = v.unit {
            assert!(super::super::variables::base_units(u).is_some(), "{u}");
        }
    }
    let robot = super::super::robot::CableRobot::info();
    let mut n = 0;
    for v in robot
        .table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input && v.name.starts_with("rotator."))
    {
        let mine = t
            .info
            .table
            .by_name(&v.name)
            .unwrap_or_else(|| panic!("no output {}", v.name));
        assert_eq!(mine.causality, Causality::Output, "{}", v.name);
        assert_eq!(mine.unit, v.unit, "{}", v.name);
        n += 1;
    }
    assert_eq!(n, 18);
}

#[test]
fn outputs_follow_the_sea_state_motion() {
    let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    m.set_integer(vr("sea.seed"), 7).unwrap();
    m.set_real(vr("ship.point.z"), -12.0).unwrap();
    run(&mut m, 250, 0.04);
    let expected = sea::ShipMotion::new(
        &SeaState::sea_state_4().with_seed(7),
        &ShipResponse::supply_vessel(),
    )
    .unwrap()
    .with_point(Vector3::new(0.0, 0.0, -12.0))
    .unwrap()
    .at(10.0);
    let get = |m: &mut ShipMotionFmu, n: &str| m.get_real(vr(n)).unwrap();
    assert_eq!(get(&mut m, "rotator.down"), expected.position.z);
    assert_eq!(get(&mut m, "rotator.north"), expected.position.x);
    assert_eq!(get(&mut m, "rotator.roll"), expected.attitude.x);
    assert_eq!(get(&mut m, "rotator.pitch_rate"), expected.attitude_rate.y);
    assert_eq!(get(&mut m, "rotator.a_down"), expected.acceleration.z);
    assert_eq!(get(&mut m, "rotator.roll_acc"), expected.attitude_acc.x);
    assert!(get(&mut m, "rotator.roll").abs() > 0.0 && get(&mut m, "rotator.north").abs() > 0.0);
    let heave_std = get(&mut m, "stats.heave_std");
    assert!((0.2..0.5).contains(&heave_std), "heave std {heave_std}");
}

#[test]
fn the_receiver_gives_the_transfer_set_point_as_target_outputs() {
    let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    let mut fresh = ShipMotionFmu::instantiate(&ctx()).unwrap();
    // off: the paper's set point at rest
    run(&mut fresh, 2, 0.5);
    assert_eq!(
        fresh.get_value(vr("target.effector.z")).unwrap(),
        Value::Real(10.0)
    );
    m.set_value(vr("receiver.enabled"), Value::Boolean(true))
        .unwrap();
    m.set_real(vr("ship.point.y"), 22.0).unwrap();
    m.set_real(vr("ship.point.z"), -25.0).unwrap();
    run(&mut m, 250, 0.04);
    let sea = SeaState::sea_state_4();
    let crane = sea::ShipMotion::new(&sea, &ShipResponse::supply_vessel())
        .unwrap()
        .with_point(Vector3::new(0.0, 22.0, -25.0))
        .unwrap();
    let at = Placement {
        north: 0.0,
        east: 30.0,
        heading: 0.0,
    };
    let receiver = sea::ShipMotion::placed(&sea, &ShipResponse::supply_vessel(), at).unwrap();
    let landing = Landing {
        height: 2.0,
        hold: 60.0,
        lowering: 20.0,
        spreader_above: 4.0,
        ..Landing::default()
    };
    let expected = Transfer::with_parts(crane, receiver, Vector3::new(0.0, -8.0, -3.0), landing)
        .unwrap()
        .sample(10.0);
    for (b, body) in BODIES.iter().enumerate() {
        for (i, n) in POSE.iter().enumerate() {
            let got = m.get_value(vr(&format!("target.{body}.{n}"))).unwrap();
            assert_eq!(got, Value::Real(expected.x[6 * b + i]), "{body}.{n}");
            let got = m.get_value(vr(&format!("target.{body}.{}", POSE_ACCS[i])));
            assert_eq!(got.unwrap(), Value::Real(expected.a[6 * b + i]));
        }
    }
    assert!(m
        .set_value(vr("target.effector.x"), Value::Real(0.0))
        .is_err());
    // a bad landing value is refused at initialization, by name
    let mut bad = ShipMotionFmu::instantiate(&ctx()).unwrap();
    bad.set_value(vr("receiver.enabled"), Value::Boolean(true))
        .unwrap();
    bad.set_real(vr("landing.lowering"), 0.0).unwrap();
    let mut log = Vec::new();
    bad.enter_initialization(&Experiment::default(), &mut log)
        .unwrap();
    let e = bad.exit_initialization(&mut log).unwrap_err();
    assert!(e.to_string().contains("landing.lowering = 0"), "{e}");
}

#[test]
fn paper_mode_gives_the_paper_heave() {
    for mode in [1, 2] {
        let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
        m.set_integer(vr("ship.mode"), mode).unwrap();
        run(&mut m, 37, 0.01);
        let t = 0.37;
        let p = SinusoidalMotion::paper_heave().at(t);
        for (name, x) in [
            ("rotator.down", p.position.z),
            ("rotator.v_down", p.velocity.z),
            ("rotator.a_down", p.acceleration.z),
            ("rotator.roll", 0.0),
            ("rotator.north", 0.0),
        ] {
            let got = m.get_real(vr(name)).unwrap();
            assert!((got - x).abs() < 1e-12, "mode {mode}: {name} {got} vs {x}");
        }
    }
}

#[test]
fn bad_parameters_are_refused_at_initialization_with_the_value() {
    let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    m.set_real(vr("sea.tp"), 0.0).unwrap();
    let mut log = Vec::new();
    m.enter_initialization(&Experiment::default(), &mut log)
        .unwrap();
    let e = m.exit_initialization(&mut log).unwrap_err();
    assert!(e.to_string().contains("sea.tp = 0"), "{e}");
    m.set_real(vr("sea.tp"), 8.8).unwrap();
    m.set_real(vr("rao.roll_damping"), 0.0).unwrap();
    let e = m.exit_initialization(&mut log).unwrap_err();
    assert!(e.to_string().contains("rao.roll_damping = 0"), "{e}");
    m.set_real(vr("rao.roll_damping"), 0.08).unwrap();
    m.exit_initialization(&mut log).unwrap();
}

#[test]
fn state_round_trips_and_reset_restores_the_defaults() {
    let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    m.set_real(vr("sea.hs"), 3.25).unwrap();
    run(&mut m, 10, 0.1);
    let blob = m.save_state();
    let mut log = Vec::new();
    m.do_step(1.0, 0.1, &mut log).unwrap();
    let a = m.get_real(vr("rotator.a_down")).unwrap();
    m.restore_state(&blob).unwrap();
    assert_eq!(m.get_real(vr("sea.hs")).unwrap(), 3.25);
    m.do_step(1.0, 0.1, &mut log).unwrap();
    assert_eq!(
        m.get_real(vr("rotator.a_down")).unwrap().to_bits(),
        a.to_bits()
    );
    for n in [0, 8, blob.len() - 1] {
        assert!(m.restore_state(&blob[..n]).is_err());
    }
    m.reset(&mut log);
    assert_eq!(m.get_real(vr("sea.hs")).unwrap(), 1.9);
}

#[test]
fn a_state_with_a_non_finite_parameter_is_refused() {
    // a parameter the waves do not use, so that only the state reader can catch it
    let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    m.set_real(vr("sine.north.phase"), 0.123456).unwrap();
    run(&mut m, 1, 0.1);
    let mut blob = m.save_state();
    let mark = 0.123456f64.to_bits().to_le_bytes();
    let at = blob.windows(8).position(|w| w == mark).unwrap();
    blob[at..at + 8].copy_from_slice(&f64::NAN.to_bits().to_le_bytes());
    let e = m.restore_state(&blob).unwrap_err();
    assert!(matches!(e, ModelError::State(_)), "{e}");
    assert_eq!(m.get_real(vr("sine.north.phase")).unwrap(), 0.123456);
}

#[test]
fn the_parameters_of_the_parts_are_the_cores_rows() {
    use cablerobot_core::sea::SeaConfig;
    use cablerobot_core::transfer::Receiver;
    let t = tables();
    let core: Vec<String> = SeaConfig::rows::<SeaConfig>()
        .iter()
        .map(|r| r.name.to_string())
        .chain(
            ShipResponse::rows::<ShipResponse>()
                .iter()
                .map(|r| r.name.to_string()),
        )
        .chain(
            Receiver::rows::<Receiver>()
                .iter()
                .map(|r| r.name.to_string()),
        )
        .chain(
            Landing::rows::<Landing>()
                .iter()
                .map(|r| r.name.to_string()),
        )
        .collect();
    let mine: Vec<&str> = ShipMotionFmu::params(&t)
        .map(|r| &*r.name)
        .filter(|n| {
            ["sea.", "rao.", "receiver.", "landing."]
                .iter()
                .any(|p| n.starts_with(p))
        })
        .filter(|n| *n != "receiver.enabled")
        .collect();
    let mut core_sorted: Vec<&str> = core.iter().map(|s| s.as_str()).collect();
    let mut mine_sorted = mine.clone();
    core_sorted.sort_unstable();
    mine_sorted.sort_unstable();
    assert_eq!(mine_sorted, core_sorted);
    // the defaults are the parts' own
    let m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    assert_eq!(m.params.landing, Landing::default());
    assert_eq!(m.params.receiver, Receiver::default());
    assert_eq!(m.params.sea, SeaConfig::default());
}

#[test]
fn the_deck_outputs_are_the_transfers_deck_and_match_the_robots_inputs() {
    let robot = super::super::robot::CableRobot::info();
    let t = tables();
    for name in cablerobot_core::deck::DECK_INPUTS
        .iter()
        .chain(&cablerobot_core::deck::DECK_ACCS)
    {
        let mine = t.info.table.by_name(name).unwrap();
        let theirs = robot.table.by_name(name).unwrap();
        assert_eq!(mine.causality, Causality::Output, "{name}");
        assert_eq!(theirs.causality, Causality::Input, "{name}");
        assert_eq!(mine.unit, theirs.unit, "{name}");
    }
    // off: zeros
    let mut off = ShipMotionFmu::instantiate(&ctx()).unwrap();
    run(&mut off, 10, 0.1);
    for name in cablerobot_core::deck::DECK_INPUTS
        .iter()
        .chain(&cablerobot_core::deck::DECK_ACCS)
    {
        assert_eq!(off.get_real(vr(name)).unwrap(), 0.0, "{name}");
    }
    let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    m.set_value(vr("receiver.enabled"), Value::Boolean(true))
        .unwrap();
    m.set_real(vr("ship.point.y"), 22.0).unwrap();
    m.set_real(vr("ship.point.z"), -25.0).unwrap();
    run(&mut m, 250, 0.04);
    let sea = SeaState::sea_state_4();
    let crane = sea::ShipMotion::new(&sea, &ShipResponse::supply_vessel())
        .unwrap()
        .with_point(Vector3::new(0.0, 22.0, -25.0))
        .unwrap();
    let at = Placement {
        north: 0.0,
        east: 30.0,
        heading: 0.0,
    };
    let receiver = sea::ShipMotion::placed(&sea, &ShipResponse::supply_vessel(), at).unwrap();
    let deck = Transfer::with_parts(
        crane,
        receiver,
        Vector3::new(0.0, -8.0, -3.0),
        Landing::default(),
    )
    .unwrap()
    .deck(10.0);
    for (i, name) in cablerobot_core::deck::DECK_INPUTS
        .iter()
        .chain(&cablerobot_core::deck::DECK_ACCS)
        .enumerate()
    {
        let expected = deck.input(i);
        assert_eq!(m.get_real(vr(name)).unwrap(), expected, "{name}");
    }
    assert!(deck.pose[2] > 15.0 && deck.rate[2] != 0.0, "{deck:?}");
    assert_eq!(
        m.get_value(vr("landing.gave_up")).unwrap(),
        Value::Boolean(false)
    );
}

/// `landing.strategy` 1 in the FMU: the planner is part of the state. A state saved while the
/// load waits at the standby height, restored after the descent was decided, gives the same
/// decision and the same set point, bit for bit; an impossible window gives up (its output).
#[test]
fn strategy_1_planner_round_trips_through_the_fmu_state() {
    let set_up = |m: &mut ShipMotionFmu| {
        m.set_value(vr("receiver.enabled"), Value::Boolean(true))
            .unwrap();
        m.set_real(vr("ship.point.y"), 22.0).unwrap();
        m.set_real(vr("ship.point.z"), -25.0).unwrap();
        m.set_integer(vr("landing.strategy"), 1).unwrap();
        m.set_integer(vr("landing.hover"), 1).unwrap();
        m.set_real(vr("landing.hold"), 50.0).unwrap();
        m.set_real(vr("landing.lowering"), 10.0).unwrap();
    };
    let mut m = ShipMotionFmu::instantiate(&ctx()).unwrap();
    set_up(&mut m);
    let h = 0.05;
    run(&mut m, 1240, h); // 62 s: waiting, a full window observed
    let blob = m.save_state();
    let mut log = Vec::new();
    let mut trace = Vec::new();
    for k in 1240..3000 {
        m.do_step(k as f64 * h, h, &mut log).unwrap();
        trace.push(m.get_real(vr("target.effector.z")).unwrap().to_bits());
    }
    let decision = m.transfer.as_ref().unwrap().landing().decision;
    assert!(
        matches!(decision, cablerobot_core::transfer::Decision::Descend(t) if t > 62.0),
        "{decision:?}"
    );
    // a fresh instance restored from the blob, after running somewhere else
    let mut other = ShipMotionFmu::instantiate(&ctx()).unwrap();
    set_up(&mut other);
    run(&mut other, 10, 0.1);
    other.restore_state(&blob).unwrap();
    for (i, k) in (1240..3000).enumerate() {
        other.do_step(k as f64 * h, h, &mut log).unwrap();
        let z = other.get_real(vr("target.effector.z")).unwrap();
        assert_eq!(z.to_bits(), trace[i], "t = {}", (k + 1) as f64 * h);
    }
    assert_eq!(
        other.transfer.as_ref().unwrap().landing().decision,
        decision
    );
    // no quiet moment possible: gives up 20 s into the wait
    let mut g = ShipMotionFmu::instantiate(&ctx()).unwrap();
    set_up(&mut g);
    g.set_real(vr("landing.impact_speed_min"), 5.0).unwrap();
    g.set_real(vr("landing.impact_speed_max"), 6.0).unwrap();
    g.set_real(vr("landing.wait_max"), 20.0).unwrap();
    run(&mut g, 1598, h);
    assert_eq!(
        g.get_value(vr("landing.gave_up")).unwrap(),
        Value::Boolean(false)
    );
    g.do_step(79.9, 0.1, &mut log).unwrap();
    assert_eq!(
        g.get_value(vr("landing.gave_up")).unwrap(),
        Value::Boolean(true)
    );
}
