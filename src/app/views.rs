//! The plot views. egui_plot has linear axes only: log axes are drawn in log10 coordinates with
//! our own tick labels (decades and 2×, 5× marks).

use super::session::Results;
use crate::analyses::desync::Desync;
use crate::analyses::phases::PhaseSensitivity;
use crate::analyses::report::OccupantSpectrum;
use crate::iso2631::comfort::STANDARD_GRAVITY_M_S2;
use crate::iso2631::evaluation::SpectralLine;
use eframe::egui;
use egui_plot::{Bar, BarChart, Legend, Line, Plot, PlotPoints, Polygon, VLine};

/// The data behind one plot, for CSV export: column names and rows.
#[derive(Clone, Debug, Default)]
pub struct PlotData {
    /// Column headers (with units).
    pub columns: Vec<String>,
    /// Rows of the same length as `columns`.
    pub rows: Vec<Vec<f64>>,
}

impl PlotData {
    /// Columns `names` of rows `(x_k, series_0[k], series_1[k], …)`, one row per `x`.
    pub fn from_series(names: &[&str], x: &[f64], series: &[&[f64]]) -> Self {
        Self {
            columns: names.iter().map(|n| (*n).to_owned()).collect(),
            rows: x
                .iter()
                .enumerate()
                .map(|(k, &xk)| {
                    std::iter::once(xk)
                        .chain(series.iter().map(|s| s[k]))
                        .collect()
                })
                .collect(),
        }
    }

    /// CSV text.
    pub fn to_csv(&self) -> String {
        let mut out = self.columns.join(",");
        out.push('\n');
        for r in &self.rows {
            let cells: Vec<String> = r.iter().map(|v| format!("{v:e}")).collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }
}

/// ISO 2631-1 Annex C comfort bands: (lower, upper, label), m/s². The bands overlap.
pub const ISO_BANDS: [(f64, f64, &str); 6] = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, 100.0, "extremely uncomfortable"),
];

/// Colour of a comfort level: green, amber, red.
pub fn level_color(a_v_m_s2: f64) -> egui::Color32 {
    let g = a_v_m_s2 / STANDARD_GRAVITY_M_S2;
    if g < 0.03 {
        egui::Color32::from_rgb(60, 170, 90)
    } else if g <= 0.13 {
        egui::Color32::from_rgb(230, 160, 40)
    } else {
        egui::Color32::from_rgb(220, 60, 60)
    }
}

pub(crate) fn log_label(v: f64) -> String {
    let x = 10f64.powf(v);
    let mantissa = x / 10f64.powf(v.floor());
    let near = |m: f64| (mantissa - m).abs() < 1e-6 * m || (mantissa - 10.0 * m).abs() < 1e-5;
    if !(near(1.0) || near(2.0) || near(5.0)) {
        return String::new();
    }
    if !(0.01..1000.0).contains(&x) {
        format!("{x:.0e}")
    } else if x >= 1.0 {
        format!("{x:.0}")
    } else {
        format!("{x}").chars().take(6).collect::<String>()
    }
}

/// A plot with log10 coordinates on both axes (values are passed as log10).
pub(crate) fn log_log_plot(id: &str, y_label: &str, height: f32) -> Plot<'static> {
    let y_label = y_label.to_owned();
    Plot::new(id.to_owned())
        .height(height)
        .legend(Legend::default())
        .x_axis_label("frequency, Hz")
        .y_axis_label(y_label.clone())
        .x_axis_formatter(|m, _| log_label(m.value))
        .y_axis_formatter(|m, _| log_label(m.value))
        .x_grid_spacer(log_grid_marks)
        .y_grid_spacer(log_grid_marks)
        .label_formatter(move |hover| {
            let (name, p) = match hover {
                egui_plot::HoverPosition::NearDataPoint {
                    plot_name,
                    position,
                    ..
                } => (*plot_name, position),
                egui_plot::HoverPosition::Elsewhere { position } => ("", position),
            };
            Some(format!(
                "{name}\n{:.3} Hz\n{:.4e} {}",
                10f64.powf(p.x),
                10f64.powf(p.y),
                y_label
            ))
        })
        .allow_scroll(false)
}

