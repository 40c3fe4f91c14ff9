//! A BO105-like free-free airframe: a representative stick (beam) model of cabin and tail boom,
//! tuned to the public mass figures (Padfield, Helicopter Flight Dynamics) and a chosen first
//! vertical bending frequency, exported as a modal component (6 rigid + 4 elastic modes) as an FE
//! code would export it.
//!
//! Frame: the FlightGear BO105 coordinates (x forward, nose near x = 0, hub x = −2.75, tail rotor
//! x = −8.65, z up) are already our frame (x forward, y left, z up): used unchanged. Every number
//! and its source or assumption: `docs/paper-model.md`.
//!
//! Mass matching is exact by construction: the secondary masses (nose, cockpit, aft cabin, boom,
//! tail) and the beam's own mass are fixed; the main mass (transmission, engines, rotor, fuel,
//! payload) at the hub station takes the remaining mass, an offset that puts the CG on target, and
//! the residual inertia tensor as its own rotary inertia (checked positive definite and physically
//! realisable). Stiffness tuning is exact too: every stiffness is scaled by one factor `s`, which
//! scales every elastic frequency by `√s` (the mass is unchanged).

use faer::Mat;
use nalgebra::{Point3, Vector6};

use crate::dynamics::beam::build_beam;
use crate::dynamics::fe::{FeModel, mass_properties};
use crate::dynamics::linalg::{sym_eig, sym_generalized_eig};
use crate::model::components::{
    BeamSpec, DampingSpec, ElasticModeSpec, Mat3, ModalNodeSpec, ModalSpec, PointMassSpec,
    ReductionSpec, SectionSpec, StationSpec, Vec3,
};
use crate::model::geometry::rigid_transform_matrix;

use super::PresetError;
use super::parts::diag;

/// Target mass, kg (Padfield, Helicopter Flight Dynamics; unverified).
pub const MASS_KG: f64 = 2200.0;
/// Target CG, m: under the main-rotor hub (x = −2.75, the hover-trim position), 0.8 m below the hub
/// (z = 1.55 − 0.8). Assumption (no public CG figure found).
pub const CG_M: Vec3 = [-2.75, 0.0, 0.75];
/// Target inertia tensor about the CG in our frame (x forward, y left, z up), kg m²: Padfield's
/// Ixx 1433, Iyy 4973, Izz 4099, Ixz 660 (unverified). Padfield's Ixz = ∫x z dm in body axes with z
/// down; with z up that product changes sign, so the tensor entry `−∫x z_up dm` is +660.
pub const INERTIA_KG_M2: Mat3 = [
    [1433.0, 0.0, 660.0],
    [0.0, 4973.0, 0.0],
    [660.0, 0.0, 4099.0],
];
/// Main-rotor hub, m (FlightGear bo105.xml).
pub const HUB_M: Vec3 = [-2.75, 0.0, 1.55];
/// Pilot (FlightGear bo105.xml: x = −1.0, y = 0.33, z = 1.0; the occupant's mass point). The seat
/// floor attachment is placed 0.65 m below it (our seat model puts the body parts 0.40–1.15 m above
/// the floor): z = 0.35.
pub const PILOT_FLOOR_M: Vec3 = [-1.0, 0.33, 0.35];
/// Co-pilot floor point: the pilot's mirrored about y = 0 (assumption).
pub const COPILOT_FLOOR_M: Vec3 = [-1.0, -0.33, 0.35];
/// Rear-bench passengers' floor points (assumption: 1.0 m behind the front seats, ±0.45 m).
pub const PAX_LEFT_FLOOR_M: Vec3 = [-2.0, 0.45, 0.35];
/// See [`PAX_LEFT_FLOOR_M`].
pub const PAX_RIGHT_FLOOR_M: Vec3 = [-2.0, -0.45, 0.35];
/// Wing attachment points (the main-rotor attachment on the transmission deck; assumption: hub
/// station, ±0.6 m, z = 1.30, 0.25 m below the hub).
pub const WING_ATTACH_LEFT_M: Vec3 = [-2.75, 0.6, 1.30];
/// See [`WING_ATTACH_LEFT_M`].
pub const WING_ATTACH_RIGHT_M: Vec3 = [-2.75, -0.6, 1.30];

/// Default first (isolated, free-free) vertical bending frequency of the airframe, Hz.
pub const DEFAULT_FIRST_BENDING_HZ: f64 = 7.0;
/// Modal damping ratio of the airframe's elastic modes (assumption, typical of airframes: 2 %).
pub const DAMPING_RATIO: f64 = 0.02;
/// Number of elastic modes exported (the paper's four).
pub const N_ELASTIC: usize = 4;

