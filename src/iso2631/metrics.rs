//! Metrics of a frequency-weighted acceleration `a_w(t)` (ISO 2631-1 §6.1, §6.3), accumulated in
//! one streaming pass with O(1) work per sample and memory bounded by the running-RMS window.
//!
//! With samples `a_i` at interval `Δt = 1/fs`, `N` samples, `T = N Δt`:
//!
//! - weighted RMS (§6.1): `a_w = [(1/T)∫ a_w² dt]^½ ≈ [(1/N) Σ a_i²]^½`
//! - running RMS, linear integration (§6.3.1) with τ = 1 s:
//!   `a_w(t0) = [(1/τ)∫_{t0−τ}^{t0} a_w² dt]^½ ≈ [(1/W) Σ_{last W} a_i²]^½`, `W = round(τ fs)`;
//!   MTVV = max over `t0 ≥ τ` (full windows only).
//! - vibration dose value (§6.3.2): `VDV = [∫ a_w⁴ dt]^¼ ≈ [Δt Σ a_i⁴]^¼`, m/s^1.75
//! - crest factor (§6.2.1): `max|a_i| / a_w`
//! - motion sickness dose value (§9.2.2, meaningful with Wf on z):
//!   `MSDV = [∫ a_w² dt]^½ ≈ [Δt Σ a_i²]^½`, m/s^1.5
//!
//! The running window keeps `W` squared samples in a ring and a running sum, updated in O(1) and
//! recomputed from the ring once per `W` samples so that rounding does not drift.

use super::evaluation::Axis;
use serde::{Deserialize, Serialize};

/// Running-RMS integration time of ISO 2631-1 §6.3.1, s.
pub const RUNNING_RMS_TAU_S: f64 = 1.0;
/// Crest factor above which the basic method may underestimate (§6.2.1).
pub const CREST_FACTOR_LIMIT: f64 = 9.0;
/// MTVV / a_w above which the additional methods are called for (§6.3.3).
pub const MTVV_RATIO_LIMIT: f64 = 1.5;
/// VDV / (a_w T^¼) above which the additional methods are called for (§6.3.3).
pub const VDV_RATIO_LIMIT: f64 = 1.75;

/// Errors of the metrics.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MetricsError {
    /// The sample rate must be finite and positive.
    #[error("sample rate must be finite and > 0 Hz, got {0}")]
    BadSampleRate(f64),
}

/// Streaming accumulator of the metrics of one weighted signal.
#[derive(Clone, Debug)]
pub struct MetricsAccumulator {
    dt_s: f64,
    n: u64,
    sum_sq: f64,
    sum_4: f64,
    peak: f64,
    ring: Vec<f64>,
    pos: usize,
    filled: bool,
    window_sum: f64,
    since_recompute: usize,
    max_window_mean_sq: Option<f64>,
}

/// The metrics of one weighted signal.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Duration `T = N/fs`, s.
    pub duration_s: f64,
    /// Weighted RMS acceleration a_w, m/s².
    pub a_w: f64,
    /// Maximum transient vibration value (τ = 1 s), m/s²; `None` if the record is shorter than τ.
    pub mtvv: Option<f64>,
    /// Vibration dose value, m/s^1.75.
    pub vdv: f64,
    /// Largest |a_w(t)|, m/s².
    pub peak: f64,
    /// `peak / a_w`; `None` if a_w = 0.
    pub crest_factor: Option<f64>,
    /// Motion sickness dose value `[∫ a_w² dt]^½`, m/s^1.5 (meaningful with Wf).
    pub msdv: f64,
}

impl MetricsAccumulator {
    /// An empty accumulator for samples at `sample_rate_hz`, with the τ = 1 s running window.
    pub fn new(sample_rate_hz: f64) -> Result<MetricsAccumulator, MetricsError> {
        if !sample_rate_hz.is_finite() || sample_rate_hz <= 0.0 {
            return Err(MetricsError::BadSampleRate(sample_rate_hz));
        }
        let window = ((RUNNING_RMS_TAU_S * sample_rate_hz).round() as usize).max(1);
        Ok(MetricsAccumulator {
            dt_s: 1.0 / sample_rate_hz,
            n: 0,
            sum_sq: 0.0,
            sum_4: 0.0,
            peak: 0.0,
            ring: vec![0.0; window],
            pos: 0,
            filled: false,
            window_sum: 0.0,
            since_recompute: 0,
            max_window_mean_sq: None,
        })
    }

