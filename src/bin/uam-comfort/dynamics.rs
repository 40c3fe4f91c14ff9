//! Dynamics subcommands: `modes`, `frf`, `export-ss` (schemas in `docs/cli.md`).

use crate::scenario::Loaded;
use crate::{CliError, UserError, options};
use clap::Args;
use serde_json::{Value, json};
use std::path::PathBuf;
use uam_comfort::analyses::measured_frf::overlay;
use uam_comfort::dynamics::assembly::Assembly;
use uam_comfort::dynamics::frf::{FastFrf, linear_grid, log_grid};
use uam_comfort::dynamics::modes::{ModeKind, ModeOptions, ModeWarning, modal_analysis};
use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
use uam_comfort::dynamics::state_space::{Input, Output, StateSpace, build_state_space};
use uam_comfort::import::uff::{FrequencyFunction, frequency_functions};
use uam_comfort::model::VehicleSpec;

#[derive(Args)]
pub struct ModesArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort modes <SCENARIO> [--json]`
pub fn modes(args: &ModesArgs) -> Result<String, UserError> {
    let loaded = Loaded::read(&args.scenario)?;
    let (assembly, sys) = (&loaded.assembly, loaded.system());
    let options = ModeOptions {
        // A rig on a prescribed base is grounded; otherwise the count is reported, not checked.
        expected_rigid_body_modes: sys.base.as_ref().map(|_| 0),
        ..ModeOptions::default()
    };
    let analysis = loaded.at(modal_analysis(sys, &options))?;
    let warnings: Vec<String> = analysis
        .warnings
        .iter()
        .map(|w| match w {
            ModeWarning::Mechanism {
                zero_modes,
                expected,
                parts,
                floor_hz,
            } => format!(
                "mechanism: {zero_modes} zero-frequency modes where {expected} were expected \
                 (or modes below {floor_hz:.2e} Hz, which cannot be told from zero); carried by {}",
                parts
                    .iter()
                    .take(3)
                    .map(|(p, s)| format!("{p} ({:.0} %)", 100.0 * s))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })
        .collect();
    if args.json {
        let modes: Vec<Value> = analysis
            .modes
            .iter()
            .map(|m| {
                let shares: serde_json::Map<String, Value> = m
                    .energy_fraction
                    .iter()
                    .filter(|(_, s)| *s > 1e-6)
                    .map(|(p, s)| (p.clone(), json!(s)))
                    .collect();
                json!({
                    "index": m.index,
                    "frequency_hz": m.frequency_hz,
                    "damping_ratio": m.damping_ratio,
                    "damped_frequency_hz": m.damped_frequency_hz,
                    "pole_natural_frequency_hz": m.pole_natural_frequency_hz,
                    "overdamped": m.overdamped(),
                    "overdamped_poles": m.overdamped_poles,
                    "pole_share": m.pole_share,
                    "rigid_body": m.rigid_body,
                    "kind": match m.kind {
                        ModeKind::Elastic => "elastic",
                        ModeKind::RigidBody => "rigid_body",
                        ModeKind::Mechanism => "mechanism",
                    },
                    "label": m.label,
                    "symmetric_share": m.symmetric_share,
                    "energy_fraction": shares,
                })
            })
            .collect();
        return Ok(json!({
            "modes": modes,
            "rigid_body_modes": analysis.rigid_body_count,
            "zero_modes": analysis.zero_mode_count,
            "warnings": warnings,
        })
        .to_string());
    }
    let mut out = format!(
        "{:>4}  {:>10}  {:>8}  {:>10}  {:>10}  label\n",
        "mode", "freq_hz", "zeta", "pole_hz", "damped_hz"
    );
    for m in &analysis.modes {
        let zeta = m
            .damping_ratio
            .map_or_else(|| "-".to_owned(), |z| format!("{z:.4}"));
        let pole_hz = m
            .pole_natural_frequency_hz
            .map_or_else(|| "-".to_owned(), |f| format!("{f:.4}"));
        let damped_hz = match (m.damped_frequency_hz, m.overdamped()) {
            (Some(f), _) => format!("{f:.4}"),
            (None, true) => "overdamped".to_owned(),
            (None, false) => "-".to_owned(),
        };
        out.push_str(&format!(
            "{:>4}  {:>10.4}  {:>8}  {:>10}  {:>10}  {}\n",
            m.index + 1,
            m.frequency_hz,
            zeta,
            pole_hz,
            damped_hz,
            m.label
        ));
    }
    for r in &assembly.reports {
        out.push_str(&format!(
            "reduction {}: {} boundary DOFs, {} fixed-interface modes kept{}\n",
            r.0,
            r.1.boundary_dofs,
            r.1.kept_modes,
            r.1.first_dropped_hz
                .map_or_else(String::new, |f| format!(", first dropped {f:.2} Hz"))
        ));
    }
    for w in &warnings {
        out.push_str(&format!("warning: {w}\n"));
    }
    Ok(out.trim_end().to_owned())
}

#[derive(Args)]
pub struct FrfArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Input name: one of the scenario's `inputs` (`shaker/uz`) or its state-space signal name
    /// (`shaker/uz/accel`).
    #[arg(long)]
    input: String,
    /// Output names, comma-separated (scenario form `pilot/seat_pad/uz` or signal form
    /// `pilot/seat_pad/az`).
    #[arg(long, value_delimiter = ',', required = true)]
    output: Vec<String>,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.5)]
    freq_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 80.0)]
    freq_max: f64,
    /// Number of frequencies.
    #[arg(long, default_value_t = 512)]
    points: usize,
    /// Logarithmic spacing (default linear).
    #[arg(long)]
    log: bool,
    /// A universal file with a measured FRF or transmissibility (dataset 58, function type 4
    /// or 5): the model is evaluated at its frequencies and compared (one `--output`).
    #[arg(long, conflicts_with_all = ["freq_min", "freq_max", "points", "log"])]
    measured: Option<PathBuf>,
    /// Which of the file's FRFs and transmissibilities, from 1 in file order (needed when it
    /// holds more than one).
    #[arg(long, requires = "measured")]
    function: Option<usize>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// Matches a user's output name against the scenario form or the signal form.
pub(crate) fn pick_output<'a>(
    spec: &VehicleSpec,
    outputs: &'a [Output],
    name: &str,
) -> Option<&'a Output> {
    spec.outputs
        .iter()
        .position(|s| s == name)
        .and_then(|k| outputs.get(k))
        .or_else(|| outputs.iter().find(|o| o.signal.name == name))
}

/// `uam-comfort frf <SCENARIO> --input I --output O[,O...] --freq-min F --freq-max F --points N
/// [--log] [--json]`
pub fn frf(args: &FrfArgs) -> Result<String, UserError> {
    if let Some(path) = &args.measured {
        return frf_measured(args, path);
    }
    let (freq_min, freq_max) =
        options::freq_range("--freq-min", "--freq-max", args.freq_min, args.freq_max)?;
    if args.log && freq_min <= 0.0 {
        return Err(UserError(
            "--freq-min: must be > 0 Hz with --log (a logarithmic grid cannot start at 0)".into(),
        ));
    }
    let points = options::points("--points", args.points)?;
    let loaded = Loaded::read(&args.scenario)?;
    let (spec, sys) = (&loaded.spec, loaded.system());
    let input = pick_input(spec, sys, &args.input)?;
    let outputs = pick_outputs(spec, sys, &args.output)?;
    options::response_size("--points", 2 * sys.mass.nrows(), 1, outputs.len(), points)?;
    let grid = if args.log {
        log_grid(freq_min, freq_max, points)?
    } else {
        linear_grid(freq_min, freq_max, points)?
    };
    let solver = loaded.at(FastFrf::for_system(
        sys,
        std::slice::from_ref(&input),
        &outputs,
    ))?;
    let (h, method) = (loaded.at(solver.evaluate(&grid))?, solver.method());
    let responses: Vec<Value> = outputs
        .iter()
        .enumerate()
        .map(|(o, out)| response_json(&input, out, &h.response(o, 0)))
        .collect();
    if args.json {
        return Ok(json!({
            "frequencies_hz": grid,
            "responses": responses,
            "method": method.to_string(),
        })
        .to_string());
    }
    let mut out = format!("{:>10}", "freq_hz");
    for o in &outputs {
        out.push_str(&format!("  {:>24}", format!("|{}|", o.signal.name)));
    }
    out.push('\n');
    for (k, f) in grid.iter().enumerate() {
        out.push_str(&format!("{f:>10.4}"));
        for o in 0..outputs.len() {
            out.push_str(&format!("  {:>24.6e}", h.get(k, o, 0).norm()));
        }
        out.push('\n');
    }
    Ok(out.trim_end().to_owned())
}

