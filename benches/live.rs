//! What the live view (docs/live.md) costs the step: the paper scenario in 1 ms calls (as a
//! host at 1 kHz calls fmi2DoStep), each call's outputs handed to the view as the FMU does, with
//! no view, a view without a client, one client that reads everything (subscribed to all four
//! topics, at the default 30 Hz), and one client that subscribed and then stopped reading.
//! Medians of 5 runs of 10 s simulated; the ratios are to the run without a view.
//!
//!   cargo bench --bench live            (BENCH_QUICK=1: one run of 2 s)
//!   BENCH_MODE=no-view|no-client|reading|stalled: that case alone (scripts/bench-instructions.sh
//!   counts the instructions of no-view and no-client)

#![forbid(unsafe_code)]

use cablerobot::log::live::{LiveConfig, LiveView};
use cablerobot::rotator::RotatorTrajectory;
use cablerobot::runner::scenario::Scenario;
use cablerobot::Simulation;
use futures_util::{SinkExt, StreamExt};
use std::hint::black_box;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Instant;
use tokio_tungstenite::tungstenite::{client::IntoClientRequest, Message};

#[derive(Clone, Copy, PartialEq)]
enum Side {
    NoView,
    NoClient,
    Reading,
    Stalled,
}

/// A Foxglove WebSocket client on its own thread: connects with the `foxglove.sdk.v1`
/// subprotocol, subscribes to every advertised channel, then reads until `stop` (or, stalled,
/// stops reading after the subscription). Counts the message-data frames it read.
fn client(
    port: u16,
    stalled: bool,
    stop: Arc<AtomicBool>,
    read: Arc<AtomicU64>,
) -> std::thread::JoinHandle<()> {
    std::thread::spawn(move || {
        let rt = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .expect("client runtime");
        rt.block_on(async move {
            let mut req = format!("ws://127.0.0.1:{port}")
                .into_client_request()
                .unwrap();
            req.headers_mut()
                .insert("Sec-WebSocket-Protocol", "foxglove.sdk.v1".parse().unwrap());
            let (mut ws, _) = tokio_tungstenite::connect_async(req)
                .await
                .expect("connect");
            let mut ids = Vec::new();
            while ids.len() < 4 {
                let Some(Ok(Message::Text(t))) = ws.next().await else {
                    continue;
                };
                let j: serde_json::Value = serde_json::from_str(&t).unwrap();
                if j["op"] == "advertise" {
                    for c in j["channels"].as_array().unwrap() {
                        ids.push(c["id"].as_u64().unwrap());
                    }
                }
            }
            let subs: Vec<_> = ids
                .iter()
                .enumerate()
                .map(|(k, id)| serde_json::json!({"id": k, "channelId": id}))
                .collect();
            let msg = serde_json::json!({"op": "subscribe", "subscriptions": subs});
            ws.send(Message::Text(msg.to_string().into()))
                .await
                .unwrap();
            if stalled {
                while !stop.load(Ordering::Relaxed) {
                    tokio::time::sleep(std::time::Duration::from_millis(10)).await;
                }
                return;
            }
            while !stop.load(Ordering::Relaxed) {
                let next =
                    tokio::time::timeout(std::time::Duration::from_millis(10), ws.next()).await;
                if let Ok(Some(Ok(Message::Binary(b)))) = next {
                    if b.first() == Some(&1) {
                        read.fetch_add(1, Ordering::Relaxed);
                    }
                }
            }
        });
    })
}

fn run(s: &Scenario, stop: f64, side: Side) -> (f64, u64) {
    let mut view = (side != Side::NoView).then(|| {
        let cfg = LiveConfig {
            address: "127.0.0.1".into(),
            port: 0,
            rate: 30.0,
            epoch_ns: 1,
        };
        LiveView::start(&cfg, &s.params).expect("live view")
    });
    let done = Arc::new(AtomicBool::new(false));
    let read = Arc::new(AtomicU64::new(0));
    let thread = match (&view, side) {
        (Some(v), Side::Reading | Side::Stalled) => {
            let t = client(v.port(), side == Side::Stalled, done.clone(), read.clone());
            // the subscription lands before the clock starts
            std::thread::sleep(std::time::Duration::from_millis(300));
            Some(t)
        }
        _ => None,
    };
    let mut sim = Simulation::new(s.params, 0.0, &s.motion.at(0.0), &s.targets).unwrap();
    let h = 1e-3;
    let n = (stop / h).round() as u64;
    let start = Instant::now();
    for _ in 0..n {
        sim.step(h, &s.motion, &s.targets).unwrap();
        if let Some(v) = view.as_mut() {
            v.publish_step(black_box(sim.outputs()));
        }
    }
    let wall = start.elapsed().as_secs_f64();
    done.store(true, Ordering::Relaxed);
    if let Some(t) = thread {
        t.join().unwrap();
    }
    if let Some(v) = view.as_mut() {
        v.stop();
    }
    (wall, read.load(Ordering::Relaxed))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let quick = std::env::var_os("BENCH_QUICK").is_some();
    let (runs, stop) = if quick { (1, 2.0) } else { (5, 10.0) };
    let s = Scenario::load("paper").expect("built-in scenario");
    println!("live view, paper scenario in 1 ms calls, {stop} s simulated (median of {runs}):");
    let mode = std::env::var("BENCH_MODE").ok();
    let mut base = f64::NAN;
    for (key, name, side) in [
        ("no-view", "no view", Side::NoView),
        ("no-client", "view, no client", Side::NoClient),
        ("reading", "view, one client reading", Side::Reading),
        ("stalled", "view, one client stalled", Side::Stalled),
    ] {
        if mode.as_deref().is_some_and(|m| m != key) {
            continue;
        }
        let mut walls = Vec::new();
        let mut read = 0;
        for _ in 0..runs {
            let (w, r) = run(&s, stop, side);
            walls.push(w);
            read = r;
        }
        let m = median(walls);
        if side == Side::NoView {
            base = m;
        }
        let extra = if side == Side::Reading {
            format!(", {read} messages read in the last run")
        } else {
            String::new()
        };
        println!(
            "  {name:26} {:8.1} ms ({:5.0}x real time), {:.3}x the run without a view{extra}",
            m * 1e3,
            stop / m,
            m / base
        );
    }
}
