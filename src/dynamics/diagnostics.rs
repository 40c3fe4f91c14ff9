//! Checks on the assembled model that a scenario file alone cannot answer: mechanisms (an error)
//! and numerical honesty (warnings).
//!
//! - **Mechanism.** Zero-frequency modes beyond the rigid-body modes the vehicle is entitled to:
//!   six when nothing is grounded (no base, no clamp, no grounded lumped element, no constrained
//!   modal component), zero otherwise. The extra zero-mode subspace is the zero-mode subspace
//!   `Z` with the six rigid-body motions `Φ_r` ([`super::assembly::rigid_body_coordinates`])
//!   projected out in the mass inner product, `Z' = (I − Φ̂ Φ̂ᵀ M) Z` (`Φ̂` M-orthonormal); the
//!   component holding the largest share of its kinetic energy `trace(Z'ᵀ M_c Z')` is named.
//!   Limitation: a free model whose nodes cannot carry all six rigid motions (a vertical-only
//!   chain) has fewer than six zero modes, so a mechanism that brings it back to ≤ 6 is not seen.
//! - **Kept modes vs the analysis range.** For every Craig-Bampton component, the highest kept
//!   fixed-interface mode should lie above `1.5 × freq_max_hz` of the analysis (the usual
//!   rule of thumb: the static correction of the constraint modes is only accurate well below the
//!   first dropped mode); otherwise a warning with both figures.
//! - **Undamped pole in range.** An elastic mode with no damping (`φᵀ C φ = 0`) inside the
//!   analysis range: its peak height is set by how close the nearest grid point falls, not by the
//!   physics; a grid point within `1e-9` relative of it makes the solve singular.
//! - **Conditioning.** The frequency-response solve of `K − ω² M` (plus `j ω C`) in the modal
//!   basis has condition number at least `κ = λ_max / λ_min`, with `λ` the elastic eigenvalues
//!   `ω_k²` (and `λ_min` no lower than the analysis's lowest `ω²`). Backward-stable solvers lose
//!   about `ε κ` relative accuracy (`ε` = 2.2e-16); a warning is issued when `ε κ` exceeds
//!   [`MAX_RELATIVE_ERROR`] (1e-6: a millionth of the answer, well below the 1-2 % the ISO
//!   comfort bands can resolve, so a warning means the model mixes scales absurdly, e.g. a
//!   1e12 N/m "rigid" spring next to a soft seat). The zero-mode count does not depend on that
//!   spread: the modal solver calls a mode zero only at its round-off floor and checks it against
//!   the model's rigid-body motions ([`super::modes`]). Only when that floor
//!   (`√(1e-12 λ_max)/2π`) reaches the analysis's lowest frequency can extra zero modes be soft
//!   modes rather than a mechanism: then they are a warning, not a mechanism error.

use super::linalg::bilinear;
use faer::Mat;
use nalgebra::{Point3, Vector6};

use super::assembly::{Assembly, AssemblyError, rigid_body_coordinates};
use super::modes::{ModalAnalysis, Mode, ModeOptions, ModeWarning, modal_analysis, undamped_modes};
use super::state_space::AnalysisError;
use crate::model::components::{ElementSpec, ReductionSpec};
use crate::model::geometry::rigid_transform_matrix;
use crate::model::validate::{ScenarioError, Warning};
use crate::model::{ComponentSpec, VehicleSpec};

/// Why a scenario could not be loaded, assembled and checked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// The file, or the model it describes, is at fault (names the field or the component).
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// Assembly failed ([`AssemblyError::is_internal`] tells whose fault it is).
    #[error(transparent)]
    Assembly(#[from] AssemblyError),
    /// A numerical step of the checks that must succeed on a validated model failed
    /// ([`AnalysisError::is_internal`]): the program's fault, not the input's.
    #[error("the assembled model cannot be analysed: {0}")]
    Analysis(AnalysisError),
}

impl LoadError {
    /// True for a failure of the program rather than of the input.
    pub fn is_internal(&self) -> bool {
        match self {
            LoadError::Scenario(_) => false,
            LoadError::Assembly(e) => e.is_internal(),
            LoadError::Analysis(_) => true,
        }
    }
}

/// Round-off allowance of the rigid-body orthogonality check, in units of `ε λ_max / λ_k`.
pub const RIGID_COUPLING_ROUNDOFF_FACTOR: f64 = 1e3;
/// Floor of the rigid-body orthogonality limit.
pub const MIN_RIGID_COUPLING: f64 = 1e-9;

