//! The tension-feasible allocation (`control.allocation` = 1) in the closed loop: the paper's
//! scenario unchanged, a sea-state-5 wave group where the exact allocation slackens and the
//! feasible one holds, bad parameters refused by name, the warm start in the snapshot, and the
//! end-effector warning with fmi2Warning through the real C ABI.

use crate::common;

use cablerobot::control::EFFECTOR_RESIDUAL_WARNING;
use cablerobot::params::{paper_set_point, AllocationMethod, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::runner::scenario::Scenario;
use cablerobot::{Simulation, Targets};
use common::{Fmu, Kind, OK, WARNING};
use std::os::raw::c_int;
use std::path::Path;

fn feasible(mut p: Params) -> Params {
    p.control.allocation.method = AllocationMethod::Feasible;
    p
}

#[test]
fn the_paper_scenario_is_unchanged_with_the_feasible_allocation() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let exact = Params {
        control: cablerobot::params::Params::default().control,
        ..Params::default()
    };
    let mut exact = {
        let mut p = exact;
        p.control.allocation.method = AllocationMethod::Exact;
        Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap()
    };
    let mut feas =
        Simulation::new(feasible(Params::default()), 0.0, &motion.at(0.0), &targets).unwrap();
    let mut worst = 0.0f64;
    for _ in 0..10_000 {
        exact.step(1e-3, &motion, &targets).unwrap();
        let r = feas.step(1e-3, &motion, &targets).unwrap();
        assert_eq!(
            r.allocation_count, 0,
            "the bounds never bind in the paper's scenario"
        );
        let (a, b) = (exact.outputs(), feas.outputs());
        for i in 0..12 {
            worst = worst.max((a.tension[i] - b.tension[i]).abs() / a.tension[i].abs().max(1.0));
            worst = worst.max((a.x[i] - b.x[i]).abs());
        }
        assert!(!b.allocation_active);
        assert!(b.tension_margin_low > 10.0 && b.tension_margin_high > 10.0);
    }
    assert!(worst <= 1e-12, "largest difference {worst:e}");
}

/// Sea state 5 from the bow (heading 0), seed 3: at t = 40 s a wave group asks cables of the
/// light spreader to push.
fn wave_group(allocation: i32, extra: &str) -> (Vec<cablerobot::sim::Outputs>, bool) {
    let text = format!(
        r#"name = "ss5-bow-seed3"
stop_time = 45.0
output_interval = 0.01
[params]
"sea.amplitude.down" = 1.7
"sea.frequency.down" = 0.648
"sea.amplitude.roll" = 0.09
"sea.frequency.roll" = 0.571
"sea.amplitude.pitch" = 0.05
"sea.frequency.pitch" = 0.648
"control.allocation" = {allocation}
{extra}
[rotator]
kind = "sea"
[rotator.sea]
hs = 3.25
tp = 9.7
heading = 0.0
seed = 3
"#
    );
    let s = Scenario::parse(&text, Path::new("wave-group.toml")).unwrap();
    let mut out = Vec::new();
    let r = s.run(|o| out.push(*o));
    (out, r.is_ok())
}

#[test]
fn in_a_sea_state_5_wave_group_the_exact_allocation_slackens_and_the_feasible_one_holds() {
    let (exact, ok) = wave_group(0, "");
    assert!(ok);
    let slack_exact = exact.iter().filter(|o| o.tension_margin_low < 0.0).count();
    assert!(slack_exact > 0, "the exact allocation asks a cable to push");
    let att = |o: &cablerobot::sim::Outputs| o.error.fixed_rows::<3>(3).norm();
    let exact_att = exact.iter().map(att).fold(0.0, f64::max);
    assert!(
        exact_att > 0.1,
        "the spreader tips with the exact allocation: {exact_att}"
    );
    assert!(exact.iter().all(|o| !o.allocation_active));

    // the defaults: feasible, spreader attitude weighted 1e4
    let (feas, ok) = wave_group(1, "");
    assert!(ok, "the feasible allocation keeps control");
    let active = feas.iter().filter(|o| o.allocation_active).count();
    assert!(active > 0, "its bounds bind in the wave group");
    for o in feas.iter().filter(|o| o.time > 10.0) {
        assert!(
            o.tension_margin_low >= 10.0 - 1e-6,
            "{}: {}",
            o.time,
            o.tension_margin_low
        );
        assert!(o.tension_margin_high > 0.0);
        assert!(o.residual.effector_force < EFFECTOR_RESIDUAL_WARNING);
        assert!(
            att(o) < 0.02,
            "spreader attitude error {} rad at {}",
            att(o),
            o.time
        );
        assert!(o.error.fixed_rows::<3>(6).norm() < 0.01);
    }
    let spreader_res = feas
        .iter()
        .map(|o| o.residual.spreader_position)
        .fold(0.0, f64::max);
    assert!(
        spreader_res > 1.0,
        "the spreader's rows give way: {spreader_res}"
    );
    // after the group the allocation lets go and the exact solution is back
    let last = feas.last().unwrap();
    assert!(!last.allocation_active && last.residual.spreader_attitude < 1e-6);
}

