//! Preset scenarios: the paper's UAM vehicle (a BO105-like airframe, two XV-15 wings with two
//! engines each, the pilot on seat and cushion) and its variants. The JSON files in
//! `assets/scenarios/` are generated from here by
//! `cargo run --example generate_presets --no-default-features -- assets/scenarios/`.
//! Every number and its source or assumption: `docs/paper-model.md`.
//!
//! Beyond the paper, three generated UAM vehicles ([`vehicle_presets`]): a multicopter
//! ([`multicopter`]), a lift+cruise vehicle ([`lift_cruise`]) and a tilt-rotor ([`tiltrotor`]),
//! built from [`parts`]; their invented numbers and the reasons for them: `docs/vehicles.md`.
//! [`benchmark`]: the large vehicle of the speed budgets (generated, not shipped).

pub mod benchmark;
pub mod bo105;
pub mod calibrated;
pub mod lift_cruise;
pub mod multicopter;
pub mod parts;
pub mod tiltrotor;

use faer::Mat;

use crate::dynamics::linalg;
use crate::model::components::{
    CushionTopology, DampingSpec, Mat3, OccupantSpec, PointMassSpec, ReductionSpec, SeatSpec,
    SectionSpec, StationSpec, Vec3,
};
use crate::model::operation::OperationSpec;
use crate::model::{ComponentEntry, ComponentSpec, ConnectionSpec, SCENARIO_VERSION, VehicleSpec};

/// Errors building a preset.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PresetError {
    /// A component could not be built.
    #[error("preset component: {0}")]
    Component(String),
    /// A solver failed.
    #[error("preset solver: {0}")]
    Solver(String),
    /// The tuning has no solution.
    #[error("preset tuning: {0}")]
    Tuning(String),
}

impl PresetError {
    pub(crate) fn beam(e: crate::dynamics::beam::BeamError) -> Self {
        Self::Component(e.to_string())
    }
    pub(crate) fn linalg(e: linalg::LinalgError) -> Self {
        Self::Solver(e.to_string())
    }
}

/// XV-15 wing, paper's Table 2: half-span, m.
pub const WING_HALF_SPAN_M: f64 = 5.3;
/// Table 2: mass per half-span, kg.
pub const WING_MASS_KG: f64 = 575.0;
/// Table 2: out-of-plane (flap) bending stiffness, N m².
pub const WING_EI_FLAP_N_M2: f64 = 10.7e6;
/// Table 2: chordwise bending stiffness, N m².
pub const WING_EI_CHORD_N_M2: f64 = 32.4e6;
/// Table 2: torsional stiffness GJ, N m².
pub const WING_GJ_N_M2: f64 = 8.1e6;
/// Chord, m (unverified: an XV-15 value recalled from the literature, not in the paper).
pub const WING_CHORD_M: f64 = 1.6;
/// Axial stiffness EA, N: not given; a stiff value (axial modes are far above the band of interest).
pub const WING_EA_N: f64 = 1.0e9;
/// Torsional mass moment per length factor: ρJ = factor · m′ · c²/12 (a uniform mass spread over
/// the chord, about mid-chord). Assumption: 1.
pub const WING_RHO_J_FACTOR: f64 = 1.0;
/// Engine mass, kg (paper's Table 2, "assumed").
pub const ENGINE_MASS_KG: f64 = 100.0;
/// Engine stations as fractions of the half-span (assumption: mid-span and tip).
pub const ENGINE_STATIONS: [(&str, f64); 2] = [("engine_inner", 0.5), ("engine_outer", 1.0)];
/// Engine rotary inertia about its own CG, kg m²: a 100 kg solid cylinder of radius 0.3 m and
/// length 1.5 m along x (nacelle with propeller hub): ½ m r² = 4.5 about x, m(3r² + L²)/12 = 21
/// about y and z. Assumption.
pub const ENGINE_INERTIA_KG_M2: Mat3 = [[4.5, 0.0, 0.0], [0.0, 21.0, 0.0], [0.0, 0.0, 21.0]];
/// The uniform XV-15 half-wing section of the paper's Table 2 (EI flap and chord, GJ,
/// m′ = 575 kg / 5.3 m) with EA = 2e9 N and a torsional mass moment of 20 kg m: the section the
/// reduction and assembly tests and the benchmark share (the presets derive EA and ρJ from the
/// constants above instead).
pub fn xv15_test_section() -> crate::model::components::SectionSpec {
    crate::model::components::SectionSpec {
        ea_n: 2.0e9,
        ei_flap_n_m2: WING_EI_FLAP_N_M2,
        ei_chord_n_m2: WING_EI_CHORD_N_M2,
        gj_n_m2: WING_GJ_N_M2,
        mass_per_length_kg_m: WING_MASS_KG / WING_HALF_SPAN_M,
        polar_inertia_per_length_kg_m: 20.0,
    }
}

