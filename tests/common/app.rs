//! Scaffolding of the app's kittest tests: the window on a real wgpu renderer, and files
//! dropped on it as the window system drops them (`RawInput::dropped_files`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use eframe::egui;
use egui_kittest::Harness;
use uam_comfort::app::UamComfortApp;

/// The app in a 1400 × 850 window, two frames in (the first results shown).
pub fn harness() -> Harness<'static, UamComfortApp> {
    let mut h = Harness::builder()
        .with_size([1400.0, 850.0])
        .wgpu()
        .build_eframe(|cc| UamComfortApp::new(cc));
    h.run_steps(2);
    h
}

/// A file dropped on the window: a path and its bytes (the native integration reads the path;
/// here the bytes are given so that a damaged copy can be dropped under the original name).
#[derive(Debug)]
pub struct Dropped {
    /// The file's path (its name is what the app sees).
    pub path: PathBuf,
    /// Its bytes.
    pub bytes: Vec<u8>,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.path
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

/// Drops files together (one frame), then runs two frames.
pub fn drop_files(h: &mut Harness<'static, UamComfortApp>, files: &[(&str, String)]) {
    for (name, text) in files {
        h.input_mut().dropped_files.push(Arc::new(Dropped {
            path: PathBuf::from(name),
            bytes: text.clone().into_bytes(),
        }));
    }
    h.run_steps(2);
}
