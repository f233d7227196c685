//! The error-controlled integrators against the fixed 1 ms RK4: the paper's scenario and 60 s
//! of sea states 4 and 5 with outputs every 10 ms, at the default tolerance. (The 300 s
//! figures of docs/performance.md come from `make solver-accuracy`, which sets
//! SOLVER_ACCURACY_STOP=300 for the sea states.)

use cablerobot::params::{Method, Params};
use cablerobot::runner::scenario::Scenario;

/// Largest differences over every output instant: (position m, angle rad, tension N).
#[derive(Debug, Default, Clone, Copy)]
struct Diff {
    position: f64,
    angle: f64,
    tension: f64,
}

type Trace = Vec<([f64; 12], [f64; 3], [f64; 12])>;

/// The scenario's simulation at t = 0.
fn start(sc: &Scenario) -> cablerobot::Simulation {
    cablerobot::Simulation::new(
        sc.params,
        0.0,
        &cablerobot::rotator::RotatorTrajectory::at(&sc.motion, 0.0),
        &sc.targets,
    )
    .unwrap()
}

fn run(name: &str, stop: f64, interval: f64, method: Method) -> Trace {
    let mut sc = Scenario::load(name).expect("scenario");
    sc.stop_time = stop;
    sc.output_interval = interval;
    sc.params.solver.method = method;
    let mut out = Vec::new();
    sc.run(|o| {
        let mut x = [0.0; 12];
        x.copy_from_slice(o.x.as_slice());
        out.push((x, o.effector_ned.into(), o.tension));
    })
    .expect("run");
    out
}

fn diff(a: &Trace, b: &Trace) -> Diff {
    assert_eq!(a.len(), b.len());
    let mut d = Diff::default();
    for (p, q) in a.iter().zip(b) {
        for i in 0..12 {
            let e = (p.0[i] - q.0[i]).abs();
            if i % 6 < 3 {
                d.position = d.position.max(e);
            } else {
                d.angle = d.angle.max(e);
            }
            d.tension = d.tension.max((p.2[i] - q.2[i]).abs());
        }
        for i in 0..3 {
            d.position = d.position.max((p.1[i] - q.1[i]).abs());
        }
    }
    d
}

/// The worst differences measured (`make solver-accuracy`: 20 s of the paper, 300 s of the sea
/// states; the 60 s windows of the quick tier are their first fifth, with the same or smaller
/// differences), per scenario and method: position (m), angle (rad), tension (N).
const MEASURED: [(&str, Method, [f64; 3]); 6] = [
    ("paper", Method::Bs32, [2.245e-7, 3.295e-17, 4.463e-2]),
    ("paper", Method::Dp54, [1.047e-6, 4.853e-17, 3.322e-1]),
    (
        "fixtures/sea-state-4.toml",
        Method::Bs32,
        [1.844e-7, 5.678e-9, 2.309e-1],
    ),
    (
        "fixtures/sea-state-4.toml",
        Method::Dp54,
        [3.310e-7, 2.877e-9, 1.828e-2],
    ),
    (
        "fixtures/sea-state-5.toml",
        Method::Bs32,
        [5.655e-7, 6.984e-9, 2.720e-1],
    ),
    (
        "fixtures/sea-state-5.toml",
        Method::Dp54,
        [3.218e-6, 3.735e-8, 3.024e-1],
    ),
];

/// A difference may exceed the measured worst by this factor before the test fails: room for
/// changes that move the steps a little, none for an integrator that lost an order or its
/// error control (which moves the differences by 10x and more).
const FACTOR: f64 = 3.0;

/// The paper's scenario heaves only: its angles are zero but for rounding, so their bound is
/// this (20x the measured rounding noise) rather than a factor over it.
const ROUNDING_ANGLE: f64 = 1e-15;

