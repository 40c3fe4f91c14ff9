//! Assembly of components into one [`SecondOrderSystem`].
//!
//! Every component is reduced on its own (Craig-Bampton for beams, the modal model as is, lumped
//! networks kept physical) and memoised by a hash of its spec. The concatenated component
//! coordinates plus six DOFs per base form `z`. Constraints (rigid connections, internal rigid
//! links, base connections) write each active DOF of a slave node as a rigid transformation of
//! its master's motion, `u_s = u_m + θ_m × (x_s − x_m)`, `θ_s = θ_m`; the master's motion is its
//! recovery (for the modal airframe `Φ_Γ q`, the substitution `u_b = Φ_Γ q`). Substituting until no
//! slave remains gives `z = P y`, `y = [x; x_b]` (free coordinates, base DOFs). Then
//!
//! ```text
//! M_y = Σ_c P_cᵀ M_c P_c + Σ_pm (m R_tᵀ R_t + R_rᵀ J R_r) ,  K_y, C_y likewise with Dᵀ k D,
//! M = M_y[x, x],  M_b = M_y[x, x_b]  (and C, K),  node motion = R P y.
//! ```
//!
//! Discrete elements act on `b` relative to the rigid extension of `a` (`D = R_b − G_ba R_a`),
//! so rigid-body motion strains nothing and a free vehicle keeps exactly six zero modes. Lumped
//! nodes without some DOFs follow their carrier rigidly in them, so their mass is carried exactly
//! (mass properties are the sum of the parts). Damping is assembled as a full matrix (modal per
//! component, Rayleigh per component, discrete dampers): nothing is diagonalised or dropped.

use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

use faer::Mat;

use super::beam::build_beam;
use super::component::{ComponentNode, DOF_NAMES, ElementKind, PointMass, ReducedComponent};
use super::craig_bampton::{ModeSelection, ReductionReport, craig_bampton};
use super::fe::rigid_transform;
use super::linalg;
use super::lumped::build_lumped;
use super::modal::build_modal;
use super::occupant::seat_network;
use super::system::{BaseExcitation, CoordLabel, NodeRecovery, PartMass, SecondOrderSystem};
use crate::model::components::{BeamSpec, DampingSpec, ReductionSpec, SeatSpec};
use crate::model::{ComponentSpec, ConnectionSpec, SCENARIO_VERSION, VehicleSpec};

/// Assembly failures, naming what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssemblyError {
    /// A component could not be built or reduced.
    #[error("component '{component}': {reason}")]
    Component {
        /// Component name.
        component: String,
        /// Why.
        reason: String,
    },
    /// A numerical step that must succeed on a validated model failed (an eigensolver that did
    /// not converge, inconsistent dimensions): a fault of the program, not of the input.
    #[error("component '{component}': {source}")]
    Numerical {
        /// Component name.
        component: String,
        /// The failed step.
        source: linalg::LinalgError,
    },
    /// A node reference does not resolve.
    #[error("{context}: no node '{reference}' (use \"<component>/<node>\")")]
    DanglingNode {
        /// Where the reference is.
        context: String,
        /// The reference.
        reference: String,
    },
    /// A component is connected to nothing.
    #[error("component '{0}' is not connected to anything")]
    NotConnected(String),
    /// A coordinate has neither mass nor stiffness (an unconnected massless node).
    #[error("coordinate '{0}' has neither mass nor stiffness (a node left unconnected?)")]
    Unrestrained(String),
    /// A constraint is invalid.
    #[error("constraint on '{node}': {reason}")]
    Constraint {
        /// Slave node.
        node: String,
        /// Why.
        reason: String,
    },
    /// A scenario field is invalid.
    #[error("scenario field `{field}`: {reason}")]
    Invalid {
        /// Field.
        field: String,
        /// Why.
        reason: String,
    },
}

impl AssemblyError {
    /// True for a failure of the program rather than of the input ([`Self::Numerical`]).
    pub fn is_internal(&self) -> bool {
        matches!(self, AssemblyError::Numerical { .. })
    }
}

fn comp_err(component: &str, e: impl std::fmt::Display) -> AssemblyError {
    AssemblyError::Component {
        component: component.to_string(),
        reason: e.to_string(),
    }
}

/// A linear-algebra failure of `component`: [`AssemblyError::Numerical`] when the program is at
/// fault ([`linalg::LinalgError::is_internal`]), else a component error naming the input's fault.
fn linalg_err(component: &str, e: linalg::LinalgError) -> AssemblyError {
    if e.is_internal() {
        AssemblyError::Numerical {
            component: component.to_string(),
            source: e,
        }
    } else {
        comp_err(component, e)
    }
}

/// A Craig-Bampton failure of `component`, typed as [`linalg_err`] does.
fn cb_err(component: &str, e: super::craig_bampton::CbError) -> AssemblyError {
    use super::craig_bampton::CbError;
    match e {
        CbError::SingularInterior { .. } => comp_err(
            component,
            "interior stiffness K_ii is singular: the Craig-Bampton boundary does not restrain \
             all rigid-body motion (add boundary nodes)",
        ),
        CbError::Linalg { source, .. } => linalg_err(component, source),
        CbError::MasslessInterior { .. } => comp_err(
            component,
            "interior mass M_ii is not positive definite (massless interior DOF; make it a \
             boundary DOF)",
        ),
        CbError::Invalid { reason, .. } => comp_err(component, reason),
    }
}

/// The assembled model and what the reductions kept.
#[derive(Clone, Debug)]
pub struct Assembly {
    /// The second-order system.
    pub system: SecondOrderSystem,
    /// Reduction report per reduced component.
    pub reports: Vec<(String, ReductionReport)>,
}

/// The rotors of the scenario's operation that add mass or inertia at their hub node.
fn rotor_masses(spec: &VehicleSpec) -> Vec<(usize, &crate::model::operation::RotorSpec)> {
    spec.operation
        .iter()
        .flat_map(|op| op.rotors.iter().enumerate())
        .filter(|(_, r)| r.mass_kg > 0.0 || r.inertia_kg_m2.iter().any(|i| *i > 0.0))
        .collect()
}

