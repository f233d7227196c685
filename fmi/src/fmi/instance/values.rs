//! The value calls of an [`Instance`]: `fmi2Get*` and `fmi2Set*` with the checks every value
//! gets (reference, type, causality and variability in the phase, NaN, range), and the input
//! and output derivatives.

use super::Phase::{InitializationMode, Instantiated, StepComplete};
use super::{Call, Instance, Status};
use crate::fmi::model::{Category, Model, ModelError};
use crate::fmi::variables::{Kind, SetPhase, Variable};
use std::ffi::CString;
use std::sync::Arc;

/// Why `v` cannot be set to `value` (its value as a number, for the checks of Reals and
/// Integers) in phase `phase` (the instance's `state`), if it cannot.
#[inline]
fn set_refusal(
    v: &Variable,
    phase: SetPhase,
    state: super::Phase,
    value: Option<f64>,
) -> Option<String> {
    if !v.settable_in(phase) {
        return Some(format!(
            "{} (causality {}, variability {}) cannot be set in state {}",
            v.name,
            v.causality.name(),
            v.variability.name(),
            state.name()
        ));
    }
    let x = value?;
    if !x.is_finite() {
        return Some(format!("{} = {x} is not finite", v.name));
    }
    if let Some(min) = v.min {
        if x < min {
            return Some(format!("{} = {x} is below its minimum {min}", v.name));
        }
    }
    if let Some(max) = v.max {
        if x > max {
            return Some(format!("{} = {x} is above its maximum {max}", v.name));
        }
    }
    None
}

/// Why `v` cannot take a derivative of order `order` and value `x`, if it cannot.
fn derivative_refusal(v: &Variable, order: i32, x: f64) -> Option<String> {
    if v.causality != crate::fmi::variables::Causality::Input
        || v.variability != crate::fmi::variables::Variability::Continuous
    {
        return Some(format!(
            "{} (causality {}, variability {}) is not a continuous Real input",
            v.name,
            v.causality.name(),
            v.variability.name()
        ));
    }
    if order < 1 {
        return Some(format!(
            "derivative order {order} of {} must be at least 1",
            v.name
        ));
    }
    if !x.is_finite() {
        return Some(format!(
            "derivative of order {order} of {} = {x} is not finite",
            v.name
        ));
    }
    None
}

impl Instance {
    /// Checks that variable `vr` is of type `ty` (the per-value check of every get call:
    /// inlined, its refusal out of line).
    #[inline]
    fn lookup(&mut self, func: &str, vr: u32, ty: Kind) -> Result<(), Status> {
        match self.info.table.get(vr) {
            Some(v) if v.var_type == ty => Ok(()),
            _ => Err(self.refuse_lookup(func, vr, ty)),
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_lookup(&mut self, func: &str, vr: u32, ty: Kind) -> Status {
        let info = Arc::clone(&self.info);
        match info.table.get(vr) {
            Some(v) => self.refuse(
                func,
                &format!(
                    "{} (value reference {vr}) is a {}, not a {}",
                    v.name,
                    v.var_type.name(),
                    ty.name()
                ),
            ),
            None => self.refuse(
                func,
                &format!(
                    "unknown value reference {vr} (this model has 0..{})",
                    info.table.len().saturating_sub(1)
                ),
            ),
        }
    }

    fn set_phase(&self) -> Option<SetPhase> {
        match self.phase {
            Instantiated => Some(SetPhase::Instantiated),
            InitializationMode => Some(SetPhase::Initialization),
            StepComplete => Some(SetPhase::Stepping),
            _ => None,
        }
    }

    fn check_set(
        &mut self,
        func: &str,
        vr: u32,
        ty: Kind,
        value: Option<f64>,
    ) -> Result<(), Status> {
        let phase = self.set_phase().expect("checked by check_phase");
        let refusal = match self.info.table.get(vr) {
            Some(v) if v.var_type == ty => set_refusal(v, phase, self.phase, value),
            _ => return Err(self.refuse_lookup(func, vr, ty)),
        };
        match refusal {
            None => Ok(()),
            Some(msg) => Err(self.refuse(func, &msg)),
        }
    }

    fn setter<T: Copy>(
        &mut self,
        call: Call,
        ty: Kind,
        vrs: &[u32],
        values: &[T],
        as_f64: impl Fn(T) -> Option<f64>,
        set: impl Fn(&mut dyn Model, u32, T) -> Result<(), ModelError>,
    ) -> Status {
        if let Err(s) = self.check_phase(call) {
            return s;
        }
        let func = call.name();
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Err(s) = self.check_set(func, vr, ty, as_f64(x)) {
                return s;
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Err(e) = set(self.model.as_mut(), vr, x) {
                return self.model_result(func, Err(e));
            }
        }
        Status::Ok
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        self.setter(Call::SetReal, Kind::Real, vrs, values, Some, |m, vr, x| {
            m.set_real(vr, x)
        })
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        self.setter(
            Call::SetInteger,
            Kind::Integer,
            vrs,
            values,
            |x| Some(x as f64),
            |m, vr, x| m.set_integer(vr, x),
        )
    }

    /// fmi2SetBoolean: a value other than `I::default()` (false, or 0 for a C fmi2Boolean) is
    /// true, so that the C ABI passes the host's array as it is.
    pub fn set_boolean<I: Copy + Default + PartialEq>(
        &mut self,
        vrs: &[u32],
        values: &[I],
    ) -> Status {
        self.setter(
            Call::SetBoolean,
            Kind::Boolean,
            vrs,
            values,
            |_| None,
            |m, vr, x| m.set_boolean(vr, x != I::default()),
        )
    }

    /// fmi2SetString: `values[i]` is None for a NULL pointer or text that is not UTF-8.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> Status {
        const F: &str = "fmi2SetString";
        if let Some(i) = values.iter().position(Option::is_none) {
            let name = self.info.table.name(vrs[i]);
            return self.refuse(F, &format!("value {i} for {name} is NULL or not UTF-8"));
        }
        self.setter(
            Call::SetString,
            Kind::String,
            vrs,
            values,
            |_| None,
            |m, vr, x| m.set_string(vr, x.unwrap_or_default()),
        )
    }

    /// The values of `vrs` into `out`, each converted from the model's type `T` (the C ABI's
    /// fmi2Boolean is an int: `i32::from(bool)`), with no buffer of their own.
    fn getter<T, O: From<T>>(
        &mut self,
        call: Call,
        ty: Kind,
        vrs: &[u32],
        out: &mut [O],
        get: impl Fn(&mut dyn Model, u32) -> Result<T, ModelError>,
    ) -> Status {
        if let Err(s) = self.check_phase(call) {
            return s;
        }
        let func = call.name();
        for &vr in vrs {
            if let Err(s) = self.lookup(func, vr, ty) {
                return s;
            }
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            match get(self.model.as_mut(), vr) {
                Ok(x) => *o = O::from(x),
                Err(e) => return self.model_result(func, Err(e)),
            }
        }
        Status::Ok
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        const F: &str = "fmi2GetReal";
        if let Err(s) = self.check_phase(Call::GetReal) {
            return s;
        }
        for &vr in vrs {
            if let Err(s) = self.lookup(F, vr, Kind::Real) {
                return s;
            }
        }
        // one pass over the model's values (the outputs looked up once per call)
        match self.model.get_reals(vrs, out) {
            Ok(()) => Status::Ok,
            Err(e) => self.model_result(F, Err(e)),
        }
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.getter(Call::GetInteger, Kind::Integer, vrs, out, |m, vr| {
            m.get_integer(vr)
        })
    }

    /// fmi2GetBoolean, into booleans or into the C ABI's ints (1 for true).
    pub fn get_boolean<O: From<bool>>(&mut self, vrs: &[u32], out: &mut [O]) -> Status {
        self.getter(Call::GetBoolean, Kind::Boolean, vrs, out, |m, vr| {
            m.get_boolean(vr)
        })
    }

    /// fmi2GetString: the strings stay valid until the next call on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[CString], Status> {
        let mut texts = vec![String::new(); vrs.len()];
        let s = self.getter(Call::GetString, Kind::String, vrs, &mut texts, |m, vr| {
            m.get_string(vr)
        });
        if s != Status::Ok {
            return Err(s);
        }
        self.strings = texts
            .into_iter()
            .map(|t| CString::new(t.replace('\0', "")).unwrap_or_default())
            .collect();
        Ok(&self.strings)
    }

