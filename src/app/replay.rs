//! Replay of a simulated transient in the 3-D view: the frames of nodal motion that the
//! Transient tab's run recorded ([`crate::dynamics::node_motion::MotionReplay`]), played back in
//! time with a time slider, a speed factor and the choice of showing the rigid-body motion or
//! only the deformation about the mean axes.
//!
//! The viewer ([`super::view::ModeViewer`]) owns one [`ReplayState`] while a replay is loaded and
//! asks it each frame for the nodal motion to draw and the colour of each vertex.

use std::sync::Arc;

use eframe::egui;

use crate::dynamics::node_motion::MotionReplay;
use crate::model::VehicleSpec;
use crate::render::colormap::colormap;
use crate::render::scene::Scene;

/// A loaded replay and where it is.
pub struct ReplayState {
    data: Arc<MotionReplay>,
    /// What was simulated (the Transient tab's label).
    pub label: String,
    /// Replay time, s (within the record).
    pub t_s: f64,
    /// Screen seconds per second of record is `1 / speed`.
    speed: f32,
    /// Draw the rigid-body motion too (else only the deformation about the mean axes).
    pub with_rigid: bool,
    /// Largest nodal translation of the record, m: `[without, with]` the rigid-body part.
    max_m: [f64; 2],
    /// The scenario the frames were simulated on.
    spec: Arc<VehicleSpec>,
    /// This frame's nodal motion, m and rad (unscaled).
    pub current: Vec<[f64; 6]>,
}

impl ReplayState {
    /// A replay of `data`, simulated on `spec`, from its start. A free vehicle's replay starts
    /// without the rigid-body motion (it drifts under a net impulse and hides the deformation).
    pub fn new(data: Arc<MotionReplay>, label: String, spec: Arc<VehicleSpec>) -> Self {
        let max_m = [data.max_translation_m(false), data.max_translation_m(true)];
        Self {
            t_s: data.t0_s,
            speed: 1.0,
            with_rigid: data.rigid_node_shapes.is_empty(),
            max_m,
            spec,
            current: Vec::new(),
            label,
            data,
        }
    }

    /// Whether the frames belong to the scenario `spec` (the one simulated).
    pub fn fits(&self, spec: &VehicleSpec) -> bool {
        *self.spec == *spec
    }

    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.data.frames.len()
    }

    /// Largest nodal translation of the record as drawn, m.
    pub fn max_translation_m(&self) -> f64 {
        self.max_m[usize::from(self.with_rigid)]
    }

    /// Advances the replay time by `dt_s` of screen time (looping at the end).
    pub fn advance(&mut self, dt_s: f64) {
        let (t0, t1) = (self.data.t0_s, self.data.end_s());
        let span = t1 - t0;
        self.t_s += dt_s * f64::from(self.speed);
        if span <= 0.0 {
            self.t_s = t0;
        } else if self.t_s > t1 || self.t_s < t0 {
            self.t_s = t0 + (self.t_s - t0).rem_euclid(span);
        }
    }

    /// The nodal motion to draw at the replay time, scaled so that the record's largest
    /// translation is `amplitude × size_m`; keeps the unscaled motion in [`Self::current`].
    pub fn frame(&mut self, size_m: f32, amplitude: f32) -> Vec<[f64; 6]> {
        self.current = self.data.displacements_at(self.t_s, self.with_rigid);
        let max = self.max_translation_m();
        let scale = if max > 0.0 && max.is_finite() {
            f64::from(amplitude) * f64::from(size_m) / max
        } else {
            0.0
        };
        self.current.iter().map(|d| d.map(|v| v * scale)).collect()
    }

    /// Vertex colours: `|u|` over the record's largest translation.
    pub fn colors(&self, scene: &Scene) -> Vec<[f32; 3]> {
        let max = self.max_translation_m();
        scene
            .vertices
            .iter()
            .map(|v| {
                let a = f64::from(scene.vertex_displacement(v, &self.current).norm());
                colormap(if max > 0.0 { (a / max) as f32 } else { 0.0 })
            })
            .collect()
    }

    /// Time slider, speed and the rigid-body switch.
    pub fn controls_ui(&mut self, ui: &mut egui::Ui) {
        let (t0, t1) = (self.data.t0_s, self.data.end_s());
        ui.add(
            egui::Slider::new(&mut self.t_s, t0..=t1.max(t0))
                .text("t")
                .suffix(" s")
                .fixed_decimals(2),
        )
        .on_hover_text(format!(
            "{}: {} frames, one per {:.0} ms of record",
            self.label,
            self.n_frames(),
            self.data.frame_dt_s * 1e3
        ));
        ui.add(
            egui::Slider::new(&mut self.speed, 0.05..=2.0)
                .logarithmic(true)
                .text("× real time"),
        );
        if !self.data.rigid_node_shapes.is_empty() {
            ui.checkbox(&mut self.with_rigid, "rigid-body motion")
                .on_hover_text(
                    "off: the deformation about the mean axes (the body frame in which the \
                     deformation carries no momentum); on: the whole motion, with the drift \
                     of the free vehicle",
                );
        }
    }

    /// The legend's text.
    pub fn legend(&self) -> String {
        format!(
            "replay of {} at t = {:.2} s of {:.2}–{:.2} s ({}), |u|",
            self.label,
            self.t_s,
            self.data.t0_s,
            self.data.end_s(),
            if self.with_rigid {
                "whole motion"
            } else {
                "about the mean axes"
            }
        )
    }
}
