//! ShipMotion's variable table: the motion outputs, named as the robot's rotator inputs; the
//! parameters, the core's parts' rows ([`SeaConfig::rows`], [`ShipResponse::rows`],
//! [`Receiver::rows`], [`Landing::rows`]) and the model's own; the calculated statistics and
//! the robot's set point; and where each variable lives ([`ShipSlot`]).

use super::params::{Mode, ShipParams};
use crate::fmi::model::ModelInfo;
use crate::fmi::osp::{Osp, ROTATOR_MOTION_GROUPS};
use crate::fmi::rows::{row, row_at, Builder, Pins, Row, RowVariable, Tables, NO_RANGE};
use crate::fmi::variables::{Causality, Initial, Variable};
use crate::fmi::UnloadCell;
use cablerobot_core::names::{
    motion_unit, ROTATOR_ACCS as ACCS, ROTATOR_AXES as AXES, ROTATOR_RATES as RATES, XYZ,
};
use cablerobot_core::names::{BODIES, POSE, POSE_ACCS, POSE_RATES};
use cablerobot_core::sea::{Dof, SeaConfig, ShipResponse};
use cablerobot_core::table::part_choice;
use cablerobot_core::transfer::{Landing, Receiver};
use std::sync::Arc;

/// The model identifier: the .fmu and .so base name.
pub const MODEL_IDENTIFIER: &str = "ShipMotion";

/// The FMU's `description`.
const DESCRIPTION: &str = "6-DOF motion of a point on a supply vessel from a sea state (JONSWAP or Pierson-Moskowitz waves through heave, roll and pitch RAOs) or from prescribed sinusoids, named to connect to the cable robot's rotator inputs";

const SINE_FIELDS: [&str; 4] = ["amplitude", "omega", "phase", "offset"];

/// Where a variable lives.
#[derive(Debug)]
pub(super) enum ShipSlot {
    /// A parameter: a row of the core's parts or of the model's own (made in [`build`]).
    Param(Row<ShipParams>),
    /// Output: 0..6 pose, 6..12 rates, 12..18 accelerations, in the order of `AXES`.
    Motion(usize),
    /// Output: wave elevation at the reference point.
    Elevation,
    /// Calculated parameter: the theoretical standard deviation of a degree of freedom.
    Std(Dof),
    /// Output: the robot's set point in A, in the order of its `target.*` inputs (0..12 pose,
    /// 12..24 rates, 24..36 accelerations; spreader before effector).
    Target(usize),
    /// Output: the receiving deck in A, in the order of the robot's `deck.*` inputs (0..6
    /// pose, 6..12 rates; [`cablerobot_core::deck::DECK_INPUTS`]).
    Deck(usize),
    /// Output: `landing.gave_up`.
    GaveUp,
}

