//! A frequency grid that resolves every resonance peak: a logarithmic base grid plus a cluster of
//! points around each damped pole, spaced by the pole's own half-power bandwidth.
//!
//! # Why and how fine
//!
//! Near a pole `s = −σ + jω_d` (σ = ζω_n) the response is dominated by its modal term
//! `R / (jω − s)`, whose magnitude `|R| / √(σ² + (ω − ω_d)²)` falls to `1/√2` of the peak at
//! `|ω − ω_d| = σ`: the half-power half-bandwidth, in Hz `b = σ / 2π` (Ewins, *Modal Testing*,
//! 2nd ed., §4.3). A uniform or logarithmic grid of fixed spacing `Δ` misses a peak by up to
//! `1 − 1/√(1 + (Δ/2b)²)`, which for a lightly damped high mode is most of it. Here the points
//! around each pole are `f_d ± b sinh(k h)`, `k = 0 … K`, `h = 1/p`: the spacing at the peak is
//! `b/p` (`p` points per half-bandwidth), so the largest sampled value is at least
//! `1/√(1 + 1/(4p²)) ≈ 1 − 1/(8p²)` of the modal peak (p = 10: 0.125 %), and the spacing grows
//! in proportion to the distance from the peak (`sinh`), as the modal term's own scale does, out
//! to [`CLUSTER_HALF_WIDTHS`] half-bandwidths. A cluster stops where its spacing reaches the base
//! grid's, and a pole the base grid already resolves gets none, so the grid grows only where a
//! peak needs it.
//!
//! Poles without a peak in the range are skipped: rigid-body poles (`|s|` ≈ 0), real
//! (overdamped) poles, and poles whose cluster lies outside `[f_min, f_max]`. An undamped pole
//! (σ = 0, a singular frequency) gets the cluster of a pole with `b = 1e-4 f_d` and never the
//! pole frequency itself.

use num_complex::Complex64;

use super::frf::log_grid;
use super::state_space::AnalysisError;

/// Half-bandwidths either side of a pole covered by its cluster.
pub const CLUSTER_HALF_WIDTHS: f64 = 10.0;
/// Smallest half-bandwidth used for a pole, as a fraction of its damped frequency (undamped or
/// almost undamped poles).
pub const MIN_RELATIVE_HALF_WIDTH: f64 = 1e-4;
/// Points closer than this, relative to their frequency, are merged.
const MERGE_RELATIVE: f64 = 1e-9;

/// Settings of an adaptive grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveGrid {
    /// Lowest frequency, Hz (> 0).
    pub f_min_hz: f64,
    /// Highest frequency, Hz.
    pub f_max_hz: f64,
    /// Points of the logarithmic base grid.
    pub base_points: usize,
    /// Points per half-power half-bandwidth at each peak (`p` in the module docs).
    pub points_per_half_width: usize,
}

impl AdaptiveGrid {
    /// The largest relative shortfall of the sampled peak of a single modal term,
    /// `1 − 1/√(1 + 1/(4p²))` (module docs).
    pub fn peak_shortfall_bound(&self) -> f64 {
        let p = self.points_per_half_width.max(1) as f64;
        1.0 - 1.0 / (1.0 + 1.0 / (4.0 * p * p)).sqrt()
    }

    /// The grid for these poles (rad/s, either half of each conjugate pair or both), ascending,
    /// with the range's ends included.
    pub fn frequencies_hz(&self, poles: &[Complex64]) -> Result<Vec<f64>, AnalysisError> {
        if self.points_per_half_width == 0 {
            return Err(AnalysisError::InvalidArgument(
                "adaptive grid needs at least one point per half-bandwidth".into(),
            ));
        }
        let mut f = log_grid(self.f_min_hz, self.f_max_hz, self.base_points)?;
        for s in poles {
            self.push_cluster(*s, &mut f);
        }
        f.retain(|x| x.is_finite());
        f.sort_by(f64::total_cmp);
        f.dedup_by(|b, a| (*b - *a).abs() <= MERGE_RELATIVE * a.abs());
        Ok(f)
    }

