//! Studies on the paper's vehicle beyond `seat-response`/`desync`: `seat-vs-floor`,
//! `speed-sweep`, `phases`, `blade-passage`, `seat-map`, `vibratory-loads` (docs/analyses.md).

use crate::UserError;
use clap::Args;
use std::path::PathBuf;
use uam_comfort::analyses::desync::NOMINAL_ENGINE_HZ;
use uam_comfort::analyses::flight::{FlightCondition, engine_nodes};
use uam_comfort::analyses::harmonics::blade_passage;
use uam_comfort::analyses::loads::{
    OperatingPoint, RotorSpec, unbalance_from_grade_kg_m, vibratory_loads,
};
use uam_comfort::analyses::phases::phase_sensitivity;
use uam_comfort::analyses::seat_map::seat_map;
use uam_comfort::analyses::seat_vs_floor::seat_vs_floor;
use uam_comfort::analyses::speed_sweep::{BladePassageInput, speed_sweep};
use uam_comfort::dynamics::SecondOrderSystem;
use uam_comfort::dynamics::frf::linear_grid;
use uam_comfort::dynamics::state_space::NodeRef;
use uam_comfort::iso2631::comfort::{PaperLevel, STANDARD_GRAVITY_M_S2};
use uam_comfort::model::VehicleSpec;

/// Reads, parses and validates a scenario (warnings on stderr); the study assembles it.
fn read_spec(path: &PathBuf) -> Result<VehicleSpec, UserError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| UserError(format!("{}: cannot read: {e}", path.display())))?;
    let (spec, warnings) = uam_comfort::model::validate::load_scenario(&text)
        .map_err(|e| UserError(format!("{}: {e}", path.display())))?;
    for w in warnings {
        crate::scenario::warn(format!("warning: {}: {w}", path.display()));
    }
    Ok(spec)
}

/// Reads, parses and assembles a scenario; finds its engines.
fn load(path: &std::path::Path) -> Result<(SecondOrderSystem, Vec<NodeRef>), UserError> {
    let (spec, assembly) = crate::scenario::load(path)?;
    let engines = engine_nodes(&spec);
    if engines.is_empty() {
        return Err(UserError(format!(
            "{}: no engine inputs ('<component>/<node>/fx') among the scenario's inputs",
            path.display()
        )));
    }
    Ok((assembly.system, engines))
}

fn condition(name: &str) -> Result<FlightCondition, UserError> {
    FlightCondition::from_name(name).ok_or_else(|| {
        UserError(format!(
            "--condition: expected 'cruise' or 'transition', got '{name}'"
        ))
    })
}

fn positive(option: &str, v: f64) -> Result<(), UserError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(UserError(format!(
            "{option}: must be finite and > 0, got {v}"
        )))
    }
}

fn grid(f_min: f64, f_max: f64, points: usize) -> Result<Vec<f64>, UserError> {
    if !(f_min.is_finite() && f_max.is_finite()) {
        return Err(UserError(
            "--freq-min/--freq-max: must be finite".to_owned(),
        ));
    }
    Ok(linear_grid(f_min, f_max, points)?)
}

fn g(a: f64) -> f64 {
    a / STANDARD_GRAVITY_M_S2
}

