//! The single-sided amplitude spectrum of a sampled record (the app's view of a measured
//! accelerometer file).
//!
//! For `n` samples `x_k` at rate `f_s` the discrete Fourier transform `X_j = Σ_k x_k e^{−2πijk/n}`
//! of a sinusoid `A cos(2π f t + φ)` whose frequency falls on bin `j` (`f = j f_s / n`,
//! `0 < j < n/2`) has `|X_j| = A n / 2`; the peak amplitude spectrum is therefore
//! `|X_j| · 2 / n` at `f_j = j f_s / n`, for `j = 1 … n/2 − 1` (the mean and the Nyquist bin are
//! left out). Oppenheim & Schafer, *Discrete-Time Signal Processing*, 3rd ed., §8.1.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// At most this many samples (the first ones) enter the transform: 2¹⁶, a bounded cost per view.
pub const MAX_SPECTRUM_SAMPLES: usize = 1 << 16;

/// Peak amplitude spectrum of `x` sampled at `fs_hz`: `[f_hz, |X|]` points (module docs), from
/// the first [`MAX_SPECTRUM_SAMPLES`] samples; empty for fewer than four.
pub fn amplitude_spectrum(x: &[f64], fs_hz: f64) -> Vec<[f64; 2]> {
    let n = x.len().min(MAX_SPECTRUM_SAMPLES);
    if n < 4 {
        return Vec::new();
    }
    let mut buf: Vec<Complex<f64>> = x[..n].iter().map(|v| Complex::new(*v, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    (1..n / 2)
        .map(|k| [k as f64 * fs_hz / n as f64, 2.0 * buf[k].norm() / n as f64])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two sinusoids on bins 50 and 120 of a 1024-sample record at 256 Hz (12.5 Hz, amplitude
    /// 0.3; 30 Hz, amplitude 1.2): the spectrum is those amplitudes at those frequencies and zero
    /// elsewhere, to round-off (1e-12; the analytic DFT of an on-bin sinusoid, module docs).
    #[test]
    fn on_bin_sinusoids_give_their_amplitudes() {
        let (n, fs) = (1024usize, 256.0);
        let x: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 / fs;
                0.3 * (2.0 * std::f64::consts::PI * 12.5 * t + 0.4).cos()
                    + 1.2 * (2.0 * std::f64::consts::PI * 30.0 * t).sin()
            })
            .collect();
        let s = amplitude_spectrum(&x, fs);
        assert_eq!(s.len(), n / 2 - 1);
        for [f, a] in s {
            let want = if (f - 12.5).abs() < 1e-9 {
                0.3
            } else if (f - 30.0).abs() < 1e-9 {
                1.2
            } else {
                0.0
            };
            assert!((a - want).abs() < 1e-12, "{f} Hz: {a} vs {want}");
        }
        assert!(amplitude_spectrum(&x[..3], fs).is_empty());
    }
}
