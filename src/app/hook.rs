//! The results hook: the app's state as JSON for tests and scripts.
//!
//! On the web the latest JSON is readable through the `#[wasm_bindgen]` export
//! `app_state_json()` (trunk exposes it as `window.wasmBindings.app_state_json()`) and as the text
//! of the hidden element `<pre id="app-state">`. Natively, tests read [`AppStateReport`] directly.

use eframe::egui;
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;
use std::rc::Rc;

use crate::analyses::calibration::CalibrationResult;
use crate::analyses::schedule::ScheduleSpec;
use crate::analyses::transient::SeatTransient;

/// The comfort report as JSON text, serialised once per recompute and shared (reference-counted)
/// by every frame's state: the Modes tab repaints continuously, and rebuilding and serialising
/// the whole report each frame cost more than drawing it.
#[derive(Clone, Debug)]
pub struct ReportJson(Rc<serde_json::value::RawValue>);

impl ReportJson {
    /// Serialises `report` (`None` if it cannot be: a non-finite number has no JSON form).
    pub fn new<T: Serialize>(report: &T) -> Option<Self> {
        let text = serde_json::to_string(report).ok()?;
        let raw = serde_json::value::RawValue::from_string(text).ok()?;
        Some(Self(Rc::from(raw)))
    }

    /// The report as a JSON value (tests).
    pub fn value(&self) -> serde_json::Value {
        serde_json::from_str(self.0.get()).unwrap_or(serde_json::Value::Null)
    }
}

impl PartialEq for ReportJson {
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.0, &other.0) || self.0.get() == other.0.get()
    }
}

impl Serialize for ReportJson {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.serialize(s)
    }
}

/// A widget's rectangle in egui points (CSS pixels at zoom 1: multiply by
/// `pixels_per_point / devicePixelRatio`), relative to the canvas' top-left corner.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WidgetRect {
    /// Left edge.
    pub x: f32,
    /// Top edge.
    pub y: f32,
    /// Width.
    pub w: f32,
    /// Height.
    pub h: f32,
}

impl From<eframe::egui::Rect> for WidgetRect {
    fn from(r: eframe::egui::Rect) -> Self {
        Self {
            x: r.min.x,
            y: r.min.y,
            w: r.width(),
            h: r.height(),
        }
    }
}

/// What the app publishes each frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AppStateReport {
    /// The app has drawn at least one frame.
    pub ready: bool,
    /// Frames drawn so far.
    pub frame: u64,
    /// Graphics backend ("webgpu", "webgl2", "vulkan", "gl").
    pub backend: String,
    /// Whether the wgpu mode-view pipeline exists.
    pub view_ready: bool,
    /// Selected weighting ("Wk").
    pub weighting: String,
    /// Evaluation frequency, Hz.
    pub freq_hz: f64,
    /// `|W(j 2π f)|` computed by the core at `freq_hz`.
    pub weighting_magnitude: f64,
    /// egui points → physical pixels.
    pub pixels_per_point: f32,
    /// Rectangles of clickable widgets and of the wgpu view, by name.
    pub widgets: BTreeMap<String, WidgetRect>,
    /// Where the scenario came from (preset file name, "share link", "autosave", a file name).
    pub origin: String,
    /// Scenario title.
    pub title: String,
    /// Current tab.
    pub tab: String,
    /// The comfort report of the current (or last valid) model: the structure of
    /// `uam-comfort report --json`.
    pub report: Option<ReportJson>,
    /// Why the current model does not compute, if it does not.
    pub error: Option<String>,
    /// Warnings of the current model (validation, kept modes vs range, conditioning).
    pub warnings: Vec<String>,
    /// Refused field entries: field id → reason.
    pub field_errors: BTreeMap<String, String>,
    /// Duration of the last recompute (assembly, modes, report and spectra), ms.
    pub recompute_ms: f64,
    /// Number of recomputes so far.
    pub recomputes: u64,
    /// Undo steps available.
    pub undo_depth: usize,
    /// Redo steps available.
    pub redo_depth: usize,
    /// The last share link made.
    pub share_link: Option<String>,
    /// Status line message.
    pub status: String,
    /// Number of coupled modes.
    pub modes: usize,
    /// Selected mode (0-based).
    pub selected_mode: usize,
    /// a_v of a rated measured record, m/s².
    pub measured_a_v_m_s2: Option<f64>,
    /// The Measured tab's FRF overlay (`measured_frf::MeasuredFrfReport`), when a file with
    /// FRFs or transmissibilities was opened.
    pub measured_frf: Option<super::measured_frf::MeasuredFrfReport>,
    /// The 3-D mode viewer's state (selected mode, phase, MSAA, fallbacks).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode_viewer: Option<crate::app::view::ModeViewReport>,
    /// What the panels published with [`publish_panel`] ("transient", "calibrate", "import"),
    /// filled by [`with_marks`].
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub panels: BTreeMap<String, Value>,
}

