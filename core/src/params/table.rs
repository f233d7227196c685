//! The parameter table: every field of [`Params`] as one named row, in the FMU's order. It is
//! the one list behind the FMU's parameters (value references, start values, get, set, FMU
//! state), [`Params::set`] and the scenario files' `[params]` names, and the docs.

#![allow(clippy::needless_range_loop)] // one index names a row and picks its element

use super::{AllocationMethod, ContactModel, Method, Params, Switching};
use crate::control::{law_parameter_description, law_rows, LawId};
use crate::names::{BODIES, POSE, ROTATOR_AXES as AXES, XYZ};
use crate::plant::winch::{CableModel, WinchModel};
use crate::table::{row, row_at, Kind, Row, Value, NO_RANGE};

/// An Integer parameter that codes an enumeration: `code` reads the field's code and `pick`
/// sets the field from a code within the row's range `0..=max` (the range check comes first).
macro_rules! enumeration {
    ($name:expr, $max:expr, $desc:expr, |$p:ident| $code:expr, |$q:ident, $v:ident| $pick:expr) => {
        Row::new(
            $name,
            "",
            Kind::Integer,
            (Some(0.0), Some($max as f64)),
            $desc,
            |$p, _| Value::Integer($code),
            |$q, _, value| match value {
                Value::Integer($v) => {
                    $pick;
                    Ok(())
                }
                other => Err(other),
            },
        )
    };
}

/// A row whose value must be finite and greater than 0.
fn positive(row: Row<Params>) -> Row<Params> {
    row.positive()
}

/// A row whose value must be finite and at least 0.
fn non_negative(row: Row<Params>) -> Row<Params> {
    row.non_negative()
}

