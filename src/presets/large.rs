//! The large benchmark vehicle: the paper's UAM at the size of an imported airframe, so that the
//! speed budgets for large models are measured on a fixed, reproducible scenario.
//!
//! It is the paper's vehicle with pilot, co-pilot and two rear passengers
//! ([`super::PaperOptions::passengers`]), with
//! - the BO105-like stick airframe discretised with [`AIRFRAME_ELEMENTS_PER_SEGMENT`] elements per
//!   segment and exported with [`AIRFRAME_ELASTIC_MODES`] elastic modes (the paper's: 3 and 4),
//! - XV-15 wings with [`WING_ELEMENTS_PER_SEGMENT`] elements per segment and
//!   [`WING_CB_MODES`] Craig-Bampton fixed-interface modes each (the paper's: 5 and 6).
//!
//! Nothing else changes, so its low modes converge to the paper vehicle's with passengers
//! (`tests/paper_presets.rs` checks the first elastic modes). It is not a preset of the app:
//! `cargo run --no-default-features --example generate_benchmark -- FILE` writes it.

use crate::model::components::ReductionSpec;
use crate::model::{ComponentSpec, VehicleSpec};

use super::bo105::{self, Refinement};
use super::{PaperOptions, PresetError, paper_vehicle};

/// Airframe stick elements per segment (5 segments; 6 DOFs per node: 306 DOFs).
pub const AIRFRAME_ELEMENTS_PER_SEGMENT: usize = 10;
/// Airframe elastic modes exported.
pub const AIRFRAME_ELASTIC_MODES: usize = 200;
/// Wing beam elements per segment.
pub const WING_ELEMENTS_PER_SEGMENT: usize = 20;
/// Craig-Bampton fixed-interface modes kept per wing.
pub const WING_CB_MODES: usize = 30;
/// Title written into the scenario.
pub const TITLE: &str = "Benchmark: paper UAM with a 200-mode airframe, 20-element wing segments \
with 30 Craig-Bampton modes each, four occupants";

/// The large benchmark vehicle (module docs).
pub fn vehicle() -> Result<VehicleSpec, PresetError> {
    let opts = PaperOptions {
        passengers: true,
        ..PaperOptions::default()
    };
    let mut spec = paper_vehicle(TITLE, opts)?;
    let refinement = Refinement {
        elements_per_segment: AIRFRAME_ELEMENTS_PER_SEGMENT,
        n_elastic: AIRFRAME_ELASTIC_MODES,
    };
    let airframe = bo105::airframe_refined(opts.first_bending_hz, refinement)?;
    for entry in &mut spec.components {
        match &mut entry.model {
            ComponentSpec::Modal(m) => *m = airframe.modal.clone(),
            ComponentSpec::Beam(b) => {
                b.elements_per_segment = WING_ELEMENTS_PER_SEGMENT;
                if let ReductionSpec::CraigBampton { modes, .. } = &mut b.reduction {
                    *modes = Some(WING_CB_MODES);
                }
            }
            _ => {}
        }
    }
    Ok(spec)
}
