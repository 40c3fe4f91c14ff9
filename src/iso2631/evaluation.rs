//! Frequency-domain evaluation (ISO 2631-1 §6.4–6.5; the paper's Eqs. 3–7): weighted RMS per axis
//! from a line spectrum and the vector sum with the multiplying factors of each contact location.
//!
//! A line spectrum is a set of sinusoids `a(t) = Re{A_i e^{j 2π f_i t}}` with complex *peak*
//! amplitudes `A_i` per axis. Lines at distinct frequencies are orthogonal over a long time, so
//!
//! `a_w = [Σ_i (|W(f_i)| |A_i| / √2)²]^½`  (ISO 2631-1 §6.1 in spectral form; paper Eq. 6)
//!
//! Two lines at the *same* frequency are not orthogonal: their complex amplitudes are summed
//! first (so two equal lines in antiphase cancel). [`weighted_rms`] merges lines whose frequencies
//! are equal to within a relative 1e-12 before summing powers.
//!
//! Vector sum (ISO 2631-1 §6.5): `a_v = (k_x² a_wx² + k_y² a_wy² + k_z² a_wz²)^½`.
//! The factors depend on the contact location and on the purpose: comfort (§8.2, Annex C) and
//! health (§7.2, seat surface only) are separate [`Purpose`]s and never mixed.

use super::Weighting;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Translational (or, for [`Location::SeatRotation`], rotational) axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Axis {
    /// Fore-aft (x) or roll (rx).
    X,
    /// Lateral (y) or pitch (ry).
    Y,
    /// Vertical (z) or yaw (rz).
    Z,
}

impl Axis {
    /// All axes in x, y, z order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// Lower-case name ("x").
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    /// Index 0, 1, 2.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// Contact location of a seated person (ISO 2631-1 §8.2.2 and Figure 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Location {
    /// Seat surface, translations (Wd, Wd, Wk).
    SeatSurface,
    /// Seat back, translations (Wc, Wd, Wd).
    SeatBack,
    /// Feet, translations (Wk, Wk, Wk).
    Feet,
    /// Seat surface, rotations rx, ry, rz (We); accelerations in rad/s², factors in m/rad.
    SeatRotation,
}

impl Location {
    /// All locations (for pickers).
    pub const ALL: [Location; 4] = [
        Location::SeatSurface,
        Location::SeatBack,
        Location::Feet,
        Location::SeatRotation,
    ];

    /// Short name ("seat", "back", "feet", "rotation").
    pub fn name(self) -> &'static str {
        match self {
            Location::SeatSurface => "seat",
            Location::SeatBack => "back",
            Location::Feet => "feet",
            Location::SeatRotation => "rotation",
        }
    }
}

/// What the evaluation is for: the factors differ, and a value of one kind is never compared with
/// limits of the other.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Purpose {
    /// Comfort (ISO 2631-1 §8.2).
    Comfort,
    /// Health (ISO 2631-1 §7.2; seat surface only).
    Health,
}

/// Weighting and multiplying factor per axis for one location and purpose.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxisFactors {
    /// Location these factors belong to.
    pub location: Location,
    /// Purpose these factors belong to.
    pub purpose: Purpose,
    /// Frequency weighting per axis (x, y, z).
    pub weighting: [Weighting; 3],
    /// Multiplying factor k per axis (dimensionless; m/rad for rotations).
    pub k: [f64; 3],
}

/// Errors of the frequency-domain evaluation.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum EvaluationError {
    /// ISO 2631-1 §7.2 gives health factors for the seat surface only.
    #[error("ISO 2631-1 gives health factors only for the seat surface, not for '{0}'")]
    NoHealthFactors(&'static str),
    /// A line frequency is negative, NaN or infinite.
    #[error("spectral line {index}: frequency must be finite and >= 0 Hz, got {freq_hz}")]
    BadFrequency {
        /// Index of the line.
        index: usize,
        /// The offending frequency.
        freq_hz: f64,
    },
    /// An amplitude is NaN or infinite.
    #[error("spectral line {index}: amplitude must be finite")]
    BadAmplitude {
        /// Index of the line.
        index: usize,
    },
}

