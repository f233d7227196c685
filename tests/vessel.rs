//! The vessel that takes the load: linear seakeeping physics checks.
//!
//! Without load the vessel must move as the RAO model does (its wave excitation is built to
//! be consistent with the RAOs); under a steady load it must sit at the hydrostatic offsets
//! F / (rho g A_wp) and M / (rho g V GM_T); after a step in the load it must ring at the
//! natural periods its parameters give; parameters it cannot float with and loads that capsize
//! it must be refused with typed errors, never NaN.

use cablerobot::rotator::RotatorMotion;
use cablerobot::sea::{SeaState, ShipMotion, ShipResponse};
use cablerobot::vessel::{CraneLoad, Vessel, VesselError, VesselParams, STATE_LEN};
use nalgebra::Vector3;

const G: f64 = cablerobot::params::GRAVITY;
/// A loaded 20 ft container (about 24 t), the heavy payload of the coupled runs.
const CONTAINER: f64 = 24_000.0;

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Standard deviation of a record.
fn std(xs: &[f64]) -> f64 {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
}

/// Heave (down), roll and pitch of a motion sample.
fn hrp(m: &RotatorMotion) -> [f64; 3] {
    [m.position.z, m.attitude.x, m.attitude.y]
}

/// Runs `vessel` under a constant `load` for `duration` s in steps of `h`, recording
/// `f(vessel)` after each step (time, value).
fn run(
    vessel: &mut Vessel,
    load: &CraneLoad,
    h: f64,
    duration: f64,
    f: impl Fn(&Vessel) -> f64,
) -> Vec<(f64, f64)> {
    let n = (duration / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        vessel.step(vessel.time(), h, load).unwrap();
        out.push((vessel.time(), f(vessel)));
    }
    out
}

/// The undamped natural periods of heave, roll and pitch (s) from the parameters alone,
/// computed here: T = 2 pi sqrt((M + A) / C), with the hydrostatic stiffnesses C33 = rho g A_wp,
/// C44 = rho g V GM_T = m g GM_T and C55 = m g GM_L (rho V = m), M44 = m k_xx^2, M55 = m k_yy^2.
fn hydrostatic_periods(p: &VesselParams) -> [f64; 3] {
    let (m, tau) = (p.mass, std::f64::consts::TAU);
    let heave = (m + p.added_mass[2]) / (p.water_density * G * p.waterplane_area);
    let roll = (m * p.gyradius[0].powi(2) + p.added_mass[3]) / (m * G * p.gm_transverse);
    let pitch = (m * p.gyradius[1].powi(2) + p.added_mass[4]) / (m * G * p.gm_longitudinal);
    [heave, roll, pitch].map(|r| tau * r.sqrt())
}

/// The mass or inertia plus added mass of each degree of freedom, computed here.
fn inertias(p: &VesselParams) -> [f64; 6] {
    let m = p.mass;
    let [kxx, kyy, kzz] = p.gyradius;
    let rigid = [m, m, m, m * kxx * kxx, m * kyy * kyy, m * kzz * kzz];
    std::array::from_fn(|j| rigid[j] + p.added_mass[j])
}

/// The supply vessel's periods from its hull (T = 2 pi sqrt((m + a) / C), computed here) are
/// the RAO model's periods, and its damping coefficients B give the RAO's damping ratios
/// B / (2 sqrt(C (M + A))) with the stiffnesses computed here too.
#[test]
fn default_vessel_has_the_rao_periods_and_damping() {
    let p = VesselParams::supply_vessel();
    let c = p.coefficients();
    let rao = ShipResponse::supply_vessel();
    let t = hydrostatic_periods(&p);
    let inertia = inertias(&p);
    let stiffness = [
        p.water_density * G * p.waterplane_area,
        p.mass * G * p.gm_transverse,
        p.mass * G * p.gm_longitudinal,
    ];
    println!("natural periods (s) from the hull {t:.3?}");
    for (k, (period, damping)) in [
        (rao.heave_period, rao.heave_damping),
        (rao.roll_period, rao.roll_damping),
        (rao.pitch_period, rao.pitch_damping),
    ]
    .into_iter()
    .enumerate()
    {
        let j = k + 2;
        assert!(
            relative(t[k], period) < 1e-3,
            "dof {j}: {} vs {period}",
            t[k]
        );
        // the model's coefficients are the hull's
        assert!(
            relative(c.inertia[j], inertia[j]) < 1e-12,
            "dof {j} inertia"
        );
        assert!(
            relative(c.stiffness[j], stiffness[k]) < 1e-12,
            "dof {j} stiffness"
        );
        let zeta = c.damping[j] / (2.0 * (stiffness[k] * inertia[j]).sqrt());
        assert!(
            relative(zeta, damping) < 1e-9,
            "dof {j}: damping ratio {zeta} vs {damping}"
        );
    }
    for (j, k) in [(0, 0), (1, 1), (5, 2)] {
        let period = std::f64::consts::TAU * (inertia[j] / c.stiffness[j]).sqrt();
        assert!(
            relative(period, p.station_period[k]) < 1e-9,
            "station period {j}: {period}"
        );
    }
}

