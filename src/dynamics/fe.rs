//! A physical finite-element model of one component: matrices on its free DOFs and named nodes
//! with the index of each of their six DOFs (`None`: clamped or absent).

use faer::Mat;

/// A named node of an FE model.
#[derive(Clone, Debug, PartialEq)]
pub struct FeNode {
    /// Node name, unique within the component.
    pub name: String,
    /// Undeformed position, m.
    pub position_m: [f64; 3],
    /// DOF index of `[ux, uy, uz, rx, ry, rz]`, `None` if clamped.
    pub dofs: [Option<usize>; 6],
}

/// Mass and stiffness of a component on its free DOFs.
#[derive(Clone, Debug)]
pub struct FeModel {
    /// `n × n` mass, kg / kg m.
    pub mass: Mat<f64>,
    /// `n × n` stiffness.
    pub stiffness: Mat<f64>,
    /// `mass` split by part (label, matrix); the matrices sum to `mass`. Label "" is the
    /// component's own structure.
    pub mass_parts: Vec<(String, Mat<f64>)>,
    /// Nodes.
    pub nodes: Vec<FeNode>,
}

impl FeModel {
    /// Number of DOFs.
    pub fn n_dofs(&self) -> usize {
        self.mass.nrows()
    }

    /// The node named `name`.
    pub fn node(&self, name: &str) -> Option<&FeNode> {
        self.nodes.iter().find(|n| n.name == name)
    }

    /// `6 × n` rigid-body mode matrix about `p`: column j of the result is the nodal motion for a
    /// unit rigid translation (j < 3) or rotation (j ≥ 3) about `p`; returned as `n × 6`.
    pub fn rigid_body_modes(&self, p: [f64; 3]) -> Mat<f64> {
        let mut r = Mat::zeros(self.n_dofs(), 6);
        for node in &self.nodes {
            let g = rigid_transform(node.position_m, p);
            for (row, dof) in node.dofs.iter().enumerate() {
                if let Some(d) = *dof {
                    for col in 0..6 {
                        r[(d, col)] = g[row][col];
                    }
                }
            }
        }
        r
    }
}

/// `6 × 6` rigid transformation from the motion of point `p` to the motion of point `x`:
/// `u_x = u_p + θ × (x − p)`, `θ_x = θ_p`.
pub fn rigid_transform(x: [f64; 3], p: [f64; 3]) -> [[f64; 6]; 6] {
    let d = [x[0] - p[0], x[1] - p[1], x[2] - p[2]];
    // θ × d = −[d]× θ.
    let s = crate::dynamics::linalg::skew(d);
    let mut g = [[0.0; 6]; 6];
    for i in 0..3 {
        g[i][i] = 1.0;
        g[i + 3][i + 3] = 1.0;
        for j in 0..3 {
            g[i][j + 3] = -s[i][j];
        }
    }
    g
}

/// Rigid-body mass properties `(mass, cg, inertia about cg)` from a `6 × 6` rigid-body mass
/// matrix `R = Φ_rᵀ M Φ_r` about point `p` (`R = [m I, −m[d]×; m[d]×, I_cg − m[d]×²]`, d = cg − p).
pub fn mass_properties(r: &Mat<f64>, p: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
    let m = r[(0, 0)];
    // R[3..6, 0..3] = m [d]×: d_x = R[5,1]/m... ([d]×)[2][1] = d_x, [0][2] = d_y, [1][0] = d_z.
    let d = [r[(5, 1)] / m, r[(3, 2)] / m, r[(4, 0)] / m];
    let s = crate::dynamics::linalg::skew(d);
    let mut i_cg = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let s2: f64 = (0..3).map(|k| s[i][k] * s[k][j]).sum();
            i_cg[i][j] = r[(3 + i, 3 + j)] + m * s2;
        }
    }
    (m, [p[0] + d[0], p[1] + d[1], p[2] + d[2]], i_cg)
}
