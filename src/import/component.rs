//! Conversion of imported modes into the scenario's free-free modal component
//! ([`ModalSpec`], [`crate::dynamics::modal`]).
//!
//! - **Rigid-body modes** are the modes below [`RIGID_BELOW_HZ`] (frequencies do not depend on
//!   the unit system). A free-free model has six; a constrained one none (the component is then
//!   `free: false`); any other count is refused. The rigid-body modes of an FE code are arbitrary
//!   mass-normalised mixtures of the six rigid motions, so they are *replaced* by the exact
//!   rigid-body description: the mass properties given on the command line, else the NASTRAN
//!   grid-point weight generator's, else those of the rigid-body modes themselves,
//!   `M_rr = (Q Qᵀ)⁻¹` ([`super::rigid`]). When the weight generator and the rigid-body modes are
//!   both available they must agree to [`RIGID_AGREEMENT`] (mass-normalised shapes of the same
//!   model).
//! - **Elastic modes** keep their frequency, their generalised mass (the component's
//!   `modal_mass_kg` is `φᵀ M φ` of the shape as written, so mass-normalised shapes have 1) and
//!   their shapes at the grids the user names, turned from each grid's displacement system to
//!   the basic one. A free-free FE model's elastic modes are mass-orthogonal to its rigid-body
//!   modes over the whole model; at a few named grids that cannot be checked (nor is it expected
//!   of the restricted shapes), so it is not.

use std::collections::{BTreeMap, BTreeSet};

use super::nastran::bdf::BulkData;
use super::nastran::f06::{F06, WeightGenerator};
use super::nastran::pch::Punch;
use super::rigid::{fit_rigid_modes, properties_difference, properties_of_rigid_mass};
use super::uff::Uff;
use super::{ImportError, MassProperties};
use crate::model::budget::MAX_MODES_PER_COMPONENT;
use crate::model::components::{ElasticModeSpec, ModalNodeSpec, ModalSpec};
use crate::model::{ComponentEntry, ComponentSpec};

/// Modes below this frequency are rigid-body modes, Hz.
pub const RIGID_BELOW_HZ: f64 = 0.1;
/// Largest relative difference between the weight generator's mass properties and those of the
/// rigid-body modes (mass; CG against the radius of gyration; inertia against its trace).
pub const RIGID_AGREEMENT: f64 = 1e-3;
/// Largest relative residual of the rigid-motion fit of a rigid-body mode.
pub const RIGID_RESIDUAL: f64 = 1e-3;

/// A named node: the scenario's name and the file's grid (node) ID.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeRequest {
    /// Node name in the component.
    pub name: String,
    /// Grid ID in the file.
    pub id: u64,
}

/// What to import.
#[derive(Clone, Debug, PartialEq)]
pub struct Request {
    /// Component name.
    pub name: String,
    /// Named nodes.
    pub nodes: Vec<NodeRequest>,
    /// Mass properties that override the files'.
    pub mass: Option<MassProperties>,
}

/// Where the rigid-body description came from.
#[derive(Clone, Debug, PartialEq)]
pub enum MassSource {
    /// The command line.
    Given,
    /// The NASTRAN grid-point weight generator.
    WeightGenerator,
    /// The mass-normalised rigid-body modes, `(Q Qᵀ)⁻¹`, with the fit residual.
    RigidModes(f64),
    /// A constrained model without mass properties.
    None,
}

/// An imported component with what was done to get it.
#[derive(Clone, Debug, PartialEq)]
pub struct Imported {
    /// The component entry for a scenario's `components`.
    pub entry: ComponentEntry,
    /// Mode numbers taken as rigid-body modes.
    pub rigid_modes: Vec<u32>,
    /// Source of the mass properties.
    pub mass_source: MassSource,
    /// What the user should know (units assumed, rotations missing, agreement figures).
    pub notes: Vec<String>,
}

