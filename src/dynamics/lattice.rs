//! A generated 3-D frame lattice, for tests and benchmarks of the sparse reduction: nodes on an
//! `nx × ny × nz` grid with spacing `h`, an Euler-Bernoulli frame element (12 DOF, consistent
//! mass, the element of [`super::beam`]) along every grid edge, rigid joints. Its matrices are
//! sparse (a node couples to at most six neighbours) and it has the stiffness of a space frame,
//! so `K` with one face clamped is positive definite. With a square cross-section and equal
//! bending stiffnesses the lattice has the symmetry of a square prism, so its bending modes come
//! in degenerate pairs: a test of eigensolvers on repeated eigenvalues.
//!
//! DOF `6 · node + c` (`c` in `[ux, uy, uz, rx, ry, rz]`), node `ix + nx (iy + ny iz)`.

use super::beam::element_local;
use super::sparse::{SparseError, SparseMatrix};
use crate::model::components::SectionSpec;

/// Grid size and properties.
#[derive(Clone, Debug, PartialEq)]
pub struct LatticeSpec {
    /// Nodes along x, y, z.
    pub nodes: [usize; 3],
    /// Grid spacing, m.
    pub spacing_m: f64,
    /// Section of every element.
    pub section: SectionSpec,
}

impl LatticeSpec {
    /// An aluminium-tube-like frame (EA 2e7 N, EI 2e4 N m² both planes, GJ 1.5e4 N m², 0.8 kg/m)
    /// with the given grid and 0.1 m spacing.
    pub fn tube_frame(nodes: [usize; 3]) -> Self {
        Self {
            nodes,
            spacing_m: 0.1,
            section: SectionSpec {
                ea_n: 2.0e7,
                ei_flap_n_m2: 2.0e4,
                ei_chord_n_m2: 2.0e4,
                gj_n_m2: 1.5e4,
                mass_per_length_kg_m: 0.8,
                polar_inertia_per_length_kg_m: 2.0e-4,
            },
        }
    }
}

/// The assembled lattice.
#[derive(Clone, Debug)]
pub struct Lattice {
    /// Stiffness, N/m (6 DOF per node).
    pub stiffness: SparseMatrix,
    /// Consistent mass, kg.
    pub mass: SparseMatrix,
    /// Node positions, m.
    pub positions_m: Vec<[f64; 3]>,
}

impl LatticeSpec {
    /// Node number of grid point `(ix, iy, iz)`.
    pub fn node(&self, ix: usize, iy: usize, iz: usize) -> usize {
        ix + self.nodes[0] * (iy + self.nodes[1] * iz)
    }

    /// Assemble `K` and `M`.
    pub fn build(&self) -> Result<Lattice, SparseError> {
        let [nx, ny, nz] = self.nodes;
        let (ke, me) = element_local(&self.section, self.spacing_m);
        let mut kt = Vec::new();
        let mut mt = Vec::new();
        let mut positions_m = Vec::with_capacity(nx * ny * nz);
        for iz in 0..nz {
            for iy in 0..ny {
                for ix in 0..nx {
                    let h = self.spacing_m;
                    positions_m.push([ix as f64 * h, iy as f64 * h, iz as f64 * h]);
                    let a = self.node(ix, iy, iz);
                    let ends = [
                        (ix + 1 < nx).then(|| self.node(ix + 1, iy, iz)),
                        (iy + 1 < ny).then(|| self.node(ix, iy + 1, iz)),
                        (iz + 1 < nz).then(|| self.node(ix, iy, iz + 1)),
                    ];
                    for (axis, b) in ends.iter().enumerate() {
                        if let Some(b) = *b {
                            let dofs = element_dofs(axis, a, b);
                            for (r, (kr, mr)) in ke.iter().zip(me.iter()).enumerate() {
                                for (c, (&kv, &mv)) in kr.iter().zip(mr.iter()).enumerate() {
                                    if kv != 0.0 {
                                        kt.push((dofs[r], dofs[c], kv));
                                    }
                                    if mv != 0.0 {
                                        mt.push((dofs[r], dofs[c], mv));
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        let n = 6 * nx * ny * nz;
        Ok(Lattice {
            stiffness: SparseMatrix::from_triplets(n, n, &kt)?,
            mass: SparseMatrix::from_triplets(n, n, &mt)?,
            positions_m,
        })
    }
}

/// Global DOFs of the 12 local DOFs of an element along global axis `axis` from node `a` to
/// `b`: the local frame (e₁ along the element, e₂, e₃) is the cyclic permutation of (x, y, z)
/// starting at `axis`, so it stays right-handed and rotations map like translations.
fn element_dofs(axis: usize, a: usize, b: usize) -> [usize; 12] {
    let perm = [axis, (axis + 1) % 3, (axis + 2) % 3];
    let mut d = [0usize; 12];
    for (end, node) in [a, b].into_iter().enumerate() {
        for (l, &g) in perm.iter().enumerate() {
            d[6 * end + l] = 6 * node + g;
            d[6 * end + 3 + l] = 6 * node + 3 + g;
        }
    }
    d
}