#[test]
fn bad_allocation_parameters_are_refused_by_name() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    type Case = (&'static str, fn(&mut Params), &'static str);
    let cases: [Case; 5] = [
        (
            "negative weight",
            |p| p.control.allocation.weights[1] = -1.0,
            "control.allocation_weight_spreader_position",
        ),
        (
            "all zero",
            |p| p.control.allocation.weights = [0.0; 3],
            "all zero",
        ),
        (
            "no room",
            |p| p.control.allocation.margin = 6000.0,
            "control.allocation_margin",
        ),
        (
            "NaN margin",
            |p| p.control.allocation.margin = f64::NAN,
            "control.allocation_margin",
        ),
        (
            "NaN weight",
            |p| p.control.allocation.weights[0] = f64::NAN,
            "control.allocation_weight_effector",
        ),
    ];
    for (what, set, name) in cases {
        {
            let method = AllocationMethod::Feasible;
            let mut p = Params::default();
            p.control.allocation.method = method;
            set(&mut p);
            let e = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap_err();
            assert!(e.to_string().contains(name), "{what}: {e}");
        }
    }
}

/// The paper's geometry with a margin that puts the lower bound above the least static tension
/// (327 N): the bounds bind, and the warm start carries a held set from step to step.
fn binding() -> Params {
    let mut p = feasible(Params::default());
    p.control.allocation.margin = 340.0;
    p
}

#[test]
fn a_snapshot_keeps_the_warm_start_and_continues_bit_for_bit() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    for period in [0.0, 2e-3] {
        let mut p = binding();
        p.control.period = period;
        let mut sim = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
        for _ in 0..500 {
            sim.step(1e-3, &motion, &targets).unwrap();
        }
        assert!(sim.outputs().allocation_active);
        let snap = sim.snapshot();
        assert_ne!(
            snap.state.controller.warm.masks(),
            (0, 0),
            "a held set to carry"
        );
        let mut a = sim.clone();
        let mut b = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
        b.restore(&snap, &motion, &targets).unwrap();
        assert_eq!(b.outputs().tension, sim.outputs().tension);
        for _ in 0..300 {
            a.step(1e-3, &motion, &targets).unwrap();
            b.step(1e-3, &motion, &targets).unwrap();
            assert_eq!(a.outputs().tension, b.outputs().tension);
            assert_eq!(a.state().x, b.state().x);
        }
        assert_eq!(a.snapshot(), b.snapshot());
    }
}

#[test]
fn an_unmet_end_effector_wrench_is_a_warning_and_fmi2warning_through_the_c_abi() {
    let f = Fmu::instantiate(Kind::Robot, "feasible", 1, &Kind::Robot.guid(), true, true)
        .expect("instantiate");
    assert_eq!(f.set_int("control.allocation", 1), OK);
    // winches too weak for the end-effector's 500 kg over six pulley cables
    assert_eq!(f.set_real(&["cable.tension_max"], &[100.0]), OK);
    f.init();
    let statuses: Vec<c_int> = (0..20).map(|k| f.do_step(k as f64 * 1e-3, 1e-3)).collect();
    let r0 = f.get_real("control.residual_effector_force");
    assert_eq!(statuses[0], WARNING, "{statuses:?} {r0}");
    assert!(
        statuses[1..].iter().all(|&s| s == OK),
        "one warning per episode: {statuses:?}"
    );
    let msgs = f.messages();
    let w: Vec<_> = msgs
        .iter()
        .filter(|m| m.2.contains("cannot be met"))
        .collect();
    assert_eq!(w.len(), 1, "{msgs:?}");
    assert_eq!(w[0].0, WARNING);
    assert!(
        w[0].2.contains("t = 0.001000 s") && w[0].2.contains("cable.tension_max"),
        "{}",
        w[0].2
    );
    let r = [
        f.get_real("control.residual_effector_force"),
        f.get_real("control.tension_margin_high"),
    ];
    assert!(r[0] > EFFECTOR_RESIDUAL_WARNING, "residual {}", r[0]);
    assert!(
        r[1].abs() < 10.0 + 1e-6,
        "held at tension_max - margin: {}",
        r[1]
    );
}

/// With the bounds binding at every evaluation, each step reports every evaluation as a bound
/// one: the fixed RK4 with continuous control evaluates the law at its 4 stages, so a 1 ms
/// step reports 4 allocations, with the cables held at the lower bound named; the
/// error-controlled method reports at least one per accepted step and no more than its 3 new
/// stages per step tried.
#[test]
fn the_step_report_counts_the_evaluations_where_the_bounds_bind() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    for method in [
        cablerobot::params::Method::Rk4,
        cablerobot::params::Method::Bs32,
    ] {
        let mut p = binding();
        p.solver.method = method;
        let mut sim = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
        for k in 0..300 {
            let r = sim.step(1e-3, &motion, &targets).unwrap();
            let tried = r.substeps + r.rejected;
            if method == cablerobot::params::Method::Rk4 {
                assert_eq!(r.allocation_count, 4 * r.substeps, "step {k}: {r:?}");
            } else {
                assert!(
                    r.allocation_count >= r.substeps && r.allocation_count <= 3 * tried,
                    "step {k}: {r:?}"
                );
            }
            assert_ne!(
                r.at_lower, 0,
                "step {k}: the cables at the lower bound are named"
            );
        }
    }
}
