//! `uam-comfort simulate`: the transient response of a scenario to a load record or a rotor
//! speed schedule, and the ISO 2631-1 rating of its seat signals (docs/time-domain.md).

use crate::{UserError, options};
use clap::{ArgGroup, Args};
use serde_json::{Value, json};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use uam_comfort::analyses::load_csv::{LoadRecord, RecordCursor, read_accel_file, read_load_csv};
use uam_comfort::analyses::schedule::{LoadHistory, parse_schedule};
use uam_comfort::analyses::transient::{
    ScheduleInputs, SeatSignals, base_accel_inputs, output_is_zero, scenario_inputs, seat_signals,
};
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::signals::{resolve_all, resolve_output};
use uam_comfort::dynamics::state_space::{Input, Output, build_state_space};
use uam_comfort::dynamics::time_response::{Discretised, discretise_foh, simulate};
use uam_comfort::iso2631::rating::{Rating, RatingOptions, rate_record};
use uam_comfort::iso2631::signal_csv::{CsvOptions, MIN_SAMPLE_RATE_HZ, uniform_record};
use uam_comfort::model::VehicleSpec;

/// Lowest default sample rate of a schedule, Hz (the ISO 2631-1 weightings reach 80 Hz).
const MIN_DEFAULT_FS_HZ: f64 = 256.0;
/// Default samples per period of the highest line of a schedule.
const SAMPLES_PER_LINE_PERIOD: f64 = 10.0;

#[derive(Args)]
#[command(group(ArgGroup::new("excitation").required(true).args(["loads", "schedule", "load_psd", "base_accel"])))]
pub struct SimulateArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Load record (CSV): a `t` column (s) and one column per scenario input (the names
    /// `frf --input` accepts); a base-acceleration input takes a measured floor acceleration.
    #[arg(long)]
    loads: Option<PathBuf>,
    /// Measured floor acceleration as the prescribed acceleration of a base: a CSV `t,ax,ay,az`
    /// (m/s², any subset of axes; the `rate-signal` format) or a universal file (.unv/.uff) with
    /// dataset-58 time responses at one node. Axis x, y, z drives `<base>/ux`, `uy`, `uz`.
    #[arg(long)]
    base_accel: Option<PathBuf>,
    /// The base `--base-accel` drives (default: the scenario's only base).
    #[arg(long, requires = "base_accel")]
    base_node: Option<String>,
    /// Rotor speed schedule and gusts (JSON, docs/time-domain.md).
    #[arg(long)]
    schedule: Option<PathBuf>,
    /// Random loads instead of a time history (CSV): an `f` column (Hz) and one column per input,
    /// one-sided PSD; prints the response PSDs and the weighted r.m.s. (no time simulation).
    #[arg(long)]
    load_psd: Option<PathBuf>,
    /// Output names, comma-separated (default: the scenario's outputs).
    #[arg(long, value_delimiter = ',')]
    output: Vec<String>,
    /// Simulated time, s (default: the record's span, or the schedule's duration).
    #[arg(long)]
    duration: Option<f64>,
    /// Sample rate, Hz (default: the record's, or max(256, 10 x the highest line) for a schedule).
    #[arg(long)]
    fs: Option<f64>,
    /// Also write the rated seat signals as a `rate-signal` CSV (`t,ax,ay,az`).
    #[arg(long)]
    seat_csv: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// What drives the model.
enum Excitation {
    Record(LoadRecord),
    Schedule(LoadHistory, ScheduleInputs),
}

fn read_file(path: &Path) -> Result<std::io::BufReader<std::fs::File>, UserError> {
    let f = std::fs::File::open(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))?;
    Ok(std::io::BufReader::new(f))
}

/// The scenario's inputs with the names a load or PSD column may give each
/// ([`scenario_inputs`]).
fn inputs_with_names(
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
) -> Result<(Vec<Input>, Vec<Vec<String>>), UserError> {
    scenario_inputs(spec, sys).map_err(|e| UserError(e.to_string()))
}

