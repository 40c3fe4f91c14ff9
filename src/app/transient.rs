//! The Transient tab: a preset event (lift rotors stopping, spin-up, gust) simulated on the
//! current scenario by the core (`analyses::transient::seat_transient`, exact first-order hold),
//! the seat acceleration with its 1 s running r.m.s. (weighted), the ISO 2631-1 verdicts (a_w,
//! MTVV, VDV, flags) and a Campbell-style plot of the schedule's lines over the coupled modes.
//! State lives in egui's temporary memory, so the app state type is untouched.

use std::sync::Arc;

use eframe::egui;
use egui_plot::{HLine, Legend, Line, Plot, PlotPoints};

use super::session::Results;
use crate::analyses::transient::{PresetEvent, SeatTransient, seat_transient};
use crate::iso2631::Weighting;
use crate::iso2631::digital_filter::WeightingFilter;
use crate::iso2631::metrics::RUNNING_RMS_TAU_S;

/// Most points drawn per curve.
const MAX_PLOT_POINTS: usize = 4000;

#[derive(Clone, Default)]
struct TransientState {
    event: usize,
    result: Option<Arc<Result<Computed, String>>>,
}

struct Computed {
    event: PresetEvent,
    run: SeatTransient,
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

fn compute(results: &Results, event: PresetEvent) -> Result<Computed, String> {
    let schedule = event.schedule(&results.spec.operation_or_default());
    let run =
        seat_transient(&results.spec, &results.system, &schedule).map_err(|e| e.to_string())?;
    let running_rms_z = run.axes[2]
        .as_deref()
        .map(|z| running_rms(z, run.sample_rate_hz, Weighting::Wk))
        .unwrap_or_default();
    Ok(Computed {
        event,
        run,
        running_rms_z,
    })
}

/// The Transient tab.
pub fn transient_ui(ui: &mut egui::Ui, results: Option<&Results>) {
    let id = egui::Id::unique("transient_tab_state");
    let mut state: TransientState = ui.data_mut(|d| d.get_temp(id).unwrap_or_default());
    ui.horizontal(|ui| {
        ui.label("Event:");
        egui::ComboBox::from_id_salt("transient_event")
            .selected_text(PresetEvent::ALL[state.event.min(2)].label())
            .show_ui(ui, |ui| {
                for (i, e) in PresetEvent::ALL.iter().enumerate() {
                    ui.selectable_value(&mut state.event, i, e.label());
                }
            });
        let run = ui.button("Run");
        super::hook::mark_widget(ui.ctx(), "transient_run", run.rect);
        if run.clicked()
            && let Some(r) = results
        {
            let event = PresetEvent::ALL[state.event.min(2)];
            let computed = compute(r, event);
            let published = match &computed {
                Ok(c) => super::hook::transient_state(
                    &c.run,
                    &event.schedule(&r.spec.operation_or_default()),
                ),
                Err(e) => serde_json::json!({ "error": e }),
            };
            super::hook::publish_panel(ui.ctx(), "transient", published);
            state.result = Some(Arc::new(computed));
        }
    });
    ui.label("Exact first-order-hold simulation of the scenario as it was when Run was pressed; the CLI runs any schedule or load record (`uam-comfort simulate`).");
    match state.result.as_deref() {
        None => {
            ui.label("Pick an event and press Run.");
        }
        Some(Err(e)) => {
            ui.colored_label(egui::Color32::from_rgb(200, 60, 60), e);
        }
        Some(Ok(c)) => show(ui, c, results),
    }
    ui.data_mut(|d| d.insert_temp(id, state));
}

fn verdict_ui(ui: &mut egui::Ui, c: &Computed) {
    match &c.run.rating {
        Ok(r) => {
            ui.label(format!(
                "{} at {}: {:.1} s at {} Hz — a_v = {:.3} m/s² ({}, paper: {}){}",
                c.event.label(),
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

fn decimated(v: &[f64], fs: f64) -> PlotPoints<'static> {
    let step = (v.len() / MAX_PLOT_POINTS).max(1);
    v.iter()
        .enumerate()
        .step_by(step)
        .map(|(k, x)| [k as f64 / fs, *x])
        .collect()
}

fn show(ui: &mut egui::Ui, c: &Computed, results: Option<&Results>) {
    verdict_ui(ui, c);
    let fs = c.run.sample_rate_hz;
    let h = (ui.available_height() - 16.0) / 2.0;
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
                        decimated(v, fs),
                    ));
                }
            }
            if !c.running_rms_z.is_empty() {
                p.line(
                    Line::new("1 s running r.m.s., Wk z", decimated(&c.running_rms_z, fs))
                        .width(2.0),
                );
            }
        });
    campbell_ui(ui, c, results, h);
}

/// The schedule's lines `h · f(t)` against time over the coupled modes.
fn campbell_ui(ui: &mut egui::Ui, c: &Computed, results: Option<&Results>, h: f32) {
    let hist = &c.run.history;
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