#[derive(Args)]
pub struct SeatVsFloorArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Flight condition: cruise (10°) or transition (45°), 160 N per engine.
    #[arg(long, alias = "flight", default_value = "cruise")]
    condition: String,
    /// Engine frequency of the SEAT value, Hz.
    #[arg(long, default_value_t = NOMINAL_ENGINE_HZ)]
    nominal_hz: f64,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.5)]
    freq_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 80.0)]
    freq_max: f64,
    /// Number of frequencies (linear spacing).
    #[arg(long, default_value_t = 400)]
    points: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort seat-vs-floor <SCENARIO> [--condition C] [--nominal-hz F] [--freq-min F
/// --freq-max F --points N] [--json]`
pub fn seat_vs_floor_cmd(args: &SeatVsFloorArgs) -> Result<String, UserError> {
    let flight = condition(&args.condition)?;
    positive("--nominal-hz", args.nominal_hz)?;
    let freqs = grid(args.freq_min, args.freq_max, args.points)?;
    let (sys, engines) = load(&args.scenario)?;
    let r = seat_vs_floor(&sys, &engines, &flight, &freqs, args.nominal_hz)?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let mut out = format!(
        "seat pad vs floor (z), all {} engines in phase, {} ({}°, {} N)\n",
        engines.len(),
        flight.name,
        flight.incidence_deg,
        flight.thrust_amplitude_n
    );
    out.push_str(&format!(
        "{:>9}  {:>11}  {:>11}  {:>11}  {:>11}  {:>8}\n",
        "freq_hz", "|a_seat|", "|a_floor|", "Wk|a_seat|", "Wk|a_floor|", "ratio"
    ));
    for (k, f) in r.frequencies_hz.iter().enumerate() {
        let ratio = r.seat_accel_z_m_s2[k] / r.floor_accel_z_m_s2[k];
        out.push_str(&format!(
            "{f:>9.3}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {ratio:>8.4}\n",
            r.seat_accel_z_m_s2[k],
            r.floor_accel_z_m_s2[k],
            r.seat_weighted_z_m_s2[k],
            r.floor_weighted_z_m_s2[k],
        ));
    }
    out.push_str(&format!(
        "SEAT (ISO 10326-1, Wk, single line at {} Hz) = {:.4}\naccelerations: peak, m/s²",
        r.nominal_frequency_hz, r.seat_value
    ));
    Ok(out)
}

#[derive(Args)]
pub struct SpeedSweepArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Flight condition: cruise or transition.
    #[arg(long, alias = "flight", default_value = "cruise")]
    condition: String,
    /// Lowest rotor speed (1P frequency), Hz.
    #[arg(long, default_value_t = 2.0)]
    speed_min: f64,
    /// Highest rotor speed, Hz.
    #[arg(long, default_value_t = 20.0)]
    speed_max: f64,
    /// Number of speeds (linear spacing).
    #[arg(long, default_value_t = 181)]
    points: usize,
    /// Blades per rotor: adds the N_b/rev line (needs --blade-thrust-n).
    #[arg(long, requires = "blade_thrust_n")]
    blades: Option<usize>,
    /// Blade-passage thrust amplitude per engine, N (an input: not known from the paper).
    #[arg(long, requires = "blades")]
    blade_thrust_n: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort speed-sweep <SCENARIO> [--condition C] [--speed-min F --speed-max F --points N]
/// [--blades N --blade-thrust-n T] [--json]`
pub fn speed_sweep_cmd(args: &SpeedSweepArgs) -> Result<String, UserError> {
    let flight = condition(&args.condition)?;
    if !(args.speed_min.is_finite() && args.speed_min > 0.0) {
        return Err(UserError(format!(
            "--speed-min: must be finite and > 0, got {}",
            args.speed_min
        )));
    }
    let speeds = linear_grid(args.speed_min, args.speed_max, args.points)?;
    let blade = match (args.blades, args.blade_thrust_n) {
        (Some(blades), Some(t)) => Some(BladePassageInput {
            blades,
            thrust_amplitude_n: t,
        }),
        _ => None,
    };
    let (sys, engines) = load(&args.scenario)?;
    let r = speed_sweep(&sys, &engines, &flight, &speeds, blade)?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let mut out = format!(
        "comfort vs rotor speed, all {} engines in phase, {} ({}°, 1P {} N)\n",
        engines.len(),
        flight.name,
        flight.incidence_deg,
        flight.thrust_amplitude_n
    );
    if let Some(b) = blade {
        out.push_str(&format!(
            "plus the {}/rev line at {} N per engine\n",
            b.blades, b.thrust_amplitude_n
        ));
    }
    out.push_str(&format!(
        "{:>9}  {:>11}  {:>11}  {:>11}  {:>11}  {:>11}  level\n",
        "speed_hz", "a_wx", "a_wy", "a_wz", "a_v_1p", "a_v_total"
    ));
    for (k, s) in r.speeds_hz.iter().enumerate() {
        out.push_str(&format!(
            "{s:>9.3}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {:>11.4e}  {}\n",
            r.one_p_a_w_m_s2[0][k],
            r.one_p_a_w_m_s2[1][k],
            r.one_p_a_w_m_s2[2][k],
            r.one_p_a_v_m_s2[k],
            r.total_a_v_m_s2[k],
            PaperLevel::rate(r.total_a_v_m_s2[k]).label()
        ));
    }
    out.push_str("crossings (order × speed = mode):\n");
    for c in &r.crossings {
        out.push_str(&format!(
            "  {:>2}P at {:>8.3} Hz  mode {:>8.3} Hz  {}\n",
            c.order, c.speed_hz, c.mode_hz, c.label
        ));
    }
    out.push_str("peaks of a_v_total:\n");
    for p in &r.peaks {
        out.push_str(&format!(
            "  {:>8.3} Hz  a_v {:.4e} m/s² ({:.4} g)  nearest {}P mode {:.3} Hz  {}\n",
            p.speed_hz,
            p.a_v_m_s2,
            g(p.a_v_m_s2),
            p.order,
            p.nearest_mode_hz,
            p.nearest_mode_label
        ));
    }
    out.push_str("a_w, a_v: RMS, m/s² (seat surface, Wd/Wd/Wk, k = 1)");
    Ok(out)
}

#[derive(Args)]
pub struct PhasesArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Flight condition: cruise or transition.
    #[arg(long, alias = "flight", default_value = "cruise")]
    condition: String,
    /// Engine speed (all engines), Hz.
    #[arg(long, default_value_t = NOMINAL_ENGINE_HZ)]
    speed_hz: f64,
    /// Phase steps per engine on the search grid (the first engine fixed at 0).
    #[arg(long, default_value_t = 36)]
    steps: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort phases <SCENARIO> [--condition C] [--speed-hz F] [--steps N] [--json]`
pub fn phases_cmd(args: &PhasesArgs) -> Result<String, UserError> {
    let flight = condition(&args.condition)?;
    positive("--speed-hz", args.speed_hz)?;
    let (sys, engines) = load(&args.scenario)?;
    let r = phase_sensitivity(&sys, &engines, &flight, args.speed_hz, args.steps)?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let fmt_phases = |p: &[f64]| {
        p.iter()
            .map(|x| format!("{x:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut out = format!(
        "engine phases at {} Hz, {} ({}°, {} N); engines: {}\n",
        r.speed_hz,
        flight.name,
        flight.incidence_deg,
        flight.thrust_amplitude_n,
        r.engines.join(", ")
    );
    for (name, c) in [
        ("synchronised", &r.synchronised),
        ("best", &r.best),
        ("worst", &r.worst),
    ] {
        out.push_str(&format!(
            "  {name:<13} a_v {:.4e} m/s² ({:.4} g, {:<14}) phases [{}]°\n",
            c.a_v_m_s2,
            g(c.a_v_m_s2),
            PaperLevel::rate(c.a_v_m_s2).label(),
            fmt_phases(&c.phases_deg)
        ));
    }
    out.push_str(&format!(
        "  mean over {}^{} phase grid: a_v {:.4e} m/s²; RMS {:.4e} m/s² (= RSS of single engines {:.4e})\n  coherent bound {:.4e} m/s²",
        r.steps,
        r.engines.len().saturating_sub(1),
        r.mean_a_v_m_s2,
        r.rms_a_v_m_s2,
        r.rss_single_a_v_m_s2,
        r.coherent_bound_a_v_m_s2
    ));
    Ok(out)
}

#[derive(Args)]
pub struct BladePassageArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Flight condition: cruise or transition (its 1P thrust is kept).
    #[arg(long, alias = "flight", default_value = "cruise")]
    condition: String,
    /// Rotor (1P) speed, Hz.
    #[arg(long, default_value_t = NOMINAL_ENGINE_HZ)]
    rotor_hz: f64,
    /// Blades per rotor.
    #[arg(long, default_value_t = 3)]
    blades: usize,
    /// Blade-passage thrust amplitude per engine, N (an input: the paper gives none).
    #[arg(long)]
    blade_thrust_n: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort blade-passage <SCENARIO> --blade-thrust-n T [--blades N] [--rotor-hz F]
/// [--condition C] [--json]`
pub fn blade_passage_cmd(args: &BladePassageArgs) -> Result<String, UserError> {
    let flight = condition(&args.condition)?;
    positive("--rotor-hz", args.rotor_hz)?;
    let (sys, engines) = load(&args.scenario)?;
    let r = blade_passage(
        &sys,
        &engines,
        &flight,
        args.rotor_hz,
        args.blades,
        args.blade_thrust_n,
    )?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let mut out = format!(
        "1P and {}/rev, all engines in phase, {} ({}°)\n",
        r.blades, flight.name, flight.incidence_deg
    );
    for (name, l) in [("1P", &r.one_p), ("blade passage", &r.blade_passage)] {
        out.push_str(&format!(
            "  {name:<14} {:>7.3} Hz  {:>7.1} N  a_w [{:.4e}, {:.4e}, {:.4e}]  a_v {:.4e} m/s²\n",
            l.freq_hz,
            l.thrust_amplitude_n,
            l.a_w_m_s2[0],
            l.a_w_m_s2[1],
            l.a_w_m_s2[2],
            l.a_v_m_s2
        ));
    }
    out.push_str(&format!(
        "  total (mean square of the lines) a_v {:.4e} m/s² ({:.4} g, {})\n",
        r.total_a_v_m_s2,
        g(r.total_a_v_m_s2),
        r.total_paper_level
    ));
    out.push_str("elastic coupled modes up to 1.5 × N_b f:\n");
    for m in &r.modes {
        out.push_str(&format!("  {:>9.3} Hz  {}\n", m.frequency_hz, m.label));
    }
    out.push_str("a_w, a_v: RMS, m/s²");
    Ok(out)
}

#[derive(Args)]
pub struct SeatMapArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: PathBuf,
    /// Seat component to move.
    #[arg(long, default_value = "pilot")]
    seat: String,
    /// Modal airframe component to attach to (nearest node).
    #[arg(long, default_value = "airframe")]
    airframe: String,
    /// Floor points `x,y,z` (m), repeatable; default: a 4 × 3 cabin grid at z = 0.35 m.
    #[arg(long = "at", allow_hyphen_values = true)]
    at: Vec<String>,
    /// Flight condition: cruise or transition.
    #[arg(long, alias = "flight", default_value = "cruise")]
    condition: String,
    /// Engine speed, Hz.
    #[arg(long, default_value_t = NOMINAL_ENGINE_HZ)]
    speed_hz: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

fn parse_point(s: &str) -> Result<[f64; 3], UserError> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| UserError(format!("--at '{s}': {e}")))?;
    match v[..] {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok([x, y, z]),
        _ => Err(UserError(format!(
            "--at '{s}': expected three finite numbers x,y,z"
        ))),
    }
}

