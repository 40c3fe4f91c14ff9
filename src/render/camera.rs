//! Orbit camera for the 3-D mode view: pure maths, no GPU.
//!
//! The camera looks at `target` from `distance` along the direction given by `yaw_rad` (about the
//! vehicle's z axis, from +x) and `pitch_rad` (elevation above the x-y plane):
//! `eye = target + d (cos p cos y, cos p sin y, sin p)`, up = +z (vehicle frame: x forward, y left,
//! z up). `clip_from_world = clip_from_view · view_from_world` with a right-handed look-at view
//! (`Isometry3::look_at_rh`) and nalgebra's `Perspective3` remapped from OpenGL's depth −1…1 to
//! wgpu's 0…1 (near → 0).
//!
//! Matrices are nalgebra's column-major `Matrix4<f32>`; `Into<[[f32; 4]; 4]>` gives the columns,
//! as WGSL's `mat4x4<f32>` expects.

use nalgebra::{Isometry3, Matrix4, Perspective3, Point2, Point3, Vector3};

/// The remap of clip-space depth from OpenGL's −1…1 to wgpu's 0…1: `z' = (z + w) / 2`.
#[rustfmt::skip]
const DEPTH_ZERO_TO_ONE: Matrix4<f32> = Matrix4::new(
    1.0, 0.0, 0.0, 0.0,
    0.0, 1.0, 0.0, 0.0,
    0.0, 0.0, 0.5, 0.5,
    0.0, 0.0, 0.0, 1.0,
);

/// View presets of the toolbar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewPreset {
    /// From the right side (−y), nose to the right of the screen.
    Side,
    /// From above (+z), nose to the right, left wing up.
    Top,
    /// From ahead (+x), looking aft.
    Front,
    /// Isometric-like view from front-right-above.
    Iso,
}

impl ViewPreset {
    /// Every preset, in toolbar order.
    pub const ALL: [ViewPreset; 4] = [Self::Side, Self::Top, Self::Front, Self::Iso];

    /// Toolbar label.
    pub fn name(self) -> &'static str {
        match self {
            Self::Side => "side",
            Self::Top => "top",
            Self::Front => "front",
            Self::Iso => "iso",
        }
    }

    /// `(yaw, pitch)` in radians.
    pub fn angles_rad(self) -> (f32, f32) {
        use std::f32::consts::FRAC_PI_2;
        match self {
            Self::Side => (-FRAC_PI_2, 0.0),
            Self::Top => (-FRAC_PI_2, MAX_PITCH_RAD),
            Self::Front => (0.0, 0.0),
            Self::Iso => (-0.75, 0.5),
        }
    }
}

/// Pitch is clamped just short of ±90° so that the up vector (+z) never aligns with the view
/// direction.
pub const MAX_PITCH_RAD: f32 = 1.5698;

/// An orbit camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Point looked at, m.
    pub target: Point3<f32>,
    /// Distance from eye to target, m (> 0).
    pub distance_m: f32,
    /// Azimuth of the eye about +z, from +x, rad.
    pub yaw_rad: f32,
    /// Elevation of the eye, rad, clamped to ±[`MAX_PITCH_RAD`].
    pub pitch_rad: f32,
    /// Vertical field of view, rad.
    pub fov_y_rad: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        let (yaw_rad, pitch_rad) = ViewPreset::Iso.angles_rad();
        Self {
            target: Point3::origin(),
            distance_m: 10.0,
            yaw_rad,
            pitch_rad,
            fov_y_rad: 35f32.to_radians(),
        }
    }
}

/// Axis-aligned bounds, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Minimum corner.
    pub min: Point3<f32>,
    /// Maximum corner.
    pub max: Point3<f32>,
}

impl Bounds {
    /// Bounds of `points` (`None` if empty or not finite).
    pub fn of(points: impl IntoIterator<Item = Point3<f32>>) -> Option<Self> {
        let mut b: Option<Self> = None;
        for p in points {
            if !p.iter().all(|v| v.is_finite()) {
                return None;
            }
            b = Some(match b {
                None => Self { min: p, max: p },
                Some(b) => Self {
                    min: b.min.inf(&p),
                    max: b.max.sup(&p),
                },
            });
        }
        b
    }

