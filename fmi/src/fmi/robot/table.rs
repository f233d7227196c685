//! The robot's variable table: the core's inputs, outputs ([`output_rows`]) and parameters
//! ([`param_rows`]) as FMU variables, the FMU's own settings ([`SETTINGS`]), and where each
//! variable lives ([`RobotSlot`]).

#![allow(clippy::needless_range_loop)] // one index runs over several parallel arrays

use crate::fmi::model::ModelInfo;
use crate::fmi::osp::{Osp, OspGroup};
use crate::fmi::rows::{output_variable, row, Builder, Pins, Row, RowVariable, Tables, NO_RANGE};
use crate::fmi::variables::{Causality, Value, Variable};
use crate::fmi::UnloadCell;
use cablerobot_core::params::table::param_rows;
use cablerobot_core::params::{paper_set_point, Params};
use cablerobot_core::rotator::estimator::DerivativeSource;
use cablerobot_core::sim::table::output_rows;
use cablerobot_core::sim::Outputs;
use std::sync::Arc;

/// The model identifier: the .fmu and .so base name.
pub const MODEL_IDENTIFIER: &str = "TwoStageCableRobot";

/// The FMU's `description`.
const DESCRIPTION: &str = "NIST two-stage cable robot (spreader B and end-effector C hung by 12 cables from a rotator on a moving ship) with the paper's sliding-mode controller";

use cablerobot_core::names::{
    motion_unit, BODIES, POSE, POSE_ACCS as POSE_ACC, POSE_RATES as POSE_RATE,
    ROTATOR_ACCS as ACCS, ROTATOR_AXES as AXES, ROTATOR_RATES as RATES,
};

/// Where a variable lives: a row of the core's parameter or output table, a setting of this
/// model (rotator derivatives, step log), or an input.
#[derive(Debug, Clone, Copy)]
pub(super) enum RobotSlot {
    /// A parameter of the core: its index in [`param_rows`] ([`RobotTables::param`]).
    Param(usize),
    /// A setting of the FMU itself ([`SETTINGS`]).
    Setting(&'static Row<Settings>),
    /// rotator input: 0..6 pose, 6..12 rates, 12..18 accelerations.
    Rotator(usize),
    /// target input: 0..12 x, 12..24 v, 24..36 a.
    Target(usize),
    /// deck input: 0..6 pose, 6..12 rates, 12..18 accelerations
    /// ([`cablerobot_core::deck::DECK_INPUTS`], [`cablerobot_core::deck::DECK_ACCS`]).
    Deck(usize),
    /// An output of the core: its index in [`output_rows`] ([`RobotTables::output`]).
    Out(usize),
}

/// The FMU's own settings: how the rotator's derivatives are obtained and the step log.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Settings {
    /// `rotator.derivatives` (a [`DerivativeSource`] code).
    pub(super) derivatives: i32,
    /// `rotator.window` (s): the pose history's fit window; negative (the default, -1) =
    /// chosen from the spacing of the pose changes
    /// ([`cablerobot_core::rotator::estimator::auto_windows`]).
    pub(super) window: f64,
    pub(super) enabled: bool,
    pub(super) path: String,
    pub(super) decimation: i32,
    pub(super) compression: i32,
    pub(super) scene_rate: f64,
    pub(super) epoch: f64,
    /// `log.live`: serve the live view (module [`cablerobot_core::log::live`]).
    pub(super) live: bool,
    pub(super) live_port: i32,
    pub(super) live_address: String,
    pub(super) live_rate: f64,
    /// The port the live view listens on (0 while it does not run).
    pub(super) live_port_bound: i32,
}

impl Default for Settings {
    /// The settings' start values ([`SETTINGS`]' variables take their `start` from here).
    fn default() -> Self {
        Self {
            derivatives: DerivativeSource::Auto as i32,
            window: -1.0,
            enabled: true,
            path: String::new(),
            decimation: 20,
            compression: 0,
            scene_rate: 30.0,
            epoch: 0.0,
            live: false,
            live_port: 8765,
            live_address: "127.0.0.1".into(),
            live_rate: 30.0,
            live_port_bound: 0,
        }
    }
}

/// The FMU's settings, in table order after the core's parameters.
/// `log.live_port_bound`: reported by the model, not set.
const LIVE_PORT_BOUND: Row<Settings> = row!(
    Integer,
    "log.live_port_bound",
    "",
    NO_RANGE,
    "The port the live view listens on; 0 while it does not run",
    |s| s.live_port_bound
);