/// With no load and no damping change, the crane point's heave, roll and pitch have the
/// standard deviations of today's RAO motion (within 5 %; the construction makes them equal up
/// to the rounding of the added masses), and follow it sample by sample.
#[test]
fn without_load_the_crane_point_moves_as_the_rao_motion() {
    let sea = SeaState::sea_state_4();
    let rao = ShipResponse::supply_vessel();
    let point = Vector3::new(-20.0, -8.0, -15.0);
    let ship = ShipMotion::new(&sea, &rao)
        .unwrap()
        .with_point(point)
        .unwrap();
    let params = VesselParams::supply_vessel().with_crane_point(point);
    let mut vessel = Vessel::in_waves(params, &sea, &rao, 0.0).unwrap();
    let (h, record) = (0.5, 3.0 * 3600.0);
    let n = (record / h) as usize;
    let (mut ours, mut theirs) = (vec![Vec::new(); 3], vec![Vec::new(); 3]);
    let mut worst = [0.0f64; 3];
    for _ in 0..n {
        vessel.step(vessel.time(), h, &CraneLoad::none()).unwrap();
        let (a, b) = (hrp(&vessel.crane_motion()), hrp(&ship.at(vessel.time())));
        for k in 0..3 {
            ours[k].push(a[k]);
            theirs[k].push(b[k]);
            worst[k] = worst[k].max((a[k] - b[k]).abs());
        }
    }
    for (k, name) in ["heave", "roll", "pitch"].iter().enumerate() {
        let (s_v, s_r) = (std(&ours[k]), std(&theirs[k]));
        let ratio = s_v / s_r;
        println!(
            "{name}: vessel std {s_v:.5}, RAO std {s_r:.5}, ratio {ratio:.5}, \
             largest difference {:.2e} ({:.2e} of the std)",
            worst[k],
            worst[k] / s_r
        );
        assert!(s_r > 1e-3, "{name}: RAO std {s_r} implausibly small");
        assert!((ratio - 1.0).abs() < 0.05, "{name}: std ratio {ratio}");
        assert!(
            worst[k] < 0.01 * s_r,
            "{name}: sample difference {}",
            worst[k]
        );
    }
}

/// The excitation is the wave's force, not the RAO: a vessel with twice the roll damping
/// (bilge keels) rolls as the RAO model with twice its roll damping ratio, less than before.
#[test]
fn more_roll_damping_means_less_roll_under_the_same_waves() {
    let sea = SeaState::sea_state_4();
    let rao = ShipResponse::supply_vessel();
    let damped_rao = ShipResponse {
        roll_damping: 2.0 * rao.roll_damping,
        ..rao.clone()
    };
    let mut params = VesselParams::supply_vessel();
    params.damping_ratio[3] *= 2.0;
    let mut vessel = Vessel::in_waves(params, &sea, &rao, 0.0).unwrap();
    let before = ShipMotion::new(&sea, &rao).unwrap();
    let after = ShipMotion::new(&sea, &damped_rao).unwrap();
    let (mut ours, mut base, mut expected) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..(3600.0 / 0.5) as usize {
        vessel.step(vessel.time(), 0.5, &CraneLoad::none()).unwrap();
        let t = vessel.time();
        ours.push(vessel.crane_motion().attitude.x);
        base.push(before.at(t).attitude.x);
        expected.push(after.at(t).attitude.x);
    }
    let (s, s0, s1) = (std(&ours), std(&base), std(&expected));
    println!(
        "roll std: default damping {s0:.5} rad, doubled {s:.5} rad (RAO with doubled zeta4: \
         {s1:.5} rad)"
    );
    assert!(relative(s, s1) < 0.01, "{s} vs {s1}");
    assert!(
        s < 0.9 * s0,
        "doubling the roll damping left roll std at {s} of {s0}"
    );
}

