//! Import of models and measurements written by other programs: NASTRAN normal-modes results
//! (print file `.f06`, punch file `.pch`, bulk data `.bdf`) and universal files (`.unv`/`.uff`),
//! turned into the scenario's free-free modal component ([`crate::model::components::ModalSpec`]).
//!
//! Readers are line-by-line state machines ([`lines::LineSink`]): they take one line at a time,
//! so a file is read from a `&str` (the browser) or streamed from a [`std::io::BufRead`] (the CLI)
//! without holding it; what they keep is bounded ([`crate::model::budget`]: `MAX_IMPORT_*`).
//! Every error names the file, the line and the field ([`ImportError`]).
//!
//! The formats' own documentation is cited in each reader and in `docs/import.md`.

pub mod component;
pub mod error;
pub mod inspect;
pub mod lines;
pub mod matrix_component;
pub mod matrix_files;
pub mod nastran;
pub mod rigid;
pub mod uff;

pub use error::ImportError;

use crate::model::components::Mat3;

/// Rigid-body mass properties of a structure.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProperties {
    /// Total mass (translational), kg.
    pub mass_kg: f64,
    /// Centre of gravity, m.
    pub cg_m: [f64; 3],
    /// Inertia tensor about the CG, positive-products convention `I = ∫ (|r|² 1 − r rᵀ) dm`,
    /// kg m² (the scenario's convention).
    pub inertia_kg_m2: Mat3,
}

/// One mode of a results file, as a table lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeSummary {
    /// Mode number in the file.
    pub mode: u32,
    /// Natural frequency, Hz.
    pub freq_hz: f64,
    /// Generalised (modal) mass `φᵀ M φ` of the shape as written, kg (None: the file has none).
    pub generalized_mass: Option<f64>,
}
