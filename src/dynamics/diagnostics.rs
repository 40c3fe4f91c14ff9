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

use faer::Mat;

use super::assembly::{Assembly, rigid_body_coordinates};
use super::modes::{ModalAnalysis, Mode, ModeOptions, ModeWarning, modal_analysis, undamped_modes};
use crate::model::components::{ElementSpec, ReductionSpec};
use crate::model::validate::{ScenarioError, Warning};
use crate::model::{ComponentSpec, VehicleSpec};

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
        })
}

fn quad(m: &Mat<f64>, a: &[f64], b: &[f64]) -> f64 {
    let n = a.len();
    let mut s = 0.0;
    for j in 0..n {
        if b[j] == 0.0 {
            continue;
        }
        let mut t = 0.0;
        for i in 0..n {
            t += a[i] * m[(i, j)];
        }
        s += t * b[j];
    }
    s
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
pub fn check_assembly(spec: &VehicleSpec, asm: &Assembly) -> Result<Vec<Warning>, ScenarioError> {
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
) -> Result<(Vec<Warning>, ModalAnalysis), ScenarioError> {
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

fn cannot_analyse(e: super::state_space::AnalysisError) -> ScenarioError {
    ScenarioError {
        path: String::new(),
        reason: format!("the assembled model cannot be analysed: {e}"),
    }
}

/// The checks that need the undamped modes (module docs).
fn check_modes(
    spec: &VehicleSpec,
    asm: &Assembly,
    modes: &[Mode],
    zero: usize,
    mode_warnings: &[ModeWarning],
) -> Result<Vec<Warning>, ScenarioError> {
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
                let mut v: Vec<f64> = (0..n).map(|i| phi[(i, c)]).collect();
                for b in &basis {
                    let a = quad(&sys.mass, b, &v);
                    v.iter_mut().zip(b).for_each(|(x, y)| *x -= a * y);
                }
                let nn = quad(&sys.mass, &v, &v);
                if nn > 1e-12 {
                    let s = nn.sqrt();
                    v.iter_mut().for_each(|x| *x /= s);
                    basis.push(v);
                }
            }
        }
        let mut shares: Vec<(String, f64)> = spec
            .components
            .iter()
            .map(|c| (c.name.clone(), 0.0))
            .collect();
        for m in modes.iter().filter(|m| m.rigid_body) {
            let mut v = m.shape.clone();
            for b in &basis {
                let a = quad(&sys.mass, b, &v);
                v.iter_mut().zip(b).for_each(|(x, y)| *x -= a * y);
            }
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
        return Err(ScenarioError {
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
        });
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
        let cphi = quad(&sys.damping, &m.shape, &m.shape);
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
pub fn load_and_assemble(
    text: &str,
) -> Result<(VehicleSpec, Assembly, Vec<Warning>), ScenarioError> {
    let (spec, mut warnings) = crate::model::validate::load_scenario(text)?;
    let asm = super::assembly::assemble(&spec).map_err(|e| ScenarioError {
        path: String::new(),
        reason: e.to_string(),
    })?;
    crate::model::budget::check_assembled_size(asm.system.mass.nrows())?;
    warnings.extend(check_assembly(&spec, &asm)?);
    Ok((spec, asm, warnings))
}
