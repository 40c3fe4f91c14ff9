//! Physical plausibility: values each in range, together impossible. Run after
//! [`super::validate::validate`] (by [`super::validate::load_scenario`]); the first finding is a
//! [`ScenarioError`] naming the field.
//!
//! - **Inertia triangle inequality.** The principal moments of a rigid body satisfy
//!   `I₁ ≤ I₂ + I₃` (and permutations), since `I₁ + I₂ − I₃ = 2 ∫ z² dm ≥ 0` in principal axes
//!   (e.g. Goldstein, Poole & Safko, *Classical Mechanics*, 3rd ed., §5.3). Checked for modal
//!   components, lumped nodes and beam point masses (a zero tensor passes: a point mass).
//! - **A rigid "elastic" mode.** An elastic mode of a free modal component must be
//!   mass-orthogonal to its six rigid-body modes. With only the shapes at a few nodes and the
//!   rigid-body mass properties the full test `Φ_rᵀ M φ = 0` cannot be computed; what can be
//!   is whether the shape *is* a rigid motion at every node (`u = v + θ × (x − P)`, fitted by
//!   least squares over the nodes it lists, residual below 1e-9 of the shape): such a mode
//!   duplicates a rigid-body mode the component already has. Needs at least two nodes (six
//!   values fit any single node).
//! - **Duplicated modes.** Two modes of one component with the same frequency (relative 1e-9)
//!   and proportional shapes (|cos| > 1 − 1e-9): one mode given twice.
//! - **Self connections.** A lumped element whose `b` is its `a` strains nothing (a spring to
//!   ground is `b: null`).
//! - **Tiny beams.** A beam segment shorter than [`MIN_SEGMENT_M`] (1 mm): Euler-Bernoulli
//!   stiffness grows as `1/L³`, so a 1e-12 m segment makes `K` overflow the arithmetic.
//! - **A person.** An occupant's total mass between [`MIN_OCCUPANT_KG`] and
//!   [`MAX_OCCUPANT_KG`] (a 5e-324 kg occupant was rated "comfortable").
//! - **An indefinite superelement.** Its reduced stiffness and mass are congruence transforms
//!   `Tᵀ K T`, `Tᵀ M T` of positive semi-definite FE matrices, so they are positive
//!   semi-definite too (Sylvester's law of inertia): an eigenvalue below `−1e-9 λ_max` is an
//!   error (a negative stiffness makes the assembly unstable, a negative mass unphysical).
//! - **Subnormal numbers.** A non-zero value below `f64::MIN_POSITIVE` (2.2e-308) anywhere in
//!   the scenario is a typo, never a physical quantity in SI units.

use nalgebra::{Matrix6, Point3, Vector6};

use super::components::{BeamSpec, ElementSpec, ModalSpec, OccupantSpec, SuperelementSpec};
use super::geometry::rigid_transform_matrix;
use super::validate::{ScenarioError, fmt_num};
use super::{ComponentSpec, VehicleSpec};

/// Shortest beam segment accepted, m.
pub const MIN_SEGMENT_M: f64 = 1e-3;
/// Lightest occupant accepted, kg.
pub const MIN_OCCUPANT_KG: f64 = 1.0;
/// Heaviest occupant accepted, kg.
pub const MAX_OCCUPANT_KG: f64 = 1_000.0;

fn err<T>(path: impl Into<String>, reason: impl Into<String>) -> Result<T, ScenarioError> {
    Err(ScenarioError {
        path: path.into(),
        reason: reason.into(),
    })
}

