//! Workspace limits, concurrency and memory over the real libcablerobot.so
//!

use crate::common;

use common::*;

const H: f64 = 1e-3;

fn robot(name: &str) -> Fmu {
    robot_with(name, None)
}

/// The robot with `control.allocation` set when `allocation` is given (0 exact, 1 feasible).
fn robot_with(name: &str, allocation: Option<i32>) -> Fmu {
    let f = Fmu::new(Kind::Robot, name);
    if let Some(a) = allocation {
        assert_eq!(f.set_int("control.allocation", a), OK);
    }
    f.init_with(None, |f| {
        assert_eq!(f.set_real(&HEAVE_INPUTS, &heave(0.0)), OK);
    });
    f
}

struct Edge {
    ok_steps: usize,
    refused: Option<(i32, String)>,
    saturated: i32,
    slack: i32,
    slack_flagged: bool,
}

/// Steps with the targets `targets` set after 0.1 s, checking every step: an OK step leaves all
/// tensions finite and within [tension_min, tension_max], with slack flags matching zero
/// tension; a refused step is fmi2Discard or fmi2Error with a message naming the condition
/// number or a cable.
fn drive_to(name: &str, targets: &[(&str, f64)], steps: usize, allocation: Option<i32>) -> Edge {
    let f = robot_with(name, allocation);
    let (tmin, tmax) = (
        f.get_real("cable.tension_min"),
        f.get_real("cable.tension_max"),
    );
    let tension: Vec<u32> = (1..=12)
        .map(|i| f.vr(&format!("cable[{i}].tension")))
        .collect();
    let slack: Vec<u32> = (1..=12)
        .map(|i| f.vr(&format!("cable[{i}].slack")))
        .collect();
    let mut e = Edge {
        ok_steps: 0,
        refused: None,
        saturated: 0,
        slack: 0,
        slack_flagged: false,
    };
    for k in 0..steps {
        let t = k as f64 * H;
        if k == 100 {
            let (n, v): (Vec<&str>, Vec<f64>) = targets.iter().cloned().unzip();
            assert_eq!(f.set_real(&n, &v), OK, "{}", f.last_message());
        }
        let s = f.heave_step(t, H);
        if s == WARNING {
            // a completed step that warned: a cable went slack or saturated, (feasible
            // allocation) the end-effector's wrench could not be met, or (the loop losing
            // control faster than the error-controlled integrator's floor) steps at the floor
            let m = f.last_message();
            assert!(
                m.contains("slack")
                    || m.contains("saturated")
                    || m.contains("cannot be met")
                    || m.contains("at the floor"),
                "{m}"
            );
        } else if s != OK {
            let m = f.last_message();
            assert!(s == DISCARD || s == ERROR, "status {s}: {m}");
            assert!(
                m.contains("condition") || m.contains("cable"),
                "the refusal names the condition number or the cable: {m}"
            );
            e.refused = Some((s, m));
            break;
        }
        e.ok_steps += 1;
        let x = f.get_reals(&tension);
        let b = f.get_bools(&slack);
        for i in 0..12 {
            assert!(
                x[i].is_finite() && x[i] >= 0.0 && x[i] <= tmax * (1.0 + 1e-12),
                "t = {t}: cable {} tension {}",
                i + 1,
                x[i]
            );
            assert!(
                x[i] == 0.0 || x[i] >= tmin * (1.0 - 1e-12) || b[i] == 1,
                "t = {t}: cable {} below tension_min unflagged: {}",
                i + 1,
                x[i]
            );
            if b[i] == 1 {
                e.slack_flagged = true;
            }
        }
        for v in f.get_reals(&f.all_real_vrs()) {
            assert!(!v.is_nan(), "t = {t}: a NaN value after an OK step");
        }
    }
    e.saturated = f.get_int("control.saturated_count");
    e.slack = f.get_int("control.slack_count");
    e
}

#[test]
fn targets_at_the_edge_of_the_workspace_clip_and_flag_tensions() {
    // Far to the side, far below, and above the spreader: out of reach of the cables.
    for (name, targets) in [
        (
            "side",
            vec![("target.effector.x", 40.0), ("target.spreader.x", 40.0)],
        ),
        (
            "side-y",
            vec![("target.effector.y", 40.0), ("target.spreader.y", 40.0)],
        ),
        (
            "tilt",
            vec![
                ("target.effector.roll", 1.4),
                ("target.spreader.pitch", 1.4),
            ],
        ),
    ] {
        // the paper's exact law, which the plant clips (the feasible allocation keeps the
        // tensions within their bounds and warns that the end-effector's wrench is not met)
        let e = drive_to(name, &targets, 3000, Some(0));
        eprintln!(
            "{name}: {} OK steps, refused {:?}, saturated {}, slack {}",
            e.ok_steps, e.refused, e.saturated, e.slack
        );
        assert!(
            e.refused.is_some() || e.saturated + e.slack > 0 || e.slack_flagged,
            "{name}: an unreachable target clips tensions (saturation or slack) or is refused"
        );
    }
}

