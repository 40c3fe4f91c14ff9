//! uam-comfort: ride-comfort prediction for urban air mobility (UAM) vehicles.
//!
//! Layers, one direction only (see `docs/architecture.md`):
//! `model` (scenario types, validation) → `dynamics` (components, Craig-Bampton reduction,
//! assembly, state space, modes, frequency response) → `iso2631` (weightings, metrics, ratings)
//! → `analyses` (the paper's studies) → `app` (egui) and `render` (wgpu).
//!
//! Everything above `app` and `render` is the headless core: it depends on no UI, GPU or web
//! crate and builds with `--no-default-features`.

pub mod analyses;
pub mod dynamics;
pub mod import;
pub mod iso2631;
pub mod model;
pub mod presets;

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "app")]
pub mod render;
#[cfg(all(feature = "app", target_arch = "wasm32"))]
pub mod web;
