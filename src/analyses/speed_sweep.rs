//! Comfort over a sweep of the nominal rotor speed — a Campbell-like map (beyond the paper).
//!
//! For each nominal speed f of the sweep all engines run in phase at f with the flight's 1P thrust
//! amplitude T; the seat pad sees the single line `A(f) = T H(f)` and its comfort value is
//! `a_v(f) = [Σ_i (k_i |W_i(f)| |A_i(f)| / √2)²]^½` — the same quantity as
//! [`super::seat_response`]'s `a_v_m_s2`, read as a function of the rotor speed. Optionally the
//! N_b/rev line of amplitude `T_b` at `N_b f` is added in mean square ([`super::harmonics`]).
//!
//! The Campbell view: excitation order n (1 for 1P, N_b for blade passage) crosses the coupled
//! mode of frequency f_m at the speed `f = f_m / n`; the crossings inside the sweep are listed,
//! and each local maximum of a_v is reported with the coupled mode nearest to its excitation
//! frequency (the weighting and the other modes shift a peak slightly off the mode).

use super::flight::FlightCondition;
use super::harmonics::{check_positive, comfort_of, line_at};
use super::seat_response::{CoupledMode, coupled_modes};
use super::{AnalysesError, engine_frf};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::state_space::NodeRef;
use serde::{Deserialize, Serialize};

/// A blade-passage line added to the sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BladePassageInput {
    /// Blades per rotor N_b (the line is at N_b f).
    pub blades: usize,
    /// Its thrust amplitude per engine, N (an input: not known from the paper).
    pub thrust_amplitude_n: f64,
}

/// A speed at which an excitation order meets a coupled mode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// Excitation order n (1 = 1P, N_b = blade passage).
    pub order: usize,
    /// Rotor speed f_m / n, Hz.
    pub speed_hz: f64,
    /// The mode's frequency, Hz.
    pub mode_hz: f64,
    /// The mode's label.
    pub label: String,
}

/// A local maximum of the sweep's total a_v.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepPeak {
    /// Rotor speed, Hz.
    pub speed_hz: f64,
    /// a_v there, m/s².
    pub a_v_m_s2: f64,
    /// Excitation order of the nearest mode (1 or N_b).
    pub order: usize,
    /// The coupled mode nearest to `order × speed`, Hz.
    pub nearest_mode_hz: f64,
    /// Its label.
    pub nearest_mode_label: String,
}

/// The speed sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedSweep {
    /// The flight condition (its thrust amplitude is the 1P one).
    pub flight: FlightCondition,
    /// Nominal rotor speeds (1P frequency), Hz.
    pub speeds_hz: Vec<f64>,
    /// 1P weighted RMS per axis x, y, z, m/s².
    pub one_p_a_w_m_s2: [Vec<f64>; 3],
    /// 1P comfort value a_v, m/s².
    pub one_p_a_v_m_s2: Vec<f64>,
    /// The blade-passage line, if any.
    pub blade_passage: Option<BladePassageInput>,
    /// Blade-passage a_v alone, m/s² (empty without a blade-passage line).
    pub blade_passage_a_v_m_s2: Vec<f64>,
    /// Total a_v (1P and blade passage in mean square), m/s².
    pub total_a_v_m_s2: Vec<f64>,
    /// Elastic coupled modes.
    pub modes: Vec<CoupledMode>,
    /// Excitation orders crossing the modes inside the sweep.
    pub crossings: Vec<Crossing>,
    /// Local maxima of the total a_v.
    pub peaks: Vec<SweepPeak>,
}

