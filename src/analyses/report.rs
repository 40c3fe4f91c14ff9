//! The comfort report of a scenario: per flight condition and occupant, a_w per axis, a_v, the
//! ISO 2631-1 Annex C label, the paper's three levels, the dominant line and mode; plus the
//! response spectra behind the app's views (Figs. 7–10).
//!
//! Loads come from the scenario's `operation` ([`crate::model::operation`]): engine `e` applies
//! a 1P thrust `T_e e^{iφ_e}` at `f_e` and optionally a blade-passage thrust `T_bp,e e^{i N_b φ_e}`
//! at `N_b f_e`, along the flight's thrust direction. At the contact node the response is the set
//! of lines `A_i = Σ_e T_e e^{iφ_e} H_{i,e}(f_e)`; lines at equal frequency add as complex
//! amplitudes, lines at distinct frequencies in mean square (a long record), so
//! `a_wi² = Σ_lines (|W_i(f)| |A_i(f)|)²/2` (ISO 2631-1 §6.4 for a line spectrum) and
//! `a_v = (Σ k_i² a_wi²)^½` (Eq. 6, seat surface: Wd, Wd, Wk, k = 1).
//!
//! The spectra answer "what if every engine ran at f": `A_i(f) = Σ_e T_e e^{iφ_e} H_{i,e}(f)` on
//! the analysis grid (1P loads only), the paper's Fig. 7 generalised to any thrusts and phases.

use super::AnalysesError;
use super::seat_response::{CoupledMode, seat_comfort_factors};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::frf::{Frf, HessenbergFrf, frf_fast, log_grid};
use crate::dynamics::state_space::{Axis, Input, NodeRef, Output, Signal, build_state_space};
use crate::iso2631::comfort::{IsoComfort, PaperLevel, STANDARD_GRAVITY_M_S2};
use crate::iso2631::evaluation::{AxisFactors, SpectralLine, vector_sum, weighted_rms};
use crate::model::operation::{Contact, EngineSpec, FlightSpec, OperationSpec};
use crate::model::{ComponentSpec, VehicleSpec};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The whole report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// Scenario title.
    pub title: String,
    /// Where comfort is evaluated.
    pub contact: Contact,
    /// The engines' loads used.
    pub engines: Vec<EngineSpec>,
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
    /// One entry per occupant (seat component), in scenario order.
    pub occupants: Vec<OccupantReport>,
}

/// Comfort of one occupant in one flight condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OccupantReport {
    /// Seat component name.
    pub occupant: String,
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

/// Seat components of the scenario: the occupants.
pub fn occupants(spec: &VehicleSpec) -> Vec<String> {
    spec.components
        .iter()
        .filter(|c| matches!(c.model, ComponentSpec::Seat(_)))
        .map(|c| c.name.clone())
        .collect()
}

/// Axis order of the outputs per occupant: seat pad x, y, z, floor x, y, z.
const OUTPUTS_PER_OCCUPANT: usize = 6;

fn node_ref(system: &SecondOrderSystem, name: &str, path: &str) -> Result<NodeRef, AnalysesError> {
    let (component, node) = name.split_once('/').ok_or_else(|| {
        AnalysesError::InvalidParameter(format!(
            "{path}: must be '<component>/<node>', got '{name}'"
        ))
    })?;
    if !system
        .nodes
        .iter()
        .any(|n| n.component == component && n.node == node)
    {
        return Err(AnalysesError::InvalidParameter(format!(
            "{path}: the vehicle has no node '{name}'"
        )));
    }
    Ok(NodeRef::new(component, node))
}

/// The comfort report alone (what `uam-comfort report` prints).
pub fn report(
    spec: &VehicleSpec,
    system: &SecondOrderSystem,
    modes: &[CoupledMode],
) -> Result<Report, AnalysesError> {
    let op = spec.operation_or_default();
    evaluate_with(spec, system, modes, &op, false).map(|e| e.report)
}

/// Report plus the response spectra on the operation's analysis grid.
pub fn evaluate(
    spec: &VehicleSpec,
    system: &SecondOrderSystem,
    modes: &[CoupledMode],
) -> Result<Evaluation, AnalysesError> {
    let op = spec.operation_or_default();
    evaluate_with(spec, system, modes, &op, true)
}

