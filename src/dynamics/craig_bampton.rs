//! Craig-Bampton component mode synthesis (Craig & Bampton, AIAA J. 6(7), 1968).
//!
//! Partition the DOFs into boundary `b` and interior `i`. Static constraint modes
//! `Φ_c = −K_ii⁻¹ K_ib` (interior response to unit boundary displacements, no interior load) and
//! fixed-interface normal modes `(K_ii − ω² M_ii) φ = 0`, mass-normalised, give
//!
//! ```text
//! x = T [x_b; q],   T = [I 0; Φ_c Φ_n],   M_r = Tᵀ M T,   K_r = Tᵀ K T,   f_r = Tᵀ f.
//! ```
//!
//! `K_r` is block diagonal: `K_bb + K_bi Φ_c` (the Guyan stiffness) and `diag(ω_n²)`. Keeping
//! no modes is Guyan reduction. A free-free component works as long as its boundary restrains all
//! rigid-body motion (then `K_ii` is positive definite and the constraint modes contain the rigid
//! modes exactly, so mass properties are preserved); otherwise `K_ii` is singular and this is an
//! error naming the component. CB is a Rayleigh-Ritz method on nested subspaces: the coupled
//! frequencies approach the unreduced ones from above, monotonically as modes are added.

use faer::{Mat, MatRef};

use super::linalg::{self, LinalgError};

/// Which fixed-interface modes to keep: the first `max_modes`, and/or those below `cutoff_hz`
/// (both: the smaller set; neither: Guyan, no modes).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModeSelection {
    /// Keep at most this many modes.
    pub max_modes: Option<usize>,
    /// Keep the modes with frequency below this, Hz.
    pub cutoff_hz: Option<f64>,
}

/// What a reduction kept and dropped.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ReductionReport {
    /// Boundary DOFs kept physical.
    pub boundary_dofs: usize,
    /// Fixed-interface modes kept.
    pub kept_modes: usize,
    /// Cut-off frequency asked for, Hz.
    pub cutoff_hz: Option<f64>,
    /// Highest kept fixed-interface frequency, Hz.
    pub highest_kept_hz: Option<f64>,
    /// Lowest dropped fixed-interface frequency, Hz (`None`: nothing dropped).
    pub first_dropped_hz: Option<f64>,
}

/// Craig-Bampton failures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CbError {
    /// `K_ii` is singular: the boundary does not restrain all rigid-body motion of the component.
    #[error(
        "component '{component}': interior stiffness K_ii is singular (the boundary does not restrain all rigid-body motion; add boundary DOFs)"
    )]
    SingularInterior {
        /// Component name.
        component: String,
    },
    /// `M_ii` is not positive definite (a massless interior DOF).
    #[error(
        "component '{component}': interior mass M_ii is not positive definite (massless interior DOF; make it a boundary DOF)"
    )]
    MasslessInterior {
        /// Component name.
        component: String,
    },
    /// Bad input.
    #[error("component '{component}': {reason}")]
    Invalid {
        /// Component name.
        component: String,
        /// Why.
        reason: String,
    },
    /// Solver failure.
    #[error("component '{component}': {source}")]
    Linalg {
        /// Component name.
        component: String,
        /// Cause.
        source: LinalgError,
    },
}

/// A Craig-Bampton reduction.
#[derive(Clone, Debug)]
pub struct CbReduction {
    /// `n × (n_b + n_q)`: physical DOFs (original order) from `[x_b; q]`.
    pub t: Mat<f64>,
    /// Reduced mass `Tᵀ M T`.
    pub mass: Mat<f64>,
    /// Reduced stiffness `Tᵀ K T`.
    pub stiffness: Mat<f64>,
    /// Boundary DOF indices (original numbering), in the order of `x_b`.
    pub boundary: Vec<usize>,
    /// Kept fixed-interface frequencies, Hz.
    pub fixed_interface_hz: Vec<f64>,
    /// Report.
    pub report: ReductionReport,
}

