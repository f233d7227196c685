//! The step log as an FMI host gets it: these tests load the built shared library
//! (libcablerobot.so of the test's profile, see tests/ffi_api) with libloading, run the robot
//! FMU through the FMI 2.0 C functions with `log.*` set, and read the MCAP file back with the
//! Rust mcap reader. `the_fmu_log_reads_back` leaves its file at
//! target/tmp/fmu-log/robot.mcap for the Node check (tests/node/check.mjs).

#![allow(clippy::missing_safety_doc)]

use crate::mcap_support::state;
use cablerobot::fmi::model::Model;
use cablerobot::fmi::robot::CableRobot;
use cablerobot::log::{FLUSH_INTERVAL, METADATA_NAME};
use state::State;
use std::ffi::c_int;
use std::path::{Path, PathBuf};

use crate::common;
use common::*;

const H: f64 = 1e-3;
/// 2025-01-01T00:00:00Z in Unix seconds (the `log.epoch` the tests set).
const EPOCH_S: f64 = 1_735_689_600.0;
const EPOCH_NS: u64 = 1_735_689_600_000_000_000;
/// Set in the SIGKILL child: run the FMU until killed.
const CHILD_ENV: &str = "FMU_LOG_CHILD";

fn dir() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/tmp/fmu-log");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The robot, instantiated with `loggingOn` true.
fn open(name: &str) -> Fmu {
    Fmu::instantiate(Kind::Robot, name, 1, &guid(), true, true)
        .unwrap_or_else(|m| panic!("instantiate: {m:?}"))
}