/// Fixed-interface modes kept per wing (the paper's "6 rigid + 6 elastic modes each").
pub const WING_MODES: usize = 6;
/// Modal damping ratio of the wings' fixed-interface modes (assumption: 2 %).
pub const WING_DAMPING_RATIO: f64 = 0.02;
/// Finite elements per wing segment (root → inner engine → tip).
pub const WING_ELEMENTS_PER_SEGMENT: usize = 5;
/// Wan-Schimmels occupant mass, kg (paper's Table 3 sum), used for the rigid pilot.
pub const OCCUPANT_MASS_KG: f64 = 36.0 + 5.5 + 15.0 + 4.17;
/// The 1P vibratory thrust per engine, N (paper's Table 4).
pub const ENGINE_THRUST_1P_N: f64 = 160.0;

/// Wing side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// +y.
    Left,
    /// −y.
    Right,
}

impl Side {
    /// Component name.
    pub fn component(self) -> &'static str {
        match self {
            Side::Left => "wing_left",
            Side::Right => "wing_right",
        }
    }
    fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
    fn root(self) -> Vec3 {
        match self {
            Side::Left => bo105::WING_ATTACH_LEFT_M,
            Side::Right => bo105::WING_ATTACH_RIGHT_M,
        }
    }
}

/// One XV-15 wing (Table 2) from the attachment point along ±y, two engines, Craig-Bampton
/// reduced with the root as boundary.
pub fn wing(side: Side) -> crate::model::components::BeamSpec {
    let r = side.root();
    let at = |f: f64| [r[0], r[1] + side.sign() * f * WING_HALF_SPAN_M, r[2]];
    let m_per_l = WING_MASS_KG / WING_HALF_SPAN_M;
    let sec = SectionSpec {
        ea_n: WING_EA_N,
        ei_flap_n_m2: WING_EI_FLAP_N_M2,
        ei_chord_n_m2: WING_EI_CHORD_N_M2,
        gj_n_m2: WING_GJ_N_M2,
        mass_per_length_kg_m: m_per_l,
        polar_inertia_per_length_kg_m: WING_RHO_J_FACTOR * m_per_l * WING_CHORD_M * WING_CHORD_M
            / 12.0,
    };
    let mut stations = vec![StationSpec {
        name: "root".into(),
        position_m: r,
    }];
    for (name, f) in ENGINE_STATIONS {
        stations.push(StationSpec {
            name: name.into(),
            position_m: at(f),
        });
    }
    crate::model::components::BeamSpec {
        sections: vec![sec; stations.len() - 1],
        stations,
        elements_per_segment: WING_ELEMENTS_PER_SEGMENT,
        flap_direction: [0.0, 0.0, 1.0],
        point_masses: ENGINE_STATIONS
            .iter()
            .map(|(name, _)| PointMassSpec {
                label: (*name).to_string(),
                node: (*name).to_string(),
                mass_kg: ENGINE_MASS_KG,
                inertia_kg_m2: ENGINE_INERTIA_KG_M2,
                offset_m: [0.0; 3],
            })
            .collect(),
        clamps: vec![],
        damping: DampingSpec::Modal {
            ratio: WING_DAMPING_RATIO,
        },
        reduction: ReductionSpec::CraigBampton {
            boundary: vec!["root".into()],
            modes: Some(WING_MODES),
            cutoff_hz: None,
        },
    }
}

/// Pilot model of a preset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PilotModel {
    /// Wan-Schimmels with the given cushion topology.
    WanSchimmels(CushionTopology),
    /// A rigid mass of [`OCCUPANT_MASS_KG`] on the same seat and cushion.
    Rigid,
}

/// What a preset contains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperOptions {
    /// The pilot's model.
    pub pilot: PilotModel,
    /// Add a co-pilot and two rear passengers (Wan-Schimmels, series cushion).
    pub passengers: bool,
    /// The airframe's isolated first vertical bending frequency, Hz.
    pub first_bending_hz: f64,
}

