//! Thin entry of the app: a native window, or the web start when built for wasm32 by trunk.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    env_logger::init();
    let options = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("uam-comfort")
            .with_inner_size([1200.0, 800.0]),
        ..Default::default()
    };
    eframe::run_native(
        "uam-comfort",
        options,
        Box::new(|cc| Ok(Box::new(uam_comfort::app::UamComfortApp::new(cc)))),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    uam_comfort::web::start();
}
