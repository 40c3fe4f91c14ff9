//! `uam-comfort`: the command-line interface (native only). Thin: parsing and printing here, all
//! numerics in the library. Bad input exits with code 2, a failure of the program itself with
//! code 70, each with one message on stderr (see `failure`).

#[cfg(not(target_arch = "wasm32"))]
mod analyses;
#[cfg(not(target_arch = "wasm32"))]
mod calibrate;
#[cfg(not(target_arch = "wasm32"))]
mod dynamics;
#[cfg(not(target_arch = "wasm32"))]
mod failure;
#[cfg(not(target_arch = "wasm32"))]
mod import;
#[cfg(not(target_arch = "wasm32"))]
mod import_matrices;
#[cfg(not(target_arch = "wasm32"))]
mod iso;
#[cfg(not(target_arch = "wasm32"))]
mod options;
#[cfg(not(target_arch = "wasm32"))]
mod report;
#[cfg(not(target_arch = "wasm32"))]
mod scenario;
#[cfg(not(target_arch = "wasm32"))]
mod simulate;
#[cfg(not(target_arch = "wasm32"))]
mod studies;

#[cfg(not(target_arch = "wasm32"))]
use clap::{Parser, Subcommand};

/// Ride-comfort prediction for urban air mobility vehicles.
#[cfg(not(target_arch = "wasm32"))]
#[derive(Parser)]
#[command(name = "uam-comfort", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[cfg(not(target_arch = "wasm32"))]
#[derive(Subcommand)]
enum Command {
    /// Evaluate an ISO 2631-1 frequency weighting at given frequencies.
    Weighting(iso::WeightingArgs),
    /// Rate a measured acceleration record (CSV) per ISO 2631-1.
    RateSignal(iso::RateSignalArgs),
    /// Coupled modes of a scenario: frequencies, damping, labels, energy shares.
    Modes(dynamics::ModesArgs),
    /// Frequency response of a scenario between an input and outputs.
    Frf(dynamics::FrfArgs),
    /// Export the scenario's state space (A, B, C, D) as JSON.
    ExportSs(dynamics::ExportSsArgs),
    /// Seat-pad response to all engines in phase, weighted (paper Figs. 7, 9, 10).
    SeatResponse(analyses::SeatResponseArgs),
    /// One engine detuned by ±δ: comfort and beating MTVV (paper Figs. 11, 12).
    Desync(analyses::DesyncArgs),
    /// Comfort verdict per flight condition and occupant (the scenario's operation).
    Report(report::ReportArgs),
    /// Seat pad vs floor (z) and the SEAT value (paper Fig. 8).
    SeatVsFloor(studies::SeatVsFloorArgs),
    /// Comfort value over a sweep of the rotor speed, with mode crossings (Campbell-like).
    SpeedSweep(studies::SpeedSweepArgs),
    /// Best, worst and average comfort over the engines' relative phases.
    Phases(studies::PhasesArgs),
    /// 1P plus the N_b/rev blade-passage line.
    BladePassage(studies::BladePassageArgs),
    /// Comfort value with the seat moved over floor points.
    SeatMap(studies::SeatMapArgs),
    /// 1P vibratory loads estimated from the flight condition (blade element, unbalance).
    VibratoryLoads(studies::VibratoryLoadsArgs),
    /// Calibrate parameters to measured or published modes (docs/calibration.md).
    Calibrate(calibrate::CalibrateArgs),
    /// Transient response to a load record or a rotor speed schedule, rated per ISO 2631-1.
    Simulate(simulate::SimulateArgs),
    /// What NASTRAN (.f06, .pch, .bdf) and universal (.unv) files hold: grids, modes, mass.
    Inspect(import::InspectArgs),
    /// A component entry from a NASTRAN run or a universal file (`import nastran`, `import uff`).
    Import(import::ImportArgs),
}

#[cfg(not(target_arch = "wasm32"))]
pub use failure::{CliError, UserError};

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Weighting(args) => iso::weighting(&args),
        Command::RateSignal(args) => iso::rate_signal(&args),
        Command::Modes(args) => dynamics::modes(&args),
        Command::Frf(args) => dynamics::frf(&args),
        Command::ExportSs(args) => dynamics::export_ss(&args),
        Command::SeatResponse(args) => analyses::seat_response_cmd(&args),
        Command::Desync(args) => analyses::desync_cmd(&args),
        Command::Report(args) => report::report_cmd(&args),
        Command::SeatVsFloor(args) => studies::seat_vs_floor_cmd(&args),
        Command::SpeedSweep(args) => studies::speed_sweep_cmd(&args),
        Command::Phases(args) => studies::phases_cmd(&args),
        Command::BladePassage(args) => studies::blade_passage_cmd(&args),
        Command::SeatMap(args) => studies::seat_map_cmd(&args),
        Command::VibratoryLoads(args) => studies::vibratory_loads_cmd(&args),
        Command::Calibrate(args) => calibrate::calibrate_cmd(&args),
        Command::Simulate(args) => simulate::simulate_cmd(&args),
        Command::Inspect(args) => import::inspect_cmd(&args),
        Command::Import(args) => import::import_cmd(&args),
    };
    match result {
        Ok(text) => {
            use std::io::Write as _;
            // Echoed names escaped, lengths capped, repeats counted (model::message).
            let warnings: Vec<String> = scenario::take_warnings()
                .iter()
                .map(|w| uam_comfort::model::message::sanitize(w))
                .collect();
            for w in uam_comfort::model::message::collapse_repeats(&warnings, "warning: ") {
                eprintln!("{w}");
            }
            // A closed pipe (`| head`) is not an error of ours: stop quietly.
            let mut out = std::io::stdout().lock();
            match writeln!(out, "{text}") {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    eprintln!("error: cannot write the output: {e}");
                    std::process::ExitCode::from(1)
                }
                _ => std::process::ExitCode::SUCCESS,
            }
        }
        Err(e) => {
            eprintln!("{}", uam_comfort::model::message::sanitize(&e.message()));
            std::process::ExitCode::from(e.exit_code())
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
