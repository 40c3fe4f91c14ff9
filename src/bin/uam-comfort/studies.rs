//! Studies beyond `seat-response`/`desync`: `seat-vs-floor`, `speed-sweep`, `phases`,
//! `blade-passage`, `seat-map`, `vibratory-loads` (docs/analyses.md). Every study reads the
//! scenario's operation; options such as `--speed-hz` are what-if overrides of it.

use crate::UserError;
use crate::analyses::{
    GridArgs, Loaded, StudyArgs, describe_flight, positive, set_speed, with_speed,
};
use clap::Args;
use uam_comfort::analyses::harmonics::blade_passage;
use uam_comfort::analyses::loads::{
    OperatingPoint, RotorSpec, unbalance_from_grade_kg_m, vibratory_loads,
};
use uam_comfort::analyses::phases::phase_sensitivity;
use uam_comfort::analyses::seat_map::seat_map;
use uam_comfort::analyses::seat_vs_floor::seat_vs_floor;
use uam_comfort::analyses::speed_sweep::speed_sweep;
use uam_comfort::dynamics::frf::linear_grid;
use uam_comfort::iso2631::comfort::{PaperLevel, STANDARD_GRAVITY_M_S2};
use uam_comfort::model::operation::{PAPER_CRUISE_INCIDENCE_DEG, PAPER_SPEED_HZ};

fn g(a: f64) -> f64 {
    a / STANDARD_GRAVITY_M_S2
}

#[derive(Args)]
pub struct SeatVsFloorArgs {
    #[command(flatten)]
    study: StudyArgs,
    /// Every rotor at this speed, Hz, instead of the scenario's (a what-if for the SEAT value).
    #[arg(long)]
    nominal_hz: Option<f64>,
    #[command(flatten)]
    grid: GridArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort seat-vs-floor <SCENARIO> [--condition C] [--occupant O] [--nominal-hz F]
/// [--freq-min F --freq-max F --points N] [--json]`. JSON: a list, one entry per occupant.
pub fn seat_vs_floor_cmd(args: &SeatVsFloorArgs) -> Result<String, UserError> {
    let freqs = args.grid.grid()?;
    let loaded = Loaded::new(&args.study)?;
    let op = with_speed(&loaded, "--nominal-hz", args.nominal_hz)?;
    let (study, flight) = loaded.study(&args.study, op)?;
    let all = loaded.at(seat_vs_floor(&study, flight, &freqs))?;
    if args.json {
        return Ok(serde_json::to_string(&all)?);
    }
    let mut out = String::new();
    for r in &all {
        out.push_str(&format!(
            "occupant {}: seat pad vs floor (z), every turning rotor at f with its 1P load, {}\n",
            r.occupant,
            describe_flight(&r.flight)
        ));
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
            "SEAT (ISO 10326-1, Wk, the flight's lines; strongest at {} Hz) = {:.4}\n",
            r.nominal_frequency_hz, r.seat_value
        ));
    }
    out.push_str("accelerations: peak, m/s²");
    Ok(out)
}

