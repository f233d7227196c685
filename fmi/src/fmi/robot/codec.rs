//! The robot's outputs in its FMU state: every field of [`Outputs`] that is not a function of
//! the simulation's state, in a fixed order.

use crate::fmi::state::{Reader, StateError, Writer};
use cablerobot_core::control::allocation::Residuals;
use cablerobot_core::control::TargetSample;
use cablerobot_core::plant::kinematics::Vector12;
use cablerobot_core::rotator::RotatorMotion;
use cablerobot_core::sim::Outputs;
use nalgebra::Vector3;

pub(super) fn write_outputs(w: &mut Writer, o: &Outputs) {
    w.f64(o.time);
    w.f64s(&o.tension);
    w.f64s(&o.tension_cmd);
    w.f64s(&o.length);
    w.f64s(&o.length_rate);
    w.bools(&o.slack);
    w.bools(&o.saturated);
    for v in [&o.x, &o.x_dot, &o.error, &o.signal] {
        w.f64s(v.as_slice());
    }
    for v in [&o.effector_ned, &o.rotator_force, &o.rotator_moment] {
        w.f64s(v.as_slice());
    }
    let r = &o.rotator;
    for v in [
        &r.position,
        &r.attitude,
        &r.velocity,
        &r.attitude_rate,
        &r.acceleration,
        &r.attitude_acc,
    ] {
        w.f64s(v.as_slice());
    }
    for v in [&o.target.x, &o.target.v, &o.target.a] {
        w.f64s(v.as_slice());
    }
    let res = &o.residual;
    w.f64s(&[
        o.tension_margin_low,
        o.tension_margin_high,
        res.effector_force,
        res.effector_moment,
        res.spreader_position,
        res.spreader_attitude,
    ]);
    w.bool(o.allocation_active);
    w.u32(o.allocation_count);
}

pub(super) fn read_outputs(r: &mut Reader<'_>) -> Result<Outputs, StateError> {
    let time = r.f64()?;
    let tension = r.f64s()?;
    let tension_cmd = r.f64s()?;
    let length = r.f64s()?;
    let length_rate = r.f64s()?;
    let slack = r.bools()?;
    let saturated = r.bools()?;
    let mut v12 = || -> Result<Vector12, StateError> { Ok(r.f64s::<12>()?.into()) };
    let (x, x_dot, error, signal) = (v12()?, v12()?, v12()?, v12()?);
    let mut v3 = || -> Result<Vector3<f64>, StateError> { Ok(r.f64s::<3>()?.into()) };
    let (effector_ned, rotator_force, rotator_moment) = (v3()?, v3()?, v3()?);
    let rotator = RotatorMotion {
        position: v3()?,
        attitude: v3()?,
        velocity: v3()?,
        attitude_rate: v3()?,
        acceleration: v3()?,
        attitude_acc: v3()?,
    };
    let mut v12 = || -> Result<Vector12, StateError> { Ok(r.f64s::<12>()?.into()) };
    let target = TargetSample {
        x: v12()?,
        v: v12()?,
        a: v12()?,
    };
    let [tension_margin_low, tension_margin_high, ef, em, sp, sa] = r.f64s::<6>()?;
    let allocation_active = r.bool()?;
    let allocation_count = r.u32()?;
    Ok(Outputs {
        tension_margin_low,
        tension_margin_high,
        residual: Residuals {
            effector_force: ef,
            effector_moment: em,
            spreader_position: sp,
            spreader_attitude: sa,
        },
        allocation_active,
        allocation_count,
        time,
        tension,
        tension_cmd,
        length,
        length_rate,
        slack,
        saturated,
        x,
        x_dot,
        effector_ned,
        rotator_force,
        rotator_moment,
        error,
        signal,
        rotator,
        target,
        slack_count: 0,
        saturated_count: 0,
        // a function of the state: recomputed from the restored simulation (robot/saved.rs)
        drive: cablerobot_core::sim::DriveOutputs::default(),
        governor_active: false,
        governor_reason: 0,
        governor_offset: Default::default(),
        governor_offset_rate: Default::default(),
        // a function of the state, the deck and the contact monitor: recomputed too
        contact: cablerobot_core::sim::ContactOutputs::default(),
    })
}