fn build() -> Vec<Row<Params>> {
    let mut r: Vec<Row<Params>> = Vec::new();
    let rows = &mut r;
    rows.push(positive(row!(
        Real,
        "spreader.mass",
        "kg",
        NO_RANGE,
        "Mass of the upper spreader B (Table I)",
        |p| p.spreader.mass
    )));
    rows.push(positive(row!(
        Real,
        "effector.mass",
        "kg",
        NO_RANGE,
        "Mass of the end-effector C with its load (Table I)",
        |p| p.effector.mass
    )));
    for i in 0..3 {
        rows.push(positive(row_at!(
            Real,
            i,
            format!("spreader.inertia[{}]", i + 1),
            "kg.m2",
            NO_RANGE,
            format!(
                "Principal moment of inertia {} of B about its body axes",
                i + 1
            ),
            |p, i| p.spreader.inertia[i]
        )));
    }
    for i in 0..3 {
        rows.push(positive(row_at!(
            Real,
            i,
            format!("effector.inertia[{}]", i + 1),
            "kg.m2",
            NO_RANGE,
            format!(
                "Principal moment of inertia {} of C about its body axes",
                i + 1
            ),
            |p, i| p.effector.inertia[i]
        )));
    }
    for i in 0..12 {
        for k in 0..3 {
            rows.push(row_at!(
                Real,
                3 * i + k,
                format!("anchor.rotator[{}].{}", i + 1, XYZ[k]),
                "m",
                NO_RANGE,
                format!(
                    "Rotator attachment point A_{} of cable {}, {} in A (Table I)",
                    i + 1,
                    i + 1,
                    XYZ[k]
                ),
                |p, j| p.geometry.rotator[j / 3][j % 3]
            ));
        }
    }
    for i in 0..12 {
        for k in 0..3 {
            rows.push(row_at!(
                Real,
                3 * i + k,
                format!("anchor.spreader[{}].{}", i + 1, XYZ[k]),
                "m",
                NO_RANGE,
                format!(
                    "Spreader attachment point B_{} of cable {}, {} in B (Table I)",
                    i + 1,
                    i + 1,
                    XYZ[k]
                ),
                |p, j| p.geometry.spreader[j / 3][j % 3]
            ));
        }
    }
    for i in 0..6 {
        for k in 0..3 {
            rows.push(row_at!(
                Real,
                3 * i + k,
                format!("anchor.effector[{}].{}", i + 1, XYZ[k]),
                "m",
                NO_RANGE,
                format!(
                    "End-effector pulley point C_{} (cable {} runs over it), {} in C (Table I)",
                    i + 1,
                    i + 7,
                    XYZ[k]
                ),
                |p, j| p.geometry.effector[j / 3][j % 3]
            ));
        }
    }
    for i in 0..12 {
        rows.push(positive(row_at!(
            Real,
            i,
            format!("control.lambda[{}]", i + 1),
            "1/s",
            NO_RANGE,
            format!("Sliding surface slope Lambda_{} (Eq. 27)", i + 1),
            |p, i| p.control.laws.sliding_mode.lambda[i]
        )));
    }
    for i in 0..12 {
        rows.push(non_negative(row_at!(
            Real,
            i,
            format!("control.eta[{}]", i + 1),
            accel_unit(i),
            NO_RANGE,
            format!(
                "Reaching margin eta_{} (Eq. 31; an acceleration of its coordinate)",
                i + 1
            ),
            |p, i| p.control.laws.sliding_mode.eta[i]
        )));
    }
    for i in 0..12 {
        rows.push(non_negative(row_at!(Real, i, format!("control.k[{}]", i + 1), accel_unit(i), NO_RANGE, format!(
                    "Switching gain k_{} used when control.auto_gains is false (K sat(s/Phi) is an acceleration of its coordinate)",
                    i + 1
                ), |p, i| p.control.laws.sliding_mode.k[i])));
    }
    rows.push(row!(
        Boolean,
        "control.auto_gains",
        "",
        NO_RANGE,
        "Derive the gains k_i from the sea bound (Eq. 31, 35) when true; use control.k otherwise",
        |p| p.control.laws.sliding_mode.auto_gains
    ));
    rows.push(positive(row!(
        Real,
        "control.phi",
        "",
        NO_RANGE,
        "Boundary layer thickness Phi of sat(s/Phi) (Eq. 32; the paper gives none)",
        |p| p.control.laws.sliding_mode.phi
    )));
    rows.push(enumeration!(
        "control.switching",
        1,
        "Switching function: 0 = sat(s/Phi) boundary layer (Eq. 32), 1 = sgn(s) (Eq. 30, chatters)",
        |p| match p.control.laws.sliding_mode.switching {
            Switching::Saturation => 0,
            Switching::Sign => 1,
        },
        |p, v| {
            p.control.laws.sliding_mode.switching = if v == 0 {
                Switching::Saturation
            } else {
                Switching::Sign
            }
        }
    ));
    // the control law, its range and documentation from the list of laws, then each law's
    // own rows (value references are pinned by name, so their place here is free)
    let codes = LawId::ALL.iter().map(|l| l.code());
    let (lo, hi) = (codes.clone().min(), codes.max());
    rows.push(Row::element(
        0,
        "control.law",
        "",
        Kind::Integer,
        (lo.map(f64::from), hi.map(f64::from)),
        law_parameter_description(),
        |p, _| Value::Integer(p.control.law.code()),
        |p, _, v| match v {
            // the row's range holds only codes of the list
            Value::Integer(code) => {
                if let Some(l) = LawId::from_code(code) {
                    p.control.law = l;
                }
                Ok(())
            }
            other => Err(other),
        },
    ));
    rows.extend(law_rows::<Params>());
    rows.push(enumeration!(
        "control.allocation",
        1,
        "How the wrench becomes tensions: 0 = exact, the paper's T = J^-1 w (the plant clips what leaves the limits); 1 = feasible (default), tensions within [cable.tension_min + control.allocation_margin, cable.tension_max - control.allocation_margin] closest to the wrench, end-effector rows first (exactly J^-1 w where that lies within)",
        |p| match p.control.allocation.method {
                AllocationMethod::Exact => 0,
                AllocationMethod::Feasible => 1,
            },
        |p, v| {
                p.control.allocation.method = if v == 0 { AllocationMethod::Exact } else { AllocationMethod::Feasible }
        }
    ));
    rows.push(row!(
        Real,
        "control.allocation_margin",
        "N",
        NO_RANGE,
        "Margin the feasible allocation keeps from each tension limit",
        |p| p.control.allocation.margin
    ));
    for (i, (name, what)) in [
        ("effector", "the end-effector's six rows (first priority)"),
        (
            "spreader_position",
            "the spreader's force rows (its position; second priority)",
        ),
        (
            "spreader_attitude",
            "the spreader's moment rows (its attitude; second priority with its position, per unit of acceleration)",
        ),
    ]
    .into_iter()
    .enumerate()
    {
        rows.push(row_at!(Real, i, format!("control.allocation_weight_{name}"), "", NO_RANGE, format!(
                    "Weight of the feasible allocation on the squared wrench residual of {what}"
                ), |p, i| p.control.allocation.weights[i]));
    }
    for (i, axis) in ["x", "y"].into_iter().enumerate() {
        rows.push(non_negative(row_at!(Real, i, format!("control.spreader_lean_{axis}"), "", NO_RANGE, format!(
                    "The spreader's lean along {axis}: its set point moves sideways by this fraction of 2 L f_{axis} / |f_z| (L the height between the spreader's and the end-effector's set points, f the cables' force that holds the end-effector at its set point), so that the pulley cables can pull the end-effector the way the rotator's tilt and accelerations ask (docs/control.md, the crane top); 0 = no lean"
                ), |p, i| p.control.spreader_lean[i])));
    }
    rows.push(non_negative(row!(
        Real,
        "control.period",
        "s",
        NO_RANGE,
        "Controller sample period; 0 = continuous (evaluated at every integrator stage)",
        |p| p.control.period
    )));
    rows.push(enumeration!(
        "control.governor",
        1,
        "Reference governor: 0 = off (default; the law tracks the targets as given), 1 = on: the set point the law tracks is shaped so that the wrench following it needs stays within the cables' reach and the drives' band over control.governor_horizon, giving up the end-effector's yaw first, then its lateral position, and never its height above a connected deck (docs/control.md, the governor)",
        |p| i32::from(p.control.governor.enabled),
        |p, v| p.control.governor.enabled = v == 1
    ));
    rows.push(positive(row!(
        Real,
        "control.governor_horizon",
        "s",
        NO_RANGE,
        "How far ahead the governor checks that the drives' band stays reachable, and the time constant over which it brings a shaped set point back to the targets (default 2 s: a quarter of the shortest wave period of the study's hard cells)",
        |p| p.control.governor.horizon
    )));
    rows.push(positive(row!(
        Real,
        "control.setdown_ramp",
        "s",
        NO_RANGE,
        "With contact.model = 1: the time over which, on touchdown, the demanded vertical force on the end-effector goes from the law's to the hold-down force (a smoothstep; default 2 s; docs/control.md, set-down)",
        |p| p.control.setdown.ramp
    )));
    rows.push(non_negative(row!(
        Real,
        "control.setdown_margin",
        "N",
        NO_RANGE,
        "With contact.model = 1: the hold-down tension of the end-effector's six pulley cables once set down, above the lowest the allocation keeps (cable.tension_min + control.allocation_margin, feasible; cable.tension_min, exact); the deck carries the rest of the weight (default 100 N; docs/control.md, set-down)",
        |p| p.control.setdown.margin
    )));
    for i in 0..6 {
        let unit = if i < 3 { "m" } else { "rad" };
        rows.push(non_negative(row_at!(Real, i, format!("sea.amplitude.{}", AXES[i]), unit, NO_RANGE, format!("Design sea motion: amplitude of the rotator's {} motion behind the disturbance bound (Eq. 35)", AXES[i]), |p, i| p.control.laws.sliding_mode.sea.amplitude[i])));
    }
    for i in 0..6 {
        rows.push(non_negative(row_at!(
            Real,
            i,
            format!("sea.frequency.{}", AXES[i]),
            "rad/s",
            NO_RANGE,
            format!(
                "Design sea motion: angular frequency of the rotator's {} motion (Eq. 35)",
                AXES[i]
            ),
            |p, i| p.control.laws.sliding_mode.sea.frequency[i]
        )));
    }
    rows.push(row!(
        Real,
        "cable.tension_min",
        "N",
        NO_RANGE,
        "Lowest tension a cable holds; commands below it are clipped and flagged slack",
        |p| p.cable.tension_min
    ));
    rows.push(row!(
        Real,
        "cable.tension_max",
        "N",
        NO_RANGE,
        "Highest tension a winch applies; commands above it are clipped and flagged saturated",
        |p| p.cable.tension_max
    ));
    rows.push(enumeration!(
        "solver.method",
        2,
        "Integrator: 0 = fixed-step RK4 (steps of solver.step), 1 = Bogacki-Shampine 3(2) with error control (default; with winch drives, winch.model = 1, the Rosenbrock-W method ROS34PW2, linearly implicit in the cables' dashpots), 2 = Dormand-Prince 5(4) with error control",
        |p| match p.solver.method {
                Method::Rk4 => 0,
                Method::Bs32 => 1,
                Method::Dp54 => 2,
            },
        |p, v| {
                p.solver.method = match v {
                    0 => Method::Rk4,
                    1 => Method::Bs32,
                    _ => Method::Dp54,
                }
        }
    ));
    rows.push(positive(row!(Real, "solver.tolerance", "", NO_RANGE, "Local error allowed per step of the error-controlled methods, on each component of the inertial state (m, m/s, quaternion, rad/s); the host's fmi2SetupExperiment tolerance replaces the default", |p| p.solver.tolerance)));
    rows.push(non_negative(row!(Real, "solver.step", "s", NO_RANGE, "RK4: the fixed internal step (0 = 1 ms); error-controlled methods: the largest step (0 = no bound but the communication points and control samples). Each communication step is split into steps that end on it", |p| p.solver.step)));
    rows.push(positive(row!(
        Real,
        "solver.max_condition",
        "",
        NO_RANGE,
        "Largest accepted condition number of the structure matrix J at the initial state",
        |p| p.solver.max_condition
    )));
    rows.push(row!(
        Real,
        "gravity",
        "m/s2",
        NO_RANGE,
        "Gravitational acceleration, +down in N",
        |p| p.gravity
    ));
    for (b, body) in BODIES.iter().enumerate() {
        for i in 0..6 {
            let unit = if i < 3 { "m" } else { "rad" };
            rows.push(row_at!(
                Real,
                6 * b + i,
                format!("initial.{body}.{}", POSE[i]),
                unit,
                NO_RANGE,
                format!(
                    "Initial {body} {} relative to the rotator, in A (at rest relative to A, or moving with the targets' rates given for the start: docs/control.md, the start of a task's case)",
                    POSE[i]
                ),
                |p, j| p.initial[j]
            ));
        }
    }
    drive_rows(rows);
    contact_rows(rows);
    r
}

