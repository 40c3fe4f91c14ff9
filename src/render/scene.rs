//! CPU-side scene of the 3-D mode view: render geometry derived from the scenario and the
//! assembled system, and the expansion of nodal shapes to render vertices. Pure (no GPU), so that
//! the mode-shape expansion is unit-tested.
//!
//! # Geometry (from the scenario, nothing hard-coded per vehicle)
//! - modal component (airframe): a stick model, tubes along the minimum spanning tree of its named
//!   nodes (an FE export gives nodes, not their connectivity; the tree is the shortest set of sticks
//!   that joins them);
//! - beam (wing): a tube through every node the assembly recovers (stations and interior FE nodes,
//!   ordered along the station polyline); point masses (engines) as nacelles, each with a propeller
//!   disc rim ⟂ x (the thrust axis in cruise) of radius 0.45 × the spacing of neighbouring engines;
//! - seat: the lumped network of [`crate::dynamics::occupant::seat_network`] — floor plate, seat
//!   pan, cushion, body parts as spheres (radius `0.03 m · (m/kg)^{1/3}`), every spring as a coil and
//!   every damper as a cylinder with a rod beside it;
//! - lumped components the same way; connections: rigid links as sticks, springs as coils.
//!
//! # Expansion
//! Every render vertex `p` hangs on one or two nodes `j` with weights `w_j` (Σ w = 1). With the
//! nodal motion `(u_j, θ_j)` (translation, small rotation), the vertex moves by
//! `u(p) = Σ_j w_j (u_j + θ_j × (p − x_j))`. A rigid-body motion `u_j = U + Θ × (x_j − c)`,
//! `θ_j = Θ` gives `u(p) = U + Θ × (p − c)` for every vertex: the drawing moves rigidly.
//!
//! # Animation
//! A complex nodal shape `ψ_j` (undamped mode: real; damped mode or operating deflection shape:
//! complex) is drawn at phase `φ` as `Re(ψ_j e^{iφ})`, scaled so that the largest nodal
//! translation amplitude is `amplitude × model size`.

use super::camera::Bounds;
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::occupant::seat_network;
use crate::model::components::{ElementSpec, LumpedSpec};
use crate::model::{ComponentSpec, ConnectionSpec, VehicleSpec};
use bytemuck::{Pod, Zeroable};
use nalgebra::{Point3, Vector3};
use num_complex::Complex64;
use std::collections::HashMap;

/// A complex 6-DOF nodal shape `[ux, uy, uz, rx, ry, rz]` (m, rad per unit modal coordinate).
pub type NodeShape = [Complex64; 6];

/// One vertex as the GPU draws it.
///
/// NOTE: keep in sync with `vehicle_view.wgsl` (`VertexInput`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct GpuVertex {
    /// Deformed position, m.
    pub position: [f32; 3],
    /// Unit normal of the undeformed surface.
    pub normal: [f32; 3],
    /// sRGB colour, 0…1.
    pub color: [f32; 3],
}

/// A render vertex of the undeformed model, attached to up to two nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshVertex {
    /// Undeformed position, m.
    pub base: Point3<f32>,
    /// Unit normal.
    pub normal: Vector3<f32>,
    /// Indices into [`Scene::nodes`].
    pub nodes: [u32; 2],
    /// Weights of the two nodes (sum 1).
    pub weights: [f32; 2],
}

/// A named node of the assembled system (same order as `SecondOrderSystem::nodes`).
#[derive(Clone, Debug, PartialEq)]
pub struct SceneNode {
    /// Component name.
    pub component: String,
    /// Node name.
    pub node: String,
    /// Undeformed position, m.
    pub position_m: [f64; 3],
}

impl SceneNode {
    /// `"component/node"`.
    pub fn path(&self) -> String {
        format!("{}/{}", self.component, self.node)
    }
}

/// The scene: nodes, triangles and bounds.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// Nodes in `sys.nodes` order.
    pub nodes: Vec<SceneNode>,
    /// Undeformed vertices.
    pub vertices: Vec<MeshVertex>,
    /// Triangle list into `vertices`.
    pub indices: Vec<u32>,
    /// Bounds of the undeformed vertices (`None` if empty).
    pub bounds: Option<Bounds>,
    /// Diagonal of the nodes' bounding box, m (≥ 0.1).
    pub size_m: f32,
    /// Findings while building (e.g. a connection naming an unknown node).
    pub notes: Vec<String>,
}

/// A position of the model (f64, m) as a render point (f32).
fn point(p: [f64; 3]) -> Point3<f32> {
    Point3::from(p).cast::<f32>()
}
/// `a / |a|`, or `a` itself when it is (nearly) zero.
fn unit(a: Vector3<f32>) -> Vector3<f32> {
    a.try_normalize(1e-12).unwrap_or(a)
}
/// A unit vector perpendicular to `a`.
fn perpendicular(a: Vector3<f32>) -> Vector3<f32> {
    let a = unit(a);
    let r = if a.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::z()
    };
    unit(a.cross(&r))
}

