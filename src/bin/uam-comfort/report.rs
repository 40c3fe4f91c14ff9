//! `uam-comfort report`: the comfort verdict of a scenario's operation (docs/cli.md).

use crate::UserError;
use crate::scenario::Loaded;
use clap::Args;
use std::path::PathBuf;
use uam_comfort::analyses::report::report;
use uam_comfort::analyses::seat_response::coupled_modes;

#[derive(Args)]
pub struct ReportArgs {
    /// Scenario file (JSON, docs/scenario.md); its `operation` section sets the loads.
    scenario: PathBuf,
    /// Print JSON (the structure the web app publishes as `report`).
    #[arg(long)]
    json: bool,
}

/// `uam-comfort report <SCENARIO> [--json]`
pub fn report_cmd(args: &ReportArgs) -> Result<String, UserError> {
    let loaded = Loaded::read(&args.scenario)?;
    let modes = loaded.at(coupled_modes(loaded.system()))?;
    let r = loaded.at(report(&loaded.spec, loaded.system(), &modes))?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let mut out = format!(
        "{}\ncomfort at node {} (ISO 2631-1 seat surface: Wd, Wd, Wk; k = 1)\n",
        r.title,
        r.contact.node()
    );
    out.push_str("rotors:\n");
    for r in &r.rotors {
        let l = &r.loads_1p;
        out.push_str(&format!(
            "  {:<24} at {:<28} {:>7.3} Hz ({:>6.0} rpm), phase {:>6.1}°, {} blades, {}; 1P F [{:.1}, {:.1}, {:.1}] N, M [{:.1}, {:.1}, {:.1}] N m{}\n",
            r.name,
            r.node,
            r.speed_hz,
            r.speed_rpm(),
            r.phase_deg,
            r.blades,
            r.spin.name(),
            l.force_n[0],
            l.force_n[1],
            l.force_n[2],
            l.moment_n_m[0],
            l.moment_n_m[1],
            l.moment_n_m[2],
            if r.loads_nb.is_zero() { String::new() } else { format!("; {}P loads", r.blades) }
        ));
    }
    for c in &r.conditions {
        out.push_str(&format!(
            "\n{}\n  {:<10} {:>9} {:>9} {:>9} {:>9} {:>7}  {:<14} {:<28} dominant\n",
            crate::analyses::describe_flight(&c.flight),
            "occupant",
            "a_wx",
            "a_wy",
            "a_wz",
            "a_v",
            "a_v_g",
            "paper level",
            "ISO 2631-1 Annex C"
        ));
        for o in &c.occupants {
            let mode = o.dominant_mode.as_ref().map_or(String::from("-"), |m| {
                format!("{:.2} Hz mode ({})", m.frequency_hz, m.label)
            });
            out.push_str(&format!(
                "  {:<10} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>7.4}  {:<14} {:<28} {:.3} Hz, axis {}, nearest {}\n",
                o.occupant,
                o.a_w_m_s2[0],
                o.a_w_m_s2[1],
                o.a_w_m_s2[2],
                o.a_v_m_s2,
                o.a_v_g,
                o.paper_level,
                o.iso_label,
                o.dominant_freq_hz,
                o.dominant_axis,
                mode
            ));
        }
        let stopped: Vec<&str> = c
            .rotors
            .iter()
            .filter(|r| !r.turning)
            .map(|r| r.rotor.as_str())
            .collect();
        if !stopped.is_empty() {
            out.push_str(&format!("  stopped: {}\n", stopped.join(", ")));
        }
        if c.occupants.len() > 1 {
            out.push_str(&format!(
                "  worst seat: {} (a_v {:.4} m/s²)\n",
                c.worst_occupant, c.worst_a_v_m_s2
            ));
        }
    }
    out.push_str("\na_w, a_v: m/s² RMS; lines at equal frequency add coherently, at distinct frequencies in mean square");
    Ok(out)
}
