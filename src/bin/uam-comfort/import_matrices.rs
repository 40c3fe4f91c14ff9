//! `uam-comfort import matrices --k K --m M --dofs MAP --boundary NAME=GRID ... --modes N
//! [--grids POS] [--name N] [--json]`: reduce imported FE matrices (OP4 ASCII or MatrixMarket)
//! by sparse Craig-Bampton and print the scenario component entry.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::UserError;
use uam_comfort::dynamics::sparse::SparseMatrix;
use uam_comfort::import::matrix_component::{MatrixComponentRequest, matrix_component};
use uam_comfort::import::matrix_files::{
    self, GridDof, check_matrix, read_dof_map, read_grid_positions,
};
use uam_comfort::model::budget::MAX_MATRIX_FILE_BYTES;

/// Most fixed-interface modes asked for on the command line.
const MAX_MODES: usize = 2_000;

/// Arguments of `import matrices`.
#[derive(clap::Args)]
pub struct MatricesArgs {
    /// Stiffness matrix: OP4 ASCII or MatrixMarket (.mtx). An OP4 file holding several
    /// matrices gives the one whose name starts with K.
    #[arg(long)]
    pub k: PathBuf,
    /// Mass matrix (same forms; from a multi-matrix OP4, the one whose name starts with M).
    #[arg(long)]
    pub m: PathBuf,
    /// DOF map: CSV `grid,component` (1-6), one line per matrix row.
    #[arg(long)]
    pub dofs: PathBuf,
    /// Boundary node: NAME=GRID (all six components of the grid become boundary DOFs).
    #[arg(long = "boundary", value_name = "NAME=GRID", required = true)]
    pub boundary: Vec<String>,
    /// Fixed-interface modes kept.
    #[arg(long)]
    pub modes: usize,
    /// Grid positions: CSV `grid,x_m,y_m,z_m` (needed for free-free matrices).
    #[arg(long)]
    pub grids: Option<PathBuf>,
    /// Component name.
    #[arg(long, default_value = "imported")]
    pub name: String,
    /// Print the component entry as JSON.
    #[arg(long)]
    pub json: bool,
}

fn read(path: &Path) -> Result<String, UserError> {
    let meta = std::fs::metadata(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))?;
    if meta.is_file() && meta.len() > MAX_MATRIX_FILE_BYTES {
        return Err(UserError(format!(
            "{}: {} bytes, at most {MAX_MATRIX_FILE_BYTES}",
            path.display(),
            meta.len()
        )));
    }
    std::fs::read_to_string(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))
}

/// The stiffness (`letter` K) or mass (M) of a matrix file (MatrixMarket or OP4 ASCII).
fn read_matrix(path: &Path, letter: char) -> Result<SparseMatrix, UserError> {
    let text = read(path)?;
    let file = path.display().to_string();
    let all = matrix_files::read_matrix_file(&file, &text)?;
    Ok(matrix_files::pick_matrix(&file, all, letter)?.matrix)
}

fn parse_boundary(items: &[String]) -> Result<Vec<(String, u64)>, UserError> {
    let mut out: Vec<(String, u64)> = Vec::new();
    for item in items {
        let (name, grid) = item
            .split_once('=')
            .ok_or_else(|| UserError(format!("--boundary '{item}': expected NAME=GRID")))?;
        let grid: u64 = grid.trim().parse().map_err(|_| {
            UserError(format!(
                "--boundary '{item}': grid '{grid}' is not a positive integer"
            ))
        })?;
        let name = name.trim();
        if name.is_empty() || name.contains('/') {
            return Err(UserError(format!(
                "--boundary '{item}': the node name must be non-empty and contain no '/'"
            )));
        }
        if out.iter().any(|(n, g)| n == name || *g == grid) {
            return Err(UserError(format!(
                "--boundary '{item}': node name or grid given twice"
            )));
        }
        out.push((name.to_string(), grid));
    }
    Ok(out)
}

/// Run `import matrices`.
pub fn import_matrices(args: &MatricesArgs) -> Result<String, UserError> {
    if args.modes > MAX_MODES {
        return Err(UserError(format!(
            "--modes: {} modes, at most {MAX_MODES}",
            args.modes
        )));
    }
    let boundary = parse_boundary(&args.boundary)?;
    let dof_file = args.dofs.display().to_string();
    let dofs: Vec<GridDof> = read_dof_map(&dof_file, &read(&args.dofs)?)?;
    let k = read_matrix(&args.k, 'K')?;
    check_matrix(&args.k.display().to_string(), "K", &k, &dofs, &dof_file)?;
    let m = read_matrix(&args.m, 'M')?;
    check_matrix(&args.m.display().to_string(), "M", &m, &dofs, &dof_file)?;
    let positions = match &args.grids {
        Some(p) => read_grid_positions(&p.display().to_string(), &read(p)?)?,
        None => BTreeMap::new(),
    };
    let req = MatrixComponentRequest {
        name: &args.name,
        stiffness: &k,
        mass: &m,
        dofs: &dofs,
        boundary: &boundary,
        positions_m: &positions,
        modes: args.modes,
    };
    let c = matrix_component(&req).map_err(UserError)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&c.entry)?);
    }
    let r = &c.reduction;
    let worst = r.mode_residuals.iter().fold(0.0f64, |a, &b| a.max(b));
    let mut out = format!(
        "component '{}': {} DOFs -> {} boundary DOFs + {} fixed-interface modes ({}), Lanczos basis {}, worst residual {:.1e}\n",
        args.name,
        k.nrows(),
        r.reduction.report.boundary_dofs,
        r.reduction.report.kept_modes,
        if c.free { "free-free" } else { "constrained" },
        r.lanczos_subspace,
        worst
    );
    for (i, f) in r.reduction.fixed_interface_hz.iter().enumerate() {
        out.push_str(&format!(
            "  fixed-interface mode {:>3}: {f:>12.4} Hz  residual {:.1e}\n",
            i + 1,
            r.mode_residuals[i]
        ));
    }
    if let Some(f) = r.reduction.report.first_dropped_hz {
        out.push_str(&format!("  first dropped: {f:.4} Hz\n"));
    }
    let (mass_kg, cg_m, inertia) = c.mass_properties;
    out.push_str(&format!(
        "  rigid-body mass of the boundary motion: {mass_kg:.6e} kg, cg {cg_m:?} m, inertia about the cg {inertia:?} kg m²\n"
    ));
    Ok(out.trim_end().to_string())
}
