//! The comfort report of a scenario: per flight condition and occupant, a_w per axis, a_v, the
//! ISO 2631-1 Annex C label, the paper's three levels, the dominant line and mode, and the worst
//! seat; plus the response spectra behind the app's views (Figs. 7–10).
//!
//! Loads come from the scenario's `operation` ([`crate::model::operation`]): in a flight
//! condition every turning rotor `r` applies its 1P load `L_r` (a complex 6-component load in
//! vehicle axes) at its speed `f_r` and, where it has one, its blade-passage load at `N_b f_r`.
//! At the contact node the response is the set of lines `A_i = Σ_r H_{i,r}(f_r) L_r`
//! ([`super::response`]); lines at equal frequency add as complex amplitudes, lines at distinct
//! frequencies in mean square (a long record), so `a_wi² = Σ_lines (|W_i(f)| |A_i(f)|)²/2`
//! (ISO 2631-1 §6.4 for a line spectrum) and `a_v = (Σ k_i² a_wi²)^½` (Eq. 6, seat surface: Wd,
//! Wd, Wk, k = 1).
//!
//! The spectra answer "what if every turning rotor ran at f": `A_i(f) = Σ_r H_{i,r}(f) L_r` with
//! the flight's 1P loads on the analysis grid, the paper's Fig. 7 generalised to any rotors,
//! loads and phases.

use super::AnalysesError;
use super::response::{
    OUTPUTS_PER_OCCUPANT, RotorResponse, Transfer, line_frequencies, seat_attachment,
    select_occupants,
};
use super::seat_response::{CoupledMode, seat_comfort_factors};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::adaptive_grid::AdaptiveGrid;
use crate::dynamics::frf::log_grid;
use crate::iso2631::comfort::{IsoComfort, PaperLevel, STANDARD_GRAVITY_M_S2};
use crate::iso2631::evaluation::{AxisFactors, SpectralLine, vector_sum, weighted_rms};
use crate::model::VehicleSpec;
use crate::model::operation::{Contact, FlightSpec, Harmonic, LoadLine, OperationSpec, RotorSpec};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

pub use super::response::occupants;

/// The whole report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// Scenario title.
    pub title: String,
    /// Where comfort is evaluated.
    pub contact: Contact,
    /// The rotors and their loads.
    pub rotors: Vec<RotorSpec>,
    /// One entry per flight condition of the operation.
    pub conditions: Vec<ConditionReport>,
    /// Elastic modes of the coupled vehicle.
    pub modes: Vec<CoupledMode>,
}

/// One flight condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConditionReport {
    /// The flight condition.
    pub flight: FlightSpec,
    /// Every rotor's state in this condition.
    pub rotors: Vec<RotorCondition>,
    /// The occupant with the largest a_v (the worst seat).
    pub worst_occupant: String,
    /// Its a_v, m/s².
    pub worst_a_v_m_s2: f64,
    /// One entry per occupant (seat component), in scenario order.
    pub occupants: Vec<OccupantReport>,
}

/// A rotor in one flight condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RotorCondition {
    /// Rotor name.
    pub rotor: String,
    /// Whether it turns.
    pub turning: bool,
    /// Speed, Hz.
    pub speed_hz: f64,
    /// Thrust-axis incidence, degrees.
    pub incidence_deg: f64,
}

/// Comfort of one occupant in one flight condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OccupantReport {
    /// Seat component name.
    pub occupant: String,
    /// The structure node the seat is attached to, if the scenario connects it.
    pub seat_node: Option<String>,
    /// Frequency-weighted RMS per axis x, y, z, m/s².
    pub a_w_m_s2: [f64; 3],
    /// Point vibration total value (Eq. 6), m/s².
    pub a_v_m_s2: f64,
    /// `a_v` in units of g (9.80665 m/s²).
    pub a_v_g: f64,
    /// ISO 2631-1 Annex C reaction ("a little uncomfortable", or a range in the overlaps).
    pub iso_label: String,
    /// The paper's level: comfortable (< 0.03 g), low comfort (≤ 0.13 g), uncomfortable.
    pub paper_level: String,
    /// Frequency of the line with the largest share of `a_v²`, Hz (NaN if there is no load).
    pub dominant_freq_hz: f64,
    /// Axis ("x", "y", "z") with the largest `k_i a_wi`.
    pub dominant_axis: String,
    /// The elastic mode nearest the dominant line (on a log-frequency scale), if any.
    pub dominant_mode: Option<CoupledMode>,
    /// The response lines after merging equal frequencies, ascending.
    pub lines: Vec<ResponseLine>,
}