/// The excitation and the state-space inputs it drives.
fn excitation(
    args: &SimulateArgs,
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
) -> Result<(Excitation, Vec<Input>), UserError> {
    if let Some(path) = &args.loads {
        let (inputs, names) = inputs_with_names(spec, sys)?;
        let record = read_load_csv(read_file(path)?, &names)
            .map_err(|e| UserError(format!("{}: {e}", path.display())))?;
        return Ok((Excitation::Record(record), inputs));
    }
    if let Some(path) = &args.base_accel {
        let text = crate::scenario::read_text(path)?;
        let name = path.display().to_string();
        let accel = read_accel_file(&name, &text).map_err(UserError)?;
        let rec = base_accel_inputs(spec, sys, args.base_node.as_deref(), &accel)
            .map_err(|e| UserError(format!("{name}: {e}")))?;
        return Ok((Excitation::Record(rec.record), rec.inputs));
    }
    let path = args.schedule.as_ref().ok_or_else(|| {
        UserError("give --loads FILE.csv, --base-accel FILE or --schedule FILE.json".into())
    })?;
    let text = crate::scenario::read_text(path)?;
    let in_file = |e: String| UserError(format!("{}: {e}", path.display()));
    let schedule = parse_schedule(&text).map_err(|e| in_file(e.to_string()))?;
    let history = LoadHistory::new(&spec.operation_or_default(), &schedule)
        .map_err(|e| in_file(e.to_string()))?;
    let inputs = ScheduleInputs::new(sys, &history).map_err(|e| in_file(e.to_string()))?;
    let list = inputs.inputs.clone();
    Ok((Excitation::Schedule(history, inputs), list))
}

/// The outputs asked for (scenario or signal names), default the scenario's.
fn requested_outputs(
    args: &SimulateArgs,
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
) -> Result<Vec<Output>, UserError> {
    let all = resolve_all(sys, "outputs", &spec.outputs, resolve_output)?;
    if args.output.is_empty() {
        return Ok(all);
    }
    args.output
        .iter()
        .map(
            |name| match crate::dynamics::pick_output(spec, &all, name) {
                Some(o) => Ok(o.clone()),
                None => Ok(resolve_output(sys, "--output", name)?),
            },
        )
        .collect()
}

/// Sample rate, start time and number of samples.
fn timing(args: &SimulateArgs, ex: &Excitation) -> Result<(f64, f64, usize), UserError> {
    let fs_opt = match args.fs {
        Some(f) => Some(options::positive("--fs", options::frequency("--fs", f)?)?),
        None => None,
    };
    let dur_opt = match args.duration {
        Some(d) => Some(options::positive("--duration", d)?),
        None => None,
    };
    let (fs, t0, span) = match ex {
        Excitation::Record(r) => {
            let (first, last) = (r.t_s[0], r.t_s[r.t_s.len() - 1]);
            let fs = fs_opt.unwrap_or((r.t_s.len() - 1) as f64 / (last - first));
            let span = last - first;
            if let Some(d) = dur_opt
                && d > span * (1.0 + 1e-12)
            {
                return Err(UserError(format!(
                    "--duration: {d} s is longer than the load record ({span} s)"
                )));
            }
            (fs, first, dur_opt.unwrap_or(span))
        }
        Excitation::Schedule(h, _) => {
            let f_line = h.max_line_freq_hz();
            let fs = fs_opt.unwrap_or(
                (SAMPLES_PER_LINE_PERIOD * f_line)
                    .max(MIN_DEFAULT_FS_HZ)
                    .ceil(),
            );
            if fs < 2.0 * f_line {
                return Err(UserError(format!(
                    "--fs: {fs} Hz is below twice the highest load line of the schedule \
                     (2 x {f_line} Hz): the line would alias; give at least {} Hz",
                    (2.0 * f_line).ceil()
                )));
            }
            (fs, 0.0, dur_opt.unwrap_or(h.duration_s))
        }
    };
    if fs < MIN_SAMPLE_RATE_HZ {
        return Err(UserError(format!(
            "--fs: {fs} Hz is below {MIN_SAMPLE_RATE_HZ} Hz (no ISO 2631-1 band survives)"
        )));
    }
    let n = (span * fs * (1.0 + 1e-12)).floor() + 1.0;
    if !(n.is_finite()
        && n >= 2.0
        && n <= uam_comfort::model::budget::MAX_SIMULATION_SAMPLES as f64)
    {
        return Err(UserError(format!(
            "--duration/--fs: {span} s at {fs} Hz is {n} samples, between 2 and {} allowed",
            uam_comfort::model::budget::MAX_SIMULATION_SAMPLES
        )));
    }
    Ok((fs, t0, n as usize))
}

/// What the run keeps: times, requested outputs, seat axes (all bounded by the budget check).
struct Kept {
    time_s: Vec<f64>,
    outputs: Vec<Vec<f64>>,
    seat: Vec<Vec<f64>>,
}

