//! The targets file: the modes to match and the parameters to free.
//!
//! ```json
//! {"modes": [{"frequency_hz": 2.37, "kind": "undamped", "label": "seat",
//!             "shape": {"pilot/seat": [0, 0, 1, 0, 0, 0]}, "weight": 1}],
//!  "parameters": [{"path": "components[3].seat.seat_stiffness_n_m", "min": 1e4, "max": 1e5}]}
//! ```
//!
//! `kind` (default `undamped`): `undamped` matches `√λ/2π` of `K φ = λ M φ`; `damped` the damped
//! frequency `Im s/2π` of the paired pole `s`; `peak` the SDOF resonance of the displacement
//! response of that pole, `√((Im s)² − (Re s)²)/2π = f_n √(1 − 2ζ²)` (Meirovitch, *Fundamentals
//! of Vibrations*, §3.2). `shape`: node `"<component>/<node>"` → `[ux, uy, uz, rx, ry, rz]`; when
//! given, the target is paired by MAC. A parameter may carry `tied` paths that move with it by the
//! same factor (a left/right pair kept symmetric).
//!
//! Beyond the shape, two optional fields restrict which modes a target may be paired with:
//! `"symmetry": "symmetric" | "antisymmetric"` (about `y = 0`, [`crate::dynamics::symmetry`]) and
//! `"component": "<name>"` (the mode holds at least [`COMPONENT_SHARE`] of its kinetic energy in
//! that component), so that a published "airframe + wing bending" mode is not paired with a
//! nearer antisymmetric or occupant mode.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::CalibrationError;

/// Which frequency of the model a target is compared with.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TargetKind {
    /// Undamped natural frequency.
    #[default]
    Undamped,
    /// Damped frequency `Im s / 2π`.
    Damped,
    /// SDOF displacement-resonance frequency of the pole, `f_n √(1 − 2ζ²)`.
    Peak,
}

/// One measured or published mode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeTarget {
    /// Frequency, Hz (> 0).
    pub frequency_hz: f64,
    /// Which model frequency it is.
    #[serde(default)]
    pub kind: TargetKind,
    /// Free text (echoed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// Measured shape at nodes `"<component>/<node>"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shape: Option<BTreeMap<String, [f64; 6]>>,
    /// Weight of its residual (default 1, > 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weight: Option<f64>,
    /// Only a mode of this symmetry about `y = 0` may be paired (a model with that plane).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub symmetry: Option<SymmetryKind>,
    /// Only a mode with at least [`COMPONENT_SHARE`] of its kinetic energy in this component
    /// (scenario name, e.g. "pilot", "airframe") may be paired.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub component: Option<String>,
}

/// Least kinetic-energy share of a target's `component` in its paired mode (the label threshold).
pub const COMPONENT_SHARE: f64 = 0.25;

/// A target's symmetry about `y = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SymmetryKind {
    /// Symmetric share ≥ 0.9.
    Symmetric,
    /// Symmetric share ≤ 0.1.
    Antisymmetric,
}

/// One free parameter, bounded: `0 < min ≤ initial ≤ max` (the optimiser works on `ln p`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterSpec {
    /// Field path as the validator prints it.
    pub path: String,
    /// Lower bound (> 0).
    pub min: f64,
    /// Upper bound (≥ min).
    pub max: f64,
    /// Further paths scaled by the same factor as `path`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tied: Vec<String>,
}

/// A targets file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Targets {
    /// Modes to match.
    pub modes: Vec<ModeTarget>,
    /// Parameters to free.
    pub parameters: Vec<ParameterSpec>,
}

/// Most targets and parameters a file may hold (each parameter costs two assemblies per step).
pub const MAX_TARGETS: usize = 200;
/// Most free parameters.
pub const MAX_PARAMETERS: usize = 50;

fn bad(path: impl Into<String>, reason: impl Into<String>) -> CalibrationError {
    CalibrationError::Field {
        path: path.into(),
        reason: reason.into(),
    }
}

/// Parses a targets file, naming the field of a syntax or type error. JSON cannot hold NaN; a
/// value out of range is refused by [`check`].
pub fn parse(text: &str) -> Result<Targets, CalibrationError> {
    let mut de = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize::<_, Targets>(&mut de).map_err(|e| {
        let path = e.path().to_string();
        bad(
            if path == "." { String::new() } else { path },
            e.into_inner().to_string(),
        )
    })
}

/// A parameters file: `{"parameters": [...]}`, the free parameters of a targets file on their
/// own (for targets read from a universal file, which holds no parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParametersFile {
    /// Parameters to free.
    pub parameters: Vec<ParameterSpec>,
}

/// Parses a parameters file, naming the field of a syntax or type error.
pub fn parse_parameters(text: &str) -> Result<Vec<ParameterSpec>, CalibrationError> {
    let mut de = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize::<_, ParametersFile>(&mut de)
        .map(|f| f.parameters)
        .map_err(|e| {
            let path = e.path().to_string();
            bad(
                if path == "." { String::new() } else { path },
                e.into_inner().to_string(),
            )
        })
}