/// The six unit rigid-body motions about the origin that the model represents exactly, made
/// orthonormal in the mass inner product (Gram-Schmidt). A motion is kept when the least-squares
/// coordinates of [`rigid_body_coordinates`] reproduce the rigid field `u = t + θ × x`, `θ` at
/// every active node DOF to 1e-9 of the motion (a vertical-only chain cannot rotate, so its
/// rotations are left out rather than tested against a motion the model does not have).
pub fn exact_rigid_basis(sys: &crate::dynamics::SecondOrderSystem) -> Vec<Vec<f64>> {
    let n = sys.mass.nrows();
    let Ok(phi) = rigid_body_coordinates(sys, [0.0; 3]) else {
        return Vec::new();
    };
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for c in 0..phi.ncols() {
        let v: Vec<f64> = (0..n).map(|i| phi[(i, c)]).collect();
        // The unit rigid motion of column c about the origin: a translation (c < 3) or rotation.
        let motion = Vector6::from_fn(|k, _| f64::from(u8::from(k == c)));
        let origin = Point3::origin();
        let exact = sys.nodes.iter().all(|nd| {
            let x = nd.position_m;
            let want = rigid_transform_matrix(&Point3::from(x), &origin) * motion;
            let scale = 1.0 + x.iter().map(|a| a.abs()).fold(0.0, f64::max);
            (0..6).filter(|&k| nd.active[k]).all(|k| {
                let got: f64 = (0..n).map(|j| nd.from_coords[(k, j)] * v[j]).sum();
                (got - want[k]).abs() <= 1e-9 * scale
            })
        });
        if !exact {
            continue;
        }
        push_mass_orthonormal(&sys.mass, &mut basis, v);
    }
    basis
}

/// Elastic modes of a free vehicle are mass-orthogonal to its rigid-body motions:
/// `Φ̂_rᵀ M φ̂_k = 0` (`Φ̂_r` from [`exact_rigid_basis`], `φ̂_k` mass-normalised), since
/// `K Φ_r = 0` and `λ_k ≠ 0` give `Φ_rᵀ M φ_k = Φ_rᵀ K φ_k / λ_k = 0` (Géradin & Rixen,
/// *Mechanical Vibrations*, 3rd ed., §2.6). A backward-stable eigensolver leaves at most about
/// `ε λ_max / λ_k`; beyond [`RIGID_COUPLING_ROUNDOFF_FACTOR`] times that (and
/// [`MIN_RIGID_COUPLING`]) the mode is part rigid motion, its frequency and shape are not to be
/// trusted, and the model is refused naming the mode. Only modes up to `max_checked_hz` are
/// checked: the check's caller passes [`COVERAGE_FACTOR`] × the analysis maximum, the modes that
/// shape the response in the analysis band. Far above it (a 1.4 kHz arm mode of an
/// ill-conditioned multicopter, whose rigid content its solve leaves at 3e-7) a mode acts on the
/// band only quasi-statically, and the loss of accuracy there is the ill-conditioning warning's
/// business. Returns the largest coupling and its mode.
pub fn rigid_orthogonality(
    sys: &crate::dynamics::SecondOrderSystem,
    modes: &[super::modes::Mode],
    lam_max: f64,
    max_checked_hz: f64,
) -> Result<Option<(usize, f64)>, ScenarioError> {
    let basis = exact_rigid_basis(sys);
    let mut worst: Option<(usize, f64)> = None;
    for m in modes
        .iter()
        .filter(|m| !m.rigid_body && m.frequency_hz <= max_checked_hz)
    {
        let norm = bilinear(&sys.mass, &m.shape, &m.shape).sqrt();
        if norm.is_nan() || norm <= 0.0 {
            continue;
        }
        let c = basis
            .iter()
            .map(|b| (bilinear(&sys.mass, b, &m.shape) / norm).abs())
            .fold(0.0f64, f64::max);
        let limit = (RIGID_COUPLING_ROUNDOFF_FACTOR * f64::EPSILON * lam_max
            / m.eigenvalue_rad2_s2.abs().max(f64::MIN_POSITIVE))
        .max(MIN_RIGID_COUPLING);
        if c > limit {
            return Err(ScenarioError {
                path: String::new(),
                reason: format!(
                    "mode {} ({}) at {:.4} Hz is not mass-orthogonal to the rigid-body motions of the free vehicle: \
                     |Φ_rᵀ M φ| = {c:.2e} of its modal mass, round-off explains at most {limit:.1e}; it is part \
                     rigid motion and its frequency and shape cannot be trusted (an extreme stiffness spread?)",
                    m.index + 1,
                    m.label,
                    m.frequency_hz
                ),
            });
        }
        if worst.is_none_or(|(_, w)| c > w) {
            worst = Some((m.index, c));
        }
    }
    Ok(worst)
}

