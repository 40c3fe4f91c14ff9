//! The paper's Results-section studies on an assembled vehicle, generalised to any rotors, seats
//! and occupants (headless). Every study reads its loads from the scenario's one operation model
//! ([`crate::model::operation`]) through one factorised response ([`response::RotorResponse`]),
//! and rates every occupant unless told which one.
//!
//! - [`response`]: the occupants' response to the rotors' hub loads (one state space);
//! - [`report`]: the comfort report of a scenario's operation, and the spectra of the app's views;
//! - [`seat_response`]: seat-pad response with every turning rotor at f (Figs. 7, 9, 10);
//! - [`seat_vs_floor`]: seat pad vs floor at the seat attachment, and the SEAT value (Fig. 8);
//! - [`desync`]: one rotor detuned by ±δ (Figs. 11, 12).
//!
//! Beyond the paper: [`speed_sweep`] (comfort vs rotor speed, Campbell-like), [`phases`] (relative
//! rotor phases), [`harmonics`] (N_b/rev blade passage), [`seat_map`] (seat locations),
//! [`loads`] (1P loads from the flight condition), [`spectrum`] (the amplitude spectrum of a
//! measured record), [`operating`] (the loads of the operating deflection shape),
//! [`measured_frf`] (a measured FRF or transmissibility against the model's).
//!
//! All responses are steady-state sinusoidal: complex peak accelerations (m/s²).

pub mod calibration;
pub mod desync;
pub mod harmonics;
pub mod load_csv;
pub mod loads;
pub mod measured_frf;
pub mod operating;
pub mod phases;
pub mod random_response;
pub mod report;
pub mod response;
pub mod schedule;
pub mod seat_map;
pub mod seat_response;
pub mod seat_vs_floor;
pub mod spectrum;
pub mod speed_sweep;
pub mod transient;

use crate::dynamics::SecondOrderSystem;
use crate::dynamics::assembly::AssemblyError;
use crate::dynamics::state_space::AnalysisError;
use crate::iso2631::beating::BeatingError;
use crate::iso2631::evaluation::EvaluationError;
use crate::iso2631::metrics::MetricsError;
use crate::model::VehicleSpec;
use crate::model::operation::{Contact, FlightSpec, LoadLine, OperationSpec};

use report::OccupantReport;
use response::{RotorResponse, select_occupants};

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
    /// The operation has no rotor.
    #[error(
        "the scenario has no rotors (operation.rotors is empty and no '<component>/<node>/fx' input)"
    )]
    NoEngines,
    /// A node the analysis needs is missing.
    #[error("the scenario has no node '{0}' (needed by the analysis)")]
    MissingNode(String),
    /// A parameter is out of range.
    #[error("invalid parameter: {0}")]
    InvalidParameter(String),
    /// The scenario lacks what the analysis needs (a base for a floor acceleration, …).
    #[error("{0}")]
    ScenarioLacks(String),
}

impl AnalysesError {
    /// True for a failure of the program rather than of the input (see
    /// [`AnalysisError::is_internal`], [`AssemblyError::is_internal`]).
    pub fn is_internal(&self) -> bool {
        match self {
            AnalysesError::Assembly(e) => e.is_internal(),
            AnalysesError::Analysis(e) => e.is_internal(),
            _ => false,
        }
    }
}

/// A study's setting: the scenario, the operation it evaluates (the scenario's, or a variation of
/// it) and the response of the occupants it rates, factorised once.
pub struct Study<'a> {
    /// The scenario.
    pub spec: &'a VehicleSpec,
    /// The operation evaluated.
    pub op: OperationSpec,
    /// The occupants' response to the rotors.
    pub response: RotorResponse,
}

impl<'a> Study<'a> {
    /// The scenario's own operation, rating `occupant` (or every occupant).
    pub fn new(
        spec: &'a VehicleSpec,
        system: &SecondOrderSystem,
        occupant: Option<&str>,
    ) -> Result<Self, AnalysesError> {
        Self::with_operation(spec, system, spec.operation_or_default(), occupant)
    }

    /// A given operation (a study's variation of the scenario's), rating `occupant` (or all).
    pub fn with_operation(
        spec: &'a VehicleSpec,
        system: &SecondOrderSystem,
        op: OperationSpec,
        occupant: Option<&str>,
    ) -> Result<Self, AnalysesError> {
        let occupants = select_occupants(spec, occupant)?;
        let response = RotorResponse::new(system, &op, &occupants)?;
        Ok(Self { spec, op, response })
    }

    /// The index of flight condition `name` (`None`: the first).
    pub fn flight(&self, name: Option<&str>) -> Result<usize, AnalysesError> {
        flight_index(&self.op, name)
    }

    /// Flight condition `flight` (an index from [`Study::flight`]).
    pub fn flight_spec(&self, flight: usize) -> Result<FlightSpec, AnalysesError> {
        self.op.flights.get(flight).cloned().ok_or_else(|| {
            AnalysesError::InvalidParameter(format!(
                "no flight condition {flight} (the operation has {})",
                self.op.flights.len()
            ))
        })
    }

    /// The occupants' ratings under `lines` at the seat pad (no modes attached).
    pub fn rate(&self, lines: &[LoadLine]) -> Result<Vec<OccupantReport>, AnalysesError> {
        report::rate_lines(
            self.spec,
            &self.response,
            &self.op,
            lines,
            Contact::SeatPad,
            &[],
        )
    }
}

/// The index of flight condition `name` in `op` (`None`: the first), or an error listing them.
pub fn flight_index(op: &OperationSpec, name: Option<&str>) -> Result<usize, AnalysesError> {
    let Some(name) = name else {
        return if op.flights.is_empty() {
            Err(AnalysesError::InvalidParameter(
                "the operation has no flight condition".to_owned(),
            ))
        } else {
            Ok(0)
        };
    };
    op.flight_index(name).ok_or_else(|| {
        let names: Vec<&str> = op.flights.iter().map(|f| f.name.as_str()).collect();
        let hint = crate::model::validate::closest(name, &names)
            .map(|x| format!(" (did you mean '{x}'?)"))
            .unwrap_or_default();
        AnalysesError::InvalidParameter(format!(
            "no flight condition '{name}': the scenario has {}{hint}",
            names.join(", ")
        ))
    })
}

/// A positive finite parameter, or an error naming it.
pub(crate) fn check_positive(name: &str, v: f64) -> Result<(), AnalysesError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(AnalysesError::InvalidParameter(format!(
            "{name} must be finite and > 0, got {v}"
        )))
    }
}
