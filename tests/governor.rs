//! The reference governor (`control.governor`, core/src/control/governor.rs) on the crane-top
//! design (`fixtures/container-crane-top.toml`) following a second ship's deck, and the cause a
//! loss of control is put down to (core/src/sim/mod.rs, `LossCause`).

use cablerobot::control::governor::{tensions_needed, REASON_POWER, REASON_REACH, REASON_SPEED};
use cablerobot::deck::DeckMotion;
use cablerobot::params::ParamError;
use cablerobot::plant::kinematics::{cable_lengths, Configuration};
use cablerobot::rotator::{RotatorFrame, RotatorTrajectory};
use cablerobot::runner::scenario::{Scenario, ScenarioError};
use cablerobot::sim::{LossCause, Simulation, StepError};
use std::path::Path;

const DESIGN: &str = include_str!("../fixtures/container-crane-top.toml");

/// The study's task (examples/operability/north-atlantic.toml: 30 m abeam, hold 2 m over the
/// deck point, lower, land) on the crane-top design, its spreader 6 m above the end-effector,
/// in a beam sea from `heading` degrees with `hs`, `tp`, `seed`, for `stop` seconds, with
/// `params` added. The design's start pose gives way to the task's: the robot starts on the
/// task's first set point, as the study's cases do.
fn task(hs: f64, tp: f64, heading: f64, seed: u64, stop: f64, params: &str) -> Scenario {
    // the design's own lines of the keys `params` sets give way
    let design: String = DESIGN
        .lines()
        .filter(|l| {
            !l.starts_with("\"initial.")
                && !params
                    .lines()
                    .filter_map(|p| p.split(" =").next())
                    .any(|key| l.starts_with(key))
        })
        .map(|l| format!("{l}\n"))
        .collect();
    let design = design.as_str();
    let targets = design.find("[targets]").unwrap();
    let after = design[targets..].find("[params]").unwrap() + targets;
    let text = format!(
        "{}[receiver]\nnorth = 0.0\neast = 30.0\nheading = 0.0\ndeck = [0.0, -8.0, -8.0]\n\n\
         [landing]\nheight = 2.0\nhold = 60.0\nlowering = 20.0\nspreader_above = 6.0\n\n{}",
        &design[..targets],
        &design[after..]
    )
    .replace("hs = 1.9", &format!("hs = {hs:?}"))
    .replace("tp = 8.8", &format!("tp = {tp:?}"))
    .replace(
        "heading = 0.6981317007977318",
        &format!("heading = {:?}", heading.to_radians()),
    )
    .replace("seed = 4", &format!("seed = {seed}"))
    .replace("stop_time = 300.0", &format!("stop_time = {stop:?}"))
    .replace("output_interval = 0.01", "output_interval = 0.02")
    .replace(
        "[params]\n",
        &format!("[params]\n{params}\n\"deck.connected\" = true\n"),
    );
    Scenario::parse(&text, Path::new("governor-task.toml")).unwrap()
}

/// On a cell the cables and drives follow with room to spare (Hs 1 m, waves from 270 degrees,
/// Tp 10.9 s), the governor does not act: governed and ungoverned runs agree within 1 mm at
/// every output. (From 90 degrees at Hs 1 m the drives reach 70 % of their power, inside the
/// governor's 40 % margin, and it raises the load by up to 0.26 m: docs/studies/governor/.)
#[test]
fn where_the_task_is_reachable_the_governed_run_is_the_ungoverned_one() {
    let off = task(1.0, 10.9, 270.0, 1, 120.0, "");
    let on = task(1.0, 10.9, 270.0, 1, 120.0, "\"control.governor\" = 1");
    let mut plain = Vec::new();
    off.run(|o| plain.push(*o)).unwrap();
    let mut k = 0;
    let mut worst = 0.0f64;
    on.run(|o| {
        let p = &plain[k];
        k += 1;
        worst = worst.max((o.x - p.x).amax());
    })
    .unwrap();
    assert_eq!(k, plain.len());
    assert!(worst < 1e-3, "governed and ungoverned differ by {worst} m");
}