/// Setup and initialization at t = 0 with the log settings made by `log`; returns the status
/// of fmi2ExitInitializationMode.
fn init(f: &Fmu, log: impl Fn(&Fmu)) -> c_int {
    unsafe {
        assert_eq!((api().fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        log(f);
        assert_eq!((api().fmi2EnterInitializationMode)(f.c), OK);
        assert_eq!(f.set_heave(0.0), OK);
        (api().fmi2ExitInitializationMode)(f.c)
    }
}

/// Steps k0+1..=k0+n of 1 ms with the heave as the rotator inputs; returns the tensions after
/// each and the statuses.
fn steps(f: &Fmu, k0: usize, n: usize) -> (Vec<Vec<f64>>, Vec<c_int>) {
    let (mut tensions, mut statuses) = (Vec::new(), Vec::new());
    for k in k0..k0 + n {
        let t = k as f64 * H;
        assert_eq!(f.set_heave(t), OK);
        statuses.push(f.do_step(t, H));
        tensions.push(f.tensions());
    }
    (tensions, statuses)
}

fn set_log(f: &Fmu, path: &Path, decimation: c_int) {
    assert_eq!(f.set_bool("log.enabled", true), OK);
    assert_eq!(f.set_string("log.path", path.to_str().unwrap()), OK);
    assert_eq!(f.set_int("log.decimation", decimation), OK);
    assert_eq!(f.set_real(&["log.scene_rate"], &[30.0]), OK);
    assert_eq!(f.set_real(&["log.epoch"], &[EPOCH_S]), OK);
}

struct Read {
    /// (topic, schema, log_time, data) in file order.
    msgs: Vec<(String, String, u64, Vec<u8>)>,
}

fn read(bytes: &[u8]) -> Read {
    let msgs = mcap::MessageStream::new(bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            (
                m.channel.topic.clone(),
                m.channel.schema.as_ref().unwrap().name.clone(),
                m.log_time,
                m.data.into_owned(),
            )
        })
        .collect();
    Read { msgs }
}

impl Read {
    fn states(&self) -> Vec<(u64, State)> {
        self.msgs
            .iter()
            .filter(|m| m.0 == "/state")
            .map(|m| {
                (
                    m.2,
                    <State as prost::Message>::decode(m.3.as_slice()).unwrap(),
                )
            })
            .collect()
    }
    fn count(&self, topic: &str) -> usize {
        self.msgs.iter().filter(|m| m.0 == topic).count()
    }
}

fn metadata(bytes: &[u8]) -> std::collections::BTreeMap<String, String> {
    let summary = mcap::Summary::read(bytes).unwrap().expect("a summary");
    let i = summary
        .metadata_indexes
        .iter()
        .find(|i| i.name == METADATA_NAME)
        .expect("the parameter metadata");
    mcap::read::metadata(bytes, i).unwrap().metadata
}

#[test]
fn the_fmu_log_reads_back() {
    let path = dir().join("robot.mcap");
    let _ = std::fs::remove_file(&path);
    let mut f = open("robot");
    assert_eq!(init(&f, |f| set_log(f, &path, 2)), OK, "{:?}", f.messages());
    let mut tensions = vec![f.tensions()];
    let n = 2999;
    let (after, statuses) = steps(&f, 0, n);
    tensions.extend(after);
    assert!(statuses.iter().all(|&s| s == OK));
    assert_eq!(f.terminate(), OK);
    let bytes = std::fs::read(&path).unwrap();
    // Finished at fmi2Terminate: indexed, with statistics.
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("indexed after fmi2Terminate");
    assert!(!summary.chunk_indexes.is_empty());
    f.free();
    assert_eq!(
        std::fs::read(&path).unwrap(),
        bytes,
        "fmi2FreeInstance left the file alone"
    );

    let r = read(&bytes);
    // Calls 0 (initialization) .. 2999 (steps), every 2nd logged.
    let states = r.states();
    assert_eq!(states.len(), (n + 1).div_ceil(2));
    for (topic, schema) in [
        ("/state", "cablerobot.State"),
        ("/tf", "foxglove.FrameTransforms"),
        ("/scene", "foxglove.SceneUpdate"),
        ("/log", "foxglove.Log"),
    ] {
        assert!(
            r.msgs
                .iter()
                .filter(|m| m.0 == topic)
                .all(|m| m.1 == schema),
            "{topic}: {schema}"
        );
    }
    // Scenes at 30 Hz over 3 s of logged steps (every 2 ms): 90 + the first.
    let scenes = r.count("/scene");
    assert!((89..=91).contains(&scenes), "{scenes} scenes");
    assert_eq!(r.count("/tf"), scenes);
    assert!(
        r.count("/log") >= 1,
        "the 'step log opened' message is in /log"
    );
    let stats = summary.stats.as_ref().unwrap();
    assert_eq!(stats.message_count as usize, r.msgs.len());

    let mut last = 0;
    for (k, (log_time, s)) in states.iter().enumerate() {
        assert!(*log_time > last, "log times increase");
        last = *log_time;
        assert_eq!(*log_time, EPOCH_NS + (s.time * 1e9).round() as u64);
        assert!(
            (s.time - 2.0 * k as f64 * H).abs() < 1e-9,
            "state {k} at t = {}",
            s.time
        );
        let want = &tensions[2 * k];
        for (c, (got, want)) in s.tension.iter().zip(want).enumerate() {
            assert_eq!(got.to_bits(), want.to_bits(), "state {k} cable {}", c + 1);
        }
    }

    let meta = metadata(&bytes);
    assert_eq!(meta["guid"], CableRobot::info().guid);
    assert_eq!(meta["crate_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(meta["instance_name"], "robot");
    assert_eq!(meta["log.decimation"], "2");
    assert_eq!(meta["log.path"], path.to_str().unwrap());
    for name in [
        "spreader.mass",
        "effector.mass",
        "cable.tension_max",
        "log.scene_rate",
    ] {
        assert!(meta.contains_key(name), "metadata has {name}");
    }
    let att = summary
        .attachment_indexes
        .iter()
        .find(|a| a.name == "modelDescription.xml")
        .expect("modelDescription.xml attached");
    let a = mcap::read::attachment(&bytes, att).unwrap();
    assert!(String::from_utf8_lossy(&a.data).contains(&CableRobot::info().guid));
}

#[test]
fn an_unwritable_log_path_warns_and_the_simulation_goes_on() {
    for path in ["/nonexistent-dir/robot.mcap", "/proc/robot.mcap"] {
        let f = open("unwritable");
        let status = init(&f, |f| set_log(f, Path::new(path), 1));
        assert_eq!(status, WARNING, "the call that sent the warning says so");
        let warnings: Vec<_> = f
            .messages()
            .into_iter()
            .filter(|m| m.0 == WARNING)
            .collect();
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(
            warnings[0].2.contains(path),
            "the warning names {path}: {}",
            warnings[0].2
        );
        let (tensions, statuses) = steps(&f, 0, 200);
        assert!(statuses.iter().all(|&s| s == OK), "{statuses:?}");
        assert!(tensions
            .iter()
            .flatten()
            .all(|t| t.is_finite() && *t >= 0.0));
        assert_eq!(f.terminate(), OK);
        assert!(!Path::new(path).exists());
    }
}

#[test]
fn reset_and_a_new_initialization_write_a_new_log_beside_the_first() {
    let path = dir().join("reset.mcap");
    let second_path = dir().join("reset-1.mcap");
    let _ = std::fs::remove_file(&path);
    let _ = std::fs::remove_file(&second_path);
    let f = open("reset");
    assert_eq!(init(&f, |f| set_log(f, &path, 1)), OK);
    assert_eq!(
        f.get_string("log.path"),
        path.to_str().unwrap(),
        "the file used"
    );
    steps(&f, 0, 1500);
    assert_eq!(unsafe { (api().fmi2Reset)(f.c) }, OK);
    // fmi2Reset finished the first file.
    let first = std::fs::read(&path).unwrap();
    assert!(mcap::Summary::read(&first).unwrap().is_some());
    assert_eq!(read(&first).count("/state"), 1501);
    // Reset restores the defaults: set the log again, run a shorter second run. The first
    // file exists, so the second goes to reset-1.mcap, with an information message (fmi2OK)
    // naming both.
    assert_eq!(init(&f, |f| set_log(f, &path, 1)), OK);
    let msgs = f.messages();
    assert!(msgs.iter().all(|m| m.0 != WARNING), "{msgs:?}");
    let opened: Vec<_> = msgs
        .iter()
        .filter(|m| m.2.contains("reset-1.mcap"))
        .collect();
    assert!(
        opened.len() == 1
            && opened[0].0 == OK
            && opened[0].1 == "logEvents"
            && opened[0].2.contains("reset.mcap exists"),
        "{opened:?}"
    );
    assert_eq!(f.get_string("log.path"), second_path.to_str().unwrap());
    let (tensions, _) = steps(&f, 0, 300);
    assert_eq!(f.terminate(), OK);
    assert_eq!(
        std::fs::read(&path).unwrap(),
        first,
        "the first log is left alone"
    );
    let second = std::fs::read(&second_path).unwrap();
    let r = read(&second);
    let states = r.states();
    assert_eq!(states.len(), 301);
    assert_eq!(states[0].1.time, 0.0);
    assert_eq!(
        states[300].1.tension[0].to_bits(),
        tensions[299][0].to_bits()
    );
    assert!(mcap::Summary::read(&second).unwrap().is_some());
}

/// The SIGKILL child: the FMU with the default log path (cwd/<instanceName>.mcap) stepping
/// until killed, printing "t <time>" every 10 steps.
#[test]
#[ignore = "a child process: run by a_killed_host_leaves_a_log_readable_up_to_the_last_flush, skipped by make test-rust"]
fn child() {
    assert!(
        std::env::var_os(CHILD_ENV).is_some(),
        "a child process, not a test: a_killed_host_leaves_a_log_readable_up_to_the_last_flush runs it with {CHILD_ENV} set (`make test-rust` skips it)"
    );
    let f = open("killed");
    assert_eq!(
        init(&f, |f| {
            assert_eq!(f.set_real(&["log.epoch"], &[EPOCH_S]), OK);
        }),
        OK
    );
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let mut k = 0;
    loop {
        steps(&f, k, 10);
        k += 10;
        writeln!(out, "t {}", k as f64 * H).unwrap();
        out.flush().unwrap();
    }
}

#[test]
fn a_killed_host_leaves_a_log_readable_up_to_the_last_flush() {
    use std::io::{BufRead, BufReader};
    api(); // build the library before the child loads it
    let cwd = dir().join("child");
    std::fs::create_dir_all(&cwd).unwrap();
    let path = cwd.join("killed.mcap");
    let _ = std::fs::remove_file(&path);
    let mut child = std::process::Command::new(std::env::current_exe().unwrap())
        .args([&common::test_path(module_path!(), "child")])
        .args(["--exact", "--ignored", "--nocapture", "--quiet"])
        .env(CHILD_ENV, "1")
        .current_dir(&cwd)
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let kill_at = 2.5 * FLUSH_INTERVAL;
    let mut reported = 0.0;
    for line in BufReader::new(child.stdout.take().unwrap()).lines() {
        if let Some(t) = line.unwrap().strip_prefix("t ") {
            reported = t.parse().unwrap();
            if reported >= kill_at {
                break;
            }
        }
    }
    child.kill().unwrap(); // SIGKILL
    assert!(!child.wait().unwrap().success());
    assert!(reported >= kill_at, "the child reported t = {reported}");
    // The empty log.path put the file in the child's working directory.
    let bytes = std::fs::read(&path).expect("cwd/<instanceName>.mcap");
    let mut last = f64::NAN;
    let mut n = 0;
    for m in
        mcap::MessageStream::new_with_options(&bytes, mcap::read::Options::IgnoreEndMagic.into())
            .unwrap()
    {
        match m {
            Ok(m) if m.channel.topic == "/state" => {
                let s = <State as prost::Message>::decode(m.data.as_ref()).unwrap();
                assert_eq!(m.log_time, EPOCH_NS + (s.time * 1e9).round() as u64);
                last = s.time;
                n += 1;
            }
            Ok(_) => {}
            Err(_) => break,
        }
    }
    println!("killed at t = {reported} s; {n} /state messages up to t = {last} s readable");
    assert!(
        last >= reported - FLUSH_INTERVAL - 0.02,
        "lost more than {FLUSH_INTERVAL} s: last readable t = {last}, reported t = {reported}"
    );
    let fixed = cwd.join("killed.recovered.mcap");
    let report = cablerobot::log::recover(&path, &fixed).unwrap();
    assert_eq!(report.metadata, 1);
    let out = std::fs::read(&fixed).unwrap();
    let summary = mcap::Summary::read(&out).unwrap().expect("an indexed file");
    let stats = summary.stats.unwrap();
    let id = summary
        .channels
        .values()
        .find(|c| c.topic == "/state")
        .unwrap()
        .id;
    assert_eq!(stats.channel_message_counts[&id], n);
    assert_eq!(metadata(&out)["instance_name"], "killed");
}

#[test]
fn log_compression_one_writes_lz4_chunks_that_read_back() {
    let path = dir().join("lz4.mcap");
    let _ = std::fs::remove_file(&path);
    let f = open("lz4");
    assert_eq!(
        init(&f, |f| {
            set_log(f, &path, 1);
            assert_eq!(f.set_int("log.compression", 1), OK);
        }),
        OK
    );
    let (tensions, _) = steps(&f, 0, 500);
    assert_eq!(f.terminate(), OK);
    let bytes = std::fs::read(&path).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary");
    assert!(!summary.chunk_indexes.is_empty());
    assert!(summary.chunk_indexes.iter().all(|c| c.compression == "lz4"));
    let states = read(&bytes).states();
    assert_eq!(states.len(), 501);
    assert_eq!(
        states[500].1.tension[3].to_bits(),
        tensions[499][3].to_bits()
    );
    // out of range: refused by name
    let g = open("lz4-bad");
    unsafe { assert_eq!((api().fmi2SetupExperiment)(g.c, 0, 0.0, 0.0, 0, 0.0), OK) };
    let vr = vr("log.compression");
    let v: c_int = 7;
    assert_eq!(unsafe { (api().fmi2SetInteger)(g.c, &vr, 1, &v) }, ERROR);
}

/// The file of a log written with `log.path` = `dir/` (a directory) by an instance named
/// `name`: the path reported by `log.path` after initialization, and the warnings sent.
/// A run of `n` steps logging into `dir` (fmi2ExitInitializationMode returns fmi2OK, also when
/// the name is taken); returns the file used and every message of the instance.
fn log_in_dir(dir: &Path, name: &str, n: usize) -> (PathBuf, Vec<Msg>) {
    let f = open(name);
    let status = init(&f, |f| {
        assert_eq!(f.set_bool("log.enabled", true), OK);
        assert_eq!(f.set_string("log.path", &format!("{}/", dir.display())), OK);
        assert_eq!(f.set_real(&["log.epoch"], &[EPOCH_S]), OK);
    });
    assert_eq!(status, OK, "{:?}", f.messages());
    let used = PathBuf::from(f.get_string("log.path"));
    let (_, statuses) = steps(&f, 0, n);
    assert!(statuses.iter().all(|&s| s == OK), "{statuses:?}");
    assert_eq!(f.terminate(), OK);
    (used, f.messages())
}

/// A finished log: its /state messages, read back.
fn states_of(path: &Path) -> usize {
    let bytes = std::fs::read(path).unwrap();
    assert!(
        mcap::Summary::read(&bytes).unwrap().is_some(),
        "{path:?} is indexed"
    );
    read(&bytes).states().len()
}

#[test]
fn instance_names_become_one_safe_file_name_in_the_log_directory() {
    let d = dir().join("names");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let fmu_path = format!("{}/lib/TwoStageCableRobot.fmu", d.display());
    for (name, file) in [
        ("../escaped", "escaped.mcap"),
        ("/tmp/absolute", "absolute.mcap"),
        ("Robot 1: \"a*b?\"", "Robot 1_ _a_b__.mcap"),
        (fmu_path.as_str(), "TwoStageCableRobot.mcap"),
        ("C:\\models\\con", "_con.mcap"),
        ("..", "instance.mcap"),
    ] {
        let (used, msgs) = log_in_dir(&d, name, 20);
        assert_eq!(used, d.join(file), "{name:?}");
        assert!(msgs.iter().all(|m| m.0 != WARNING), "{name:?}: {msgs:?}");
        assert_eq!(
            states_of(&used),
            2,
            "{name:?}: points 0 and 20 (decimation 20)"
        );
    }
    let mut files: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(files.len(), 6, "nothing written elsewhere: {files:?}");
    assert!(!d.join("../escaped.mcap").exists());
    assert!(!Path::new("/tmp/absolute.mcap").exists());
}

#[test]
fn an_existing_log_is_never_opened_over() {
    let d = dir().join("collide");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let mine = d.join("run.mcap");
    std::fs::write(&mine, b"somebody else's file").unwrap();
    let (first, w1) = log_in_dir(&d, "run", 100);
    let (second, w2) = log_in_dir(&d, "run", 100);
    assert_eq!(std::fs::read(&mine).unwrap(), b"somebody else's file");
    assert_eq!(first, d.join("run-1.mcap"));
    assert_eq!(second, d.join("run-2.mcap"));
    // a taken name is information, not a warning: fmi2ExitInitializationMode returned fmi2OK
    // (log_in_dir) and logEvents names the file used and the one left alone
    for (msgs, used) in [(&w1, &first), (&w2, &second)] {
        assert!(msgs.iter().all(|m| m.0 != WARNING), "{msgs:?}");
        let opened: Vec<_> = msgs
            .iter()
            .filter(|m| m.2.starts_with("step log opened"))
            .collect();
        assert_eq!(opened.len(), 1, "{msgs:?}");
        assert!(
            opened[0].0 == OK
                && opened[0].1 == "logEvents"
                && opened[0].2.contains(used.to_str().unwrap())
                && opened[0].2.contains("run.mcap exists"),
            "the message names the file used and the one left alone: {opened:?}"
        );
        assert_eq!(states_of(used), 6);
    }
}

/// The child of the two-process test: writes a log of `n` steps into the directory
/// $FMU_LOG_SAME_NAME with the instance name "sweep", prints the file it used.
#[test]
#[ignore = "a child process: run by two_processes_with_one_instance_name_write_two_valid_logs, skipped by make test-rust"]
fn same_name_child() {
    let Some(d) = std::env::var_os("FMU_LOG_SAME_NAME") else {
        panic!("a child process, not a test: two_processes_with_one_instance_name_write_two_valid_logs runs it with FMU_LOG_SAME_NAME set (`make test-rust` skips it)");
    };
    let (used, _) = log_in_dir(Path::new(&d), "sweep", 2000);
    println!("used {}", used.display());
}

#[test]
fn two_processes_with_one_instance_name_write_two_valid_logs() {
    api(); // build the library before the children load it
    let d = dir().join("sweep");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let spawn = || {
        std::process::Command::new(std::env::current_exe().unwrap())
            .arg(common::test_path(module_path!(), "same_name_child"))
            .args(["--exact", "--ignored", "--nocapture", "--quiet"])
            .env("FMU_LOG_SAME_NAME", &d)
            .stdout(std::process::Stdio::piped())
            .spawn()
            .unwrap()
    };
    let (a, b) = (spawn(), spawn());
    let mut used = Vec::new();
    for c in [a, b] {
        let out = c.wait_with_output().unwrap();
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout).into_owned();
        let line = text
            .lines()
            .find_map(|l| l.strip_prefix("used "))
            .expect("a path");
        used.push(PathBuf::from(line));
    }
    assert_ne!(used[0], used[1], "two distinct files");
    let mut names: Vec<_> = used
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["sweep-1.mcap", "sweep.mcap"]);
    for p in &used {
        // both complete and valid: every chunk's CRC checked by the reader, 2000 steps at the
        // default decimation of 20
        assert_eq!(states_of(p), 101, "{p:?}");
    }
}

#[test]
fn the_default_log_of_a_1_ms_run_stays_under_500_mb_per_simulated_hour() {
    let d = dir().join("default-size");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    // Every default but the directory; the growth between a 2 s and a 6 s run of 1 ms steps
    // (the fixed part, metadata and the attached modelDescription.xml, drops out).
    let (short, _) = log_in_dir(&d, "short", 2000);
    let (long, _) = log_in_dir(&d, "long", 6000);
    let size = |p: &Path| std::fs::metadata(p).unwrap().len() as f64;
    let per_hour = (size(&long) - size(&short)) * 3600.0 / 4.0;
    println!(
        "default log: {} + {:.0} MB per simulated hour",
        size(&short) - (size(&long) - size(&short)) / 2.0,
        per_hour / 1e6
    );
    assert!(per_hour < 500e6, "{:.0} MB/h", per_hour / 1e6);
    // the full rate is one parameter away: log.decimation = 1
    let f = open("full");
    let path = d.join("full.mcap");
    assert_eq!(init(&f, |f| set_log(f, &path, 1)), OK);
    steps(&f, 0, 100);
    assert_eq!(f.terminate(), OK);
    assert_eq!(states_of(&path), 101);
}
