//! The Transient tab: a preset event (lift rotors stopping, spin-up, gust) or a dropped or
//! picked file simulated on the current scenario by the core (`analyses::transient`, exact
//! first-order hold), the seat acceleration with its 1 s running r.m.s. (weighted), the
//! ISO 2631-1 verdicts (a_w, MTVV, VDV, flags) and, for a schedule, a Campbell-style plot of its
//! lines over the coupled modes.
//!
//! Files (dropped on the window or picked while this tab is shown; the readers of
//! `uam-comfort simulate`):
//! - a load record, CSV `t,<input>,…` (`--loads`);
//! - a floor acceleration, CSV `t,ax,ay,az` or a universal file's dataset 58 (`--base-accel`),
//!   driving the scenario's only base;
//! - a load PSD, CSV `f,<input>,…` (`--load-psd`): the seat's response PSD and its weighted
//!   r.m.s., no time history.
//!
//! Run never freezes the UI: natively the run goes on a worker thread; in the browser (no
//! threads) the core's [`SeatTransientJob`] advances about [`FRAME_BUDGET`] multiply-adds per
//! frame (the discretisation, one matrix exponential, takes one frame). A progress bar and
//! Cancel show meanwhile, and the last result stays on screen until the new one replaces it.
//!
//! State lives in egui's temporary memory, so the app state type is untouched; a file arrives
//! through [`queue_file`] (the app's file routing) and is taken up at the next frame.

use std::sync::Arc;

use eframe::egui;
use egui_plot::{HLine, Legend, Line, Plot, PlotPoints};

use super::session::Results;
use crate::analyses::load_csv::{read_accel_file, read_psd_csv};
use crate::analyses::random_response::{SeatRandom, seat_random};
use crate::analyses::schedule::ScheduleSpec;
use crate::analyses::transient::{
    PresetEvent, SeatTransient, SeatTransientJob, base_accel_inputs, load_record_inputs,
    scenario_inputs,
};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::modes::ModeKind;
use crate::dynamics::node_motion::MotionReplay;
use crate::iso2631::Weighting;
use crate::iso2631::digital_filter::WeightingFilter;
use crate::iso2631::metrics::RUNNING_RMS_TAU_S;
use crate::model::VehicleSpec;

/// Most points drawn per curve.
const MAX_PLOT_POINTS: usize = 4000;

/// What a dropped or picked file is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FileKind {
    /// CSV `t,<input>,…`.
    Loads,
    /// CSV `t,ax,ay,az` or a universal file (dataset 58).
    FloorAccel,
    /// CSV `f,<input>,…`.
    LoadPsd,
}

impl FileKind {
    fn label(self) -> &'static str {
        match self {
            FileKind::Loads => "load record",
            FileKind::FloorAccel => "floor acceleration",
            FileKind::LoadPsd => "load PSD",
        }
    }

    /// The kind of a file by its name and header: a universal file is a floor acceleration; a
    /// CSV whose first column is `f` a PSD, whose other columns are all `ax`/`ay`/`az` a floor
    /// acceleration, else a load record (the reader names a wrong column).
    fn of(name: &str, text: &str) -> Self {
        use crate::import::inspect::Format;
        if Format::of_name(name) == Some(Format::Uff) {
            return FileKind::FloorAccel;
        }
        let header = text
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))
            .unwrap_or("");
        let fields: Vec<String> = header
            .split([',', ';', '\t'])
            .map(|f| f.trim().to_ascii_lowercase())
            .collect();
        match fields.first().map(String::as_str) {
            Some("f" | "freq_hz") => FileKind::LoadPsd,
            _ if fields.len() > 1
                && fields[1..]
                    .iter()
                    .all(|f| matches!(f.as_str(), "ax" | "ay" | "az")) =>
            {
                FileKind::FloorAccel
            }
            _ => FileKind::Loads,
        }
    }
}

/// A file given to the tab.
struct LoadedFile {
    name: String,
    text: String,
    kind: FileKind,
}