/// Hydrostatics: a steady load in calm water. The crane point on the waterline, 8 m to
/// starboard, holds a container; a moment acts too. Mean heave = F / (rho g A_wp), mean heel =
/// M / (rho g V GM_T), mean trim = M_y / (rho g V GM_L), within 2 %.
#[test]
fn steady_load_gives_the_hydrostatic_offsets() {
    let p = VesselParams::supply_vessel().with_crane_point(Vector3::new(0.0, 8.0, 0.0));
    let (rho_g, volume) = (p.water_density * G, p.volume());
    let weight = CONTAINER * G;
    let load = CraneLoad::new(
        Vector3::new(0.0, 0.0, weight),
        Vector3::new(1.0e6, -4.0e7, 0.0),
    );
    let heel_moment = 8.0 * weight + 1.0e6;
    let expected = [
        weight / (rho_g * p.waterplane_area),
        heel_moment / (rho_g * volume * p.gm_transverse),
        -4.0e7 / (rho_g * volume * p.gm_longitudinal),
    ];
    let mut vessel = Vessel::new(p, 0.0).unwrap();
    run(&mut vessel, &load, 0.1, 400.0, |_| 0.0);
    let mut sums = [0.0; 3];
    let count = 2000;
    for _ in 0..count {
        vessel.step(vessel.time(), 0.1, &load).unwrap();
        let m = hrp(&vessel.reference_motion());
        for k in 0..3 {
            sums[k] += m[k];
        }
    }
    let means = sums.map(|s| s / count as f64);
    for (k, name) in ["heave (m)", "heel (rad)", "trim (rad)"].iter().enumerate() {
        let err = relative(means[k], expected[k]);
        println!(
            "{name}: mean {:.6e}, hydrostatics {:.6e}, error {:.4} %",
            means[k],
            expected[k],
            100.0 * err
        );
        assert!(err < 0.02, "{name}: {} vs {}", means[k], expected[k]);
    }
    let statics = vessel.static_offset(&load).unwrap();
    for (k, j) in [2, 3, 4].into_iter().enumerate() {
        assert!(relative(statics[j], means[k]) < 1e-6, "static_offset[{j}]");
    }
}

/// A weight hanging from a crane head 12 m above the waterline acts at the crane head: as the
/// ship heels it moves outboard, which lowers the transverse stiffness by W h. The heel is
/// M / (rho g V GM_T - W h), 1.9 % more than M / (rho g V GM_T) for a container.
#[test]
fn a_high_crane_point_lowers_the_roll_stiffness_by_w_h() {
    let (y, h) = (6.0, 12.0);
    let p = VesselParams::supply_vessel().with_crane_point(Vector3::new(-20.0, y, -h));
    let weight = CONTAINER * G;
    let c44 = p.water_density * G * p.volume() * p.gm_transverse;
    let load = CraneLoad::weight(CONTAINER);
    let mut vessel = Vessel::new(p, 0.0).unwrap();
    run(&mut vessel, &load, 0.1, 400.0, |_| 0.0);
    let window = run(&mut vessel, &load, 0.1, 200.0, |v| {
        v.reference_motion().attitude.x
    });
    let heel = window.iter().map(|(_, x)| x).sum::<f64>() / window.len() as f64;
    let corrected = y * weight / (c44 - weight * h);
    let plain = y * weight / c44;
    println!(
        "heel {heel:.6e} rad: M/(C44 - W h) = {corrected:.6e} (error {:.4} %), \
         M/C44 = {plain:.6e} (heel {:.2} % above it)",
        100.0 * relative(heel, corrected),
        100.0 * (heel / plain - 1.0)
    );
    assert!(relative(heel, corrected) < 0.002, "{heel} vs {corrected}");
    assert!(
        heel > 1.01 * plain,
        "no free-hanging-load effect: {heel} vs {plain}"
    );
}

/// Times at which `xs` crosses `level` (linear interpolation), after the first sample.
fn crossings(xs: &[(f64, f64)], level: f64) -> Vec<f64> {
    xs.windows(2)
        .filter_map(|w| {
            let ((t0, a), (t1, b)) = (w[0], w[1]);
            let (a, b) = (a - level, b - level);
            (a != 0.0 && a.signum() != b.signum()).then(|| t0 + (t1 - t0) * a / (a - b))
        })
        .collect()
}

