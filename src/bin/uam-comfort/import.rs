//! `uam-comfort inspect FILE... [--json]` and `uam-comfort import nastran|uff ... --json`: what
//! NASTRAN and universal files hold, and one modal component entry made of them (the object that
//! goes into a scenario's `components`). Readers and conversion: `uam_comfort::import`.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use serde_json::json;

use crate::UserError;
use crate::options;
use uam_comfort::import::component::{
    Imported, MassSource, NodeRequest, Request, from_nastran, from_uff,
};
use uam_comfort::import::inspect::{FileContent, Format, inventory};
use uam_comfort::import::lines::{LineSink, feed_reader};
use uam_comfort::import::nastran::bdf::{BulkData, BulkReader};
use uam_comfort::import::nastran::f06::{F06, F06Reader};
use uam_comfort::import::nastran::pch::{Punch, PunchReader};
use uam_comfort::import::uff::{Uff, UffReader};
use uam_comfort::import::{ImportError, MassProperties};

/// `inspect` arguments.
#[derive(Args)]
pub struct InspectArgs {
    /// Files read together: `.f06`, `.pch`, `.bdf`/`.dat`, `.unv`/`.uff`.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Print JSON: `grids`, `modes` [{frequency_hz, generalized_mass}], `mass_kg`, `cg_m`,
    /// `inertia_kg_m2` where the files give them.
    #[arg(long)]
    json: bool,
}

/// `import` arguments.
#[derive(Args)]
pub struct ImportArgs {
    #[command(subcommand)]
    command: ImportCommand,
}

/// The import sources.
#[derive(Subcommand)]
pub enum ImportCommand {
    /// A NASTRAN normal-modes run: print file, optionally punch file and bulk data.
    Nastran(NastranArgs),
    /// A universal file (datasets 15/2411 nodes, 55 modes, 164 units).
    Uff(UffArgs),
    /// K and M (OP4 ASCII or MatrixMarket) with a DOF map: sparse Craig-Bampton to the boundary
    /// grids plus fixed-interface modes, printed as a modal component.
    Matrices(crate::import_matrices::MatricesArgs),
}

/// Options shared by the import sources.
#[derive(Args)]
pub struct Common {
    /// A node of the component: NAME=GRID (repeat for each attachment point).
    #[arg(long = "node", value_name = "NAME=GRID", required = true)]
    nodes: Vec<String>,
    /// Component name.
    #[arg(long, default_value = "airframe")]
    name: String,
    /// Print the component entry as JSON (the only output form besides a summary).
    #[arg(long)]
    json: bool,
    /// Total mass, kg (overrides the files' mass properties; with --cg-m and --inertia-kg-m2).
    #[arg(long)]
    mass_kg: Option<f64>,
    /// Centre of gravity x,y,z, m.
    #[arg(long, value_name = "X,Y,Z")]
    cg_m: Option<String>,
    /// Inertia about the CG Ixx,Iyy,Izz,Ixy,Ixz,Iyz, kg m² (products as tensor entries,
    /// I_xy = −∫ x y dm).
    #[arg(long, value_name = "IXX,IYY,IZZ,IXY,IXZ,IYZ")]
    inertia_kg_m2: Option<String>,
}

/// `import nastran` arguments.
#[derive(Args)]
pub struct NastranArgs {
    /// Print file (.f06): eigenvalue table, weight generator, printed vectors, bulk data echo.
    #[arg(long)]
    f06: PathBuf,
    /// Punch file (.pch): eigenvectors (used instead of the printed ones).
    #[arg(long)]
    pch: Option<PathBuf>,
    /// Bulk data (.bdf/.dat): grid positions (else the print file's echo).
    #[arg(long)]
    bdf: Option<PathBuf>,
    #[command(flatten)]
    common: Common,
}

/// `import uff` arguments.
#[derive(Args)]
pub struct UffArgs {
    /// Universal file (.unv/.uff).
    file: PathBuf,
    #[command(flatten)]
    common: Common,
}

fn name_of(path: &Path) -> String {
    path.display().to_string()
}

fn feed<S: LineSink>(sink: &mut S, path: &Path) -> Result<(), UserError> {
    let file = std::fs::File::open(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))?;
    feed_reader(sink, &name_of(path), std::io::BufReader::new(file)).map_err(user)
}

fn user(e: ImportError) -> UserError {
    UserError(e.to_string())
}

