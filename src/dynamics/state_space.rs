//! First-order state space `ż = A z + B u`, `y = C z + D u` of a [`SecondOrderSystem`], exact
//! for massless DOFs and prescribed base acceleration.
//!
//! # Derivation
//!
//! The model is `M ẍ + C ẋ + K x = g`, with the generalized forcing
//! `g = F u_f − M_b a_b − C_b v_b − K_b x_b` (`u_f` nodal loads, `a_b` prescribed base
//! accelerations, `v_b`, `x_b` their integrals).
//!
//! **Partition.** A coordinate whose row of `M` is zero (relative to the largest diagonal mass,
//! 1e-13) is massless. A massless coordinate with a non-zero row of `C` is *damped massless* (set
//! `d`, e.g. the cushion–body contact node of two spring-dampers in series); with a zero row of `C`
//! it is *static* (set `s`). The rest is *massive* (set `m`); `M_mm` must be positive definite.
//!
//! **Static condensation of `s` (exact).** Its rows read `K_ss x_s + K_sr x_r = g_s` (no mass, no
//! damping, `r = m ∪ d`), so `x_s = K_ss⁻¹ (g_s − K_sr x_r)`; substituting,
//! `K̃_rr = K_rr − K_rs K_ss⁻¹ K_sr`, `g̃_r = g_r − K_rs K_ss⁻¹ g_s`. `M`, `C` are unchanged because
//! their `s` rows and columns vanish. `K_ss` singular → [`AnalysisError::MasslessMechanism`].
//!
//! **Damped massless `d` → first-order states (exact).** Their rows read
//! `C_dm ẋ_m + C_dd ẋ_d + K̃_dm x_m + K̃_dd x_d = g̃_d`, so
//! `ẋ_d = C_dd⁻¹ (g̃_d − K̃_dm x_m − K̃_dd x_d − C_dm v_m)`; `C_dd` singular →
//! [`AnalysisError::SingularMasslessDamping`]. No fake mass is ever added.
//!
//! **Massive rows.** `v̇_m = M_mm⁻¹ (g̃_m − K̃_mm x_m − K̃_md x_d − C_mm v_m − C_md ẋ_d)` with `ẋ_d`
//! substituted from above.
//!
//! **Base excitation (exact, absolute coordinates).** `x` are absolute coordinates; the base
//! displacement and velocity are extra states driven by the acceleration input:
//! `ẋ_b = v_b`, `v̇_b = a_b`. They add `2 n_b` eigenvalues at 0 (decoupled, block triangular),
//! so `H(jω)` of a base input is singular at ω = 0 (the base displacement is `∫∫ a_b`).
//!
//! **State ordering.** `z = [x_m (n_m), v_m (n_m), x_d (n_d), x_b (n_b), v_b (n_b)]`, each block
//! in increasing coordinate index; names in [`StateSpace::states`]. Inputs in the order given
//! (nodal-load combinations in N or N m; base accelerations in m/s²).
//!
//! **Outputs and the D term.** Every coordinate is `x = P₀ z + Q₀ u` (`Q₀ ≠ 0` only for static
//! coordinates loaded directly). With the output row `r = from_coords[axis, :]`:
//! displacement `C = r P₀, D = r Q₀`; velocity `ẋ = P₀ A z + P₀ B u` (+ `Q₀ u̇`), so
//! `C = r P₀ A, D = r P₀ B`; acceleration `ẍ = P₀ A² z + P₀ A B u` (+ `P₀ B u̇ + Q₀ ü`), so
//! `C = r P₀ A², D = r P₀ A B`. For a massive coordinate `P₀ B = 0` and `P₀ A B = M⁻¹ F`: the exact
//! D term of an acceleration output. When a `u̇` coefficient is non-zero (a load applied directly
//! to a massless node whose velocity or acceleration is requested) the transfer function is
//! improper and [`AnalysisError::ImproperOutput`] names the pair; the direct solve of
//! `frf.rs` has no such restriction.

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use thiserror::Error;

use super::linalg_complex::{all_finite, max_abs, select};
use super::system::SecondOrderSystem;

/// Relative threshold below which a row of `M` (or `C`) counts as zero.
const ZERO_ROW_TOL: f64 = 1e-13;

