//! CPU-side geometry for the mode view: vertices in normalised device coordinates, coloured by
//! displacement magnitude.

use bytemuck::{Pod, Zeroable};

/// One vertex: clip-space position (x, y in −1…1) and linear RGB colour.
///
/// NOTE: keep in sync with `mode_view.wgsl` (`VertexInput`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// Position in normalised device coordinates.
    pub position: [f32; 2],
    /// Linear RGB, 0…1.
    pub color: [f32; 3],
}

/// A perceptually ordered blue → cyan → yellow → red ramp for `t` in 0…1 (clamped).
pub fn colormap(t: f32) -> [f32; 3] {
    const STOPS: [[f32; 3]; 4] = [
        [0.10, 0.25, 0.85],
        [0.10, 0.80, 0.85],
        [0.95, 0.85, 0.15],
        [0.90, 0.15, 0.10],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f32;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f32;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [
        a[0] + f * (b[0] - a[0]),
        a[1] + f * (b[1] - a[1]),
        a[2] + f * (b[2] - a[2]),
    ]
}

/// First bending mode of a uniform clamped-free Euler-Bernoulli beam, `φ(ξ)` for `ξ = x/L` in
/// 0…1, normalised to `φ(1) = 1`:
/// `φ = cosh λξ − cos λξ − σ (sinh λξ − sin λξ)`, `σ = (cosh λ + cos λ)/(sinh λ + sin λ)`,
/// `λ = 1.87510`. A stand-in shape for the foundation view until the assembled modes drive it.
pub fn cantilever_first_mode(xi: f64) -> f64 {
    const LAMBDA: f64 = 1.875_104_068_711_961;
    let sigma = (LAMBDA.cosh() + LAMBDA.cos()) / (LAMBDA.sinh() + LAMBDA.sin());
    let phi = |s: f64| {
        let l = LAMBDA * s;
        l.cosh() - l.cos() - sigma * (l.sinh() - l.sin())
    };
    phi(xi) / phi(1.0)
}

/// A beam drawn as a ribbon of `segments` quads from x = −0.8 to 0.8 (NDC), deflected in y by
/// `amplitude · shape(ξ) · cos(phase_rad)`, half-thickness `half_width`; coloured by the local
/// deflection relative to `amplitude`. Returns a triangle list (6 vertices per segment).
pub fn ribbon(
    shape: impl Fn(f64) -> f64,
    segments: usize,
    amplitude: f32,
    phase_rad: f32,
    half_width: f32,
) -> Vec<Vertex> {
    let segments = segments.max(1);
    let (x0, x1) = (-0.8_f32, 0.8_f32);
    let scale = amplitude * phase_rad.cos();
    let point = |k: usize| {
        let xi = k as f64 / segments as f64;
        let s = shape(xi) as f32;
        let x = x0 + (x1 - x0) * xi as f32;
        let y = scale * s;
        let c = colormap(if amplitude > 0.0 {
            (y / amplitude).abs()
        } else {
            0.0
        });
        (x, y, c)
    };
    let mut out = Vec::with_capacity(segments * 6);
    for k in 0..segments {
        let (xa, ya, ca) = point(k);
        let (xb, yb, cb) = point(k + 1);
        let v = |x: f32, y: f32, c: [f32; 3]| Vertex {
            position: [x, y],
            color: c,
        };
        let (a_lo, a_hi) = (v(xa, ya - half_width, ca), v(xa, ya + half_width, ca));
        let (b_lo, b_hi) = (v(xb, yb - half_width, cb), v(xb, yb + half_width, cb));
        out.extend_from_slice(&[a_lo, b_lo, b_hi, a_lo, b_hi, a_hi]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The clamped root has zero deflection and zero slope; the tip is normalised to 1.
    #[test]
    fn cantilever_mode_boundary_conditions() {
        assert!(cantilever_first_mode(0.0).abs() < 1e-12);
        let slope = (cantilever_first_mode(1e-6) - cantilever_first_mode(0.0)) / 1e-6;
        assert!(slope.abs() < 1e-4, "root slope {slope}");
        assert!((cantilever_first_mode(1.0) - 1.0).abs() < 1e-12);
    }

    /// Six vertices per segment, spanning x = −0.8…0.8, deflection bounded by the amplitude.
    #[test]
    fn ribbon_spans_the_view_and_respects_amplitude() {
        let v = ribbon(cantilever_first_mode, 32, 0.5, 0.0, 0.02);
        assert_eq!(v.len(), 32 * 6);
        let xs = v.iter().map(|v| v.position[0]);
        let (lo, hi) = xs.fold((f32::MAX, f32::MIN), |(a, b), x| (a.min(x), b.max(x)));
        assert!((lo + 0.8).abs() < 1e-6 && (hi - 0.8).abs() < 1e-6);
        assert!(v.iter().all(|v| v.position[1].abs() <= 0.5 + 0.02 + 1e-6));
    }

    /// Colour map endpoints and clamping.
    #[test]
    fn colormap_clamps() {
        assert_eq!(colormap(-1.0), colormap(0.0));
        assert_eq!(colormap(2.0), colormap(1.0));
        assert_eq!(colormap(f32::NAN), colormap(0.0));
    }
}
