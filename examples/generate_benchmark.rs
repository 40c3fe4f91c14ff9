//! Write the large benchmark vehicle (`uam_comfort::presets::large`) as a scenario file and print
//! its size: DOFs and the count of inputs and outputs (`uam-comfort export-ss` gives the states).
//!
//! `cargo run --release --no-default-features --example generate_benchmark -- /tmp/large.json`
//! then, for example, `hyperfine 'uam-comfort report /tmp/large.json'` (docs/performance.md).

use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::presets::{self, large};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "paper-uam-large.json".into());
    let spec = large::vehicle()?;
    std::fs::write(&path, presets::to_json(&spec)?)?;
    let a = assemble(&spec)?;
    let dofs = a.system.mass.nrows();
    println!(
        "wrote {path}: {dofs} DOFs, {} inputs, {} outputs",
        spec.inputs.len(),
        spec.outputs.len()
    );
    Ok(())
}
