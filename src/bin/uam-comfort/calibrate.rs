//! `uam-comfort calibrate SCENARIO --targets T.json [--json]`, or with the targets from a
//! universal file's dataset-55 modes: `--targets gvt.unv --node <component>/<node>=ID ...
//! (--parameters P.json | --free PATH=MIN:MAX ...)` (schema in `docs/cli.md`, method in
//! `docs/calibration.md`).

use crate::{UserError, scenario};
use clap::Args;
use std::path::PathBuf;
use uam_comfort::analyses::calibration::uff_targets::{parse_node_map_entry, targets_from_uff};
use uam_comfort::analyses::calibration::{
    CalibrationError, CalibrationOptions, CalibrationResult, Status, calibrate, targets,
};
use uam_comfort::import::inspect::Format;

#[derive(Args)]
pub struct CalibrateArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Targets file: {"modes": [...], "parameters": [...]} (docs/calibration.md), or a universal
    /// file (.unv/.uff) whose dataset-55 normal modes are the targets.
    #[arg(long)]
    targets: PathBuf,
    /// With a universal file: which scenario node each file node is, `<component>/<node>=ID`
    /// (repeat; every node of the file's modes must be mapped).
    #[arg(long = "node", value_name = "NODE=ID")]
    nodes: Vec<String>,
    /// With a universal file: the free parameters, {"parameters": [...]} (JSON).
    #[arg(long)]
    parameters: Option<PathBuf>,
    /// With a universal file: a free parameter `PATH=MIN:MAX` (repeat).
    #[arg(long = "free", value_name = "PATH=MIN:MAX")]
    free: Vec<String>,
    /// Print JSON (with the updated scenario).
    #[arg(long)]
    json: bool,
}

/// `uam-comfort calibrate`.
pub fn calibrate_cmd(args: &CalibrateArgs) -> Result<String, UserError> {
    let (spec, _) = scenario::load(&args.scenario)?;
    // The typed scenario in the current format: paths address what the validator prints.
    let value = serde_json::to_value(&spec)?;
    let in_targets = |e: CalibrationError| UserError(format!("{}: {e}", args.targets.display()));
    let t = read_targets(args)?;
    let res = calibrate(&value, &t, &CalibrationOptions::default()).map_err(|e| match e {
        CalibrationError::Field { .. } => in_targets(e),
        other => UserError(format!("{}: {other}", args.scenario.display())),
    })?;
    match res.status {
        Status::Converged => {}
        Status::Undetermined => scenario::warn(format!(
            "warning: {}: the targets do not determine {} (singular values {:.3e}); the values \
             given are one of many fits",
            args.targets.display(),
            res.identifiability.undetermined.join(", "),
            res.identifiability
                .singular_values
                .iter()
                .fold(f64::INFINITY, |m, &x| m.min(x))
        )),
        Status::MaxIterations => scenario::warn(format!(
            "warning: {}: no convergence in {} iterations (residual {:.3e})",
            args.targets.display(),
            res.iterations,
            res.residual
        )),
    }
    if args.json {
        return Ok(serde_json::to_string(&res)?);
    }
    Ok(table(&res))
}

/// The targets: a JSON targets file, or a universal file's modes with the node map and the
/// parameters given beside it.
fn read_targets(args: &CalibrateArgs) -> Result<targets::Targets, UserError> {
    let is_uff = Format::of_name(&args.targets.display().to_string()) == Some(Format::Uff);
    if !is_uff {
        if !args.nodes.is_empty() || args.parameters.is_some() || !args.free.is_empty() {
            return Err(UserError(format!(
                "{}: --node, --parameters and --free go with a universal file (.unv/.uff); a \
                 JSON targets file holds its own parameters",
                args.targets.display()
            )));
        }
        let text = scenario::read_text(&args.targets)?;
        return targets::parse(&text)
            .map_err(|e| UserError(format!("{}: {e}", args.targets.display())));
    }
    let map = args
        .nodes
        .iter()
        .map(|n| parse_node_map_entry(n).map_err(|e| UserError(format!("--node: {e}"))))
        .collect::<Result<Vec<_>, _>>()?;
    let uff = crate::import::read_uff(&args.targets)?;
    let modes = targets_from_uff(&uff, &map).map_err(|e| UserError(e.to_string()))?;
    let mut parameters = match &args.parameters {
        Some(p) => {
            let text = scenario::read_text(p)?;
            targets::parse_parameters(&text)
                .map_err(|e| UserError(format!("{}: {e}", p.display())))?
        }
        None => Vec::new(),
    };
    for f in &args.free {
        parameters.push(targets::parse_free(f).map_err(|e| UserError(e.to_string()))?);
    }
    if parameters.is_empty() {
        return Err(UserError(format!(
            "{}: a universal file holds no parameters: give --parameters P.json or --free \
             PATH=MIN:MAX",
            args.targets.display()
        )));
    }
    Ok(targets::Targets { modes, parameters })
}

fn table(res: &CalibrationResult) -> String {
    let mut out = format!(
        "status {:?}, {} iterations, residual {:.3e} (initial {:.3e}), largest error {:.3} %\n\n",
        res.status,
        res.iterations,
        res.residual,
        res.initial_residual,
        100.0 * res.max_relative_error
    );
    out.push_str(&format!(
        "{:>14}  {:>14}  {:>8}  path\n",
        "initial", "final", "bound"
    ));
    for p in &res.parameters {
        out.push_str(&format!(
            "{:>14.6e}  {:>14.6e}  {:>8}  {}\n",
            p.initial,
            p.final_value,
            if p.at_bound { "at bound" } else { "" },
            p.path
        ));
    }
    out.push_str(&format!(
        "\n{:>10}  {:>9}  {:>10}  {:>10}  {:>8}  {:>6}  {:>4}  model mode\n",
        "target_hz", "kind", "before_hz", "model_hz", "error_%", "MAC", "mode"
    ));
    for m in &res.modes {
        out.push_str(&format!(
            "{:>10.4}  {:>9}  {:>10.4}  {:>10.4}  {:>8.3}  {:>6}  {:>4}  {}{}\n",
            m.target_hz,
            format!("{:?}", m.kind).to_lowercase(),
            m.initial_model_hz,
            m.model_hz,
            100.0 * m.relative_error,
            m.mac.map_or_else(|| "-".to_owned(), |x| format!("{x:.3}")),
            m.mode_index,
            m.model_label,
            m.label
                .as_ref()
                .map(|l| format!(" [{l}]"))
                .unwrap_or_default()
        ));
    }
    let id = &res.identifiability;
    out.push_str(&format!(
        "\nsingular values of the scaled Jacobian: {}\ncondition number {:.3e}\n",
        id.singular_values
            .iter()
            .map(|s| format!("{s:.3e}"))
            .collect::<Vec<_>>()
            .join(", "),
        id.condition_number
    ));
    if !id.undetermined.is_empty() {
        out.push_str(&format!("undetermined: {}\n", id.undetermined.join(", ")));
    }
    if !id.poorly_determined.is_empty() {
        out.push_str(&format!(
            "poorly determined: {}\n",
            id.poorly_determined.join(", ")
        ));
    }
    out
}