/// A mode as the conversion takes it.
#[derive(Clone, Debug, PartialEq)]
struct SourceMode {
    number: u32,
    file: String,
    line: usize,
    freq_hz: f64,
    generalized_mass: f64,
    damping_ratio: f64,
    /// Shape at grids, basic system.
    shape: BTreeMap<u64, [f64; 6]>,
}

struct Model<'a> {
    file: &'a str,
    modes: Vec<SourceMode>,
    positions: BTreeMap<u64, [f64; 3]>,
    hint: Option<MassProperties>,
    translations_only: bool,
    what_grid: &'static str,
}

/// `PARAM,WTMASS` of the run: from the bulk data file and the print file's bulk data echo
/// (both given: they must agree), 1 when neither sets it; finite and > 0.
///
/// NASTRAN multiplies the assembled mass matrix by WTMASS before the eigensolution (MSC
/// Nastran Quick Reference Guide, "PARAM, WTMASS"; NASTRAN-95 User's Manual §2.4, "PARAM"), so
/// the eigenvalues, generalised masses and mass-normalised shapes it prints are those of the
/// scaled mass; the grid-point weight generator prints the unscaled input masses (verified
/// with NASTRAN-95: `tests/fixtures/nastran/stick_wtmass.dat` prints 4.098e5 for the
/// 1061.5 × 1/0.00259 input and reproduces the unscaled deck's eigenvalues).
pub fn wtmass(f06: Option<&F06>, bulk: Option<&BulkData>) -> Result<f64, ImportError> {
    let echo = f06.and_then(|f| f.echo.as_ref()).and_then(|e| e.wtmass);
    let given = bulk.and_then(|b| b.wtmass);
    let file = f06.map(|f| f.file.as_str()).unwrap_or("bulk data");
    if let (Some(a), Some(b)) = (given, echo)
        && (a - b).abs() > 1e-6 * a.abs()
    {
        return Err(ImportError::new(
            file,
            0,
            "PARAM,WTMASS",
            format!(
                "{b} in the print file's bulk data echo, {a} in the bulk data file: files of different runs?"
            ),
        ));
    }
    let w = given.or(echo).unwrap_or(1.0);
    if !(w.is_finite() && w > 0.0) {
        return Err(ImportError::new(
            file,
            0,
            "PARAM,WTMASS",
            format!("{w} is not a positive mass scale"),
        ));
    }
    Ok(w)
}

/// Mass properties of the weight generator: from `MO` about the reference point
/// (`reference_m`), checked against the printed CG table and `I(S)` (whose off-diagonals are
/// the negative of the tensor's) to 1e-5, and refused when the mass is directional (`S ≠ 1`).
/// The weight generator prints the unscaled input masses: mass and inertia are multiplied by
/// `wtmass` ([`wtmass`]), the CG is unchanged.
pub fn weight_generator_properties(
    file: &str,
    w: &WeightGenerator,
    reference_m: [f64; 3],
    wtmass: f64,
) -> Result<MassProperties, ImportError> {
    let e = |reason: String| ImportError::new(file, w.line, "GRID POINT WEIGHT GENERATOR", reason);
    let m = w.mass[0];
    let identity =
        (0..3).all(|i| (0..3).all(|j| (w.s[i][j] - f64::from(u8::from(i == j))).abs() < 1e-6));
    if !identity || w.mass.iter().any(|x| (x - m).abs() > 1e-6 * m.abs()) {
        return Err(e(format!(
            "direction-dependent mass (S is not the identity or the masses differ: {:?}): not a rigid body's mass",
            w.mass
        )));
    }
    let from_mo =
        properties_of_rigid_mass(&w.mo, reference_m, 1e-6).map_err(|r| e(format!("MO: {r}")))?;
    let c = &w.cg_rows;
    let cg_rel = [c[1][0], c[0][1], c[0][2]];
    let cg = [
        reference_m[0] + cg_rel[0],
        reference_m[1] + cg_rel[1],
        reference_m[2] + cg_rel[2],
    ];
    let mut inertia = w.inertia_printed;
    for (i, row) in inertia.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            if i != j {
                *v = -*v;
            }
        }
    }
    let tables = MassProperties {
        mass_kg: m,
        cg_m: cg,
        inertia_kg_m2: inertia,
    };
    let d = properties_difference(&from_mo, &tables);
    if d > 1e-5 {
        return Err(e(format!(
            "MO and the CG/I(S) tables disagree (relative {d:.2e}): MO gives m = {:.6e}, cg = {:?}",
            from_mo.mass_kg, from_mo.cg_m
        )));
    }
    Ok(MassProperties {
        mass_kg: tables.mass_kg * wtmass,
        cg_m: tables.cg_m,
        inertia_kg_m2: tables.inertia_kg_m2.map(|row| row.map(|x| x * wtmass)),
    })
}

