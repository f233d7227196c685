//! The control-law seam (`control.law`): the super-twisting law (`control.law` = 1) on the
//! paper's scenario and at sea state 4, its integrator carried by the simulation's snapshot and
//! by the FMU state through the real C ABI (a new instance continues bit for bit, forged blobs
//! are refused), and an out-of-range `control.law` refused by name.

use crate::common;

use cablerobot::control::{LawId, LawMemory};
use cablerobot::fmi::model::Model;
use cablerobot::fmi::robot::CableRobot;
use cablerobot::fmi::state;
use cablerobot::fmi::variables::{self, Causality};
use cablerobot::params::{paper_set_point, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::runner::scenario::Scenario;
use cablerobot::sim::StepError;
use cablerobot::{Simulation, Targets};
use common::{Fmu, ERROR, OK, WARNING};
use std::path::Path;

fn super_twisting(mut p: Params) -> Params {
    p.control.law = LawId::SuperTwisting;
    p
}

/// What a run of the paper's scenario did after `settle` s.
struct PaperRun {
    /// The largest end-effector position error (m).
    worst: f64,
    /// Steps taken at the solver's floor (over the whole run).
    floor: u32,
    /// The largest |memory| on each row.
    memory: [f64; 12],
    sim: Simulation,
}

/// `stop` s of the paper's scenario with these parameters, stepped by 1 ms.
fn paper_run(p: Params, settle: f64, stop: f64) -> PaperRun {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
    let (mut worst, mut floor, mut memory) = (0.0f64, 0, [0.0f64; 12]);
    let n = (stop / 1e-3).round() as usize;
    for _ in 0..n {
        let r = sim.step(1e-3, &motion, &targets).unwrap();
        floor += r.floor_steps;
        let o = sim.outputs();
        if o.time > settle {
            worst = worst.max(o.error.fixed_rows::<3>(6).norm());
            for (m, v) in memory.iter_mut().zip(sim.snapshot().state.memory.encode()) {
                *m = m.max(v.abs());
            }
        }
    }
    PaperRun {
        worst,
        floor,
        memory,
        sim,
    }
}

#[test]
fn the_paper_law_is_the_default_and_has_no_memory() {
    let p = Params::default();
    assert_eq!(p.control.law, LawId::SlidingMode);
    assert_eq!(p.control.law.code(), 0);
    let run = paper_run(p, 0.0, 0.01);
    assert_eq!(run.sim.snapshot().state.memory.encode(), Vec::<f64>::new());
}

#[test]
fn super_twisting_tracks_the_paper_set_point_within_1_mm_after_10_s() {
    let run = paper_run(super_twisting(Params::default()), 10.0, 20.0);
    let worst = run.worst;
    println!("super-twisting: end-effector error after 10 s at most {worst:.3e} m");
    assert!(worst < 1e-3, "end-effector error {worst} m");
    assert_eq!(run.floor, 0, "steps at the solver's floor");
    // the integrator learns the disturbance: on the z rows it swings with the heave's
    // acceleration (amplitude (0.5 pi)^2 1 m = 2.47 m/s2); nothing moves the other rows
    let v = run.memory;
    println!("largest |v| per row: {v:?}");
    for row in [2, 8] {
        assert!((v[row] - 2.467).abs() < 0.025, "memory {v:?}");
    }
    for row in (0..12).filter(|r| r % 6 != 2) {
        assert!(v[row] < 1e-6, "memory {v:?}");
    }
    // and it does better than the paper's law, whose boundary layer leaves millimetres
    let paper = paper_run(Params::default(), 10.0, 20.0).worst;
    println!("the paper's law: {paper:.3e} m");
    assert!(worst < paper / 10.0, "{worst} against the paper's {paper}");
}

#[test]
#[ignore = "long study: run by make test"]
fn super_twisting_holds_sea_state_4_for_600_s() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/sea-state-4.toml");
    let mut sc = Scenario::load(path.to_str().unwrap()).unwrap();
    sc.params.control.law = LawId::SuperTwisting;
    let mut sim = Simulation::new(sc.params, 0.0, &sc.motion.at(0.0), &sc.targets).unwrap();
    let (mut worst, mut heave, mut floor, mut late_slack) = (0.0f64, 0.0f64, 0, 0);
    for _ in 0..60_000 {
        // a step error is the loss of control
        let r = sim
            .step(0.01, &sc.motion, &sc.targets)
            .unwrap_or_else(|e| panic!("lost control at {} s: {e}", sim.time()));
        floor += r.floor_steps;
        let o = sim.outputs();
        if o.time > 1.0 {
            late_slack += r.slack_count;
        }
        if o.time > 10.0 {
            worst = worst.max(o.error.fixed_rows::<3>(6).norm());
        }
        heave = heave.max(o.rotator.position.z.abs());
    }
    println!("sea state 4, 600 s: end-effector error after 10 s at most {worst:.3e} m");
    assert!((sim.time() - 600.0).abs() < 1e-9);
    assert!(heave > 0.3, "the ship must move (max heave {heave} m)");
    assert!(worst < 1e-3, "end-effector error {worst} m");
    assert_eq!(late_slack, 0, "no cable slack after the reaching phase");
    assert_eq!(floor, 0, "steps at the solver's floor");
}

