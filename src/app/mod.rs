//! The egui app (feature `app`): explore a design live. Depends on the core, never the reverse.
//!
//! Layout: a top bar (presets, open/save, share link, undo/redo, exports, help), parameter panels
//! on the left, the verdict card on the right (always visible), tabs of views in the centre, a
//! status line at the bottom with the recompute time. Every edit recomputes through the core
//! ([`session::Session`]); a refused value stays out of the model; the last valid results stay
//! on screen. The scenario is autosaved in the browser's storage and restored on reload; a share
//! link carries it in the URL fragment. The state is published as JSON through [`hook`].

pub mod calibrate;
pub mod edit;
pub mod help;
pub mod hook;
pub mod import;
pub mod import_matrices;
pub mod measured_frf;
pub mod panels;
pub mod platform;
pub mod png;
pub mod replay;
pub mod session;
pub mod share;
pub mod studies;
pub mod transient;
pub mod view;
pub mod views;

use crate::iso2631::Weighting;
use crate::iso2631::rating::{Rating, RatingOptions, rate_record};
use crate::iso2631::signal_csv::{CsvOptions, read_accel_csv_str};
use crate::model::VehicleSpec;
use eframe::egui;
use hook::{AppStateReport, WidgetRect};
use panels::{FieldErrors, PanelCtx};
use session::{PRESETS, Session, parse_scenario};
use std::collections::BTreeMap;
use views::{PlotData, Selection};

/// Frequencies shown on the weighting plot, Hz.
const PLOT_FREQ_RANGE_HZ: (f64, f64) = (0.1, 400.0);
/// Range of the evaluation-frequency slider, Hz.
const FREQ_SLIDER_RANGE_HZ: std::ops::RangeInclusive<f64> = 0.5..=80.0;

/// The central views.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tab {
    /// Fig. 7 with the ISO bands.
    Response,
    /// Fig. 8.
    SeatVsFloor,
    /// Fig. 9.
    WeightedVsUnweighted,
    /// Fig. 10 and the speed sweep.
    Flights,
    /// Figs. 11–12.
    Desync,
    /// Relative rotor phases.
    Phases,
    /// Beating time history.
    TimeHistory,
    /// The ISO weighting curves.
    Weightings,
    /// Mode table and the 3-D view.
    Modes,
    /// A measured CSV record.
    Measured,
    /// A transient event simulated in the time domain (`transient.rs`).
    Transient,
}

impl Tab {
    /// All tabs in display order.
    pub const ALL: [Tab; 11] = [
        Tab::Response,
        Tab::SeatVsFloor,
        Tab::WeightedVsUnweighted,
        Tab::Flights,
        Tab::Desync,
        Tab::Phases,
        Tab::TimeHistory,
        Tab::Weightings,
        Tab::Modes,
        Tab::Measured,
        Tab::Transient,
    ];

    /// Short name (also the published rect `tab_<name>`).
    pub fn name(self) -> &'static str {
        match self {
            Tab::Response => "response",
            Tab::SeatVsFloor => "seat_vs_floor",
            Tab::WeightedVsUnweighted => "weighted",
            Tab::Flights => "flights",
            Tab::Desync => "desync",
            Tab::Phases => "phases",
            Tab::TimeHistory => "time",
            Tab::Weightings => "weightings",
            Tab::Modes => "modes",
            Tab::Measured => "measured",
            Tab::Transient => "transient",
        }
    }

    fn title(self) -> &'static str {
        match self {
            Tab::Response => "Seat response",
            Tab::SeatVsFloor => "Seat vs floor",
            Tab::WeightedVsUnweighted => "Weighted vs unweighted",
            Tab::Flights => "Cruise vs transition · speed sweep",
            Tab::Desync => "Rotor desync",
            Tab::Phases => "Rotor phases",
            Tab::TimeHistory => "Beating",
            Tab::Weightings => "Weightings",
            Tab::Modes => "Modes",
            Tab::Measured => "Measured data",
            Tab::Transient => "Transient",
        }
    }
}

/// A rated CSV record.
pub struct Measured {
    /// File name.
    pub name: String,
    /// The rating.
    pub rating: Rating,
    /// Sample rate and the first axis present, for the plots.
    pub sample_rate_hz: f64,
    /// Samples of the axes present (x, y, z).
    pub axes: [Option<Vec<f64>>; 3],
}

/// The application state.
pub struct UamComfortApp {
    /// The published report's JSON and the recompute it belongs to ([`hook::ReportJson`]).
    report_cache: std::cell::RefCell<Option<(u64, Option<hook::ReportJson>)>>,
    /// The model being explored.
    pub session: Session,
    /// Current tab.
    pub tab: Tab,
    /// Flight condition shown.
    pub flight: usize,
    /// Occupant shown.
    pub occupant: usize,
    /// Evaluation frequency of the weightings tab, Hz.
    pub freq_hz: f64,
    /// Weighting shown in the weightings tab.
    pub weighting: Weighting,
    /// Frames drawn so far.
    pub frame_count: u64,
    /// Graphics backend ("webgpu", "webgl2", "vulkan", …).
    pub backend: String,
    /// Whether our wgpu pipeline could be created.
    pub view_ready: bool,
    /// Widget rectangles of this frame, in egui points.
    pub widget_rects: Vec<(String, egui::Rect)>,
    /// Refused field entries.
    pub field_errors: FieldErrors,
    drafts: BTreeMap<String, f64>,
    /// Last message for the status line.
    pub status: String,
    /// Last share link made.
    pub share_link: Option<String>,
    /// The scenario last written to the autosave (compared before serialising, every frame).
    last_autosave: Option<VehicleSpec>,
    studies: studies::Studies,
    texts: BTreeMap<String, String>,
    /// The node the next added seat attaches to.
    new_seat_node: String,
    /// A rated measured record.
    pub measured: Option<Measured>,
    /// Measured FRFs or transmissibilities overlaid on the model's.
    pub measured_frf: Option<measured_frf::MeasuredFrfView>,
    /// The Measured tab shows the overlay (when there is a record too).
    measured_shows_frf: bool,
    /// Mode selected in the mode table.
    pub selected_mode: usize,
    /// The 3-D mode viewer.
    pub mode_viewer: view::ModeViewer,
    /// `session.recomputes` when the viewer last got the model.
    viewer_revision: u64,
    plot_data: PlotData,
    plot_rect: Option<egui::Rect>,
    screenshot: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
    /// When the pending PNG export was requested (`platform::now_ms`), if one is pending.
    png_requested_ms: Option<f64>,
    /// The Calibrate panel.
    pub calibrate: calibrate::Calibrate,
    /// The import dialog (NASTRAN and universal files).
    pub import: import::ImportDialog,
}