/// One response of `frf --json`: the signals, the unit of their ratio and `H` as `re`, `im`.
fn response_json(input: &Input, output: &Output, values: &[num_complex::Complex64]) -> Value {
    json!({
        "input": input.signal.name,
        "output": output.signal.name,
        "unit": format!("({})/({})", output.signal.unit, input.signal.unit),
        "re": values.iter().map(|v| v.re).collect::<Vec<_>>(),
        "im": values.iter().map(|v| v.im).collect::<Vec<_>>(),
    })
}

/// The outputs named, each in the scenario form or the signal form ([`pick_output`]), or any
/// other output of the model (`--output` names it in errors).
fn pick_outputs(
    spec: &VehicleSpec,
    sys: &uam_comfort::dynamics::SecondOrderSystem,
    names: &[String],
) -> Result<Vec<Output>, UserError> {
    let all_outputs = resolve_all(sys, "outputs", &spec.outputs, resolve_output)?;
    names
        .iter()
        .map(|name| match pick_output(spec, &all_outputs, name) {
            Some(o) => Ok(o.clone()),
            None => Ok(resolve_output(sys, "--output", name)?),
        })
        .collect()
}

/// One of the scenario's inputs, by either name the tool prints: the scenario's (`shaker/uz`)
/// or the state-space signal's (`shaker/uz/accel`, as `export-ss` and `frf` print it).
fn pick_input(
    spec: &VehicleSpec,
    sys: &uam_comfort::dynamics::SecondOrderSystem,
    name: &str,
) -> Result<Input, UserError> {
    let all_inputs = resolve_all(sys, "inputs", &spec.inputs, resolve_input)?;
    spec.inputs
        .iter()
        .zip(&all_inputs)
        .find(|(n, inp)| *n == name || inp.signal.name == name)
        .map(|(_, inp)| inp.clone())
        .ok_or_else(|| {
            UserError(format!(
                "--input: '{name}' is not among the scenario's inputs ({})",
                spec.inputs
                    .iter()
                    .zip(&all_inputs)
                    .map(|(n, i)| if *n == i.signal.name {
                        n.clone()
                    } else {
                        format!("{n} = {}", i.signal.name)
                    })
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })
}

/// `frf … --measured FILE [--function K]`: the model at a measured function's frequencies and
/// the comparison (`analyses::measured_frf`).
fn frf_measured(args: &FrfArgs, path: &std::path::Path) -> Result<String, UserError> {
    let [output_name] = &args.output[..] else {
        return Err(UserError(format!(
            "--output: one output with --measured ({} given)",
            args.output.len()
        )));
    };
    let uff = crate::import::read_uff(path)?;
    let functions = frequency_functions(&uff).map_err(|e| UserError(e.to_string()))?;
    let measured = pick_function(&uff.file, &functions, args.function)?;
    let loaded = Loaded::read(&args.scenario)?;
    let (spec, sys) = (&loaded.spec, loaded.system());
    let input = pick_input(spec, sys, &args.input)?;
    let output = pick_outputs(spec, sys, std::slice::from_ref(output_name))?.remove(0);
    let o = overlay(sys, measured, &input, &output).map_err(|e| UserError(e.to_string()))?;
    let c = &o.comparison;
    if args.json {
        let dof = |(node, direction): (i64, i64)| json!({"node": node, "direction": direction});
        return Ok(json!({
            "frequencies_hz": o.frequencies_hz,
            "responses": [response_json(&input, &output, &o.model)],
            "method": o.method.to_string(),
            "measured": {
                "file": measured.file,
                "line": measured.line,
                "label": measured.label,
                "type": measured.kind(),
                "response": dof(measured.response),
                "reference": dof(measured.reference),
                "re": o.measured.iter().map(|v| v.re).collect::<Vec<_>>(),
                "im": o.measured.iter().map(|v| v.im).collect::<Vec<_>>(),
            },
            "comparison": c,
        })
        .to_string());
    }
    Ok(format!(
        "measured {} '{}' ({}:{}) against the model's {} / {}\n\
         {} points ({} at 0 Hz left out); model: {}\n\
         FRAC {:.6}; largest magnitude difference {:.3e} (relative)\n\
         peak: measured {:.4} Hz, model {:.4} Hz; model/measured peak magnitude {:.4}",
        measured.kind(),
        measured.label,
        measured.file,
        measured.line,
        output.signal.name,
        input.signal.name,
        c.points,
        c.excluded_points,
        o.method,
        c.frac,
        c.max_magnitude_rel_diff,
        c.peak_measured_hz,
        c.peak_model_hz,
        c.peak_magnitude_ratio
    ))
}

/// The `--function` chosen among a file's FRFs and transmissibilities.
fn pick_function<'a>(
    file: &str,
    functions: &'a [FrequencyFunction],
    chosen: Option<usize>,
) -> Result<&'a FrequencyFunction, UserError> {
    let listing = || {
        functions
            .iter()
            .enumerate()
            .map(|(k, f)| format!("{}: {} '{}' (line {})", k + 1, f.kind(), f.label, f.line))
            .collect::<Vec<_>>()
            .join("; ")
    };
    match (chosen, functions.len()) {
        (_, 0) => Err(UserError(format!(
            "{file}: no FRF or transmissibility (dataset 58, function type 4 or 5)"
        ))),
        (None, 1) => Ok(&functions[0]),
        (None, n) => Err(UserError(format!(
            "--function: {file} holds {n} FRFs or transmissibilities; choose one ({})",
            listing()
        ))),
        (Some(k), n) => k
            .checked_sub(1)
            .and_then(|i| functions.get(i))
            .ok_or_else(|| {
                UserError(format!(
                    "--function: {k}, but {file} holds {n} (from 1: {})",
                    listing()
                ))
            }),
    }
}

