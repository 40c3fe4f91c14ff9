//! Nodal motion recovered from the state of a time simulation, for replaying a transient in the
//! 3-D view.
//!
//! # Recovery
//! The generalized coordinates follow from the state and the input as `x = P₀ z + Q₀ u`
//! ([`super::state_space`], exact, massless coordinates included), and node `k` moves by
//! `u_k = T_k x + B_k x_b` (`T_k` its `from_coords`, `B_k` its `node_from_base`, `x_b` the base
//! displacement states of `z`).
//!
//! # Mean axes
//! A free vehicle has no restoring force on its rigid-body coordinates: a load with a net impulse
//! (a rotor line switched on at rest, a gust) leaves it drifting, and over a few seconds the drift
//! dwarfs the elastic motion that the occupants feel. The motion is therefore split in the mass
//! metric into its rigid-body part and the deformation relative to the *mean axes*, the body
//! frame about which the deformation carries no linear or angular momentum (Milne, "Some remarks
//! on the dynamics of deformable bodies", AIAA J. 6(3), 1968; Waszak & Schmidt, "Flight
//! dynamics of aeroelastic vehicles", J. Aircraft 25(6), 1988):
//!
//! `η = (Φ_rᵀ M Φ_r)⁻¹ Φ_rᵀ M x`, `x_e = x − Φ_r η`, so that `Φ_rᵀ M x_e = 0`,
//!
//! with `Φ_r` the rigid-body modes (any basis of them; they need not be mass-normalised or
//! mutually orthogonal). `x_e` is a combination of elastic modes only (they are M-orthogonal to
//! the rigid ones), and `x = x_e + Φ_r η` exactly. A grounded model (a seat rig) has no rigid-body
//! modes and its motion is all "elastic".
//!
//! # Memory
//! A [`MotionReplay`] keeps one frame of every node per display interval, capped at
//! [`MAX_REPLAY_VALUES`] numbers in all (the interval grows for a long record).

use faer::Mat;
use faer::linalg::solvers::Solve;

use super::SecondOrderSystem;
use super::linalg::mat_vec_add;
use super::state_space::{AnalysisError, StateModel};

/// Most numbers a [`MotionReplay`] holds (`frames × nodes × 6`): 12 MB of `f64`.
pub const MAX_REPLAY_VALUES: usize = 1_500_000;

/// `z`, `u` → nodal displacements, split into mean-axes deformation and rigid-body coordinates.
#[derive(Clone, Debug)]
pub struct NodeMotionMap {
    p0: Mat<f64>,
    q0: Mat<f64>,
    /// Offset of the base displacement states `x_b` in `z`.
    base_offset: usize,
    /// Per node: `T_k` (6 × n) and `B_k` (6 × n_b, empty without a base).
    nodes: Vec<(Mat<f64>, Mat<f64>)>,
    rigid: Option<RigidProjector>,
}

/// `η = G⁻¹ (M Φ_r)ᵀ x` with `G = Φ_rᵀ M Φ_r`.
#[derive(Clone, Debug)]
struct RigidProjector {
    /// `Φ_r`, n × r.
    phi: Mat<f64>,
    /// `M Φ_r`, n × r.
    m_phi: Mat<f64>,
    /// `G⁻¹`, r × r.
    g_inv: Mat<f64>,
    /// Nodal shapes of the columns of `Φ_r`: `[mode][node]`.
    node_shapes: Vec<Vec<[f64; 6]>>,
}

/// The motion of every node at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionFrame {
    /// Per node of `sys.nodes`: `[ux, uy, uz, rx, ry, rz]` (m, rad) relative to the mean axes
    /// (the whole motion when the map has no rigid-body modes).
    pub elastic: Vec<[f64; 6]>,
    /// Rigid-body coordinates `η` (one per rigid-body mode given to the map).
    pub rigid: Vec<f64>,
}

impl NodeMotionMap {
    /// The map of `sys` for the state model `model` (of the same `sys`), with the rigid-body
    /// modes `rigid_shapes` (each of length `n`, in `sys`' coordinates; empty for a grounded
    /// model or to keep the whole motion together).
    pub fn new(
        sys: &SecondOrderSystem,
        model: &StateModel,
        rigid_shapes: &[Vec<f64>],
    ) -> Result<Self, AnalysisError> {
        let n = sys.mass.nrows();
        let nb = model.layout.n_base;
        let nodes = sys
            .nodes
            .iter()
            .enumerate()
            .map(|(k, node)| {
                let from_base = sys
                    .base
                    .as_ref()
                    .and_then(|b| b.node_from_base.get(k))
                    .filter(|m| m.nrows() == 6 && m.ncols() == nb)
                    .cloned()
                    .unwrap_or_else(|| Mat::zeros(6, nb));
                (node.from_coords.clone(), from_base)
            })
            .collect();
        let rigid = if rigid_shapes.is_empty() {
            None
        } else {
            Some(RigidProjector::new(sys, rigid_shapes)?)
        };
        if model.p0.nrows() != n {
            return Err(AnalysisError::InvalidArgument(format!(
                "the state model has {} coordinates, the system {n}",
                model.p0.nrows()
            )));
        }
        Ok(Self {
            p0: model.p0.clone(),
            q0: model.q0.clone(),
            base_offset: model.layout.n_structural(),
            nodes,
            rigid,
        })
    }

