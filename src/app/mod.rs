//! The egui app (feature `app`).