/// Natural periods: a step in the payload. The vessel rings at its damped natural periods
/// in heave and roll; the undamped periods recovered from them, T_d sqrt(1 - zeta^2), are
/// within 5 % of 2 pi sqrt((m + a) / C) computed here from the hull, with zeta the parameters'
/// damping ratios; and the roll's swings decay by exp(-pi zeta / sqrt(1 - zeta^2)) per half
/// period (within 1 %; 0.01 % measured).
#[test]
fn a_payload_step_rings_at_the_natural_heave_and_roll_periods() {
    let p = VesselParams::supply_vessel().with_crane_point(Vector3::new(0.0, 8.0, 0.0));
    let hull = hydrostatic_periods(&p);
    let tn = [f64::NAN, f64::NAN, hull[0], hull[1]];
    let zeta = p.damping_ratio;
    let td: [f64; 4] = std::array::from_fn(|j| tn[j] / (1.0 - zeta[j] * zeta[j]).sqrt());
    let load = CraneLoad::weight(CONTAINER);
    let mut vessel = Vessel::new(p, 0.0).unwrap();
    let statics = vessel.static_offset(&load).unwrap();
    let record = run(&mut vessel, &load, 0.01, 130.0, |v| {
        v.reference_motion().position.z
    });
    let mut vessel = Vessel::new(vessel.params().clone(), 0.0).unwrap();
    let roll = run(&mut vessel, &load, 0.01, 130.0, |v| {
        v.reference_motion().attitude.x
    });
    for (name, j, xs, half_periods) in [("heave", 2, &record, 4), ("roll", 3, &roll, 20)] {
        let cross = crossings(xs, statics[j]);
        assert!(
            cross.len() > half_periods,
            "{name}: {} crossings of the static offset",
            cross.len()
        );
        let measured = 2.0 * (cross[half_periods] - cross[0]) / half_periods as f64;
        let undamped = measured * (1.0 - zeta[j] * zeta[j]).sqrt();
        println!(
            "{name}: oscillation period {measured:.4} s (damped natural period {:.4} s), \
             undamped {undamped:.4} s vs 2 pi sqrt((m + a)/C) = {:.4} s ({:.3} %), \
             zeta {:.3}",
            td[j],
            tn[j],
            100.0 * relative(undamped, tn[j]),
            zeta[j]
        );
        assert!(
            relative(measured, td[j]) < 0.05,
            "{name}: {measured} vs {}",
            td[j]
        );
        assert!(
            relative(undamped, tn[j]) < 0.05,
            "{name}: {undamped} vs {}",
            tn[j]
        );
    }
    // the roll's largest swing from the static heel between crossings k and k + 1
    let cross = crossings(&roll, statics[3]);
    let swing = |k: usize| {
        roll.iter()
            .filter(|(t, _)| *t > cross[k] && *t < cross[k + 1])
            .map(|(_, x)| (x - statics[3]).abs())
            .fold(0.0, f64::max)
    };
    let n = 10;
    let decay = (swing(n) / swing(0)).powf(1.0 / n as f64);
    let expected = (-std::f64::consts::PI * zeta[3] / (1.0 - zeta[3] * zeta[3]).sqrt()).exp();
    println!("roll: swings decay by {decay:.4} per half period, exp(-pi zeta / sqrt(1 - zeta^2)) = {expected:.4}");
    assert!(relative(decay, expected) < 0.01, "{decay} vs {expected}");
}