/// Grid marks of a log10 axis: decades (strong), 2× and 5× (weak).
pub(crate) fn log_grid_marks(input: egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    let (lo, hi) = input.bounds;
    let mut marks = Vec::new();
    if !(lo.is_finite() && hi.is_finite()) || hi - lo > 30.0 {
        return marks;
    }
    let mut d = lo.floor();
    while d <= hi.ceil() {
        for (m, step) in [(1.0f64, 1.0), (2.0, 0.1), (5.0, 0.1)] {
            let v = d + m.log10();
            if v >= lo && v <= hi {
                marks.push(egui_plot::GridMark {
                    value: v,
                    step_size: step,
                });
            }
        }
        d += 1.0;
    }
    marks
}

pub(crate) fn log_points(f: &[f64], y: &[f64]) -> PlotPoints<'static> {
    f.iter()
        .zip(y)
        .filter(|(f, y)| **f > 0.0 && **y > 0.0)
        .map(|(f, y)| [f.log10(), y.log10()])
        .collect()
}

const AXES: [&str; 3] = ["x", "y", "z"];

fn band_fill(i: usize, dark: bool) -> egui::Color32 {
    let base = [
        (60, 170, 90),
        (150, 190, 60),
        (230, 190, 40),
        (230, 140, 40),
        (220, 90, 50),
        (200, 40, 40),
    ][i];
    let a = if dark { 28 } else { 40 };
    egui::Color32::from_rgba_unmultiplied(base.0, base.1, base.2, a)
}

/// Selection shared by the views.
pub struct Selection {
    /// Flight condition index.
    pub flight: usize,
    /// Occupant index.
    pub occupant: usize,
}