/// Which nodes a generated point hangs on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Attach {
    nodes: [u32; 2],
    weights: [f32; 2],
}

impl Attach {
    fn one(n: u32) -> Self {
        Self {
            nodes: [n, n],
            weights: [1.0, 0.0],
        }
    }
    fn lerp(a: u32, b: u32, t: f32) -> Self {
        Self {
            nodes: [a, b],
            weights: [1.0 - t, t],
        }
    }
}

/// Mesh under construction.
struct Builder {
    vertices: Vec<MeshVertex>,
    indices: Vec<u32>,
}

const TUBE_SIDES: usize = 10;

impl Builder {
    fn push(&mut self, base: Point3<f32>, normal: Vector3<f32>, at: Attach) -> u32 {
        let i = u32::try_from(self.vertices.len()).unwrap_or(u32::MAX);
        self.vertices.push(MeshVertex {
            base,
            normal,
            nodes: at.nodes,
            weights: at.weights,
        });
        i
    }

    /// A tube of `radius` through `points` (open ends; spheres cover the joints). `reference` is a
    /// direction never parallel to the tangent, for the ring frames (`None`: chosen per tube).
    fn tube(
        &mut self,
        points: &[(Point3<f32>, Attach)],
        radius: f32,
        reference: Option<Vector3<f32>>,
    ) {
        if points.len() < 2 {
            return;
        }
        let overall = points[points.len() - 1].0 - points[0].0;
        let reference = reference.unwrap_or_else(|| perpendicular(overall));
        let mut rings = Vec::with_capacity(points.len());
        for (k, (p, at)) in points.iter().enumerate() {
            let prev = points[k.saturating_sub(1)].0;
            let next = points[(k + 1).min(points.len() - 1)].0;
            let t = unit(next - prev);
            let mut n = t.cross(&reference);
            if n.norm() < 1e-6 {
                n = perpendicular(t);
            }
            let n = unit(n);
            let b = t.cross(&n);
            let first = self.vertices.len() as u32;
            for s in 0..TUBE_SIDES {
                let a = s as f32 / TUBE_SIDES as f32 * std::f32::consts::TAU;
                let dir = n * a.cos() + b * a.sin();
                self.push(p + dir * radius, dir, *at);
            }
            rings.push(first);
        }
        let sides = TUBE_SIDES as u32;
        for w in rings.windows(2) {
            let (r0, r1) = (w[0], w[1]);
            for s in 0..sides {
                let s1 = (s + 1) % sides;
                self.indices.extend_from_slice(&[
                    r0 + s,
                    r1 + s,
                    r1 + s1,
                    r0 + s,
                    r1 + s1,
                    r0 + s1,
                ]);
            }
        }
    }

    /// A straight tube from node `a` to node `b` (positions `pa`, `pb`, offset by `offset`).
    fn stick(&mut self, pa: Point3<f32>, pb: Point3<f32>, a: u32, b: u32, radius: f32) {
        let pts: Vec<_> = (0..=4)
            .map(|k| {
                let t = k as f32 / 4.0;
                (pa + (pb - pa) * t, Attach::lerp(a, b, t))
            })
            .collect();
        self.tube(&pts, radius, None);
    }

    /// An ellipsoid with semi-axes `radii` along x, y, z, centred at `c`.
    fn ellipsoid(&mut self, c: Point3<f32>, radii: Vector3<f32>, at: Attach) {
        const RINGS: usize = 8;
        const SEGS: usize = 14;
        let first = self.vertices.len() as u32;
        for i in 0..=RINGS {
            let th = i as f32 / RINGS as f32 * std::f32::consts::PI;
            for j in 0..SEGS {
                let ph = j as f32 / SEGS as f32 * std::f32::consts::TAU;
                let d = Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
                let p = c + radii.component_mul(&d);
                let n = unit(d.component_div(&radii));
                self.push(p, n, at);
            }
        }
        let segs = SEGS as u32;
        for i in 0..RINGS as u32 {
            for j in 0..segs {
                let j1 = (j + 1) % segs;
                let (a, b) = (first + i * segs, first + (i + 1) * segs);
                self.indices
                    .extend_from_slice(&[a + j, b + j, b + j1, a + j, b + j1, a + j1]);
            }
        }
    }