/// Refusals: a vessel that cannot float upright is refused, by name and value.
#[test]
fn bad_parameters_are_refused_by_name() {
    type Edit = fn(&mut VesselParams);
    let cases: [(Edit, &str, &str); 10] = [
        (|p| p.gm_transverse = 0.0, "vessel.gm_transverse", "= 0"),
        (|p| p.gm_transverse = -0.4, "vessel.gm_transverse", "-0.4"),
        (
            |p| p.gm_longitudinal = f64::NAN,
            "vessel.gm_longitudinal",
            "NaN",
        ),
        (|p| p.mass = 0.0, "vessel.mass", "= 0"),
        (|p| p.mass = -8e6, "vessel.mass", "-8000000"),
        (|p| p.waterplane_area = 0.0, "vessel.waterplane_area", "= 0"),
        (
            |p| p.damping_ratio[3] = -0.01,
            "vessel.damping_ratio.roll",
            "-0.01",
        ),
        (|p| p.added_mass[2] = -1.0, "vessel.added_mass.heave", "-1"),
        (
            |p| p.station_period[2] = 0.0,
            "vessel.station_period.yaw",
            "= 0",
        ),
        (|p| p.heel_limit = 2.0, "vessel.heel_limit", "= 2"),
    ];
    for (edit, name, value) in cases {
        let mut p = VesselParams::supply_vessel();
        edit(&mut p);
        let err = Vessel::new(p.clone(), 0.0).unwrap_err();
        let msg = err.to_string();
        println!("{msg}");
        assert!(
            matches!(err, VesselError::Invalid { name: n, .. } if n == name),
            "{name}: {err:?}"
        );
        assert!(msg.contains(name) && msg.contains(value), "{msg}");
        assert_eq!(p.validate().unwrap_err().to_string(), msg);
    }
    VesselParams::supply_vessel().validate().unwrap();
}

/// Capsize: a load that would capsize the vessel ends the step with a typed error;
/// the vessel keeps its last good state, nothing becomes NaN.
#[test]
fn a_capsizing_load_gives_a_typed_error_and_no_nan() {
    // 250 t lifted 9.5 m to starboard from a crane head 12 m up: a static heel of about
    // 11 deg, below the 15 deg limit, but the step overshoots it (roll damping ratio 0.08).
    let p = VesselParams::supply_vessel().with_crane_point(Vector3::new(-10.0, 9.5, -12.0));
    let load = CraneLoad::weight(250_000.0);
    let mut vessel = Vessel::new(p, 0.0).unwrap();
    let statics = vessel.static_offset(&load).unwrap();
    println!("static heel {:.2} deg", statics[3].to_degrees());
    assert!(statics[3].to_degrees() > 8.0 && statics[3].to_degrees() < 15.0);
    let mut error = None;
    for _ in 0..600 {
        let before = vessel.state();
        match vessel.step(vessel.time(), 0.1, &load) {
            Ok(()) => {}
            Err(e) => {
                assert_eq!(vessel.state(), before, "a failed step changed the state");
                error = Some(e);
                break;
            }
        }
    }
    let err = error.expect("the load did not capsize the vessel within 60 s");
    println!("{err}");
    match &err {
        VesselError::Capsize {
            dof,
            angle_deg,
            limit_deg,
            ..
        } => {
            assert_eq!(*dof, "roll");
            assert!(*angle_deg > 15.0 && *angle_deg < 16.0, "{angle_deg}");
            assert!((limit_deg - 15.0).abs() < 1e-9, "{limit_deg}");
        }
        other => panic!("expected Capsize, got {other:?}"),
    }
    assert!(err.to_string().contains("capsize"));
    let m = vessel.crane_motion();
    assert!(m.is_finite(), "{m:?}");
    assert!(m.attitude.x.abs() <= 15f64.to_radians());

    // A load beyond any equilibrium: refused up front by the statics, and by the first step.
    let absurd = CraneLoad::weight(1e12);
    assert!(matches!(
        vessel.static_offset(&absurd),
        Err(VesselError::NoEquilibrium { .. })
    ));
    let before = vessel.state();
    let err = vessel.step(vessel.time(), 0.1, &absurd).unwrap_err();
    println!("{err}");
    assert!(matches!(
        err,
        VesselError::Capsize { .. } | VesselError::NonFinite { .. }
    ));
    assert_eq!(vessel.state(), before);
    let err = vessel
        .step(vessel.time(), 0.1, &CraneLoad::weight(1e306))
        .unwrap_err();
    println!("{err}");
    assert!(matches!(
        err,
        VesselError::Capsize { .. } | VesselError::NonFinite { .. }
    ));
    assert_eq!(vessel.state(), before);
    assert!(vessel.crane_motion().is_finite());
    let err = vessel
        .step(vessel.time(), 0.1, &CraneLoad::weight(f64::MAX))
        .unwrap_err();
    assert!(
        err.to_string().contains("rotator.force.down = inf"),
        "{err}"
    );

    // Non-finite inputs are named.
    let mut nan = CraneLoad::none();
    nan.moment.y = f64::NAN;
    let err = vessel.step(vessel.time(), 0.1, &nan).unwrap_err();
    assert!(err.to_string().contains("rotator.moment.east"), "{err}");
}

