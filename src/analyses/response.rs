//! The response of the occupants to the rotors' hub loads: one state space and one factorisation
//! for every flight condition and every study.
//!
//! The state space has one input per hub node and load component that some rotor loads in some
//! flight condition (a unit force or moment in vehicle axes), and six outputs per occupant: the
//! absolute accelerations of its `seat_pad` and `floor` nodes along x, y, z. By linearity the
//! response of output `o` to a load line `L` (complex 6-component load at hub `h`, frequency `f`) is
//! `Σ_d H_{o,(h,d)}(f) L_d`, and the response to several lines at one frequency is the sum of
//! theirs (superposition). The factorisation ([`FastFrf`]: modal residues with the rigid-body
//! block in closed form, or the balanced Hessenberg form when the modal basis is ill-conditioned
//! (in physical or undamped-modal coordinates, whichever is closer to the direct solve:
//! `FastFrf::for_system`),
//! see [`RotorResponse::method`]) is computed once, and any set of frequencies is evaluated from
//! it.

use super::AnalysesError;
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::frf::{FastFrf, FastMethod, Frf};
use crate::dynamics::state_space::{Axis, Input, NodeRef, Output};
use crate::model::operation::{LoadLine, OperationSpec};
use crate::model::{ComponentSpec, ConnectionSpec, VehicleSpec};
use num_complex::Complex64;

/// Outputs per occupant: seat pad x, y, z, then floor x, y, z.
pub const OUTPUTS_PER_OCCUPANT: usize = 6;

/// The axes of a hub load, in the order of [`LoadLine::load`].
const LOAD_AXES: [Axis; 6] = [Axis::X, Axis::Y, Axis::Z, Axis::Rx, Axis::Ry, Axis::Rz];

/// Seat components of the scenario: the occupants, in scenario order.
pub fn occupants(spec: &VehicleSpec) -> Vec<String> {
    spec.components
        .iter()
        .filter(|c| matches!(c.model, ComponentSpec::Seat(_)))
        .map(|c| c.name.clone())
        .collect()
}

/// The structure node a seat's `floor` node is connected to (the other end of the first
/// connection that names `<seat>/floor`), if any.
pub fn seat_attachment(spec: &VehicleSpec, seat: &str) -> Option<String> {
    let floor = format!("{seat}/floor");
    spec.connections.iter().find_map(|c| match c {
        ConnectionSpec::Rigid { master, slave } if *slave == floor => Some(master.clone()),
        ConnectionSpec::Rigid { master, slave } if *master == floor => Some(slave.clone()),
        ConnectionSpec::Spring { a, b, .. } if *b == floor => Some(a.clone()),
        ConnectionSpec::Spring { a, b, .. } if *a == floor => Some(b.clone()),
        _ => None,
    })
}

/// The occupants a study rates: `selected` if given (it must be one of them), else all.
pub fn select_occupants(
    spec: &VehicleSpec,
    selected: Option<&str>,
) -> Result<Vec<String>, AnalysesError> {
    let all = occupants(spec);
    if all.is_empty() {
        return Err(AnalysesError::InvalidParameter(
            "the scenario has no seat component (no occupant to rate)".to_owned(),
        ));
    }
    match selected {
        None => Ok(all),
        Some(name) if all.iter().any(|o| o == name) => Ok(vec![name.to_owned()]),
        Some(name) => {
            let names: Vec<&str> = all.iter().map(String::as_str).collect();
            let hint = crate::model::validate::closest(name, &names)
                .map(|x| format!(" (did you mean '{x}'?)"))
                .unwrap_or_default();
            Err(AnalysesError::InvalidParameter(format!(
                "no occupant '{name}': the seats are {}{hint}",
                names.join(", ")
            )))
        }
    }
}

/// The factorised response of the occupants to the rotors' hub loads.
pub struct RotorResponse {
    /// Occupants (seat components), in output order.
    pub occupants: Vec<String>,
    /// Rotor `r`'s hub index into `hubs`.
    rotor_hub: Vec<usize>,
    /// Distinct hub nodes.
    hubs: Vec<NodeRef>,
    /// `column[h][d]`: the input column of load component `d` at hub `h`, if any rotor loads it.
    column: Vec<[Option<usize>; 6]>,
    solver: FastFrf,
}