fn check_request(file: &str, req: &Request) -> Result<(), ImportError> {
    if req.nodes.is_empty() {
        return Err(ImportError::new(
            file,
            0,
            "--node",
            "name at least one node NAME=GRID",
        ));
    }
    if req.name.trim().is_empty() {
        return Err(ImportError::new(file, 0, "--name", "empty component name"));
    }
    for (k, n) in req.nodes.iter().enumerate() {
        if n.name.trim().is_empty() || n.name.contains('/') {
            return Err(ImportError::new(
                file,
                0,
                format!("--node {}", n.name),
                "a node name must be non-empty and without '/'",
            ));
        }
        if req.nodes[..k].iter().any(|o| o.name == n.name) {
            return Err(ImportError::new(
                file,
                0,
                format!("--node {}", n.name),
                "node name given twice",
            ));
        }
    }
    Ok(())
}

fn range_text(ids: &BTreeSet<u64>) -> String {
    match (ids.first(), ids.last()) {
        (Some(a), Some(b)) => format!("{} grids, {a} to {b}", ids.len()),
        _ => "no grids".to_owned(),
    }
}

fn convert(req: &Request, model: Model<'_>) -> Result<Imported, ImportError> {
    let Model {
        file,
        mut modes,
        positions,
        hint,
        translations_only,
        what_grid,
    } = model;
    check_request(file, req)?;
    if modes.is_empty() {
        return Err(ImportError::new(file, 0, "modes", "no mode shapes found"));
    }
    modes.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    let shape_grids: BTreeSet<u64> = modes[0].shape.keys().copied().collect();
    for n in &req.nodes {
        if !modes.iter().all(|m| m.shape.contains_key(&n.id)) {
            return Err(ImportError::new(
                &modes[0].file,
                0,
                format!("--node {}={}", n.name, n.id),
                format!(
                    "{what_grid} {} is not in the mode shapes ({})",
                    n.id,
                    range_text(&shape_grids)
                ),
            ));
        }
        if !positions.contains_key(&n.id) {
            return Err(ImportError::new(
                file,
                0,
                format!("--node {}={}", n.name, n.id),
                format!("{what_grid} {} has no position in the files read", n.id),
            ));
        }
    }
    for m in &modes {
        let norm: f64 = m.shape.values().flatten().map(|x| x * x).sum();
        if norm == 0.0 {
            return Err(ImportError::new(
                &m.file,
                m.line,
                format!("mode {}", m.number),
                "the shape is zero at every grid",
            ));
        }
        if !(m.generalized_mass.is_finite() && m.generalized_mass > 0.0) {
            return Err(ImportError::new(
                &m.file,
                m.line,
                format!("mode {} generalized mass", m.number),
                format!(
                    "{}: the shape's scaling is unknown (a mass-normalised shape has 1)",
                    m.generalized_mass
                ),
            ));
        }
    }
    let n_rigid = modes
        .iter()
        .take_while(|m| m.freq_hz < RIGID_BELOW_HZ)
        .count();
    if n_rigid != 0 && n_rigid != 6 {
        return Err(ImportError::new(
            file,
            0,
            "rigid-body modes",
            format!(
                "{n_rigid} modes below {RIGID_BELOW_HZ} Hz: a free-free model has 6, a constrained one 0 (partly constrained or a mechanism?)"
            ),
        ));
    }
    let (rigid, elastic) = modes.split_at(n_rigid);
    if elastic.len() > MAX_MODES_PER_COMPONENT {
        return Err(ImportError::new(
            file,
            0,
            "modes",
            format!(
                "{} elastic modes, at most {MAX_MODES_PER_COMPONENT}: extract fewer",
                elastic.len()
            ),
        ));
    }
    let mut notes = Vec::new();
    let fit = if n_rigid == 6 {
        fit_rigid(file, rigid, &positions, translations_only)?
    } else {
        None
    };
    let (mass, mass_source) = match (&req.mass, &hint, &fit) {
        (Some(m), _, _) => (Some(m.clone()), MassSource::Given),
        (None, Some(h), _) => (Some(h.clone()), MassSource::WeightGenerator),
        (None, None, Some((p, r))) => (Some(p.clone()), MassSource::RigidModes(*r)),
        (None, None, None) if n_rigid == 0 => (None, MassSource::None),
        _ => {
            return Err(ImportError::new(
                file,
                0,
                "mass properties",
                "none in the files and the rigid-body modes cannot be fitted: give --mass-kg, --cg-m, --inertia-kg-m2",
            ));
        }
    };
    if let (Some(m), Some((p, r)), false) = (
        &mass,
        &fit,
        matches!(mass_source, MassSource::RigidModes(_)),
    ) {
        let d = properties_difference(m, p);
        notes.push(format!(
            "rigid-body modes fitted over {} grids (residual {r:.1e}): their mass properties differ from the ones used by {d:.1e} (relative)",
            positions.len()
        ));
        if d > RIGID_AGREEMENT && mass_source == MassSource::WeightGenerator {
            return Err(ImportError::new(
                file,
                0,
                "rigid-body modes",
                format!(
                    "their mass properties (Q Qᵀ)⁻¹ (m = {:.6e} kg) differ from the weight generator's (m = {:.6e} kg) by {d:.1e}: the shapes are not mass-normalised or not of this model",
                    p.mass_kg, m.mass_kg
                ),
            ));
        }
    }
    let spec = modal_spec(req, elastic, &positions, mass.as_ref(), n_rigid == 6);
    crate::dynamics::modal::build_modal(&spec)
        .map_err(|e| ImportError::new(file, 0, "component", e.to_string()))?;
    if translations_only {
        notes.push(
            "the shapes have translations only: rotations are set to 0 at the named nodes"
                .to_owned(),
        );
    }
    Ok(Imported {
        entry: ComponentEntry {
            name: req.name.clone(),
            model: ComponentSpec::Modal(spec),
        },
        rigid_modes: {
            let mut r: Vec<u32> = rigid.iter().map(|m| m.number).collect();
            r.sort_unstable();
            r
        },
        mass_source,
        notes,
    })
}