    /// An axis-aligned box centred at `c` with half extents `h`; its bottom face (−z) hangs on
    /// `bottom`, its top face on `top` (a cushion squeezed between two nodes).
    fn cuboid(&mut self, c: Point3<f32>, h: Vector3<f32>, bottom: Attach, top: Attach) {
        let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
            ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
            ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ];
        for (n, u, v) in faces {
            let (n, u, v) = (Vector3::from(n), Vector3::from(u), Vector3::from(v));
            let first = self.vertices.len() as u32;
            for (su, sv) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let p = c + h.component_mul(&(n + u * su + v * sv));
                let at = if p[2] < c[2] { bottom } else { top };
                self.push(p, n, at);
            }
            self.indices.extend_from_slice(&[
                first,
                first + 1,
                first + 2,
                first,
                first + 2,
                first + 3,
            ]);
        }
    }

    /// A coil spring from `pa` (node a) to `pb` (node b): `turns` turns of radius `coil_r`, wire
    /// radius `wire_r`, straight leads of 15 % at each end.
    #[allow(clippy::too_many_arguments)]
    fn coil(
        &mut self,
        pa: Point3<f32>,
        pb: Point3<f32>,
        a: u32,
        b: u32,
        coil_r: f32,
        wire_r: f32,
        turns: usize,
    ) {
        let axis = pb - pa;
        let len = axis.norm();
        if len < 1e-6 {
            return;
        }
        let ax = axis * (1.0 / len);
        let n = perpendicular(ax);
        let bn = ax.cross(&n);
        let steps = turns * 12;
        let mut pts = vec![(pa, Attach::lerp(a, b, 0.0))];
        for k in 0..=steps {
            let s = k as f32 / steps as f32;
            let t = 0.15 + 0.7 * s;
            let ang = s * turns as f32 * std::f32::consts::TAU;
            let r = if k == 0 || k == steps { 0.0 } else { coil_r };
            let p = pa + axis * t + (n * (r * ang.cos()) + bn * (r * ang.sin()));
            pts.push((p, Attach::lerp(a, b, t)));
        }
        pts.push((pb, Attach::lerp(a, b, 1.0)));
        self.tube(&pts, wire_r, Some(ax));
    }

    /// A damper from `pa` to `pb`: a cylinder on `a` over the first 55 %, a rod on `b` from 45 %.
    fn damper(&mut self, pa: Point3<f32>, pb: Point3<f32>, a: u32, b: u32, body_r: f32) {
        let d = pb - pa;
        if d.norm() < 1e-6 {
            return;
        }
        let at = |t: f32| pa + d * t;
        let body: Vec<_> = [0.0, 0.55]
            .iter()
            .map(|&t| (at(t), Attach::one(a)))
            .collect();
        self.tube(&body, body_r, None);
        let rod: Vec<_> = [0.45, 1.0]
            .iter()
            .map(|&t| (at(t), Attach::one(b)))
            .collect();
        self.tube(&rod, 0.35 * body_r, None);
    }

    /// A closed ring of tube (propeller disc rim) about `c`, normal `axis`, on node `n`.
    fn ring(&mut self, c: Point3<f32>, axis: Vector3<f32>, radius: f32, wire_r: f32, n: u32) {
        let u = perpendicular(axis);
        let v = unit(axis).cross(&u);
        let pts: Vec<_> = (0..=32)
            .map(|k| {
                let a = k as f32 / 32.0 * std::f32::consts::TAU;
                (
                    c + (u * (radius * a.cos()) + v * (radius * a.sin())),
                    Attach::one(n),
                )
            })
            .collect();
        self.tube(&pts, wire_r, Some(unit(axis)));
    }
}

/// Minimum spanning tree (Prim) of `points`: edges `(i, j)`.
fn spanning_tree(points: &[Point3<f32>]) -> Vec<(usize, usize)> {
    let n = points.len();
    if n < 2 {
        return Vec::new();
    }
    let mut in_tree = vec![false; n];
    let mut best = vec![(f32::INFINITY, 0usize); n];
    in_tree[0] = true;
    for j in 1..n {
        best[j] = (nalgebra::distance(&points[j], &points[0]), 0);
    }
    let mut edges = Vec::with_capacity(n - 1);
    for _ in 1..n {
        let mut pick = None;
        for j in 0..n {
            if !in_tree[j] && pick.is_none_or(|p: usize| best[j].0 < best[p].0) {
                pick = Some(j);
            }
        }
        let Some(j) = pick else { break };
        in_tree[j] = true;
        edges.push((best[j].1, j));
        for k in 0..n {
            let d = nalgebra::distance(&points[k], &points[j]);
            if !in_tree[k] && d < best[k].0 {
                best[k] = (d, j);
            }
        }
    }
    edges
}

/// Arc-length parameter of `p` projected on the polyline `stations`.
fn polyline_parameter(stations: &[Point3<f32>], p: Point3<f32>) -> f32 {
    let mut best = (f32::INFINITY, 0.0f32);
    let mut s0 = 0.0;
    for w in stations.windows(2) {
        let d = w[1] - w[0];
        let l2 = d.norm_squared().max(1e-12);
        let t = ((p - w[0]).dot(&d) / l2).clamp(0.0, 1.0);
        let q = w[0] + d * t;
        let dist = nalgebra::distance(&p, &q);
        if dist < best.0 {
            best = (dist, s0 + t * l2.sqrt());
        }
        s0 += l2.sqrt();
    }
    best.1
}

