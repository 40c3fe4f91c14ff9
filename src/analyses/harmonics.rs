//! N_b/rev blade-passage harmonics next to the 1P line (beyond the paper).
//!
//! A rotor of N_b identical blades turning at f passes to the hub, besides the 1P line of
//! dissimilar blades and imbalance (the paper's 160 N), loads at the blade-passage frequency
//! `N_b f` and its multiples (Johnson, *Helicopter Theory*, §10.1: only harmonics `p N_b` of the
//! rotating-frame blade loads reach the fixed frame). With all engines in phase the seat pad then
//! sees two lines, `A₁ = T₁ H(f)` and `A_b = T_b H(N_b f)`, which are at distinct frequencies and
//! so add in mean square over a long record:
//! `a_w,i² = (|W_i(f)| |A₁,i|)²/2 + (|W_i(N_b f)| |A_b,i|)²/2`, `a_v² = Σ_i k_i² a_w,i²`.
//!
//! The blade-passage amplitude `T_b` is an **input**: the paper gives none, and it depends on the
//! blades' aerodynamics (wake, inflow distortion) that the model does not contain.

use super::flight::FlightCondition;
use super::seat_response::{CoupledMode, coupled_modes, seat_comfort_factors};
use super::{AnalysesError, EngineFrf, engine_frf};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::state_space::NodeRef;
use crate::iso2631::comfort::PaperLevel;
use crate::iso2631::evaluation::{SpectralLine, vector_sum, weighted_rms};
use serde::{Deserialize, Serialize};

/// The comfort value of one seat-pad line (or a set of lines).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineComfort {
    /// Frequency of the line, Hz (for a set: the first).
    pub freq_hz: f64,
    /// Thrust amplitude per engine, N.
    pub thrust_amplitude_n: f64,
    /// Weighted RMS per axis x, y, z (Wd, Wd, Wk), m/s².
    pub a_w_m_s2: [f64; 3],
    /// Vector sum a_v (k = 1, 1, 1), m/s².
    pub a_v_m_s2: f64,
}

/// The seat-pad line of all engines in phase at grid index `k` of `frf`, for thrust `thrust_n`.
pub(crate) fn line_at(frf: &EngineFrf, k: usize, thrust_n: f64) -> SpectralLine {
    SpectralLine {
        freq_hz: frf.frequencies_hz[k],
        amplitude: std::array::from_fn(|i| frf.all[k][i] * thrust_n),
    }
}

/// a_w per axis and a_v of `lines` at the seat surface.
pub(crate) fn comfort_of(lines: &[SpectralLine]) -> Result<([f64; 3], f64), AnalysesError> {
    let factors = seat_comfort_factors()?;
    let a_w = weighted_rms(lines, &factors)?;
    Ok((a_w, vector_sum(&a_w, &factors.k)))
}

/// 1P and blade-passage response at one rotor speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BladePassage {
    /// The flight condition (its thrust amplitude is the 1P one).
    pub flight: FlightCondition,
    /// Rotor (1P) frequency, Hz.
    pub rotor_hz: f64,
    /// Blades per rotor N_b.
    pub blades: usize,
    /// The 1P line alone.
    pub one_p: LineComfort,
    /// The N_b/rev line alone (frequency N_b f, amplitude the given input).
    pub blade_passage: LineComfort,
    /// Both lines: weighted RMS per axis, m/s².
    pub total_a_w_m_s2: [f64; 3],
    /// Both lines: a_v, m/s².
    pub total_a_v_m_s2: f64,
    /// The paper's level of the total.
    pub total_paper_level: String,
    /// Elastic coupled modes up to 1.5 N_b f.
    pub modes: Vec<CoupledMode>,
}

pub(crate) fn check_positive(name: &str, v: f64) -> Result<(), AnalysesError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(AnalysesError::InvalidParameter(format!(
            "{name} must be finite and > 0, got {v}"
        )))
    }
}

/// The seat pad under the 1P line (the flight's thrust amplitude at `rotor_hz`) and the
/// blade-passage line (`blade_thrust_n` per engine at `blades × rotor_hz`), all engines in phase.
pub fn blade_passage(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    flight: &FlightCondition,
    rotor_hz: f64,
    blades: usize,
    blade_thrust_n: f64,
) -> Result<BladePassage, AnalysesError> {
    check_positive("rotor frequency (Hz)", rotor_hz)?;
    if !(2..=12).contains(&blades) {
        return Err(AnalysesError::InvalidParameter(format!(
            "blades per rotor must be in 2..=12, got {blades}"
        )));
    }
    if !(blade_thrust_n.is_finite() && blade_thrust_n >= 0.0) {
        return Err(AnalysesError::InvalidParameter(format!(
            "blade-passage thrust amplitude must be finite and >= 0 N, got {blade_thrust_n}"
        )));
    }
    let f_b = blades as f64 * rotor_hz;
    let frf = engine_frf(sys, engines, flight, &[rotor_hz, f_b])?;
    let l1 = line_at(&frf, 0, flight.thrust_amplitude_n);
    let lb = line_at(&frf, 1, blade_thrust_n);
    let (a_w1, a_v1) = comfort_of(std::slice::from_ref(&l1))?;
    let (a_wb, a_vb) = comfort_of(std::slice::from_ref(&lb))?;
    let (a_w, a_v) = comfort_of(&[l1, lb])?;
    let modes = coupled_modes(sys)?
        .into_iter()
        .filter(|m| m.frequency_hz <= 1.5 * f_b)
        .collect();
    Ok(BladePassage {
        flight: flight.clone(),
        rotor_hz,
        blades,
        one_p: LineComfort {
            freq_hz: rotor_hz,
            thrust_amplitude_n: flight.thrust_amplitude_n,
            a_w_m_s2: a_w1,
            a_v_m_s2: a_v1,
        },
        blade_passage: LineComfort {
            freq_hz: f_b,
            thrust_amplitude_n: blade_thrust_n,
            a_w_m_s2: a_wb,
            a_v_m_s2: a_vb,
        },
        total_a_w_m_s2: a_w,
        total_a_v_m_s2: a_v,
        total_paper_level: PaperLevel::rate(a_v).label().to_owned(),
        modes,
    })
}