fn fit_rigid(
    file: &str,
    rigid: &[SourceMode],
    positions: &BTreeMap<u64, [f64; 3]>,
    translations_only: bool,
) -> Result<Option<(MassProperties, f64)>, ImportError> {
    let grids: Vec<u64> = positions
        .keys()
        .copied()
        .filter(|g| rigid.iter().all(|m| m.shape.contains_key(g)))
        .collect();
    if grids.is_empty() {
        return Ok(None);
    }
    let xs: Vec<[f64; 3]> = grids
        .iter()
        .filter_map(|g| positions.get(g).copied())
        .collect();
    let modes: Vec<Vec<[f64; 6]>> = rigid
        .iter()
        .map(|m| {
            let s = 1.0 / m.generalized_mass.sqrt();
            grids
                .iter()
                .filter_map(|g| m.shape.get(g))
                .map(|u| u.map(|x| x * s))
                .collect()
        })
        .collect();
    let fit = match fit_rigid_modes(&xs, &modes, translations_only) {
        Ok(f) => f,
        Err(_) if grids.len() < 3 => return Ok(None),
        Err(r) => return Err(ImportError::new(file, 0, "rigid-body modes", r)),
    };
    if fit.residual > RIGID_RESIDUAL {
        return Err(ImportError::new(
            file,
            0,
            "rigid-body modes",
            format!(
                "modes {:?} (below {RIGID_BELOW_HZ} Hz) are not rigid motions of the grids (fit residual {:.1e})",
                rigid.iter().map(|m| m.number).collect::<Vec<_>>(),
                fit.residual
            ),
        ));
    }
    let p = properties_of_rigid_mass(&fit.rigid_mass, fit.reference_m, 1e-3)
        .map_err(|r| ImportError::new(file, 0, "rigid-body modes (Q Qᵀ)⁻¹", r))?;
    Ok(Some((p, fit.residual)))
}