/// On the hard cell (waves from 90 degrees, Tp 10.9 s) where the ungoverned robot loses control
/// at Hs 1.5 m, the governor acts, and the set point it hands the law never asks the
/// end-effector's cables for tensions outside [tension_min, tension_max], nor the drives for a
/// line speed or power beyond their limits, at any output instant while it keeps control; and
/// it is never closer to the deck than the set point given (its clearance, the height above the
/// deck plane less the given set point's, is never negative).
#[test]
fn the_governed_set_point_stays_within_the_cables_and_drives_reach() {
    let s = task(1.5, 10.9, 90.0, 1, 90.0, "\"control.governor\" = 1");
    let p = s.params;
    let (lo, hi) = (
        p.cable.tension_min,
        p.cable.tension_max.min(p.winch.holding_tension()),
    );
    let mut active = 0;
    let mut reached = 0;
    let mut checked = 0;
    let mut previous: Option<(f64, [f64; 12])> = None;
    let result = s.run(|o| {
        if o.governor_active {
            active += 1;
        }
        if o.governor_reason & (REASON_REACH | REASON_SPEED | REASON_POWER) != 0 {
            reached += 1;
        }
        let deck = s.deck_at(o.time).unwrap().frame_at(o.time);
        let c =
            |x: &cablerobot::plant::kinematics::Vector12| nalgebra::Vector3::new(x[6], x[7], x[8]);
        let clearance = deck.height_of(&c(&o.target.x)) - deck.height_of(&c(&o.given_target_x()));
        assert!(
            clearance >= -1e-6,
            "t = {}: clearance {clearance} m",
            o.time
        );
        let frame = RotatorFrame::new(&o.rotator);
        let need = tensions_needed(&p, &o.target, &frame).expect("a model at the set point");
        for i in 6..12 {
            assert!(
                (lo..=hi).contains(&need[i]),
                "t = {}: the governed set point needs {} N in cable {}",
                o.time,
                need[i],
                i + 1
            );
        }
        // the governed set point's line speeds (differences of its cable lengths) and powers
        let lengths = cable_lengths(&p.geometry, &Configuration::from_coordinates(&o.target.x));
        if let Some((t0, l0)) = previous {
            let dt = o.time - t0;
            for i in 0..12 {
                let speed = (lengths[i] - l0[i]) / dt;
                assert!(
                    speed.abs() <= p.winch.speed_max * 1.05,
                    "t = {}: cable {} at {speed} m/s",
                    o.time,
                    i + 1
                );
                if i >= 6 {
                    assert!(
                        (need[i] * speed).abs() <= p.winch.power_max * 1.05,
                        "t = {}: cable {} at {} W",
                        o.time,
                        i + 1,
                        need[i] * speed
                    );
                }
            }
        }
        previous = Some((o.time, lengths));
        checked += 1;
    });
    assert!(result.is_ok(), "{:?}", result.err());
    assert!(checked > 4000, "{checked} instants");
    assert!(active > 100, "the governor acted at {active} instants only");
    assert!(reached > 0, "no instant shaped for reach or the drives");
}

/// The governor samples on multiples of 20 ms of simulated time and a call is split at those
/// instants (docs/control.md, "The governor"), so what it decides does not depend on how the
/// host chops time. The crane-top design holds a fixed set point (the task's start, 2 m over the
/// deck point) against the crane ship's exact motion (Hs 2.5 m, Tp 10.9 s, waves from 90
/// degrees), where reach and the drives make it act: calls of 0.1 s and of 0.02 s give the
/// same offset at every 0.1 s. A governor that decided once per call would act at 10 Hz in one
/// run and at 50 Hz in the other.
#[test]
fn the_governor_decides_on_its_own_clock_however_the_host_splits_time() {
    let s = task(2.5, 10.9, 90.0, 1, 60.0, "\"control.governor\" = 1");
    let mut start = cablerobot::transfer::set_point(s.transfer.as_ref(), 0.0).unwrap();
    start.v = Default::default();
    start.a = Default::default();
    let targets = cablerobot::Targets {
        t0: 0.0,
        sample: start,
    };
    let run = |h: f64| {
        let at0 = cablerobot::rotator::RotatorTrajectory::at(&s.motion, 0.0);
        let mut sim = Simulation::new(s.params, 0.0, &at0, &targets).unwrap();
        let per = (0.1 / h).round() as usize;
        let mut out = Vec::new();
        for k in 1..=(40.0 / h).round() as usize {
            sim.step(h, &s.motion, &targets).unwrap();
            if k % per == 0 {
                out.push(*sim.outputs());
            }
        }
        out
    };
    let (fine, coarse) = (run(0.02), run(0.1));
    let (mut worst, mut largest, mut active) = (0.0f64, 0.0f64, 0);
    for (f, c) in fine.iter().zip(&coarse) {
        assert!(
            (f.time - c.time).abs() < 1e-9,
            "{} against {}",
            f.time,
            c.time
        );
        worst = worst.max((c.governor_offset - f.governor_offset).amax());
        largest = largest.max(f.governor_offset.amax());
        active += usize::from(f.governor_active);
    }
    println!("offset up to {largest:.4} m, calls of 0.1 s against 0.02 s within {worst:.2e} m");
    assert!(active > 50, "the governor acted at {active} outputs only");
    assert!(largest > 0.01, "offset {largest}");
    assert!(worst < 1e-6 * largest, "{worst} of {largest}");
}

