//! The 3-D mode viewer: egui glue around the renderer (`crate::render`).
//!
//! [`ModeViewer`] is the one entry point: [`ModeViewer::set_model`] when the model changes (builds
//! the scene and the mode list; cheap enough, but not per frame), optionally
//! [`ModeViewer::set_operating_shape`] for a forced-response operating deflection shape, then
//! [`ModeViewer::ui`] every frame. [`install`] creates the GPU resources once per device.
//!
//! Per frame the CPU only re-expands the nodal motion at the current phase to vertex positions
//! (`render::scene`) and the GPU buffers are rewritten; nothing is re-solved.

use super::replay::ReplayState;
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::complex_modes::{complex_mode, operating_shape, pole_from};
use crate::dynamics::modes::ModalAnalysis;
use crate::dynamics::node_motion::MotionReplay;
use crate::model::VehicleSpec;
use crate::render::camera::{OrbitCamera, ViewPreset};
use crate::render::colormap::{colormap, colormap_u8};
use crate::render::scene::{
    GpuVertex, NodeShape, Scene, displacement_at_phase, display_scale, real_shapes,
};
use crate::render::vehicle_view::{FrameInput, MeshUniforms, VehicleRenderer, mesh_uniforms};
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use nalgebra::Point3;
use num_complex::Complex64;
use serde::Serialize;
use std::sync::Arc;

/// Source of scene revisions (shared by every viewer of the process).
static NEXT_REVISION: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// What the GPU set-up gave: sample count and any fallback taken.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GpuStatus {
    /// MSAA samples of the 3-D view (4, or 1 after a fallback).
    pub samples: u32,
    /// Fallbacks, shown in the view.
    pub notes: Vec<String>,
}

/// Builds the pipelines once and stores them in egui-wgpu's callback resources.
pub fn install(render_state: &egui_wgpu::RenderState) -> GpuStatus {
    let renderer = VehicleRenderer::new(
        &render_state.device,
        Some(&render_state.adapter),
        render_state.target_format,
        1,
    );
    let status = GpuStatus {
        samples: renderer.samples(),
        notes: renderer.notes().to_vec(),
    };
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
    status
}

/// Which shape is animated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    /// The undamped (real) mode shape.
    Undamped,
    /// The damped complex mode shape (parts move with their own phase).
    DampedComplex,
    /// The operating deflection shape given by [`ModeViewer::set_operating_shape`].
    Operating,
    /// The replay of a simulated transient given by [`ModeViewer::set_replay`].
    Replay,
}

impl ShapeKind {
    fn name(self) -> &'static str {
        match self {
            Self::Undamped => "undamped mode",
            Self::DampedComplex => "damped (complex) mode",
            Self::Operating => "operating deflection shape",
            Self::Replay => "transient replay",
        }
    }
}

/// One row of the mode list.
#[derive(Clone, Debug)]
struct ModeEntry {
    index: usize,
    frequency_hz: f64,
    damping_ratio: Option<f64>,
    damped_frequency_hz: Option<f64>,
    label: String,
    rigid: bool,
    coords_shape: Vec<f64>,
    node_shapes: Vec<NodeShape>,
    /// Computed on first use.
    damped: Option<Result<Vec<NodeShape>, String>>,
}

/// What the viewer publishes to the state hook.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeViewReport {
    /// Selected mode (0-based index of the modal analysis), if any.
    pub selected_mode: Option<usize>,
    /// Its undamped frequency, Hz.
    pub frequency_hz: Option<f64>,
    /// Its label.
    pub label: Option<String>,
    /// Which shape is animated.
    pub kind: ShapeKind,
    /// Animation phase, rad.
    pub phase_rad: f64,
    /// Whether the animation runs.
    pub playing: bool,
    /// Frequency of the operating shape shown, Hz (None unless `kind` is `operating`).
    pub operating_freq_hz: Option<f64>,
    /// Largest vertex amplitude of the shape shown, in the shape's units (m for an operating
    /// shape; mass-normalised units for a mode), 0 before the first frame.
    pub max_amplitude: f64,
    /// Render vertices and triangles of the scene.
    pub vertices: usize,
    /// Triangles.
    pub triangles: usize,
    /// MSAA samples (None: no GPU).
    pub samples: Option<u32>,
    /// Fallback notes.
    pub notes: Vec<String>,
    /// Node under the cursor / picked (`component/node`).
    pub picked_node: Option<String>,
    /// Frames the view has drawn.
    pub frames_drawn: u64,
    /// Status line (e.g. a damped shape that fell back to the undamped one); empty when fine.
    pub status: String,
    /// Time of the replay shown, s (None unless `kind` is `replay`).
    pub replay_time_s: Option<f64>,
    /// Frames of the loaded replay (None without one).
    pub replay_frames: Option<usize>,
    /// Whether the replay draws the rigid-body motion (None without a replay).
    pub replay_with_rigid: Option<bool>,
}