fn evaluate_with(
    spec: &VehicleSpec,
    system: &SecondOrderSystem,
    modes: &[CoupledMode],
    op: &OperationSpec,
    with_spectra: bool,
) -> Result<Evaluation, AnalysesError> {
    op.validate()
        .map_err(|e| AnalysesError::InvalidParameter(e.to_string()))?;
    if op.engines.is_empty() {
        return Err(AnalysesError::NoEngines);
    }
    let seats = occupants(spec);
    if seats.is_empty() {
        return Err(AnalysesError::InvalidParameter(
            "the scenario has no seat component (no occupant to rate)".to_owned(),
        ));
    }
    let hubs = op
        .engines
        .iter()
        .enumerate()
        .map(|(i, e)| node_ref(system, &e.node, &format!("operation.engines[{i}].node")))
        .collect::<Result<Vec<_>, _>>()?;
    let mut outputs = Vec::with_capacity(seats.len() * OUTPUTS_PER_OCCUPANT);
    for seat in &seats {
        for node in ["seat_pad", "floor"] {
            node_ref(system, &format!("{seat}/{node}"), "occupant")?;
            for axis in [Axis::X, Axis::Y, Axis::Z] {
                outputs.push(Output::acceleration(seat, node, axis));
            }
        }
    }
    let contact_offset = match op.analysis.contact {
        Contact::SeatPad => 0,
        Contact::Floor => 3,
    };
    // Line frequencies: 1P of every engine, and N_b/rev where a blade-passage load is given.
    let mut sources: Vec<(usize, f64, Complex64, String)> = Vec::new();
    for (e, engine) in op.engines.iter().enumerate() {
        let phase = engine.phase_deg.to_radians();
        sources.push((
            e,
            engine.speed_hz,
            Complex64::from_polar(engine.thrust_1p_n, phase),
            format!("{} 1P", engine.node),
        ));
        if engine.blade_passage_thrust_n > 0.0 {
            let nb = f64::from(engine.blades);
            sources.push((
                e,
                nb * engine.speed_hz,
                Complex64::from_polar(engine.blade_passage_thrust_n, nb * phase),
                format!("{} {}P", engine.node, engine.blades),
            ));
        }
    }
    let line_freqs: Vec<f64> = sources.iter().map(|s| s.1).collect();
    let grid = if with_spectra {
        log_grid(
            op.analysis.freq_min_hz,
            op.analysis.freq_max_hz,
            op.analysis.points,
        )?
    } else {
        Vec::new()
    };
    let mut all_freqs = line_freqs.clone();
    all_freqs.extend_from_slice(&grid);
    let factors = seat_comfort_factors()?;

    // One state space for every flight condition: per engine a unit force along x and along z;
    // a flight's unit thrust is `cos α · H_x + sin α · H_z` (linearity), so A is factored once.
    let inputs: Vec<Input> = hubs
        .iter()
        .flat_map(|h| [Axis::X, Axis::Z].map(|axis| Input::nodal(&h.component, &h.node, axis)))
        .collect();
    let ss = build_state_space(system, &inputs, &outputs)?;
    // A free vehicle's A is defective (rigid-body Jordan blocks): the modal method would be tried
    // and refused, so go straight to the Hessenberg method.
    let frf_xz = if system.base.is_none() {
        HessenbergFrf::new(&ss)?.evaluate(&all_freqs)?
    } else {
        frf_fast(&ss, &all_freqs)?.0
    };
    let n_e = hubs.len();
    let mut conditions = Vec::with_capacity(op.flights.len());
    let mut spectra = Vec::with_capacity(op.flights.len());
    for flight in &op.flights {
        let a = flight.incidence_deg.to_radians();
        let (cx, cz) = (a.cos(), a.sin());
        let n_out = outputs.len();
        let mut values = Vec::with_capacity(all_freqs.len() * n_out * n_e);
        for k in 0..all_freqs.len() {
            for o in 0..n_out {
                for e in 0..n_e {
                    values.push(cx * frf_xz.get(k, o, 2 * e) + cz * frf_xz.get(k, o, 2 * e + 1));
                }
            }
        }
        let frf = Frf {
            frequencies_hz: all_freqs.clone(),
            inputs: hubs
                .iter()
                .map(|h| Signal {
                    name: format!("{}/{}/thrust", h.component, h.node),
                    unit: "N".to_owned(),
                })
                .collect(),
            outputs: frf_xz.outputs.clone(),
            values,
        };
        let occupant_reports = seats
            .iter()
            .enumerate()
            .map(|(s, seat)| {
                occupant_report(
                    seat,
                    &frf,
                    s * OUTPUTS_PER_OCCUPANT + contact_offset,
                    &sources,
                    &factors,
                    modes,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        conditions.push(ConditionReport {
            flight: flight.clone(),
            occupants: occupant_reports,
        });
        if with_spectra {
            let thrusts: Vec<Complex64> = op
                .engines
                .iter()
                .map(|e| Complex64::from_polar(e.thrust_1p_n, e.phase_deg.to_radians()))
                .collect();
            spectra.push(FlightSpectra {
                flight: flight.clone(),
                occupants: seats
                    .iter()
                    .enumerate()
                    .map(|(s, seat)| {
                        occupant_spectrum(
                            seat,
                            &frf,
                            line_freqs.len(),
                            s * OUTPUTS_PER_OCCUPANT,
                            contact_offset,
                            &thrusts,
                            &factors,
                        )
                    })
                    .collect(),
            });
        }
    }
    Ok(Evaluation {
        report: Report {
            title: spec.title.clone(),
            contact: op.analysis.contact,
            engines: op.engines.clone(),
            conditions,
            modes: modes.to_vec(),
        },
        frequencies_hz: grid,
        spectra,
    })
}

fn occupant_report(
    seat: &str,
    frf: &Frf,
    first_output: usize,
    sources: &[(usize, f64, Complex64, String)],
    factors: &AxisFactors,
    modes: &[CoupledMode],
) -> Result<OccupantReport, AnalysesError> {
    // Lines per source (frequency index k = source index), merged by equal frequency.
    let mut merged: Vec<(SpectralLine, Vec<String>)> = Vec::new();
    for (k, (e, f, t, name)) in sources.iter().enumerate() {
        let amplitude: [Complex64; 3] =
            std::array::from_fn(|i| *t * frf.get(k, first_output + i, *e));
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
                    amplitude,
                },
                vec![name.clone()],
            )),
        }
    }
    merged.sort_by(|a, b| a.0.freq_hz.total_cmp(&b.0.freq_hz));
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

