//! The Calibrate panel: fit the scenario's parameters to measured or published modes with the
//! core's [`crate::analyses::calibration::calibrate`], compare before and after (frequencies, MAC,
//! the comfort verdict), then accept (one undo step through the session's edit history) or
//! discard.
//!
//! Targets are typed in (frequency, kind, label) or loaded from a targets file in the CLI's
//! format (`uam-comfort calibrate SCENARIO --targets T.json`), pasted or dropped on the window.
//! The parameters offered are the current scenario's numbers by the validator's field path. The
//! Wan-Schimmels occupant has no fields in the file; freeing one of its Table 3 parameters writes
//! the occupant out as `four_mass` with the Table 3 values (the same model) first.
//!
//! Natively the calibration runs on a worker thread; in the browser (wasm32 has no threads) it
//! takes one Levenberg-Marquardt iteration per frame ([`Calibration::step`]). Either way the
//! panel shows "running…" with the accepted iterations and the residual so far, and the app
//! keeps repainting.

use crate::analyses::calibration::targets::{ModeTarget, ParameterSpec, TargetKind, Targets};
use crate::analyses::calibration::{Calibration, CalibrationOptions, CalibrationResult, Status};
use crate::model::VehicleSpec;
use crate::model::components::{FourMassSpec, OccupantSpec};
use eframe::egui;
use serde_json::Value;
use std::collections::BTreeMap;

/// One typed target.
#[derive(Clone, Debug)]
struct TargetRow {
    /// The frequency as typed, Hz.
    freq_text: String,
    /// Everything else (the frequency is parsed from `freq_text` at run time).
    target: ModeTarget,
}

impl Default for TargetRow {
    fn default() -> Self {
        Self {
            freq_text: String::new(),
            target: ModeTarget {
                frequency_hz: f64::NAN,
                kind: TargetKind::Undamped,
                label: None,
                shape: None,
                weight: None,
                symmetry: None,
                component: None,
            },
        }
    }
}

/// A freed parameter's bounds.
#[derive(Clone, Debug, PartialEq)]
struct Bounds {
    min: f64,
    max: f64,
}

/// One offered parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// Validator field path.
    pub path: String,
    /// Its current value.
    pub value: f64,
}

/// Worst a_v of one flight condition, before or after.
#[derive(Clone, Debug, PartialEq)]
pub struct ConditionVerdict {
    /// Flight condition.
    pub flight: String,
    /// Worst occupant.
    pub occupant: String,
    /// Its a_v, m/s².
    pub a_v_m_s2: f64,
    /// The paper's comfort level.
    pub level: String,
}

/// A finished calibration awaiting accept or discard.
pub struct Outcome {
    /// The core's result.
    pub result: CalibrationResult,
    /// The updated scenario.
    pub spec: VehicleSpec,
    /// The scenario it started from.
    pub from: VehicleSpec,
    /// Verdict per flight condition before and after.
    pub verdict: Vec<(ConditionVerdict, ConditionVerdict)>,
}

type Reply = Result<Outcome, String>;

/// What the worker says.
#[cfg(not(target_arch = "wasm32"))]
enum Message {
    /// Accepted iterations and the residual so far.
    Progress(usize, f64),
    /// The end.
    Done(Box<Reply>),
}

/// A run in progress.
struct Job {
    #[cfg(target_arch = "wasm32")]
    from: VehicleSpec,
    #[cfg(not(target_arch = "wasm32"))]
    rx: std::sync::mpsc::Receiver<Message>,
    /// The scenario and targets before the first frame, then the iteration (browser).
    #[cfg(target_arch = "wasm32")]
    state: WebJob,
}

#[cfg(target_arch = "wasm32")]
enum WebJob {
    Pending(Value, Targets),
    Stepping(Box<Calibration>),
    Failed,
}

/// The panel's state.
#[derive(Default)]
pub struct Calibrate {
    rows: Vec<TargetRow>,
    free: BTreeMap<String, Bounds>,
    /// Pasted targets file.
    pasted: String,
    /// Dropped universal files give target modes (dataset 55) instead of a component.
    uff_targets: bool,
    /// Node map, one `<component>/<node>=<file node>` per line.
    node_map: String,
    /// The last universal file given (name, text), re-read when the node map changes.
    uff: Option<(String, String)>,
    /// Last message (errors in the error colour).
    message: Option<(bool, String)>,
    running: Option<Job>,
    /// Accepted iterations and residual of the run in progress.
    progress: Option<(usize, f64)>,
    /// The last result.
    pub outcome: Option<Outcome>,
}

