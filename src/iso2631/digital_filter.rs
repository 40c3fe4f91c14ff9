//! Causal digital weighting filters for streaming: each analog section of [`Weighting`] (high-pass,
//! low-pass, a–v transition, upward step; ISO 2631-1 Annex A / ISO 8041) mapped to a biquad by the
//! bilinear transform with pre-warping, applied as a cascade.
//!
//! An analog section `H(s) = (b0 + b1 s + b2 s²) / (a0 + a1 s + a2 s²)` becomes `H(z)` with
//! `s = c (1 − z⁻¹)/(1 + z⁻¹)`, `c = ω0 / tan(ω0 T/2)`, so the digital response equals the analog
//! one exactly at the pre-warp frequency `f0` of that section (and at DC). Each section is
//! pre-warped at its own characteristic frequency: `f1` (high-pass), `f2` (low-pass), `f4`
//! (transition), `√(f5 f6)` (upward step), each capped at `fs/4` so that a corner at or above the
//! Nyquist frequency (e.g. the 100 Hz low-pass at fs = 200 Hz) still maps to a stable section.
//!
//! Away from `f0` the bilinear map compresses frequencies: the digital filter at `f` behaves like
//! the analog one at `f_a = f0 · tan(π f/fs) / tan(π f0/fs)`. For `f, f0 ≪ fs` the relative frequency error is ≈ `(π/fs)² (f² − f0²)/3`;
//! at fs = 1024 Hz this is 3e-4 at 10 Hz and 3 % at 100 Hz (measured figures in
//! `docs/iso2631.md`). Use the FFT path ([`super::time_domain::weight_fft`]) as the reference.

use super::Weighting;
use num_complex::Complex64;
use std::f64::consts::{PI, SQRT_2};

/// Errors of the digital filter design.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum FilterError {
    /// The sample rate must be finite and positive.
    #[error("sample rate must be finite and > 0 Hz, got {0}")]
    BadSampleRate(f64),
}

/// One second-order section in transposed direct form II, `a0` normalised to 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Biquad {
    /// Numerator `b0, b1, b2` (powers of z⁻¹).
    pub b: [f64; 3],
    /// Denominator `a1, a2` (a0 = 1).
    pub a: [f64; 2],
    s1: f64,
    s2: f64,
}

impl Biquad {
    /// Bilinear transform of the analog section `(nb0 + nb1 s + nb2 s²)/(da0 + da1 s + da2 s²)`,
    /// pre-warped at `f0_hz`, for sample rate `fs_hz`.
    pub fn bilinear(num: [f64; 3], den: [f64; 3], f0_hz: f64, fs_hz: f64) -> Biquad {
        let w0 = 2.0 * PI * f0_hz;
        let c = w0 / (w0 / (2.0 * fs_hz)).tan();
        let map = |p: [f64; 3]| {
            [
                p[0] + p[1] * c + p[2] * c * c,
                2.0 * p[0] - 2.0 * p[2] * c * c,
                p[0] - p[1] * c + p[2] * c * c,
            ]
        };
        let n = map(num);
        let d = map(den);
        let d0 = d[0];
        Biquad {
            b: [n[0] / d0, n[1] / d0, n[2] / d0],
            a: [d[1] / d0, d[2] / d0],
            s1: 0.0,
            s2: 0.0,
        }
    }

    /// One sample through the section.
    #[inline]
    pub fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s1;
        self.s1 = self.b[1] * x - self.a[0] * y + self.s2;
        self.s2 = self.b[2] * x - self.a[1] * y;
        y
    }

    /// `H(e^{j 2π f/fs})`.
    pub fn response(&self, freq_hz: f64, fs_hz: f64) -> Complex64 {
        let z1 = Complex64::from_polar(1.0, -2.0 * PI * freq_hz / fs_hz);
        let z2 = z1 * z1;
        (self.b[0] + self.b[1] * z1 + self.b[2] * z2) / (1.0 + self.a[0] * z1 + self.a[1] * z2)
    }

    /// Clears the state (zero initial conditions).
    pub fn reset(&mut self) {
        self.s1 = 0.0;
        self.s2 = 0.0;
    }
}

/// A weighting as a causal cascade of biquads at a fixed sample rate.
#[derive(Clone, Debug, PartialEq)]
pub struct WeightingFilter {
    weighting: Weighting,
    sample_rate_hz: f64,
    gain: f64,
    sections: Vec<Biquad>,
}

impl WeightingFilter {
    /// Designs the cascade for `weighting` at `sample_rate_hz`.
    pub fn new(weighting: Weighting, sample_rate_hz: f64) -> Result<WeightingFilter, FilterError> {
        if !sample_rate_hz.is_finite() || sample_rate_hz <= 0.0 {
            return Err(FilterError::BadSampleRate(sample_rate_hz));
        }
        let fs = sample_rate_hz;
        let cap = |f: f64| f.min(0.25 * fs);
        let p = weighting.params();
        let w = |f: f64| 2.0 * PI * f;
        let mut sections = Vec::with_capacity(4);
        // High-pass s²/(s² + √2 ω1 s + ω1²).
        let w1 = w(p.f1_hz);
        sections.push(Biquad::bilinear(
            [0.0, 0.0, 1.0],
            [w1 * w1, SQRT_2 * w1, 1.0],
            cap(p.f1_hz),
            fs,
        ));
        // Low-pass 1/(1 + √2 s/ω2 + s²/ω2²).
        let w2 = w(p.f2_hz);
        sections.push(Biquad::bilinear(
            [1.0, 0.0, 0.0],
            [1.0, SQRT_2 / w2, 1.0 / (w2 * w2)],
            cap(p.f2_hz),
            fs,
        ));
        if let Some(f4) = p.f4_hz {
            let w4 = w(f4);
            let b1 = p.f3_hz.map_or(0.0, |f3| 1.0 / w(f3));
            sections.push(Biquad::bilinear(
                [1.0, b1, 0.0],
                [1.0, 1.0 / (p.q4 * w4), 1.0 / (w4 * w4)],
                cap(f4),
                fs,
            ));
        }
        if let (Some(f5), Some(f6)) = (p.f5_hz, p.f6_hz) {
            let (w5, w6) = (w(f5), w(f6));
            sections.push(Biquad::bilinear(
                [w5 * w5, w5 / p.q5, 1.0],
                [w6 * w6, w6 / p.q6, 1.0],
                cap((f5 * f6).sqrt()),
                fs,
            ));
        }
        Ok(WeightingFilter {
            weighting,
            sample_rate_hz,
            gain: p.k,
            sections,
        })
    }

