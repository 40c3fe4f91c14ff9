//! A component from imported `K`, `M` and a DOF map: sparse Craig-Bampton reduction
//! ([`crate::dynamics::sparse_cb`]) to the named boundary grids plus `n` fixed-interface modes,
//! written as a scenario `superelement` component ([`crate::dynamics::superelement`]).
//!
//! The superelement holds the reduced matrices `K_r = Tᵀ K T`, `M_r = Tᵀ M T`
//! (`T = [I 0; Ψ Φ]`) in the coordinates `[x_b; q]` as they are: the boundary grids are its
//! nodes, their six DOFs its first coordinates, the fixed-interface modal amplitudes the rest.
//! The assembler uses the matrices unchanged, so the coupled model is exactly the
//! Craig-Bampton model of the imported matrices, free-free or constrained (no mode shape is
//! cut down to the boundary grids: a free-free component's elastic modes that move the
//! boundary only rigidly are kept). Free-free matrices are recognised by
//! [`crate::dynamics::superelement::is_free_free`] (`K_r` annihilates the rigid-body motions of
//! the boundary grids); their mass, centre of gravity and inertia are those of `Rᵀ M_r R`.
//! A zero-frequency mode of `(K_r, M_r)` that is not such a rigid motion (a mechanism, or
//! matrices constrained in part) is an error.
//!
//! Units are those of the matrices: SI (N/m, kg, m) is assumed, as everywhere in this tool.

use std::collections::BTreeMap;

use super::matrix_files::GridDof;
use crate::dynamics::craig_bampton::ModeSelection;
use crate::dynamics::linalg;
use crate::dynamics::sparse::SparseMatrix;
use crate::dynamics::sparse_cb::{SparseCb, sparse_craig_bampton};
use crate::dynamics::superelement::{is_free_free, rigid_mass_properties};
use crate::model::components::{DampingSpec, ModalNodeSpec, SuperelementSpec};
use crate::model::{ComponentEntry, ComponentSpec};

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
    /// Grid positions, m (every boundary grid's is needed: connections use them).
    pub positions_m: &'a BTreeMap<u64, [f64; 3]>,
    /// Fixed-interface modes kept.
    pub modes: usize,
}

/// The component and what the reduction did.
#[derive(Clone, Debug)]
pub struct MatrixComponent {
    /// The scenario component entry (`kind: superelement`).
    pub entry: ComponentEntry,
    /// The sparse reduction (its `CbReduction`, eigenvalues and residuals).
    pub reduction: SparseCb,
    /// Free-free (the reduced stiffness annihilates the boundary's rigid-body motions).
    pub free: bool,
    /// Mass (kg), centre of gravity (m) and inertia about it (kg m²) of `Rᵀ M_r R`.
    pub mass_properties: (f64, [f64; 3], [[f64; 3]; 3]),
}

/// Eigenvalues of `(K_r, M_r)` at most this fraction of the largest are zero-frequency modes.
pub const ZERO_EIGENVALUE_TOL: f64 = 1e-10;

/// Build the component (see the module notes). Errors name the grid, DOF or field.
pub fn matrix_component(req: &MatrixComponentRequest<'_>) -> Result<MatrixComponent, String> {
    let rows = boundary_rows(req)?;
    let nodes = boundary_nodes(req)?;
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
    let r = &red.reduction;
    let rows_of = |a: &faer::Mat<f64>| -> Vec<Vec<f64>> {
        (0..a.nrows())
            .map(|i| (0..a.ncols()).map(|j| a[(i, j)]).collect())
            .collect()
    };
    let spec = SuperelementSpec {
        nodes,
        stiffness: rows_of(&linalg::symmetrize(r.stiffness.as_ref())),
        mass: rows_of(&linalg::symmetrize(r.mass.as_ref())),
        damping: DampingSpec::None,
    };
    let free = is_free_free(&spec);
    check_zero_modes(req.name, r, free)?;
    let mass_properties = rigid_mass_properties(&spec);
    Ok(MatrixComponent {
        entry: ComponentEntry {
            name: req.name.to_string(),
            model: ComponentSpec::Superelement(spec),
        },
        reduction: red,
        free,
        mass_properties,
    })
}

/// `(K_r, M_r)` has six zero eigenvalues if free-free, none if constrained; any other is a
/// mechanism (or a partial constraint) the imported matrices leave.
fn check_zero_modes(
    name: &str,
    r: &crate::dynamics::craig_bampton::CbReduction,
    free: bool,
) -> Result<(), String> {
    let (lam, _) = linalg::sym_generalized_eig(r.stiffness.as_ref(), r.mass.as_ref())
        .map_err(|e| format!("component '{name}': reduced eigenproblem: {e}"))?;
    let first_elastic = if free { 6 } else { 0 };
    let lam_max = lam.last().copied().unwrap_or(0.0);
    match lam.get(first_elastic) {
        Some(&l) if l <= ZERO_EIGENVALUE_TOL * lam_max => Err(format!(
            "component '{name}': the reduced model has a zero-frequency mode that is not a rigid-body motion of the boundary grids (λ = {l:.3e}): the matrices are partly constrained, leave a mechanism, or the grid positions do not match them"
        )),
        _ => Ok(()),
    }
}

/// The boundary grids as superelement nodes, at their positions.
fn boundary_nodes(req: &MatrixComponentRequest<'_>) -> Result<Vec<ModalNodeSpec>, String> {
    req.boundary
        .iter()
        .map(|(name, grid)| match req.positions_m.get(grid) {
            Some(p) => Ok(ModalNodeSpec {
                name: name.clone(),
                position_m: *p,
            }),
            None => Err(format!(
                "--boundary {name}={grid}: grid {grid} has no position (give the grid positions, --grids: connections and rigid-body properties need them)"
            )),
        })
        .collect()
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