/// One line of the response at the contact node.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ResponseLine {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Sources, e.g. `["wing_left/engine_inner 1P", …]`.
    pub sources: Vec<String>,
    /// Unweighted peak acceleration per axis, m/s².
    pub accel_m_s2: [f64; 3],
    /// Weighted peak acceleration `|W_i| |A_i|` per axis, m/s².
    pub weighted_m_s2: [f64; 3],
}

/// Response vs frequency of one occupant in one flight condition (1P loads, all engines at f).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OccupantSpectrum {
    /// Seat component name.
    pub occupant: String,
    /// Unweighted peak acceleration per axis at the seat pad, m/s².
    pub seat_accel_m_s2: [Vec<f64>; 3],
    /// Weighted peak acceleration per axis at the seat pad, m/s².
    pub seat_weighted_m_s2: [Vec<f64>; 3],
    /// Unweighted peak acceleration per axis at the floor under the seat, m/s².
    pub floor_accel_m_s2: [Vec<f64>; 3],
    /// Weighted peak acceleration per axis at the floor, m/s².
    pub floor_weighted_m_s2: [Vec<f64>; 3],
    /// Single-line comfort value `a_v(f)` at the contact node (RMS), m/s².
    pub a_v_m_s2: Vec<f64>,
}

/// Spectra of one flight condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlightSpectra {
    /// The flight condition.
    pub flight: FlightSpec,
    /// One entry per occupant.
    pub occupants: Vec<OccupantSpectrum>,
}

/// Report and spectra together (one FRF per flight condition serves both).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// The report.
    pub report: Report,
    /// The analysis grid, Hz (log-spaced).
    pub frequencies_hz: Vec<f64>,
    /// One entry per flight condition, in the report's order.
    pub spectra: Vec<FlightSpectra>,
}

/// The comfort report alone (what `uam-comfort report` prints).
pub fn report(
    spec: &VehicleSpec,
    system: &SecondOrderSystem,
    modes: &[CoupledMode],
) -> Result<Report, AnalysesError> {
    let op = spec.operation_or_default();
    let seats = select_occupants(spec, None)?;
    let response = RotorResponse::new(system, &op, &seats)?;
    evaluate_with(spec, &response, modes, &op, false).map(|e| e.report)
}

/// Report plus the response spectra on the operation's analysis grid.
pub fn evaluate(
    spec: &VehicleSpec,
    system: &SecondOrderSystem,
    modes: &[CoupledMode],
) -> Result<Evaluation, AnalysesError> {
    let op = spec.operation_or_default();
    let seats = select_occupants(spec, None)?;
    let response = RotorResponse::new(system, &op, &seats)?;
    evaluate_with(spec, &response, modes, &op, true)
}

/// The report (and with `with_spectra` the spectra) of `op` from a response model already
/// factorised for it; its occupants are the ones rated.
pub fn evaluate_with(
    spec: &VehicleSpec,
    response: &RotorResponse,
    modes: &[CoupledMode],
    op: &OperationSpec,
    with_spectra: bool,
) -> Result<Evaluation, AnalysesError> {
    let contact = op.analysis.contact;
    let grid = if with_spectra {
        spectrum_grid(op, response)?
    } else {
        Vec::new()
    };
    let grid_transfer = if with_spectra {
        Some(response.transfer(&grid)?)
    } else {
        None
    };
    let mut conditions = Vec::with_capacity(op.flights.len());
    let mut spectra = Vec::with_capacity(op.flights.len());
    for (f, flight) in op.flights.iter().enumerate() {
        let states = op.rotor_states(f);
        let lines = op.lines_of(&states);
        let occupants = rate_lines(spec, response, op, &lines, contact, modes)?;
        let (worst_occupant, worst_a_v_m_s2) = worst(&occupants);
        conditions.push(ConditionReport {
            flight: flight.clone(),
            rotors: states
                .iter()
                .map(|s| RotorCondition {
                    rotor: op.rotors[s.rotor].name.clone(),
                    turning: s.turning,
                    speed_hz: s.speed_hz,
                    incidence_deg: s.incidence_deg,
                })
                .collect(),
            worst_occupant,
            worst_a_v_m_s2,
            occupants,
        });
        if let Some(t) = &grid_transfer {
            let one_p: Vec<LoadLine> = lines
                .into_iter()
                .filter(|l| l.harmonic == Harmonic::OneP)
                .collect();
            spectra.push(FlightSpectra {
                flight: flight.clone(),
                occupants: (0..response.n_occupants())
                    .map(|o| occupant_spectrum(response, t, &one_p, o, contact))
                    .collect::<Result<_, _>>()?,
            });
        }
    }
    Ok(Evaluation {
        report: Report {
            title: spec.title.clone(),
            contact,
            rotors: op.rotors.clone(),
            conditions,
            modes: modes.to_vec(),
        },
        frequencies_hz: grid,
        spectra,
    })
}