    /// Window length W in samples.
    pub fn window_len(&self) -> usize {
        self.ring.len()
    }

    /// Adds one weighted sample (m/s²).
    #[inline]
    pub fn push(&mut self, a: f64) {
        let sq = a * a;
        self.n += 1;
        self.sum_sq += sq;
        self.sum_4 += sq * sq;
        let abs = a.abs();
        if abs > self.peak {
            self.peak = abs;
        }
        let w = self.ring.len();
        let old = self.ring[self.pos];
        self.ring[self.pos] = sq;
        self.window_sum += sq - old;
        self.pos += 1;
        if self.pos == w {
            self.pos = 0;
            self.filled = true;
        }
        self.since_recompute += 1;
        if self.since_recompute >= w {
            self.since_recompute = 0;
            self.window_sum = self.ring.iter().sum();
        }
        if self.filled {
            let mean_sq = self.window_sum.max(0.0) / w as f64;
            if self.max_window_mean_sq.is_none_or(|m| mean_sq > m) {
                self.max_window_mean_sq = Some(mean_sq);
            }
        }
    }

    /// Adds a block of weighted samples.
    pub fn push_slice(&mut self, block: &[f64]) {
        for &a in block {
            self.push(a);
        }
    }

    /// The metrics of everything pushed so far.
    pub fn finish(&self) -> Metrics {
        let n = self.n as f64;
        let a_w = if self.n == 0 {
            0.0
        } else {
            (self.sum_sq / n).sqrt()
        };
        Metrics {
            duration_s: n * self.dt_s,
            a_w,
            mtvv: self.max_window_mean_sq.map(f64::sqrt),
            vdv: (self.sum_4 * self.dt_s).powf(0.25),
            peak: self.peak,
            crest_factor: (a_w > 0.0).then(|| self.peak / a_w),
            msdv: (self.sum_sq * self.dt_s).sqrt(),
        }
    }
}

impl Metrics {
    /// Metrics of a whole weighted signal (convenience over [`MetricsAccumulator`]).
    pub fn of_signal(weighted_m_s2: &[f64], sample_rate_hz: f64) -> Result<Metrics, MetricsError> {
        let mut acc = MetricsAccumulator::new(sample_rate_hz)?;
        acc.push_slice(weighted_m_s2);
        Ok(acc.finish())
    }

    /// `MTVV / a_w` (§6.3.3), if both exist and a_w > 0.
    pub fn mtvv_ratio(&self) -> Option<f64> {
        self.mtvv.filter(|_| self.a_w > 0.0).map(|m| m / self.a_w)
    }

    /// `VDV / (a_w T^¼)` (§6.3.3), if a_w > 0 and T > 0.
    pub fn vdv_ratio(&self) -> Option<f64> {
        (self.a_w > 0.0 && self.duration_s > 0.0)
            .then(|| self.vdv / (self.a_w * self.duration_s.powf(0.25)))
    }

    /// The ratios of §6.2.1 and §6.3.3 that call for the additional methods, for `axis`.
    pub fn flags(&self, axis: Axis) -> Vec<Flag> {
        let mut flags = Vec::new();
        if let Some(c) = self.crest_factor.filter(|&c| c > CREST_FACTOR_LIMIT) {
            flags.push(Flag::CrestFactor { axis, value: c });
        }
        if let Some(r) = self.mtvv_ratio().filter(|&r| r > MTVV_RATIO_LIMIT) {
            flags.push(Flag::MtvvRatio { axis, value: r });
        }
        if let Some(r) = self.vdv_ratio().filter(|&r| r > VDV_RATIO_LIMIT) {
            flags.push(Flag::VdvRatio { axis, value: r });
        }
        flags
    }
}

/// A ratio that calls for the additional evaluation methods (running RMS / VDV) of §6.3.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Flag {
    /// Crest factor > 9.
    CrestFactor {
        /// Axis.
        axis: Axis,
        /// The crest factor.
        value: f64,
    },
    /// MTVV / a_w > 1.5.
    MtvvRatio {
        /// Axis.
        axis: Axis,
        /// The ratio.
        value: f64,
    },
    /// VDV / (a_w T^¼) > 1.75.
    VdvRatio {
        /// Axis.
        axis: Axis,
        /// The ratio.
        value: f64,
    },
}