thread_local! {
    /// Files routed to the tab, taken up at its next frame.
    static PENDING: std::cell::RefCell<Vec<(String, String)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Whether the tab reads a file of this name (a CSV or a universal file).
pub fn accepts(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    [".csv", ".unv", ".uff"].iter().any(|e| lower.ends_with(e))
}

/// Hands a file to the tab (taken up at its next frame); returns the status line.
pub fn queue_file(name: &str, text: &str) -> String {
    let kind = FileKind::of(name, text);
    PENDING.with(|p| p.borrow_mut().push((name.to_owned(), text.to_owned())));
    format!("{name}: {} for the Transient tab (press Run)", kind.label())
}

#[derive(Clone, Default)]
struct TransientState {
    /// 0..3: a preset event; 3: the loaded file.
    event: usize,
    file: Option<Arc<LoadedFile>>,
    /// The last result (kept on screen while a new run goes on or after a cancel).
    result: Option<Arc<Result<Computed, String>>>,
    /// The run in progress.
    running: Option<Arc<Running>>,
    /// Shown under the buttons (a cancelled run).
    note: Option<String>,
    /// The scenario the last result was computed on.
    result_spec: Option<Arc<VehicleSpec>>,
}

/// What the tab asks of the app: replay the motion of its last run in the 3-D view.
pub struct ReplayRequest {
    /// The recorded frames.
    pub data: Arc<MotionReplay>,
    /// What was simulated.
    pub label: String,
    /// The scenario it was simulated on.
    pub spec: Arc<VehicleSpec>,
}

/// Frames per second of record kept for the replay.
const REPLAY_FRAMES_PER_S: f64 = 30.0;

/// What Run was pressed for.
#[derive(Clone)]
enum Request {
    /// A preset event and its schedule on the scenario of the run.
    Event(PresetEvent, ScheduleSpec),
    File(Arc<LoadedFile>),
}

/// A run's shared state: progress, the cancel flag, the result.
#[derive(Default)]
struct Shared {
    progress: f64,
    cancel: bool,
    done: Option<Result<Computed, String>>,
}

/// A run in progress: natively on a worker thread; in the browser (no threads) stepped in
/// chunks of about [`FRAME_BUDGET`] multiply-adds per frame.
struct Running {
    shared: std::sync::Mutex<Shared>,
    /// The scenario it runs on.
    spec: Arc<VehicleSpec>,
    /// The schedule of a preset event (published with the result for tests and scripts).
    schedule: Option<ScheduleSpec>,
    #[cfg(target_arch = "wasm32")]
    web: std::sync::Mutex<WebJob>,
}

/// What a run needs: the scenario, its system, the rigid-body modes of the system (the replay's
/// mean axes) and the request.
struct RunInput {
    spec: Arc<VehicleSpec>,
    sys: SecondOrderSystem,
    rigid: Vec<Vec<f64>>,
    req: Request,
}

#[cfg(target_arch = "wasm32")]
enum WebJob {
    Pending(Box<RunInput>),
    Stepping(String, Box<SeatTransientJob>),
    Finished,
}

/// Multiply-adds per frame of a run stepped on the UI thread (≈ 10–20 ms in WebAssembly).
const FRAME_BUDGET: usize = 20_000_000;

/// A job ready to step, or a result at once (a PSD needs no time stepping). One lives per run,
/// so the size difference of the variants does not matter.
#[allow(clippy::large_enum_variant)]
enum Prepared {
    Job(String, Box<SeatTransientJob>),
    Done(Computed),
}

/// Index of the loaded file among the sources.
const FILE_SOURCE: usize = PresetEvent::ALL.len();

#[allow(clippy::large_enum_variant)]
enum Computed {
    /// A time history.
    Transient(TransientRun),
    /// A load PSD's response.
    Random(String, SeatRandom),
}

struct TransientRun {
    label: String,
    run: SeatTransient,
    /// The motion of every node (taken out of `run`).
    replay: Option<Arc<MotionReplay>>,
    /// 1 s running r.m.s. of the Wk-weighted z acceleration (rectangular window).
    running_rms_z: Vec<f64>,
}

/// 1 s running r.m.s. (ISO 2631-1 §6.3.1, τ = 1 s, rectangular) of `x` weighted with `w`.
fn running_rms(x: &[f64], fs: f64, w: Weighting) -> Vec<f64> {
    let Ok(mut filter) = WeightingFilter::new(w, fs) else {
        return Vec::new();
    };
    let window = ((RUNNING_RMS_TAU_S * fs).round() as usize).max(1);
    let weighted: Vec<f64> = x.iter().map(|v| filter.process(*v)).collect();
    let mut sum = 0.0;
    weighted
        .iter()
        .enumerate()
        .map(|(k, v)| {
            sum += v * v;
            if k >= window {
                sum -= weighted[k - window] * weighted[k - window];
            }
            (sum.max(0.0) / window.min(k + 1) as f64).sqrt()
        })
        .collect()
}

fn with_running_rms(label: String, mut run: SeatTransient) -> Computed {
    let replay = run.motion.take().map(Arc::new);
    let running_rms_z = run.axes[2]
        .as_deref()
        .map(|z| running_rms(z, run.sample_rate_hz, Weighting::Wk))
        .unwrap_or_default();
    Computed::Transient(TransientRun {
        label,
        run,
        replay,
        running_rms_z,
    })
}

/// Builds the job of the request on the scenario (reads the file, discretises the state
/// space), recording the motion for a replay.
fn prepare(input: &RunInput) -> Result<Prepared, String> {
    let (spec, sys) = (&input.spec, &input.sys);
    let with_motion = |mut job: SeatTransientJob| -> Result<Box<SeatTransientJob>, String> {
        job.record_motion(sys, &input.rigid, REPLAY_FRAMES_PER_S)
            .map_err(|e| e.to_string())?;
        Ok(Box::new(job))
    };
    let f = match &input.req {
        Request::Event(event, schedule) => {
            let job = SeatTransientJob::schedule(spec, sys, schedule).map_err(|e| e.to_string())?;
            return Ok(Prepared::Job(event.label().to_owned(), with_motion(job)?));
        }
        Request::File(f) => f,
    };
    let in_file = |e: String| format!("{}: {e}", f.name);
    let label = format!("{} {}", f.kind.label(), f.name);
    let rec = match f.kind {
        FileKind::Loads => {
            load_record_inputs(spec, sys, &f.text).map_err(|e| in_file(e.to_string()))?
        }
        FileKind::FloorAccel => {
            let accel = read_accel_file(&f.name, &f.text)?;
            base_accel_inputs(spec, sys, None, &accel).map_err(|e| in_file(e.to_string()))?
        }
        FileKind::LoadPsd => {
            let (inputs, names) = scenario_inputs(spec, sys).map_err(|e| in_file(e.to_string()))?;
            let table =
                read_psd_csv(f.text.as_bytes(), &names).map_err(|e| in_file(e.to_string()))?;
            let r = seat_random(spec, sys, &inputs, &table).map_err(|e| in_file(e.to_string()))?;
            return Ok(Prepared::Done(Computed::Random(label, r)));
        }
    };
    let job = SeatTransientJob::record(spec, sys, rec).map_err(|e| in_file(e.to_string()))?;
    Ok(Prepared::Job(label, with_motion(job)?))
}

/// Samples per chunk of `job` within [`FRAME_BUDGET`].
fn chunk(job: &SeatTransientJob) -> usize {
    (FRAME_BUDGET / job.cost_per_sample().max(1)).max(16)
}

/// Advances `job` by one chunk: `Ok(job)` to go on, `Err(result)` at the end.
#[allow(clippy::result_large_err)]
fn step(
    label: &str,
    mut job: Box<SeatTransientJob>,
    shared: &std::sync::Mutex<Shared>,
) -> Result<Box<SeatTransientJob>, Result<Computed, String>> {
    let n = chunk(&job);
    match job.advance(n) {
        Ok(true) => {
            if let Ok(mut s) = shared.lock() {
                s.progress = job.progress();
            }
            Ok(job)
        }
        Ok(false) => Err(Ok(with_running_rms(label.to_owned(), job.finish()))),
        Err(e) => Err(Err(e.to_string())),
    }
}

/// Starts a run of `req` on the scenario of `results`.
fn start(results: &Results, req: Request, ctx: &egui::Context) -> Arc<Running> {
    let schedule = match &req {
        Request::Event(_, schedule) => Some(schedule.clone()),
        Request::File(_) => None,
    };
    let spec = Arc::new(results.spec.clone());
    let input = RunInput {
        spec: Arc::clone(&spec),
        sys: results.system.clone(),
        rigid: results
            .modal
            .modes
            .iter()
            .filter(|m| m.kind == ModeKind::RigidBody)
            .map(|m| m.shape.clone())
            .collect(),
        req,
    };
    let running = Arc::new(Running {
        shared: std::sync::Mutex::new(Shared::default()),
        spec,
        schedule,
        #[cfg(target_arch = "wasm32")]
        web: std::sync::Mutex::new(WebJob::Pending(Box::new(input))),
    });
    #[cfg(not(target_arch = "wasm32"))]
    {
        let run = Arc::clone(&running);
        let ctx = ctx.clone();
        std::thread::spawn(move || {
            let cancelled = || run.shared.lock().map(|s| s.cancel).unwrap_or(true);
            let done = match prepare(&input) {
                Err(e) => Err(e),
                Ok(Prepared::Done(c)) => Ok(c),
                Ok(Prepared::Job(label, first)) => {
                    let mut job = first;
                    loop {
                        if cancelled() {
                            return;
                        }
                        match step(&label, job, &run.shared) {
                            Ok(j) => job = j,
                            Err(r) => break r,
                        }
                        ctx.request_repaint();
                    }
                }
            };
            if let Ok(mut s) = run.shared.lock() {
                s.done = Some(done);
            }
            ctx.request_repaint();
        });
    }
    #[cfg(target_arch = "wasm32")]
    let _ = ctx;
    running
}

/// Browser: one frame's work on the run (build the job, or one chunk).
#[cfg(target_arch = "wasm32")]
fn web_step(run: &Running) {
    let Ok(mut web) = run.web.lock() else {
        return;
    };
    let next = match std::mem::replace(&mut *web, WebJob::Finished) {
        WebJob::Pending(input) => match prepare(&input) {
            Ok(Prepared::Job(label, job)) => WebJob::Stepping(label, job),
            Ok(Prepared::Done(c)) => {
                finish_with(run, Ok(c));
                WebJob::Finished
            }
            Err(e) => {
                finish_with(run, Err(e));
                WebJob::Finished
            }
        },
        WebJob::Stepping(label, job) => match step(&label, job, &run.shared) {
            Ok(j) => WebJob::Stepping(label, j),
            Err(r) => {
                finish_with(run, r);
                WebJob::Finished
            }
        },
        WebJob::Finished => WebJob::Finished,
    };
    *web = next;
}

#[cfg(target_arch = "wasm32")]
fn finish_with(run: &Running, r: Result<Computed, String>) {
    if let Ok(mut s) = run.shared.lock() {
        s.done = Some(r);
    }
}

/// Progress bar and Cancel of the run in progress; takes up its result when it is done.
fn running_ui(ui: &mut egui::Ui, state: &mut TransientState) {
    let Some(run) = state.running.clone() else {
        return;
    };
    #[cfg(target_arch = "wasm32")]
    web_step(&run);
    let (progress, done) = match run.shared.lock() {
        Ok(mut s) => (s.progress, s.done.take()),
        Err(_) => (0.0, Some(Err("the run failed".to_owned()))),
    };
    if let Some(r) = done {
        super::hook::publish_panel(ui.ctx(), "transient", published(&r, run.schedule.as_ref()));
        state.result = Some(Arc::new(r));
        state.result_spec = Some(Arc::clone(&run.spec));
        state.running = None;
        return;
    }
    ui.horizontal(|ui| {
        ui.add(
            egui::ProgressBar::new(progress as f32)
                .desired_width(240.0)
                .text(format!("simulating… {:.0} %", 100.0 * progress)),
        );
        let cancel = ui.button("Cancel");
        super::hook::mark_widget(ui.ctx(), "transient_cancel", cancel.rect);
        if cancel.clicked() {
            if let Ok(mut s) = run.shared.lock() {
                s.cancel = true;
            }
            state.running = None;
            state.note = Some("cancelled; the last result is kept".to_owned());
        }
    });
    ui.ctx().request_repaint();
}

/// A finished run as the results hook publishes it ([`super::hook::transient_state`]; a load
/// PSD's a_v; the reason a run failed).
fn published(r: &Result<Computed, String>, schedule: Option<&ScheduleSpec>) -> serde_json::Value {
    match r {
        Ok(Computed::Transient(c)) => super::hook::transient_state(&c.run, schedule),
        Ok(Computed::Random(label, r)) => {
            serde_json::json!({"random": label, "occupant": r.occupant, "a_v": r.a_v_m_s2})
        }
        Err(e) => serde_json::json!({ "error": e }),
    }
}

fn source_label(state: &TransientState, i: usize) -> String {
    match (PresetEvent::ALL.get(i), &state.file) {
        (Some(e), _) => e.label().to_owned(),
        (None, Some(f)) => format!("{}: {}", f.kind.label(), f.name),
        (None, None) => "no file".to_owned(),
    }
}

/// Takes up the files routed to the tab (the last one wins) and selects it.
fn take_pending(state: &mut TransientState) {
    if let Some((name, text)) = PENDING.with(|p| p.borrow_mut().drain(..).next_back()) {
        let kind = FileKind::of(&name, &text);
        state.file = Some(Arc::new(LoadedFile { name, text, kind }));
        state.event = FILE_SOURCE;
    }
}

/// The Transient tab; returns a replay the user asked for.
pub fn transient_ui(ui: &mut egui::Ui, results: Option<&Results>) -> Option<ReplayRequest> {
    let mut replay = None;
    let id = egui::Id::unique("transient_tab_state");
    let mut state: TransientState = ui.data_mut(|d| d.get_temp(id).unwrap_or_default());
    take_pending(&mut state);
    let n_sources = FILE_SOURCE + usize::from(state.file.is_some());
    state.event = state.event.min(n_sources - 1);
    ui.horizontal(|ui| {
        let l = ui.label("Event:").id;
        egui::ComboBox::from_id_salt("transient_event")
            .selected_text(source_label(&state, state.event))
            .show_ui(ui, |ui| {
                for i in 0..n_sources {
                    let label = source_label(&state, i);
                    ui.selectable_value(&mut state.event, i, label);
                }
            })
            .response
            .labelled_by(l);
        let idle = state.running.is_none();
        let run = ui.add_enabled(idle, egui::Button::new("Run"));
        super::hook::mark_widget(ui.ctx(), "transient_run", run.rect);
        if run.clicked()
            && let Some(r) = results
        {
            let req = match (PresetEvent::ALL.get(state.event), &state.file) {
                (Some(event), _) => Some(Request::Event(
                    *event,
                    event.schedule(&r.spec.operation_or_default()),
                )),
                (None, Some(f)) => Some(Request::File(Arc::clone(f))),
                (None, None) => None,
            };
            if let Some(req) = req {
                state.running = Some(start(r, req, ui.ctx()));
                state.note = None;
            }
        }
        if ui.button("Open a load file…").clicked()
            && let Err(e) = super::platform::request_open_file()
        {
            state.result = Some(Arc::new(Err(format!(
                "{e}; here: a load record (t,<input>…), a floor acceleration (t,ax,ay,az or .unv) \
                 or a load PSD (f,<input>…)"
            ))));
        }
    });
    ui.label("Exact first-order-hold simulation of the scenario as it was when Run was pressed. Drop a load record (CSV t,<input>…), a floor acceleration (CSV t,ax,ay,az or a .unv dataset 58) or a load PSD (CSV f,<input>…) here; the CLI runs the same (`uam-comfort simulate`).");
    running_ui(ui, &mut state);
    if let Some(n) = &state.note {
        ui.label(n);
    }
    match state.result.as_deref() {
        None if state.running.is_some() => {}
        None => {
            ui.label("Pick an event and press Run.");
        }
        Some(Err(e)) => {
            ui.colored_label(egui::Color32::from_rgb(200, 60, 60), e);
        }
        Some(Ok(Computed::Transient(c))) => {
            replay = replay_button_ui(ui, c, state.result_spec.as_ref(), results);
            show(ui, c, results);
        }
        Some(Ok(Computed::Random(label, r))) => random_ui(ui, label, r),
    }
    ui.data_mut(|d| d.insert_temp(id, state));
    replay
}

/// "Replay in the 3-D view", offered while the scenario is the one the run simulated (the frames
/// belong to its nodes).
fn replay_button_ui(
    ui: &mut egui::Ui,
    c: &TransientRun,
    run_spec: Option<&Arc<VehicleSpec>>,
    results: Option<&Results>,
) -> Option<ReplayRequest> {
    let data = c.replay.as_ref()?;
    let run_spec = run_spec?;
    let current = results.is_some_and(|r| r.spec == **run_spec);
    let mut request = None;
    ui.horizontal(|ui| {
        let b = ui.add_enabled(current, egui::Button::new("Replay in the 3-D view"));
        super::hook::mark_widget(ui.ctx(), "transient_replay", b.rect);
        if b.clicked() {
            request = Some(ReplayRequest {
                data: Arc::clone(data),
                label: c.label.clone(),
                spec: Arc::clone(run_spec),
            });
        }
        ui.label(if current {
            format!(
                "the motion of every node, {} frames, on the Modes tab",
                data.frames.len()
            )
        } else {
            "the scenario changed since this run: Run again to replay it".to_owned()
        });
    });
    request
}

/// A load PSD's result: weighted r.m.s. per axis, a_v, and the seat PSDs.
fn random_ui(ui: &mut egui::Ui, label: &str, r: &SeatRandom) {
    ui.label(format!(
        "{label} at {}: stationary random response, a_v = {:.3} m/s² (weighted r.m.s. from the response PSD Σ|H|²S)",
        r.occupant, r.a_v_m_s2
    ));
    for (i, psd) in r.psd.iter().enumerate() {
        if psd.is_some() {
            ui.monospace(format!(
                "{}: a_w {:.4} m/s²",
                ["x", "y", "z"][i],
                r.a_w_m_s2[i]
            ));
        }
    }
    Plot::new("transient_psd")
        .height((ui.available_height() - 16.0).max(100.0))
        .legend(Legend::default())
        .x_axis_label("frequency, Hz")
        .y_axis_label("(m/s²)²/Hz")
        .show(ui, |p| {
            for (i, psd) in r.psd.iter().enumerate() {
                if let Some(v) = psd {
                    let pts: PlotPoints = r.freq_hz.iter().zip(v).map(|(f, s)| [*f, *s]).collect();
                    p.line(Line::new(format!("seat a{} PSD", ["x", "y", "z"][i]), pts));
                }
            }
        });
}

fn verdict_ui(ui: &mut egui::Ui, c: &TransientRun) {
    match &c.run.rating {
        Ok(r) => {
            ui.label(format!(
                "{} at {}: {:.1} s at {} Hz — a_v = {:.3} m/s² ({}, paper: {}){}",
                c.label,
                c.run.occupant,
                r.duration_s,
                c.run.sample_rate_hz,
                r.a_v_m_s2,
                r.iso_comfort.label(),
                r.paper_level.label(),
                if c.run.modes_above_nyquist > 0 {
                    format!(
                        "; {} modes above Nyquist (exact, not resolved)",
                        c.run.modes_above_nyquist
                    )
                } else {
                    String::new()
                }
            ));
            for a in &r.axes {
                ui.monospace(format!(
                    "{} ({}): a_w {:.4} m/s², MTVV {}, VDV {:.4} m/s^1.75",
                    a.axis.name(),
                    a.weighting.name(),
                    a.metrics.a_w,
                    a.metrics
                        .mtvv
                        .map_or("–".to_owned(), |v| format!("{v:.4} m/s²")),
                    a.metrics.vdv
                ));
            }
            let flags: Vec<String> = r.flags.iter().map(ToString::to_string).collect();
            ui.label(if flags.is_empty() {
                "flags: none (basic method sufficient)".to_owned()
            } else {
                format!("flags: {} — judge by MTVV and VDV", flags.join("; "))
            });
        }
        Err(e) => {
            ui.label(format!("no rating: {e}"));
        }
    }
}

fn decimated(v: &[f64], fs: f64, t0: f64) -> PlotPoints<'static> {
    let step = (v.len() / MAX_PLOT_POINTS).max(1);
    v.iter()
        .enumerate()
        .step_by(step)
        .map(|(k, x)| [t0 + k as f64 / fs, *x])
        .collect()
}

