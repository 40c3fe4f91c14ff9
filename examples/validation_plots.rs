//! The plots and numbers of `docs/validation.md`: this model next to the paper's Figs. 7-12 and
//! Table 5. Writes SVG files (drawn here, no plotting crate) into a directory and prints the
//! numbers the document quotes.
//!
//! `cargo run --release --no-default-features --example validation_plots -- docs/img/`

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use uam_comfort::analyses::Study;
use uam_comfort::analyses::desync::{desync, detuned_lines, seat_lines};
use uam_comfort::analyses::seat_response::{CoupledMode, seat_response};
use uam_comfort::analyses::seat_response::{coupled_modes, seat_comfort_factors};
use uam_comfort::analyses::seat_vs_floor::seat_vs_floor;
use uam_comfort::analyses::speed_sweep::speed_sweep;
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::frf::{linear_grid, log_grid};
use uam_comfort::iso2631::comfort::STANDARD_GRAVITY_M_S2;
use uam_comfort::model::VehicleSpec;

/// The paper's Table 5 (Hz, label).
const TABLE5: [(f64, &str); 6] = [
    (2.37, "Seat"),
    (4.33, "Airframe VB"),
    (7.87, "Pilot"),
    (9.07, "Pilot+Airframe"),
    (9.58, "Pilot+Airframe"),
    (14.70, "Airframe VB + wing"),
];
const LIMIT_M_S2: f64 = 0.03 * STANDARD_GRAVITY_M_S2;
const COLORS: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf",
];

type Res<T> = Result<T, Box<dyn std::error::Error>>;