    /// The finest grid of at most `max_points` points for these poles: the densities
    /// `points_per_half_width`, then half of it, … down to 1, each on a base grid of half the
    /// budget whose points the clusters leave unused are handed back to the base grid (a finer
    /// base only shortens the clusters, so the total stays within the budget). If no density
    /// fits, a log grid with the damped frequency of each peak added, narrowest first, up to half
    /// the budget. Returns the grid and the density used (0: that last grid, which samples a
    /// modal term's top only at the peaks it holds).
    pub fn frequencies_within(
        &self,
        poles: &[Complex64],
        max_points: usize,
    ) -> Result<(Vec<f64>, usize), AnalysisError> {
        let max_points = max_points.max(2);
        let mut p = self.points_per_half_width;
        while p >= 1 {
            let half = Self {
                base_points: (max_points / 2).max(2),
                points_per_half_width: p,
                ..*self
            };
            let first = half.frequencies_hz(poles)?;
            if first.len() <= max_points {
                let spare = max_points - first.len();
                let finer = Self {
                    base_points: half.base_points + spare,
                    ..half
                }
                .frequencies_hz(poles)?;
                return Ok(if finer.len() <= max_points {
                    (finer, p)
                } else {
                    (first, p)
                });
            }
            p /= 2;
        }
        Ok((self.peaks_only(poles, max_points)?, 0))
    }

    /// The last resort of [`Self::frequencies_within`]: a log grid plus the damped frequency of
    /// each in-range peak, the narrowest peaks first, up to half the budget (each such peak is
    /// then sampled at `f_d`, where its modal term is largest).
    fn peaks_only(
        &self,
        poles: &[Complex64],
        max_points: usize,
    ) -> Result<Vec<f64>, AnalysisError> {
        let mut peaks: Vec<(f64, f64)> = poles
            .iter()
            .filter_map(|&s| peak_of(s))
            .filter(|&(f_d, _)| f_d >= self.f_min_hz && f_d <= self.f_max_hz)
            .collect();
        peaks.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
        peaks.dedup_by(|b, a| (b.0 - a.0).abs() <= MERGE_RELATIVE * a.0);
        let k = peaks.len().min(max_points / 2);
        let mut f = log_grid(self.f_min_hz, self.f_max_hz, max_points - k)?;
        f.extend(peaks[..k].iter().map(|p| p.0));
        f.sort_by(f64::total_cmp);
        f.dedup_by(|b, a| (*b - *a).abs() <= MERGE_RELATIVE * a.abs());
        Ok(f)
    }

    /// `r − 1` of the base grid's ratio `r` between neighbours: its spacing at `f` is `f (r − 1)`.
    fn base_step_relative(&self) -> f64 {
        let span = (self.f_max_hz / self.f_min_hz).ln();
        (span / self.base_points.saturating_sub(1).max(1) as f64).exp_m1()
    }

    /// The cluster of pole `s`: `f_d ± b sinh(k h)` while that spacing, `b h cosh(k h)`, is finer
    /// than the base grid's there, and within [`CLUSTER_HALF_WIDTHS`] half-bandwidths. A pole the
    /// base grid already resolves (`b h` ≥ its spacing) adds nothing.
    fn push_cluster(&self, s: Complex64, out: &mut Vec<f64>) {
        let Some((f_d, sigma_hz)) = peak_of(s) else {
            return;
        };
        let b = sigma_hz.max(MIN_RELATIVE_HALF_WIDTH * f_d);
        let reach = CLUSTER_HALF_WIDTHS * b;
        if f_d + reach < self.f_min_hz || f_d - reach > self.f_max_hz {
            return;
        }
        let h = 1.0 / self.points_per_half_width as f64;
        let base_step = |f: f64| f * self.base_step_relative();
        if b * h >= base_step(f_d) {
            return;
        }
        let k_max = (CLUSTER_HALF_WIDTHS.asinh() / h).ceil() as usize;
        let in_range = |x: f64| x >= self.f_min_hz && x <= self.f_max_hz;
        if sigma_hz > 0.0 && in_range(f_d) {
            out.push(f_d);
        }
        for k in 1..=k_max {
            let (d, step) = (b * (k as f64 * h).sinh(), b * h * (k as f64 * h).cosh());
            if step >= base_step(f_d + d) {
                break;
            }
            for x in [f_d - d, f_d + d] {
                if in_range(x) {
                    out.push(x);
                }
            }
        }
    }
}

