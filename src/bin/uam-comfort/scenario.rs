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
use crate::failure::Fault;
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::assembly::Assembly;
use uam_comfort::dynamics::diagnostics::load_and_assemble;
use uam_comfort::model::VehicleSpec;
use uam_comfort::model::budget::read_scenario_text;

/// Reads a scenario file's text, bounded: a regular file larger than
/// [`uam_comfort::model::budget::MAX_SCENARIO_BYTES`] is refused before it is read, a device or
/// pipe (`/dev/zero`, `/dev/urandom`) at the first NUL or invalid byte or at the cap; a UTF-8
/// byte-order mark is dropped.
pub fn read_text(path: &Path) -> Result<String, UserError> {
    let file = std::fs::File::open(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))?;
    let hint = file
        .metadata()
        .ok()
        .filter(std::fs::Metadata::is_file)
        .map(|m| m.len());
    read_scenario_text(std::io::BufReader::new(file), hint)
        .map_err(|e| UserError(format!("{}: {e}", path.display())))
}

/// Reads and checks a scenario file; queues each warning as `warning: <file>: …`.
pub fn load(path: &Path) -> Result<(VehicleSpec, Assembly), UserError> {
    let text = read_text(path)?;
    let (spec, assembly, warnings) =
        load_and_assemble(&text).map_err(|e| crate::failure::at(path.display(), e))?;
    for w in warnings {
        warn(format!("warning: {}: {w}", path.display()));
    }
    Ok((spec, assembly))
}

/// A loaded scenario: its file name (for messages), spec and assembly.
pub struct Loaded {
    /// The file, as given.
    pub file: String,
    /// The scenario.
    pub spec: VehicleSpec,
    /// The assembled vehicle and the assembler's reports.
    pub assembly: Assembly,
}

impl Loaded {
    /// Reads, validates and assembles the scenario file `path` ([`load`]).
    pub fn read(path: &Path) -> Result<Self, UserError> {
        let (spec, assembly) = load(path)?;
        Ok(Self {
            file: path.display().to_string(),
            spec,
            assembly,
        })
    }

    /// The assembled second-order system.
    pub fn system(&self) -> &SecondOrderSystem {
        &self.assembly.system
    }

    /// A library result with the file named in its error (`<file>: singular at 0.5 Hz …`).
    pub fn at<T, E: Fault>(&self, r: Result<T, E>) -> Result<T, UserError> {
        r.map_err(|e| crate::failure::at(&self.file, e))
    }
}
