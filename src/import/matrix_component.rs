//! A component from imported `K`, `M` and a DOF map: sparse Craig-Bampton reduction
//! ([`crate::dynamics::sparse_cb`]) to the named boundary grids plus `n` fixed-interface modes,
//! then the exact modal form of that reduced model as a scenario `modal` component.
//!
//! The reduced model `(K_r, M_r)` (`n_b + n_q` coordinates) is replaced by its own eigenvectors,
//! which is exact (a change of coordinates, no truncation): with `K_r Φ = M_r Φ Λ`,
//! `Φᵀ M_r Φ = I`, the boundary motion is `x_b = Φ_b η`, so the component becomes a modal model
//! whose nodes are the boundary grids and whose mode shapes are the rows of `Φ_b`. If the
//! matrices are free-free, the boundary restrains the rigid-body motion and `K_r` annihilates
//! the geometric rigid-body vectors of the boundary grids: those six directions become the
//! modal component's rigid-body coordinates, with the mass, centre of gravity and inertia of
//! `Rᵀ M_r R` ([`crate::dynamics::fe::mass_properties`]), and the other `n_b + n_q − 6`
//! eigenvectors its elastic modes. If the matrices are constrained (an FE model with SPCs),
//! every eigenvector is elastic and the component is `free: false`. A mode that does not move
//! the boundary (a fixed-interface mode without boundary reaction) is left out: no connection
//! can excite or observe it, so every nodal response is unchanged.
//!
//! Units are those of the matrices: SI (N/m, kg, m) is assumed, as everywhere in this tool.

use std::collections::BTreeMap;

use faer::Mat;

use super::matrix_files::GridDof;
use crate::dynamics::craig_bampton::ModeSelection;
use crate::dynamics::fe::{mass_properties, rigid_transform};
use crate::dynamics::linalg;
use crate::dynamics::sparse::SparseMatrix;
use crate::dynamics::sparse_cb::{SparseCb, sparse_craig_bampton};
use crate::model::components::{ElasticModeSpec, ModalNodeSpec, ModalSpec};
use crate::model::{ComponentEntry, ComponentSpec};

/// Relative size of `‖K_r R‖ / (‖K_r‖ ‖R‖)` below which the geometric rigid-body vectors are
/// taken as rigid modes (free-free matrices): round-off of the reduction is ~1e-13 here.
pub const RIGID_TOL: f64 = 1e-8;

/// An imported-matrices request.
#[derive(Clone, Debug)]
pub struct MatrixComponentRequest<'a> {
    /// Component name.
    pub name: &'a str,
    /// Stiffness (rows as in `dofs`).
    pub stiffness: &'a SparseMatrix,
    /// Mass.
    pub mass: &'a SparseMatrix,
    /// Row → grid, component.
    pub dofs: &'a [GridDof],
    /// Boundary nodes: name and grid.
    pub boundary: &'a [(String, u64)],
    /// Grid positions, m (needed for free-free matrices).
    pub positions_m: &'a BTreeMap<u64, [f64; 3]>,
    /// Fixed-interface modes kept.
    pub modes: usize,
}

/// The component and what the reduction did.
#[derive(Clone, Debug)]
pub struct MatrixComponent {
    /// The scenario component entry (`kind: modal`).
    pub entry: ComponentEntry,
    /// The sparse reduction (its `CbReduction`, eigenvalues and residuals).
    pub reduction: SparseCb,
    /// Free-free (rigid-body modes found).
    pub free: bool,
    /// Modes of the reduced model left out because they do not move the boundary nodes
    /// (`‖φ_b‖ ≤ DECOUPLED_TOL ‖φ‖`): fixed-interface modes with no reaction at the boundary,
    /// which no connection can excite or observe.
    pub decoupled_modes: usize,
}

/// Relative boundary motion below which a mode of the reduced model is decoupled.
pub const DECOUPLED_TOL: f64 = 1e-8;