/// The 3-D mode viewer widget.
pub struct ModeViewer {
    sys: Option<SecondOrderSystem>,
    scene: Option<Arc<Scene>>,
    indices: Arc<Vec<u32>>,
    revision: u64,
    modes: Vec<ModeEntry>,
    operating: Option<(Vec<NodeShape>, f64)>,
    /// Loads of the built-in operating shape: the scenario's force/moment inputs, 1 N (N m) each,
    /// in phase (node index in `sys.nodes`, load).
    ods_loads: Vec<(usize, NodeShape)>,
    /// Frequency of the built-in operating shape, Hz.
    ods_freq_hz: f64,
    selected: Option<usize>,
    kind: ShapeKind,
    /// Largest nodal translation drawn, as a share of the model size.
    amplitude: f32,
    /// Animation speed, cycles per second of screen time.
    speed_hz: f32,
    playing: bool,
    phase_rad: f64,
    last_time_s: Option<f64>,
    camera: OrbitCamera,
    fit_pending: bool,
    auto_fit: bool,
    hovered: Option<usize>,
    picked: Option<usize>,
    colors: Vec<[f32; 3]>,
    color_key: Option<(u64, ShapeKind, Option<usize>, u64)>,
    shapes: Vec<NodeShape>,
    /// Largest vertex amplitude of the active shape, in shape units (m per unit for ODS).
    amp_max: f64,
    status: String,
    gpu: Option<GpuStatus>,
    rects: Vec<(String, egui::Rect)>,
    /// Projected node positions of the last frame.
    node_screen: Vec<Option<egui::Pos2>>,
    frames_drawn: u64,
    /// A transient's replay, while one is loaded.
    replay: Option<ReplayState>,
}

impl Default for ModeViewer {
    fn default() -> Self {
        Self::new()
    }
}

impl ModeViewer {
    /// An empty viewer (no model, no GPU status until [`Self::set_gpu_status`]).
    pub fn new() -> Self {
        Self {
            sys: None,
            scene: None,
            indices: Arc::new(Vec::new()),
            revision: 0,
            modes: Vec::new(),
            operating: None,
            ods_loads: Vec::new(),
            ods_freq_hz: 10.0,
            selected: None,
            kind: ShapeKind::Undamped,
            amplitude: 0.06,
            speed_hz: 0.5,
            playing: true,
            phase_rad: 0.0,
            last_time_s: None,
            camera: OrbitCamera::default(),
            fit_pending: true,
            auto_fit: true,
            hovered: None,
            picked: None,
            colors: Vec::new(),
            color_key: None,
            shapes: Vec::new(),
            amp_max: 0.0,
            status: String::new(),
            gpu: None,
            rects: Vec::new(),
            node_screen: Vec::new(),
            frames_drawn: 0,
            replay: None,
        }
    }

    /// Records what [`install`] returned (`None`: no wgpu render state, the view says so).
    pub fn set_gpu_status(&mut self, status: Option<GpuStatus>) {
        self.gpu = status;
    }

    /// Sets the model: builds the scene from `spec` as assembled into `sys` and the mode list
    /// from `modes` (computed for that `sys`). Selects the first elastic mode.
    pub fn set_model(
        &mut self,
        sys: &SecondOrderSystem,
        spec: &VehicleSpec,
        modes: &ModalAnalysis,
    ) {
        let scene = Scene::build(sys, spec);
        self.indices = Arc::new(scene.indices.clone());
        self.scene = Some(Arc::new(scene));
        self.sys = Some(sys.clone());
        // Unique across viewers: the renderer (one per device) re-uploads indices on a change.
        self.revision = NEXT_REVISION.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        self.modes = modes
            .modes
            .iter()
            .map(|m| ModeEntry {
                index: m.index,
                frequency_hz: m.frequency_hz,
                damping_ratio: m.damping_ratio,
                damped_frequency_hz: m.pole_natural_frequency_hz,
                label: m.label.clone(),
                rigid: m.rigid_body,
                coords_shape: m.shape.clone(),
                node_shapes: real_shapes(&m.node_shapes),
                damped: None,
            })
            .collect();
        self.selected = self
            .modes
            .iter()
            .position(|m| !m.rigid)
            .or(if self.modes.is_empty() { None } else { Some(0) });
        self.operating = None;
        self.ods_loads = spec
            .inputs
            .iter()
            .filter_map(|name| {
                let mut it = name.split('/');
                let (c, n, dof) = (it.next()?, it.next()?, it.next()?);
                let axis = ["fx", "fy", "fz", "mx", "my", "mz"]
                    .iter()
                    .position(|d| *d == dof)?;
                let k = sys
                    .nodes
                    .iter()
                    .position(|nd| nd.component == c && nd.node == n)?;
                let mut load = [Complex64::new(0.0, 0.0); 6];
                load[axis] = Complex64::new(1.0, 0.0);
                Some((k, load))
            })
            .collect();
        if self.kind == ShapeKind::Operating && self.ods_loads.is_empty() {
            self.kind = ShapeKind::Undamped;
        }
        if self.replay.as_ref().is_some_and(|r| !r.fits(spec)) {
            self.replay = None;
        }
        if self.kind == ShapeKind::Replay && self.replay.is_none() {
            self.kind = ShapeKind::Undamped;
        }
        self.picked = None;
        self.hovered = None;
        self.color_key = None;
        self.fit_pending = true;
    }