/// Kept modes should reach this multiple of the highest analysis frequency.
pub const COVERAGE_FACTOR: f64 = 1.5;
/// Largest accepted `ε κ` (see the module docs).
pub const MAX_RELATIVE_ERROR: f64 = 1e-6;

/// Whether nothing in the scenario ties the vehicle to the ground.
pub fn is_free(spec: &VehicleSpec) -> bool {
    spec.bases.is_empty()
        && spec.components.iter().all(|c| match &c.model {
            ComponentSpec::Beam(b) => b.clamps.is_empty(),
            ComponentSpec::Modal(m) => m.free,
            ComponentSpec::Lumped(l) => l.elements.iter().all(|e| match e {
                ElementSpec::Translational { b, .. } | ElementSpec::Rotational { b, .. } => {
                    b.is_some()
                }
                ElementSpec::Rigid { .. } => true,
            }),
            ComponentSpec::Seat(_) => true,
            ComponentSpec::Superelement(s) => super::superelement::is_free_free(s),
        })
}

/// Removes from `v` its components along the mass-orthonormal `basis`: `v -= Σ_b (bᵀ M v) b`
/// (modified Gram-Schmidt).
fn project_out(m: &Mat<f64>, basis: &[Vec<f64>], v: &mut [f64]) {
    for b in basis {
        let a = bilinear(m, b, v);
        v.iter_mut().zip(b).for_each(|(x, y)| *x -= a * y);
    }
}

/// Appends `v`, made mass-orthonormal to `basis`, unless nothing of it is left
/// (`vᵀ M v ≤ 1e-12` after the projection).
fn push_mass_orthonormal(m: &Mat<f64>, basis: &mut Vec<Vec<f64>>, mut v: Vec<f64>) {
    project_out(m, basis, &mut v);
    let nn = bilinear(m, &v, &v);
    if nn > 1e-12 {
        let s = nn.sqrt();
        v.iter_mut().for_each(|x| *x /= s);
        basis.push(v);
    }
}

/// A non-finite entry of the assembled `M`, `C` or `K` (each value finite, their products not:
/// a 1e308 mode-shape value), named by its coordinate's component, not by the solver that
/// would trip on it later ("damping has a non-finite entry").
fn check_finite(spec: &VehicleSpec, asm: &Assembly) -> Result<(), ScenarioError> {
    let sys = &asm.system;
    let n = sys.mass.nrows();
    for (what, m) in [
        ("mass", &sys.mass),
        ("stiffness", &sys.stiffness),
        ("damping", &sys.damping),
    ] {
        for j in 0..n {
            for i in 0..n {
                if m[(i, j)].is_finite() {
                    continue;
                }
                let label = sys.coords.get(i);
                let comp = label.map_or("", |c| c.component.as_str());
                let ci = spec.components.iter().position(|c| c.name == comp);
                return Err(ScenarioError {
                    path: ci.map_or_else(String::new, |ci| format!("components[{ci}]")),
                    reason: format!(
                        "the assembled {what} matrix is not finite at coordinate '{}/{}' of component '{comp}': its values overflow the arithmetic (a huge mode shape, stiffness or a tiny length?)",
                        comp,
                        label.map_or("", |c| c.description.as_str())
                    ),
                });
            }
        }
    }
    Ok(())
}

/// Checks the assembled model of `spec`: a non-finite matrix or a mechanism is an error naming
/// the component; the numerical-honesty findings are warnings.
pub fn check_assembly(spec: &VehicleSpec, asm: &Assembly) -> Result<Vec<Warning>, LoadError> {
    if asm.system.mass.nrows() == 0 {
        return Ok(Vec::new());
    }
    check_finite(spec, asm)?;
    let (modes, zero, mode_warnings) =
        undamped_modes(&asm.system, &check_options(spec)).map_err(cannot_analyse)?;
    check_modes(spec, asm, &modes, zero, &mode_warnings)
}

