//! Superelement component: reduced matrices on boundary nodes plus generalized coordinates.
//!
//! The coordinates are `x = [x_b; q]`: the six physical DOFs `[ux, uy, uz, rx, ry, rz]` of each
//! boundary node (node `i` owns `6i … 6i + 5`) and the generalized coordinates `q` (for a
//! Craig-Bampton reduction the fixed-interface modal amplitudes; Craig & Bampton, "Coupling of
//! substructures for dynamic analyses", AIAA J. 6(7), 1968). The matrices are used as given:
//!
//! ```text
//! M = M_r,  K = K_r,  u(node i) = x_b[6i .. 6i + 6]  (the node's DOFs are coordinates),
//! C = α M_r + β K_r  (Rayleigh)  or  c_jj = 2 ζ √(k_jj m_jj), j ≥ 6 n_b  (modal on q),
//! ```
//!
//! so the assembly is exact: no mode shape is truncated to the boundary nodes, and the boundary
//! DOFs can be the slaves of rigid connections. The modal form is `2 ζ ω_j` on a mass-normalised
//! fixed-interface coordinate (`k_jj = ω_j²`, `m_jj = 1`), the beam's Craig-Bampton rule.
//!
//! Rigid-body properties: with `R` the `n × 6` geometric rigid-body motions of the boundary nodes
//! about the origin (`q = 0`), `Rᵀ M_r R` is the component's 6 × 6 rigid-body mass (mass, CG and
//! inertia, [`crate::dynamics::fe::mass_properties`]) and `K_r R = 0` when the component is
//! free-free ([`is_free_free`]).

use faer::Mat;

use super::component::{ComponentNode, DOF_NAMES, ReducedComponent};
use super::fe::{mass_properties, rigid_transform};
use super::linalg;
use crate::model::components::{DampingSpec, SuperelementSpec};

/// `‖K_r R‖ ≤ FREE_TOL ‖K_r‖ ‖R‖` (Frobenius norms): the geometric rigid-body motions are
/// free (round-off of a sparse reduction leaves ~1e-13).
pub const FREE_TOL: f64 = 1e-8;

/// The `n × n` matrix of `rows` (validated square by [`crate::model::validate`]), symmetrized.
fn matrix(rows: &[Vec<f64>], n: usize) -> Mat<f64> {
    let a = Mat::from_fn(n, n, |i, j| {
        rows.get(i).and_then(|r| r.get(j)).copied().unwrap_or(0.0)
    });
    linalg::symmetrize(a.as_ref())
}

/// Number of coordinates (`6 n_b + n_q`: the rows of the stiffness).
pub fn n_coords(spec: &SuperelementSpec) -> usize {
    spec.stiffness.len()
}

/// Reduced stiffness `K_r`.
pub fn stiffness(spec: &SuperelementSpec) -> Mat<f64> {
    matrix(&spec.stiffness, n_coords(spec))
}

/// Reduced mass `M_r`.
pub fn mass(spec: &SuperelementSpec) -> Mat<f64> {
    matrix(&spec.mass, n_coords(spec))
}

/// `n × 6` rigid-body motions about the origin: rows of node `i` are its rigid transform, the
/// generalized coordinates stay at zero.
pub fn rigid_vectors(spec: &SuperelementSpec) -> Mat<f64> {
    let n = n_coords(spec);
    let mut r = Mat::<f64>::zeros(n, 6);
    for (g, node) in spec.nodes.iter().enumerate() {
        let t = rigid_transform(node.position_m, [0.0; 3]);
        for (a, row) in t.iter().enumerate() {
            for (c, &v) in row.iter().enumerate() {
                if 6 * g + a < n {
                    r[(6 * g + a, c)] = v;
                }
            }
        }
    }
    r
}

/// Whether `K_r` annihilates the six rigid-body motions of the boundary nodes (a free-free
/// component: `‖K_r R‖ ≤ FREE_TOL ‖K_r‖ ‖R‖`).
pub fn is_free_free(spec: &SuperelementSpec) -> bool {
    let k = stiffness(spec);
    let r = rigid_vectors(spec);
    let kr = &k * &r;
    kr.as_ref().norm_l2() <= FREE_TOL * k.as_ref().norm_l2() * r.as_ref().norm_l2()
}

/// Mass (kg), CG (m) and inertia about the CG (kg m²) of `Rᵀ M_r R`.
pub fn rigid_mass_properties(spec: &SuperelementSpec) -> (f64, [f64; 3], [[f64; 3]; 3]) {
    let r = rigid_vectors(spec);
    let m = mass(spec);
    let rr = r.transpose() * &m * &r;
    if rr[(0, 0)] > 0.0 {
        mass_properties(&rr, [0.0; 3])
    } else {
        (0.0, [0.0; 3], [[0.0; 3]; 3])
    }
}