/// Whether a file name is a universal file (`.unv`, `.uff`).
pub fn is_uff(name: &str) -> bool {
    crate::import::inspect::Format::of_name(name) == Some(crate::import::inspect::Format::Uff)
}

/// Whether `text` is a targets file (`modes` and `parameters`, no `components`).
pub fn is_targets(text: &str) -> bool {
    serde_json::from_str::<Value>(text).is_ok_and(|v| {
        v.get("modes").is_some() && v.get("parameters").is_some() && v.get("components").is_none()
    })
}

/// Numbers of one JSON object as `(prefix.key, value)`; arrays of objects recurse (`key[i]`).
fn numbers(prefix: &str, v: &Value, out: &mut Vec<Candidate>) {
    let Some(obj) = v.as_object() else { return };
    for (k, x) in obj {
        let p = format!("{prefix}.{k}");
        match x {
            Value::Number(n) if k != "elements_per_segment" => {
                if let Some(value) = n.as_f64().filter(|v| *v > 0.0) {
                    out.push(Candidate { path: p, value });
                }
            }
            Value::Array(items) if k == "modes" || k == "sections" || k == "point_masses" => {
                for (i, it) in items.iter().enumerate() {
                    let mut inner = Vec::new();
                    numbers(&format!("{p}[{i}]"), it, &mut inner);
                    out.extend(inner.into_iter().filter(|c| !c.path.contains(".shape")));
                }
            }
            Value::Array(items)
                if k.ends_with("_n_m") || k.ends_with("_n_s_m") || k.ends_with("_kg") =>
            {
                for (i, it) in items.iter().enumerate() {
                    if let Some(value) = it.as_f64().filter(|v| *v > 0.0) {
                        out.push(Candidate {
                            path: format!("{p}[{i}]"),
                            value,
                        });
                    }
                }
            }
            Value::Object(_) if k == "occupant" => numbers(&p, x, out),
            _ => {}
        }
    }
}

/// `scenario` with every Wan-Schimmels occupant written out as `four_mass` (Table 3: the same
/// model with its parameters in the file).
fn with_explicit_occupants(scenario: &Value) -> Value {
    let mut v = scenario.clone();
    let table3 = serde_json::to_value(OccupantSpec::FourMass(FourMassSpec::table3()));
    if let (Some(cs), Ok(t3)) = (
        v.get_mut("components").and_then(Value::as_array_mut),
        table3,
    ) {
        for c in cs {
            if c["kind"] == "seat" && c["occupant"]["kind"] == "wan_schimmels" {
                c["occupant"] = t3.clone();
            }
        }
    }
    v
}

/// The parameters offered for a scenario, by validator path (occupants of Table 3 included).
pub fn candidates(spec: &VehicleSpec) -> Vec<Candidate> {
    let Ok(v) = serde_json::to_value(spec) else {
        return Vec::new();
    };
    let v = with_explicit_occupants(&v);
    let mut out = Vec::new();
    for (i, c) in v["components"].as_array().into_iter().flatten().enumerate() {
        let kind = c["kind"].as_str().unwrap_or("component");
        numbers(&format!("components[{i}].{kind}"), c, &mut out);
    }
    out
}

/// Worst a_v per flight condition of `spec`.
fn verdict(spec: &VehicleSpec) -> Result<Vec<ConditionVerdict>, String> {
    use crate::analyses::{report::report, seat_response::coupled_modes};
    let sys = crate::dynamics::assembly::assemble(spec)
        .map_err(|e| e.to_string())?
        .system;
    let modes = coupled_modes(&sys).map_err(|e| e.to_string())?;
    let r = report(spec, &sys, &modes).map_err(|e| e.to_string())?;
    Ok(r.conditions
        .iter()
        .map(|c| {
            let worst = c.occupants.iter().find(|o| o.occupant == c.worst_occupant);
            ConditionVerdict {
                flight: c.flight.name.clone(),
                occupant: c.worst_occupant.clone(),
                a_v_m_s2: c.worst_a_v_m_s2,
                level: worst.map_or(String::new(), |o| o.paper_level.clone()),
            }
        })
        .collect())
}

