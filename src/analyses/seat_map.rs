//! Comfort map over seat locations (beyond the paper), for any vehicle.
//!
//! One seat component is moved to each point of a list; for each the vehicle is re-assembled and
//! that occupant is rated under the flight condition's own loads (every rotor at its speed, 1P
//! and blade passage: the report's rating).
//!
//! **Attachment.** The seat's floor node is attached to the **nearest node** of a structure
//! component (by default the one it is attached to in the scenario) — among the nodes whose name
//! ends in `_floor` when there are any (a cabin floor), else among all of its nodes — with the
//! scenario's connection kept (rigid with offset, or the same spring-damper). A modal component
//! only knows its motion at its exported nodes, so the floor motion at the point is the rigid
//! extrapolation `u + θ × r` of that node's 6-DOF motion (elastic shapes included): exact for the
//! rigid-body motion, an approximation of the elastic floor motion that grows with the offset,
//! which is therefore reported. A finer map needs more exported nodes, not interpolation here.
//!
//! The seat adds its mass where it is placed, so each point is a different vehicle (as moving the
//! seat would be); reductions are reused between points ([`Assembler`] cache).

use super::response::seat_attachment;
use super::{AnalysesError, Study, flight_index};
use crate::dynamics::assembly::Assembler;
use crate::iso2631::comfort::{IsoComfort, PaperLevel};
use crate::model::components::Vec3;
use crate::model::operation::FlightSpec;
use crate::model::{ComponentSpec, ConnectionSpec, VehicleSpec};
use serde::{Deserialize, Serialize};

/// One seat location.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatLocation {
    /// Floor attachment point, m.
    pub position_m: Vec3,
    /// Structure node it is attached to, `"<component>/<node>"`.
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
    pub flight: FlightSpec,
    /// The seat component moved (the occupant rated).
    pub seat: String,
    /// The structure component it is attached to.
    pub structure: String,
    /// One entry per point.
    pub locations: Vec<SeatLocation>,
}

/// Names and positions of the nodes of component `structure` that a seat can attach to (the
/// `_floor` nodes when there are any), from the assembled system.
fn attachment_nodes(
    spec: &VehicleSpec,
    structure: &str,
) -> Result<Vec<(String, Vec3)>, AnalysesError> {
    let entry = spec
        .components
        .iter()
        .find(|c| c.name == structure)
        .ok_or_else(|| {
            AnalysesError::InvalidParameter(format!("no component named '{structure}'"))
        })?;
    if matches!(entry.model, ComponentSpec::Seat(_)) {
        return Err(AnalysesError::InvalidParameter(format!(
            "'{structure}' is a seat, not a structure component"
        )));
    }
    let system = crate::dynamics::assembly::assemble(spec)?.system;
    let nodes: Vec<(String, Vec3)> = system
        .nodes
        .iter()
        .filter(|n| n.component == structure)
        .map(|n| (n.node.clone(), n.position_m))
        .collect();
    let floor: Vec<(String, Vec3)> = nodes
        .iter()
        .filter(|(n, _)| n.ends_with("_floor"))
        .cloned()
        .collect();
    let out = if floor.is_empty() { nodes } else { floor };
    if out.is_empty() {
        return Err(AnalysesError::InvalidParameter(format!(
            "'{structure}' has no nodes"
        )));
    }
    Ok(out)
}