/// A sampled controller (`control.period` > 0) holds its command between samples, and the
/// plant feels the held command with either integrator: at 50 Hz on the paper's heave the
/// error-controlled run (Bogacki-Shampine) follows the fixed-step RK4 run of the same sampled
/// loop to the integrators' error, far closer than either is to the continuous law's run. An
/// error-controlled loop that evaluated the law at each stage instead, while it reported the
/// held command, would follow the continuous run.
#[test]
fn a_sampled_controller_holds_its_command_between_samples() {
    use cablerobot::params::Method;
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let run_in = |method: Method, period: f64, call: f64| {
        let mut p = Params::default();
        p.control.period = period;
        p.solver.method = method;
        let mut sim = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
        let mut x = Vec::new();
        let mut commands = Vec::new();
        for _ in 0..(2.0 / call).round() as usize {
            sim.step(call, &motion, &targets).unwrap();
            x.push(sim.outputs().x);
            commands.push(sim.outputs().tension_cmd);
        }
        (x, commands)
    };
    let run = |method: Method, period: f64| run_in(method, period, 1e-3);
    let (adaptive, commands) = run(Method::Bs32, 0.02);
    let (fixed, _) = run(Method::Rk4, 0.02);
    let (continuous, _) = run(Method::Bs32, 0.0);
    let apart = |a: &[cablerobot::plant::kinematics::Vector12],
                 b: &[cablerobot::plant::kinematics::Vector12]| {
        a.iter()
            .zip(b)
            .map(|(a, b)| (a - b).amax())
            .fold(0.0, f64::max)
    };
    let (integrators, sampling) = (apart(&adaptive, &fixed), apart(&adaptive, &continuous));
    println!(
        "sampled: BS 3(2) against RK4 {integrators:.2e} m; against continuous {sampling:.2e} m"
    );
    assert!(
        sampling > 1e-4,
        "the sampling moves the run by {sampling} m only"
    );
    assert!(
        integrators < 0.01 * sampling,
        "{integrators} m against {sampling} m"
    );
    // the reported command changes only at the samples: 20 outputs each
    let changes = commands.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(
        (95..=100).contains(&changes),
        "{changes} changes in 100 samples"
    );
    // calls of 30 ms, a sample inside each: the error-controlled steps end at the sample, so
    // the held command changes there and the run is RK4's again (a step across the sample
    // would take the new command late, by up to a step)
    let (adaptive, _) = run_in(Method::Bs32, 0.02, 0.03);
    let (fixed, _) = run_in(Method::Rk4, 0.02, 0.03);
    let integrators = apart(&adaptive, &fixed);
    println!("calls of 30 ms: BS 3(2) against RK4 {integrators:.2e} m");
    assert!(
        integrators < 0.01 * sampling,
        "{integrators} m against {sampling} m"
    );
}

#[test]
fn a_snapshot_keeps_the_integrator_and_continues_bit_for_bit() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    for period in [0.0, 2e-3] {
        let mut p = super_twisting(Params::default());
        p.control.period = period;
        let mut sim = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
        for _ in 0..2500 {
            sim.step(1e-3, &motion, &targets).unwrap();
        }
        let snap = sim.snapshot();
        assert!(
            snap.state.memory.encode().iter().any(|v| v.abs() > 0.1),
            "an integrator to carry: {:?}",
            snap.state.memory
        );
        let mut a = sim.clone();
        let mut b = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
        b.restore(&snap, &motion, &targets).unwrap();
        assert_eq!(b.outputs(), sim.outputs());
        for _ in 0..500 {
            a.step(1e-3, &motion, &targets).unwrap();
            b.step(1e-3, &motion, &targets).unwrap();
            assert_eq!(a.outputs(), b.outputs());
        }
        assert_eq!(a.snapshot(), b.snapshot());

        // restored without its integrator, the same state continues differently
        let mut zeroed = snap;
        zeroed.state.memory = LawMemory::decode(LawId::SuperTwisting, &[0.0; 12]).unwrap();
        let mut c = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
        c.restore(&zeroed, &motion, &targets).unwrap();
        let mut d = sim.clone();
        for _ in 0..100 {
            c.step(1e-3, &motion, &targets).unwrap();
            d.step(1e-3, &motion, &targets).unwrap();
        }
        assert_ne!(c.outputs().tension, d.outputs().tension);

        // a snapshot of one law is refused by a simulation of another
        let mut other = Simulation::new(Params::default(), 0.0, &motion.at(0.0), &targets).unwrap();
        let before = other.snapshot();
        let e = other.restore(&snap, &motion, &targets).unwrap_err();
        assert!(matches!(e, StepError::ForeignLawMemory { .. }), "{e}");
        assert!(e.to_string().contains("super_twisting"), "{e}");
        assert_eq!(other.snapshot(), before, "the refusal changes nothing");
    }
}