impl Scene {
    /// Builds the render geometry of `spec` as assembled into `sys`.
    pub fn build(sys: &SecondOrderSystem, spec: &VehicleSpec) -> Self {
        let nodes: Vec<SceneNode> = sys
            .nodes
            .iter()
            .map(|n| SceneNode {
                component: n.component.clone(),
                node: n.node.clone(),
                position_m: n.position_m,
            })
            .collect();
        let index: HashMap<(String, String), u32> = nodes
            .iter()
            .enumerate()
            .map(|(i, n)| ((n.component.clone(), n.node.clone()), i as u32))
            .collect();
        let lookup = |c: &str, n: &str| index.get(&(c.to_owned(), n.to_owned())).copied();
        let pos = |i: u32| point(nodes[i as usize].position_m);
        let node_bounds = Bounds::of(nodes.iter().map(|n| point(n.position_m)));
        let size_m = node_bounds
            .map(|b| 2.0 * b.radius())
            .unwrap_or(1.0)
            .max(0.1);
        let stick_r = 0.006 * size_m;
        let node_r = 0.011 * size_m;
        let mut notes = Vec::new();
        let mut b = Builder {
            vertices: Vec::new(),
            indices: Vec::new(),
        };

        for comp in &spec.components {
            let name = comp.name.as_str();
            let own: Vec<u32> = (0..nodes.len() as u32)
                .filter(|&i| nodes[i as usize].component == name)
                .collect();
            match &comp.model {
                ComponentSpec::Modal(_) | ComponentSpec::Superelement(_) => {
                    let pts: Vec<_> = own.iter().map(|&i| pos(i)).collect();
                    for (i, j) in spanning_tree(&pts) {
                        b.stick(pts[i], pts[j], own[i], own[j], stick_r);
                    }
                    for &i in &own {
                        b.ellipsoid(pos(i), Vector3::repeat(node_r), Attach::one(i));
                    }
                }
                ComponentSpec::Beam(beam) => {
                    let stations: Vec<_> =
                        beam.stations.iter().map(|s| point(s.position_m)).collect();
                    let mut chain: Vec<(f32, u32)> = own
                        .iter()
                        .map(|&i| (polyline_parameter(&stations, pos(i)), i))
                        .collect();
                    chain.sort_by(|a, b| a.0.total_cmp(&b.0));
                    for w in chain.windows(2) {
                        b.stick(pos(w[0].1), pos(w[1].1), w[0].1, w[1].1, 0.8 * stick_r);
                    }
                    for s in &beam.stations {
                        if let Some(i) = lookup(name, &s.name) {
                            b.ellipsoid(pos(i), Vector3::repeat(0.8 * node_r), Attach::one(i));
                        }
                    }
                    // Nacelles: the beam's point masses; their propeller discs are the rotors'.
                    for pm in &beam.point_masses {
                        if let Some(i) = lookup(name, &pm.node) {
                            let s = (pm.mass_kg.max(1.0) as f32 / 100.0).cbrt();
                            let c = pos(i) + point(pm.offset_m).coords;
                            let radii = Vector3::new(0.5 * s, 0.16 * s, 0.16 * s);
                            b.ellipsoid(c, radii, Attach::one(i));
                        }
                    }
                }
                ComponentSpec::Lumped(l) => lumped_geometry(&mut b, name, l, &lookup, &pos, node_r),
                ComponentSpec::Seat(s) => {
                    let l = seat_network(s);
                    lumped_geometry(&mut b, name, &l, &lookup, &pos, node_r);
                }
            }
        }

        rotor_geometry(&mut b, spec, &lookup, &pos, size_m, stick_r);

        for c in &spec.connections {
            let split = |r: &str| -> Option<u32> {
                let (c, n) = r.split_once('/')?;
                lookup(c, n)
            };
            match c {
                ConnectionSpec::Rigid { master, slave } => match (split(master), split(slave)) {
                    (Some(a), Some(s)) => {
                        if nalgebra::distance(&pos(a), &pos(s)) > 1e-4 {
                            b.stick(pos(a), pos(s), a, s, 0.5 * stick_r);
                        }
                    }
                    _ => notes.push(format!(
                        "rigid connection {master} -> {slave}: node not found"
                    )),
                },
                ConnectionSpec::Spring { a, b: bb, .. } => match (split(a), split(bb)) {
                    (Some(i), Some(j)) => {
                        let len = nalgebra::distance(&pos(i), &pos(j));
                        b.coil(
                            pos(i),
                            pos(j),
                            i,
                            j,
                            (0.15 * len).clamp(0.01, 0.05 * size_m),
                            0.2 * stick_r,
                            6,
                        );
                    }
                    _ => notes.push(format!("spring connection {a} — {bb}: node not found")),
                },
                ConnectionSpec::Base { .. } => {}
            }
        }

        let bounds = Bounds::of(b.vertices.iter().map(|v| v.base));
        Self {
            nodes,
            vertices: b.vertices,
            indices: b.indices,
            bounds,
            size_m,
            notes,
        }
    }