fn run(
    disc: &Discretised,
    ex: &Excitation,
    (t0, n): (f64, usize),
    n_requested: usize,
    seat_rows: &[usize],
) -> Result<Kept, UserError> {
    let mut kept = Kept {
        time_s: Vec::with_capacity(n),
        outputs: vec![Vec::with_capacity(n); n_requested],
        seat: vec![Vec::with_capacity(n); seat_rows.len()],
    };
    let sink = |_: usize, t: f64, y: &[f64], kept: &mut Kept| {
        kept.time_s.push(t);
        for (o, v) in kept.outputs.iter_mut().enumerate() {
            v.push(y[o]);
        }
        for (s, &row) in seat_rows.iter().enumerate() {
            kept.seat[s].push(y[row]);
        }
    };
    match ex {
        Excitation::Record(r) => {
            let mut cursor = RecordCursor::new(r);
            simulate(
                disc,
                t0,
                n,
                |t, u| cursor.sample(t, u),
                |k, t, y| sink(k, t, y, &mut kept),
            )?
        }
        Excitation::Schedule(h, inputs) => simulate(
            disc,
            t0,
            n,
            |t, u| inputs.sample(h, t, u),
            |k, t, y| sink(k, t, y, &mut kept),
        )?,
    }
    Ok(kept)
}

/// The seat record rated exactly as `rate-signal` rates the same samples read from a CSV.
fn rate_seat(kept: &Kept, seat_axes: &[usize]) -> Result<(Rating, bool), String> {
    let mut data: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for (s, &axis) in seat_axes.iter().enumerate() {
        data[axis] = kept.seat[s].clone();
    }
    let lines: Vec<usize> = (0..kept.time_s.len()).map(|k| k + 2).collect();
    let record = uniform_record(kept.time_s.clone(), &lines, data, 1, &CsvOptions::default())
        .map_err(|e| e.to_string())?;
    let rating = rate_record(&record, &RatingOptions::default()).map_err(|e| e.to_string())?;
    Ok((rating, record.resampled))
}

fn write_seat_csv(path: &Path, kept: &Kept, seat_axes: &[usize]) -> Result<(), UserError> {
    let fail = |e: std::io::Error| UserError(format!("{}: cannot write: {e}", path.display()));
    let f = std::fs::File::create(path).map_err(fail)?;
    let mut w = std::io::BufWriter::new(f);
    let names = ["ax", "ay", "az"];
    let header: Vec<&str> = std::iter::once("t")
        .chain(seat_axes.iter().map(|&a| names[a]))
        .collect();
    writeln!(w, "{}", header.join(",")).map_err(fail)?;
    for (k, t) in kept.time_s.iter().enumerate() {
        write!(w, "{t}").map_err(fail)?;
        for s in &kept.seat {
            write!(w, ",{}", s[k]).map_err(fail)?;
        }
        writeln!(w).map_err(fail)?;
    }
    w.flush().map_err(fail)
}

/// `uam-comfort simulate SCENARIO (--loads FILE.csv | --base-accel FILE [--base-node NAME] |
/// --schedule FILE.json) [--output NAMES]
/// [--duration S] [--fs HZ] [--seat-csv FILE] [--json]`
pub fn simulate_cmd(args: &SimulateArgs) -> Result<String, UserError> {
    let (spec, assembly) = crate::scenario::load(&args.scenario)?;
    let sys = &assembly.system;
    if let Some(path) = &args.load_psd {
        return random_cmd(args, path, &spec, sys);
    }
    let (ex, inputs) = excitation(args, &spec, sys)?;
    let requested = requested_outputs(args, &spec, sys)?;
    let seat: Option<SeatSignals> = seat_signals(&spec, sys);
    let mut outputs = requested.clone();
    if let Some(s) = &seat {
        outputs.extend(s.axes.iter().map(|(_, o)| o.clone()));
    }
    let ss = build_state_space(sys, &inputs, &outputs)
        .map_err(|e| UserError(format!("{}: {e}", args.scenario.display())))?;
    // Seat axes the model moves (a rig's x, y rows are identically zero).
    let (seat_axes, seat_rows): (Vec<usize>, Vec<usize>) = seat
        .iter()
        .flat_map(|s| s.axes.iter().enumerate())
        .map(|(j, (axis, _))| (*axis, requested.len() + j))
        .filter(|(_, row)| !output_is_zero(&ss, *row))
        .unzip();
    let timing = timing(args, &ex)?;
    uam_comfort::model::budget::check_simulation_size(
        "--duration/--fs",
        ss.a.nrows(),
        ss.b.ncols(),
        requested.len() + seat_rows.len() + 1,
        timing.2,
    )
    .map_err(|e| UserError(e.to_string()))?;
    let disc = discretise_foh(&ss, timing.0)
        .map_err(|e| UserError(format!("{}: {e}", args.scenario.display())))?;
    if let Some(m) = disc.above_nyquist.first() {
        crate::scenario::warn(format!(
            "warning: {} mode(s) above the Nyquist frequency {} Hz (lowest {:.1} Hz, seen at its alias {:.1} Hz): \
             propagated exactly but not resolved by the samples; raise --fs to resolve them",
            disc.above_nyquist.len(),
            timing.0 / 2.0,
            m.natural_freq_hz,
            m.aliased_freq_hz
        ));
    }
    let kept = run(
        &disc,
        &ex,
        (timing.1, timing.2),
        requested.len(),
        &seat_rows,
    )?;
    let rating = if seat_axes.is_empty() {
        None
    } else {
        match rate_seat(&kept, &seat_axes) {
            Ok(r) => Some(r),
            Err(e) => {
                crate::scenario::warn(format!("warning: no ISO 2631-1 rating of the seat: {e}"));
                None
            }
        }
    };
    if let Some(path) = &args.seat_csv {
        if seat_axes.is_empty() {
            return Err(UserError(
                "--seat-csv: the scenario has no seat signal to write".into(),
            ));
        }
        write_seat_csv(path, &kept, &seat_axes)?;
    }
    if args.json {
        return Ok(json_output(&kept, &requested, &disc, &seat, rating.as_ref()).to_string());
    }
    Ok(text_output(
        &kept,
        &requested,
        &disc,
        &seat,
        rating.as_ref(),
    ))
}

