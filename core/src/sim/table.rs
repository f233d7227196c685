//! The output table: every output of the closed loop as one named row, in the FMU's order. It
//! is the one list behind the FMU's outputs and the trajectory CSV's columns.

#![allow(clippy::needless_range_loop)] // one index names a row and picks its element

use super::Outputs;
use crate::names::{BODIES, NED, POSE, POSE_RATES};
use crate::plant::contact::{CLEAR_TIME, CORNERS, SEAT_TIME};
use crate::plant::kinematics::CABLES;
use crate::table::{Kind, Read, Row, Value};

fn build() -> Vec<Row<Outputs>> {
    let mut rows = Vec::new();
    let mut add = |name: String,
                   kind: Kind,
                   unit: &'static str,
                   desc: String,
                   index: usize,
                   get: Read<Outputs>| {
        rows.push(Row::output_read(name, unit, kind, desc, index, get));
    };
    use Kind::{Boolean, Integer, Real};
    for i in 0..CABLES {
        let c = i + 1;
        add(format!("cable[{c}].tension"), Real, "N", format!("Tension cable {c} carries: the command clipped to [cable.tension_min, cable.tension_max] on ideal winches, the elastic cable's with drives (winch.model = 1)"), i, Read::Real(|o, i| o.tension[i]));
        add(
            format!("cable[{c}].tension_cmd"),
            Real,
            "N",
            format!("Tension of cable {c} commanded by the sliding-mode controller"),
            i,
            Read::Real(|o, i| o.tension_cmd[i]),
        );
        add(
            format!("cable[{c}].length"),
            Real,
            "m",
            format!("Length of cable {c} (over the pulley for cables 7-12)"),
            i,
            Read::Real(|o, i| o.length[i]),
        );
        add(
            format!("cable[{c}].length_rate"),
            Real,
            "m/s",
            format!("Pay-out rate of cable {c}"),
            i,
            Read::Real(|o, i| o.length_rate[i]),
        );
        add(
            format!("cable[{c}].slack"),
            Boolean,
            "",
            format!("Cable {c}: commanded tension below cable.tension_min during the last step"),
            i,
            Read::Value(|o, i| Value::Boolean(o.slack[i])),
        );
        add(
            format!("cable[{c}].saturated"),
            Boolean,
            "",
            format!("Cable {c}: commanded tension above cable.tension_max during the last step"),
            i,
            Read::Value(|o, i| Value::Boolean(o.saturated[i])),
        );
    }
    for (b, body) in BODIES.iter().enumerate() {
        for i in 0..6 {
            let unit = if i < 3 { "m" } else { "rad" };
            add(
                format!("{body}.{}", POSE[i]),
                Real,
                unit,
                format!("{body} {} relative to the rotator, in A", POSE[i]),
                6 * b + i,
                Read::Real(|o, i| o.x[i]),
            );
        }
        for i in 0..6 {
            let unit = if i < 3 { "m/s" } else { "rad/s" };
            add(
                format!("{body}.{}", POSE_RATES[i]),
                Real,
                unit,
                format!("Rate of {body}.{} relative to the rotator, in A", POSE[i]),
                6 * b + i,
                Read::Real(|o, i| o.x_dot[i]),
            );
        }
    }
    for i in 0..3 {
        add(
            format!("effector.{}", NED[i]),
            Real,
            "m",
            format!(
                "End-effector origin O_C, {} coordinate in the inertial frame N",
                NED[i]
            ),
            i,
            Read::Real(|o, i| o.effector_ned[i]),
        );
    }
    for i in 0..3 {
        add(
            format!("rotator.force.{}", NED[i]),
            Real,
            "N",
            format!(
                "Cables' force on the rotator (ship), {} component in N",
                NED[i]
            ),
            i,
            Read::Real(|o, i| o.rotator_force[i]),
        );
    }
    for i in 0..3 {
        add(
            format!("rotator.moment.{}", NED[i]),
            Real,
            "N.m",
            format!(
                "Cables' moment on the rotator about O_A, {} component in N",
                NED[i]
            ),
            i,
            Read::Real(|o, i| o.rotator_moment[i]),
        );
    }
    add(
        "control.error_norm".into(),
        Real,
        "",
        "Norm of the tracking error x - x_d (m and rad mixed)".into(),
        0,
        Read::Real(|o, _| o.error_norm()),
    );
    add(
        "control.surface_norm".into(),
        Real,
        "",
        "Norm of the control law's signal: the sliding surface s (Eq. 27) for each law of control.law".into(),
        0,
        Read::Real(|o, _| o.signal_norm()),
    );
    add("control.slack_count".into(), Integer, "", "Controller evaluations in the last step whose command was below cable.tension_min, summed over cables".into(), 0, Read::Value(|o, _| Value::Integer(o.slack_count.min(i32::MAX as u32) as i32)));
    add("control.saturated_count".into(), Integer, "", "Controller evaluations in the last step whose command was above cable.tension_max, summed over cables".into(), 0, Read::Value(|o, _| Value::Integer(o.saturated_count.min(i32::MAX as u32) as i32)));
    add("control.tension_margin_low".into(), Real, "N", "Least commanded tension minus cable.tension_min over the cables (negative: a cable was asked to push)".into(), 0, Read::Real(|o, _| o.tension_margin_low));
    add("control.tension_margin_high".into(), Real, "N", "Least cable.tension_max minus commanded tension over the cables (negative: a winch was asked for more than it has)".into(), 0, Read::Real(|o, _| o.tension_margin_high));
    add("control.allocation_active".into(), Boolean, "", "The feasible allocation's tension bounds bound at a controller evaluation of the last step: the wrench is met in the weighted least-squares sense, not exactly".into(), 0, Read::Value(|o, _| Value::Boolean(o.allocation_active)));
    add(
        "control.allocation_count".into(),
        Integer,
        "",
        "Controller evaluations in the last step where the feasible allocation's bounds bound"
            .into(),
        0,
        Read::Value(|o, _| Value::Integer(o.allocation_count.min(i32::MAX as u32) as i32)),
    );
    add("control.residual_effector_force".into(), Real, "N", "Norm of the end-effector force rows of the wrench residual J T - w of the applied tensions (first priority)".into(), 0, Read::Real(|o, _| o.residual.effector_force));
    add("control.residual_effector_moment".into(), Real, "N.m", "Norm of the end-effector moment rows of the wrench residual J T - w of the applied tensions (first priority)".into(), 0, Read::Real(|o, _| o.residual.effector_moment));
    add("control.residual_spreader_position".into(), Real, "N", "Norm of the spreader force rows of the wrench residual J T - w of the applied tensions (second priority)".into(), 0, Read::Real(|o, _| o.residual.spreader_position));
    add("control.residual_spreader_attitude".into(), Real, "N.m", "Norm of the spreader moment rows of the wrench residual J T - w of the applied tensions (third priority)".into(), 0, Read::Real(|o, _| o.residual.spreader_attitude));
    drive_rows(&mut add);
    add("control.governor_active".into(), Boolean, "", "The reference governor (control.governor = 1) shapes the set point the law tracks: it differs from the targets given, or a bound shaped it at the last governor sample".into(), 0, Read::Value(|o, _| Value::Boolean(o.governor_active)));
    add("control.governor_reason".into(), Integer, "", "What shaped the governed set point at the last governor sample, bits as winch[i].limit: 1 torque (the drives' holding torque), 2 line speed, 4 power, 8 reach (the cables' tension limits), 16 geometry (the end-effector's cables near singular); 0 = nothing".into(), 0, Read::Value(|o, _| Value::Integer(i32::from(o.governor_reason))));
    for (i, n) in crate::names::POSE.iter().enumerate() {
        add(format!("control.governor_offset.{n}"), Real, crate::names::motion_unit(0, i < 3), format!("The governed end-effector set point's {n} less the target's, in A (0 while the governor is off or idle)"), i, Read::Real(|o, i| o.governor_offset[i]));
    }
    contact_rows(&mut add);
    rows
}