/// The 1P speeds of the rotors turning in flight `flight`, each with the rotors at that speed
/// ("rotor_a, rotor_b"), ascending.
fn rotor_speed_lines(results: &Results, flight: usize) -> Vec<(f64, String)> {
    let Some(c) = results.evaluation.report.conditions.get(flight) else {
        return Vec::new();
    };
    let mut out: Vec<(f64, String)> = Vec::new();
    for r in c.rotors.iter().filter(|r| r.turning) {
        match out.iter_mut().find(|(f, _)| (*f - r.speed_hz).abs() < 1e-9) {
            Some((_, names)) => {
                names.push_str(", ");
                names.push_str(&r.rotor);
            }
            None => out.push((r.speed_hz, r.rotor.clone())),
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

fn rotor_vlines(p: &mut egui_plot::PlotUi<'_>, results: &Results, flight: usize) {
    for (f, names) in rotor_speed_lines(results, flight) {
        p.vline(
            VLine::new(format!("1P {f} Hz: {names}"), f.log10())
                .color(egui::Color32::from_rgb(200, 80, 200))
                .width(1.5),
        );
    }
}

fn mode_lines(plot_ui: &mut egui_plot::PlotUi<'_>, results: &Results, f_lo: f64, f_hi: f64) {
    for m in &results.evaluation.report.modes {
        if m.frequency_hz >= f_lo && m.frequency_hz <= f_hi {
            plot_ui.vline(
                VLine::new("coupled modes (see the Modes tab)", m.frequency_hz.log10())
                    .color(egui::Color32::from_gray(128))
                    .style(egui_plot::LineStyle::dotted_dense())
                    .allow_hover(true),
            );
        }
    }
}

/// The spectra of the shown flight condition and occupant.
fn shown_spectrum<'r>(results: &'r Results, sel: &Selection) -> Option<&'r OccupantSpectrum> {
    results
        .evaluation
        .spectra
        .get(sel.flight)
        .and_then(|f| f.occupants.get(sel.occupant))
}

/// Fig. 7: weighted seat response per axis and the single-line a_v against the ISO bands, modes
/// and engine lines marked.
pub fn response(ui: &mut egui::Ui, results: &Results, sel: &Selection) -> PlotData {
    let ev = &results.evaluation;
    let Some(s) = shown_spectrum(results, sel) else {
        ui.label("no spectrum for this selection");
        return PlotData::default();
    };
    let f = &ev.frequencies_hz;
    let (f_lo, f_hi) = (f[0], f[f.len() - 1]);
    let dark = ui.visuals().dark_mode;
    let h = ui.available_height() - 8.0;
    log_log_plot("response", "m/s²", h).show(ui, |p| {
        let (lx, hx) = (f_lo.log10(), f_hi.log10());
        for (i, (lo, hi, label)) in ISO_BANDS.iter().enumerate() {
            let (lo, hi) = (lo.max(1e-4).log10(), hi.log10());
            p.polygon(
                Polygon::new(
                    "ISO 2631-1 Annex C bands (a_v)",
                    PlotPoints::from(vec![[lx, lo], [hx, lo], [hx, hi], [lx, hi]]),
                )
                .fill_color(band_fill(i, dark))
                .stroke(egui::Stroke::NONE)
                .allow_hover(false),
            );
            // Label each band at its lower edge, at the left of the plot.
            let y = if i == 0 { f64::log10(0.1) } else { lo };
            p.text(
                egui_plot::Text::new(
                    "ISO 2631-1 Annex C bands (a_v)",
                    egui_plot::PlotPoint::new(lx + 0.02, y + 0.05),
                    egui::RichText::new(*label).small(),
                )
                .anchor(egui::Align2::LEFT_BOTTOM)
                .color(egui::Color32::from_gray(if dark { 170 } else { 70 })),
            );
        }
        for (i, axis) in AXES.iter().enumerate() {
            p.line(
                Line::new(
                    format!("W{} |a_{axis}| peak", if i == 2 { "k" } else { "d" }),
                    log_points(f, &s.seat_weighted_m_s2[i]),
                )
                .width(1.5),
            );
        }
        p.line(
            Line::new(
                "a_v (RMS, every turning rotor at f)",
                log_points(f, &s.a_v_m_s2),
            )
            .width(2.5),
        );
        mode_lines(p, results, f_lo, f_hi);
        rotor_vlines(p, results, sel.flight);
    });
    let w = &s.seat_weighted_m_s2;
    PlotData::from_series(
        &[
            "freq_hz",
            "wd_ax_peak_m_s2",
            "wd_ay_peak_m_s2",
            "wk_az_peak_m_s2",
            "a_v_m_s2",
        ],
        f,
        &[&w[0], &w[1], &w[2], &s.a_v_m_s2],
    )
}

/// Fig. 8: seat pad vs floor at the seat attachment (weighted, per axis).
pub fn seat_vs_floor(ui: &mut egui::Ui, results: &Results, sel: &Selection) -> PlotData {
    let ev = &results.evaluation;
    let Some(s) = shown_spectrum(results, sel) else {
        return PlotData::default();
    };
    let f = &ev.frequencies_hz;
    let h = ui.available_height() - 8.0;
    log_log_plot("seat_vs_floor", "m/s²", h).show(ui, |p| {
        for i in [0, 2] {
            p.line(
                Line::new(
                    format!("seat pad, weighted {}", AXES[i]),
                    log_points(f, &s.seat_weighted_m_s2[i]),
                )
                .width(2.0),
            );
            p.line(
                Line::new(
                    format!("floor, weighted {}", AXES[i]),
                    log_points(f, &s.floor_weighted_m_s2[i]),
                )
                .style(egui_plot::LineStyle::dashed_loose()),
            );
        }
        mode_lines(p, results, f[0], f[f.len() - 1]);
    });
    let (seat, floor) = (&s.seat_weighted_m_s2, &s.floor_weighted_m_s2);
    PlotData::from_series(
        &[
            "freq_hz",
            "seat_wd_ax_m_s2",
            "seat_wk_az_m_s2",
            "floor_wd_ax_m_s2",
            "floor_wk_az_m_s2",
        ],
        f,
        &[&seat[0], &seat[2], &floor[0], &floor[2]],
    )
}

/// Fig. 9: weighted vs unweighted seat response.
pub fn weighted_vs_unweighted(ui: &mut egui::Ui, results: &Results, sel: &Selection) -> PlotData {
    let ev = &results.evaluation;
    let Some(s) = shown_spectrum(results, sel) else {
        return PlotData::default();
    };
    let f = &ev.frequencies_hz;
    let h = ui.available_height() - 8.0;
    log_log_plot("weighted_vs_unweighted", "m/s²", h).show(ui, |p| {
        for i in [0, 2] {
            p.line(
                Line::new(
                    format!("unweighted |a_{}|", AXES[i]),
                    log_points(f, &s.seat_accel_m_s2[i]),
                )
                .style(egui_plot::LineStyle::dashed_loose()),
            );
            p.line(
                Line::new(
                    format!("weighted |a_{}|", AXES[i]),
                    log_points(f, &s.seat_weighted_m_s2[i]),
                )
                .width(2.0),
            );
        }
    });
    let (a, w) = (&s.seat_accel_m_s2, &s.seat_weighted_m_s2);
    PlotData::from_series(
        &["freq_hz", "ax_m_s2", "az_m_s2", "wd_ax_m_s2", "wk_az_m_s2"],
        f,
        &[&a[0], &a[2], &w[0], &w[2]],
    )
}

/// Fig. 10 (and the speed sweep): a_v(f) with every engine at f, in g, for each flight condition,
/// against the paper's limits; modes marked.
pub fn flights(ui: &mut egui::Ui, results: &Results, sel: &Selection) -> PlotData {
    let ev = &results.evaluation;
    let f = &ev.frequencies_hz;
    let g = STANDARD_GRAVITY_M_S2;
    let h = ui.available_height() - 8.0;
    let mut data = PlotData {
        columns: vec!["freq_hz".into()],
        rows: f.iter().map(|&x| vec![x]).collect(),
    };
    log_log_plot("flights", "a_v, g", h).show(ui, |p| {
        for fl in &ev.spectra {
            if let Some(s) = fl.occupants.get(sel.occupant) {
                let in_g: Vec<f64> = s.a_v_m_s2.iter().map(|a| a / g).collect();
                p.line(
                    Line::new(
                        format!("{} ({}°)", fl.flight.name, fl.flight.incidence_deg),
                        log_points(f, &in_g),
                    )
                    .width(2.0),
                );
            }
        }
        let (lx, hx) = (f[0].log10(), f[f.len() - 1].log10());
        for (limit, name) in [
            (0.03, "comfort limit 0.03 g"),
            (0.13, "uncomfortable 0.13 g"),
        ] {
            p.line(
                Line::new(
                    name,
                    PlotPoints::from(vec![[lx, f64::log10(limit)], [hx, f64::log10(limit)]]),
                )
                .style(egui_plot::LineStyle::dashed_dense()),
            );
        }
        mode_lines(p, results, f[0], f[f.len() - 1]);
        rotor_vlines(p, results, sel.flight);
    });
    for fl in &ev.spectra {
        if let Some(s) = fl.occupants.get(sel.occupant) {
            data.columns.push(format!("a_v_g_{}", fl.flight.name));
            for (row, a) in data.rows.iter_mut().zip(&s.a_v_m_s2) {
                row.push(a / g);
            }
        }
    }
    data
}

/// Where bar `i` of a labelled bar plot sits (first at the top).
fn bar_pos(i: usize) -> f64 {
    -(i as f64)
}

/// A horizontal bar plot whose rows are labelled by `labels` (row `i` at [`bar_pos`]`(i)`): long
/// labels such as rotor names fit on the vertical axis, one per row.
fn labelled_bar_plot(
    id: &str,
    value_label: &str,
    labels: Vec<String>,
    height: f32,
) -> Plot<'static> {
    let n = labels.len();
    Plot::new(id.to_owned())
        .height(height)
        .legend(Legend::default())
        .x_axis_label(value_label.to_owned())
        .y_grid_spacer(move |_| {
            (0..n)
                .map(|i| egui_plot::GridMark {
                    value: bar_pos(i),
                    step_size: 1.0,
                })
                .collect()
        })
        .custom_y_axes(vec![
            egui_plot::AxisHints::new_y()
                .formatter(move |mark, _| {
                    let i = -mark.value.round();
                    if (mark.value + i).abs() > 1e-6 || i < 0.0 {
                        return String::new();
                    }
                    labels.get(i as usize).cloned().unwrap_or_default()
                })
                .label_spacing(12.0..=16.0)
                .min_thickness(170.0),
        ])
        .allow_scroll(false)
}