fn modal_spec(
    req: &Request,
    elastic: &[SourceMode],
    positions: &BTreeMap<u64, [f64; 3]>,
    mass: Option<&MassProperties>,
    free: bool,
) -> ModalSpec {
    let nodes = req
        .nodes
        .iter()
        .map(|n| ModalNodeSpec {
            name: n.name.clone(),
            position_m: positions.get(&n.id).copied().unwrap_or([0.0; 3]),
        })
        .collect();
    let modes = elastic
        .iter()
        .map(|m| ElasticModeSpec {
            freq_hz: m.freq_hz,
            modal_mass_kg: m.generalized_mass,
            damping_ratio: m.damping_ratio,
            shape: req
                .nodes
                .iter()
                .filter_map(|n| m.shape.get(&n.id).map(|u| (n.name.clone(), *u)))
                .collect(),
        })
        .collect();
    ModalSpec {
        free,
        mass_kg: mass.map_or(0.0, |m| m.mass_kg),
        cg_m: mass.map_or([0.0; 3], |m| m.cg_m),
        inertia_kg_m2: mass.map_or([[0.0; 3]; 3], |m| m.inertia_kg_m2),
        reference_point_m: None,
        nodes,
        modes,
    }
}

/// Relative agreement required between the same eigenvalue or shape value in two files
/// (E13.6 and E15.7 print 7 significant digits: 5e-7 each).
const PRINT_AGREEMENT: f64 = 1e-5;

fn rotate(r: &[[f64; 3]; 3], u: [f64; 6]) -> [f64; 6] {
    let mut v = [0.0; 6];
    for i in 0..3 {
        for j in 0..3 {
            v[i] += r[i][j] * u[j];
            v[3 + i] += r[i][j] * u[3 + j];
        }
    }
    v
}

/// A mode's shape as read: mode number, file, line, values per grid (displacement systems).
type RawShape = (u32, String, usize, BTreeMap<u64, [f64; 6]>);