/// Errors of the analysis side (state space, modes, frequency response).
#[derive(Clone, Debug, Error, PartialEq)]
pub enum AnalysisError {
    /// A matrix of the system has the wrong shape.
    #[error("{name} is {rows}×{cols}, expected {expected_rows}×{expected_cols}")]
    Dimension {
        name: String,
        rows: usize,
        cols: usize,
        expected_rows: usize,
        expected_cols: usize,
    },
    /// A matrix contains NaN or infinity.
    #[error("{0} has a non-finite entry")]
    NonFinite(String),
    /// The mass matrix restricted to its non-zero rows is not positive definite.
    #[error("mass matrix restricted to the massive coordinates is not positive definite")]
    MassNotPositiveDefinite,
    /// Massless coordinates without damping whose stiffness block is singular.
    #[error(
        "massless, undamped coordinates {coords:?} have a singular stiffness block (mechanism)"
    )]
    MasslessMechanism { coords: Vec<String> },
    /// Damped massless coordinates whose damping block is singular.
    #[error("damped massless coordinates {coords:?} have a singular damping block")]
    SingularMasslessDamping { coords: Vec<String> },
    /// A referenced node does not exist.
    #[error("unknown node {component}/{node}")]
    UnknownNode { component: String, node: String },
    /// A base DOF index is out of range (or the system has no base).
    #[error("base DOF {index} does not exist")]
    UnknownBase { index: usize },
    /// The output needs a time derivative of the input (not representable by `A, B, C, D`).
    #[error("output {output} needs the time derivative of input {input} (improper)")]
    ImproperOutput { output: String, input: String },
    /// The dynamic stiffness (or `jωI − A`) is singular at this frequency.
    #[error(
        "singular at {freq_hz} Hz (undamped pole, rigid-body mode at 0 Hz, or base input at 0 Hz)"
    )]
    SingularAtFrequency { freq_hz: f64 },
    /// An eigen solver did not converge.
    #[error("eigen solver did not converge")]
    NoConvergence,
    /// The eigenvector matrix of `A` is too ill-conditioned for the modal FRF (e.g. rigid-body
    /// Jordan blocks of a free vehicle); use the Hessenberg method.
    #[error("eigenvector matrix condition {condition:e} exceeds {limit:e}")]
    IllConditionedEigenvectors { condition: f64, limit: f64 },
    /// An argument is invalid (e.g. a frequency grid with f_min ≤ 0 on a log scale).
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
}

impl AnalysisError {
    /// True for a failure of the program rather than of the input: inconsistent dimensions or
    /// base indices (built by the program), an eigensolver that did not converge, an eigenvector
    /// basis too ill-conditioned to use. Everything else names a property of the model or of
    /// the request (a mechanism, a singular frequency, an unknown node).
    pub fn is_internal(&self) -> bool {
        matches!(
            self,
            AnalysisError::Dimension { .. }
                | AnalysisError::UnknownBase { .. }
                | AnalysisError::NoConvergence
                | AnalysisError::IllConditionedEigenvectors { .. }
        )
    }
}

/// Axis of a nodal DOF: translations x, y, z and rotations about x, y, z.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Z,
    Rx,
    Ry,
    Rz,
}

impl Axis {
    /// Row of `from_coords` (0..6).
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
            Axis::Rx => 3,
            Axis::Ry => 4,
            Axis::Rz => 5,
        }
    }
    fn suffix(self) -> &'static str {
        ["x", "y", "z", "rx", "ry", "rz"][self.index()]
    }
    fn is_rotation(self) -> bool {
        self.index() >= 3
    }
}

/// A node named by component and node name.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeRef {
    pub component: String,
    pub node: String,
}

impl NodeRef {
    pub fn new(component: &str, node: &str) -> Self {
        Self {
            component: component.to_string(),
            node: node.to_string(),
        }
    }
}

/// A named signal and its unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Signal {
    pub name: String,
    pub unit: String,
}

/// What an input is.
#[derive(Clone, Debug, PartialEq)]
pub enum InputKind {
    /// A weighted sum of nodal loads `[Fx, Fy, Fz, Mx, My, Mz]` per unit input (e.g. the thrust of
    /// several engines along their axes); generalized force `Σ from_coordsᵀ · load`.
    Loads(Vec<(NodeRef, [f64; 6])>),
    /// Prescribed acceleration (m/s² or rad/s²) of base DOF `index` of [`SecondOrderSystem::base`].
    BaseAcceleration(usize),
}

/// A named input.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    pub signal: Signal,
    pub kind: InputKind,
}