    /// Centre, m.
    pub fn center(&self) -> Point3<f32> {
        nalgebra::center(&self.min, &self.max)
    }

    /// Radius of the enclosing sphere about the centre, m.
    pub fn radius(&self) -> f32 {
        0.5 * (self.max - self.min).norm()
    }

    /// The eight corners.
    pub fn corners(&self) -> [Point3<f32>; 8] {
        std::array::from_fn(|i| {
            let pick = |bit: usize, k: usize| {
                if i & bit == 0 {
                    self.min[k]
                } else {
                    self.max[k]
                }
            };
            Point3::new(pick(1, 0), pick(2, 1), pick(4, 2))
        })
    }
}

impl OrbitCamera {
    /// Unit vector from target to eye.
    pub fn back(&self) -> Vector3<f32> {
        let (sp, cp) = self.pitch_rad.sin_cos();
        let (sy, cy) = self.yaw_rad.sin_cos();
        Vector3::new(cp * cy, cp * sy, sp)
    }

    /// Eye position, m.
    pub fn eye(&self) -> Point3<f32> {
        self.target + self.back() * self.distance_m
    }

    /// Screen-right and screen-up unit vectors in the vehicle frame (the first two rows of the
    /// look-at rotation: right = normalize(forward × z), up = right × forward).
    pub fn right_up(&self) -> (Vector3<f32>, Vector3<f32>) {
        let forward = -self.back();
        let right = forward.cross(&Vector3::z());
        let right = right.try_normalize(0.0).unwrap_or(right);
        let up = right.cross(&forward);
        (right, up)
    }

    /// Near and far clip distances, m: generous around the target so that a fitted model is never
    /// clipped.
    pub fn near_far_m(&self) -> (f32, f32) {
        let d = self.distance_m.max(1e-3);
        (d * 0.02, d * 10.0)
    }

    /// Look-at view transformation (right-handed: the camera looks along −z of view space).
    pub fn view_from_world(&self) -> Isometry3<f32> {
        Isometry3::look_at_rh(&self.eye(), &self.target, &Vector3::z())
    }

    /// Perspective projection for `aspect = width / height`, depth 0 (near) … 1 (far).
    pub fn clip_from_view(&self, aspect: f32) -> Matrix4<f32> {
        let (n, f) = self.near_far_m();
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        DEPTH_ZERO_TO_ONE * Perspective3::new(aspect, self.fov_y_rad, n, f).to_homogeneous()
    }

    /// `clip_from_view · view_from_world`.
    pub fn clip_from_world(&self, aspect: f32) -> Matrix4<f32> {
        self.clip_from_view(aspect) * self.view_from_world().to_homogeneous()
    }

    /// Projects a world point to normalised device coordinates `(x, y, depth)` (x right, y up,
    /// −1…1 on screen, depth 0…1); `None` behind the eye.
    pub fn project_ndc(&self, p: &Point3<f32>, aspect: f32) -> Option<Point3<f32>> {
        let c = self.clip_from_world(aspect) * p.to_homogeneous();
        if c.w <= 1e-6 {
            return None;
        }
        Some(Point3::from(c.xyz() / c.w))
    }

    /// Projects to pixels of a `width × height` viewport (origin top-left, y down).
    pub fn project_px(&self, p: &Point3<f32>, width: f32, height: f32) -> Option<Point2<f32>> {
        let ndc = self.project_ndc(p, width / height.max(1e-3))?;
        Some(Point2::new(
            (ndc.x + 1.0) * 0.5 * width,
            (1.0 - ndc.y) * 0.5 * height,
        ))
    }