/// Points per half-power half-bandwidth at each resonance of the spectra (peak shortfall of a
/// single modal term at most 0.125 %, [`AdaptiveGrid::peak_shortfall_bound`]).
pub const SPECTRUM_POINTS_PER_HALF_WIDTH: usize = 10;

/// The spectra's grid: `analysis.points` frequencies at most, placed by the adaptive grid
/// around the vehicle's poles ([`AdaptiveGrid::frequencies_within`]: every lightly damped peak
/// is sampled near its top instead of between two log points); the log grid when the response
/// has no modal form (no poles to place points by).
pub fn spectrum_grid(
    op: &OperationSpec,
    response: &RotorResponse,
) -> Result<Vec<f64>, AnalysesError> {
    let a = &op.analysis;
    match response.poles() {
        Some(poles) => Ok(AdaptiveGrid {
            f_min_hz: a.freq_min_hz,
            f_max_hz: a.freq_max_hz,
            base_points: a.points,
            points_per_half_width: SPECTRUM_POINTS_PER_HALF_WIDTH,
        }
        .frequencies_within(&poles, a.points)?
        .0),
        None => Ok(log_grid(a.freq_min_hz, a.freq_max_hz, a.points)?),
    }
}

/// Relative difference of two a_v below which seats count as equally bad (round-off: mirror-image
/// seats of a symmetric vehicle rate alike to ~1e-12, and the worst seat must not depend on it).
pub const WORST_SEAT_TIE: f64 = 1e-9;

/// The occupant with the largest a_v and that a_v (the first of those within [`WORST_SEAT_TIE`]
/// of each other; empty and NaN if none).
pub fn worst(occupants: &[OccupantReport]) -> (String, f64) {
    occupants
        .iter()
        .fold(None::<&OccupantReport>, |w, o| match w {
            Some(w) if o.a_v_m_s2 <= w.a_v_m_s2 * (1.0 + WORST_SEAT_TIE) => Some(w),
            _ => Some(o),
        })
        .map_or((String::new(), f64::NAN), |o| {
            (o.occupant.clone(), o.a_v_m_s2)
        })
}

/// Rates every occupant of `response` under the load lines `lines` (one flight condition, or a
/// study's variation of one): the comfort report entries, in occupant order.
pub fn rate_lines(
    spec: &VehicleSpec,
    response: &RotorResponse,
    op: &OperationSpec,
    lines: &[LoadLine],
    contact: Contact,
    modes: &[CoupledMode],
) -> Result<Vec<OccupantReport>, AnalysesError> {
    let factors = seat_comfort_factors()?;
    let items = contact_lines(response, op, lines, contact)?;
    items
        .iter()
        .enumerate()
        .map(|(o, items)| {
            let seat = &response.occupants[o];
            occupant_report(seat, seat_attachment(spec, seat), items, &factors, modes)
        })
        .collect()
}

/// A response line at one occupant's contact node: frequency (Hz), complex peak acceleration
/// along x, y, z (m/s²), and its source label.
pub type ContactLine = (f64, [Complex64; 3], String);

/// Per occupant, the contact-node response to each of `lines` (not yet merged).
pub fn contact_lines(
    response: &RotorResponse,
    op: &OperationSpec,
    lines: &[LoadLine],
    contact: Contact,
) -> Result<Vec<Vec<ContactLine>>, AnalysesError> {
    let (freqs, line_k) = line_frequencies(lines);
    let t = response.transfer(&freqs)?;
    let offset = contact_offset(contact);
    (0..response.n_occupants())
        .map(|o| {
            let outputs = response.line_responses(&t, lines, &line_k, o)?;
            Ok(lines
                .iter()
                .zip(&outputs)
                .map(|(l, out)| {
                    (
                        l.freq_hz,
                        std::array::from_fn(|i| out[offset + i]),
                        op.line_label(l),
                    )
                })
                .collect())
        })
        .collect()
}

/// Offset of the contact node's x output among an occupant's six outputs.
pub fn contact_offset(contact: Contact) -> usize {
    match contact {
        Contact::SeatPad => 0,
        Contact::Floor => 3,
    }
}

/// Merges response lines of equal frequency (complex sum: they are coherent), ascending.
pub fn merge_lines(items: &[ContactLine]) -> Vec<(SpectralLine, Vec<String>)> {
    let mut merged: Vec<(SpectralLine, Vec<String>)> = Vec::new();
    for (f, amplitude, name) in items {
        match merged
            .iter_mut()
            .find(|(l, _)| (l.freq_hz - f).abs() <= 1e-12 * f.abs())
        {
            Some((line, names)) => {
                for (acc, a) in line.amplitude.iter_mut().zip(amplitude) {
                    *acc += a;
                }
                names.push(name.clone());
            }
            None => merged.push((
                SpectralLine {
                    freq_hz: *f,
                    amplitude: *amplitude,
                },
                vec![name.clone()],
            )),
        }
    }
    merged.sort_by(|a, b| a.0.freq_hz.total_cmp(&b.0.freq_hz));
    merged
}