/// The default cabin grid: x ∈ {−1, −1.5, −2, −2.5} m, y ∈ {0.45, 0, −0.45} m, z = 0.35 m.
pub fn default_cabin_grid() -> Vec<[f64; 3]> {
    let mut pts = Vec::new();
    for x in [-1.0, -1.5, -2.0, -2.5] {
        for y in [0.45, 0.0, -0.45] {
            pts.push([x, y, 0.35]);
        }
    }
    pts
}

/// `uam-comfort seat-map <SCENARIO> [--seat S] [--airframe A] [--at x,y,z ...] [--condition C]
/// [--speed-hz F] [--json]`
pub fn seat_map_cmd(args: &SeatMapArgs) -> Result<String, UserError> {
    let flight = condition(&args.condition)?;
    positive("--speed-hz", args.speed_hz)?;
    let points = if args.at.is_empty() {
        default_cabin_grid()
    } else {
        args.at
            .iter()
            .map(|s| parse_point(s))
            .collect::<Result<_, _>>()?
    };
    let spec = read_spec(&args.scenario)?;
    let r = seat_map(
        &spec,
        &args.seat,
        &args.airframe,
        &points,
        &flight,
        args.speed_hz,
    )
    .map_err(|e| UserError(format!("{}: {e}", args.scenario.display())))?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let mut out = format!(
        "seat '{}' moved over {} points, all engines in phase at {} Hz, {} ({}°, {} N)\n",
        r.seat,
        r.locations.len(),
        r.speed_hz,
        flight.name,
        flight.incidence_deg,
        flight.thrust_amplitude_n
    );
    out.push_str(&format!(
        "  {:>7} {:>7} {:>7}  {:<26} {:>8}  {:>11} {:>8}  level\n",
        "x_m", "y_m", "z_m", "attached_to", "offset_m", "a_v_m_s2", "a_v_g"
    ));
    for l in &r.locations {
        out.push_str(&format!(
            "  {:>7.3} {:>7.3} {:>7.3}  {:<26} {:>8.3}  {:>11.4e} {:>8.4}  {}\n",
            l.position_m[0],
            l.position_m[1],
            l.position_m[2],
            l.attached_to,
            l.offset_m,
            l.a_v_m_s2,
            g(l.a_v_m_s2),
            l.paper_level
        ));
    }
    out.push_str("each point: rigid (offset) attachment to the nearest airframe floor node");
    Ok(out)
}