fn build() -> Tables<ShipSlot> {
    let d = ShipParams::default();
    let mut t = Builder::new();
    let param = |t: &mut Builder<ShipSlot>, row: Row<ShipParams>| {
        t.add(row.variable(&d), ShipSlot::Param(row));
    };

    // Outputs: the motion of the tracked point, named as the robot's rotator inputs.
    for (k, names) in [(0, AXES), (6, RATES), (12, ACCS)] {
        for (i, n) in names.iter().enumerate() {
            let axis = AXES[i];
            let what = match (k, i < 3) {
                (0, true) => format!("Tracked point (rotator O_A), {axis} coordinate in N (NED)"),
                (0, false) => format!("Ship {axis} angle (zyx Euler, Eq. 1)"),
                (6, true) => format!("Time derivative of rotator.{axis}"),
                (6, false) => format!("Time derivative of rotator.{axis} (Euler angle rate)"),
                _ => format!("Second time derivative of rotator.{axis}"),
            };
            let unit = motion_unit(k / 6, i < 3);
            t.add(
                Variable::real(format!("rotator.{n}"), Causality::Output)
                    .unit(unit)
                    .describe(what),
                ShipSlot::Motion(k + i),
            );
        }
    }
    t.add(
        Variable::real("wave.elevation", Causality::Output)
            .unit("m")
            .describe("Wave elevation (up) at the ship's reference point; 0 unless ship.mode = 0"),
        ShipSlot::Elevation,
    );

    // Parameters: the motion source, the sea state and the RAOs, the tracked point, the
    // sinusoids. (`P`: the configuration the choice's row reaches, here the parameters.)
    type P = ShipParams;
    param(&mut t, part_choice!(ShipParams, Mode, "ship.mode", "Motion source: 0 = irregular waves from sea.* through rao.*; 1 = the paper's heave, down = 1 m sin(0.5 pi t); 2 = one sinusoid per axis from sine.*", |c| c.mode));
    for row in SeaConfig::rows().into_iter().chain(ShipResponse::rows()) {
        param(&mut t, row);
    }
    for (i, axis) in XYZ.iter().enumerate() {
        let name = format!("ship.point.{axis}");
        let what = format!("Tracked point (the rotator) relative to the ship's reference point, {axis} in ship axes (x forward, y starboard, z down)");
        param(
            &mut t,
            row_at!(Real, i, name, "m", NO_RANGE, what, |c, i| c.point[i]),
        );
    }
    for (axis, name) in AXES.iter().enumerate() {
        for (f, field) in SINE_FIELDS.iter().enumerate() {
            let unit = match (f, axis < 3) {
                (1, _) => "rad/s",
                (2, _) => "rad",
                (_, true) => "m",
                (_, false) => "rad",
            };
            let what = match f {
                0 => format!("ship.mode 2: amplitude of the {name} sinusoid"),
                1 => format!("ship.mode 2: angular frequency of the {name} sinusoid"),
                2 => format!(
                    "ship.mode 2: phase of the {name} sinusoid (amplitude sin(omega t + phase))"
                ),
                _ => format!("ship.mode 2: constant offset of {name}"),
            };
            let (at, name) = (4 * axis + f, format!("sine.{name}.{field}"));
            let row: Row<ShipParams> = row_at!(Real, at, name, unit, NO_RANGE, what, |c, j| c.sine
                [j / 4][j % 4]);
            param(&mut t, row);
        }
    }

    // Calculated parameters: what the sea state means for the ship.
    for (dof, name, unit) in [
        (Dof::Heave, "heave", "m"),
        (Dof::Roll, "roll", "rad"),
        (Dof::Pitch, "pitch", "rad"),
    ] {
        t.add(
            Variable::real(format!("stats.{name}_std"), Causality::CalculatedParameter)
                .initial(Initial::Calculated)
                .unit(unit)
                .describe(format!("Theoretical standard deviation of {name} at the reference point: sqrt of the integral of S(omega) |RAO|^2 (ship.mode 0) or amplitude / sqrt(2) (modes 1, 2)")),
            ShipSlot::Std(dof),
        );
    }

    // The second ship (added after 0.1.0): parameters, then the set point it gives the robot.
    param(&mut t, row!(Boolean, "receiver.enabled", "", NO_RANGE, "A second ship (the receiver) lies alongside in the same sea (ship.mode 0): the target.* outputs follow the landing point on its deck (docs/control.md, ship to ship); off: they give the paper's set point", |c| c.receiver_enabled));
    for row in Receiver::rows().into_iter().chain(Landing::rows()) {
        param(&mut t, row);
    }
    for (k, names) in [(0, POSE), (12, POSE_RATES), (24, POSE_ACCS)] {
        for (b, body) in BODIES.iter().enumerate() {
            for (i, n) in names.iter().enumerate() {
                let kind = ["", "Rate of the ", "Acceleration of the "][k / 12];
                let what = format!("{kind}{body}'s set point {} in the rotator frame A: the landing point on the receiver's deck while receiver.enabled, else the paper's (connect to the robot's input of the same name)", POSE[i]);
                t.add(
                    Variable::real(format!("target.{body}.{n}"), Causality::Output)
                        .unit(motion_unit(k / 12, i < 3))
                        .describe(what),
                    ShipSlot::Target(k + 6 * b + i),
                );
            }
        }
    }

    // The receiving deck, for the robot's deck.* inputs, and the task's outcome (added after
    // 0.2.0).
    for (i, name) in cablerobot_core::deck::DECK_INPUTS
        .iter()
        .chain(&cablerobot_core::deck::DECK_ACCS)
        .enumerate()
    {
        let (order, k) = (i / 6, i % 6);
        let what = match order {
            0 if k < 3 => format!("The receiving deck's landing point, {} coordinate in the rotator frame A, while receiver.enabled (0 otherwise; connect to the robot's input of the same name)", POSE[k]),
            0 => format!("The receiving deck's {} angle in A (zyx Euler angles of ^A R_D, the deck frame in the receiver's axes, z down), while receiver.enabled (0 otherwise; connect to the robot's input of the same name)", POSE[k]),
            1 => format!("Rate of deck.{} in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot's input of the same name)", POSE[k]),
            _ => format!("Acceleration of deck.{} in A (five-point central differences of the pose, 1/32 s), while receiver.enabled (0 otherwise; connect to the robot's input of the same name: the robot holds the deck to second order between communication points)", POSE[k]),
        };
        t.add(
            Variable::real(*name, Causality::Output)
                .unit(motion_unit(order, k < 3))
                .describe(what),
            ShipSlot::Deck(i),
        );
    }
    t.add(
        Variable::boolean("landing.gave_up", Causality::Output).describe("landing.strategy 1: true from the instant the task gave up, no quiet moment forecast within landing.wait_max at the standby height (a failed operation); false otherwise"),
        ShipSlot::GaveUp,
    );

    let pins = Pins::parse(
        MODEL_IDENTIFIER,
        include_str!("../../../../modelDescription/value-references/ShipMotion.txt"),
    );
    t.finish(&pins, |table| {
        ModelInfo::new(
            MODEL_IDENTIFIER,
            DESCRIPTION,
            table,
            (0.0, 20.0, 0.001),
            false,
        )
        .with_documentation(DOCUMENTATION)
        .with_osp(OSP)
    })
}

