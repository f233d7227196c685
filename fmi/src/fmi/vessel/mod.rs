//! The `Vessel` FMU: the supply vessel of [`cablerobot_core::vessel`] as a dynamic system that
//! feels the cable robot's load. Inputs: the load at the crane point (the robot's `rotator.force.*`
//! and `rotator.moment.*`, NED). Outputs: the crane point's motion with the robot's `rotator.*`
//! input names, and the reference point's heave, roll and pitch. Parameters: `vessel.*` (the
//! vessel, [`VesselParams`]) and `sea.*` (the waves, `sea.hs` = 0 for calm water).
//!
//! One table (`ROWS` and the motion outputs) drives the variables, the getters and setters
//! and the FMU state.

use super::model::{
    Category, Experiment, InstanceContext, MessageSink, Model, ModelError, ModelInfo,
};
use super::osp::{Osp, OspGroup, ROTATOR_MOTION_GROUPS};
use super::rows::{self, row, Builder, Pins, Row, RowVariable, Tables, NO_RANGE};
use super::state::{Reader, Writer};
use super::variables::{Causality, Value, Variable};
use crate::fmi::UnloadCell;
use cablerobot_core::names::{
    motion_unit, ROTATOR_ACCS as ACCS, ROTATOR_AXES as AXES, ROTATOR_RATES as RATES,
};
use cablerobot_core::sea::{SeaState, ShipResponse};
use cablerobot_core::vessel::{CraneLoad, Vessel, VesselParams, STATE_LEN};
use nalgebra::Vector3;
use std::sync::Arc;

/// The model identifier: the .fmu and .so base name.
pub const MODEL_IDENTIFIER: &str = "Vessel";

/// The FMU's `description`.
const DESCRIPTION: &str = "A platform supply vessel that feels the load: linear 6-DOF seakeeping (mass and added mass, hydrostatic restoring, linear damping, station-keeping springs, wave excitation consistent with ShipMotion's RAOs) driven by the cable robot's load at the crane point, giving the crane point's motion as the robot's rotator inputs";

/// Every parameter of the model, as set through FMI.
#[derive(Debug, Clone, PartialEq)]
struct Config {
    vessel: VesselParams,
    hs: f64,
    tp: f64,
    heading: f64,
    seed: i32,
    components: i32,
    /// Start at the static equilibrium under the load inputs given in initialization mode.
    settle: bool,
}

impl Default for Config {
    fn default() -> Self {
        let sea = SeaState::sea_state_4();
        Self {
            vessel: VesselParams::supply_vessel(),
            hs: sea.hs,
            tp: sea.tp,
            heading: sea.heading,
            seed: 0,
            components: sea.components as i32,
            settle: true,
        }
    }
}

impl Config {
    /// The vessel these parameters describe at `t0`: in calm water when `sea.hs` = 0, else in
    /// the waves of `sea.*` through [`ShipResponse::supply_vessel`]'s quasi-static excitation.
    fn dynamics(&self, t0: f64) -> Result<Vessel, ModelError> {
        if self.hs == 0.0 {
            return Vessel::new(self.vessel.clone(), t0).map_err(vessel_error);
        }
        let mut sea = SeaState::new(self.hs, self.tp, self.heading);
        sea.seed = u64::from(self.seed.max(0) as u32);
        sea.components = usize::try_from(self.components).unwrap_or(0);
        Vessel::in_waves(
            self.vessel.clone(),
            &sea,
            &ShipResponse::supply_vessel(),
            t0,
        )
        .map_err(vessel_error)
    }
}

