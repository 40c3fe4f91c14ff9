//! Write the preset scenarios (`uam_comfort::presets`: the paper's and the three generated UAM
//! vehicles of `docs/vehicles.md`) as JSON into a directory; print the new vehicles' mass
//! breakdown, size and first coupled modes; and print
//! the airframe's stick-model figures, the coupled undamped modes of the paper vehicle with their
//! kinetic-energy shares, and the sensitivity of the coupled modes to the airframe's first bending
//! frequency.
//!
//! `cargo run --example generate_presets --no-default-features -- assets/scenarios/`
//! (`--release` for speed; add `--no-sensitivity` to skip the sweep).
//!
//! The calibrated presets (`presets::calibrated`, `docs/calibration.md`) are written after
//! running the calibration; its before/after table is printed.

use std::path::PathBuf;

use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::presets::{self, PaperOptions, bo105};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = PathBuf::from(
        args.iter()
            .find(|a| !a.starts_with("--"))
            .cloned()
            .unwrap_or_else(|| "assets/scenarios".into()),
    );
    let sweep = !args.iter().any(|a| a == "--no-sensitivity");
    std::fs::create_dir_all(&dir)?;
    for (file, spec) in presets::all_presets()? {
        let path = dir.join(file);
        std::fs::write(&path, presets::to_json(&spec)?)?;
        println!("wrote {}", path.display());
    }
    calibrated_presets(&dir)?;

    println!("\nvehicle presets (docs/vehicles.md): mass breakdown, DOFs, first elastic modes");
    for (file, spec) in presets::vehicle_presets()? {
        let a = assemble(&spec)?;
        let parts: Vec<String> = presets::parts::mass_breakdown(&spec)
            .iter()
            .map(|(n, m)| format!("{n} {m:.2}"))
            .collect();
        println!(
            "{file}: total {:.2} kg ({}), {} DOFs, {} states",
            presets::parts::total_mass_kg(&spec),
            parts.join(", "),
            a.system.mass.nrows(),
            2 * a.system.mass.nrows()
        );
        for c in &spec.components {
            if let uam_comfort::model::ComponentSpec::Beam(b) = &c.model {
                for (i, s) in b.sections.iter().enumerate() {
                    println!(
                        "  {} section {i}: EA {:.3e} N, EI flap {:.3e}, EI chord {:.3e}, GJ {:.3e} N m², m' {:.2} kg/m, rhoJ {:.3} kg m²/m",
                        c.name,
                        s.ea_n,
                        s.ei_flap_n_m2,
                        s.ei_chord_n_m2,
                        s.gj_n_m2,
                        s.mass_per_length_kg_m,
                        s.polar_inertia_per_length_kg_m
                    );
                }
            }
        }
        if let Some(op) = &spec.operation {
            for r in &op.rotors {
                println!(
                    "  rotor {} at {} ({:?}, {} blades, {} Hz, phase {}°): 1P {:?} N / {:?} N m, Nb {:?} N",
                    r.name,
                    r.node,
                    r.spin,
                    r.blades,
                    r.speed_hz,
                    r.phase_deg,
                    r.loads_1p.force_n,
                    r.loads_1p.moment_n_m,
                    r.loads_nb.force_n
                );
            }
        }
        for m in presets::coupled_modes(&a.system)?.iter().skip(6).take(14) {
            let s: Vec<String> = presets::shares_by_component(m)
                .iter()
                .filter(|(_, x)| *x > 0.1)
                .map(|(n, x)| format!("{n} {:.0}%", 100.0 * x))
                .collect();
            println!("  {:8.3} Hz  {}", m.freq_hz, s.join(", "));
        }
    }

    let af = bo105::airframe(bo105::DEFAULT_FIRST_BENDING_HZ)?;
    println!(
        "\nstick model: stiffness scale {:.6}, free-free frequencies (Hz) {:.3?}",
        af.stick.stiffness_scale,
        &af.stick.freqs_hz[..(6 + bo105::N_ELASTIC + 2).min(af.stick.freqs_hz.len())]
    );
    println!("elastic mode kinds: {:?}", af.stick.kinds);
    let (mm, off, j) = bo105::main_mass()?;
    println!("main mass {mm:.3} kg at hub station + {off:.4?} m, own inertia {j:.2?} kg m²");
    for s in &af.stick.beam.sections {
        println!(
            "section EA {:.4e} N, EI flap {:.4e}, EI chord {:.4e}, GJ {:.4e} N m², m' {} kg/m, rhoJ {} kg m²/m",
            s.ea_n,
            s.ei_flap_n_m2,
            s.ei_chord_n_m2,
            s.gj_n_m2,
            s.mass_per_length_kg_m,
            s.polar_inertia_per_length_kg_m
        );
    }
    println!(
        "mass {:.3} kg, cg {:.4?} m, inertia {:.2?} kg m²",
        af.modal.mass_kg, af.modal.cg_m, af.modal.inertia_kg_m2
    );

    let spec = presets::paper_vehicle("paper", PaperOptions::default())?;
    let a = assemble(&spec)?;
    println!("\ncoupled undamped modes of paper-uam (Hz, kinetic-energy share per component):");
    for (k, m) in presets::coupled_modes(&a.system)?
        .iter()
        .enumerate()
        .take(21)
    {
        let s: Vec<String> = presets::shares_by_component(m)
            .iter()
            .filter(|(_, x)| *x > 0.05)
            .map(|(n, x)| format!("{n} {:.0}%", 100.0 * x))
            .collect();
        println!("{:3} {:8.3}  {}", k + 1, m.freq_hz, s.join(", "));
    }

    println!("\nfirst coupled elastic modes per preset (Hz):");
    for (file, spec) in presets::paper_presets()? {
        let a = assemble(&spec)?;
        let f: Vec<String> = presets::coupled_modes(&a.system)?
            .iter()
            .skip(6)
            .take(8)
            .map(|m| format!("{:.2}", m.freq_hz))
            .collect();
        println!("{file}: {}", f.join(", "));
    }

    if sweep {
        println!("\nsensitivity: coupled elastic modes 7-16 (Hz) vs the airframe's first bending");
        for fb in [5.0, 6.0, 7.0, 8.0, 10.0] {
            let spec = presets::paper_vehicle(
                "sweep",
                PaperOptions {
                    first_bending_hz: fb,
                    ..PaperOptions::default()
                },
            )?;
            let a = assemble(&spec)?;
            let f: Vec<String> = presets::coupled_modes(&a.system)?
                .iter()
                .skip(6)
                .take(10)
                .map(|m| format!("{:.2}", m.freq_hz))
                .collect();
            println!("| {fb:.1} | {} |", f.join(" | "));
        }
    }
    Ok(())
}

/// Runs the calibrations of `presets::calibrated`, writes their scenarios and prints the tables.
fn calibrated_presets(dir: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    for c in presets::calibrated::calibrated_presets()? {
        let path = dir.join(c.file);
        std::fs::write(&path, presets::to_json(&c.spec)?)?;
        let r = &c.result;
        println!(
            "wrote {} (calibration {:?}, {} iterations, residual {:.3e} from {:.3e}, singular values {:?})",
            path.display(),
            r.status,
            r.iterations,
            r.residual,
            r.initial_residual,
            r.identifiability.singular_values
        );
        for p in &r.parameters {
            println!("  {} {:.6} -> {:.6}", p.path, p.initial, p.final_value);
        }
        for m in &r.modes {
            println!(
                "  | {} | {:.2} | {:?} | {:.3} | {:.3} | {:+.2} % | {} |",
                m.label.as_deref().unwrap_or(""),
                m.target_hz,
                m.kind,
                m.initial_model_hz,
                m.model_hz,
                100.0 * m.relative_error,
                m.model_label
            );
        }
    }
    Ok(())
}
