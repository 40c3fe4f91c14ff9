//! The studies behind the app's views, run through the core on the scenario's own operation
//! ([`crate::analyses::Study`]): desync (one rotor detuned by ±δ) and relative rotor phases (the
//! operating deflection shape's loads are the core's [`crate::analyses::operating`]). Each is memoised on the scenario it belongs to,
//! so a view costs nothing while the model does not change. UI-free.

use super::session::Results;
use crate::analyses::Study;
use crate::analyses::desync::{Desync, desync};
use crate::analyses::phases::{PhaseSensitivity, phase_sensitivity};
use crate::model::VehicleSpec;

/// Detunings of the desync view (the paper's 2 % and 5 %).
pub const DESYNC_DELTAS: [f64; 2] = [0.02, 0.05];
/// Most phase combinations the phase view evaluates (`steps^(rotors − 1)`).
const PHASE_GRID_BUDGET: f64 = 20_000.0;
/// Phase steps per rotor at most (15° apart).
const MAX_PHASE_STEPS: usize = 24;

/// One desync study per detuning, for one occupant.
pub type DesyncStudies = Vec<Desync>;

/// A memo of one study result on (scenario, flight, occupant).
struct Memo<T> {
    spec: VehicleSpec,
    flight: usize,
    occupant: String,
    value: Result<T, String>,
}

/// The memoised studies of the current scenario.
#[derive(Default)]
pub struct Studies {
    desync: Option<Memo<DesyncStudies>>,
    phases: Option<Memo<PhaseSensitivity>>,
}

fn cached<T: Clone>(
    memo: &mut Option<Memo<T>>,
    results: &Results,
    flight: usize,
    occupant: &str,
    run: impl FnOnce(&Study<'_>) -> Result<T, String>,
) -> Result<T, String> {
    if let Some(m) = memo
        && m.spec == results.spec
        && m.flight == flight
        && m.occupant == occupant
    {
        return m.value.clone();
    }
    let value = Study::new(&results.spec, &results.system, Some(occupant))
        .map_err(|e| e.to_string())
        .and_then(|study| run(&study));
    *memo = Some(Memo {
        spec: results.spec.clone(),
        flight,
        occupant: occupant.to_owned(),
        value: value.clone(),
    });
    value
}

impl Studies {
    /// The desync studies (each of [`DESYNC_DELTAS`]) of `occupant` in flight `flight`.
    pub fn desync(
        &mut self,
        results: &Results,
        flight: usize,
        occupant: &str,
    ) -> Result<DesyncStudies, String> {
        cached(&mut self.desync, results, flight, occupant, |study| {
            DESYNC_DELTAS
                .iter()
                .map(|&d| {
                    desync(study, flight, d)
                        .map_err(|e| e.to_string())
                        .and_then(|v| v.into_iter().next().ok_or_else(|| "no occupant".into()))
                })
                .collect()
        })
    }

    /// The relative-phase study of `occupant` in flight `flight` (rotors at the first turning
    /// rotor's 1P speed), on a grid as fine as [`PHASE_GRID_BUDGET`] allows.
    pub fn phases(
        &mut self,
        results: &Results,
        flight: usize,
        occupant: &str,
    ) -> Result<PhaseSensitivity, String> {
        let rotors = results.spec.operation_or_default().rotors.len().max(2);
        let steps = phase_steps(rotors);
        cached(&mut self.phases, results, flight, occupant, |study| {
            phase_sensitivity(study, flight, steps)
                .map_err(|e| e.to_string())
                .and_then(|v| v.into_iter().next().ok_or_else(|| "no occupant".into()))
        })
    }
}

/// Phase steps per rotor so that `steps^(rotors − 1)` stays within the budget (at least 2).
pub fn phase_steps(rotors: usize) -> usize {
    let free = rotors.saturating_sub(1).max(1) as f64;
    let s = PHASE_GRID_BUDGET.powf(1.0 / free).floor() as usize;
    s.clamp(2, MAX_PHASE_STEPS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_steps_keep_the_grid_in_budget() {
        for n in 2..20 {
            let s = phase_steps(n);
            assert!((2..=MAX_PHASE_STEPS).contains(&s));
            if s > 2 {
                assert!((s as f64).powi(n as i32 - 1) <= PHASE_GRID_BUDGET);
            }
        }
        assert_eq!(phase_steps(4), 24);
    }
}
