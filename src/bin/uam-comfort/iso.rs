//! ISO 2631-1 subcommands: `weighting`, `rate-signal`.

use crate::{UserError, options};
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
    if args.freq.len() > uam_comfort::model::budget::MAX_FREQUENCY_POINTS {
        options::points("--freq", args.freq.len())?;
    }
    for &f in &args.freq {
        let f = crate::options::frequency("--freq", f)?;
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

/// Contact location on the command line.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum LocationArg {
    /// Seat surface (Wd, Wd, Wk; k = 1, 1, 1).
    Seat,
    /// Seat back (Wc, Wd, Wd; k = 0.8, 0.5, 0.4).
    Back,
    /// Feet (Wk, Wk, Wk; k = 0.25, 0.25, 0.4).
    Feet,
}

#[derive(Args)]
pub struct RateSignalArgs {
    /// CSV file: header `t,ax,ay,az` (s, m/s²; any subset of axes) or a phyphox export; or a
    /// universal file (`.unv`/`.uff`) with dataset 58 time responses at one node.
    file: std::path::PathBuf,
    /// Contact location (selects weightings and multiplying factors).
    #[arg(long, value_enum, default_value = "seat")]
    location: LocationArg,
    /// Daily exposure in hours for the Annex B health guidance (default: the record duration).
    #[arg(long)]
    duration_h: Option<f64>,
    /// Accelerations in the file are in g (× 9.80665 m/s²).
    #[arg(long)]
    in_g: bool,
    /// Weight by FFT (offline reference) instead of the streaming digital filter.
    #[arg(long)]
    fft: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort rate-signal <FILE> [--location seat|back|feet] [--duration-h H] [--in-g] [--json]`
pub fn rate_signal(args: &RateSignalArgs) -> Result<String, UserError> {
    use uam_comfort::iso2631::evaluation::Location;
    use uam_comfort::iso2631::rating::{Method, RatingOptions, rate_record};
    use uam_comfort::iso2631::signal_csv::{CsvOptions, read_accel_csv, unit_warnings};

    let csv_options = CsvOptions {
        in_g: args.in_g,
        ..Default::default()
    };
    let is_uff = uam_comfort::import::inspect::Format::of_name(&args.file.display().to_string())
        == Some(uam_comfort::import::inspect::Format::Uff);
    let record = if is_uff {
        // A universal file's dataset 58 time responses, like the CSV's columns.
        let uff = crate::import::read_uff(&args.file)?;
        let mut r =
            uam_comfort::import::uff::accel_record(&uff).map_err(|e| UserError(e.to_string()))?;
        if args.in_g {
            for a in r.axes.iter_mut().flatten() {
                a.iter_mut()
                    .for_each(|x| *x *= uam_comfort::iso2631::comfort::STANDARD_GRAVITY_M_S2);
            }
        }
        r
    } else {
        let file = std::fs::File::open(&args.file)
            .map_err(|e| UserError(format!("{}: {e}", args.file.display())))?;
        read_accel_csv(std::io::BufReader::new(file), &csv_options)
            .map_err(|e| UserError(format!("{}: {e}", args.file.display())))?
    };
    for w in unit_warnings(&record, &csv_options) {
        crate::scenario::warn(format!("warning: {}: {w}", args.file.display()));
    }
    let exposure_s = match args.duration_h {
        Some(h) => Some(options::positive("--duration-h", h)? * 3600.0),
        None => None,
    };
    let options = RatingOptions {
        location: match args.location {
            LocationArg::Seat => Location::SeatSurface,
            LocationArg::Back => Location::SeatBack,
            LocationArg::Feet => Location::Feet,
        },
        exposure_s,
        method: if args.fft {
            Method::Fft
        } else {
            Method::DigitalFilter
        },
    };
    let rating = rate_record(&record, &options)?;
    let flags: Vec<String> = rating.flags.iter().map(ToString::to_string).collect();
    if args.json {
        return Ok(rating_json(&rating, record.resampled).to_string());
    }
    let mut out = format!(
        "{}: {:.3} s at {:.3} Hz{}, location {}\n",
        args.file.display(),
        rating.duration_s,
        rating.sample_rate_hz,
        if record.resampled { " (resampled)" } else { "" },
        rating.location.name()
    );
    out.push_str(&format!(
        "{:>4}  {:>9}  {:>5}  {:>10}  {:>10}  {:>12}  {:>6}\n",
        "axis", "weighting", "k", "a_w m/s2", "MTVV m/s2", "VDV m/s^1.75", "crest"
    ));
    let opt = |v: Option<f64>, p: usize| v.map_or("-".to_string(), |v| format!("{v:.p$}"));
    for a in &rating.axes {
        out.push_str(&format!(
            "{:>4}  {:>9}  {:>5.2}  {:>10.4}  {:>10}  {:>12.4}  {:>6}\n",
            a.axis.name(),
            a.weighting.name(),
            a.k,
            a.metrics.a_w,
            opt(a.metrics.mtvv, 4),
            a.metrics.vdv,
            opt(a.metrics.crest_factor, 2)
        ));
    }
    out.push_str(&format!(
        "a_v = {:.4} m/s2: ISO 2631-1 Annex C: {}; paper: {}\n",
        rating.a_v_m_s2,
        rating.iso_comfort.label(),
        rating.paper_level.label()
    ));
    if let Some(m) = rating.msdv_z_m_s1_5 {
        out.push_str(&format!("MSDV_z (Wf) = {m:.4e} m/s^1.5\n"));
    }
    if let Some(h) = rating.health {
        out.push_str(&format!(
            "health guidance (Annex B, not a verdict), {:.2} h: k*a_w = {:.4} m/s2, T^1/2 zone {:.3}-{:.3}: {}; T^1/4 zone {:.3}-{:.3}: {}; VDV {:.3}: {}\n",
            h.exposure_s / 3600.0,
            h.a_w_health_m_s2,
            h.zone_root_t_m_s2.0,
            h.zone_root_t_m_s2.1,
            h.root_t.label(),
            h.zone_fourth_root_t_m_s2.0,
            h.zone_fourth_root_t_m_s2.1,
            h.fourth_root_t.label(),
            h.vdv_exposure_m_s1_75,
            h.vdv.label()
        ));
    }
    if flags.is_empty() {
        out.push_str("flags: none (basic method sufficient)");
    } else {
        out.push_str(&format!("flags: {}", flags.join("; ")));
    }
    Ok(out)
}

/// The `rate-signal --json` structure of a rating (also `simulate`'s `rating`): one builder, so
/// both print the same keys.
pub fn rating_json(
    rating: &uam_comfort::iso2631::rating::Rating,
    resampled: bool,
) -> serde_json::Value {
    let flags: Vec<String> = rating.flags.iter().map(ToString::to_string).collect();
    let mut axes = serde_json::Map::new();
    for a in &rating.axes {
        axes.insert(
            a.axis.name().to_string(),
            serde_json::json!({
                "weighting": a.weighting.name(),
                "k": a.k,
                "a_w": a.metrics.a_w,
                "mtvv": a.metrics.mtvv,
                "vdv": a.metrics.vdv,
                "crest_factor": a.metrics.crest_factor,
            }),
        );
    }
    let health = rating.health.map(|h| {
        serde_json::json!({
            "note": "ISO 2631-1 Annex B guidance, not a verdict",
            "exposure_h": h.exposure_s / 3600.0,
            "a_w_health": h.a_w_health_m_s2,
            "root_t_zone": [h.zone_root_t_m_s2.0, h.zone_root_t_m_s2.1],
            "root_t": h.root_t.label(),
            "fourth_root_t_zone": [h.zone_fourth_root_t_m_s2.0, h.zone_fourth_root_t_m_s2.1],
            "fourth_root_t": h.fourth_root_t.label(),
            "vdv_exposure": h.vdv_exposure_m_s1_75,
            "vdv": h.vdv.label(),
        })
    });
    serde_json::json!({
        "sample_rate_hz": rating.sample_rate_hz,
        "duration_s": rating.duration_s,
        "location": rating.location.name(),
        "resampled": resampled,
        "axes": axes,
        "a_v": rating.a_v_m_s2,
        "comfort": {
            "iso": rating.iso_comfort.label(),
            "paper": rating.paper_level.label(),
        },
        "msdv_z": rating.msdv_z_m_s1_5,
        "health": health,
        "flags": flags,
    })
}