/// Stations of the stick model: (name, position m). The beam axis is a polyline through the cabin
/// (z = 0.6) rising along the tail boom to the tail-rotor gearbox (z = 1.3; the tail rotor itself,
/// z = 1.5, is the tail mass's offset).
pub const STATIONS: [(&str, Vec3); 6] = [
    ("nose", [0.0, 0.0, 0.6]),
    ("cockpit", [-1.0, 0.0, 0.6]),
    ("hub", [-2.75, 0.0, 0.6]),
    ("cabin_aft", [-4.2, 0.0, 0.7]),
    ("boom_mid", [-6.4, 0.0, 1.0]),
    ("tail", [-8.65, 0.0, 1.3]),
];

/// Beam mass per length, kg/m: cabin (nose → cabin_aft) and boom (cabin_aft → tail). Assumption.
const CABIN_M_PER_L: f64 = 40.0;
const BOOM_M_PER_L: f64 = 12.0;
/// ρJ, kg m²/m: cabin as a 0.6 m radius-of-gyration section, boom as a thin tube of radius 0.3 m.
const CABIN_RHO_J: f64 = 40.0 * 0.6 * 0.6;
const BOOM_RHO_J: f64 = 12.0 * 0.3 * 0.3;

/// Unscaled (base) section stiffnesses: (EA N, EI vertical N m², EI lateral N m², GJ N m²). The
/// ratios set the ratios between the mode frequencies; one scale factor sets the first vertical
/// bending frequency. Boom: lateral 1.6× vertical (the boom carries the tail-rotor side load and
/// its fin), torsion GJ 0.25× EI vertical (chosen so the first torsion mode lands in the 12–20 Hz
/// range typical of light helicopters; a closed round tube would give GJ ≈ 0.77 EI); cabin 10× the
/// boom.
const BOOM_BASE: [f64; 4] = [5.0e8, 4.0e6, 6.4e6, 1.0e6];
const CABIN_FACTOR: f64 = 10.0;
const ELEMENTS_PER_SEGMENT: usize = 3;

/// Secondary point masses: (label, station, mass kg, offset m, inertia diag kg m²). Assumption.
fn secondary_masses() -> Vec<(&'static str, &'static str, f64, Vec3, Vec3)> {
    vec![
        ("nose", "nose", 40.0, [0.0; 3], [0.0; 3]),
        ("cockpit", "cockpit", 100.0, [0.0; 3], [0.0; 3]),
        ("cabin_aft", "cabin_aft", 100.0, [0.0; 3], [0.0; 3]),
        ("boom_mid", "boom_mid", 15.0, [0.0; 3], [0.0; 3]),
        // tail rotor, gearbox and fins; CG at the tail rotor hub height (z = 1.5)
        ("tail", "tail", 40.0, [0.0, 0.0, 0.2], [8.0, 4.0, 6.0]),
    ]
}

fn section(base: [f64; 4], factor: f64, m: f64, rho_j: f64) -> SectionSpec {
    SectionSpec {
        ea_n: base[0] * factor,
        ei_flap_n_m2: base[1] * factor,
        ei_chord_n_m2: base[2] * factor,
        gj_n_m2: base[3] * factor,
        mass_per_length_kg_m: m,
        polar_inertia_per_length_kg_m: rho_j,
    }
}

/// How finely the stick model is discretised and how many elastic modes it exports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Refinement {
    /// Beam elements per stick segment (5 segments).
    pub elements_per_segment: usize,
    /// Elastic modes exported (after the six rigid-body modes).
    pub n_elastic: usize,
}

impl Refinement {
    /// The paper's airframe: 3 elements per segment, [`N_ELASTIC`] elastic modes.
    pub const PAPER: Refinement = Refinement {
        elements_per_segment: ELEMENTS_PER_SEGMENT,
        n_elastic: N_ELASTIC,
    };
}

