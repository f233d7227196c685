//! The step logger's cost (issue 4): the paper's scenario (20 s at 1 ms steps) with logging
//! every step against logging off; bytes per step; the /state encoding measured both ways
//! (protobuf, as written, against JSON); and the resident memory after 1 min and 1 h of
//! simulated time with the log on.
//!
//! `cargo bench --bench logging` (BENCH_LOG_HOURS=0.1 shortens the memory run).

use cablerobot::log::{LogConfig, LogContext, State, StepLogger};
use cablerobot::params::{paper_set_point, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::{Simulation, Targets};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const STEP: f64 = 1e-3;
const STEPS: usize = 20_000;

fn out_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/bench-logging");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn open(path: &Path, params: &Params) -> StepLogger {
    let parameters = vec![(
        "spreader.mass".to_string(),
        params.spreader.mass.to_string(),
    )];
    StepLogger::open(
        &LogConfig {
            enabled: true,
            path: path.to_path_buf(),
            decimation: 1,
            scene_rate: 30.0,
            epoch_ns: 1_735_689_600_000_000_000,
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

fn main() {
    let dir = out_dir();
    let params = Params::default();
    let path = dir.join("paper-20s.mcap");
    let repeats = 5;
    let (mut off, mut on) = (Duration::MAX, Duration::MAX);
    // Interleaved, best of `repeats` each: the machine is shared.
    for _ in 0..repeats {
        off = off.min(run(STEPS, None));
        let mut logger = open(&path, &params);
        on = on.min(run(STEPS, Some(&mut logger)));
    }
    let bytes = std::fs::metadata(&path).unwrap().len();
    let per_step = |d: Duration| d.as_secs_f64() / STEPS as f64 * 1e6;
    println!("paper scenario, 20 s at 1 ms ({STEPS} steps), best of {repeats}:");
    println!(
        "  log off: {:8.3} s  ({:.2} us/step)",
        off.as_secs_f64(),
        per_step(off)
    );
    println!(
        "  log on:  {:8.3} s  ({:.2} us/step)",
        on.as_secs_f64(),
        per_step(on)
    );
    println!(
        "  overhead ratio: {:.3}x (target <= 1.25x)",
        on.as_secs_f64() / off.as_secs_f64()
    );
    println!(
        "  file: {bytes} bytes, {:.0} bytes/step ({} /state messages)",
        bytes as f64 / (STEPS + 1) as f64,
        STEPS + 1
    );

    // /state encoding: protobuf (written) against JSON, same step.
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(Params::default(), 0.0, &motion.at(0.0), &targets).unwrap();
    for _ in 0..3000 {
        sim.step(STEP, &motion, &targets).unwrap();
    }
    let state = State::from_outputs(sim.outputs());
    let n = 200_000;
    let mut buf = Vec::with_capacity(4096);
    let t = Instant::now();
    for _ in 0..n {
        buf.clear();
        prost::Message::encode(black_box(&State::from_outputs(sim.outputs())), &mut buf).unwrap();
    }
    let proto_ns = t.elapsed().as_secs_f64() / n as f64 * 1e9;
    let proto_len = buf.len();
    let t = Instant::now();
    for _ in 0..n {
        buf.clear();
        serde_json::to_writer(&mut buf, black_box(&State::from_outputs(sim.outputs()))).unwrap();
    }
    let json_ns = t.elapsed().as_secs_f64() / n as f64 * 1e9;
    let json_len = buf.len();
    black_box(&state);
    println!("/state encoding of one step (t = 3 s):");
    println!("  protobuf: {proto_len:5} bytes, {proto_ns:7.0} ns (chosen)");
    println!("  JSON:     {json_len:5} bytes, {json_ns:7.0} ns");

    // Memory: 1 h of simulated time with the log on, RSS at 1 min and at 1 h.
    let hours: f64 = std::env::var("BENCH_LOG_HOURS")
        .ok()
        .and_then(|h| h.parse().ok())
        .unwrap_or(1.0);
    let total = (hours * 3600.0 / STEP).round() as u64;
    let path = dir.join("memory.mcap");
    let mut logger = open(&path, &params);
    let mut sim = Simulation::new(Params::default(), 0.0, &motion.at(0.0), &targets).unwrap();
    logger.log_step(sim.outputs()).unwrap();
    let start = Instant::now();
    let mut at_minute = (0, 0);
    for k in 1..=total {
        sim.step(STEP, &motion, &targets).unwrap();
        logger.log_step(sim.outputs()).unwrap();
        if k == 60_000 {
            at_minute = rss_kib();
        }
    }
    logger.finish().unwrap();
    let at_end = rss_kib();
    let bytes = std::fs::metadata(&path).unwrap().len();
    println!(
        "memory, log on: RSS after 1 min simulated {} KiB; after {hours} h simulated {} KiB (peak {} KiB); {bytes} bytes written ({:.0} bytes/step) in {:.0} s",
        at_minute.0,
        at_end.0,
        at_end.1,
        bytes as f64 / (total + 1) as f64,
        start.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_file(&path);
}