/// The transfer functions at a set of frequencies.
pub struct Transfer {
    frf: Frf,
}

impl Transfer {
    /// Frequencies, Hz.
    pub fn frequencies_hz(&self) -> &[f64] {
        &self.frf.frequencies_hz
    }
}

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

/// The inputs of a response model: the distinct hub nodes, each rotor's hub, and one input
/// column per hub load component some rotor loads in some flight condition.
struct InputPlan {
    hubs: Vec<NodeRef>,
    rotor_hub: Vec<usize>,
    column: Vec<[Option<usize>; 6]>,
    inputs: Vec<Input>,
}

impl InputPlan {
    fn new(system: &SecondOrderSystem, op: &OperationSpec) -> Result<Self, AnalysesError> {
        op.validate()
            .map_err(|e| AnalysesError::InvalidParameter(e.to_string()))?;
        if op.rotors.is_empty() {
            return Err(AnalysesError::NoEngines);
        }
        let mut hubs: Vec<NodeRef> = Vec::new();
        let mut rotor_hub = Vec::with_capacity(op.rotors.len());
        for (i, r) in op.rotors.iter().enumerate() {
            let h = node_ref(system, &r.node, &format!("operation.rotors[{i}].node"))?;
            let idx = hubs.iter().position(|x| *x == h).unwrap_or_else(|| {
                hubs.push(h);
                hubs.len() - 1
            });
            rotor_hub.push(idx);
        }
        let mut used = vec![[false; 6]; hubs.len()];
        for f in 0..op.flights.len() {
            for line in op.lines(f) {
                for (d, l) in line.load.iter().enumerate() {
                    used[rotor_hub[line.rotor]][d] |= l.norm() > 0.0;
                }
            }
        }
        let mut column = vec![[None; 6]; hubs.len()];
        let mut inputs = Vec::new();
        for (h, hub) in hubs.iter().enumerate() {
            for d in 0..6 {
                if used[h][d] {
                    column[h][d] = Some(inputs.len());
                    inputs.push(Input::nodal(&hub.component, &hub.node, LOAD_AXES[d]));
                }
            }
        }
        if inputs.is_empty() {
            // Every rotor stopped or unloaded in every condition: keep one input so the state
            // space exists; every response is then exactly zero.
            inputs.push(Input::nodal(&hubs[0].component, &hubs[0].node, Axis::X));
        }
        Ok(Self {
            hubs,
            rotor_hub,
            column,
            inputs,
        })
    }
}

impl RotorResponse {
    /// Builds the state space from every hub load component that `op` uses in any flight
    /// condition (and the 1P loads of every rotor, which the spectra use) to the occupants'
    /// seat-pad and floor accelerations, and factorises it.
    pub fn new(
        system: &SecondOrderSystem,
        op: &OperationSpec,
        occupants: &[String],
    ) -> Result<Self, AnalysesError> {
        let plan = InputPlan::new(system, op)?;
        let mut outputs = Vec::with_capacity(occupants.len() * OUTPUTS_PER_OCCUPANT);
        for seat in occupants {
            for node in ["seat_pad", "floor"] {
                node_ref(system, &format!("{seat}/{node}"), "occupant")?;
                for axis in [Axis::X, Axis::Y, Axis::Z] {
                    outputs.push(Output::acceleration(seat, node, axis));
                }
            }
        }
        let solver = FastFrf::for_system(system, &plan.inputs, &outputs)?;
        Ok(Self {
            occupants: occupants.to_vec(),
            rotor_hub: plan.rotor_hub,
            hubs: plan.hubs,
            column: plan.column,
            solver,
        })
    }