/// Natural frequency of generalized coordinate `j` alone, `√(k_jj / m_jj) / 2π`, Hz (the
/// fixed-interface frequency of a Craig-Bampton coordinate).
fn coordinate_hz(k: &Mat<f64>, m: &Mat<f64>, j: usize) -> f64 {
    let (kj, mj) = (k[(j, j)], m[(j, j)]);
    if mj > 0.0 && kj > 0.0 {
        (kj / mj).sqrt() / (2.0 * std::f64::consts::PI)
    } else {
        0.0
    }
}

fn damping(spec: &SuperelementSpec, k: &Mat<f64>, m: &Mat<f64>) -> Mat<f64> {
    let n = k.nrows();
    let nb = 6 * spec.nodes.len();
    match spec.damping {
        DampingSpec::None => Mat::zeros(n, n),
        DampingSpec::Rayleigh {
            alpha_per_s,
            beta_s,
        } => m * alpha_per_s + k * beta_s,
        DampingSpec::Modal { ratio } => Mat::from_fn(n, n, |i, j| {
            if i == j && i >= nb {
                2.0 * ratio * (k[(i, i)].max(0.0) * m[(i, i)].max(0.0)).sqrt()
            } else {
                0.0
            }
        }),
    }
}

/// Build the component (see the module notes). The spec's shapes, finiteness and symmetry are
/// checked by [`crate::model::validate`]; a matrix whose size does not fit the nodes is refused
/// here too, naming the field.
pub fn build_superelement(spec: &SuperelementSpec) -> Result<ReducedComponent, String> {
    let n = n_coords(spec);
    let nb = 6 * spec.nodes.len();
    if spec.nodes.is_empty() || n < nb || spec.mass.len() != n {
        return Err(format!(
            "superelement: {} nodes need at least {nb} coordinates; stiffness has {n} rows, mass {}",
            spec.nodes.len(),
            spec.mass.len()
        ));
    }
    let stiffness = stiffness(spec);
    let mass = mass(spec);
    let damping = damping(spec, &stiffness, &mass);
    let mut coords = Vec::with_capacity(n);
    for node in &spec.nodes {
        for d in DOF_NAMES {
            coords.push(format!("{}/{d}", node.name));
        }
    }
    for j in nb..n {
        coords.push(format!(
            "generalized coordinate {} ({:.3} Hz)",
            j - nb + 1,
            coordinate_hz(&stiffness, &mass, j)
        ));
    }
    let nodes = spec
        .nodes
        .iter()
        .enumerate()
        .map(|(i, node)| {
            let mut recovery = Mat::<f64>::zeros(6, n);
            let mut direct = [None; 6];
            for (k, d) in direct.iter_mut().enumerate() {
                recovery[(k, 6 * i + k)] = 1.0;
                *d = Some(6 * i + k);
            }
            ComponentNode::active(node.name.clone(), node.position_m, recovery, direct)
        })
        .collect();
    Ok(ReducedComponent::from_matrices(
        coords,
        [mass, stiffness, damping],
        nodes,
    ))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
mod tests {
    use super::*;
    use crate::model::components::ModalNodeSpec;

    /// Two nodes joined by an axial spring k, with point masses m at each: the rigid mass is 2m
    /// at the midpoint, the matrices are free-free, and the assembled coordinates are the nodes'.
    #[test]
    fn two_node_spring_is_free_with_the_rigid_mass_of_its_parts() {
        let (k, m) = (1.0e4, 2.0);
        let n = 12;
        let mut ks = vec![vec![0.0; n]; n];
        let mut ms = vec![vec![0.0; n]; n];
        // axial x spring between node 0 (x = 0) and node 1 (x = 1); point masses, no rotary inertia
        ks[0][0] = k;
        ks[6][6] = k;
        ks[0][6] = -k;
        ks[6][0] = -k;
        for d in 0..3 {
            ms[d][d] = m;
            ms[6 + d][6 + d] = m;
        }
        let spec = SuperelementSpec {
            nodes: vec![
                ModalNodeSpec {
                    name: "a".into(),
                    position_m: [0.0, 0.0, 0.0],
                },
                ModalNodeSpec {
                    name: "b".into(),
                    position_m: [1.0, 0.0, 0.0],
                },
            ],
            stiffness: ks,
            mass: ms,
            damping: DampingSpec::None,
        };
        assert!(is_free_free(&spec));
        let (mass_kg, cg_m, _) = rigid_mass_properties(&spec);
        assert!((mass_kg - 2.0 * m).abs() < 1e-12);
        assert!((cg_m[0] - 0.5).abs() < 1e-12, "{cg_m:?}");
        let c = build_superelement(&spec).expect("valid");
        assert_eq!(c.n_coords(), 12);
        assert_eq!(c.node("b").map(|nd| nd.direct[0]), Some(Some(6)));
    }
}