fn show(ui: &mut egui::Ui, c: &TransientRun, results: Option<&Results>) {
    verdict_ui(ui, c);
    let (fs, t0) = (c.run.sample_rate_hz, c.run.t0_s);
    let h = if c.run.history.is_some() {
        (ui.available_height() - 16.0) / 2.0
    } else {
        ui.available_height() - 16.0
    };
    Plot::new("transient_seat")
        .height(h)
        .legend(Legend::default())
        .x_axis_label("time, s")
        .y_axis_label("m/s²")
        .show(ui, |p| {
            for (i, a) in c.run.axes.iter().enumerate() {
                if let Some(v) = a {
                    p.line(Line::new(
                        format!("a{}", ["x", "y", "z"][i]),
                        decimated(v, fs, t0),
                    ));
                }
            }
            if !c.running_rms_z.is_empty() {
                p.line(
                    Line::new(
                        "1 s running r.m.s., Wk z",
                        decimated(&c.running_rms_z, fs, t0),
                    )
                    .width(2.0),
                );
            }
        });
    if let Some(hist) = &c.run.history {
        campbell_ui(ui, hist, results, h);
    }
}

/// The schedule's lines `h · f(t)` against time over the coupled modes.
fn campbell_ui(
    ui: &mut egui::Ui,
    hist: &crate::analyses::schedule::LoadHistory,
    results: Option<&Results>,
    h: f32,
) {
    let f_max = hist.max_line_freq_hz().max(1.0) * 1.2;
    Plot::new("transient_campbell")
        .height(h)
        .legend(Legend::default())
        .x_axis_label("time, s")
        .y_axis_label("line frequency, Hz")
        .show(ui, |p| {
            for line in &hist.lines {
                let Some(Some(track)) = hist.tracks.get(line.rotor) else {
                    continue;
                };
                let pts: PlotPoints = (0..=200)
                    .map(|i| {
                        let t = hist.duration_s * f64::from(i) / 200.0;
                        [t, line.order * track.profile.speed_hz(t)]
                    })
                    .collect();
                p.line(Line::new(format!("{}P {}", line.order, line.node), pts));
            }
            if let Some(r) = results {
                for m in r
                    .modal
                    .modes
                    .iter()
                    .filter(|m| !m.rigid_body && m.frequency_hz <= f_max)
                {
                    p.hline(
                        HLine::new("coupled modes", m.frequency_hz)
                            .color(egui::Color32::from_gray(128))
                            .style(egui_plot::LineStyle::dotted_dense()),
                    );
                }
            }
        });
}