/// [`check_assembly`] and the coupled modes with their damped poles
/// ([`super::modes::modal_analysis`], rigid-body count as the check expects it) from one
/// undamped eigensolution: what the app needs after every edit.
pub fn check_assembly_modal(
    spec: &VehicleSpec,
    asm: &Assembly,
) -> Result<(Vec<Warning>, ModalAnalysis), LoadError> {
    check_finite(spec, asm)?;
    let modal = modal_analysis(&asm.system, &check_options(spec)).map_err(cannot_analyse)?;
    let w = if asm.system.mass.nrows() == 0 {
        Vec::new()
    } else {
        check_modes(
            spec,
            asm,
            &modal.modes,
            modal.zero_mode_count,
            &modal.warnings,
        )?
    };
    Ok((w, modal))
}

/// The modal options of the check: six rigid-body modes when nothing grounds the vehicle.
fn check_options(spec: &VehicleSpec) -> ModeOptions {
    ModeOptions {
        expected_rigid_body_modes: Some(if is_free(spec) { 6 } else { 0 }),
        ..ModeOptions::default()
    }
}

/// A failed eigensolution of a validated model: the program's fault when
/// [`AnalysisError::is_internal`], otherwise the model's.
fn cannot_analyse(e: AnalysisError) -> LoadError {
    if e.is_internal() {
        LoadError::Analysis(e)
    } else {
        LoadError::Scenario(ScenarioError {
            path: String::new(),
            reason: format!("the assembled model cannot be analysed: {e}"),
        })
    }
}

