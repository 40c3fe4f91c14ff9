//! The egui app (feature `app`): panels, plots and the wgpu view. Depends on the core, never the
//! reverse.
//!
//! Foundation slice: a side panel with one parameter (the evaluation frequency) and a weighting
//! picker, an `egui_plot` of the selected ISO 2631-1 weighting, and a central view drawn by our
//! own wgpu pipeline. The state is published as JSON through [`hook`] for the browser test.

pub mod hook;
pub mod view;

use crate::iso2631::Weighting;
use eframe::egui;
use hook::{AppStateReport, WidgetRect};

/// Frequencies shown on the weighting plot, Hz.
const PLOT_FREQ_RANGE_HZ: (f64, f64) = (0.1, 400.0);
/// Range of the evaluation-frequency slider, Hz.
const FREQ_SLIDER_RANGE_HZ: std::ops::RangeInclusive<f64> = 0.5..=80.0;

/// The application state.
pub struct UamComfortApp {
    /// Evaluation frequency, Hz (the panel's parameter).
    pub freq_hz: f64,
    /// Selected weighting.
    pub weighting: Weighting,
    /// Frames drawn so far.
    pub frame_count: u64,
    /// Which graphics backend eframe runs on ("webgpu", "webgl2", "vulkan", …), if known.
    pub backend: String,
    /// Whether our wgpu pipeline could be created (false: the view shows a message instead).
    pub view_ready: bool,
    /// Screen rectangles of the widgets the browser test clicks, in egui points.
    pub widget_rects: Vec<(String, WidgetRect)>,
    /// The 3-D mode viewer (the paper vehicle until the app loads scenarios).
    pub mode_viewer: view::ModeViewer,
}

impl UamComfortApp {
    /// Creates the app; builds the wgpu pipeline once when eframe runs on wgpu.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        let mut mode_viewer = view::ModeViewer::new();
        let (backend, view_ready) = match cc.wgpu_render_state.as_ref() {
            Some(rs) => {
                mode_viewer.set_gpu_status(Some(view::install(rs)));
                (backend_name(rs.adapter.get_info().backend), true)
            }
            None => ("none".to_owned(), false),
        };
        load_paper_vehicle(&mut mode_viewer);
        Self {
            freq_hz: 4.0,
            weighting: Weighting::Wk,
            frame_count: 0,
            backend,
            view_ready,
            widget_rects: Vec::new(),
            mode_viewer,
        }
    }

    /// `|W(f)|` of the selected weighting at the panel's frequency: the core value the hook
    /// publishes.
    pub fn weighting_magnitude(&self) -> f64 {
        self.weighting.magnitude(self.freq_hz)
    }

    /// The JSON-serialisable state for tests.
    pub fn report(&self, pixels_per_point: f32) -> AppStateReport {
        AppStateReport {
            ready: true,
            frame: self.frame_count,
            backend: self.backend.clone(),
            view_ready: self.view_ready,
            weighting: self.weighting.name().to_owned(),
            freq_hz: self.freq_hz,
            weighting_magnitude: self.weighting_magnitude(),
            pixels_per_point,
            widgets: self.widget_rects.iter().cloned().collect(),
            mode_viewer: Some(self.mode_viewer.report()),
        }
    }

    fn parameters_ui(&mut self, ui: &mut egui::Ui) {
        ui.heading("Parameters");
        ui.add_space(4.0);
        ui.label("Frequency weighting (ISO 2631-1)");
        ui.horizontal_wrapped(|ui| {
            for w in Weighting::ALL {
                let r = ui.selectable_value(&mut self.weighting, w, w.name());
                self.widget_rects
                    .push((format!("weighting_{}", w.name()), r.rect.into()));
            }
        });
        ui.add_space(8.0);
        let r = ui.add(
            egui::Slider::new(&mut self.freq_hz, FREQ_SLIDER_RANGE_HZ)
                .logarithmic(true)
                .suffix(" Hz")
                .text("frequency"),
        );
        self.widget_rects
            .push(("freq_slider".to_owned(), r.rect.into()));
        ui.add_space(8.0);
        let h = self.weighting.response(self.freq_hz);
        ui.label(format!(
            "|{}({:.3} Hz)| = {:.4}",
            self.weighting.name(),
            self.freq_hz,
            h.norm()
        ));
        ui.label(format!("phase = {:.1}°", h.arg().to_degrees()));
        ui.add_space(8.0);
        ui.small(format!("renderer: wgpu on {}", self.backend));
    }

    fn plot_ui(&self, ui: &mut egui::Ui) -> egui::Rect {
        use egui_plot::{Line, Plot, PlotPoints, Points};
        let (f0, f1) = PLOT_FREQ_RANGE_HZ;
        let n = 400;
        let curve: PlotPoints = (0..=n)
            .map(|i| {
                let lg = f0.log10() + (f1 / f0).log10() * i as f64 / n as f64;
                [lg, self.weighting.magnitude(10f64.powf(lg))]
            })
            .collect();
        let marker = Points::new(
            "evaluation frequency",
            vec![[self.freq_hz.log10(), self.weighting_magnitude()]],
        )
        .radius(5.0);
        Plot::new("weighting_plot")
            .height(ui.available_height() * 0.5)
            .x_axis_label("frequency, Hz (log scale)")
            .y_axis_label("|W|")
            .x_axis_formatter(|mark, _range| format_log_hz(mark.value))
            .label_formatter(|hover| {
                let p = match hover {
                    egui_plot::HoverPosition::NearDataPoint { position, .. } => position,
                    egui_plot::HoverPosition::Elsewhere { position } => position,
                };
                Some(format!("{:.3} Hz\n|W| = {:.4}", 10f64.powf(p.x), p.y))
            })
            .allow_scroll(false)
            .show(ui, |plot_ui| {
                plot_ui.line(Line::new(self.weighting.name(), curve));
                plot_ui.points(marker);
            })
            .response
            .rect
    }
}

