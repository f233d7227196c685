//! Reach along a task (`cablesim reach` on a moving set point, module
//! `cablerobot::runner::reach_task`) against the closed loop and the drive model: the container
//! preset (fixtures/container.toml) at its crane top over a second ship's deck, the study's task
//! (hold 2 m over the deck 30 m abeam, lower, land).

use crate::task_scenario::{task, task_on};
use cablerobot::runner::reach_task::{task_reach, TaskReach};
use cablerobot::runner::scenario::Scenario;
use std::path::Path;

fn load(text: &str) -> Scenario {
    Scenario::parse(text, Path::new("task.toml")).unwrap()
}

/// The first time the end-effector's position error passes `limit` (m), the largest error, and
/// the loss of control if any.
fn closed_loop(s: &Scenario, limit: f64) -> (Option<f64>, f64, Option<String>) {
    let (mut first, mut worst) = (None, 0.0f64);
    let r = s.run(|o| {
        let e = o.error.fixed_rows::<3>(6).norm();
        worst = worst.max(e);
        if e > limit && first.is_none() {
            first = Some(o.time);
        }
    });
    (first, worst, r.err().map(|e| e.to_string()))
}

fn reach(s: &Scenario) -> TaskReach {
    task_reach(s).unwrap().0
}

/// Waves from 90 degrees, Tp 8.4 s, Hs 1 m, seed 2 (one of the study's hardest cells, below
/// its limit): the set point's wrench is within the cables' reach at every sample of every
/// phase, and the closed loop (ideal drives) tracks it within millimetres.
#[test]
fn a_feasible_moving_set_point_is_tracked_within_millimetres() {
    let s = load(&task((1.0, 8.4, 90.0, 2), 150.0, 0, (60.0, 18.75), ""));
    let r = reach(&s);
    assert_eq!(r.samples, 1501);
    assert_eq!(r.judged.samples, 1501);
    for p in &r.phases {
        assert!(p.samples > 0, "{}: no samples", p.name);
        assert_eq!(p.wrench.infeasible_samples, 0, "{}: {:?}", p.name, p.wrench);
        assert!(p.wrench.least_margin > 0.0, "{}", p.name);
        assert!(p.drives.is_none());
    }
    let (first, worst, lost) = closed_loop(&s, 0.005);
    assert!(lost.is_none() && first.is_none(), "{lost:?}: {worst} m");
}

/// Hs 2 m, Tp 10.9 s, waves from 90 and from 270 degrees, seed 1: the set point's wrench is out
/// of the cables' reach (the spreader's cables 1, 2, 3, 6 below T_min + margin), and the closed
/// loop's end-effector error passes 5 cm inside an episode reach flags: a flagged sample lies at
/// most 1 s before that instant (measured: at it).
#[test]
fn out_of_reach_samples_come_where_the_closed_loop_loses_the_set_point() {
    for (heading, stop) in [(90.0, 40.0), (270.0, 80.0)] {
        let s = load(&task((2.0, 10.9, heading, 1), stop, 0, (60.0, 18.75), ""));
        let (r, samples) = task_reach(&s).unwrap();
        let w = &r.judged.wrench;
        assert!(w.infeasible_share > 0.01, "{heading}: {w:?}");
        assert!(w.least_margin < 0.0 && !w.binding.is_empty());
        let (first, worst, _) = closed_loop(&s, 0.05);
        let t_e = first.unwrap_or_else(|| panic!("{heading}: held within {worst} m"));
        assert!(w.first_infeasible.unwrap() <= t_e, "{heading}");
        let flagged = samples
            .iter()
            .any(|x| x.margin < 0.0 && x.time <= t_e + 1e-9 && x.time >= t_e - 1.0);
        assert!(
            flagged,
            "{heading}: no flagged sample in the second before {t_e} s"
        );
    }
}

