//! ISO 2631-1:1997 evaluation of whole-body vibration: frequency weightings (Annex A, with the
//! ISO 8041 parameters), frequency- and time-domain metrics, comfort scales (Annex C and the
//! paper's three levels), health guidance (Annex B) and measured-signal input.
//!
//! One concept per module:
//!
//! - [`weighting`]: exact analog weightings `H(j2πf)`;
//! - [`evaluation`]: line spectra → a_w per axis, vector sum a_v, factors per contact location
//!   and purpose (comfort / health);
//! - [`comfort`]: Annex C reactions and the paper's levels;
//! - [`time_domain`]: FFT weighting of a record (offline reference);
//! - [`digital_filter`]: causal bilinear biquad cascades (streaming);
//! - [`metrics`]: a_w, running RMS / MTVV, VDV, crest factor, MSDV and the §6.3.3 flags;
//! - [`health`]: exposure scaling and the Annex B caution zone (guidance);
//! - [`beating`]: time histories of several lines (beating engines);
//! - [`signal_csv`]: CSV reader of measured accelerations;
//! - [`rating`]: a record in, a rating out.
//!
//! Headless: no UI, GPU or web dependency, so it runs the same natively, in tests and in WASM.
#![warn(missing_docs)]

pub mod beating;
pub mod comfort;
pub mod digital_filter;
pub mod evaluation;
pub mod health;
pub mod metrics;
pub mod rating;
pub mod signal_csv;
pub mod time_domain;
pub mod weighting;

pub use weighting::Weighting;
