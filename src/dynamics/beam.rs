//! 3-D Euler-Bernoulli beam finite elements (12 DOF: axial EA, torsion GJ, bending EI about both
//! section axes), consistent mass, piecewise-uniform sections, point masses with rotary inertia and
//! rigid offset, clamps.
//!
//! Local frame of an element from node a to node b: `e1 = (x_b − x_a)/L` (axis), `e3` = the
//! component's flap direction orthogonalised against `e1`, `e2 = e3 × e1` (chord). Local DOFs
//! `[u1, u2, u3, θ1, θ2, θ3]`; flap bending couples `(u3, θ2)` with `θ2 = −u3′`, chord bending
//! `(u2, θ3)` with `θ3 = u2′`. Hermite cubic shape functions give
//! `K_b = EI/L³ [12, 6L, −12, 6L; 6L, 4L², −6L, 2L²; …]`, `M_b = m′L/420 [156, 22L, 54, −13L; …]`;
//! axial and torsion are linear: `K = EA/L [1 −1; −1 1]`, `M = m′L/6 [2 1; 1 2]` (ρJ for torsion).
//! Global matrices `Tᵀ K_l T` with `T = diag(Λ, Λ, Λ, Λ)`, `Λ` = rows `e1, e2, e3`.
//! Consistent mass makes the FE frequencies converge from above (Rayleigh-Ritz).
//!
//! A point mass `m` at offset `d` from its node, with inertia `J` about its own CG, adds
//! `m GᵀG + [0 0; 0 J]` with `G = [I, −[d]×]` (its CG moves as `u + θ × d`).

use faer::Mat;
use nalgebra::{Matrix3, Vector3};

use super::fe::{FeModel, FeNode};
use crate::model::components::BeamSpec;
use crate::model::geometry::matrix3;

/// Errors building a beam, naming the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BeamError {
    /// A field is invalid (name and reason).
    #[error("beam field `{field}`: {reason}")]
    Invalid {
        /// Field path, e.g. "sections[0].ei_flap_n_m2".
        field: String,
        /// Why.
        reason: String,
    },
}

fn invalid(field: impl Into<String>, reason: impl Into<String>) -> BeamError {
    BeamError::Invalid {
        field: field.into(),
        reason: reason.into(),
    }
}

fn check_nonneg(v: f64, field: String) -> Result<(), BeamError> {
    if !v.is_finite() || v < 0.0 {
        return Err(invalid(field, format!("must be finite and ≥ 0, got {v}")));
    }
    Ok(())
}

fn check_pos(v: f64, field: String) -> Result<(), BeamError> {
    if !v.is_finite() || v <= 0.0 {
        return Err(invalid(field, format!("must be finite and > 0, got {v}")));
    }
    Ok(())
}