    /// Bounds of the nodes displaced by `node_disp` (m) — what fit-to-model must contain.
    pub fn node_positions(&self, node_disp: &[[f64; 6]]) -> Vec<Point3<f32>> {
        self.nodes
            .iter()
            .enumerate()
            .map(|(i, n)| {
                let d = node_disp.get(i).copied().unwrap_or([0.0; 6]);
                (Point3::from(n.position_m) + Vector3::new(d[0], d[1], d[2])).cast::<f32>()
            })
            .collect()
    }

    /// Displacement of vertex `v` for the nodal motion `node_disp` (m, rad):
    /// `Σ_j w_j (u_j + θ_j × (p − x_j))`.
    pub fn vertex_displacement(&self, v: &MeshVertex, node_disp: &[[f64; 6]]) -> Vector3<f32> {
        let mut out = Vector3::zeros();
        for k in 0..2 {
            let w = v.weights[k];
            if w == 0.0 {
                continue;
            }
            let j = v.nodes[k] as usize;
            let (Some(d), Some(n)) = (node_disp.get(j), self.nodes.get(j)) else {
                continue;
            };
            let r = v.base - point(n.position_m);
            let u = Vector3::new(d[0], d[1], d[2]).cast::<f32>();
            let th = Vector3::new(d[3], d[4], d[5]).cast::<f32>();
            out += (u + th.cross(&r)) * w;
        }
        out
    }

    /// Complex displacement amplitude `|u(p)|` of every vertex for nodal shapes `shapes` (same
    /// expansion as [`Self::vertex_displacement`], linear in the shape, so applied to the real and
    /// imaginary parts separately): `sqrt(|Re u|² + |Im u|²)`.
    pub fn vertex_amplitudes(&self, shapes: &[NodeShape]) -> Vec<f32> {
        let re: Vec<[f64; 6]> = shapes.iter().map(|s| s.map(|c| c.re)).collect();
        let im: Vec<[f64; 6]> = shapes.iter().map(|s| s.map(|c| c.im)).collect();
        self.vertices
            .iter()
            .map(|v| {
                let a = self.vertex_displacement(v, &re);
                let b = self.vertex_displacement(v, &im);
                (a.norm_squared() + b.norm_squared()).sqrt()
            })
            .collect()
    }

    /// The vertices to draw: base + `node_disp` expanded, with per-vertex colours.
    pub fn deformed_vertices(&self, node_disp: &[[f64; 6]], colors: &[[f32; 3]]) -> Vec<GpuVertex> {
        self.vertices
            .iter()
            .enumerate()
            .map(|(i, v)| GpuVertex {
                position: (v.base + self.vertex_displacement(v, node_disp)).into(),
                normal: v.normal.into(),
                color: colors.get(i).copied().unwrap_or([0.7, 0.7, 0.7]),
            })
            .collect()
    }
}

/// Every rotor of the scenario's operation: a hub and a propeller disc rim at its node, ⟂ its
/// thrust axis in the first flight condition (`(cos α, 0, sin α)`), of radius 0.45 × the smallest
/// spacing between rotors (at most 0.12 × the model size); ahead of a nacelle when its node
/// carries a beam point mass.
fn rotor_geometry(
    b: &mut Builder,
    spec: &VehicleSpec,
    lookup: &dyn Fn(&str, &str) -> Option<u32>,
    pos: &dyn Fn(u32) -> Point3<f32>,
    size_m: f32,
    stick_r: f32,
) {
    let op = spec.operation_or_default();
    let states = op.rotor_states(0);
    let hubs: Vec<(u32, Vector3<f32>, f32)> = op
        .rotors
        .iter()
        .enumerate()
        .filter_map(|(k, r)| {
            let (c, n) = r.node.split_once('/')?;
            let i = lookup(c, n)?;
            let alpha = states.get(k).map_or(0.0, |s| s.incidence_deg).to_radians() as f32;
            Some((
                i,
                Vector3::new(alpha.cos(), 0.0, alpha.sin()),
                nacelle_half_length(spec, c, n),
            ))
        })
        .collect();
    let mut spacing = f32::INFINITY;
    for (k, (i, _, _)) in hubs.iter().enumerate() {
        for (j, _, _) in hubs.iter().skip(k + 1) {
            let d = nalgebra::distance(&pos(*i), &pos(*j));
            if d > 1e-3 {
                spacing = spacing.min(d);
            }
        }
    }
    let prop_r = if spacing.is_finite() {
        (0.45 * spacing).min(0.12 * size_m)
    } else {
        0.06 * size_m
    };
    for (i, axis, half) in hubs {
        let c = pos(i) + axis * (half + 0.05);
        b.ellipsoid(c, Vector3::repeat(0.6 * stick_r * 3.0), Attach::one(i));
        b.ring(c, axis, prop_r, 0.25 * stick_r, i);
    }
}

