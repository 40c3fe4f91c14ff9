//! The Measured tab's frequency-response overlay: a universal file's measured FRFs and
//! transmissibilities (dataset 58, function types 4 and 5) against the model's response from
//! one of the scenario's `inputs` to one of its `outputs` ([`crate::analyses::measured_frf`],
//! the computation `uam-comfort frf --measured` prints). The function, input and output are
//! chosen in the tab; the first input/output pair whose units match the file's is chosen on
//! open. The overlay is recomputed only when the model or the choice changes.

use eframe::egui;
use serde::Serialize;

use super::session::Results;
use super::views::{PlotData, log_grid_marks, log_label, log_log_plot, log_points};
use crate::analyses::measured_frf::{FrfComparison, FrfOverlay, check_units, overlay};
use crate::dynamics::signals::{resolve_input, resolve_output};
use crate::dynamics::state_space::{Input, Output};
use crate::import::uff::FrequencyFunction;

/// The choice that an overlay belongs to: (recompute, function, input, output).
type Key = (u64, usize, usize, usize);

/// A dropped file's frequency functions and the overlay chosen.
pub struct MeasuredFrfView {
    /// File name.
    pub file: String,
    /// Its FRFs and transmissibilities, file order.
    pub functions: Vec<FrequencyFunction>,
    /// Function shown (index into `functions`).
    pub function: usize,
    /// Model input (index into the scenario's `inputs`).
    pub input: usize,
    /// Model output (index into the scenario's `outputs`).
    pub output: usize,
    /// Whether `input` and `output` were chosen (once, on the first frame shown, or by the user;
    /// a new function chooses again).
    chosen: bool,
    cache: Option<(Key, Result<FrfOverlay, String>)>,
}

/// What the hook publishes about the overlay.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MeasuredFrfReport {
    /// File name.
    pub file: String,
    /// Function shown, from 1 in file order.
    pub function: usize,
    /// Functions in the file.
    pub functions: usize,
    /// "FRF" or "transmissibility".
    pub kind: String,
    /// Record 1 of the function.
    pub label: String,
    /// The model input's scenario name.
    pub input: String,
    /// The model output's scenario name.
    pub output: String,
    /// The comparison, when the overlay computed.
    pub comparison: Option<FrfComparison>,
    /// Why it did not.
    pub error: Option<String>,
}

/// Signals with their index in the scenario's list.
type Indexed<T> = Vec<(usize, T)>;

/// The scenario's inputs and outputs resolved on the assembled model (names that do not resolve
/// are left out of the choice).
fn signals(results: &Results) -> (Indexed<Input>, Indexed<Output>) {
    let (sys, spec) = (&results.system, &results.spec);
    let inputs = spec
        .inputs
        .iter()
        .enumerate()
        .filter_map(|(k, n)| Some((k, resolve_input(sys, "inputs", n).ok()?)))
        .collect();
    let outputs = spec
        .outputs
        .iter()
        .enumerate()
        .filter_map(|(k, n)| Some((k, resolve_output(sys, "outputs", n).ok()?)))
        .collect();
    (inputs, outputs)
}

impl MeasuredFrfView {
    /// The view of a file's functions (at least one).
    pub fn new(file: &str, functions: Vec<FrequencyFunction>) -> Self {
        Self {
            file: file.to_owned(),
            functions,
            function: 0,
            input: 0,
            output: 0,
            chosen: false,
            cache: None,
        }
    }

    /// The first input/output pair whose units match the function's (else the first pair).
    fn choose_pair(&mut self, results: &Results) {
        let (inputs, outputs) = signals(results);
        let Some(f) = self.functions.get(self.function) else {
            return;
        };
        let pair = inputs
            .iter()
            .flat_map(|(i, inp)| outputs.iter().map(move |(o, out)| (*i, inp, *o, out)))
            .find(|(_, inp, _, out)| check_units(f, inp, out).is_ok());
        (self.input, self.output) = pair.map_or((0, 0), |(i, _, o, _)| (i, o));
        self.chosen = true;
    }

    /// The overlay for the current model and choice (cached).
    fn overlay(&mut self, results: &Results, recompute: u64) -> &Result<FrfOverlay, String> {
        let key = (recompute, self.function, self.input, self.output);
        let value = match self.cache.take() {
            Some((k, v)) if k == key => v,
            _ => self.compute(results),
        };
        &self.cache.insert((key, value)).1
    }

    fn compute(&self, results: &Results) -> Result<FrfOverlay, String> {
        let (sys, spec) = (&results.system, &results.spec);
        let f = self
            .functions
            .get(self.function)
            .ok_or("no function chosen")?;
        let (Some(i), Some(o)) = (spec.inputs.get(self.input), spec.outputs.get(self.output))
        else {
            return Err(
                "the scenario declares no inputs or outputs to compare with: add them to its \
                 `inputs` and `outputs` (docs/scenario.md)"
                    .to_owned(),
            );
        };
        let input =
            resolve_input(sys, &format!("inputs[{}]", self.input), i).map_err(|e| e.to_string())?;
        let output = resolve_output(sys, &format!("outputs[{}]", self.output), o)
            .map_err(|e| e.to_string())?;
        overlay(sys, f, &input, &output).map_err(|e| e.to_string())
    }