/// Parses a free parameter given as `PATH=MIN:MAX` (the CLI's `--free`).
pub fn parse_free(text: &str) -> Result<ParameterSpec, CalibrationError> {
    let bad_form = || {
        bad(
            "--free",
            format!(
                "'{text}': expected PATH=MIN:MAX, e.g. components[0].seat.seat_stiffness_n_m=1e4:1e5"
            ),
        )
    };
    let (path, bounds) = text.rsplit_once('=').ok_or_else(bad_form)?;
    let (lo, hi) = bounds.split_once(':').ok_or_else(bad_form)?;
    let num = |s: &str| s.trim().parse::<f64>().map_err(|_| bad_form());
    Ok(ParameterSpec {
        path: path.trim().to_owned(),
        min: num(lo)?,
        max: num(hi)?,
        tied: Vec::new(),
    })
}

/// Checks the targets on their own and against the scenario's JSON value: finite positive
/// frequencies and weights, sizes, parameter paths that exist and hold a positive number inside
/// its bounds, `0 < min ≤ max`, no path freed twice, no more free parameters than targets.
pub fn check(t: &Targets, scenario: &serde_json::Value) -> Result<(), CalibrationError> {
    if t.modes.is_empty() {
        return Err(bad("modes", "no target modes"));
    }
    if t.modes.len() > MAX_TARGETS {
        return Err(bad(
            "modes",
            format!("{} targets (at most {MAX_TARGETS})", t.modes.len()),
        ));
    }
    if t.parameters.len() > MAX_PARAMETERS {
        let n = t.parameters.len();
        return Err(bad(
            "parameters",
            format!("{n} parameters (at most {MAX_PARAMETERS})"),
        ));
    }
    for (i, m) in t.modes.iter().enumerate() {
        check_mode(m, &format!("modes[{i}]"))?;
    }
    if t.parameters.is_empty() {
        return Err(bad("parameters", "no free parameters"));
    }
    if t.parameters.len() > t.modes.len() {
        return Err(bad(
            "parameters",
            format!(
                "{} free parameters but only {} target modes: the targets cannot determine them \
                 (free at most as many parameters as there are targets)",
                t.parameters.len(),
                t.modes.len()
            ),
        ));
    }
    let mut seen: Vec<&str> = Vec::new();
    for (i, p) in t.parameters.iter().enumerate() {
        let q = format!("parameters[{i}]");
        check_parameter(p, &q, scenario)?;
        for path in std::iter::once(&p.path).chain(&p.tied) {
            if seen.contains(&path.as_str()) {
                return Err(bad(format!("{q}.path"), format!("'{path}' is freed twice")));
            }
            seen.push(path);
        }
    }
    Ok(())
}

fn check_mode(m: &ModeTarget, q: &str) -> Result<(), CalibrationError> {
    if !(m.frequency_hz.is_finite() && m.frequency_hz > 0.0) {
        return Err(bad(
            format!("{q}.frequency_hz"),
            format!("must be finite and > 0, got {}", m.frequency_hz),
        ));
    }
    if let Some(w) = m.weight
        && !(w.is_finite() && w > 0.0)
    {
        return Err(bad(
            format!("{q}.weight"),
            format!("must be finite and > 0, got {w}"),
        ));
    }
    if let Some(shape) = &m.shape {
        if shape.values().flatten().all(|x| *x == 0.0) {
            return Err(bad(
                format!("{q}.shape"),
                "is zero everywhere (no MAC can be formed)",
            ));
        }
        for (node, v) in shape {
            if v.iter().any(|x| !x.is_finite()) {
                return Err(bad(format!("{q}.shape.{node}"), "must be finite"));
            }
        }
    }
    Ok(())
}

fn check_parameter(
    p: &ParameterSpec,
    q: &str,
    scenario: &serde_json::Value,
) -> Result<(), CalibrationError> {
    if !(p.min.is_finite() && p.min > 0.0) {
        return Err(bad(
            format!("{q}.min"),
            format!(
                "must be finite and > 0 (the fit works on ln p), got {}",
                p.min
            ),
        ));
    }
    if !(p.max.is_finite() && p.max >= p.min) {
        return Err(bad(
            format!("{q}.max"),
            format!("must be finite and ≥ min = {}, got {}", p.min, p.max),
        ));
    }
    let value =
        super::path::get(scenario, &p.path).map_err(|e| in_field(e, &format!("{q}.path")))?;
    if value.is_nan() || value <= 0.0 {
        return Err(bad(
            format!("{q}.path"),
            format!(
                "'{}' is {value}: only positive parameters can be calibrated",
                p.path
            ),
        ));
    }
    if value < p.min || value > p.max {
        return Err(bad(
            format!("{q}.path"),
            format!(
                "'{}' starts at {value}, outside [min, max] = [{}, {}]",
                p.path, p.min, p.max
            ),
        ));
    }
    for (k, t) in p.tied.iter().enumerate() {
        let v =
            super::path::get(scenario, t).map_err(|e| in_field(e, &format!("{q}.tied[{k}]")))?;
        if v == 0.0 {
            return Err(bad(
                format!("{q}.tied[{k}]"),
                format!("'{t}' is 0: scaling cannot move it"),
            ));
        }
    }
    Ok(())
}

/// A path error reported at the targets-file field that holds the path.
fn in_field(e: CalibrationError, field: &str) -> CalibrationError {
    match e {
        CalibrationError::Field { path, reason } => bad(field, format!("'{path}': {reason}")),
        other => other,
    }
}
