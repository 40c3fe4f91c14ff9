//! Rigid-body mass properties from a rigid-body mass matrix or from mass-normalised rigid-body
//! modes.
//!
//! About a point `P`, the rigid-body mass matrix of a structure is (d = cg − P)
//!
//! ```text
//! M_rr = Gᵀ M G = [m 1, −m[d]×; m[d]×, I_cg − m[d]×²],
//! ```
//!
//! with `G` the geometric rigid-body vectors (the node rows `[1, −[x − P]×; 0, 1]`). This is the
//! NASTRAN weight generator's `MO` and the scenario's modal-component mass
//! ([`crate::dynamics::modal`]). Free-free FE codes return six mass-normalised rigid-body modes
//! that are arbitrary combinations of the geometric ones, `Φ_r = G Q` with `Φ_rᵀ M Φ_r = 1`, so
//! `Qᵀ M_rr Q = 1` and
//!
//! ```text
//! M_rr = (Q Qᵀ)⁻¹.
//! ```
//!
//! `Q` is fitted by least squares over the nodes the modes are known at (`Q = (GᵀG)⁻¹ Gᵀ Φ_r`);
//! the fit residual says whether the modes are rigid motions at all.

use faer::Mat;

use super::MassProperties;
use crate::dynamics::fe::{mass_properties, rigid_transform};
use crate::dynamics::linalg::solve_spd;

/// The result of fitting rigid-body modes.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidFit {
    /// `M_rr` about `reference_m`.
    pub rigid_mass: [[f64; 6]; 6],
    /// The point `M_rr` is taken about, m.
    pub reference_m: [f64; 3],
    /// `‖Φ_r − G Q‖ / ‖Φ_r‖` (Frobenius): 0 for exact rigid motions, about the print precision
    /// for printed ones.
    pub residual: f64,
}

/// Mass properties of a 6×6 rigid-body mass matrix about `p`. Refuses a matrix that is not of
/// the rigid-body form to `tol` (relative): translational block not `m 1`, coupling block not
/// skew, mass or inertia not positive.
pub fn properties_of_rigid_mass(
    m6: &[[f64; 6]; 6],
    p: [f64; 3],
    tol: f64,
) -> Result<MassProperties, String> {
    let r = Mat::<f64>::from_fn(6, 6, |i, j| 0.5 * (m6[i][j] + m6[j][i]));
    let (m, d_abs, inertia) = mass_properties(&r, p);
    if !(m.is_finite() && m > 0.0) {
        return Err(format!("mass {m} is not positive"));
    }
    for i in 0..3 {
        for j in 0..3 {
            let want = if i == j { m } else { 0.0 };
            if (r[(i, j)] - want).abs() > tol * m {
                return Err(format!(
                    "translational block is not m·1 (entry ({}, {}) = {:.6e}, m = {m:.6e})",
                    i + 1,
                    j + 1,
                    r[(i, j)]
                ));
            }
        }
    }
    let d = [d_abs[0] - p[0], d_abs[1] - p[1], d_abs[2] - p[2]];
    let s = crate::dynamics::linalg::skew(d);
    // Lengths against the radius of gyration about P, sqrt(tr(M_rot) / m).
    let gyration = ((r[(3, 3)] + r[(4, 4)] + r[(5, 5)]).abs() / m).sqrt();
    let scale = m * gyration;
    for i in 0..3 {
        for j in 0..3 {
            if (r[(3 + i, j)] - m * s[i][j]).abs() > tol * scale {
                return Err(format!(
                    "coupling block is not m[d]× (entry ({}, {}))",
                    4 + i,
                    1 + j
                ));
            }
        }
    }
    let trace = inertia[0][0] + inertia[1][1] + inertia[2][2];
    let ev = crate::model::plausibility::sym3_eigenvalues(&inertia);
    if ev.iter().any(|&e| e <= -tol * trace) || trace <= 0.0 {
        return Err(format!(
            "inertia about the CG is not positive definite (principal moments {:.6e}, {:.6e}, {:.6e})",
            ev[0], ev[1], ev[2]
        ));
    }
    Ok(MassProperties {
        mass_kg: m,
        cg_m: d_abs,
        inertia_kg_m2: inertia,
    })
}

