//! wgpu rendering (feature `app`): the 3-D mode view drawn by our own pipelines.
//!
//! Layering: this module knows wgpu and the CPU-side geometry, never egui widgets; the app wires
//! it into egui through a paint callback (`crate::app::view`).
//!
//! - [`camera`]: orbit camera maths (projection, orbit, pan, zoom, presets, fit) — pure.
//! - [`colormap`]: the displacement colour map — pure.
//! - [`scene`]: render geometry from the scenario and the expansion of nodal shapes to vertices,
//!   the animation phase — pure.
//! - [`vehicle_view`]: the GPU pipelines (off-screen, depth-tested, MSAA with fallback, and the
//!   copy into egui's pass) and WGSL.
//! - [`offscreen`]: render to a texture and read it back (native tests, screenshots).

pub mod camera;
pub mod colormap;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
pub mod scene;
pub mod vehicle_view;
