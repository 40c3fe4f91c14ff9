//! Modal component: a free-free (or constrained) modal model as an FE code exports it.
//!
//! Coordinates `x = [v, ω, q]`: rigid translation `v` and rotation `ω` of the reference point
//! `P` (free models only) and elastic modal coordinates `q`. With `d = cg − P`:
//!
//! ```text
//! M = [m I, −m[d]×, 0; m[d]×, I_cg − m[d]×², 0; 0, 0, diag(μ_k)],
//! K = diag(0, 0, μ_k ω_k²),   C = diag(0, 0, 2 ζ_k ω_k μ_k),
//! u(node) = [I, −[x − P]×; 0, I] [v; ω] + Σ_k φ_k(node) q_k.
//! ```
//!
//! The elastic shapes are taken as mass-orthogonal to the rigid modes (true of free-free FE modes).
//! Other components attach by writing their boundary DOFs as `u_b = Φ_Γ x` (the node recovery).

use faer::Mat;

use super::component::{ComponentNode, DOF_NAMES, ReducedComponent};
use nalgebra::Point3;

use super::fe::{rigid_mass_matrix, rigid_transform};
use crate::model::components::ModalSpec;
use crate::model::geometry::matrix3;

/// Errors of a modal component, naming the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModalError {
    /// A field is invalid.
    #[error("modal field `{field}`: {reason}")]
    Invalid {
        /// Field path.
        field: String,
        /// Why.
        reason: String,
    },
}

fn invalid(field: impl Into<String>, reason: impl Into<String>) -> ModalError {
    ModalError::Invalid {
        field: field.into(),
        reason: reason.into(),
    }
}

/// Build the modal component's coordinates, matrices and node recovery.
pub fn build_modal(spec: &ModalSpec) -> Result<ReducedComponent, ModalError> {
    if !(spec.mass_kg.is_finite() && spec.mass_kg > 0.0) && spec.free {
        return Err(invalid(
            "mass_kg",
            format!("must be finite and > 0, got {}", spec.mass_kg),
        ));
    }
    let p = spec.reference_point_m.unwrap_or(spec.cg_m);
    let inertia = spec.inertia_kg_m2;
    for i in 0..3 {
        for j in 0..3 {
            if !inertia[i][j].is_finite()
                || (inertia[i][j] - inertia[j][i]).abs()
                    > 1e-9 * (inertia[i][i].abs() + inertia[j][j].abs())
            {
                return Err(invalid("inertia_kg_m2", "must be finite and symmetric"));
            }
        }
        if spec.free && inertia[i][i] <= 0.0 {
            return Err(invalid(
                "inertia_kg_m2",
                format!("diagonal entry {i} must be > 0"),
            ));
        }
    }
    for (i, n) in spec.nodes.iter().enumerate() {
        if spec.nodes[..i].iter().any(|o| o.name == n.name) {
            return Err(invalid(
                format!("nodes[{i}].name"),
                format!("duplicate '{}'", n.name),
            ));
        }
        if n.position_m.iter().any(|x| !x.is_finite()) {
            return Err(invalid(format!("nodes[{i}].position_m"), "not finite"));
        }
    }
    let nr = if spec.free { 6 } else { 0 };
    let nq = spec.modes.len();
    let n = nr + nq;
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut stiffness = Mat::<f64>::zeros(n, n);
    let mut damping = Mat::<f64>::zeros(n, n);
    let mut coords = Vec::with_capacity(n);
    if spec.free {
        let r = rigid_mass_matrix(
            spec.mass_kg,
            &Point3::from(spec.cg_m),
            &matrix3(&inertia),
            &Point3::from(p),
        );
        for i in 0..6 {
            for j in 0..6 {
                mass[(i, j)] = r[(i, j)];
            }
        }
        for name in DOF_NAMES {
            coords.push(format!("rigid {name}"));
        }
    }
    for (k, mode) in spec.modes.iter().enumerate() {
        let f = format!("modes[{k}]");
        if !(mode.freq_hz.is_finite() && mode.freq_hz > 0.0) {
            return Err(invalid(
                format!("{f}.freq_hz"),
                format!("must be > 0, got {}", mode.freq_hz),
            ));
        }
        if !(mode.modal_mass_kg.is_finite() && mode.modal_mass_kg > 0.0) {
            return Err(invalid(
                format!("{f}.modal_mass_kg"),
                format!("must be > 0, got {}", mode.modal_mass_kg),
            ));
        }
        if !(mode.damping_ratio.is_finite() && mode.damping_ratio >= 0.0) {
            return Err(invalid(
                format!("{f}.damping_ratio"),
                format!("must be ≥ 0, got {}", mode.damping_ratio),
            ));
        }
        for (node, v) in &mode.shape {
            if !spec.nodes.iter().any(|nd| nd.name == *node) {
                return Err(invalid(format!("{f}.shape"), format!("no node '{node}'")));
            }
            if v.iter().any(|x| !x.is_finite()) {
                return Err(invalid(format!("{f}.shape.{node}"), "not finite"));
            }
        }
        let w = 2.0 * std::f64::consts::PI * mode.freq_hz;
        let i = nr + k;
        mass[(i, i)] = mode.modal_mass_kg;
        stiffness[(i, i)] = mode.modal_mass_kg * w * w;
        damping[(i, i)] = 2.0 * mode.damping_ratio * w * mode.modal_mass_kg;
        coords.push(format!("elastic mode {} ({:.3} Hz)", k + 1, mode.freq_hz));
    }
    let nodes = spec
        .nodes
        .iter()
        .map(|nd| {
            let mut r = Mat::<f64>::zeros(6, n);
            if spec.free {
                let g = rigid_transform(nd.position_m, p);
                for i in 0..6 {
                    for j in 0..6 {
                        r[(i, j)] = g[i][j];
                    }
                }
            }
            for (k, mode) in spec.modes.iter().enumerate() {
                if let Some(v) = mode.shape.get(&nd.name) {
                    for i in 0..6 {
                        r[(i, nr + k)] = v[i];
                    }
                }
            }
            ComponentNode::active(nd.name.clone(), nd.position_m, r, [None; 6])
        })
        .collect();
    Ok(ReducedComponent::from_matrices(
        coords,
        [mass, stiffness, damping],
        nodes,
    ))
}