/// Reduce a beam: FE model, damping, Craig-Bampton (or none).
pub fn reduce_beam(name: &str, spec: &BeamSpec) -> Result<ReducedComponent, AssemblyError> {
    let fe = build_beam(spec).map_err(|e| comp_err(name, e))?;
    let n = fe.n_dofs();
    let mut labels = vec![String::new(); n];
    for nd in &fe.nodes {
        for (k, d) in nd.dofs.iter().enumerate() {
            if let Some(d) = *d {
                labels[d] = format!("{}/{}", nd.name, DOF_NAMES[k]);
            }
        }
    }
    let (t, mass, stiffness, coords, direct_of, q_hz, report) = match &spec.reduction {
        ReductionSpec::None => {
            let direct_of: Vec<Option<usize>> = (0..n).map(Some).collect();
            (
                Mat::<f64>::identity(n, n),
                fe.mass.clone(),
                fe.stiffness.clone(),
                labels,
                direct_of,
                None,
                None,
            )
        }
        ReductionSpec::CraigBampton {
            boundary,
            modes,
            cutoff_hz,
        } => {
            let mut bd = Vec::new();
            for (i, b) in boundary.iter().enumerate() {
                let nd = fe.node(b).ok_or_else(|| {
                    comp_err(name, format!("reduction.boundary[{i}]: no node '{b}'"))
                })?;
                bd.extend(nd.dofs.iter().flatten().copied());
            }
            let sel = ModeSelection {
                max_modes: *modes,
                cutoff_hz: *cutoff_hz,
            };
            let r = craig_bampton(name, fe.mass.as_ref(), fe.stiffness.as_ref(), &bd, &sel)
                .map_err(|e| cb_err(name, e))?;
            let mut direct_of = vec![None; n];
            let mut coords: Vec<String> = Vec::new();
            for (j, &b) in r.boundary.iter().enumerate() {
                direct_of[b] = Some(j);
                coords.push(labels[b].clone());
            }
            for (k, f) in r.fixed_interface_hz.iter().enumerate() {
                coords.push(format!("fixed-interface mode {} ({f:.3} Hz)", k + 1));
            }
            (
                r.t,
                r.mass,
                r.stiffness,
                coords,
                direct_of,
                Some((r.boundary.len(), r.fixed_interface_hz)),
                Some(r.report),
            )
        }
    };
    let nr = mass.nrows();
    let damping = beam_damping(name, &spec.damping, &mass, &stiffness, q_hz.as_ref())?;
    let mass_parts = fe
        .mass_parts
        .iter()
        .map(|(l, m)| {
            (
                l.clone(),
                linalg::symmetrize((t.transpose() * m * &t).as_ref()),
            )
        })
        .collect();
    let nodes = fe
        .nodes
        .iter()
        .map(|nd| {
            let mut recovery = Mat::<f64>::zeros(6, nr);
            let mut direct = [None; 6];
            for k in 0..6 {
                if let Some(d) = nd.dofs[k] {
                    for j in 0..nr {
                        recovery[(k, j)] = t[(d, j)];
                    }
                    direct[k] = direct_of[d];
                }
            }
            ComponentNode::active(nd.name.clone(), nd.position_m, recovery, direct)
        })
        .collect();
    Ok(ReducedComponent {
        coords,
        mass,
        stiffness,
        damping,
        mass_parts,
        nodes,
        point_masses: vec![],
        elements: vec![],
        rigid_links: vec![],
        report,
    })
}

/// The beam's damping in its (reduced) coordinates: none; Rayleigh `αM + βK`; or modal `ζ` —
/// `2ζω` on the fixed-interface modal coordinates of a Craig-Bampton reduction (`q_hz`: the
/// boundary count and the modes' frequencies), else `C = M Φ diag(2ζω) Φᵀ M` of the unreduced
/// model (Φ mass-normalised).
fn beam_damping(
    name: &str,
    damping: &DampingSpec,
    mass: &Mat<f64>,
    stiffness: &Mat<f64>,
    q_hz: Option<&(usize, Vec<f64>)>,
) -> Result<Mat<f64>, AssemblyError> {
    let nr = mass.nrows();
    Ok(match damping {
        DampingSpec::None => Mat::zeros(nr, nr),
        DampingSpec::Rayleigh {
            alpha_per_s,
            beta_s,
        } => {
            if !(alpha_per_s.is_finite()
                && *alpha_per_s >= 0.0
                && beta_s.is_finite()
                && *beta_s >= 0.0)
            {
                return Err(comp_err(
                    name,
                    "damping: Rayleigh α and β must be finite and ≥ 0",
                ));
            }
            mass * *alpha_per_s + stiffness * *beta_s
        }
        DampingSpec::Modal { ratio } => {
            if !(ratio.is_finite() && *ratio >= 0.0) {
                return Err(comp_err(
                    name,
                    format!("damping.ratio must be finite and ≥ 0, got {ratio}"),
                ));
            }
            match q_hz {
                Some((nb, hz)) => {
                    // 2 ζ ω on the fixed-interface modal coordinates (mass-normalised)
                    let mut c = Mat::zeros(nr, nr);
                    for (k, f) in hz.iter().enumerate() {
                        c[(nb + k, nb + k)] = 2.0 * ratio * 2.0 * std::f64::consts::PI * f;
                    }
                    c
                }
                None => {
                    // exact modal damping of the unreduced model: C = M Φ diag(2ζω) Φᵀ M
                    let (lam, phi) = linalg::sym_generalized_eig(stiffness.as_ref(), mass.as_ref())
                        .map_err(|e| linalg_err(name, e))?;
                    let mp = mass * &phi;
                    let d = Mat::from_fn(nr, nr, |i, j| {
                        if i == j {
                            2.0 * ratio * lam[i].max(0.0).sqrt()
                        } else {
                            0.0
                        }
                    });
                    linalg::symmetrize((&mp * d * mp.transpose()).as_ref())
                }
            }
        }
    })
}

/// The validator's seat rules ([`crate::model::validate::validate_seat`]), for a spec that
/// reaches the assembler without going through a scenario file.
fn check_seat(spec: &SeatSpec) -> Result<(), String> {
    crate::model::validate::validate_seat(spec, "seat").map_err(|e| e.to_string())
}