impl Input {
    /// Unit force (N) or moment (N m) at one node along one axis, named
    /// `"component/node/fz"` (or `.../mx`).
    pub fn nodal(component: &str, node: &str, axis: Axis) -> Self {
        let mut load = [0.0; 6];
        load[axis.index()] = 1.0;
        let (prefix, unit) = if axis.is_rotation() {
            ("m", "N m")
        } else {
            ("f", "N")
        };
        let suffix = &axis.suffix()[axis.suffix().len() - 1..];
        Self {
            signal: Signal {
                name: format!("{component}/{node}/{prefix}{suffix}"),
                unit: unit.to_string(),
            },
            kind: InputKind::Loads(vec![(NodeRef::new(component, node), load)]),
        }
    }
    /// A weighted sum of nodal loads with a caller-chosen name and unit.
    pub fn combination(name: &str, unit: &str, loads: Vec<(NodeRef, [f64; 6])>) -> Self {
        Self {
            signal: Signal {
                name: name.to_string(),
                unit: unit.to_string(),
            },
            kind: InputKind::Loads(loads),
        }
    }
    /// Prescribed acceleration of base DOF `index`, named `"<base name>/accel"`, m/s² (rad/s² when
    /// the base name ends in `/rx`, `/ry` or `/rz`).
    pub fn base_acceleration(sys: &SecondOrderSystem, index: usize) -> Result<Self, AnalysisError> {
        let base = sys
            .base
            .as_ref()
            .ok_or(AnalysisError::UnknownBase { index })?;
        let name = base
            .names
            .get(index)
            .ok_or(AnalysisError::UnknownBase { index })?;
        let rotational = ["/rx", "/ry", "/rz"].iter().any(|s| name.ends_with(s));
        Ok(Self {
            signal: Signal {
                name: format!("{name}/accel"),
                unit: if rotational { "rad/s²" } else { "m/s²" }.to_string(),
            },
            kind: InputKind::BaseAcceleration(index),
        })
    }
}

/// Displacement, velocity or acceleration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Displacement,
    Velocity,
    Acceleration,
}

/// A named output: one axis of one node.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub signal: Signal,
    pub node: NodeRef,
    pub axis: Axis,
    pub quantity: Quantity,
}

impl Output {
    /// Named `"component/node/az"` (acceleration), `"…/vz"` (velocity), `"…/uz"` (displacement);
    /// rotations `"…/arx"`, `"…/vrx"`, `"…/rx"`. Units m/s², m/s, m (rad/s², rad/s, rad).
    pub fn new(component: &str, node: &str, axis: Axis, quantity: Quantity) -> Self {
        let rot = axis.is_rotation();
        let (prefix, unit) = match (quantity, rot) {
            (Quantity::Acceleration, false) => ("a", "m/s²"),
            (Quantity::Acceleration, true) => ("a", "rad/s²"),
            (Quantity::Velocity, false) => ("v", "m/s"),
            (Quantity::Velocity, true) => ("v", "rad/s"),
            (Quantity::Displacement, false) => ("u", "m"),
            (Quantity::Displacement, true) => ("", "rad"),
        };
        Self {
            signal: Signal {
                name: format!("{component}/{node}/{prefix}{}", axis.suffix()),
                unit: unit.to_string(),
            },
            node: NodeRef::new(component, node),
            axis,
            quantity,
        }
    }
    /// Acceleration output (the common case).
    pub fn acceleration(component: &str, node: &str, axis: Axis) -> Self {
        Self::new(component, node, axis, Quantity::Acceleration)
    }
}

/// Classification of the coordinates (indices into the system's coordinates).
#[derive(Clone, Debug, PartialEq)]
pub struct Partition {
    /// Coordinates with mass.
    pub massive: Vec<usize>,
    /// Massless coordinates with damping: first-order states.
    pub damped_massless: Vec<usize>,
    /// Massless coordinates without damping: condensed statically.
    pub static_massless: Vec<usize>,
}

pub(crate) fn coord_name(sys: &SecondOrderSystem, i: usize) -> String {
    sys.coords
        .get(i)
        .map(|c| format!("{}/{}", c.component, c.description))
        .unwrap_or_else(|| format!("coordinate {i}"))
}

pub(crate) fn check_square(m: &Mat<f64>, name: &str, n: usize) -> Result<(), AnalysisError> {
    check_shape(m, name, n, n)
}

pub(crate) fn check_shape(
    m: &Mat<f64>,
    name: &str,
    r: usize,
    c: usize,
) -> Result<(), AnalysisError> {
    if m.nrows() != r || m.ncols() != c {
        return Err(AnalysisError::Dimension {
            name: name.to_string(),
            rows: m.nrows(),
            cols: m.ncols(),
            expected_rows: r,
            expected_cols: c,
        });
    }
    if !all_finite(m) {
        return Err(AnalysisError::NonFinite(name.to_string()));
    }
    Ok(())
}