/// The checks that need the undamped modes (module docs).
fn check_modes(
    spec: &VehicleSpec,
    asm: &Assembly,
    modes: &[Mode],
    zero: usize,
    mode_warnings: &[ModeWarning],
) -> Result<Vec<Warning>, LoadError> {
    let sys = &asm.system;
    let mut w = Vec::new();
    let n = sys.mass.nrows();
    let expected = if is_free(spec) { 6 } else { 0 };
    let op = spec.operation_or_default();
    let (f_lo, f_hi) = (op.analysis.freq_min_hz, op.analysis.freq_max_hz);
    let lam_floor = (2.0 * std::f64::consts::PI * f_lo).powi(2);
    let lam_max = modes
        .iter()
        .map(|m| m.eigenvalue_rad2_s2)
        .fold(0.0f64, f64::max);
    // Extra zero modes may be unresolved soft modes: then the softest mode is not known, and the
    // analysis's lowest ω² stands in for it.
    let lam_min = if zero > expected {
        lam_floor
    } else {
        modes
            .iter()
            .filter(|m| !m.rigid_body)
            .map(|m| m.eigenvalue_rad2_s2)
            .fold(f64::INFINITY, f64::min)
            .max(lam_floor)
    };
    let kappa = lam_max / lam_min;
    let rel = f64::EPSILON * kappa;
    if lam_max > 0.0 && (!rel.is_finite() || rel > MAX_RELATIVE_ERROR) {
        w.push(Warning {
            path: String::new(),
            message: format!(
                "ill-conditioned model: eigenvalues span {:.3e} Hz to {:.3e} Hz, condition number about {kappa:.1e}, \
                 so responses may lose a relative {rel:.1e} of accuracy (a very stiff 'rigid' spring? use a rigid connection)",
                lam_min.sqrt() / (2.0 * std::f64::consts::PI),
                lam_max.sqrt() / (2.0 * std::f64::consts::PI),
            ),
        });
    }
    // The solver resolves no mode below its round-off floor: when that floor reaches into the
    // analysis range, extra zero modes may be soft elastic modes as well as a mechanism.
    let floor_hz = mode_warnings
        .iter()
        .map(|w| match w {
            super::modes::ModeWarning::Mechanism { floor_hz, .. } => *floor_hz,
        })
        .fold(0.0f64, f64::max);
    if zero > expected && floor_hz >= f_lo {
        w.push(Warning {
            path: String::new(),
            message: format!(
                "{} zero-frequency modes where {expected} were expected, but the stiffness spread puts the \
                 eigensolver's round-off at {floor_hz:.3e} Hz, above the analysis minimum {f_lo} Hz: they may be a \
                 mechanism or soft modes that cannot be resolved (reported at 0 Hz as 'mechanism'), so the \
                 mechanism check is inconclusive",
                zero
            ),
        });
    } else if zero > expected {
        // Extra zero modes: project the rigid-body motions out (M inner product).
        let mut basis: Vec<Vec<f64>> = Vec::new();
        if expected > 0
            && let Ok(phi) = rigid_body_coordinates(sys, [0.0; 3])
        {
            for c in 0..phi.ncols() {
                let v: Vec<f64> = (0..n).map(|i| phi[(i, c)]).collect();
                push_mass_orthonormal(&sys.mass, &mut basis, v);
            }
        }
        let mut shares: Vec<(String, f64)> = spec
            .components
            .iter()
            .map(|c| (c.name.clone(), 0.0))
            .collect();
        for m in modes.iter().filter(|m| m.rigid_body) {
            let mut v = m.shape.clone();
            project_out(&sys.mass, &basis, &mut v);
            for (part, mp) in &sys.mass_by_part {
                let comp = part.split('/').next().unwrap_or(part);
                if let Some(s) = shares.iter_mut().find(|(c, _)| c == comp) {
                    s.1 += mp.quad(&v);
                }
            }
        }
        shares.sort_by(|a, b| b.1.total_cmp(&a.1));
        let (ci, name) = shares
            .first()
            .and_then(|(name, _)| {
                spec.components
                    .iter()
                    .position(|c| c.name == *name)
                    .map(|i| (i, name.clone()))
            })
            .unwrap_or((0, spec.components[0].name.clone()));
        return Err(LoadError::Scenario(ScenarioError {
            path: format!("components[{ci}]"),
            reason: format!(
                "mechanism: the assembled model has {zero} zero-frequency modes, {expected} expected ({}); \
                 component '{name}' carries most of the extra ones: it is free to move without \
                 straining anything (missing connection, spring or boundary node?)",
                if expected == 6 {
                    "the rigid-body modes of a free vehicle"
                } else {
                    "the model is grounded"
                }
            ),
        }));
    }

    if expected == 6 && zero == expected {
        rigid_orthogonality(sys, modes, lam_max, COVERAGE_FACTOR * f_hi)?;
    }

    for (ci, c) in spec.components.iter().enumerate() {
        let ComponentSpec::Beam(b) = &c.model else {
            continue;
        };
        if !matches!(b.reduction, ReductionSpec::CraigBampton { .. }) {
            continue;
        }
        let Some((_, r)) = asm.reports.iter().find(|(n, _)| *n == c.name) else {
            continue;
        };
        if r.first_dropped_hz.is_none() {
            continue; // every mode kept: exact
        }
        let highest = r.highest_kept_hz.unwrap_or(0.0);
        if highest < COVERAGE_FACTOR * f_hi {
            w.push(Warning {
                path: format!("components[{ci}].beam.reduction"),
                message: format!(
                    "the highest kept fixed-interface mode of '{}' is {highest:.1} Hz ({} kept, first dropped {:.1} Hz), \
                     below {COVERAGE_FACTOR} x the analysis maximum {f_hi} Hz: responses near the top of the range are not converged \
                     (keep more modes or raise cutoff_hz)",
                    c.name,
                    r.kept_modes,
                    r.first_dropped_hz.unwrap_or(f64::NAN)
                ),
            });
        }
    }
    for m in modes.iter().filter(|m| !m.rigid_body) {
        let cphi = bilinear(&sys.damping, &m.shape, &m.shape);
        let f = m.frequency_hz;
        if cphi <= 0.0 && (f_lo..=f_hi).contains(&f) {
            w.push(Warning {
                path: "operation.analysis".into(),
                message: format!(
                    "mode {} ({}) at {f:.4} Hz has no damping and lies in the analysis range {f_lo}-{f_hi} Hz: \
                     its peak is infinite in theory and the plotted height only reflects the grid spacing (add damping)",
                    m.index + 1,
                    m.label
                ),
            });
        }
    }
    Ok(w)
}

/// Everything a loader does: parse, validate, assemble, check the assembly. Returns the spec, the
/// assembled model and every warning (validation first).
pub fn load_and_assemble(text: &str) -> Result<(VehicleSpec, Assembly, Vec<Warning>), LoadError> {
    let (spec, mut warnings) = crate::model::validate::load_scenario(text)?;
    let asm = super::assembly::assemble(&spec)?;
    crate::model::budget::check_assembled_size(asm.system.mass.nrows())?;
    warnings.extend(check_assembly(&spec, &asm)?);
    Ok((spec, asm, warnings))
}