pub(super) static SETTINGS: [Row<Settings>; 13] = [
    row!(Integer, "rotator.derivatives", "", (Some(0.0), Some(3.0)), "Source of the rotator's rates and accelerations: 0 = the rate/acceleration inputs as given; 1 = fmi2SetRealInputDerivatives on the pose inputs; 2 = finite differences of the pose history; 3 = auto, per axis: inputs if the host set any rate/acceleration input of that axis, else input derivatives if set, else the pose history", |s| s.derivatives),
    row!(Real, "rotator.window", "s", (Some(-1.0), Some(0.1)), "Window of the pose history's derivatives (rotator.derivatives = 2, or 3 without rate inputs): -1 (default; any negative value) = automatic, per axis from the last 128 communication points: 0 when the pose changes at every point, else 4 times the median spacing of the changes (of the pose for a record held piecewise constant, of its slope for one interpolated linearly; 0.04 s for a 10 ms record at 1 ms steps), at most 0.1 s; 0 = the quadratic through the last three communication points (exact for quadratic motion, no lag; spikes at the kinks of a linearly interpolated pose record); > 0 = the least-squares quadratic over the poses of the last window seconds (at most 128 points), differentiated at the newest: smooths the kinks of a pose record sampled coarser than the step (use 2 to 5 of its sample intervals) at the cost of smoothing motion that changes within the window", |s| s.window),
    row!(Boolean, "log.enabled", "", NO_RANGE, "Write the MCAP step log", |s| s.enabled),
    row!(String, "log.path", "", NO_RANGE, "Step log file; empty = <instanceName>.mcap in the working directory", |s| s.path),
    row!(Integer, "log.decimation", "", (Some(1.0), None), "Log every Nth communication step", |s| s.decimation),
    row!(Integer, "log.compression", "", (Some(0.0), Some(1.0)), "Chunk compression of the step log: 0 = none (cheapest to write, about 1.1 kB per logged step), 1 = LZ4 (about a third smaller, about three times the logger's cost)", |s| s.compression),
    row!(Real, "log.scene_rate", "Hz", (Some(0.0), None), "Rate of the /scene topic (3D view) in the step log", |s| s.scene_rate),
    row!(Real, "log.epoch", "s", (Some(0.0), None), "Unix time (s) that simulation time 0 maps to in the log; 0 = the wall-clock time at instantiation", |s| s.epoch),
    row!(Boolean, "log.live", "", NO_RANGE, "Serve the live view: a Foxglove WebSocket server (foxglove.sdk.v1) with the step log's topics, from fmi2ExitInitializationMode to fmi2FreeInstance (docs/live.md)", |s| s.live),
    row!(Integer, "log.live_port", "", (Some(0.0), Some(65535.0)), "Port of the live view; 0 = a free port (log.live_port_bound reads it)", |s| s.live_port),
    row!(String, "log.live_address", "", NO_RANGE, "Address the live view binds; the default is loopback only (another address is warned about once)", |s| s.live_address),
    row!(Real, "log.live_rate", "Hz", (Some(0.0), None), "The most live-view messages per topic per second of wall-clock time (the newest state wins; /log is never throttled)", |s| s.live_rate),
    LIVE_PORT_BOUND.reported(),
];

fn build() -> RobotTables {
    build_from(CoreRows {
        params: param_rows(),
        outputs: output_rows(),
    })
}

