//! Seat pad vs floor at the seat attachment (paper Fig. 8) and the SEAT value.
//!
//! Both vertical (z) accelerations are for all engines in phase, weighted with Wk. The SEAT value
//! (ISO 10326-1) is `SEAT = a_w(seat surface) / a_w(floor)`, both Wk-weighted, for the flight's
//! excitation: a single line at the nominal engine frequency, where the weighting cancels and
//! `SEAT = |A_seat,z(f₀)| / |A_floor,z(f₀)|`.

use super::flight::FlightCondition;
use super::{AnalysesError, engine_frf};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::state_space::NodeRef;
use crate::iso2631::Weighting;
use serde::{Deserialize, Serialize};

/// Seat pad vs floor, z axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatVsFloor {
    /// The flight condition.
    pub flight: FlightCondition,
    /// Frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Seat-pad z, peak, unweighted, m/s².
    pub seat_accel_z_m_s2: Vec<f64>,
    /// Floor z at the seat attachment, peak, unweighted, m/s².
    pub floor_accel_z_m_s2: Vec<f64>,
    /// Seat-pad z, peak, Wk-weighted, m/s².
    pub seat_weighted_z_m_s2: Vec<f64>,
    /// Floor z, peak, Wk-weighted, m/s².
    pub floor_weighted_z_m_s2: Vec<f64>,
    /// Frequency of the SEAT evaluation, Hz.
    pub nominal_frequency_hz: f64,
    /// SEAT value at the nominal frequency (dimensionless).
    pub seat_value: f64,
}

/// Seat pad vs floor over `freqs_hz` and the SEAT value at `nominal_hz`.
pub fn seat_vs_floor(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    flight: &FlightCondition,
    freqs_hz: &[f64],
    nominal_hz: f64,
) -> Result<SeatVsFloor, AnalysesError> {
    if !(nominal_hz.is_finite() && nominal_hz > 0.0) {
        return Err(AnalysesError::InvalidParameter(format!(
            "nominal frequency must be finite and > 0 Hz, got {nominal_hz}"
        )));
    }
    let mut grid = freqs_hz.to_vec();
    grid.push(nominal_hz);
    let frf = engine_frf(sys, engines, flight, &grid)?;
    let t = flight.thrust_amplitude_n;
    let n = freqs_hz.len();
    let seat: Vec<f64> = (0..n).map(|k| (frf.all[k][2] * t).norm()).collect();
    let floor: Vec<f64> = (0..n).map(|k| (frf.all[k][3] * t).norm()).collect();
    let w: Vec<f64> = freqs_hz
        .iter()
        .map(|&f| Weighting::Wk.magnitude(f))
        .collect();
    let seat_w = seat.iter().zip(&w).map(|(a, w)| a * w).collect();
    let floor_w = floor.iter().zip(&w).map(|(a, w)| a * w).collect();
    let w0 = Weighting::Wk.magnitude(nominal_hz);
    let seat0 = w0 * frf.all[n][2].norm();
    let floor0 = w0 * frf.all[n][3].norm();
    let seat_value = if floor0 > 0.0 {
        seat0 / floor0
    } else {
        f64::NAN
    };
    Ok(SeatVsFloor {
        flight: flight.clone(),
        frequencies_hz: freqs_hz.to_vec(),
        seat_accel_z_m_s2: seat,
        floor_accel_z_m_s2: floor,
        seat_weighted_z_m_s2: seat_w,
        floor_weighted_z_m_s2: floor_w,
        nominal_frequency_hz: nominal_hz,
        seat_value,
    })
}