/// Build and reduce one component.
pub fn reduce_component(
    name: &str,
    spec: &ComponentSpec,
) -> Result<ReducedComponent, AssemblyError> {
    match spec {
        ComponentSpec::Beam(b) => reduce_beam(name, b),
        ComponentSpec::Modal(m) => build_modal(m).map_err(|e| comp_err(name, e)),
        ComponentSpec::Lumped(l) => build_lumped(l).map_err(|e| comp_err(name, e)),
        ComponentSpec::Seat(s) => {
            check_seat(s).map_err(|e| comp_err(name, e))?;
            build_lumped(&seat_network(s)).map_err(|e| comp_err(name, e))
        }
        ComponentSpec::Superelement(s) => {
            super::superelement::build_superelement(s).map_err(|e| comp_err(name, e))
        }
    }
}

fn spec_hash(spec: &ComponentSpec) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    // serde_json of plain data cannot fail; an empty string only disables the cache hit.
    serde_json::to_string(spec).unwrap_or_default().hash(&mut h);
    h.finish()
}

/// Assembles vehicles, memoising each reduced component by a hash of its spec (an edit of the
/// seat re-does only the seat; wing reductions are reused).
#[derive(Default)]
pub struct Assembler {
    cache: HashMap<String, (u64, Arc<ReducedComponent>)>,
    /// Number of component reductions actually computed (cache misses), for tests and benches.
    pub reductions_computed: usize,
}

/// Assemble with a fresh cache.
pub fn assemble(spec: &VehicleSpec) -> Result<Assembly, AssemblyError> {
    Assembler::default().assemble(spec)
}

struct NodeRef {
    comp: usize,
    node: usize,
}

impl Assembler {
    fn component(
        &mut self,
        name: &str,
        spec: &ComponentSpec,
    ) -> Result<Arc<ReducedComponent>, AssemblyError> {
        let h = spec_hash(spec);
        if let Some((hc, c)) = self.cache.get(name)
            && *hc == h
        {
            return Ok(c.clone());
        }
        let c = Arc::new(reduce_component(name, spec)?);
        self.reductions_computed += 1;
        self.cache.insert(name.to_string(), (h, c.clone()));
        Ok(c)
    }

    /// Assemble `spec` into a second-order system.
    pub fn assemble(&mut self, spec: &VehicleSpec) -> Result<Assembly, AssemblyError> {
        check_spec(spec)?;
        let comps: Vec<Arc<ReducedComponent>> = spec
            .components
            .iter()
            .map(|c| self.component(&c.name, &c.model))
            .collect::<Result<_, _>>()?;
        self.cache
            .retain(|k, _| spec.components.iter().any(|c| c.name == *k));
        let names: Vec<&str> = spec.components.iter().map(|c| c.name.as_str()).collect();
        let mut offsets = Vec::with_capacity(comps.len());
        let mut nc = 0;
        for c in &comps {
            offsets.push(nc);
            nc += c.n_coords();
        }
        let nbase = 6 * spec.bases.len();
        let ne = nc + nbase;

        // full recovery of every node in z (carried DOFs from the carrier)
        let rec = node_recoveries(&comps, &names, &offsets)?;
        let (constraints, springs) = links(spec, &comps, &names, &rec, nc)?;

        // slave coordinates as sparse rows over z
        let (slave_expr, slave_owner) = slave_rows(&constraints, &comps, &names, &offsets)?;
        // substitute until no slave refers to a slave
        let resolved = resolve_slaves(&slave_expr, &slave_owner)?;
        let free: Vec<usize> = (0..nc).filter(|z| !slave_expr.contains_key(z)).collect();
        let n = free.len();
        let ny = n + nbase;
        let mut yidx = vec![usize::MAX; ne];
        for (i, &z) in free.iter().enumerate() {
            yidx[z] = i;
        }
        for b in 0..nbase {
            yidx[nc + b] = n + b;
        }
        // z = P y, one sparse row per z
        let p: Vec<SRow> = (0..ne)
            .map(|z| match resolved.get(&z) {
                Some(row) => combine(row.iter().map(|&(zz, a)| (yidx[zz], a))),
                None => vec![(yidx[z], 1.0)],
            })
            .collect();
        let ry: Vec<Vec<Rec6>> = rec
            .iter()
            .map(|v| {
                v.iter()
                    .map(|r| std::array::from_fn(|k| compose(&r[k], &p)))
                    .collect()
            })
            .collect();

        // matrices in y
        let mut my = Mat::<f64>::zeros(ny, ny);
        let mut ky = Mat::<f64>::zeros(ny, ny);
        let mut cy = Mat::<f64>::zeros(ny, ny);
        let mut parts = PartList::default();
        {
            let mut y = YMatrices {
                mass: &mut my,
                stiffness: &mut ky,
                damping: &mut cy,
                parts: &mut parts,
            };
            for (ci, c) in comps.iter().enumerate() {
                let pc = &p[offsets[ci]..offsets[ci] + c.n_coords()];
                add_component(&mut y, c, names[ci], pc, &ry[ci])?;
            }
            add_rotors_and_springs(&mut y, spec, &comps, &names, &ry, &springs)?;
        }
        let right = |a: &Mat<f64>| Mat::from_fn(n, nbase, |i, j| a[(i, n + j)]);
        let (mass_coupling, damping_coupling, stiffness_coupling) = if nbase > 0 {
            (right(&my), right(&cy), right(&ky))
        } else {
            (Mat::zeros(n, 0), Mat::zeros(n, 0), Mat::zeros(n, 0))
        };
        // the free block, symmetrised in place (no copy when there is no base)
        let top = |mut a: Mat<f64>| {
            if a.nrows() != n {
                a = a.as_ref().submatrix(0, 0, n, n).to_owned();
            }
            linalg::symmetrize_in_place(&mut a);
            a
        };
        let mass = top(my);
        let stiffness = top(ky);
        let damping = top(cy);
        let coords = coord_labels(&free, &offsets, &comps, &names, &mass, &stiffness)?;
        let (nodes, node_from_base) = recovered_nodes(spec, &comps, &names, &ry, n, nbase);
        let base = if nbase > 0 {
            Some(BaseExcitation {
                names: spec
                    .bases
                    .iter()
                    .flat_map(|b| DOF_NAMES.iter().map(move |d| format!("{}/{d}", b.name)))
                    .collect(),
                mass_coupling,
                damping_coupling,
                stiffness_coupling,
                node_from_base,
            })
        } else {
            None
        };
        let mass_by_part = parts.finish(n);
        let reports = comps
            .iter()
            .zip(&names)
            .filter_map(|(c, nm)| c.report.clone().map(|r| (nm.to_string(), r)))
            .collect();
        Ok(Assembly {
            system: SecondOrderSystem {
                mass,
                damping,
                stiffness,
                coords,
                mass_by_part,
                nodes,
                base,
            },
            reports,
        })
    }
}