/// Fit six rigid-body modes known at nodes: `modes[k][n]` is mode `k` at node `n` (position
/// `positions[n]`), six values (`[T1, T2, T3, R1, R2, R3]`, or translations with
/// `translations_only`). The modes must be mass-normalised. `M_rr` is returned about the
/// centroid of the nodes (best conditioned).
pub fn fit_rigid_modes(
    positions: &[[f64; 3]],
    modes: &[Vec<[f64; 6]>],
    translations_only: bool,
) -> Result<RigidFit, String> {
    let nn = positions.len();
    if modes.len() != 6 {
        return Err(format!("{} rigid-body modes, need 6", modes.len()));
    }
    let per = if translations_only { 3 } else { 6 };
    if nn == 0 || (translations_only && nn < 3) {
        return Err(format!("{nn} nodes: too few to fit rigid-body motions"));
    }
    let mut c = [0.0; 3];
    for x in positions {
        for k in 0..3 {
            c[k] += x[k] / nn as f64;
        }
    }
    let rows = nn * per;
    let g = Mat::<f64>::from_fn(rows, 6, |i, j| {
        rigid_transform(positions[i / per], c)[i % per][j]
    });
    let phi = Mat::<f64>::from_fn(rows, 6, |i, k| {
        modes[k].get(i / per).map_or(f64::NAN, |u| u[i % per])
    });
    let gtg = g.transpose() * &g;
    let gtp = g.transpose() * &phi;
    let q = solve_spd(gtg.as_ref(), gtp.as_ref(), "GᵀG of the node positions")
        .map_err(|_| "the nodes do not determine a rigid motion (all on one line?)".to_owned())?;
    let fit = &g * &q;
    let mut res = 0.0;
    let mut norm = 0.0;
    for i in 0..rows {
        for k in 0..6 {
            res += (phi[(i, k)] - fit[(i, k)]).powi(2);
            norm += phi[(i, k)].powi(2);
        }
    }
    if !(norm.is_finite() && norm > 0.0) {
        return Err("the rigid-body modes are zero or not finite".to_owned());
    }
    let qqt = &q * q.transpose();
    let eye = Mat::<f64>::identity(6, 6);
    let m = solve_spd(qqt.as_ref(), eye.as_ref(), "Q Qᵀ").map_err(|_| {
        "the six rigid-body modes are not independent (Q Qᵀ is singular)".to_owned()
    })?;
    let mut rigid_mass = [[0.0; 6]; 6];
    for (i, row) in rigid_mass.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = 0.5 * (m[(i, j)] + m[(j, i)]);
        }
    }
    Ok(RigidFit {
        rigid_mass,
        reference_m: c,
        residual: (res / norm).sqrt(),
    })
}

/// The largest relative difference of two sets of mass properties: mass, CG (against the
/// radius of gyration) and inertia (against its trace).
pub fn properties_difference(a: &MassProperties, b: &MassProperties) -> f64 {
    let trace = a.inertia_kg_m2[0][0] + a.inertia_kg_m2[1][1] + a.inertia_kg_m2[2][2];
    let gyration = (trace / a.mass_kg).sqrt();
    let mut d: f64 = (a.mass_kg - b.mass_kg).abs() / a.mass_kg;
    for k in 0..3 {
        d = d.max((a.cg_m[k] - b.cg_m[k]).abs() / gyration);
        for j in 0..3 {
            d = d.max((a.inertia_kg_m2[k][j] - b.inertia_kg_m2[k][j]).abs() / trace);
        }
    }
    d
}

#[cfg(test)]
#[allow(clippy::expect_used)]
mod tests {
    use super::*;

    /// Three point masses: `M_rr` from the geometric vectors about the origin, mass-normalised
    /// rigid modes built as `G Q` with a random-like Q: `(Q Qᵀ)⁻¹` returns the same mass, CG and
    /// inertia (exact arithmetic up to round-off: 1e-10).
    #[test]
    fn rigid_mass_from_mass_normalised_modes_is_the_point_mass_sum() {
        let pts = [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.5],
            [1.0, 1.5, -0.2],
            [0.5, -1.0, 0.3],
        ];
        let masses = [3.0, 5.0, 2.0, 4.0];
        // M_rr = Σ m_n G_nᵀ G_n (translational rows: point masses).
        let mut mrr = Mat::<f64>::zeros(6, 6);
        for (x, m) in pts.iter().zip(masses) {
            let g = rigid_transform(*x, [0.0; 3]);
            for i in 0..6 {
                for j in 0..6 {
                    mrr[(i, j)] += m * (0..3).map(|k| g[k][i] * g[k][j]).sum::<f64>();
                }
            }
        }
        // Q = L⁻ᵀ R with M_rr = L Lᵀ and R a rotation-like mixing: Qᵀ M_rr Q = Rᵀ R = 1.
        let llt = mrr.llt(faer::Side::Lower).expect("SPD");
        let l = llt.L().to_owned();
        let mut rmix = Mat::<f64>::identity(6, 6);
        let (s, c) = 0.7f64.sin_cos();
        rmix[(0, 0)] = c;
        rmix[(0, 4)] = -s;
        rmix[(4, 0)] = s;
        rmix[(4, 4)] = c;
        let eye = Mat::<f64>::identity(6, 6);
        let lt_inv = solve_spd((&l * l.transpose()).as_ref(), eye.as_ref(), "x").expect("spd");
        let q = &lt_inv * &l * &rmix; // = L⁻ᵀ R
        let modes: Vec<Vec<[f64; 6]>> = (0..6)
            .map(|k| {
                pts.iter()
                    .map(|x| {
                        let g = rigid_transform(*x, [0.0; 3]);
                        let mut u = [0.0; 6];
                        for i in 0..6 {
                            u[i] = (0..6).map(|j| g[i][j] * q[(j, k)]).sum();
                        }
                        u
                    })
                    .collect()
            })
            .collect();
        let fit = fit_rigid_modes(&pts, &modes, false).expect("fit");
        assert!(fit.residual < 1e-12, "{}", fit.residual);
        let got = properties_of_rigid_mass(&fit.rigid_mass, fit.reference_m, 1e-9).expect("props");
        let mut m6 = [[0.0; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                m6[i][j] = mrr[(i, j)];
            }
        }
        let want = properties_of_rigid_mass(&m6, [0.0; 3], 1e-9).expect("props");
        assert!((want.mass_kg - 14.0).abs() < 1e-12);
        assert!(
            properties_difference(&want, &got) < 1e-10,
            "{want:?} {got:?}"
        );
        // translations only: the same from three values per node
        let fit3 = fit_rigid_modes(&pts, &modes, true).expect("fit");
        let got3 = properties_of_rigid_mass(&fit3.rigid_mass, fit3.reference_m, 1e-9).expect("p");
        assert!(properties_difference(&want, &got3) < 1e-10);
    }
}