/// Checks shapes and finiteness of every matrix of the system.
pub fn validate(sys: &SecondOrderSystem) -> Result<(), AnalysisError> {
    let n = sys.mass.nrows();
    check_square(&sys.mass, "mass", n)?;
    check_square(&sys.damping, "damping", n)?;
    check_square(&sys.stiffness, "stiffness", n)?;
    for (name, m) in &sys.mass_by_part {
        let k = m.coords.len();
        check_square(&m.block, &format!("mass_by_part[{name}].block"), k)?;
        if m.coords.iter().any(|&c| c >= n) {
            return Err(AnalysisError::InvalidArgument(format!(
                "mass_by_part[{name}]: a coordinate index beyond the {n} coordinates"
            )));
        }
    }
    for node in &sys.nodes {
        check_shape(
            &node.from_coords,
            &format!("nodes[{}/{}].from_coords", node.component, node.node),
            6,
            n,
        )?;
    }
    if let Some(b) = &sys.base {
        let nb = b.names.len();
        check_shape(&b.mass_coupling, "base.mass_coupling", n, nb)?;
        check_shape(&b.damping_coupling, "base.damping_coupling", n, nb)?;
        check_shape(&b.stiffness_coupling, "base.stiffness_coupling", n, nb)?;
    }
    Ok(())
}

fn row_is_zero(m: &Mat<f64>, i: usize, scale: f64) -> bool {
    (0..m.ncols()).all(|j| m[(i, j)].abs() <= ZERO_ROW_TOL * scale)
}

/// Splits the coordinates into massive, damped massless and static massless.
pub fn partition(sys: &SecondOrderSystem) -> Result<Partition, AnalysisError> {
    validate(sys)?;
    let n = sys.mass.nrows();
    let m_scale = (0..n).map(|i| sys.mass[(i, i)].abs()).fold(0.0, f64::max);
    let c_scale = max_abs(&sys.damping);
    let mut p = Partition {
        massive: Vec::new(),
        damped_massless: Vec::new(),
        static_massless: Vec::new(),
    };
    for i in 0..n {
        if !row_is_zero(&sys.mass, i, m_scale) {
            p.massive.push(i);
        } else if c_scale > 0.0 && !row_is_zero(&sys.damping, i, c_scale) {
            p.damped_massless.push(i);
        } else {
            p.static_massless.push(i);
        }
    }
    Ok(p)
}

pub(crate) fn find_node<'a>(
    sys: &'a SecondOrderSystem,
    r: &NodeRef,
) -> Result<&'a super::system::NodeRecovery, AnalysisError> {
    sys.nodes
        .iter()
        .find(|nd| nd.component == r.component && nd.node == r.node)
        .ok_or_else(|| AnalysisError::UnknownNode {
            component: r.component.clone(),
            node: r.node.clone(),
        })
}

/// Generalized force (length n) of a load combination.
pub(crate) fn load_vector(
    sys: &SecondOrderSystem,
    loads: &[(NodeRef, [f64; 6])],
) -> Result<Vec<f64>, AnalysisError> {
    let n = sys.mass.nrows();
    let mut f = vec![0.0; n];
    for (r, load) in loads {
        let node = find_node(sys, r)?;
        for (a, &w) in load.iter().enumerate() {
            if w != 0.0 {
                for (j, fj) in f.iter_mut().enumerate() {
                    *fj += node.from_coords[(a, j)] * w;
                }
            }
        }
    }
    Ok(f)
}

/// Output row (length n): `from_coords[axis, :]` of the node.
pub(crate) fn output_row(sys: &SecondOrderSystem, o: &Output) -> Result<Vec<f64>, AnalysisError> {
    let node = find_node(sys, &o.node)?;
    let a = o.axis.index();
    Ok((0..sys.mass.nrows())
        .map(|j| node.from_coords[(a, j)])
        .collect())
}

/// Block sizes of the state vector `z = [x_m, v_m, x_d, x_b, v_b]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateLayout {
    pub n_massive: usize,
    pub n_damped_massless: usize,
    pub n_base: usize,
}

impl StateLayout {
    /// Number of states.
    pub fn n_states(&self) -> usize {
        2 * self.n_massive + self.n_damped_massless + 2 * self.n_base
    }
    /// Number of structural states (without the base integrators): `2 n_m + n_d`.
    pub fn n_structural(&self) -> usize {
        2 * self.n_massive + self.n_damped_massless
    }
}

/// `ż = A z + B u`, `y = C z + D u`.
#[derive(Clone, Debug)]
pub struct StateSpace {
    pub a: Mat<f64>,
    pub b: Mat<f64>,
    pub c: Mat<f64>,
    pub d: Mat<f64>,
    pub inputs: Vec<Signal>,
    pub outputs: Vec<Signal>,
    /// One name per state, e.g. `"x:seat/uz"`, `"v:seat/uz"`, `"xb:floor/uz"`.
    pub states: Vec<String>,
    pub layout: StateLayout,
    pub partition: Partition,
}