fn check(name: &str, stop: f64) {
    let stop = std::env::var("SOLVER_ACCURACY_STOP")
        .ok()
        .and_then(|v| v.parse::<f64>().ok())
        .filter(|_| name != "paper")
        .unwrap_or(stop);
    let reference = run(name, stop, 0.01, Method::Rk4);
    for method in [Method::Bs32, Method::Dp54] {
        let d = diff(&reference, &run(name, stop, 0.01, method));
        report(name, stop, method, d);
    }
}

fn report(name: &str, stop: f64, method: Method, d: Diff) {
    println!(
        "{name}, {stop} s, {method:?}: position {:.3e} mm, angle {:.3e} rad, tension {:.3e} N",
        d.position * 1e3,
        d.angle,
        d.tension
    );
    // the targets of docs/performance.md
    assert!(
        d.position < 0.05e-3,
        "{name}: position differs by {} m",
        d.position
    );
    assert!(d.angle < 1e-5, "{name}: angle differs by {} rad", d.angle);
    assert!(
        d.tension < 0.5,
        "{name}: tension differs by {} N",
        d.tension
    );
    // and no more than FACTOR over the measured worst case
    let [position, angle, tension] = MEASURED
        .iter()
        .find(|(n, m, _)| *n == name && *m == method)
        .map(|m| m.2)
        .unwrap_or_else(|| panic!("no measured figures for {name} {method:?}"));
    let angle_bound = if name == "paper" {
        ROUNDING_ANGLE
    } else {
        FACTOR * angle
    };
    for (what, got, bound) in [
        ("position (m)", d.position, FACTOR * position),
        ("angle (rad)", d.angle, angle_bound),
        ("tension (N)", d.tension, FACTOR * tension),
    ] {
        assert!(
            got <= bound,
            "{name} {method:?}: {what} differs by {got:.3e}, above {bound:.3e} ({FACTOR}x the measured {:.3e})",
            bound / FACTOR
        );
    }
}

#[test]
fn the_adaptive_methods_match_rk4_on_the_paper_scenario() {
    // Bogacki-Shampine is the default; the fixed RK4 is one parameter away
    assert_eq!(Params::default().solver.method, Method::Bs32);
    check("paper", 20.0);
}

#[test]
fn the_adaptive_methods_match_rk4_at_sea_state_4() {
    check("fixtures/sea-state-4.toml", 60.0);
}

#[test]
fn the_adaptive_methods_match_rk4_at_sea_state_5() {
    check("fixtures/sea-state-5.toml", 60.0);
}

/// Accepted and rejected steps per simulated second, printed; both pairs take fewer
/// evaluations of the closed loop than the 1 ms RK4 (4000 per second), counted by the
/// simulation (`StepReport::evaluations`, rejected steps' included); RK4's own count is 4 a
/// step, and a pair's at least its new stages (3 for BS 3(2), 6 for DP 5(4), whose last stage
/// is the next step's first) times its steps, accepted and rejected.
#[test]
fn rk4_counts_four_evaluations_a_step() {
    let mut sc = Scenario::load("paper").expect("scenario");
    sc.params.solver.method = Method::Rk4;
    let mut sim = start(&sc);
    for _ in 0..100 {
        let r = sim.step(0.01, &sc.motion, &sc.targets).unwrap();
        assert_eq!(r.substeps, 10);
        assert_eq!(r.evaluations, 4 * r.substeps);
    }
}