    /// Sets the operating deflection shape (complex nodal response per `sys.nodes` entry, m per
    /// unit load, at `freq_hz`) and shows it.
    pub fn set_operating_shape(&mut self, shape: Vec<[Complex64; 6]>, freq_hz: f64) {
        self.operating = Some((shape, freq_hz));
        self.kind = ShapeKind::Operating;
        self.color_key = None;
    }

    /// Shows the replay of a transient simulated on `spec`, the scenario of the viewer's current
    /// model (ignored, with a status line, when the frames do not fit the model's nodes), and
    /// plays it from its start. A later model of another scenario drops it.
    pub fn set_replay(&mut self, data: Arc<MotionReplay>, label: String, spec: Arc<VehicleSpec>) {
        let Some(sys) = self.sys.as_ref() else {
            return;
        };
        // The scene's nodes are `sys.nodes`, in order (`Scene::build`).
        let nodes = data.frames.first().map_or(0, |f| f.elastic.len());
        if nodes == 0 || nodes != sys.nodes.len() {
            self.status = "the replay belongs to another model: run the transient again".into();
            return;
        }
        self.replay = Some(ReplayState::new(data, label, spec));
        self.kind = ShapeKind::Replay;
        self.playing = true;
        self.color_key = None;
    }

    /// Chooses the animated shape; `Operating` needs [`Self::set_operating_shape`] or force inputs
    /// in the scenario (ignored otherwise), `Replay` a loaded replay (else the undamped mode
    /// shows: the replay was dropped with its model).
    pub fn set_shape_kind(&mut self, kind: ShapeKind) {
        match kind {
            ShapeKind::Operating if self.operating.is_none() && self.ods_loads.is_empty() => {}
            ShapeKind::Replay if self.replay.is_none() => self.kind = ShapeKind::Undamped,
            _ => self.kind = kind,
        }
    }

    /// Frequency of the built-in operating shape (forced response to the scenario's load
    /// inputs), Hz.
    pub fn set_operating_frequency(&mut self, freq_hz: f64) {
        if freq_hz.is_finite() && freq_hz > 0.0 {
            self.ods_freq_hz = freq_hz;
        }
    }

    /// The node last clicked in the 3-D view (`component/node`), if any.
    pub fn clicked_node(&self) -> Option<String> {
        let scene = self.scene.as_ref()?;
        scene.nodes.get(self.picked?).map(|n| n.path())
    }

    /// Selected mode (position in the modal analysis' list).
    pub fn selected_mode(&self) -> Option<usize> {
        self.selected
    }

    /// Selects a mode (keeps the mode table of the app in sync); out of range is ignored.
    pub fn select_mode(&mut self, index: usize) {
        if index < self.modes.len() {
            self.selected = Some(index);
            if matches!(self.kind, ShapeKind::Operating | ShapeKind::Replay) {
                self.kind = ShapeKind::Undamped;
            }
        }
    }

    /// Rectangles of the clickable parts (`mode_view`, `mode_row_<i>`, `view_<preset>`,
    /// `view_fit`), in egui points, from the last frame.
    pub fn widget_rects(&self) -> &[(String, egui::Rect)] {
        &self.rects
    }

    /// Where node `index` (of `sys.nodes`) was drawn in the last frame, in egui points (for
    /// tests and external overlays); `None` before the first frame or behind the eye.
    pub fn node_screen_pos(&self, index: usize) -> Option<egui::Pos2> {
        self.node_screen.get(index).copied().flatten()
    }

    /// The loaded replay while it is the shape shown.
    fn active_replay(&self) -> Option<&ReplayState> {
        self.replay
            .as_ref()
            .filter(|_| self.kind == ShapeKind::Replay)
    }

    /// [`Self::active_replay`], mutable.
    fn active_replay_mut(&mut self) -> Option<&mut ReplayState> {
        self.replay
            .as_mut()
            .filter(|_| self.kind == ShapeKind::Replay)
    }