/// What the assembler needs of a spec that did not come through the validator: the version,
/// the model-size budget (before anything is allocated: the app and library callers get the
/// CLI's limits), unique component and base names, finite base positions.
fn check_spec(spec: &VehicleSpec) -> Result<(), AssemblyError> {
    if spec.version != SCENARIO_VERSION {
        return Err(AssemblyError::Invalid {
            field: "version".into(),
            reason: format!(
                "unsupported version {} (this build reads {SCENARIO_VERSION})",
                spec.version
            ),
        });
    }
    // Sizes before anything is allocated (the app and library callers get the CLI's limits).
    crate::model::budget::check_model_size(spec).map_err(|e| AssemblyError::Invalid {
        field: e.path,
        reason: e.reason,
    })?;
    for (i, c) in spec.components.iter().enumerate() {
        if c.name.is_empty() || c.name.contains('/') {
            return Err(AssemblyError::Invalid {
                field: format!("components[{i}].name"),
                reason: "must be non-empty without '/'".into(),
            });
        }
        if spec.components[..i].iter().any(|o| o.name == c.name)
            || spec.bases.iter().any(|b| b.name == c.name)
        {
            return Err(AssemblyError::Invalid {
                field: format!("components[{i}].name"),
                reason: format!("duplicate name '{}'", c.name),
            });
        }
    }
    for (i, b) in spec.bases.iter().enumerate() {
        if spec.bases[..i].iter().any(|o| o.name == b.name) {
            return Err(AssemblyError::Invalid {
                field: format!("bases[{i}].name"),
                reason: format!("duplicate name '{}'", b.name),
            });
        }
        if b.position_m.iter().any(|x| !x.is_finite()) {
            return Err(AssemblyError::Invalid {
                field: format!("bases[{i}].position_m"),
                reason: "not finite".into(),
            });
        }
    }
    Ok(())
}

/// Each slave DOF of the rigid constraints as a sparse row over z: the master's motion carried
/// rigidly to the slave's position (`rigid_transform`). Returns the rows and, per slave DOF, the
/// name of its node; a modal slave or a DOF constrained twice is refused.
#[allow(clippy::type_complexity)]
fn slave_rows(
    constraints: &[(Rec6, [f64; 3], NodeRef)],
    comps: &[Arc<ReducedComponent>],
    names: &[&str],
    offsets: &[usize],
) -> Result<(HashMap<usize, SRow>, HashMap<usize, String>), AssemblyError> {
    let mut slave_expr: HashMap<usize, SRow> = HashMap::new();
    let mut slave_owner: HashMap<usize, String> = HashMap::new();
    for (mrec, mpos, sr) in constraints {
        let sn = &comps[sr.comp].nodes[sr.node];
        let sname = format!("{}/{}", names[sr.comp], sn.name);
        let g = rigid_transform(sn.position_m, *mpos);
        for k in 0..6 {
            if !sn.active[k] {
                continue;
            }
            let Some(d) = sn.direct[k] else {
                return Err(AssemblyError::Constraint {
                    node: sname,
                    reason: "a rigid slave must be a physical node (beam boundary or lumped node), not a modal one".into(),
                });
            };
            let s = offsets[sr.comp] + d;
            if slave_expr.contains_key(&s) {
                return Err(AssemblyError::Constraint {
                    node: sname,
                    reason: format!("DOF {} constrained twice", DOF_NAMES[k]),
                });
            }
            let gk = g[k];
            let row =
                combine((0..6).flat_map(|l| mrec[l].iter().map(move |&(z, a)| (z, gk[l] * a))));
            slave_expr.insert(s, row);
            slave_owner.insert(s, sname.clone());
        }
    }
    Ok((slave_expr, slave_owner))
}

/// The assembled matrices in the independent coordinates y, being filled.
struct YMatrices<'a> {
    mass: &'a mut Mat<f64>,
    stiffness: &'a mut Mat<f64>,
    damping: &'a mut Mat<f64>,
    parts: &'a mut PartList,
}

/// Adds component `c` (named `name`; its coordinates `z = pc y`, its nodes' motion `ry`) to the
/// matrices in y: `pcᵀ K pc`, `pcᵀ C pc`, its mass parts, point masses and lumped elements.
fn add_component(
    y: &mut YMatrices<'_>,
    c: &ReducedComponent,
    name: &str,
    pc: &[SRow],
    ry: &[Rec6],
) -> Result<(), AssemblyError> {
    if pc.is_empty() {
        return Ok(());
    }
    add_congruence(&mut *y.stiffness, &c.stiffness, pc);
    add_congruence(&mut *y.damping, &c.damping, pc);
    for (label, m) in &c.mass_parts {
        let mp = congruence_part(m, pc);
        add_block(&mut *y.mass, &mp);
        let pname = if label.is_empty() {
            name.to_string()
        } else {
            format!("{}/{label}", name)
        };
        y.parts.push(pname, mp);
    }
    for pm in &c.point_masses {
        let ni = c
            .nodes
            .iter()
            .position(|x| x.name == pm.node)
            .ok_or_else(|| AssemblyError::DanglingNode {
                context: format!("component '{}' point mass", name),
                reference: pm.node.clone(),
            })?;
        let mp = point_mass_part(pm, &ry[ni]);
        add_block(&mut *y.mass, &mp);
        y.parts.push(format!("{}/{}", name, pm.part), mp);
    }
    for el in &c.elements {
        let idx = |nm: &str| c.nodes.iter().position(|x| x.name == nm);
        let ctx = || AssemblyError::DanglingNode {
            context: format!("component '{}' element", name),
            reference: el.a.clone(),
        };
        let a = idx(&el.a).ok_or_else(ctx)?;
        let b = match &el.b {
            Some(bn) => Some(idx(bn).ok_or_else(ctx)?),
            None => None,
        };
        let d = relative(
            &ry[a],
            c.nodes[a].position_m,
            b.map(|b| (&ry[b], c.nodes[b].position_m)),
        );
        let rows: [usize; 3] = match el.kind {
            ElementKind::Translational => [0, 1, 2],
            ElementKind::Rotational => [3, 4, 5],
        };
        let dd: Vec<SRow> = match el.axis {
            Some(e) => {
                vec![combine((0..3).flat_map(|k| {
                    d[rows[k]].iter().map(move |&(j, v)| (j, e[k] * v))
                }))]
            }
            None => rows.iter().map(|&r| d[r].clone()).collect(),
        };
        for row in &dd {
            add_outer(&mut *y.stiffness, row, el.stiffness);
            add_outer(&mut *y.damping, row, el.damping);
        }
    }
    Ok(())
}