/// The elastic cables and the winch drives (core/src/plant/winch.rs; docs/model.md, "Winches and
/// cables"). Every figure of a wire or a drive has no default (0 = not given, refused by name
/// where the chosen rung needs it); the damping ratio's is the OSP lars winch model's.
fn drive_rows(rows: &mut Vec<Row<Params>>) {
    rows.push(enumeration!(
        "cable.model",
        1,
        "What a cable is: 0 = rigid and massless, the paper's (default); 1 = elastic, an axial spring-dashpot of cable.ea with cable.damping_ratio, slack when shorter than its payout. With winch.model = 0 an elastic cable carries the commanded tension at once and its stretch is an output",
        |p| match p.wire.model {
            CableModel::Ideal => 0,
            CableModel::Elastic => 1,
        },
        |p, v| p.wire.model = if v == 0 { CableModel::Ideal } else { CableModel::Elastic }
    ));
    rows.push(non_negative(row!(Real, "cable.ea", "N", NO_RANGE, "Axial stiffness EA of the wire, the same on all 12 cables (for steel wire rope about 4.0e10 N/m2 times the diameter squared: 2.6 MN for 8 mm, 23 MN for 24 mm). No default: 0 = not given, refused when cable.model = 1", |p| p.wire.ea)));
    rows.push(non_negative(row!(Real, "cable.damping_ratio", "", NO_RANGE, "Axial damping of each cable as a ratio of the critical damping 2 sqrt(k m) of its stiffness k = EA / payout with the mass m = T / g its tension carries at the start (default 0.5, the OSP lars winch model's wire damping)", |p| p.wire.damping_ratio)));
    rows.push(enumeration!(
        "winch.model",
        1,
        "What drives the cables: 0 = ideal winches, any tension at once (default); 1 = drum drives with inertia, friction, a torque lag and torque, speed and power limits, through elastic cables (needs cable.model = 1)",
        |p| match p.winch.model {
            WinchModel::Ideal => 0,
            WinchModel::Drive => 1,
        },
        |p, v| p.winch.model = if v == 0 { WinchModel::Ideal } else { WinchModel::Drive }
    ));
    // a drive's figures: no default, 0 = not given (validated by name when winch.model = 1)
    macro_rules! figure {
        ($name:expr, $unit:expr, $desc:expr, |$p:ident| $place:expr) => {
            rows.push(non_negative(row!(
                Real,
                $name,
                $unit,
                NO_RANGE,
                concat!(
                    $desc,
                    ". No default: 0 = not given, refused when winch.model = 1"
                ),
                |$p| $place
            )))
        };
    }
    figure!(
        "winch.drum_radius",
        "m",
        "Drum radius r (payout rate = -r w, w positive hauling in)",
        |p| p.winch.drum_radius
    );
    figure!(
        "winch.inertia",
        "kg.m2",
        "Drum inertia J with the motor and gear reflected to the drum",
        |p| p.winch.inertia
    );
    figure!(
        "winch.bandwidth",
        "Hz",
        "Bandwidth of the motor torque's first-order lag behind its command",
        |p| p.winch.bandwidth
    );
    figure!(
        "winch.torque_max",
        "N.m",
        "Motor torque limit at the drum; the law's tensions are held below torque_max / r",
        |p| p.winch.torque_max
    );
    figure!(
        "winch.speed_max",
        "m/s",
        "Line speed limit r |w|, held by the drive's speed governor",
        |p| p.winch.speed_max
    );
    figure!(
        "winch.power_max",
        "W",
        "Motor power limit |tau w| at the drum",
        |p| p.winch.power_max
    );
    rows.push(non_negative(row!(
        Real,
        "winch.friction",
        "N.m.s",
        NO_RANGE,
        "Viscous friction b of the drum, torque b w against its speed (default 0: none)",
        |p| p.winch.friction
    )));
    rows.push(non_negative(row!(
        Real,
        "winch.tension_gain",
        "",
        NO_RANGE,
        "K_p of the drive's tension loop: torque r K_p (T_d - T) (0 = the default, per cable: max(1, (w_t / w_n)^2 - 1) with the drum-cable mode w_n = sqrt(EA r^2 / (l J)) and w_t = max(sqrt(2) w_n, 2 pi winch.bandwidth / 4); docs/model.md)",
        |p| p.winch.tension_gain
    )));
    rows.push(non_negative(row!(Real, "winch.tension_integral", "1/s", NO_RANGE, "K_i of the drive's tension loop: torque r K_i integral(T_d - T), frozen while a limit holds (0 = the default, per cable: w_t / 200)", |p| p.winch.tension_integral)));
    rows.push(non_negative(row!(Real, "winch.speed_gain", "1/s", NO_RANGE, "k_w of the drive: torque J k_w (w_f - w) toward the drum speed w_f that keeps the stretch (0 = the default, per cable: 1.4 w_n sqrt(1 + K_p), a damping ratio of 0.7)", |p| p.winch.speed_gain)));
    rows.push(row!(
        Boolean,
        "deck.connected",
        "",
        NO_RANGE,
        "A receiving deck is connected to the inputs deck.* (its pose and rates in A); false (default): nothing reads them",
        |p| p.deck.connected
    ));
}

