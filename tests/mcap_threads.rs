//! The step logger compresses on the calling thread: the host process gets no worker threads.
//! (One test in this binary, so no other test's thread changes the count.)

#![forbid(unsafe_code)]

mod mcap_support;

use cablerobot::log::{LogCompression, StepLogger};
use cablerobot::params::Params;
use mcap_support::*;

#[test]
fn logging_and_compressing_start_no_thread() {
    let before = thread_count();
    let path = tmp_path("threads.mcap");
    let params = Params::default();
    // LZ4, the compressing option (the FMU writes uncompressed chunks, which start no thread
    // either).
    let mut cfg = config(&path, 1, 30.0);
    cfg.compression = LogCompression::Lz4;
    let mut logger = StepLogger::open(&cfg, &context(&params, vec![])).unwrap();
    let after_open = thread_count();
    // 3 s at 1 ms, flushed every second: three LZ4-compressed chunks at least.
    for _ in 0..3 {
        run_paper(&mut logger, 1000);
        logger.flush().unwrap();
    }
    let during = thread_count();
    logger.finish().unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    assert!(summary.chunk_indexes.len() >= 3);
    assert!(summary.chunk_indexes.iter().all(|c| c.compression == "lz4"));
    assert_eq!(
        (after_open, during, thread_count()),
        (before, before, before),
        "threads in /proc/self/task"
    );
}
