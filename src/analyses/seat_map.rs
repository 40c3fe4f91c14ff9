//! Comfort map over seat locations (beyond the paper).
//!
//! The seat component (floor node "floor") is moved to each point of a list; for each the vehicle
//! is re-assembled and the seat-pad comfort value of all engines in phase at the engine speed is
//! computed (a single line, as [`super::seat_response`]).
//!
//! **Attachment.** A modal airframe only knows its motion at its exported nodes, so a seat at an
//! arbitrary point is attached rigidly (with offset) to the **nearest airframe node** — among the
//! nodes whose name ends in `_floor` when there are any (the cabin floor), else among all. The
//! floor motion at the point is then the rigid extrapolation `u + θ × r` of that node's 6-DOF
//! motion (elastic shapes included): exact for the rigid-body motion, an approximation of the
//! elastic floor motion that grows with the offset, which is therefore reported. A finer map needs
//! more exported nodes from the FE model, not interpolation here.
//!
//! The seat adds its mass where it is placed, so each point is a different vehicle (as moving the
//! seat would be); the wing reductions are reused between points ([`Assembler`] cache).

use super::AnalysesError;
use super::flight::{FlightCondition, all_engines_input, engine_nodes};
use super::harmonics::{check_positive, comfort_of};
use crate::dynamics::assembly::Assembler;
use crate::dynamics::frf::frf_fast;
use crate::dynamics::state_space::{Axis, Output, build_state_space};
use crate::iso2631::comfort::{IsoComfort, PaperLevel};
use crate::iso2631::evaluation::SpectralLine;
use crate::model::components::Vec3;
use crate::model::{ComponentSpec, ConnectionSpec, VehicleSpec};
use serde::{Deserialize, Serialize};

/// One seat location.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatLocation {
    /// Floor attachment point, m.
    pub position_m: Vec3,
    /// Airframe node it is attached to, `"<component>/<node>"`.
    pub attached_to: String,
    /// Distance to that node (rigid offset), m.
    pub offset_m: f64,
    /// Weighted RMS per axis x, y, z, m/s².
    pub a_w_m_s2: [f64; 3],
    /// a_v, m/s².
    pub a_v_m_s2: f64,
    /// ISO 2631-1 Annex C label.
    pub iso_label: String,
    /// The paper's level.
    pub paper_level: String,
}

/// The map.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatMap {
    /// The flight condition.
    pub flight: FlightCondition,
    /// Engine speed, Hz.
    pub speed_hz: f64,
    /// The seat component moved.
    pub seat: String,
    /// One entry per point.
    pub locations: Vec<SeatLocation>,
}

/// The airframe node nearest to `p` (module notes), with its distance.
pub fn nearest_airframe_node(
    spec: &VehicleSpec,
    airframe: &str,
    p: Vec3,
) -> Result<(String, f64), AnalysesError> {
    let nodes = spec
        .components
        .iter()
        .find(|c| c.name == airframe)
        .and_then(|c| match &c.model {
            ComponentSpec::Modal(m) => Some(&m.nodes),
            _ => None,
        })
        .ok_or_else(|| {
            AnalysesError::InvalidParameter(format!("no modal component named '{airframe}'"))
        })?;
    let floor: Vec<_> = nodes
        .iter()
        .filter(|n| n.name.ends_with("_floor"))
        .collect();
    let candidates: Vec<_> = if floor.is_empty() {
        nodes.iter().collect()
    } else {
        floor
    };
    let dist =
        |q: Vec3| ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2)).sqrt();
    candidates
        .into_iter()
        .map(|n| (n.name.clone(), dist(n.position_m)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .ok_or_else(|| AnalysesError::InvalidParameter(format!("'{airframe}' has no nodes")))
}

/// `spec` with seat component `seat` at `p`, attached to the nearest node of `airframe`.
pub fn move_seat(
    spec: &VehicleSpec,
    seat: &str,
    airframe: &str,
    p: Vec3,
) -> Result<(VehicleSpec, String, f64), AnalysesError> {
    if p.iter().any(|x| !x.is_finite()) {
        return Err(AnalysesError::InvalidParameter(format!(
            "seat location must be finite, got {p:?}"
        )));
    }
    let (node, d) = nearest_airframe_node(spec, airframe, p)?;
    let mut out = spec.clone();
    let entry = out
        .components
        .iter_mut()
        .find(|c| c.name == seat)
        .ok_or_else(|| AnalysesError::InvalidParameter(format!("no component named '{seat}'")))?;
    match &mut entry.model {
        ComponentSpec::Seat(s) => s.floor_position_m = p,
        _ => {
            return Err(AnalysesError::InvalidParameter(format!(
                "component '{seat}' is not a seat"
            )));
        }
    }
    let slave = format!("{seat}/floor");
    let master = format!("{airframe}/{node}");
    let mut found = false;
    for c in &mut out.connections {
        if let ConnectionSpec::Rigid {
            master: m,
            slave: s,
        } = c
            && *s == slave
        {
            *m = master.clone();
            found = true;
        }
    }
    if !found {
        return Err(AnalysesError::InvalidParameter(format!(
            "no rigid connection with slave '{slave}' to re-attach"
        )));
    }
    Ok((out, master, d))
}

/// a_v at each of `points` for seat component `seat` (all engines in phase at `speed_hz`).
pub fn seat_map(
    spec: &VehicleSpec,
    seat: &str,
    airframe: &str,
    points: &[Vec3],
    flight: &FlightCondition,
    speed_hz: f64,
) -> Result<SeatMap, AnalysesError> {
    check_positive("engine speed (Hz)", speed_hz)?;
    let engines = engine_nodes(spec);
    if engines.is_empty() {
        return Err(AnalysesError::NoEngines);
    }
    let mut assembler = Assembler::default();
    let mut locations = Vec::with_capacity(points.len());
    for &p in points {
        let (moved, attached_to, offset_m) = move_seat(spec, seat, airframe, p)?;
        let sys = assembler.assemble(&moved)?.system;
        let outputs =
            [Axis::X, Axis::Y, Axis::Z].map(|a| Output::acceleration(seat, "seat_pad", a));
        let ss = build_state_space(&sys, &[all_engines_input(&engines, flight)], &outputs)?;
        let (frf, _) = frf_fast(&ss, &[speed_hz])?;
        let line = SpectralLine {
            freq_hz: speed_hz,
            amplitude: std::array::from_fn(|i| frf.get(0, i, 0) * flight.thrust_amplitude_n),
        };
        let (a_w, a_v) = comfort_of(&[line])?;
        locations.push(SeatLocation {
            position_m: p,
            attached_to,
            offset_m,
            a_w_m_s2: a_w,
            a_v_m_s2: a_v,
            iso_label: IsoComfort::rate(a_v).label(),
            paper_level: PaperLevel::rate(a_v).label().to_owned(),
        });
    }
    Ok(SeatMap {
        flight: flight.clone(),
        speed_hz,
        seat: seat.to_owned(),
        locations,
    })
}