/// A loss forced by deliberately weak drives (10 kW per winch) is put down to the drives, with
/// their limit's bits, in the error and in the summary's record.
#[test]
fn a_loss_forced_by_a_weak_drive_names_the_drive() {
    let s = task(1.5, 10.9, 90.0, 1, 60.0, "\"winch.power_max\" = 10000.0");
    let err = s
        .run(|_| {})
        .expect_err("10 kW drives cannot follow the deck");
    let ScenarioError::Step(StepError::Geometry { cause, .. }) = &err else {
        panic!("not a loss of control: {err}");
    };
    let limit = match cause {
        Some(LossCause::Drive { limit }) => *limit,
        other => panic!("cause {other:?}: {err}"),
    };
    assert!(limit & 4 != 0, "limit bits {limit}");
    // the message names the limits the bits hold, and only those (winch[i].limit's bits)
    let named: Vec<&str> = [(1, "torque"), (2, "speed"), (4, "power")]
        .into_iter()
        .filter(|&(bit, _)| limit & bit == bit)
        .map(|(_, name)| name)
        .collect();
    let expected = format!("drive at its {} limit", named.join(" and "));
    assert!(err.to_string().contains(&expected), "{expected:?} in {err}");
}

/// A horizon that is not a positive finite number is refused by name, value and range, and a
/// deck input that is not finite is refused by the step, by the input's name.
#[test]
fn bad_governor_and_deck_inputs_are_refused_by_name() {
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let mut p = cablerobot::Params::default();
        p.control.governor.horizon = bad;
        let e = p.validate().unwrap_err();
        assert!(
            matches!(&e, ParamError::NotPositive { name, .. } if name == "control.governor_horizon"),
            "{bad}: {e}"
        );
        assert!(e.to_string().contains("control.governor_horizon"), "{e}");
    }
    let p = cablerobot::Params::default();
    let rot = cablerobot::rotator::RotatorMotion::at_rest();
    let targets = cablerobot::Targets::set_point(cablerobot::params::paper_set_point());
    let mut sim = Simulation::new(p, 0.0, &rot, &targets).unwrap();
    let before = *sim.outputs();
    let mut deck = DeckMotion::at_rest([0.0, 0.0, 12.0, 0.0, 0.0, 0.0]);
    deck.rate[4] = f64::NAN;
    sim.set_deck(Some(deck));
    let hold = cablerobot::rotator::TaylorHold {
        t0: 0.0,
        sample: rot,
    };
    match sim.step(0.01, &hold, &targets) {
        Err(StepError::NonFiniteInput { name, .. }) => assert_eq!(name, "deck.pitch_rate"),
        other => panic!("{other:?}"),
    }
    assert_eq!(*sim.outputs(), before, "a refused step changes nothing");
}

