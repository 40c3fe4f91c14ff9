//! What a set of imported files holds: grids, modes, mass properties ([`Inventory`]), for
//! `uam-comfort inspect` and the app's import dialog. Files read together are combined: grid IDs
//! are united, the modes come from the print file's table when there is one (else the punch
//! file's eigenvalues, else the universal file's modes), the mass properties from the weight
//! generator (else a universal file's mass-normalised rigid-body modes).

use std::collections::BTreeSet;

use super::component::{RIGID_BELOW_HZ, rigid_mass_of_uff, weight_generator_properties, wtmass};
use super::nastran::bdf::BulkData;
use super::nastran::f06::F06;
use super::nastran::pch::Punch;
use super::uff::Uff;
use super::{ImportError, MassProperties, ModeSummary};

/// A file's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// NASTRAN print file.
    F06,
    /// NASTRAN punch file.
    Punch,
    /// NASTRAN bulk data.
    Bulk,
    /// Universal file.
    Uff,
}

impl Format {
    /// The format of a file name by its extension (`.f06`; `.pch`, `.punch`; `.bdf`, `.dat`,
    /// `.nas`, `.blk`, `.bulk`; `.unv`, `.uff`).
    pub fn of_name(name: &str) -> Option<Self> {
        let ext = name.rsplit('.').next()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "f06" => Self::F06,
            "pch" | "punch" => Self::Punch,
            "bdf" | "dat" | "nas" | "blk" | "bulk" => Self::Bulk,
            "unv" | "uff" => Self::Uff,
            _ => return None,
        })
    }

    /// Short name.
    pub fn name(self) -> &'static str {
        match self {
            Self::F06 => "nastran-f06",
            Self::Punch => "nastran-punch",
            Self::Bulk => "nastran-bulk",
            Self::Uff => "universal-file",
        }
    }
}

/// One file read.
#[derive(Clone, Debug, PartialEq)]
pub enum FileContent {
    /// Print file.
    F06(Box<F06>),
    /// Punch file.
    Punch(Box<Punch>),
    /// Bulk data.
    Bulk(Box<BulkData>),
    /// Universal file.
    Uff(Box<Uff>),
}

/// What the files hold together.
#[derive(Clone, Debug, PartialEq)]
pub struct Inventory {
    /// Distinct grid (node) IDs.
    pub grids: usize,
    /// Modes with data (a print file's roots without vectors are left out and counted).
    pub modes: Vec<ModeSummary>,
    /// Roots of an eigenvalue table without a vector.
    pub roots_without_vectors: usize,
    /// Mass properties, if given or derivable, with their source.
    pub mass: Option<(MassProperties, &'static str)>,
    /// Measured functions (universal file dataset 58): (description, function type, points).
    pub functions: Vec<(String, i64, usize)>,
}

/// Combine the files' content.
pub fn inventory(files: &[FileContent]) -> Result<Inventory, ImportError> {
    let mut grids = BTreeSet::new();
    let mut geometry: Option<&BulkData> = None;
    for f in files {
        match f {
            FileContent::F06(x) => {
                grids.extend(x.vector_grids.iter().copied());
                if let Some(e) = &x.echo {
                    grids.extend(e.grids.keys().copied());
                    geometry = geometry.or(Some(e));
                }
            }
            FileContent::Punch(x) => grids.extend(x.grids.iter().copied()),
            FileContent::Bulk(x) => {
                grids.extend(x.grids.keys().copied());
                geometry = Some(x);
            }
            FileContent::Uff(x) => grids.extend(x.nodes.keys().copied()),
        }
    }
    let f06 = files.iter().find_map(|f| {
        if let FileContent::F06(x) = f {
            Some(x)
        } else {
            None
        }
    });
    let pch = files.iter().find_map(|f| {
        if let FileContent::Punch(x) = f {
            Some(x)
        } else {
            None
        }
    });
    let uff = files.iter().find_map(|f| {
        if let FileContent::Uff(x) = f {
            Some(x)
        } else {
            None
        }
    });
    let mut inv = Inventory {
        grids: grids.len(),
        modes: Vec::new(),
        roots_without_vectors: 0,
        mass: None,
        functions: Vec::new(),
    };
    if let Some(f) = f06 {
        for r in &f.eigenvalues {
            if r.generalized_mass == 0.0 {
                inv.roots_without_vectors += 1;
            } else {
                inv.modes.push(ModeSummary {
                    mode: r.mode,
                    freq_hz: r.freq_hz,
                    generalized_mass: Some(r.generalized_mass),
                });
            }
        }
        if let Some(w) = &f.weight {
            let reference = match (w.reference_grid, geometry) {
                (0, _) => Some([0.0; 3]),
                (g, Some(b)) => b.basic_position(g).ok(),
                _ => None,
            };
            let bulk = files.iter().find_map(|x| match x {
                FileContent::Bulk(b) => Some(b.as_ref()),
                _ => None,
            });
            if let Some(r) = reference {
                inv.mass = Some((
                    weight_generator_properties(&f.file, w, r, wtmass(Some(f), bulk)?)?,
                    "grid point weight generator",
                ));
            }
        }
    } else if let Some(p) = pch {
        for m in &p.modes {
            let f_hz = m.eigenvalue.abs().sqrt() / (2.0 * std::f64::consts::PI);
            inv.modes.push(ModeSummary {
                mode: m.mode,
                freq_hz: f_hz,
                generalized_mass: None,
            });
        }
    }
    if let Some(u) = uff {
        if inv.modes.is_empty() {
            for m in &u.modes {
                inv.modes.push(ModeSummary {
                    mode: m.mode,
                    freq_hz: m.freq_hz,
                    generalized_mass: Some(m.modal_mass),
                });
            }
        }
        if inv.mass.is_none()
            && u.modes
                .iter()
                .filter(|m| m.freq_hz < RIGID_BELOW_HZ)
                .count()
                == 6
            && let Some((p, _)) = rigid_mass_of_uff(u)?
        {
            inv.mass = Some((p, "mass-normalised rigid-body modes, (Q Qᵀ)⁻¹"));
        }
        inv.functions = u
            .functions
            .iter()
            .map(|f| {
                (
                    f.id1.clone(),
                    f.func_type,
                    f.x.as_ref()
                        .map_or_else(|| f.y.len() / if f.is_complex() { 2 } else { 1 }, Vec::len),
                )
            })
            .collect();
    }
    Ok(inv)
}