impl UamComfortApp {
    /// Creates the app: a share link in the URL wins, then the autosave, then the paper's UAM.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        let mut gpu = None;
        let (backend, view_ready) = match cc.wgpu_render_state.as_ref() {
            Some(rs) => {
                gpu = Some(view::install(rs));
                (backend_name(rs.adapter.get_info().backend), true)
            }
            None => ("none".to_owned(), false),
        };
        let mut app = Self::headless(backend, view_ready);
        app.mode_viewer.set_gpu_status(gpu);
        app.restore();
        app
    }

    /// The app state without a window (tests): the paper's UAM.
    pub fn headless(backend: String, view_ready: bool) -> Self {
        let now = platform::now_ms;
        let session = Session::paper(&now).unwrap_or_else(|e| {
            // The embedded preset is tested to parse; this is a last resort, not a path.
            let mut s = Session::new(empty_spec(), "empty", &now);
            s.error = Some(e);
            s
        });
        Self {
            session,
            tab: Tab::Response,
            flight: 0,
            occupant: 0,
            freq_hz: 4.0,
            weighting: Weighting::Wk,
            frame_count: 0,
            report_cache: std::cell::RefCell::new(None),
            backend,
            view_ready,
            widget_rects: Vec::new(),
            field_errors: FieldErrors::new(),
            drafts: BTreeMap::new(),
            status: String::new(),
            share_link: None,
            last_autosave: None,
            studies: studies::Studies::default(),
            texts: BTreeMap::new(),
            new_seat_node: String::new(),
            measured: None,
            measured_frf: None,
            measured_shows_frf: false,
            selected_mode: 0,
            mode_viewer: view::ModeViewer::new(),
            viewer_revision: u64::MAX,
            plot_data: PlotData::default(),
            plot_rect: None,
            screenshot: Default::default(),
            png_requested_ms: None,
            calibrate: calibrate::Calibrate::default(),
            import: import::ImportDialog::default(),
        }
    }

    fn restore(&mut self) {
        // `?preset=NAME` opens that preset (a link to a vehicle); a share link wins over the
        // autosave.
        if let Some(name) = platform::query_param("preset") {
            self.open_preset(&name);
            return;
        }
        if let Some(hash) = platform::location_hash() {
            match share::decode_fragment(&hash) {
                Ok(Some(json)) => {
                    self.open_scenario("share link", &json);
                    return;
                }
                Ok(None) => {}
                Err(e) => self.status = format!("{e}; opened the autosave or the paper's UAM"),
            }
        }
        if let Some(json) = platform::storage_get(platform::AUTOSAVE_KEY) {
            match parse_scenario("autosave", &json) {
                Ok(spec) => {
                    let now = platform::now_ms;
                    self.last_autosave = Some(spec.clone());
                    self.session = Session::new(spec, "autosave", &now);
                    if self.status.is_empty() {
                        self.status = "restored the autosaved scenario".to_owned();
                    }
                }
                Err(e) => self.status = format!("autosave not restored: {e}"),
            }
        }
    }

    /// Replaces the scenario by `json` (a file, a link, a preset) if it parses; otherwise keeps the
    /// current work and says why.
    pub fn open_scenario(&mut self, origin: &str, json: &str) {
        match parse_scenario(origin, json) {
            Ok(spec) => {
                let now = platform::now_ms;
                if let Err(e) = self.session.try_load(spec, origin, &now) {
                    self.status =
                        format!("not opened (your work is kept): {origin} does not compute: {e}");
                    return;
                }
                self.field_errors.clear();
                self.drafts.clear();
                self.texts.clear();
                self.flight = 0;
                self.occupant = 0;
                self.selected_mode = 0;
                self.status = format!("opened {origin}");
            }
            // Echoed names are escaped as the CLI escapes them (control and bidi characters).
            Err(e) => {
                self.status = format!(
                    "not opened (your work is kept): {}",
                    crate::model::message::sanitize(&e.to_string())
                )
            }
        }
    }

    /// Opens one of the embedded presets by file name.
    pub fn open_preset(&mut self, name: &str) {
        match PRESETS.iter().find(|(n, _)| *n == name) {
            Some((n, json)) => self.open_scenario(n, json),
            None => self.status = format!("no preset '{name}'; the scenario is kept"),
        }
    }

    fn open_csv(&mut self, name: &str, text: &str) {
        let record = read_accel_csv_str(text, &CsvOptions::default()).map_err(|e| e.to_string());
        self.rate_measured(name, record);
    }

    /// A universal file of measured functions only (dataset 58, no dataset 55 modes): its time
    /// responses rated on the Measured tab as `rate-signal FILE.unv` rates them.
    /// Its FRFs and transmissibilities (function types 4, 5) are overlaid on the model's.
    fn open_measured_uff(&mut self, name: &str, uff: &crate::import::uff::Uff) {
        let mut said = Vec::new();
        if uff.functions.iter().any(|f| f.func_type == 1) {
            let record = crate::import::uff::accel_record(uff).map_err(|e| e.to_string());
            self.rate_measured(name, record);
            said.push(std::mem::take(&mut self.status));
        }
        match crate::import::uff::frequency_functions(uff) {
            Ok(functions) if functions.is_empty() => {}
            Ok(functions) => {
                let n = functions.len();
                self.measured_frf = Some(measured_frf::MeasuredFrfView::new(name, functions));
                self.measured_shows_frf = true;
                self.tab = Tab::Measured;
                said.push(format!(
                    "{name}: {n} measured FRF{} overlaid on the model's",
                    if n == 1 { "" } else { "s" }
                ));
            }
            Err(e) => said.push(format!(
                "{name} not compared: {}",
                crate::model::message::sanitize(&e.to_string())
            )),
        }
        self.status = if said.is_empty() {
            format!("{name}: no time response (function type 1) and no FRF (4, 5) to show")
        } else {
            said.join("; ")
        };
    }

    fn rate_measured(
        &mut self,
        name: &str,
        record: Result<crate::iso2631::signal_csv::AccelRecord, String>,
    ) {
        let rated = record.and_then(|rec| {
            rate_record(&rec, &RatingOptions::default())
                .map(|r| (rec, r))
                .map_err(|e| e.to_string())
        });
        match rated {
            Ok((rec, rating)) => {
                self.status = format!(
                    "rated {name}: a_v = {:.3} m/s², {}",
                    rating.a_v_m_s2,
                    rating.iso_comfort.label()
                );
                self.measured_shows_frf = false;
                self.measured = Some(Measured {
                    name: name.to_owned(),
                    sample_rate_hz: rec.sample_rate_hz,
                    axes: rec.axes,
                    rating,
                });
                self.tab = Tab::Measured;
            }
            Err(e) => self.status = format!("{name} not rated: {e}"),
        }
    }

    fn open_file(&mut self, name: &str, bytes: &[u8]) {
        let is_csv = name.to_ascii_lowercase().ends_with(".csv");
        let to_transient = self.tab == Tab::Transient && transient::accepts(name);
        let to_calibrate = self.calibrate.takes_uff() && calibrate::is_uff(name);
        if !is_csv && !import::is_import_file(name) && !to_transient && !to_calibrate {
            // A scenario or a targets file: read by the CLI's scenario reader (size cap, NUL
            // bytes, UTF-8, byte-order mark), so both refuse the same bytes with the same words.
            match crate::model::budget::read_scenario_text(bytes, Some(bytes.len() as u64)) {
                Ok(text) if calibrate::is_targets(&text) => {
                    self.status = self.calibrate.load(name, &text);
                }
                Ok(text) => self.open_scenario(name, &text),
                Err(e) => {
                    self.status = format!(
                        "not opened (your work is kept): {}",
                        crate::model::message::sanitize(&format!("{name}: {e}"))
                    )
                }
            }
            return;
        }
        let Ok(text) = std::str::from_utf8(bytes) else {
            self.status = format!("{name}: not a text file (your work is kept)");
            return;
        };
        if to_transient {
            self.status = transient::queue_file(name, text);
        } else if to_calibrate {
            self.status = self.calibrate.load_uff(name, text);
        } else if let Some(uff) = measured_functions(name, text) {
            self.open_measured_uff(name, &uff);
        } else if import::is_import_file(name) || self.import.takes_csv(name, text) {
            self.import.add_file(name, text);
        } else {
            self.open_csv(name, text);
        }
    }

    fn handle_dropped_files(&mut self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for f in dropped {
            let name = f.path().file_name().map_or("dropped file".to_owned(), |n| {
                n.to_string_lossy().into_owned()
            });
            // Native: read now. Web: the browser reads asynchronously; the bytes (or why they
            // could not be read) arrive through the same queue as the file picker's.
            #[cfg(not(target_arch = "wasm32"))]
            match f.bytes() {
                Ok(bytes) => self.open_file(&name, &bytes),
                Err(e) => self.status = format!("{name}: {e} (your work is kept)"),
            }
            #[cfg(target_arch = "wasm32")]
            {
                let ctx = ctx.clone();
                wasm_bindgen_futures::spawn_local(async move {
                    crate::web::queue_opened_file(name, f.bytes_async().await);
                    ctx.request_repaint();
                });
            }
        }
        for (name, read) in platform::take_opened_files() {
            match read {
                Ok(bytes) => self.open_file(&name, &bytes),
                Err(e) => self.status = format!("{name}: cannot be read: {e} (your work is kept)"),
            }
        }
    }

    fn autosave(&mut self) {
        if self.last_autosave.as_ref() == Some(&self.session.spec) {
            return;
        }
        if let Ok(json) = serde_json::to_string(&self.session.spec) {
            platform::storage_set(platform::AUTOSAVE_KEY, &json);
            self.last_autosave = Some(self.session.spec.clone());
        }
    }

    /// `|W(f)|` of the weighting tab.
    pub fn weighting_magnitude(&self) -> f64 {
        self.weighting.magnitude(self.freq_hz)
    }

    fn rect(&mut self, name: impl Into<String>, r: egui::Rect) {
        self.widget_rects.push((name.into(), r));
    }

    /// The report's JSON, serialised once per recompute (keyed by the recompute counter).
    fn report_json(&self) -> Option<hook::ReportJson> {
        let key = self.session.recomputes;
        let mut cache = self.report_cache.borrow_mut();
        if cache.as_ref().is_none_or(|(k, _)| *k != key) {
            let json = self
                .session
                .results
                .as_ref()
                .and_then(|r| hook::ReportJson::new(&r.evaluation.report));
            *cache = Some((key, json));
        }
        cache.as_ref().and_then(|(_, j)| j.clone())
    }

    /// The JSON-serialisable state for tests.
    pub fn report(&self, pixels_per_point: f32) -> AppStateReport {
        let results = self.session.results.as_ref();
        AppStateReport {
            ready: true,
            frame: self.frame_count,
            backend: self.backend.clone(),
            view_ready: self.view_ready,
            weighting: self.weighting.name().to_owned(),
            freq_hz: self.freq_hz,
            weighting_magnitude: self.weighting_magnitude(),
            pixels_per_point,
            widgets: self
                .widget_rects
                .iter()
                .map(|(n, r)| (n.clone(), WidgetRect::from(*r)))
                .collect(),
            origin: self.session.origin.clone(),
            title: self.session.spec.title.clone(),
            tab: self.tab.name().to_owned(),
            report: self.report_json(),
            error: self.session.error.clone(),
            warnings: self.session.warnings.clone(),
            field_errors: self.field_errors.clone(),
            recompute_ms: self.session.recompute_ms,
            recomputes: self.session.recomputes,
            undo_depth: self.session.history_depth().0,
            redo_depth: self.session.history_depth().1,
            share_link: self.share_link.clone(),
            status: self.status.clone(),
            modes: results.map_or(0, |r| r.modal.modes.len()),
            selected_mode: self.selected_mode,
            measured_a_v_m_s2: self.measured.as_ref().map(|m| m.rating.a_v_m_s2),
            measured_frf: self
                .measured_frf
                .as_ref()
                .map(|v| v.report(self.session.results.as_ref())),
            mode_viewer: Some(self.mode_viewer.report()),
            panels: BTreeMap::new(),
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.strong("uam-comfort");
            self.file_buttons(ui);
            self.history_buttons(ui);
            ui.separator();
            self.export_buttons(ui);
            ui.separator();
            help_menu(ui);
        });
    }

    /// Preset picker, Open…, Save and Share link.
    fn file_buttons(&mut self, ui: &mut egui::Ui) {
        let current = self.session.origin.clone();
        let combo = egui::ComboBox::new("preset", "preset")
            .selected_text(current.clone())
            .width(260.0)
            .show_ui(ui, |ui| {
                for (name, _) in PRESETS {
                    let r = ui.selectable_label(current == name, name);
                    self.widget_rects.push((format!("preset_{name}"), r.rect));
                    if r.clicked() {
                        self.open_preset(name);
                    }
                }
            });
        self.rect("preset_combo", combo.response.rect);
        let open = ui
            .button("Open…")
            .on_hover_text("a .json scenario or a .csv record (or drop a file on the page)");
        self.rect("open", open.rect);
        if open.clicked()
            && let Err(e) = platform::request_open_file()
        {
            self.status = e;
        }
        let save = ui.button("Save");
        self.rect("save", save.rect);
        if save.clicked() {
            self.session.commit();
            self.status = match serde_json::to_string_pretty(&self.session.spec) {
                Ok(json) => platform::save_text("scenario.json", "application/json", &json)
                    .unwrap_or_else(|e| e),
                Err(e) => format!("save: {e}"),
            };
        }
        let share = ui
            .button("Share link")
            .on_hover_text("puts the scenario in the page's URL (#s=…)");
        self.rect("share", share.rect);
        if share.clicked() {
            self.session.commit();
            match serde_json::to_string(&self.session.spec) {
                Ok(json) => {
                    let link = platform::set_location_hash(&share::encode_fragment(&json));
                    ui.ctx().copy_text(link.clone());
                    self.status = format!("share link copied ({} characters)", link.len());
                    self.share_link = Some(link);
                }
                Err(e) => self.status = format!("share: {e}"),
            }
        }
    }

    /// Undo and Redo.
    fn history_buttons(&mut self, ui: &mut egui::Ui) {
        let now = platform::now_ms;
        let (u, r) = self.session.history_depth();
        let undo = ui.add_enabled(u > 0 || self.session_dirty(), egui::Button::new("Undo"));
        self.rect("undo", undo.rect);
        if undo.clicked() && self.session.undo(&now) {
            self.field_errors.clear();
            self.drafts.clear();
            self.texts.clear();
        }
        let redo = ui.add_enabled(r > 0, egui::Button::new("Redo"));
        self.rect("redo", redo.rect);
        if redo.clicked() {
            self.session.redo(&now);
        }
    }

    /// Export CSV (the data behind the current plot) and Export PNG (the next frame).
    fn export_buttons(&mut self, ui: &mut egui::Ui) {
        let csv = ui
            .button("Export CSV")
            .on_hover_text("the data behind the current plot");
        self.rect("export_csv", csv.rect);
        if csv.clicked() {
            let name = format!("{}.csv", self.tab.name());
            self.status = platform::save_text(&name, "text/csv", &self.plot_data.to_csv())
                .unwrap_or_else(|e| e);
        }
        let png = ui.button("Export PNG");
        self.rect("export_png", png.rect);
        if png.clicked() {
            let slot = self.screenshot.clone();
            let ctx = ui.ctx().clone();
            ui.ctx().request_screenshot(move |image| {
                if let Ok(mut s) = slot.lock() {
                    *s = Some(image);
                }
                ctx.request_repaint();
            });
            self.status = "PNG export: waiting for the frame…".to_owned();
            self.png_requested_ms = Some(platform::now_ms());
        }
    }

    fn session_dirty(&self) -> bool {
        self.session.results.is_some()
            && self.session.history_depth().0 == 0
            && self.session.spec != self.session.baseline
    }

    /// Node positions of the last assembled vehicle (where a moved or added seat goes).
    fn node_positions(&self) -> edit::NodePositions {
        self.session.results.as_ref().map_or_else(Vec::new, |r| {
            r.system
                .nodes
                .iter()
                .map(|n| (format!("{}/{}", n.component, n.node), n.position_m))
                .collect()
        })
    }

    fn parameters(&mut self, ui: &mut egui::Ui) {
        let occupants = crate::analyses::report::occupants(&self.session.spec);
        let baseline = self.session.baseline.clone();
        let positions = self.node_positions();
        let fields = (&mut self.field_errors, &mut self.drafts, &mut self.texts);
        let (occupant, new_seat_node) = (&mut self.occupant, &mut self.new_seat_node);
        let calibrate = &mut self.calibrate;
        edit_in_panels(
            fields,
            &mut self.widget_rects,
            &mut self.session.spec,
            |cx, spec| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    if occupants.len() > 1 {
                        ui.horizontal_wrapped(|ui| {
                            ui.label("occupant");
                            for (i, o) in occupants.iter().enumerate() {
                                ui.selectable_value(occupant, i, o);
                            }
                        });
                    }
                    if let Some(name) = occupants.get(*occupant) {
                        panels::seat_panel(ui, cx, spec, &baseline, name);
                    }
                    let seats = egui::CollapsingHeader::new("Seats")
                        .default_open(false)
                        .show(ui, |ui| {
                            edit::seats_ui(ui, cx, spec, &positions, new_seat_node)
                        });
                    cx.rects
                        .push(("header_seats".to_owned(), seats.header_response.rect));
                    let rotors = egui::CollapsingHeader::new("Rotors")
                        .default_open(false)
                        .show(ui, |ui| edit::rotors_ui(ui, cx, spec));
                    cx.rects
                        .push(("header_rotors".to_owned(), rotors.header_response.rect));
                    let flights = egui::CollapsingHeader::new("Flight conditions")
                        .default_open(false)
                        .show(ui, |ui| edit::flights_ui(ui, cx, spec, &baseline));
                    cx.rects
                        .push(("header_flights".to_owned(), flights.header_response.rect));
                    egui::CollapsingHeader::new("Analysis")
                        .default_open(false)
                        .show(ui, |ui| panels::analysis_panel(ui, cx, spec, &baseline));
                    egui::CollapsingHeader::new("Wings & airframe")
                        .default_open(false)
                        .show(ui, |ui| panels::structure_panel(ui, cx, spec, &baseline));
                    let calibrate_header = egui::CollapsingHeader::new("Calibrate")
                        .default_open(false)
                        .show(ui, |ui| calibrate.ui(ui, spec));
                    cx.rects.push((
                        "header_calibrate".to_owned(),
                        calibrate_header.header_response.rect,
                    ));
                });
            },
        );
        let seats = crate::analyses::report::occupants(&self.session.spec).len();
        if self.occupant >= seats {
            self.occupant = seats.saturating_sub(1);
        }
    }

    fn verdict(&mut self, ui: &mut egui::Ui) {
        ui.heading("Verdict");
        help::button(ui, help::Topic::ComfortScale);
        let Some(results) = &self.session.results else {
            ui.colored_label(ui.visuals().error_fg_color, "no results");
            return;
        };
        let report = &results.evaluation.report;
        ui.horizontal_wrapped(|ui| {
            for (i, c) in report.conditions.iter().enumerate() {
                let r = ui.selectable_value(&mut self.flight, i, &c.flight.name);
                self.widget_rects
                    .push((format!("flight_{}", c.flight.name), r.rect));
            }
        });
        if self.session.results_are_stale() {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                "showing the last valid model (the current one does not compute)",
            );
        }
        let Some(c) = report.conditions.get(self.flight) else {
            return;
        };
        ui.small(format!(
            "{}: default incidence {}°, {} of {} rotors turning, rated at the {}",
            c.flight.name,
            c.flight.incidence_deg,
            c.rotors.iter().filter(|r| r.turning).count(),
            c.rotors.len(),
            report.contact.node()
        ));
        if c.occupants.len() > 1 {
            let r = ui.label(
                egui::RichText::new(format!(
                    "worst seat: {} (a_v = {:.3} m/s²)",
                    c.worst_occupant, c.worst_a_v_m_s2
                ))
                .strong()
                .color(views::level_color(c.worst_a_v_m_s2)),
            );
            self.widget_rects.push(("worst_seat".to_owned(), r.rect));
        }
        for (i, o) in c.occupants.iter().enumerate() {
            let frame = egui::Frame::group(ui.style()).stroke(egui::Stroke::new(
                if i == self.occupant { 2.0 } else { 1.0 },
                views::level_color(o.a_v_m_s2),
            ));
            let r = frame
                .show(ui, |ui| {
                    ui.horizontal_wrapped(|ui| {
                        ui.strong(&o.occupant);
                        if let Some(n) = &o.seat_node {
                            ui.small(format!("on {n}"));
                        }
                        if c.occupants.len() > 1 && o.occupant == c.worst_occupant {
                            ui.small("(worst seat)");
                        }
                    });
                    ui.label(
                        egui::RichText::new(format!(
                            "a_v = {:.3} m/s²  ({:.4} g)",
                            o.a_v_m_s2, o.a_v_g
                        ))
                        .size(16.0)
                        .color(views::level_color(o.a_v_m_s2)),
                    );
                    ui.label(
                        egui::RichText::new(format!("paper: {}", o.paper_level))
                            .color(views::level_color(o.a_v_m_s2)),
                    );
                    ui.label(format!("ISO 2631-1: {}", o.iso_label));
                    ui.monospace(format!(
                        "a_w x {:.3}  y {:.3}  z {:.3}",
                        o.a_w_m_s2[0], o.a_w_m_s2[1], o.a_w_m_s2[2]
                    ));
                    if o.dominant_freq_hz.is_finite() {
                        ui.small(format!(
                            "dominant: {:.2} Hz, {} axis{}",
                            o.dominant_freq_hz,
                            o.dominant_axis,
                            o.dominant_mode.as_ref().map_or(String::new(), |m| format!(
                                "; nearest mode {:.2} Hz ({})",
                                m.frequency_hz, m.label
                            ))
                        ));
                    }
                })
                .response;
            if r.interact(egui::Sense::click()).clicked() {
                self.occupant = i;
            }
            self.widget_rects
                .push((format!("verdict_{}", o.occupant), r.rect));
        }
    }

    fn weightings_tab(&mut self, ui: &mut egui::Ui) {
        help::button(ui, help::Topic::Weighting);
        ui.horizontal_wrapped(|ui| {
            ui.label("ISO 2631-1 weighting");
            for w in Weighting::ALL {
                let r = ui.selectable_value(&mut self.weighting, w, w.name());
                self.widget_rects
                    .push((format!("weighting_{}", w.name()), r.rect));
            }
        });
        ui.horizontal(|ui| {
            let r = ui.add(
                egui::Slider::new(&mut self.freq_hz, FREQ_SLIDER_RANGE_HZ)
                    .logarithmic(true)
                    .suffix(" Hz")
                    .text("frequency"),
            );
            self.widget_rects.push(("freq_slider".to_owned(), r.rect));
            let h = self.weighting.response(self.freq_hz);
            ui.label(format!(
                "|{}({:.3} Hz)| = {:.4}, phase {:.1}°",
                self.weighting.name(),
                self.freq_hz,
                h.norm(),
                h.arg().to_degrees()
            ));
        });
        let rect = self.weighting_plot(ui);
        self.rect("plot", rect);
    }

    fn weighting_plot(&mut self, ui: &mut egui::Ui) -> egui::Rect {
        use egui_plot::{Line, Plot, PlotPoints, Points};
        let (f0, f1) = PLOT_FREQ_RANGE_HZ;
        let n = 400;
        let curve = |w: Weighting| -> PlotPoints<'static> {
            (0..=n)
                .map(|i| {
                    let lg = f0.log10() + (f1 / f0).log10() * i as f64 / n as f64;
                    [lg, w.magnitude(10f64.powf(lg))]
                })
                .collect()
        };
        let mut data = PlotData {
            columns: vec![
                "freq_hz".into(),
                format!("{}_magnitude", self.weighting.name()),
            ],
            rows: Vec::new(),
        };
        for i in 0..=n {
            let f = 10f64.powf(f0.log10() + (f1 / f0).log10() * i as f64 / n as f64);
            data.rows.push(vec![f, self.weighting.magnitude(f)]);
        }
        self.plot_data = data;
        let marker = Points::new(
            "evaluation frequency",
            vec![[self.freq_hz.log10(), self.weighting_magnitude()]],
        )
        .radius(5.0);
        let selected = self.weighting;
        Plot::new("weighting_plot")
            .height(ui.available_height() - 8.0)
            .legend(egui_plot::Legend::default())
            .x_axis_label("frequency, Hz (log scale)")
            .y_axis_label("|W|")
            .x_axis_formatter(|mark, _range| format_log_hz(mark.value))
            .allow_scroll(false)
            .show(ui, |plot_ui| {
                for w in Weighting::ALL {
                    let line = Line::new(format!("|{}|", w.name()), curve(w));
                    plot_ui.line(if w == selected {
                        line.width(3.0)
                    } else {
                        line.width(1.0)
                    });
                }
                plot_ui.points(marker);
            })
            .response
            .rect
    }

    fn modes_tab(&mut self, ui: &mut egui::Ui) {
        help::button(ui, help::Topic::Modes);
        let Some(results) = &self.session.results else {
            return;
        };
        self.plot_data = PlotData {
            columns: vec!["mode".into(), "freq_hz".into(), "damping_ratio".into()],
            rows: results
                .modal
                .modes
                .iter()
                .map(|m| {
                    vec![
                        (m.index + 1) as f64,
                        m.frequency_hz,
                        m.damping_ratio.unwrap_or(f64::NAN),
                    ]
                })
                .collect(),
        };
        self.picked_node_ui(ui);
        self.mode_viewer.ui(ui);
        if let Some(i) = self.mode_viewer.selected_mode() {
            self.selected_mode = i;
        }
        let rects: Vec<(String, egui::Rect)> = self.mode_viewer.widget_rects().to_vec();
        self.widget_rects.extend(rects);
    }

    /// Placing from the 3-D view: for the node last clicked there, add a rotor on it or move the
    /// shown occupant's seat to it (through the same validator gate as the panels).
    fn picked_node_ui(&mut self, ui: &mut egui::Ui) {
        let Some(node) = self.mode_viewer.clicked_node() else {
            ui.small("click a node in the 3-D view to put a rotor or a seat there");
            return;
        };
        let occupants = crate::analyses::report::occupants(&self.session.spec);
        let occupant = occupants.get(self.occupant).cloned();
        let positions = self.node_positions();
        let fields = (&mut self.field_errors, &mut self.drafts, &mut self.texts);
        edit_in_panels(
            fields,
            &mut self.widget_rects,
            &mut self.session.spec,
            |cx, spec| {
                edit::picked_node_ui(ui, cx, spec, &node, occupant.as_deref(), &positions);
            },
        );
    }

    /// Gives the viewer the current model and the operating deflection shape under the shown
    /// flight condition's rotor loads (at its first 1P line's frequency, every rotor turning at
    /// that speed contributing: [`crate::analyses::operating::operating_loads`]), keeping the selected mode and
    /// shape kind.
    fn update_viewer(&mut self) {
        let Some(results) = &self.session.results else {
            return;
        };
        if self.viewer_revision == self.session.recomputes || results.spec != self.session.spec {
            return;
        }
        self.viewer_revision = self.session.recomputes;
        let previous = self.mode_viewer.selected_mode();
        let kind = self.mode_viewer.report().kind;
        self.mode_viewer
            .set_model(&results.system, &results.spec, &results.modal);
        if let Some(i) = previous
            && i < results.modal.modes.len()
        {
            self.mode_viewer.select_mode(i);
        }
        if let Some((loads, freq_hz)) =
            crate::analyses::operating::operating_loads(&results.spec, &results.system, self.flight)
            && let Ok(shape) =
                crate::dynamics::complex_modes::operating_shape(&results.system, &loads, freq_hz)
        {
            self.mode_viewer.set_operating_shape(shape, freq_hz);
        }
        self.mode_viewer.set_shape_kind(kind);
    }

    fn measured_tab(&mut self, ui: &mut egui::Ui) {
        help::button(ui, help::Topic::Measured);
        if self.measured.is_some() && self.measured_frf.is_some() {
            ui.horizontal(|ui| {
                ui.selectable_value(&mut self.measured_shows_frf, false, "record");
                ui.selectable_value(&mut self.measured_shows_frf, true, "FRF against the model");
            });
        }
        if let Some(view) = self.measured_frf.as_mut()
            && (self.measured_shows_frf || self.measured.is_none())
        {
            self.plot_data = view.ui(ui, self.session.results.as_ref(), self.session.recomputes);
            return;
        }
        let Some(m) = &self.measured else {
            ui.label("Drop an accelerometer CSV (columns t, ax, ay, az; m/s²) or a universal file \
                      (dataset 58: a time record, or an FRF or transmissibility to compare with the \
                      model's) onto the page, or use Open….");
            return;
        };
        let r = &m.rating;
        ui.label(format!(
            "{}: {:.1} s at {:.1} Hz — a_v = {:.3} m/s² ({}, paper: {})",
            m.name,
            r.duration_s,
            r.sample_rate_hz,
            r.a_v_m_s2,
            r.iso_comfort.label(),
            r.paper_level.label()
        ));
        for a in &r.axes {
            ui.monospace(format!(
                "{:?} ({:?}, k = {}): a_w {:.4} m/s², VDV {:.4} m/s^1.75, MTVV {}",
                a.axis,
                a.weighting,
                a.k,
                a.metrics.a_w,
                a.metrics.vdv,
                a.metrics
                    .mtvv
                    .map_or("–".to_owned(), |v| format!("{v:.4} m/s²"))
            ));
        }
        let fs = m.sample_rate_hz;
        let axes = m.axes.clone();
        let h = (ui.available_height() - 16.0) / 2.0;
        let mut data = PlotData {
            columns: vec![
                "time_s".into(),
                "ax_m_s2".into(),
                "ay_m_s2".into(),
                "az_m_s2".into(),
            ],
            rows: Vec::new(),
        };
        let n = axes.iter().flatten().map(Vec::len).max().unwrap_or(0);
        let step = (n / 4000).max(1);
        egui_plot::Plot::new("measured_time")
            .height(h)
            .legend(egui_plot::Legend::default())
            .x_axis_label("time, s")
            .y_axis_label("m/s²")
            .show(ui, |p| {
                for (i, a) in axes.iter().enumerate() {
                    if let Some(v) = a {
                        let pts: egui_plot::PlotPoints = v
                            .iter()
                            .enumerate()
                            .step_by(step)
                            .map(|(k, x)| [k as f64 / fs, *x])
                            .collect();
                        p.line(egui_plot::Line::new(
                            format!("a{}", ["x", "y", "z"][i]),
                            pts,
                        ));
                    }
                }
            });
        for k in (0..n).step_by(step) {
            data.rows.push(
                std::iter::once(k as f64 / fs)
                    .chain(axes.iter().map(|a| {
                        a.as_ref()
                            .and_then(|v| v.get(k).copied())
                            .unwrap_or(f64::NAN)
                    }))
                    .collect(),
            );
        }
        let spectrum = crate::analyses::spectrum::amplitude_spectrum(
            axes.iter().flatten().next_back().map_or(&[][..], |v| v),
            fs,
        );
        egui_plot::Plot::new("measured_spectrum")
            .height(h)
            .x_axis_label("frequency, Hz")
            .y_axis_label("amplitude, m/s² (last axis)")
            .show(ui, |p| {
                p.line(egui_plot::Line::new(
                    "amplitude spectrum",
                    egui_plot::PlotPoints::from(spectrum),
                ));
            });
        self.plot_data = data;
    }

    /// The desync and phase views: core studies of the shown occupant and flight condition.
    fn rotor_study_tab(&mut self, ui: &mut egui::Ui) {
        help::button(ui, help::Topic::Beating);
        let Some(results) = &self.session.results else {
            ui.label("no results yet");
            return;
        };
        let occupants = crate::analyses::report::occupants(&results.spec);
        let Some(occupant) = occupants.get(self.occupant).or(occupants.first()) else {
            ui.label("no occupant");
            return;
        };
        ui.small(format!("occupant: {occupant}"));
        let shown = if self.tab == Tab::Desync {
            self.studies
                .desync(results, self.flight, occupant)
                .map(|s| views::desync_bars(ui, &s))
        } else {
            self.studies
                .phases(results, self.flight, occupant)
                .map(|s| views::phase_bars(ui, &s))
        };
        match shown {
            Ok(data) => self.plot_data = data,
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
            }
        }
    }

    fn central(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            for t in Tab::ALL {
                let r = ui.selectable_value(&mut self.tab, t, t.title());
                self.widget_rects
                    .push((format!("tab_{}", t.name()), r.rect));
            }
        });
        ui.separator();
        let sel = Selection {
            flight: self.flight,
            occupant: self.occupant,
        };
        let top = ui.cursor().min;
        match self.tab {
            Tab::Weightings => self.weightings_tab(ui),
            Tab::Modes => self.modes_tab(ui),
            Tab::Measured => self.measured_tab(ui),
            Tab::Transient => {
                if let Some(r) = transient::transient_ui(ui, self.session.results.as_ref()) {
                    self.update_viewer();
                    self.mode_viewer.set_replay(r.data, r.label, r.spec);
                    self.tab = Tab::Modes;
                }
            }
            Tab::Desync | Tab::Phases => self.rotor_study_tab(ui),
            tab => {
                let Some(results) = &self.session.results else {
                    ui.label("no results yet");
                    return;
                };
                self.plot_data = match tab {
                    Tab::Response => {
                        help::button(ui, help::Topic::Weighting);
                        views::response(ui, results, &sel)
                    }
                    Tab::SeatVsFloor => {
                        help::button(ui, help::Topic::SeatFloor);
                        views::seat_vs_floor(ui, results, &sel)
                    }
                    Tab::WeightedVsUnweighted => views::weighted_vs_unweighted(ui, results, &sel),
                    Tab::Flights => views::flights(ui, results, &sel),
                    _ => {
                        help::button(ui, help::Topic::Beating);
                        views::time_history(ui, results, &sel)
                    }
                };
            }
        }
        let area = egui::Rect::from_min_max(top, ui.max_rect().max);
        self.plot_rect = Some(area);
        if self.tab != Tab::Weightings {
            self.rect("plot", area);
        }
    }

    /// While a PNG export waits for its frame: polls the GPU device, which runs the readback's
    /// `map_async` callback (the browser does this for WebGPU; wgpu's WebGL2 backend runs
    /// callbacks only when polled, so without it the export never finished there), and after
    /// [`PNG_WAIT_MS`] says that the frame did not come instead of waiting silently.
    fn poll_screenshot(&mut self, ctx: &egui::Context, frame: &eframe::Frame) {
        let Some(since) = self.png_requested_ms else {
            return;
        };
        let delivered = self.screenshot.lock().map(|s| s.is_some()).unwrap_or(true);
        if delivered {
            self.png_requested_ms = None;
            return;
        }
        if let Some(rs) = frame.wgpu_render_state() {
            let _ = rs.device.poll(eframe::egui_wgpu::wgpu::PollType::Poll);
        }
        if platform::now_ms() - since > PNG_WAIT_MS {
            self.png_requested_ms = None;
            self.status = format!(
                "PNG export: the renderer ({}) delivered no frame within {:.0} s; Export CSV has the plotted numbers",
                self.backend,
                PNG_WAIT_MS / 1000.0
            );
        } else {
            ctx.request_repaint();
        }
    }

    fn handle_screenshot(&mut self, ctx: &egui::Context) {
        let shot = self.screenshot.lock().ok().and_then(|mut s| s.take());
        let Some(image) = shot else {
            return;
        };
        let ppp = ctx.pixels_per_point();
        let rect = self.plot_rect.unwrap_or(ctx.content_rect());
        let [w, h] = image.size;
        let x0 = ((rect.min.x * ppp) as usize).min(w);
        let y0 = ((rect.min.y * ppp) as usize).min(h);
        let x1 = ((rect.max.x * ppp) as usize).clamp(x0, w);
        let y1 = ((rect.max.y * ppp) as usize).clamp(y0, h);
        let mut rgba = Vec::with_capacity((x1 - x0) * (y1 - y0) * 4);
        for y in y0..y1 {
            for x in x0..x1 {
                rgba.extend_from_slice(&image.pixels[y * w + x].to_array());
            }
        }
        self.status = png::encode_rgba((x1 - x0) as u32, (y1 - y0) as u32, &rgba)
            .and_then(|bytes| {
                platform::save_bytes(&format!("{}.png", self.tab.name()), "image/png", &bytes)
            })
            .unwrap_or_else(|e| format!("PNG export: {e}"));
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        let now = platform::now_ms;
        let (undo, redo) = ctx.input_mut(|i| {
            let redo = i.consume_key(
                egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
                egui::Key::Z,
            );
            let undo = i.consume_key(egui::Modifiers::COMMAND, egui::Key::Z);
            (undo, redo)
        });
        if redo {
            self.session.redo(&now);
        } else if undo {
            self.session.undo(&now);
        }
    }
}