/// Recovery of every node (and of every base as a node of its own) in the free coordinates and
/// the base DOFs: `x_node = from_coords y + from_base x_b`, from the sparse rows `ry`.
fn recovered_nodes(
    spec: &VehicleSpec,
    comps: &[Arc<ReducedComponent>],
    names: &[&str],
    ry: &[Vec<Rec6>],
    n: usize,
    nbase: usize,
) -> (Vec<NodeRecovery>, Vec<Mat<f64>>) {
    let mut nodes = Vec::new();
    let mut node_from_base = Vec::new();
    for (ci, c) in comps.iter().enumerate() {
        for (ni, nd) in c.nodes.iter().enumerate() {
            let r = &ry[ci][ni];
            let carried = nd.carrier.is_some();
            let mut from_coords = Mat::<f64>::zeros(6, n);
            let mut from_base = Mat::<f64>::zeros(6, nbase);
            for (k, row) in r.iter().enumerate() {
                for &(y, v) in row {
                    if y < n {
                        from_coords[(k, y)] = v;
                    } else {
                        from_base[(k, y - n)] = v;
                    }
                }
            }
            nodes.push(NodeRecovery {
                component: names[ci].to_string(),
                node: nd.name.clone(),
                position_m: nd.position_m,
                from_coords,
                active: std::array::from_fn(|k| nd.active[k] || carried),
            });
            node_from_base.push(from_base);
        }
    }
    for (bi, b) in spec.bases.iter().enumerate() {
        nodes.push(NodeRecovery {
            component: b.name.clone(),
            node: b.name.clone(),
            position_m: b.position_m,
            from_coords: Mat::zeros(6, n),
            active: [true; 6],
        });
        node_from_base.push(Mat::from_fn(6, nbase, |i, j| {
            if j == 6 * bi + i { 1.0 } else { 0.0 }
        }));
    }
    (nodes, node_from_base)
}

/// A `"<component>/<node>"` reference resolved, or [`AssemblyError::DanglingNode`] naming
/// `context`.
fn find_node(
    comps: &[Arc<ReducedComponent>],
    names: &[&str],
    reference: &str,
    context: &str,
) -> Result<NodeRef, AssemblyError> {
    let dangling = || AssemblyError::DanglingNode {
        context: context.to_string(),
        reference: reference.to_string(),
    };
    let (c, n) = reference.split_once('/').ok_or_else(dangling)?;
    let comp = names.iter().position(|x| *x == c).ok_or_else(dangling)?;
    let node = comps[comp]
        .nodes
        .iter()
        .position(|x| x.name == n)
        .ok_or_else(dangling)?;
    Ok(NodeRef { comp, node })
}

/// A rigid constraint: the master's recovery in z, the master's position, the slave.
type Constraint = (Rec6, [f64; 3], NodeRef);
/// A spring between two nodes: stiffness and damping per DOF.
type Spring = (NodeRef, NodeRef, [f64; 6], [f64; 6]);

/// The rigid constraints (components' rigid links, rigid connections with the master chosen so
/// that the slave is physical, base connections) and the springs of `spec`; every component
/// must take part in one when there are several.
fn links(
    spec: &VehicleSpec,
    comps: &[Arc<ReducedComponent>],
    names: &[&str],
    rec: &[Vec<Rec6>],
    nc: usize,
) -> Result<(Vec<Constraint>, Vec<Spring>), AssemblyError> {
    let find = |reference: &str, context: &str| find_node(comps, names, reference, context);
    let rec_z = |r: &NodeRef| -> Rec6 {
        rec.get(r.comp)
            .and_then(|v| v.get(r.node))
            .cloned()
            .unwrap_or_default()
    };
    // constraints: (master recovery in z, master position, slave)
    let mut constraints: Vec<Constraint> = Vec::new();
    let mut connected = vec![false; comps.len()];
    for (ci, c) in comps.iter().enumerate() {
        for (m, s) in &c.rigid_links {
            let ctx = format!("component '{}' rigid link", names[ci]);
            let mr = find(&format!("{}/{m}", names[ci]), &ctx)?;
            let sr = find(&format!("{}/{s}", names[ci]), &ctx)?;
            constraints.push((rec_z(&mr), c.nodes[mr.node].position_m, sr));
        }
    }
    let mut springs: Vec<Spring> = Vec::new();
    for (i, conn) in spec.connections.iter().enumerate() {
        let ctx = format!("connections[{i}]");
        match conn {
            ConnectionSpec::Rigid { master, slave } => {
                let mut mr = find(master, &ctx)?;
                let mut sr = find(slave, &ctx)?;
                if mr.comp == sr.comp {
                    return Err(AssemblyError::Invalid {
                        field: ctx,
                        reason: "connects a component to itself".into(),
                    });
                }
                let slavable = |r: &NodeRef| {
                    let n = &comps[r.comp].nodes[r.node];
                    (0..6).all(|k| !n.active[k] || n.direct[k].is_some())
                };
                if !slavable(&sr) && slavable(&mr) {
                    std::mem::swap(&mut mr, &mut sr);
                }
                connected[mr.comp] = true;
                connected[sr.comp] = true;
                constraints.push((rec_z(&mr), comps[mr.comp].nodes[mr.node].position_m, sr));
            }
            ConnectionSpec::Spring {
                a,
                b,
                stiffness,
                damping,
            } => {
                let ar = find(a, &ctx)?;
                let br = find(b, &ctx)?;
                for (k, v) in stiffness.iter().chain(damping.iter()).enumerate() {
                    if !(v.is_finite() && *v >= 0.0) {
                        return Err(AssemblyError::Invalid {
                            field: format!(
                                "{ctx}.{}[{}]",
                                if k < 6 { "stiffness" } else { "damping" },
                                k % 6
                            ),
                            reason: format!("must be finite and ≥ 0, got {v}"),
                        });
                    }
                }
                connected[ar.comp] = true;
                connected[br.comp] = true;
                springs.push((ar, br, *stiffness, *damping));
            }
            ConnectionSpec::Base { base, node } => {
                let bi = spec
                    .bases
                    .iter()
                    .position(|b| b.name == *base)
                    .ok_or_else(|| AssemblyError::DanglingNode {
                        context: ctx.clone(),
                        reference: base.clone(),
                    })?;
                let sr = find(node, &ctx)?;
                connected[sr.comp] = true;
                let m: Rec6 = std::array::from_fn(|k| vec![(nc + 6 * bi + k, 1.0)]);
                constraints.push((m, spec.bases[bi].position_m, sr));
            }
        }
    }
    if comps.len() > 1
        && let Some(ci) = connected.iter().position(|c| !c)
    {
        return Err(AssemblyError::NotConnected(names[ci].to_string()));
    }
    Ok((constraints, springs))
}

