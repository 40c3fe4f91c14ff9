//! Transient response of a scenario: the inputs of a schedule (rotor loads following their
//! speeds, gusts; [`super::schedule`]) or of a load record ([`super::load_csv`]) as state-space
//! inputs, and the seat signals that the ISO 2631-1 rating reads.
//!
//! The simulation itself is [`crate::dynamics::time_response`] (exact first-order hold); this
//! module only decides which inputs and outputs the state space has and how `u(t)` is filled.

use super::AnalysesError;
use super::response::occupants;
use super::schedule::{
    AmplitudeScaling, GustSpec, LoadHistory, RotorSpeedSchedule, ScheduleSpec, gust_shape,
};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::signals::{resolve_input, resolve_output};
use crate::dynamics::state_space::{Input, Output, StateSpace, build_state_space};
use crate::dynamics::time_response::{discretise_foh, simulate};
use crate::iso2631::rating::{Rating, RatingOptions, rate_record};
use crate::iso2631::signal_csv::{CsvOptions, uniform_record};
use crate::model::VehicleSpec;
use crate::model::operation::OperationSpec;

/// Load-component suffixes in the order of a 6-component load.
const LOAD_SUFFIX: [&str; 6] = ["fx", "fy", "fz", "mx", "my", "mz"];
/// Output suffixes of the three translations.
const ACCEL_SUFFIX: [&str; 3] = ["ux", "uy", "uz"];

/// The state-space inputs of a [`LoadHistory`]: one nodal input per node and load component that
/// a rotor line or a gust loads, and where each line and gust writes.
#[derive(Clone, Debug)]
pub struct ScheduleInputs {
    /// The inputs, in column order.
    pub inputs: Vec<Input>,
    line_cols: Vec<[Option<usize>; 6]>,
    gust_cols: Vec<[Option<usize>; 6]>,
}

impl ScheduleInputs {
    /// Builds the inputs of `history` on `sys` (every node checked, naming its field).
    pub fn new(sys: &SecondOrderSystem, history: &LoadHistory) -> Result<Self, AnalysesError> {
        let mut keys: Vec<(String, usize)> = Vec::new();
        let mut inputs = Vec::new();
        let mut column = |node: &str, d: usize, field: &str| -> Result<usize, AnalysesError> {
            if let Some(k) = keys.iter().position(|(n, c)| n == node && *c == d) {
                return Ok(k);
            }
            let name = format!("{node}/{}", LOAD_SUFFIX[d]);
            let input = resolve_input(sys, field, &name)
                .map_err(|e| AnalysesError::InvalidParameter(e.to_string()))?;
            keys.push((node.to_owned(), d));
            inputs.push(input);
            Ok(keys.len() - 1)
        };
        let mut line_cols = Vec::with_capacity(history.lines.len());
        for line in &history.lines {
            let mut cols = [None; 6];
            for (d, l) in line.load.iter().enumerate() {
                if l.norm() > 0.0 {
                    let field = format!("operation.rotors[{}].node", line.rotor);
                    cols[d] = Some(column(&line.node, d, &field)?);
                }
            }
            line_cols.push(cols);
        }
        let mut gust_cols = Vec::with_capacity(history.gusts.len());
        for (i, g) in history.gusts.iter().enumerate() {
            let mut cols = [None; 6];
            for (d, v) in g.force_n.iter().chain(&g.moment_n_m).enumerate() {
                if *v != 0.0 {
                    cols[d] = Some(column(&g.node, d, &format!("gusts[{i}].node"))?);
                }
            }
            gust_cols.push(cols);
        }
        if inputs.is_empty() {
            return Err(AnalysesError::InvalidParameter(
                "the schedule loads nothing: every rotor is stopped or unloaded and there is no gust"
                    .into(),
            ));
        }
        Ok(Self {
            inputs,
            line_cols,
            gust_cols,
        })
    }

    /// Adds the loads of every line and gust at `t_s` into `u` (one entry per input).
    pub fn sample(&self, history: &LoadHistory, t_s: f64, u: &mut [f64]) {
        for (line, cols) in history.lines.iter().zip(&self.line_cols) {
            let load = history.line_load_at(line, t_s);
            add_load(&load, cols, u);
        }
        for (g, cols) in history.gusts.iter().zip(&self.gust_cols) {
            let s = gust_shape(g, t_s);
            if s != 0.0 {
                let load: [f64; 6] = std::array::from_fn(|d| {
                    s * if d < 3 {
                        g.force_n[d]
                    } else {
                        g.moment_n_m[d - 3]
                    }
                });
                add_load(&load, cols, u);
            }
        }
    }
}

