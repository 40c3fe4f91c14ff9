//! The paper's vehicle calibrated to its Table 5 (coupled modes), by
//! [`crate::analyses::calibration`] from documented starting assumptions (`docs/calibration.md`).
//!
//! The paper publishes the wings (Table 2), the seat, cushion and occupant (Table 3) and the loads
//! (Table 4), not the airframe's FE model nor how the cushion meets the occupant. Only those
//! unknowns move:
//!
//! 1. **Cushion reading** (a discrete hypothesis, not fitted): the cushion *replaces* the
//!    Wan-Schimmels contact k1/c1, the only reading whose seat mode reaches 2.37 Hz as an
//!    undamped frequency (series 2.13, parallel 2.61 Hz).
//! 2. **Airframe elastic modes** (fitted): the vertical participation of the wing attachments
//!    (and the hub station they follow) in the first vertical bending mode, and the frequency of
//!    the second vertical bending mode. The stick model's first bending barely moves the wing
//!    attachments, so the 1 550 kg of wings and engines do not load it; a shell airframe with the
//!    wings on its frames can. Starting values: that participation × [`VB1_PARTICIPATION_START`],
//!    the second bending at [`VB2_START_HZ`] with the wing attachments' participation ×
//!    [`VB2_PARTICIPATION`] (held). The first bending frequency stays 7 Hz.
//! 3. **Occupant topology** (a discrete hypothesis, two files): the published Wan-Schimmels
//!    topology ([`FILE`], the defensible fit), or the head on the 10 kN/m link and the chest on
//!    the 134.4 kN/m one ([`HEAD_LINK_FILE`]: the links k3/c3 and k4/c4 of the paper's Table 3
//!    swapped), which gives a pilot mode near 7.87 Hz but contradicts Wan & Schimmels (1995).
//!
//! The shapes of airframe modes 1 and 4 are multiplied by −1 first (exact: a mode shape's sign is
//! arbitrary) so that the fitted entries are positive (the fit works on `ln p`).

use serde_json::Value;

use super::{PaperOptions, PilotModel, PresetError, paper_vehicle};
use crate::analyses::calibration::targets::{
    ModeTarget, ParameterSpec, SymmetryKind, TargetKind, Targets,
};
use crate::analyses::calibration::{CalibrationOptions, CalibrationResult, calibrate, path};
use crate::model::VehicleSpec;
use crate::model::components::{CushionTopology, FourMassSpec, OccupantSpec};

/// The defensible fit's file.
pub const FILE: &str = "paper-uam-calibrated.json";
/// The head-link hypothesis's file.
pub const HEAD_LINK_FILE: &str = "paper-uam-calibrated-head-link.json";
/// Starting factor on the wing attachments' vertical participation in the first bending mode.
pub const VB1_PARTICIPATION_START: f64 = 4.0;
/// Starting frequency of the second vertical bending mode, Hz (the stick model's: 32.07 Hz).
pub const VB2_START_HZ: f64 = 17.0;
/// Factor on the wing attachments' vertical participation in the second vertical bending mode.
pub const VB2_PARTICIPATION: f64 = 5.0;
/// Index of the airframe in the paper vehicle's components.
const AIRFRAME: usize = 0;
/// Index of the pilot.
const PILOT: usize = 3;
/// The airframe's first and second vertical bending modes among its elastic modes.
const VB1: usize = 0;
const VB2: usize = 3;
/// Nodes whose vertical participation is scaled together (the wing attachments and the hub
/// station they follow on the stick).
const ATTACH_NODES: [&str; 3] = ["wing_attach_left", "wing_attach_right", "hub"];

/// The paper's Table 5: label and frequency, Hz.
pub const TABLE5: [(&str, f64); 6] = [
    ("Seat", 2.37),
    ("Airframe Vertical Bend.", 4.33),
    ("Pilot", 7.87),
    ("Pilot+Airframe", 9.07),
    ("Pilot+Airframe", 9.58),
    ("Airframe Vertical Bend. + Wing Bend.", 14.70),
];

/// Occupant topology hypothesis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Occupant {
    /// Wan & Schimmels (1995) as published (the paper's Table 3).
    Published,
    /// Links k3/c3 and k4/c4 swapped: the head on the 10 kN/m link.
    HeadLink,
}

fn uz_path(mode: usize, node: &str) -> String {
    format!("components[{AIRFRAME}].modal.modes[{mode}].shape.{node}[2]")
}

fn set(v: &mut Value, p: &str, f: impl Fn(f64) -> f64) -> Result<(), PresetError> {
    let x = path::get(v, p).map_err(|e| PresetError::Tuning(e.to_string()))?;
    path::set(v, p, f(x)).map_err(|e| PresetError::Tuning(e.to_string()))
}