/// A task's case starts with the load already held as the task asks: on its first set point and
/// moving with it (core/src/runner/scenario.rs). Started at rest in A instead, the load lags
/// its set point, which moves in A with the deck, until the law catches up: on this cell (Tp
/// 10.9 s, waves from 90 degrees, Hs 1 m, seed 9; 66 mm in the governor study's cases.csv at
/// a43a437) it comes that much closer to the deck than the task asks within the first second.
/// Started moving, the least clearance is the law's tracking error; and at t = 0 its rates are
/// the set point's.
#[test]
fn a_task_starts_moving_with_its_set_point_and_never_dips_toward_the_deck() {
    let moving = task(1.0, 10.9, 90.0, 9, 80.0, "\"control.governor\" = 1");
    let mut at_rest = moving.clone();
    at_rest.start_rates = None;
    let least = |s: &Scenario| {
        let phases = s.transfer.clone().unwrap();
        let (mut least, mut when) = (f64::INFINITY, 0.0);
        let mut first = None;
        s.run(|o| {
            if first.is_none() {
                first = Some((o.x_dot, o.target.v));
            }
            use cablerobot::transfer::Phase;
            if matches!(phases.phase(o.time), Phase::Hover | Phase::Lowering) {
                let deck = s.deck_at(o.time).unwrap().frame_at(o.time);
                let c = |x: &cablerobot::plant::kinematics::Vector12| {
                    nalgebra::Vector3::new(x[6], x[7], x[8])
                };
                let h = deck.height_of(&c(&o.x)) - deck.height_of(&c(&o.given_target_x()));
                if h < least {
                    (least, when) = (h, o.time);
                }
            }
        })
        .unwrap();
        (least, when, first.unwrap())
    };
    let (rest, rest_at, _) = least(&at_rest);
    let (mine, _, (v, v_d)) = least(&moving);
    assert!(v_d.amax() > 0.05, "the set point at rest at t = 0: {v_d}");
    assert!(
        (v - v_d).amax() < 1e-9,
        "start rates {v} against the set point's {v_d}"
    );
    assert!(
        rest < -0.03 && rest_at < 1.0,
        "started at rest: {rest} m at {rest_at} s"
    );
    assert!(
        mine > -0.003,
        "started moving, the load came {mine} m toward the deck"
    );
}

/// Where the set point's motion at t = 0 would start a drive beyond its limits (Tp 8.4 s, waves
/// from 90 degrees, Hs 2.5 m, seed 3: the spreader's winches 4 and 5 paying out at their power
/// limit), the load starts on the share of it that keeps every cable's line speed and power
/// within the drives' limits less the governor's margin (`DRIVE_MARGIN`, 40 %): no drive
/// starts at a limit, and the case keeps control. At the set point's full rates two drives
/// start at their power limit, and the governor study's case (its campaign's contact on) was
/// lost 2.1 s in, the spreader's loads running away from their drives.
#[test]
fn a_task_starts_only_as_fast_as_its_drives_carry() {
    let s = task(2.5, 8.4, 90.0, 3, 20.0, "\"control.governor\" = 1");
    let p = s.params;
    let mut first = None;
    let result = s.run(|o| {
        if first.is_none() {
            first = Some((o.drive, o.x_dot, o.target.v));
        }
    });
    let (drive, v, v_d) = first.unwrap();
    assert_eq!(drive.limit, [0; 12], "a drive starts at a limit");
    for i in 0..12 {
        assert!(
            drive.speed[i].abs() <= 0.6 * p.winch.speed_max + 1e-9,
            "cable {} starts at {} m/s",
            i + 1,
            drive.speed[i]
        );
    }
    // the share: the start's rates are the set point's, scaled down
    let share = v.dot(&v_d) / v_d.norm_squared();
    assert!((0.1..0.99).contains(&share), "start share {share}");
    assert!(
        (v - v_d * share).amax() < 1e-9,
        "start rates {v} not along {v_d}"
    );
    assert!(result.is_ok(), "{:?}", result.err());
}

/// A start's rate that is not finite is refused with the coordinate's name and the value.
#[test]
fn a_start_rate_that_is_not_finite_is_refused_by_name() {
    let s = task(1.0, 10.9, 90.0, 1, 10.0, "");
    let mut rates = s.start_rates.unwrap();
    rates[8] = f64::NAN;
    let Err(err) = Simulation::new_moving(s.params, 0.0, &s.motion.at(0.0), &s.targets, &rates)
    else {
        panic!("a NaN start rate accepted");
    };
    let text = err.to_string();
    assert!(
        matches!(err, ParamError::InitialState(_))
            && text.contains("effector.v_z")
            && text.contains("NaN"),
        "{text}"
    );
}