/// The part of the state-space construction that does not depend on the outputs: `A`, `B` and the
/// coordinate recovery `x = P₀ z + Q₀ u`.
#[derive(Clone, Debug)]
pub struct StateModel {
    pub a: Mat<f64>,
    pub b: Mat<f64>,
    /// `n × n_z`.
    pub p0: Mat<f64>,
    /// `n × n_u`.
    pub q0: Mat<f64>,
    pub layout: StateLayout,
    pub partition: Partition,
    pub states: Vec<String>,
    pub inputs: Vec<Signal>,
}

/// The forcing matrix `E` (n × (2 n_b + n_u)) of `g = E w`, `w = [x_b, v_b, u]`: base
/// stiffness and damping couplings (negated), then per input its load vector or the negated
/// mass coupling of its base acceleration.
fn forcing(sys: &SecondOrderSystem, inputs: &[Input]) -> Result<Mat<f64>, AnalysisError> {
    let n = sys.mass.nrows();
    let nb = sys.base.as_ref().map_or(0, |b| b.names.len());
    let mut e = Mat::<f64>::zeros(n, 2 * nb + inputs.len());
    if let Some(b) = &sys.base {
        for j in 0..nb {
            for i in 0..n {
                e[(i, j)] = -b.stiffness_coupling[(i, j)];
                e[(i, nb + j)] = -b.damping_coupling[(i, j)];
            }
        }
    }
    for (k, inp) in inputs.iter().enumerate() {
        match &inp.kind {
            InputKind::Loads(loads) => {
                let f = load_vector(sys, loads)?;
                for i in 0..n {
                    e[(i, 2 * nb + k)] = f[i];
                }
            }
            InputKind::BaseAcceleration(j) => {
                let b = sys
                    .base
                    .as_ref()
                    .filter(|b| *j < b.names.len())
                    .ok_or(AnalysisError::UnknownBase { index: *j })?;
                for i in 0..n {
                    e[(i, 2 * nb + k)] = -b.mass_coupling[(i, *j)];
                }
            }
        }
    }
    Ok(e)
}

/// Four matrices a step of the state-space construction returns together.
type Blocks4 = (Mat<f64>, Mat<f64>, Mat<f64>, Mat<f64>);

/// Static condensation of the massless, undamped coordinates `s` (Guyan):
/// `K̃ = K_rr − K_srᵀ K_ss⁻¹ K_sr`, `Ẽ = E_r − K_srᵀ K_ss⁻¹ E_s`. Returns `K̃`, `Ẽ`,
/// `K_ss⁻¹ K_sr` and `K_ss⁻¹ E_s` (the last two recover `x_s`); a singular `K_ss` is a mechanism.
fn condense_static(
    sys: &SecondOrderSystem,
    s_idx: &[usize],
    r_idx: &[usize],
    k_rr: Mat<f64>,
    e: Mat<f64>,
    e_r: Mat<f64>,
) -> Result<Blocks4, AnalysisError> {
    let (nr, nw) = (r_idx.len(), e.ncols());
    if s_idx.is_empty() {
        return Ok((k_rr, e_r, Mat::zeros(0, nr), Mat::zeros(0, nw)));
    }
    let mechanism = || AnalysisError::MasslessMechanism {
        coords: s_idx.iter().map(|&i| coord_name(sys, i)).collect(),
    };
    let all_w: Vec<usize> = (0..nw).collect();
    let k_ss = select(&sys.stiffness, s_idx, s_idx);
    let llt = k_ss.llt(Side::Lower).map_err(|_| mechanism())?;
    let k_sr = select(&sys.stiffness, s_idx, r_idx);
    let e_s = select(&e, s_idx, &all_w);
    let s_mat = llt.solve(&k_sr); // K_ss⁻¹ K_sr
    let kss_inv_es = llt.solve(&e_s); // K_ss⁻¹ E_s
    if !all_finite(&s_mat) || !all_finite(&kss_inv_es) {
        return Err(mechanism());
    }
    let k_tilde = &k_rr - k_sr.transpose() * &s_mat;
    let e_tilde = &e_r - k_sr.transpose() * &kss_inv_es;
    Ok((k_tilde, e_tilde, s_mat, kss_inv_es))
}

