//! wgpu rendering (feature `app`): the central 3-D/2-D view drawn by our own pipelines.
//!
//! Layering: this module knows wgpu and the CPU-side geometry, never egui widgets; the app wires
//! it into egui through a paint callback (`crate::app::view`).
//!
//! - [`geometry`]: pure CPU geometry (vertices, colour map); unit-testable without a GPU.
//! - [`mode_view`]: the pipeline, its buffers and the draw call.
//! - [`offscreen`]: render to a texture and read it back (native tests, screenshots).

pub mod geometry;
pub mod mode_view;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