/// The calibration's outcome with both models rated.
fn conclude(from: VehicleSpec, result: CalibrationResult) -> Reply {
    let json = serde_json::to_string(&result.scenario).map_err(|e| e.to_string())?;
    let spec = super::session::parse_scenario("calibrated scenario", &json)?;
    let before = verdict(&from)?;
    let after = verdict(&spec)?;
    Ok(Outcome {
        verdict: before.into_iter().zip(after).collect(),
        result,
        spec,
        from,
    })
}

/// The worker: iterates, reporting progress, then rates both models.
#[cfg(not(target_arch = "wasm32"))]
fn work(
    from: VehicleSpec,
    scenario: &Value,
    targets: &Targets,
    tx: &std::sync::mpsc::Sender<Message>,
    ctx: &egui::Context,
) -> Reply {
    let mut c = Calibration::new(scenario, targets, &CalibrationOptions::default())
        .map_err(|e| e.to_string())?;
    while c.step().map_err(|e| e.to_string())? {
        let (n, r) = c.progress();
        let _ = tx.send(Message::Progress(n, r));
        ctx.request_repaint();
    }
    conclude(from, c.finish())
}

impl Calibrate {
    /// Loads a targets file (typed rows and ticked parameters are replaced); returns the status.
    pub fn load(&mut self, name: &str, text: &str) -> String {
        match crate::analyses::calibration::targets::parse(text) {
            Ok(t) => {
                self.rows = t
                    .modes
                    .into_iter()
                    .map(|m| TargetRow {
                        freq_text: m.frequency_hz.to_string(),
                        target: m,
                    })
                    .collect();
                self.free = t
                    .parameters
                    .into_iter()
                    .map(|p| {
                        (
                            p.path,
                            Bounds {
                                min: p.min,
                                max: p.max,
                            },
                        )
                    })
                    .collect();
                let msg = format!(
                    "{name}: {} target(s), {} parameter(s) (see Calibrate)",
                    self.rows.len(),
                    self.free.len()
                );
                self.message = Some((false, msg.clone()));
                msg
            }
            Err(e) => {
                let msg = format!("{name}: {e}");
                self.message = Some((true, msg.clone()));
                msg
            }
        }
    }

    /// Whether dropped universal files are for the panel (its "test modes" switch).
    pub fn takes_uff(&self) -> bool {
        self.uff_targets
    }

    /// Reads a universal file's dataset-55 modes as the targets with the panel's node map
    /// ([`crate::analyses::calibration::uff_targets`]): the typed rows are replaced, the ticked
    /// parameters kept; the file is kept so that a corrected node map can re-read it. Returns
    /// the status.
    pub fn load_uff(&mut self, name: &str, text: &str) -> String {
        self.uff = Some((name.to_owned(), text.to_owned()));
        let (is_error, msg) = match self.read_uff(name, text) {
            Ok(modes) => {
                let n = modes.len();
                self.rows = modes
                    .into_iter()
                    .map(|m| TargetRow {
                        freq_text: m.frequency_hz.to_string(),
                        target: m,
                    })
                    .collect();
                (
                    false,
                    format!("{name}: {n} test mode(s) as targets (see Calibrate)"),
                )
            }
            Err(e) => (true, e),
        };
        self.message = Some((is_error, msg.clone()));
        msg
    }