    /// Number of nodes (`sys.nodes`).
    pub fn n_nodes(&self) -> usize {
        self.nodes.len()
    }

    /// Number of rigid-body modes split off.
    pub fn n_rigid(&self) -> usize {
        self.rigid.as_ref().map_or(0, |r| r.phi.ncols())
    }

    /// Nodal shapes of the rigid-body modes given to [`Self::new`] (`[mode][node]`).
    pub fn rigid_node_shapes(&self) -> &[Vec<[f64; 6]>] {
        self.rigid.as_ref().map_or(&[], |r| &r.node_shapes)
    }

    /// Multiply-adds of one [`Self::frame`] (to size a chunk of work).
    pub fn cost(&self) -> usize {
        let (n, nz) = (self.p0.nrows(), self.p0.ncols());
        n * (nz + self.q0.ncols()) + self.nodes.len() * 6 * n + 2 * n * self.n_rigid()
    }

    /// The nodal motion at state `z` and input `u`.
    pub fn frame(&self, z: &[f64], u: &[f64]) -> MotionFrame {
        let n = self.p0.nrows();
        let mut x = vec![0.0; n];
        mat_vec_add(&self.p0, z, &mut x);
        mat_vec_add(&self.q0, u, &mut x);
        let rigid = match &self.rigid {
            Some(r) => r.split(&mut x),
            None => Vec::new(),
        };
        let nb = self.nodes.first().map_or(0, |(_, b)| b.ncols());
        let x_b = z
            .get(self.base_offset..self.base_offset + nb)
            .unwrap_or(&[]);
        let elastic = self
            .nodes
            .iter()
            .map(|(t, b)| {
                let mut d = [0.0; 6];
                mat_vec_add(t, &x, &mut d);
                if x_b.len() == b.ncols() {
                    mat_vec_add(b, x_b, &mut d);
                }
                d
            })
            .collect();
        MotionFrame { elastic, rigid }
    }
}

impl RigidProjector {
    fn new(sys: &SecondOrderSystem, shapes: &[Vec<f64>]) -> Result<Self, AnalysisError> {
        let n = sys.mass.nrows();
        if let Some(s) = shapes.iter().find(|s| s.len() != n) {
            return Err(AnalysisError::InvalidArgument(format!(
                "a rigid-body shape has {} entries, the system {n} coordinates",
                s.len()
            )));
        }
        let r = shapes.len();
        let phi = Mat::from_fn(n, r, |i, j| shapes[j][i]);
        let m_phi = &sys.mass * &phi;
        let g = phi.transpose() * &m_phi;
        let llt = g.llt(faer::Side::Lower).map_err(|_| {
            AnalysisError::InvalidArgument(
                "the rigid-body shapes are linearly dependent in the mass metric".into(),
            )
        })?;
        let g_inv = llt.solve(Mat::<f64>::identity(r, r));
        let node_shapes = shapes
            .iter()
            .map(|s| sys.nodes.iter().map(|node| node.displacement(s)).collect())
            .collect();
        Ok(Self {
            phi,
            m_phi,
            g_inv,
            node_shapes,
        })
    }

    /// Replaces `x` by `x_e = x − Φ_r η` and returns `η` (module docs).
    fn split(&self, x: &mut [f64]) -> Vec<f64> {
        let r = self.phi.ncols();
        let proj: Vec<f64> = (0..r)
            .map(|j| {
                let col = self.m_phi.col_as_slice(j);
                col.iter().zip(x.iter()).map(|(a, b)| a * b).sum()
            })
            .collect();
        let eta: Vec<f64> = (0..r)
            .map(|i| (0..r).map(|j| self.g_inv[(i, j)] * proj[j]).sum())
            .collect();
        for (j, e) in eta.iter().enumerate() {
            for (xi, p) in x.iter_mut().zip(self.phi.col_as_slice(j)) {
                *xi -= e * p;
            }
        }
        eta
    }
}

