//! How the FRF cost grows with model size and with the number of frequencies
//! (docs/performance.md): `synthetic::benchmark_chain(n_dof)` (grounded, non-proportionally
//! damped, every 6th node massless), 1 force input × 8 acceleration outputs, linear grid
//! 0.1–80 Hz. Times the Hessenberg factorisation and evaluation, and up to 300 DOF the modal
//! factorisation and evaluation and the direct solve; each the median of repeated runs (at least
//! 3, and at least 0.3 s in total). Prints one JSON object per line.
//!
//! ```text
//! cargo run --profile bench --no-default-features --example frf_scaling -- [max_dof]
//! ```

use std::time::Instant;

use serde_json::json;
use uam_comfort::dynamics::frf::{
    DEFAULT_MAX_EIGENVECTOR_CONDITION, HessenbergFrf, ModalFrf, frf_direct, linear_grid,
};
use uam_comfort::dynamics::state_space::{Axis, Input, Output, build_state_space};
use uam_comfort::dynamics::synthetic::benchmark_chain;

type BoxError = Box<dyn std::error::Error>;

/// Median wall time of `f`, s, over at least 3 runs and 0.3 s (one run if a run exceeds 2 s),
/// and the last result.
fn median_s<T>(mut f: impl FnMut() -> Result<T, BoxError>) -> Result<(f64, T), BoxError> {
    let mut times = Vec::new();
    let start = Instant::now();
    loop {
        let t = Instant::now();
        let out = std::hint::black_box(f()?);
        times.push(t.elapsed().as_secs_f64());
        let total = start.elapsed().as_secs_f64();
        if (times.len() >= 3 && total > 0.3) || times[0] > 2.0 || times.len() >= 200 {
            times.sort_by(f64::total_cmp);
            return Ok((times[times.len() / 2], out));
        }
    }
}

fn case(
    n_dof: usize,
    points: usize,
    direct: bool,
    modal: bool,
) -> Result<serde_json::Value, BoxError> {
    let sys = benchmark_chain(n_dof);
    let inputs = vec![Input::nodal("chain", "n0", Axis::Z)];
    let outputs: Vec<Output> = (0..8)
        .map(|k| {
            let i = (k * (n_dof - 1)) / 7;
            // massless nodes (every 6th from 5) are fine outputs too
            Output::acceleration("chain", &format!("n{i}"), Axis::Z)
        })
        .collect();
    let grid = linear_grid(0.1, 80.0, points)?;
    let ss = build_state_space(&sys, &inputs, &outputs)?;
    let (hess_factor, hf) = median_s(|| Ok(HessenbergFrf::new(&ss)?))?;
    let (hess_eval, _) = median_s(|| Ok(hf.evaluate(&grid)?))?;
    let (mut modal_factor, mut modal_eval) = (None, None);
    if modal {
        let (t, mf) = median_s(|| Ok(ModalFrf::new(&ss, DEFAULT_MAX_EIGENVECTOR_CONDITION)?))?;
        modal_factor = Some(t);
        modal_eval = Some(median_s(|| Ok(mf.evaluate(&grid)?))?.0);
    }
    let direct_s = if direct {
        Some(median_s(|| Ok(frf_direct(&sys, &inputs, &outputs, &grid)?))?.0)
    } else {
        None
    };
    Ok(json!({
        "dof": n_dof,
        "states": ss.a.nrows(),
        "points": points,
        "hessenberg_factor_s": hess_factor,
        "hessenberg_eval_s": hess_eval,
        "modal_factor_s": modal_factor,
        "modal_eval_s": modal_eval,
        "direct_s": direct_s,
    }))
}

fn main() -> Result<(), BoxError> {
    let max_dof: usize = match std::env::args().nth(1) {
        Some(s) => s.parse()?,
        None => 1000,
    };
    // The modal path stops at 300 DOF: faer's eigensolver on the 917-state A of 500 DOF ran for
    // more than 10 minutes (docs/performance.md).
    for n in [30, 60, 100, 200, 300, 500, 1000] {
        if n <= max_dof {
            println!("{}", case(n, 2048, n <= 300, n <= 300)?);
        }
    }
    for points in [128, 512, 2048, 8192] {
        println!("{}", case(60, points, false, true)?);
    }
    Ok(())
}