    /// The state for the hook.
    pub fn report(&self) -> ModeViewReport {
        let m = self.selected.and_then(|i| self.modes.get(i));
        let scene = self.scene.as_deref();
        ModeViewReport {
            selected_mode: self.selected,
            frequency_hz: m.map(|m| m.frequency_hz),
            label: m.map(|m| m.label.clone()),
            kind: self.kind,
            phase_rad: self.phase_rad,
            playing: self.playing,
            operating_freq_hz: (self.kind == ShapeKind::Operating).then(|| {
                self.operating
                    .as_ref()
                    .map_or(self.ods_freq_hz, |(_, f)| *f)
            }),
            max_amplitude: self
                .active_replay()
                .map_or(self.amp_max, ReplayState::max_translation_m),
            vertices: scene.map_or(0, |s| s.vertices.len()),
            triangles: scene.map_or(0, |s| s.indices.len() / 3),
            samples: self.gpu.as_ref().map(|g| g.samples),
            notes: self
                .gpu
                .as_ref()
                .map(|g| g.notes.clone())
                .unwrap_or_default(),
            picked_node: self
                .picked
                .or(self.hovered)
                .and_then(|i| scene?.nodes.get(i))
                .map(|n| n.path()),
            frames_drawn: self.frames_drawn,
            status: self.status.clone(),
            replay_time_s: self.active_replay().map(|r| r.t_s),
            replay_frames: self.replay.as_ref().map(ReplayState::n_frames),
            replay_with_rigid: self.replay.as_ref().map(|r| r.with_rigid),
        }
    }

    /// Refreshes `shapes`, `colors` and `amp_max` when the shape choice changed.
    fn refresh_shape(&mut self) {
        let key = (
            self.revision,
            self.kind,
            self.selected,
            self.ods_freq_hz.to_bits(),
        );
        if self.color_key == Some(key) {
            return;
        }
        self.color_key = Some(key);
        self.status.clear();
        let Some(scene) = self.scene.clone() else {
            return;
        };
        let shapes = match self.kind {
            ShapeKind::Operating => match (&self.operating, self.sys.as_ref()) {
                (Some((s, _)), _) => s.clone(),
                (None, Some(sys)) => {
                    match operating_shape(sys, &self.ods_loads, self.ods_freq_hz) {
                        Ok(s) => s,
                        Err(e) => {
                            self.status = format!("operating shape unavailable: {e}");
                            Vec::new()
                        }
                    }
                }
                (None, None) => Vec::new(),
            },
            ShapeKind::Undamped => self
                .selected
                .and_then(|i| self.modes.get(i))
                .map(|m| m.node_shapes.clone())
                .unwrap_or_default(),
            ShapeKind::DampedComplex => self.damped_shapes(),
            ShapeKind::Replay => {
                // Colours per frame (`view_ui`); the scale is the replay's own.
                self.shapes = Vec::new();
                return;
            }
        };
        let amps = scene.vertex_amplitudes(&shapes);
        let max = amps.iter().copied().fold(0.0f32, f32::max);
        self.amp_max = f64::from(max);
        self.colors = amps
            .iter()
            .map(|&a| colormap(if max > 0.0 { a / max } else { 0.0 }))
            .collect();
        self.shapes = shapes;
    }

    /// The damped complex shape of the selected mode (computed once, cached); falls back to the
    /// undamped shape with a status line when there is no matched pole.
    fn damped_shapes(&mut self) -> Vec<NodeShape> {
        let Some(i) = self.selected else {
            return Vec::new();
        };
        let Some(sys) = self.sys.as_ref() else {
            return Vec::new();
        };
        let Some(m) = self.modes.get_mut(i) else {
            return Vec::new();
        };
        if m.damped.is_none() {
            m.damped = Some(match (m.rigid, m.damped_frequency_hz, m.damping_ratio) {
                (false, Some(f), Some(z)) => complex_mode(sys, pole_from(f, z), &m.coords_shape)
                    .map(|c| c.node_shapes)
                    .map_err(|e| e.to_string()),
                (true, _, _) => Err("rigid-body mode: no damped pole".to_owned()),
                _ => Err("no oscillatory pole matched (overdamped)".to_owned()),
            });
        }
        match &m.damped {
            Some(Ok(s)) => s.clone(),
            Some(Err(e)) => {
                self.status = format!("damped shape unavailable ({e}): showing the undamped shape");
                m.node_shapes.clone()
            }
            None => m.node_shapes.clone(),
        }
    }