/// Coordinate recovery `x = P₀ z + Q₀ u`: massive and damped massless coordinates are states;
/// a static massless one is `x_s = −K_ss⁻¹ K_sr x_r + K_ss⁻¹ E_s w`.
fn recovery(
    n: usize,
    layout: &StateLayout,
    part: &Partition,
    s_mat: &Mat<f64>,
    kss_inv_es: &Mat<f64>,
    nu: usize,
) -> (Mat<f64>, Mat<f64>) {
    let (nm, nd, nb) = (layout.n_massive, layout.n_damped_massless, layout.n_base);
    let (o_xm, o_xd, o_xb, o_vb) = (0, 2 * nm, 2 * nm + nd, 2 * nm + nd + nb);
    let mut p0 = Mat::<f64>::zeros(n, layout.n_states());
    let mut q0 = Mat::<f64>::zeros(n, nu);
    for (i, &c) in part.massive.iter().enumerate() {
        p0[(c, o_xm + i)] = 1.0;
    }
    for (i, &c) in part.damped_massless.iter().enumerate() {
        p0[(c, o_xd + i)] = 1.0;
    }
    for (i, &c) in part.static_massless.iter().enumerate() {
        for j in 0..nm {
            p0[(c, o_xm + j)] = -s_mat[(i, j)];
        }
        for j in 0..nd {
            p0[(c, o_xd + j)] = -s_mat[(i, nm + j)];
        }
        for j in 0..nb {
            p0[(c, o_xb + j)] = kss_inv_es[(i, j)];
            p0[(c, o_vb + j)] = kss_inv_es[(i, nb + j)];
        }
        for k in 0..nu {
            q0[(c, k)] = kss_inv_es[(i, 2 * nb + k)];
        }
    }
    (p0, q0)
}

/// One name per state: `x:`/`v:` of the massive coordinates, `x:` of the damped massless ones,
/// `xb:`/`vb:` of the base DOFs.
fn state_names(sys: &SecondOrderSystem, part: &Partition) -> Vec<String> {
    let mut states = Vec::new();
    states.extend(
        part.massive
            .iter()
            .map(|&i| format!("x:{}", coord_name(sys, i))),
    );
    states.extend(
        part.massive
            .iter()
            .map(|&i| format!("v:{}", coord_name(sys, i))),
    );
    states.extend(
        part.damped_massless
            .iter()
            .map(|&i| format!("x:{}", coord_name(sys, i))),
    );
    if let Some(bs) = &sys.base {
        states.extend(bs.names.iter().map(|nm| format!("xb:{nm}")));
        states.extend(bs.names.iter().map(|nm| format!("vb:{nm}")));
    }
    states
}

/// Rows of the damped massless coordinates, `C_dd ẋ_d = −K_dm x_m − C_dm v_m − K_dd x_d + E_d w`
/// solved for `ẋ_d`: returns `(Pd_xm, Pd_vm, Pd_xd, Pd_w)`; a singular `C_dd` is refused.
fn massless_damped_rows(
    sys: &SecondOrderSystem,
    d_idx: &[usize],
    [k_dm, c_dm, k_dd, e_d]: [&Mat<f64>; 4],
    nm: usize,
) -> Result<Blocks4, AnalysisError> {
    if d_idx.is_empty() {
        return Ok((
            Mat::zeros(0, nm),
            Mat::zeros(0, nm),
            Mat::zeros(0, 0),
            Mat::zeros(0, e_d.ncols()),
        ));
    }
    let singular = || AnalysisError::SingularMasslessDamping {
        coords: d_idx.iter().map(|&i| coord_name(sys, i)).collect(),
    };
    let c_dd = select(&sys.damping, d_idx, d_idx);
    let llt = c_dd.llt(Side::Lower).map_err(|_| singular())?;
    let out = (
        -llt.solve(k_dm),
        -llt.solve(c_dm),
        -llt.solve(k_dd),
        llt.solve(e_d),
    );
    if !all_finite(&out.0) || !all_finite(&out.2) || !all_finite(&out.3) {
        return Err(singular());
    }
    Ok(out)
}

