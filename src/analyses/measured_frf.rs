//! A measured frequency response against the model's: a universal file's FRF or
//! transmissibility ([`FrequencyFunction`], dataset 58 function types 4 and 5) overlaid on the
//! model's `H(f)` from one input to one output, evaluated at the measured frequencies.
//!
//! The model side is the state space's exact frequency response ([`frf_fast`]: residues, or
//! the balanced Hessenberg path when the modal basis is ill-conditioned). A point at 0 Hz is
//! left out of the comparison (and counted): the state space of a free vehicle, or of a rig
//! driven by a prescribed base acceleration, has poles at `s = 0`.
//!
//! Correlation figures over the `K` compared points, `H_x` measured and `H_a` the model's:
//! - the frequency response assurance criterion (Heylen, Lammens & Sas, *Modal Analysis Theory
//!   and Testing*, KU Leuven 1997, §A.7):
//!   `FRAC = |Σ_k H_x(f_k)* H_a(f_k)|² / (Σ_k |H_x(f_k)|² · Σ_k |H_a(f_k)|²)`, 1 when the two
//!   differ by a complex scale factor only, less for a shifted resonance or a different shape;
//! - the largest relative magnitude difference `max_k ||H_a| − |H_x|| / |H_x|`;
//! - the frequency of the largest `|H|` of each on the grid, and the ratio of the two peaks.
//!
//! The units are checked where the file types them (records 9 and 10): a model output in
//! m/s² needs an acceleration numerator (specific data type 12), m/s velocity (11), m
//! displacement (8); a base-acceleration input an acceleration denominator (12), a force input
//! a force (13 excitation force, or 9 reaction force). Type 0 (unknown) and 1 (general) pass.

use num_complex::Complex64;

use crate::dynamics::SecondOrderSystem;
use crate::dynamics::frf::{FastFrf, FastMethod};
use crate::dynamics::state_space::{AnalysisError, Input, InputKind, Output, Quantity};
use crate::import::uff::FrequencyFunction;

/// Errors of an overlay.
#[derive(Debug, thiserror::Error)]
pub enum OverlayError {
    /// The file's units do not match the model's input or output.
    #[error("{file}:{line}: {field}: {reason}")]
    Units {
        file: String,
        line: usize,
        field: String,
        reason: String,
    },
    /// The file has no point above 0 Hz.
    #[error("{file}:{line}: dataset 58: no frequency above 0 Hz to compare")]
    NoPoints { file: String, line: usize },
    /// The model's response failed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
}

/// How well the model's response matches the measured one.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FrfComparison {
    /// Points compared (the file's points above 0 Hz).
    pub points: usize,
    /// Points of the file left out (at 0 Hz).
    pub excluded_points: usize,
    /// Frequency response assurance criterion, 0..1.
    pub frac: f64,
    /// `max_k ||H_a| − |H_x|| / |H_x|` (infinite if a measured `|H_x|` is 0 and the model's is
    /// not).
    pub max_magnitude_rel_diff: f64,
    /// Frequency of the largest measured `|H|`, Hz.
    pub peak_measured_hz: f64,
    /// Frequency of the largest model `|H|` on the same grid, Hz.
    pub peak_model_hz: f64,
    /// Largest model `|H|` over largest measured `|H|`.
    pub peak_magnitude_ratio: f64,
}

/// A measured function and the model's at its frequencies.
#[derive(Clone, Debug)]
pub struct FrfOverlay {
    /// Compared frequencies, Hz (the file's above 0 Hz).
    pub frequencies_hz: Vec<f64>,
    /// Measured `H` at those frequencies.
    pub measured: Vec<Complex64>,
    /// Model `H` at those frequencies.
    pub model: Vec<Complex64>,
    /// How the model's response was computed.
    pub method: FastMethod,
    /// The correlation figures.
    pub comparison: FrfComparison,
}

/// The model's response from `input` to `output` at the measured function's frequencies, and
/// the comparison.
pub fn overlay(
    sys: &SecondOrderSystem,
    measured: &FrequencyFunction,
    input: &Input,
    output: &Output,
) -> Result<FrfOverlay, OverlayError> {
    check_units(measured, input, output)?;
    let keep: Vec<usize> = (0..measured.frequencies_hz.len())
        .filter(|&k| measured.frequencies_hz[k] > 0.0)
        .collect();
    if keep.is_empty() {
        return Err(OverlayError::NoPoints {
            file: measured.file.clone(),
            line: measured.line,
        });
    }
    let frequencies_hz: Vec<f64> = keep.iter().map(|&k| measured.frequencies_hz[k]).collect();
    let values: Vec<Complex64> = keep.iter().map(|&k| measured.values[k]).collect();
    let solver = FastFrf::for_system(
        sys,
        std::slice::from_ref(input),
        std::slice::from_ref(output),
    )?;
    let (h, method) = (solver.evaluate(&frequencies_hz)?, solver.method());
    let model = h.response(0, 0);
    let mut comparison = compare(&frequencies_hz, &values, &model);
    comparison.excluded_points = measured.frequencies_hz.len() - keep.len();
    Ok(FrfOverlay {
        frequencies_hz,
        measured: values,
        model,
        method,
        comparison,
    })
}