/// Adds the rotors' hub masses and inertias (operation) and the springs between nodes to the
/// matrices in y.
fn add_rotors_and_springs(
    y: &mut YMatrices<'_>,
    spec: &VehicleSpec,
    comps: &[Arc<ReducedComponent>],
    names: &[&str],
    ry: &[Vec<Rec6>],
    springs: &[Spring],
) -> Result<(), AssemblyError> {
    for (i, rotor) in rotor_masses(spec) {
        let r = find_node(
            comps,
            names,
            &rotor.node,
            &format!("operation.rotors[{i}].node"),
        )?;
        let [ixx, iyy, izz] = rotor.inertia_kg_m2;
        let pm = PointMass {
            node: rotor.node.clone(),
            part: rotor.name.clone(),
            mass_kg: rotor.mass_kg,
            inertia_kg_m2: [[ixx, 0.0, 0.0], [0.0, iyy, 0.0], [0.0, 0.0, izz]],
        };
        let mp = point_mass_part(&pm, &ry[r.comp][r.node]);
        add_block(y.mass, &mp);
        y.parts.push(format!("rotor {}", rotor.name), mp);
    }
    for (ar, br, k, c) in springs {
        let d = relative(
            &ry[ar.comp][ar.node],
            comps[ar.comp].nodes[ar.node].position_m,
            Some((
                &ry[br.comp][br.node],
                comps[br.comp].nodes[br.node].position_m,
            )),
        );
        for dof in 0..6 {
            add_outer(y.stiffness, &d[dof], k[dof]);
            add_outer(y.damping, &d[dof], c[dof]);
        }
    }
    Ok(())
}

/// Labels of the free coordinates (component and description); a coordinate with neither mass
/// nor stiffness on its diagonal is refused as unrestrained.
fn coord_labels(
    free: &[usize],
    offsets: &[usize],
    comps: &[Arc<ReducedComponent>],
    names: &[&str],
    mass: &Mat<f64>,
    stiffness: &Mat<f64>,
) -> Result<Vec<CoordLabel>, AssemblyError> {
    let mut coords = Vec::with_capacity(free.len());
    for &z in free {
        let ci = offsets.iter().rposition(|&o| o <= z).unwrap_or(0);
        coords.push(CoordLabel {
            component: names[ci].to_string(),
            description: comps[ci].coords[z - offsets[ci]].clone(),
        });
    }
    for (i, c) in coords.iter().enumerate() {
        if mass[(i, i)] == 0.0 && stiffness[(i, i)] == 0.0 {
            return Err(AssemblyError::Unrestrained(format!(
                "{}/{}",
                c.component, c.description
            )));
        }
    }
    Ok(coords)
}

/// A sparse row `[(column, value)]`, columns ascending and distinct, no explicit zeros.
type SRow = Vec<(usize, f64)>;
/// The six rows `[ux, uy, uz, rx, ry, rz]` of a node's motion, sparse.
type Rec6 = [SRow; 6];

/// Sums the terms of each column into a [`SRow`].
fn combine(terms: impl Iterator<Item = (usize, f64)>) -> SRow {
    let mut v: Vec<(usize, f64)> = terms.collect();
    v.sort_by_key(|t| t.0);
    let mut out: SRow = Vec::with_capacity(v.len());
    for (j, a) in v {
        match out.last_mut() {
            Some(last) if last.0 == j => last.1 += a,
            _ => out.push((j, a)),
        }
    }
    out.retain(|t| t.1 != 0.0);
    out
}

/// `row · P` for `P` given by sparse rows.
fn compose(row: &SRow, p: &[SRow]) -> SRow {
    combine(
        row.iter()
            .flat_map(|&(z, a)| p[z].iter().map(move |&(y, b)| (y, a * b))),
    )
}

/// `K += s dᵀ d` for a sparse row `d`.
fn add_outer(k: &mut Mat<f64>, d: &SRow, s: f64) {
    if s == 0.0 {
        return;
    }
    for &(i, di) in d {
        for &(j, dj) in d {
            k[(i, j)] += s * di * dj;
        }
    }
}

/// `A += Pcᵀ M Pc` with the component's rows `Pc` of `P` (sparse): only non-zero entries of `M`
/// cost anything beyond a scan of its columns; a `0 × 0` `M` is zero.
fn add_congruence(acc: &mut Mat<f64>, m: &Mat<f64>, pc: &[SRow]) {
    if m.nrows() == 0 {
        return;
    }
    for (j, pj) in pc.iter().enumerate() {
        for (i, &v) in m.col_as_slice(j).iter().enumerate() {
            if v == 0.0 {
                continue;
            }
            for &(yi, a) in &pc[i] {
                for &(yj, b) in pj {
                    acc[(yi, yj)] += a * v * b;
                }
            }
        }
    }
}

/// Sorted distinct columns of `rows`.
fn columns<'a>(rows: impl Iterator<Item = &'a SRow>) -> Vec<usize> {
    let mut c: Vec<usize> = rows.flat_map(|r| r.iter().map(|t| t.0)).collect();
    c.sort_unstable();
    c.dedup();
    c
}

fn local(cols: &[usize], y: usize) -> usize {
    cols.binary_search(&y).unwrap_or(0)
}

