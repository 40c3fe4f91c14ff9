//! Transient response of a scenario: the inputs of a schedule (rotor loads following their
//! speeds, gusts; [`super::schedule`]) or of a load record ([`super::load_csv`]) as state-space
//! inputs, and the seat signals that the ISO 2631-1 rating reads.
//!
//! The simulation itself is [`crate::dynamics::time_response`] (exact first-order hold); this
//! module only decides which inputs and outputs the state space has and how `u(t)` is filled.

use super::AnalysesError;
use super::load_csv::{LoadRecord, RecordCursor, accel_as_load_record, read_load_csv};
use super::response::occupants;
use super::schedule::{
    AmplitudeScaling, GustSpec, LoadHistory, RotorSpeedSchedule, ScheduleSpec, gust_shape,
};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::node_motion::{MotionRecorder, MotionReplay, NodeMotionMap};
use crate::dynamics::signals::{resolve_input, resolve_output};
use crate::dynamics::state_space::{Input, Output, StateSpace, build_state_space, state_model};
use crate::dynamics::time_response::{
    Discretised, Simulator, SimulatorState, discretise_foh, sample_time_s,
};
use crate::iso2631::rating::{Rating, RatingOptions, rate_record};
use crate::iso2631::signal_csv::{AccelRecord, CsvOptions, uniform_record};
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
    /// 4 s to 14 s (as `assets/schedules/lift-cruise-transition.json`), loads ∝ speed², in the `transition` flight (else the first); 20 s.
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
                        speed_hz: vec![[0.0, *f], [4.0, *f], [14.0, 0.0]],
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

/// The seat's response to a schedule or a load record and its ISO 2631-1 rating (what the app's
/// Transient tab shows).
#[derive(Clone, Debug)]
pub struct SeatTransient {
    /// Sample rate, Hz (max(256, 10 × the highest line)).
    pub sample_rate_hz: f64,
    /// Time of the first sample, s.
    pub t0_s: f64,
    /// Seat accelerations x, y, z (m/s²); `None` for an axis the model does not move.
    pub axes: [Option<Vec<f64>>; 3],
    /// The rating (`None` with the reason when the record cannot be rated).
    pub rating: Result<Rating, String>,
    /// Modes above the Nyquist frequency (count).
    pub modes_above_nyquist: usize,
    /// The compiled schedule (speeds and lines, for a Campbell plot); `None` for a load record.
    pub history: Option<LoadHistory>,
    /// Occupant and node rated.
    pub occupant: String,
    /// Frames of every node's motion, when the job recorded them
    /// ([`SeatTransientJob::record_motion`]).
    pub motion: Option<MotionReplay>,
}

/// Simulates `schedule` on the scenario and rates the first occupant's seat signals exactly as
/// `uam-comfort simulate` does (same record builder, same rating options).
pub fn seat_transient(
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
    schedule: &ScheduleSpec,
) -> Result<SeatTransient, AnalysesError> {
    let mut job = SeatTransientJob::schedule(spec, sys, schedule)?;
    while job.advance(usize::MAX)? {}
    Ok(job.finish())
}

/// A load record and the state-space inputs its columns drive (column `(i, _)` drives
/// `inputs[i]`).
#[derive(Clone, Debug)]
pub struct RecordInputs {
    /// The inputs.
    pub inputs: Vec<Input>,
    /// The record.
    pub record: LoadRecord,
}

