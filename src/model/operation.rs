//! Operating conditions of a scenario: how the engines excite the vehicle, in which flight
//! conditions, and what the default analysis evaluates.
//!
//! Optional in a scenario file: a file without an `operation` section gets
//! [`OperationSpec::paper_default`] — every engine (an input named `<component>/<node>/fx`) at the
//! paper's 160 N 1P vibratory thrust and 10 Hz, in phase, in cruise (10°) and transition (45°)
//! (paper Table 4).

use serde::{Deserialize, Serialize};

/// The paper's 1P vibratory thrust amplitude per engine, N (Table 4: 10 % of the static thrust).
pub const PAPER_THRUST_1P_N: f64 = 160.0;
/// The paper's nominal engine (1P) frequency, Hz.
pub const PAPER_SPEED_HZ: f64 = 10.0;
/// Blade count of the XV-15 proprotor.
pub const XV15_BLADES: u32 = 3;

/// Operating conditions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperationSpec {
    /// One entry per engine.
    pub engines: Vec<EngineSpec>,
    /// Flight conditions evaluated by the report (at least one).
    pub flights: Vec<FlightSpec>,
    /// Settings of the frequency-domain views.
    #[serde(default)]
    pub analysis: AnalysisSpec,
}

/// One engine's vibratory loads: a 1P line (once per revolution, imbalance and edgewise inflow)
/// and an optional blade-passage line at `blades × speed`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineSpec {
    /// Hub node `"<component>/<node>"` where the thrust acts.
    pub node: String,
    /// Peak amplitude of the 1P vibratory thrust, N.
    pub thrust_1p_n: f64,
    /// Rotor speed, Hz (rev/s); the 1P line sits at this frequency.
    pub speed_hz: f64,
    /// Phase of the 1P thrust, degrees (relative to the other engines).
    #[serde(default)]
    pub phase_deg: f64,
    /// Number of blades N_b.
    pub blades: u32,
    /// Peak amplitude of the N_b/rev (blade-passage) thrust, N; 0 leaves it out. Not known from
    /// the paper: an input for what-if studies.
    #[serde(default)]
    pub blade_passage_thrust_n: f64,
}

impl EngineSpec {
    /// Rotor speed in rpm.
    pub fn speed_rpm(&self) -> f64 {
        self.speed_hz * 60.0
    }
}

/// A flight condition: the thrust vector's incidence above the vehicle's x axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSpec {
    /// Name, e.g. "cruise".
    pub name: String,
    /// Incidence, degrees: thrust along `(cos α, 0, sin α)` (x forward, z up).
    pub incidence_deg: f64,
}

impl FlightSpec {
    /// The paper's cruise (10°).
    pub fn cruise() -> Self {
        Self {
            name: "cruise".to_owned(),
            incidence_deg: 10.0,
        }
    }

    /// The paper's hover-to-cruise transition (45°).
    pub fn transition() -> Self {
        Self {
            name: "transition".to_owned(),
            incidence_deg: 45.0,
        }
    }
}

/// Where the occupant's comfort is evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Contact {
    /// The seat surface under the occupant (node `seat_pad`, the ISO 2631-1 measuring point).
    #[default]
    SeatPad,
    /// The floor at the seat attachment (node `floor`): what a rigid seat would pass on.
    Floor,
}

impl Contact {
    /// Node name within a seat component.
    pub fn node(self) -> &'static str {
        match self {
            Contact::SeatPad => "seat_pad",
            Contact::Floor => "floor",
        }
    }
}

/// Settings of the frequency-domain views (response vs frequency).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisSpec {
    /// Lowest frequency, Hz.
    pub freq_min_hz: f64,
    /// Highest frequency, Hz.
    pub freq_max_hz: f64,
    /// Number of points, logarithmically spaced.
    pub points: usize,
    /// Daily exposure for the vibration dose value, s.
    pub exposure_s: f64,
    /// Where comfort is evaluated.
    #[serde(default)]
    pub contact: Contact,
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        Self {
            freq_min_hz: 0.5,
            freq_max_hz: 80.0,
            points: 400,
            exposure_s: 3600.0,
            contact: Contact::SeatPad,
        }
    }
}

impl OperationSpec {
    /// The paper's operation for the given engine hub nodes: 160 N 1P at 10 Hz, in phase, XV-15
    /// blade count, no blade-passage load; cruise and transition.
    pub fn paper_default(engine_nodes: &[String]) -> Self {
        Self {
            engines: engine_nodes
                .iter()
                .map(|node| EngineSpec {
                    node: node.clone(),
                    thrust_1p_n: PAPER_THRUST_1P_N,
                    speed_hz: PAPER_SPEED_HZ,
                    phase_deg: 0.0,
                    blades: XV15_BLADES,
                    blade_passage_thrust_n: 0.0,
                })
                .collect(),
            flights: vec![FlightSpec::cruise(), FlightSpec::transition()],
            analysis: AnalysisSpec::default(),
        }
    }
}

/// An operation value that cannot be used, with its place in the scenario.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct OperationError {
    /// Where, e.g. `operation.engines[2].speed_hz`.
    pub path: String,
    /// Why, with the offending value.
    pub reason: String,
}