/// Widget rectangles marked by panels during the frame being built, and the last state each
/// panel published; kept in egui's temporary memory (per context, so tests do not share it).
#[derive(Clone, Default)]
struct Marks {
    widgets: Vec<(String, egui::Rect)>,
    panels: BTreeMap<String, Value>,
}

fn marks_id() -> egui::Id {
    egui::Id::unique("uam_comfort_hook_marks")
}

/// Publishes `rect` as widget `name` for this frame (a panel that has no access to the app's
/// widget list: the Transient tab, the Calibrate panel, the import dialog).
pub fn mark_widget(ctx: &egui::Context, name: impl Into<String>, rect: egui::Rect) {
    let name = name.into();
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<Marks>(marks_id())
            .widgets
            .push((name, rect))
    });
}

/// Publishes `value` as panel `panel`'s state; it stays until the panel publishes again.
pub fn publish_panel(ctx: &egui::Context, panel: &str, value: Value) {
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<Marks>(marks_id())
            .panels
            .insert(panel.to_owned(), value)
    });
}

/// `report` with the widgets marked this frame (taken: the next frame marks its own) and the
/// panels' states.
pub fn with_marks(mut report: AppStateReport, ctx: &egui::Context) -> AppStateReport {
    let marks = ctx.data_mut(|d| {
        let m = d.get_temp_mut_or_default::<Marks>(marks_id());
        Marks {
            widgets: std::mem::take(&mut m.widgets),
            panels: m.panels.clone(),
        }
    });
    report.widgets.extend(
        marks
            .widgets
            .into_iter()
            .map(|(n, r)| (n, WidgetRect::from(r))),
    );
    report.panels = marks.panels;
    report
}

/// The Transient tab's run: the schedule simulated and the rating in the field names of
/// `uam-comfort simulate --json` (`rating.axes.x|y|z.{a_w, mtvv, vdv, crest_factor}`, `a_v`,
/// `msdv_z`, `flags`), or the reason it could not be rated; `schedule` is `null` for a load
/// record.
pub fn transient_state(run: &SeatTransient, schedule: Option<&ScheduleSpec>) -> Value {
    let rating = run.rating.as_ref().map(|r| {
        let axes: serde_json::Map<String, Value> = r
            .axes
            .iter()
            .map(|a| {
                let m = &a.metrics;
                let v = serde_json::json!({"weighting": a.weighting.name(), "k": a.k,
                    "a_w": m.a_w, "mtvv": m.mtvv, "vdv": m.vdv, "crest_factor": m.crest_factor});
                (a.axis.name().to_string(), v)
            })
            .collect();
        let flags: Vec<String> = r.flags.iter().map(ToString::to_string).collect();
        serde_json::json!({"sample_rate_hz": r.sample_rate_hz, "duration_s": r.duration_s,
            "axes": axes, "a_v": r.a_v_m_s2, "msdv_z": r.msdv_z_m_s1_5, "flags": flags})
    });
    serde_json::json!({
        "schedule": schedule,
        "occupant": run.occupant,
        "sample_rate_hz": run.sample_rate_hz,
        "modes_above_nyquist": run.modes_above_nyquist,
        "rating": rating.as_ref().ok(),
        "rating_error": rating.as_ref().err(),
    })
}

/// The Calibrate panel: whether a run is in progress, the last message, and the finished
/// result as `uam-comfort calibrate --json` prints it (without the updated scenario, which
/// the report shows once accepted).
pub fn calibrate_state(
    running: bool,
    message: Option<&str>,
    result: Option<&CalibrationResult>,
) -> Value {
    let result = result
        .and_then(|r| serde_json::to_value(r).ok())
        .map(|mut v| {
            if let Some(o) = v.as_object_mut() {
                o.remove("scenario");
            }
            v
        });
    serde_json::json!({"running": running, "message": message, "result": result})
}

/// Publishes the report (web: the export and the hidden element; native: nothing).
pub fn publish(report: &AppStateReport) {
    #[cfg(target_arch = "wasm32")]
    crate::web::publish_state(report);
    #[cfg(not(target_arch = "wasm32"))]
    let _ = report;
}
