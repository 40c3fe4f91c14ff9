//! Transient response of a scenario: the inputs of a schedule (rotor loads following their
//! speeds, gusts; [`super::schedule`]) or of a load record ([`super::load_csv`]) as state-space
//! inputs, and the seat signals that the ISO 2631-1 rating reads.
//!
//! The simulation itself is [`crate::dynamics::time_response`] (exact first-order hold); this
//! module only decides which inputs and outputs the state space has and how `u(t)` is filled.

use super::AnalysesError;
use super::response::occupants;
use super::schedule::{LoadHistory, gust_shape};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::signals::{resolve_input, resolve_output};
use crate::dynamics::state_space::{Input, Output, StateSpace};
use crate::model::VehicleSpec;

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