/// The load's contact with the receiving deck (core/src/plant/contact.rs, core/src/sim/contact.rs);
/// all zero with contact.model = 0.
fn contact_rows(add: &mut impl FnMut(String, Kind, &'static str, String, usize, Read<Outputs>)) {
    use Kind::{Integer, Real};
    for i in 0..CORNERS {
        let c = i + 1;
        add(format!("contact.corner[{c}].force"), Real, "N", format!("Normal force of the deck on bottom corner {c} of the load's box (1 +x+y, 2 -x+y, 3 -x-y, 4 +x-y in C; never negative; contact.model = 1)"), i, Read::Real(|o, i| o.contact.corner_force[i]));
    }
    for i in 0..3 {
        add(
            format!("contact.force.{}", NED[i]),
            Real,
            "N",
            format!("The load's force on the receiving deck (normal forces and friction summed over the corners; the deck's force on the end-effector is its opposite), {} component in N", NED[i]),
            i,
            Read::Real(|o, i| o.contact.force[i]),
        );
    }
    add("contact.state".into(), Integer, "", format!("Contact of the load with the deck: 0 clear, 1 touching (a corner at or below the deck, or one less than {CLEAR_TIME} s ago), 2 seated (all four corners touching for {SEAT_TIME} s without a break, and not fewer than four for {CLEAR_TIME} s since)"), 0, Read::Value(|o, _| Value::Integer(o.contact.monitor.state.code())));
    add("contact.impact_speed".into(), Real, "m/s", "Relative normal speed of the load's box towards the deck at its first contact (the fastest closing corner at the end of the first solver step that touches; 0 before it, or when no corner was closing then)".into(), 0, Read::Real(|o, _| o.contact.monitor.impact_speed));
    add("contact.rehits".into(), Integer, "", format!("Re-hits: clear (no corner touching for {CLEAR_TIME} s) to touching again after the load was first seated"), 0, Read::Value(|o, _| Value::Integer(o.contact.monitor.rehits.min(i32::MAX as u32) as i32)));
    add("contact.slip".into(), Real, "m", "Mean travel of the bottom corners' stick points over the deck while seated: how far the box slid, not the friction springs' stretch".into(), 0, Read::Real(|o, _| o.contact.monitor.slip));
}

/// The cables' stretch and the winches (core/src/plant/winch.rs, core/src/sim/drive.rs).
fn drive_rows(add: &mut impl FnMut(String, Kind, &'static str, String, usize, Read<Outputs>)) {
    use Kind::{Boolean, Integer, Real};
    for i in 0..CABLES {
        let c = i + 1;
        add(format!("cable[{c}].stretch"), Real, "m", format!("Stretch of cable {c}: its geometric length minus its payout (0 for rigid cables, cable.model = 0)"), i, Read::Real(|o, i| o.drive.stretch[i]));
        add(
            format!("cable[{c}].carries"),
            Boolean,
            "",
            format!(
                "Cable {c} is taut and carries tension (an elastic cable longer than its payout)"
            ),
            i,
            Read::Value(|o, i| Value::Boolean(o.drive.carries[i])),
        );
        add(format!("winch[{c}].payout"), Real, "m", format!("Payout of winch {c}: the cable's unstretched length (cable.model = 1; 0 for rigid cables, whose length is cable[{c}].length)"), i, Read::Real(|o, i| o.drive.payout[i]));
        add(format!("winch[{c}].speed"), Real, "m/s", format!("Line speed of winch {c}, positive hauling in (winch.model = 1; 0 on ideal winches, whose line speed is -cable[{c}].length_rate)"), i, Read::Real(|o, i| o.drive.speed[i]));
        add(format!("winch[{c}].torque"), Real, "N.m", format!("Motor torque of winch {c} at the drum, within winch.torque_max and winch.power_max (0 on ideal winches)"), i, Read::Real(|o, i| o.drive.torque[i]));
        add(format!("winch[{c}].power"), Real, "W", format!("Mechanical power of winch {c}: positive hauling in, negative paying out under load (regeneration) (winch.model = 1; 0 on ideal winches, whose power is -cable[{c}].tension x cable[{c}].length_rate)"), i, Read::Real(|o, i| o.drive.power[i]));
        add(format!("winch[{c}].limit"), Integer, "", format!("Limits of winch {c} that hold now, a bit mask: 1 torque, 2 line speed, 4 power (0 = none)"), i, Read::Value(|o, i| Value::Integer(i32::from(o.drive.limit[i]))));
    }
    add(
        "winch.power_total".into(),
        Real,
        "W",
        "Sum of the twelve winches' mechanical powers (winch.model = 1; 0 otherwise)".into(),
        0,
        Read::Real(|o, _| o.drive.power_total),
    );
    add("winch.energy".into(), Real, "J", "Energy the winch motors delivered since the start: the integral of each winch's positive power (winch.model = 1; 0 otherwise)".into(), 0, Read::Real(|o, _| o.drive.energy));
    add("winch.energy_regenerated".into(), Real, "J", "Energy the winch motors took back since the start: the integral of each winch's negative power (winch.model = 1; 0 otherwise)".into(), 0, Read::Real(|o, _| o.drive.energy_regenerated));
    add("winch.limit_time".into(), Real, "s", "Time since the start with any winch drive at its torque, line speed or power limit, an overrun by the load included (winch.model = 1; 0 otherwise)".into(), 0, Read::Real(|o, _| o.drive.limit_time));
}

/// Every output, in the FMU's order.
///
/// Built on each call: the core keeps no static of its own (a static inside the FMU's library
/// must be freed at unload, which only the FMI layer knows how to do), so a caller keeps the
/// rows it uses often.
pub fn output_rows() -> Vec<Row<Outputs>> {
    build()
}
