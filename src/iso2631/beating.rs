//! Beating: the steady time history of several sinusoidal lines (e.g. engines at 10.0 and 10.2 Hz)
//! synthesised sample by sample, so that the time-domain metrics (MTVV, VDV) show what the
//! long-term a_w hides.
//!
//! `a(t) = Σ_i Re{A_i e^{j 2π f_i t}}` per axis, with the complex peak amplitudes of
//! [`SpectralLine`]. Two lines of weighted amplitudes `B1, B2` at `f1 ≠ f2` give the long-term
//! `a_w = [(B1² + B2²)/2]^½` (the RSS of the parts), while the 1 s running mean square swings with
//! the beat period `1/|f1 − f2|`: its maximum is
//!
//! `MTVV² = (B1² + B2²)/2 + B1 B2 · sinc(π Δf τ)`,  `sinc x = sin x / x`,
//!
//! (the envelope term averaged over the window τ; carrier terms at `f1 + f2`, `2 f1`, `2 f2` are
//! not exactly averaged out by a 1 s window and add at most `~B1 B2 /(π (f1+f2) τ)`). For equal
//! parts the VDV exceeds that of a steady sine with the same a_w by `(3/2)^¼`.

use super::evaluation::SpectralLine;

/// Errors of the synthesis.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum BeatingError {
    /// Sample rate and duration must be finite and positive.
    #[error(
        "sample rate ({sample_rate_hz} Hz) and duration ({duration_s} s) must be finite and > 0"
    )]
    BadGrid {
        /// Sample rate, Hz.
        sample_rate_hz: f64,
        /// Duration, s.
        duration_s: f64,
    },
}

/// Synthesises `round(duration_s · fs)` samples per axis (x, y, z) of the sum of `lines`, starting
/// at t = 0.
pub fn synthesize(
    lines: &[SpectralLine],
    sample_rate_hz: f64,
    duration_s: f64,
) -> Result<[Vec<f64>; 3], BeatingError> {
    if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0 && duration_s.is_finite())
        || duration_s <= 0.0
    {
        return Err(BeatingError::BadGrid {
            sample_rate_hz,
            duration_s,
        });
    }
    let n = (duration_s * sample_rate_hz).round() as usize;
    let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    for line in lines {
        let omega = 2.0 * std::f64::consts::PI * line.freq_hz;
        for i in 0..n {
            let t = i as f64 / sample_rate_hz;
            let (s, c) = (omega * t).sin_cos();
            for (axis, series) in out.iter_mut().enumerate() {
                let a = line.amplitude[axis];
                // Re{(re + j im)(cos + j sin)} = re cos − im sin
                series[i] += a.re * c - a.im * s;
            }
        }
    }
    Ok(out)
}

/// Predicted MTVV of two beating lines of weighted peak amplitudes `b1`, `b2` (m/s²) and
/// frequency difference `delta_f_hz`, for the running window `tau_s` (envelope term only).
pub fn predicted_mtvv(b1: f64, b2: f64, delta_f_hz: f64, tau_s: f64) -> f64 {
    let x = std::f64::consts::PI * delta_f_hz * tau_s;
    let sinc = if x == 0.0 { 1.0 } else { x.sin() / x };
    ((b1 * b1 + b2 * b2) / 2.0 + b1 * b2 * sinc).sqrt()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::iso2631::Weighting;
    use crate::iso2631::evaluation::{AxisFactors, Location, Purpose, weighted_rms};
    use crate::iso2631::metrics::Metrics;
    use crate::iso2631::time_domain::weight_fft;
    use num_complex::Complex64;

    fn z_line(freq_hz: f64, amp: f64) -> SpectralLine {
        let zero = Complex64::new(0.0, 0.0);
        SpectralLine {
            freq_hz,
            amplitude: [zero, zero, Complex64::new(amp, 0.0)],
        }
    }

    /// Engines at 10.0 and 10.2 Hz (equal 1 m/s² peaks, z, Wk): over 60 s (whole beat periods and
    /// whole carrier periods, so the FFT weighting is the exact steady state) the time-domain a_w
    /// equals the frequency-domain RSS of the parts (1e-9), MTVV equals the envelope prediction
    /// (2 %: carrier terms at ~20 Hz not averaged out by the 1 s window, bound 1/(π·20.2) ≈ 1.6 %)
    /// and exceeds a_w by ~39 %; VDV exceeds the steady-sine VDV at the same a_w by (3/2)^¼ (0.5 %).
    #[test]
    fn beating_a_w_is_rss_but_mtvv_and_vdv_are_higher() {
        let fs = 256.0;
        let t = 60.0;
        let lines = [z_line(10.0, 1.0), z_line(10.2, 1.0)];
        let [_, _, z] = synthesize(&lines, fs, t).unwrap();
        let weighted = weight_fft(&z, fs, Weighting::Wk).unwrap();
        let m = Metrics::of_signal(&weighted, fs).unwrap();

        let factors = AxisFactors::new(Location::SeatSurface, Purpose::Comfort).unwrap();
        let rss = weighted_rms(&lines, &factors).unwrap()[2];
        assert!((m.a_w - rss).abs() < 1e-9 * rss, "{} vs {rss}", m.a_w);

        let b1 = Weighting::Wk.magnitude(10.0);
        let b2 = Weighting::Wk.magnitude(10.2);
        let predicted = predicted_mtvv(b1, b2, 0.2, 1.0);
        let mtvv = m.mtvv.unwrap();
        assert!(
            (mtvv - predicted).abs() < 0.02 * predicted,
            "{mtvv} vs {predicted}"
        );
        assert!(mtvv / m.a_w > 1.35, "MTVV/a_w = {}", mtvv / m.a_w);

        let steady_vdv = m.a_w * (1.5 * t).powf(0.25);
        let ratio = m.vdv / steady_vdv;
        assert!(
            (ratio - 1.5f64.powf(0.25)).abs() < 0.005,
            "VDV ratio {ratio}"
        );
    }

    /// Complex amplitudes: Re{A e^{jωt}} with A = −j gives sin(ωt).
    #[test]
    fn complex_amplitude_sets_the_phase() {
        let zero = Complex64::new(0.0, 0.0);
        let line = SpectralLine {
            freq_hz: 1.0,
            amplitude: [Complex64::new(0.0, -1.0), zero, zero],
        };
        let [x, _, _] = synthesize(&[line], 8.0, 1.0).unwrap();
        assert!((x[2] - 1.0).abs() < 1e-12); // t = 0.25 s
        assert!(x[0].abs() < 1e-12);
    }
}