/// The bar label of a desync case: rotor name, the sign of the detuning and δ.
pub fn desync_label(rotor: &str, sign: i8, delta: f64) -> String {
    format!(
        "{rotor} {}{}%",
        if sign < 0 { "−" } else { "+" },
        100.0 * delta
    )
}

/// Figs. 11–12: comfort with one rotor detuned by ±δ, long-term a_v and beating MTVV, with the
/// synchronised level and the comfort limit. Every bar is labelled by rotor name and case.
pub fn desync_bars(ui: &mut egui::Ui, studies: &[Desync]) -> PlotData {
    let g = STANDARD_GRAVITY_M_S2;
    let mut data = PlotData {
        columns: vec![
            "delta_pct".into(),
            "rotor_index".into(),
            "sign".into(),
            "a_v_g".into(),
            "mtvv_g".into(),
        ],
        rows: Vec::new(),
    };
    let mut labels = Vec::new();
    let (mut bars_av, mut bars_mtvv) = (Vec::new(), Vec::new());
    for s in studies {
        for (e, c) in s.cases.iter().enumerate() {
            let x = bar_pos(labels.len());
            let label = desync_label(&c.rotor, c.sign, s.delta);
            bars_av.push(
                Bar::new(x + 0.2, c.a_v_m_s2 / g)
                    .width(0.35)
                    .name(format!("a_v {label}")),
            );
            bars_mtvv.push(
                Bar::new(x - 0.2, c.mtvv_m_s2 / g)
                    .width(0.35)
                    .name(format!("MTVV {label}")),
            );
            data.rows.push(vec![
                100.0 * s.delta,
                (e / 2) as f64,
                f64::from(c.sign),
                c.a_v_m_s2 / g,
                c.mtvv_m_s2 / g,
            ]);
            labels.push(label);
        }
        labels.push(String::new());
    }
    let h = ui.available_height() - 8.0;
    labelled_bar_plot("desync", "g", labels, h).show(ui, |p| {
        p.bar_chart(BarChart::new("a_v (long-term)", bars_av).horizontal());
        p.bar_chart(BarChart::new("MTVV (beating, 1 s)", bars_mtvv).horizontal());
        if let Some(s) = studies.first() {
            p.vline(egui_plot::VLine::new("synchronised", s.synchronised_a_v_m_s2 / g).width(2.0));
            p.vline(
                egui_plot::VLine::new("comfort limit 0.03 g", s.comfort_limit_m_s2 / g)
                    .style(egui_plot::LineStyle::dashed_dense()),
            );
        }
    });
    data
}