/// `Pcᵀ M Pc` as a block on the coordinates it touches.
fn congruence_part(m: &Mat<f64>, pc: &[SRow]) -> PartMass {
    let cols = columns(pc.iter());
    let local_pc: Vec<SRow> = pc
        .iter()
        .map(|r| r.iter().map(|&(y, a)| (local(&cols, y), a)).collect())
        .collect();
    let mut block = Mat::zeros(cols.len(), cols.len());
    add_congruence(&mut block, m, &local_pc);
    PartMass {
        coords: cols,
        block,
    }
}

/// `m R_tᵀ R_t + R_rᵀ J R_r` of a point mass on a node of recovery `r`, as a block.
fn point_mass_part(pm: &PointMass, r: &Rec6) -> PartMass {
    let cols = columns(r.iter());
    let lr: Vec<SRow> = r
        .iter()
        .map(|row| row.iter().map(|&(y, a)| (local(&cols, y), a)).collect())
        .collect();
    let mut block = Mat::<f64>::zeros(cols.len(), cols.len());
    for row in lr.iter().take(3) {
        add_outer(&mut block, row, pm.mass_kg);
    }
    for k in 0..3 {
        for l in 0..3 {
            let j_kl = pm.inertia_kg_m2[k][l];
            if j_kl == 0.0 {
                continue;
            }
            for &(i, a) in &lr[3 + k] {
                for &(j, b) in &lr[3 + l] {
                    block[(i, j)] += a * j_kl * b;
                }
            }
        }
    }
    PartMass {
        coords: cols,
        block,
    }
}

/// `M += M_p` for a block part.
fn add_block(m: &mut Mat<f64>, part: &PartMass) {
    for (i, &ci) in part.coords.iter().enumerate() {
        for (j, &cj) in part.coords.iter().enumerate() {
            m[(ci, cj)] += part.block[(i, j)];
        }
    }
}

/// Mass parts by name, merged once at the end (merging on every push is quadratic for a chain of
/// a thousand nodes with one part name).
#[derive(Default)]
struct PartList {
    order: Vec<(String, Vec<PartMass>)>,
    index: HashMap<String, usize>,
}

impl PartList {
    fn push(&mut self, name: String, part: PartMass) {
        match self.index.get(&name) {
            Some(&k) => self.order[k].1.push(part),
            None => {
                self.index.insert(name.clone(), self.order.len());
                self.order.push((name, vec![part]));
            }
        }
    }

    /// Each part merged and restricted to the free coordinates `0..n`, symmetrised.
    fn finish(self, n: usize) -> Vec<(String, PartMass)> {
        self.order
            .into_iter()
            .map(|(name, pieces)| {
                let cols: Vec<usize> = {
                    let mut c: Vec<usize> = pieces
                        .iter()
                        .flat_map(|p| p.coords.iter().copied())
                        .filter(|&y| y < n)
                        .collect();
                    c.sort_unstable();
                    c.dedup();
                    c
                };
                let mut block = Mat::<f64>::zeros(cols.len(), cols.len());
                for p in &pieces {
                    let li: Vec<Option<usize>> = p
                        .coords
                        .iter()
                        .map(|y| cols.binary_search(y).ok())
                        .collect();
                    for (i, a) in li.iter().enumerate() {
                        let Some(a) = *a else { continue };
                        for (j, b) in li.iter().enumerate() {
                            if let Some(b) = *b {
                                block[(a, b)] += p.block[(i, j)];
                            }
                        }
                    }
                }
                (
                    name,
                    PartMass {
                        coords: cols,
                        block: linalg::symmetrize(block.as_ref()),
                    },
                )
            })
            .collect()
    }
}

/// Motion of `b` relative to the rigid extension of `a` to `b` (`b` absent: ground, `R_a`).
fn relative(ra: &Rec6, xa: [f64; 3], b: Option<(&Rec6, [f64; 3])>) -> Rec6 {
    match b {
        None => ra.clone(),
        Some((rb, xb)) => {
            let g = rigid_transform(xb, xa);
            std::array::from_fn(|i| {
                let gi = g[i];
                combine(
                    rb[i].iter().copied().chain(
                        (0..6).flat_map(|l| ra[l].iter().map(move |&(j, v)| (j, -(gi[l] * v)))),
                    ),
                )
            })
        }
    }
}

/// Recovery in `z` of every node of every component: its own rows (active DOFs), and for the DOFs
/// it does not have, the rigid motion of its carrier (followed iteratively, so a long carrier chain
/// cannot overflow the stack; a loop is an error).
fn node_recoveries(
    comps: &[Arc<ReducedComponent>],
    names: &[&str],
    offsets: &[usize],
) -> Result<Vec<Vec<Rec6>>, AssemblyError> {
    let mut out = Vec::with_capacity(comps.len());
    for (ci, c) in comps.iter().enumerate() {
        let index: HashMap<&str, usize> = c
            .nodes
            .iter()
            .enumerate()
            .map(|(i, nd)| (nd.name.as_str(), i))
            .collect();
        let needs_carrier = |ni: usize| -> Option<&String> {
            let nd = &c.nodes[ni];
            nd.carrier.as_ref().filter(|_| nd.active.iter().any(|a| !a))
        };
        let mut rec: Vec<Option<Rec6>> = vec![None; c.nodes.len()];
        for start in 0..c.nodes.len() {
            let mut chain = Vec::new();
            let mut cur = start;
            while rec[cur].is_none() {
                chain.push(cur);
                let Some(carrier) = needs_carrier(cur) else {
                    break;
                };
                let nd = &c.nodes[cur];
                cur = *index
                    .get(carrier.as_str())
                    .ok_or_else(|| AssemblyError::DanglingNode {
                        context: format!("component '{}' node '{}' carrier", names[ci], nd.name),
                        reference: carrier.clone(),
                    })?;
                if chain.len() > c.nodes.len() {
                    return Err(AssemblyError::Constraint {
                        node: format!("{}/{}", names[ci], c.nodes[start].name),
                        reason: "carrier loop".into(),
                    });
                }
            }
            for &ni in chain.iter().rev() {
                let nd = &c.nodes[ni];
                let mut r: Rec6 = std::array::from_fn(|k| {
                    if nd.active[k] {
                        (0..c.n_coords())
                            .filter_map(|j| {
                                let v = nd.recovery[(k, j)];
                                (v != 0.0).then_some((offsets[ci] + j, v))
                            })
                            .collect()
                    } else {
                        Vec::new()
                    }
                });
                if let Some(carrier) = needs_carrier(ni)
                    && let Some(&cj) = index.get(carrier.as_str())
                    && let Some(rc) = &rec[cj]
                {
                    let g = rigid_transform(nd.position_m, c.nodes[cj].position_m);
                    for (k, rk) in r.iter_mut().enumerate() {
                        if !nd.active[k] {
                            let gk = g[k];
                            *rk = combine(
                                (0..6)
                                    .flat_map(|l| rc[l].iter().map(move |&(z, a)| (z, gk[l] * a))),
                            );
                        }
                    }
                }
                rec[ni] = Some(r);
            }
        }
        out.push(rec.into_iter().map(Option::unwrap_or_default).collect());
    }
    Ok(out)
}