/// Frames of nodal motion at a fixed interval, for a replay.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionReplay {
    /// Time of frame 0, s.
    pub t0_s: f64,
    /// Interval between frames, s.
    pub frame_dt_s: f64,
    /// The frames (`[frame]`).
    pub frames: Vec<MotionFrame>,
    /// Nodal shapes of the rigid-body modes (`[mode][node]`): the whole motion of node `k` in
    /// frame `i` is `frames[i].elastic[k] + Σ_r frames[i].rigid[r] · rigid_node_shapes[r][k]`.
    pub rigid_node_shapes: Vec<Vec<[f64; 6]>>,
}

impl MotionReplay {
    /// Time of frame `i`, s.
    pub fn time_s(&self, i: usize) -> f64 {
        self.t0_s + i as f64 * self.frame_dt_s
    }

    /// Time of the last frame, s.
    pub fn end_s(&self) -> f64 {
        self.time_s(self.frames.len().saturating_sub(1))
    }

    /// The nodal motion of frame `i` (clamped to the last), with or without the rigid-body part.
    pub fn displacements(&self, i: usize, with_rigid: bool) -> Vec<[f64; 6]> {
        let Some(f) = self.frames.get(i.min(self.frames.len().saturating_sub(1))) else {
            return Vec::new();
        };
        let mut d = f.elastic.clone();
        if with_rigid {
            for (eta, shape) in f.rigid.iter().zip(&self.rigid_node_shapes) {
                for (dk, sk) in d.iter_mut().zip(shape) {
                    for (a, b) in dk.iter_mut().zip(sk) {
                        *a += eta * b;
                    }
                }
            }
        }
        d
    }

    /// The motion at time `t_s`, linear between frames (clamped to the record).
    pub fn displacements_at(&self, t_s: f64, with_rigid: bool) -> Vec<[f64; 6]> {
        let s = ((t_s - self.t0_s) / self.frame_dt_s).max(0.0);
        let i = s.floor() as usize;
        let w = s - s.floor();
        let a = self.displacements(i, with_rigid);
        if w == 0.0 || i + 1 >= self.frames.len() {
            return a;
        }
        let b = self.displacements(i + 1, with_rigid);
        a.iter()
            .zip(&b)
            .map(|(p, q)| std::array::from_fn(|k| p[k] + w * (q[k] - p[k])))
            .collect()
    }

    /// Largest nodal translation over the record, m.
    pub fn max_translation_m(&self, with_rigid: bool) -> f64 {
        (0..self.frames.len())
            .flat_map(|i| self.displacements(i, with_rigid))
            .map(|d| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
            .fold(0.0, f64::max)
    }
}

/// Records a [`MotionReplay`] from a running simulation: every `stride`-th sample.
#[derive(Clone, Debug)]
pub struct MotionRecorder {
    map: NodeMotionMap,
    stride: usize,
    replay: MotionReplay,
}

impl MotionRecorder {
    /// A recorder for `n_samples` samples at `sample_rate_hz` from `t0_s`, about `frames_per_s`
    /// frames per second of record (fewer when [`MAX_REPLAY_VALUES`] would be exceeded).
    pub fn new(
        map: NodeMotionMap,
        (sample_rate_hz, t0_s, n_samples): (f64, f64, usize),
        frames_per_s: f64,
    ) -> Self {
        let per_frame = (map.n_nodes() * 6 + map.n_rigid()).max(1);
        let max_frames = (MAX_REPLAY_VALUES / per_frame).max(2);
        let by_rate = (sample_rate_hz / frames_per_s.max(1e-3)).round().max(1.0) as usize;
        let by_size = n_samples.div_ceil(max_frames - 1).max(1);
        let stride = by_rate.max(by_size);
        Self {
            replay: MotionReplay {
                t0_s,
                frame_dt_s: stride as f64 / sample_rate_hz,
                frames: Vec::with_capacity(n_samples / stride + 1),
                rigid_node_shapes: map.rigid_node_shapes().to_vec(),
            },
            map,
            stride,
        }
    }

    /// Multiply-adds of one frame.
    pub fn cost_per_frame(&self) -> usize {
        self.map.cost()
    }

    /// Samples between frames.
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// Takes sample `k` (state `z_k`, input `u_k`); keeps it when it falls on a frame.
    pub fn sample(&mut self, k: usize, z: &[f64], u: &[f64]) {
        if k.is_multiple_of(self.stride) {
            self.replay.frames.push(self.map.frame(z, u));
        }
    }

    /// The recorded frames.
    pub fn finish(self) -> MotionReplay {
        self.replay
    }
}