    /// The hook's view of the overlay.
    pub fn report(&self, results: Option<&Results>) -> MeasuredFrfReport {
        let f = self.functions.get(self.function);
        let name = |list: Option<&Vec<String>>, k: usize| {
            list.and_then(|l| l.get(k)).cloned().unwrap_or_default()
        };
        let cached = self.cache.as_ref().map(|(_, v)| v);
        MeasuredFrfReport {
            file: self.file.clone(),
            function: self.function + 1,
            functions: self.functions.len(),
            kind: f.map_or("", FrequencyFunction::kind).to_owned(),
            label: f.map(|f| f.label.clone()).unwrap_or_default(),
            input: name(results.map(|r| &r.spec.inputs), self.input),
            output: name(results.map(|r| &r.spec.outputs), self.output),
            comparison: cached
                .and_then(|v| v.as_ref().ok())
                .map(|o| o.comparison.clone()),
            error: cached.and_then(|v| v.as_ref().err()).cloned(),
        }
    }

    /// The choice of function, input and output.
    fn pickers(&mut self, ui: &mut egui::Ui, results: &Results) {
        let spec = &results.spec;
        ui.horizontal_wrapped(|ui| {
            let labels: Vec<String> = self
                .functions
                .iter()
                .enumerate()
                .map(|(k, f)| format!("{}: {} '{}'", k + 1, f.kind(), f.label))
                .collect();
            let before = self.function;
            pick(
                ui,
                "measured_frf_function",
                "measured",
                &labels,
                &mut self.function,
            );
            if self.function != before {
                self.choose_pair(results);
            }
            pick(
                ui,
                "measured_frf_input",
                "model input",
                &spec.inputs,
                &mut self.input,
            );
            pick(
                ui,
                "measured_frf_output",
                "output",
                &spec.outputs,
                &mut self.output,
            );
        });
    }

    /// The tab's section: pickers, figures, magnitude and phase against frequency.
    pub fn ui(&mut self, ui: &mut egui::Ui, results: Option<&Results>, recompute: u64) -> PlotData {
        let Some(results) = results else {
            ui.label("no model to compare with yet");
            return PlotData::default();
        };
        if !self.chosen {
            self.choose_pair(results);
        }
        self.pickers(ui, results);
        let file = self.file.clone();
        let o = match self.overlay(results, recompute) {
            Ok(o) => o.clone(),
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, format!("not compared: {e}"));
                return PlotData::default();
            }
        };
        let c = &o.comparison;
        ui.label(format!(
            "{file}: FRAC {:.4} · largest magnitude difference {:.1} % · peak {:.3} Hz measured, \
             {:.3} Hz model (model/measured {:.3}) · {} points{}",
            c.frac,
            100.0 * c.max_magnitude_rel_diff,
            c.peak_measured_hz,
            c.peak_model_hz,
            c.peak_magnitude_ratio,
            c.points,
            if c.excluded_points > 0 {
                format!(" ({} at 0 Hz left out)", c.excluded_points)
            } else {
                String::new()
            }
        ));
        ui.small(format!("model: {}", o.method));
        plots(ui, &o)
    }
}

/// A combo box over `names` setting `value`.
fn pick(ui: &mut egui::Ui, id: &str, label: &str, names: &[String], value: &mut usize) {
    let shown = names.get(*value).cloned().unwrap_or_else(|| "–".to_owned());
    egui::ComboBox::new(id, label)
        .selected_text(shown)
        .width(240.0)
        .show_ui(ui, |ui| {
            for (k, n) in names.iter().enumerate() {
                ui.selectable_value(value, k, n);
            }
        });
}

/// Magnitude (log-log: the model a line, the measurement points) and phase.
fn plots(ui: &mut egui::Ui, o: &FrfOverlay) -> PlotData {
    let f = &o.frequencies_hz;
    let mag = |h: &[num_complex::Complex64]| h.iter().map(|v| v.norm()).collect::<Vec<_>>();
    let phase =
        |h: &[num_complex::Complex64]| h.iter().map(|v| v.arg().to_degrees()).collect::<Vec<_>>();
    let (mx, ma) = (mag(&o.measured), mag(&o.model));
    let (px, pa) = (phase(&o.measured), phase(&o.model));
    let h = (ui.available_height() - 16.0).max(120.0);
    log_log_plot("measured_frf_magnitude", "|H|", 0.62 * h).show(ui, |p| {
        p.line(egui_plot::Line::new("model", log_points(f, &ma)));
        p.points(egui_plot::Points::new("measured", log_points(f, &mx)).radius(2.0));
    });
    let lin_log = |y: &[f64]| -> egui_plot::PlotPoints<'static> {
        f.iter().zip(y).map(|(f, y)| [f.log10(), *y]).collect()
    };
    egui_plot::Plot::new("measured_frf_phase")
        .height(0.38 * h - 8.0)
        .x_axis_label("frequency, Hz")
        .x_axis_formatter(|m, _| log_label(m.value))
        .x_grid_spacer(log_grid_marks)
        .y_axis_label("phase, °")
        .allow_scroll(false)
        .show(ui, |p| {
            p.line(egui_plot::Line::new("model", lin_log(&pa)));
            p.points(egui_plot::Points::new("measured", lin_log(&px)).radius(2.0));
        });
    PlotData::from_series(
        &[
            "freq_hz",
            "measured_magnitude",
            "model_magnitude",
            "measured_phase_deg",
            "model_phase_deg",
        ],
        f,
        &[&mx, &ma, &px, &pa],
    )
}
