//! Seat-pad response to all engines in phase (paper Figs. 7, 9 and, for two conditions, 10).
//!
//! At each frequency f of the grid the seat-pad acceleration is the single line
//! `A_i(f) = T · H_i(f)` (peak, m/s², axis i = x, y, z), with `H_i` the FRF from the all-engines
//! unit thrust. Its weighted peak is `|W_i(f)| |A_i(f)|` (x, y: Wd; z: Wk) and the comfort value of
//! that line (ISO 2631-1 Eq. 6, seat-surface comfort factors k = 1, 1, 1) is
//! `a_v(f) = [Σ_i (k_i |W_i(f)| |A_i(f)| / √2)²]^½` (RMS).

use super::flight::FlightCondition;
use super::{AnalysesError, EngineFrf, engine_frf};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::modes::{ModalAnalysis, ModeOptions, modal_analysis};
use crate::dynamics::state_space::NodeRef;
use crate::iso2631::evaluation::{
    AxisFactors, Location, Purpose, SpectralLine, vector_sum, weighted_rms,
};
use serde::{Deserialize, Serialize};

/// An elastic mode of the coupled vehicle, to mark a response peak.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CoupledMode {
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Label from the energy shares, e.g. "pilot (pelvis)".
    pub label: String,
}

/// Seat-pad response of one flight condition over a frequency grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatResponse {
    /// The flight condition.
    pub flight: FlightCondition,
    /// Frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Unweighted peak acceleration |A_i| per axis x, y, z, m/s².
    pub accel_m_s2: [Vec<f64>; 3],
    /// Weighted peak acceleration |W_i| |A_i| per axis x, y, z, m/s².
    pub weighted_m_s2: [Vec<f64>; 3],
    /// Comfort value a_v of the single line at each frequency (RMS, Eq. 6), m/s².
    pub a_v_m_s2: Vec<f64>,
    /// Elastic coupled modes within the grid's range.
    pub modes: Vec<CoupledMode>,
}

/// Seat-surface comfort factors (Wd, Wd, Wk; k = 1, 1, 1).
pub fn seat_comfort_factors() -> Result<AxisFactors, AnalysesError> {
    Ok(AxisFactors::new(Location::SeatSurface, Purpose::Comfort)?)
}

/// Elastic modes of the coupled system (frequency and label).
pub fn coupled_modes(sys: &SecondOrderSystem) -> Result<Vec<CoupledMode>, AnalysesError> {
    let options = ModeOptions {
        expected_rigid_body_modes: sys.base.as_ref().map(|_| 0),
        ..ModeOptions::default()
    };
    Ok(elastic_modes(&modal_analysis(sys, &options)?))
}

/// The elastic modes (frequency and label) of a modal analysis already computed.
pub fn elastic_modes(analysis: &ModalAnalysis) -> Vec<CoupledMode> {
    analysis
        .modes
        .iter()
        .filter(|m| !m.rigid_body)
        .map(|m| CoupledMode {
            frequency_hz: m.frequency_hz,
            label: m.label.clone(),
        })
        .collect()
}

/// The seat-pad line of all engines in phase at grid point `k` (peak amplitudes, m/s²).
pub fn all_engines_line(frf: &EngineFrf, k: usize, thrust_n: f64) -> SpectralLine {
    SpectralLine {
        freq_hz: frf.frequencies_hz[k],
        amplitude: std::array::from_fn(|i| frf.all[k][i] * thrust_n),
    }
}

/// Seat-pad response of `flight` over `freqs_hz` (all engines in phase).
pub fn seat_response(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    flight: &FlightCondition,
    freqs_hz: &[f64],
) -> Result<SeatResponse, AnalysesError> {
    let frf = engine_frf(sys, engines, flight, freqs_hz)?;
    let factors = seat_comfort_factors()?;
    let n = freqs_hz.len();
    let mut accel: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut weighted: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut a_v = Vec::with_capacity(n);
    for (k, &f) in freqs_hz.iter().enumerate() {
        let line = all_engines_line(&frf, k, flight.thrust_amplitude_n);
        for i in 0..3 {
            let a = line.amplitude[i].norm();
            accel[i].push(a);
            weighted[i].push(factors.weighting[i].magnitude(f) * a);
        }
        let a_w = weighted_rms(&[line], &factors)?;
        a_v.push(vector_sum(&a_w, &factors.k));
    }
    let (lo, hi) = freqs_hz
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &f| {
            (lo.min(f), hi.max(f))
        });
    let modes = coupled_modes(sys)?
        .into_iter()
        .filter(|m| m.frequency_hz >= lo && m.frequency_hz <= hi)
        .collect();
    Ok(SeatResponse {
        flight: flight.clone(),
        frequencies_hz: freqs_hz.to_vec(),
        accel_m_s2: accel,
        weighted_m_s2: weighted,
        a_v_m_s2: a_v,
        modes,
    })
}

/// Fig. 10: the seat response of cruise and of transition (same thrust amplitude), in that order.
pub fn cruise_vs_transition(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    freqs_hz: &[f64],
) -> Result<[SeatResponse; 2], AnalysesError> {
    Ok([
        seat_response(sys, engines, &FlightCondition::cruise(), freqs_hz)?,
        seat_response(sys, engines, &FlightCondition::transition(), freqs_hz)?,
    ])
}