/// Read mode shapes from a CSV table `node,mode,ux,uy,uz,rx,ry,rz` (mode numbered from 1; a
/// header line starting with "node" and `#` comments are skipped) into `spec.modes[mode−1].shape`.
pub fn read_mode_shapes_csv(spec: &mut ModalSpec, text: &str) -> Result<(), ModalError> {
    let mut seen = std::collections::BTreeSet::new();
    for (ln, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || line.to_ascii_lowercase().starts_with("node")
        {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let field = format!("csv line {}", ln + 1);
        if f.len() != 8 {
            return Err(invalid(
                field,
                format!("expected 8 columns, got {}", f.len()),
            ));
        }
        let mode: usize = f[1]
            .parse()
            .map_err(|_| invalid(field.clone(), format!("bad mode number '{}'", f[1])))?;
        if mode == 0 || mode > spec.modes.len() {
            return Err(invalid(
                field,
                format!("mode {mode} not in 1..={}", spec.modes.len()),
            ));
        }
        if !spec.nodes.iter().any(|n| n.name == f[0]) {
            return Err(invalid(
                field,
                format!(
                    "node '{}' is not in the component's node list (the mode shapes must match it)",
                    f[0]
                ),
            ));
        }
        let mut v = [0.0f64; 6];
        for i in 0..6 {
            v[i] = f[2 + i]
                .parse()
                .map_err(|_| invalid(field.clone(), format!("bad number '{}'", f[2 + i])))?;
            if !v[i].is_finite() {
                return Err(invalid(
                    field.clone(),
                    format!("value '{}' is not finite", f[2 + i]),
                ));
            }
        }
        if !seen.insert((f[0].to_string(), mode)) {
            return Err(invalid(
                field,
                format!("node '{}' of mode {mode} given twice", f[0]),
            ));
        }
        spec.modes[mode - 1].shape.insert(f[0].to_string(), v);
    }
    Ok(())
}