/// The table over the core's rows `rows`: every output row becomes an FMU output, every
/// parameter row a parameter, with no other edit (the test below adds one).
fn build_from(rows: CoreRows) -> RobotTables {
    let d = Params::default();
    let mut t = Builder::new();
    // Inputs: rotator motion in N.
    for (k, groups) in [(0, AXES), (6, RATES), (12, ACCS)] {
        for (i, n) in groups.iter().enumerate() {
            let unit = motion_unit(k / 6, i < 3);
            let what = match k {
                0 if i < 3 => format!("Rotator origin O_A, {} coordinate in N (NED)", AXES[i]),
                0 => format!("Rotator {} angle (zyx Euler, Eq. 1)", AXES[i]),
                6 => format!("Rate of rotator.{} (see rotator.derivatives)", AXES[i]),
                _ => format!(
                    "Acceleration of rotator.{} (see rotator.derivatives)",
                    AXES[i]
                ),
            };
            t.add(
                Variable::real(format!("rotator.{n}"), Causality::Input)
                    .start(Value::Real(0.0))
                    .unit(unit)
                    .describe(what),
                RobotSlot::Rotator(k + i),
            );
        }
    }
    // Inputs: targets in A.
    let sp = paper_set_point();
    for (k, names) in [(0, POSE), (12, POSE_RATE), (24, POSE_ACC)] {
        for (b, body) in BODIES.iter().enumerate() {
            for (i, n) in names.iter().enumerate() {
                let unit = motion_unit(k / 12, i < 3);
                let idx = 6 * b + i;
                let start = if k == 0 { sp[idx] } else { 0.0 };
                let kind = [
                    "Desired",
                    "Feed-forward rate of the desired",
                    "Feed-forward acceleration of the desired",
                ][k / 12];
                // generous physical bounds: the cables are about 10 m long; a target beyond
                // them is refused with its name instead of overflowing the error norms
                let bound = [1e3, 1e2, 1e3][k / 12] * if i < 3 { 1.0 } else { 0.1 };
                t.add(
                    Variable::real(format!("target.{body}.{n}"), Causality::Input)
                        .start(Value::Real(start))
                        .unit(unit)
                        .range(Some(-bound), Some(bound))
                        .describe(format!("{kind} {body} {} in A", POSE[i])),
                    RobotSlot::Target(k + idx),
                );
            }
        }
    }
    // Inputs: the receiving deck in A (read when deck.connected).
    for (i, name) in cablerobot_core::deck::DECK_INPUTS
        .iter()
        .chain(&cablerobot_core::deck::DECK_ACCS)
        .enumerate()
    {
        let (order, k) = (i / 6, i % 6);
        let what = match order {
            0 if k < 3 => format!("The receiving deck's landing point, {} coordinate in A (read when deck.connected)", POSE[k]),
            0 => format!("The receiving deck's {} angle in A (zyx Euler angles of ^A R_D, the deck frame in ship axes, z down; read when deck.connected)", POSE[k]),
            1 => format!("Rate of deck.{} in A (the robot extrapolates the deck with it between communication points)", POSE[k]),
            _ => format!("Acceleration of deck.{} in A (0 by default: the deck is then held to first order between communication points, and a box resting on it slips by a_d h^2 / 2 at each; docs/model.md)", POSE[k]),
        };
        t.add(
            Variable::real(*name, Causality::Input)
                .start(Value::Real(0.0))
                .unit(motion_unit(order, k < 3))
                .describe(what),
            RobotSlot::Deck(i),
        );
    }
    // Outputs: the core's output table.
    for (i, row) in rows.outputs.iter().enumerate() {
        t.add(output_variable(row), RobotSlot::Out(i));
    }
    // Parameters: the core's parameter table, then the FMU's settings.
    for (i, row) in rows.params.iter().enumerate() {
        t.add(row.variable(&d), RobotSlot::Param(i));
    }
    let defaults = Settings::default();
    for row in &SETTINGS {
        t.add(row.variable(&defaults), RobotSlot::Setting(row));
    }
    let pins = Pins::parse(
        MODEL_IDENTIFIER,
        include_str!("../../../../modelDescription/value-references/TwoStageCableRobot.txt"),
    );
    let tables = t.finish(&pins, |table| {
        ModelInfo::new(
            MODEL_IDENTIFIER,
            DESCRIPTION,
            table,
            (0.0, 20.0, 0.001),
            true,
        )
        .with_documentation(DOCUMENTATION)
        .with_osp(OSP)
    });
    RobotTables { tables, rows }
}