/// Half the length of the nacelle drawn for a beam point mass at `component/node` (0 if none).
fn nacelle_half_length(spec: &VehicleSpec, component: &str, node: &str) -> f32 {
    spec.component(component)
        .and_then(ComponentSpec::as_beam)
        .and_then(|beam| beam.point_masses.iter().find(|p| p.node == node))
        .map_or(0.0, |pm| 0.5 * (pm.mass_kg.max(1.0) as f32 / 100.0).cbrt())
}

/// Geometry of a lumped network: spheres for masses (floor plate, seat pan and cushion for a
/// seat's named nodes), a coil (and a damper beside it when damped) per translational element,
/// sticks for rigid links.
fn lumped_geometry(
    b: &mut Builder,
    name: &str,
    l: &LumpedSpec,
    lookup: &dyn Fn(&str, &str) -> Option<u32>,
    pos: &dyn Fn(u32) -> Point3<f32>,
    node_r: f32,
) {
    for n in &l.nodes {
        let Some(i) = lookup(name, &n.name) else {
            continue;
        };
        let p = pos(i);
        match n.name.as_str() {
            "floor" => b.cuboid(
                p,
                Vector3::new(0.28, 0.28, 0.012),
                Attach::one(i),
                Attach::one(i),
            ),
            "seat" => b.cuboid(
                p + Vector3::new(0.0, 0.0, -0.03),
                Vector3::new(0.23, 0.23, 0.02),
                Attach::one(i),
                Attach::one(i),
            ),
            "seat_pad" => {
                // The cushion, squeezed between the seat pan (bottom face) and the pad (top).
                let seat = lookup(name, "seat");
                let bottom = seat.map(Attach::one).unwrap_or(Attach::one(i));
                let z0 = seat.map(|s| pos(s)[2] - 0.01).unwrap_or(p[2] - 0.04);
                let c = Point3::new(p[0], p[1], 0.5 * (z0 + p[2]));
                b.cuboid(
                    c,
                    Vector3::new(0.21, 0.21, 0.5 * (p[2] - z0).max(0.01)),
                    bottom,
                    Attach::one(i),
                );
            }
            _ if n.mass_kg > 0.0 => {
                let r = 0.03 * (n.mass_kg as f32).cbrt();
                b.ellipsoid(p, Vector3::repeat(r), Attach::one(i));
            }
            _ => b.ellipsoid(p, Vector3::repeat(0.4 * node_r), Attach::one(i)),
        }
    }
    let mut side = 0usize;
    for e in &l.elements {
        match e {
            ElementSpec::Translational {
                a,
                b: Some(bn),
                damping_n_s_m,
                ..
            } => {
                let (Some(i), Some(j)) = (lookup(name, a), lookup(name, bn)) else {
                    continue;
                };
                let (pa, pb) = (pos(i), pos(j));
                let axis = pb - pa;
                if axis.norm() < 1e-4 {
                    continue;
                }
                // Beside the body column, alternating sides so that parallel elements stay apart.
                let lateral = if unit(axis).x.abs() < 0.9 {
                    Vector3::x()
                } else {
                    Vector3::y()
                };
                let sign = if side.is_multiple_of(2) { 1.0 } else { -1.0 };
                let dist = 0.16 + 0.05 * (side / 2) as f32;
                side += 1;
                let o = lateral * (sign * dist);
                let len = axis.norm();
                let coil_r = (0.25 * len).clamp(0.008, 0.025);
                b.coil(pa + o, pb + o, i, j, coil_r, 0.003, 5);
                if *damping_n_s_m > 0.0 {
                    let o2 = lateral * (sign * (dist + 0.03));
                    b.damper(pa + o2, pb + o2, i, j, 0.008);
                }
            }
            ElementSpec::Rigid { master, slave } => {
                if let (Some(i), Some(j)) = (lookup(name, master), lookup(name, slave))
                    && nalgebra::distance(&pos(i), &pos(j)) > 1e-4
                {
                    b.stick(pos(i), pos(j), i, j, 0.3 * node_r);
                }
            }
            _ => {}
        }
    }
}

/// `Re(ψ e^{iφ})` of every node: the nodal motion at phase `phase_rad`, times `scale`.
pub fn displacement_at_phase(shapes: &[NodeShape], phase_rad: f64, scale: f64) -> Vec<[f64; 6]> {
    let e = Complex64::from_polar(1.0, phase_rad);
    shapes
        .iter()
        .map(|s| s.map(|c| scale * (c * e).re))
        .collect()
}

/// Largest nodal translation amplitude `max_j sqrt(Σ_{c<3} |ψ_jc|²)`.
pub fn max_translation_amplitude(shapes: &[NodeShape]) -> f64 {
    shapes
        .iter()
        .map(|s| (s[0].norm_sqr() + s[1].norm_sqr() + s[2].norm_sqr()).sqrt())
        .fold(0.0, f64::max)
}

