//! Non-synchronised engines (paper Figs. 11, 12): one engine at `f₀(1 ± δ)`, the others at `f₀`.
//!
//! The seat-pad response is then two lines: `S = T Σ_{j≠e} H_j(f₀)` at `f₀` from the synchronised
//! engines and `D = T H_e(f₀(1±δ))` from the detuned one. Their long-term weighted RMS per axis is
//! the RSS of the parts, `a_w² = (|W(f₀)| |S|)²/2 + (|W(f_d)| |D|)²/2` (lines at distinct
//! frequencies are uncorrelated over a long record), and `a_v` combines the axes (Eq. 6). The
//! synchronised reference is the coherent line `T Σ_j H_j(f₀)`.
//!
//! The long-term value hides the beating at `|f_d − f₀| = δ f₀`: the 1 s running RMS swings between
//! `(|S_w| − |D_w|)/√2` and `(|S_w| + |D_w|)/√2`. The MTVV (τ = 1 s) is therefore computed from a
//! synthesised weighted time history ([`crate::iso2631::beating`]) of the vector magnitude
//! `(Σ_i k_i² a_wi(t)²)^½`.
//!
//! With δ → 0 the two parts do not tend to the coherent sum: `a_w,desync² = |S_w|²/2 + |D_w|²/2`
//! whereas `a_w,sync² = |S_w + D_w|²/2`; they differ by the cross term `Re(S_w D_w*)`.

use super::flight::FlightCondition;
use super::seat_response::seat_comfort_factors;
use super::{AnalysesError, engine_frf};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::state_space::NodeRef;
use crate::iso2631::beating::synthesize;
use crate::iso2631::comfort::{IsoComfort, PaperLevel, STANDARD_GRAVITY_M_S2};
use crate::iso2631::evaluation::{SpectralLine, vector_sum, weighted_rms};
use crate::iso2631::metrics::Metrics;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The paper's nominal engine (1P) frequency, Hz.
pub const NOMINAL_ENGINE_HZ: f64 = 10.0;
/// The paper's comfort limit, g.
pub const COMFORT_LIMIT_G: f64 = 0.03;
/// Sample rate of the beating synthesis, Hz.
const SYNTH_RATE_HZ: f64 = 256.0;
/// Longest beating synthesis, s.
const MAX_SYNTH_S: f64 = 60.0;

/// One engine detuned by one sign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesyncCase {
    /// Engine `"<component>/<node>"`.
    pub engine: String,
    /// −1 (speed lowered) or +1 (raised).
    pub sign: i8,
    /// Frequency of the detuned engine, Hz.
    pub detuned_hz: f64,
    /// Long-term comfort value a_v (RSS of the two lines), m/s².
    pub a_v_m_s2: f64,
    /// Weighted RMS per axis x, y, z, m/s².
    pub a_w_m_s2: [f64; 3],
    /// Largest 1 s running RMS of the weighted vector magnitude, m/s².
    pub mtvv_m_s2: f64,
    /// ISO 2631-1 Annex C label of `a_v`.
    pub iso_label: String,
    /// The paper's level of `a_v`.
    pub paper_level: String,
    /// The paper's level of the MTVV.
    pub paper_level_mtvv: String,
}

/// The desynchronisation study for one δ.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Desync {
    /// The flight condition.
    pub flight: FlightCondition,
    /// Nominal engine frequency, Hz.
    pub nominal_hz: f64,
    /// Relative detuning δ (0.02 = 2 %).
    pub delta: f64,
    /// a_v with all engines in phase at the nominal frequency, m/s².
    pub synchronised_a_v_m_s2: f64,
    /// ISO label of the synchronised value.
    pub synchronised_iso_label: String,
    /// The paper's comfort limit, m/s².
    pub comfort_limit_m_s2: f64,
    /// Per engine, sign −1 then +1.
    pub cases: Vec<DesyncCase>,
}

/// The two seat-pad lines of engine `e` detuned: (synchronised others at `f0`, detuned at `fd`),
/// peak m/s², from the per-engine FRF at `[f0, fd]` (indices 0 and `k_d`).
fn lines(
    per_engine: &[Vec<[Complex64; super::N_OUTPUTS]>],
    e: usize,
    f0: f64,
    fd: f64,
    k_d: usize,
    thrust_n: f64,
) -> [SpectralLine; 2] {
    let sync = std::array::from_fn(|i| {
        per_engine
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != e)
            .map(|(_, h)| h[0][i])
            .sum::<Complex64>()
            * thrust_n
    });
    let det = std::array::from_fn(|i| per_engine[e][k_d][i] * thrust_n);
    [
        SpectralLine {
            freq_hz: f0,
            amplitude: sync,
        },
        SpectralLine {
            freq_hz: fd,
            amplitude: det,
        },
    ]
}