/// The parameters, in table order after the inputs and outputs. Sources and derivations of
/// the defaults: [`cablerobot_core::vessel`]'s parameter table (docs/coupling.md).
static ROWS: [Row<Config>; 36] = [
    row!(Real, "vessel.water_density", "kg/m3", NO_RANGE, "Water density rho (sea water, ITTC standard value)", |c| c.vessel.water_density),
    row!(Real, "vessel.mass", "kg", NO_RANGE, "Displacement mass m without the crane's load (8,000 t: an 85 m platform supply vessel, L 85 m, B 19 m, d 6.5 m, C_B 0.74)", |c| c.vessel.mass),
    row!(Real, "vessel.waterplane_area", "m2", NO_RANGE, "Waterplane area A_wp = C_wp L B, C_wp = 0.85; heave stiffness rho g A_wp", |c| c.vessel.waterplane_area),
    row!(Real, "vessel.gm_transverse", "m", NO_RANGE, "Transverse metacentric height GM_T (> 0; roll period 11 s by the IMO weather criterion's formula); roll stiffness rho g V GM_T", |c| c.vessel.gm_transverse),
    row!(Real, "vessel.gm_longitudinal", "m", NO_RANGE, "Longitudinal metacentric height GM_L (KB + BM_L - KG by the usual design estimates); pitch stiffness rho g V GM_L", |c| c.vessel.gm_longitudinal),
    row!(Real, "vessel.gyradius.roll", "m", NO_RANGE, "Dry radius of gyration about the roll axis (0.37 B)", |c| c.vessel.gyradius[0]),
    row!(Real, "vessel.gyradius.pitch", "m", NO_RANGE, "Dry radius of gyration about the pitch axis (0.25 L)", |c| c.vessel.gyradius[1]),
    row!(Real, "vessel.gyradius.yaw", "m", NO_RANGE, "Dry radius of gyration about the yaw axis (0.25 L)", |c| c.vessel.gyradius[2]),
    row!(Real, "vessel.added_mass.surge", "kg", NO_RANGE, "Constant added mass in surge (5 % of m)", |c| c.vessel.added_mass[0]),
    row!(Real, "vessel.added_mass.sway", "kg", NO_RANGE, "Constant added mass in sway (strip theory, rho pi d^2 / 2 per metre)", |c| c.vessel.added_mass[1]),
    row!(Real, "vessel.added_mass.heave", "kg", NO_RANGE, "Constant added mass in heave (heave period 7 s of the RAO)", |c| c.vessel.added_mass[2]),
    row!(Real, "vessel.added_mass.roll", "kg.m2", NO_RANGE, "Constant added inertia in roll (roll period 11 s)", |c| c.vessel.added_mass[3]),
    row!(Real, "vessel.added_mass.pitch", "kg.m2", NO_RANGE, "Constant added inertia in pitch (pitch period 6.5 s)", |c| c.vessel.added_mass[4]),
    row!(Real, "vessel.added_mass.yaw", "kg.m2", NO_RANGE, "Constant added inertia in yaw (a22 L^2 / 12)", |c| c.vessel.added_mass[5]),
    row!(Real, "vessel.damping_ratio.surge", "", NO_RANGE, "Linear damping of surge as a ratio of critical (a DP loop near critical)", |c| c.vessel.damping_ratio[0]),
    row!(Real, "vessel.damping_ratio.sway", "", NO_RANGE, "Linear damping of sway as a ratio of critical", |c| c.vessel.damping_ratio[1]),
    row!(Real, "vessel.damping_ratio.heave", "", NO_RANGE, "Linear damping of heave as a ratio of critical (the RAO's zeta3)", |c| c.vessel.damping_ratio[2]),
    row!(Real, "vessel.damping_ratio.roll", "", NO_RANGE, "Linear damping of roll as a ratio of critical (the RAO's zeta4)", |c| c.vessel.damping_ratio[3]),
    row!(Real, "vessel.damping_ratio.pitch", "", NO_RANGE, "Linear damping of pitch as a ratio of critical (the RAO's zeta5)", |c| c.vessel.damping_ratio[4]),
    row!(Real, "vessel.damping_ratio.yaw", "", NO_RANGE, "Linear damping of yaw as a ratio of critical", |c| c.vessel.damping_ratio[5]),
    row!(Real, "vessel.station_period.surge", "s", NO_RANGE, "Natural period of the station-keeping spring in surge (DP or soft mooring, 100-150 s)", |c| c.vessel.station_period[0]),
    row!(Real, "vessel.station_period.sway", "s", NO_RANGE, "Natural period of the station-keeping spring in sway", |c| c.vessel.station_period[1]),
    row!(Real, "vessel.station_period.yaw", "s", NO_RANGE, "Natural period of the station-keeping spring in yaw", |c| c.vessel.station_period[2]),
    row!(Real, "vessel.crane_point.x", "m", NO_RANGE, "Crane point (the robot's rotator origin) from the reference point (centre of flotation at the waterline), x forward in ship axes", |c| c.vessel.crane_point[0]),
    row!(Real, "vessel.crane_point.y", "m", NO_RANGE, "Crane point from the reference point, y starboard in ship axes", |c| c.vessel.crane_point[1]),
    row!(Real, "vessel.crane_point.z", "m", NO_RANGE, "Crane point from the reference point, z down in ship axes (negative: above the waterline)", |c| c.vessel.crane_point[2]),
    row!(Real, "vessel.heel_limit", "rad", NO_RANGE, "Largest heel or trim a step accepts (deck-edge immersion); beyond it the step ends with fmi2Discard", |c| c.vessel.heel_limit),
    row!(Real, "sea.hs", "m", NO_RANGE, "Significant wave height Hs; 0 = calm water (default: sea state 4, as ShipMotion)", |c| c.hs),
    row!(Real, "sea.tp", "s", NO_RANGE, "Peak period Tp of the JONSWAP spectrum", |c| c.tp),
    row!(Real, "sea.heading", "rad", NO_RANGE, "Direction the waves come from relative to the bow, positive to starboard", |c| c.heading),
    row!(Integer, "sea.seed", "", NO_RANGE, "Seed of the wave components (the same seed and sea state as ShipMotion give the same waves)", |c| c.seed),
    row!(Integer, "sea.components", "", NO_RANGE, "Number of regular wave components", |c| c.components),
    row!(Boolean, "vessel.settle", "", NO_RANGE, "Start at the static equilibrium under the load inputs given in initialization mode (else at the calm-water equilibrium, the load taking effect from the first step)", |c| c.settle),
    // calculated: read only (the glue refuses a set by causality)
    Row::calculated(
        "vessel.period.heave",
        "s",
        "Undamped natural heave period 2 pi sqrt((m + A33) / (rho g A_wp))",
        |c, _| Value::Real(c.vessel.coefficients().natural_periods()[2]),
    ),
    Row::calculated(
        "vessel.period.roll",
        "s",
        "Undamped natural roll period 2 pi sqrt((I44 + A44) / (rho g V GM_T))",
        |c, _| Value::Real(c.vessel.coefficients().natural_periods()[3]),
    ),
    Row::calculated(
        "vessel.period.pitch",
        "s",
        "Undamped natural pitch period 2 pi sqrt((I55 + A55) / (rho g V GM_L))",
        |c, _| Value::Real(c.vessel.coefficients().natural_periods()[4]),
    ),
];