#[derive(Args)]
pub struct ExportSsArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Print JSON (the only format).
    #[arg(long)]
    json: bool,
}

fn rows(m: &faer::Mat<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// The state space of the scenario's inputs and outputs.
fn state_space_of(spec: &VehicleSpec, assembly: &Assembly) -> Result<StateSpace, UserError> {
    let sys = &assembly.system;
    let inputs: Vec<Input> = resolve_all(sys, "inputs", &spec.inputs, resolve_input)?;
    let outputs: Vec<Output> = resolve_all(sys, "outputs", &spec.outputs, resolve_output)?;
    Ok(build_state_space(sys, &inputs, &outputs)?)
}

/// `uam-comfort export-ss <SCENARIO> --json`
pub fn export_ss(args: &ExportSsArgs) -> Result<String, UserError> {
    let _ = args.json;
    let loaded = Loaded::read(&args.scenario)?;
    let ss = state_space_of(&loaded.spec, &loaded.assembly).map_err(|e| match e {
        CliError::User(m) => CliError::User(format!("{}: {m}", loaded.file)),
        internal => internal,
    })?;
    let signals = |s: &[uam_comfort::dynamics::state_space::Signal]| -> Vec<Value> {
        s.iter()
            .map(|s| json!({"name": s.name, "unit": s.unit}))
            .collect()
    };
    Ok(json!({
        "a": rows(&ss.a),
        "b": rows(&ss.b),
        "c": rows(&ss.c),
        "d": rows(&ss.d),
        "inputs": signals(&ss.inputs),
        "outputs": signals(&ss.outputs),
        "states": ss.states,
    })
    .to_string())
}
