//! The large benchmark vehicle of the "live at any size" budgets: the paper's UAM with four
//! occupants ([`PaperOptions::passengers`]), its airframe refined to 8 beam elements per stick
//! segment with 200 elastic modes exported ([`bo105::airframe_refined`]), and each wing at 20
//! elements per segment with 30 Craig-Bampton fixed-interface modes kept. It is generated, not
//! shipped: `cargo run --release --no-default-features --example benchmark_vehicle -- FILE`
//! writes it (0.53 MB of JSON; 290 coordinates, 576 states).
//!
//! It is a size benchmark, not a physical model: the higher airframe modes of a 246-DOF stick
//! (up to 57 kHz) are discretisation artefacts, and a real airframe would be cut off at its
//! analysis band. More stick elements are refused by [`bo105::free_modes`] (the dense free-free
//! solve mixes rigid-body motion into the first elastic mode from 10 elements per segment on).
//! Measured: `docs/performance.md`, "The large benchmark vehicle".

use super::bo105::{self, Refinement};
use super::{PaperOptions, PresetError, paper_vehicle};
use crate::model::components::ReductionSpec;
use crate::model::{ComponentSpec, VehicleSpec};

/// Beam elements per airframe stick segment (5 segments: 41 nodes, 246 DOFs). More are refused:
/// at 10 per segment the dense free-free solve mixes rigid-body motion into the first elastic
/// mode (cosine 1.6e-5, [`bo105::free_modes`]).
pub const AIRFRAME_ELEMENTS_PER_SEGMENT: usize = 8;
/// Elastic airframe modes exported.
pub const AIRFRAME_ELASTIC_MODES: usize = 200;
/// Beam elements per wing segment.
pub const WING_ELEMENTS_PER_SEGMENT: usize = 20;
/// Fixed-interface modes kept per wing.
pub const WING_MODES: usize = 30;

/// The benchmark vehicle.
pub fn large_vehicle() -> Result<VehicleSpec, PresetError> {
    let opts = PaperOptions {
        passengers: true,
        ..PaperOptions::default()
    };
    let mut spec = paper_vehicle(
        "Benchmark: the paper UAM with four occupants, a 200-mode airframe and 30-mode wings",
        opts,
    )?;
    let airframe = bo105::airframe_refined(
        opts.first_bending_hz,
        Refinement {
            elements_per_segment: AIRFRAME_ELEMENTS_PER_SEGMENT,
            n_elastic: AIRFRAME_ELASTIC_MODES,
        },
    )?;
    let mut modal = airframe.modal;
    // Mass-normalised shapes (generalised mass 1 kg m², as a NASTRAN run gives them): the
    // preset's unit-largest-translation scaling gives the higher modes, which barely move the
    // eleven exported nodes, generalised masses above the validator's plausible 1e7 kg.
    for mode in &mut modal.modes {
        let scale = 1.0 / mode.modal_mass_kg.sqrt();
        for v in mode.shape.values_mut() {
            v.iter_mut().for_each(|x| *x *= scale);
        }
        mode.modal_mass_kg = 1.0;
    }
    for c in &mut spec.components {
        match &mut c.model {
            ComponentSpec::Modal(m) if c.name == "airframe" => *m = modal.clone(),
            ComponentSpec::Beam(b) => {
                b.elements_per_segment = WING_ELEMENTS_PER_SEGMENT;
                if let ReductionSpec::CraigBampton { modes, .. } = &mut b.reduction {
                    *modes = Some(WING_MODES);
                }
            }
            _ => {}
        }
    }
    Ok(spec)
}
