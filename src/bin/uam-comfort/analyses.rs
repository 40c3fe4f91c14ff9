//! The paper's analyses, `seat-response` and `desync` (docs/analyses.md), and what every study
//! subcommand shares: the scenario, the flight condition and the occupant options, and the one
//! loader that gives a study the scenario's operation.

use crate::UserError;
use crate::options;
use clap::Args;
use std::path::PathBuf;
use uam_comfort::analyses::Study;
use uam_comfort::analyses::desync::desync;
use uam_comfort::analyses::seat_response::{CoupledMode, coupled_modes, seat_response};
use uam_comfort::dynamics::frf::linear_grid;
use uam_comfort::iso2631::comfort::{PaperLevel, STANDARD_GRAVITY_M_S2};
use uam_comfort::model::operation::{FlightSpec, OperationSpec};

/// What every study reads: the scenario, which flight condition, which occupant.
#[derive(Args)]
pub struct StudyArgs {
    /// Scenario file (JSON, docs/scenario.md); its `operation` section sets the rotors' loads.
    pub scenario: PathBuf,
    /// Flight condition: a name from the scenario's `operation.flights` (default: the first).
    #[arg(long, alias = "flight")]
    pub condition: Option<String>,
    /// Occupant (seat component) to rate (default: every occupant).
    #[arg(long)]
    pub occupant: Option<String>,
}

pub use crate::scenario::Loaded;

impl Loaded {
    /// Reads, validates and assembles the scenario of `args` (the CLI's one loader).
    pub fn new(args: &StudyArgs) -> Result<Self, UserError> {
        Self::read(&args.scenario)
    }

    /// The study of `op` (the scenario's operation, or a what-if variation of it) for the
    /// occupant of `args`, and the index of its flight condition.
    pub fn study(
        &self,
        args: &StudyArgs,
        op: OperationSpec,
    ) -> Result<(Study<'_>, usize), UserError> {
        let study = self.at(Study::with_operation(
            &self.spec,
            self.system(),
            op,
            args.occupant.as_deref(),
        ))?;
        let flight = self.at(study.flight(args.condition.as_deref()))?;
        Ok((study, flight))
    }

    /// The coupled elastic modes.
    pub fn modes(&self) -> Result<Vec<CoupledMode>, UserError> {
        self.at(coupled_modes(self.system()))
    }
}

/// `cruise (incidence 10°)` plus the flight's per-rotor settings, for headers.
pub fn describe_flight(flight: &FlightSpec) -> String {
    let mut s = format!("{} (incidence {}°", flight.name, flight.incidence_deg);
    for r in &flight.rotors {
        let mut parts = Vec::new();
        if let Some(a) = r.incidence_deg {
            parts.push(format!("{a}°"));
        }
        if r.turning == Some(false) {
            parts.push("stopped".to_owned());
        }
        if let Some(f) = r.speed_hz {
            parts.push(format!("{f} Hz"));
        }
        if r.loads_1p.is_some() || r.loads_nb.is_some() {
            parts.push("own loads".to_owned());
        }
        s.push_str(&format!("; {}: {}", r.select, parts.join(", ")));
    }
    s.push(')');
    s
}

/// The frequency grid of a study's response: `--freq-min`, `--freq-max`, `--points`.
#[derive(Args)]
pub struct GridArgs {
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.5)]
    freq_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 80.0)]
    freq_max: f64,
    /// Number of frequencies (linear spacing).
    #[arg(long, default_value_t = 400)]
    points: usize,
}

impl GridArgs {
    /// The linear grid, checked by the CLI's one set of option rules ([`crate::options`]).
    pub fn grid(&self) -> Result<Vec<f64>, UserError> {
        let (lo, hi) =
            options::freq_range("--freq-min", "--freq-max", self.freq_min, self.freq_max)?;
        Ok(linear_grid(
            lo,
            hi,
            options::points("--points", self.points)?,
        )?)
    }
}

/// A positive finite option value, or an error naming the option.
pub fn positive(option: &str, v: f64) -> Result<(), UserError> {
    options::positive(option, v).map(|_| ())
}

/// The scenario's operation with every rotor at `speed_hz` when the option is given.
pub fn with_speed(
    loaded: &Loaded,
    option: &str,
    speed_hz: Option<f64>,
) -> Result<OperationSpec, UserError> {
    let mut op = loaded.spec.operation_or_default();
    set_speed(&mut op, option, speed_hz)?;
    Ok(op)
}

/// Every rotor of `op` at `speed_hz` when the option is given (checked positive and finite).
pub fn set_speed(
    op: &mut OperationSpec,
    option: &str,
    speed_hz: Option<f64>,
) -> Result<(), UserError> {
    if let Some(f) = speed_hz {
        positive(option, f)?;
        op.set_speed_hz(f);
    }
    Ok(())
}