#[test]
fn the_adaptive_methods_take_fewer_evaluations_than_rk4() {
    for name in [
        "paper",
        "fixtures/sea-state-4.toml",
        "fixtures/sea-state-5.toml",
    ] {
        for method in [Method::Bs32, Method::Dp54] {
            let mut sc = Scenario::load(name).expect("scenario");
            sc.stop_time = 20.0;
            sc.output_interval = 0.01;
            sc.params.solver.method = method;
            let mut sim = start(&sc);
            let (mut steps, mut rejected, mut counted) = (0u64, 0u64, 0u64);
            for _ in 0..2000 {
                let r = sim.step(0.01, &sc.motion, &sc.targets).unwrap();
                steps += u64::from(r.substeps);
                rejected += u64::from(r.rejected);
                counted += u64::from(r.evaluations);
                assert_eq!(r.floor_steps, 0);
            }
            let stages = if method == Method::Bs32 { 3 } else { 6 };
            assert!(
                counted >= (steps + rejected) * stages,
                "{name} {method:?}: {counted} evaluations counted in {steps} + {rejected} steps"
            );
            let evals = counted / 20;
            println!(
                "{name} {method:?}: {} steps/s, {} rejected/s, {evals} evaluations/s counted",
                steps / 20,
                rejected / 20
            );
            assert!(
                evals < 4000,
                "{name} {method:?}: {evals} evaluations per second"
            );
        }
    }
}

/// One call of 2 s, calls of 10 ms and calls of 1 ms end within the tolerance of each other
/// (the steps differ: they end on every communication point).
#[test]
fn chopping_time_changes_the_result_only_within_the_tolerance() {
    let mut sc = Scenario::load("paper").expect("scenario");
    sc.params.solver.method = Method::Bs32;
    let start = |_| start(&sc);
    let mut one = start(());
    one.step(2.0, &sc.motion, &sc.targets).unwrap();
    for h in [0.01, 0.001] {
        let mut many = start(());
        let n = (2.0 / h) as usize;
        for _ in 0..n {
            many.step(h, &sc.motion, &sc.targets).unwrap();
        }
        assert_eq!(many.time(), one.time());
        let d = (one.state().x - many.state().x).amax();
        println!("calls of {h} s against one call: {d:.3e}");
        assert!(d > 0.0 && d < 1e-5, "calls of {h} s: {d}");
    }
}

/// sgn switching chatters at every step: the steps stop at the floor, are counted, and the
/// run goes on.
#[test]
fn sgn_switching_stops_at_the_floor_instead_of_hanging() {
    let mut sc = Scenario::load("paper").expect("scenario");
    sc.params.control.laws.sliding_mode.switching = cablerobot::params::Switching::Sign;
    sc.params.solver.method = Method::Bs32;
    let mut sim = start(&sc);
    let (mut steps, mut floor) = (0u64, 0u64);
    // (later in the reaching phase sgn drives the tensions to 1e6 N, with either method)
    for _ in 0..40 {
        let r = sim.step(0.01, &sc.motion, &sc.targets).unwrap();
        steps += u64::from(r.substeps);
        floor += u64::from(r.floor_steps);
    }
    println!("0.4 s with sgn: {steps} steps, {floor} at the floor");
    assert!(floor > 0);
    // at most one step per floor interval, two more per kink resolved below the floor (one
    // per KINK_SPACING at most), plus the steps that end on the calls
    use cablerobot::sim::solver::{KINK_SPACING, MIN_STEP};
    assert!(steps <= (0.4 / MIN_STEP) as u64 + 2 * (0.4 / KINK_SPACING) as u64 + 80);
    assert!((sim.time() - 0.4).abs() < 1e-12);
}

/// With the feasible allocation (whose warm start is controller state) every method continues
/// bit for bit from a snapshot: the warm start and the step hint are saved and restored.
#[test]
fn every_method_continues_bit_for_bit_from_a_snapshot_with_the_feasible_allocation() {
    for method in [Method::Rk4, Method::Bs32, Method::Dp54] {
        let mut sc = Scenario::load("fixtures/sea-state-5.toml").expect("scenario");
        sc.params.solver.method = method;
        sc.params.control.allocation.method = cablerobot::params::AllocationMethod::Feasible;
        let mut sim = start(&sc);
        for _ in 0..50 {
            sim.step(0.01, &sc.motion, &sc.targets).unwrap();
        }
        let snap = sim.snapshot();
        assert!(method == Method::Rk4 || snap.step_hint > 0.0);
        let mut allocations = 0;
        for _ in 0..50 {
            allocations += sim
                .step(0.01, &sc.motion, &sc.targets)
                .unwrap()
                .allocation_count;
        }
        let first = *sim.outputs();
        sim.restore(&snap, &sc.motion, &sc.targets).unwrap();
        for _ in 0..50 {
            sim.step(0.01, &sc.motion, &sc.targets).unwrap();
        }
        let again = *sim.outputs();
        println!("{method:?}: {allocations} feasible allocations in the second 0.5 s");
        assert_eq!(first.x, again.x, "{method:?}");
        assert_eq!(first.tension_cmd, again.tension_cmd, "{method:?}");
    }
}