impl Default for PaperOptions {
    fn default() -> Self {
        Self {
            pilot: PilotModel::WanSchimmels(CushionTopology::Series),
            passengers: false,
            first_bending_hz: bo105::DEFAULT_FIRST_BENDING_HZ,
        }
    }
}

fn seat(floor: Vec3, pilot: PilotModel) -> SeatSpec {
    let mut s = SeatSpec::paper_default(floor);
    match pilot {
        PilotModel::WanSchimmels(t) => s.cushion_topology = t,
        PilotModel::Rigid => {
            s.occupant = OccupantSpec::Rigid {
                mass_kg: OCCUPANT_MASS_KG,
            }
        }
    }
    s
}

/// The paper's vehicle with `opts`.
pub fn paper_vehicle(title: &str, opts: PaperOptions) -> Result<VehicleSpec, PresetError> {
    let af = bo105::airframe(opts.first_bending_hz)?;
    let mut components = vec![ComponentEntry {
        name: "airframe".into(),
        model: ComponentSpec::Modal(af.modal),
    }];
    let mut connections = Vec::new();
    for side in [Side::Left, Side::Right] {
        components.push(ComponentEntry {
            name: side.component().into(),
            model: ComponentSpec::Beam(wing(side)),
        });
        let attach = match side {
            Side::Left => "airframe/wing_attach_left",
            Side::Right => "airframe/wing_attach_right",
        };
        connections.push(ConnectionSpec::Rigid {
            master: attach.into(),
            slave: format!("{}/root", side.component()),
        });
    }
    let mut occupants: Vec<(&str, &str, Vec3, PilotModel)> = vec![(
        "pilot",
        "airframe/pilot_floor",
        bo105::PILOT_FLOOR_M,
        opts.pilot,
    )];
    if opts.passengers {
        let ws = PilotModel::WanSchimmels(CushionTopology::Series);
        occupants.push((
            "copilot",
            "airframe/copilot_floor",
            bo105::COPILOT_FLOOR_M,
            ws,
        ));
        occupants.push((
            "pax_left",
            "airframe/pax_left_floor",
            bo105::PAX_LEFT_FLOOR_M,
            ws,
        ));
        occupants.push((
            "pax_right",
            "airframe/pax_right_floor",
            bo105::PAX_RIGHT_FLOOR_M,
            ws,
        ));
    }
    let mut outputs = Vec::new();
    for (name, floor_node, pos, model) in &occupants {
        components.push(ComponentEntry {
            name: (*name).to_string(),
            model: ComponentSpec::Seat(seat(*pos, *model)),
        });
        connections.push(ConnectionSpec::Rigid {
            master: (*floor_node).to_string(),
            slave: format!("{name}/floor"),
        });
        for d in ["ux", "uy", "uz"] {
            outputs.push(format!("{name}/seat_pad/{d}"));
        }
        for d in ["ux", "uy", "uz"] {
            outputs.push(format!("{name}/floor/{d}"));
        }
        let top = match model {
            PilotModel::Rigid => "body",
            PilotModel::WanSchimmels(_) => "head",
        };
        outputs.push(format!("{name}/{top}/uz"));
    }
    let mut inputs = Vec::new();
    for side in [Side::Left, Side::Right] {
        for (engine, _) in ENGINE_STATIONS {
            for f in ["fx", "fz"] {
                inputs.push(format!("{}/{engine}/{f}", side.component()));
            }
        }
    }
    let mut spec = VehicleSpec {
        version: SCENARIO_VERSION,
        title: title.into(),
        components,
        connections,
        bases: vec![],
        inputs,
        outputs,
        operation: None,
        migrated_from: None,
    };
    spec.operation = Some(OperationSpec::paper_default(&spec.engine_hub_nodes()));
    Ok(spec)
}