fn load(name: &str) -> Res<(VehicleSpec, SecondOrderSystem)> {
    let path = format!("{}/assets/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    let spec = uam_comfort::model::validate::parse_scenario(&std::fs::read_to_string(path)?)?;
    let sys = assemble(&spec)?.system;
    Ok((spec, sys))
}

/// Flight indices of the paper presets' operation.
const CRUISE: usize = 0;
const TRANSITION: usize = 1;

/// A minimal SVG line plot with optional log axes.
struct Plot {
    title: String,
    x_label: String,
    y_label: String,
    log_x: bool,
    log_y: bool,
    x_range: (f64, f64),
    y_range: (f64, f64),
    body: String,
    legend: Vec<(String, String, bool)>,
}

const W: f64 = 760.0;
const H: f64 = 440.0;
const L: f64 = 80.0;
const R: f64 = 20.0;
const T: f64 = 40.0;
const B: f64 = 60.0;

impl Plot {
    fn new(title: &str, x_label: &str, y_label: &str, x: (f64, f64), y: (f64, f64)) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            log_x: false,
            log_y: false,
            x_range: x,
            y_range: y,
            body: String::new(),
            legend: Vec::new(),
        }
    }
    fn tx(&self, x: f64) -> f64 {
        let (a, b) = self.x_range;
        let t = if self.log_x {
            (x.ln() - a.ln()) / (b.ln() - a.ln())
        } else {
            (x - a) / (b - a)
        };
        L + t * (W - L - R)
    }
    fn ty(&self, y: f64) -> f64 {
        let (a, b) = self.y_range;
        let y = y.clamp(a, b);
        let t = if self.log_y {
            (y.ln() - a.ln()) / (b.ln() - a.ln())
        } else {
            (y - a) / (b - a)
        };
        H - B - t * (H - T - B)
    }
    fn line(&mut self, xs: &[f64], ys: &[f64], color: &str, dash: bool, label: &str) {
        let mut d = String::new();
        for (i, (x, y)) in xs.iter().zip(ys).enumerate() {
            let _ = write!(
                d,
                "{}{:.2},{:.2} ",
                if i == 0 { "M" } else { "L" },
                self.tx(*x),
                self.ty(*y)
            );
        }
        let dash_attr = if dash {
            " stroke-dasharray=\"6,4\""
        } else {
            ""
        };
        let _ = writeln!(
            self.body,
            "<path d=\"{d}\" fill=\"none\" stroke=\"{color}\" stroke-width=\"1.6\"{dash_attr}/>"
        );
        if !label.is_empty() {
            self.legend.push((label.into(), color.into(), dash));
        }
    }
    fn hline(&mut self, y: f64, color: &str, label: &str) {
        let (a, b) = self.x_range;
        self.line(&[a, b], &[y, y], color, true, label);
    }
    fn vline(&mut self, x: f64, color: &str, text: &str, row: usize) {
        let px = self.tx(x);
        let _ = writeln!(
            self.body,
            "<line x1=\"{px:.2}\" y1=\"{T}\" x2=\"{px:.2}\" y2=\"{}\" stroke=\"{color}\" stroke-width=\"0.8\" stroke-dasharray=\"2,3\"/>",
            H - B
        );
        if !text.is_empty() {
            let _ = writeln!(
                self.body,
                "<text x=\"{:.2}\" y=\"{:.2}\" font-size=\"9\" fill=\"{color}\" transform=\"rotate(-90 {:.2} {:.2})\">{text}</text>",
                px - 2.0,
                H - B - 6.0 - 150.0 * row as f64,
                px - 2.0,
                H - B - 6.0 - 150.0 * row as f64
            );
        }
    }
    fn marker(&mut self, x: f64, y: f64, color: &str, filled: bool) {
        let fill = if filled { color } else { "white" };
        let _ = writeln!(
            self.body,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"8\" height=\"8\" fill=\"{fill}\" stroke=\"{color}\" stroke-width=\"1.5\"/>",
            self.tx(x) - 4.0,
            self.ty(y) - 4.0
        );
    }
    fn ticks(&self, log: bool, (a, b): (f64, f64)) -> Vec<f64> {
        if log {
            let mut v = Vec::new();
            let mut d = 10f64.powf(a.log10().floor());
            while d <= b * 1.0001 {
                for m in [1.0, 2.0, 5.0] {
                    let t = m * d;
                    if t >= a * 0.9999 && t <= b * 1.0001 {
                        v.push(t);
                    }
                }
                d *= 10.0;
            }
            v
        } else {
            let span = b - a;
            let step = 10f64.powf((span / 6.0).log10().floor());
            let step = [1.0, 2.0, 5.0, 10.0]
                .iter()
                .map(|m| m * step)
                .find(|s| span / s <= 8.0)
                .unwrap_or(step * 10.0);
            let mut v = Vec::new();
            let mut t = (a / step).ceil() * step;
            while t <= b + 1e-9 * span {
                v.push(t);
                t += step;
            }
            v
        }
    }
    fn svg(&self) -> String {
        let mut s = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        );
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"22\" font-size=\"14\" text-anchor=\"middle\">{}</text>",
            W / 2.0,
            self.title
        );
        for t in self.ticks(self.log_x, self.x_range) {
            let x = self.tx(t);
            let _ = writeln!(
                s,
                "<line x1=\"{x:.2}\" y1=\"{T}\" x2=\"{x:.2}\" y2=\"{}\" stroke=\"#ddd\"/><text x=\"{x:.2}\" y=\"{}\" font-size=\"10\" text-anchor=\"middle\">{}</text>",
                H - B,
                H - B + 14.0,
                fmt_tick(t)
            );
        }
        for t in self.ticks(self.log_y, self.y_range) {
            let y = self.ty(t);
            let _ = writeln!(
                s,
                "<line x1=\"{L}\" y1=\"{y:.2}\" x2=\"{}\" y2=\"{y:.2}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{:.2}\" font-size=\"10\" text-anchor=\"end\">{}</text>",
                W - R,
                L - 4.0,
                y + 3.0,
                fmt_tick(t)
            );
        }
        let _ = writeln!(
            s,
            "<rect x=\"{L}\" y=\"{T}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>",
            W - L - R,
            H - T - B
        );
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\">{}</text>",
            (L + W - R) / 2.0,
            H - 18.0,
            self.x_label
        );
        let _ = writeln!(
            s,
            "<text x=\"16\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 16 {})\">{}</text>",
            (T + H - B) / 2.0,
            (T + H - B) / 2.0,
            self.y_label
        );
        s.push_str(&self.body);
        for (i, (label, color, dash)) in self.legend.iter().enumerate() {
            let y = T + 14.0 + 15.0 * i as f64;
            let x = W - R - 210.0;
            let dash_attr = if *dash {
                " stroke-dasharray=\"6,4\""
            } else {
                ""
            };
            let _ = writeln!(
                s,
                "<line x1=\"{x}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"{color}\" stroke-width=\"2\"{dash_attr}/><text x=\"{}\" y=\"{}\" font-size=\"11\">{label}</text>",
                x + 24.0,
                x + 30.0,
                y + 4.0
            );
        }
        s.push_str("</svg>\n");
        s
    }
    fn write(&self, dir: &Path, name: &str) -> Res<()> {
        let path = dir.join(name);
        std::fs::write(&path, self.svg())?;
        println!("wrote {}", path.display());
        Ok(())
    }
}