/// The node of `nodes` nearest to `p`, with its distance.
pub fn nearest_node(nodes: &[(String, Vec3)], p: Vec3) -> Option<(String, f64)> {
    let p = nalgebra::Point3::from(p);
    nodes
        .iter()
        .map(|(n, q)| {
            (
                n.clone(),
                nalgebra::distance(&nalgebra::Point3::from(*q), &p),
            )
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// `spec` with seat component `seat` at `p`, its floor connection re-attached to `node`.
pub fn move_seat(
    spec: &VehicleSpec,
    seat: &str,
    node: &str,
    p: Vec3,
) -> Result<VehicleSpec, AnalysesError> {
    if p.iter().any(|x| !x.is_finite()) {
        return Err(AnalysesError::InvalidParameter(format!(
            "seat location must be finite, got {p:?}"
        )));
    }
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
    let floor = format!("{seat}/floor");
    let mut found = false;
    for c in &mut out.connections {
        let other = match c {
            ConnectionSpec::Rigid { master, slave } if *slave == floor => master,
            ConnectionSpec::Rigid { master, slave } if *master == floor => slave,
            ConnectionSpec::Spring { a, b, .. } if *b == floor => a,
            ConnectionSpec::Spring { a, b, .. } if *a == floor => b,
            _ => continue,
        };
        *other = node.to_owned();
        found = true;
        break;
    }
    if !found {
        return Err(AnalysesError::InvalidParameter(format!(
            "no connection of '{floor}' to re-attach"
        )));
    }
    Ok(out)
}

/// The component a seat is attached to in the scenario.
pub fn seat_structure(spec: &VehicleSpec, seat: &str) -> Result<String, AnalysesError> {
    seat_attachment(spec, seat)
        .and_then(|n| n.split_once('/').map(|(c, _)| c.to_owned()))
        .ok_or_else(|| {
            AnalysesError::InvalidParameter(format!(
                "seat '{seat}' has no connection of its floor node to the structure"
            ))
        })
}

/// The default points of a map: the positions of the attachment nodes of `structure` (by default
/// the component the seat is attached to).
pub fn default_points(
    spec: &VehicleSpec,
    seat: &str,
    structure: Option<&str>,
) -> Result<Vec<Vec3>, AnalysesError> {
    let structure = match structure {
        Some(s) => s.to_owned(),
        None => seat_structure(spec, seat)?,
    };
    Ok(attachment_nodes(spec, &structure)?
        .into_iter()
        .map(|(_, p)| p)
        .collect())
}

/// a_v of occupant `seat` at each of `points`, attached to the nearest node of `structure` (by
/// default the component it is attached to), in flight condition `flight` (default: the first).
pub fn seat_map(
    spec: &VehicleSpec,
    seat: &str,
    structure: Option<&str>,
    points: &[Vec3],
    flight: Option<&str>,
) -> Result<SeatMap, AnalysesError> {
    let structure = match structure {
        Some(s) => s.to_owned(),
        None => seat_structure(spec, seat)?,
    };
    let nodes = attachment_nodes(spec, &structure)?;
    let op = spec.operation_or_default();
    let f = flight_index(&op, flight)?;
    let mut assembler = Assembler::default();
    let mut locations = Vec::with_capacity(points.len());
    for &p in points {
        let (node, offset_m) = nearest_node(&nodes, p)
            .ok_or_else(|| AnalysesError::InvalidParameter("no attachment node".to_owned()))?;
        let attached_to = format!("{structure}/{node}");
        let moved = move_seat(spec, seat, &attached_to, p)?;
        let sys = assembler.assemble(&moved)?.system;
        let study = Study::with_operation(&moved, &sys, op.clone(), Some(seat))?;
        let rated = study.rate(&study.op.lines(f))?;
        let r = rated
            .first()
            .ok_or_else(|| AnalysesError::InvalidParameter(format!("no occupant '{seat}'")))?;
        locations.push(SeatLocation {
            position_m: p,
            attached_to,
            offset_m,
            a_w_m_s2: r.a_w_m_s2,
            a_v_m_s2: r.a_v_m_s2,
            iso_label: IsoComfort::rate(r.a_v_m_s2).label(),
            paper_level: PaperLevel::rate(r.a_v_m_s2).label().to_owned(),
        });
    }
    Ok(SeatMap {
        flight: op.flights[f].clone(),
        seat: seat.to_owned(),
        structure,
        locations,
    })
}