/// a_v over the rotor speeds `speeds_hz` (all engines in phase, 1P thrust of `flight`, plus the
/// optional blade-passage line).
pub fn speed_sweep(
    sys: &SecondOrderSystem,
    engines: &[NodeRef],
    flight: &FlightCondition,
    speeds_hz: &[f64],
    blade: Option<BladePassageInput>,
) -> Result<SpeedSweep, AnalysesError> {
    if speeds_hz.is_empty() {
        return Err(AnalysesError::InvalidParameter(
            "the speed sweep needs at least one speed".to_owned(),
        ));
    }
    for &f in speeds_hz {
        check_positive("rotor speed (Hz)", f)?;
    }
    if let Some(b) = blade {
        if !(2..=12).contains(&b.blades) {
            return Err(AnalysesError::InvalidParameter(format!(
                "blades per rotor must be in 2..=12, got {}",
                b.blades
            )));
        }
        if !(b.thrust_amplitude_n.is_finite() && b.thrust_amplitude_n >= 0.0) {
            return Err(AnalysesError::InvalidParameter(format!(
                "blade-passage thrust amplitude must be finite and >= 0 N, got {}",
                b.thrust_amplitude_n
            )));
        }
    }
    let n = speeds_hz.len();
    let mut grid = speeds_hz.to_vec();
    if let Some(b) = blade {
        grid.extend(speeds_hz.iter().map(|f| f * b.blades as f64));
    }
    let frf = engine_frf(sys, engines, flight, &grid)?;
    let mut a_w: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut a_v = Vec::with_capacity(n);
    let mut a_v_b = Vec::new();
    let mut total = Vec::with_capacity(n);
    for k in 0..n {
        let l1 = line_at(&frf, k, flight.thrust_amplitude_n);
        let (w1, v1) = comfort_of(std::slice::from_ref(&l1))?;
        for i in 0..3 {
            a_w[i].push(w1[i]);
        }
        a_v.push(v1);
        match blade {
            Some(b) => {
                let lb = line_at(&frf, n + k, b.thrust_amplitude_n);
                a_v_b.push(comfort_of(std::slice::from_ref(&lb))?.1);
                total.push(comfort_of(&[l1, lb])?.1);
            }
            None => total.push(v1),
        }
    }
    let modes = coupled_modes(sys)?;
    let (lo, hi) = speeds_hz
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &f| {
            (lo.min(f), hi.max(f))
        });
    let mut orders = vec![1usize];
    if let Some(b) = blade {
        orders.push(b.blades);
    }
    let mut crossings = Vec::new();
    for &order in &orders {
        for m in &modes {
            let s = m.frequency_hz / order as f64;
            if s >= lo && s <= hi {
                crossings.push(Crossing {
                    order,
                    speed_hz: s,
                    mode_hz: m.frequency_hz,
                    label: m.label.clone(),
                });
            }
        }
    }
    crossings.sort_by(|a, b| a.speed_hz.total_cmp(&b.speed_hz));
    let mut peaks = Vec::new();
    for k in 1..n.saturating_sub(1) {
        if total[k] > total[k - 1] && total[k] >= total[k + 1] {
            let s = speeds_hz[k];
            // nearest (order, mode) in relative frequency of the excitation
            let best = orders
                .iter()
                .flat_map(|&o| modes.iter().map(move |m| (o, m)))
                .min_by(|(oa, ma), (ob, mb)| {
                    let da = (ma.frequency_hz / (*oa as f64 * s)).ln().abs();
                    let db = (mb.frequency_hz / (*ob as f64 * s)).ln().abs();
                    da.total_cmp(&db)
                });
            if let Some((order, m)) = best {
                peaks.push(SweepPeak {
                    speed_hz: s,
                    a_v_m_s2: total[k],
                    order,
                    nearest_mode_hz: m.frequency_hz,
                    nearest_mode_label: m.label.clone(),
                });
            }
        }
    }
    Ok(SpeedSweep {
        flight: flight.clone(),
        speeds_hz: speeds_hz.to_vec(),
        one_p_a_w_m_s2: a_w,
        one_p_a_v_m_s2: a_v,
        blade_passage: blade,
        blade_passage_a_v_m_s2: a_v_b,
        total_a_v_m_s2: total,
        modes,
        crossings,
        peaks,
    })
}