/// Eigenvalues of a symmetric 3 × 3 matrix, ascending (the trigonometric closed form: Smith,
/// "Eigenvalues of a symmetric 3 × 3 matrix", Comm. ACM 4(4), 1961).
pub fn sym3_eigenvalues(a: &[[f64; 3]; 3]) -> [f64; 3] {
    let p1 = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
    let q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    if p1 == 0.0 {
        let mut e = [a[0][0], a[1][1], a[2][2]];
        e.sort_by(f64::total_cmp);
        return e;
    }
    let p2 = (a[0][0] - q).powi(2) + (a[1][1] - q).powi(2) + (a[2][2] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let b = |i: usize, j: usize| (a[i][j] - if i == j { q } else { 0.0 }) / p;
    let det = b(0, 0) * (b(1, 1) * b(2, 2) - b(1, 2) * b(2, 1))
        - b(0, 1) * (b(1, 0) * b(2, 2) - b(1, 2) * b(2, 0))
        + b(0, 2) * (b(1, 0) * b(2, 1) - b(1, 1) * b(2, 0));
    let r = (det / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let e1 = q + 2.0 * p * phi.cos();
    let e3 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    let e2 = 3.0 * q - e1 - e3;
    let mut e = [e1, e2, e3];
    e.sort_by(f64::total_cmp);
    e
}

/// The triangle inequality of an inertia tensor's principal moments (tolerance 1e-9 of the
/// trace, for round-off in the tensor as typed).
fn inertia_triangle(i: &[[f64; 3]; 3], path: &str) -> Result<(), ScenarioError> {
    let e = sym3_eigenvalues(i);
    let trace = e[0] + e[1] + e[2];
    let tol = 1e-9 * trace.abs();
    if e[2] > e[0] + e[1] + tol || e[0] < -tol {
        return err(
            path,
            format!(
                "principal moments {}, {}, {} kg m² violate the triangle inequality (each at most the sum of the other two): no body has this inertia",
                fmt_num(e[0]),
                fmt_num(e[1]),
                fmt_num(e[2])
            ),
        );
    }
    Ok(())
}

/// Least-squares rigid motion `x = (v, θ)` through the shape values `u` at offsets `r`: the
/// normal equations `Σ GᵀG x = Σ Gᵀ u` with `G(r) = [I, −[r]×; 0, I]` (the motion `v + θ × r`,
/// `θ` at `r`); returns the residual norm (infinite when the points do not fix a rigid motion).
fn rigid_fit_residual(points: &[([f64; 3], [f64; 6])]) -> f64 {
    let origin = Point3::origin();
    let mut ata = Matrix6::<f64>::zeros();
    let mut atb = Vector6::<f64>::zeros();
    for (r, u) in points {
        let g = rigid_transform_matrix(&Point3::from(*r), &origin);
        ata += g.transpose() * g;
        atb += g.transpose() * Vector6::from(*u);
    }
    let Some(x) = ata.lu().solve(&atb) else {
        return f64::INFINITY;
    };
    points
        .iter()
        .map(|(r, u)| {
            let f = rigid_transform_matrix(&Point3::from(*r), &origin) * x;
            (f - Vector6::from(*u)).norm_squared()
        })
        .sum::<f64>()
        .sqrt()
}

fn modal(m: &ModalSpec, p: &str) -> Result<(), ScenarioError> {
    inertia_triangle(&m.inertia_kg_m2, &format!("{p}.inertia_kg_m2"))?;
    let reference = m.reference_point_m.unwrap_or(m.cg_m);
    let position = |name: &str| {
        m.nodes
            .iter()
            .find(|n| n.name == name)
            .map(|n| n.position_m)
    };
    // vectors of the shapes over all (node, dof) for the duplicate test
    let vectors: Vec<Vec<f64>> = m
        .modes
        .iter()
        .map(|mode| {
            m.nodes
                .iter()
                .flat_map(|n| mode.shape.get(&n.name).copied().unwrap_or([0.0; 6]))
                .collect()
        })
        .collect();
    for (k, mode) in m.modes.iter().enumerate() {
        let q = format!("{p}.modes[{k}]");
        if m.free && mode.shape.len() >= 2 {
            let points: Vec<([f64; 3], [f64; 6])> = mode
                .shape
                .iter()
                .filter_map(|(n, u)| {
                    position(n).map(|x| {
                        (
                            [
                                x[0] - reference[0],
                                x[1] - reference[1],
                                x[2] - reference[2],
                            ],
                            *u,
                        )
                    })
                })
                .collect();
            let norm = points
                .iter()
                .flat_map(|(_, u)| u.iter())
                .map(|x| x * x)
                .sum::<f64>()
                .sqrt();
            if norm > 0.0 && points.len() >= 2 && rigid_fit_residual(&points) <= 1e-9 * norm {
                return err(
                    format!("{q}.shape"),
                    format!(
                        "the {} Hz mode is a rigid-body motion at every node it lists (not elastic: a free modal component already has its six rigid-body modes, and an elastic mode must be mass-orthogonal to them)",
                        fmt_num(mode.freq_hz)
                    ),
                );
            }
        }
    }
    // duplicates: sort by frequency, compare within runs of equal frequency
    let mut order: Vec<usize> = (0..m.modes.len()).collect();
    order.sort_by(|&a, &b| m.modes[a].freq_hz.total_cmp(&m.modes[b].freq_hz));
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    for (w, &a) in order.iter().enumerate() {
        for &b in order.iter().skip(w + 1) {
            let (fa, fb) = (m.modes[a].freq_hz, m.modes[b].freq_hz);
            if fb - fa > 1e-9 * fa.abs() {
                break;
            }
            let (va, vb) = (&vectors[a], &vectors[b]);
            let (na, nb) = (dot(va, va).sqrt(), dot(vb, vb).sqrt());
            if na > 0.0 && nb > 0.0 && (dot(va, vb) / (na * nb)).abs() > 1.0 - 1e-9 {
                let (first, second) = (a.min(b), a.max(b));
                return err(
                    format!("{p}.modes[{second}]"),
                    format!(
                        "duplicates modes[{first}] (same frequency {} Hz and the same shape): one mode given twice",
                        fmt_num(fa)
                    ),
                );
            }
        }
    }
    Ok(())
}

/// Lowest accepted eigenvalue of a superelement matrix, relative to its largest (round-off of
/// a reduction of a semi-definite matrix stays far above it).
pub const DEFINITENESS_TOL: f64 = 1e-9;

/// A superelement's `K` and `M` positive semi-definite (see the module docs). The shapes are
/// [`super::validate`]'s; a matrix of another shape is left to it.
fn superelement(s: &SuperelementSpec, p: &str) -> Result<(), ScenarioError> {
    for (field, rows) in [("stiffness", &s.stiffness), ("mass", &s.mass)] {
        let n = rows.len();
        if rows.iter().any(|r| r.len() != n) || n == 0 {
            continue;
        }
        let a = faer::Mat::from_fn(n, n, |i, j| 0.5 * (rows[i][j] + rows[j][i]));
        let Ok(evd) = a.self_adjoint_eigen(faer::Side::Lower) else {
            return err(
                format!("{p}.{field}"),
                "the symmetric eigensolver did not converge on this matrix",
            );
        };
        let lambda: Vec<f64> = (0..n).map(|i| evd.S()[i]).collect();
        let max = lambda.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if let Some((k, &low)) = lambda
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .filter(|(_, l)| **l < -DEFINITENESS_TOL * max)
        {
            let u = evd.U();
            let worst = (0..n)
                .max_by(|&i, &j| u[(i, k)].abs().total_cmp(&u[(j, k)].abs()))
                .unwrap_or(0);
            return err(
                format!("{p}.{field}"),
                format!(
                    "not positive semi-definite: eigenvalue {low:.3e} (largest {max:.3e}), mostly coordinate {worst} ({}); reduced FE matrices never are",
                    coordinate_name(s, worst)
                ),
            );
        }
    }
    Ok(())
}

/// `"<node>/<dof>"` or `"generalized coordinate k"` for coordinate `j` of a superelement.
fn coordinate_name(s: &SuperelementSpec, j: usize) -> String {
    const DOFS: [&str; 6] = ["ux", "uy", "uz", "rx", "ry", "rz"];
    match s.nodes.get(j / 6) {
        Some(n) => format!("{}/{}", n.name, DOFS[j % 6]),
        None => format!("generalized coordinate {}", j + 1 - 6 * s.nodes.len()),
    }
}

fn beam(b: &BeamSpec, p: &str) -> Result<(), ScenarioError> {
    for (i, w) in b.stations.windows(2).enumerate() {
        let d: f64 = (0..3)
            .map(|k| (w[1].position_m[k] - w[0].position_m[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        if d < MIN_SEGMENT_M {
            return err(
                format!("{p}.stations[{}].position_m", i + 1),
                format!(
                    "{d:.2e} m from the previous station, at least {} m (a beam stiffness grows as 1/L³: a shorter segment overflows the arithmetic)",
                    fmt_num(MIN_SEGMENT_M)
                ),
            );
        }
    }
    for (i, pm) in b.point_masses.iter().enumerate() {
        inertia_triangle(
            &pm.inertia_kg_m2,
            &format!("{p}.point_masses[{i}].inertia_kg_m2"),
        )?;
    }
    Ok(())
}

/// Walks every number of the scenario (as JSON) for subnormal values.
fn subnormal(v: &serde_json::Value, path: &mut String) -> Result<(), ScenarioError> {
    match v {
        serde_json::Value::Number(n) => {
            if let Some(x) = n.as_f64()
                && x != 0.0
                && x.abs() < f64::MIN_POSITIVE
            {
                return err(
                    path.clone(),
                    format!(
                        "{} is a subnormal number (non-zero, below 2.2e-308): a typo, not a physical value",
                        fmt_num(x)
                    ),
                );
            }
        }
        serde_json::Value::Array(a) => {
            let components = path == "components";
            for (i, x) in a.iter().enumerate() {
                let len = path.len();
                path.push_str(&format!("[{i}]"));
                // validation's paths name the component kind: components[2].seat.…
                if components && let Some(kind) = x.get("kind").and_then(|k| k.as_str()) {
                    path.push('.');
                    path.push_str(kind);
                }
                subnormal(x, path)?;
                path.truncate(len);
            }
        }
        serde_json::Value::Object(o) => {
            for (k, x) in o {
                if k == "kind" || k == "name" {
                    continue;
                }
                let len = path.len();
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
                subnormal(x, path)?;
                path.truncate(len);
            }
        }
        _ => {}
    }
    Ok(())
}

/// Checks what is in range but impossible (see the module docs).
pub fn check_plausibility(spec: &VehicleSpec) -> Result<(), ScenarioError> {
    if let Ok(v) = serde_json::to_value(spec) {
        subnormal(&v, &mut String::new())?;
    }
    for (i, c) in spec.components.iter().enumerate() {
        match &c.model {
            ComponentSpec::Modal(m) => modal(m, &format!("components[{i}].modal"))?,
            ComponentSpec::Superelement(s) => {
                superelement(s, &format!("components[{i}].superelement"))?;
            }
            ComponentSpec::Beam(b) => beam(b, &format!("components[{i}].beam"))?,
            ComponentSpec::Lumped(l) => {
                let p = format!("components[{i}].lumped");
                for (k, n) in l.nodes.iter().enumerate() {
                    inertia_triangle(&n.inertia_kg_m2, &format!("{p}.nodes[{k}].inertia_kg_m2"))?;
                }
                for (k, e) in l.elements.iter().enumerate() {
                    if let ElementSpec::Translational { a, b: Some(b), .. }
                    | ElementSpec::Rotational { a, b: Some(b), .. } = e
                        && a == b
                    {
                        return err(
                            format!("{p}.elements[{k}].b"),
                            format!(
                                "an element from node '{a}' to itself strains nothing (a spring to ground has no `b`)"
                            ),
                        );
                    }
                }
            }
            ComponentSpec::Seat(s) => {
                let (total, field) = match &s.occupant {
                    OccupantSpec::Rigid { mass_kg } => (*mass_kg, "occupant.mass_kg"),
                    OccupantSpec::FourMass(f) => (f.masses_kg.iter().sum(), "occupant.masses_kg"),
                    _ => continue,
                };
                if !(MIN_OCCUPANT_KG..=MAX_OCCUPANT_KG).contains(&total) {
                    return err(
                        format!("components[{i}].seat.{field}"),
                        format!(
                            "an occupant of {} kg is not a person (between {} and {} kg)",
                            fmt_num(total),
                            fmt_num(MIN_OCCUPANT_KG),
                            fmt_num(MAX_OCCUPANT_KG)
                        ),
                    );
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form against a diagonal and a rotated tensor with known principal moments.
    #[test]
    fn sym3_eigenvalues_match_known_spectra() {
        assert_eq!(
            sym3_eigenvalues(&[[3.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]]),
            [1.0, 2.0, 3.0]
        );
        // [[2,1,0],[1,2,0],[0,0,5]]: 1, 3, 5
        let e = sym3_eigenvalues(&[[2.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 5.0]]);
        for (a, b) in e.iter().zip([1.0, 3.0, 5.0]) {
            assert!((a - b).abs() < 1e-12, "{e:?}");
        }
    }

    /// A thin rod passes (1, 1, ~0 is on the boundary), a tensor with 1, 1, 3 fails.
    #[test]
    fn triangle_inequality_of_inertia() {
        let ok = [[100.0, 0.0, 0.0], [0.0, 100.0, 0.0], [0.0, 0.0, 200.0]];
        assert!(inertia_triangle(&ok, "x").is_ok());
        let bad = [[100.0, 0.0, 0.0], [0.0, 100.0, 0.0], [0.0, 0.0, 300.0]];
        assert!(inertia_triangle(&bad, "x").is_err());
        assert!(inertia_triangle(&[[0.0; 3]; 3], "x").is_ok());
    }

    /// A heave and a pitch about the reference are rigid; a bending shape is not.
    #[test]
    fn rigid_shapes_are_recognised() {
        let heave = [
            ([1.0, 0.0, -0.5], [0.0, 0.0, 0.01, 0.0, 0.0, 0.0]),
            ([-4.0, 0.0, 0.5], [0.0, 0.0, 0.01, 0.0, 0.0, 0.0]),
        ];
        assert!(rigid_fit_residual(&heave) < 1e-15);
        let pitch = [
            ([1.0, 0.0, 0.0], [0.0, 0.0, -0.01, 0.0, 0.01, 0.0]),
            ([-4.0, 0.0, 0.0], [0.0, 0.0, 0.04, 0.0, 0.01, 0.0]),
        ];
        assert!(rigid_fit_residual(&pitch) < 1e-15);
        let bend = [
            ([1.0, 0.0, -0.5], [0.0, 0.0, 0.01, 0.0, 0.0, 0.0]),
            ([-4.0, 0.0, 0.5], [0.0, 0.0, 0.02, 0.0, 0.0, 0.0]),
        ];
        assert!(rigid_fit_residual(&bend) > 1e-3);
    }
}