/// MTVV (τ = 1 s) of the weighted vector magnitude of `lines`, m/s².
pub fn beating_mtvv(lines: &[SpectralLine]) -> Result<f64, AnalysesError> {
    let factors = seat_comfort_factors()?;
    let weighted: Vec<SpectralLine> = lines
        .iter()
        .map(|l| SpectralLine {
            freq_hz: l.freq_hz,
            amplitude: std::array::from_fn(|i| {
                l.amplitude[i] * factors.weighting[i].response(l.freq_hz) * factors.k[i]
            }),
        })
        .collect();
    let mut df = f64::INFINITY;
    for (a, la) in lines.iter().enumerate() {
        for lb in &lines[a + 1..] {
            let d = (la.freq_hz - lb.freq_hz).abs();
            if d > 0.0 {
                df = df.min(d);
            }
        }
    }
    // One full beat period plus the window, at least 10 s, at most 60 s.
    let duration_s = if df.is_finite() {
        (1.0 / df + 2.0).clamp(10.0, MAX_SYNTH_S)
    } else {
        10.0
    };
    let series = synthesize(&weighted, SYNTH_RATE_HZ, duration_s)?;
    let magnitude: Vec<f64> = (0..series[0].len())
        .map(|n| series.iter().map(|s| s[n] * s[n]).sum::<f64>().sqrt())
        .collect();
    let m = Metrics::of_signal(&magnitude, SYNTH_RATE_HZ)?;
    Ok(m.mtvv.unwrap_or(m.a_w))
}

/// The desynchronisation study: each engine in turn at `nominal_hz (1 ∓ delta)`.
pub fn desync(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    flight: &FlightCondition,
    nominal_hz: f64,
    delta: f64,
) -> Result<Desync, AnalysesError> {
    if !(nominal_hz.is_finite() && nominal_hz > 0.0) {
        return Err(AnalysesError::InvalidParameter(format!(
            "nominal frequency must be finite and > 0 Hz, got {nominal_hz}"
        )));
    }
    if !(delta.is_finite() && delta > 0.0 && delta < 1.0) {
        return Err(AnalysesError::InvalidParameter(format!(
            "detuning must be in (0, 1), got {delta}"
        )));
    }
    let f_lo = nominal_hz * (1.0 - delta);
    let f_hi = nominal_hz * (1.0 + delta);
    let frf = engine_frf(sys, engines, flight, &[nominal_hz, f_lo, f_hi])?;
    let factors = seat_comfort_factors()?;
    let t = flight.thrust_amplitude_n;
    let sync_line = SpectralLine {
        freq_hz: nominal_hz,
        amplitude: std::array::from_fn(|i| frf.all[0][i] * t),
    };
    let sync_a_v = vector_sum(&weighted_rms(&[sync_line], &factors)?, &factors.k);
    let mut cases = Vec::with_capacity(2 * engines.len());
    for (e, name) in frf.engines.iter().enumerate() {
        for (sign, fd, k_d) in [(-1i8, f_lo, 1usize), (1, f_hi, 2)] {
            let ls = lines(&frf.per_engine, e, nominal_hz, fd, k_d, t);
            let a_w = weighted_rms(&ls, &factors)?;
            let a_v = vector_sum(&a_w, &factors.k);
            let mtvv = beating_mtvv(&ls)?;
            cases.push(DesyncCase {
                engine: name.clone(),
                sign,
                detuned_hz: fd,
                a_v_m_s2: a_v,
                a_w_m_s2: a_w,
                mtvv_m_s2: mtvv,
                iso_label: IsoComfort::rate(a_v).label(),
                paper_level: PaperLevel::rate(a_v).label().to_owned(),
                paper_level_mtvv: PaperLevel::rate(mtvv).label().to_owned(),
            });
        }
    }
    Ok(Desync {
        flight: flight.clone(),
        nominal_hz,
        delta,
        synchronised_a_v_m_s2: sync_a_v,
        synchronised_iso_label: IsoComfort::rate(sync_a_v).label(),
        comfort_limit_m_s2: COMFORT_LIMIT_G * STANDARD_GRAVITY_M_S2,
        cases,
    })
}

/// The two seat-pad lines (synchronised engines at `nominal_hz`, engine `engine_index` at
/// `detuned_hz`), peak m/s²; for tests and plots.
pub fn desync_lines(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    flight: &FlightCondition,
    engine_index: usize,
    nominal_hz: f64,
    detuned_hz: f64,
) -> Result<[SpectralLine; 2], AnalysesError> {
    if engine_index >= engines.len() {
        return Err(AnalysesError::InvalidParameter(format!(
            "engine index {engine_index} out of range (scenario has {})",
            engines.len()
        )));
    }
    let frf = engine_frf(sys, engines, flight, &[nominal_hz, detuned_hz])?;
    Ok(lines(
        &frf.per_engine,
        engine_index,
        nominal_hz,
        detuned_hz,
        1,
        flight.thrust_amplitude_n,
    ))
}
