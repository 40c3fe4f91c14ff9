//! A component ready for assembly: its generalized coordinates (physical DOFs, fixed-interface
//! modal coordinates or airframe modal coordinates), their matrices, and the recovery of each
//! named node from them. Lumped point masses and discrete elements are kept as a list and added at
//! assembly time from the nodes' recovery (so that their rigidly carried DOFs are exact).

use faer::Mat;

use super::craig_bampton::ReductionReport;

/// A named node of a reduced component.
#[derive(Clone, Debug)]
pub struct ComponentNode {
    /// Name, unique within the component.
    pub name: String,
    /// Undeformed position, m.
    pub position_m: [f64; 3],
    /// `6 × n_c` motion `[ux, uy, uz, rx, ry, rz]` from the component's coordinates.
    pub recovery: Mat<f64>,
    /// Which DOFs the node has.
    pub active: [bool; 6],
    /// The coordinate that *is* this DOF (physical DOFs, CB boundary DOFs), if any; only such
    /// nodes can be the slave of a rigid connection.
    pub direct: [Option<usize>; 6],
    /// Node of the same component whose rigid motion the inactive DOFs follow.
    pub carrier: Option<String>,
}

impl ComponentNode {
    /// A node with all six DOFs active and no carrier: `recovery` (`6 × n_c`) and the
    /// coordinates that are its DOFs.
    pub fn active(
        name: String,
        position_m: [f64; 3],
        recovery: Mat<f64>,
        direct: [Option<usize>; 6],
    ) -> Self {
        Self {
            name,
            position_m,
            recovery,
            active: [true; 6],
            direct,
            carrier: None,
        }
    }
}

/// A lumped point mass (added at assembly: `M += m R_tᵀ R_t + R_rᵀ J R_r`).
#[derive(Clone, Debug, PartialEq)]
pub struct PointMass {
    /// Node.
    pub node: String,
    /// Body-part label ("pelvis", "seat", …).
    pub part: String,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Rotary inertia about the node, kg m².
    pub inertia_kg_m2: [[f64; 3]; 3],
}

/// Kind of a discrete spring-damper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ElementKind {
    /// Translational (N/m, N s/m).
    Translational,
    /// Rotational (N m/rad, N m s/rad).
    Rotational,
}

/// A discrete spring-damper between two nodes (or a node and ground). Relative motion is that of
/// `b` relative to the rigid extension of `a` to `b` (`u_b − u_a − θ_a × (x_b − x_a)`), so that
/// rigid-body motion strains no element.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscreteElement {
    /// Kind.
    pub kind: ElementKind,
    /// First node.
    pub a: String,
    /// Second node (`None`: ground).
    pub b: Option<String>,
    /// Unit axis (`None`: all three directions).
    pub axis: Option<[f64; 3]>,
    /// Stiffness.
    pub stiffness: f64,
    /// Damping.
    pub damping: f64,
}

/// A component reduced to its assembly coordinates.
#[derive(Clone, Debug)]
pub struct ReducedComponent {
    /// Coordinate descriptions, e.g. "root/ux", "fixed-interface mode 3 (12.3 Hz)".
    pub coords: Vec<String>,
    /// `n_c × n_c` mass (`0 × 0`: zero, as for a lumped network, whose masses are in
    /// `point_masses`).
    pub mass: Mat<f64>,
    /// `n_c × n_c` stiffness (`0 × 0`: zero).
    pub stiffness: Mat<f64>,
    /// `n_c × n_c` damping (`0 × 0`: zero).
    pub damping: Mat<f64>,
    /// `mass` by part (label "" = the component itself); sums to `mass`.
    pub mass_parts: Vec<(String, Mat<f64>)>,
    /// Nodes.
    pub nodes: Vec<ComponentNode>,
    /// Lumped point masses.
    pub point_masses: Vec<PointMass>,
    /// Discrete spring-dampers.
    pub elements: Vec<DiscreteElement>,
    /// Internal rigid links (master, slave).
    pub rigid_links: Vec<(String, String)>,
    /// What a reduction kept and dropped.
    pub report: Option<ReductionReport>,
}

impl ReducedComponent {
    /// A component given by its matrices and nodes only (a modal model, a superelement): one
    /// mass part (the component itself), no point masses, discrete elements or rigid links.
    pub fn from_matrices(
        coords: Vec<String>,
        [mass, stiffness, damping]: [Mat<f64>; 3],
        nodes: Vec<ComponentNode>,
    ) -> Self {
        Self {
            coords,
            mass_parts: vec![(String::new(), mass.clone())],
            mass,
            stiffness,
            damping,
            nodes,
            point_masses: vec![],
            elements: vec![],
            rigid_links: vec![],
            report: None,
        }
    }

    /// Number of coordinates.
    pub fn n_coords(&self) -> usize {
        self.coords.len()
    }
    /// The node named `name`.
    pub fn node(&self, name: &str) -> Option<&ComponentNode> {
        self.nodes.iter().find(|n| n.name == name)
    }
}

pub(crate) const DOF_NAMES: [&str; 6] = ["ux", "uy", "uz", "rx", "ry", "rz"];
