//! The live view's server (core/src/log/live.rs) without a host: it binds, reports its port,
//! refuses a port in use by name with the advice to use 0, publishes without a client at no cost to
//! the caller, and leaves no thread behind when stopped. The host tests (tests/host/test_live.py)
//! connect a Foxglove WebSocket client through the FMU.

#![forbid(unsafe_code)]

use cablerobot::log::live::{LiveConfig, LiveError, LiveView};
use cablerobot::{Params, Simulation};

fn config(port: u16) -> LiveConfig {
    LiveConfig {
        address: "127.0.0.1".into(),
        port,
        rate: 30.0,
        epoch_ns: 1,
    }
}

fn threads() -> usize {
    std::fs::read_dir("/proc/self/task").map_or(0, |d| d.count())
}

/// One test, so that no other test's threads run beside the thread counts.
#[test]
fn the_live_view_binds_refuses_a_port_in_use_throttles_and_leaves_no_thread() {
    a_port_in_use_is_refused_by_number_with_the_advice_to_use_0();
    a_stopped_view_leaves_no_thread_and_publishing_without_clients_skips_by_rate();
}

fn a_port_in_use_is_refused_by_number_with_the_advice_to_use_0() {
    let p = Params::default();
    let first = LiveView::start(&config(0), &p).unwrap();
    let port = first.port();
    assert!(port > 0);
    let e = LiveView::start(&config(port), &p).unwrap_err();
    assert!(matches!(e, LiveError::Bind { .. }), "{e}");
    let text = e.to_string();
    assert!(text.contains(&format!("127.0.0.1:{port}")), "{text}");
    assert!(text.contains("0 to pick a free one"), "{text}");
    // a rate of 0 is refused before anything starts
    let mut c = config(0);
    c.rate = 0.0;
    assert!(matches!(LiveView::start(&c, &p), Err(LiveError::Rate(_))));
}

fn a_stopped_view_leaves_no_thread_and_publishing_without_clients_skips_by_rate() {
    let p = Params::default();
    let sim = Simulation::new(
        p,
        0.0,
        &cablerobot::rotator::RotatorMotion::at_rest(),
        &cablerobot::Targets::set_point(cablerobot::params::paper_set_point()),
    )
    .unwrap();
    // warm the process's one-time state (the runtime's signal pipe) with one view
    drop(LiveView::start(&config(0), &p).unwrap());
    let before = threads();
    for _ in 0..20 {
        let mut v = LiveView::start(&config(0), &p).unwrap();
        assert!(threads() > before, "the view runs on its own thread");
        // 100 steps at once: the first of each topic passes, the rest are throttled
        for _ in 0..100 {
            v.publish_step(sim.outputs());
        }
        let skipped = v.skipped();
        assert!(skipped.iter().all(|&n| n >= 98), "{skipped:?}");
        v.stop();
        assert_eq!(threads(), before, "threads left after stop");
    }
}