/// The stick model with stiffness scale `s` (1 = the base values) and the main mass's properties.
fn stick_with(s: f64, main: Option<(f64, Vec3, Mat3)>, elements_per_segment: usize) -> BeamSpec {
    let stations = STATIONS
        .iter()
        .map(|(n, p)| StationSpec {
            name: (*n).to_string(),
            position_m: *p,
        })
        .collect();
    let cabin = section(BOOM_BASE, CABIN_FACTOR * s, CABIN_M_PER_L, CABIN_RHO_J);
    let boom = section(BOOM_BASE, s, BOOM_M_PER_L, BOOM_RHO_J);
    let mut point_masses: Vec<PointMassSpec> = secondary_masses()
        .into_iter()
        .map(|(label, node, m, off, j)| PointMassSpec {
            label: label.into(),
            node: node.into(),
            mass_kg: m,
            inertia_kg_m2: diag(j),
            offset_m: off,
        })
        .collect();
    if let Some((m, off, j)) = main {
        point_masses.push(PointMassSpec {
            label: "main".into(),
            node: "hub".into(),
            mass_kg: m,
            inertia_kg_m2: j,
            offset_m: off,
        });
    }
    BeamSpec {
        stations,
        sections: vec![cabin.clone(), cabin.clone(), cabin, boom.clone(), boom],
        elements_per_segment,
        flap_direction: [0.0, 0.0, 1.0],
        point_masses,
        clamps: vec![],
        damping: DampingSpec::None,
        reduction: ReductionSpec::None,
    }
}

/// `(mass, cg, inertia about cg)` of a beam model (from its rigid-body modes).
pub fn beam_mass_properties(fe: &FeModel) -> (f64, Vec3, Mat3) {
    let r = fe.rigid_body_modes(CG_M);
    let rm = r.transpose() * &fe.mass * &r;
    mass_properties(&rm, CG_M)
}

/// Rigid-body 6×6 mass matrix of a beam model about `p`.
pub fn beam_rigid_mass(fe: &FeModel, p: Vec3) -> Mat<f64> {
    let r = fe.rigid_body_modes(p);
    r.transpose() * &fe.mass * &r
}

/// The main mass that completes the secondary masses to the targets exactly:
/// `(mass kg, offset from the hub station m, own inertia kg m²)`.
pub fn main_mass() -> Result<(f64, Vec3, Mat3), PresetError> {
    let fe0 =
        build_beam(&stick_with(1.0, None, ELEMENTS_PER_SEGMENT)).map_err(PresetError::beam)?;
    let r0 = beam_rigid_mass(&fe0, CG_M);
    let (m0, c0, _) = mass_properties(&r0, CG_M);
    let mm = MASS_KG - m0;
    if mm <= 0.0 {
        return Err(PresetError::Tuning(format!(
            "secondary masses {m0} kg exceed the target"
        )));
    }
    let cm: Vec3 = std::array::from_fn(|i| (MASS_KG * CG_M[i] - m0 * c0[i]) / mm);
    let hub = STATIONS[2].1;
    let offset: Vec3 = std::array::from_fn(|i| cm[i] - hub[i]);
    // inertia of the rest about the CG target (rotational block of R about the CG), plus the main
    // mass as a point at cm
    let d: Vec3 = std::array::from_fn(|i| cm[i] - CG_M[i]);
    let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let mut j = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            let point = mm * (if a == b { dd } else { 0.0 } - d[a] * d[b]);
            j[a][b] = INERTIA_KG_M2[a][b] - r0[(3 + a, 3 + b)] - point;
        }
    }
    let jm = Mat::from_fn(3, 3, |a, b| 0.5 * (j[a][b] + j[b][a]));
    let (ev, _) = sym_eig(jm.as_ref()).map_err(PresetError::linalg)?;
    // positive definite and a realisable body (each principal moment ≤ the sum of the others)
    let realisable = ev.iter().all(|&e| e > 0.0) && ev[2] <= ev[0] + ev[1];
    if !realisable {
        return Err(PresetError::Tuning(format!(
            "residual main-mass inertia not realisable: principal moments {ev:?}"
        )));
    }
    Ok((mm, offset, j))
}

/// Largest rigid-body content of an elastic free-free mode accepted by [`free_modes`]: the
/// cosine, in the mass metric, between a mode above the sixth and a rigid-body vector. Exact
/// modes have 0 (`K r = 0` and distinct eigenvalues are M-orthogonal); a well-conditioned
/// dense solve leaves about 1e-12.
pub const MAX_RIGID_CONTENT: f64 = 1e-6;

