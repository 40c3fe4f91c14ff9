//! The paper's Results-section studies on an assembled vehicle (headless).
//!
//! - [`flight`]: flight conditions (thrust incidence, amplitude) and the engine inputs;
//! - [`seat_response`]: seat-pad response to all engines in phase (Figs. 7, 9, 10);
//! - [`seat_vs_floor`]: seat pad vs floor at the seat attachment, and the SEAT value (Fig. 8);
//! - [`desync`]: one engine detuned by ±δ about the nominal speed (Figs. 11, 12);
//! - [`report`]: the comfort report of a scenario's operation, and the spectra of the app's views.
//!
//! Beyond the paper: [`speed_sweep`] (comfort vs rotor speed, Campbell-like), [`phases`] (relative
//! engine phases), [`harmonics`] (N_b/rev blade passage), [`seat_map`] (seat locations),
//! [`loads`] (1P loads from the flight condition).
//!
//! All responses are steady-state sinusoidal: complex peak accelerations (m/s²) per newton of
//! thrust amplitude, scaled by the flight's thrust amplitude.

pub mod desync;
pub mod flight;
pub mod harmonics;
pub mod loads;
pub mod phases;
pub mod report;
pub mod seat_map;
pub mod seat_response;
pub mod seat_vs_floor;
pub mod speed_sweep;

use crate::dynamics::SecondOrderSystem;
use crate::dynamics::assembly::AssemblyError;
use crate::dynamics::frf::frf_fast;
use crate::dynamics::state_space::{AnalysisError, Axis, NodeRef, Output, build_state_space};
use crate::iso2631::beating::BeatingError;
use crate::iso2631::evaluation::EvaluationError;
use crate::iso2631::metrics::MetricsError;
use num_complex::Complex64;

use flight::{FlightCondition, all_engines_input, engine_inputs};

/// Component and node of the seat-pad (seat surface) output.
pub const SEAT_PAD: (&str, &str) = ("pilot", "seat_pad");
/// Component and node of the floor at the seat attachment.
pub const FLOOR: (&str, &str) = ("pilot", "floor");

/// Errors of the analyses.
#[derive(Debug, thiserror::Error)]
pub enum AnalysesError {
    /// The scenario could not be assembled.
    #[error(transparent)]
    Assembly(#[from] AssemblyError),
    /// State space, modes or FRF failed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// ISO 2631 evaluation failed.
    #[error(transparent)]
    Evaluation(#[from] EvaluationError),
    /// Time synthesis failed.
    #[error(transparent)]
    Beating(#[from] BeatingError),
    /// Time-domain metrics failed.
    #[error(transparent)]
    Metrics(#[from] MetricsError),
    /// The scenario declares no engine force inputs (`<component>/<node>/fx`).
    #[error("the scenario has no engine inputs ('<component>/<node>/fx')")]
    NoEngines,
    /// A node the analysis needs is missing.
    #[error("the scenario has no node '{0}' (needed by the analysis)")]
    MissingNode(String),
    /// A parameter is out of range.
    #[error("invalid parameter: {0}")]
    InvalidParameter(String),
}

/// Response outputs, in this order: seat pad x, y, z, floor z.
pub const N_OUTPUTS: usize = 4;

/// Complex acceleration per newton of thrust amplitude at each frequency, per engine and for all
/// engines in phase. Output order: seat pad x, y, z, floor z (m/s² per N).
#[derive(Clone, Debug)]
pub struct EngineFrf {
    /// Frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Engine names `"<component>/<node>"`.
    pub engines: Vec<String>,
    /// `per_engine[e][k][o]`: engine `e` alone, frequency `k`, output `o`.
    pub per_engine: Vec<Vec<[Complex64; N_OUTPUTS]>>,
    /// `all[k][o]`: all engines in phase (the sum input).
    pub all: Vec<[Complex64; N_OUTPUTS]>,
}

fn has_node(sys: &SecondOrderSystem, (component, node): (&str, &str)) -> bool {
    sys.nodes
        .iter()
        .any(|n| n.component == component && n.node == node)
}

/// The seat-pad / floor outputs of the analyses.
pub fn response_outputs(sys: &SecondOrderSystem) -> Result<Vec<Output>, AnalysesError> {
    for n in [SEAT_PAD, FLOOR] {
        if !has_node(sys, n) {
            return Err(AnalysesError::MissingNode(format!("{}/{}", n.0, n.1)));
        }
    }
    Ok(vec![
        Output::acceleration(SEAT_PAD.0, SEAT_PAD.1, Axis::X),
        Output::acceleration(SEAT_PAD.0, SEAT_PAD.1, Axis::Y),
        Output::acceleration(SEAT_PAD.0, SEAT_PAD.1, Axis::Z),
        Output::acceleration(FLOOR.0, FLOOR.1, Axis::Z),
    ])
}

/// FRF from each engine's thrust (at the flight's incidence, per newton) and from all engines in
/// phase to the seat-pad and floor accelerations.
pub fn engine_frf(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    flight: &FlightCondition,
    freqs_hz: &[f64],
) -> Result<EngineFrf, AnalysesError> {
    if engines.is_empty() {
        return Err(AnalysesError::NoEngines);
    }
    for e in engines {
        if !has_node(sys, (&e.component, &e.node)) {
            return Err(AnalysesError::MissingNode(format!(
                "{}/{}",
                e.component, e.node
            )));
        }
    }
    let mut inputs = engine_inputs(engines, flight);
    inputs.push(all_engines_input(engines, flight));
    let outputs = response_outputs(sys)?;
    let ss = build_state_space(sys, &inputs, &outputs)?;
    let (frf, _) = frf_fast(&ss, freqs_hz)?;
    let n_e = engines.len();
    let row = |k: usize, i: usize| -> [Complex64; N_OUTPUTS] {
        std::array::from_fn(|o| frf.get(k, o, i))
    };
    let per_engine = (0..n_e)
        .map(|e| (0..freqs_hz.len()).map(|k| row(k, e)).collect())
        .collect();
    let all = (0..freqs_hz.len()).map(|k| row(k, n_e)).collect();
    Ok(EngineFrf {
        frequencies_hz: freqs_hz.to_vec(),
        engines: engines
            .iter()
            .map(|e| format!("{}/{}", e.component, e.node))
            .collect(),
        per_engine,
        all,
    })
}
