//! The step log read back with the Rust `mcap` reader: topics, schemas, counts, times, values
//! and metadata of the paper's scenario, as the FMU's step logger writes them.

use crate::mcap_support;

use cablerobot::log::{
    recover, LogError, LogLevel, StepLogger, METADATA_NAME, MODEL_DESCRIPTION_ATTACHMENT,
    STATE_SCHEMA_NAME,
};
use cablerobot::params::Params;
use mcap_support::*;
use prost::Message;

#[test]
fn two_seconds_of_the_paper_scenario_read_back_exactly() {
    let path = tmp_path("paper-2s.mcap");
    let params = Params::default();
    let mut logger = StepLogger::open(
        &config(&path, 1, 30.0),
        &context(&params, parameters(&params)),
    )
    .unwrap();
    let outputs = run_paper(&mut logger, 2000);
    logger
        .log_message(
            1.5,
            LogLevel::Warning,
            "logStatusWarning",
            "a warning at 1.5 s",
        )
        .unwrap();
    logger.finish().unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let msgs = read_messages(&bytes);
    let topics = by_topic(&msgs);

    // Counts: /state at every call, /tf and /scene at 30 Hz over 2 s (t = 0, 1/30, ..., 2).
    assert_eq!(topics["/state"].len(), 2001);
    assert_eq!(topics["/tf"].len(), 61);
    assert_eq!(topics["/scene"].len(), 61);
    assert_eq!(topics["/log"].len(), 1);
    assert_eq!(topics.len(), 4, "topics {:?}", topics.keys());

    // Schemas and encodings.
    for (topic, schema) in [
        ("/state", STATE_SCHEMA_NAME),
        ("/tf", "foxglove.FrameTransforms"),
        ("/scene", "foxglove.SceneUpdate"),
        ("/log", "foxglove.Log"),
    ] {
        for m in &topics[topic] {
            assert_eq!(m.schema, schema, "{topic}");
            assert_eq!(m.encoding, "protobuf", "{topic}");
        }
    }

    // Log times: epoch + simulation time, strictly increasing per topic, never 0.
    for (topic, ms) in &topics {
        for w in ms.windows(2) {
            assert!(
                w[1].log_time > w[0].log_time,
                "{topic}: {} then {}",
                w[0].log_time,
                w[1].log_time
            );
            assert_eq!(w[1].sequence, w[0].sequence + 1, "{topic}");
        }
        for m in ms {
            assert_eq!(m.publish_time, m.log_time);
            assert!(m.log_time >= EPOCH_NS);
        }
    }
    for (m, o) in topics["/state"].iter().zip(&outputs) {
        assert_eq!(
            m.log_time,
            EPOCH_NS + (o.time * 1e9).round() as u64,
            "t = {}",
            o.time
        );
        let s = State::decode(m.data.as_slice()).unwrap();
        assert_eq!(s.time.to_bits(), o.time.to_bits());
        assert_eq!(s.tension.len(), 12);
        for i in 0..12 {
            assert_eq!(
                s.tension[i].to_bits(),
                o.tension[i].to_bits(),
                "cable {} at t = {}",
                i + 1,
                o.time
            );
            assert_eq!(s.tension_cmd[i].to_bits(), o.tension_cmd[i].to_bits());
            assert_eq!(s.length[i].to_bits(), o.length[i].to_bits());
            assert_eq!(s.slack[i], o.slack[i]);
        }
        let e = s.effector.unwrap();
        assert_eq!(e.z, o.x[8]);
        assert_eq!(s.rotator.unwrap().down, o.rotator.position.z);
        assert_eq!(s.rotator_force.unwrap().down, o.rotator_force.z);
    }
    assert_eq!(
        topics["/log"][0].log_time,
        EPOCH_NS + 1_500_000_000,
        "the /log message sits at epoch + 1.5 s"
    );
    let log = foxglove::messages::Log::decode(topics["/log"][0].data.as_slice()).unwrap();
    assert_eq!(log.message, "a warning at 1.5 s");
    assert_eq!(log.name, "logStatusWarning");
    assert_eq!(log.level, foxglove::messages::log::Level::Warning as i32);

    // The transforms' timestamps equal the log time, and the chain is map-world-rotator-spreader-effector.
    for m in &topics["/tf"] {
        let tf = foxglove::messages::FrameTransforms::decode(m.data.as_slice()).unwrap();
        let chain: Vec<(String, String)> = tf
            .transforms
            .iter()
            .map(|t| (t.parent_frame_id.clone(), t.child_frame_id.clone()))
            .collect();
        let expect = [
            ("map", "world"),
            ("world", "rotator"),
            ("rotator", "spreader"),
            ("spreader", "effector"),
        ];
        assert_eq!(chain.len(), expect.len());
        for (c, e) in chain.iter().zip(expect) {
            assert_eq!((c.0.as_str(), c.1.as_str()), e);
        }
        for t in &tf.transforms {
            assert_eq!(t.timestamp.unwrap().total_nanos(), m.log_time);
        }
    }

    // Metadata: every parameter, the GUID, the crate version, the instance name.
    let meta = read_metadata(&bytes);
    let record = &meta[METADATA_NAME];
    for (name, value) in parameters(&params) {
        assert_eq!(record.get(&name), Some(&value), "parameter {name}");
    }
    assert_eq!(record["guid"], "{0b7a6a4e-test-guid}");
    assert_eq!(record["crate_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(record["instance_name"], "robot1");

    // The modelDescription.xml attachment.
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    assert_eq!(summary.attachment_indexes.len(), 1);
    let a = mcap::read::attachment(&bytes, &summary.attachment_indexes[0]).unwrap();
    assert_eq!(a.name, MODEL_DESCRIPTION_ATTACHMENT);
    assert_eq!(a.media_type, "application/xml");
    assert_eq!(a.data.as_ref(), MODEL_DESCRIPTION.as_bytes());
    let stats = summary.stats.unwrap();
    assert_eq!(stats.message_count, msgs.len() as u64);
    assert!(
        stats.chunk_count >= 2,
        "chunks flushed every simulated second: {}",
        stats.chunk_count
    );
}

#[test]
fn decimation_and_scene_rate_set_the_counts() {
    for (decimation, rate) in [(3u32, 30.0), (10, 7.0), (1, 0.0), (250, 30.0)] {
        let path = tmp_path(&format!("decimation-{decimation}-{rate}.mcap"));
        let params = Params::default();
        let mut logger = StepLogger::open(
            &config(&path, decimation, rate),
            &context(&params, parameters(&params)),
        )
        .unwrap();
        let outputs = run_paper(&mut logger, 1000);
        logger.finish().unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let msgs = read_messages(&bytes);
        let topics = by_topic(&msgs);
        let logged: Vec<_> = outputs.iter().step_by(decimation as usize).collect();
        let states = &topics["/state"];
        assert_eq!(
            states.len(),
            1001usize.div_ceil(decimation as usize),
            "decimation {decimation}"
        );
        for (m, o) in states.iter().zip(&logged) {
            let s = State::decode(m.data.as_slice()).unwrap();
            assert_eq!(
                s.time.to_bits(),
                o.time.to_bits(),
                "decimation {decimation}"
            );
        }
        let times: Vec<f64> = logged.iter().map(|o| o.time).collect();
        let scenes = expected_scenes(&times, rate);
        let n = |t: &str| topics.get(t).map_or(0, |v| v.len());
        assert_eq!(n("/scene"), scenes, "decimation {decimation}, {rate} Hz");
        assert_eq!(n("/tf"), scenes, "decimation {decimation}, {rate} Hz");
        if rate == 0.0 {
            assert_eq!(scenes, 0);
        }
        if decimation == 250 {
            // Logged steps at 0, 0.25, ..., 1 s: every one is later than the next 1/30 s mark.
            assert_eq!(scenes, 5);
        }
    }
}

#[test]
fn the_state_schema_in_the_file_decodes_the_messages_by_field_name() {
    let path = tmp_path("reflect.mcap");
    let params = Params::default();
    let mut logger = StepLogger::open(&config(&path, 1, 30.0), &context(&params, vec![])).unwrap();
    let outputs = run_paper(&mut logger, 50);
    logger.finish().unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    let schema = summary
        .schemas
        .values()
        .find(|s| s.name == STATE_SCHEMA_NAME)
        .unwrap();
    assert_eq!(schema.encoding, "protobuf");
    let pool = prost_reflect::DescriptorPool::decode(schema.data.as_ref()).unwrap();
    let desc = pool.get_message_by_name(STATE_SCHEMA_NAME).unwrap();
    let msgs = read_messages(&bytes);
    let states: Vec<_> = msgs.iter().filter(|m| m.topic == "/state").collect();
    let o = &outputs[50];
    let m = prost_reflect::DynamicMessage::decode(desc, states[50].data.as_slice()).unwrap();
    let tension = m.get_field_by_name("tension").unwrap();
    let list = tension.as_list().unwrap();
    assert_eq!(list.len(), 12);
    for (i, v) in list.iter().enumerate() {
        assert_eq!(
            v.as_f64().unwrap().to_bits(),
            o.tension[i].to_bits(),
            "tension[{i}]"
        );
    }
    let get = |path: &[&str]| -> f64 {
        let mut msg = m.clone();
        for p in &path[..path.len() - 1] {
            msg = msg
                .get_field_by_name(p)
                .unwrap()
                .as_message()
                .unwrap()
                .clone();
        }
        msg.get_field_by_name(path[path.len() - 1])
            .unwrap()
            .as_f64()
            .unwrap()
    };
    assert_eq!(get(&["time"]), o.time);
    assert_eq!(get(&["spreader", "z"]), o.x[2]);
    assert_eq!(get(&["effector", "v_z"]), o.x_dot[8]);
    assert_eq!(get(&["rotator", "down"]), o.rotator.position.z);
    assert_eq!(get(&["rotator", "v_down"]), o.rotator.velocity.z);
    assert_eq!(get(&["rotator", "a_down"]), o.rotator.acceleration.z);
    assert_eq!(get(&["target_effector", "z"]), o.target.x[8]);
    assert_eq!(get(&["rotator_force", "down"]), o.rotator_force.z);
    assert_eq!(get(&["rotator_moment", "north"]), o.rotator_moment.x);
    assert_eq!(get(&["effector_ned", "down"]), o.effector_ned.z);
    assert_eq!(get(&["error_norm"]), o.error_norm());
    let error = m.get_field_by_name("error").unwrap();
    assert_eq!(error.as_list().unwrap()[8].as_f64().unwrap(), o.error[8]);
    // Every field of the descriptor is named as documented, none is unknown to it.
    assert!(m.unknown_fields().next().is_none());
}

#[test]
fn finish_is_idempotent_and_later_calls_write_nothing() {
    let path = tmp_path("finish-twice.mcap");
    let params = Params::default();
    let mut logger = StepLogger::open(&config(&path, 1, 30.0), &context(&params, vec![])).unwrap();
    run_paper(&mut logger, 10);
    logger.finish().unwrap();
    let len = std::fs::metadata(&path).unwrap().len();
    logger.finish().unwrap();
    assert!(!logger.is_active());
    run_paper(&mut logger, 10);
    logger
        .log_message(0.0, LogLevel::Info, "x", "after finish")
        .unwrap();
    drop(logger);
    assert_eq!(std::fs::metadata(&path).unwrap().len(), len);
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(
        read_messages(&bytes)
            .iter()
            .filter(|m| m.topic == "/state")
            .count(),
        11
    );
}

#[test]
fn dropping_an_unfinished_logger_finishes_the_file() {
    let path = tmp_path("dropped.mcap");
    let params = Params::default();
    let mut logger = StepLogger::open(&config(&path, 1, 30.0), &context(&params, vec![])).unwrap();
    run_paper(&mut logger, 10);
    drop(logger);
    let bytes = std::fs::read(&path).unwrap();
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("a summary: the file was finished");
    assert_eq!(summary.stats.unwrap().message_count, 11 + 1 + 1);
}

#[test]
fn reopening_the_same_path_overwrites_the_old_log() {
    let path = tmp_path("reopen.mcap");
    let params = Params::default();
    for steps in [100, 10] {
        let mut logger =
            StepLogger::open(&config(&path, 1, 30.0), &context(&params, vec![])).unwrap();
        run_paper(&mut logger, steps);
        logger.finish().unwrap();
    }
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(
        read_messages(&bytes)
            .iter()
            .filter(|m| m.topic == "/state")
            .count(),
        11
    );
}

/// An unwritable path is an error naming it, and the failed open leaves nothing behind: no
/// file, no directory, and a logger opened next in the same process writes its log as
/// usual. (That the FMU's simulation goes on without the log, with a warning naming the path,
/// is fmu_log.rs's `an_unwritable_log_path_warns_and_the_simulation_goes_on`.)
#[test]
fn an_unwritable_path_is_an_error_naming_it_and_the_next_log_is_written() {
    let params = Params::default();
    let path = std::path::Path::new("/nonexistent-dir/sub/robot.mcap");
    let err = StepLogger::open(&config(path, 1, 30.0), &context(&params, vec![])).unwrap_err();
    assert!(matches!(err, LogError::Io { .. }), "{err:?}");
    assert!(
        err.to_string().contains("/nonexistent-dir/sub/robot.mcap"),
        "{err}"
    );
    assert!(!std::path::Path::new("/nonexistent-dir").exists());
    // a directory where the file should be
    let dir = tmp_path("a-directory");
    std::fs::create_dir_all(&dir).unwrap();
    let err = StepLogger::open(&config(&dir, 1, 30.0), &context(&params, vec![])).unwrap_err();
    assert!(err.to_string().contains("a-directory"), "{err}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "left empty");
    // the next logger, at a writable path, logs every step of a run
    let good = tmp_path("after-a-failed-open.mcap");
    let mut logger = StepLogger::open(&config(&good, 1, 30.0), &context(&params, vec![])).unwrap();
    let outputs = run_paper(&mut logger, 100);
    logger.finish().unwrap();
    let bytes = std::fs::read(&good).unwrap();
    let states = read_messages(&bytes)
        .iter()
        .filter(|m| m.topic == "/state")
        .count();
    assert_eq!(states, outputs.len());
    assert_eq!(states, 101);
}

#[test]
fn bad_settings_are_errors_naming_the_value() {
    let params = Params::default();
    let path = tmp_path("bad-settings.mcap");
    let err = StepLogger::open(&config(&path, 0, 30.0), &context(&params, vec![])).unwrap_err();
    assert!(err.to_string().contains("log.decimation = 0"), "{err}");
    for rate in [-1.0, f64::NAN, f64::INFINITY] {
        let err = StepLogger::open(&config(&path, 1, rate), &context(&params, vec![])).unwrap_err();
        assert!(
            err.to_string()
                .contains(&format!("log.scene_rate = {rate}")),
            "{err}"
        );
    }
}

#[test]
fn a_full_disk_at_open_is_an_error_never_a_panic() {
    // /dev/full accepts the open and fails every write with ENOSPC. (A disk error later in
    // the run is tested in mcap_child.rs, under a file size limit.)
    let params = Params::default();
    let path = std::path::Path::new("/dev/full");
    let result = StepLogger::open(&config(path, 1, 30.0), &context(&params, vec![]));
    let mut logger = match result {
        Err(e) => {
            // The header and metadata already hit the disk error.
            assert!(e.to_string().contains("/dev/full"), "{e}");
            return;
        }
        Ok(l) => l,
    };
    let motion = cablerobot::rotator::SinusoidalMotion::paper_heave();
    let targets = cablerobot::Targets::set_point(cablerobot::params::paper_set_point());
    use cablerobot::rotator::RotatorTrajectory;
    let mut sim = cablerobot::Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
    let mut errors = 0;
    for _ in 0..3000 {
        sim.step(1e-3, &motion, &targets).unwrap();
        if let Err(e) = logger.log_step(sim.outputs()) {
            assert!(e.to_string().contains("/dev/full"), "{e}");
            errors += 1;
        }
    }
    assert_eq!(errors, 1, "one error, then the logger stops writing");
    assert!(!logger.is_active());
    assert!(logger.finish().is_ok());
    assert!(sim.time() > 2.9);
}

#[test]
fn a_finished_log_recovers_to_the_same_messages() {
    let path = tmp_path("complete.mcap");
    let params = Params::default();
    let mut logger = StepLogger::open(&config(&path, 1, 30.0), &context(&params, vec![])).unwrap();
    run_paper(&mut logger, 300);
    logger.finish().unwrap();
    let out = tmp_path("complete.recovered.mcap");
    let report = recover(&path, &out).unwrap();
    assert!(!report.truncated);
    assert_eq!(report.messages, 301 + 10 + 10);
    assert_eq!((report.metadata, report.attachments), (1, 1));
    let a = read_messages(&std::fs::read(&path).unwrap());
    let b = read_messages(&std::fs::read(&out).unwrap());
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(
            (&x.topic, x.log_time, &x.data),
            (&y.topic, y.log_time, &y.data)
        );
    }
}

#[test]
fn the_direct_state_encoder_writes_what_prost_writes_and_keeps_negative_zero() {
    let path = tmp_path("encoder.mcap");
    let params = Params::default();
    let mut logger = StepLogger::open(&config(&path, 1, 0.0), &context(&params, vec![])).unwrap();
    let outputs = run_paper(&mut logger, 300);
    let mut buf = Vec::new();
    let layout = cablerobot::log::StateLayout::default();
    for o in outputs.iter().step_by(7) {
        buf.clear();
        layout.encode(o, &mut buf);
        let expected = State::from_outputs(o);
        let decoded = State::decode(buf.as_slice()).unwrap();
        // The same message as prost's (re-encoded by prost, which drops -0.0 on both sides)...
        assert_eq!(
            decoded.encode_to_vec(),
            expected.encode_to_vec(),
            "t = {}",
            o.time
        );
        // ... and every double bit for bit, -0.0 included (the outputs hold some at rest).
        let bits = |s: &State| {
            let mut v: Vec<u64> = [s.time, s.error_norm, s.surface_norm]
                .iter()
                .chain(&s.tension)
                .chain(&s.length_rate)
                .chain(&s.error)
                .map(|x| x.to_bits())
                .collect();
            let p = s.spreader.unwrap();
            v.extend([p.x, p.roll, p.yaw, p.v_z, p.yaw_rate].map(f64::to_bits));
            v
        };
        assert_eq!(bits(&decoded), bits(&expected), "t = {}", o.time);
    }
    let mut o = outputs[100];
    o.x_dot[2] = -0.0;
    o.rotator.velocity.y = -0.0;
    o.tension[4] = -0.0;
    buf.clear();
    layout.encode(&o, &mut buf);
    let s = State::decode(buf.as_slice()).unwrap();
    assert_eq!(s.spreader.unwrap().v_z.to_bits(), (-0.0f64).to_bits());
    assert_eq!(s.rotator.unwrap().v_east.to_bits(), (-0.0f64).to_bits());
    assert_eq!(s.tension[4].to_bits(), (-0.0f64).to_bits());
}
