//! The assembled linear second-order model, the contract between assembly (components,
//! Craig-Bampton, connections) and analysis (state space, modes, frequency response).
//!
//! `M ẍ + C ẋ + K x = f − M_b a_b − C_b v_b − K_b x_b`, with `x` the `n` generalized coordinates
//! (physical DOFs, fixed-interface modal coordinates, airframe modal coordinates) and, optionally,
//! prescribed base motion `x_b` (a seat on a shaker).
//!
//! `M` may be singular: a massless node keeps a zero row and column (never a small fake mass);
//! the state-space builder condenses it exactly or makes it a first-order state.

use faer::Mat;

/// What one generalized coordinate is, for reports and debugging.
#[derive(Clone, Debug, PartialEq)]
pub struct CoordLabel {
    /// Component that owns the coordinate (scenario name, e.g. "airframe", "wing_left", "pilot").
    pub component: String,
    /// Human-readable description, e.g. "root/ux", "fixed-interface mode 3", "elastic mode 2".
    pub description: String,
}

/// Physical motion of one named node in terms of the generalized coordinates.
#[derive(Clone, Debug)]
pub struct NodeRecovery {
    /// Component that owns the node.
    pub component: String,
    /// Node name, unique within the component.
    pub node: String,
    /// Undeformed position in the vehicle frame, m.
    pub position_m: [f64; 3],
    /// `6 × n`: `[ux, uy, uz, rx, ry, rz]` (m, rad) of the node `= from_coords · x`. Rows of a
    /// DOF the node does not have (e.g. rotations of a point mass on a 1-D chain) are zero and
    /// listed in `active`.
    pub from_coords: Mat<f64>,
    /// Which of the six DOFs are physically meaningful for this node.
    pub active: [bool; 6],
}

/// Prescribed base motion: `n_b` base DOFs whose acceleration is an input.
#[derive(Clone, Debug)]
pub struct BaseExcitation {
    /// Names of the base DOFs, e.g. "floor/uz".
    pub names: Vec<String>,
    /// `n × n_b` coupling matrices.
    pub mass_coupling: Mat<f64>,
    /// `n × n_b`.
    pub damping_coupling: Mat<f64>,
    /// `n × n_b`.
    pub stiffness_coupling: Mat<f64>,
    /// One `6 × n_b` matrix per entry of [`SecondOrderSystem::nodes`] (same order): the part of the
    /// node's absolute motion that comes from the base DOFs, so that
    /// `u_node = from_coords · x + node_from_base[k] · x_b` (a node on the shaker floor moves with
    /// the base; added by the assembly engineer).
    pub node_from_base: Vec<Mat<f64>>,
}

/// The assembled model.
#[derive(Clone, Debug)]
pub struct SecondOrderSystem {
    /// `n × n` symmetric, positive semi-definite, kg (or kg m², or modal mass).
    pub mass: Mat<f64>,
    /// `n × n` symmetric (non-proportional in general).
    pub damping: Mat<f64>,
    /// `n × n` symmetric, positive semi-definite (free vehicle: six rigid-body modes).
    pub stiffness: Mat<f64>,
    /// One label per coordinate.
    pub coords: Vec<CoordLabel>,
    /// The contribution of each component and body part (e.g. "airframe", "wing_left", "seat",
    /// "pilot/head") to `mass`, in the same coordinates; the matrices sum to `mass`. Used to label
    /// modes by their share of kinetic energy `φᵀ M_part φ / φᵀ M φ`.
    pub mass_by_part: Vec<(String, Mat<f64>)>,
    /// Every physical node of every component, for loads, outputs and mode-shape expansion.
    /// Generalized force of a nodal load `[Fx, Fy, Fz, Mx, My, Mz]` is `from_coordsᵀ · load`.
    pub nodes: Vec<NodeRecovery>,
    /// Prescribed base motion, if any.
    pub base: Option<BaseExcitation>,
}