/// Convert a NASTRAN normal-modes run: the print file (eigenvalue table, weight generator,
/// printed vectors, bulk data echo), optionally the punch file (its shapes are used then, and
/// must match the print file's modes) and the bulk data (grid positions and displacement
/// systems; else the print file's echo).
pub fn from_nastran(
    f06: &F06,
    pch: Option<&Punch>,
    bulk: Option<&BulkData>,
    req: &Request,
) -> Result<Imported, ImportError> {
    let geometry = bulk.or(f06.echo.as_ref()).ok_or_else(|| {
        ImportError::new(
            &f06.file,
            0,
            "grid positions",
            "the print file has no sorted bulk data echo: give the bulk data (--bdf)",
        )
    })?;
    let rows: BTreeMap<u32, &super::nastran::f06::EigenRow> = f06
        .eigenvalues
        .iter()
        .filter(|r| r.generalized_mass != 0.0)
        .map(|r| (r.mode, r))
        .collect();
    if rows.is_empty() {
        return Err(ImportError::new(
            &f06.file,
            0,
            "REAL EIGENVALUES",
            "no table with generalised masses (no eigenvectors computed?)",
        ));
    }
    let with_vectors: BTreeSet<u64> = rows.keys().map(|&m| u64::from(m)).collect();
    let lam_scale = rows
        .values()
        .map(|r| r.eigenvalue.abs())
        .fold(0.0, f64::max);
    let lam_ok = |a: f64, b: f64| (a - b).abs() <= PRINT_AGREEMENT * b.abs() + 1e-9 * lam_scale;
    let mut raw: Vec<RawShape> = Vec::new();
    if let Some(p) = pch {
        for m in &p.modes {
            let row = rows.get(&m.mode).ok_or_else(|| {
                ImportError::new(
                    &p.file,
                    m.line,
                    format!("$EIGENVALUE MODE = {}", m.mode),
                    format!("mode {} is in the punch file but not among the print file's modes with vectors ({})", m.mode, range_text(&with_vectors).replace("grids", "modes")),
                )
            })?;
            if !lam_ok(m.eigenvalue, row.eigenvalue) {
                return Err(ImportError::new(
                    &p.file,
                    m.line,
                    format!("$EIGENVALUE MODE = {}", m.mode),
                    format!(
                        "λ = {:e} here, {:e} in the print file (line {}): files of different runs?",
                        m.eigenvalue, row.eigenvalue, row.line
                    ),
                ));
            }
            if let Some(v) = f06.vectors.get(&m.mode) {
                compare_shapes(&p.file, m.mode, &m.grids, &v.grids)?;
            }
            raw.push((
                m.mode,
                p.file.clone(),
                m.line,
                m.grids.iter().map(|(g, (u, _))| (*g, *u)).collect(),
            ));
        }
    } else {
        for v in f06.vectors.values() {
            let row = rows.get(&v.mode).ok_or_else(|| {
                ImportError::new(
                    &f06.file,
                    v.line,
                    format!("EIGENVECTOR NO. {}", v.mode),
                    "not in the REAL EIGENVALUES table",
                )
            })?;
            if let Some(lam) = v.eigenvalue
                && (lam - row.eigenvalue).abs() > 1e-5 * row.eigenvalue.abs() + 1e-9 * lam_scale
            {
                return Err(ImportError::new(
                    &f06.file,
                    v.line,
                    format!("EIGENVECTOR NO. {} EIGENVALUE", v.mode),
                    format!("{lam:e} differs from the table's {:e}", row.eigenvalue),
                ));
            }
            raw.push((
                v.mode,
                f06.file.clone(),
                v.line,
                v.grids.iter().map(|(g, (u, _))| (*g, *u)).collect(),
            ));
        }
    }
    let mut positions = BTreeMap::new();
    let mut rotations = BTreeMap::new();
    let grids: BTreeSet<u64> = raw.iter().flat_map(|m| m.3.keys().copied()).collect();
    for g in &grids {
        if geometry.grids.contains_key(g) {
            positions.insert(*g, geometry.basic_position(*g)?);
            rotations.insert(*g, geometry.basic_from_displacement(*g)?);
        }
    }
    let modes = raw
        .into_iter()
        .filter_map(|(mode, file, line, shape)| {
            let row = rows.get(&mode)?;
            let shape = shape
                .into_iter()
                .filter_map(|(g, u)| rotations.get(&g).map(|r| (g, rotate(r, u))))
                .collect();
            Some(SourceMode {
                number: mode,
                file,
                line,
                freq_hz: row.freq_hz,
                generalized_mass: row.generalized_mass,
                damping_ratio: 0.0,
                shape,
            })
        })
        .collect();
    let wtmass = wtmass(Some(f06), bulk)?;
    let hint = match &f06.weight {
        Some(w) => {
            let reference = if w.reference_grid == 0 {
                [0.0; 3]
            } else {
                geometry.basic_position(w.reference_grid)?
            };
            Some(weight_generator_properties(
                &f06.file, w, reference, wtmass,
            )?)
        }
        None => None,
    };
    let mut imported = convert(
        req,
        Model {
            file: &f06.file,
            modes,
            positions,
            hint,
            translations_only: false,
            what_grid: "grid",
        },
    )?;
    if wtmass != 1.0 {
        imported.notes.push(format!(
            "PARAM,WTMASS = {wtmass} applied: the weight generator's masses and inertias (printed unscaled) multiplied by it; eigenvalues, generalised masses and shapes include it already"
        ));
    }
    imported
        .notes
        .push("NASTRAN files carry no units: SI (kg, m, s) assumed".to_owned());
    Ok(imported)
}

