//! The model being explored: the edited scenario, its preset baseline, undo/redo, and the last
//! valid results. UI-free (no egui), so it is unit-tested natively.
//!
//! Every edit recomputes through the core: assembly (component reductions memoised by
//! [`Assembler`], so a seat edit does not re-reduce the wings), coupled modes, and
//! [`crate::analyses::report::evaluate`]. A failed recompute keeps the previous results and
//! reports the error; the scenario being edited is never lost.

use crate::analyses::report::{Evaluation, evaluate_with};
use crate::analyses::response::{RotorResponse, select_occupants};
use crate::analyses::seat_response::{CoupledMode, elastic_modes};
use crate::dynamics::SecondOrderSystem;
use crate::dynamics::assembly::Assembler;
use crate::dynamics::modes::ModalAnalysis;
use crate::model::VehicleSpec;

/// The scenario files shipped in `assets/scenarios/`, embedded: (file name, JSON).
pub const PRESETS: [(&str, &str); 9] = [
    (
        "paper-uam.json",
        include_str!("../../assets/scenarios/paper-uam.json"),
    ),
    (
        "paper-uam-rigid-pilot.json",
        include_str!("../../assets/scenarios/paper-uam-rigid-pilot.json"),
    ),
    (
        "paper-uam-passengers.json",
        include_str!("../../assets/scenarios/paper-uam-passengers.json"),
    ),
    (
        "paper-uam-cushion-replace.json",
        include_str!("../../assets/scenarios/paper-uam-cushion-replace.json"),
    ),
    (
        "paper-uam-cushion-parallel.json",
        include_str!("../../assets/scenarios/paper-uam-cushion-parallel.json"),
    ),
    (
        "multicopter.json",
        include_str!("../../assets/scenarios/multicopter.json"),
    ),
    (
        "lift-cruise.json",
        include_str!("../../assets/scenarios/lift-cruise.json"),
    ),
    (
        "tiltrotor.json",
        include_str!("../../assets/scenarios/tiltrotor.json"),
    ),
    (
        "seat-rig.json",
        include_str!("../../assets/scenarios/seat-rig.json"),
    ),
];

/// What the assembled structure depends on: the scenario with the operation's loads, speeds,
/// phases and flight conditions left out (rotor masses and inertias, hub nodes and the analysis
/// settings stay: they change the assembly or its checks). Two scenarios with equal keys have
/// the same `M`, `C`, `K`, modes and check warnings.
fn structure_key(spec: &VehicleSpec) -> VehicleSpec {
    let mut key = spec.clone();
    let op = spec.operation_or_default();
    key.operation = Some(crate::model::operation::OperationSpec {
        rotors: op
            .rotors
            .iter()
            .map(|r| {
                let mut k = crate::model::operation::RotorSpec::paper(&r.name, &r.node);
                k.mass_kg = r.mass_kg;
                k.inertia_kg_m2 = r.inertia_kg_m2;
                k
            })
            .collect(),
        flights: Vec::new(),
        analysis: op.analysis.clone(),
    });
    key
}

/// The assembled structure of the last scenario and what depends on it alone.
struct Structure {
    key: VehicleSpec,
    system: SecondOrderSystem,
    modal: ModalAnalysis,
    /// Warnings of the assembly check, formatted.
    warnings: Vec<String>,
}

/// Deepest undo history kept.
const MAX_HISTORY: usize = 200;

/// Results of one successful recompute.
pub struct Results {
    /// The assembled system.
    pub system: SecondOrderSystem,
    /// Coupled modes (undamped shapes, damped poles, labels).
    pub modal: ModalAnalysis,
    /// Report and spectra.
    pub evaluation: Evaluation,
    /// The scenario these results belong to.
    pub spec: VehicleSpec,
    /// Computed on the coarse preview grid (during a drag); the report is exact either way.
    pub coarse: bool,
}

/// Points of the preview grid used while a slider is being dragged (the report does not depend
/// on the grid; only the spectra are coarser until the drag ends).
pub const PREVIEW_POINTS: usize = 100;