/// One occupant's entry from its contact-node response lines: lines at one frequency add
/// coherently, lines at distinct frequencies in mean square.
pub fn occupant_report(
    seat: &str,
    seat_node: Option<String>,
    items: &[ContactLine],
    factors: &AxisFactors,
    modes: &[CoupledMode],
) -> Result<OccupantReport, AnalysesError> {
    let merged = merge_lines(items);
    let spectral: Vec<SpectralLine> = merged.iter().map(|(l, _)| *l).collect();
    let a_w = weighted_rms(&spectral, factors)?;
    let a_v = vector_sum(&a_w, &factors.k);
    let lines: Vec<ResponseLine> = merged
        .into_iter()
        .map(|(l, names)| ResponseLine {
            freq_hz: l.freq_hz,
            sources: names,
            accel_m_s2: l.amplitude.map(|a| a.norm()),
            weighted_m_s2: std::array::from_fn(|i| {
                factors.weighting[i].magnitude(l.freq_hz) * l.amplitude[i].norm()
            }),
        })
        .collect();
    let share = |l: &ResponseLine| -> f64 {
        (0..3)
            .map(|i| (factors.k[i] * l.weighted_m_s2[i]).powi(2))
            .sum::<f64>()
    };
    let dominant = lines
        .iter()
        .filter(|l| share(l) > 0.0)
        .max_by(|a, b| share(a).total_cmp(&share(b)));
    let dominant_freq_hz = dominant.map_or(f64::NAN, |l| l.freq_hz);
    let dominant_axis = (0..3)
        .max_by(|&a, &b| (factors.k[a] * a_w[a]).total_cmp(&(factors.k[b] * a_w[b])))
        .map_or("z", |i| ["x", "y", "z"][i])
        .to_owned();
    let dominant_mode = dominant.and_then(|l| {
        modes
            .iter()
            .filter(|m| m.frequency_hz > 0.0)
            .min_by(|a, b| {
                let d = |m: &CoupledMode| (m.frequency_hz / l.freq_hz).ln().abs();
                d(a).total_cmp(&d(b))
            })
            .cloned()
    });
    Ok(OccupantReport {
        occupant: seat.to_owned(),
        seat_node,
        a_w_m_s2: a_w,
        a_v_m_s2: a_v,
        a_v_g: a_v / STANDARD_GRAVITY_M_S2,
        iso_label: IsoComfort::rate(a_v).label(),
        paper_level: PaperLevel::rate(a_v).label().to_owned(),
        dominant_freq_hz,
        dominant_axis,
        dominant_mode,
        lines,
    })
}

/// One occupant's spectra: at each frequency of `t`, every line of `one_p` moved to that
/// frequency and summed (coherent: all rotors at f with their loads and phases).
pub fn occupant_spectrum(
    response: &RotorResponse,
    t: &Transfer,
    one_p: &[LoadLine],
    occupant: usize,
    contact: Contact,
) -> Result<OccupantSpectrum, AnalysesError> {
    let factors = seat_comfort_factors()?;
    let freqs = t.frequencies_hz();
    let n = freqs.len();
    let mut seat_accel: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut seat_weighted: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut floor_accel: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut floor_weighted: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut a_v = Vec::with_capacity(n);
    let offset = contact_offset(contact);
    for (k, &f) in freqs.iter().enumerate() {
        let mut sum = [Complex64::new(0.0, 0.0); OUTPUTS_PER_OCCUPANT];
        for l in one_p {
            let out = response.response(t, k, l.rotor, &l.load, occupant)?;
            for (s, v) in sum.iter_mut().zip(out) {
                *s += v;
            }
        }
        let mut contact_ms = 0.0;
        for i in 0..3 {
            let w = factors.weighting[i].magnitude(f);
            let (s, fl) = (sum[i].norm(), sum[3 + i].norm());
            seat_accel[i].push(s);
            seat_weighted[i].push(w * s);
            floor_accel[i].push(fl);
            floor_weighted[i].push(w * fl);
            contact_ms += (factors.k[i] * w * sum[offset + i].norm()).powi(2) / 2.0;
        }
        a_v.push(contact_ms.sqrt());
    }
    Ok(OccupantSpectrum {
        occupant: response.occupants[occupant].clone(),
        seat_accel_m_s2: seat_accel,
        seat_weighted_m_s2: seat_weighted,
        floor_accel_m_s2: floor_accel,
        floor_weighted_m_s2: floor_weighted,
        a_v_m_s2: a_v,
    })
}