/// Build the component (see the module notes). Errors name the grid, DOF or field.
pub fn matrix_component(req: &MatrixComponentRequest<'_>) -> Result<MatrixComponent, String> {
    let rows = boundary_rows(req)?;
    let sel = ModeSelection {
        max_modes: Some(req.modes),
        cutoff_hz: None,
    };
    let red = sparse_craig_bampton(req.name, req.mass, req.stiffness, &rows, &sel).map_err(
        |e| match &e {
            crate::dynamics::sparse_cb::SparseCbError::SingularInterior { dof, .. } => {
                let at = req
                    .dofs
                    .get(*dof)
                    .map(|d| format!(" (grid {} component {})", d.grid, d.component))
                    .unwrap_or_default();
                format!("{e}{at}")
            }
            _ => e.to_string(),
        },
    )?;
    let positions: Vec<[f64; 3]> = req
        .boundary
        .iter()
        .map(|(_, g)| req.positions_m.get(g).copied())
        .collect::<Option<Vec<_>>>()
        .unwrap_or_default();
    let r = &red.reduction;
    let nb = rows.len();
    let rigid = if positions.len() == req.boundary.len() {
        rigid_vectors(&positions, nb, r.mass.nrows())
    } else {
        Mat::zeros(r.mass.nrows(), 0)
    };
    let free = rigid.ncols() == 6 && is_rigid(&r.stiffness, &rigid);
    let (lam, phi) = linalg::sym_generalized_eig(r.stiffness.as_ref(), r.mass.as_ref())
        .map_err(|e| format!("component '{}': reduced eigenproblem: {e}", req.name))?;
    let first_elastic = if free { 6 } else { 0 };
    let lam_max = lam.last().copied().unwrap_or(0.0);
    if let Some(&l) = lam.get(first_elastic)
        && l <= 1e-10 * lam_max
    {
        return Err(format!(
            "component '{}': the reduced model has a zero-frequency mode that is not a rigid-body motion of the boundary grids (λ = {l:.3e}); {}",
            req.name,
            if positions.len() == req.boundary.len() {
                "the matrices are partly constrained or the grid positions do not match them"
            } else {
                "free-free matrices need the boundary grid positions (--grids)"
            }
        ));
    }
    let nb_rows = rows.len();
    let kept: Vec<usize> = (first_elastic..lam.len())
        .filter(|&k| {
            let b: f64 = (0..nb_rows).map(|i| phi[(i, k)].powi(2)).sum();
            let all: f64 = (0..phi.nrows()).map(|i| phi[(i, k)].powi(2)).sum();
            b.sqrt() > DECOUPLED_TOL * all.sqrt()
        })
        .collect();
    let decoupled_modes = lam.len() - first_elastic - kept.len();
    let spec = modal_spec(req, &red, free, &rigid, &positions, &lam, &phi, &kept);
    Ok(MatrixComponent {
        decoupled_modes,
        entry: ComponentEntry {
            name: req.name.to_string(),
            model: ComponentSpec::Modal(spec),
        },
        reduction: red,
        free,
    })
}

/// Rows of the boundary grids' six DOFs (T1..R3), in the order the grids are named.
fn boundary_rows(req: &MatrixComponentRequest<'_>) -> Result<Vec<usize>, String> {
    let index: BTreeMap<GridDof, usize> =
        req.dofs.iter().enumerate().map(|(i, d)| (*d, i)).collect();
    let mut rows = Vec::new();
    for (name, grid) in req.boundary {
        for component in 1..=6u8 {
            let d = GridDof {
                grid: *grid,
                component,
            };
            match index.get(&d) {
                Some(&r) => rows.push(r),
                None => {
                    return Err(format!(
                        "--boundary {name}={grid}: grid {grid} component {component} is not in the DOF map (a boundary grid needs all six components)"
                    ));
                }
            }
        }
    }
    Ok(rows)
}

/// `(n_b + n_q) × 6` rigid-body motions about the origin in reduced coordinates (`q = 0`).
fn rigid_vectors(positions: &[[f64; 3]], nb: usize, nr: usize) -> Mat<f64> {
    let mut r = Mat::<f64>::zeros(nr, 6);
    for (g, x) in positions.iter().enumerate() {
        let t = rigid_transform(*x, [0.0; 3]);
        for (a, row) in t.iter().enumerate() {
            for (c, &v) in row.iter().enumerate() {
                if 6 * g + a < nb {
                    r[(6 * g + a, c)] = v;
                }
            }
        }
    }
    r
}

fn is_rigid(k: &Mat<f64>, rigid: &Mat<f64>) -> bool {
    let kr = k * rigid;
    let norm = |a: &Mat<f64>| a.as_ref().norm_l2();
    norm(&kr) <= RIGID_TOL * norm(k) * norm(rigid)
}

#[allow(clippy::too_many_arguments)]
fn modal_spec(
    req: &MatrixComponentRequest<'_>,
    red: &SparseCb,
    free: bool,
    rigid: &Mat<f64>,
    positions: &[[f64; 3]],
    lam: &[f64],
    phi: &Mat<f64>,
    kept: &[usize],
) -> ModalSpec {
    let r = &red.reduction;
    let (mass_kg, cg_m, inertia_kg_m2) = if free {
        let rr = rigid.transpose() * &r.mass * rigid;
        mass_properties(&rr, [0.0; 3])
    } else {
        (0.0, [0.0; 3], [[0.0; 3]; 3])
    };
    let nodes = req
        .boundary
        .iter()
        .enumerate()
        .map(|(i, (name, _))| ModalNodeSpec {
            name: name.clone(),
            position_m: positions.get(i).copied().unwrap_or([0.0; 3]),
        })
        .collect();
    let modes = kept
        .iter()
        .map(|&k| ElasticModeSpec {
            freq_hz: lam[k].max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
            modal_mass_kg: 1.0,
            damping_ratio: 0.0,
            shape: req
                .boundary
                .iter()
                .enumerate()
                .map(|(g, (name, _))| {
                    let mut v = [0.0; 6];
                    for (a, x) in v.iter_mut().enumerate() {
                        *x = phi[(6 * g + a, k)];
                    }
                    (name.clone(), v)
                })
                .collect(),
        })
        .collect();
    ModalSpec {
        free,
        mass_kg,
        cg_m,
        inertia_kg_m2,
        reference_point_m: Some([0.0; 3]).filter(|_| free),
        nodes,
        modes,
    }
}