/// Parses and validates a scenario from JSON ([`crate::model::validate::load_scenario`]: errors
/// name the field, e.g. `components[3].seat.cushion_stiffness_n_m`), naming the file.
/// Text longer than [`crate::model::budget::MAX_SCENARIO_BYTES`] is refused unparsed.
pub fn parse_scenario(name: &str, json: &str) -> Result<VehicleSpec, String> {
    let max = crate::model::budget::MAX_SCENARIO_BYTES;
    if json.len() as u64 > max {
        return Err(format!(
            "{name}: {} bytes: a scenario is at most {} MiB",
            json.len(),
            max >> 20
        ));
    }
    crate::model::validate::load_scenario(json)
        .map(|(spec, _warnings)| spec)
        .map_err(|e| format!("{name}: {e}"))
}

/// The edited scenario and what was computed from it.
pub struct Session {
    /// The scenario as edited.
    pub spec: VehicleSpec,
    /// Where it came from (preset file name, "file", "link", "autosave").
    pub origin: String,
    /// The scenario as loaded: "reset to preset" restores fields from it.
    pub baseline: VehicleSpec,
    undo: Vec<VehicleSpec>,
    redo: Vec<VehicleSpec>,
    /// The last committed state (the top of the history).
    committed: VehicleSpec,
    assembler: Assembler,
    /// The structure of the last scenario computed (assembly, checks, modes).
    structure: Option<Structure>,
    /// The factorised response of the last evaluation (valid for `structure`).
    response: Option<RotorResponse>,
    /// Last valid results (kept when a later recompute fails).
    pub results: Option<Results>,
    /// Why the last recompute failed, if it did.
    pub error: Option<String>,
    /// The scenario that failed last (not retried every frame; the results keep their own).
    failed: Option<VehicleSpec>,
    /// Warnings of the last successful recompute (validation and numerical honesty).
    pub warnings: Vec<String>,
    /// Duration of the last recompute, ms.
    pub recompute_ms: f64,
    /// Number of recomputes.
    pub recomputes: u64,
    /// Number of recomputes that re-assembled the structure (the others reused it: load edits).
    pub structure_builds: u64,
}

impl Session {
    /// A session on `spec`, computed once.
    pub fn new(spec: VehicleSpec, origin: &str, now_ms: &dyn Fn() -> f64) -> Self {
        let mut s = Self {
            baseline: spec.clone(),
            committed: spec.clone(),
            spec,
            origin: origin.to_owned(),
            undo: Vec::new(),
            redo: Vec::new(),
            assembler: Assembler::default(),
            structure: None,
            response: None,
            results: None,
            error: None,
            failed: None,
            warnings: Vec::new(),
            recompute_ms: 0.0,
            recomputes: 0,
            structure_builds: 0,
        };
        s.recompute(now_ms);
        s
    }

    /// The first preset (the paper's UAM).
    pub fn paper(now_ms: &dyn Fn() -> f64) -> Result<Self, String> {
        let (name, json) = PRESETS[0];
        Ok(Self::new(parse_scenario(name, json)?, name, now_ms))
    }

    /// Replaces the scenario (a preset, an opened file, a link); undoable.
    pub fn load(&mut self, spec: VehicleSpec, origin: &str, now_ms: &dyn Fn() -> f64) {
        self.push_undo(self.committed.clone());
        self.baseline = spec.clone();
        self.spec = spec;
        self.committed = self.spec.clone();
        self.origin = origin.to_owned();
        self.recompute(now_ms);
    }

    /// Replaces the scenario like [`Session::load`] only if `spec` computes; otherwise the
    /// session is untouched (the edited model, its results and its history stay) and the reason
    /// is returned. What opening a file or a link uses: a file that validates but fails after
    /// assembly (a mechanism, an overflow) must not replace the user's work.
    pub fn try_load(
        &mut self,
        spec: VehicleSpec,
        origin: &str,
        now_ms: &dyn Fn() -> f64,
    ) -> Result<(), String> {
        let mut probe = Session::new(spec, origin, now_ms);
        if let Some(e) = probe.error.take() {
            return Err(e);
        }
        probe.undo = std::mem::take(&mut self.undo);
        probe.undo.push(self.committed.clone());
        if probe.undo.len() > MAX_HISTORY {
            probe.undo.remove(0);
        }
        probe.recomputes += self.recomputes;
        probe.structure_builds += self.structure_builds;
        *self = probe;
        Ok(())
    }

