//! Matrix files in the import dialog: a stiffness and a mass (MatrixMarket `.mtx` or OP4 ASCII
//! `.op4`), the DOF map (`grid,component` CSV) and the grid positions (`grid,x_m,y_m,z_m` CSV)
//! dropped together, reduced by the core's sparse Craig-Bampton
//! ([`crate::import::matrix_component`]) to the grids the user maps to node names, as a
//! `superelement` component — what `uam-comfort import matrices` does.
//!
//! Which matrix is which: an OP4 file with several matrices gives the one named `K…` and the
//! one named `M…`; a single matrix takes its role from its name (OP4) or file stem (`beam_k`,
//! `kaa`, `stiffness`; `beam_m`, `maa`, `mass`: [`matrix_role`]). A CSV is a DOF map or grid
//! file by its header line, or by its column count when dropped into a dialog that holds a
//! matrix.

use std::collections::{BTreeMap, BTreeSet};

use crate::dynamics::sparse::SparseMatrix;
use crate::import::matrix_component::{MatrixComponent, MatrixComponentRequest, matrix_component};
use crate::import::matrix_files::{
    GridDof, check_matrix, matrix_role, pick_matrix, read_dof_map, read_grid_positions,
    read_matrix_file,
};

/// Fixed-interface modes kept when none is typed.
pub const DEFAULT_MODES: usize = 10;

/// The matrix files of one import.
#[derive(Clone, Debug, Default)]
pub struct MatrixFiles {
    /// Stiffness: file name, matrix.
    pub stiffness: Option<(String, SparseMatrix)>,
    /// Mass: file name, matrix.
    pub mass: Option<(String, SparseMatrix)>,
    /// DOF map: file name, rows.
    pub dofs: Option<(String, Vec<GridDof>)>,
    /// Grid positions: file name, positions (m).
    pub grids: Option<(String, BTreeMap<u64, [f64; 3]>)>,
    /// Files that could not be read: `file:line: field: reason`.
    pub errors: Vec<String>,
    /// Fixed-interface modes to keep, as typed.
    pub modes: String,
}

fn extension(name: &str) -> String {
    name.rsplit('.').next().unwrap_or("").to_ascii_lowercase()
}

fn stem(name: &str) -> &str {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
    base.rsplit_once('.').map_or(base, |(s, _)| s)
}

/// The first line that is not blank or a `#` comment, lower case, without spaces.
fn first_line(text: &str) -> String {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .unwrap_or("")
        .to_ascii_lowercase()
        .replace(' ', "")
}

/// Whether a file name is a matrix file (`.mtx`, `.op4`).
pub fn is_matrix_name(name: &str) -> bool {
    matches!(extension(name).as_str(), "mtx" | "op4")
}

/// Whether a CSV is a DOF map or grid file by its header (`grid,component`,
/// `grid,x_m,y_m,z_m`).
pub fn is_companion_csv(name: &str, text: &str) -> bool {
    extension(name) == "csv" && first_line(text).starts_with("grid,")
}

impl MatrixFiles {
    /// Whether nothing was dropped.
    pub fn is_empty(&self) -> bool {
        self.stiffness.is_none()
            && self.mass.is_none()
            && self.dofs.is_none()
            && self.grids.is_none()
            && self.errors.is_empty()
    }

    /// Whether a stiffness or mass file is held.
    pub fn has_matrix(&self) -> bool {
        self.stiffness.is_some() || self.mass.is_some()
    }

    /// Reads one file (a matrix or a CSV) into its slot, replacing the one held there.
    pub fn add(&mut self, name: &str, text: &str) {
        self.errors.retain(|e| !e.starts_with(&format!("{name}:")));
        if let Err(e) = self.read(name, text) {
            self.errors.push(e);
        }
    }

    fn read(&mut self, name: &str, text: &str) -> Result<(), String> {
        if is_matrix_name(name) {
            return self.read_matrices(name, text);
        }
        let header = first_line(text);
        let columns = header.split(',').count();
        if header == "grid,component" || (!header.starts_with("grid,") && columns == 2) {
            let d = read_dof_map(name, text).map_err(|e| e.to_string())?;
            self.dofs = Some((name.to_owned(), d));
        } else if header.starts_with("grid,x") || columns == 4 {
            let g = read_grid_positions(name, text).map_err(|e| e.to_string())?;
            self.grids = Some((name.to_owned(), g));
        } else {
            return Err(format!(
                "{name}:1: header: neither a DOF map (grid,component) nor grid positions (grid,x_m,y_m,z_m)"
            ));
        }
        Ok(())
    }