/// The load's contact with the receiving deck (core/src/plant/contact.rs; docs/model.md, "Contact
/// with the deck"), and the wire's breaking force. No figure of the box or the normal law has a
/// default: no source for a steel deck with timber dunnage could be cited (0 = not given,
/// refused by name when contact.model = 1).
fn contact_rows(rows: &mut Vec<Row<Params>>) {
    rows.push(enumeration!(
        "contact.model",
        1,
        "Contact of the load with the receiving deck: 0 = none (default: the load passes through the deck); 1 = deck: a box fixed to the end-effector (contact.box.*) whose four bottom corners meet the plane of the deck inputs deck.* (with deck.connected), with Hunt-Crossley normal forces and regularised Coulomb friction acting on the end-effector",
        |p| match p.contact.model {
            ContactModel::None => 0,
            ContactModel::Deck => 1,
        },
        |p, v| p.contact.model = if v == 0 { ContactModel::None } else { ContactModel::Deck }
    ));
    for (i, axis) in XYZ.iter().enumerate() {
        rows.push(non_negative(row_at!(Real, i, format!("contact.box.half_{axis}"), "m", NO_RANGE, format!("Half size of the load's box along C's {axis} axis. No default: 0 = not given, refused when contact.model = 1"), |p, i| p.contact.half[i])));
    }
    for (i, axis) in XYZ.iter().enumerate() {
        rows.push(row_at!(Real, i, format!("contact.box.offset_{axis}"), "m", NO_RANGE, format!("The box's centre from C's origin, {axis} in C (its bottom, the face that meets the deck, is its +z face: C's z points down when level)"), |p, i| p.contact.offset[i]));
    }
    rows.push(non_negative(row!(Real, "contact.stiffness", "", NO_RANGE, "Stiffness k of the normal force per corner, F_n = k d^e (1 + c d') at the depth d below the deck and its rate d' (Hunt-Crossley), in N/m^e (N/m for e = 1; no unit declared, since it depends on e). No default: 0 = not given, refused when contact.model = 1", |p| p.contact.stiffness)));
    rows.push(non_negative(row!(Real, "contact.exponent", "", NO_RANGE, "Exponent e of the depth in the normal force (1 linear, 1.5 Hertz; 1 to 3). No default: 0 = not given, refused when contact.model = 1", |p| p.contact.exponent)));
    rows.push(non_negative(row!(Real, "contact.damping", "s/m", NO_RANGE, "Damping c of the normal force, F_n = k d^e (1 + c d'): the coefficient of restitution at a low impact speed v is about 1 - (2/3) c v. No default: 0 = not given, refused when contact.model = 1", |p| p.contact.damping)));
    rows.push(non_negative(row!(Real, "contact.friction", "", NO_RANGE, "Coulomb friction coefficient mu between the box's corners and the deck (0 = frictionless, the default; steel on dry wood is commonly given as 0.2 to 0.6)", |p| p.contact.friction)));
    rows.push(positive(row!(Real, "contact.stick_speed", "m/s", NO_RANGE, "Regularisation speed v_s of a corner's friction in its first step on the deck, before it has a stick point (F_t = -mu F_n v_t / max(|v_t|, v_s)), and the slip speed below which a test counts a corner as sticking; after that step the corner is tied to its stick point (docs/model.md, \"Contact with the deck\"; default 0.01 m/s)", |p| p.contact.stick_speed)));
    rows.push(non_negative(row!(Real, "cable.breaking_force", "N", NO_RANGE, "Minimum breaking force of the wire, against which the snatch after a slack episode is judged. No default: 0 = not given", |p| p.cable.breaking_force)));
}

/// The unit of an acceleration of coordinate `i` of the 12 (x, y, z, roll, pitch, yaw of B,
/// then of C): the sliding surface s has the units of the coordinate's rate, so the gains k_i
/// and margins eta_i of K sat(s/Phi) are m/s2 for the positions and rad/s2 for the angles.
fn accel_unit(i: usize) -> &'static str {
    if i % 6 < 3 {
        "m/s2"
    } else {
        "rad/s2"
    }
}

/// Every parameter of [`Params`], in the FMU's order, built on each call: the core keeps no
/// static of its own (a static inside the FMU's library must be freed at unload, which only
/// the FMI layer knows how to do), so a caller keeps the rows it uses often.
pub fn param_rows() -> Vec<Row<Params>> {
    build()
}

/// The row named `name`.
pub fn param_row(name: &str) -> Option<Row<Params>> {
    param_rows().into_iter().find(|r| r.name == name)
}