/// ShipMotion's sections of documentation/index.html.
const DOCUMENTATION: &str = r#"<h2>Frames</h2>
<ul>
<li>N: inertial NED frame (north, east, down), fixed to the mean ship position.</li>
<li>The tracked point (the cable robot's rotator) sits at <code>ship.point.x|y|z</code> in ship axes relative to the ship's reference point; its attitude is given as zyx Euler angles roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).</li>
</ul>
<h2>Model</h2>
<p>The FMU has no inputs: the motion is a function of time and the parameters, evaluated exactly at each communication point (pose, Euler rates and accelerations are analytic derivatives of the same sum). <code>ship.mode</code> picks the source:</p>
<ul>
<li>0: irregular waves from the sea state <code>sea.*</code> (JONSWAP or Pierson-Moskowitz spectrum, split into components whose frequencies and phases come from <code>sea.seed</code>) through the heave, roll and pitch response amplitude operators <code>rao.*</code>;</li>
<li>1: the paper's heave, down = 1 m sin(0.5 pi t), nothing else;</li>
<li>2: one sinusoid per axis, <code>sine.&lt;axis&gt;.offset + sine.&lt;axis&gt;.amplitude sin(sine.&lt;axis&gt;.omega t + sine.&lt;axis&gt;.phase)</code>.</li>
</ul>
<p>Roll and pitch move the tracked point in all three axes. The <code>stats.*</code> calculated parameters give the theoretical standard deviations of the motion.</p>
<h2>Connections</h2>
<p>The outputs carry the names of the cable robot's rotator inputs (<code>rotator.north</code>, ..., <code>rotator.yaw_acc</code>), so every connection in a system structure is name to same name; connect the rates and accelerations too, so the robot needs no estimate of them.</p>
<h2>Logging</h2>
<p>Messages go to the FMI logger under logEvents, logStatusWarning, logStatusError, logStatusFatal and logDebug (fmi2SetDebugLogging filters them). The model writes no step log of its own.</p>
"#;

/// The OSP variable groups (examples/osp/ShipMotion_OspModelDescription.xml).
const OSP: Osp = Osp {
    comment: " OSP extended model description of ShipMotion.fmu: the 6-DOF motion of a point on the
     ship (the robot's rotator), in the inertial NED frame N. Angles are zyx Euler angles
     (roll, pitch, yaw); the angular rates and accelerations are Euler-angle derivatives, not
     body rates. libcosim finds this file next to the FMU or next to OspSystemStructure.xml. ",
    groups: &ROTATOR_MOTION_GROUPS,
};

/// The model's tables, built on first use, freed at unload ([`crate::fmi::unload`]).
pub(super) fn tables() -> Arc<Tables<ShipSlot>> {
    static T: UnloadCell<Tables<ShipSlot>> = UnloadCell::new();
    T.get_or_init(build)
}