/// The scenario's inputs resolved on `sys`, with the names a load or PSD column may give each:
/// the scenario's own name and the state-space signal name (`frf --input` accepts both).
pub fn scenario_inputs(
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
) -> Result<(Vec<Input>, Vec<Vec<String>>), AnalysesError> {
    let inputs = spec
        .inputs
        .iter()
        .enumerate()
        .map(|(i, name)| {
            resolve_input(sys, &format!("inputs[{i}]"), name)
                .map_err(|e| AnalysesError::InvalidParameter(e.to_string()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let names = spec
        .inputs
        .iter()
        .zip(&inputs)
        .map(|(n, i)| vec![n.clone(), i.signal.name.clone()])
        .collect();
    Ok((inputs, names))
}

/// A load record in CSV ([`read_load_csv`]) with the scenario's inputs it names.
pub fn load_record_inputs(
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
    text: &str,
) -> Result<RecordInputs, AnalysesError> {
    let (inputs, names) = scenario_inputs(spec, sys)?;
    let record = read_load_csv(text.as_bytes(), &names)
        .map_err(|e| AnalysesError::InvalidParameter(e.to_string()))?;
    Ok(RecordInputs { inputs, record })
}

/// A measured floor acceleration as the prescribed acceleration of base `base` (the scenario's
/// only base when `None`): its x, y, z axes drive the inputs `<base>/ux`, `<base>/uy`,
/// `<base>/uz` (m/s²), the scenario's own inputs when it lists them, added otherwise. The
/// scenario's other inputs stay zero.
pub fn base_accel_inputs(
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
    base: Option<&str>,
    accel: &AccelRecord,
) -> Result<RecordInputs, AnalysesError> {
    let bad = AnalysesError::ScenarioLacks;
    let names: Vec<&str> = spec.bases.iter().map(|b| b.name.as_str()).collect();
    let base = match base {
        Some(b) if names.contains(&b) => b,
        Some(b) => {
            return Err(bad(format!(
                "base '{b}': the scenario has no such base (bases: {})",
                if names.is_empty() {
                    "none".to_owned()
                } else {
                    names.join(", ")
                }
            )));
        }
        None => match names.as_slice() {
            [one] => *one,
            [] => {
                return Err(bad(
                    "the scenario has no base (`bases`) for a floor acceleration to drive".into(),
                ));
            }
            _ => {
                return Err(bad(format!(
                    "the scenario has {} bases ({}): name the one the acceleration drives",
                    names.len(),
                    names.join(", ")
                )));
            }
        },
    };
    let (mut inputs, _) = scenario_inputs(spec, sys)?;
    let mut columns = [None; 3];
    for (axis, column) in columns.iter_mut().enumerate() {
        if accel.axes[axis].is_none() {
            continue;
        }
        let name = format!("{base}/{}", ACCEL_SUFFIX[axis]);
        let input =
            resolve_input(sys, "base acceleration", &name).map_err(|e| bad(e.to_string()))?;
        let k = match inputs
            .iter()
            .position(|i| i.signal.name == input.signal.name)
        {
            Some(k) => k,
            None => {
                inputs.push(input);
                inputs.len() - 1
            }
        };
        *column = Some(k);
    }
    Ok(RecordInputs {
        inputs,
        record: accel_as_load_record(accel, columns),
    })
}

/// Simulates a load record on the scenario (at the record's mean sample rate, over its span) and
/// rates the seat signals as [`seat_transient`] does.
pub fn seat_transient_record(
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
    rec: &RecordInputs,
) -> Result<SeatTransient, AnalysesError> {
    let mut job = SeatTransientJob::record(spec, sys, rec.clone())?;
    while job.advance(usize::MAX)? {}
    Ok(job.finish())
}

/// What drives a [`SeatTransientJob`].
#[derive(Clone, Debug)]
enum Source {
    /// A compiled schedule and its inputs.
    Schedule(Box<(LoadHistory, ScheduleInputs)>),
    /// A load record and its inputs, with the interpolation cursor's position.
    Record(RecordInputs, usize),
}

/// A seat transient that runs in bounded chunks ([`SeatTransientJob::advance`]): the simulation
/// and rating of [`seat_transient`] and [`seat_transient_record`] (which run one to the end), for
/// a caller that must stay responsive or be able to stop (the app: a frame's worth of samples
/// at a time in the browser, a worker thread natively). The discretisation (one matrix
/// exponential) happens in the constructor.
#[derive(Clone, Debug)]
pub struct SeatTransientJob {
    source: Source,
    seat: SeatSignals,
    /// `(output row, axis)` of the seat axes the model moves.
    live: Vec<(usize, usize)>,
    disc: Discretised,
    state: SimulatorState,
    fs: f64,
    t0: f64,
    n: usize,
    k: usize,
    times: Vec<f64>,
    data: [Vec<f64>; 3],
    u: Vec<f64>,
    y: Vec<f64>,
    inputs: Vec<Input>,
    motion: Option<MotionRecorder>,
}

impl SeatTransientJob {
    /// A schedule's job: sample rate max(256 Hz, 10 × the highest line), its duration.
    pub fn schedule(
        spec: &VehicleSpec,
        sys: &SecondOrderSystem,
        schedule: &ScheduleSpec,
    ) -> Result<Self, AnalysesError> {
        let history = LoadHistory::new(&spec.operation_or_default(), schedule)
            .map_err(|e| AnalysesError::InvalidParameter(e.to_string()))?;
        let inputs = ScheduleInputs::new(sys, &history)?;
        let fs = (10.0 * history.max_line_freq_hz()).max(256.0).ceil();
        let n = (history.duration_s * fs * (1.0 + 1e-12)).floor() as usize + 1;
        let list = inputs.inputs.clone();
        Self::new(
            spec,
            sys,
            &list,
            (fs, 0.0, n),
            Source::Schedule(Box::new((history, inputs))),
        )
    }

    /// A load record's job: the record's mean sample rate, its span.
    pub fn record(
        spec: &VehicleSpec,
        sys: &SecondOrderSystem,
        rec: RecordInputs,
    ) -> Result<Self, AnalysesError> {
        let t = &rec.record.t_s;
        let (first, last) = match (t.first(), t.last()) {
            (Some(a), Some(b)) if t.len() >= 2 && b > a => (*a, *b),
            _ => {
                return Err(AnalysesError::InvalidParameter(
                    "the record needs at least 2 samples".into(),
                ));
            }
        };
        let timing = ((t.len() - 1) as f64 / (last - first), first, t.len());
        let inputs = rec.inputs.clone();
        Self::new(spec, sys, &inputs, timing, Source::Record(rec, 0))
    }

    fn new(
        spec: &VehicleSpec,
        sys: &SecondOrderSystem,
        inputs: &[Input],
        (fs, t0, n): (f64, f64, usize),
        source: Source,
    ) -> Result<Self, AnalysesError> {
        let bad = |e: String| AnalysesError::InvalidParameter(e);
        let seat = seat_signals(spec, sys)
            .ok_or_else(|| bad("the scenario has no seat signal to rate".into()))?;
        let outputs: Vec<Output> = seat.axes.iter().map(|(_, o)| o.clone()).collect();
        let ss = build_state_space(sys, inputs, &outputs)?;
        crate::model::budget::check_simulation_size("transient", ss.a.nrows(), ss.b.ncols(), 4, n)
            .map_err(|e| bad(e.to_string()))?;
        let live: Vec<(usize, usize)> = seat
            .axes
            .iter()
            .enumerate()
            .filter(|(row, _)| !output_is_zero(&ss, *row))
            .map(|(row, (axis, _))| (row, *axis))
            .collect();
        let disc = discretise_foh(&ss, fs)?;
        let mut data: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
        for &(_, axis) in &live {
            data[axis].reserve(n);
        }
        Ok(Self {
            u: vec![0.0; inputs.len()],
            y: vec![0.0; outputs.len()],
            source,
            seat,
            live,
            state: Simulator::new(&disc).suspend(),
            disc,
            fs,
            t0,
            n,
            k: 0,
            times: Vec::with_capacity(n),
            data,
            inputs: inputs.to_vec(),
            motion: None,
        })
    }

    /// Also records every node's motion, about `frames_per_s` frames per second of record
    /// ([`crate::dynamics::node_motion`]), relative to the mean axes of the rigid-body modes
    /// `rigid_shapes` (in `sys`' coordinates; none for a grounded model). Call before the first
    /// [`Self::advance`] (later, the frames start where the run is).
    pub fn record_motion(
        &mut self,
        sys: &SecondOrderSystem,
        rigid_shapes: &[Vec<f64>],
        frames_per_s: f64,
    ) -> Result<(), AnalysesError> {
        let model = state_model(sys, &self.inputs)?;
        let map = NodeMotionMap::new(sys, &model, rigid_shapes)?;
        self.motion = Some(MotionRecorder::new(
            map,
            (self.fs, self.t0, self.n),
            frames_per_s,
        ));
        Ok(())
    }

    /// Simulates at most `max_samples` more samples; `Ok(true)` while samples remain.
    pub fn advance(&mut self, max_samples: usize) -> Result<bool, AnalysesError> {
        let end = self.n.min(self.k.saturating_add(max_samples));
        let mut sim = Simulator::resume(&self.disc, std::mem::take(&mut self.state));
        let mut cursor = match &self.source {
            Source::Record(rec, i) => Some(RecordCursor::starting_at(&rec.record, *i)),
            Source::Schedule(_) => None,
        };
        while self.k < end {
            let t = sample_time_s(self.t0, self.fs, self.k);
            self.u.iter_mut().for_each(|v| *v = 0.0);
            match (&self.source, cursor.as_mut()) {
                (_, Some(c)) => c.sample(t, &mut self.u),
                (Source::Schedule(b), None) => b.1.sample(&b.0, t, &mut self.u),
                (Source::Record(..), None) => {}
            }
            sim.push(&self.u, &mut self.y)?;
            if let Some(m) = self.motion.as_mut() {
                m.sample(self.k, sim.state(), &self.u);
            }
            self.times.push(t);
            for &(row, axis) in &self.live {
                self.data[axis].push(self.y[row]);
            }
            self.k += 1;
        }
        let position = cursor.map(|c| c.position());
        self.state = sim.suspend();
        if let (Source::Record(_, i), Some(p)) = (&mut self.source, position) {
            *i = p;
        }
        Ok(self.k < self.n)
    }

    /// Multiply-adds per sample (`n_z² + n_z n_u + n_y (n_z + n_u)`), to size a chunk.
    pub fn cost_per_sample(&self) -> usize {
        let (nz, nu, ny) = (self.disc.n_states(), self.u.len(), self.y.len());
        let motion = self
            .motion
            .as_ref()
            .map_or(0, |m| m.cost_per_frame() / m.stride());
        nz * nz + nz * nu + ny * (nz + nu) + motion
    }

    /// Fraction of the samples simulated, 0..1.
    pub fn progress(&self) -> f64 {
        self.k as f64 / self.n.max(1) as f64
    }

    /// The result (the samples simulated so far, all of them after the last
    /// [`SeatTransientJob::advance`]) and its rating.
    pub fn finish(self) -> SeatTransient {
        let lines: Vec<usize> = (0..self.times.len()).map(|k| k + 2).collect();
        let rating = uniform_record(
            self.times,
            &lines,
            self.data.clone(),
            1,
            &CsvOptions::default(),
        )
        .map_err(|e| e.to_string())
        .and_then(|r| rate_record(&r, &RatingOptions::default()).map_err(|e| e.to_string()));
        SeatTransient {
            sample_rate_hz: self.fs,
            t0_s: self.t0,
            axes: self.data.map(|v| (!v.is_empty()).then_some(v)),
            rating,
            modes_above_nyquist: self.disc.above_nyquist.len(),
            history: match self.source {
                Source::Schedule(b) => Some(b.0),
                Source::Record(..) => None,
            },
            occupant: format!("{}/{}", self.seat.occupant, self.seat.node),
            motion: self.motion.map(MotionRecorder::finish),
        }
    }
}
