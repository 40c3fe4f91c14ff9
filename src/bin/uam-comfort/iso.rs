//! ISO 2631-1 subcommands: `weighting`.

use crate::UserError;
use clap::Args;
use uam_comfort::iso2631::Weighting;

#[derive(Args)]
pub struct WeightingArgs {
    /// Weighting name (Wk, Wd, Wc, We, Wj, Wf, Wb, Wm; case-insensitive).
    name: String,
    /// Frequencies in Hz, comma-separated.
    #[arg(long, value_delimiter = ',', required = true)]
    freq: Vec<f64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort weighting <NAME> --freq F1,F2,... [--json]`
pub fn weighting(args: &WeightingArgs) -> Result<String, UserError> {
    let w = Weighting::from_name(&args.name).ok_or_else(|| {
        let names: Vec<_> = Weighting::ALL.iter().map(|w| w.name()).collect();
        UserError(format!(
            "unknown weighting '{}': expected one of {}",
            args.name,
            names.join(", ")
        ))
    })?;
    let mut points = Vec::with_capacity(args.freq.len());
    for &f in &args.freq {
        if !f.is_finite() || f < 0.0 {
            return Err(UserError(format!(
                "--freq: every frequency must be finite and >= 0 Hz, got {f}"
            )));
        }
        let h = w.response(f);
        points.push((f, h.norm(), h.arg().to_degrees()));
    }
    if args.json {
        let pts: Vec<_> = points
            .iter()
            .map(|&(f, m, ph)| serde_json::json!({"frequency_hz": f, "magnitude": m, "phase_deg": ph}))
            .collect();
        Ok(serde_json::json!({"weighting": w.name(), "points": pts}).to_string())
    } else {
        let mut out = format!("{:>12}  {:>10}  {:>10}\n", "freq_hz", "|W|", "phase_deg");
        for (f, m, ph) in points {
            out.push_str(&format!("{f:>12.4}  {m:>10.5}  {ph:>10.2}\n"));
        }
        Ok(out.trim_end().to_string())
    }
}