    fn push_undo(&mut self, spec: VehicleSpec) {
        self.undo.push(spec);
        if self.undo.len() > MAX_HISTORY {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    /// Records the current scenario as one undo step if it differs from the last committed one
    /// (called when an interaction ends, so a slider drag is one step).
    pub fn commit(&mut self) {
        if self.spec != self.committed {
            self.push_undo(self.committed.clone());
            self.committed = self.spec.clone();
        }
    }

    /// Undo one step; returns whether there was one.
    pub fn undo(&mut self, now_ms: &dyn Fn() -> f64) -> bool {
        self.commit();
        let Some(prev) = self.undo.pop() else {
            return false;
        };
        self.redo.push(std::mem::replace(&mut self.committed, prev));
        self.spec = self.committed.clone();
        self.recompute(now_ms);
        true
    }

    /// Redo one step; returns whether there was one.
    pub fn redo(&mut self, now_ms: &dyn Fn() -> f64) -> bool {
        let Some(next) = self.redo.pop() else {
            return false;
        };
        self.undo.push(std::mem::replace(&mut self.committed, next));
        self.spec = self.committed.clone();
        self.recompute(now_ms);
        true
    }

    /// Undo and redo depths.
    pub fn history_depth(&self) -> (usize, usize) {
        (self.undo.len(), self.redo.len())
    }

    /// Recomputes if the scenario changed since the last results (or the last failure).
    pub fn refresh(&mut self, now_ms: &dyn Fn() -> f64) {
        self.refresh_with(now_ms, false);
    }

    /// As [`Session::refresh`]; with `interacting` (a drag in progress) the spectra use the
    /// coarse preview grid, and the full grid follows when the interaction ends.
    pub fn refresh_with(&mut self, now_ms: &dyn Fn() -> f64, interacting: bool) {
        if self.failed.as_ref() == Some(&self.spec) {
            return;
        }
        let (stale, coarse) = match &self.results {
            Some(r) => (r.spec != self.spec, r.coarse),
            None => (true, false),
        };
        if stale {
            self.recompute_with(now_ms, interacting);
        } else if coarse && !interacting {
            self.recompute_with(now_ms, false);
        }
    }

    /// Assembly, modes and evaluation; on failure the previous results stay and `error` says why.
    pub fn recompute(&mut self, now_ms: &dyn Fn() -> f64) {
        self.recompute_with(now_ms, false);
    }

    fn recompute_with(&mut self, now_ms: &dyn Fn() -> f64, coarse: bool) {
        let t0 = now_ms();
        match self.compute(coarse) {
            Ok((results, warnings)) => {
                self.results = Some(results);
                self.warnings = warnings;
                self.error = None;
                self.failed = None;
            }
            Err(e) => {
                // The previous results stay, with the scenario they belong to; the failed one is
                // remembered so that it is not recomputed every frame.
                self.error = Some(e);
                self.failed = Some(self.spec.clone());
            }
        }
        self.recompute_ms = now_ms() - t0;
        self.recomputes += 1;
    }

    fn compute(&mut self, coarse: bool) -> Result<(Results, Vec<String>), String> {
        let spec = self.spec.clone();
        let mut warnings: Vec<String> = crate::model::validate::validate(&spec)
            .map_err(|e| e.to_string())?
            .into_iter()
            .map(|w| format!("{}: {}", w.path, w.message))
            .collect();
        let mut eval_spec = spec.clone();
        let mut op = spec.operation_or_default();
        let coarse = coarse && op.analysis.points > PREVIEW_POINTS;
        if coarse {
            op.analysis.points = PREVIEW_POINTS;
            eval_spec.operation = Some(op.clone());
        }
        let structure = self.structure(&spec)?;
        warnings.extend(structure.warnings.iter().cloned());
        let (system, modal) = (structure.system.clone(), structure.modal.clone());
        let modes: Vec<CoupledMode> = elastic_modes(&modal);
        let occupants = select_occupants(&spec, None).map_err(|e| e.to_string())?;
        // The factorised response is reused while the structure and the loaded inputs stay.
        let response = match self.response.take() {
            Some(r) => r.reuse_or_new(&system, &op, &occupants),
            None => RotorResponse::new(&system, &op, &occupants),
        }
        .map_err(|e| e.to_string())?;
        let evaluation =
            evaluate_with(&eval_spec, &response, &modes, &op, true).map_err(|e| e.to_string())?;
        self.response = Some(response);
        Ok((
            Results {
                system,
                modal,
                evaluation,
                spec,
                coarse,
            },
            warnings,
        ))
    }

    /// Assembly, checks and coupled modes of `spec`, reused when only the loads changed
    /// ([`structure_key`]); a miss drops the cached response model with it.
    fn structure(&mut self, spec: &VehicleSpec) -> Result<&Structure, String> {
        let key = structure_key(spec);
        if self.structure.as_ref().is_none_or(|s| s.key != key) {
            self.structure = None;
            self.response = None;
            self.structure_builds += 1;
            let assembly = self.assembler.assemble(spec).map_err(|e| e.to_string())?;
            // One undamped eigensolution serves the checks and the mode table.
            let (check, modal) =
                crate::dynamics::diagnostics::check_assembly_modal(spec, &assembly)
                    .map_err(|e| e.to_string())?;
            self.structure = Some(Structure {
                key,
                warnings: check
                    .into_iter()
                    .map(|w| format!("{}: {}", w.path, w.message))
                    .collect(),
                system: assembly.system,
                modal,
            });
        }
        self.structure
            .as_ref()
            .ok_or_else(|| "internal: no structure".to_owned())
    }

    /// Whether the shown results belong to an older scenario (the current one failed).
    pub fn results_are_stale(&self) -> bool {
        self.error.is_some()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::model::ComponentSpec;

    fn clock() -> impl Fn() -> f64 {
        let t0 = std::time::Instant::now();
        move || t0.elapsed().as_secs_f64() * 1e3
    }

    fn seat_mut(spec: &mut VehicleSpec) -> &mut crate::model::components::SeatSpec {
        spec.components
            .iter_mut()
            .find_map(|c| match &mut c.model {
                ComponentSpec::Seat(s) => Some(s),
                _ => None,
            })
            .unwrap()
    }

    #[test]
    fn every_preset_parses() {
        for (name, json) in PRESETS {
            parse_scenario(name, json).unwrap();
        }
    }

    #[test]
    fn opening_a_model_that_does_not_compute_keeps_the_edited_one() {
        let now = clock();
        let mut s = Session::paper(&now).unwrap();
        seat_mut(&mut s.spec).seat_stiffness_n_m *= 1.5;
        s.recompute(&now);
        s.commit();
        let edited = s.spec.clone();
        let report = s.results.as_ref().unwrap().evaluation.report.clone();
        let json = include_str!("../../tests/fixtures/bad/mechanism.json");
        let bad = parse_scenario("mechanism.json", json).unwrap();
        let e = s.try_load(bad, "mechanism.json", &now).unwrap_err();
        assert!(e.contains("mechanism"), "{e}");
        assert_eq!(s.spec, edited);
        assert_eq!(s.results.as_ref().unwrap().evaluation.report, report);
        assert!(s.error.is_none());
        // A good file still opens, and undo brings the edit back.
        let (name, good) = PRESETS[0];
        s.try_load(parse_scenario(name, good).unwrap(), name, &now)
            .unwrap();
        assert_ne!(s.spec, edited);
        s.undo(&now);
        assert_eq!(s.spec, edited);
    }

    #[test]
    fn a_failed_edit_keeps_the_last_valid_results_and_undo_restores() {
        let now = clock();
        let mut s = Session::paper(&now).unwrap();
        let a_v = s.results.as_ref().unwrap().evaluation.report.conditions[0].occupants[0].a_v_m_s2;
        seat_mut(&mut s.spec).cushion_stiffness_n_m = -5.0;
        s.refresh(&now);
        s.commit();
        let error = s.error.clone().unwrap_or_default();
        assert!(
            error.contains("cushion_stiffness_n_m"),
            "a negative stiffness must be refused, naming the field: {error}"
        );
        let kept =
            s.results.as_ref().unwrap().evaluation.report.conditions[0].occupants[0].a_v_m_s2;
        assert_eq!(kept, a_v, "the last valid results stay on screen");
        assert!(s.undo(&now));
        assert!(s.error.is_none());
        assert_eq!(seat_mut(&mut s.spec).cushion_stiffness_n_m, 37_700.0);
        assert!(s.redo(&now));
        assert_eq!(seat_mut(&mut s.spec).cushion_stiffness_n_m, -5.0);
    }

    #[test]
    fn a_loaded_scenario_that_does_not_compute_keeps_the_results_with_their_own_scenario() {
        // The results must never be paired with a scenario they were not computed from (the 3-D
        // view builds its geometry from both).
        let now = clock();
        let mut s = Session::paper(&now).unwrap();
        let paper = s.spec.clone();
        let mut broken = paper.clone();
        broken.components.retain(|c| c.name != "wing_right");
        s.load(broken.clone(), "test", &now);
        assert!(s.error.is_some(), "a dangling connection must not compute");
        assert_eq!(s.results.as_ref().unwrap().spec, paper);
        let before = s.recomputes;
        s.refresh(&now);
        assert_eq!(
            s.recomputes, before,
            "a failed scenario is not retried every frame"
        );
        assert!(s.undo(&now));
        assert!(s.error.is_none());
        assert_eq!(s.spec, paper);
    }

    #[test]
    fn a_drag_previews_on_the_coarse_grid_with_the_exact_report_then_refines() {
        let now = clock();
        let mut s = Session::paper(&now).unwrap();
        seat_mut(&mut s.spec).seat_stiffness_n_m = 30_000.0;
        s.refresh_with(&now, true);
        let r = s.results.as_ref().unwrap();
        assert!(r.coarse);
        assert!(r.evaluation.frequencies_hz.len() <= PREVIEW_POINTS);
        let coarse_report = r.evaluation.report.clone();
        s.refresh_with(&now, false);
        let r = s.results.as_ref().unwrap();
        assert!(!r.coarse);
        assert!(r.evaluation.frequencies_hz.len() > PREVIEW_POINTS);
        assert!(r.evaluation.frequencies_hz.len() <= 400);
        assert_eq!(
            r.evaluation.report, coarse_report,
            "the verdict does not depend on the grid"
        );
    }

    #[test]
    fn an_edit_changes_the_verdict_as_the_core_says() {
        // The session's number equals a fresh report on the edited scenario.
        let now = clock();
        let mut s = Session::paper(&now).unwrap();
        seat_mut(&mut s.spec).cushion_stiffness_n_m = 20_000.0;
        s.refresh(&now);
        let got = s.results.as_ref().unwrap().evaluation.report.clone();
        let sys = crate::dynamics::assembly::assemble(&s.spec).unwrap().system;
        let modes = crate::analyses::seat_response::coupled_modes(&sys).unwrap();
        let want = crate::analyses::report::report(&s.spec, &sys, &modes).unwrap();
        let (a, b) = (
            got.conditions[0].occupants[0].a_v_m_s2,
            want.conditions[0].occupants[0].a_v_m_s2,
        );
        assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
    }

    #[test]
    fn a_rotor_speed_edit_reuses_the_structure_and_equals_a_fresh_report() {
        // Independent route: a fresh assembly, modes and report of the edited scenario (the
        // same code without any cache); 1e-12 relative (round-off only: the cached response
        // model was factorised from the same A, B, C).
        let now = clock();
        let mut s = Session::paper(&now).unwrap();
        assert_eq!(s.structure_builds, 1);
        let mut op = s.spec.operation_or_default();
        op.rotors[0].speed_hz *= 1.05;
        op.rotors[2].phase_deg += 30.0;
        s.spec.operation = Some(op);
        s.refresh(&now);
        assert!(s.error.is_none(), "{:?}", s.error);
        assert_eq!(
            s.structure_builds, 1,
            "a load edit needs no new structure or modes"
        );
        let got = s.results.as_ref().unwrap().evaluation.report.clone();
        let sys = crate::dynamics::assembly::assemble(&s.spec).unwrap().system;
        let modes = crate::analyses::seat_response::coupled_modes(&sys).unwrap();
        let want = crate::analyses::report::report(&s.spec, &sys, &modes).unwrap();
        for (c, w) in got.conditions.iter().zip(&want.conditions) {
            for (a, b) in c.occupants.iter().zip(&w.occupants) {
                let (a, b) = (a.a_v_m_s2, b.a_v_m_s2);
                assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
            }
        }
        // A seat edit rebuilds the structure.
        seat_mut(&mut s.spec).seat_stiffness_n_m *= 1.1;
        s.refresh(&now);
        assert_eq!(s.structure_builds, 2);
    }
}
