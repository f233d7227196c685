//! The step logger's cost: the paper's scenario (20 s at 1 ms steps) with logging
//! every step (target <= 1.5x) and every 20th step (the FMU's default `log.decimation`, target
//! <= 1.25x) against logging off, and the ratios; the logger's own
//! cost per step (the same steps replayed into the logger alone) and its heap allocations per
//! step; bytes per step; the /state encoding measured both ways (protobuf, as written, against
//! JSON); and the resident memory after 1 min and after 1 h of simulated time with the log on.
//!
//! `cargo bench --bench logging`. Environment:
//! - `BENCH_LOG_REPEATS` (default 9): interleaved off/on runs; the medians are compared (the
//!   machine is shared), the best runs are shown too.
//! - `BENCH_LOG_HOURS` (default 1): simulated hours of the memory run (1 h = 3.6 M steps, about
//!   40 s); 0 skips it.

use cablerobot::log::{LogCompression, LogConfig, LogContext, StateLayout, StepLogger};
#[path = "../tests/mcap_support/state.rs"]
mod state;
use cablerobot::params::{paper_set_point, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::{Outputs, Simulation, Targets};
use state::State;
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Counts heap allocations (the logger should make none per step).
struct Counting;
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const STEP: f64 = 1e-3;
const STEPS: usize = 20_000;

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn out_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/bench-logging");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The FMU's default `log.decimation` (fmi/src/fmi/robot/table.rs): every 20th communication point.
const DEFAULT_DECIMATION: u32 = 20;

fn open(path: &Path, params: &Params, compression: LogCompression) -> StepLogger {
    open_with(path, params, compression, 1)
}

fn open_with(
    path: &Path,
    params: &Params,
    compression: LogCompression,
    decimation: u32,
) -> StepLogger {
    let parameters = vec![(
        "spreader.mass".to_string(),
        params.spreader.mass.to_string(),
    )];
    StepLogger::open(
        &LogConfig {
            enabled: true,
            path: path.to_path_buf(),
            decimation,
            scene_rate: 30.0,
            epoch_ns: 1_735_689_600_000_000_000,
            compression,
        },
        &LogContext {
            instance_name: "bench",
            guid: "{bench}",
            model_description: "<fmiModelDescription/>",
            parameters,
            params,
        },
    )
    .unwrap()
}

/// One run of the scenario; the logger, when given, records every step.
fn run(steps: usize, mut logger: Option<&mut StepLogger>) -> Duration {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(Params::default(), 0.0, &motion.at(0.0), &targets).unwrap();
    let start = Instant::now();
    if let Some(l) = logger.as_deref_mut() {
        l.log_step(sim.outputs()).unwrap();
    }
    for _ in 0..steps {
        black_box(sim.step(STEP, &motion, &targets).unwrap());
        if let Some(l) = logger.as_deref_mut() {
            l.log_step(sim.outputs()).unwrap();
        }
    }
    if let Some(l) = logger {
        l.finish().unwrap();
    }
    start.elapsed()
}

/// The outputs of every step of the scenario (t = 0 included).
fn recorded(steps: usize) -> Vec<Outputs> {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(Params::default(), 0.0, &motion.at(0.0), &targets).unwrap();
    let mut v = vec![*sim.outputs()];
    for _ in 0..steps {
        sim.step(STEP, &motion, &targets).unwrap();
        v.push(*sim.outputs());
    }
    v
}

fn rss_kib() -> (u64, u64) {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let field = |name: &str| {
        status
            .lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse().ok())
            .unwrap_or(0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let dir = out_dir();
    let params = Params::default();
    let path = dir.join("paper-20s.mcap");
    let repeats: usize = env_or("BENCH_LOG_REPEATS", 9).max(1);
    let per_step = |d: Duration| d.as_secs_f64() / STEPS as f64 * 1e6;
    let lz4_path = dir.join("paper-20s-lz4.mcap");
    let dec_path = dir.join("paper-20s-default-rate.mcap");
    let (mut off, mut on, mut lz4) = (Vec::new(), Vec::new(), Vec::new());
    let mut dec = Vec::new();
    // Interleaved off/on/on with LZ4: the machine is shared, so all see the same load.
    for _ in 0..repeats {
        off.push(per_step(run(STEPS, None)));
        let mut logger = open(&path, &params, LogCompression::None);
        on.push(per_step(run(STEPS, Some(&mut logger))));
        let mut logger = open(&lz4_path, &params, LogCompression::Lz4);
        lz4.push(per_step(run(STEPS, Some(&mut logger))));
        let mut logger = open_with(&dec_path, &params, LogCompression::None, DEFAULT_DECIMATION);
        dec.push(per_step(run(STEPS, Some(&mut logger))));
    }
    let best = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let (best_off, best_on, best_lz4) = (best(&off), best(&on), best(&lz4));
    let (med_off, med_on, med_lz4) = (median(&mut off), median(&mut on), median(&mut lz4));
    let (best_dec, med_dec) = (best(&dec), median(&mut dec));
    let bytes_per_step = |p: &Path| std::fs::metadata(p).unwrap().len() as f64 / (STEPS + 1) as f64;
    println!("paper scenario, 20 s at 1 ms ({STEPS} steps), {repeats} interleaved runs each:");
    println!("  log off:        median {med_off:6.2} us/step, best {best_off:6.2}");
    println!(
        "  log on:         median {med_on:6.2} us/step, best {best_on:6.2}  ratio {:.3}x median, {:.3}x best (target <= 1.5x); {:.0} bytes/step",
        med_on / med_off,
        best_on / best_off,
        bytes_per_step(&path)
    );
    println!(
        "  log on, every {DEFAULT_DECIMATION}th step (the default): median {med_dec:6.2} us/step, best {best_dec:6.2}  ratio {:.3}x median, {:.3}x best (target <= 1.25x); {:.0} bytes/step",
        med_dec / med_off,
        best_dec / best_off,
        bytes_per_step(&dec_path)
    );
    println!(
        "  log on, LZ4:    median {med_lz4:6.2} us/step, best {best_lz4:6.2}  ratio {:.3}x median, {:.3}x best; {:.0} bytes/step",
        med_lz4 / med_off,
        best_lz4 / best_off,
        bytes_per_step(&lz4_path)
    );

    // The logger alone: the scenario's steps replayed into it, no simulation in between.
    let outputs = recorded(STEPS);
    let mut alone = Vec::new();
    let mut allocations = 0;
    for _ in 0..repeats {
        let mut logger = open(&path, &params, LogCompression::None);
        let a0 = ALLOCATIONS.load(Ordering::Relaxed);
        let start = Instant::now();
        for o in &outputs {
            logger.log_step(black_box(o)).unwrap();
        }
        let elapsed = start.elapsed();
        allocations = ALLOCATIONS.load(Ordering::Relaxed) - a0;
        logger.finish().unwrap();
        alone.push(per_step(elapsed));
    }
    println!(
        "  logger alone: median {:.2} us/step, best {:.2}; {:.4} heap allocations/step ({allocations} in {} steps)",
        median(&mut alone.clone()),
        best(&alone),
        allocations as f64 / outputs.len() as f64,
        outputs.len()
    );

    // /state encoding: protobuf (written) against JSON, same step.
    let o = &outputs[3000];
    let n = 100_000;
    let mut buf = Vec::with_capacity(4096);
    let layout = StateLayout::default();
    let t = Instant::now();
    for _ in 0..n {
        buf.clear();
        layout.encode(black_box(o), &mut buf);
    }
    let proto_ns = t.elapsed().as_secs_f64() / n as f64 * 1e9;
    let proto_len = buf.len();
    let t = Instant::now();
    for _ in 0..n / 10 {
        buf.clear();
        serde_json::to_writer(&mut buf, black_box(&State::from_outputs(o))).unwrap();
    }
    let json_ns = t.elapsed().as_secs_f64() / (n / 10) as f64 * 1e9;
    let json_len = buf.len();
    println!("/state encoding of one step (t = 3 s):");
    println!("  protobuf: {proto_len:5} bytes, {proto_ns:7.0} ns (chosen)");
    println!("  JSON:     {json_len:5} bytes, {json_ns:7.0} ns");

    drop(outputs);

    // Memory: 1 h of simulated time with the log on, RSS at 1 min and at the end.
    let hours: f64 = env_or("BENCH_LOG_HOURS", 1.0);
    if hours <= 0.0 {
        return;
    }
    let total = (hours * 3600.0 / STEP).round() as u64;
    let path = dir.join("memory.mcap");
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut logger = open(&path, &params, LogCompression::None);
    let mut sim = Simulation::new(Params::default(), 0.0, &motion.at(0.0), &targets).unwrap();
    logger.log_step(sim.outputs()).unwrap();
    let start = Instant::now();
    let mut at_minute = rss_kib();
    for k in 1..=total {
        sim.step(STEP, &motion, &targets).unwrap();
        logger.log_step(sim.outputs()).unwrap();
        if k == 60_000 {
            at_minute = rss_kib();
        }
    }
    let before_finish = rss_kib();
    logger.finish().unwrap();
    let bytes = std::fs::metadata(&path).unwrap().len();
    println!(
        "memory, log on: RSS after 1 min simulated {} KiB; after {hours} h simulated {} KiB (peak {} KiB); {bytes} bytes written ({:.0} bytes/step) in {:.0} s",
        at_minute.0,
        before_finish.0,
        before_finish.1,
        bytes as f64 / (total + 1) as f64,
        start.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_file(&path);
}