impl AxisFactors {
    /// The factors of ISO 2631-1 §7.2.3 (health) and §8.2.2 (comfort) for `location`.
    pub fn new(location: Location, purpose: Purpose) -> Result<AxisFactors, EvaluationError> {
        use Weighting::{Wc, Wd, We, Wk};
        let (weighting, k) = match (location, purpose) {
            (Location::SeatSurface, Purpose::Comfort) => ([Wd, Wd, Wk], [1.0, 1.0, 1.0]),
            (Location::SeatSurface, Purpose::Health) => ([Wd, Wd, Wk], [1.4, 1.4, 1.0]),
            (Location::SeatBack, Purpose::Comfort) => ([Wc, Wd, Wd], [0.8, 0.5, 0.4]),
            (Location::Feet, Purpose::Comfort) => ([Wk, Wk, Wk], [0.25, 0.25, 0.4]),
            (Location::SeatRotation, Purpose::Comfort) => ([We, We, We], [0.63, 0.4, 0.2]),
            (other, Purpose::Health) => return Err(EvaluationError::NoHealthFactors(other.name())),
        };
        Ok(AxisFactors {
            location,
            purpose,
            weighting,
            k,
        })
    }
}

/// One sinusoidal line: frequency and complex peak amplitude per axis (m/s², or rad/s² for
/// rotations).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpectralLine {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Complex peak amplitude per axis (x, y, z).
    pub amplitude: [Complex64; 3],
}

/// Frequency-weighted RMS per axis, `a_w = [Σ (|W(f_i)| |A_i|/√2)²]^½`, with the weightings of
/// `factors` (the multiplying factors are *not* applied here). Lines at equal frequencies are
/// summed as complex amplitudes first.
pub fn weighted_rms(
    lines: &[SpectralLine],
    factors: &AxisFactors,
) -> Result<[f64; 3], EvaluationError> {
    for (index, line) in lines.iter().enumerate() {
        if !line.freq_hz.is_finite() || line.freq_hz < 0.0 {
            return Err(EvaluationError::BadFrequency {
                index,
                freq_hz: line.freq_hz,
            });
        }
        if line
            .amplitude
            .iter()
            .any(|a| !a.re.is_finite() || !a.im.is_finite())
        {
            return Err(EvaluationError::BadAmplitude { index });
        }
    }
    let merged = merge_equal_frequencies(lines);
    let mut mean_square = [0.0; 3];
    for line in &merged {
        for (axis, ms) in mean_square.iter_mut().enumerate() {
            let w = factors.weighting[axis].magnitude(line.freq_hz);
            let rms = w * line.amplitude[axis].norm() / std::f64::consts::SQRT_2;
            *ms += rms * rms;
        }
    }
    Ok(mean_square.map(f64::sqrt))
}

/// Lines sorted by frequency with equal frequencies (relative 1e-12) merged by complex addition.
fn merge_equal_frequencies(lines: &[SpectralLine]) -> Vec<SpectralLine> {
    let mut sorted = lines.to_vec();
    sorted.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    let mut merged: Vec<SpectralLine> = Vec::with_capacity(sorted.len());
    for line in sorted {
        match merged.last_mut() {
            Some(last)
                if (last.freq_hz - line.freq_hz).abs()
                    <= 1e-12 * last.freq_hz.abs().max(line.freq_hz.abs()) =>
            {
                for axis in 0..3 {
                    last.amplitude[axis] += line.amplitude[axis];
                }
            }
            _ => merged.push(line),
        }
    }
    merged
}