/// Relative rotor phases: per rotor (labelled by name) its a_v alone, and the phases of the best
/// and worst combinations; the synchronised, best, worst and mean levels as lines.
pub fn phase_bars(ui: &mut egui::Ui, s: &PhaseSensitivity) -> PlotData {
    let g = STANDARD_GRAVITY_M_S2;
    ui.small(format!(
        "{} Hz, {} steps per rotor: synchronised {:.4} g, best {:.4} g, worst {:.4} g, mean {:.4} g",
        s.speed_hz,
        s.steps,
        s.synchronised.a_v_m_s2 / g,
        s.best.a_v_m_s2 / g,
        s.worst.a_v_m_s2 / g,
        s.mean_a_v_m_s2 / g
    ));
    let labels = s.engines.clone();
    egui::Grid::new("phase_table").striped(true).show(ui, |ui| {
        ui.strong("rotor");
        ui.strong("best phase");
        ui.strong("worst phase");
        ui.end_row();
        for (i, name) in labels.iter().enumerate() {
            ui.label(name);
            for c in [&s.best, &s.worst] {
                ui.monospace(
                    c.phases_deg
                        .get(i)
                        .map_or("–".to_owned(), |p| format!("{p:.1}°")),
                );
            }
            ui.end_row();
        }
    });
    let single: Vec<Bar> = s
        .single_a_v_m_s2
        .iter()
        .zip(&labels)
        .enumerate()
        .map(|(i, (a, name))| {
            Bar::new(bar_pos(i), a / g)
                .width(0.5)
                .name(format!("{name} alone"))
        })
        .collect();
    let h = ui.available_height() - 8.0;
    labelled_bar_plot("phases", "a_v, g", labels.clone(), h).show(ui, |p| {
        p.bar_chart(BarChart::new("a_v of the rotor alone", single).horizontal());
        for (name, v) in [
            ("synchronised", s.synchronised.a_v_m_s2),
            ("best phases", s.best.a_v_m_s2),
            ("worst phases", s.worst.a_v_m_s2),
        ] {
            p.vline(egui_plot::VLine::new(name, v / g));
        }
    });
    PlotData {
        columns: vec![
            "rotor_index".into(),
            "single_a_v_g".into(),
            "best_phase_deg".into(),
            "worst_phase_deg".into(),
        ],
        rows: (0..labels.len())
            .map(|i| {
                vec![
                    i as f64,
                    s.single_a_v_m_s2.get(i).map_or(f64::NAN, |a| a / g),
                    s.best.phases_deg.get(i).copied().unwrap_or(f64::NAN),
                    s.worst.phases_deg.get(i).copied().unwrap_or(f64::NAN),
                ]
            })
            .collect(),
    }
}

