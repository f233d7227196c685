//! Core benchmark: wall time per solver step (plant + controller, RK4, 1 ms) and the real-time
//! factor of the paper's 20 s scenario, median of several runs, for continuous control and
//! control sampled at 1 kHz. Run with `make bench` (or `cargo bench --bench core`).

use cablerobot::params::{paper_set_point, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::{Simulation, Targets};
use std::time::Instant;

fn run(period: f64, steps: usize) -> f64 {
    let mut params = Params::default();
    params.control.period = period;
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
}