/// The correlation figures of `model` against `measured` on `frequencies_hz` (equal lengths,
/// at least one point).
pub fn compare(
    frequencies_hz: &[f64],
    measured: &[Complex64],
    model: &[Complex64],
) -> FrfComparison {
    let cross: Complex64 = measured.iter().zip(model).map(|(x, a)| x.conj() * a).sum();
    let energy = |h: &[Complex64]| h.iter().map(Complex64::norm_sqr).sum::<f64>();
    let denom = energy(measured) * energy(model);
    let frac = if denom > 0.0 {
        cross.norm_sqr() / denom
    } else {
        0.0
    };
    let max_magnitude_rel_diff = measured
        .iter()
        .zip(model)
        .map(|(x, a)| (a.norm() - x.norm()).abs() / x.norm())
        .filter(|d| !d.is_nan())
        .fold(0.0, f64::max);
    let peak = |h: &[Complex64]| {
        (0..h.len()).fold(0, |best, k| {
            if h[k].norm() > h[best].norm() {
                k
            } else {
                best
            }
        })
    };
    let (kx, ka) = (peak(measured), peak(model));
    FrfComparison {
        points: measured.len(),
        excluded_points: 0,
        frac,
        max_magnitude_rel_diff,
        peak_measured_hz: frequencies_hz[kx],
        peak_model_hz: frequencies_hz[ka],
        peak_magnitude_ratio: model[ka].norm() / measured[kx].norm(),
    }
}

/// UFF specific data types (records 9 and 10) a model signal may be typed as.
fn output_specs(output: &Output) -> (&'static [i64], &'static str) {
    match output.quantity {
        Quantity::Acceleration => (&[12], "an acceleration (12)"),
        Quantity::Velocity => (&[11], "a velocity (11)"),
        Quantity::Displacement => (&[8], "a displacement (8)"),
    }
}

fn input_specs(input: &Input) -> (&'static [i64], &'static str) {
    match input.kind {
        InputKind::BaseAcceleration(_) => (&[12], "a base acceleration (12)"),
        InputKind::Loads(_) => (&[13, 9], "a force (13 or 9)"),
    }
}

/// Whether the file's typed units (records 9 and 10) allow comparing it with the model's
/// `output / input`; the error names the record, its line and what would match.
pub fn check_units(
    measured: &FrequencyFunction,
    input: &Input,
    output: &Output,
) -> Result<(), OverlayError> {
    let checks = [
        (
            9,
            "numerator",
            measured.numerator_spec,
            output_specs(output),
            &output.signal.name,
        ),
        (
            10,
            "denominator",
            measured.denominator_spec,
            input_specs(input),
            &input.signal.name,
        ),
    ];
    for (record, what, spec, (allowed, expected), name) in checks {
        if !matches!(spec, 0 | 1) && !allowed.contains(&spec) {
            return Err(OverlayError::Units {
                file: measured.file.clone(),
                line: measured.record_line(record),
                field: format!("dataset 58 record {record} ({what} specific data type)"),
                reason: format!(
                    "{spec}, but the model's {name} is {expected}: choose a matching {}",
                    if record == 9 { "output" } else { "input" }
                ),
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FRAC of a response against itself times a complex factor is 1, against a response on
    /// disjoint frequencies 0, and against a copy with the resonance moved well below 1.
    #[test]
    fn frac_is_one_for_a_scaled_copy_and_drops_for_a_shifted_peak() {
        let f: Vec<f64> = (1..400).map(|k| k as f64 * 0.05).collect();
        let sdof = |fn_hz: f64| -> Vec<Complex64> {
            f.iter()
                .map(|&x| {
                    let r = x / fn_hz;
                    Complex64::new(1.0, 0.0) / Complex64::new(1.0 - r * r, 0.1 * r)
                })
                .collect()
        };
        let h = sdof(5.0);
        let scaled: Vec<Complex64> = h.iter().map(|v| v * Complex64::new(0.0, 2.0)).collect();
        let c = compare(&f, &h, &scaled);
        assert!((c.frac - 1.0).abs() < 1e-14, "{}", c.frac);
        assert!((c.max_magnitude_rel_diff - 1.0).abs() < 1e-12);
        assert!((c.peak_magnitude_ratio - 2.0).abs() < 1e-12);
        // Disjoint supports: the cross sum is 0, so FRAC is 0 exactly.
        let half = |first: bool| -> Vec<Complex64> {
            (0..h.len())
                .map(|k| {
                    if (k < h.len() / 2) == first {
                        h[k]
                    } else {
                        Complex64::new(0.0, 0.0)
                    }
                })
                .collect()
        };
        assert_eq!(compare(&f, &half(true), &half(false)).frac, 0.0);
        // A 10 % frequency shift at 5 % damping: 0.524 measured, far from 1.
        let shifted = compare(&f, &h, &sdof(5.5));
        assert!(shifted.frac < 0.6, "{}", shifted.frac);
        assert_eq!(shifted.peak_measured_hz, 5.0);
        assert_eq!(shifted.peak_model_hz, 5.5);
    }
}
