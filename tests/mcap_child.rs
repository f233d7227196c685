//! The step log when the process writing it dies or its disk fills: a child process (this
//! test binary, re-run on its ignored `child` test) drives the core and the logger.

use crate::mcap_support;

use cablerobot::log::{recover, StepLogger, FLUSH_INTERVAL, METADATA_NAME};
use cablerobot::params::{paper_set_point, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::{Simulation, Targets};
use mcap_support::*;
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

/// The child: runs the paper scenario with the logger to $MCAP_CHILD_PATH for
/// $MCAP_CHILD_SECONDS of simulated time (forever when unset), printing "t <time>" to stdout
/// every 10 steps, and "done errors <n> t <time>" at the end.
#[test]
#[ignore = "a child process: run by the other tests of this file, skipped by make test-rust"]
fn child() {
    let Ok(path) = std::env::var("MCAP_CHILD_PATH") else {
        panic!("a child process, not a test: the other tests of this file run it with MCAP_CHILD_PATH set (`make test-rust` skips it)");
    };
    let seconds: f64 = std::env::var("MCAP_CHILD_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(f64::INFINITY);
    let params = Params::default();
    let mut logger = StepLogger::open(
        &config(std::path::Path::new(&path), 1, 30.0),
        &context(&params, parameters(&params)),
    )
    .expect("open");
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
    let mut errors = 0;
    let mut out = std::io::stdout().lock();
    if logger.log_step(sim.outputs()).is_err() {
        errors += 1;
    }
    let mut k = 0u64;
    while sim.time() < seconds - 1e-9 {
        sim.step(1e-3, &motion, &targets).unwrap();
        if let Err(e) = logger.log_step(sim.outputs()) {
            writeln!(out, "error {e}").unwrap();
            errors += 1;
        }
        k += 1;
        if k.is_multiple_of(10) {
            writeln!(out, "t {}", sim.time()).unwrap();
            out.flush().unwrap();
        }
    }
    let finished = logger.finish();
    writeln!(
        out,
        "done errors {errors} t {} finish_ok {}",
        sim.time(),
        finished.is_ok()
    )
    .unwrap();
}

/// The children are started through bash (for `exec` and `ulimit`): a test that needs it fails
/// when bash does not run here, naming what is missing (it checks nothing without it).
fn require_bash(test: &str) {
    let ok = Command::new("bash")
        .args(["-c", "true"])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        ok,
        "{test} needs bash (its child runs under `bash -c`), which does not run here"
    );
}

fn child_command(path: &std::path::Path) -> Command {
    let exe = std::env::current_exe().unwrap();
    let mut cmd = Command::new("bash");
    cmd.arg("-c")
        .arg("exec \"$0\" \"$1\" --exact --ignored --nocapture --quiet")
        .arg(exe)
        .arg(crate::common::test_path(module_path!(), "child"))
        .env("MCAP_CHILD_PATH", path)
        .stdout(Stdio::piped());
    cmd
}

#[test]
fn a_killed_writer_leaves_a_log_readable_up_to_the_last_flush_and_recoverable() {
    require_bash("a_killed_writer_leaves_a_log_readable_up_to_the_last_flush_and_recoverable");
    let path = tmp_path("killed.mcap");
    let _ = std::fs::remove_file(&path);
    let mut child = child_command(&path).spawn().unwrap();
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    let mut reported = 0.0f64;
    // Kill it (SIGKILL) mid-run, between flushes: at 2.5 flush intervals of simulated time.
    let kill_at = 2.5 * FLUSH_INTERVAL;
    for line in lines.by_ref() {
        let line = line.unwrap();
        if let Some(t) = line.strip_prefix("t ") {
            reported = t.parse().unwrap();
            if reported >= kill_at {
                break;
            }
        }
    }
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert!(!status.success(), "the child was killed: {status:?}");
    assert!(reported >= kill_at, "the child reported t = {reported}");

    let bytes = std::fs::read(&path).unwrap();
    assert!(
        mcap::Summary::read(&bytes).is_err() || mcap::Summary::read(&bytes).unwrap().is_none(),
        "a killed writer leaves no summary"
    );
    // Read linearly until the first unreadable record.
    let mut states = Vec::new();
    let mut stopped = false;
    for m in
        mcap::MessageStream::new_with_options(&bytes, mcap::read::Options::IgnoreEndMagic.into())
            .unwrap()
    {
        match m {
            Ok(m) if m.channel.topic == "/state" => {
                states.push(<State as prost::Message>::decode(m.data.as_ref()).unwrap())
            }
            Ok(_) => {}
            Err(_) => {
                stopped = true;
                break;
            }
        }
    }
    let last = states.last().map_or(f64::NAN, |s| s.time);
    println!(
        "killed at reported t = {reported} s; the file holds /state up to t = {last} s ({} messages, {} bytes, cut mid-chunk: {stopped})",
        states.len(),
        bytes.len()
    );
    // What was read is a gap-free prefix of the run, equal to a re-run bit for bit.
    let params = Params::default();
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
    for (k, s) in states.iter().enumerate() {
        if k > 0 {
            sim.step(1e-3, &motion, &targets).unwrap();
        }
        let o = sim.outputs();
        assert_eq!(s.time.to_bits(), o.time.to_bits(), "message {k}");
        for i in 0..12 {
            assert_eq!(
                s.tension[i].to_bits(),
                o.tension[i].to_bits(),
                "message {k} cable {}",
                i + 1
            );
        }
    }
    // The loss is bounded by the flush interval (plus one step).
    assert!(
        last >= reported - FLUSH_INTERVAL - 1.5e-3,
        "lost more than {FLUSH_INTERVAL} s: last readable t = {last}, reported t = {reported}"
    );

    // The recovery pass makes a valid indexed file with the same messages and the metadata.
    let out = tmp_path("killed.recovered.mcap");
    let report = recover(&path, &out).unwrap();
    assert!(report.truncated);
    assert_eq!((report.metadata, report.attachments), (1, 1));
    let fixed = std::fs::read(&out).unwrap();
    let summary = mcap::Summary::read(&fixed)
        .unwrap()
        .expect("an indexed file");
    let stats = summary.stats.as_ref().unwrap();
    assert_eq!(stats.message_count, report.messages);
    let state_channel = summary
        .channels
        .values()
        .find(|c| c.topic == "/state")
        .unwrap()
        .id;
    assert_eq!(
        stats.channel_message_counts[&state_channel],
        states.len() as u64
    );
    assert!(!summary.chunk_indexes.is_empty());
    // The index is usable: read every chunk through it.
    let mut indexed = 0;
    for chunk in &summary.chunk_indexes {
        for m in summary.stream_chunk(&fixed, chunk).unwrap() {
            m.unwrap();
            indexed += 1;
        }
    }
    assert_eq!(indexed, report.messages);
    assert!(read_metadata(&fixed)[METADATA_NAME].contains_key("spreader.mass"));
}

#[test]
fn a_disk_error_mid_run_stops_the_log_and_the_simulation_goes_on() {
    require_bash("a_disk_error_mid_run_stops_the_log_and_the_simulation_goes_on");
    // A file size limit of 256 KiB (bash `ulimit -f`, SIGXFSZ ignored so the write fails
    // with EFBIG instead of killing the child) makes the first chunk's write fail.
    let path = tmp_path("fsize.mcap");
    let _ = std::fs::remove_file(&path);
    let exe = std::env::current_exe().unwrap();
    let output = Command::new("bash")
        .arg("-c")
        .arg(
            "trap '' XFSZ; ulimit -f 256; exec \"$0\" \"$1\" --exact --ignored --nocapture --quiet",
        )
        .arg(exe)
        .arg(crate::common::test_path(module_path!(), "child"))
        .env("MCAP_CHILD_PATH", &path)
        .env("MCAP_CHILD_SECONDS", "3")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "child failed: {:?}\n{}",
        output.status,
        String::from_utf8_lossy(&output.stderr)
    );
    let errors: Vec<&str> = stdout.lines().filter(|l| l.starts_with("error ")).collect();
    assert_eq!(
        errors.len(),
        1,
        "one error reported, then the log is off: {errors:?}"
    );
    assert!(
        errors[0].contains("fsize.mcap"),
        "the error names the file: {}",
        errors[0]
    );
    let done = stdout
        .lines()
        .find(|l| l.starts_with("done "))
        .expect("the child finished");
    let words: Vec<&str> = done.split_whitespace().collect();
    assert_eq!(words[2], "1", "{done}");
    let t: f64 = words[4].parse().unwrap();
    assert!(
        (t - 3.0).abs() < 1e-6,
        "the simulation ran on to 3 s: {done}"
    );
    assert!(done.ends_with("finish_ok true"), "{done}");
    assert!(std::fs::metadata(&path).unwrap().len() <= 256 * 1024);
}
