//! Structural dynamics core: components, Craig-Bampton reduction, assembly, state space, modes and
//! frequency response. Headless (no UI, GPU or web dependency).
//!
//! Frame: right-handed, x forward, y left, z up (the ISO 2631-1 basicentric axes of a seated
//! occupant: x back-to-chest, y right-to-left, z buttocks-to-head). SI units throughout.

pub mod system;

pub use system::{BaseExcitation, CoordLabel, NodeRecovery, SecondOrderSystem};
pub mod frf;
pub mod linalg_complex;
pub mod modes;
pub mod state_space;
pub mod synthetic;