fn fmt_tick(t: f64) -> String {
    if t != 0.0 && (t.abs() < 1e-2 || t.abs() >= 1e4) {
        format!("{t:.0e}")
    } else {
        let s = format!("{t:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// A log-log frequency-response figure over the paper's band, 0.5–80 Hz.
fn frequency_figure(title: &str, y_label: &str, y: (f64, f64)) -> Plot {
    let mut p = Plot::new(title, "frequency (Hz)", y_label, (0.5, 80.0), y);
    p.log_x = true;
    p.log_y = true;
    p
}

/// The desync figure of Figs. 11-12: one marker column per engine and sign of δ, δ = 2 % (cases
/// 1-4) and 5 % (cases 5-8), acceleration 0–0.6 m/s².
fn desync_figure(title: &str) -> Plot {
    Plot::new(
        title,
        "case: engine 1-4 at δ = 2 % (left) and 5 % (right)",
        "m/s²",
        (0.5, 8.5),
        (0.0, 0.6),
    )
}

fn mark_modes(p: &mut Plot, ours: &[CoupledMode], upto_hz: f64) {
    for m in ours.iter().filter(|m| m.frequency_hz <= upto_hz) {
        p.vline(m.frequency_hz, "#888", "", 0);
    }
    for (f, label) in TABLE5 {
        p.vline(f, "#d62728", &format!("paper {f} {label}"), 0);
    }
}

/// Fig. 7 analogue of the calibrated preset next to the uncalibrated one: a_v (cruise) of both,
/// the calibrated coupled modes (grey) and Table 5 (red); prints a_v at the Table 5 frequencies.
fn calibrated_fig7(dir: &Path) -> Res<()> {
    let (spec, sys) = load("paper-uam.json")?;
    let (cal_spec, cal) = load("paper-uam-calibrated.json")?;
    let modes = coupled_modes(&sys)?;
    let cal_modes = coupled_modes(&cal)?;
    let study = Study::new(&spec, &sys, None)?;
    let cal_study = Study::new(&cal_spec, &cal, None)?;
    let freqs = log_grid(0.5, 80.0, 400)?;
    let r = seat_response(&study, CRUISE, &freqs, &modes)?.remove(0);
    let c = seat_response(&cal_study, CRUISE, &freqs, &cal_modes)?.remove(0);
    let mut p = frequency_figure(
        "Fig. 7 analogue, calibrated preset: a_v at the seat pad, cruise, 4 × 160 N in phase",
        "weighted RMS acceleration a_v (m/s²)",
        (1e-4, 2.0),
    );
    p.line(
        &freqs,
        &r.a_v_m_s2,
        "#888",
        true,
        "paper-uam (uncalibrated)",
    );
    p.line(&freqs, &c.a_v_m_s2, "black", false, "paper-uam-calibrated");
    p.hline(LIMIT_M_S2, "#d62728", "0.03 g limit (RMS)");
    mark_modes(&mut p, &c.modes, 80.0);
    p.write(dir, "validation-calibrated-fig7.svg")?;
    println!("## Calibrated Fig. 7 (cruise): a_v (m/s²) uncalibrated vs calibrated");
    for (f, label) in TABLE5 {
        let a = seat_response(&study, CRUISE, &[f], &modes)?.remove(0);
        let b = seat_response(&cal_study, CRUISE, &[f], &cal_modes)?.remove(0);
        println!(
            "  {f:>6} Hz {label:<28} {:.4}  {:.4}",
            a.a_v_m_s2[0], b.a_v_m_s2[0]
        );
    }
    Ok(())
}

/// Figs. 8, 10 and 11-12 analogues of the calibrated preset next to the uncalibrated vehicle.
fn calibrated_figs_8_to_12(dir: &Path) -> Res<()> {
    let (spec, sys) = load("paper-uam.json")?;
    let (cal_spec, cal) = load("paper-uam-calibrated.json")?;
    let study = Study::new(&spec, &sys, None)?;
    let cal_study = Study::new(&cal_spec, &cal, None)?;
    let freqs = log_grid(0.5, 80.0, 400)?;
    // Fig. 8: seat pad vs floor.
    let a = seat_vs_floor(&study, CRUISE, &freqs)?.remove(0);
    let c = seat_vs_floor(&cal_study, CRUISE, &freqs)?.remove(0);
    let mut p = frequency_figure(
        "Fig. 8 analogue, calibrated preset: Wk-weighted z, seat pad vs floor, cruise",
        "Wk-weighted peak acceleration (m/s²)",
        (1e-6, 5.0),
    );
    p.line(
        &freqs,
        &a.floor_weighted_z_m_s2,
        "#bbb",
        true,
        "floor, uncalibrated",
    );
    p.line(
        &freqs,
        &a.seat_weighted_z_m_s2,
        "#888",
        true,
        "seat pad, uncalibrated",
    );
    p.line(
        &freqs,
        &c.floor_weighted_z_m_s2,
        COLORS[1],
        false,
        "floor, calibrated",
    );
    p.line(
        &freqs,
        &c.seat_weighted_z_m_s2,
        "black",
        false,
        "seat pad, calibrated",
    );
    p.write(dir, "validation-calibrated-fig8.svg")?;
    println!(
        "\n## Calibrated Fig. 8: SEAT at 10 Hz uncalibrated {:.4}, calibrated {:.4}",
        a.seat_value, c.seat_value
    );
    // Fig. 10: cruise vs transition.
    let modes = coupled_modes(&sys)?;
    let cal_modes = coupled_modes(&cal)?;
    let mut p = frequency_figure(
        "Fig. 10 analogue, calibrated preset: a_v, cruise (10°) vs transition (45°), 160 N",
        "a_v (m/s² RMS)",
        (1e-4, 2.0),
    );
    println!("\n## Calibrated Fig. 10: peak a_v (m/s²) and its frequency");
    for (flight, name, color) in [
        (CRUISE, "cruise", COLORS[0]),
        (TRANSITION, "transition", COLORS[1]),
    ] {
        let u = seat_response(&study, flight, &freqs, &modes)?.remove(0);
        let k = seat_response(&cal_study, flight, &freqs, &cal_modes)?.remove(0);
        p.line(
            &freqs,
            &u.a_v_m_s2,
            color,
            true,
            &format!("{name}, uncalibrated"),
        );
        p.line(
            &freqs,
            &k.a_v_m_s2,
            color,
            false,
            &format!("{name}, calibrated"),
        );
        for (tag, r) in [("uncalibrated", &u), ("calibrated", &k)] {
            let (i, v) = r
                .a_v_m_s2
                .iter()
                .enumerate()
                .fold((0, 0.0f64), |m, (i, v)| if *v > m.1 { (i, *v) } else { m });
            println!("  {name:<10} {tag:<12} max {v:.4} at {:.2} Hz", freqs[i]);
        }
    }
    p.hline(LIMIT_M_S2, "#d62728", "0.03 g");
    p.write(dir, "validation-calibrated-fig10.svg")?;
    // Figs. 11-12: one engine detuned by ±δ.
    println!(
        "\n## Calibrated Figs. 11-12 (cruise): a_v and MTVV (m/s²), uncalibrated | calibrated"
    );
    let mut p = desync_figure(
        "Figs. 11-12 analogue, calibrated preset: one engine at 10 Hz (1 ± δ), cruise",
    );
    let mut syncs = (0.0, 0.0);
    for (block, delta) in [0.02, 0.05].iter().enumerate() {
        let du = desync(&study, CRUISE, *delta)?.remove(0);
        let dc = desync(&cal_study, CRUISE, *delta)?.remove(0);
        syncs = (du.synchronised_a_v_m_s2, dc.synchronised_a_v_m_s2);
        println!(
            "  δ = {} %: synchronised {:.4} | {:.4}",
            delta * 100.0,
            syncs.0,
            syncs.1
        );
        for (k, (u, c)) in du.cases.iter().zip(&dc.cases).enumerate() {
            let x = 1.0 + (block * 4 + k / 2) as f64 + if u.sign < 0 { -0.15 } else { 0.15 };
            p.marker(x, u.a_v_m_s2, "#888", u.sign > 0);
            p.marker(x, c.a_v_m_s2, COLORS[0], c.sign > 0);
            p.marker(x, c.mtvv_m_s2, COLORS[4], c.sign > 0);
            println!(
                "    {:<24} {} a_v {:.4} | {:.4}  MTVV {:.4} | {:.4}",
                u.engine,
                if u.sign < 0 { "−" } else { "+" },
                u.a_v_m_s2,
                c.a_v_m_s2,
                u.mtvv_m_s2,
                c.mtvv_m_s2
            );
        }
    }
    p.hline(syncs.0, "#888", "synchronised a_v, uncalibrated");
    p.hline(syncs.1, "black", "synchronised a_v, calibrated");
    p.hline(LIMIT_M_S2, "#d62728", "comfort limit 0.03 g");
    p.legend.push((
        "a_v uncalibrated (hollow −δ, filled +δ)".into(),
        "#888".into(),
        false,
    ));
    p.legend
        .push(("a_v calibrated".into(), COLORS[0].into(), false));
    p.legend.push((
        "beating MTVV (1 s), calibrated".into(),
        COLORS[4].into(),
        false,
    ));
    p.write(dir, "validation-calibrated-fig11-12.svg")?;
    Ok(())
}

fn main() -> Res<()> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/img".to_owned()),
    );
    std::fs::create_dir_all(&dir)?;
    calibrated_fig7(&dir)?;
    calibrated_figs_8_to_12(&dir)?;
    if std::env::args().any(|a| a == "--only-calibrated") {
        return Ok(());
    }
    let (spec, sys) = load("paper-uam.json")?;
    let (rigid_spec, rigid) = load("paper-uam-rigid-pilot.json")?;
    let (replace_spec, replace) = load("paper-uam-cushion-replace.json")?;
    let modes = coupled_modes(&sys)?;
    let study = Study::new(&spec, &sys, None)?;
    let rigid_study = Study::new(&rigid_spec, &rigid, None)?;
    let replace_study = Study::new(&replace_spec, &replace, None)?;
    let freqs = log_grid(0.5, 80.0, 600)?;

    // Fig. 7: weighted seat-pad response per axis, cruise; our modes grey, Table 5 red.
    let r = seat_response(&study, CRUISE, &freqs, &modes)?.remove(0);
    let mut p = frequency_figure(
        "Fig. 7 analogue: weighted seat-pad acceleration, cruise, 4 × 160 N in phase",
        "weighted peak acceleration (m/s²)",
        (1e-5, 2.0),
    );
    for (i, name) in ["Wd·|a_x|", "Wd·|a_y|", "Wk·|a_z|"].iter().enumerate() {
        p.line(&freqs, &r.weighted_m_s2[i], COLORS[i], false, name);
    }
    p.line(&freqs, &r.a_v_m_s2, "black", false, "a_v (RMS)");
    p.hline(LIMIT_M_S2, "#d62728", "0.03 g limit (RMS)");
    mark_modes(&mut p, &r.modes, 80.0);
    p.write(&dir, "validation-fig7.svg")?;
    println!("\n## Fig. 7 (cruise): a_v at selected frequencies (m/s²)");
    for f in [2.0, 5.0, 8.0, 9.0, 9.5, 10.0, 10.5, 11.0, 12.0] {
        let s = seat_response(&study, CRUISE, &[f], &modes)?.remove(0);
        let t = seat_response(&study, TRANSITION, &[f], &modes)?.remove(0);
        println!(
            "  {f:>5} Hz  cruise {:.4}  transition {:.4}",
            s.a_v_m_s2[0], t.a_v_m_s2[0]
        );
    }
    println!("  our elastic modes ≤ 50 Hz:");
    for m in r.modes.iter().filter(|m| m.frequency_hz <= 50.0) {
        println!("    {:.3} Hz  {}", m.frequency_hz, m.label);
    }
    // slope of a_v about 10 Hz (the paper's "steep change")
    let s = seat_response(&study, CRUISE, &[9.5, 10.0, 10.5], &modes)?.remove(0);
    println!(
        "  d ln a_v / d ln f at 10 Hz ≈ {:.2} (9.5 → 10.5 Hz)",
        (s.a_v_m_s2[2] / s.a_v_m_s2[0]).ln() / (10.5f64 / 9.5).ln()
    );

    // Fig. 8: seat pad vs floor, biodynamic vs rigid pilot (and the cushion-replace reading).
    let a = seat_vs_floor(&study, CRUISE, &freqs)?.remove(0);
    let b = seat_vs_floor(&rigid_study, CRUISE, &freqs)?.remove(0);
    let c = seat_vs_floor(&replace_study, CRUISE, &freqs)?.remove(0);
    let mut p = frequency_figure(
        "Fig. 8 analogue: Wk-weighted z, seat pad vs floor at the seat, cruise",
        "Wk-weighted peak acceleration (m/s²)",
        (1e-6, 5.0),
    );
    p.line(
        &freqs,
        &a.floor_weighted_z_m_s2,
        "#7f7f7f",
        false,
        "floor (Wan-Schimmels pilot)",
    );
    p.line(
        &freqs,
        &a.seat_weighted_z_m_s2,
        COLORS[0],
        false,
        "seat pad, Wan-Schimmels (series)",
    );
    p.line(
        &freqs,
        &c.seat_weighted_z_m_s2,
        COLORS[2],
        true,
        "seat pad, cushion replaces k1",
    );
    p.line(
        &freqs,
        &b.seat_weighted_z_m_s2,
        COLORS[1],
        false,
        "seat pad, rigid pilot",
    );
    p.vline(7.87, "#d62728", "paper 7.87 Hz (human)", 0);
    p.vline(47.5, "#d62728", "paper 47.5 Hz (human)", 0);
    p.write(&dir, "validation-fig8.svg")?;
    println!(
        "\n## Fig. 8: SEAT at 10 Hz: biodynamic {:.4}, rigid pilot {:.4}, cushion-replace {:.4}",
        a.seat_value, b.seat_value, c.seat_value
    );
    for f in [7.87, 12.4, 19.2, 34.0, 47.5] {
        let sa = seat_vs_floor(&study, CRUISE, &[f])?.remove(0);
        let sb = seat_vs_floor(&rigid_study, CRUISE, &[f])?.remove(0);
        println!(
            "  {f:>5} Hz  seat Wk|a_z| biodynamic {:.3e}  rigid {:.3e}  ratio {:.2}",
            sa.seat_weighted_z_m_s2[0],
            sb.seat_weighted_z_m_s2[0],
            sa.seat_weighted_z_m_s2[0] / sb.seat_weighted_z_m_s2[0]
        );
    }

    // Fig. 10: cruise vs transition a_v.
    let t = seat_response(&study, TRANSITION, &freqs, &modes)?.remove(0);
    let mut p = frequency_figure(
        "Fig. 10 analogue: comfort value a_v, cruise (10°) vs transition (45°), 160 N",
        "a_v (m/s² RMS)",
        (1e-4, 2.0),
    );
    p.line(&freqs, &r.a_v_m_s2, COLORS[0], false, "cruise");
    p.line(&freqs, &t.a_v_m_s2, COLORS[1], false, "transition");
    p.hline(LIMIT_M_S2, "#d62728", "0.03 g");
    p.write(&dir, "validation-fig10.svg")?;

    // Figs. 11-12: desync per engine, δ = 2 %, 5 %.
    println!("\n## Figs. 11-12 (cruise): a_v and beating MTVV (m/s²)");
    let mut p = desync_figure(
        "Figs. 11-12 analogue: one engine at 10 Hz (1 ± δ), others at 10 Hz (cruise)",
    );
    let mut sync = 0.0;
    for (block, delta) in [0.02, 0.05].iter().enumerate() {
        let d = desync(&study, CRUISE, *delta)?.remove(0);
        let lines = study.op.lines(CRUISE);
        sync = d.synchronised_a_v_m_s2;
        println!("  δ = {} %: synchronised {:.4}", delta * 100.0, sync);
        for (k, cse) in d.cases.iter().enumerate() {
            let e = k / 2;
            let x = 1.0 + (block * 4 + e) as f64 + if cse.sign < 0 { -0.15 } else { 0.15 };
            // The "in phase" reading: both lines at their peak together, per axis
            // (|W S| + |W D|)/√2, combined over the axes (the beating envelope's maximum).
            let ls =
                seat_lines(&study, &detuned_lines(&lines, e, cse.detuned_hz / 10.0))?.remove(0);
            let fac = seat_comfort_factors()?;
            let env = (0..3)
                .map(|i| {
                    let s: f64 = ls
                        .iter()
                        .map(|l| {
                            fac.k[i] * fac.weighting[i].magnitude(l.freq_hz) * l.amplitude[i].norm()
                        })
                        .sum();
                    s * s / 2.0
                })
                .sum::<f64>()
                .sqrt();
            p.marker(x, cse.a_v_m_s2, COLORS[0], cse.sign > 0);
            p.marker(x, cse.mtvv_m_s2, COLORS[4], cse.sign > 0);
            p.marker(x, env, COLORS[2], cse.sign > 0);
            println!(
                "    {:<24} {} a_v {:.4}  MTVV {:.4}  in-phase envelope {:.4}",
                cse.engine,
                if cse.sign < 0 { "−" } else { "+" },
                cse.a_v_m_s2,
                cse.mtvv_m_s2,
                env
            );
        }
    }
    p.hline(sync, "black", "synchronised a_v");
    p.hline(LIMIT_M_S2, "#d62728", "comfort limit 0.03 g");
    p.legend
        .push(("a_v: hollow −δ, filled +δ".into(), COLORS[0].into(), false));
    p.legend
        .push(("beating MTVV (1 s)".into(), COLORS[4].into(), false));
    p.legend
        .push(("in-phase envelope".into(), COLORS[2].into(), false));
    p.write(&dir, "validation-fig11-12.svg")?;

    // Speed sweep with crossings (beyond the paper).
    let speeds = linear_grid(2.0, 20.0, 361)?;
    let sw = speed_sweep(&study, CRUISE, &speeds, &modes)?.remove(0);
    let mut p = Plot::new(
        "Comfort vs rotor speed (1P, all engines in phase, cruise) with our coupled modes",
        "rotor speed (Hz)",
        "a_v (m/s² RMS)",
        (2.0, 20.0),
        (1e-2, 1.0),
    );
    p.log_y = true;
    p.line(
        &speeds,
        &sw.one_p_a_v_m_s2,
        COLORS[0],
        false,
        "a_v, 1P 160 N",
    );
    p.hline(LIMIT_M_S2, "#d62728", "0.03 g");
    for (i, cr) in sw.crossings.iter().enumerate() {
        p.vline(
            cr.speed_hz,
            "#555",
            &format!("{:.2} {}", cr.mode_hz, cr.label),
            i % 2,
        );
    }
    p.write(&dir, "validation-speed-sweep.svg")?;
    println!("\n## speed sweep peaks (cruise)");
    for pk in &sw.peaks {
        println!(
            "  {:.2} Hz a_v {:.4}  nearest mode {:.3} Hz {}",
            pk.speed_hz, pk.a_v_m_s2, pk.nearest_mode_hz, pk.nearest_mode_label
        );
    }
    Ok(())
}