#[derive(Args)]
pub struct VibratoryLoadsArgs {
    /// Airspeed, m/s.
    #[arg(long, default_value_t = 60.0)]
    airspeed_m_s: f64,
    /// Angle between rotor shaft and flight path, degrees (the paper's incidence).
    #[arg(long, default_value_t = 10.0)]
    incidence_deg: f64,
    /// Rotor speed, Hz.
    #[arg(long, default_value_t = NOMINAL_ENGINE_HZ)]
    rotor_hz: f64,
    /// Steady rotor thrust, N (default: a quarter of the paper vehicle's weight, 3824 kg).
    #[arg(long, default_value_t = 3824.17 * STANDARD_GRAVITY_M_S2 / 4.0)]
    thrust_n: f64,
    /// Air density, kg/m³ (ISA sea level).
    #[arg(long, default_value_t = 1.225)]
    air_density: f64,
    /// Rotor radius, m (XV-15: 3.81).
    #[arg(long, default_value_t = 3.81)]
    radius_m: f64,
    /// Blades (XV-15: 3).
    #[arg(long, default_value_t = 3)]
    blades: usize,
    /// Solidity (XV-15: 0.089).
    #[arg(long, default_value_t = 0.089)]
    solidity: f64,
    /// Blade lift slope, 1/rad.
    #[arg(long, default_value_t = 5.7)]
    lift_slope: f64,
    /// Linear blade twist, degrees (XV-15 linear equivalent: −41).
    #[arg(long, default_value_t = -41.0, allow_hyphen_values = true)]
    twist_deg: f64,
    /// Fractional lift dissimilarity of one blade.
    #[arg(long, default_value_t = 0.02)]
    dissimilarity: f64,
    /// Residual unbalance m_u e, kg m (overrides --balance-grade).
    #[arg(long)]
    unbalance_kg_m: Option<f64>,
    /// Balance quality grade G, mm/s (ISO 21940-11), with --rotor-mass-kg.
    #[arg(long, default_value_t = 6.3)]
    balance_grade: f64,
    /// Rotating mass for the balance grade, kg.
    #[arg(long, default_value_t = 50.0)]
    rotor_mass_kg: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort vibratory-loads [--airspeed-m-s V] [--incidence-deg A] [--rotor-hz F]
/// [--thrust-n T] [rotor options] [--json]`
pub fn vibratory_loads_cmd(args: &VibratoryLoadsArgs) -> Result<String, UserError> {
    positive("--rotor-hz", args.rotor_hz)?;
    let unbalance = match args.unbalance_kg_m {
        Some(u) => u,
        None => {
            positive("--balance-grade", args.balance_grade)?;
            positive("--rotor-mass-kg", args.rotor_mass_kg)?;
            unbalance_from_grade_kg_m(args.rotor_mass_kg, args.balance_grade, args.rotor_hz)
        }
    };
    let rotor = RotorSpec {
        radius_m: args.radius_m,
        blades: args.blades,
        solidity: args.solidity,
        lift_slope_per_rad: args.lift_slope,
        twist_rad: args.twist_deg.to_radians(),
        dissimilarity: args.dissimilarity,
        unbalance_kg_m: unbalance,
    };
    let op = OperatingPoint {
        airspeed_m_s: args.airspeed_m_s,
        incidence_deg: args.incidence_deg,
        rotor_hz: args.rotor_hz,
        thrust_n: args.thrust_n,
        air_density_kg_m3: args.air_density,
    };
    let r = vibratory_loads(&rotor, &op)?;
    if args.json {
        return Ok(serde_json::to_string(&serde_json::json!({
            "rotor": rotor, "operating_point": op, "loads": r
        }))?);
    }
    Ok(format!(
        "rotor R = {} m, {} blades, σ = {}, a = {} /rad, twist {}°; V = {} m/s at {}°, {} Hz, T = {:.1} N\n\
         advance ratio μ = {:.4}, inflow λ = {:.4}, C_T = {:.3e}, root collective θ₀ = {:.2}°\n\
         1P thrust of one blade: {:.1} N ({:.1} % of its share)\n\
         1P hub thrust (dissimilarity {} %): {:.1} N ({:.2} % of T) — the paper assumes 10 %\n\
         unbalance {:.4e} kg m → rotating in-plane force {:.1} N",
        rotor.radius_m,
        rotor.blades,
        rotor.solidity,
        rotor.lift_slope_per_rad,
        args.twist_deg,
        op.airspeed_m_s,
        op.incidence_deg,
        op.rotor_hz,
        op.thrust_n,
        r.advance_ratio,
        r.inflow_ratio,
        r.thrust_coefficient,
        r.collective_rad.to_degrees(),
        r.blade_1p_thrust_n,
        100.0 * r.blade_1p_thrust_n / (op.thrust_n / rotor.blades as f64),
        100.0 * rotor.dissimilarity,
        r.hub_1p_thrust_n,
        100.0 * r.hub_1p_ratio,
        rotor.unbalance_kg_m,
        r.unbalance_force_n
    ))
}