/// Reduce `(M, K)` by Craig-Bampton with boundary DOFs `boundary` (original indices).
pub fn craig_bampton(
    component: &str,
    m: MatRef<'_, f64>,
    k: MatRef<'_, f64>,
    boundary: &[usize],
    selection: &ModeSelection,
) -> Result<CbReduction, CbError> {
    let n = m.nrows();
    let inv = |reason: String| CbError::Invalid {
        component: component.to_string(),
        reason,
    };
    if m.ncols() != n || k.nrows() != n || k.ncols() != n {
        return Err(inv("M and K shapes differ".into()));
    }
    let mut is_b = vec![false; n];
    for &b in boundary {
        if b >= n {
            return Err(inv(format!("boundary DOF {b} out of range (n = {n})")));
        }
        if is_b[b] {
            return Err(inv(format!("boundary DOF {b} listed twice")));
        }
        is_b[b] = true;
    }
    if let Some(c) = selection.cutoff_hz
        && !(c.is_finite() && c >= 0.0)
    {
        return Err(inv(format!("cutoff_hz must be finite and ≥ 0, got {c}")));
    }
    let interior: Vec<usize> = (0..n).filter(|&i| !is_b[i]).collect();
    let (nb, ni) = (boundary.len(), interior.len());
    let kii = linalg::submatrix(k, &interior, &interior);
    let kib = linalg::submatrix(k, &interior, boundary);
    let mii = linalg::submatrix(m, &interior, &interior);
    let phi_c = match linalg::solve_spd(kii.as_ref(), kib.as_ref(), "K_ii") {
        Ok(x) => -x,
        Err(LinalgError::NotPositiveDefinite(_)) => {
            return Err(CbError::SingularInterior {
                component: component.to_string(),
            });
        }
        Err(e) => {
            return Err(CbError::Linalg {
                component: component.to_string(),
                source: e,
            });
        }
    };
    // Inverse form (K_ii is SPD, just factorised): the kept — lowest — modes carry round-off
    // n ε λ/λ₁ instead of the M-Cholesky form's n ε λ_max/λ (4e-6 on mode 1 of a beam lattice
    // with rotational DOFs, where λ_max/λ₁ ≈ 1e9). A massless interior direction (θ = 0)
    // leaves fewer than n_i pairs.
    let (lam, phi) = match linalg::sym_generalized_eig_lowest(kii.as_ref(), mii.as_ref()) {
        Ok(x) if x.0.len() < ni => {
            return Err(CbError::MasslessInterior {
                component: component.to_string(),
            });
        }
        Ok(x) => x,
        Err(LinalgError::NotPositiveDefinite(_)) => {
            return Err(CbError::MasslessInterior {
                component: component.to_string(),
            });
        }
        Err(e) => {
            return Err(CbError::Linalg {
                component: component.to_string(),
                source: e,
            });
        }
    };
    let freqs: Vec<f64> = lam
        .iter()
        .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    let mut nq = match selection.max_modes {
        Some(c) => c.min(ni),
        None if selection.cutoff_hz.is_some() => ni,
        None => 0,
    };
    if let Some(c) = selection.cutoff_hz {
        nq = nq.min(freqs.iter().take_while(|&&f| f < c).count());
    }
    let mut t = Mat::<f64>::zeros(n, nb + nq);
    for (j, &b) in boundary.iter().enumerate() {
        t[(b, j)] = 1.0;
        for (r, &i) in interior.iter().enumerate() {
            t[(i, j)] = phi_c[(r, j)];
        }
    }
    for q in 0..nq {
        for (r, &i) in interior.iter().enumerate() {
            t[(i, nb + q)] = phi[(r, q)];
        }
    }
    let mass = linalg::symmetrize((t.transpose() * m * &t).as_ref());
    let stiffness = linalg::symmetrize((t.transpose() * k * &t).as_ref());
    let report = ReductionReport {
        boundary_dofs: nb,
        kept_modes: nq,
        cutoff_hz: selection.cutoff_hz,
        highest_kept_hz: if nq > 0 { Some(freqs[nq - 1]) } else { None },
        first_dropped_hz: freqs.get(nq).copied(),
    };
    Ok(CbReduction {
        t,
        mass,
        stiffness,
        boundary: boundary.to_vec(),
        fixed_interface_hz: freqs[..nq].to_vec(),
        report,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::dynamics::beam::build_beam;
    use crate::dynamics::fe::{FeModel, mass_properties};
    use crate::dynamics::linalg::{sym_generalized_eig, undamped_frequencies_hz};
    use crate::model::components::{BeamSpec, StationSpec};

    fn mat(rows: &[&[f64]]) -> Mat<f64> {
        Mat::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
    }

    #[test]
    fn juliafem_public_case() {
        // Fact: JuliaFEM/ModelReduction.jl test/test_craig_bampton.jl; 1e-6 is the
        // printed precision.
        let k = mat(&[
            &[2.0, -1.0, 0.0, 0.0],
            &[-1.0, 2.0, -1.0, 0.0],
            &[0.0, -1.0, 2.0, -1.0],
            &[0.0, 0.0, -1.0, 1.0],
        ]);
        let m = Mat::from_fn(
            4,
            4,
            |i, j| if i == j { [2.0, 2.0, 2.0, 1.0][i] } else { 0.0 },
        );
        let sel = ModeSelection {
            max_modes: Some(3),
            cutoff_hz: None,
        };
        let r = craig_bampton("test", m.as_ref(), k.as_ref(), &[3], &sel).unwrap();
        let kd = [0.25, 0.292893, 1.0, 1.707107];
        for i in 0..4 {
            for j in 0..4 {
                let e = if i == j { kd[i] } else { 0.0 };
                assert!((r.stiffness[(i, j)] - e).abs() < 1e-6, "K[{i},{j}]");
            }
        }
        let md = mat(&[
            &[2.75, -1.207107, 0.5, 0.207107],
            &[-1.207107, 1.0, 0.0, 0.0],
            &[0.5, 0.0, 1.0, 0.0],
            &[0.207107, 0.0, 0.0, 1.0],
        ]);
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    (r.mass[(i, j)].abs() - md[(i, j)].abs()).abs() < 1e-6,
                    "M[{i},{j}] = {}",
                    r.mass[(i, j)]
                );
            }
        }
        let (lr, _) = sym_generalized_eig(r.stiffness.as_ref(), r.mass.as_ref()).unwrap();
        let (lf, _) = sym_generalized_eig(k.as_ref(), m.as_ref()).unwrap();
        for (i, e) in [0.07612, 0.617317, 1.382683, 1.92388].iter().enumerate() {
            assert!((lr[i] - e).abs() < 5e-6 && (lf[i] - e).abs() < 5e-6, "λ{i}");
        }
        assert_eq!(r.report.kept_modes, 3);
        assert_eq!(r.report.first_dropped_hz, None);
    }

    fn wing(stations: &[(&str, f64)], clamp: bool, n: usize) -> BeamSpec {
        let sec = crate::presets::xv15_test_section();
        BeamSpec {
            stations: stations
                .iter()
                .map(|(name, y)| StationSpec {
                    name: name.to_string(),
                    position_m: [0.0, *y, 0.0],
                })
                .collect(),
            sections: vec![sec; stations.len() - 1],
            elements_per_segment: n,
            flap_direction: [0.0, 0.0, 1.0],
            point_masses: vec![],
            clamps: if clamp {
                vec![stations[0].0.to_string()]
            } else {
                vec![]
            },
            damping: Default::default(),
            reduction: Default::default(),
        }
    }

    fn boundary_dofs(fe: &FeModel, name: &str) -> Vec<usize> {
        fe.node(name)
            .unwrap()
            .dofs
            .iter()
            .flatten()
            .copied()
            .collect()
    }

    #[test]
    fn split_beam_converges_from_above_to_the_unreduced_beam() {
        // Fact: CB is Rayleigh-Ritz on nested subspaces → coupled frequencies ≥ unreduced and
        // non-increasing with the kept modes; all modes kept = the unreduced model (1e-7, eigensolver round-off).
        let full = build_beam(&wing(
            &[("root", 0.0), ("mid", 2.65), ("tip", 5.3)],
            true,
            10,
        ))
        .unwrap();
        let f_full = undamped_frequencies_hz(full.stiffness.as_ref(), full.mass.as_ref()).unwrap();
        let a = build_beam(&wing(&[("root", 0.0), ("mid", 2.65)], true, 10)).unwrap();
        let b = build_beam(&wing(&[("mid", 2.65), ("tip", 5.3)], false, 10)).unwrap();
        let (ba, bb) = (boundary_dofs(&a, "mid"), boundary_dofs(&b, "mid"));
        let mut prev: Option<Vec<f64>> = None;
        let mut table = Vec::new();
        for nq in [0usize, 1, 2, 4, 8, 16, 60] {
            let sel = ModeSelection {
                max_modes: Some(nq),
                cutoff_hz: None,
            };
            let ra = craig_bampton("a", a.mass.as_ref(), a.stiffness.as_ref(), &ba, &sel).unwrap();
            let rb = craig_bampton("b", b.mass.as_ref(), b.stiffness.as_ref(), &bb, &sel).unwrap();
            let (qa, qb) = (ra.report.kept_modes, rb.report.kept_modes);
            let n = 6 + qa + qb;
            // global [x_mid(6); q_a; q_b]: shared boundary DOFs add
            let mut m = Mat::<f64>::zeros(n, n);
            let mut k = Mat::<f64>::zeros(n, n);
            let ma: Vec<usize> = (0..6).chain(6..6 + qa).collect();
            let mb: Vec<usize> = (0..6).chain(6 + qa..n).collect();
            for (r, map) in [(&ra, &ma), (&rb, &mb)] {
                for i in 0..map.len() {
                    for j in 0..map.len() {
                        m[(map[i], map[j])] += r.mass[(i, j)];
                        k[(map[i], map[j])] += r.stiffness[(i, j)];
                    }
                }
            }
            let f = undamped_frequencies_hz(k.as_ref(), m.as_ref()).unwrap();
            let errs: Vec<f64> = (0..6).map(|i| (f[i] - f_full[i]) / f_full[i]).collect();
            for (i, e) in errs.iter().enumerate() {
                // eigensolver round-off on a 1e3 stiffness spread: 1e-8
                assert!(*e > -1e-8, "nq={nq} mode {i} below the unreduced: {e}");
                if let Some(p) = &prev {
                    assert!(f[i] <= p[i] * (1.0 + 1e-8), "nq={nq} mode {i} not monotone");
                }
            }
            if nq == 60 {
                assert!(errs.iter().all(|e| e.abs() < 1e-7), "all modes: {errs:?}");
            }
            table.push((nq, errs));
            prev = Some(f);
        }
        for (nq, e) in &table {
            let s: Vec<String> = e.iter().map(|x| format!("{x:.2e}")).collect();
            eprintln!(
                "CB split wing, modes/component {nq:>2}: rel. err. modes 1-6 {}",
                s.join(" ")
            );
        }
    }

    #[test]
    fn free_free_reduction_preserves_mass_properties() {
        // Fact: the boundary restrains the rigid motion, so the constraint modes reproduce rigid
        // motion exactly → mass, CG, inertia preserved (round-off, 1e-10 relative).
        let fe = build_beam(&wing(&[("root", 0.0), ("tip", 5.3)], false, 12)).unwrap();
        let p = [0.3, -1.0, 0.7];
        let rfull = fe.rigid_body_modes(p);
        let full = rfull.transpose() * &fe.mass * &rfull;
        let bd = boundary_dofs(&fe, "root");
        let sel = ModeSelection {
            max_modes: None,
            cutoff_hz: Some(50.0),
        };
        let r = craig_bampton("wing", fe.mass.as_ref(), fe.stiffness.as_ref(), &bd, &sel).unwrap();
        // rigid motion in reduced coordinates: boundary rigid rows, q = 0
        let mut rr = Mat::<f64>::zeros(r.mass.nrows(), 6);
        for (j, &b) in bd.iter().enumerate() {
            for c in 0..6 {
                rr[(j, c)] = rfull[(b, c)];
            }
        }
        let red = rr.transpose() * &r.mass * &rr;
        let (m1, c1, i1) = mass_properties(&full, p);
        let (m2, c2, i2) = mass_properties(&red, p);
        assert!((m1 - m2).abs() < 1e-10 * m1);
        for a in 0..3 {
            assert!((c1[a] - c2[a]).abs() < 1e-10 * 5.3);
            for b in 0..3 {
                assert!((i1[a][b] - i2[a][b]).abs() < 1e-10 * i1[0][0].max(i1[2][2]));
            }
        }
        assert!(r.report.kept_modes > 0);
        assert!(
            r.report.highest_kept_hz.unwrap() < 50.0 && r.report.first_dropped_hz.unwrap() >= 50.0
        );
    }

    #[test]
    fn unrestrained_interior_is_a_named_error() {
        // Fact: a free beam with only one translation as boundary has singular K_ii.
        let fe = build_beam(&wing(&[("root", 0.0), ("tip", 5.3)], false, 3)).unwrap();
        let bd = vec![fe.node("root").unwrap().dofs[2].unwrap()];
        let e = craig_bampton(
            "wing_left",
            fe.mass.as_ref(),
            fe.stiffness.as_ref(),
            &bd,
            &ModeSelection::default(),
        )
        .unwrap_err();
        assert_eq!(
            e,
            CbError::SingularInterior {
                component: "wing_left".into()
            }
        );
    }
}