    /// This response model, if it serves `op` for `occupants` on the same `system` it was built
    /// from (same hubs, same loaded components, same occupants: a rotor speed, phase or load
    /// magnitude edit, a flight condition), else a new one. The factorisation is reused as it
    /// is: the transfer functions depend on `A`, `B`, `C` only.
    pub fn reuse_or_new(
        self,
        system: &SecondOrderSystem,
        op: &OperationSpec,
        occupants: &[String],
    ) -> Result<Self, AnalysesError> {
        let plan = InputPlan::new(system, op)?;
        if plan.hubs == self.hubs
            && plan.rotor_hub == self.rotor_hub
            && plan.column == self.column
            && occupants == self.occupants.as_slice()
        {
            Ok(self)
        } else {
            Self::new(system, op, occupants)
        }
    }
    /// How the transfer functions are evaluated (modal residues, or the Hessenberg fallback and
    /// why).
    pub fn method(&self) -> FastMethod {
        self.solver.method()
    }

    /// The elastic poles of the response model, rad/s (upper half plane), when it is evaluated
    /// by modal residues; `None` on the Hessenberg fallback.
    pub fn poles(&self) -> Option<Vec<Complex64>> {
        self.solver.poles()
    }

    /// Number of occupants.
    pub fn n_occupants(&self) -> usize {
        self.occupants.len()
    }

    /// The transfer functions at `freqs_hz`.
    pub fn transfer(&self, freqs_hz: &[f64]) -> Result<Transfer, AnalysesError> {
        Ok(Transfer {
            frf: self.solver.evaluate(freqs_hz)?,
        })
    }

    /// The six outputs of occupant `occupant` (seat pad x, y, z, floor x, y, z; complex peak
    /// accelerations, m/s²) to a load `load` (vehicle axes) of rotor `rotor` at frequency index
    /// `k` of `t`. Components that no input carries are zero in every load this model was built
    /// for; a study that loads another component gets [`AnalysesError::InvalidParameter`].
    pub fn response(
        &self,
        t: &Transfer,
        k: usize,
        rotor: usize,
        load: &[Complex64; 6],
        occupant: usize,
    ) -> Result<[Complex64; OUTPUTS_PER_OCCUPANT], AnalysesError> {
        let h = *self.rotor_hub.get(rotor).ok_or_else(|| {
            AnalysesError::InvalidParameter(format!("rotor index {rotor} out of range"))
        })?;
        let first = occupant * OUTPUTS_PER_OCCUPANT;
        let mut out = [Complex64::new(0.0, 0.0); OUTPUTS_PER_OCCUPANT];
        for (d, l) in load.iter().enumerate() {
            if l.norm() == 0.0 {
                continue;
            }
            let Some(col) = self.column[h][d] else {
                return Err(AnalysesError::InvalidParameter(format!(
                    "load component {d} at hub '{}/{}' is not an input of this response model",
                    self.hubs[h].component, self.hubs[h].node
                )));
            };
            for (o, v) in out.iter_mut().enumerate() {
                *v += t.frf.get(k, first + o, col) * *l;
            }
        }
        Ok(out)
    }

    /// The response of occupant `occupant` to each of `lines`: `(line index, its frequency
    /// index in t, six outputs)`. `line_k[i]` is the frequency index of `lines[i]` in `t`.
    pub fn line_responses(
        &self,
        t: &Transfer,
        lines: &[LoadLine],
        line_k: &[usize],
        occupant: usize,
    ) -> Result<Vec<[Complex64; OUTPUTS_PER_OCCUPANT]>, AnalysesError> {
        lines
            .iter()
            .zip(line_k)
            .map(|(l, &k)| self.response(t, k, l.rotor, &l.load, occupant))
            .collect()
    }
}

/// The distinct frequencies of `lines` (ascending) and each line's index among them.
pub fn line_frequencies(lines: &[LoadLine]) -> (Vec<f64>, Vec<usize>) {
    let mut freqs: Vec<f64> = lines.iter().map(|l| l.freq_hz).collect();
    freqs.sort_by(f64::total_cmp);
    freqs.dedup();
    let index = lines
        .iter()
        .map(|l| freqs.partition_point(|f| *f < l.freq_hz))
        .collect();
    (freqs, index)
}
