//! Response to stationary random loads given by their power spectral densities.
//!
//! For uncorrelated inputs with one-sided PSDs `S_i(f)` the one-sided PSD of output `o` is
//! `S_o(f) = Σ_i |H_oi(f)|² S_i(f)` (Bendat & Piersol, *Random Data*, 4th ed., §6.1.4), and the
//! mean square of the output weighted by an ISO 2631-1 weighting `W` is
//! `a_w² = ∫ |W(f)|² S_o(f) df` (ISO 2631-1 §6.4.2 read in the frequency domain: the r.m.s. of the
//! weighted signal by Parseval), integrated here by the trapezoidal rule on the PSD's own
//! frequency grid, which must therefore resolve the resonances (a grid step well below the
//! half-power bandwidth `2ζf_n`).

use super::AnalysesError;
use super::load_csv::LoadRecord;
use crate::dynamics::frf::frf_fast;
use crate::dynamics::state_space::StateSpace;
use crate::iso2631::Weighting;

/// One-sided output PSDs on the load PSD's grid.
#[derive(Clone, Debug, PartialEq)]
pub struct ResponsePsd {
    /// Frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// `psd[o][k]`: output `o` at `freq_hz[k]`, (output unit)²/Hz.
    pub psd: Vec<Vec<f64>>,
}

/// `S_o = Σ_i |H_oi|² S_i` for the inputs of `ss` with a column in `loads` (module docs);
/// `loads.t_s` holds the frequencies (Hz, > 0).
pub fn response_psd(ss: &StateSpace, loads: &LoadRecord) -> Result<ResponsePsd, AnalysesError> {
    let freq_hz = loads.t_s.clone();
    if freq_hz.first().is_some_and(|f| *f <= 0.0) {
        return Err(AnalysesError::InvalidParameter(
            "load PSD: frequencies must be > 0 Hz (a base input is singular at 0 Hz)".into(),
        ));
    }
    let (h, _) = frf_fast(ss, &freq_hz)?;
    let ny = ss.outputs.len();
    let mut psd = vec![vec![0.0; freq_hz.len()]; ny];
    for (i, s_in) in &loads.columns {
        for (o, row) in psd.iter_mut().enumerate() {
            for (k, v) in row.iter_mut().enumerate() {
                *v += h.get(k, o, *i).norm_sqr() * s_in[k];
            }
        }
    }
    Ok(ResponsePsd { freq_hz, psd })
}

/// `√(∫ |W(f)|² S(f) df)` by the trapezoidal rule (module docs); `weighting = None` for the
/// unweighted r.m.s.
pub fn weighted_rms(freq_hz: &[f64], psd: &[f64], weighting: Option<Weighting>) -> f64 {
    let w2 = |f: f64| weighting.map_or(1.0, |w| w.magnitude(f).powi(2));
    let g: Vec<f64> = freq_hz.iter().zip(psd).map(|(f, s)| w2(*f) * s).collect();
    let ms: f64 = freq_hz
        .windows(2)
        .zip(g.windows(2))
        .map(|(f, g)| 0.5 * (g[0] + g[1]) * (f[1] - f[0]))
        .sum();
    ms.max(0.0).sqrt()
}

/// The seat's response to stationary random loads: per axis the PSD and the weighted r.m.s.
/// `a_w` (seat-surface weightings and factors, ISO 2631-1 Table 1), and `a_v`.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatRandom {
    /// Frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// Per axis x, y, z: the seat acceleration PSD, (m/s²)²/Hz (`None`: an axis the model does
    /// not move).
    pub psd: [Option<Vec<f64>>; 3],
    /// Weighted r.m.s. per axis, m/s² (0 for an axis not moved).
    pub a_w_m_s2: [f64; 3],
    /// Vector sum `√Σ (k a_w)²`, m/s².
    pub a_v_m_s2: f64,
    /// Occupant and node rated.
    pub occupant: String,
}

/// [`response_psd`] at the first occupant's seat signals and their ISO 2631-1 weighted r.m.s.
/// (what `uam-comfort simulate --load-psd` prints as `rating`).
pub fn seat_random(
    spec: &crate::model::VehicleSpec,
    sys: &crate::dynamics::SecondOrderSystem,
    inputs: &[crate::dynamics::state_space::Input],
    loads: &LoadRecord,
) -> Result<SeatRandom, AnalysesError> {
    use crate::iso2631::evaluation::{AxisFactors, Location, Purpose, vector_sum};
    let seat = super::transient::seat_signals(spec, sys).ok_or_else(|| {
        AnalysesError::InvalidParameter("the scenario has no seat signal to rate".into())
    })?;
    let outputs: Vec<_> = seat.axes.iter().map(|(_, o)| o.clone()).collect();
    let ss = crate::dynamics::state_space::build_state_space(sys, inputs, &outputs)?;
    let r = response_psd(&ss, loads)?;
    let factors = AxisFactors::new(Location::SeatSurface, Purpose::Comfort)
        .map_err(|e| AnalysesError::InvalidParameter(e.to_string()))?;
    let mut psd: [Option<Vec<f64>>; 3] = [None, None, None];
    let mut a_w = [0.0; 3];
    for (row, (axis, _)) in seat.axes.iter().enumerate() {
        if super::transient::output_is_zero(&ss, row) {
            continue;
        }
        a_w[*axis] = weighted_rms(&r.freq_hz, &r.psd[row], Some(factors.weighting[*axis]));
        psd[*axis] = Some(r.psd[row].clone());
    }
    Ok(SeatRandom {
        a_v_m_s2: vector_sum(&a_w, &factors.k),
        freq_hz: r.freq_hz,
        psd,
        a_w_m_s2: a_w,
        occupant: format!("{}/{}", seat.occupant, seat.node),
    })
}