    fn read_uff(&self, name: &str, text: &str) -> Result<Vec<ModeTarget>, String> {
        use crate::analyses::calibration::uff_targets::{parse_node_map_entry, targets_from_uff};
        let map = self
            .node_map
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
            .map(|(i, l)| {
                parse_node_map_entry(l).map_err(|e| format!("node map line {}: {e}", i + 1))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let uff = crate::import::uff::read_uff_str(name, text).map_err(|e| e.to_string())?;
        targets_from_uff(&uff, &map).map_err(|e| e.to_string())
    }

    /// Whether a calibration is running.
    pub fn is_running(&self) -> bool {
        self.running.is_some()
    }

    /// The targets as the core takes them (field path of the first bad entry otherwise).
    fn targets(&self) -> Result<Targets, String> {
        let modes = self
            .rows
            .iter()
            .enumerate()
            .map(|(t, r)| {
                let f: f64 = r.freq_text.trim().parse().map_err(|_| {
                    format!("modes[{t}].frequency_hz: '{}' is not a number", r.freq_text)
                })?;
                Ok(ModeTarget {
                    frequency_hz: f,
                    ..r.target.clone()
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        let parameters = self
            .free
            .iter()
            .map(|(p, b)| ParameterSpec {
                path: p.clone(),
                min: b.min,
                max: b.max,
                tied: Vec::new(),
            })
            .collect();
        Ok(Targets { modes, parameters })
    }

    /// Starts a run on `spec` (errors go to the message line).
    fn start(&mut self, spec: &VehicleSpec, ctx: &egui::Context) {
        let prepared = self.targets().and_then(|t| {
            let v = serde_json::to_value(spec).map_err(|e| e.to_string())?;
            // Occupant parameters exist in the file only as `four_mass`.
            let v = if t.parameters.iter().any(|p| p.path.contains(".occupant.")) {
                with_explicit_occupants(&v)
            } else {
                v
            };
            Ok((v, t))
        });
        let (scenario, targets) = match prepared {
            Ok(x) => x,
            Err(e) => {
                self.message = Some((true, e));
                return;
            }
        };
        self.outcome = None;
        self.message = None;
        self.progress = None;
        let from = spec.clone();
        #[cfg(not(target_arch = "wasm32"))]
        {
            let (tx, rx) = std::sync::mpsc::channel();
            let ctx = ctx.clone();
            std::thread::spawn(move || {
                let reply = work(from, &scenario, &targets, &tx, &ctx);
                let _ = tx.send(Message::Done(Box::new(reply)));
                ctx.request_repaint();
            });
            self.running = Some(Job { rx });
        }
        #[cfg(target_arch = "wasm32")]
        {
            ctx.request_repaint();
            self.running = Some(Job {
                from,
                state: WebJob::Pending(scenario, targets),
            });
        }
    }

    fn finish(&mut self, reply: Reply) {
        self.running = None;
        self.progress = None;
        match reply {
            Ok(o) => self.outcome = Some(o),
            Err(e) => self.message = Some((true, format!("not calibrated: {e}"))),
        }
    }

    /// Takes the worker's messages.
    #[cfg(not(target_arch = "wasm32"))]
    fn poll(&mut self, ctx: &egui::Context) {
        use std::sync::mpsc::TryRecvError;
        let Some(job) = &self.running else { return };
        loop {
            match job.rx.try_recv() {
                Ok(Message::Progress(n, r)) => self.progress = Some((n, r)),
                Ok(Message::Done(reply)) => return self.finish(*reply),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => {
                    return self.finish(Err("the calibration stopped unexpectedly".into()));
                }
            }
        }
        ctx.request_repaint_after(std::time::Duration::from_millis(100));
    }

    /// One iteration per frame (the frame of the click has shown "running…" already).
    #[cfg(target_arch = "wasm32")]
    fn poll(&mut self, ctx: &egui::Context) {
        let Some(job) = &mut self.running else { return };
        ctx.request_repaint();
        let state = std::mem::replace(&mut job.state, WebJob::Failed);
        let next = match state {
            WebJob::Pending(scenario, targets) => {
                Calibration::new(&scenario, &targets, &CalibrationOptions::default())
                    .map(|c| WebJob::Stepping(Box::new(c)))
            }
            WebJob::Stepping(mut c) => match c.step() {
                Ok(true) => {
                    self.progress = Some(c.progress());
                    Ok(WebJob::Stepping(c))
                }
                Ok(false) => {
                    let from = job.from.clone();
                    return self.finish(conclude(from, c.finish()));
                }
                Err(e) => Err(e),
            },
            WebJob::Failed => return,
        };
        match next {
            Ok(state) => job.state = state,
            Err(e) => self.finish(Err(e.to_string())),
        }
    }

    /// The panel; `spec` is the scenario being edited (an accepted calibration replaces it).
    pub fn ui(&mut self, ui: &mut egui::Ui, spec: &mut VehicleSpec) {
        self.poll(ui.ctx());
        ui.small(
            "Fit free parameters to measured or published modes (bounded Levenberg-Marquardt). \
             Drop or paste a targets file in the CLI's format, or type targets.",
        );
        self.targets_ui(ui);
        ui.separator();
        self.parameters_ui(ui, spec);
        ui.separator();
        let can_run = !self.is_running() && !self.rows.is_empty() && !self.free.is_empty();
        ui.horizontal(|ui| {
            let run = ui.add_enabled(can_run, egui::Button::new("Run calibration"));
            super::hook::mark_widget(ui.ctx(), "calibrate_run", run.rect);
            if run.clicked() {
                self.start(spec, ui.ctx());
            }
            if self.is_running() {
                ui.spinner();
                ui.label("running…");
                if let Some((n, r)) = self.progress {
                    ui.small(format!("{n} iteration(s), residual {r:.3e}"));
                }
            }
        });
        if let Some((is_error, m)) = &self.message {
            if *is_error {
                ui.colored_label(ui.visuals().error_fg_color, m);
            } else {
                ui.small(m);
            }
        }
        self.outcome_ui(ui, spec);
        let state = super::hook::calibrate_state(
            self.is_running(),
            self.message.as_ref().map(|(_, m)| m.as_str()),
            self.outcome.as_ref().map(|o| &o.result),
        );
        super::hook::publish_panel(ui.ctx(), "calibrate", state);
    }

    fn targets_ui(&mut self, ui: &mut egui::Ui) {
        ui.strong("Target modes");
        let mut remove = None;
        for (t, row) in self.rows.iter_mut().enumerate() {
            ui.horizontal(|ui| {
                let l = ui.label(format!("target {}", t + 1)).id;
                ui.add(egui::TextEdit::singleline(&mut row.freq_text).desired_width(60.0))
                    .labelled_by(l);
                ui.label("Hz");
                egui::ComboBox::from_id_salt(("calib_kind", t))
                    .selected_text(kind_name(row.target.kind))
                    .show_ui(ui, |ui| {
                        for k in [TargetKind::Undamped, TargetKind::Damped, TargetKind::Peak] {
                            ui.selectable_value(&mut row.target.kind, k, kind_name(k));
                        }
                    });
                let mut label = row.target.label.clone().unwrap_or_default();
                if ui
                    .add(
                        egui::TextEdit::singleline(&mut label)
                            .hint_text("label")
                            .desired_width(70.0),
                    )
                    .changed()
                {
                    row.target.label = (!label.is_empty()).then_some(label);
                }
                if row.target.shape.is_some() {
                    ui.small("shape");
                }
                if ui.small_button("remove").clicked() {
                    remove = Some(t);
                }
            });
        }
        if let Some(t) = remove {
            self.rows.remove(t);
        }
        ui.horizontal(|ui| {
            if ui.button("Add target").clicked() {
                self.rows.push(TargetRow::default());
            }
            if ui.button("Clear").clicked() {
                self.rows.clear();
                self.free.clear();
            }
        });
        self.uff_ui(ui);
        ui.collapsing("Paste a targets file", |ui| {
            ui.add(
                egui::TextEdit::multiline(&mut self.pasted)
                    .desired_rows(3)
                    .hint_text(r#"{"modes": [...], "parameters": [...]}"#),
            );
            if ui.button("Load targets").clicked() {
                let text = self.pasted.clone();
                self.load("pasted targets", &text);
            }
        });
    }

    /// Test modes from a universal file: the switch that routes dropped `.unv`/`.uff` files
    /// here, the node map, and re-reading the file with a corrected map.
    fn uff_ui(&mut self, ui: &mut egui::Ui) {
        ui.checkbox(
            &mut self.uff_targets,
            "Dropped .unv/.uff files give test modes (dataset 55), not a component",
        );
        if !self.uff_targets {
            return;
        }
        ui.small(
            "Node map: one <component>/<node>=<file node> per line (every node of the file's \
             modes). A mode with damping ratio ζ > 0 is a damped target f_n√(1−ζ²), else undamped.",
        );
        let label = ui.label("Node map").id;
        ui.add(
            egui::TextEdit::multiline(&mut self.node_map)
                .desired_rows(3)
                .hint_text("pilot/seat=1\npilot/head=5"),
        )
        .labelled_by(label);
        if let Some((name, text)) = self.uff.clone()
            && ui.button(format!("Re-read {name} with this map")).clicked()
        {
            self.load_uff(&name, &text);
        }
    }

    fn parameters_ui(&mut self, ui: &mut egui::Ui, spec: &VehicleSpec) {
        ui.strong("Free parameters (bounds)");
        let offered = candidates(spec);
        // Paths from a loaded file that the scenario does not offer stay listed (the core
        // refuses them with the reason if they do not exist).
        let extra: Vec<String> = self
            .free
            .keys()
            .filter(|p| !offered.iter().any(|c| &&c.path == p))
            .cloned()
            .collect();
        egui::ScrollArea::vertical()
            .id_salt("calib_params")
            .max_height(220.0)
            .show(ui, |ui| {
                for c in &offered {
                    self.parameter_row(ui, &c.path, Some(c.value));
                }
                for p in &extra {
                    self.parameter_row(ui, p, None);
                }
            });
    }

    fn parameter_row(&mut self, ui: &mut egui::Ui, p: &str, value: Option<f64>) {
        let mut ticked = self.free.contains_key(p);
        ui.horizontal_wrapped(|ui| {
            let r = ui.checkbox(&mut ticked, p);
            if let Some(v) = value {
                r.on_hover_text(format!("current value {v}"));
            }
            if let Some(b) = self.free.get_mut(p) {
                let speed = (b.max - b.min).abs().max(1e-9) * 1e-3;
                ui.add(egui::DragValue::new(&mut b.min).speed(speed).prefix("min "));
                ui.add(egui::DragValue::new(&mut b.max).speed(speed).prefix("max "));
            }
        });
        match (ticked, self.free.contains_key(p)) {
            (true, false) => {
                let v = value.unwrap_or(1.0);
                self.free.insert(
                    p.to_owned(),
                    Bounds {
                        min: v / 10.0,
                        max: v * 10.0,
                    },
                );
            }
            (false, true) => {
                self.free.remove(p);
            }
            _ => {}
        }
    }

    fn outcome_ui(&mut self, ui: &mut egui::Ui, spec: &mut VehicleSpec) {
        let Some(o) = &self.outcome else { return };
        result_ui(ui, o);
        let current = *spec == o.from;
        if !current {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                "the scenario changed since this run: run again to accept",
            );
        }
        let mut done = false;
        ui.horizontal(|ui| {
            let accept = ui.add_enabled(current, egui::Button::new("Accept"));
            super::hook::mark_widget(ui.ctx(), "calibrate_accept", accept.rect);
            if accept.clicked() {
                *spec = o.spec.clone();
                done = true;
            }
            if ui.button("Discard").clicked() {
                done = true;
            }
        });
        if done {
            self.outcome = None;
        }
    }
}

/// Status, targets before and after, parameters and the verdict change of a result.
fn result_ui(ui: &mut egui::Ui, o: &Outcome) {
    let r = &o.result;
    ui.separator();
    let status = match r.status {
        Status::Converged => "converged",
        Status::Undetermined => "undetermined: the targets do not determine every parameter",
        Status::MaxIterations => "iteration limit reached",
    };
    ui.strong(format!(
        "{status}: {} iteration(s), residual {:.3e} -> {:.3e}, worst error {:.3} %",
        r.iterations,
        r.initial_residual,
        r.residual,
        100.0 * r.max_relative_error
    ));
    if !r.identifiability.undetermined.is_empty() {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            format!(
                "undetermined: {}",
                r.identifiability.undetermined.join(", ")
            ),
        );
    }
    egui::Grid::new("calib_modes").striped(true).show(ui, |ui| {
        for h in ["target", "Hz", "before", "after", "MAC", "mode"] {
            ui.strong(h);
        }
        ui.end_row();
        for m in &r.modes {
            ui.label(m.label.as_deref().unwrap_or(kind_name(m.kind)));
            ui.label(format!("{:.3}", m.target_hz));
            ui.label(format!("{:.3}", m.initial_model_hz));
            ui.label(format!(
                "{:.3} ({:+.2} %)",
                m.model_hz,
                100.0 * m.relative_error
            ));
            ui.label(m.mac.map_or("-".to_owned(), |v| format!("{v:.3}")));
            ui.small(&m.model_label);
            ui.end_row();
        }
    });
    egui::Grid::new("calib_params_result")
        .striped(true)
        .show(ui, |ui| {
            for p in &r.parameters {
                ui.small(&p.path);
                ui.label(format!(
                    "{:.6} -> {:.6}{}",
                    p.initial,
                    p.final_value,
                    if p.at_bound { " (at bound)" } else { "" }
                ));
                ui.end_row();
            }
        });
    ui.strong("Verdict (worst seat a_v)");
    for (b, a) in &o.verdict {
        ui.label(format!(
            "{}: {} {:.3} -> {} {:.3} m/s² ({} -> {})",
            b.flight, b.occupant, b.a_v_m_s2, a.occupant, a.a_v_m_s2, b.level, a.level
        ));
    }
    if !r.identifiability.poorly_determined.is_empty() {
        ui.small(format!(
            "poorly determined: {}",
            r.identifiability.poorly_determined.join(", ")
        ));
    }
}

fn kind_name(k: TargetKind) -> &'static str {
    match k {
        TargetKind::Undamped => "undamped",
        TargetKind::Damped => "damped",
        TargetKind::Peak => "peak",
    }
}