#[test]
fn bad_steps_are_refused() {
    let mut vessel = Vessel::new(VesselParams::supply_vessel(), 5.0).unwrap();
    for (t, h) in [
        (4.0, 0.1),
        (5.0, 0.0),
        (5.0, -0.1),
        (5.0, f64::NAN),
        (f64::INFINITY, 0.1),
    ] {
        let err = vessel.step(t, h, &CraneLoad::none()).unwrap_err();
        assert!(matches!(err, VesselError::Step { .. }), "{err:?}");
    }
    assert!(vessel
        .step(5.0, Vessel::MAX_STEP * 2.0, &CraneLoad::none())
        .is_err());
    vessel.step(5.0 + 1e-9, 0.1, &CraneLoad::none()).unwrap();
    assert!((vessel.time() - 5.1).abs() < 1e-8);
}

/// The state is plain numbers: restoring it replays the run bit for bit.
#[test]
fn saved_state_replays_the_run() {
    let p = VesselParams::supply_vessel().with_crane_point(Vector3::new(-20.0, 4.0, -12.0));
    let (sea, rao) = (SeaState::sea_state_4(), ShipResponse::supply_vessel());
    let mut vessel = Vessel::in_waves(p, &sea, &rao, 0.0).unwrap();
    let load = CraneLoad::new(
        Vector3::new(2e4, -1e4, CONTAINER * G),
        Vector3::new(1e5, 0.0, -3e4),
    );
    run(&mut vessel, &load, 0.01, 10.0, |_| 0.0);
    let saved = vessel.state();
    assert_eq!(saved.len(), STATE_LEN);
    let first = run(&mut vessel, &load, 0.01, 5.0, |v| {
        v.crane_motion().position.z
    });
    let end = vessel.crane_motion();
    vessel.set_state(&saved).unwrap();
    let again = run(&mut vessel, &load, 0.01, 5.0, |v| {
        v.crane_motion().position.z
    });
    assert_eq!(first, again);
    assert_eq!(vessel.crane_motion(), end);
    assert!(vessel.set_state(&saved[..18]).is_err());
    let mut bad = saved;
    bad[4] = f64::NAN;
    assert!(vessel.set_state(&bad).is_err());
    assert_eq!(vessel.crane_motion(), end);
}

/// The reported crane-point velocity and acceleration are the derivatives of its position,
/// with a load in waves (central differences over 10 ms).
#[test]
fn crane_point_rates_are_derivatives_of_its_pose() {
    let p = VesselParams::supply_vessel().with_crane_point(Vector3::new(-20.0, 6.0, -12.0));
    let (sea, rao) = (SeaState::sea_state_4(), ShipResponse::supply_vessel());
    let mut vessel = Vessel::in_waves(p, &sea, &rao, 0.0).unwrap();
    let load = CraneLoad::new(
        Vector3::new(3e4, 2e4, CONTAINER * G),
        Vector3::new(2e5, -1e5, 5e4),
    );
    run(&mut vessel, &load, 0.01, 20.0, |_| 0.0);
    let dt = 0.01;
    let m0 = vessel.crane_motion();
    vessel.step(vessel.time(), dt, &load).unwrap();
    let m1 = vessel.crane_motion();
    vessel.step(vessel.time(), dt, &load).unwrap();
    let m2 = vessel.crane_motion();
    let v = (m2.position - m0.position) / (2.0 * dt);
    let a = (m2.velocity - m0.velocity) / (2.0 * dt);
    let w = (m2.attitude - m0.attitude) / (2.0 * dt);
    let wd = (m2.attitude_rate - m0.attitude_rate) / (2.0 * dt);
    for (name, fd, reported) in [
        ("velocity", v, m1.velocity),
        ("acceleration", a, m1.acceleration),
        ("attitude rate", w, m1.attitude_rate),
        ("attitude acc", wd, m1.attitude_acc),
    ] {
        let err = (fd - reported).norm();
        println!("{name}: reported {reported:.5?}, difference {err:.2e}");
        assert!(
            err < 1e-3 * reported.norm() + 1e-7,
            "{name}: {fd:?} vs {reported:?}"
        );
    }
}