fn json_output(
    kept: &Kept,
    requested: &[Output],
    disc: &Discretised,
    seat: &Option<SeatSignals>,
    rating: Option<&(Rating, bool)>,
) -> Value {
    let outputs: Vec<Value> = requested
        .iter()
        .zip(&kept.outputs)
        .map(|(o, v)| json!({"name": o.signal.name, "unit": o.signal.unit, "values": v}))
        .collect();
    let above: Vec<Value> = disc
        .above_nyquist
        .iter()
        .map(|m| {
            json!({
                "natural_freq_hz": m.natural_freq_hz,
                "damped_freq_hz": m.damped_freq_hz,
                "damping_ratio": m.damping_ratio,
                "aliased_freq_hz": m.aliased_freq_hz,
            })
        })
        .collect();
    json!({
        "sample_rate_hz": disc.sample_rate_hz,
        "time_s": kept.time_s,
        "outputs": outputs,
        "rated": seat.as_ref().map(|s| json!({"occupant": s.occupant, "node": s.node})),
        "rating": rating.map(|(r, resampled)| crate::iso::rating_json(r, *resampled)),
        "modes_above_nyquist": above,
    })
}

fn text_output(
    kept: &Kept,
    requested: &[Output],
    disc: &Discretised,
    seat: &Option<SeatSignals>,
    rating: Option<&(Rating, bool)>,
) -> String {
    let n = kept.time_s.len();
    let mut out = format!(
        "{n} samples at {} Hz ({} s to {} s), exact first-order hold; {} mode(s) above Nyquist\n",
        disc.sample_rate_hz,
        kept.time_s.first().copied().unwrap_or(0.0),
        kept.time_s.last().copied().unwrap_or(0.0),
        disc.above_nyquist.len()
    );
    out.push_str(&format!(
        "{:<32} {:>12} {:>12}  unit\n",
        "output", "peak", "rms"
    ));
    for (o, v) in requested.iter().zip(&kept.outputs) {
        let peak = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let rms = (v.iter().map(|x| x * x).sum::<f64>() / n.max(1) as f64).sqrt();
        out.push_str(&format!(
            "{:<32} {peak:>12.5e} {rms:>12.5e}  {}\n",
            o.signal.name, o.signal.unit
        ));
    }
    if let (Some(s), Some((r, _))) = (seat, rating) {
        out.push_str(&format!(
            "ISO 2631-1 rating of {}/{} (seat surface):\n",
            s.occupant, s.node
        ));
        for a in &r.axes {
            let opt = |v: Option<f64>| v.map_or("-".to_owned(), |v| format!("{v:.4}"));
            out.push_str(&format!(
                "  {}: {} a_w {:.4} m/s2, MTVV {} m/s2, VDV {:.4} m/s^1.75, crest {}\n",
                a.axis.name(),
                a.weighting.name(),
                a.metrics.a_w,
                opt(a.metrics.mtvv),
                a.metrics.vdv,
                opt(a.metrics.crest_factor)
            ));
        }
        out.push_str(&format!(
            "  a_v = {:.4} m/s2: {}; paper: {}\n",
            r.a_v_m_s2,
            r.iso_comfort.label(),
            r.paper_level.label()
        ));
        let flags: Vec<String> = r.flags.iter().map(ToString::to_string).collect();
        out.push_str(&format!(
            "  flags: {}",
            if flags.is_empty() {
                "none".to_owned()
            } else {
                flags.join("; ")
            }
        ));
    }
    out.trim_end().to_owned()
}