fn read_f06(path: &Path) -> Result<F06, UserError> {
    let mut r = F06Reader::new(&name_of(path));
    feed(&mut r, path)?;
    r.finish().map_err(user)
}

fn read_pch(path: &Path) -> Result<Punch, UserError> {
    let mut r = PunchReader::new(&name_of(path));
    feed(&mut r, path)?;
    r.finish().map_err(user)
}

fn read_bdf(path: &Path) -> Result<BulkData, UserError> {
    let mut r = BulkReader::new(&name_of(path));
    feed(&mut r, path)?;
    r.finish().map_err(user)
}

/// Read a universal file (also for `rate-signal`).
pub fn read_uff(path: &Path) -> Result<Uff, UserError> {
    let mut r = UffReader::new(&name_of(path));
    feed(&mut r, path)?;
    r.finish().map_err(user)
}

fn read_any(path: &Path) -> Result<FileContent, UserError> {
    let format = Format::of_name(&name_of(path)).ok_or_else(|| {
        UserError(format!(
            "{}: unknown format (by extension: .f06, .pch, .bdf/.dat/.nas, .unv/.uff)",
            path.display()
        ))
    })?;
    Ok(match format {
        Format::F06 => FileContent::F06(Box::new(read_f06(path)?)),
        Format::Punch => FileContent::Punch(Box::new(read_pch(path)?)),
        Format::Bulk => FileContent::Bulk(Box::new(read_bdf(path)?)),
        Format::Uff => FileContent::Uff(Box::new(read_uff(path)?)),
    })
}

/// `uam-comfort inspect FILE... [--json]`.
pub fn inspect_cmd(args: &InspectArgs) -> Result<String, UserError> {
    let contents: Vec<FileContent> = args
        .files
        .iter()
        .map(|p| read_any(p))
        .collect::<Result<_, _>>()?;
    let inv = inventory(&contents).map_err(user)?;
    let formats: Vec<&str> = args
        .files
        .iter()
        .filter_map(|p| Format::of_name(&name_of(p)).map(Format::name))
        .collect();
    if args.json {
        let mut o = serde_json::Map::new();
        o.insert(
            "files".into(),
            json!(
                args.files
                    .iter()
                    .zip(&formats)
                    .map(|(p, f)| json!({"file": name_of(p), "format": f}))
                    .collect::<Vec<_>>()
            ),
        );
        o.insert("grids".into(), json!(inv.grids));
        o.insert(
            "modes".into(),
            json!(inv.modes.iter().map(|m| json!({"mode": m.mode, "frequency_hz": m.freq_hz, "generalized_mass": m.generalized_mass})).collect::<Vec<_>>()),
        );
        if inv.roots_without_vectors > 0 {
            o.insert(
                "roots_without_vectors".into(),
                json!(inv.roots_without_vectors),
            );
        }
        if let Some((m, source)) = &inv.mass {
            o.insert("mass_kg".into(), json!(m.mass_kg));
            o.insert("cg_m".into(), json!(m.cg_m));
            o.insert("inertia_kg_m2".into(), json!(m.inertia_kg_m2));
            o.insert("mass_source".into(), json!(source));
        }
        if !inv.functions.is_empty() {
            o.insert(
                "functions".into(),
                json!(
                    inv.functions
                        .iter()
                        .map(|(d, t, n)| json!({"description": d, "function_type": t, "points": n}))
                        .collect::<Vec<_>>()
                ),
            );
        }
        return serde_json::to_string_pretty(&o).map_err(UserError::from);
    }
    let mut out = format!(
        "files: {}\ngrids: {}\nmodes: {}",
        formats.join(", "),
        inv.grids,
        inv.modes.len()
    );
    if inv.roots_without_vectors > 0 {
        out += &format!(" (+{} roots without vectors)", inv.roots_without_vectors);
    }
    for m in &inv.modes {
        out += &format!(
            "\n  mode {:>4}  {:>12.6} Hz  generalized mass {}",
            m.mode,
            m.freq_hz,
            m.generalized_mass
                .map_or_else(|| "-".to_owned(), |g| format!("{g:.6e}"))
        );
    }
    if let Some((m, source)) = &inv.mass {
        out += &format!(
            "\nmass: {:.6e} kg, cg {:?} m ({source})\ninertia about the cg, kg m²: {:?}",
            m.mass_kg, m.cg_m, m.inertia_kg_m2
        );
    }
    for (d, t, n) in &inv.functions {
        out += &format!("\nfunction (type {t}, {n} points): {d}");
    }
    Ok(out)
}