/// Loads the paper's vehicle (`assets/scenarios/paper-uam.json`) into the viewer; a failure is
/// logged and leaves the viewer empty (it then says "no model loaded").
fn load_paper_vehicle(viewer: &mut view::ModeViewer) {
    let json = include_str!("../../assets/scenarios/paper-uam.json");
    let result = serde_json::from_str::<crate::model::VehicleSpec>(json)
        .map_err(|e| e.to_string())
        .and_then(|spec| {
            let asm = crate::dynamics::assembly::assemble(&spec).map_err(|e| e.to_string())?;
            let modes = crate::dynamics::modes::modal_analysis(&asm.system, &Default::default())
                .map_err(|e| e.to_string())?;
            viewer.set_model(&asm.system, &spec, &modes);
            Ok(())
        });
    if let Err(e) = result {
        log::error!("paper vehicle: {e}");
    }
}

/// Axis label for a log10-frequency grid mark: "0.1", "1", "10", "100" at decades.
fn format_log_hz(log10_hz: f64) -> String {
    let f = 10f64.powf(log10_hz);
    if (log10_hz - log10_hz.round()).abs() > 1e-6 {
        return String::new();
    }
    if f < 1.0 {
        format!("{f:.1}")
    } else {
        format!("{f:.0}")
    }
}

fn backend_name(backend: eframe::egui_wgpu::wgpu::Backend) -> String {
    use eframe::egui_wgpu::wgpu::Backend;
    match backend {
        Backend::BrowserWebGpu => "webgpu",
        Backend::Gl => {
            if cfg!(target_arch = "wasm32") {
                "webgl2"
            } else {
                "gl"
            }
        }
        Backend::Vulkan => "vulkan",
        Backend::Metal => "metal",
        Backend::Dx12 => "dx12",
        Backend::Noop => "noop",
    }
    .to_owned()
}

impl eframe::App for UamComfortApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.widget_rects.clear();
        egui::Panel::left("parameters")
            .resizable(true)
            .default_size(260.0)
            .show(ui, |ui| self.parameters_ui(ui));
        egui::CentralPanel::default().show(ui, |ui| {
            let plot_rect = self.plot_ui(ui);
            self.widget_rects
                .push(("plot".to_owned(), plot_rect.into()));
            ui.separator();
            self.mode_viewer.ui(ui);
            self.widget_rects.extend(
                self.mode_viewer
                    .widget_rects()
                    .iter()
                    .map(|(name, r)| (name.clone(), (*r).into())),
            );
        });
        self.frame_count += 1;
        hook::publish(&self.report(ui.ctx().pixels_per_point()));
    }
}
