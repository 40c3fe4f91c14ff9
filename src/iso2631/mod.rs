//! ISO 2631-1:1997 evaluation of whole-body vibration: frequency weightings (Annex A, with the
//! ISO 8041 parameters), metrics and the comfort scale.
//!
//! Headless: no UI, GPU or web dependency, so it runs the same natively, in tests and in WASM.

pub mod weighting;

pub use weighting::Weighting;