/// The paper's exact law with targets 40 m away: the commanded tensions clip, and each change
/// of the clipped cables is a kink of the closed loop. BS 3(2) resolves the kinks below the
/// 0.1 ms floor instead of accepting an error above the tolerance there: no step at the floor
/// in the first 0.3 s (the loop loses control later, near 0.8 s, and the floor is reached then).
#[test]
fn clipping_kinks_are_resolved_below_the_floor() {
    let mut sc = Scenario::load("paper").expect("scenario");
    sc.params.solver.method = Method::Bs32;
    sc.params.control.allocation.method = cablerobot::params::AllocationMethod::Exact;
    let mut sim = start(&sc);
    let mut far = sc.targets.sample.x;
    far[0] += 40.0; // spreader x
    far[6] += 40.0; // end-effector x
    let targets = cablerobot::control::Targets::set_point(far);
    let (mut clipped, mut rejected, mut floor, mut steps) = (0u64, 0u64, 0u64, 0u64);
    for _ in 0..300 {
        let r = sim.step(1e-3, &sc.motion, &targets).unwrap();
        clipped += u64::from(r.slack_count + r.saturated_count);
        rejected += u64::from(r.rejected);
        floor += u64::from(r.floor_steps);
        steps += u64::from(r.substeps);
    }
    println!("0.3 s at the edge: {steps} steps, {rejected} rejected, {clipped} clipped evaluations, {floor} at the floor");
    assert!(clipped > 0, "the targets clip tensions");
    assert!(rejected > 0, "the kinks cost rejected steps");
    assert_eq!(floor, 0, "every kink resolved within the tolerance");
}

/// The fixed RK4 steps 1 ms at a time whatever the calls: with the rotator standing still and
/// the targets 0.2 m off the start (the loop moves), one call of 0.1 s and 100 calls of 1 ms
/// end bit for bit alike. The command the outputs computed is reused as a step's first stage
/// only at a call's first step: a reuse at a later step of a call would take a stale command.
#[test]
fn rk4_calls_of_any_length_give_the_same_bits_with_a_still_rotator() {
    let mut sc = Scenario::load("paper").expect("scenario");
    sc.params.solver.method = Method::Rk4;
    let still = cablerobot::rotator::RotatorTrajectory::at(&sc.motion, 0.0);
    let still = cablerobot::rotator::RotatorMotion {
        velocity: nalgebra::Vector3::zeros(),
        attitude_rate: nalgebra::Vector3::zeros(),
        acceleration: nalgebra::Vector3::zeros(),
        attitude_acc: nalgebra::Vector3::zeros(),
        ..still
    };
    let mut x = sc.targets.sample.x;
    x[0] += 0.2;
    x[6] += 0.2;
    let targets = cablerobot::control::Targets::set_point(x);
    let new = || cablerobot::Simulation::new(sc.params, 0.0, &still, &targets).unwrap();
    let mut one = new();
    let r = one.step(0.1, &still, &targets).unwrap();
    assert_eq!(r.substeps, 100);
    let mut many = new();
    for _ in 0..100 {
        many.step(1e-3, &still, &targets).unwrap();
    }
    assert!(one.state().x != new().state().x, "the loop moved");
    assert_eq!(one.state().x, many.state().x);
}
