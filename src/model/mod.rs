//! Scenario types: serde descriptions of a vehicle (components, connections, bases, inputs and
//! outputs), and everything checked on them before a matrix is built: parsing and the one
//! validator ([`validate`]: [`validate::parse_scenario`], [`validate::validate`],
//! [`validate::load_scenario`]), physical plausibility ([`plausibility`]), the resource budget
//! ([`budget`]) and format migration ([`migrate`]). The assembler
//! ([`crate::dynamics::assembly`]) derives its checks from these and builds the
//! [`crate::dynamics::SecondOrderSystem`]; [`geometry`] holds the rigid-body geometry shared with
//! the dynamics and the renderer.

pub mod budget;
pub mod components;
pub mod geometry;
pub mod message;
pub mod migrate;
pub mod operation;
pub mod plausibility;
pub mod validate;

use serde::{Deserialize, Serialize};

use components::{BeamSpec, LumpedSpec, ModalSpec, SeatSpec, SuperelementSpec, Vec3};
use operation::OperationSpec;

/// Current scenario format version. Version 1 files (rotors as `operation.engines`) are read and
/// migrated ([`migrate`]).
pub const SCENARIO_VERSION: u32 = 2;

/// One component of a vehicle: a name (used in node references `"<component>/<node>"`) and its
/// model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComponentEntry {
    /// Unique component name, e.g. "airframe", "wing_left", "pilot".
    pub name: String,
    /// The model.
    #[serde(flatten)]
    pub model: ComponentSpec,
}

/// The component models.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ComponentSpec {
    /// A 3-D beam (wing), optionally Craig-Bampton reduced.
    Beam(BeamSpec),
    /// A modal model (airframe).
    Modal(ModalSpec),
    /// A lumped network.
    Lumped(LumpedSpec),
    /// Seat + cushion + occupant.
    Seat(SeatSpec),
    /// Reduced matrices on boundary nodes plus generalized coordinates (an imported FE
    /// component, Craig-Bampton reduced).
    Superelement(SuperelementSpec),
}

/// A connection between nodes of different components (node references `"<component>/<node>"`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ConnectionSpec {
    /// The active DOFs of `slave` follow `master` rigidly (with the offset between them). The
    /// slave must be a physical node (a beam boundary or lumped node), not a modal one.
    Rigid {
        /// Master node.
        master: String,
        /// Slave node.
        slave: String,
    },
    /// 6-DOF spring-damper, diagonal in the vehicle axes, on the motion of `b` relative to the
    /// rigid extension of `a`: stiffness `[N/m ×3, N m/rad ×3]`, damping `[N s/m ×3, N m s/rad ×3]`.
    Spring {
        /// First node.
        a: String,
        /// Second node.
        b: String,
        /// Diagonal stiffness.
        stiffness: [f64; 6],
        /// Diagonal damping.
        #[serde(default)]
        damping: [f64; 6],
    },
    /// The node follows the base (prescribed motion, e.g. a shaker) rigidly.
    Base {
        /// Base name.
        base: String,
        /// Node.
        node: String,
    },
}

/// A base with prescribed motion: six DOFs `"<name>/ux"` … `"<name>/rz"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseSpec {
    /// Name.
    pub name: String,
    /// Reference point of its rotations, m.
    pub position_m: Vec3,
}

/// A whole vehicle (or rig) scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Format version ([`SCENARIO_VERSION`]).
    pub version: u32,
    /// Optional title.
    #[serde(default)]
    pub title: String,
    /// Components.
    pub components: Vec<ComponentEntry>,
    /// Connections.
    #[serde(default)]
    pub connections: Vec<ConnectionSpec>,
    /// Bases with prescribed motion.
    #[serde(default)]
    pub bases: Vec<BaseSpec>,
    /// Inputs: `"<base>/<dof>"` (base acceleration, m/s² or rad/s²) or
    /// `"<component>/<node>/<fx|fy|fz|mx|my|mz>"` (N, N m). Interpreted by the state-space builder.
    #[serde(default)]
    pub inputs: Vec<String>,
    /// Outputs: `"<component>/<node>/<ux|uy|uz|rx|ry|rz>"`, absolute acceleration (m/s², rad/s²)
    /// unless suffixed `:vel` or `:disp`. Interpreted by the state-space builder.
    #[serde(default)]
    pub outputs: Vec<String>,
    /// Rotors, flight conditions and analysis settings; absent: the paper's
    /// ([`VehicleSpec::operation_or_default`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub operation: Option<OperationSpec>,
    /// The version the file was written in when it was migrated on reading (not serialised:
    /// saving writes the current version).
    #[serde(skip)]
    pub migrated_from: Option<u32>,
}

impl ComponentSpec {
    /// The seat model, if this is a seat.
    pub fn as_seat(&self) -> Option<&SeatSpec> {
        match self {
            Self::Seat(s) => Some(s),
            _ => None,
        }
    }

    /// The seat model, mutable, if this is a seat.
    pub fn as_seat_mut(&mut self) -> Option<&mut SeatSpec> {
        match self {
            Self::Seat(s) => Some(s),
            _ => None,
        }
    }

    /// The beam model, if this is a beam.
    pub fn as_beam(&self) -> Option<&BeamSpec> {
        match self {
            Self::Beam(b) => Some(b),
            _ => None,
        }
    }

    /// The beam model, mutable, if this is a beam.
    pub fn as_beam_mut(&mut self) -> Option<&mut BeamSpec> {
        match self {
            Self::Beam(b) => Some(b),
            _ => None,
        }
    }
}

impl VehicleSpec {
    /// The model of the component named `name`.
    pub fn component(&self, name: &str) -> Option<&ComponentSpec> {
        self.components
            .iter()
            .find(|c| c.name == name)
            .map(|c| &c.model)
    }

    /// The model of the component named `name`, mutable.
    pub fn component_mut(&mut self, name: &str) -> Option<&mut ComponentSpec> {
        self.components
            .iter_mut()
            .find(|c| c.name == name)
            .map(|c| &mut c.model)
    }

    /// The seat model of the component named `name`, if it is a seat.
    pub fn seat(&self, name: &str) -> Option<&SeatSpec> {
        self.component(name)?.as_seat()
    }

    /// Engine hub nodes `"<component>/<node>"`: the inputs named `<component>/<node>/fx`, in
    /// declaration order.
    pub fn engine_hub_nodes(&self) -> Vec<String> {
        self.inputs
            .iter()
            .filter_map(|name| name.strip_suffix("/fx"))
            .filter(|hub| hub.split('/').count() == 2)
            .map(str::to_owned)
            .collect()
    }

    /// The scenario's operation, or the paper's for its engine inputs when it has none.
    pub fn operation_or_default(&self) -> OperationSpec {
        self.operation
            .clone()
            .unwrap_or_else(|| OperationSpec::paper_default(&self.engine_hub_nodes()))
    }
}