#[derive(Args)]
pub struct SpeedSweepArgs {
    #[command(flatten)]
    study: StudyArgs,
    /// Lowest speed of the reference rotor (its 1P frequency), Hz.
    #[arg(long, default_value_t = 2.0)]
    speed_min: f64,
    /// Highest speed of the reference rotor, Hz.
    #[arg(long, default_value_t = 20.0)]
    speed_max: f64,
    /// Number of speeds (linear spacing).
    #[arg(long, default_value_t = 181)]
    points: usize,
    /// Blades per rotor for --blade-thrust-n (default: each rotor's own).
    #[arg(long, requires = "blade_thrust_n")]
    blades: Option<u32>,
    /// Every rotor's blade-passage thrust, N, instead of the scenario's (a what-if: the paper
    /// gives none).
    #[arg(long)]
    blade_thrust_n: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// The scenario's operation with every rotor's blade-passage thrust set when the option is given.
fn with_blade_passage(
    loaded: &Loaded,
    thrust_n: Option<f64>,
    blades: Option<u32>,
) -> Result<uam_comfort::model::operation::OperationSpec, UserError> {
    let mut op = loaded.spec.operation_or_default();
    if let Some(t) = thrust_n {
        if !(t.is_finite() && t >= 0.0) {
            return Err(UserError(format!(
                "--blade-thrust-n: must be finite and >= 0 N, got {t}"
            )));
        }
        if let Some(b) = blades
            && !(2..=12).contains(&b)
        {
            return Err(UserError(format!(
                "--blades: must be between 2 and 12, got {b}"
            )));
        }
        op.set_blade_passage(t, blades);
    }
    Ok(op)
}

/// `uam-comfort speed-sweep <SCENARIO> [--condition C] [--occupant O] [--speed-min F
/// --speed-max F --points N] [--blades N] [--blade-thrust-n T] [--json]`. JSON: a list, one
/// entry per occupant.
pub fn speed_sweep_cmd(args: &SpeedSweepArgs) -> Result<String, UserError> {
    positive("--speed-min", args.speed_min)?;
    let (lo, hi) =
        crate::options::freq_range("--speed-min", "--speed-max", args.speed_min, args.speed_max)?;
    let speeds = linear_grid(lo, hi, crate::options::points("--points", args.points)?)?;
    let loaded = Loaded::new(&args.study)?;
    let modes = loaded.modes()?;
    let op = with_blade_passage(&loaded, args.blade_thrust_n, args.blades)?;
    let (study, flight) = loaded.study(&args.study, op)?;
    let all = loaded.at(speed_sweep(&study, flight, &speeds, &modes))?;
    if args.json {
        return Ok(serde_json::to_string(&all)?);
    }
    let mut out = String::new();
    for r in &all {
        out.push_str(&format!(
            "occupant {}: comfort vs rotor speed (reference rotor {}, the others in proportion), {}\n",
            r.occupant,
            r.reference_rotor,
            describe_flight(&r.flight)
        ));
        if !r.blade_passage_orders.is_empty() {
            out.push_str(&format!(
                "with the blade-passage lines ({}P)\n",
                r.blade_passage_orders
                    .iter()
                    .map(u32::to_string)
                    .collect::<Vec<_>>()
                    .join("P, ")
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
    }
    out.push_str("a_w, a_v: RMS, m/s² (seat surface, Wd/Wd/Wk, k = 1)");
    Ok(out)
}

#[derive(Args)]
pub struct PhasesArgs {
    #[command(flatten)]
    study: StudyArgs,
    /// Every rotor at this speed, Hz, instead of the scenario's (a what-if).
    #[arg(long)]
    speed_hz: Option<f64>,
    /// Phase steps per rotor on the search grid (the first rotor fixed at 0).
    #[arg(long, default_value_t = 36)]
    steps: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort phases <SCENARIO> [--condition C] [--occupant O] [--speed-hz F] [--steps N]
/// [--json]`. JSON: a list, one entry per occupant.
pub fn phases_cmd(args: &PhasesArgs) -> Result<String, UserError> {
    let loaded = Loaded::new(&args.study)?;
    let op = with_speed(&loaded, "--speed-hz", args.speed_hz)?;
    let (study, flight) = loaded.study(&args.study, op)?;
    let all = loaded.at(phase_sensitivity(&study, flight, args.steps))?;
    if args.json {
        return Ok(serde_json::to_string(&all)?);
    }
    let fmt_phases = |p: &[f64]| {
        p.iter()
            .map(|x| format!("{x:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut out = String::new();
    for r in &all {
        out.push_str(&format!(
            "occupant {}: rotor phase offsets at {} Hz, {}; rotors: {}\n",
            r.occupant,
            r.speed_hz,
            describe_flight(&r.flight),
            r.engines.join(", ")
        ));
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
            "  mean over {}^{} phase grid: a_v {:.4e} m/s²; RMS {:.4e} m/s² (= RSS of single rotors {:.4e})\n  coherent bound {:.4e} m/s²\n",
            r.steps,
            r.engines.len().saturating_sub(1),
            r.mean_a_v_m_s2,
            r.rms_a_v_m_s2,
            r.rss_single_a_v_m_s2,
            r.coherent_bound_a_v_m_s2
        ));
    }
    out.push_str("synchronised: the scenario's own phases (offsets 0)");
    Ok(out)
}

#[derive(Args)]
pub struct BladePassageArgs {
    #[command(flatten)]
    study: StudyArgs,
    /// Every rotor at this speed, Hz, instead of the scenario's (a what-if).
    #[arg(long)]
    rotor_hz: Option<f64>,
    /// Blades per rotor for --blade-thrust-n (default: each rotor's own).
    #[arg(long)]
    blades: Option<u32>,
    /// Every rotor's blade-passage thrust, N, instead of the scenario's `loads_nb` (the paper
    /// gives none).
    #[arg(long)]
    blade_thrust_n: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `uam-comfort blade-passage <SCENARIO> [--blade-thrust-n T] [--blades N] [--rotor-hz F]
/// [--condition C] [--occupant O] [--json]`. JSON: a list, one entry per occupant.
pub fn blade_passage_cmd(args: &BladePassageArgs) -> Result<String, UserError> {
    let loaded = Loaded::new(&args.study)?;
    let modes = loaded.modes()?;
    let mut op = with_blade_passage(&loaded, args.blade_thrust_n, args.blades)?;
    set_speed(&mut op, "--rotor-hz", args.rotor_hz)?;
    let (study, flight) = loaded.study(&args.study, op)?;
    let all = loaded.at(blade_passage(&study, flight, &modes))?;
    if args.json {
        return Ok(serde_json::to_string(&all)?);
    }
    let mut out = String::new();
    for r in &all {
        out.push_str(&format!(
            "occupant {}: 1P and {}/rev lines, {}\n",
            r.occupant,
            r.blades,
            describe_flight(&r.flight)
        ));
        for (name, l) in [("1P", &r.one_p), ("blade passage", &r.blade_passage)] {
            out.push_str(&format!(
                "  {name:<14} from {:>7.3} Hz  a_w [{:.4e}, {:.4e}, {:.4e}]  a_v {:.4e} m/s²\n",
                l.freq_hz, l.a_w_m_s2[0], l.a_w_m_s2[1], l.a_w_m_s2[2], l.a_v_m_s2
            ));
        }
        out.push_str(&format!(
            "  total (mean square of the lines) a_v {:.4e} m/s² ({:.4} g, {})\n",
            r.total_a_v_m_s2,
            g(r.total_a_v_m_s2),
            r.total_paper_level
        ));
        out.push_str("elastic coupled modes up to 1.5 × the highest line:\n");
        for m in &r.modes {
            out.push_str(&format!("  {:>9.3} Hz  {}\n", m.frequency_hz, m.label));
        }
    }
    out.push_str("a_w, a_v: RMS, m/s²");
    Ok(out)
}

#[derive(Args)]
pub struct SeatMapArgs {
    /// Scenario file (JSON, docs/scenario.md).
    scenario: std::path::PathBuf,
    /// Seat component to move (default: the first occupant).
    #[arg(long, alias = "occupant")]
    seat: Option<String>,
    /// Structure component to attach to (nearest node; default: the one the seat is on).
    #[arg(long, alias = "airframe")]
    structure: Option<String>,
    /// Floor points `x,y,z` (m), repeatable; default: the structure's `_floor` nodes (or all its
    /// nodes).
    #[arg(long = "at", allow_hyphen_values = true)]
    at: Vec<String>,
    /// Flight condition (default: the first).
    #[arg(long, alias = "flight")]
    condition: Option<String>,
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

/// `uam-comfort seat-map <SCENARIO> [--seat S] [--structure C] [--at x,y,z ...] [--condition C]
/// [--json]`
pub fn seat_map_cmd(args: &SeatMapArgs) -> Result<String, UserError> {
    let points = args
        .at
        .iter()
        .map(|s| parse_point(s))
        .collect::<Result<Vec<_>, _>>()?;
    let study_args = StudyArgs {
        scenario: args.scenario.clone(),
        condition: args.condition.clone(),
        occupant: args.seat.clone(),
    };
    let loaded = Loaded::new(&study_args)?;
    let seat = match &args.seat {
        Some(s) => s.clone(),
        None => loaded
            .at(uam_comfort::analyses::response::select_occupants(
                &loaded.spec,
                None,
            ))?
            .remove(0),
    };
    let points = if points.is_empty() {
        loaded.at(uam_comfort::analyses::seat_map::default_points(
            &loaded.spec,
            &seat,
            args.structure.as_deref(),
        ))?
    } else {
        points
    };
    let r = loaded.at(seat_map(
        &loaded.spec,
        &seat,
        args.structure.as_deref(),
        &points,
        args.condition.as_deref(),
    ))?;
    if args.json {
        return Ok(serde_json::to_string(&r)?);
    }
    let mut out = format!(
        "occupant {}: seat moved over {} points on '{}', {}\n",
        r.seat,
        r.locations.len(),
        r.structure,
        describe_flight(&r.flight)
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
    if let Some(best) = r
        .locations
        .iter()
        .min_by(|a, b| a.a_v_m_s2.total_cmp(&b.a_v_m_s2))
    {
        out.push_str(&format!(
            "best seat position: {:?} m on {} (a_v {:.4e} m/s²)\n",
            best.position_m, best.attached_to, best.a_v_m_s2
        ));
    }
    out.push_str(
        "each point: the seat's connection moved to the nearest structure node (rigid offset)",
    );
    Ok(out)
}

#[derive(Args)]
pub struct VibratoryLoadsArgs {
    /// Airspeed, m/s.
    #[arg(long, default_value_t = 60.0)]
    airspeed_m_s: f64,
    /// Angle between rotor shaft and flight path, degrees (the paper's incidence).
    #[arg(long, default_value_t = PAPER_CRUISE_INCIDENCE_DEG)]
    incidence_deg: f64,
    /// Rotor speed, Hz.
    #[arg(long, default_value_t = PAPER_SPEED_HZ)]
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