const H: f64 = 1e-3;

/// A robot instance with `control.law` = `law`, initialized on the paper heave and stepped
/// `n` times. The super-twisting law's reaching phase asks the end-effector to go down faster
/// than gravity at first (k1 |s|^(1/2) grows with s), which no cable tension gives: the first
/// steps may warn so.
fn robot(name: &str, law: i32, n: usize) -> Fmu {
    let f = Fmu::robot(name);
    assert_eq!(f.set_int("control.law", law), OK, "{}", f.last_message());
    f.init_heave(Some(100.0));
    for k in 0..n {
        let st = f.heave_step(k as f64 * H, H);
        let reaching = law == 1 && k < 100;
        assert!(
            st == OK || (reaching && st == WARNING),
            "step {k}: {st} {}",
            f.last_message()
        );
    }
    f
}

/// Where the value of parameter `name` starts in the model section of the robot's FMU state:
/// the parameters come first, in the table's order, each in its type's encoding.
fn param_offset(f: &Fmu, name: &str) -> usize {
    let mut at = 0;
    for v in CableRobot::info().table.variables() {
        if v.causality != Causality::Parameter {
            continue;
        }
        if v.name == name {
            return at;
        }
        at += match v.var_type {
            variables::Kind::Real => 8,
            variables::Kind::Integer => 4,
            variables::Kind::Boolean => 1,
            variables::Kind::String => 4 + f.get_string(&v.name).len(),
        };
    }
    panic!("no parameter {name}")
}

#[test]
fn an_fmu_state_saved_mid_run_continues_bit_for_bit_in_a_new_instance() {
    let f = robot("saved", 1, 2500);
    assert_eq!(f.get_int("control.law"), 1);
    let blob = f.serialized_state();
    // the integrator's twelve words are in it: the same run of the paper's law is 96 bytes
    // shorter
    let paper = robot("paper", 0, 2500);
    assert_eq!(blob.len(), paper.serialized_state().len() + 12 * 8);
    drop(paper);

    let t0 = 2500.0 * H;
    let ahead: Vec<Vec<u64>> = (0..500)
        .map(|k| {
            assert_eq!(f.heave_step(t0 + k as f64 * H, H), OK);
            f.snapshot_bits()
        })
        .collect();
    // a new instance, left at the default law: the state brings control.law with it
    let g = robot("new", 0, 0);
    assert_eq!(g.restore_serialized(&blob), OK, "{}", g.last_message());
    assert_eq!(g.get_int("control.law"), 1);
    for (k, want) in ahead.iter().enumerate() {
        assert_eq!(g.heave_step(t0 + k as f64 * H, H), OK);
        assert_eq!(&g.snapshot_bits(), want, "step {k} after the restore");
    }

    // re-sealed blobs (valid checksum) that name another law, or none, are refused with
    // fmi2Error and change nothing
    let guid = &CableRobot::info().guid;
    let (glue, model) = state::open(&blob, guid).unwrap();
    let at = param_offset(&g, "control.law");
    assert_eq!(
        &model[at..at + 4],
        &1i32.to_le_bytes(),
        "control.law in the blob"
    );
    let before = g.snapshot_bits();
    for (law, expect) in [(0i32, "memory"), (2, "control.law"), (-1, "control.law")] {
        let mut forged = model.to_vec();
        forged[at..at + 4].copy_from_slice(&law.to_le_bytes());
        let st = g.restore_serialized(&state::seal(guid, glue, &forged));
        let msg = g.last_message();
        assert_eq!(st, ERROR, "control.law = {law}: {msg}");
        assert!(msg.contains(expect), "control.law = {law}: {msg}");
        assert_eq!(g.snapshot_bits(), before, "control.law = {law}");
    }
    // and the blob itself is still taken
    assert_eq!(g.restore_serialized(&blob), OK, "{}", g.last_message());
}

#[test]
fn an_out_of_range_control_law_is_refused_by_name() {
    for law in [2, -1, i32::MAX] {
        let f = Fmu::robot("bad-law");
        let st = f.set_int("control.law", law);
        let msg = f.last_message();
        assert_eq!(st, ERROR, "control.law = {law}: {msg}");
        assert!(msg.contains("control.law"), "{msg}");
    }
    // the scenario files' and the library's path
    let mut p = Params::default();
    let e = p.set("control.law", 2.0).unwrap_err().to_string();
    assert!(e.contains("control.law"), "{e}");
    assert_eq!(p.control.law, LawId::SlidingMode);
    p.set("control.law", 1.0).unwrap();
    assert_eq!(p.control.law, LawId::SuperTwisting);
}