/// The scale that draws the largest nodal translation at `amplitude × size_m` (0 if the shape has
/// no translation).
pub fn display_scale(shapes: &[NodeShape], size_m: f32, amplitude: f32) -> f64 {
    let m = max_translation_amplitude(shapes);
    if m > 0.0 && m.is_finite() {
        f64::from(amplitude) * f64::from(size_m) / m
    } else {
        0.0
    }
}

/// Real nodal shapes as complex (an undamped mode).
pub fn real_shapes(shapes: &[[f64; 6]]) -> Vec<NodeShape> {
    shapes
        .iter()
        .map(|s| s.map(|v| Complex64::new(v, 0.0)))
        .collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::dynamics::assembly::{assemble, rigid_body_coordinates};

    fn paper() -> (SecondOrderSystem, VehicleSpec) {
        let json = include_str!("../../assets/scenarios/paper-uam.json");
        let spec: VehicleSpec = serde_json::from_str(json).unwrap();
        let sys = assemble(&spec).unwrap().system;
        (sys, spec)
    }

    /// Nodal shapes of the unit rigid motion `col` (0..6: ux…rz about `point`), recovered through
    /// the assembly's own node recovery matrices — independent of the render geometry.
    fn rigid_shape(sys: &SecondOrderSystem, point: [f64; 3], col: usize) -> Vec<[f64; 6]> {
        let phi = rigid_body_coordinates(sys, point).unwrap();
        sys.nodes
            .iter()
            .map(|n| {
                let mut u = [0.0; 6];
                for (k, uk) in u.iter_mut().enumerate() {
                    *uk = (0..phi.nrows())
                        .map(|i| n.from_coords[(k, i)] * phi[(i, col)])
                        .sum();
                }
                u
            })
            .collect()
    }

    /// The paper vehicle yields geometry for every component: triangles index valid vertices,
    /// weights sum to 1, bounds contain every node, and the seat network's springs are drawn.
    #[test]
    fn paper_vehicle_geometry_is_complete() {
        let (sys, spec) = paper();
        let scene = Scene::build(&sys, &spec);
        assert_eq!(scene.nodes.len(), sys.nodes.len());
        assert!(scene.notes.is_empty(), "{:?}", scene.notes);
        assert!(scene.indices.len().is_multiple_of(3) && !scene.indices.is_empty());
        assert!(
            scene
                .indices
                .iter()
                .all(|&i| (i as usize) < scene.vertices.len())
        );
        for v in &scene.vertices {
            assert!((v.weights[0] + v.weights[1] - 1.0).abs() < 1e-6);
            assert!((v.normal.norm() - 1.0).abs() < 1e-3);
        }
        let b = scene.bounds.unwrap();
        for n in &scene.nodes {
            let p = point(n.position_m);
            assert!((0..3).all(|k| p[k] >= b.min[k] - 1e-4 && p[k] <= b.max[k] + 1e-4));
        }
        // Every component owns vertices.
        for c in ["airframe", "wing_left", "wing_right", "pilot"] {
            assert!(
                scene
                    .vertices
                    .iter()
                    .any(|v| scene.nodes[v.nodes[0] as usize].component == c),
                "{c} has no geometry"
            );
        }
        // The seat's springs connect nodes of different heights: some vertices hang on two
        // distinct pilot nodes.
        assert!(scene.vertices.iter().any(|v| {
            let (a, b) = (
                &scene.nodes[v.nodes[0] as usize],
                &scene.nodes[v.nodes[1] as usize],
            );
            a.component == "pilot"
                && b.component == "pilot"
                && a.node != b.node
                && v.weights[1] > 0.0
        }));
        eprintln!(
            "{} vertices, {} triangles",
            scene.vertices.len(),
            scene.indices.len() / 3
        );
    }

    /// A rigid-body translation (from the assembly's recovery) moves every vertex by the same
    /// vector; a rigid rotation Θ about c moves vertex p by Θ × (p − c) (small-angle rigid motion).
    #[test]
    fn rigid_body_motion_moves_the_drawing_rigidly() {
        let (sys, spec) = paper();
        let scene = Scene::build(&sys, &spec);
        let c = [-2.75, 0.0, 0.75];
        for col in 0..3 {
            let u = rigid_shape(&sys, c, col);
            for v in &scene.vertices {
                let d = scene.vertex_displacement(v, &u);
                for k in 0..3 {
                    let want = if k == col { 1.0 } else { 0.0 };
                    assert!((d[k] - want).abs() < 1e-4, "col {col}: {d:?}");
                }
            }
        }
        for col in 3..6 {
            let u = rigid_shape(&sys, c, col);
            let mut th = Vector3::<f32>::zeros();
            th[col - 3] = 1.0;
            for v in &scene.vertices {
                let want = th.cross(&(v.base - point(c)));
                let d = scene.vertex_displacement(v, &u);
                assert!(
                    (d - want).norm() < 1e-3 * (1.0 + want.norm()),
                    "{d:?} vs {want:?}"
                );
            }
        }
    }

    /// The displacement is linear in the amplitude: doubling the display amplitude doubles every
    /// vertex displacement (mode 9 of the paper vehicle, an elastic mode).
    #[test]
    fn amplitude_scaling_is_linear() {
        let (sys, spec) = paper();
        let scene = Scene::build(&sys, &spec);
        let modes = crate::dynamics::modes::modal_analysis(&sys, &Default::default()).unwrap();
        let shapes = real_shapes(&modes.modes[8].node_shapes);
        let s1 = display_scale(&shapes, scene.size_m, 0.05);
        let s2 = display_scale(&shapes, scene.size_m, 0.10);
        assert!((s2 / s1 - 2.0).abs() < 1e-12);
        let d1 = displacement_at_phase(&shapes, 0.3, s1);
        let d2 = displacement_at_phase(&shapes, 0.3, s2);
        let mut largest = 0.0f32;
        for v in &scene.vertices {
            let (a, b) = (
                scene.vertex_displacement(v, &d1),
                scene.vertex_displacement(v, &d2),
            );
            for k in 0..3 {
                assert!((b[k] - 2.0 * a[k]).abs() <= 1e-5 * (1.0 + b[k].abs()));
            }
            largest = largest.max(a.norm());
        }
        // The largest nodal translation at phase 0 equals amplitude × size (by construction of
        // the scale); vertices at phase 0.3 stay below it up to the rotation lever arms.
        let d0 = displacement_at_phase(&shapes, 0.0, s1);
        let max_node = d0
            .iter()
            .map(|d| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
            .fold(0.0, f64::max);
        assert!((max_node / (0.05 * f64::from(scene.size_m)) - 1.0).abs() < 1e-6);
        assert!(largest > 0.0);
    }

    /// Animation phase: the nodal motion at φ equals Re(ψ e^{iφ}) computed by hand as
    /// Re ψ cos φ − Im ψ sin φ; a real shape at φ = π/2 is at rest (zero), at φ = π reversed.
    #[test]
    fn animation_phase_is_the_real_part_of_the_rotating_shape() {
        let shapes = vec![[
            Complex64::new(1.0, 2.0),
            Complex64::new(-0.5, 0.25),
            Complex64::new(0.0, -1.0),
            Complex64::new(0.1, 0.0),
            Complex64::new(0.0, 0.3),
            Complex64::new(-0.2, -0.2),
        ]];
        for phi in [0.0, 0.4, 1.3, 2.9, -2.0] {
            let d = displacement_at_phase(&shapes, phi, 2.0);
            for k in 0..6 {
                let want = 2.0 * (shapes[0][k].re * phi.cos() - shapes[0][k].im * phi.sin());
                assert!((d[0][k] - want).abs() < 1e-12);
            }
        }
        let real = real_shapes(&[[1.0, -2.0, 3.0, 0.0, 0.0, 0.5]]);
        let quarter = displacement_at_phase(&real, std::f64::consts::FRAC_PI_2, 1.0);
        assert!(quarter[0].iter().all(|v| v.abs() < 1e-12));
        let half = displacement_at_phase(&real, std::f64::consts::PI, 1.0);
        assert!((half[0][1] - 2.0).abs() < 1e-12);
    }

    /// The colour amplitude of a vertex is the envelope of its motion over a cycle:
    /// max over φ of |u(p, φ)| ≤ amplitude, with equality for a real shape.
    #[test]
    fn vertex_amplitude_is_the_motion_envelope() {
        let (sys, spec) = paper();
        let scene = Scene::build(&sys, &spec);
        let modes = crate::dynamics::modes::modal_analysis(&sys, &Default::default()).unwrap();
        let shapes = real_shapes(&modes.modes[11].node_shapes);
        let amp = scene.vertex_amplitudes(&shapes);
        let d = displacement_at_phase(&shapes, 0.0, 1.0);
        for (v, a) in scene.vertices.iter().zip(&amp) {
            let u = scene.vertex_displacement(v, &d);
            assert!((u.norm() - a).abs() <= 1e-5 * (1.0 + a));
        }
    }

    /// The spanning tree of n points has n − 1 edges and joins every point.
    #[test]
    fn spanning_tree_joins_all_points() {
        let pts = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [5.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [5.0, 2.0, 1.0],
        ]
        .map(Point3::from);
        let e = spanning_tree(&pts);
        assert_eq!(e.len(), 4);
        let mut seen = [false; 5];
        seen[0] = true;
        for _ in 0..5 {
            for &(a, b) in &e {
                if seen[a] || seen[b] {
                    seen[a] = true;
                    seen[b] = true;
                }
            }
        }
        assert!(seen.iter().all(|&s| s));
    }
}