/// Vector sum `a_v = (Σ k_i² a_wi²)^½` (ISO 2631-1 §6.5).
pub fn vector_sum(a_w: &[f64; 3], k: &[f64; 3]) -> f64 {
    a_w.iter()
        .zip(k)
        .map(|(a, k)| (k * a) * (k * a))
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn line(freq_hz: f64, z: Complex64) -> SpectralLine {
        let zero = Complex64::new(0.0, 0.0);
        SpectralLine {
            freq_hz,
            amplitude: [zero, zero, z],
        }
    }

    /// One sinusoid: a_w = |W(f)| A/√2 (paper Eq. 6), exact to rounding.
    #[test]
    fn single_line_is_weighted_amplitude_over_root_two() {
        let f = AxisFactors::new(Location::SeatSurface, Purpose::Comfort).unwrap();
        let a = weighted_rms(&[line(8.0, Complex64::new(0.0, 2.0))], &f).unwrap();
        let expected = Weighting::Wk.magnitude(8.0) * 2.0 / std::f64::consts::SQRT_2;
        assert!((a[2] - expected).abs() < 1e-14);
        assert_eq!(a[0], 0.0);
    }

    /// Equal frequencies add as complex amplitudes: antiphase lines cancel, in-phase lines double.
    #[test]
    fn equal_frequency_lines_sum_as_complex_amplitudes() {
        let f = AxisFactors::new(Location::SeatSurface, Purpose::Comfort).unwrap();
        let one = Complex64::new(1.0, 0.0);
        let cancel = weighted_rms(&[line(10.0, one), line(10.0, -one)], &f).unwrap();
        assert!(cancel[2].abs() < 1e-15);
        let double = weighted_rms(&[line(10.0, one), line(10.0, one)], &f).unwrap();
        let single = weighted_rms(&[line(10.0, one)], &f).unwrap();
        assert!((double[2] - 2.0 * single[2]).abs() < 1e-14);
    }

    /// Distinct frequencies add in power (RSS).
    #[test]
    fn distinct_lines_add_in_power() {
        let f = AxisFactors::new(Location::SeatSurface, Purpose::Comfort).unwrap();
        let one = Complex64::new(1.0, 0.0);
        let both = weighted_rms(&[line(10.0, one), line(10.2, one)], &f).unwrap();
        let a = weighted_rms(&[line(10.0, one)], &f).unwrap()[2];
        let b = weighted_rms(&[line(10.2, one)], &f).unwrap()[2];
        assert!((both[2] - (a * a + b * b).sqrt()).abs() < 1e-14);
    }

    /// ISO 2631-1 §7.2.3 / §8.2.2 factors; health is defined for the seat surface only.
    #[test]
    fn factors_of_each_location() {
        let seat_h = AxisFactors::new(Location::SeatSurface, Purpose::Health).unwrap();
        assert_eq!(seat_h.k, [1.4, 1.4, 1.0]);
        let back = AxisFactors::new(Location::SeatBack, Purpose::Comfort).unwrap();
        assert_eq!(
            back.weighting,
            [Weighting::Wc, Weighting::Wd, Weighting::Wd]
        );
        assert_eq!(back.k, [0.8, 0.5, 0.4]);
        let feet = AxisFactors::new(Location::Feet, Purpose::Comfort).unwrap();
        assert_eq!(feet.k, [0.25, 0.25, 0.4]);
        let rot = AxisFactors::new(Location::SeatRotation, Purpose::Comfort).unwrap();
        assert_eq!(rot.k, [0.63, 0.4, 0.2]);
        assert_eq!(
            AxisFactors::new(Location::Feet, Purpose::Health),
            Err(EvaluationError::NoHealthFactors("feet"))
        );
    }

    /// Bad lines are typed errors, not NaN results.
    #[test]
    fn rejects_bad_lines() {
        let f = AxisFactors::new(Location::SeatSurface, Purpose::Comfort).unwrap();
        let bad = line(-1.0, Complex64::new(1.0, 0.0));
        assert!(matches!(
            weighted_rms(&[bad], &f),
            Err(EvaluationError::BadFrequency { index: 0, .. })
        ));
        let nan = line(1.0, Complex64::new(f64::NAN, 0.0));
        assert!(matches!(
            weighted_rms(&[nan], &f),
            Err(EvaluationError::BadAmplitude { index: 0 })
        ));
    }

    proptest! {
        /// a_w is homogeneous of degree 1 in the amplitudes.
        #[test]
        fn a_w_scales_linearly(scale in 0.0f64..100.0, f1 in 0.1f64..80.0, f2 in 0.1f64..80.0,
                               re in -3.0f64..3.0, im in -3.0f64..3.0) {
            let f = AxisFactors::new(Location::SeatSurface, Purpose::Comfort).unwrap();
            let z = Complex64::new(re, im);
            let base = weighted_rms(&[line(f1, z), line(f2, z)], &f).unwrap()[2];
            let scaled = weighted_rms(&[line(f1, z * scale), line(f2, z * scale)], &f).unwrap()[2];
            prop_assert!((scaled - scale * base).abs() <= 1e-12 * (1.0 + scale * base));
        }

        /// a_v ≥ k_i a_wi for every axis (a sum of non-negative squares).
        #[test]
        fn a_v_dominates_each_axis(ax in 0.0f64..10.0, ay in 0.0f64..10.0, az in 0.0f64..10.0) {
            for loc in Location::ALL {
                let f = AxisFactors::new(loc, Purpose::Comfort).unwrap();
                let a = [ax, ay, az];
                let av = vector_sum(&a, &f.k);
                for (ai, ki) in a.iter().zip(&f.k) {
                    prop_assert!(av >= ki * ai - 1e-12);
                }
            }
        }
    }
}