/// Beating: the weighted vector magnitude and its 1 s running RMS over a synthesised record of
/// the report's lines (distinct frequencies beat at their differences).
pub fn time_history(ui: &mut egui::Ui, results: &Results, sel: &Selection) -> PlotData {
    let Some(o) = results
        .evaluation
        .report
        .conditions
        .get(sel.flight)
        .and_then(|c| c.occupants.get(sel.occupant))
    else {
        return PlotData::default();
    };
    let lines: Vec<SpectralLine> = o
        .lines
        .iter()
        .map(|l| SpectralLine {
            freq_hz: l.freq_hz,
            amplitude: l.weighted_m_s2.map(|a| num_complex::Complex64::new(a, 0.0)),
        })
        .collect();
    let fs = 128.0;
    let beat_s = lines
        .windows(2)
        .map(|w| 1.0 / (w[1].freq_hz - w[0].freq_hz).abs().max(1e-3))
        .fold(2.0f64, f64::max);
    let duration = (2.0 * beat_s).clamp(4.0, 60.0);
    let Ok(axes) = crate::iso2631::beating::synthesize(&lines, fs, duration) else {
        ui.label("cannot synthesise the record");
        return PlotData::default();
    };
    let n = axes[0].len();
    let mag: Vec<f64> = (0..n)
        .map(|k| (axes[0][k].powi(2) + axes[1][k].powi(2) + axes[2][k].powi(2)).sqrt())
        .collect();
    // 1 s running RMS (ISO 2631-1 §6.3.1 linear integration, τ = 1 s), by a sliding sum.
    let w = fs as usize;
    let mut running = vec![f64::NAN; n];
    let mut acc = 0.0;
    for k in 0..n {
        acc += mag[k] * mag[k];
        if k >= w {
            acc -= mag[k - w] * mag[k - w];
        }
        if k + 1 >= w {
            running[k] = (acc.max(0.0) / w as f64).sqrt();
        }
    }
    let t: Vec<f64> = (0..n).map(|k| k as f64 / fs).collect();
    let h = ui.available_height() - 8.0;
    Plot::new("time_history")
        .height(h)
        .legend(Legend::default())
        .x_axis_label("time, s")
        .y_axis_label("weighted acceleration, m/s²")
        .allow_scroll(false)
        .show(ui, |p| {
            p.line(
                Line::new(
                    "weighted vector magnitude",
                    PlotPoints::from_iter(t.iter().zip(&mag).map(|(t, a)| [*t, *a])),
                )
                .width(1.0),
            );
            p.line(
                Line::new(
                    "1 s running RMS",
                    PlotPoints::from_iter(
                        t.iter()
                            .zip(&running)
                            .filter(|(_, r)| r.is_finite())
                            .map(|(t, r)| [*t, *r]),
                    ),
                )
                .width(2.5),
            );
            p.hline(
                egui_plot::HLine::new(format!("a_v = {:.3} m/s²", o.a_v_m_s2), o.a_v_m_s2)
                    .style(egui_plot::LineStyle::dashed_dense()),
            );
        });
    PlotData {
        columns: vec![
            "time_s".into(),
            "weighted_magnitude_m_s2".into(),
            "running_rms_1s_m_s2".into(),
        ],
        rows: (0..n).map(|k| vec![t[k], mag[k], running[k]]).collect(),
    }
}
