//! Core benchmark: the real-time factor of the native core (plant, controller, integrator and,
//! at sea, the wave synthesis), one core, median of several runs, each integrator beside the
//! fixed 1 ms RK4 in the same run. Cases:
//!
//! - the paper's 20 s scenario and 20 s of sea state 4, outputs every 10 ms (cablesim's loop),
//!   with the default error-controlled method, Dormand-Prince 5(4) and the fixed 1 ms RK4;
//! - the paper's scenario with control sampled at 1 kHz, one call per 1 ms sample;
//! - `waves`: the wave synthesis alone (ShipMotion at 1 kHz, fast and plain) and the Vessel.
//! - `drives`: the winch presets (fixtures/winch-lab.toml, 20 s of the paper; fixtures/container.toml,
//!   1800 s of sea state 4) with their drives, beside the same runs on ideal winches.
//!
//! `make bench` (or `cargo bench --bench core`). `BENCH_MODE=KEY` runs one case (the keys are
//! printed), `BENCH_QUICK=1` one short pass of 2 s (for instruction counting under valgrind,
//! scripts/bench-instructions.sh).

#![forbid(unsafe_code)]

use cablerobot::params::{paper_set_point, AllocationMethod, Method, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::runner::scenario::Scenario;
use cablerobot::{Simulation, Targets};
use std::hint::black_box;
use std::time::Instant;

struct Case {
    key: &'static str,
    label: &'static str,
    scenario: &'static str,
    method: Method,
    interval: f64,
    period: f64,
}

fn run(case: &Case, stop: f64) -> f64 {
    let mut s = Scenario::load(case.scenario).expect("built-in scenario");
    s.stop_time = stop;
    s.output_interval = case.interval;
    s.params.solver.method = case.method;
    s.params.control.period = case.period;
    let start = Instant::now();
    s.run(|o| {
        black_box(o);
    })
    .expect("run");
    start.elapsed().as_secs_f64()
}

/// Wall time per fixed 1 ms RK4 step of the paper's scenario with the given allocation.
fn per_step(steps: usize, allocation: AllocationMethod, margin: f64) -> f64 {
    let mut params = Params::default();
    params.solver.method = Method::Rk4;
    params.control.allocation.method = allocation;
    params.control.allocation.margin = margin;
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(params, 0.0, &motion.at(0.0), &targets).expect("valid");
    let start = Instant::now();
    for _ in 0..steps {
        sim.step(1e-3, &motion, &targets).expect("step");
    }
    start.elapsed().as_secs_f64() / steps as f64
}

/// The wave synthesis alone: sea state 4's ship motion evaluated every 1 ms for 20 s (as the
/// ShipMotion FMU at 1 ms communication steps, or the robot at 1 kHz), fast against the plain
/// sum; and the Vessel in the same waves, 20 s in steps of 10 ms under a steady load.
fn waves(runs: usize) {
    use cablerobot::sea::{SeaState, ShipMotion, ShipResponse};
    use cablerobot::vessel::{CraneLoad, Vessel, VesselParams};
    let (sea, rao) = (SeaState::sea_state_4(), ShipResponse::supply_vessel());
    let ship = ShipMotion::new(&sea, &rao).expect("sea state 4");
    let evaluations = 20_000;
    println!("  waves, sea state 4 (200 components), one evaluation per 1 ms for 20 s:");
    let each = |f: &dyn Fn(f64) -> f64| {
        median(
            (0..runs)
                .map(|_| {
                    let start = Instant::now();
                    let mut sum = 0.0;
                    for k in 0..evaluations {
                        sum += f(k as f64 * 1e-3);
                    }
                    black_box(sum);
                    start.elapsed().as_secs_f64() / evaluations as f64
                })
                .collect(),
        )
    };
    let fast = each(&|t| ship.at(t).position.z);
    let direct = each(&|t| ship.reference_at_direct(t).position.z);
    println!(
        "    ShipMotion::at, windowed Chebyshev: {:7.3} us per evaluation",
        fast * 1e6
    );
    println!(
        "    the plain sum (reference_at_direct): {:7.3} us per evaluation",
        direct * 1e6
    );
    let steps = 2_000;
    let vessel = median(
        (0..runs)
            .map(|_| {
                let mut v =
                    Vessel::in_waves(VesselParams::default(), &sea, &rao, 0.0).expect("vessel");
                let load = CraneLoad::weight(500.0);
                let start = Instant::now();
                for k in 0..steps {
                    v.step(k as f64 * 0.01, 0.01, &load).expect("step");
                    black_box(v.crane_motion());
                }
                start.elapsed().as_secs_f64() / steps as f64
            })
            .collect(),
    );
    println!(
        "    Vessel::step of 10 ms and crane_motion: {:7.3} us per step (real-time factor {:.0}x)",
        vessel * 1e6,
        0.01 / vessel
    );
}

/// The winch drives (docs/model.md, "Winches and cables"): the real-time factor of the two
/// presets with their drives, beside the same run on ideal winches (at the default tolerance,
/// 1e-6), with the default error-controlled method and outputs every 10 ms.
fn drives(runs: usize, quick: bool, only: Option<&str>) {
    println!("  drives, the default method (ROS34PW2 with drives, BS 3(2) without), the presets' tolerance, outputs 10 ms (median of {runs}):");
    // BENCH_STOP=S overrides the simulated time (the per-step instruction figures of
    // scripts/bench-instructions.sh difference two lengths)
    let stop_override = std::env::var("BENCH_STOP")
        .ok()
        .and_then(|s| s.parse::<f64>().ok());
    // `container-governor`: the container preset with the reference governor on
    // (`control.governor` = 1): its cost over the same run
    for (name, stop) in [
        ("winch-lab", 20.0),
        ("container", 1800.0),
        ("container-governor", 1800.0),
    ] {
        if only.is_some_and(|o| o != name) {
            continue;
        }
        let (fixture, governor) = match name.strip_suffix("-governor") {
            Some(f) => (f, true),
            None => (name, false),
        };
        let stop = stop_override.unwrap_or(if quick { 2.0 } else { stop });
        let time = |ideal: bool| {
            let runs: Vec<(f64, (u64, u64))> = (0..runs)
                .map(|_| {
                    let mut s = Scenario::load(fixture).expect("built-in scenario");
                    s.stop_time = stop;
                    s.params.control.governor.enabled = governor;
                    if ideal {
                        s.params.wire = Default::default();
                        s.params.winch = Default::default();
                        s.params.solver = Params::default().solver;
                    }
                    let start = Instant::now();
                    let summary = s
                        .run(|o| {
                            black_box(o);
                        })
                        .expect("run");
                    (
                        start.elapsed().as_secs_f64(),
                        (summary.steps, summary.rejected),
                    )
                })
                .collect();
            let steps = runs[0].1;
            (median(runs.into_iter().map(|r| r.0).collect()), steps)
        };
        // BENCH_SIDE=drives (or ideal) times one side only (instruction counts)
        let side = std::env::var("BENCH_SIDE").unwrap_or_default();
        let (with, steps) = if side == "ideal" {
            (f64::NAN, (0, 0))
        } else {
            time(false)
        };
        let without = if side == "drives" {
            f64::NAN
        } else {
            time(true).0
        };
        println!(
            "    {name:10} {stop:6.0} s: drives {:8.1} ms ({:6.0}x real time), ideal winches {:8.1} ms ({:6.0}x); drives' steps {} ({} rejected)",
            with * 1e3,
            stop / with,
            without * 1e3,
            stop / without,
            steps.0,
            steps.1
        );
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let quick = std::env::var_os("BENCH_QUICK").is_some();
    let (runs, stop) = if quick { (1, 2.0) } else { (5, 20.0) };
    let mode = std::env::var("BENCH_MODE").unwrap_or_default();
    let cases = [
        Case {
            key: "paper-rk4",
            label: "paper, fixed RK4 1 ms, outputs 10 ms",
            scenario: "paper",
            method: Method::Rk4,
            interval: 0.01,
            period: 0.0,
        },
        Case {
            key: "paper-default",
            label: "paper, BS 3(2), outputs 10 ms",
            scenario: "paper",
            method: Method::Bs32,
            interval: 0.01,
            period: 0.0,
        },
        Case {
            key: "paper-dp54",
            label: "paper, DP 5(4), outputs 10 ms",
            scenario: "paper",
            method: Method::Dp54,
            interval: 0.01,
            period: 0.0,
        },
        Case {
            key: "sea4-rk4",
            label: "sea state 4, fixed RK4 1 ms, outputs 10 ms",
            scenario: "sea-state-4",
            method: Method::Rk4,
            interval: 0.01,
            period: 0.0,
        },
        Case {
            key: "sea4-default",
            label: "sea state 4, BS 3(2), outputs 10 ms",
            scenario: "sea-state-4",
            method: Method::Bs32,
            interval: 0.01,
            period: 0.0,
        },
        Case {
            key: "sampled-rk4",
            label: "paper, control at 1 kHz, RK4, calls of 1 ms",
            scenario: "paper",
            method: Method::Rk4,
            interval: 1e-3,
            period: 1e-3,
        },
        Case {
            key: "sampled-default",
            label: "paper, control at 1 kHz, BS 3(2), calls of 1 ms",
            scenario: "paper",
            method: Method::Bs32,
            interval: 1e-3,
            period: 1e-3,
        },
    ];
    println!("core: {stop} s simulated per run, {runs} runs each (median), one thread");
    for case in &cases {
        if !mode.is_empty() && mode != case.key {
            continue;
        }
        let wall = median((0..runs).map(|_| run(case, stop)).collect());
        println!(
            "  {:16} {:50}: {:8.1} ms, real-time factor {:6.0}x",
            case.key,
            case.label,
            wall * 1e3,
            stop / wall
        );
    }
    if mode.is_empty() || mode == "waves" {
        waves(runs);
    }
    if mode.is_empty() || mode.starts_with("drives") {
        // `drives-winch-lab` or `drives-container` runs one preset (instruction counts)
        drives(
            if quick { 1 } else { 3 },
            quick,
            mode.strip_prefix("drives-"),
        );
    }
    if !mode.is_empty() && mode != "allocation" {
        return;
    }
    // the allocation's cost per step (continuous control: four controller evaluations per
    // RK4 step); binding: a margin of 340 N puts the lower bound above the least static tension
    // (327 N), so the bounded solver runs at every evaluation
    // 2 s: with the lower bound above the static tension the paper's heave loses control later
    let steps = 2_000;
    println!("  allocation, continuous control, fixed RK4, 2 s of the paper scenario:");
    let exact = median(
        (0..runs)
            .map(|_| per_step(steps, AllocationMethod::Exact, 10.0))
            .collect(),
    );
    for (label, allocation, margin) in [
        ("exact (J^-1 w)", AllocationMethod::Exact, 10.0),
        ("feasible, no bound binds", AllocationMethod::Feasible, 10.0),
        ("feasible, bounds bind", AllocationMethod::Feasible, 340.0),
    ] {
        let t = median(
            (0..runs)
                .map(|_| per_step(steps, allocation, margin))
                .collect(),
        );
        println!(
            "    {label:26}: {:7.3} us per step ({:+.3} us against exact, {:+.3} us per evaluation)",
            t * 1e6,
            (t - exact) * 1e6,
            (t - exact) * 1e6 / 4.0
        );
    }
}