    /// fmi2SetRealInputDerivatives. Derivatives of any order >= 1 of any continuous Real input
    /// are accepted: the model uses those it can (see [`Model::set_input_derivative`]) and the
    /// rest are ignored with one warning per variable (and one per variable for orders above
    /// the ones the model uses), not one per call.
    pub fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        const F: &str = "fmi2SetRealInputDerivatives";
        if let Err(s) = self.check_phase(Call::SetRealInputDerivatives) {
            return s;
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let refusal = match self.info.table.get(vr) {
                Some(v) if v.var_type == Kind::Real => derivative_refusal(v, order, x),
                _ => return self.refuse_lookup(F, vr, Kind::Real),
            };
            if let Some(msg) = refusal {
                return self.refuse(F, &msg);
            }
        }
        // A dry run on the model's own rules first, so that a refusal changes nothing.
        let mut probe = match self.probe_model() {
            Ok(p) => p,
            Err(s) => return s,
        };
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            match probe.set_input_derivative(vr, order as u32, x) {
                Ok(())
                | Err(ModelError::NoInputDerivatives(_) | ModelError::DerivativeOrder { .. }) => {}
                Err(e) => return self.model_result(F, Err(e)),
            }
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            match self.model.set_input_derivative(vr, order as u32, x) {
                Ok(()) => {}
                Err(
                    e @ (ModelError::NoInputDerivatives(_) | ModelError::DerivativeOrder { .. }),
                ) => {
                    let high = matches!(e, ModelError::DerivativeOrder { .. });
                    if self.ignored_derivatives.insert((vr, high)) {
                        self.emit(
                            Category::Warning,
                            &format!(
                                "{F}: {e}: ignored; further derivatives {}of {} are ignored without a message",
                                if high { "of such orders " } else { "" },
                                self.info.table.name(vr)
                            ),
                        );
                    }
                }
                Err(e) => return self.model_result(F, Err(e)),
            }
        }
        Status::Ok
    }

    /// fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder = 0).
    pub fn get_output_derivatives(&mut self, vrs: &[u32]) -> Status {
        const F: &str = "fmi2GetRealOutputDerivatives";
        if let Err(s) = self.check_phase(Call::GetRealOutputDerivatives) {
            return s;
        }
        let _ = vrs;
        self.refuse(
            F,
            "output derivatives are not supported (maxOutputDerivativeOrder = 0)",
        )
    }

    /// fmi2GetDirectionalDerivative: not supported.
    pub fn get_directional_derivative(&mut self) -> Status {
        const F: &str = "fmi2GetDirectionalDerivative";
        if let Err(s) = self.check_phase(Call::GetDirectionalDerivative) {
            return s;
        }
        self.refuse(
            F,
            "directional derivatives are not supported (providesDirectionalDerivative = false)",
        )
    }
}