fn compare_shapes(
    file: &str,
    mode: u32,
    a: &BTreeMap<u64, ([f64; 6], usize)>,
    b: &BTreeMap<u64, ([f64; 6], usize)>,
) -> Result<(), ImportError> {
    let scale = a
        .values()
        .flat_map(|(u, _)| u.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    for (g, (u, line)) in a {
        if let Some((v, vline)) = b.get(g) {
            for k in 0..6 {
                if (u[k] - v[k]).abs() > PRINT_AGREEMENT * scale {
                    return Err(ImportError::new(
                        file,
                        *line,
                        format!(
                            "mode {mode} grid {g} {}",
                            ["T1", "T2", "T3", "R1", "R2", "R3"][k]
                        ),
                        format!(
                            "{:e} here, {:e} in the print file (line {vline}): files of different runs?",
                            u[k], v[k]
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The mass properties of a universal file's six mass-normalised rigid-body modes (those below
/// [`RIGID_BELOW_HZ`]), `(Q Qᵀ)⁻¹` fitted over every node in the global system, with the fit
/// residual; `None` without six such modes.
pub fn rigid_mass_of_uff(uff: &Uff) -> Result<Option<(MassProperties, f64)>, ImportError> {
    let (positions, modes, translations_only) = uff_modes(uff);
    let rigid: Vec<SourceMode> = modes
        .into_iter()
        .filter(|m| m.freq_hz < RIGID_BELOW_HZ)
        .collect();
    if rigid.len() != 6 {
        return Ok(None);
    }
    fit_rigid(&uff.file, &rigid, &positions, translations_only)
}

fn uff_modes(uff: &Uff) -> (BTreeMap<u64, [f64; 3]>, Vec<SourceMode>, bool) {
    let positions = uff
        .nodes
        .iter()
        .filter(|(_, n)| n.def_cs == 0 && n.disp_cs == 0)
        .map(|(id, n)| (*id, n.position))
        .collect();
    let translations_only = uff.modes.iter().any(|m| m.values_per_node == 3);
    let modes = uff
        .modes
        .iter()
        .map(|m| SourceMode {
            number: m.mode,
            file: uff.file.clone(),
            line: m.line,
            freq_hz: m.freq_hz,
            generalized_mass: m.modal_mass,
            damping_ratio: m.damping_viscous,
            shape: m.shape.iter().map(|(g, (u, _))| (*g, *u)).collect(),
        })
        .collect();
    (positions, modes, translations_only)
}

/// Convert a universal file's normal modes (dataset 55) at its nodes (2411 or 15).
pub fn from_uff(uff: &Uff, req: &Request) -> Result<Imported, ImportError> {
    if let Some(u) = &uff.units
        && (u.factors[0] != 1.0 || u.factors[1] != 1.0)
    {
        return Err(ImportError::new(
            &uff.file,
            u.line,
            "dataset 164 (units)",
            format!(
                "'{}' (length factor {}, force factor {}): only SI files are read; write the file in SI",
                u.description, u.factors[0], u.factors[1]
            ),
        ));
    }
    for (id, n) in &uff.nodes {
        if (n.def_cs != 0 || n.disp_cs != 0) && req.nodes.iter().any(|r| r.id == *id) {
            return Err(ImportError::new(
                &uff.file,
                n.line,
                format!("node {id}"),
                format!(
                    "in coordinate system {} / {} (only the global system 0 is read)",
                    n.def_cs, n.disp_cs
                ),
            ));
        }
    }
    let (positions, modes, translations_only) = uff_modes(uff);
    let mut imported = convert(
        req,
        Model {
            file: &uff.file,
            modes,
            positions,
            hint: None,
            translations_only,
            what_grid: "node",
        },
    )?;
    if uff.units.is_none() {
        imported
            .notes
            .push("no units dataset (164): SI assumed".to_owned());
    }
    Ok(imported)
}
