//! Colour map of displacement magnitude: the FE-post-processor ramp blue → cyan → green → yellow →
//! red, which engineers read without a legend, with every stop bright enough to stand out on a dark
//! and on a light background. Colours are sRGB-encoded (as egui's), 0…1.

/// Stops at `t = 0, 0.25, 0.5, 0.75, 1`.
const STOPS: [[f32; 3]; 5] = [
    [0.15, 0.30, 0.95],
    [0.10, 0.80, 0.90],
    [0.20, 0.80, 0.25],
    [0.98, 0.82, 0.12],
    [0.90, 0.12, 0.10],
];

/// The colour for `t` in 0…1 (clamped; NaN → 0), piecewise linear between the stops.
pub fn colormap(t: f32) -> [f32; 3] {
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

/// The same colour as 8-bit sRGB.
pub fn colormap_u8(t: f32) -> [u8; 3] {
    colormap(t).map(|c| (c * 255.0).round().clamp(0.0, 255.0) as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Endpoints are the first and last stop; out-of-range and NaN inputs clamp; the ramp is
    /// continuous (no jump larger than one step's share between neighbouring samples).
    #[test]
    fn colormap_endpoints_clamping_continuity() {
        let close = |a: [f32; 3], b: [f32; 3]| (0..3).all(|i| (a[i] - b[i]).abs() < 1e-6);
        assert!(close(colormap(0.0), STOPS[0]));
        assert!(close(colormap(1.0), STOPS[4]));
        assert_eq!(colormap(-1.0), colormap(0.0));
        assert_eq!(colormap(2.0), colormap(1.0));
        assert_eq!(colormap(f32::NAN), colormap(0.0));
        let mut prev = colormap(0.0);
        for k in 1..=1000 {
            let c = colormap(k as f32 / 1000.0);
            let jump = (0..3).map(|i| (c[i] - prev[i]).abs()).fold(0.0, f32::max);
            assert!(jump < 0.01, "jump {jump} at {k}");
            prev = c;
        }
    }
}
