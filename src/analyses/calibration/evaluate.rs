//! The model as a function of the free parameters: `x_j = ln p_j`; every path of parameter `j`
//! (its `path` and `tied` ones) is scaled by `p_j / p_j⁰`. Each point is written into a copy of
//! the scenario's JSON value, read back as a [`VehicleSpec`], validated by the one validator and
//! assembled (an [`Assembler`] keeps unchanged components' reductions).

use serde_json::Value;

use super::CalibrationError;
use super::targets::ParameterSpec;
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::assembly::Assembler;
use crate::dynamics::modes::{Mode, ModeKind, ModeOptions, modal_analysis, undamped_modes};
use crate::model::components::ReductionSpec;
use crate::model::{ComponentSpec, VehicleSpec};

/// The scenario and its free parameters.
pub struct Evaluator {
    base: Value,
    params: Vec<ParameterSpec>,
    /// Initial value of each path of each parameter (`path` first, then `tied`).
    initial: Vec<Vec<f64>>,
    assembler: Assembler,
    /// Whether the damped poles are needed (a damped or peak target).
    pub needs_poles: bool,
    /// Rigid-body count the mode classification expects (0 on a base, else the model's).
    expected_rigid: Option<usize>,
}

/// The model at one point: its system and elastic modes.
pub struct ModelPoint {
    /// `ln p`.
    pub x: Vec<f64>,
    /// The scenario at `x`.
    pub value: Value,
    /// Assembled.
    pub system: SecondOrderSystem,
    /// Elastic modes, ascending (rigid-body and mechanism modes left out).
    pub modes: Vec<Mode>,
}

impl Evaluator {
    /// The evaluator of `params` (checked by [`super::targets::check`]) on `scenario`.
    pub fn new(
        scenario: &Value,
        params: &[ParameterSpec],
        needs_poles: bool,
    ) -> Result<Self, CalibrationError> {
        let initial = params
            .iter()
            .map(|p| {
                std::iter::once(&p.path)
                    .chain(&p.tied)
                    .map(|path| super::path::get(scenario, path))
                    .collect::<Result<Vec<f64>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        let has_base = scenario
            .get("bases")
            .and_then(Value::as_array)
            .is_some_and(|b| !b.is_empty());
        Ok(Self {
            base: scenario.clone(),
            params: params.to_vec(),
            initial,
            assembler: Assembler::default(),
            needs_poles,
            expected_rigid: has_base.then_some(0),
        })
    }

    /// `p⁰` (the value at each parameter's `path`).
    pub fn initial_values(&self) -> Vec<f64> {
        self.initial.iter().map(|v| v[0]).collect()
    }

    /// `ln p⁰`.
    pub fn x0(&self) -> Vec<f64> {
        self.initial.iter().map(|v| v[0].ln()).collect()
    }

    /// Bounds `[ln min, ln max]`.
    pub fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (
            self.params.iter().map(|p| p.min.ln()).collect(),
            self.params.iter().map(|p| p.max.ln()).collect(),
        )
    }

    /// The parameters.
    pub fn params(&self) -> &[ParameterSpec] {
        &self.params
    }

    /// Whether parameter `j` lives in a Craig-Bampton-reduced beam: its fixed-interface basis is
    /// recomputed at each value (eigenvector signs and mixing are arbitrary), so matrices at
    /// `p ± h` are in different coordinates and only the frequencies can be differenced.
    pub fn in_reduced_beam(&self, j: usize, spec: &VehicleSpec) -> bool {
        let p = &self.params[j];
        std::iter::once(&p.path).chain(&p.tied).any(|path| {
            component_index(path)
                .and_then(|i| spec.components.get(i))
                .is_some_and(|c| {
                    matches!(&c.model, ComponentSpec::Beam(b)
                        if matches!(b.reduction, ReductionSpec::CraigBampton { .. }))
                })
        })
    }

    /// The scenario's JSON value at `x`.
    pub fn value_at(&self, x: &[f64]) -> Result<Value, CalibrationError> {
        let mut v = self.base.clone();
        for (j, p) in self.params.iter().enumerate() {
            let factor = (x[j] - self.initial[j][0].ln()).exp();
            for (k, path) in std::iter::once(&p.path).chain(&p.tied).enumerate() {
                super::path::set(&mut v, path, self.initial[j][k] * factor)?;
            }
        }
        Ok(v)
    }

    /// The assembled system at `x` (validated first).
    pub fn system_at(
        &mut self,
        x: &[f64],
    ) -> Result<(Value, VehicleSpec, SecondOrderSystem), CalibrationError> {
        let value = self.value_at(x)?;
        let spec: VehicleSpec = serde_json::from_value(value.clone()).map_err(|e| {
            CalibrationError::Model(format!("the updated scenario does not read back: {e}"))
        })?;
        crate::model::validate::validate(&spec).map_err(|e| {
            CalibrationError::Model(format!("the updated scenario is invalid: {e}"))
        })?;
        let asm = self
            .assembler
            .assemble(&spec)
            .map_err(|e| CalibrationError::Model(e.to_string()))?;
        Ok((value, spec, asm.system))
    }

    /// The model at `x`: system and elastic modes (with poles when needed).
    pub fn point(&mut self, x: &[f64]) -> Result<(ModelPoint, VehicleSpec), CalibrationError> {
        let (value, spec, system) = self.system_at(x)?;
        let modes = self.modes_of(&system)?;
        Ok((
            ModelPoint {
                x: x.to_vec(),
                value,
                system,
                modes,
            },
            spec,
        ))
    }

    /// Elastic modes of `sys`.
    pub fn modes_of(&self, sys: &SecondOrderSystem) -> Result<Vec<Mode>, CalibrationError> {
        let opts = ModeOptions {
            expected_rigid_body_modes: self.expected_rigid,
            ..ModeOptions::default()
        };
        let modes = if self.needs_poles {
            modal_analysis(sys, &opts).map(|a| a.modes)
        } else {
            undamped_modes(sys, &opts).map(|m| m.0)
        }
        .map_err(|e| CalibrationError::Model(e.to_string()))?;
        Ok(modes
            .into_iter()
            .filter(|m| m.kind == ModeKind::Elastic)
            .collect())
    }
}

/// `i` of a path `components[i]…`.
fn component_index(path: &str) -> Option<usize> {
    let rest = path.strip_prefix("components[")?;
    rest[..rest.find(']')?].parse().ok()
}
