//! The one scenario loader of the CLI: read, parse, validate, assemble, check. Warnings are
//! collected and printed by `main` on stderr only when the command succeeds, so bad input still
//! gets exactly one `error:` line.

use std::path::Path;
use std::sync::Mutex;

static WARNINGS: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// Queues a `warning: …` line for stderr (printed if the command succeeds).
pub fn warn(line: String) {
    if let Ok(mut w) = WARNINGS.lock() {
        w.push(line);
    }
}

/// Takes the queued warnings.
pub fn take_warnings() -> Vec<String> {
    WARNINGS
        .lock()
        .map(|mut w| std::mem::take(&mut *w))
        .unwrap_or_default()
}

use crate::UserError;
use uam_comfort::dynamics::assembly::Assembly;
use uam_comfort::dynamics::diagnostics::load_and_assemble;
use uam_comfort::model::VehicleSpec;

/// Reads and checks a scenario file; queues each warning as `warning: <file>: …`.
pub fn load(path: &Path) -> Result<(VehicleSpec, Assembly), UserError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))?;
    let (spec, assembly, warnings) =
        load_and_assemble(&text).map_err(|e| UserError(format!("{}: {e}", path.display())))?;
    for w in warnings {
        warn(format!("warning: {}: {w}", path.display()));
    }
    Ok((spec, assembly))
}
