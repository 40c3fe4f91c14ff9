//! The central wgpu view, wired into egui through a paint callback.

use crate::render::geometry::{self, Vertex};
use crate::render::mode_view::{ModeViewRenderer, Uniforms};
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};

/// Builds the pipeline once and stores it in egui-wgpu's callback resources.
pub fn install(render_state: &egui_wgpu::RenderState) {
    let renderer = ModeViewRenderer::new(&render_state.device, render_state.target_format, 1);
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
}

/// Paint callback: this frame's vertices and viewport.
struct ModeViewCallback {
    vertices: Vec<Vertex>,
    uniforms: Uniforms,
}

impl egui_wgpu::CallbackTrait for ModeViewCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(renderer) = resources.get_mut::<ModeViewRenderer>() {
            renderer.prepare(device, queue, &self.vertices, &self.uniforms);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = resources.get::<ModeViewRenderer>() {
            renderer.paint(render_pass);
        }
    }
}

/// The animated view: a cantilever's first bending mode (stand-in until the assembled modes drive
/// it). Returns the rectangle it occupies.
pub fn mode_view_ui(ui: &mut egui::Ui, view_ready: bool, time_s: f64) -> egui::Rect {
    let size = ui.available_size();
    let (rect, _response) = ui.allocate_exact_size(size, egui::Sense::hover());
    let background = ui.visuals().extreme_bg_color;
    ui.painter().rect_filled(rect, 4.0, background);
    if !view_ready {
        ui.painter().text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "3-D view unavailable: no wgpu render state",
            egui::FontId::proportional(14.0),
            ui.visuals().warn_fg_color,
        );
        return rect;
    }
    // One cycle every 2 s; the phase is the only per-frame change, the shape is fixed.
    let phase_rad = (time_s * std::f64::consts::PI) as f32;
    let vertices = geometry::ribbon(geometry::cantilever_first_mode, 64, 0.6, phase_rad, 0.04);
    let ppp = ui.ctx().pixels_per_point();
    let uniforms = Uniforms::for_viewport(rect.width() * ppp, rect.height() * ppp);
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        ModeViewCallback { vertices, uniforms },
    ));
    ui.ctx().request_repaint();
    rect
}
