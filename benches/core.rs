//! Core benchmark: wall time per solver step (plant + controller, RK4, 1 ms) and the real-time
//! factor of the paper's 20 s scenario, median of several runs, for continuous control and
//! control sampled at 1 kHz. Run with `make bench` (or `cargo bench --bench core`).

use cablerobot::params::{paper_set_point, AllocationMethod, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::{Simulation, Targets};
use std::time::Instant;

fn run(period: f64, steps: usize) -> f64 {
    run_with(period, steps, AllocationMethod::Exact, 10.0)
}

fn run_with(period: f64, steps: usize, allocation: AllocationMethod, margin: f64) -> f64 {
    let mut params = Params::default();
    params.control.period = period;
    params.control.allocation = allocation;
    params.control.allocation_margin = margin;
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(params, 0.0, &motion.at(0.0), &targets).expect("valid");
    let start = Instant::now();
    for _ in 0..steps {
        sim.step(1e-3, &motion, &targets).expect("step");
    }
    start.elapsed().as_secs_f64() / steps as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    // BENCH_QUICK=1 runs one short pass (for instruction counting under valgrind)
    let quick = std::env::var_os("BENCH_QUICK").is_some();
    let (runs, steps) = if quick { (1, 2_000) } else { (7, 20_000) };
    println!(
        "core: paper scenario, {} s simulated, RK4 at 1 ms, {runs} runs each (median)",
        steps / 1000
    );
    // BENCH_MODE=continuous or sampled runs one of the two
    let mode = std::env::var("BENCH_MODE").unwrap_or_default();
    for (label, period) in [
        ("continuous control", 0.0),
        ("control sampled at 1 kHz", 1e-3),
    ] {
        if (mode == "continuous" && period > 0.0) || (mode == "sampled" && period == 0.0) {
            continue;
        }
        let per_step = median((0..runs).map(|_| run(period, steps)).collect());
        println!(
            "  {label:26}: {:7.3} us per step, real-time factor {:7.0}x",
            per_step * 1e6,
            1e-3 / per_step
        );
    }
    if !mode.is_empty() {
        return;
    }
    // the allocation's cost per step (continuous control: four controller evaluations per
    // step); binding: a margin of 340 N puts the lower bound above the least static tension
    // (327 N), so the bounded solver runs at every evaluation
    // 2 s: with the lower bound above the static tension the paper's heave loses control later
    let steps = 2_000;
    println!("  allocation, continuous control, 2 s of the paper scenario:");
    let exact = median((0..runs).map(|_| run(0.0, steps)).collect());
    for (label, allocation, margin) in [
        ("exact (J^-1 w)", AllocationMethod::Exact, 10.0),
        ("feasible, no bound binds", AllocationMethod::Feasible, 10.0),
        ("feasible, bounds bind", AllocationMethod::Feasible, 340.0),
    ] {
        let per_step = median(
            (0..runs)
                .map(|_| run_with(0.0, steps, allocation, margin))
                .collect(),
        );
        println!(
            "    {label:26}: {:7.3} us per step ({:+.3} us against exact, {:+.3} us per evaluation)",
            per_step * 1e6,
            (per_step - exact) * 1e6,
            (per_step - exact) * 1e6 / 4.0
        );
    }
}