/// fmi2ExitInitializationMode of the robot with the effector's anchors `scale` times their
/// defaults (x and y) and `solver.max_condition` = `limit` (the default when None): the status
/// and the message of that call alone.
fn init_with_anchors(name: &str, scale: f64, limit: Option<f64>) -> (i32, String) {
    let f = Fmu::new(Kind::Robot, name);
    unsafe {
        assert_eq!((api().fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
    }
    assert_eq!(f.set_bool("log.enabled", false), OK);
    if let Some(limit) = limit {
        assert_eq!(f.set_real(&["solver.max_condition"], &[limit]), OK);
    }
    let anchors = cablerobot::params::Params::default().geometry.effector;
    for (i, anchor) in anchors.iter().enumerate() {
        for (k, a) in ["x", "y"].iter().enumerate() {
            let name = format!("anchor.effector[{}].{a}", i + 1);
            assert_eq!(f.set_real(&[&name], &[scale * anchor[k]]), OK);
        }
    }
    unsafe {
        assert_eq!((api().fmi2EnterInitializationMode)(f.c), OK);
        f.clear_log();
        let s = (api().fmi2ExitInitializationMode)(f.c);
        (s, f.last_message())
    }
}

/// The condition number a refusal of the initial geometry quotes.
fn quoted_condition(m: &str) -> f64 {
    let rest = m
        .split("condition number ")
        .nth(1)
        .unwrap_or_else(|| panic!("no condition number in {m}"));
    rest.split([' ', ','])
        .next()
        .unwrap()
        .parse()
        .unwrap_or_else(|e| panic!("{e}: {m}"))
}

#[test]
fn near_singular_geometry_is_refused_with_a_clear_status() {
    // The default geometry starts: its condition number is below the default limit.
    let (s, m) = init_with_anchors("default", 1.0, None);
    assert_eq!(s, OK, "{m}");
    // Its condition number, from the refusal of a limit of 1 (no matrix is better conditioned).
    let (s, m) = init_with_anchors("limit-1", 1.0, Some(1.0));
    assert_eq!(s, ERROR, "{m}");
    let c0 = quoted_condition(&m);
    assert!(
        c0 > 1.0 && c0 < 1e4,
        "the default geometry's condition number {c0}"
    );
    // Effector anchors squeezed towards one point: the moment rows of J shrink with them, so
    // the condition number grows; at 1e-4 of the default spread it is far above the limit
    // 1e4, finite, and the start is refused naming it and the limit.
    let (s, m) = init_with_anchors("near-singular", 1e-4, None);
    eprintln!("near-singular anchors: status {s}: {m}");
    assert_eq!(s, ERROR, "{m}");
    let c = quoted_condition(&m);
    assert!(c.is_finite() && c > 1e4, "{m}");
    assert!(m.contains("solver.max_condition = 1.0000e4"), "{m}");
    // The same geometry is accepted when the limit is raised above its condition number: the
    // refusal is the limit's, not a failure of the set-up.
    let (s, m) = init_with_anchors("near-singular-allowed", 1e-4, Some(2.0 * c));
    assert_eq!(s, OK, "{m}");
    // Every anchor of the effector at one point: singular, condition number infinite.
    let (s, m) = init_with_anchors("degenerate", 0.0, None);
    eprintln!("degenerate anchors: status {s}: {m}");
    assert_eq!(s, ERROR, "{m}");
    assert!(m.contains("condition number inf"), "{m}");
}

/// The end effector pulled up to the spreader's height, where the lower cables lie flat: the
/// run goes on, and every step keeps the tensions finite and within their limits, with slack
/// flagged (checked at every step by drive_to), or is refused naming the cause.
#[test]
fn pulling_the_effector_up_to_the_spreader_keeps_the_tensions_within_limits() {
    let e = drive_to(
        "flat",
        &[("target.effector.z", 6.0), ("target.spreader.z", 6.0)],
        4000,
        None,
    );
    eprintln!(
        "flat: {} OK steps, refused {:?}, saturated {}, slack {}",
        e.ok_steps, e.refused, e.saturated, e.slack
    );
    assert!(e.ok_steps > 100, "{} OK steps", e.ok_steps);
}

/// Eight different instances' tension histories, 10,000 steps each.
fn history(i: usize) -> Vec<u64> {
    let f = robot(&format!("c{i}"));
    assert_eq!(
        f.set_real(&["target.effector.z"], &[10.0 + 0.05 * i as f64]),
        OK
    );
    let tension: Vec<u32> = (1..=12)
        .map(|k| f.vr(&format!("cable[{k}].tension")))
        .collect();
    let mut out = Vec::with_capacity(120_000);
    for k in 0..10_000 {
        assert_eq!(f.heave_step(k as f64 * H, H), OK, "{}", f.last_message());
        out.extend(f.get_reals(&tension).iter().map(|x| x.to_bits()));
    }
    out.extend(f.snapshot_bits());
    out
}

#[test]
fn eight_instances_on_two_threads_match_serial_runs() {
    let serial: Vec<Vec<u64>> = (0..8).map(history).collect();
    // two threads, each stepping four instances interleaved step by step
    let handles: Vec<_> = (0..2)
        .map(|th| {
            std::thread::spawn(move || {
                let ids: Vec<usize> = (0..8).filter(|i| i % 2 == th).collect();
                let fs: Vec<Fmu> = ids
                    .iter()
                    .map(|&i| {
                        let f = robot(&format!("p{i}"));
                        assert_eq!(
                            f.set_real(&["target.effector.z"], &[10.0 + 0.05 * i as f64]),
                            OK
                        );
                        f
                    })
                    .collect();
                let tension: Vec<u32> = (1..=12)
                    .map(|k| fs[0].vr(&format!("cable[{k}].tension")))
                    .collect();
                let mut out: Vec<Vec<u64>> = vec![Vec::with_capacity(120_000); fs.len()];
                for k in 0..10_000 {
                    for (f, o) in fs.iter().zip(out.iter_mut()) {
                        assert_eq!(f.heave_step(k as f64 * H, H), OK);
                        o.extend(f.get_reals(&tension).iter().map(|x| x.to_bits()));
                    }
                }
                for (f, o) in fs.iter().zip(out.iter_mut()) {
                    o.extend(f.snapshot_bits());
                }
                ids.into_iter().zip(out).collect::<Vec<_>>()
            })
        })
        .collect();
    let mut n = 0;
    for h in handles {
        for (i, got) in h.join().unwrap() {
            assert_eq!(got.len(), serial[i].len());
            assert!(got == serial[i], "instance {i} differs from its serial run");
            n += 1;
        }
    }
    assert_eq!(n, 8);
    assert_ne!(serial[0], serial[1], "the instances run different targets");
}

#[test]
fn a_denormal_step_is_refused_or_stays_finite() {
    let f = robot("denormal");
    f.clear_log();
    let s = f.do_step(0.0, 5e-324);
    let m = f.last_message();
    let e = f.get_real("control.error_norm");
    eprintln!("h = 5e-324: status {s}: {m}; control.error_norm = {e}");
    // accepted (a step is any h > 0) with finite outputs, or refused with fmi2Error naming h:
    // never fmi2Discard, fmi2Warning or fmi2Fatal
    assert!(
        s == OK || s == ERROR,
        "status {s} (fmi2OK or fmi2Error only): {m}"
    );
    assert!(s == OK || m.contains("5e-324"), "the refusal names h: {m}");
    assert!(e.is_finite(), "status {s}, control.error_norm = {e}");
}

#[test]
fn step_status_names_the_cause_for_nan_free_outputs() {
    // A NaN target is refused at fmi2SetReal with its name.
    let f = robot("nan");
    assert_eq!(f.set_real(&["target.effector.z"], &[f64::NAN]), ERROR);
    assert!(
        f.last_message().contains("target.effector.z"),
        "{}",
        f.last_message()
    );
    drop(f);
    // Whatever the finite targets (far outside the workspace, huge, tiny), no OK step leaves a
    // NaN or an infinity in any Real output, and a step that is not OK says why.
    use cablerobot::fmi::variables::{self, Causality};
    let outputs: Vec<(u32, String)> = Kind::Robot
        .info()
        .table
        .variables()
        .iter()
        .filter(|v| v.var_type == variables::Kind::Real && v.causality == Causality::Output)
        .map(|v| (v.vr, v.name.clone()))
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|o| o.0).collect();
    let cases: [&[(&str, f64)]; 4] = [
        &[("target.effector.z", 999.0)],
        &[("target.effector.x", -999.0), ("target.spreader.x", 999.0)],
        &[("target.spreader.z", -50.0), ("target.effector.z", -50.0)],
        &[("target.effector.z", 1e-300), ("target.spreader.z", 1e-300)],
    ];
    let (mut ok, mut refused) = (0, 0);
    for (i, targets) in cases.iter().enumerate() {
        let f = robot(&format!("nan{i}"));
        let (names, values): (Vec<&str>, Vec<f64>) = targets.iter().copied().unzip();
        assert_eq!(f.set_real(&names, &values), OK, "{}", f.last_message());
        for k in 0..400 {
            f.clear_log();
            let s = f.heave_step(k as f64 * H, H);
            if s != OK {
                let m = f.last_message();
                assert!(
                    s == DISCARD || s == ERROR || s == WARNING,
                    "{targets:?}: status {s}"
                );
                // the message of this step (the log was cleared before it), naming what
                // caused the status: a cable and its commanded tension, the allocation's
                // residual output, or a solver setting
                assert!(!m.is_empty(), "{targets:?}: status {s} without a message");
                assert!(
                    m.contains("cable[") || m.contains("control.") || m.contains("solver."),
                    "{targets:?}: status {s}: the message names no cable or setting: {m}"
                );
                if s == WARNING {
                    // a warned step still produced outputs: they must be finite too
                } else {
                    refused += 1;
                    break;
                }
            }
            ok += 1;
            for (x, (_, name)) in f.get_reals(&vrs).iter().zip(&outputs) {
                assert!(x.is_finite(), "{targets:?}, step {k}: {name} = {x}");
            }
        }
    }
    eprintln!("{ok} steps with finite outputs, {refused} runs refused with a message");
    assert!(ok > 0);
}