    /// Orbits by `(d_yaw, d_pitch)` radians about the target (distance unchanged).
    pub fn orbit(&mut self, d_yaw_rad: f32, d_pitch_rad: f32) {
        self.yaw_rad = (self.yaw_rad + d_yaw_rad).rem_euclid(std::f32::consts::TAU);
        self.pitch_rad = (self.pitch_rad + d_pitch_rad).clamp(-MAX_PITCH_RAD, MAX_PITCH_RAD);
    }

    /// Moves the target by a screen drag of `(dx, dy)` pixels in a viewport `height_px` tall, so
    /// that the point under the cursor at the target's depth follows the cursor.
    pub fn pan(&mut self, dx_px: f32, dy_px: f32, height_px: f32) {
        let m_per_px = 2.0 * self.distance_m * (0.5 * self.fov_y_rad).tan() / height_px.max(1.0);
        let (r, u) = self.right_up();
        self.target += (r * -dx_px + u * dy_px) * m_per_px;
    }

    /// Zooms by `factor` (> 1 moves closer), distance clamped to a sane range.
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance_m = (self.distance_m / factor).clamp(1e-3, 1e6);
        }
    }

    /// Applies a preset's angles (target and distance unchanged).
    pub fn set_preset(&mut self, preset: ViewPreset) {
        let (y, p) = preset.angles_rad();
        self.yaw_rad = y;
        self.pitch_rad = p;
    }

    /// Centres on `bounds` and sets the distance so that all eight corners of the box project
    /// inside the viewport with `margin` (1.1 = 10 % spare), keeping the view direction. For a
    /// corner at `(x, y, z)` in view axes relative to the target (z towards the eye) the
    /// pinhole condition `|x| / (d − z) ≤ tan(fov_x/2) / margin` (and the same in y) gives
    /// `d ≥ z + margin |x| / tan(fov_x/2)`; the distance is the largest such bound. Every point
    /// inside the box is then inside the view (the view frustum is convex).
    pub fn fit(&mut self, bounds: &Bounds, aspect: f32, margin: f32) {
        self.fit_points(bounds, &bounds.corners(), aspect, margin);
    }

    /// As [`Self::fit`], but the distance bound is taken over `points` (e.g. every vertex of the
    /// model) instead of the box corners: tighter for a stick model, whose box corners are
    /// empty space. The target is the centre of `bounds`.
    pub fn fit_points(
        &mut self,
        bounds: &Bounds,
        points: &[Point3<f32>],
        aspect: f32,
        margin: f32,
    ) {
        self.target = bounds.center();
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        let margin = margin.max(1.0);
        let ty = (0.5 * self.fov_y_rad).tan();
        let tx = ty * aspect;
        let (r, u) = self.right_up();
        let b = self.back();
        // Perspective makes the picture of a box-centred target lopsided: re-centre the target on
        // the projected extents twice, then take the distance bound (so it holds exactly).
        for pass in 0..3 {
            let mut d = 1e-3f32;
            let mut z_max = f32::MIN;
            for p in points {
                let q = p - self.target;
                let (x, y, z) = (q.dot(&r), q.dot(&u), q.dot(&b));
                d = d
                    .max(z + margin * x.abs() / tx)
                    .max(z + margin * y.abs() / ty);
                z_max = z_max.max(z);
            }
            // Keep the nearest point beyond the near plane (2 % of d): d − z_max ≥ 0.1 r.
            self.distance_m = d.max(z_max + 0.1 * bounds.radius().max(1e-3));
            if pass == 2 {
                break;
            }
            let (mut lo, mut hi) = ([f32::MAX; 2], [f32::MIN; 2]);
            for p in points {
                let q = p - self.target;
                let depth = (self.distance_m - q.dot(&b)).max(1e-6);
                let s = [q.dot(&r) / depth, q.dot(&u) / depth];
                for k in 0..2 {
                    lo[k] = lo[k].min(s[k]);
                    hi[k] = hi[k].max(s[k]);
                }
            }
            if lo[0] > hi[0] {
                break;
            }
            let (cx, cy) = (
                0.5 * (lo[0] + hi[0]) * self.distance_m,
                0.5 * (lo[1] + hi[1]) * self.distance_m,
            );
            self.target += r * cx + u * cy;
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// The target projects to the screen centre; a point one unit along screen-right at the
    /// target's depth projects to x = 1 / (d tan(fov/2) aspect) — the pinhole formula.
    #[test]
    fn projection_of_known_points() {
        let cam = OrbitCamera {
            target: Point3::new(1.0, 2.0, 3.0),
            distance_m: 8.0,
            yaw_rad: 0.3,
            pitch_rad: 0.2,
            fov_y_rad: 40f32.to_radians(),
        };
        let aspect = 1.6;
        let c = cam.project_ndc(&cam.target, aspect).unwrap();
        assert!(c[0].abs() < 1e-5 && c[1].abs() < 1e-5, "{c:?}");
        assert!(c[2] > 0.0 && c[2] < 1.0);
        let (r, u) = cam.right_up();
        let (p, q) = (cam.target + r, cam.target + u);
        let t = (0.5 * cam.fov_y_rad).tan();
        let pn = cam.project_ndc(&p, aspect).unwrap();
        let qn = cam.project_ndc(&q, aspect).unwrap();
        assert!((pn[0] - 1.0 / (8.0 * t * aspect)).abs() < 1e-5, "{pn:?}");
        assert!(pn[1].abs() < 1e-5);
        assert!((qn[1] - 1.0 / (8.0 * t)).abs() < 1e-5, "{qn:?}");
        // Nearer points have smaller depth; the eye itself is not projectable.
        let near = cam.project_ndc(&(cam.target + cam.back()), aspect);
        assert!(near.unwrap()[2] < c[2]);
        assert!(cam.project_ndc(&cam.eye(), aspect).is_none());
    }

    /// The projection against the pinhole formulas written out for wgpu (Foley et al., Computer
    /// Graphics, perspective projection with depth in 0…1): `x_c = t/aspect · x`, `y_c = t · y`,
    /// `z_c = f/(n − f) · z + n f/(n − f)`, `w_c = −z` with `t = 1/tan(fov/2)`; the near plane maps
    /// to depth 0 and the far plane to 1 (f32 round-off, 1e-6 relative).
    #[test]
    fn projection_matches_the_wgpu_pinhole_formulas() {
        let cam = OrbitCamera::default();
        let aspect = 1.7;
        let (n, f) = cam.near_far_m();
        let t = 1.0 / (0.5 * cam.fov_y_rad).tan();
        let m = cam.clip_from_view(aspect);
        #[rustfmt::skip]
        let want = Matrix4::new(
            t / aspect, 0.0, 0.0, 0.0,
            0.0, t, 0.0, 0.0,
            0.0, 0.0, f / (n - f), n * f / (n - f),
            0.0, 0.0, -1.0, 0.0,
        );
        assert!((m - want).amax() <= 1e-6 * want.amax(), "{m} vs {want}");
        for (z, depth) in [(-n, 0.0), (-f, 1.0)] {
            let c = m * nalgebra::Vector4::new(0.0, 0.0, z, 1.0);
            assert!((c.z / c.w - depth).abs() < 1e-5, "z {z}: {}", c.z / c.w);
        }
        // The view puts the eye at the origin and the target straight ahead at distance d.
        let v = cam.view_from_world();
        assert!((v * cam.eye()).coords.norm() < 1e-5);
        let ahead = v * cam.target;
        assert!(ahead.x.abs() < 1e-5 && ahead.y.abs() < 1e-5);
        assert!((ahead.z + cam.distance_m).abs() < 1e-5);
    }

    /// Presets put the nose (+x) where the docs say: right of centre in side and top views; in
    /// the side view +z is up on screen; in the top view the left wing (+y) is up.
    #[test]
    fn presets_orient_the_vehicle() {
        let mut cam = OrbitCamera::default();
        cam.set_preset(ViewPreset::Side);
        let nose = cam.project_ndc(&Point3::new(1.0, 0.0, 0.0), 1.0).unwrap();
        let up = cam.project_ndc(&Point3::new(0.0, 0.0, 1.0), 1.0).unwrap();
        assert!(nose[0] > 0.05 && nose[1].abs() < 1e-4 && up[1] > 0.05);
        cam.set_preset(ViewPreset::Top);
        let nose = cam.project_ndc(&Point3::new(1.0, 0.0, 0.0), 1.0).unwrap();
        let left = cam.project_ndc(&Point3::new(0.0, 1.0, 0.0), 1.0).unwrap();
        assert!(nose[0] > 0.05 && left[1] > 0.05, "{nose:?} {left:?}");
    }

    /// Orbiting keeps the eye on the sphere about the target; panning moves eye and target
    /// together; zoom scales the distance.
    #[test]
    fn orbit_keeps_the_distance_to_target() {
        let mut cam = OrbitCamera {
            target: Point3::new(-2.0, 0.5, 1.0),
            distance_m: 12.0,
            ..Default::default()
        };
        for (dy, dp) in [(0.3, 0.2), (-1.7, 0.9), (4.0, -3.0), (0.0, 5.0)] {
            cam.orbit(dy, dp);
            assert!((nalgebra::distance(&cam.eye(), &cam.target) - 12.0).abs() < 1e-4);
            assert!(cam.pitch_rad.abs() <= MAX_PITCH_RAD);
        }
        let (eye0, t0) = (cam.eye(), cam.target);
        cam.pan(30.0, -12.0, 400.0);
        let moved = cam.target - t0;
        let eye_moved = cam.eye() - eye0;
        assert!((moved - eye_moved).norm() < 1e-4 && moved.norm() > 0.0);
        // Pan moves the target perpendicular to the view direction.
        assert!(moved.dot(&cam.back()).abs() < 1e-4);
        cam.zoom(2.0);
        assert!((cam.distance_m - 6.0).abs() < 1e-5);
    }

    /// After `fit`, every corner of the bounds projects inside the viewport, for wide and tall
    /// viewports and every preset, and the bounds are not tiny on screen (the fit is tight).
    #[test]
    fn fit_to_model_bounds_contain_all_nodes() {
        let b =
            Bounds::of([[0.0, -5.9, 0.35], [-8.65, 5.9, 1.55], [-3.0, 0.0, 0.8]].map(Point3::from))
                .unwrap();
        for aspect in [0.5, 1.0, 2.5] {
            for preset in ViewPreset::ALL {
                let mut cam = OrbitCamera::default();
                cam.set_preset(preset);
                cam.fit(&b, aspect, 1.05);
                let mut extent = 0.0f32;
                for i in 0..8 {
                    let p = Point3::new(
                        if i & 1 == 0 { b.min[0] } else { b.max[0] },
                        if i & 2 == 0 { b.min[1] } else { b.max[1] },
                        if i & 4 == 0 { b.min[2] } else { b.max[2] },
                    );
                    let n = cam.project_ndc(&p, aspect).unwrap();
                    assert!(
                        n[0].abs() <= 1.0 && n[1].abs() <= 1.0 && (0.0..=1.0).contains(&n[2]),
                        "{preset:?} aspect {aspect}: {n:?}"
                    );
                    extent = extent.max(n[0].abs()).max(n[1].abs());
                }
                assert!(
                    extent > 0.9,
                    "{preset:?} {aspect}: fit too loose ({extent})"
                );
                // Fitting on the points themselves keeps them inside and is at least as tight.
                let pts = [
                    [0.0, 0.0, 0.6],
                    [-8.65, 0.0, 1.3],
                    [-2.75, 5.9, 1.3],
                    [-2.75, -5.9, 1.3],
                ]
                .map(Point3::from);
                let mut tight = cam;
                tight.fit_points(&b, &pts, aspect, 1.05);
                assert!(tight.distance_m <= cam.distance_m + 1e-4);
                for p in pts {
                    let n = tight.project_ndc(&p, aspect).unwrap();
                    assert!(
                        n[0].abs() <= 1.0 && n[1].abs() <= 1.0,
                        "{preset:?} {aspect}: {n:?}"
                    );
                }
            }
        }
    }
}