/// `simulate SCENARIO --load-psd FILE.csv [--output NAMES] [--json]`: response PSDs
/// `Σ|H|²S` and the ISO 2631-1 weighted r.m.s. of the seat signals (docs/time-domain.md).
fn random_cmd(
    args: &SimulateArgs,
    path: &Path,
    spec: &VehicleSpec,
    sys: &SecondOrderSystem,
) -> Result<String, UserError> {
    use uam_comfort::analyses::load_csv::read_psd_csv;
    use uam_comfort::analyses::random_response::{response_psd, weighted_rms};
    use uam_comfort::iso2631::evaluation::{AxisFactors, Location, Purpose, vector_sum};
    let (inputs, names) = inputs_with_names(spec, sys)?;
    let table = read_psd_csv(read_file(path)?, &names)
        .map_err(|e| UserError(format!("{}: {e}", path.display())))?;
    options::points("--load-psd rows", table.t_s.len())?;
    let requested = requested_outputs(args, spec, sys)?;
    let seat = seat_signals(spec, sys);
    let mut outputs = requested.clone();
    if let Some(s) = &seat {
        outputs.extend(s.axes.iter().map(|(_, o)| o.clone()));
    }
    options::response_size(
        "--load-psd",
        2 * sys.mass.nrows(),
        inputs.len(),
        outputs.len(),
        table.t_s.len(),
    )?;
    let ss = build_state_space(sys, &inputs, &outputs)
        .map_err(|e| UserError(format!("{}: {e}", args.scenario.display())))?;
    let r = response_psd(&ss, &table).map_err(|e| UserError(format!("{}: {e}", path.display())))?;
    let factors = AxisFactors::new(Location::SeatSurface, Purpose::Comfort)?;
    let mut axes = serde_json::Map::new();
    let mut a_w = [0.0; 3];
    if let Some(s) = &seat {
        for (j, (axis, _)) in s.axes.iter().enumerate() {
            let row = requested.len() + j;
            if output_is_zero(&ss, row) {
                continue;
            }
            let w = factors.weighting[*axis];
            a_w[*axis] = weighted_rms(&r.freq_hz, &r.psd[row], Some(w));
            axes.insert(
                ["x", "y", "z"][*axis].to_owned(),
                json!({"weighting": w.name(), "k": factors.k[*axis], "a_w": a_w[*axis]}),
            );
        }
    }
    let a_v = vector_sum(&a_w, &factors.k);
    if args.json {
        let outs: Vec<Value> = requested
            .iter()
            .enumerate()
            .map(|(o, out)| {
                json!({
                    "name": out.signal.name,
                    "unit": format!("({})²/Hz", out.signal.unit),
                    "psd": r.psd[o],
                    "rms": weighted_rms(&r.freq_hz, &r.psd[o], None),
                })
            })
            .collect();
        return Ok(json!({
            "frequencies_hz": r.freq_hz,
            "outputs": outs,
            "rated": seat.as_ref().map(|s| json!({"occupant": s.occupant, "node": s.node})),
            "rating": {"axes": axes, "a_v": a_v},
        })
        .to_string());
    }
    let mut out = format!(
        "response PSD on {} frequencies ({} to {} Hz), uncorrelated inputs\n{:<32} {:>12}\n",
        r.freq_hz.len(),
        r.freq_hz.first().copied().unwrap_or(0.0),
        r.freq_hz.last().copied().unwrap_or(0.0),
        "output",
        "rms"
    );
    for (o, req) in requested.iter().enumerate() {
        out.push_str(&format!(
            "{:<32} {:>12.5e}  {}\n",
            req.signal.name,
            weighted_rms(&r.freq_hz, &r.psd[o], None),
            req.signal.unit
        ));
    }
    for (name, v) in &axes {
        out.push_str(&format!(
            "seat {name}: a_w {:.4} m/s2 ({})\n",
            v["a_w"].as_f64().unwrap_or(f64::NAN),
            v["weighting"].as_str().unwrap_or("")
        ));
    }
    out.push_str(&format!("a_v = {a_v:.4} m/s2"));
    Ok(out)
}
