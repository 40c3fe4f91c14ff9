//! Where the time of one seat edit goes on the large benchmark vehicle
//! (`uam_comfort::presets::benchmark`, 576 states): each stage of the app's recompute timed on
//! its own, `rounds` times, medians printed (wall time, ms).
//!
//! ```text
//! cargo run --release --no-default-features --example large_stages -- [rounds]
//! ```
//!
//! Stages: the assembly after a seat edit (the seat re-reduced, the rest memoised); the checks
//! with the coupled modes (`check_assembly_modal`: undamped eigensolution, rigid-body checks,
//! damped poles); the response model (`RotorResponse::new`: state space and `FastFrf`, whose
//! method is printed); the report and the spectra of both flights on the 400-point grid.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use uam_comfort::analyses::report::evaluate_with;
use uam_comfort::analyses::response::{RotorResponse, select_occupants};
use uam_comfort::analyses::seat_response::elastic_modes;
use uam_comfort::dynamics::assembly::Assembler;
use uam_comfort::dynamics::diagnostics::check_assembly_modal;
use uam_comfort::model::ComponentSpec;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(5);
    let spec = uam_comfort::presets::benchmark::large_vehicle().unwrap();
    let mut assembler = Assembler::default();
    assembler.assemble(&spec).unwrap();
    let mut edited = spec.clone();
    let mut t = [(); 4].map(|()| Vec::new());
    let mut method = String::new();
    for r in 0..rounds {
        if let Some(ComponentSpec::Seat(s)) = edited
            .components
            .iter_mut()
            .find(|c| c.name == "pilot")
            .map(|c| &mut c.model)
        {
            s.seat_stiffness_n_m *= if r % 2 == 0 { 1.1 } else { 1.0 / 1.1 };
        }
        let t0 = Instant::now();
        let a = assembler.assemble(&edited).unwrap();
        let t1 = Instant::now();
        let (_, modal) = check_assembly_modal(&edited, &a).unwrap();
        let t2 = Instant::now();
        let op = edited.operation_or_default();
        let seats = select_occupants(&edited, None).unwrap();
        let response = RotorResponse::new(&a.system, &op, &seats).unwrap();
        let t3 = Instant::now();
        let modes = elastic_modes(&modal);
        std::hint::black_box(evaluate_with(&edited, &response, &modes, &op, true).unwrap());
        let t4 = Instant::now();
        method = response.method().to_string();
        for (k, (a, b)) in [(t0, t1), (t1, t2), (t2, t3), (t3, t4)].iter().enumerate() {
            t[k].push((*b - *a).as_secs_f64() * 1e3);
        }
    }
    let names = [
        "assembly",
        "checks_and_modes",
        "response_model",
        "report_and_spectra",
    ];
    for (n, v) in names.iter().zip(t) {
        println!("{n:>20}: {:8.1} ms", median(v));
    }
    println!("response model: {method}");
}