/// Free-free modes of a beam: frequencies (Hz, ascending) and mass-normalised shapes. The six
/// lowest are the rigid-body modes; every mode above them must be M-orthogonal to the
/// geometric rigid-body vectors to [`MAX_RIGID_CONTENT`], or the eigensolution is refused (a
/// stick cut into too many short elements spreads its stiffness so far that the solver mixes
/// a rigid-body motion into a "mode" at a few Hz).
pub fn free_modes(fe: &FeModel) -> Result<(Vec<f64>, Mat<f64>), PresetError> {
    let (lam, phi) = sym_generalized_eig(fe.stiffness.as_ref(), fe.mass.as_ref())
        .map_err(PresetError::linalg)?;
    let f: Vec<f64> = lam
        .iter()
        .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    let r = fe.rigid_body_modes(CG_M);
    let mr = &fe.mass * &r;
    let coupling = mr.transpose() * &phi;
    let m_phi = &fe.mass * &phi;
    for k in 6..phi.ncols() {
        let phi_norm = (phi.col(k).transpose() * m_phi.col(k)).sqrt();
        for i in 0..6 {
            let norm = (r.col(i).transpose() * mr.col(i)).sqrt() * phi_norm;
            let cosine = (coupling[(i, k)] / norm).abs();
            if cosine.is_nan() || cosine > MAX_RIGID_CONTENT {
                return Err(PresetError::Solver(format!(
                    "free-free mode {} at {:.3} Hz of the {}-DOF stick has rigid-body content \
                     {cosine:.1e} (cosine in the mass metric, at most {MAX_RIGID_CONTENT:.0e}): \
                     the eigensolution is not accurate enough; use fewer elements",
                    k + 1,
                    f[k],
                    phi.nrows()
                )));
            }
        }
    }
    Ok((f, phi))
}

/// Which kind an elastic mode is, from the tail node's motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModeKind {
    /// Vertical (x–z plane) bending.
    Vertical,
    /// Lateral (x–y plane) bending.
    Lateral,
    /// Torsion about the boom axis.
    Torsion,
}

/// Classify mode `k` by the tail node's largest motion among uz, uy and rx·(1 m).
pub fn classify(fe: &FeModel, phi: &Mat<f64>, k: usize) -> ModeKind {
    let tail = fe.node("tail");
    let get = |i: usize| {
        tail.and_then(|n| n.dofs[i])
            .map(|d| phi[(d, k)].abs())
            .unwrap_or(0.0)
    };
    let (uy, uz, rx) = (get(1), get(2), get(3));
    if uz >= uy && uz >= rx {
        ModeKind::Vertical
    } else if uy >= rx {
        ModeKind::Lateral
    } else {
        ModeKind::Torsion
    }
}

/// The tuned stick model.
#[derive(Clone, Debug)]
pub struct StickModel {
    /// The beam (free-free).
    pub beam: BeamSpec,
    /// Stiffness scale applied to the base sections.
    pub stiffness_scale: f64,
    /// Free-free frequencies, Hz (six ≈ 0 first).
    pub freqs_hz: Vec<f64>,
    /// Kinds of the exported elastic modes.
    pub kinds: Vec<ModeKind>,
}

/// The stick model tuned so its first vertical bending mode is at `first_bending_hz`.
pub fn stick_model(first_bending_hz: f64) -> Result<StickModel, PresetError> {
    stick_model_refined(first_bending_hz, Refinement::PAPER)
}

/// [`stick_model`] at the discretisation and mode count of `r`.
pub fn stick_model_refined(
    first_bending_hz: f64,
    r: Refinement,
) -> Result<StickModel, PresetError> {
    if !(first_bending_hz.is_finite() && first_bending_hz > 0.0) {
        return Err(PresetError::Tuning(format!(
            "first bending frequency must be > 0, got {first_bending_hz}"
        )));
    }
    let main = main_mass()?;
    let fe1 = build_beam(&stick_with(1.0, Some(main), r.elements_per_segment))
        .map_err(PresetError::beam)?;
    let (f1, phi1) = free_modes(&fe1)?;
    let kv = (6..f1.len())
        .find(|&k| classify(&fe1, &phi1, k) == ModeKind::Vertical)
        .ok_or_else(|| PresetError::Tuning("no vertical bending mode".into()))?;
    let s = (first_bending_hz / f1[kv]).powi(2);
    let beam = stick_with(s, Some(main), r.elements_per_segment);
    let fe = build_beam(&beam).map_err(PresetError::beam)?;
    let (freqs_hz, phi) = free_modes(&fe)?;
    if freqs_hz.len() < 6 + r.n_elastic {
        return Err(PresetError::Tuning(format!(
            "the stick model has {} elastic modes, {} asked for",
            freqs_hz.len().saturating_sub(6),
            r.n_elastic
        )));
    }
    let kinds = (6..6 + r.n_elastic)
        .map(|k| classify(&fe, &phi, k))
        .collect();
    Ok(StickModel {
        beam,
        stiffness_scale: s,
        freqs_hz,
        kinds,
    })
}

