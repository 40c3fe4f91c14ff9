//! Lumped networks: point masses (optional rotary inertia), massless nodes (exact: zero mass
//! rows, never a small fake mass), translational and rotational spring-dampers, rigid links
//! (a transformation `u_slave = u_master + θ_master × (x_slave − x_master)`, not a stiff spring).
//!
//! The component's coordinates are the active DOFs of its nodes. Masses and elements are added at
//! assembly from the nodes' recovery, so that DOFs a node does not have (a vertical-only model) can
//! follow a carrier node rigidly and still carry their mass exactly.

use faer::Mat;

use super::component::{
    ComponentNode, DOF_NAMES, DiscreteElement, ElementKind, PointMass, ReducedComponent,
};
use crate::model::components::{DofSet, ElementSpec, LumpedSpec};

/// Errors of a lumped network, naming the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LumpedError {
    /// A field is invalid.
    #[error("lumped field `{field}`: {reason}")]
    Invalid {
        /// Field path.
        field: String,
        /// Why.
        reason: String,
    },
}

fn invalid(field: impl Into<String>, reason: impl Into<String>) -> LumpedError {
    LumpedError::Invalid {
        field: field.into(),
        reason: reason.into(),
    }
}

fn nonneg(v: f64, field: String) -> Result<(), LumpedError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(field, format!("must be finite and ≥ 0, got {v}")))
    }
}

fn unit_axis(axis: Option<[f64; 3]>, field: String) -> Result<Option<[f64; 3]>, LumpedError> {
    match axis {
        None => Ok(None),
        Some(a) => {
            let a = nalgebra::Vector3::from(a);
            let n = a.norm();
            if !(n.is_finite() && n > 0.0) {
                return Err(invalid(field, "axis must be a finite non-zero vector"));
            }
            Ok(Some((a / n).into()))
        }
    }
}

/// Build a lumped network component.
pub fn build_lumped(spec: &LumpedSpec) -> Result<ReducedComponent, LumpedError> {
    let mut coords = Vec::new();
    let mut nodes = Vec::new();
    let mut point_masses = Vec::new();
    for (i, nd) in spec.nodes.iter().enumerate() {
        let f = format!("nodes[{i}]");
        if spec.nodes[..i].iter().any(|o| o.name == nd.name) {
            return Err(invalid(
                format!("{f}.name"),
                format!("duplicate '{}'", nd.name),
            ));
        }
        if nd.position_m.iter().any(|x| !x.is_finite()) {
            return Err(invalid(format!("{f}.position_m"), "not finite"));
        }
        nonneg(nd.mass_kg, format!("{f}.mass_kg"))?;
        if nd.inertia_kg_m2.iter().flatten().any(|x| !x.is_finite()) {
            return Err(invalid(format!("{f}.inertia_kg_m2"), "not finite"));
        }
        if let Some(c) = &nd.carrier
            && !spec.nodes.iter().any(|o| o.name == *c)
        {
            return Err(invalid(format!("{f}.carrier"), format!("no node '{c}'")));
        }
        let active: [bool; 6] = match nd.dofs {
            DofSet::All => [true; 6],
            DofSet::Translations => [true, true, true, false, false, false],
            DofSet::Z => [false, false, true, false, false, false],
        };
        let mut direct = [None; 6];
        for k in 0..6 {
            if active[k] {
                direct[k] = Some(coords.len());
                coords.push(format!("{}/{}", nd.name, DOF_NAMES[k]));
            }
        }
        nodes.push((
            nd.name.clone(),
            nd.position_m,
            active,
            direct,
            nd.carrier.clone(),
        ));
        let has_inertia = nd.inertia_kg_m2.iter().flatten().any(|&x| x != 0.0);
        if nd.mass_kg > 0.0 || has_inertia {
            point_masses.push(PointMass {
                node: nd.name.clone(),
                part: nd.part.clone().unwrap_or_else(|| nd.name.clone()),
                mass_kg: nd.mass_kg,
                inertia_kg_m2: nd.inertia_kg_m2,
            });
        }
    }
    let n = coords.len();
    let nodes: Vec<ComponentNode> = nodes
        .into_iter()
        .map(|(name, position_m, active, direct, carrier)| {
            let mut recovery = Mat::<f64>::zeros(6, n);
            for k in 0..6 {
                if let Some(c) = direct[k] {
                    recovery[(k, c)] = 1.0;
                }
            }
            ComponentNode {
                name,
                position_m,
                recovery,
                active,
                direct,
                carrier,
            }
        })
        .collect();
    let known = |name: &str| nodes.iter().any(|nd| nd.name == name);
    let mut elements = Vec::new();
    let mut rigid_links = Vec::new();
    for (i, el) in spec.elements.iter().enumerate() {
        let f = format!("elements[{i}]");
        match el {
            ElementSpec::Translational {
                a,
                b,
                axis,
                stiffness_n_m,
                damping_n_s_m,
            }
            | ElementSpec::Rotational {
                a,
                b,
                axis,
                stiffness_n_m_rad: stiffness_n_m,
                damping_n_m_s_rad: damping_n_s_m,
            } => {
                let rot = matches!(el, ElementSpec::Rotational { .. });
                for name in std::iter::once(a).chain(b.iter()) {
                    if !known(name) {
                        return Err(invalid(f.clone(), format!("no node '{name}'")));
                    }
                }
                nonneg(*stiffness_n_m, format!("{f}.stiffness"))?;
                nonneg(*damping_n_s_m, format!("{f}.damping"))?;
                elements.push(DiscreteElement {
                    kind: if rot {
                        ElementKind::Rotational
                    } else {
                        ElementKind::Translational
                    },
                    a: a.clone(),
                    b: b.clone(),
                    axis: unit_axis(*axis, format!("{f}.axis"))?,
                    stiffness: *stiffness_n_m,
                    damping: *damping_n_s_m,
                });
            }
            ElementSpec::Rigid { master, slave } => {
                for name in [master, slave] {
                    if !known(name) {
                        return Err(invalid(f.clone(), format!("no node '{name}'")));
                    }
                }
                if master == slave {
                    return Err(invalid(f.clone(), "master and slave are the same node"));
                }
                rigid_links.push((master.clone(), slave.clone()));
            }
        }
    }
    Ok(ReducedComponent {
        coords,
        // all mass and stiffness is in the point masses and elements: 0 × 0 stands for zero
        // (three dense n × n zeros were most of the time of a 1 000-DOF network's assembly)
        mass: Mat::zeros(0, 0),
        stiffness: Mat::zeros(0, 0),
        damping: Mat::zeros(0, 0),
        mass_parts: vec![],
        nodes,
        point_masses,
        elements,
        rigid_links,
        report: None,
    })
}