/// The robot's sections of documentation/index.html.
const DOCUMENTATION: &str = r#"<h2>Frames</h2>
<ul>
<li>N: inertial NED frame (north, east, down; gravity +9.81 m/s2 along down).</li>
<li>A: the rotator, fixed to the ship; its pose in N is the input <code>rotator.*</code> (zyx Euler angles roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll), Eq. 1).</li>
<li>B: the upper spreader; C: the end-effector. Their states x = [x_b, Psi_b, x_c, Psi_c] are relative to A, in A.</li>
</ul>
<h2>Model</h2>
<p>Cables 1-6 run from rotator point A_i to spreader point B_i; cables 7-12 run from A_i over a pulley at end-effector point C_(i-6) up to B_i (one tension on both segments). The plant integrates the inertial Newton-Euler equations of B and C (quaternions) with the error-controlled Bogacki-Shampine 3(2) (<code>solver.method</code> = 1, the default: each step's local error within <code>solver.tolerance</code>, or the tolerance given to fmi2SetupExperiment), Dormand-Prince 5(4) (<code>solver.method</code> = 2) or the fixed-step RK4 at <code>solver.step</code> (<code>solver.method</code> = 0); a cable cannot push: commanded tensions are clipped to [<code>cable.tension_min</code>, <code>cable.tension_max</code>] and flagged (<code>cable[i].slack</code>, <code>cable[i].saturated</code>).</p>
<p>Controller (sliding mode, errata fixed): s = (x_dot - x_dot_d) + Lambda (x - x_d) (Eq. 27, 12 rows);
T = J^-1 [ F + D_known + M ( x_ddot_d - Lambda (x_dot - x_dot_d) - K sat(s / Phi) ) ], with k_i = sum_j |M^-1_ij| D_bar_j + eta_i (j = 1..12) from the design sea motion <code>sea.*</code> (Eq. 31, 35) when <code>control.auto_gains</code> is true. This is <code>control.law</code> = 0, the default; <code>control.law</code> = 1 replaces -K sat(s / Phi) by the super-twisting second-order sliding mode (Levant 1993) -k1 |s|^(1/2) sgn(s) + v, v_dot = -k2 sgn(s), whose integrator v is part of the FMU state (gains <code>control.super_twisting.*</code>; docs/control.md).</p>
<p>Paper scenario (Sec. 4, the default parameters): m_b = 100 kg, m_c = 500 kg, inertias diag(33.67, 8.66, 41.66) and diag(1550, 180, 1727) kg m2, Table I geometry, lambda = eta = 5, Phi = 0.1, rotator heave z_A = 1 m sin(0.5 pi t), set point z_b = 6 m, z_c = 10 m, start z_b = 5 m, z_c = 8 m at rest. At the set point the static tensions are T1 = T2 = 568.5 N, T3 = T6 = 333.6 N, T4 = T5 = 907.2 N, T7 = T8 = 327.3 N, T9 = T11 = 354.1 N, T10 = T12 = 643.5 N; the condition number of J is about 31.</p>
<h2>Errata of the printed paper (implemented correctly here)</h2>
<ol>
<li>Eq. 27: the sliding surface s is 12x1, not 6x1 (Lambda, K, sgn are 12-dimensional).</li>
<li>Eq. 29: s_dot = x_ddot + Lambda x_dot (for a set point), not x_dot + Lambda x_dot.</li>
<li>Eqs. 30/33: the law needs the desired acceleration, the Lambda x_dot_d term and the known gravity term.</li>
<li>Eq. 31: the gain sum k_i runs over j = 1..12, not 1..6.</li>
<li>Sec. 4 / Eq. 35: D_bar uses omega^2 = (0.5 pi)^2 for the heave sin(0.5 pi t), not (2 pi)^2.</li>
<li>Eq. 17 vs Eq. 34: the disturbance is D = m x_ddot_A - m g (in A); Eq. 34's sign is flipped (the bound is the same).</li>
<li>Eq. 18: cables 7-12 carry -r x w_hat (as Eqs. 16 and 19), not +r x w_hat.</li>
<li>Phi (boundary layer) is never given; Phi = 0.1 is the default.</li>
<li>With sat() the error is bounded, not zero: asymptotic stability holds only for sgn() and only while every cable is taut.</li>
<li>Fig. 2's caption names z_c; the perturbation is the rotator heave z_A = sin(0.5 pi t).</li>
<li>The controller regulates B and C relative to the rotator; holding a target off the ship needs a moving x_d(t) with its rates: the targets are inputs.</li>
<li>Eq. 24 gives J_c the column pattern of J_b; the pulley cables 7-12 act on C as T_i (v_hat + w_hat) and on B as -T_i w_hat (block upper-triangular J).</li>
</ol>
<h2>Stepping</h2>
<p>fmi2DoStep(t, h) holds the rotator motion given at t with its rates and accelerations (second-order hold) and the targets with their feed-forward terms, and integrates to t + h in steps that end exactly on t + h and on every control sample (with <code>solver.method</code> = 0: ceil(h / solver.step) equal RK4 steps); the error-controlled methods carry their step size over to the next call, so how a host chops time changes the results only within the tolerance. Rates and accelerations come from <code>rotator.derivatives</code>: 0 = the rate/acceleration inputs, 1 = fmi2SetRealInputDerivatives (orders 1 and 2) on the pose inputs, 2 = finite differences of the pose at the last three communication points, 3 (default) = per axis, inputs if the host set any, else input derivatives if set, else the history. <code>rotator.window</code> &gt; 0 takes the history's derivatives from a least-squares quadratic over that many seconds of poses (for pose records sampled coarser than the step); the default, -1, chooses it per axis from how often the poses change (0, the last three points, when they change at every communication point; four sample intervals of a coarser record). When no rotator input was set in initialization mode, the first step whose rotator inputs are not all zero binds the initial state to that motion (B and C at their initial.* poses, at rest relative to A, or moving with the targets' rates if the host gave the step any) and says so under logEvents. B and C start moving with the targets' rates given for the start (target.*.v_*) when any is not zero, scaled down where the drives could not carry them (docs/control.md, &quot;The start of a task's case&quot;), else at rest relative to A. Outputs are the values at the end of the step (no direct feedthrough). A step that breaks the geometry returns fmi2Discard; a non-finite state returns fmi2Error; fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the last good time.</p>
<h2>Logging</h2>
<p>Messages go to the FMI logger under logEvents, logStatusWarning, logStatusError, logStatusFatal and logDebug (fmi2SetDebugLogging filters them; warnings and errors are always sent when debug logging is off). With <code>log.enabled</code> the instance writes an MCAP step log to <code>log.path</code> (empty: &lt;instanceName&gt;.mcap in the working directory), every <code>log.decimation</code>-th step, with the 3D scene at <code>log.scene_rate</code> Hz; <code>log.epoch</code> is the Unix time of t = 0 (0: the wall-clock time at instantiation). With <code>log.live</code> it also serves the log's topics live on a Foxglove WebSocket (<code>ws://127.0.0.1:8765</code>; <code>log.live_port</code>, 0 = a free port, read back in <code>log.live_port_bound</code>; at most <code>log.live_rate</code> messages per topic per second), from fmi2ExitInitializationMode to fmi2FreeInstance.</p>
"#;

