//! Off-screen render of the mode-view pipeline on a software adapter (Mesa lavapipe), read back
//! and checked against where the geometry says it must be.
#![cfg(feature = "app")]

use uam_comfort::render::geometry::{cantilever_first_mode, ribbon};
use uam_comfort::render::offscreen::{headless_device, render_rgba};

/// A straight ribbon (phase 90°: zero deflection) from x = −0.8 to 0.8 and ±0.05 in NDC on a
/// square 200 × 200 target covers pixels 20…180 in x and 95…105 in y: the bounding box of
/// non-background pixels must be that rectangle to within one pixel (rasterisation rounding).
#[test]
fn offscreen_render_draws_where_the_geometry_says() {
    let (adapter, device, queue) = match headless_device() {
        Ok(d) => d,
        Err(e) => {
            // Without a Vulkan/GL driver there is nothing to test; `.ci/run` installs
            // mesa-vulkan-drivers and sets UAM_REQUIRE_GPU=1 so that CI fails instead.
            if std::env::var_os("UAM_REQUIRE_GPU").is_some() {
                panic!("UAM_REQUIRE_GPU is set but no adapter: {e}");
            }
            eprintln!("SKIPPED: no wgpu adapter ({e}); install mesa-vulkan-drivers");
            return;
        }
    };
    eprintln!("adapter: {:?}", adapter.get_info());
    let (w, h) = (200u32, 200u32);
    let vertices = ribbon(
        cantilever_first_mode,
        16,
        0.6,
        std::f32::consts::FRAC_PI_2,
        0.05,
    );
    let pixels = match render_rgba(&device, &queue, w, h, [0.0, 0.0, 0.0, 1.0], &vertices) {
        Ok(p) => p,
        Err(e) => panic!("render failed: {e}"),
    };
    assert_eq!(pixels.len(), (w * h * 4) as usize);
    let (mut x0, mut y0, mut x1, mut y1, mut count) = (u32::MAX, u32::MAX, 0, 0, 0usize);
    for y in 0..h {
        for x in 0..w {
            let i = ((y * w + x) * 4) as usize;
            if pixels[i..i + 3].iter().any(|&c| c > 10) {
                count += 1;
                x0 = x0.min(x);
                y0 = y0.min(y);
                x1 = x1.max(x);
                y1 = y1.max(y);
            }
        }
    }
    assert!(count > 0, "nothing was drawn");
    let near = |a: u32, b: u32| a.abs_diff(b) <= 1;
    assert!(
        near(x0, 20) && near(x1, 179) && near(y0, 95) && near(y1, 104),
        "bounding box x {x0}..{x1}, y {y0}..{y1}"
    );
    // 160 × 10 pixels, give or take the edges.
    assert!((1500..=1800).contains(&count), "{count} pixels drawn");
}
