//! Flight conditions and the engine thrust inputs.
//!
//! The paper's 1P vibratory thrust of amplitude `T` at incidence α acts along
//! `(cos α, 0, sin α)` of the vehicle frame (x forward, z up) at each engine: α = 10° in cruise,
//! 45° in the hover-to-cruise transition, `T` = 160 N.

use crate::dynamics::state_space::{Input, NodeRef};
use crate::model::VehicleSpec;
use serde::{Deserialize, Serialize};

/// A flight condition: thrust incidence and vibratory thrust amplitude.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlightCondition {
    /// Name ("cruise", "transition").
    pub name: String,
    /// Incidence of the thrust vector above the x axis, degrees.
    pub incidence_deg: f64,
    /// Peak amplitude of the vibratory thrust at each engine, N.
    pub thrust_amplitude_n: f64,
}

impl FlightCondition {
    /// Cruise: 10°, 160 N.
    pub fn cruise() -> Self {
        Self {
            name: "cruise".to_owned(),
            incidence_deg: 10.0,
            thrust_amplitude_n: 160.0,
        }
    }

    /// Transition from hover to cruise: 45°, 160 N.
    pub fn transition() -> Self {
        Self {
            name: "transition".to_owned(),
            incidence_deg: 45.0,
            thrust_amplitude_n: 160.0,
        }
    }

    /// `"cruise"` or `"transition"`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "cruise" => Some(Self::cruise()),
            "transition" => Some(Self::transition()),
            _ => None,
        }
    }

    /// Unit thrust direction `(cos α, 0, sin α)` in the vehicle frame.
    pub fn thrust_direction(&self) -> [f64; 3] {
        let a = self.incidence_deg.to_radians();
        [a.cos(), 0.0, a.sin()]
    }
}

/// Engine nodes: the scenario inputs named `<component>/<node>/fx`, in declaration order.
pub fn engine_nodes(spec: &VehicleSpec) -> Vec<NodeRef> {
    spec.inputs
        .iter()
        .filter_map(|name| {
            let parts: Vec<&str> = name.split('/').collect();
            match parts[..] {
                [component, node, "fx"] => Some(NodeRef::new(component, node)),
                _ => None,
            }
        })
        .collect()
}

fn thrust_load(flight: &FlightCondition) -> [f64; 6] {
    let [x, y, z] = flight.thrust_direction();
    [x, y, z, 0.0, 0.0, 0.0]
}

/// One input per engine: a unit thrust (1 N) along the flight's thrust direction, named
/// `"<component>/<node>/thrust"`, unit N.
pub fn engine_inputs(engines: &[NodeRef], flight: &FlightCondition) -> Vec<Input> {
    let load = thrust_load(flight);
    engines
        .iter()
        .map(|e| {
            Input::combination(
                &format!("{}/{}/thrust", e.component, e.node),
                "N",
                vec![(e.clone(), load)],
            )
        })
        .collect()
}

/// All engines in phase: a unit thrust at every engine at once, named `"all_engines/thrust"`.
pub fn all_engines_input(engines: &[NodeRef], flight: &FlightCondition) -> Input {
    let load = thrust_load(flight);
    Input::combination(
        "all_engines/thrust",
        "N",
        engines.iter().map(|e| (e.clone(), load)).collect(),
    )
}