/// Exported node names, positions and the stick station each follows rigidly (the cabin section
/// is rigid across its width).
pub fn export_nodes() -> Vec<(&'static str, Vec3, &'static str)> {
    let st = |n: &str| {
        STATIONS
            .iter()
            .find(|s| s.0 == n)
            .map(|s| s.1)
            .unwrap_or([0.0; 3])
    };
    vec![
        ("nose", st("nose"), "nose"),
        ("pilot_floor", PILOT_FLOOR_M, "cockpit"),
        ("copilot_floor", COPILOT_FLOOR_M, "cockpit"),
        ("pax_left_floor", PAX_LEFT_FLOOR_M, "hub"),
        ("pax_right_floor", PAX_RIGHT_FLOOR_M, "hub"),
        ("cg", CG_M, "hub"),
        ("hub", HUB_M, "hub"),
        ("wing_attach_left", WING_ATTACH_LEFT_M, "hub"),
        ("wing_attach_right", WING_ATTACH_RIGHT_M, "hub"),
        ("tail", st("tail"), "tail"),
        ("tail_rotor", [-8.65, 0.0, 1.5], "tail"),
    ]
}

/// The airframe: its stick model and the exported modal component.
#[derive(Clone, Debug)]
pub struct Airframe {
    /// The tuned stick model.
    pub stick: StickModel,
    /// The modal component (6 rigid + the exported elastic modes).
    pub modal: ModalSpec,
}

/// Build the BO105-like airframe with its first vertical bending at `first_bending_hz`.
pub fn airframe(first_bending_hz: f64) -> Result<Airframe, PresetError> {
    airframe_refined(first_bending_hz, Refinement::PAPER)
}

/// [`airframe`] at the discretisation and mode count of `r`.
pub fn airframe_refined(first_bending_hz: f64, r: Refinement) -> Result<Airframe, PresetError> {
    let stick = stick_model_refined(first_bending_hz, r)?;
    let fe = build_beam(&stick.beam).map_err(PresetError::beam)?;
    let (freqs, phi) = free_modes(&fe)?;
    let (m, cg, inertia) = beam_mass_properties(&fe);
    let nodes = export_nodes();
    let mut modes = Vec::with_capacity(r.n_elastic);
    for k in 6..6 + r.n_elastic {
        let mut shape = std::collections::BTreeMap::new();
        let mut max = (0.0f64, 1.0f64);
        for (name, pos, station) in &nodes {
            let nd = fe
                .node(station)
                .ok_or_else(|| PresetError::Tuning(format!("no station {station}")))?;
            let u = Vector6::from_fn(|i, _| nd.dofs[i].map(|d| phi[(d, k)]).unwrap_or(0.0));
            let g = rigid_transform_matrix(&Point3::from(*pos), &Point3::from(nd.position_m));
            let v: [f64; 6] = (g * u).into();
            for x in &v[..3] {
                if x.abs() > max.0 {
                    max = (x.abs(), x.signum());
                }
            }
            shape.insert((*name).to_string(), v);
        }
        // unit largest translation at the exported nodes, positive; φ_sᵀ M φ_s = scale²
        let scale = max.1 / max.0;
        for v in shape.values_mut() {
            for x in v.iter_mut() {
                *x *= scale;
            }
        }
        modes.push(ElasticModeSpec {
            freq_hz: freqs[k],
            modal_mass_kg: scale * scale,
            damping_ratio: DAMPING_RATIO,
            shape,
        });
    }
    let modal = ModalSpec {
        free: true,
        mass_kg: m,
        cg_m: cg,
        inertia_kg_m2: inertia,
        reference_point_m: None,
        nodes: nodes
            .iter()
            .map(|(n, p, _)| ModalNodeSpec {
                name: (*n).to_string(),
                position_m: *p,
            })
            .collect(),
        modes,
    };
    Ok(Airframe { stick, modal })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Exact free-free elastic modes carry no rigid-body motion (`K r = 0`, distinct
    /// eigenvalues are M-orthogonal), so [`free_modes`] must accept the stick where the dense
    /// solve is accurate (8 elements per segment: the benchmark vehicle's airframe) and refuse
    /// it where it is not (10 per segment: the first elastic mode's rigid-body cosine is
    /// 1.6e-5; at 24 per segment a rigid-body mode came out at 1.52 Hz and was exported as an
    /// elastic one before this check).
    #[test]
    fn free_modes_refuse_a_stick_too_fine_for_the_dense_solve() {
        let main = main_mass().unwrap();
        let fe = |e: usize| build_beam(&stick_with(1.0, Some(main), e)).unwrap();
        assert!(free_modes(&fe(8)).is_ok());
        let e = free_modes(&fe(10)).unwrap_err().to_string();
        assert!(
            e.contains("mode 7") && e.contains("rigid-body content"),
            "{e}"
        );
    }
}