fn numbers(flag: &str, s: &str, n: usize) -> Result<Vec<f64>, UserError> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            UserError(format!(
                "{flag}: expected {n} comma-separated numbers, got '{s}'"
            ))
        })?;
    if v.len() != n
        || v.iter()
            .any(|x| !x.is_finite() || x.abs() > options::MAX_MAGNITUDE)
    {
        return Err(UserError(format!(
            "{flag}: expected {n} finite comma-separated numbers, got '{s}'"
        )));
    }
    Ok(v)
}

fn request(c: &Common) -> Result<Request, UserError> {
    let nodes = c
        .nodes
        .iter()
        .map(|s| {
            let (name, id) = s
                .split_once('=')
                .ok_or_else(|| UserError(format!("--node {s}: expected NAME=GRID")))?;
            let id = id
                .trim()
                .parse()
                .map_err(|_| UserError(format!("--node {s}: '{id}' is not a grid number")))?;
            Ok(NodeRequest {
                name: name.trim().to_owned(),
                id,
            })
        })
        .collect::<Result<Vec<_>, UserError>>()?;
    let mass = match (c.mass_kg, &c.cg_m, &c.inertia_kg_m2) {
        (None, None, None) => None,
        (Some(m), Some(cg), Some(i)) => {
            let m = options::positive("--mass-kg", m)?;
            let cg = numbers("--cg-m", cg, 3)?;
            let i = numbers("--inertia-kg-m2", i, 6)?;
            Some(MassProperties {
                mass_kg: m,
                cg_m: [cg[0], cg[1], cg[2]],
                inertia_kg_m2: [[i[0], i[3], i[4]], [i[3], i[1], i[5]], [i[4], i[5], i[2]]],
            })
        }
        _ => {
            return Err(UserError(
                "--mass-kg, --cg-m and --inertia-kg-m2 go together".into(),
            ));
        }
    };
    Ok(Request {
        name: c.name.trim().to_owned(),
        nodes,
        mass,
    })
}

fn print(imported: &Imported, json: bool) -> Result<String, UserError> {
    for n in &imported.notes {
        crate::scenario::warn(format!("note: {n}"));
    }
    if json {
        return serde_json::to_string_pretty(&imported.entry).map_err(UserError::from);
    }
    let uam_comfort::model::ComponentSpec::Modal(m) = &imported.entry.model else {
        return Err(UserError("internal: not a modal component".into()));
    };
    let source = match imported.mass_source {
        MassSource::Given => "the command line".to_owned(),
        MassSource::WeightGenerator => "the grid point weight generator".to_owned(),
        MassSource::RigidModes(r) => format!("the rigid-body modes (fit residual {r:.1e})"),
        MassSource::None => "none (constrained model)".to_owned(),
    };
    Ok(format!(
        "component '{}': modal, {} nodes, {} elastic modes ({:.4} to {:.4} Hz), rigid-body modes {:?} replaced by mass {:.6e} kg from {source}\n(add --json for the component entry)",
        imported.entry.name,
        m.nodes.len(),
        m.modes.len(),
        m.modes.first().map_or(0.0, |x| x.freq_hz),
        m.modes.last().map_or(0.0, |x| x.freq_hz),
        imported.rigid_modes,
        m.mass_kg
    ))
}

/// `uam-comfort import nastran|uff …`.
pub fn import_cmd(args: &ImportArgs) -> Result<String, UserError> {
    match &args.command {
        ImportCommand::Nastran(a) => {
            let req = request(&a.common)?;
            let f06 = read_f06(&a.f06)?;
            let pch = a.pch.as_deref().map(read_pch).transpose()?;
            let bdf = a.bdf.as_deref().map(read_bdf).transpose()?;
            let imported = from_nastran(&f06, pch.as_ref(), bdf.as_ref(), &req).map_err(user)?;
            print(&imported, a.common.json)
        }
        ImportCommand::Uff(a) => {
            let req = request(&a.common)?;
            let uff = read_uff(&a.file)?;
            let imported = from_uff(&uff, &req).map_err(user)?;
            print(&imported, a.common.json)
        }
        ImportCommand::Matrices(a) => crate::import_matrices::import_matrices(a),
    }
}