    /// The viewer: controls, mode list and the 3-D view. Returns the 3-D view's response.
    pub fn ui(&mut self, ui: &mut egui::Ui) -> egui::Response {
        self.rects.clear();
        self.controls_ui(ui);
        self.legend_ui(ui);
        let avail = ui.available_size();
        let list_w = (avail.x * 0.3).clamp(170.0, 280.0);
        let mut response = None;
        ui.horizontal_top(|ui| {
            ui.allocate_ui_with_layout(
                egui::vec2(list_w, avail.y),
                egui::Layout::top_down(egui::Align::Min),
                |ui| self.mode_list_ui(ui),
            );
            response = Some(self.view_ui(ui));
        });
        match response {
            Some(r) => r,
            None => ui.response(),
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            egui::ComboBox::from_id_salt("mode_view_kind")
                .selected_text(self.kind.name())
                .show_ui(ui, |ui| {
                    ui.selectable_value(
                        &mut self.kind,
                        ShapeKind::Undamped,
                        ShapeKind::Undamped.name(),
                    );
                    ui.selectable_value(
                        &mut self.kind,
                        ShapeKind::DampedComplex,
                        ShapeKind::DampedComplex.name(),
                    );
                    let ods_available = self.operating.is_some() || !self.ods_loads.is_empty();
                    ui.add_enabled_ui(ods_available, |ui| {
                        ui.selectable_value(
                            &mut self.kind,
                            ShapeKind::Operating,
                            ShapeKind::Operating.name(),
                        )
                    });
                    ui.add_enabled_ui(self.replay.is_some(), |ui| {
                        ui.selectable_value(
                            &mut self.kind,
                            ShapeKind::Replay,
                            ShapeKind::Replay.name(),
                        )
                        .on_disabled_hover_text("run an event on the Transient tab, then Replay")
                    });
                });
            if self.kind == ShapeKind::Operating && self.operating.is_none() {
                ui.add(
                    egui::DragValue::new(&mut self.ods_freq_hz)
                        .speed(0.05)
                        .range(0.1..=200.0)
                        .suffix(" Hz"),
                )
                .on_hover_text(format!(
                    "forced response to the scenario's {} load inputs, 1 N (N m) each, in phase",
                    self.ods_loads.len()
                ));
            }
            ui.add(
                egui::Slider::new(&mut self.amplitude, 0.0..=0.25)
                    .text("amplitude")
                    .custom_formatter(|v, _| format!("{:.0} %", v * 100.0)),
            )
            .on_hover_text("largest nodal motion drawn, as a share of the model size");
            let replaying = self.kind == ShapeKind::Replay && self.replay.is_some();
            match self.active_replay_mut() {
                Some(r) => r.controls_ui(ui),
                None => {
                    ui.add(
                        egui::Slider::new(&mut self.speed_hz, 0.05..=2.0)
                            .logarithmic(true)
                            .text("speed")
                            .suffix(" cyc/s"),
                    );
                }
            }
            let play = if self.playing { "pause" } else { "play" };
            let r = ui.button(play);
            self.rects.push(("view_play".to_owned(), r.rect));
            if r.clicked() {
                self.playing = !self.playing;
            }
            if !self.playing && !replaying {
                ui.add(
                    egui::DragValue::new(&mut self.phase_rad)
                        .speed(0.05)
                        .range(-std::f64::consts::TAU..=std::f64::consts::TAU)
                        .prefix("φ = ")
                        .suffix(" rad"),
                );
            }
            ui.separator();
            for p in ViewPreset::ALL {
                let r = ui.button(p.name());
                if r.clicked() {
                    self.camera.set_preset(p);
                    self.fit_pending = true;
                }
                self.rects.push((format!("view_{}", p.name()), r.rect));
            }
            let r = ui.button("fit");
            if r.clicked() {
                self.fit_pending = true;
            }
            self.rects.push(("view_fit".to_owned(), r.rect));
        });
    }

    fn legend_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let what = match self.kind {
                ShapeKind::Replay => match &self.replay {
                    Some(r) => r.legend(),
                    None => String::new(),
                },
                ShapeKind::Operating => match &self.operating {
                    Some((_, f)) => format!("ODS at {f:.2} Hz, |u|"),
                    None => format!(
                        "ODS at {:.2} Hz (1 N per load input), |u|",
                        self.ods_freq_hz
                    ),
                },
                _ => "|u| / max".to_owned(),
            };
            ui.label(what);
            let (rect, _) = ui.allocate_exact_size(egui::vec2(140.0, 12.0), egui::Sense::hover());
            let n = 28;
            for k in 0..n {
                let t0 = k as f32 / n as f32;
                let x0 = rect.left() + t0 * rect.width();
                let x1 = rect.left() + (k + 1) as f32 / n as f32 * rect.width();
                let [r, g, b] = colormap_u8(t0 + 0.5 / n as f32);
                ui.painter().rect_filled(
                    egui::Rect::from_x_y_ranges(x0..=x1 + 0.5, rect.y_range()),
                    0.0,
                    egui::Color32::from_rgb(r, g, b),
                );
            }
            ui.painter().rect_stroke(
                rect,
                0.0,
                ui.visuals().widgets.noninteractive.bg_stroke,
                egui::StrokeKind::Outside,
            );
            let hi = match self.active_replay() {
                Some(r) => format!("{:.3} mm", r.max_translation_m() * 1e3),
                None if self.kind == ShapeKind::Operating => {
                    format!("{:.3} mm", self.amp_max * 1e3)
                }
                None => "1".to_owned(),
            };
            ui.label(format!("0 to {hi}"));
            if !self.status.is_empty() {
                ui.colored_label(ui.visuals().warn_fg_color, &self.status);
            }
        });
    }

    fn mode_list_ui(&mut self, ui: &mut egui::Ui) {
        ui.strong("Modes");
        egui::ScrollArea::vertical()
            .id_salt("mode_view_list")
            .auto_shrink([false, false])
            .show(ui, |ui| {
                for (i, m) in self.modes.iter().enumerate() {
                    let zeta = m
                        .damping_ratio
                        .map(|z| format!("ζ{:>5.1}%", z * 100.0))
                        .unwrap_or_else(|| "ζ    – ".to_owned());
                    let text = if m.rigid {
                        format!("{:>2}  rigid body", m.index + 1)
                    } else {
                        format!(
                            "{:>2} {:>6.2} Hz {zeta}  {}",
                            m.index + 1,
                            m.frequency_hz,
                            m.label
                        )
                    };
                    let selected = self.selected == Some(i) && self.kind != ShapeKind::Operating;
                    let mut rich = egui::RichText::new(text).monospace().size(11.0);
                    if m.rigid {
                        rich = rich.weak();
                    }
                    let r = ui
                        .add(
                            egui::Button::selectable(selected, rich)
                                .wrap_mode(egui::TextWrapMode::Truncate),
                        )
                        .on_hover_text(&m.label);
                    if r.clicked() {
                        self.selected = Some(i);
                        if matches!(self.kind, ShapeKind::Operating | ShapeKind::Replay) {
                            self.kind = ShapeKind::Undamped;
                        }
                    }
                    self.rects.push((format!("mode_row_{i}"), r.rect));
                }
            });
    }

    fn view_ui(&mut self, ui: &mut egui::Ui) -> egui::Response {
        let size = ui.available_size().max(egui::vec2(64.0, 64.0));
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
        self.rects.push(("mode_view".to_owned(), rect));
        let visuals = ui.visuals().clone();
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 4.0, visuals.extreme_bg_color);
        let message = |text: &str, color: egui::Color32| {
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                text,
                egui::FontId::proportional(14.0),
                color,
            );
        };
        let Some(gpu) = self.gpu.clone() else {
            message(
                "3-D view unavailable: no wgpu render state",
                visuals.warn_fg_color,
            );
            return response;
        };
        let Some(scene) = self.scene.clone() else {
            message("no model loaded", visuals.weak_text_color());
            return response;
        };
        self.refresh_shape();
        self.advance_phase(ui);
        let aspect = rect.width() / rect.height().max(1.0);
        self.camera_input(ui, &response, rect);
        self.fit_camera(&scene, aspect);

        // This frame's motion.
        let amplitude = self.amplitude;
        let replayed = self
            .active_replay_mut()
            .map(|r| (r.frame(scene.size_m, amplitude), r.colors(&scene)));
        let node_disp = match replayed {
            Some((d, colors)) => {
                self.colors = colors;
                d
            }
            None => {
                let scale = display_scale(&self.shapes, scene.size_m, self.amplitude);
                displacement_at_phase(&self.shapes, self.phase_rad, scale)
            }
        };
        let vertices: Vec<GpuVertex> = scene.deformed_vertices(&node_disp, &self.colors);
        let node_pos = scene.node_positions(&node_disp);
        self.pick_nodes(&response, rect, &node_pos);
        self.paint_mesh(ui, &painter, rect, vertices, aspect);

        // Overlays: axis triad, hovered/picked node, fallback notes.
        self.axis_triad(&painter, rect, &visuals);
        self.node_overlays(&painter, rect, &visuals, &scene, &node_pos);
        let mut notes = gpu.notes.clone();
        notes.extend(scene.notes.iter().cloned());
        if !notes.is_empty() {
            painter.text(
                rect.left_bottom() + egui::vec2(70.0, -8.0),
                egui::Align2::LEFT_BOTTOM,
                notes.join("\n"),
                egui::FontId::proportional(11.0),
                visuals.warn_fg_color,
            );
        }
        response.on_hover_text_at_pointer(
            "drag: orbit · right/middle or shift-drag: pan · scroll/pinch: zoom · double-click: fit · click a node: pick",
        )
    }

    /// Advances the animation phase by `2π f dt` while playing (dt capped at 0.25 s, so a pause
    /// of the page does not jump).
    fn advance_phase(&mut self, ui: &egui::Ui) {
        let now = ui.input(|i| i.time);
        if self.playing {
            let dt = self.last_time_s.map_or(0.0, |t| (now - t).clamp(0.0, 0.25));
            match self.active_replay_mut() {
                Some(r) => r.advance(dt),
                None => {
                    self.phase_rad = (self.phase_rad
                        + std::f64::consts::TAU * f64::from(self.speed_hz) * dt)
                        .rem_euclid(std::f64::consts::TAU);
                }
            }
            ui.ctx().request_repaint();
        }
        self.last_time_s = Some(now);
    }

    /// Orbit (drag), pan (right/middle or shift-drag), zoom (scroll, pinch) and fit on
    /// double-click; moving the camera stops the automatic fit.
    fn camera_input(&mut self, ui: &egui::Ui, response: &egui::Response, rect: egui::Rect) {
        let shift = ui.input(|i| i.modifiers.shift);
        let delta = response.drag_delta();
        if response.dragged() {
            // The user takes over the camera: stop re-fitting on resize.
            self.auto_fit = false;
        }
        if response.dragged_by(egui::PointerButton::Primary) && !shift {
            self.camera.orbit(-delta.x * 0.01, delta.y * 0.01);
        } else if response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
            || (response.dragged_by(egui::PointerButton::Primary) && shift)
        {
            self.camera.pan(delta.x, delta.y, rect.height());
        }
        if response.hovered() {
            let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            if scroll != 0.0 {
                self.camera.zoom((scroll * 0.003).exp());
                self.auto_fit = false;
            }
            if pinch != 1.0 {
                self.camera.zoom(pinch);
                self.auto_fit = false;
            }
        }
        if response.double_clicked() {
            self.fit_pending = true;
        }
        if self.fit_pending {
            self.auto_fit = true;
        }
    }

    /// Fits on request, and keeps fitting (e.g. while the panels settle or the window is
    /// resized) until the user moves the camera; leaves room for the animated motion.
    fn fit_camera(&mut self, scene: &Scene, aspect: f32) {
        if (self.fit_pending || self.auto_fit)
            && let Some(b) = scene.bounds
        {
            let pts: Vec<_> = scene.vertices.iter().map(|v| v.base).collect();
            self.camera
                .fit_points(&b, &pts, aspect, 1.05 + 2.0 * self.amplitude);
            self.fit_pending = false;
        }
    }

    /// Screen position of a world point in `rect`, `None` behind the eye.
    fn project(&self, rect: egui::Rect, p: &Point3<f32>) -> Option<egui::Pos2> {
        self.camera
            .project_px(p, rect.width(), rect.height())
            .map(|q| egui::pos2(rect.left() + q.x, rect.top() + q.y))
    }

    /// Picking: the nearest node within 12 points of the pointer is hovered; a click picks it.
    fn pick_nodes(
        &mut self,
        response: &egui::Response,
        rect: egui::Rect,
        node_pos: &[Point3<f32>],
    ) {
        self.node_screen = node_pos.iter().map(|p| self.project(rect, p)).collect();
        self.hovered = response.hover_pos().and_then(|hp| {
            self.node_screen
                .iter()
                .enumerate()
                .filter_map(|(i, q)| q.map(|q| (i, q.distance(hp))))
                .filter(|(_, d)| *d < 12.0)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| i)
        });
        if response.clicked() {
            self.picked = self.hovered;
        }
    }

    /// Queues the GPU draw of `vertices` in `rect` (physical pixels, the panel's background).
    fn paint_mesh(
        &mut self,
        ui: &egui::Ui,
        painter: &egui::Painter,
        rect: egui::Rect,
        vertices: Vec<GpuVertex>,
        aspect: f32,
    ) {
        let ppp = ui.ctx().pixels_per_point();
        let size_px = [
            (rect.width() * ppp).round().max(1.0) as u32,
            (rect.height() * ppp).round().max(1.0) as u32,
        ];
        let bg = ui.visuals().extreme_bg_color;
        painter.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            VehicleCallback {
                vertices,
                indices: self.indices.clone(),
                revision: self.revision,
                uniforms: mesh_uniforms(&self.camera, aspect),
                background: [
                    f64::from(bg.r()) / 255.0,
                    f64::from(bg.g()) / 255.0,
                    f64::from(bg.b()) / 255.0,
                    1.0,
                ],
                size_px,
            },
        ));
        self.frames_drawn += 1;
    }

    /// The x, y, z axes of the vehicle as seen by the camera, bottom left.
    fn axis_triad(&self, painter: &egui::Painter, rect: egui::Rect, visuals: &egui::Visuals) {
        let (r, u) = self.camera.right_up();
        let origin = egui::pos2(rect.left() + 34.0, rect.bottom() - 34.0);
        for (k, (name, color)) in [
            ("x", egui::Color32::from_rgb(220, 70, 60)),
            ("y", egui::Color32::from_rgb(70, 170, 70)),
            ("z", egui::Color32::from_rgb(70, 120, 230)),
        ]
        .into_iter()
        .enumerate()
        {
            let tip = origin + egui::vec2(r[k], -u[k]) * 24.0;
            painter.line_segment([origin, tip], egui::Stroke::new(2.0, color));
            painter.text(
                tip,
                egui::Align2::CENTER_CENTER,
                name,
                egui::FontId::proportional(12.0),
                visuals.text_color(),
            );
        }
    }

    /// Rings on the picked and hovered nodes, and the hovered (else picked) node's motion.
    fn node_overlays(
        &self,
        painter: &egui::Painter,
        rect: egui::Rect,
        visuals: &egui::Visuals,
        scene: &Scene,
        node_pos: &[Point3<f32>],
    ) {
        let highlight = visuals.selection.stroke.color;
        for (i, strong) in [(self.picked, true), (self.hovered, false)] {
            let Some(i) = i else { continue };
            if let Some(q) = node_pos.get(i).and_then(|p| self.project(rect, p)) {
                painter.circle_stroke(
                    q,
                    if strong { 7.0 } else { 5.0 },
                    egui::Stroke::new(2.0, highlight),
                );
            }
        }
        let info_node = self.hovered.or(self.picked);
        if let Some((i, node)) = info_node.and_then(|i| scene.nodes.get(i).map(|n| (i, n))) {
            let text = self.node_info(i, &node.path(), node.position_m);
            let galley =
                painter.layout_no_wrap(text, egui::FontId::monospace(12.0), visuals.text_color());
            let pos = rect.left_top() + egui::vec2(8.0, 8.0);
            painter.rect_filled(
                egui::Rect::from_min_size(pos, galley.size()).expand(4.0),
                3.0,
                visuals.window_fill.gamma_multiply(0.92),
            );
            painter.galley(pos, galley, visuals.text_color());
        }
    }

    /// "component/node" with its displacement amplitude and phase per axis (relative for a mode,
    /// mm for an operating shape).
    fn node_info(&self, i: usize, path: &str, pos: [f64; 3]) -> String {
        if let Some(r) = self.active_replay() {
            let d = r.current.get(i).copied().unwrap_or([0.0; 6]);
            return format!(
                "{path}  at ({:.2}, {:.2}, {:.2}) m, t = {:.2} s\nux {:>9.4} mm\nuy {:>9.4} mm\nuz {:>9.4} mm",
                pos[0],
                pos[1],
                pos[2],
                r.t_s,
                d[0] * 1e3,
                d[1] * 1e3,
                d[2] * 1e3
            );
        }
        let Some(s) = self.shapes.get(i) else {
            return path.to_owned();
        };
        let (unit, f) = match self.kind {
            ShapeKind::Operating => ("mm", 1e3),
            _ => {
                let m = crate::render::scene::max_translation_amplitude(&self.shapes);
                ("rel.", if m > 0.0 { 1.0 / m } else { 0.0 })
            }
        };
        let mut out = format!(
            "{path}  at ({:.2}, {:.2}, {:.2}) m\n",
            pos[0], pos[1], pos[2]
        );
        for (k, axis) in ["ux", "uy", "uz"].iter().enumerate() {
            out.push_str(&format!(
                "{axis} {:>8.4} {unit} phase {:>6.1}°\n",
                s[k].norm() * f,
                s[k].arg().to_degrees()
            ));
        }
        out.trim_end().to_owned()
    }
}

/// Paint callback: this frame's vertices, uniforms and target size.
struct VehicleCallback {
    vertices: Vec<GpuVertex>,
    indices: Arc<Vec<u32>>,
    revision: u64,
    uniforms: MeshUniforms,
    background: [f64; 4],
    size_px: [u32; 2],
}

impl egui_wgpu::CallbackTrait for VehicleCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        egui_encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(renderer) = resources.get_mut::<VehicleRenderer>() {
            renderer.render_offscreen(
                device,
                queue,
                egui_encoder,
                &FrameInput {
                    size_px: self.size_px,
                    uniforms: self.uniforms,
                    background: self.background,
                    vertices: &self.vertices,
                    indices: &self.indices,
                    index_revision: self.revision,
                },
            );
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = resources.get::<VehicleRenderer>() {
            renderer.paint_blit(render_pass);
        }
    }
}