/// The load inputs, in the order force north, east, down, moment north, east, down.
const LOAD: [&str; 6] = [
    "rotator.force.north",
    "rotator.force.east",
    "rotator.force.down",
    "rotator.moment.north",
    "rotator.moment.east",
    "rotator.moment.down",
];

/// Where a variable lives.
#[derive(Debug, Clone, Copy)]
enum VesselSlot {
    /// Input: the load, index into [`LOAD`].
    Load(usize),
    /// Output: crane point motion, 0..6 pose, 6..12 rates, 12..18 accelerations.
    Motion(usize),
    /// Output: the reference point's heave (down), roll, pitch.
    Reference(usize),
    /// A parameter: a row of [`ROWS`].
    Param(&'static Row<Config>),
}

fn build() -> Tables<VesselSlot> {
    let mut t = Builder::new();
    for (i, n) in LOAD.iter().enumerate() {
        let (unit, what) = if i < 3 {
            (
                "N",
                "External force on the vessel at the crane point, in N (NED): the robot's",
            )
        } else {
            (
                "N.m",
                "External moment on the vessel about the crane point, in N (NED): the robot's",
            )
        };
        t.add(
            Variable::real(*n, Causality::Input)
                .start(Value::Real(0.0))
                .unit(unit)
                .describe(format!("{what} {n}")),
            VesselSlot::Load(i),
        );
    }
    for (k, names) in [(0, AXES), (6, RATES), (12, ACCS)] {
        for (i, n) in names.iter().enumerate() {
            let lin = i < 3;
            let unit = motion_unit(k / 6, lin);
            let what = match k {
                0 if lin => format!(
                    "Crane point (rotator O_A), {} coordinate in N (NED)",
                    AXES[i]
                ),
                0 => format!("Vessel {} angle (zyx Euler)", AXES[i]),
                6 => format!("Time derivative of rotator.{}", AXES[i]),
                _ => format!("Second time derivative of rotator.{}", AXES[i]),
            };
            t.add(
                Variable::real(format!("rotator.{n}"), Causality::Output)
                    .unit(unit)
                    .describe(what),
                VesselSlot::Motion(k + i),
            );
        }
    }
    for (i, (n, unit, what)) in [
        (
            "vessel.down",
            "m",
            "Heave (down) of the reference point from its calm-water equilibrium",
        ),
        (
            "vessel.roll",
            "rad",
            "Roll (heel) of the vessel, starboard down",
        ),
        ("vessel.pitch", "rad", "Pitch (trim) of the vessel, bow up"),
    ]
    .into_iter()
    .enumerate()
    {
        t.add(
            Variable::real(n, Causality::Output)
                .unit(unit)
                .describe(what),
            VesselSlot::Reference(i),
        );
    }
    let d = Config::default();
    for row in &ROWS {
        t.add(row.variable(&d), VesselSlot::Param(row));
    }
    let pins = Pins::parse(
        MODEL_IDENTIFIER,
        include_str!("../../../../modelDescription/value-references/Vessel.txt"),
    );
    t.finish(&pins, |table| {
        ModelInfo::new(
            MODEL_IDENTIFIER,
            DESCRIPTION,
            table,
            (0.0, 20.0, 0.01),
            false,
        )
        .with_documentation(DOCUMENTATION)
        .with_osp(OSP)
    })
}

/// The model's tables, built on first use, freed at unload ([`crate::fmi::unload`]).
fn tables() -> Arc<Tables<VesselSlot>> {
    static T: UnloadCell<Tables<VesselSlot>> = UnloadCell::new();
    T.get_or_init(build)
}

/// Vessel's sections of documentation/index.html.
const DOCUMENTATION: &str = r#"<h2>Model</h2>
<p>Linear seakeeping of a rigid vessel in six degrees of freedom about its calm-water equilibrium, one equation per degree of freedom j: (M_jj + A_jj) eta_j'' + B_jj eta_j' + C_jj eta_j = F_wave,j(t) + F_load,j, with hydrostatic restoring C33 = rho g A_wp, C44 = rho g V GM_T, C55 = rho g V GM_L, station-keeping springs in surge, sway and yaw (natural periods <code>vessel.station_period.*</code>), damping as ratios of critical. The waves (<code>sea.*</code>, <code>sea.hs</code> = 0 for calm water) excite heave, roll and pitch with the quasi-static part of ShipMotion's RAOs times the stiffness, so that without load the default vessel moves as ShipMotion with the same sea state and seed.</p>
<p>The load (<code>rotator.force.*</code> in N, <code>rotator.moment.*</code> in N m about the crane point, both in the inertial NED frame: connect the cable robot's outputs of the same names) acts at the crane point <code>vessel.crane_point.*</code> and is held over each step. A load hanging from a crane point at height h above the reference point lowers the roll stiffness by W h: the static heel under a moment M is M / (rho g V GM_T - W h).</p>
<h2>Initialization</h2>
<p>With <code>vessel.settle</code> (default) the vessel starts at its static equilibrium under the load inputs given in initialization mode (a host that passes the robot's outputs then starts without a transient); otherwise at the calm-water equilibrium.</p>
<h2>Errors</h2>
<p>A vessel that cannot float upright (GM_T or GM_L &lt;= 0, non-positive mass or waterplane area, negative damping, ...) is refused at fmi2ExitInitializationMode with fmi2Error naming the parameter. A heel or trim beyond <code>vessel.heel_limit</code> (a load that would capsize the vessel, or leave the linear model) or a non-finite state ends the step with fmi2Discard and a message; the vessel keeps its state from before the step.</p>
<h2>Connections</h2>
<p>The outputs carry the names of the cable robot's rotator inputs; the inputs carry the names of its load outputs: every connection is name to same name (examples/osp/feedback/OspSystemStructure.xml).</p>
"#;

/// The OSP variable groups (examples/osp/feedback/Vessel_OspModelDescription.xml).
const OSP: Osp = Osp {
    comment: " OSP extended model description of Vessel.fmu: the crane point's motion in the
     inertial NED frame N (zyx Euler angles and their derivatives) and the external load at
     the crane point (force in N, moment in N m, NED). ",
    groups: &[
        ROTATOR_MOTION_GROUPS[0],
        ROTATOR_MOTION_GROUPS[1],
        ROTATOR_MOTION_GROUPS[2],
        ROTATOR_MOTION_GROUPS[3],
        ROTATOR_MOTION_GROUPS[4],
        ROTATOR_MOTION_GROUPS[5],
        OspGroup {
            element: "Force",
            name: "external force",
            refs: [
                "rotator.force.north",
                "rotator.force.east",
                "rotator.force.down",
            ],
        },
        OspGroup {
            element: "Torque",
            name: "external moment",
            refs: [
                "rotator.moment.north",
                "rotator.moment.east",
                "rotator.moment.down",
            ],
        },
    ],
};

/// One instance of the vessel model.
#[derive(Debug, Clone)]
pub struct VesselFmu {
    /// The variable tables, shared by the instances (taken at instantiation).
    tables: Arc<Tables<VesselSlot>>,
    config: Config,
    load: [f64; 6],
    start_time: f64,
    /// Built at fmi2ExitInitializationMode (or provisionally for getters before).
    dynamics: Option<Vessel>,
    initialized: bool,
}

impl VesselFmu {
    fn fresh(tables: Arc<Tables<VesselSlot>>) -> Self {
        Self {
            tables,
            config: Config::default(),
            load: [0.0; 6],
            start_time: 0.0,
            dynamics: None,
            initialized: false,
        }
    }

    fn crane_load(&self) -> CraneLoad {
        let l = &self.load;
        CraneLoad::new(
            Vector3::new(l[0], l[1], l[2]),
            Vector3::new(l[3], l[4], l[5]),
        )
    }

    /// The dynamics, built provisionally (calm start, settled) before initialization ended.
    fn dynamics(&mut self) -> Result<&Vessel, ModelError> {
        if self.dynamics.is_none() {
            let d = self.start()?;
            self.dynamics = Some(d);
        }
        Ok(self.dynamics.as_ref().expect("set above"))
    }

    /// The vessel at the start time, settled under the load inputs when `vessel.settle`.
    fn start(&self) -> Result<Vessel, ModelError> {
        let mut d = self.config.dynamics(self.start_time)?;
        if self.config.settle {
            d.settle(&self.crane_load()).map_err(vessel_error)?;
        }
        Ok(d)
    }
}

impl Model for VesselFmu {
    fn info() -> Arc<ModelInfo> {
        Arc::clone(&tables().info)
    }

    fn instantiate(_ctx: &InstanceContext) -> Result<Self, ModelError> {
        Ok(Self::fresh(tables()))
    }

    fn model_info(&self) -> &ModelInfo {
        &self.tables.info
    }

    fn get_value(&mut self, vr: u32) -> Result<Value, ModelError> {
        Ok(match *self.tables.slot(vr)? {
            VesselSlot::Load(i) => Value::Real(self.load[i]),
            VesselSlot::Param(row) => row.get(&self.config),
            VesselSlot::Motion(k) => {
                let m = self.dynamics()?.crane_motion();
                let v = m.fields()[k / 3];
                Value::Real(v[k % 3])
            }
            VesselSlot::Reference(i) => {
                let m = self.dynamics()?.reference_motion();
                Value::Real([m.position.z, m.attitude.x, m.attitude.y][i])
            }
        })
    }

    fn set_value(&mut self, vr: u32, value: Value) -> Result<(), ModelError> {
        let t = &*self.tables;
        let wrong = |v: Value| t.wrong_type(vr, v.var_type());
        match *t.slot(vr)? {
            VesselSlot::Load(i) => match value {
                Value::Real(x) => self.load[i] = x,
                other => return Err(wrong(other)),
            },
            VesselSlot::Param(row) => t.set_row(vr, row, &mut self.config, value)?,
            VesselSlot::Motion(_) | VesselSlot::Reference(_) => return Err(t.not_settable(vr)),
        }
        if !self.initialized {
            self.dynamics = None;
        }
        Ok(())
    }

    fn enter_initialization(
        &mut self,
        experiment: &Experiment,
        _log: &mut dyn MessageSink,
    ) -> Result<(), ModelError> {
        self.start_time = experiment.start_time;
        self.dynamics = None;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut dyn MessageSink) -> Result<(), ModelError> {
        let d = self.start()?;
        if self.config.settle && self.load.iter().any(|x| *x != 0.0) {
            let m = d.reference_motion();
            log.message(
                Category::Events,
                &format!(
                    "settled under the initial load: heave {:.4} m, roll {:.5} rad, pitch {:.5} rad",
                    m.position.z, m.attitude.x, m.attitude.y
                ),
            );
        }
        self.dynamics = Some(d);
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn MessageSink) -> Result<(), ModelError> {
        if !self.initialized {
            return Err(ModelError::NotInitialized);
        }
        let load = self.crane_load();
        let d = self.dynamics.as_mut().ok_or(ModelError::NotInitialized)?;
        d.step(t, h, &load).map_err(vessel_error)
    }

    fn terminate(&mut self, _log: &mut dyn MessageSink) {}

    fn reset(&mut self, _log: &mut dyn MessageSink) {
        *self = Self::fresh(Arc::clone(&self.tables));
    }

    fn save_state(&self) -> Vec<u8> {
        let mut w = Writer::new();
        rows::save(&ROWS, &self.config, &mut w);
        w.f64s(&self.load);
        w.f64(self.start_time);
        w.bool(self.initialized);
        match (&self.dynamics, self.initialized) {
            (Some(d), true) => {
                w.bool(true);
                w.f64s(&d.state());
            }
            _ => w.bool(false),
        }
        w.into_bytes()
    }

    fn restore_state(&mut self, payload: &[u8]) -> Result<(), ModelError> {
        let mut r = Reader::finite_only(payload);
        let mut next = Self::fresh(Arc::clone(&self.tables));
        rows::restore(&ROWS, &mut next.config, &mut r)?;
        next.load = r.f64s()?;
        next.start_time = r.f64()?;
        next.initialized = r.bool()?;
        let state: Option<[f64; STATE_LEN]> = if r.bool()? { Some(r.f64s()?) } else { None };
        r.finish()?;
        if let Some(s) = state {
            let mut d = next.config.dynamics(next.start_time)?;
            d.set_state(&s).map_err(vessel_error)?;
            next.dynamics = Some(d);
        }
        *self = next;
        Ok(())
    }
}

/// A capsize or a non-finite state leaves the vessel model intact (`fmi2Discard`: the host may
/// restore a saved state); a refused parameter or load is an error.
fn vessel_error(e: cablerobot_core::vessel::VesselError) -> ModelError {
    match e {
        cablerobot_core::vessel::VesselError::Capsize { .. }
        | cablerobot_core::vessel::VesselError::NonFinite { .. } => ModelError::discarded(e),
        _ => ModelError::refused(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variable_has_a_slot_and_known_units_and_the_names_match_the_robot() {
        let t = tables();
        assert_eq!(t.slots.len(), t.info.table.len());
        for v in t.info.table.variables() {
            if let Some(u) = v.unit {
                assert!(super::super::variables::base_units(u).is_some(), "{u}");
            }
        }
        let robot = super::super::robot::CableRobot::info();
        let mut motion = 0;
        for v in robot.table.variables() {
            let want = match v.causality {
                Causality::Input if v.name.starts_with("rotator.") => Causality::Output,
                Causality::Output if LOAD.contains(&v.name.as_str()) => Causality::Input,
                _ => continue,
            };
            let mine = t
                .info
                .table
                .by_name(&v.name)
                .unwrap_or_else(|| panic!("{}", v.name));
            assert_eq!(mine.causality, want, "{}", v.name);
            motion += 1;
        }
        assert_eq!(motion, 18 + LOAD.len());
    }
}
