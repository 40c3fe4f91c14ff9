//! wgpu rendering (feature `app`).