/// Local `12 × 12` stiffness and consistent mass of a uniform element of length `l`.
pub(crate) fn element_local(
    s: &crate::model::components::SectionSpec,
    l: f64,
) -> ([[f64; 12]; 12], [[f64; 12]; 12]) {
    let mut k = [[0.0; 12]; 12];
    let mut m = [[0.0; 12]; 12];
    let add2 = |mat: &mut [[f64; 12]; 12], i: usize, j: usize, a: f64, b: f64| {
        // a [1 −1; −1 1] style or [2 1; 1 2] style given (diag, off).
        mat[i][i] += a;
        mat[j][j] += a;
        mat[i][j] += b;
        mat[j][i] += b;
    };
    // axial u1 (0, 6), torsion θ1 (3, 9)
    add2(&mut k, 0, 6, s.ea_n / l, -s.ea_n / l);
    add2(&mut k, 3, 9, s.gj_n_m2 / l, -s.gj_n_m2 / l);
    let ma = s.mass_per_length_kg_m * l / 6.0;
    add2(&mut m, 0, 6, 2.0 * ma, ma);
    let mt = s.polar_inertia_per_length_kg_m * l / 6.0;
    add2(&mut m, 3, 9, 2.0 * mt, mt);
    // bending: (v_a, slope_a, v_b, slope_b) Hermite matrices
    let kb = |ei: f64| {
        let c = ei / (l * l * l);
        [
            [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
            [6.0 * l * c, 4.0 * l * l * c, -6.0 * l * c, 2.0 * l * l * c],
            [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
            [6.0 * l * c, 2.0 * l * l * c, -6.0 * l * c, 4.0 * l * l * c],
        ]
    };
    let c = s.mass_per_length_kg_m * l / 420.0;
    let mb = [
        [156.0 * c, 22.0 * l * c, 54.0 * c, -13.0 * l * c],
        [
            22.0 * l * c,
            4.0 * l * l * c,
            13.0 * l * c,
            -3.0 * l * l * c,
        ],
        [54.0 * c, 13.0 * l * c, 156.0 * c, -22.0 * l * c],
        [
            -13.0 * l * c,
            -3.0 * l * l * c,
            -22.0 * l * c,
            4.0 * l * l * c,
        ],
    ];
    // chord plane: u2 (1, 7), θ3 = +u2′ (5, 11); flap plane: u3 (2, 8), θ2 = −u3′ (4, 10)
    let planes = [
        ([1usize, 5, 7, 11], [1.0, 1.0, 1.0, 1.0], s.ei_chord_n_m2),
        ([2usize, 4, 8, 10], [1.0, -1.0, 1.0, -1.0], s.ei_flap_n_m2),
    ];
    for (idx, sign, ei) in planes {
        let kbm = kb(ei);
        for a in 0..4 {
            for b in 0..4 {
                k[idx[a]][idx[b]] += sign[a] * sign[b] * kbm[a][b];
                m[idx[a]][idx[b]] += sign[a] * sign[b] * mb[a][b];
            }
        }
    }
    (k, m)
}

/// The counts, names and section values a beam needs before anything is built.
fn check_beam_spec(spec: &BeamSpec) -> Result<(), BeamError> {
    let ns = spec.stations.len();
    if ns < 2 {
        return Err(invalid("stations", "at least two stations are needed"));
    }
    if spec.sections.len() != ns - 1 {
        return Err(invalid(
            "sections",
            format!(
                "{} sections for {} stations (need one per segment)",
                spec.sections.len(),
                ns
            ),
        ));
    }
    if spec.elements_per_segment == 0 {
        return Err(invalid("elements_per_segment", "must be ≥ 1"));
    }
    for (i, st) in spec.stations.iter().enumerate() {
        if st.position_m.iter().any(|x| !x.is_finite()) {
            return Err(invalid(format!("stations[{i}].position_m"), "not finite"));
        }
        if spec.stations[..i].iter().any(|o| o.name == st.name) {
            return Err(invalid(
                format!("stations[{i}].name"),
                format!("duplicate name '{}'", st.name),
            ));
        }
    }
    for (i, s) in spec.sections.iter().enumerate() {
        check_pos(s.ea_n, format!("sections[{i}].ea_n"))?;
        check_pos(s.ei_flap_n_m2, format!("sections[{i}].ei_flap_n_m2"))?;
        check_pos(s.ei_chord_n_m2, format!("sections[{i}].ei_chord_n_m2"))?;
        check_pos(s.gj_n_m2, format!("sections[{i}].gj_n_m2"))?;
        check_pos(
            s.mass_per_length_kg_m,
            format!("sections[{i}].mass_per_length_kg_m"),
        )?;
        check_pos(
            s.polar_inertia_per_length_kg_m,
            format!("sections[{i}].polar_inertia_per_length_kg_m"),
        )?;
    }
    Ok(())
}

/// The FE nodes: each station, then `elements_per_segment − 1` evenly spaced interior nodes
/// `"<station>.<k>"` up to the next station (name, position m).
fn beam_nodes(spec: &BeamSpec) -> Result<Vec<(String, Vector3<f64>)>, BeamError> {
    let (ns, ne) = (spec.stations.len(), spec.elements_per_segment);
    let mut nodes: Vec<(String, Vector3<f64>)> = Vec::new();
    for (i, st) in spec.stations.iter().enumerate() {
        let a = Vector3::from(st.position_m);
        nodes.push((st.name.clone(), a));
        if i + 1 < ns {
            let b = Vector3::from(spec.stations[i + 1].position_m);
            if (b - a).norm() <= 0.0 {
                return Err(invalid(
                    format!("stations[{}].position_m", i + 1),
                    "coincides with the previous station",
                ));
            }
            for k in 1..ne {
                let t = k as f64 / ne as f64;
                nodes.push((format!("{}.{k}", st.name), a + (b - a) * t));
            }
        }
    }
    Ok(nodes)
}

/// Length and rotation Λ (rows e1 along the axis, e2 = e3 × e1, e3 the flap direction made
/// orthogonal to e1) of the element from `xa` to `xb` in segment `seg`.
fn element_frame(
    xa: &Vector3<f64>,
    xb: &Vector3<f64>,
    flap: &Vector3<f64>,
    seg: usize,
) -> Result<(f64, Matrix3<f64>), BeamError> {
    let axis = xb - xa;
    let l = axis.norm();
    let e1 = axis * (1.0 / l);
    let f = flap - e1 * flap.dot(&e1);
    let fnorm = f.norm();
    if fnorm.is_nan() || fnorm <= 1e-9 * flap.norm().max(1e-300) || !fnorm.is_finite() {
        return Err(invalid(
            "flap_direction",
            format!("parallel to the beam axis in segment {seg} (or zero)"),
        ));
    }
    let e3 = f * (1.0 / fnorm);
    let e2 = e3.cross(&e1);
    Ok((
        l,
        Matrix3::from_rows(&[e1.transpose(), e2.transpose(), e3.transpose()]),
    ))
}

/// Adds `Tᵀ A T` of every element (T block-diagonal of Λ, A its local stiffness and mass) to
/// the full stiffness `kf` and mass `mf`.
fn add_elements(
    spec: &BeamSpec,
    nodes: &[(String, Vector3<f64>)],
    kf: &mut Mat<f64>,
    mf: &mut Mat<f64>,
) -> Result<(), BeamError> {
    let ne = spec.elements_per_segment;
    let flap = Vector3::from(spec.flap_direction);
    for e in 0..nodes.len() - 1 {
        let seg = e / ne;
        let (l, lam) = element_frame(&nodes[e].1, &nodes[e + 1].1, &flap, seg)?;
        let (kl, ml) = element_local(&spec.sections[seg], l);
        for (local, dst) in [(kl, &mut *kf), (ml, &mut *mf)] {
            add_rotated(&local, &lam, dst, 6 * e);
        }
    }
    Ok(())
}

/// Adds `Tᵀ A T` of a local 12 × 12 element matrix `a` to `dst` at `offset`, with
/// `T = diag(Λ, Λ, Λ, Λ)`: block by block, `(Tᵀ A T)_pq = Λᵀ A_pq Λ` for the four 3 × 3 blocks
/// `p, q` of each node's translations and rotations.
fn add_rotated(a: &[[f64; 12]; 12], lam: &Matrix3<f64>, dst: &mut Mat<f64>, offset: usize) {
    for p in 0..4 {
        for q in 0..4 {
            let block = Matrix3::from_fn(|i, j| a[3 * p + i][3 * q + j]);
            let global = lam.transpose() * (block * lam);
            for i in 0..3 {
                for j in 0..3 {
                    dst[(offset + 3 * p + i, offset + 3 * q + j)] += global[(i, j)];
                }
            }
        }
    }
}

/// The full-size mass matrix of point mass `p` at its node: `Gᵀ m G` with `G = [I, −[d]×]` for
/// the offset d, plus the rotary inertia on the node's rotations.
fn point_mass_matrix(
    pm: &crate::model::components::PointMassSpec,
    p: usize,
    nodes: &[(String, Vector3<f64>)],
    nfull: usize,
) -> Result<Mat<f64>, BeamError> {
    check_nonneg(pm.mass_kg, format!("point_masses[{p}].mass_kg"))?;
    if pm
        .inertia_kg_m2
        .iter()
        .flatten()
        .chain(pm.offset_m.iter())
        .any(|x| !x.is_finite())
    {
        return Err(invalid(
            format!("point_masses[{p}]"),
            "inertia or offset not finite",
        ));
    }
    let Some(ni) = nodes.iter().position(|(n, _)| *n == pm.node) else {
        return Err(invalid(
            format!("point_masses[{p}].node"),
            format!("no node '{}'", pm.node),
        ));
    };
    // G = [I, −[d]×] (the CG motion u + θ × d of the offset mass), so that
    // m GᵀG = [m I, m G_r; m G_rᵀ, (m G_r)ᵀ G_r] with G_r = −[d]×.
    let g_r = -Vector3::from(pm.offset_m).cross_matrix();
    let m = pm.mass_kg;
    let blocks = [
        [Matrix3::identity() * m, g_r * m],
        [
            (g_r * m).transpose(),
            (g_r * m).transpose() * g_r + matrix3(&pm.inertia_kg_m2),
        ],
    ];
    let mut mp = Mat::<f64>::zeros(nfull, nfull);
    for (p, row) in blocks.iter().enumerate() {
        for (q, block) in row.iter().enumerate() {
            for i in 0..3 {
                for j in 0..3 {
                    mp[(6 * ni + 3 * p + i, 6 * ni + 3 * q + j)] += block[(i, j)];
                }
            }
        }
    }
    Ok(mp)
}

/// The DOFs left after the clamps (each clamped node loses all six), in order.
fn free_dofs(spec: &BeamSpec, nodes: &[(String, Vector3<f64>)]) -> Result<Vec<usize>, BeamError> {
    let mut clamped = vec![false; nodes.len()];
    for (c, name) in spec.clamps.iter().enumerate() {
        let Some(ni) = nodes.iter().position(|(n, _)| n == name) else {
            return Err(invalid(format!("clamps[{c}]"), format!("no node '{name}'")));
        };
        clamped[ni] = true;
    }
    Ok((0..6 * nodes.len()).filter(|d| !clamped[d / 6]).collect())
}

/// Build the beam's FE model: nodes (stations and interior nodes `"<station>.<k>"`), consistent
/// mass, stiffness and mass parts (structure "" and one per point mass label), clamped DOFs removed
/// (the mass on a clamped DOF goes to ground and drops out of the model).
pub fn build_beam(spec: &BeamSpec) -> Result<FeModel, BeamError> {
    check_beam_spec(spec)?;
    let nodes = beam_nodes(spec)?;
    let nfull = 6 * nodes.len();
    let mut kf = Mat::<f64>::zeros(nfull, nfull);
    let mut mf = Mat::<f64>::zeros(nfull, nfull);
    add_elements(spec, &nodes, &mut kf, &mut mf)?;
    let mut parts_full: Vec<(String, Mat<f64>)> = Vec::new();
    for (p, pm) in spec.point_masses.iter().enumerate() {
        let mp = point_mass_matrix(pm, p, &nodes, nfull)?;
        mf += &mp;
        match parts_full.iter_mut().find(|(l, _)| *l == pm.label) {
            Some((_, m)) => *m += &mp,
            None => parts_full.push((pm.label.clone(), mp)),
        }
    }
    let free = free_dofs(spec, &nodes)?;
    let mut index = vec![None; nfull];
    for (i, &d) in free.iter().enumerate() {
        index[d] = Some(i);
    }
    let pick = |a: &Mat<f64>| Mat::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
    let mass = pick(&mf);
    let stiffness = pick(&kf);
    let mut structure = mass.clone();
    let mut mass_parts = Vec::new();
    let mut reduced_parts = Vec::new();
    for (l, m) in &parts_full {
        let mp = pick(m);
        structure -= &mp;
        reduced_parts.push((l.clone(), mp));
    }
    mass_parts.push((String::new(), structure));
    mass_parts.extend(reduced_parts);
    let fe_nodes = nodes
        .into_iter()
        .enumerate()
        .map(|(i, (name, position_m))| FeNode {
            name,
            position_m: position_m.into(),
            dofs: std::array::from_fn(|k| index[6 * i + k]),
        })
        .collect();
    Ok(FeModel {
        mass,
        stiffness,
        mass_parts,
        nodes: fe_nodes,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::dynamics::linalg::undamped_frequencies_hz;
    use crate::model::components::{PointMassSpec, SectionSpec, StationSpec};
    use std::f64::consts::PI;

    fn section(ei_flap: f64, ei_chord: f64, ea: f64, gj: f64, m: f64, rho_j: f64) -> SectionSpec {
        SectionSpec {
            ea_n: ea,
            ei_flap_n_m2: ei_flap,
            ei_chord_n_m2: ei_chord,
            gj_n_m2: gj,
            mass_per_length_kg_m: m,
            polar_inertia_per_length_kg_m: rho_j,
        }
    }

    fn beam(dir: [f64; 3], len: f64, n: usize, sec: SectionSpec, flap: [f64; 3]) -> BeamSpec {
        BeamSpec {
            stations: vec![
                StationSpec {
                    name: "root".into(),
                    position_m: [1.0, 0.5, 0.2],
                },
                StationSpec {
                    name: "tip".into(),
                    position_m: [1.0 + dir[0] * len, 0.5 + dir[1] * len, 0.2 + dir[2] * len],
                },
            ],
            sections: vec![sec],
            elements_per_segment: n,
            flap_direction: flap,
            point_masses: vec![],
            clamps: vec!["root".into()],
            damping: Default::default(),
            reduction: Default::default(),
        }
    }

    const EI: f64 = 10.7e6;
    const MPL: f64 = 575.0 / 5.3;
    const L: f64 = 5.3;

    /// XV-15 wing section (the paper's Table 2), EA and ρJ assumed (2e9 N, 20 kg m).
    fn flap_only(n: usize, dir: [f64; 3], flap: [f64; 3]) -> BeamSpec {
        beam(
            dir,
            L,
            n,
            section(EI, 32.4e6, 2.0e9, 8.1e6, MPL, 20.0),
            flap,
        )
    }

    /// Frequencies (Hz) of the modes whose kinetic energy is mostly (> 50 %) in the node DOFs
    /// `kinds` (0..6 = ux..rz): picks the flap / torsion / axial family out of the spectrum.
    fn family_hz(fe: &FeModel, kinds: &[usize]) -> Vec<f64> {
        let (lam, phi) =
            crate::dynamics::linalg::sym_generalized_eig(fe.stiffness.as_ref(), fe.mass.as_ref())
                .unwrap();
        let mut sel = Mat::<f64>::zeros(fe.n_dofs(), fe.n_dofs());
        for nd in &fe.nodes {
            for &k in kinds {
                if let Some(d) = nd.dofs[k] {
                    sel[(d, d)] = 1.0;
                }
            }
        }
        let mut out = Vec::new();
        for (j, lj) in lam.iter().enumerate() {
            let v = phi.col(j);
            let mv = &fe.mass * v;
            let total: f64 = (0..fe.n_dofs()).map(|i| v[i] * mv[i]).sum();
            let part: f64 = (0..fe.n_dofs()).map(|i| sel[(i, i)] * v[i] * mv[i]).sum();
            if part > 0.5 * total {
                out.push(lj.max(0.0).sqrt() / (2.0 * PI));
            }
        }
        out
    }

    fn analytic_hz(lambda: f64) -> f64 {
        lambda * lambda * (EI / (MPL * L.powi(4))).sqrt() / (2.0 * PI)
    }

    #[test]
    fn cantilever_bending_matches_euler_bernoulli_roots_from_above() {
        // Fact: clamped-free roots λ_n (Blevins, Formulas for Natural Frequency and Mode Shape).
        // Consistent mass → FE converges from above; Hermite cubics at 20 elements are within 0.1 %
        // for modes 1-4 (h⁴ convergence).
        let lambdas = [1.87510, 4.69409, 7.85476, 10.99554];
        let mut prev_err = [f64::INFINITY; 4];
        for n in [5, 10, 20] {
            let fe = build_beam(&flap_only(n, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0])).unwrap();
            // beam along y, flap along z: flap family = uz and rx (rotation about the chord −x)
            let f = family_hz(&fe, &[2, 3]);
            for (i, &lam) in lambdas.iter().enumerate() {
                let exact = analytic_hz(lam);
                let err = (f[i] - exact) / exact;
                // 5 printed digits of λ → 2e-5 relative on λ²; allow that below zero.
                assert!(err > -2e-5, "mode {i} n={n} below exact: {err}");
                assert!(err <= prev_err[i] + 1e-9, "mode {i} not converging: {err}");
                prev_err[i] = err;
                if n == 20 {
                    eprintln!(
                        "cantilever 20 el. mode {}: {:.5} Hz, rel. err {err:.2e}",
                        i + 1,
                        f[i]
                    );
                    // measured ≤ 6.26e-5 (mode 4); the README quotes 6.3e-5, asserted with a
                    // margin for other CPUs and eigensolver versions
                    assert!(err < 8e-5, "mode {i} err {err}");
                }
            }
        }
    }

    #[test]
    fn cantilever_in_an_oblique_direction_has_the_same_frequencies() {
        // Fact: frequencies are invariant under rotation of the beam axis (frame independence).
        let d = [1.0 / 3f64.sqrt(), 1.0 / 3f64.sqrt(), -1.0 / 3f64.sqrt()];
        let a = build_beam(&flap_only(10, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0])).unwrap();
        let b = build_beam(&flap_only(10, d, [0.3, 0.1, 1.0])).unwrap();
        let fa = undamped_frequencies_hz(a.stiffness.as_ref(), a.mass.as_ref()).unwrap();
        let fb = undamped_frequencies_hz(b.stiffness.as_ref(), b.mass.as_ref()).unwrap();
        for i in 0..10 {
            // round-off of the eigensolver on matrices with a 1e4 stiffness spread: 1e-8
            assert!(
                (fa[i] - fb[i]).abs() < 1e-8 * fa[i],
                "{i}: {} {}",
                fa[i],
                fb[i]
            );
        }
    }

    /// Frequency equation of a cantilever with tip mass μ and tip rotary inertia j (the Euler-Bernoulli
    /// boundary conditions EI w'' = ω² J w', EI w''' = −ω² M w at the tip; Rao, Vibration of Continuous
    /// Systems, ch. 11).
    fn tip_eq(l: f64, mu: f64, j: f64) -> f64 {
        let (s, c, sh, ch) = (l.sin(), l.cos(), l.sinh(), l.cosh());
        1.0 + c * ch - mu * l * (s * ch - c * sh) - j * l.powi(3) * (s * ch + c * sh)
            + mu * j * l.powi(4) * (1.0 - c * ch)
    }

    fn roots(f: impl Fn(f64) -> f64, n: usize) -> Vec<f64> {
        let mut out = Vec::new();
        let (mut a, step) = (0.05, 0.001);
        while out.len() < n {
            let b = a + step;
            // normalise by cosh to keep magnitudes sane
            let (fa, fb) = (f(a) / a.cosh(), f(b) / b.cosh());
            if fa * fb < 0.0 {
                let (mut lo, mut hi) = (a, b);
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    if (f(lo) / lo.cosh()) * (f(mid) / mid.cosh()) <= 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                out.push(0.5 * (lo + hi));
            }
            a = b;
        }
        out
    }

    #[test]
    fn cantilever_with_tip_mass_and_rotary_inertia_matches_the_frequency_equation() {
        // Fact: the tip-mass frequency equation solved by bisection; 40 consistent-mass elements
        // are within 2e-7 for the first three roots (from above: Rayleigh-Ritz).
        let (mu, j) = (0.5, 0.02);
        let mut spec = flap_only(40, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        let tip_mass = mu * MPL * L;
        let tip_j = j * MPL * L.powi(3);
        // flap rotation is about the chord axis e2 = e3 × e1 = z × y = −x: inertia J about x.
        spec.point_masses.push(PointMassSpec {
            label: "tip".into(),
            node: "tip".into(),
            mass_kg: tip_mass,
            inertia_kg_m2: [[tip_j, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]],
            offset_m: [0.0; 3],
        });
        let fe = build_beam(&spec).unwrap();
        let f = family_hz(&fe, &[2, 3]);
        let lam = roots(|l| tip_eq(l, mu, j), 3);
        for i in 0..3 {
            let exact = analytic_hz(lam[i]);
            let err = (f[i] - exact) / exact;
            eprintln!(
                "tip mass 40 el. mode {}: lambda = {:.5}, rel. err {err:.2e}",
                i + 1,
                lam[i]
            );
            // measured ≤ 1.49e-7 (mode 3); the README quotes 1.5e-7, asserted with a margin
            assert!(
                err > -1e-9 && err < 2e-7,
                "mode {i}: fe {} exact {exact} err {err}",
                f[i]
            );
        }
    }

    #[test]
    fn free_free_beam_has_six_zero_modes_and_the_free_free_roots() {
        // Fact: free-free roots λ = 4.73004, 7.85320 (Blevins, Formulas for Natural Frequency and
        // Mode Shape) and six rigid-body modes.
        let mut spec = flap_only(30, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        spec.clamps.clear();
        let fe = build_beam(&spec).unwrap();
        let f = undamped_frequencies_hz(fe.stiffness.as_ref(), fe.mass.as_ref()).unwrap();
        let first_elastic = analytic_hz(4.73004);
        for (i, fi) in f.iter().take(6).enumerate() {
            // round-off: √(ε λ_max) stays far below 1e-3 of the first elastic mode
            assert!(*fi < 1e-3 * first_elastic, "rigid mode {i} at {fi} Hz");
        }
        assert!(f[6] > 0.5 * first_elastic);
        let flap = family_hz(&fe, &[2, 3]);
        // the flap family also holds the two rigid modes uz and rx: skip them
        let flap: Vec<f64> = flap
            .into_iter()
            .filter(|&x| x > 1e-3 * first_elastic)
            .collect();
        for (i, lam) in [4.73004, 7.85320, 10.99561].iter().enumerate() {
            let exact = analytic_hz(*lam);
            let err = (flap[i] - exact) / exact;
            eprintln!("free-free 30 el. flap mode {}: rel. err {err:.2e}", i + 1);
            // measured ≤ 1.20e-5 (mode 3); the README quotes 1.2e-5, asserted with a margin
            assert!(err > -2e-5 && err < 1.5e-5, "mode {i} err {err}");
        }
    }

    #[test]
    fn torsion_and_axial_match_the_rod_formulas() {
        // Fact: clamped-free rod ω_n = (2n−1)π/2 √(GJ/(ρJ L²)) (and EA/m′); linear elements with
        // consistent mass err by ≈ (kh)²/24, < 0.1 % for n = 1, 2 at 40 elements.
        let (gj, rho_j, ea) = (8.1e6, 20.0, 5.0e8);
        let spec = beam(
            [0.0, 1.0, 0.0],
            L,
            40,
            section(EI, 32.4e6, ea, gj, MPL, rho_j),
            [0.0, 0.0, 1.0],
        );
        let fe = build_beam(&spec).unwrap();
        // beam along y: torsion family = ry, axial family = uy
        let ft = family_hz(&fe, &[4]);
        let fa = family_hz(&fe, &[1]);
        let tors: Vec<f64> = (1..=2)
            .map(|n| (2 * n - 1) as f64 * PI / 2.0 * (gj / (rho_j * L * L)).sqrt() / (2.0 * PI))
            .collect();
        let axial: Vec<f64> = (1..=2)
            .map(|n| (2 * n - 1) as f64 * PI / 2.0 * (ea / (MPL * L * L)).sqrt() / (2.0 * PI))
            .collect();
        for (f, exact) in [(&ft, &tors), (&fa, &axial)] {
            for (i, e) in exact.iter().enumerate() {
                let err = (f[i] - e) / e;
                eprintln!(
                    "rod 40 el. mode {}: {:.3} Hz, rel. err {err:.2e}",
                    i + 1,
                    f[i]
                );
                assert!(err > 0.0 && err < 1e-3, "mode {i}: {} vs {e}", f[i]);
            }
        }
    }

    #[test]
    fn mass_and_inertia_are_conserved() {
        // Fact: rigid translation/rotation energy of the consistent mass equals the analytic
        // beam + point-mass totals (exact up to round-off, 1e-12).
        let mut spec = flap_only(7, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        spec.clamps.clear();
        spec.point_masses.push(PointMassSpec {
            label: "engine".into(),
            node: "tip".into(),
            mass_kg: 100.0,
            inertia_kg_m2: [[5.0, 0.0, 0.0], [0.0, 6.0, 0.0], [0.0, 0.0, 7.0]],
            offset_m: [0.5, 0.0, 0.3],
        });
        let fe = build_beam(&spec).unwrap();
        let r = fe.rigid_body_modes([0.0; 3]);
        let rm = r.transpose() * &fe.mass * &r;
        let (m, cg, _) = crate::dynamics::fe::mass_properties(&rm, [0.0; 3]);
        let total = MPL * L + 100.0;
        assert!((m - total).abs() < 1e-12 * total);
        // CG: beam midpoint y = 0.5 + L/2, engine at (1.5, 0.5 + L, 0.5)
        let cg_y = (MPL * L * (0.5 + L / 2.0) + 100.0 * (0.5 + L)) / total;
        let cg_x = (MPL * L * 1.0 + 100.0 * 1.5) / total;
        assert!((cg[1] - cg_y).abs() < 1e-12 * cg_y && (cg[0] - cg_x).abs() < 1e-12);
        // parts sum to the mass
        let mut sum = Mat::<f64>::zeros(fe.n_dofs(), fe.n_dofs());
        for (_, p) in &fe.mass_parts {
            sum += p;
        }
        assert!((&sum - &fe.mass).norm_max() < 1e-12 * fe.mass.norm_max());
    }

    /// The FE model as an undamped [`SecondOrderSystem`] with every FE node recoverable (a
    /// clamped DOF recovers as 0), for the modal analysis.
    fn fe_system(fe: &FeModel) -> crate::dynamics::SecondOrderSystem {
        let n = fe.n_dofs();
        let nodes = fe
            .nodes
            .iter()
            .map(|nd| crate::dynamics::NodeRecovery {
                component: "wing".into(),
                node: nd.name.clone(),
                position_m: nd.position_m,
                from_coords: Mat::from_fn(
                    6,
                    n,
                    |k, j| {
                        if nd.dofs[k] == Some(j) { 1.0 } else { 0.0 }
                    },
                ),
                active: [true; 6],
            })
            .collect();
        crate::dynamics::SecondOrderSystem {
            mass: fe.mass.clone(),
            damping: Mat::zeros(n, n),
            stiffness: fe.stiffness.clone(),
            coords: Vec::new(),
            mass_by_part: vec![(
                "wing".into(),
                crate::dynamics::PartMass::full(fe.mass.clone()),
            )],
            nodes,
            base: None,
        }
    }

    fn wing_with_tip_mass(n: usize, ei_flap: f64) -> BeamSpec {
        let mut spec = beam(
            [0.0, 1.0, 0.0],
            L,
            n,
            section(ei_flap, 32.4e6, 2.0e9, 8.1e6, MPL, 20.0),
            [0.0, 0.0, 1.0],
        );
        spec.point_masses.push(PointMassSpec {
            label: "tip".into(),
            node: "tip".into(),
            mass_kg: 100.0,
            inertia_kg_m2: [[0.0; 3]; 3],
            offset_m: [0.0; 3],
        });
        spec
    }

    #[test]
    fn a_stiff_clamped_wing_keeps_its_first_flap_mode() {
        // Fact: a clamped XV-15-like wing (EI flap 10.7e6, chord 32.4e6 N m², 100 kg tip mass)
        // has no rigid-body mode, and its first mode is the flap root of the tip-mass frequency
        // equation (μ = 100/575, j = 0): FE from above, within 1e-4 at 40 and 80 elements
        // (Hermite cubics, h⁴). Before, a mode with λ ≤ 1e-9 λ_max was called rigid at 0 Hz:
        // with 80 elements λ₁/λ_max is below that (asserted), so the 4.79 Hz mode was lost.
        let lam = roots(|l| tip_eq(l, 100.0 / (MPL * L), 0.0), 1)[0];
        let exact = analytic_hz(lam);
        for n in [40, 80] {
            let fe = build_beam(&wing_with_tip_mass(n, EI)).unwrap();
            let sys = fe_system(&fe);
            let (modes, zero, warnings) = crate::dynamics::modes::undamped_modes(
                &sys,
                &crate::dynamics::modes::ModeOptions::default(),
            )
            .unwrap();
            let lam_max = modes
                .iter()
                .map(|m| m.eigenvalue_rad2_s2)
                .fold(0.0f64, f64::max);
            let ratio = modes[0].eigenvalue_rad2_s2 / lam_max;
            let err = (modes[0].frequency_hz - exact) / exact;
            eprintln!(
                "clamped wing {n} el.: first mode {:.6} Hz ({}), exact {exact:.6} Hz, error {err:.2e}, \
                 λ₁/λ_max {ratio:.2e}",
                modes[0].frequency_hz, modes[0].label
            );
            assert_eq!(zero, 0, "{n} elements");
            assert!(warnings.is_empty());
            assert!(err > -1e-9 && err < 1e-4, "{n} elements: error {err:e}");
            if n == 80 {
                assert!(
                    ratio < 1e-9,
                    "the case no longer probes the old threshold: {ratio:e}"
                );
            }
        }
        // the same wing left free has exactly six rigid-body modes (the model's rigid motions)
        let mut free = wing_with_tip_mass(40, EI);
        free.clamps.clear();
        let fe = build_beam(&free).unwrap();
        let ma = crate::dynamics::modes::modal_analysis(
            &fe_system(&fe),
            &crate::dynamics::modes::ModeOptions::default(),
        )
        .unwrap();
        assert_eq!((ma.rigid_body_count, ma.zero_mode_count), (6, 6));
        assert!(ma.warnings.is_empty());
        assert!(ma.modes[6].frequency_hz > 1.0);
    }

    /// Frequencies (Hz) of the modes with > 50 % of their kinetic energy in the DOFs `family`,
    /// from one Cholesky + symmetric eigensolve of the whole `K φ = λ M φ` (no block split).
    fn unsplit_family_hz(fe: &FeModel, family: &[usize]) -> Vec<f64> {
        let n = fe.n_dofs();
        let l = fe.mass.llt(faer::Side::Lower).unwrap().L().to_owned();
        let mut x = fe.stiffness.clone();
        l.solve_lower_triangular_in_place(x.as_mut());
        let mut a = x.transpose().to_owned();
        l.solve_lower_triangular_in_place(a.as_mut());
        let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        let evd = a.self_adjoint_eigen(faer::Side::Lower).unwrap();
        let mut phi = evd.U().to_owned();
        l.transpose().solve_upper_triangular_in_place(phi.as_mut());
        (0..n)
            .filter(|&j| {
                let v = phi.col(j);
                let mv = &fe.mass * v;
                let total: f64 = (0..n).map(|i| v[i] * mv[i]).sum();
                let part: f64 = family.iter().map(|&i| v[i] * mv[i]).sum();
                part > 0.5 * total
            })
            .map(|j| evd.S()[j].max(0.0).sqrt() / (2.0 * PI))
            .collect()
    }

    #[test]
    fn chord_modes_do_not_depend_on_the_flap_stiffness() {
        // Facts: in a straight beam along y the chord family (ux, rz) is uncoupled from flap,
        // torsion and axial, so its frequencies cannot depend on EI_flap; (a) over EI_flap from
        // 1e5 to 1e9 N m² the first three chord frequencies equal those of the chord block solved
        // alone (a plain Cholesky + symmetric eigensolve of that block written here) to 1e-11
        // relative (one eigensolve of the whole matrix, the solver before the block split, is
        // off by −1.2e-6 at EI_flap = 10.7e6 and −7.4e-7 at 16.2e6, printed below); (b) they lie above the root of the tip-mass frequency equation with EI_chord
        // (Rayleigh-Ritz upper bound), within 5e-4.
        let ei_chord = 32.4e6;
        let lam = roots(|l| tip_eq(l, 100.0 / (MPL * L), 0.0), 3);
        for ei_flap in [1e5, 1e6, EI, 16.2e6, 1e8, 1e9] {
            let fe = build_beam(&wing_with_tip_mass(40, ei_flap)).unwrap();
            let chord: Vec<usize> = fe
                .nodes
                .iter()
                .flat_map(|nd| [nd.dofs[0], nd.dofs[5]])
                .flatten()
                .collect();
            let pick = |m: &Mat<f64>| {
                Mat::from_fn(chord.len(), chord.len(), |i, j| m[(chord[i], chord[j])])
            };
            let (kc, mc) = (pick(&fe.stiffness), pick(&fe.mass));
            let l = mc.llt(faer::Side::Lower).unwrap().L().to_owned();
            let mut x = kc.clone();
            l.solve_lower_triangular_in_place(x.as_mut());
            let mut a = x.transpose().to_owned();
            l.solve_lower_triangular_in_place(a.as_mut());
            let a = Mat::from_fn(a.nrows(), a.ncols(), |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
            let evd = a.self_adjoint_eigen(faer::Side::Lower).unwrap();
            let alone: Vec<f64> = (0..3).map(|i| evd.S()[i].sqrt() / (2.0 * PI)).collect();
            let f = family_hz(&fe, &[0, 5]);
            // for the record, not asserted: the whole matrix in one symmetric eigensolve (the
            // solver before the block split) gets the third chord mode this far off
            let unsplit = unsplit_family_hz(&fe, &chord);
            eprintln!(
                "EI_flap {ei_flap:e}: third chord mode unsplit {:+.2e}, split {:+.2e} relative to the block alone",
                (unsplit[2] - alone[2]) / alone[2],
                (f[2] - alone[2]) / alone[2]
            );
            for i in 0..3 {
                let rel = (f[i] - alone[i]) / alone[i];
                let exact = lam[i] * lam[i] * (ei_chord / (MPL * L.powi(4))).sqrt() / (2.0 * PI);
                let err = (f[i] - exact) / exact;
                assert!(
                    rel.abs() < 1e-11,
                    "EI_flap {ei_flap:e}: chord mode {} {} vs block alone {} ({rel:e})",
                    i + 1,
                    f[i],
                    alone[i]
                );
                assert!(err > -1e-9 && err < 5e-4, "chord mode {}: {err:e}", i + 1);
            }
        }
    }
}