/// The OSP variable groups (examples/osp/TwoStageCableRobot_OspModelDescription.xml).
const OSP: Osp = Osp {
    comment: " OSP extended model description of TwoStageCableRobot.fmu.
     Inputs: the rotator's (ship's) motion in N, grouped like ShipMotion's outputs so that one
     VariableGroupConnection per group couples them.
     Outputs: the cables' load on the ship at the rotator (force in N, moment about the rotator
     origin O_A in N), for two-way coupling to a vessel model, the end-effector position in
     N for coupling to a target ship, and the load's force on the receiving deck in N
     (contact.model = 1), for a receiving vessel model. libcosim finds this file next to the FMU or next to
     OspSystemStructure.xml. ",
    groups: &[
        OspGroup {
            element: "LinearDisplacement",
            name: "rotator linear displacement",
            refs: ["rotator.north", "rotator.east", "rotator.down"],
        },
        OspGroup {
            element: "AngularDisplacement",
            name: "rotator angular displacement",
            refs: ["rotator.roll", "rotator.pitch", "rotator.yaw"],
        },
        OspGroup {
            element: "LinearVelocity",
            name: "rotator linear velocity",
            refs: ["rotator.v_north", "rotator.v_east", "rotator.v_down"],
        },
        OspGroup {
            element: "AngularVelocity",
            name: "rotator angular velocity",
            refs: [
                "rotator.roll_rate",
                "rotator.pitch_rate",
                "rotator.yaw_rate",
            ],
        },
        OspGroup {
            element: "LinearAcceleration",
            name: "rotator linear acceleration",
            refs: ["rotator.a_north", "rotator.a_east", "rotator.a_down"],
        },
        OspGroup {
            element: "AngularAcceleration",
            name: "rotator angular acceleration",
            refs: ["rotator.roll_acc", "rotator.pitch_acc", "rotator.yaw_acc"],
        },
        OspGroup {
            element: "Force",
            name: "rotator force",
            refs: [
                "rotator.force.north",
                "rotator.force.east",
                "rotator.force.down",
            ],
        },
        OspGroup {
            element: "Torque",
            name: "rotator moment",
            refs: [
                "rotator.moment.north",
                "rotator.moment.east",
                "rotator.moment.down",
            ],
        },
        OspGroup {
            element: "LinearDisplacement",
            name: "effector position",
            refs: ["effector.north", "effector.east", "effector.down"],
        },
        OspGroup {
            element: "Force",
            name: "contact force",
            refs: [
                "contact.force.north",
                "contact.force.east",
                "contact.force.down",
            ],
        },
    ],
};