/// The starting vehicle of a hypothesis (module docs), as a JSON value.
pub fn starting_vehicle(occupant: Occupant) -> Result<Value, PresetError> {
    let spec = paper_vehicle(
        "start",
        PaperOptions {
            pilot: PilotModel::WanSchimmels(CushionTopology::Replace),
            ..PaperOptions::default()
        },
    )?;
    let mut v = serde_json::to_value(&spec).map_err(|e| PresetError::Tuning(e.to_string()))?;
    for mode in [VB1, VB2] {
        let shape = &mut v["components"][AIRFRAME]["modes"][mode]["shape"];
        if let Value::Object(map) = shape {
            for entry in map.values_mut() {
                if let Value::Array(xs) = entry {
                    for x in xs.iter_mut() {
                        *x = Value::from(-x.as_f64().unwrap_or(0.0));
                    }
                }
            }
        }
    }
    for node in ATTACH_NODES {
        set(&mut v, &uz_path(VB1, node), |x| x * VB1_PARTICIPATION_START)?;
        set(&mut v, &uz_path(VB2, node), |x| x * VB2_PARTICIPATION)?;
    }
    set(
        &mut v,
        &format!("components[{AIRFRAME}].modal.modes[{VB2}].freq_hz"),
        |_| VB2_START_HZ,
    )?;
    if occupant == Occupant::HeadLink {
        let mut fm = FourMassSpec::table3();
        fm.links_k_n_m.swap(1, 2);
        fm.links_c_n_s_m.swap(1, 2);
        v["components"][PILOT]["occupant"] = serde_json::to_value(OccupantSpec::FourMass(fm))
            .map_err(|e| PresetError::Tuning(e.to_string()))?;
    }
    Ok(v)
}

fn target(
    f: f64,
    kind: TargetKind,
    label: &str,
    symmetry: Option<SymmetryKind>,
    component: &str,
) -> ModeTarget {
    ModeTarget {
        frequency_hz: f,
        kind,
        label: Some(label.to_owned()),
        shape: None,
        weight: None,
        symmetry,
        component: Some(component.to_owned()),
    }
}

/// The targets of a hypothesis: Table 5 less the mode it cannot meet (7.87 Hz for the published
/// occupant, 9.07 Hz for the head link); the seat and airframe modes as undamped frequencies,
/// the pilot + airframe modes (heavily damped occupant poles) as damped frequencies, the head
/// link's 7.87 Hz pilot mode as undamped.
pub fn targets(occupant: Occupant) -> Targets {
    let sym = Some(SymmetryKind::Symmetric);
    let u = TargetKind::Undamped;
    let d = TargetKind::Damped;
    let mut modes = vec![
        target(2.37, u, TABLE5[0].0, None, "pilot"),
        target(4.33, u, TABLE5[1].0, sym, "airframe"),
    ];
    match occupant {
        Occupant::Published => modes.push(target(9.07, d, TABLE5[3].0, None, "pilot")),
        Occupant::HeadLink => modes.push(target(7.87, u, TABLE5[2].0, None, "pilot")),
    }
    modes.push(target(9.58, d, TABLE5[4].0, None, "pilot"));
    modes.push(target(14.70, u, TABLE5[5].0, sym, "airframe"));
    let attach = uz_path(VB1, ATTACH_NODES[0]);
    Targets {
        modes,
        parameters: vec![
            ParameterSpec {
                tied: ATTACH_NODES[1..].iter().map(|n| uz_path(VB1, n)).collect(),
                path: attach,
                min: 0.01,
                max: 1.0,
            },
            ParameterSpec {
                path: format!("components[{AIRFRAME}].modal.modes[{VB2}].freq_hz"),
                tied: vec![],
                min: 10.0,
                max: 40.0,
            },
        ],
    }
}

/// One calibrated preset: file, title, scenario and the calibration's result.
pub struct Calibrated {
    /// File name in `assets/scenarios/`.
    pub file: &'static str,
    /// The scenario.
    pub spec: VehicleSpec,
    /// The calibration (before/after, identifiability).
    pub result: CalibrationResult,
}

/// Runs the calibration of a hypothesis.
pub fn calibrated(occupant: Occupant) -> Result<Calibrated, PresetError> {
    let start = starting_vehicle(occupant)?;
    let t = targets(occupant);
    let result = calibrate(&start, &t, &CalibrationOptions::default())
        .map_err(|e| PresetError::Tuning(e.to_string()))?;
    let mut spec: VehicleSpec = serde_json::from_value(result.scenario.clone())
        .map_err(|e| PresetError::Tuning(e.to_string()))?;
    let (file, title) = match occupant {
        Occupant::Published => (
            FILE,
            "Paper UAM calibrated to Table 5: cushion replacing k1/c1, airframe bending modes fitted (docs/calibration.md)",
        ),
        Occupant::HeadLink => (
            HEAD_LINK_FILE,
            "Paper UAM calibrated to Table 5, hypothesis: head on the 10 kN/m occupant link (contradicts Wan & Schimmels 1995; docs/calibration.md)",
        ),
    };
    spec.title = title.to_owned();
    Ok(Calibrated { file, spec, result })
}

/// Both calibrated presets.
pub fn calibrated_presets() -> Result<Vec<Calibrated>, PresetError> {
    Ok(vec![
        calibrated(Occupant::Published)?,
        calibrated(Occupant::HeadLink)?,
    ])
}