/// Each slave's expression in free coordinates only: slaves that refer to slaves are substituted
/// depth first (iteratively, in topological order), each once; a loop is an error naming the node.
fn resolve_slaves(
    expr: &HashMap<usize, SRow>,
    owner: &HashMap<usize, String>,
) -> Result<HashMap<usize, SRow>, AssemblyError> {
    let mut slaves: Vec<usize> = expr.keys().copied().collect();
    slaves.sort_unstable();
    let mut resolved: HashMap<usize, SRow> = HashMap::with_capacity(slaves.len());
    let mut on_stack: std::collections::HashSet<usize> = std::collections::HashSet::new();
    let name = |s: usize| owner.get(&s).cloned().unwrap_or_default();
    for &s0 in &slaves {
        if resolved.contains_key(&s0) {
            continue;
        }
        let mut stack = vec![s0];
        on_stack.insert(s0);
        while let Some(&s) = stack.last() {
            let row = expr.get(&s).map(Vec::as_slice).unwrap_or_default();
            let pending = row
                .iter()
                .map(|t| t.0)
                .find(|t| expr.contains_key(t) && !resolved.contains_key(t));
            match pending {
                Some(t) => {
                    if on_stack.contains(&t) {
                        return Err(AssemblyError::Constraint {
                            node: name(t),
                            reason: if t == s {
                                "constraint loop (a node follows itself)".into()
                            } else {
                                "constraint loop".into()
                            },
                        });
                    }
                    on_stack.insert(t);
                    stack.push(t);
                }
                None => {
                    let full = combine(row.iter().flat_map(|&(t, a)| {
                        let sub: Vec<(usize, f64)> = match resolved.get(&t) {
                            Some(rt) => rt.iter().map(|&(z, b)| (z, a * b)).collect(),
                            None => vec![(t, a)],
                        };
                        sub
                    }));
                    resolved.insert(s, full);
                    on_stack.remove(&s);
                    stack.pop();
                }
            }
        }
    }
    Ok(resolved)
}

/// Weight of the strain energy in [`rigid_body_coordinates`]'s fit, relative to the fit's own
/// scale. Measured: at 1 the fit lost accuracy (the paper-like vehicle's rigid-body inertia
/// moved by 7e-11 of itself, against 1e-10 asserted); at 1e-6 the strained directions of a
/// 200-mode airframe fell below the pseudo-inverse's cutoff and were mixed in again.
pub const STRAIN_PENALTY: f64 = 1e-3;

/// `n × 6` generalized coordinates of the six unit rigid-body motions about `point` (translations
/// then rotations), by least squares over the active rows of every node recovery (exact for a
/// model whose nodes can move rigidly). For a free vehicle: `Φ_rᵀ M Φ_r` gives its mass properties.
///
/// The fit is penalised by the strain energy: `(AᵀA + μ K) x = Aᵀ g` with
/// `μ = STRAIN_PENALTY · max diag(AᵀA) / max diag(K)`, then the pseudo-inverse. When a strain-free exact fit
/// exists (`A x* = g`, `K x* = 0`) it solves these equations, and it is the only solution
/// unless some direction is both invisible at the nodes and strain-free. Without the penalty
/// the minimum-norm fit is not strain-free when the node recoveries do not determine the
/// coordinates: a modal airframe with 200 modes seen at 11 nodes (66 rows) let the fit trade
/// rigid-body coordinates for elastic ones, which strained the "rigid" motion by 1e-9 of
/// `λ_max` and broke the rigid-body checks downstream.
pub fn rigid_body_coordinates(
    sys: &SecondOrderSystem,
    point: [f64; 3],
) -> Result<Mat<f64>, linalg::LinalgError> {
    let n = sys.mass.nrows();
    let mut ata = Mat::<f64>::zeros(n, n);
    let mut atg = Mat::<f64>::zeros(n, 6);
    for nd in &sys.nodes {
        let g = rigid_transform(nd.position_m, point);
        for (k, gk) in g.iter().enumerate() {
            if !nd.active[k] {
                continue;
            }
            for i in 0..n {
                let a = nd.from_coords[(k, i)];
                if a == 0.0 {
                    continue;
                }
                for j in 0..n {
                    ata[(i, j)] += a * nd.from_coords[(k, j)];
                }
                for c in 0..6 {
                    atg[(i, c)] += a * gk[c];
                }
            }
        }
    }
    let diag_max = |a: &Mat<f64>| (0..n).map(|i| a[(i, i)].abs()).fold(0.0f64, f64::max);
    let k_max = diag_max(&sys.stiffness);
    if k_max > 0.0 {
        let mu = STRAIN_PENALTY * diag_max(&ata) / k_max;
        for j in 0..n {
            for i in 0..n {
                ata[(i, j)] += mu * sys.stiffness[(i, j)];
            }
        }
    }
    // pseudo-inverse through the symmetric eigendecomposition
    let (lam, u) = linalg::sym_eig(ata.as_ref())?;
    let lmax = lam.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
    let utg = u.transpose() * &atg;
    let scaled = Mat::from_fn(n, 6, |i, j| {
        if lam[i] > 1e-12 * lmax {
            utg[(i, j)] / lam[i]
        } else {
            0.0
        }
    });
    Ok(&u * scaled)
}

/// Number of undamped modes below `tol_hz` (a free vehicle has six; more means a mechanism).
pub fn zero_frequency_modes(
    sys: &SecondOrderSystem,
    tol_hz: f64,
) -> Result<usize, linalg::LinalgError> {
    let f = linalg::undamped_frequencies_hz(sys.stiffness.as_ref(), sys.mass.as_ref())?;
    Ok(f.iter().filter(|&&x| x < tol_hz).count())
}