fn add_load(load: &[f64; 6], cols: &[Option<usize>; 6], u: &mut [f64]) {
    for (d, c) in cols.iter().enumerate() {
        if let Some(slot) = c.and_then(|c| u.get_mut(c)) {
            *slot += load[d];
        }
    }
}

/// The seat signals an ISO 2631-1 rating reads: the first occupant's contact node (the
/// operation's `analysis.contact`, seat pad by default) along x, y, z, as absolute accelerations.
/// Axes the state space cannot give (a seat rig's x and y move with the prescribed base) are
/// left out.
#[derive(Clone, Debug)]
pub struct SeatSignals {
    /// Occupant (seat component).
    pub occupant: String,
    /// Node within the seat (`seat_pad` or `floor`).
    pub node: String,
    /// `(axis index 0..3, output)`.
    pub axes: Vec<(usize, Output)>,
}

/// The seat signals of `spec` (see [`SeatSignals`]); `None` without a seat component.
pub fn seat_signals(spec: &VehicleSpec, sys: &SecondOrderSystem) -> Option<SeatSignals> {
    let occupant = occupants(spec).into_iter().next()?;
    let node = spec
        .operation_or_default()
        .analysis
        .contact
        .node()
        .to_owned();
    let axes: Vec<(usize, Output)> = ACCEL_SUFFIX
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            resolve_output(sys, "rating", &format!("{occupant}/{node}/{s}"))
                .ok()
                .map(|o| (i, o))
        })
        .collect();
    (!axes.is_empty()).then_some(SeatSignals {
        occupant,
        node,
        axes,
    })
}

/// Whether output row `o` of `ss` is identically zero (an axis the model does not move).
pub fn output_is_zero(ss: &StateSpace, o: usize) -> bool {
    (0..ss.c.ncols()).all(|j| ss.c[(o, j)] == 0.0) && (0..ss.d.ncols()).all(|j| ss.d[(o, j)] == 0.0)
}

/// Events the app offers for any scenario (`docs/time-domain.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PresetEvent {
    /// The rotors of group `lift` (every rotor if there is no such group) stop over 10 s, from
    /// 2 s to 12 s, loads ∝ speed², in the `transition` flight (else the first); 20 s.
    LiftRotorsStop,
    /// Every rotor spins up from 0 to its flight speed over 10 s, loads ∝ speed²; 15 s.
    SpinUp,
    /// A 0.5 s, 1 kN vertical `1 − cos` gust at the first rotor's hub at 1 s; 6 s.
    Gust,
}

impl PresetEvent {
    /// All events, in display order.
    pub const ALL: [PresetEvent; 3] = [
        PresetEvent::LiftRotorsStop,
        PresetEvent::SpinUp,
        PresetEvent::Gust,
    ];

    /// Label shown in pickers.
    pub fn label(self) -> &'static str {
        match self {
            PresetEvent::LiftRotorsStop => "lift rotors stop over 10 s",
            PresetEvent::SpinUp => "spin-up over 10 s",
            PresetEvent::Gust => "1 − cos gust at a hub",
        }
    }

    /// The schedule of this event for operation `op`.
    pub fn schedule(self, op: &OperationSpec) -> ScheduleSpec {
        let flight_of = |name: &str| {
            op.flight_index(name)
                .or((!op.flights.is_empty()).then_some(0))
                .and_then(|i| op.flights.get(i))
                .map(|f| f.name.clone())
        };
        let first = flight_of("");
        let speeds = |flight: Option<&String>| -> Vec<f64> {
            let i = flight.and_then(|n| op.flight_index(n)).unwrap_or(0);
            op.rotor_states(i).iter().map(|s| s.speed_hz).collect()
        };
        match self {
            PresetEvent::LiftRotorsStop => {
                let flight = flight_of("transition");
                let sp = speeds(flight.as_ref());
                let has_lift = op.rotors.iter().any(|r| r.group == "lift");
                let rotors = op
                    .rotors
                    .iter()
                    .zip(&sp)
                    .filter(|(r, _)| !has_lift || r.group == "lift")
                    .map(|(r, f)| RotorSpeedSchedule {
                        select: r.name.clone(),
                        speed_hz: vec![[0.0, *f], [2.0, *f], [12.0, 0.0]],
                    })
                    .collect();
                ScheduleSpec {
                    flight,
                    duration_s: Some(20.0),
                    amplitude: AmplitudeScaling::SpeedSquared,
                    rotors,
                    gusts: Vec::new(),
                }
            }
            PresetEvent::SpinUp => {
                let sp = speeds(first.as_ref());
                ScheduleSpec {
                    rotors: op
                        .rotors
                        .iter()
                        .zip(&sp)
                        .map(|(r, f)| RotorSpeedSchedule {
                            select: r.name.clone(),
                            speed_hz: vec![[0.0, 0.0], [10.0, *f]],
                        })
                        .collect(),
                    flight: first,
                    duration_s: Some(15.0),
                    amplitude: AmplitudeScaling::SpeedSquared,
                    gusts: Vec::new(),
                }
            }
            PresetEvent::Gust => ScheduleSpec {
                flight: first,
                duration_s: Some(6.0),
                amplitude: AmplitudeScaling::Constant,
                // Every rotor stopped except through the gust: zero-speed knots.
                rotors: op
                    .rotors
                    .iter()
                    .map(|r| RotorSpeedSchedule {
                        select: r.name.clone(),
                        speed_hz: vec![[0.0, 0.0]],
                    })
                    .collect(),
                gusts: op
                    .rotors
                    .first()
                    .map(|r| GustSpec {
                        node: r.node.clone(),
                        force_n: [0.0, 0.0, 1000.0],
                        moment_n_m: [0.0; 3],
                        start_s: 1.0,
                        duration_s: 0.5,
                    })
                    .into_iter()
                    .collect(),
            },
        }
    }
}