/// A calm sea (Hs 1 cm) and the landing's lowering of 2 m over 18.75 s: its cables' line speed
/// peaks at 0.195 m/s. With `winch.speed_max` 2.5 % above that the ramp is within reach's drive
/// band and the drive model never reaches a limit; 2.6 % below, both flag it (the model's
/// speed governor on the pulley cables 9-12).
#[test]
fn a_slow_ramp_just_under_the_speed_limit_is_within_both_just_over_in_neither() {
    for (speed_max, inside) in [(0.2, true), (0.19, false)] {
        let extra = format!("\"winch.speed_max\" = {speed_max:?}\n");
        let s = load(&task((0.01, 8.4, 90.0, 1), 30.0, 1, (5.0, 18.75), &extra));
        let r = reach(&s);
        assert_eq!(r.judged.wrench.infeasible_samples, 0);
        let d = r.judged.drives.clone().unwrap();
        assert_eq!(d.infeasible_samples == 0, inside, "{speed_max}: {d:?}");
        assert!(
            d.speed_ratio_max > 0.95 && d.speed_ratio_max < 1.05,
            "{d:?}"
        );
        assert!(d.torque_ratio_max < 1.0 && d.power_ratio_max < 1.0);
        if !inside {
            assert!(d.binding.iter().all(|b| b.limit == "speed"), "{d:?}");
        }
        let mut at_limit = 0u32;
        s.run(|o| at_limit += u32::from(o.drive.limit.iter().any(|&l| l != 0)))
            .unwrap();
        assert_eq!(
            at_limit == 0,
            inside,
            "{speed_max}: {at_limit} samples at a limit"
        );
    }
}

/// fixtures/container-crane-top.toml (docs/studies/crane-top-design/): on one of the hardest
/// cells it was chosen on (Hs 2.5 m, Tp 8.4 s, waves from 90 degrees, seed 1) fewer samples are
/// out of reach than with the container preset, the largest tension stays below the wire's
/// breaking force over 3 (120 kN), and with ideal drives the closed loop holds the load within
/// 4 cm over the whole task.
#[test]
fn the_crane_top_design_reaches_more_than_the_preset_and_holds_a_hard_cell() {
    let design = include_str!("../fixtures/container-crane-top.toml");
    let cell = ((2.5, 8.4, 90.0, 1), 300.0, 0, (60.0, 18.75), "");
    let (sea, stop, drives, landing, extra) = cell;
    let s = load(&task_on(design, sea, stop, drives, landing, extra));
    let preset = reach(&load(&task(sea, stop, drives, landing, extra)));
    let r = reach(&s);
    assert!(
        r.judged.wrench.infeasible_share < 0.5 * preset.judged.wrench.infeasible_share,
        "{} against the preset's {}",
        r.judged.wrench.infeasible_share,
        preset.judged.wrench.infeasible_share
    );
    assert!(r.judged.wrench.tension_max < 360e3 / 3.0);
    let (first, worst, lost) = closed_loop(&s, 0.04);
    assert!(first.is_none() && lost.is_none(), "{worst} m, {lost:?}");
}

/// The schedule's phases: hover until the hold ends, lowering, touchdown the second either side
/// of the set point's arrival (at most half a short lowering before it), seated after; each
/// name reads back to its phase and nothing else does.
#[test]
fn the_phases_follow_the_schedule() {
    use cablerobot::transfer::{Landing, Phase};
    let l = Landing {
        height: 2.0,
        hold: 60.0,
        lowering: 18.75,
        spreader_above: 4.0,
        ..Landing::default()
    };
    let at = |t: f64| l.phase_at(t);
    assert_eq!(
        [
            at(0.0),
            at(59.99),
            at(60.0),
            at(77.7),
            at(77.75),
            at(79.7),
            at(79.75)
        ],
        [
            Phase::Hover,
            Phase::Hover,
            Phase::Lowering,
            Phase::Lowering,
            Phase::Touchdown,
            Phase::Touchdown,
            Phase::Seated
        ]
    );
    let short = Landing { lowering: 1.0, ..l };
    assert_eq!(short.phase_at(60.49), Phase::Lowering);
    assert_eq!(short.phase_at(60.5), Phase::Touchdown);
    for p in Phase::ALL {
        assert_eq!(Phase::from_name(p.name()), Some(p));
    }
    assert_eq!(Phase::from_name("landing"), None);
}