/// `A` and `B` from the rows of the massive velocities (`v̇_m = Vm_xm x_m + Vm_vm v_m +
/// Vm_xd x_d + Vm_w w`) and of the damped massless coordinates (`ẋ_d = Pd_… `), with
/// `ẋ_m = v_m`, `ẋ_b = v_b` and `v̇_b` the base-acceleration inputs; `w = [x_b, v_b, u]`
/// spreads over the base columns of `A` and over `B`.
fn fill_ab(
    layout: &StateLayout,
    inputs: &[Input],
    [vm_xm, vm_vm, vm_xd, vm_w]: [&Mat<f64>; 4],
    [pd_xm, pd_vm, pd_xd, pd_w]: [&Mat<f64>; 4],
) -> (Mat<f64>, Mat<f64>) {
    let (nm, nd, nb, nu) = (
        layout.n_massive,
        layout.n_damped_massless,
        layout.n_base,
        inputs.len(),
    );
    let nz = layout.n_states();
    let (o_xm, o_vm, o_xd, o_xb, o_vb) = (0, nm, 2 * nm, 2 * nm + nd, 2 * nm + nd + nb);
    let mut a = Mat::<f64>::zeros(nz, nz);
    let mut b = Mat::<f64>::zeros(nz, nu);
    // Rows helper: write a block of rows `row0..` with "w" columns distributed to A (x_b, v_b)
    // and B (u).
    let put_w = |a: &mut Mat<f64>, b: &mut Mat<f64>, row0: usize, w: &Mat<f64>| {
        for i in 0..w.nrows() {
            for j in 0..nb {
                a[(row0 + i, o_xb + j)] += w[(i, j)];
                a[(row0 + i, o_vb + j)] += w[(i, nb + j)];
            }
            for k in 0..nu {
                b[(row0 + i, k)] += w[(i, 2 * nb + k)];
            }
        }
    };
    for i in 0..nm {
        a[(o_xm + i, o_vm + i)] = 1.0;
        for j in 0..nm {
            a[(o_vm + i, o_xm + j)] = vm_xm[(i, j)];
            a[(o_vm + i, o_vm + j)] = vm_vm[(i, j)];
        }
        for j in 0..nd {
            a[(o_vm + i, o_xd + j)] = vm_xd[(i, j)];
        }
    }
    put_w(&mut a, &mut b, o_vm, vm_w);
    for i in 0..nd {
        for j in 0..nm {
            a[(o_xd + i, o_xm + j)] = pd_xm[(i, j)];
            a[(o_xd + i, o_vm + j)] = pd_vm[(i, j)];
        }
        for j in 0..nd {
            a[(o_xd + i, o_xd + j)] = pd_xd[(i, j)];
        }
    }
    put_w(&mut a, &mut b, o_xd, pd_w);
    for j in 0..nb {
        a[(o_xb + j, o_vb + j)] = 1.0;
    }
    for (k, inp) in inputs.iter().enumerate() {
        if let InputKind::BaseAcceleration(j) = inp.kind {
            b[(o_vb + j, k)] = 1.0;
        }
    }

    (a, b)
}

/// Builds `A`, `B` and the coordinate recovery for the given inputs.
pub fn state_model(sys: &SecondOrderSystem, inputs: &[Input]) -> Result<StateModel, AnalysisError> {
    let part = partition(sys)?;
    let n = sys.mass.nrows();
    let nb = sys.base.as_ref().map_or(0, |b| b.names.len());
    let nu = inputs.len();
    let (m_idx, d_idx, s_idx) = (&part.massive, &part.damped_massless, &part.static_massless);
    let (nm, nd) = (m_idx.len(), d_idx.len());
    let layout = StateLayout {
        n_massive: nm,
        n_damped_massless: nd,
        n_base: nb,
    };
    // Forcing g = E w with w = [x_b (nb), v_b (nb), u (nu)].
    let nw = 2 * nb + nu;
    let e = forcing(sys, inputs)?;

    // r = m ∪ d.
    let r_idx: Vec<usize> = m_idx.iter().chain(d_idx.iter()).copied().collect();
    let nr = r_idx.len();
    let all_w: Vec<usize> = (0..nw).collect();
    let k_rr = select(&sys.stiffness, &r_idx, &r_idx);
    let e_r = select(&e, &r_idx, &all_w);
    // Static condensation of s.
    let (k_tilde, e_tilde, s_mat, kss_inv_es) = condense_static(sys, s_idx, &r_idx, k_rr, e, e_r)?;
    // Local index ranges inside r.
    let lm: Vec<usize> = (0..nm).collect();
    let ld: Vec<usize> = (nm..nr).collect();
    let c_mm = select(&sys.damping, m_idx, m_idx);
    let c_md = select(&sys.damping, m_idx, d_idx);
    let c_dm = select(&sys.damping, d_idx, m_idx);
    let k_mm = select(&k_tilde, &lm, &lm);
    let k_md = select(&k_tilde, &lm, &ld);
    let k_dm = select(&k_tilde, &ld, &lm);
    let k_dd = select(&k_tilde, &ld, &ld);
    let e_m = select(&e_tilde, &lm, &all_w);
    let e_d = select(&e_tilde, &ld, &all_w);

    // ẋ_d = Pd_xm x_m + Pd_vm v_m + Pd_xd x_d + Pd_w w.
    let (pd_xm, pd_vm, pd_xd, pd_w) =
        massless_damped_rows(sys, d_idx, [&k_dm, &c_dm, &k_dd, &e_d], nm)?;

    // v̇_m = M⁻¹ [ (−K_mm − C_md Pd_xm) x_m + (−C_mm − C_md Pd_vm) v_m
    //            + (−K_md − C_md Pd_xd) x_d + (E_m − C_md Pd_w) w ].
    let m_mm = select(&sys.mass, m_idx, m_idx);
    let (vm_xm, vm_vm, vm_xd, vm_w) = if nm > 0 {
        let llt = m_mm
            .llt(Side::Lower)
            .map_err(|_| AnalysisError::MassNotPositiveDefinite)?;
        let t_xm = -&k_mm - &c_md * &pd_xm;
        let t_vm = -&c_mm - &c_md * &pd_vm;
        let t_xd = -&k_md - &c_md * &pd_xd;
        let t_w = &e_m - &c_md * &pd_w;
        (
            llt.solve(&t_xm),
            llt.solve(&t_vm),
            llt.solve(&t_xd),
            llt.solve(&t_w),
        )
    } else {
        (
            Mat::zeros(0, 0),
            Mat::zeros(0, 0),
            Mat::zeros(0, nd),
            Mat::zeros(0, nw),
        )
    };
    if !all_finite(&vm_xm) || !all_finite(&vm_vm) || !all_finite(&vm_xd) || !all_finite(&vm_w) {
        return Err(AnalysisError::MassNotPositiveDefinite);
    }

    let (a, b) = fill_ab(
        &layout,
        inputs,
        [&vm_xm, &vm_vm, &vm_xd, &vm_w],
        [&pd_xm, &pd_vm, &pd_xd, &pd_w],
    );
    let (p0, q0) = recovery(n, &layout, &part, &s_mat, &kss_inv_es, nu);
    let states = state_names(sys, &part);
    Ok(StateModel {
        a,
        b,
        p0,
        q0,
        layout,
        partition: part,
        states,
        inputs: inputs.iter().map(|i| i.signal.clone()).collect(),
    })
}