    fn read_matrices(&mut self, name: &str, text: &str) -> Result<(), String> {
        let all = read_matrix_file(name, text).map_err(|e| e.to_string())?;
        if all.len() > 1 {
            let k = pick_matrix(name, all.clone(), 'K').map_err(|e| e.to_string())?;
            let m = pick_matrix(name, all, 'M').map_err(|e| e.to_string())?;
            self.stiffness = Some((name.to_owned(), k.matrix));
            self.mass = Some((name.to_owned(), m.matrix));
            return Ok(());
        }
        let Some(one) = all.into_iter().next() else {
            return Err(format!("{name}:0: matrix: the file holds no matrix"));
        };
        let role = matrix_role(&one.name).or_else(|| matrix_role(stem(name)));
        match role {
            Some('K') => self.stiffness = Some((name.to_owned(), one.matrix)),
            Some(_) => self.mass = Some((name.to_owned(), one.matrix)),
            None => {
                return Err(format!(
                    "{name}:0: matrix name: '{}' names neither a stiffness (k…, stiff…) nor a mass (m…)",
                    one.name
                ));
            }
        }
        Ok(())
    }

    /// Grid IDs of the DOF map.
    pub fn grid_ids(&self) -> BTreeSet<u64> {
        self.dofs
            .iter()
            .flat_map(|(_, d)| d.iter().map(|g| g.grid))
            .collect()
    }

    /// One line per file held, for the dialog.
    pub fn summary(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (what, slot) in [("stiffness", &self.stiffness), ("mass", &self.mass)] {
            if let Some((n, m)) = slot {
                out.push(format!(
                    "{n}: {what} {} × {}, {} stored entries",
                    m.nrows(),
                    m.ncols(),
                    m.nnz()
                ));
            }
        }
        if let Some((n, d)) = &self.dofs {
            out.push(format!(
                "{n}: DOF map, {} rows, {} grids",
                d.len(),
                self.grid_ids().len()
            ));
        }
        if let Some((n, g)) = &self.grids {
            out.push(format!("{n}: {} grid positions", g.len()));
        }
        out
    }

    /// The number of fixed-interface modes typed ([`DEFAULT_MODES`] when empty).
    pub fn mode_count(&self) -> Result<usize, String> {
        let t = self.modes.trim();
        if t.is_empty() {
            return Ok(DEFAULT_MODES);
        }
        t.parse()
            .map_err(|_| format!("fixed-interface modes: '{t}' is not a whole number"))
    }

    /// The reduced component `name` with the boundary grids `boundary` (node name, grid).
    pub fn component(
        &self,
        name: &str,
        boundary: &[(String, u64)],
    ) -> Result<MatrixComponent, String> {
        if let Some(e) = self.errors.first() {
            return Err(e.clone());
        }
        let missing = |what: &str| format!("drop the {what} file too");
        let (kf, k) = self
            .stiffness
            .as_ref()
            .ok_or_else(|| missing("stiffness"))?;
        let (mf, m) = self.mass.as_ref().ok_or_else(|| missing("mass"))?;
        let (df, dofs) = self
            .dofs
            .as_ref()
            .ok_or_else(|| missing("DOF map (grid,component CSV)"))?;
        let (_, positions) = self
            .grids
            .as_ref()
            .ok_or_else(|| missing("grid positions (grid,x_m,y_m,z_m CSV)"))?;
        check_matrix(kf, "K", k, dofs, df).map_err(|e| e.to_string())?;
        check_matrix(mf, "M", m, dofs, df).map_err(|e| e.to_string())?;
        matrix_component(&MatrixComponentRequest {
            name,
            stiffness: k,
            mass: m,
            dofs,
            boundary,
            positions_m: positions,
            modes: self.mode_count()?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Roles from names as FE exports write them.
    #[test]
    fn roles_from_names() {
        assert_eq!(matrix_role("KAA"), Some('K'));
        assert_eq!(matrix_role("beam_k"), Some('K'));
        assert_eq!(matrix_role("wing-stiffness"), Some('K'));
        assert_eq!(matrix_role("MAA"), Some('M'));
        assert_eq!(matrix_role("beam_m"), Some('M'));
        assert_eq!(matrix_role("beam"), None);
        assert_eq!(stem("dir/beam_k.mtx"), "beam_k");
    }
}
