//! A physical finite-element model of one component: matrices on its free DOFs and named nodes
//! with the index of each of their six DOFs (`None`: clamped or absent).

use faer::Mat;
use nalgebra::{Matrix3, Matrix6, Point3, Vector3};

use crate::model::geometry::{mat3_rows, rigid_transform_matrix};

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
/// `u_x = u_p + θ × (x − p)`, `θ_x = θ_p` ([`rigid_transform_matrix`] as row-major arrays).
pub fn rigid_transform(x: [f64; 3], p: [f64; 3]) -> [[f64; 6]; 6] {
    let g = rigid_transform_matrix(&Point3::from(x), &Point3::from(p));
    std::array::from_fn(|i| std::array::from_fn(|j| g[(i, j)]))
}

/// The `6 × 6` rigid-body mass matrix about `p` of a body of mass `m`, centre of gravity `cg`
/// and inertia `i_cg` about its CG: `R = [m I, −m[d]×; m[d]×, I_cg − m[d]×²]`, `d = cg − p`
/// (the parallel-axis theorem in matrix form).
pub fn rigid_mass_matrix(
    mass_kg: f64,
    cg: &Point3<f64>,
    i_cg: &Matrix3<f64>,
    p: &Point3<f64>,
) -> Matrix6<f64> {
    let s = (cg - p).cross_matrix();
    let mut r = Matrix6::zeros();
    r.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * mass_kg));
    r.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s * mass_kg));
    r.fixed_view_mut::<3, 3>(3, 0).copy_from(&(s * mass_kg));
    r.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(i_cg - s * s * mass_kg));
    r
}

/// Rigid-body mass properties `(mass, cg, inertia about cg)` from a `6 × 6` rigid-body mass
/// matrix `R = Φ_rᵀ M Φ_r` about point `p` (the inverse of [`rigid_mass_matrix`]).
pub fn mass_properties(r: &Mat<f64>, p: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
    let m = r[(0, 0)];
    // R[3..6, 0..3] = m [d]×: ([d]×)[2][1] = d_x, [0][2] = d_y, [1][0] = d_z.
    let d = Vector3::new(r[(5, 1)] / m, r[(3, 2)] / m, r[(4, 0)] / m);
    let s = d.cross_matrix();
    let i_cg = Matrix3::from_fn(|i, j| r[(3 + i, 3 + j)]) + s * s * m;
    (m, (Point3::from(p) + d).into(), mat3_rows(&i_cg))
}
