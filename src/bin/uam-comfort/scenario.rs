//! The one scenario loader of the CLI: read, parse, validate, assemble, check; warnings on stderr.

use std::path::Path;

use crate::UserError;
use uam_comfort::dynamics::assembly::Assembly;
use uam_comfort::dynamics::diagnostics::load_and_assemble;
use uam_comfort::model::VehicleSpec;

/// Reads and checks a scenario file; prints each warning as `warning: <file>: …` on stderr.
pub fn load(path: &Path) -> Result<(VehicleSpec, Assembly), UserError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))?;
    let (spec, assembly, warnings) =
        load_and_assemble(&text).map_err(|e| UserError(format!("{}: {e}", path.display())))?;
    for w in warnings {
        eprintln!("warning: {}: {w}", path.display());
    }
    Ok((spec, assembly))
}
