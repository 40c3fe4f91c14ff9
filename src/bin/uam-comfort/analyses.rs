//! The paper's analyses: `seat-response`, `desync` (docs/analyses.md).

use crate::UserError;
use clap::Args;
use std::path::PathBuf;
use uam_comfort::analyses::desync::{NOMINAL_ENGINE_HZ, desync};
use uam_comfort::analyses::flight::{FlightCondition, engine_nodes};
use uam_comfort::analyses::seat_response::seat_response;
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::frf::linear_grid;
use uam_comfort::dynamics::state_space::NodeRef;
use uam_comfort::iso2631::comfort::{PaperLevel, STANDARD_GRAVITY_M_S2};

/// Reads, parses and assembles a scenario; finds its engines.
fn load(path: &std::path::Path) -> Result<(SecondOrderSystem, Vec<NodeRef>), UserError> {
    let (spec, assembly) = crate::scenario::load(path)?;
    let engines = engine_nodes(&spec);
    if engines.is_empty() {
        return Err(UserError(format!(
            "{}: no engine inputs ('<component>/<node>/fx') among the scenario's inputs",
            path.display()
        )));
    }
    Ok((assembly.system, engines))
}

fn condition(name: &str) -> Result<FlightCondition, UserError> {
    FlightCondition::from_name(name).ok_or_else(|| {
        UserError(format!(
            "--condition: expected 'cruise' or 'transition', got '{name}'"
        ))
    })
}

#[derive(Args)]
pub struct SeatResponseArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Flight condition: cruise (10°) or transition (45°), 160 N per engine.
    #[arg(long, default_value = "cruise")]
    condition: String,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.5)]
    freq_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 80.0)]
    freq_max: f64,
    /// Number of frequencies (linear spacing).
    #[arg(long, default_value_t = 400)]
    points: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort seat-response <SCENARIO> [--condition C] [--freq-min F --freq-max F --points N]
/// [--json]`
pub fn seat_response_cmd(args: &SeatResponseArgs) -> Result<String, UserError> {
    let flight = condition(&args.condition)?;
    if !(args.freq_min.is_finite() && args.freq_max.is_finite()) {
        return Err(UserError(
            "--freq-min/--freq-max: must be finite".to_owned(),
        ));
    }
    let grid = linear_grid(args.freq_min, args.freq_max, args.points)?;
    let (sys, engines) = load(&args.scenario)?;
    let r = seat_response(&sys, &engines, &flight, &grid)?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let mut out = format!(
        "seat pad, all {} engines in phase, {} ({}°, {} N)\n",
        engines.len(),
        flight.name,
        flight.incidence_deg,
        flight.thrust_amplitude_n
    );
    out.push_str(&format!(
        "{:>9}  {:>11}  {:>11}  {:>11}  {:>11}  {:>11}  {:>11}  {:>10}  level\n",
        "freq_hz", "|ax|", "|ay|", "|az|", "Wd|ax|", "Wd|ay|", "Wk|az|", "a_v_rms"
    ));
    for (k, f) in r.frequencies_hz.iter().enumerate() {
        out.push_str(&format!(
            "{f:>9.3}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>10.4e}  {}\n",
            r.accel_m_s2[0][k],
            r.accel_m_s2[1][k],
            r.accel_m_s2[2][k],
            r.weighted_m_s2[0][k],
            r.weighted_m_s2[1][k],
            r.weighted_m_s2[2][k],
            r.a_v_m_s2[k],
            PaperLevel::rate(r.a_v_m_s2[k]).label()
        ));
    }
    out.push_str("elastic coupled modes in range:\n");
    for m in &r.modes {
        out.push_str(&format!("  {:>9.3} Hz  {}\n", m.frequency_hz, m.label));
    }
    out.push_str("accelerations: peak, m/s²; a_v: RMS of the single line (Eq. 6, k = 1)");
    Ok(out)
}

#[derive(Args)]
pub struct DesyncArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Detunings, percent, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "2,5")]
    delta_pct: Vec<f64>,
    /// Flight condition: cruise or transition.
    #[arg(long, default_value = "cruise")]
    condition: String,
    /// Nominal engine frequency, Hz.
    #[arg(long, default_value_t = NOMINAL_ENGINE_HZ)]
    nominal_hz: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort desync <SCENARIO> [--delta-pct 2,5] [--condition C] [--nominal-hz F] [--json]`
pub fn desync_cmd(args: &DesyncArgs) -> Result<String, UserError> {
    let flight = condition(&args.condition)?;
    for d in &args.delta_pct {
        if !(d.is_finite() && *d > 0.0 && *d < 100.0) {
            return Err(UserError(format!(
                "--delta-pct: each value must be in (0, 100), got {d}"
            )));
        }
    }
    if !(args.nominal_hz.is_finite() && args.nominal_hz > 0.0) {
        return Err(UserError(format!(
            "--nominal-hz: must be finite and > 0, got {}",
            args.nominal_hz
        )));
    }
    let (sys, engines) = load(&args.scenario)?;
    let mut studies = Vec::new();
    for d in &args.delta_pct {
        studies.push(desync(&sys, &engines, &flight, args.nominal_hz, d / 100.0)?);
    }
    if args.json {
        return Ok(serde_json::to_string(&studies)?);
    }
    let g = STANDARD_GRAVITY_M_S2;
    let mut out = String::new();
    for s in &studies {
        out.push_str(&format!(
            "{} ({}°, {} N), nominal {} Hz, δ = {} %: synchronised a_v = {:.4} m/s² ({:.4} g, {}); comfort limit {:.4} m/s²\n",
            s.flight.name,
            s.flight.incidence_deg,
            s.flight.thrust_amplitude_n,
            s.nominal_hz,
            100.0 * s.delta,
            s.synchronised_a_v_m_s2,
            s.synchronised_a_v_m_s2 / g,
            PaperLevel::rate(s.synchronised_a_v_m_s2).label(),
            s.comfort_limit_m_s2
        ));
        out.push_str(&format!(
            "  {:<24} {:>5} {:>9} {:>11} {:>8} {:>11} {:<14} {:<14} iso\n",
            "engine", "speed", "f_hz", "a_v_m_s2", "a_v_g", "mtvv_m_s2", "level", "level_mtvv"
        ));
        for c in &s.cases {
            out.push_str(&format!(
                "  {:<24} {:>5} {:>9.3} {:>11.4e} {:>8.4} {:>11.4e} {:<14} {:<14} {}\n",
                c.engine,
                if c.sign < 0 { "-" } else { "+" },
                c.detuned_hz,
                c.a_v_m_s2,
                c.a_v_m_s2 / g,
                c.mtvv_m_s2,
                c.paper_level,
                c.paper_level_mtvv,
                c.iso_label
            ));
        }
    }
    out.push_str("a_v: long-term RMS (lines at distinct frequencies add as RSS); mtvv: max 1 s running RMS of the beating signal");
    Ok(out)
}