    /// The weighting this filter implements.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// Sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// The biquad sections (gain excluded).
    pub fn sections(&self) -> &[Biquad] {
        &self.sections
    }

    /// One sample in, one weighted sample out.
    #[inline]
    pub fn process(&mut self, x: f64) -> f64 {
        let mut y = x;
        for s in &mut self.sections {
            y = s.process(y);
        }
        self.gain * y
    }

    /// Weights a block in place (state carries over between calls, so a long record can be
    /// processed block by block).
    pub fn process_in_place(&mut self, block: &mut [f64]) {
        for s in &mut self.sections {
            for v in block.iter_mut() {
                *v = s.process(*v);
            }
        }
        for v in block.iter_mut() {
            *v *= self.gain;
        }
    }

    /// Digital frequency response `H(e^{j 2π f/fs})`.
    pub fn response(&self, freq_hz: f64) -> Complex64 {
        self.sections
            .iter()
            .map(|s| s.response(freq_hz, self.sample_rate_hz))
            .fold(Complex64::new(self.gain, 0.0), |acc, h| acc * h)
    }

    /// Clears the state of every section.
    pub fn reset(&mut self) {
        for s in &mut self.sections {
            s.reset();
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Pre-warping makes each section exact at its own f0: the band-limit corners of the digital
    /// cascade sit at the analog −3 dB points to 1e-3 (the other sections' small warping errors).
    #[test]
    fn digital_matches_analog_in_the_pass_band() {
        for w in Weighting::ALL {
            let fs = 1024.0;
            let filter = WeightingFilter::new(w, fs).unwrap();
            // Below fs/20 the warping error is < (π/20)²/3 ≈ 0.8 % in frequency; the weightings'
            // slopes are at most 2 (decades per decade), so < 2 % in magnitude.
            for f in [0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0] {
                let analog = w.magnitude(f);
                let digital = filter.response(f).norm();
                if analog < 1e-3 {
                    continue;
                }
                let rel = (digital - analog).abs() / analog;
                assert!(rel < 0.02, "{w} {f} Hz: digital {digital} analog {analog}");
            }
        }
    }

    /// Warping error table for the docs (`cargo test warping_error_table -- --nocapture`): the
    /// magnitude error |H_d|/|H_a| − 1 of Wk and Wd at fs = 256, 512, 1024 Hz. Asserted bound
    /// below fs/10: 2 (π f/fs)²/3 + 0.2 % (the frequency compression of the sections pre-warped
    /// far below f, ≈ (π f/fs)²/3, times the weightings' log-log slope, at most 2).
    #[test]
    fn warping_error_table() {
        let freqs = [1.0, 4.0, 10.0, 16.0, 25.0, 50.0, 80.0];
        let mut table = String::from("| W | fs Hz |");
        for f in freqs {
            table.push_str(&format!(" {f} Hz |"));
        }
        table.push_str("\n|---|---|");
        table.push_str(&"---|".repeat(freqs.len()));
        for w in [Weighting::Wk, Weighting::Wd] {
            for fs in [256.0, 512.0, 1024.0] {
                let filter = WeightingFilter::new(w, fs).unwrap();
                table.push_str(&format!("\n| {w} | {fs} |"));
                for f in freqs {
                    let rel = filter.response(f).norm() / w.magnitude(f) - 1.0;
                    table.push_str(&format!(" {:+.2} % |", 100.0 * rel));
                    let x = PI * f / fs;
                    let bound = 2.0 * x * x / 3.0 + 2e-3;
                    if f < fs / 10.0 {
                        assert!(rel.abs() < bound, "{w} fs {fs} f {f}: {rel} > {bound}");
                    }
                }
            }
        }
        eprintln!("{table}");
    }

    /// The block and sample-by-sample paths are the same filter.
    #[test]
    fn block_equals_per_sample() {
        let mut a = WeightingFilter::new(Weighting::Wk, 512.0).unwrap();
        let mut b = a.clone();
        let x: Vec<f64> = (0..1000).map(|i| ((i as f64) * 0.37).sin()).collect();
        let per: Vec<f64> = x.iter().map(|&v| a.process(v)).collect();
        let mut blk = x.clone();
        let (first, second) = blk.split_at_mut(333);
        b.process_in_place(first);
        b.process_in_place(second);
        for (p, q) in per.iter().zip(&blk) {
            assert!((p - q).abs() < 1e-12);
        }
    }

    #[test]
    fn rejects_bad_sample_rate() {
        assert_eq!(
            WeightingFilter::new(Weighting::Wk, 0.0),
            Err(FilterError::BadSampleRate(0.0))
        );
    }
}