/// Every preset: (file name, scenario), as `generate_presets` writes them.
pub fn paper_presets() -> Result<Vec<(&'static str, VehicleSpec)>, PresetError> {
    let d = PaperOptions::default();
    let list: [(&str, &str, PaperOptions); 5] = [
        (
            "paper-uam.json",
            "Paper UAM: BO105-like airframe, two XV-15 wings with four engines, Wan-Schimmels pilot (series cushion)",
            d,
        ),
        (
            "paper-uam-rigid-pilot.json",
            "Paper UAM, pilot as a rigid 60.67 kg mass on the seat (Fig. 8 comparison)",
            PaperOptions {
                pilot: PilotModel::Rigid,
                ..d
            },
        ),
        (
            "paper-uam-passengers.json",
            "Paper UAM with pilot, co-pilot and two rear passengers (Wan-Schimmels, series cushion)",
            PaperOptions {
                passengers: true,
                ..d
            },
        ),
        (
            "paper-uam-cushion-replace.json",
            "Paper UAM, cushion replacing the pelvis contact k1/c1",
            PaperOptions {
                pilot: PilotModel::WanSchimmels(CushionTopology::Replace),
                ..d
            },
        ),
        (
            "paper-uam-cushion-parallel.json",
            "Paper UAM, cushion in parallel with the pelvis contact k1/c1",
            PaperOptions {
                pilot: PilotModel::WanSchimmels(CushionTopology::Parallel),
                ..d
            },
        ),
    ];
    list.into_iter()
        .map(|(file, title, o)| Ok((file, paper_vehicle(title, o)?)))
        .collect()
}

/// The generated UAM vehicles beyond the paper: (file name, scenario), as `generate_presets`
/// writes them (`docs/vehicles.md`).
pub fn vehicle_presets() -> Result<Vec<(&'static str, VehicleSpec)>, PresetError> {
    Ok(vec![
        (multicopter::FILE, multicopter::vehicle()?),
        (lift_cruise::FILE, lift_cruise::vehicle()?),
        (tiltrotor::FILE, tiltrotor::vehicle()?),
    ])
}

/// Every preset the generator writes: [`paper_presets`] then [`vehicle_presets`].
pub fn all_presets() -> Result<Vec<(&'static str, VehicleSpec)>, PresetError> {
    let mut v = paper_presets()?;
    v.extend(vehicle_presets()?);
    Ok(v)
}

/// The JSON text of a preset as written to disk (pretty, trailing newline).
pub fn to_json(spec: &VehicleSpec) -> Result<String, PresetError> {
    serde_json::to_string_pretty(spec)
        .map(|s| s + "\n")
        .map_err(|e| PresetError::Component(e.to_string()))
}

/// One undamped coupled mode: frequency and share of kinetic energy per mass part.
#[derive(Clone, Debug)]
pub struct CoupledMode {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// (part, share `φᵀ M_part φ / φᵀ M φ`), largest first.
    pub shares: Vec<(String, f64)>,
}

/// Undamped modes of an assembled system (massless coordinates condensed exactly), with the
/// kinetic-energy share of each part.
pub fn coupled_modes(
    sys: &crate::dynamics::SecondOrderSystem,
) -> Result<Vec<CoupledMode>, PresetError> {
    let zero = linalg::massless_coords(sys.mass.as_ref());
    let n = sys.mass.nrows();
    let keep: Vec<usize> = (0..n).filter(|i| !zero.contains(i)).collect();
    let (kk, mm) = linalg::condense_massless(sys.stiffness.as_ref(), sys.mass.as_ref())
        .map_err(PresetError::linalg)?;
    let (lam, phi) =
        linalg::sym_generalized_eig(kk.as_ref(), mm.as_ref()).map_err(PresetError::linalg)?;
    let parts: Vec<(String, Mat<f64>)> = sys
        .mass_by_part
        .iter()
        .map(|(nm, m)| (nm.clone(), m.restricted(&keep).dense(keep.len())))
        .collect();
    let mut out = Vec::with_capacity(lam.len());
    for (k, &l) in lam.iter().enumerate() {
        let v = phi.col(k);
        let total = v.transpose() * &mm * v;
        let mut shares: Vec<(String, f64)> = parts
            .iter()
            .map(|(nm, m)| (nm.clone(), (v.transpose() * m * v) / total))
            .collect();
        shares.sort_by(|a, b| b.1.total_cmp(&a.1));
        out.push(CoupledMode {
            freq_hz: l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
            shares,
        });
    }
    Ok(out)
}

/// Shares summed per component (the text before the first `/` of the part name).
pub fn shares_by_component(mode: &CoupledMode) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for (nm, s) in &mode.shares {
        let c = nm.split('/').next().unwrap_or(nm).to_string();
        match out.iter_mut().find(|(n, _)| *n == c) {
            Some(e) => e.1 += s,
            None => out.push((c, *s)),
        }
    }
    out.sort_by(|a, b| b.1.total_cmp(&a.1));
    out
}