#[derive(Args)]
pub struct SeatResponseArgs {
    #[command(flatten)]
    study: StudyArgs,
    #[command(flatten)]
    grid: GridArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort seat-response <SCENARIO> [--condition C] [--occupant O] [--freq-min F
/// --freq-max F --points N] [--json]`. JSON: the first occupant's response at the top level
/// (`frequencies_hz`, `a_v_m_s2`, …, `occupant`) and every occupant's under `occupants`.
pub fn seat_response_cmd(args: &SeatResponseArgs) -> Result<String, UserError> {
    let freqs = args.grid.grid()?;
    let loaded = Loaded::new(&args.study)?;
    let modes = loaded.modes()?;
    let (study, flight) = loaded.study(&args.study, loaded.spec.operation_or_default())?;
    let all = loaded.at(seat_response(&study, flight, &freqs, &modes))?;
    if args.json {
        let mut top = serde_json::to_value(&all[0])?;
        if let Some(o) = top.as_object_mut() {
            o.insert("occupants".to_owned(), serde_json::to_value(&all)?);
        }
        return Ok(serde_json::to_string(&top)?);
    }
    let n_rotors = study.op.lines(flight).len();
    let mut out = String::new();
    for r in &all {
        out.push_str(&format!(
            "occupant {}: seat pad, every turning rotor at f with its 1P load ({} lines), {}\n",
            r.occupant,
            n_rotors,
            describe_flight(&r.flight)
        ));
        out.push_str(&format!(
            "{:>9}  {:>11}  {:>11}  {:>11}  {:>11}  {:>11}  {:>11}  {:>10}  level\n",
            "freq_hz", "|ax|", "|ay|", "|az|", "Wd|ax|", "Wd|ay|", "Wk|az|", "a_v_rms"
        ));
        for (k, f) in r.frequencies_hz.iter().enumerate() {
            out.push_str(&format!(
                "{f:>9.3}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>10.4e}  {}\n",
                r.accel_m_s2[0][k],
                r.accel_m_s2[1][k],
                r.accel_m_s2[2][k],
                r.weighted_m_s2[0][k],
                r.weighted_m_s2[1][k],
                r.weighted_m_s2[2][k],
                r.a_v_m_s2[k],
                PaperLevel::rate(r.a_v_m_s2[k]).label()
            ));
        }
        out.push_str("elastic coupled modes in range:\n");
        for m in &r.modes {
            out.push_str(&format!("  {:>9.3} Hz  {}\n", m.frequency_hz, m.label));
        }
    }
    out.push_str("accelerations: peak, m/s²; a_v: RMS of the single line (Eq. 6, k = 1)");
    Ok(out)
}

#[derive(Args)]
pub struct DesyncArgs {
    #[command(flatten)]
    study: StudyArgs,
    /// Detunings, percent, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "2,5")]
    delta_pct: Vec<f64>,
    /// Every rotor at this speed, Hz, instead of the scenario's (a what-if).
    #[arg(long)]
    nominal_hz: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort desync <SCENARIO> [--delta-pct 2,5] [--condition C] [--occupant O]
/// [--nominal-hz F] [--json]`. JSON: a list with one entry per δ and occupant.
pub fn desync_cmd(args: &DesyncArgs) -> Result<String, UserError> {
    for d in &args.delta_pct {
        if !(d.is_finite() && *d > 0.0 && *d < 100.0) {
            return Err(UserError(format!(
                "--delta-pct: each value must be in (0, 100), got {d}"
            )));
        }
    }
    let loaded = Loaded::new(&args.study)?;
    let op = with_speed(&loaded, "--nominal-hz", args.nominal_hz)?;
    let (study, flight) = loaded.study(&args.study, op)?;
    let mut studies = Vec::new();
    for d in &args.delta_pct {
        studies.extend(loaded.at(desync(&study, flight, d / 100.0))?);
    }
    if args.json {
        return Ok(serde_json::to_string(&studies)?);
    }
    let g = STANDARD_GRAVITY_M_S2;
    let mut out = String::new();
    for s in &studies {
        out.push_str(&format!(
            "occupant {}: {}, δ = {} %: synchronised a_v = {:.4} m/s² ({:.4} g, {}); comfort limit {:.4} m/s²\n",
            s.occupant,
            describe_flight(&s.flight),
            100.0 * s.delta,
            s.synchronised_a_v_m_s2,
            s.synchronised_a_v_m_s2 / g,
            PaperLevel::rate(s.synchronised_a_v_m_s2).label(),
            s.comfort_limit_m_s2
        ));
        out.push_str(&format!(
            "  {:<24} {:>5} {:>9} {:>11} {:>8} {:>11} {:<14} {:<14} iso\n",
            "rotor", "speed", "f_hz", "a_v_m_s2", "a_v_g", "mtvv_m_s2", "level", "level_mtvv"
        ));
        for c in &s.cases {
            out.push_str(&format!(
                "  {:<24} {:>5} {:>9.3} {:>11.4e} {:>8.4} {:>11.4e} {:<14} {:<14} {}\n",
                c.rotor,
                if c.sign < 0 { "-" } else { "+" },
                c.detuned_hz,
                c.a_v_m_s2,
                c.a_v_m_s2 / g,
                c.mtvv_m_s2,
                c.paper_level,
                c.paper_level_mtvv,
                c.iso_label
            ));
        }
    }
    out.push_str("a_v: long-term RMS (lines at distinct frequencies add as RSS); mtvv: max 1 s running RMS of the beating signal");
    Ok(out)
}
