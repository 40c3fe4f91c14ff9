//! Rigid-body geometry on nalgebra's fixed-size types, shared by the model checks, the dynamics
//! and the renderer, and the conversions between them and the scenario file's plain arrays.
//!
//! A rigid motion of point `p` — translation `u_p`, small rotation `θ` — moves point `x` by
//! `u_x = u_p + θ × (x − p)` and rotates it by `θ_x = θ`; with the cross-product matrix
//! `[d]× v = d × v` this is `[u_x; θ_x] = [I, −[x − p]×; 0, I] [u_p; θ]` (θ × d = −[d]× θ).

use nalgebra::{Matrix3, Matrix6, Point3};

use super::components::Mat3;

/// A scenario [`Mat3`] (row-major, `m[i][j]` = row i, column j) as a nalgebra matrix.
pub fn matrix3(m: &Mat3) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| m[i][j])
}

/// A nalgebra matrix as a scenario [`Mat3`] (row-major): the inverse of [`matrix3`].
pub fn mat3_rows(m: &Matrix3<f64>) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

/// The `6 × 6` rigid transformation from the motion of point `p` to the motion of point `x`:
/// `[I, −[x − p]×; 0, I]` (module docs).
pub fn rigid_transform_matrix(x: &Point3<f64>, p: &Point3<f64>) -> Matrix6<f64> {
    let mut g = Matrix6::identity();
    g.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&-(x - p).cross_matrix());
    g
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector3, Vector6};

    /// The transformation applied to a rigid motion gives `u_p + θ × (x − p)` computed with the
    /// cross product directly, and leaves the rotation unchanged (exact in floating point up to
    /// the round-off of one cross product, 1e-15 relative).
    #[test]
    fn rigid_transform_moves_a_point_by_the_cross_product() {
        let (x, p) = (Point3::new(1.5, -0.25, 2.0), Point3::new(-0.5, 0.75, 0.1));
        let (u, th) = (
            Vector3::new(0.1, -0.2, 0.3),
            Vector3::new(0.02, 0.05, -0.04),
        );
        let motion = Vector6::new(u.x, u.y, u.z, th.x, th.y, th.z);
        let got = rigid_transform_matrix(&x, &p) * motion;
        let want = u + th.cross(&(x - p));
        assert!((got.fixed_rows::<3>(0) - want).amax() < 1e-15);
        assert_eq!(got.fixed_rows::<3>(3), th);
    }

    /// `matrix3` reads rows as rows (an asymmetric matrix), and `mat3_rows` inverts it.
    #[test]
    fn mat3_conversions_keep_rows_and_columns() {
        let a = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]];
        let m = matrix3(&a);
        assert_eq!(m[(0, 2)], 3.0);
        assert_eq!(m[(2, 0)], 7.0);
        assert_eq!(mat3_rows(&m), a);
    }
}