/// The damped frequency and the half-power half-bandwidth of pole `s` (rad/s), both in Hz,
/// `(|Im s|/2π, max(−Re s, 0)/2π)`; `None` for a pole without a peak on the frequency axis
/// (rigid-body, real or overdamped, or not finite).
fn peak_of(s: Complex64) -> Option<(f64, f64)> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let f_d = s.im.abs() / two_pi;
    let sigma_hz = (-s.re).max(0.0) / two_pi;
    (f_d.is_finite() && sigma_hz.is_finite() && f_d > sigma_hz && f_d > 0.0)
        .then_some((f_d, sigma_hz))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

    /// Receptance of an SDOF, `|1 / (ω_n² − ω² + 2jζω_nω)|`.
    fn sdof(f_n: f64, zeta: f64, f: f64) -> f64 {
        let (wn, w) = (TWO_PI * f_n, TWO_PI * f);
        1.0 / Complex64::new(wn * wn - w * w, 2.0 * zeta * wn * w).norm()
    }

    fn pole(f_n: f64, zeta: f64) -> Complex64 {
        let wn = TWO_PI * f_n;
        Complex64::new(-zeta * wn, wn * (1.0 - zeta * zeta).sqrt())
    }

    fn grid(p: usize) -> AdaptiveGrid {
        AdaptiveGrid {
            f_min_hz: 0.5,
            f_max_hz: 80.0,
            base_points: 200,
            points_per_half_width: p,
        }
    }

    /// The SDOF receptance peak is `1/(2ζ√(1−ζ²))/ω_n²` at `ω_n√(1−2ζ²)` (Ewins §2.2); the grid's
    /// largest sample falls short of it by at most the single-term bound plus ζ², the gap between
    /// the modal term and the second-order receptance near the peak (the conjugate term and the
    /// shift of the peak from ω_d to ω_n√(1−2ζ²)).
    #[test]
    fn every_sdof_peak_is_resolved_to_the_stated_bound() {
        for p in [4, 10] {
            let g = grid(p);
            for zeta in [1e-3, 1e-2, 0.05, 0.2] {
                for f_n in [0.7, 2.13, 9.3, 47.5, 79.0] {
                    let f = g.frequencies_hz(&[pole(f_n, zeta)]).unwrap();
                    let sampled = f.iter().map(|&x| sdof(f_n, zeta, x)).fold(0.0, f64::max);
                    let wn = TWO_PI * f_n;
                    let peak = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt()) / (wn * wn);
                    let shortfall = 1.0 - sampled / peak;
                    let bound = g.peak_shortfall_bound() + zeta * zeta;
                    assert!(
                        (-1e-12..=bound).contains(&shortfall),
                        "p {p} ζ {zeta} f {f_n}: shortfall {shortfall:e} > bound {bound:e}"
                    );
                }
            }
        }
    }

    /// The same peaks on the base log grid alone are missed by far more (the reason for the
    /// clusters): at ζ = 1e-3 and 200 points, most of the peak.
    #[test]
    fn a_log_grid_of_the_same_size_misses_light_peaks() {
        let g = grid(10);
        let (f_n, zeta) = (47.5, 1e-3);
        let adaptive = g.frequencies_hz(&[pole(f_n, zeta)]).unwrap();
        let log = log_grid(0.5, 80.0, adaptive.len()).unwrap();
        let peak = |f: &[f64]| f.iter().map(|&x| sdof(f_n, zeta, x)).fold(0.0, f64::max);
        assert!(
            peak(&log) < 0.5 * peak(&adaptive),
            "{} {}",
            peak(&log),
            peak(&adaptive)
        );
    }

    #[test]
    fn rigid_real_undamped_and_out_of_range_poles() {
        let g = grid(10);
        let base = g.frequencies_hz(&[]).unwrap();
        assert_eq!(base.len(), 200);
        let none = [
            Complex64::new(0.0, 0.0),
            Complex64::new(-30.0, 0.0),
            Complex64::new(-300.0, 100.0),
            pole(500.0, 0.01),
            pole(0.01, 0.01),
        ];
        assert_eq!(g.frequencies_hz(&none).unwrap(), base);
        // an undamped pole: a cluster, never the singular frequency itself
        let f = g
            .frequencies_hz(&[Complex64::new(0.0, TWO_PI * 10.0)])
            .unwrap();
        assert!(f.len() > base.len());
        assert!(f.iter().all(|&x| (x - 10.0).abs() > 1e-5 * 10.0));
        // conjugates give the same grid
        let p = pole(10.0, 0.02);
        assert_eq!(
            g.frequencies_hz(&[p]).unwrap(),
            g.frequencies_hz(&[p, p.conj()]).unwrap()
        );
    }

    /// Within a budget the grid never exceeds it, keeps the full density when it fits, lowers
    /// it when it does not (the peak bound then that of the lower density), and falls back to a
    /// log grid holding the narrowest peaks' damped frequencies when even one point per
    /// half-bandwidth does not fit.
    #[test]
    fn a_budget_is_never_exceeded_and_the_density_drops_to_fit() {
        let g = grid(10);
        let poles: Vec<Complex64> = [2.1, 4.3, 9.1, 14.7, 31.0, 62.0]
            .iter()
            .map(|&f| pole(f, 2e-3))
            .collect();
        let (wide, p_wide) = g.frequencies_within(&poles, 2000).unwrap();
        assert_eq!(p_wide, 10);
        assert!(wide.len() <= 2000);
        let (tight, p_tight) = g.frequencies_within(&poles, 120).unwrap();
        assert!(tight.len() <= 120, "{}", tight.len());
        assert!((1..10).contains(&p_tight), "density {p_tight}");
        // every peak still resolved to the lower density's bound (ζ² added, as above)
        let bound = AdaptiveGrid {
            points_per_half_width: p_tight,
            ..g
        }
        .peak_shortfall_bound()
            + 4e-6;
        for &f_n in &[2.1, 4.3, 9.1, 14.7, 31.0, 62.0] {
            let sampled = tight
                .iter()
                .map(|&x| sdof(f_n, 2e-3, x))
                .fold(0.0, f64::max);
            let wn = TWO_PI * f_n;
            let peak = 1.0 / (2.0 * 2e-3 * (1.0f64 - 4e-6).sqrt()) / (wn * wn);
            assert!(
                1.0 - sampled / peak <= bound,
                "{f_n} Hz: {}",
                1.0 - sampled / peak
            );
        }
        // 12 points: no cluster fits; 6 log points and the six damped frequencies
        let (last, p0) = g.frequencies_within(&poles, 12).unwrap();
        assert_eq!((last.len(), p0), (12, 0));
        for s in &poles {
            let f_d = s.im / TWO_PI;
            assert!(last.iter().any(|&x| (x - f_d).abs() < 1e-12 * f_d), "{f_d}");
        }
        let (few, _) = g.frequencies_within(&poles, 6).unwrap();
        assert_eq!(
            few.len(),
            6,
            "three log points and the three narrowest peaks"
        );
    }

    #[test]
    fn grid_is_ascending_within_range_and_refuses_zero_density() {
        let g = grid(10);
        let f = g
            .frequencies_hz(&[
                pole(0.5, 0.1),
                pole(80.0, 0.02),
                pole(10.0, 0.02),
                pole(10.1, 0.02),
            ])
            .unwrap();
        assert_eq!(f.first().copied(), Some(0.5));
        assert_eq!(f.last().copied(), Some(80.0));
        assert!(f.windows(2).all(|w| w[1] > w[0]));
        let bad = AdaptiveGrid {
            points_per_half_width: 0,
            ..g
        };
        assert!(bad.frequencies_hz(&[]).is_err());
    }
}
