//! The scenario's input and output names (`docs/scenario.md`) resolved against an assembled
//! system into state-space [`Input`]s and [`Output`]s.
//!
//! - inputs: `"<base>/<dof>"` — prescribed base acceleration (m/s², rad/s²), state-space name
//!   `"<base>/<dof>/accel"`; `"<component>/<node>/<fx|fy|fz|mx|my|mz>"` — a nodal force (N) or
//!   moment (N m).
//! - outputs: `"<component>/<node>/<ux|uy|uz|rx|ry|rz>"` — absolute acceleration; suffix `:vel` or
//!   `:disp` for velocity or displacement. State-space names follow [`Output::new`]
//!   (`"pilot/seat_pad/az"`).

use super::state_space::{Axis, Input, Output, Quantity};
use super::system::SecondOrderSystem;

/// A scenario signal name that does not resolve.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SignalError {
    /// Malformed name.
    #[error("{field}: '{name}' is not a valid name: {reason}")]
    Malformed {
        /// `inputs[i]` or `outputs[i]`.
        field: String,
        /// The offending name.
        name: String,
        /// Why.
        reason: String,
    },
    /// The node does not exist in the assembled vehicle.
    #[error("{field}: no node '{node}' in the assembled vehicle")]
    UnknownNode {
        /// `inputs[i]` or `outputs[i]`.
        field: String,
        /// `component/node`.
        node: String,
    },
    /// The output's motion along that axis comes (partly) from a base with prescribed motion,
    /// which the state-space outputs do not carry yet.
    #[error("{field}: '{name}' moves with the prescribed base; ask for a node on the structure")]
    MovesWithBase {
        /// `outputs[i]`.
        field: String,
        /// The offending name.
        name: String,
    },
}

fn axis_of(dof: &str) -> Option<Axis> {
    Some(match dof {
        "ux" | "fx" => Axis::X,
        "uy" | "fy" => Axis::Y,
        "uz" | "fz" => Axis::Z,
        "rx" | "mx" => Axis::Rx,
        "ry" | "my" => Axis::Ry,
        "rz" | "mz" => Axis::Rz,
        _ => return None,
    })
}

fn node_index(sys: &SecondOrderSystem, component: &str, node: &str) -> Option<usize> {
    sys.nodes
        .iter()
        .position(|n| n.component == component && n.node == node)
}

/// Resolves one scenario input name (`field` names it in errors, e.g. `inputs[2]`).
pub fn resolve_input(
    sys: &SecondOrderSystem,
    field: &str,
    name: &str,
) -> Result<Input, SignalError> {
    if let Some(base) = sys.base.as_ref()
        && let Some(j) = base.names.iter().position(|b| b == name)
    {
        return Input::base_acceleration(sys, j).map_err(|e| SignalError::Malformed {
            field: field.to_owned(),
            name: name.to_owned(),
            reason: e.to_string(),
        });
    }
    let malformed = |reason: &str| SignalError::Malformed {
        field: field.to_owned(),
        name: name.to_owned(),
        reason: reason.to_owned(),
    };
    let parts: Vec<&str> = name.split('/').collect();
    let [component, node, dof] = parts[..] else {
        return Err(malformed(
            "expected '<base>/<dof>' of a declared base or '<component>/<node>/<fx|fy|fz|mx|my|mz>'",
        ));
    };
    if !matches!(dof, "fx" | "fy" | "fz" | "mx" | "my" | "mz") {
        return Err(malformed("the load must be one of fx, fy, fz, mx, my, mz"));
    }
    let axis = axis_of(dof).ok_or_else(|| malformed("unknown load axis"))?;
    if node_index(sys, component, node).is_none() {
        return Err(SignalError::UnknownNode {
            field: field.to_owned(),
            node: format!("{component}/{node}"),
        });
    }
    Ok(Input::nodal(component, node, axis))
}

/// Resolves one scenario output name.
pub fn resolve_output(
    sys: &SecondOrderSystem,
    field: &str,
    name: &str,
) -> Result<Output, SignalError> {
    let malformed = |reason: &str| SignalError::Malformed {
        field: field.to_owned(),
        name: name.to_owned(),
        reason: reason.to_owned(),
    };
    let (path, quantity) = match name.split_once(':') {
        None => (name, Quantity::Acceleration),
        Some((p, "vel")) => (p, Quantity::Velocity),
        Some((p, "disp")) => (p, Quantity::Displacement),
        Some(_) => return Err(malformed("the suffix must be ':vel' or ':disp'")),
    };
    let parts: Vec<&str> = path.split('/').collect();
    let [component, node, dof] = parts[..] else {
        return Err(malformed(
            "expected '<component>/<node>/<ux|uy|uz|rx|ry|rz>'",
        ));
    };
    if !matches!(dof, "ux" | "uy" | "uz" | "rx" | "ry" | "rz") {
        return Err(malformed("the DOF must be one of ux, uy, uz, rx, ry, rz"));
    }
    let axis = axis_of(dof).ok_or_else(|| malformed("unknown DOF"))?;
    let k = node_index(sys, component, node).ok_or_else(|| SignalError::UnknownNode {
        field: field.to_owned(),
        node: format!("{component}/{node}"),
    })?;
    if let Some(base) = sys.base.as_ref()
        && let Some(m) = base.node_from_base.get(k)
        && (0..m.ncols()).any(|j| m[(axis.index(), j)] != 0.0)
    {
        return Err(SignalError::MovesWithBase {
            field: field.to_owned(),
            name: name.to_owned(),
        });
    }
    Ok(Output::new(component, node, axis, quantity))
}

/// Resolves every name of a list (`what` is `"inputs"` or `"outputs"` for the error's field).
pub fn resolve_all<T>(
    sys: &SecondOrderSystem,
    what: &str,
    names: &[String],
    resolve: fn(&SecondOrderSystem, &str, &str) -> Result<T, SignalError>,
) -> Result<Vec<T>, SignalError> {
    names
        .iter()
        .enumerate()
        .map(|(i, n)| resolve(sys, &format!("{what}[{i}]"), n))
        .collect()
}