/// Runs the panels `edit` on a copy of `spec` with a [`PanelCtx`] over the app's field state
/// (refusals, drafts, text drafts); publishes the widget rectangles and keeps the copy only when
/// it changed (so an untouched frame costs no recompute).
fn edit_in_panels<R>(
    (errors, drafts, texts): (
        &mut FieldErrors,
        &mut BTreeMap<String, f64>,
        &mut BTreeMap<String, String>,
    ),
    widget_rects: &mut Vec<(String, egui::Rect)>,
    spec: &mut VehicleSpec,
    edit: impl FnOnce(&mut PanelCtx<'_>, &mut VehicleSpec) -> R,
) -> R {
    let mut copy = spec.clone();
    let mut rects = Vec::new();
    let out = {
        let mut cx = PanelCtx {
            errors,
            drafts,
            rects: &mut rects,
            texts,
        };
        edit(&mut cx, &mut copy)
    };
    widget_rects.extend(rects);
    if copy != *spec {
        *spec = copy;
    }
    out
}

/// The Help menu: the help topics and the editing hints.
fn help_menu(ui: &mut egui::Ui) {
    ui.menu_button("Help", |ui| {
        use help::Topic;
        for t in [
            Topic::Weighting,
            Topic::Modes,
            Topic::ComfortScale,
            Topic::Beating,
            Topic::SeatFloor,
            Topic::Measured,
        ] {
            if ui.button(t.text().0).clicked() {
                help::open(t);
            }
        }
        ui.separator();
        ui.label("Drag a slider or type a value: everything recomputes at once.");
        ui.label("Ctrl+Z / Ctrl+Shift+Z: undo / redo.");
    });
}

fn empty_spec() -> VehicleSpec {
    VehicleSpec {
        version: crate::model::SCENARIO_VERSION,
        title: String::new(),
        components: Vec::new(),
        connections: Vec::new(),
        bases: Vec::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        operation: None,
        migrated_from: None,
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

/// How long a PNG export waits for the renderer's frame before saying it did not come, ms.
const PNG_WAIT_MS: f64 = 10_000.0;

impl eframe::App for UamComfortApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.widget_rects.clear();
        self.handle_dropped_files(&ctx);
        self.poll_screenshot(&ctx, frame);
        self.handle_screenshot(&ctx);
        self.shortcuts(&ctx);
        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        egui::Panel::bottom("status").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                let s = &self.session;
                ui.small(format!(
                    "recompute {:.1} ms · {} recomputes · {} · renderer wgpu on {}",
                    s.recompute_ms, s.recomputes, s.origin, self.backend
                ));
                if let Some(e) = &s.error {
                    ui.colored_label(ui.visuals().error_fg_color, format!("model refused: {e}"));
                } else if !self.status.is_empty() {
                    ui.small(&self.status);
                }
                if s.error.is_none() && !s.warnings.is_empty() {
                    ui.colored_label(
                        ui.visuals().warn_fg_color,
                        format!("{} warning(s)", s.warnings.len()),
                    )
                    .on_hover_text(s.warnings.join("\n"));
                }
            });
        });
        egui::Panel::left("parameters")
            .resizable(true)
            .default_size(340.0)
            .show(ui, |ui| self.parameters(ui));
        egui::Panel::right("verdict")
            .resizable(true)
            .default_size(260.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.verdict(ui));
            });
        egui::CentralPanel::default().show(ui, |ui| self.central(ui));
        help::window(&ctx);
        import::window(self, &ctx);
        self.update_viewer();
        // Recompute at once on every change; record an undo step when the interaction ends.
        let now = platform::now_ms;
        let dragging = ctx.input(|i| i.pointer.any_down());
        self.session.refresh_with(&now, dragging);
        if !dragging {
            self.session.commit();
            self.autosave();
        }
        if self.tab == Tab::Modes || self.tab == Tab::TimeHistory {
            ctx.request_repaint();
        }
        self.frame_count += 1;
        hook::publish(&hook::with_marks(self.report(ctx.pixels_per_point()), &ctx));
    }
}

/// The universal file `name` read, if it holds measured functions (dataset 58) and no normal
/// modes (dataset 55): a record to rate rather than a component to import. A file that does not
/// read goes to the import dialog, which shows the reader's error.
fn measured_functions(name: &str, text: &str) -> Option<crate::import::uff::Uff> {
    use crate::import::inspect::Format;
    if Format::of_name(name) != Some(Format::Uff) {
        return None;
    }
    let uff = crate::import::uff::read_uff_str(name, text).ok()?;
    (uff.modes.is_empty() && !uff.functions.is_empty()).then_some(uff)
}
