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

impl NodeRecovery {
    /// The node's motion `from_coords · x` for the coordinates `x`.
    pub fn displacement(&self, x: &[f64]) -> [f64; 6] {
        let mut out = [0.0; 6];
        super::linalg::mat_vec_add(&self.from_coords, x, &mut out);
        out
    }
}

/// One body part's share of a mass matrix, stored on the coordinates it touches:
/// `M_p[coords[i], coords[j]] = block[(i, j)]`, zero elsewhere. A point mass on a lumped node
/// touches its node's DOFs (or its carrier's), a beam its own coordinates: storing the full
/// `n × n` per part cost `8 n² × parts` bytes (1.4 GB for a 1 000-DOF chain of 170 parts).
#[derive(Clone, Debug, PartialEq)]
pub struct PartMass {
    /// Coordinates (ascending, distinct) of the block.
    pub coords: Vec<usize>,
    /// `coords.len() × coords.len()` symmetric block.
    pub block: Mat<f64>,
}

impl PartMass {
    /// A part given as a full `n × n` matrix (coordinates `0..n`).
    pub fn full(m: Mat<f64>) -> Self {
        Self {
            coords: (0..m.nrows()).collect(),
            block: m,
        }
    }

    /// The part as a full `n × n` matrix.
    pub fn dense(&self, n: usize) -> Mat<f64> {
        let mut m = Mat::zeros(n, n);
        for (i, &ci) in self.coords.iter().enumerate() {
            for (j, &cj) in self.coords.iter().enumerate() {
                if ci < n && cj < n {
                    m[(ci, cj)] = self.block[(i, j)];
                }
            }
        }
        m
    }

    /// `aᵀ M_p b` (entries of `a`, `b` outside their length count as zero).
    pub fn bilinear(&self, a: &[f64], b: &[f64]) -> f64 {
        let mut s = 0.0;
        for (j, &cj) in self.coords.iter().enumerate() {
            let bj = b.get(cj).copied().unwrap_or(0.0);
            if bj == 0.0 {
                continue;
            }
            let t: f64 = self
                .block
                .col_as_slice(j)
                .iter()
                .zip(&self.coords)
                .map(|(m, &ci)| a.get(ci).copied().unwrap_or(0.0) * m)
                .sum();
            s += t * bj;
        }
        s
    }

    /// `xᵀ M_p x`.
    pub fn quad(&self, x: &[f64]) -> f64 {
        self.bilinear(x, x)
    }

    /// The part on the coordinates `keep` (new coordinate `k` is old `keep[k]`); coordinates not
    /// kept are dropped.
    pub fn restricted(&self, keep: &[usize]) -> Self {
        let mut pairs: Vec<(usize, usize)> = self
            .coords
            .iter()
            .enumerate()
            .filter_map(|(i, c)| keep.iter().position(|k| k == c).map(|new| (new, i)))
            .collect();
        pairs.sort_unstable();
        Self {
            coords: pairs.iter().map(|p| p.0).collect(),
            block: Mat::from_fn(pairs.len(), pairs.len(), |i, j| {
                self.block[(pairs[i].1, pairs[j].1)]
            }),
        }
    }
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
    pub mass_by_part: Vec<(String, PartMass)>,
    /// Every physical node of every component, for loads, outputs and mode-shape expansion.
    /// Generalized force of a nodal load `[Fx, Fy, Fz, Mx, My, Mz]` is `from_coordsᵀ · load`.
    pub nodes: Vec<NodeRecovery>,
    /// Prescribed base motion, if any.
    pub base: Option<BaseExcitation>,
}
