//! Ship motion from a sea state: the spectrum, the RAOs, determinism and the derivatives.
//!
//! Linear seakeeping says a long record of the ship's heave has the variance
//! integral S(omega) |H3(omega)|^2 d omega, and a sea's significant wave height is 4 sqrt(m0).
//! These tests check both on the sampled motion, and that the motion is a reproducible,
//! smooth function of time whose reported rates and accelerations are its true derivatives.

use cablerobot::rotator::{RotatorMotion, RotatorTrajectory, SinusoidalMotion};
use cablerobot::sea::{
    dnv_jonswap_normalization, Dof, SeaError, SeaState, ShipMotion, ShipResponse, Spectrum,
    WaveSpectrum,
};
use nalgebra::Vector3;

/// Three hours sampled every 0.5 s.
const RECORD: f64 = 3.0 * 3600.0;
const SAMPLE: f64 = 0.5;

/// Mean and variance of `f` sampled over the record.
fn sample_stats(f: impl Fn(f64) -> f64) -> (f64, f64) {
    let n = (RECORD / SAMPLE) as usize;
    let xs: Vec<f64> = (0..n).map(|i| f(i as f64 * SAMPLE)).collect();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    (mean, var)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// |H(omega)|^2 of a degree of freedom of the RAO model, written out here from the formulas of
/// linear seakeeping (not through the code's `rao`): the dynamic amplification
/// |D|^2 = 1 / ((1 - r^2)^2 + (2 zeta r)^2), r = omega T / 2 pi (1 when T = 0), the depth
/// factor e^{-k d} with k = omega^2 / g, and for roll and pitch the wave slope k times
/// kappa sin(beta) or cos(beta).
fn rao_squared(r: &ShipResponse, dof: Dof, omega: f64, heading: f64) -> f64 {
    let k = omega * omega / cablerobot::params::GRAVITY;
    let depth = (-k * r.draft).exp();
    let d2 = |period: f64, zeta: f64| {
        if period == 0.0 {
            return 1.0;
        }
        let x = omega * period / std::f64::consts::TAU;
        1.0 / ((1.0 - x * x).powi(2) + (2.0 * zeta * x).powi(2))
    };
    match dof {
        Dof::Heave => depth * depth * d2(r.heave_period, r.heave_damping),
        Dof::Roll => {
            (r.roll_slope_factor * k * heading.sin() * depth).powi(2)
                * d2(r.roll_period, r.roll_damping)
        }
        Dof::Pitch => (k * heading.cos() * depth).powi(2) * d2(r.pitch_period, r.pitch_damping),
    }
}

/// The long-run variance of `dof`, the integral of S(omega) |H(omega)|^2 over the sea's band,
/// taken here by Simpson's rule (4000 intervals) on the spectrum's density and [`rao_squared`].
fn spectrum_integral(sea: &SeaState, r: &ShipResponse, dof: Dof) -> f64 {
    let spectrum = WaveSpectrum::new(sea).unwrap();
    let (lo, hi) = sea.frequency_range();
    let n = 4000;
    let h = (hi - lo) / n as f64;
    let f = |w: f64| spectrum.density(w) * rao_squared(r, dof, w, sea.heading);
    let inner: f64 = (1..n)
        .map(|i| f(lo + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(lo) + inner + f(hi)) * h / 3.0
}

#[test]
fn heave_sample_variance_matches_the_spectrum_integral() {
    for (name, sea) in [
        ("sea state 4", SeaState::sea_state_4()),
        ("sea state 5", SeaState::sea_state_5()),
    ] {
        let rao = ShipResponse::supply_vessel();
        let ship = ShipMotion::new(&sea, &rao).unwrap();
        let theory = spectrum_integral(&sea, &rao, Dof::Heave);
        // the model's own figure is the same integral
        assert!(relative(ship.heave_variance(), theory) < 1e-6);
        let (mean, sample) = sample_stats(|t| ship.at(t).position.z);
        let err = relative(sample, theory);
        println!(
            "{name}: heave variance sample {sample:.5} m^2, spectrum integral {theory:.5} m^2, \
             discrete {:.5} m^2, error {:.2} %, mean {mean:.2e} m",
            ship.discrete_variance(Dof::Heave),
            100.0 * err
        );
        assert!(
            theory > 0.01,
            "{name}: heave variance {theory} is implausibly small"
        );
        assert!(
            err < 0.05,
            "{name}: sample {sample} vs integral {theory} ({:.1} %)",
            100.0 * err
        );
        assert!(
            mean.abs() < 0.05 * theory.sqrt(),
            "{name}: heave mean {mean} is not ~0"
        );
    }
}

#[test]
fn roll_and_pitch_sample_variances_match_their_integrals() {
    let (sea, rao) = (SeaState::sea_state_4(), ShipResponse::supply_vessel());
    let ship = ShipMotion::new(&sea, &rao).unwrap();
    for (dof, axis) in [(Dof::Roll, 0), (Dof::Pitch, 1)] {
        let theory = spectrum_integral(&sea, &rao, dof);
        assert!(relative(ship.variance(dof), theory) < 1e-6, "{dof:?}");
        let (_, sample) = sample_stats(|t| ship.at(t).attitude[axis]);
        let err = relative(sample, theory);
        println!(
            "{dof:?}: sample std {:.3} deg, theory {:.3} deg, error {:.2} % (variance)",
            sample.sqrt().to_degrees(),
            theory.sqrt().to_degrees(),
            100.0 * err
        );
        assert!(err < 0.05, "{dof:?}: sample {sample} vs integral {theory}");
    }
}

#[test]
fn significant_wave_height_is_four_sqrt_m0() {
    for spectrum in [
        Spectrum::PiersonMoskowitz,
        Spectrum::Jonswap { gamma: 1.0 },
        Spectrum::Jonswap { gamma: 3.3 },
        Spectrum::Jonswap { gamma: 7.0 },
    ] {
        let sea = SeaState::new(2.7, 9.1, 0.0).with_spectrum(spectrum);
        let hs = 4.0 * WaveSpectrum::new(&sea).unwrap().m0().sqrt();
        assert!(
            relative(hs, 2.7) < 1e-6,
            "{spectrum:?}: 4 sqrt(m0) = {hs}, expected 2.7"
        );

        // With heave RAO = 1 the heave is the wave elevation: the components hold the band's
        // energy (99.8 % of m0) and the sampled record gives Hs back.
        let raft = ShipMotion::new(&sea, &ShipResponse::wave_follower()).unwrap();
        let hs_components = 4.0 * raft.discrete_variance(Dof::Heave).sqrt();
        assert!(
            relative(hs_components, 2.7) < 0.005,
            "{spectrum:?}: components give Hs {hs_components}"
        );
        let (_, var) = sample_stats(|t| -raft.at(t).position.z);
        let hs_sampled = 4.0 * var.sqrt();
        println!("{spectrum:?}: Hs from the sampled heave {hs_sampled:.4} m (input 2.7 m)");
        assert!(
            relative(hs_sampled, 2.7) < 0.025,
            "{spectrum:?}: sampled Hs {hs_sampled}"
        );
        // The raft's heave and the wave elevation are the same sum.
        for t in [0.0, 17.3, 1234.5] {
            assert!((raft.wave_elevation(t) + raft.at(t).position.z).abs() < 1e-9);
        }
    }
}

#[test]
fn jonswap_normalization_agrees_with_dnv_approximation() {
    for gamma in [1.0, 2.0, 3.3, 5.0, 7.0] {
        let sea = SeaState::new(1.0, 8.0, 0.0).with_spectrum(Spectrum::Jonswap { gamma });
        let c = WaveSpectrum::new(&sea).unwrap().normalization();
        let dnv = dnv_jonswap_normalization(gamma);
        // DNV's fit is within 1 % up to gamma 5 and drifts to 1.8 % at gamma 7.
        let tol = if gamma <= 5.0 { 0.01 } else { 0.02 };
        assert!(relative(c, dnv) < tol, "gamma {gamma}: C = {c}, DNV {dnv}");
    }
    // The peak of JONSWAP 3.3 is 3.3 times that of Pierson-Moskowitz before normalization.
    let pm =
        WaveSpectrum::new(&SeaState::new(1.0, 8.0, 0.0).with_spectrum(Spectrum::PiersonMoskowitz))
            .unwrap();
    let js = WaveSpectrum::new(&SeaState::new(1.0, 8.0, 0.0)).unwrap();
    let wp = pm.peak_frequency();
    let ratio = js.density(wp) / (js.normalization() * pm.density(wp));
    assert!(relative(ratio, 3.3) < 1e-12, "peak ratio {ratio}");
}

fn bits(m: &RotatorMotion) -> Vec<u64> {
    m.fields()
        .iter()
        .flat_map(|v| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>())
        .collect()
}

#[test]
fn same_seed_same_motion_other_seed_other_motion() {
    let sea = SeaState::sea_state_5().with_seed(42);
    let a = ShipMotion::new(&sea, &ShipResponse::supply_vessel()).unwrap();
    let b = ShipMotion::new(&sea, &ShipResponse::supply_vessel()).unwrap();
    let c = ShipMotion::new(&sea.clone().with_seed(43), &ShipResponse::supply_vessel()).unwrap();
    let mut differs = 0;
    for i in 0..500 {
        let t = i as f64 * 3.7;
        assert_eq!(bits(&a.at(t)), bits(&b.at(t)), "same seed, t = {t}");
        if (a.at(t).position.z - c.at(t).position.z).abs() > 1e-3 {
            differs += 1;
        }
    }
    assert!(
        differs > 400,
        "seeds 42 and 43 agree at {} of 500 samples",
        500 - differs
    );
}

#[test]
fn components_are_pinned_for_a_seed() {
    // The frequencies and phases come from ChaCha8 and IEEE arithmetic only, so they are the
    // same on every platform and every build. If this fails, the generator or the draw order
    // changed and every user's seeded sea changes with it.
    let ship = ShipMotion::new(&SeaState::sea_state_4(), &ShipResponse::supply_vessel()).unwrap();
    let c = ship.components();
    assert_eq!(c.len(), 200);
    let wp = 2.0 * std::f64::consts::PI / 8.8;
    let width = 4.5 * wp / 200.0;
    for (i, comp) in c.iter().enumerate() {
        let lo = 0.5 * wp + width * i as f64;
        assert!(
            comp.omega >= lo && comp.omega < lo + width,
            "component {i} outside its bin"
        );
        assert!((0.0..std::f64::consts::TAU).contains(&comp.phase));
    }
    let pinned: Vec<(u64, u64)> = c[..3]
        .iter()
        .map(|c| (c.omega.to_bits(), c.phase.to_bits()))
        .collect();
    assert_eq!(
        pinned,
        PINNED_SEA_STATE_4_SEED_0,
        "{:?}",
        c[..3]
            .iter()
            .map(|c| (c.omega, c.phase))
            .collect::<Vec<_>>()
    );
}

/// (omega, phase) bits of the first three components of sea state 4 with seed 0:
/// (0.36839043509174, 2.92747251978589), (0.38429583754273, 0.37806658382850),
/// (0.40325197070548, 3.45280679389361).
const PINNED_SEA_STATE_4_SEED_0: [(u64, u64); 3] = [
    (4600307952022730013, 4613774500874639950),
    (4600594478280935876, 4600482262022110951),
    (4600935961617928470, 4614957448495198188),
];

/// Central differences of `f` at `t` with step `h`: (f(t+h) - f(t-h)) / 2h.
fn central(f: impl Fn(f64) -> Vector3<f64>, t: f64, h: f64) -> Vector3<f64> {
    (f(t + h) - f(t - h)) / (2.0 * h)
}

fn check_derivatives(ship: &ShipMotion, label: &str) {
    let h = 1e-4;
    for t in [0.0, 3.3, 61.7, 1000.25] {
        let m = ship.at(t);
        let pairs: [(&str, Vector3<f64>, Vector3<f64>); 4] = [
            (
                "velocity",
                m.velocity,
                central(|s| ship.at(s).position, t, h),
            ),
            (
                "attitude_rate",
                m.attitude_rate,
                central(|s| ship.at(s).attitude, t, h),
            ),
            (
                "acceleration",
                m.acceleration,
                central(|s| ship.at(s).velocity, t, h),
            ),
            (
                "attitude_acc",
                m.attitude_acc,
                central(|s| ship.at(s).attitude_rate, t, h),
            ),
        ];
        for (name, exact, fd) in pairs {
            let scale = exact.norm().max(1e-3);
            assert!(
                (exact - fd).norm() < 1e-5 * scale.max(1.0),
                "{label} t = {t}: {name} {exact:?} vs finite difference {fd:?}"
            );
        }
    }
}

#[test]
fn rates_and_accelerations_are_the_derivatives() {
    let vessel = ShipResponse::supply_vessel();
    let ship = ShipMotion::new(&SeaState::sea_state_5(), &vessel).unwrap();
    check_derivatives(&ship, "reference point");
    // A rotator 20 m aft, 8 m to port and 15 m above the reference point: roll and pitch move
    // it in all three axes.
    let offset = ship
        .clone()
        .with_point(Vector3::new(-20.0, -8.0, -15.0))
        .unwrap();
    check_derivatives(&offset, "offset point");
    let m = offset.at(100.0);
    assert!(
        m.position.x.abs() > 1e-3 && m.velocity.y.abs() > 1e-4,
        "{m:?}"
    );
    check_derivatives(&ShipMotion::paper_heave(), "paper heave");
}

#[test]
fn heading_decides_roll_and_pitch() {
    let vessel = ShipResponse::supply_vessel();
    let std_deg = |sea: &SeaState, dof| {
        ShipMotion::new(sea, &vessel)
            .unwrap()
            .variance(dof)
            .sqrt()
            .to_degrees()
    };
    let head = SeaState::new(1.9, 8.8, 0.0);
    let beam = SeaState::new(1.9, 8.8, std::f64::consts::FRAC_PI_2);
    assert!(std_deg(&head, Dof::Roll) < 1e-9 && std_deg(&head, Dof::Pitch) > 0.5);
    assert!(std_deg(&beam, Dof::Pitch) < 1e-9 && std_deg(&beam, Dof::Roll) > 1.0);
    for (name, sea) in [
        ("SS4", SeaState::sea_state_4()),
        ("SS5", SeaState::sea_state_5()),
    ] {
        let ship = ShipMotion::new(&sea, &vessel).unwrap();
        let roll = ship.variance(Dof::Roll).sqrt().to_degrees();
        let pitch = ship.variance(Dof::Pitch).sqrt().to_degrees();
        let heave = ship.heave_variance().sqrt();
        println!("{name}: std heave {heave:.3} m, roll {roll:.2} deg, pitch {pitch:.2} deg");
        // "A few degrees" of significant amplitude (2 std) in roll and pitch.
        for (what, s) in [("roll", roll), ("pitch", pitch)] {
            assert!(
                (0.5..5.0).contains(&(2.0 * s)),
                "{name}: significant {what} {} deg",
                2.0 * s
            );
        }
    }
}

#[test]
fn paper_heave_mode_follows_the_sinusoid() {
    let ship = ShipMotion::paper_heave();
    let paper = SinusoidalMotion::paper_heave();
    for i in 0..50 {
        let t = 0.173 * i as f64;
        assert_eq!(ship.at(t), paper.at(t));
        let z = (0.5 * std::f64::consts::PI * t).sin();
        assert!((ship.at(t).position.z - z).abs() < 1e-12);
    }
    assert!((ship.heave_variance() - 0.5).abs() < 1e-15);
    let traj: &dyn RotatorTrajectory = &ship;
    assert_eq!(traj.at(0.5), paper.at(0.5));
}

fn invalid_name(e: SeaError) -> (&'static str, f64) {
    match e {
        SeaError::Invalid { name, value, .. } => (name, value),
        other => panic!("expected SeaError::Invalid, got {other:?}"),
    }
}

#[test]
fn bad_parameters_give_typed_errors_naming_the_value() {
    let vessel = ShipResponse::supply_vessel();
    let new = |sea: SeaState| ShipMotion::new(&sea, &vessel).map(|_| ()).unwrap_err();
    let base = SeaState::sea_state_4();

    let e = new(SeaState {
        hs: -1.0,
        ..base.clone()
    });
    assert!(e.to_string().contains("sea.hs = -1"), "{e}");
    assert_eq!(invalid_name(e), ("sea.hs", -1.0));
    assert_eq!(
        invalid_name(new(SeaState {
            hs: f64::INFINITY,
            ..base.clone()
        }))
        .0,
        "sea.hs"
    );
    assert_eq!(
        invalid_name(new(SeaState {
            hs: f64::NAN,
            ..base.clone()
        }))
        .0,
        "sea.hs"
    );
    assert_eq!(
        invalid_name(new(SeaState {
            tp: 0.0,
            ..base.clone()
        })),
        ("sea.tp", 0.0)
    );
    assert_eq!(
        invalid_name(new(SeaState {
            tp: f64::NAN,
            ..base.clone()
        }))
        .0,
        "sea.tp"
    );
    assert_eq!(
        invalid_name(new(SeaState {
            heading: f64::NAN,
            ..base.clone()
        }))
        .0,
        "sea.heading"
    );
    assert_eq!(
        invalid_name(new(base
            .clone()
            .with_spectrum(Spectrum::Jonswap { gamma: 0.9 }))),
        ("sea.gamma", 0.9)
    );
    assert_eq!(
        invalid_name(new(base
            .clone()
            .with_spectrum(Spectrum::Jonswap { gamma: 11.0 }))),
        ("sea.gamma", 11.0)
    );
    assert_eq!(
        new(base.clone().with_components(0)),
        SeaError::Components {
            value: 0,
            max: 100_000
        }
    );
    assert!(matches!(
        new(base.clone().with_components(100_001)),
        SeaError::Components { value: 100_001, .. }
    ));
    assert_eq!(
        new(SeaState {
            omega_range: Some((1.0, 0.5)),
            ..base.clone()
        }),
        SeaError::FrequencyRange { lo: 1.0, hi: 0.5 }
    );
    assert!(matches!(
        new(SeaState {
            omega_range: Some((0.0, 2.0)),
            ..base.clone()
        }),
        SeaError::FrequencyRange { .. }
    ));

    let bad = |r: ShipResponse| invalid_name(ShipMotion::new(&base, &r).map(|_| ()).unwrap_err());
    assert_eq!(
        bad(ShipResponse {
            roll_damping: 0.0,
            ..vessel.clone()
        }),
        ("rao.roll_damping", 0.0)
    );
    assert_eq!(
        bad(ShipResponse {
            heave_period: -7.0,
            ..vessel.clone()
        }),
        ("rao.heave_period", -7.0)
    );
    assert_eq!(
        bad(ShipResponse {
            draft: f64::NAN,
            ..vessel.clone()
        })
        .0,
        "rao.draft"
    );
    assert_eq!(
        bad(ShipResponse {
            roll_slope_factor: -0.1,
            ..vessel.clone()
        })
        .0,
        "rao.roll_slope_factor"
    );

    let ship = ShipMotion::paper_heave();
    assert_eq!(
        invalid_name(
            ship.with_point(Vector3::new(0.0, f64::NAN, 0.0))
                .unwrap_err()
        )
        .0,
        "ship.point.y"
    );
    let mut sine = SinusoidalMotion::paper_heave();
    sine.axes[2][0].omega = f64::INFINITY;
    assert_eq!(
        invalid_name(ShipMotion::sinusoidal(sine).unwrap_err()).0,
        "sine.down.omega"
    );

    // Hs = 0 is a calm sea, not an error.
    let calm = ShipMotion::new(&SeaState { hs: 0.0, ..base }, &vessel).unwrap();
    assert_eq!(calm.at(12.0), RotatorMotion::at_rest());
}

/// Per field (position, attitude, their rates and accelerations), the largest difference of
/// `fast` against `direct` and the largest magnitude of `direct` over `times`.
fn compare(
    times: impl Iterator<Item = f64>,
    fast: impl Fn(f64) -> RotatorMotion,
    direct: impl Fn(f64) -> RotatorMotion,
) -> ([f64; 6], [f64; 6], usize) {
    let mut diff = [0.0f64; 6];
    let mut size = [0.0f64; 6];
    let mut n = 0;
    for t in times {
        let (f, d) = (fast(t).fields(), direct(t).fields());
        for i in 0..6 {
            diff[i] = diff[i].max((f[i] - d[i]).amax());
            size[i] = size[i].max(d[i].amax());
        }
        n += 1;
    }
    (diff, size, n)
}

#[test]
#[ignore = "long study: run by make test"]
fn fast_synthesis_agrees_with_the_direct_sum_over_three_hours() {
    // The fast path (Chebyshev interpolants on fixed windows of time, built from the exact
    // sum) against the plain sum component by component, each quantity's largest difference
    // against its largest magnitude: at irregular times going forward through the whole record
    // (as adaptive steps evaluate), going backward, and at random times (each in a window of
    // its own, so every evaluation builds its window afresh).
    use rand::{Rng, SeedableRng};
    for (name, sea) in [
        ("sea state 4", SeaState::sea_state_4()),
        ("sea state 5, beam", {
            let mut s = SeaState::sea_state_5();
            s.heading = 90f64.to_radians();
            s
        }),
    ] {
        let ship = ShipMotion::new(&sea, &ShipResponse::supply_vessel()).unwrap();
        let forward = (0..).scan(0.0, |t, k: u64| {
            *t += 0.1 + 0.0173 * (k % 17) as f64;
            (*t < RECORD).then_some(*t)
        });
        let backward = (0..3000).map(|k| RECORD - 0.37 * k as f64 - 1e-3 * (k % 7) as f64);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let random: Vec<f64> = (0..3000).map(|_| rng.random::<f64>() * RECORD).collect();
        for (order, times) in [
            (
                "forward",
                Box::new(forward) as Box<dyn Iterator<Item = f64>>,
            ),
            ("backward", Box::new(backward)),
            ("random", Box::new(random.into_iter())),
        ] {
            let (diff, size, n) = compare(
                times,
                |t| ship.reference_at(t),
                |t| ship.reference_at_direct(t),
            );
            let worst = (0..6).map(|i| diff[i] / size[i]).fold(0.0, f64::max);
            eprintln!("{name}, {order} ({n} times): largest difference {worst:.2e} of the largest magnitude");
            assert!(n >= 3000, "{name}, {order}: {n} times");
            for i in 0..6 {
                assert!(size[i] > 0.0, "{name}: field {i} moves");
                assert!(
                    diff[i] <= 1e-12 * size[i],
                    "{name}, {order}: field {i}: {:e} of {:e}",
                    diff[i],
                    size[i]
                );
            }
        }
    }
}

#[test]
fn the_motion_at_a_time_does_not_depend_on_what_was_asked_before() {
    // the same times in order, backwards and shuffled, on a used motion and on fresh copies:
    // the same bits (a host's step sizes, a restored state or a restart change nothing)
    use rand::seq::SliceRandom;
    use rand::SeedableRng;
    let ship = ShipMotion::new(&SeaState::sea_state_4(), &ShipResponse::supply_vessel())
        .unwrap()
        .with_point(Vector3::new(-20.0, -8.0, -15.0))
        .unwrap();
    let times: Vec<f64> = (0..2000).map(|k| 1e-3 * k as f64 * 7.3).collect();
    let in_order: Vec<Vec<u64>> = times.iter().map(|&t| bits(&ship.at(t))).collect();
    let mut shuffled: Vec<usize> = (0..times.len()).collect();
    shuffled.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(3));
    let other = ship.clone();
    for &i in &shuffled {
        assert_eq!(bits(&other.at(times[i])), in_order[i], "t = {}", times[i]);
    }
    for &i in shuffled.iter().rev().take(50) {
        let fresh = ShipMotion::new(&SeaState::sea_state_4(), &ShipResponse::supply_vessel())
            .unwrap()
            .with_point(Vector3::new(-20.0, -8.0, -15.0))
            .unwrap();
        assert_eq!(bits(&fresh.at(times[i])), in_order[i], "t = {}", times[i]);
        assert_eq!(bits(&ship.at(times[i])), in_order[i], "t = {}", times[i]);
    }
    assert_eq!(ship, other, "the cache is not part of the value");
}

#[test]
fn the_motion_can_be_shared_between_threads() {
    fn shared<T: Send + Sync>(_: &T) {}
    let ship = ShipMotion::new(&SeaState::sea_state_4(), &ShipResponse::supply_vessel()).unwrap();
    shared(&ship);
    // two threads evaluating one motion at interleaved times see what one thread sees
    let times: Vec<f64> = (0..4000).map(|k| 0.011 * k as f64).collect();
    let alone: Vec<Vec<u64>> = times.iter().map(|&t| bits(&ship.clone().at(t))).collect();
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|th| {
                let (ship, times) = (&ship, &times);
                s.spawn(move || {
                    let idx: Vec<usize> = (0..times.len()).filter(|i| i % 2 == th).collect();
                    idx.into_iter()
                        .map(|i| (i, bits(&ship.at(times[i]))))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            for (i, b) in h.join().unwrap() {
                assert_eq!(b, alone[i], "t = {}", times[i]);
            }
        }
    });
}

/// The design sea motion of a point (`design_sea = "motion"`) against the motion itself: per
/// axis, half the amplitude is the standard deviation of the point's position over 3 hours
/// and half of A omega^2 that of its acceleration, lever arm included (the exact motion, not
/// the linearisation the rule uses: the angles are a few degrees).
#[test]
fn the_design_sea_of_a_point_is_its_significant_motion_and_acceleration() {
    let vessel = ShipResponse::supply_vessel();
    let sea = SeaState::new(1.9, 8.8, 40f64.to_radians()).with_seed(4);
    let ship = ShipMotion::new(&sea, &vessel)
        .unwrap()
        .with_point(Vector3::new(-6.0, 22.0, -25.0))
        .unwrap();
    let d = ship.design_sea();
    for (k, name) in ["north", "east", "down", "roll", "pitch"]
        .iter()
        .enumerate()
    {
        let pick = |m: &RotatorMotion, acc: bool| match (k, acc) {
            (0..=2, false) => m.position[k],
            (0..=2, true) => m.acceleration[k],
            (_, false) => m.attitude[k - 3],
            (_, true) => m.attitude_acc[k - 3],
        };
        let (_, var) = sample_stats(|t| pick(&ship.at(t), false));
        let (_, var_acc) = sample_stats(|t| pick(&ship.at(t), true));
        let amplitude = d.amplitude[k];
        let acceleration = amplitude * d.frequency[k].powi(2);
        assert!(
            relative(0.5 * amplitude, var.sqrt()) < 0.03,
            "{name}: amplitude {amplitude}, sigma {}",
            var.sqrt()
        );
        assert!(
            relative(0.5 * acceleration, var_acc.sqrt()) < 0.03,
            "{name}: A omega^2 {acceleration}, sigma of the acceleration {}",
            var_acc.sqrt()
        );
    }
    // roll and pitch move the point sideways 25 m above the reference point
    assert!(
        d.amplitude[0] > 0.2 && d.amplitude[1] > 0.2,
        "{:?}",
        d.amplitude
    );
    assert_eq!((d.amplitude[5], d.frequency[5]), (0.0, 0.0));
    // the rule at the reference point: heave's significant amplitude, 2 sqrt(m0)
    let at_origin = ShipMotion::new(&sea, &vessel).unwrap().design_sea();
    let heave = 2.0 * ship.discrete_variance(Dof::Heave).sqrt();
    assert!(relative(at_origin.amplitude[2], heave) < 1e-12);
    assert_eq!(at_origin.amplitude[0], 0.0);
}

#[test]
fn the_sweep_along_a_grid_agrees_with_the_direct_sum() {
    // `reference_sweep` carries each component's phasor from one instant to the next by a
    // complex product (fresh phases every 32 instants); against the plain sum at the same
    // instants it stays within 1e-13 of each quantity's largest magnitude over the first ten
    // minutes (6e-14 here), on a grid forward from 0 as `cablesim reach` takes it, and within
    // the windows' 1e-12 an hour or two on, from a late start and backward (there the instant
    // t0 + k dt is itself rounded to the ulp of t, 5e-13 s at 3600 s, which the carried phasor
    // does not follow), for the crane ship and a placed receiver. `sweep` (the tracked point) agrees with `at`
    // (the windows) within their own 1e-12. Without rates only the pose is summed.
    let mut sea = SeaState::sea_state_5();
    sea.heading = 90f64.to_radians();
    let response = ShipResponse::supply_vessel();
    let placed = cablerobot::sea::Placement {
        north: 5.0,
        east: 30.0,
        heading: 0.3,
    };
    let crane = ShipMotion::new(&sea, &response)
        .unwrap()
        .with_point(Vector3::new(0.0, 22.0, -25.0))
        .unwrap();
    let receiver = ShipMotion::placed(&sea, &response, placed).unwrap();
    for (name, ship) in [("crane", &crane), ("receiver", &receiver)] {
        for (t0, dt, n, bound) in [
            (0.0, 0.1, 6001, 1e-13),
            (3600.0, 0.05, 2000, 1e-12),
            (7200.0, -0.1, 1000, 1e-12),
        ] {
            let times: Vec<f64> = (0..n).map(|j| t0 + j as f64 * dt).collect();
            let swept: Vec<RotatorMotion> = ship.reference_sweep(t0, dt, n, true).collect();
            assert_eq!(swept.len(), n);
            let direct: Vec<RotatorMotion> =
                times.iter().map(|&t| ship.reference_at_direct(t)).collect();
            let (diff, size) = largest_differences(&swept, &direct);
            let worst = (0..6).map(|i| diff[i] / size[i]).fold(0.0, f64::max);
            eprintln!("{name}, from {t0} s by {dt} s: largest difference {worst:.2e} of the largest magnitude");
            for i in 0..6 {
                assert!(
                    diff[i] <= bound * size[i],
                    "{name}, from {t0} s: field {i}: {:e} of {:e}",
                    diff[i],
                    size[i]
                );
            }
            let tracked: Vec<RotatorMotion> = ship.sweep(t0, dt, n).collect();
            let windows: Vec<RotatorMotion> = times.iter().map(|&t| ship.at(t)).collect();
            let (diff, size) = largest_differences(&tracked, &windows);
            for i in 0..6 {
                assert!(diff[i] <= 1e-12 * size[i], "{name}: tracked field {i}");
            }
            for (p, q) in ship.reference_sweep(t0, dt, n, false).zip(&swept) {
                assert_eq!((p.position, p.attitude), (q.position, q.attitude));
                let summed = [
                    p.velocity.z,
                    p.acceleration.z,
                    p.attitude_rate.x,
                    p.attitude_acc.y,
                ];
                assert!(summed.iter().all(|v| v.is_nan()), "{name}: {p:?}");
            }
        }
    }
}

/// Per field of [`RotatorMotion::fields`], the largest difference of `a` from `b` and the
/// largest magnitude of `b` (the fields that do not move given 1, so that they must agree to
/// 0).
fn largest_differences(a: &[RotatorMotion], b: &[RotatorMotion]) -> ([f64; 6], [f64; 6]) {
    let mut diff = [0.0f64; 6];
    let mut size = [0.0f64; 6];
    for (x, y) in a.iter().zip(b) {
        let (f, d) = (x.fields(), y.fields());
        for i in 0..6 {
            diff[i] = diff[i].max((f[i] - d[i]).amax());
            size[i] = size[i].max(d[i].amax());
        }
    }
    for s in &mut size {
        if *s == 0.0 {
            *s = 1.0;
        }
    }
    (diff, size)
}
