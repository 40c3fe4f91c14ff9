//! Structural dynamics core: components, Craig-Bampton reduction, assembly, state space, modes and
//! frequency response. Headless (no UI, GPU or web dependency).
//!
//! Frame: right-handed, x forward, y left, z up (the ISO 2631-1 basicentric axes of a seated
//! occupant: x back-to-chest, y right-to-left, z buttocks-to-head). SI units throughout.
//! Nodal DOFs are ordered `[ux, uy, uz, rx, ry, rz]` (m, rad) in that frame.
//!
//! Pipeline: component specs ([`crate::model`]) → physical models ([`beam`], [`lumped`],
//! [`occupant`], [`modal`]) → per-component reduction ([`craig_bampton`]) → [`assembly`] into a
//! [`SecondOrderSystem`] (the contract with the state-space, modes and FRF stages). Nodes are
//! referred to as `"<component>/<node>"`; mass parts are `"<component>"` for beams and modal
//! models, `"<component>/<label>"` for beam point masses and lumped masses (e.g. "pilot/head").
//! Vertical seat/occupant models move rigidly with their floor attachment in x, y and the
//! rotations (their mass is carried there exactly) and dynamically in z.

pub mod assembly;
pub mod beam;
pub mod component;
pub mod craig_bampton;
pub mod diagnostics;
pub mod fe;
pub mod lanczos;
pub mod lattice;
pub mod linalg;
pub mod lumped;
pub mod modal;
pub mod occupant;
pub mod system;

pub use system::{BaseExcitation, CoordLabel, NodeRecovery, PartMass, SecondOrderSystem};
pub mod adaptive_grid;
pub mod complex_modes;
pub mod expm;
pub mod frf;
pub mod linalg_complex;
pub mod modal_coordinates;
pub mod modes;
pub mod node_motion;
pub(crate) mod refinement;
pub mod signals;
pub mod sparse;
pub mod sparse_cb;
pub mod state_space;
pub mod superelement;
pub mod symmetry;
pub mod synthetic;
pub mod time_response;
