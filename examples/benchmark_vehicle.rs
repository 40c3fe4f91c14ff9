//! Write the large benchmark vehicle (`uam_comfort::presets::benchmark`) as a scenario file and
//! print its size: coordinates and states of the assembled model.
//!
//! `cargo run --release --no-default-features --example benchmark_vehicle -- FILE`
//! (default `target/benchmark-large-uam.json`); then, for the whole-process timing of
//! `docs/performance.md`, `uam-comfort report FILE --json`.

use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::dynamics::state_space::partition;
use uam_comfort::presets;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/benchmark-large-uam.json".into());
    let spec = presets::benchmark::large_vehicle()?;
    let text = presets::to_json(&spec)?;
    std::fs::write(&path, &text)?;
    let a = assemble(&spec)?;
    let p = partition(&a.system)?;
    println!(
        "wrote {path} ({} bytes): {} coordinates, {} with mass, {} damped massless, {} states",
        text.len(),
        a.system.mass.nrows(),
        p.massive.len(),
        p.damped_massless.len(),
        2 * p.massive.len() + p.damped_massless.len()
    );
    Ok(())
}