#[allow(clippy::too_many_arguments)]
fn occupant_spectrum(
    seat: &str,
    frf: &Frf,
    first_grid_index: usize,
    first_output: usize,
    contact_offset: usize,
    thrusts: &[Complex64],
    factors: &AxisFactors,
) -> OccupantSpectrum {
    let n = frf.frequencies_hz.len() - first_grid_index;
    let mut seat_accel: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut seat_weighted: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut floor_accel: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut floor_weighted: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut a_v = Vec::with_capacity(n);
    for k in first_grid_index..frf.frequencies_hz.len() {
        let f = frf.frequencies_hz[k];
        let amp = |o: usize| -> f64 {
            thrusts
                .iter()
                .enumerate()
                .map(|(e, t)| *t * frf.get(k, first_output + o, e))
                .sum::<Complex64>()
                .norm()
        };
        let mut contact_ms = 0.0;
        for i in 0..3 {
            let w = factors.weighting[i].magnitude(f);
            let (s, fl) = (amp(i), amp(3 + i));
            seat_accel[i].push(s);
            seat_weighted[i].push(w * s);
            floor_accel[i].push(fl);
            floor_weighted[i].push(w * fl);
            let c = if contact_offset == 0 { s } else { fl };
            contact_ms += (factors.k[i] * w * c).powi(2) / 2.0;
        }
        a_v.push(contact_ms.sqrt());
    }
    OccupantSpectrum {
        occupant: seat.to_owned(),
        seat_accel_m_s2: seat_accel,
        seat_weighted_m_s2: seat_weighted,
        floor_accel_m_s2: floor_accel,
        floor_weighted_m_s2: floor_weighted,
        a_v_m_s2: a_v,
    }
}