/// The seat's response to a schedule and its ISO 2631-1 rating (what the app's Transient tab
/// shows).
#[derive(Clone, Debug)]
pub struct SeatTransient {
    /// Sample rate, Hz (max(256, 10 × the highest line)).
    pub sample_rate_hz: f64,
    /// Seat accelerations x, y, z (m/s²); `None` for an axis the model does not move.
    pub axes: [Option<Vec<f64>>; 3],
    /// The rating (`None` with the reason when the record cannot be rated).
    pub rating: Result<Rating, String>,
    /// Modes above the Nyquist frequency (count).
    pub modes_above_nyquist: usize,
    /// The compiled schedule (speeds and lines, for a Campbell plot).
    pub history: LoadHistory,
    /// Occupant and node rated.
    pub occupant: String,
}

/// Simulates `schedule` on the scenario and rates the first occupant's seat signals exactly as
/// `uam-comfort simulate` does (same record builder, same rating options).
pub fn seat_transient(
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
    schedule: &ScheduleSpec,
) -> Result<SeatTransient, AnalysesError> {
    let bad = |e: String| AnalysesError::InvalidParameter(e);
    let history =
        LoadHistory::new(&spec.operation_or_default(), schedule).map_err(|e| bad(e.to_string()))?;
    let inputs = ScheduleInputs::new(sys, &history)?;
    let seat = seat_signals(spec, sys)
        .ok_or_else(|| bad("the scenario has no seat signal to rate".into()))?;
    let outputs: Vec<Output> = seat.axes.iter().map(|(_, o)| o.clone()).collect();
    let ss = build_state_space(sys, &inputs.inputs, &outputs)?;
    let fs = (10.0 * history.max_line_freq_hz()).max(256.0).ceil();
    let n = (history.duration_s * fs * (1.0 + 1e-12)).floor() as usize + 1;
    crate::model::budget::check_simulation_size("transient", ss.a.nrows(), ss.b.ncols(), 4, n)
        .map_err(|e| bad(e.to_string()))?;
    let disc = discretise_foh(&ss, fs)?;
    let mut times = Vec::with_capacity(n);
    let mut data: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    let live: Vec<(usize, usize)> = seat
        .axes
        .iter()
        .enumerate()
        .filter(|(row, _)| !output_is_zero(&ss, *row))
        .map(|(row, (axis, _))| (row, *axis))
        .collect();
    simulate(
        &disc,
        0.0,
        n,
        |t, u| inputs.sample(&history, t, u),
        |_, t, y| {
            times.push(t);
            for &(row, axis) in &live {
                data[axis].push(y[row]);
            }
        },
    )?;
    let lines: Vec<usize> = (0..times.len()).map(|k| k + 2).collect();
    let rating = uniform_record(times, &lines, data.clone(), 1, &CsvOptions::default())
        .map_err(|e| e.to_string())
        .and_then(|r| rate_record(&r, &RatingOptions::default()).map_err(|e| e.to_string()));
    Ok(SeatTransient {
        sample_rate_hz: fs,
        axes: data.map(|v| (!v.is_empty()).then_some(v)),
        rating,
        modes_above_nyquist: disc.above_nyquist.len(),
        history,
        occupant: format!("{}/{}", seat.occupant, seat.node),
    })
}