fn row_times(row: &[f64], m: &Mat<f64>) -> Vec<f64> {
    (0..m.ncols())
        .map(|j| row.iter().enumerate().map(|(i, &r)| r * m[(i, j)]).sum())
        .collect()
}

/// Builds the state space for the given inputs and outputs.
pub fn build_state_space(
    sys: &SecondOrderSystem,
    inputs: &[Input],
    outputs: &[Output],
) -> Result<StateSpace, AnalysisError> {
    let model = state_model(sys, inputs)?;
    let nz = model.layout.n_states();
    let nu = inputs.len();
    let ny = outputs.len();
    let mut c = Mat::<f64>::zeros(ny, nz);
    let mut d = Mat::<f64>::zeros(ny, nu);
    let b_scale = max_abs(&model.b);
    let q0_scale = max_abs(&model.q0);
    for (o, out) in outputs.iter().enumerate() {
        let r = output_row(sys, out)?;
        let c0 = row_times(&r, &model.p0);
        let q0 = row_times(&r, &model.q0);
        let r_scale = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let c0_scale = c0.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        // A u̇ coefficient counts as non-zero above rounding of the products that form it.
        let improper = |coeff: &[f64], scale: f64| -> Result<(), AnalysisError> {
            for (k, v) in coeff.iter().enumerate() {
                if v.abs() > 1e-12 * scale {
                    return Err(AnalysisError::ImproperOutput {
                        output: out.signal.name.clone(),
                        input: inputs[k].signal.name.clone(),
                    });
                }
            }
            Ok(())
        };
        let (crow, drow) = match out.quantity {
            Quantity::Displacement => (c0, q0),
            Quantity::Velocity => {
                improper(&q0, r_scale * q0_scale)?;
                (row_times(&c0, &model.a), row_times(&c0, &model.b))
            }
            Quantity::Acceleration => {
                improper(&q0, r_scale * q0_scale)?;
                let c0b = row_times(&c0, &model.b);
                improper(&c0b, c0_scale * b_scale)?;
                let c1 = row_times(&c0, &model.a);
                (row_times(&c1, &model.a), row_times(&c1, &model.b))
            }
        };
        for j in 0..nz {
            c[(o, j)] = crow[j];
        }
        for k in 0..nu {
            d[(o, k)] = drow[k];
        }
    }
    Ok(StateSpace {
        a: model.a,
        b: model.b,
        c,
        d,
        inputs: model.inputs,
        outputs: outputs.iter().map(|o| o.signal.clone()).collect(),
        states: model.states,
        layout: model.layout,
        partition: model.partition,
    })
}