impl std::fmt::Display for Flag {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Flag::CrestFactor { axis, value } => write!(
                f,
                "{}: crest factor {value:.2} > {CREST_FACTOR_LIMIT} (ISO 2631-1 6.2.1)",
                axis.name()
            ),
            Flag::MtvvRatio { axis, value } => write!(
                f,
                "{}: MTVV/a_w {value:.2} > {MTVV_RATIO_LIMIT} (ISO 2631-1 6.3.3)",
                axis.name()
            ),
            Flag::VdvRatio { axis, value } => write!(
                f,
                "{}: VDV/(a_w T^1/4) {value:.2} > {VDV_RATIO_LIMIT} (ISO 2631-1 6.3.3)",
                axis.name()
            ),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sine(amplitude: f64, freq_hz: f64, fs: f64, duration_s: f64) -> Vec<f64> {
        let n = (duration_s * fs).round() as usize;
        (0..n)
            .map(|i| amplitude * (2.0 * PI * freq_hz * i as f64 / fs).cos())
            .collect()
    }

    /// Closed forms for a sine of amplitude a over whole periods: a_w = a/√2, MTVV = a/√2,
    /// VDV = a (3T/8)^¼, crest = √2 (cosine sampled at its peak), MSDV = a (T/2)^½. The discrete
    /// sums of cos² and cos⁴ over whole periods with ≥ 5 samples/period are exact, so 1e-12.
    #[test]
    fn sine_closed_forms() {
        let (a, f, fs, t) = (1.7, 8.0, 256.0, 10.0);
        let m = Metrics::of_signal(&sine(a, f, fs, t), fs).unwrap();
        let rel = |x: f64, y: f64| (x - y).abs() / y;
        assert!(rel(m.a_w, a / 2f64.sqrt()) < 1e-12);
        assert!(rel(m.mtvv.unwrap(), a / 2f64.sqrt()) < 1e-12);
        assert!(rel(m.vdv, a * (3.0 * t / 8.0).powf(0.25)) < 1e-12);
        assert!(rel(m.crest_factor.unwrap(), 2f64.sqrt()) < 1e-12);
        assert!(rel(m.msdv, a * (t / 2.0).sqrt()) < 1e-12);
        assert!(m.flags(Axis::Z).is_empty());
    }

    /// MTVV needs a full 1 s window; a shorter record has none.
    #[test]
    fn mtvv_needs_a_full_window() {
        let fs = 100.0;
        let m = Metrics::of_signal(&sine(1.0, 5.0, fs, 0.99), fs).unwrap();
        assert_eq!(m.mtvv, None);
        let m = Metrics::of_signal(&sine(1.0, 5.0, fs, 1.0), fs).unwrap();
        assert!(m.mtvv.is_some());
    }

    /// A single 1 s burst in a 100 s quiet record: MTVV is the burst's RMS, a_w is diluted by
    /// √(1/100), so MTVV/a_w = 10 > 1.5 and VDV/(a_w T^¼) = (100)^¼·(3/2)^¼·… > 1.75 (flags).
    #[test]
    fn burst_raises_the_flags() {
        let fs = 200.0;
        let mut x = vec![0.0; (100.0 * fs) as usize];
        let burst = sine(1.0, 10.0, fs, 1.0);
        x[..burst.len()].copy_from_slice(&burst);
        let m = Metrics::of_signal(&x, fs).unwrap();
        let r = m.mtvv_ratio().unwrap();
        assert!((r - 10.0).abs() < 1e-9, "{r}");
        let flags = m.flags(Axis::X);
        assert!(flags.iter().any(|f| matches!(f, Flag::MtvvRatio { .. })));
        assert!(flags.iter().any(|f| matches!(f, Flag::VdvRatio { .. })));
        assert!(flags.iter().any(|f| matches!(f, Flag::CrestFactor { .. })));
    }

    /// The O(1) running window equals a direct recomputation of every window (1e-12 relative).
    #[test]
    fn running_window_matches_direct_sum() {
        let fs = 50.0;
        let x: Vec<f64> = (0..1234)
            .map(|i| ((i * 7919) % 101) as f64 / 50.0 - 1.0)
            .collect();
        let m = Metrics::of_signal(&x, fs).unwrap();
        let w = 50;
        let direct = x
            .windows(w)
            .map(|win| win.iter().map(|v| v * v).sum::<f64>() / w as f64)
            .fold(0.0, f64::max)
            .sqrt();
        assert!((m.mtvv.unwrap() - direct).abs() < 1e-12 * direct);
    }
}