/// The core's parameter and output rows, which the [`RobotSlot`]s index.
struct CoreRows {
    params: Vec<Row<Params>>,
    outputs: Vec<Row<Outputs>>,
}

/// The robot's variable table, its slots and the core's rows they index: one value, built
/// once and shared by the instances.
pub(super) struct RobotTables {
    tables: Tables<RobotSlot>,
    rows: CoreRows,
}

impl RobotTables {
    /// The core's parameter row of a [`RobotSlot::Param`].
    #[inline]
    pub(super) fn param(&self, i: usize) -> &Row<Params> {
        &self.rows.params[i]
    }

    /// The core's output row of a [`RobotSlot::Out`].
    #[inline]
    pub(super) fn output(&self, i: usize) -> &Row<Outputs> {
        &self.rows.outputs[i]
    }
}

impl std::fmt::Debug for RobotTables {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RobotTables")
            .field("guid", &self.tables.info.guid)
            .finish_non_exhaustive()
    }
}

impl std::ops::Deref for RobotTables {
    type Target = Tables<RobotSlot>;

    #[inline]
    fn deref(&self) -> &Tables<RobotSlot> {
        &self.tables
    }
}

/// The robot's tables, built on first use, freed at unload ([`crate::fmi::unload`]).
pub(super) fn tables() -> Arc<RobotTables> {
    static T: UnloadCell<RobotTables> = UnloadCell::new();
    T.get_or_init(build)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::{docs, xml};
    use cablerobot_core::log::StateLayout;
    use cablerobot_core::runner::trajectory::{columns_of, values_of};
    use cablerobot_core::table::{Kind, Value};

    /// A new output is one row: `control.probe`, added to the core's output rows here, becomes
    /// an FMU output with a value reference of its own, a variable of the model description
    /// and of its documentation page, a column of the trajectory CSV with its value and a field
    /// of `/state`, with no other edit. (The FMU and the runner call these same functions on
    /// the core's rows.)
    #[test]
    fn a_new_output_is_one_row() {
        let mut outputs = output_rows();
        let released = outputs.len();
        outputs.push(Row::output(
            "control.probe",
            "s",
            Kind::Real,
            "Twice the time (this test only)",
            0,
            |o, _| Value::Real(2.0 * o.time),
        ));
        let built = build_from(CoreRows {
            params: param_rows(),
            outputs: outputs.clone(),
        });
        let info = &built.info;
        let v = info
            .table
            .by_name("control.probe")
            .expect("an FMU variable");
        assert_eq!(v.causality, cablerobot_core::table::Causality::Output);
        // a reference after the highest released (0.1.0), the released ones unmoved
        let released_highest = 352;
        assert!(v.vr > released_highest, "a new reference: {}", v.vr);
        for w in tables().info.table.variables() {
            if w.vr <= released_highest {
                assert_eq!(info.table.vr(w.name.as_ref()), w.vr, "{}", w.name);
            }
        }
        assert!(xml::model_description(info).contains("name=\"control.probe\""));
        assert!(docs::markdown_table(info).contains("control.probe"));
        let columns = columns_of(&outputs);
        assert_eq!(columns.len(), released + 1);
        assert_eq!(columns.last().map(String::as_str), Some("control.probe"));
        let sim = cablerobot_core::sim::Simulation::new(
            Params::default(),
            1.5,
            &cablerobot_core::rotator::RotatorMotion::default(),
            &cablerobot_core::sim::Targets::set_point(paper_set_point()),
        )
        .unwrap();
        let o = *sim.outputs();
        let mut values = Vec::new();
        values_of(&outputs, &o, &mut values);
        assert_eq!(values.last(), Some(&3.0));
        let layout = StateLayout::new(outputs);
        assert!(layout.field_names().contains(&"probe"));
    }
}