fn check(ok: bool, path: String, reason: String) -> Result<(), OperationError> {
    if ok {
        Ok(())
    } else {
        Err(OperationError { path, reason })
    }
}

/// Highest frequency the views accept, Hz (ISO 2631-1 weightings are defined to 400 Hz).
pub const MAX_ANALYSIS_FREQ_HZ: f64 = 1000.0;
/// Most points a view accepts.
pub const MAX_ANALYSIS_POINTS: usize = 100_000;

impl OperationSpec {
    /// Checks the numbers (finite, in range) and that engine nodes are written
    /// `"<component>/<node>"`; whether the nodes exist is checked against the assembled system.
    pub fn validate(&self) -> Result<(), OperationError> {
        for (i, e) in self.engines.iter().enumerate() {
            let p = |field: &str| format!("operation.engines[{i}].{field}");
            check(
                e.node.split('/').count() == 2
                    && !e.node.starts_with('/')
                    && !e.node.ends_with('/'),
                p("node"),
                format!("must be '<component>/<node>', got '{}'", e.node),
            )?;
            check(
                e.thrust_1p_n.is_finite() && e.thrust_1p_n >= 0.0,
                p("thrust_1p_n"),
                format!("must be finite and >= 0 N, got {}", e.thrust_1p_n),
            )?;
            check(
                e.speed_hz.is_finite() && e.speed_hz > 0.0 && e.speed_hz <= MAX_ANALYSIS_FREQ_HZ,
                p("speed_hz"),
                format!(
                    "must be finite, > 0 and <= {MAX_ANALYSIS_FREQ_HZ} Hz, got {}",
                    e.speed_hz
                ),
            )?;
            check(
                e.phase_deg.is_finite(),
                p("phase_deg"),
                format!("must be finite, got {}", e.phase_deg),
            )?;
            check(
                (1..=12).contains(&e.blades),
                p("blades"),
                format!("must be between 1 and 12, got {}", e.blades),
            )?;
            check(
                e.blade_passage_thrust_n.is_finite() && e.blade_passage_thrust_n >= 0.0,
                p("blade_passage_thrust_n"),
                format!(
                    "must be finite and >= 0 N, got {}",
                    e.blade_passage_thrust_n
                ),
            )?;
        }
        check(
            !self.flights.is_empty(),
            "operation.flights".to_owned(),
            "needs at least one flight condition".to_owned(),
        )?;
        for (i, f) in self.flights.iter().enumerate() {
            check(
                f.incidence_deg.is_finite() && (-90.0..=90.0).contains(&f.incidence_deg),
                format!("operation.flights[{i}].incidence_deg"),
                format!(
                    "must be between -90 and 90 degrees, got {}",
                    f.incidence_deg
                ),
            )?;
        }
        let a = &self.analysis;
        check(
            a.freq_min_hz.is_finite() && a.freq_min_hz > 0.0,
            "operation.analysis.freq_min_hz".to_owned(),
            format!(
                "must be finite and > 0 Hz (log axis), got {}",
                a.freq_min_hz
            ),
        )?;
        check(
            a.freq_max_hz.is_finite()
                && a.freq_max_hz > a.freq_min_hz
                && a.freq_max_hz <= MAX_ANALYSIS_FREQ_HZ,
            "operation.analysis.freq_max_hz".to_owned(),
            format!(
                "must be finite, > freq_min_hz ({}) and <= {MAX_ANALYSIS_FREQ_HZ} Hz, got {}",
                a.freq_min_hz, a.freq_max_hz
            ),
        )?;
        check(
            (2..=MAX_ANALYSIS_POINTS).contains(&a.points),
            "operation.analysis.points".to_owned(),
            format!(
                "must be between 2 and {MAX_ANALYSIS_POINTS}, got {}",
                a.points
            ),
        )?;
        check(
            a.exposure_s.is_finite() && a.exposure_s > 0.0,
            "operation.analysis.exposure_s".to_owned(),
            format!("must be finite and > 0 s, got {}", a.exposure_s),
        )?;
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn paper_default_is_valid_and_errors_name_the_field() {
        let mut op = OperationSpec::paper_default(&["wing_left/engine_inner".to_owned()]);
        op.validate().unwrap();
        assert_eq!(op.engines[0].speed_rpm(), 600.0);
        op.engines[0].speed_hz = -1.0;
        let e = op.validate().unwrap_err();
        assert_eq!(e.path, "operation.engines[0].speed_hz");
        assert!(e.to_string().contains("got -1"), "{e}");
        op.engines[0].speed_hz = 10.0;
        op.analysis.freq_max_hz = f64::NAN;
        assert_eq!(
            op.validate().unwrap_err().path,
            "operation.analysis.freq_max_hz"
        );
    }

    #[test]
    fn operation_section_is_optional_and_round_trips() {
        let op = OperationSpec::paper_default(&["w/e".to_owned()]);
        let text = serde_json::to_string(&op).unwrap();
        assert_eq!(serde_json::from_str::<OperationSpec>(&text).unwrap(), op);
        let e = serde_json::from_str::<OperationSpec>(&text.replace("\"speed_hz\"", "\"sped_hz\""))
            .unwrap_err();
        assert!(e.to_string().contains("sped_hz"), "{e}");
    }
}
