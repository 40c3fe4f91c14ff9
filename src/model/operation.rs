//! Operating conditions of a scenario: the rotors and their hub loads, the flight conditions, and
//! what the default analysis evaluates. This is the one operation model: the report, every study,
//! the CLI and the app read their loads from here.
//!
//! # Rotors and hub loads
//! A rotor sits on any node `"<component>/<node>"` (an airframe node, a wing station, a boom tip).
//! Its vibratory hub loads are two harmonics, each a full 6-component load with an amplitude and a
//! phase per component: the 1P line (once per revolution: imbalance, edgewise inflow) at the rotor
//! speed `Ω/2π` and the blade-passage line at `N_b Ω/2π`. Component `c` of the harmonic of order
//! `h` (1 or `N_b`) is the real load `A_c cos(h Ω t + φ_c + h φ_r)` with `φ_r` the rotor's phase
//! (its azimuth at t = 0), i.e. the complex amplitude `A_c e^{i(φ_c + h φ_r)}`.
//!
//! Loads are given in the hub frame `h`: `x_h` along the thrust (shaft) axis, `y_h` the vehicle's
//! lateral axis, `z_h = x_h × y_h`. A rotor at incidence α (its thrust axis α above the vehicle's
//! x axis, pitched about y) has
//! `x_h = (cos α, 0, sin α)`, `y_h = (0, 1, 0)`, `z_h = (−sin α, 0, cos α)` in vehicle axes
//! (x forward, y left, z up): α = 0 is a pusher/puller propeller, 90° a lift rotor, and a
//! tilt-rotor's α changes between flight conditions. Forces and moments rotate alike,
//! `F_vehicle = R(α) F_h`, `M_vehicle = R(α) M_h`, `R = [x_h y_h z_h]`.
//!
//! # Flight conditions
//! A flight condition gives every rotor a default incidence and then, in order, settings for a
//! rotor or a group of rotors (selected by rotor name first, then by group name): incidence,
//! whether it turns (lift rotors stop in cruise; a stopped rotor contributes exactly nothing), its
//! speed, and its hub loads in that condition. Later settings override earlier ones.
//!
//! # Defaults
//! Optional in a scenario file: a file without an `operation` section gets
//! [`OperationSpec::paper_default`] — every engine (an input named `<component>/<node>/fx`) a
//! rotor with the paper's 160 N 1P vibratory thrust at 10 Hz, in phase, in cruise (10°) and
//! transition (45°) (paper Table 4). These are the only place the paper's operating constants live.

use crate::model::validate::fmt_num;
use nalgebra::{Rotation3, Vector3};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The paper's 1P vibratory thrust amplitude per engine, N (Table 4: 10 % of the static thrust).
pub const PAPER_THRUST_1P_N: f64 = 160.0;
/// The paper's nominal engine (1P) frequency, Hz.
pub const PAPER_SPEED_HZ: f64 = 10.0;
/// Blade count of the XV-15 proprotor.
pub const XV15_BLADES: u32 = 3;
/// The paper's cruise thrust incidence, degrees (Table 4).
pub const PAPER_CRUISE_INCIDENCE_DEG: f64 = 10.0;
/// The paper's hover-to-cruise transition thrust incidence, degrees (Table 4).
pub const PAPER_TRANSITION_INCIDENCE_DEG: f64 = 45.0;

/// Operating conditions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperationSpec {
    /// The rotors (any number, on any node).
    pub rotors: Vec<RotorSpec>,
    /// Flight conditions evaluated by the report (at least one).
    pub flights: Vec<FlightSpec>,
    /// Settings of the frequency-domain views.
    #[serde(default)]
    pub analysis: AnalysisSpec,
}

/// Sense of rotation about the thrust axis `x_h` (right-hand rule: `Ccw` is a positive rotation
/// about `+x_h`, counter-clockwise seen from ahead of the rotor looking back along the thrust).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Spin {
    /// Positive about `+x_h`.
    #[default]
    Ccw,
    /// Negative about `+x_h`.
    Cw,
}

impl Spin {
    /// +1 for `Ccw`, −1 for `Cw`.
    pub fn sign(self) -> f64 {
        match self {
            Spin::Ccw => 1.0,
            Spin::Cw => -1.0,
        }
    }

    /// `"ccw"` or `"cw"`, as in the scenario file.
    pub fn name(self) -> &'static str {
        match self {
            Spin::Ccw => "ccw",
            Spin::Cw => "cw",
        }
    }

    /// The other sense (a mirrored rotor).
    pub fn reversed(self) -> Self {
        match self {
            Spin::Ccw => Spin::Cw,
            Spin::Cw => Spin::Ccw,
        }
    }
}

/// One harmonic of the hub loads in the hub frame: peak amplitudes and phases per component.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HubLoads {
    /// Peak force amplitudes along `x_h` (thrust), `y_h`, `z_h`, N.
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub force_n: [f64; 3],
    /// Phases of the forces, degrees.
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub force_phase_deg: [f64; 3],
    /// Peak moment amplitudes about `x_h` (torque), `y_h`, `z_h`, N m.
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub moment_n_m: [f64; 3],
    /// Phases of the moments, degrees.
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub moment_phase_deg: [f64; 3],
}

fn is_zero3(v: &[f64; 3]) -> bool {
    v.iter().all(|x| *x == 0.0)
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl HubLoads {
    /// A thrust-only harmonic of peak amplitude `thrust_n` (the paper's 1P load).
    pub fn thrust(thrust_n: f64) -> Self {
        Self {
            force_n: [thrust_n, 0.0, 0.0],
            ..Self::default()
        }
    }

    /// True when every amplitude is zero.
    pub fn is_zero(&self) -> bool {
        self.force_n
            .iter()
            .chain(&self.moment_n_m)
            .all(|a| *a == 0.0)
    }

    /// Complex amplitudes `[F_x, F_y, F_z, M_x, M_y, M_z]` in the hub frame with an extra phase
    /// `extra_rad` added to every component: `A_c e^{i(φ_c + extra)}`.
    pub fn complex_hub(&self, extra_rad: f64) -> [Complex64; 6] {
        std::array::from_fn(|c| {
            let (a, phi) = if c < 3 {
                (self.force_n[c], self.force_phase_deg[c])
            } else {
                (self.moment_n_m[c - 3], self.moment_phase_deg[c - 3])
            };
            Complex64::from_polar(a, phi.to_radians() + extra_rad)
        })
    }
}

/// The rotation hub frame → vehicle axes at incidence α: a rotation by −α about the vehicle's y
/// axis, `R = [cos α, 0, −sin α; 0, 1, 0; sin α, 0, cos α]`, whose columns are the hub axes
/// `x_h` (the thrust axis, `(cos α, 0, sin α)`), `y_h`, `z_h`.
pub fn hub_to_vehicle(incidence_deg: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::y_axis(), -incidence_deg.to_radians())
}

/// Rotates a hub-frame load `[F; M]` into vehicle axes: `[R F; R M]`.
pub fn load_in_vehicle_axes(hub: &[Complex64; 6], incidence_deg: f64) -> [Complex64; 6] {
    let r = hub_to_vehicle(incidence_deg);
    std::array::from_fn(|k| {
        let (block, row) = (k / 3 * 3, k % 3);
        (0..3).map(|j| hub[block + j] * r[(row, j)]).sum()
    })
}

/// One rotor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// Unique rotor name (labels every result, selects the rotor in a flight condition).
    pub name: String,
    /// Hub node `"<component>/<node>"` where the loads act (and the rotor's mass sits).
    pub node: String,
    /// Optional group ("lift", "cruise", "left"): a flight condition can set a whole group.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub group: String,
    /// Sense of rotation about the thrust axis.
    #[serde(default)]
    pub spin: Spin,
    /// Number of blades N_b (the blade-passage line sits at `N_b × speed`).
    pub blades: u32,
    /// Rotor speed, Hz (rev/s); the 1P line sits at this frequency.
    pub speed_hz: f64,
    /// Rotor phase φ_r (azimuth at t = 0), degrees: shifts the 1P line by φ_r and the N_b/rev
    /// line by `N_b φ_r`.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub phase_deg: f64,
    /// Mass the rotor adds at its hub node, kg; 0 where the component already carries it (the
    /// paper's engines are point masses of the wing beams).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub mass_kg: f64,
    /// Rotary inertia the rotor adds at its hub node, about its own centre, diagonal in the
    /// vehicle axes `[I_xx, I_yy, I_zz]`, kg m².
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub inertia_kg_m2: [f64; 3],
    /// 1P hub loads (hub frame) in every flight condition unless a flight sets others.
    #[serde(default)]
    pub loads_1p: HubLoads,
    /// N_b/rev (blade-passage) hub loads (hub frame); zero leaves the line out.
    #[serde(default, skip_serializing_if = "HubLoads::is_zero")]
    pub loads_nb: HubLoads,
}

impl RotorSpec {
    /// The paper's engine as a rotor named `name` at hub `node`: 160 N 1P thrust at 10 Hz, phase
    /// 0, XV-15 blade count, no blade-passage load, no added mass.
    pub fn paper(name: &str, node: &str) -> Self {
        Self {
            name: name.to_owned(),
            node: node.to_owned(),
            group: String::new(),
            spin: Spin::Ccw,
            blades: XV15_BLADES,
            speed_hz: PAPER_SPEED_HZ,
            phase_deg: 0.0,
            mass_kg: 0.0,
            inertia_kg_m2: [0.0; 3],
            loads_1p: HubLoads::thrust(PAPER_THRUST_1P_N),
            loads_nb: HubLoads::default(),
        }
    }

    /// Rotor speed in rpm.
    pub fn speed_rpm(&self) -> f64 {
        self.speed_hz * 60.0
    }
}

/// What a flight condition sets for a rotor or a group of rotors; unset fields keep the rotor's
/// own values (or an earlier setting's).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSetting {
    /// A rotor name or a group name (rotor names are matched first).
    pub select: String,
    /// Incidence of these rotors' thrust axis, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub incidence_deg: Option<f64>,
    /// Whether they turn (false: stopped, no load at all).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turning: Option<bool>,
    /// Their speed in this condition, Hz.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_hz: Option<f64>,
    /// Their 1P hub loads in this condition.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loads_1p: Option<HubLoads>,
    /// Their N_b/rev hub loads in this condition.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loads_nb: Option<HubLoads>,
}

/// A flight condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSpec {
    /// Name, e.g. "cruise".
    pub name: String,
    /// Default incidence of every rotor's thrust axis above the vehicle's x axis, degrees.
    pub incidence_deg: f64,
    /// Per rotor or group settings, applied in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rotors: Vec<RotorSetting>,
}

impl FlightSpec {
    /// The paper's cruise (10°).
    pub fn cruise() -> Self {
        Self {
            name: "cruise".to_owned(),
            incidence_deg: PAPER_CRUISE_INCIDENCE_DEG,
            rotors: Vec::new(),
        }
    }

    /// The paper's hover-to-cruise transition (45°).
    pub fn transition() -> Self {
        Self {
            name: "transition".to_owned(),
            incidence_deg: PAPER_TRANSITION_INCIDENCE_DEG,
            rotors: Vec::new(),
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
    /// Most points of the response views (`analyses::report::spectrum_grid`: log-spaced plus
    /// clusters at the resonances).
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

/// The harmonic a load line belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Harmonic {
    /// Once per revolution.
    OneP,
    /// Blade passage, `N_b` per revolution.
    BladePassage,
}

/// A rotor's state in one flight condition, after the flight's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorState {
    /// Index into [`OperationSpec::rotors`].
    pub rotor: usize,
    /// Whether it turns.
    pub turning: bool,
    /// Speed, Hz.
    pub speed_hz: f64,
    /// Incidence of the thrust axis, degrees.
    pub incidence_deg: f64,
    /// 1P hub loads (hub frame).
    pub loads_1p: HubLoads,
    /// N_b/rev hub loads (hub frame).
    pub loads_nb: HubLoads,
}

/// One load line of one rotor: a complex 6-component load in vehicle axes at the hub node.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadLine {
    /// Index into [`OperationSpec::rotors`].
    pub rotor: usize,
    /// Which harmonic.
    pub harmonic: Harmonic,
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// `[F_x, F_y, F_z, M_x, M_y, M_z]` complex peak amplitudes in vehicle axes, N and N m.
    pub load: [Complex64; 6],
}

impl OperationSpec {
    /// The paper's operation for the given engine hub nodes: a rotor per node (named after it)
    /// with 160 N 1P thrust at 10 Hz, in phase, XV-15 blade count, no blade-passage load, no
    /// added mass (the wing beams carry the engines); cruise and transition.
    pub fn paper_default(engine_nodes: &[String]) -> Self {
        Self {
            rotors: engine_nodes
                .iter()
                .map(|node| RotorSpec::paper(node, node))
                .collect(),
            flights: vec![FlightSpec::cruise(), FlightSpec::transition()],
            analysis: AnalysisSpec::default(),
        }
    }

    /// Indices of the rotors a setting selects: the rotor of that name, else every rotor of that
    /// group (empty when it names neither).
    pub fn select(&self, select: &str) -> Vec<usize> {
        if let Some(i) = self.rotors.iter().position(|r| r.name == select) {
            return vec![i];
        }
        (0..self.rotors.len())
            .filter(|&i| !self.rotors[i].group.is_empty() && self.rotors[i].group == select)
            .collect()
    }

    /// Index of the flight condition named `name`.
    pub fn flight_index(&self, name: &str) -> Option<usize> {
        self.flights.iter().position(|f| f.name == name)
    }

    /// Every rotor's state in flight condition `flight` (index into `flights`): the rotor's own
    /// values, the flight's incidence, then the flight's settings in order.
    pub fn rotor_states(&self, flight: usize) -> Vec<RotorState> {
        let Some(f) = self.flights.get(flight) else {
            return Vec::new();
        };
        let mut states: Vec<RotorState> = self
            .rotors
            .iter()
            .enumerate()
            .map(|(i, r)| RotorState {
                rotor: i,
                turning: true,
                speed_hz: r.speed_hz,
                incidence_deg: f.incidence_deg,
                loads_1p: r.loads_1p,
                loads_nb: r.loads_nb,
            })
            .collect();
        for setting in &f.rotors {
            for i in self.select(&setting.select) {
                let s = &mut states[i];
                if let Some(v) = setting.incidence_deg {
                    s.incidence_deg = v;
                }
                if let Some(v) = setting.turning {
                    s.turning = v;
                }
                if let Some(v) = setting.speed_hz {
                    s.speed_hz = v;
                }
                if let Some(v) = setting.loads_1p {
                    s.loads_1p = v;
                }
                if let Some(v) = setting.loads_nb {
                    s.loads_nb = v;
                }
            }
        }
        states
    }

    /// The load lines of rotor states: per turning rotor its 1P line and, where it has
    /// blade-passage loads, its N_b/rev line, in vehicle axes. Stopped rotors give no line.
    pub fn lines_of(&self, states: &[RotorState]) -> Vec<LoadLine> {
        let mut lines = Vec::with_capacity(2 * states.len());
        for s in states.iter().filter(|s| s.turning) {
            let Some(r) = self.rotors.get(s.rotor) else {
                continue;
            };
            let phase = r.phase_deg.to_radians();
            if !s.loads_1p.is_zero() {
                lines.push(LoadLine {
                    rotor: s.rotor,
                    harmonic: Harmonic::OneP,
                    freq_hz: s.speed_hz,
                    load: load_in_vehicle_axes(&s.loads_1p.complex_hub(phase), s.incidence_deg),
                });
            }
            if !s.loads_nb.is_zero() {
                let nb = f64::from(r.blades);
                lines.push(LoadLine {
                    rotor: s.rotor,
                    harmonic: Harmonic::BladePassage,
                    freq_hz: nb * s.speed_hz,
                    load: load_in_vehicle_axes(
                        &s.loads_nb.complex_hub(nb * phase),
                        s.incidence_deg,
                    ),
                });
            }
        }
        lines
    }

    /// The load lines of flight condition `flight`.
    pub fn lines(&self, flight: usize) -> Vec<LoadLine> {
        self.lines_of(&self.rotor_states(flight))
    }

    /// A line's source label: `"<rotor> 1P"` or `"<rotor> <N_b>P"`.
    pub fn line_label(&self, line: &LoadLine) -> String {
        let Some(r) = self.rotors.get(line.rotor) else {
            return String::new();
        };
        match line.harmonic {
            Harmonic::OneP => format!("{} 1P", r.name),
            Harmonic::BladePassage => format!("{} {}P", r.name, r.blades),
        }
    }
}

impl OperationSpec {
    /// Every rotor at `speed_hz` in every flight condition (a study's what-if; flight settings
    /// of speed are dropped).
    pub fn set_speed_hz(&mut self, speed_hz: f64) {
        for r in &mut self.rotors {
            r.speed_hz = speed_hz;
        }
        for f in &mut self.flights {
            for s in &mut f.rotors {
                s.speed_hz = None;
            }
        }
    }

    /// Every rotor's blade-passage load a thrust of `thrust_n` (peak, along `x_h`), and its blade
    /// count `blades` when given, in every flight condition (flight settings of N_b/rev loads are
    /// dropped).
    pub fn set_blade_passage(&mut self, thrust_n: f64, blades: Option<u32>) {
        for r in &mut self.rotors {
            r.loads_nb = HubLoads::thrust(thrust_n);
            if let Some(b) = blades {
                r.blades = b;
            }
        }
        for f in &mut self.flights {
            for s in &mut f.rotors {
                s.loads_nb = None;
            }
        }
    }
}

/// An operation value that cannot be used, with its place in the scenario.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct OperationError {
    /// Where, e.g. `operation.rotors[2].speed_hz`.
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
/// Largest hub load amplitude accepted, N or N m (far above any rotor: a unit mix-up trips it).
pub const MAX_HUB_LOAD: f64 = 1e8;
/// Most blades a rotor may have.
pub const MAX_BLADES: u32 = 12;

fn check_loads(l: &HubLoads, p: &str) -> Result<(), OperationError> {
    for (field, values, unit) in [
        ("force_n", &l.force_n, "N"),
        ("moment_n_m", &l.moment_n_m, "N m"),
    ] {
        for (k, a) in values.iter().enumerate() {
            check(
                a.is_finite() && *a >= 0.0 && *a <= MAX_HUB_LOAD,
                format!("{p}.{field}[{k}]"),
                format!(
                    "must be finite, >= 0 and <= {MAX_HUB_LOAD:e} {unit} (a peak amplitude), got {}",
                    fmt_num(*a)
                ),
            )?;
        }
    }
    for (field, values) in [
        ("force_phase_deg", &l.force_phase_deg),
        ("moment_phase_deg", &l.moment_phase_deg),
    ] {
        for (k, a) in values.iter().enumerate() {
            check(
                a.is_finite(),
                format!("{p}.{field}[{k}]"),
                format!("must be finite, got {}", fmt_num(*a)),
            )?;
        }
    }
    Ok(())
}

fn check_speed(v: f64, path: String) -> Result<(), OperationError> {
    check(
        v.is_finite() && v > 0.0 && v <= MAX_ANALYSIS_FREQ_HZ,
        path,
        format!(
            "must be finite, > 0 and <= {MAX_ANALYSIS_FREQ_HZ} Hz, got {}",
            fmt_num(v)
        ),
    )
}

fn check_incidence(v: f64, path: String) -> Result<(), OperationError> {
    check(
        v.is_finite() && (-180.0..=180.0).contains(&v),
        path,
        format!("must be between -180 and 180 degrees, got {}", fmt_num(v)),
    )
}

impl OperationSpec {
    /// Checks the numbers (finite, in range), that rotor names are unique, that hub nodes are
    /// written `"<component>/<node>"`, and that every flight setting selects a rotor or group
    /// and gives no load to a stopped rotor. Whether the nodes exist is checked by
    /// [`crate::model::validate::validate`] against the components.
    pub fn validate(&self) -> Result<(), OperationError> {
        for (i, r) in self.rotors.iter().enumerate() {
            self.validate_rotor(i, r)?;
        }
        check(
            !self.flights.is_empty(),
            "operation.flights".to_owned(),
            "needs at least one flight condition".to_owned(),
        )?;
        for (i, f) in self.flights.iter().enumerate() {
            self.validate_flight(i, f)?;
        }
        self.validate_analysis()
    }

    fn validate_rotor(&self, i: usize, r: &RotorSpec) -> Result<(), OperationError> {
        let p = |field: &str| format!("operation.rotors[{i}].{field}");
        check(
            !r.name.is_empty() && !r.name.chars().any(char::is_control),
            p("name"),
            "must be non-empty, without control characters".to_owned(),
        )?;
        if let Some(j) = self.rotors[..i].iter().position(|o| o.name == r.name) {
            return Err(OperationError {
                path: p("name"),
                reason: format!("'{}' is also the name of operation.rotors[{j}]", r.name),
            });
        }
        if !r.group.is_empty()
            && let Some(j) = self.rotors.iter().position(|o| o.name == r.group)
        {
            return Err(OperationError {
                path: p("group"),
                reason: format!(
                    "'{}' is the name of rotor operation.rotors[{j}]; a group needs its own name",
                    r.group
                ),
            });
        }
        check(
            r.node.split('/').count() == 2 && !r.node.starts_with('/') && !r.node.ends_with('/'),
            p("node"),
            format!("must be '<component>/<node>', got '{}'", r.node),
        )?;
        check_speed(r.speed_hz, p("speed_hz"))?;
        check(
            r.phase_deg.is_finite(),
            p("phase_deg"),
            format!("must be finite, got {}", fmt_num(r.phase_deg)),
        )?;
        check(
            (1..=MAX_BLADES).contains(&r.blades),
            p("blades"),
            format!("must be between 1 and {MAX_BLADES}, got {}", r.blades),
        )?;
        check(
            r.mass_kg.is_finite() && r.mass_kg >= 0.0 && r.mass_kg <= 1e5,
            p("mass_kg"),
            format!(
                "must be finite, >= 0 and <= 1e5 kg, got {}",
                fmt_num(r.mass_kg)
            ),
        )?;
        for (k, v) in r.inertia_kg_m2.iter().enumerate() {
            check(
                v.is_finite() && *v >= 0.0 && *v <= 1e6,
                p(&format!("inertia_kg_m2[{k}]")),
                format!("must be finite, >= 0 and <= 1e6 kg m², got {}", fmt_num(*v)),
            )?;
        }
        check_loads(&r.loads_1p, &p("loads_1p"))?;
        check_loads(&r.loads_nb, &p("loads_nb"))
    }

    fn validate_flight(&self, i: usize, f: &FlightSpec) -> Result<(), OperationError> {
        let p = format!("operation.flights[{i}]");
        check(
            !f.name.is_empty() && !f.name.chars().any(char::is_control),
            format!("{p}.name"),
            "must be non-empty, without control characters".to_owned(),
        )?;
        if let Some(j) = self.flights[..i].iter().position(|o| o.name == f.name) {
            return Err(OperationError {
                path: format!("{p}.name"),
                reason: format!("'{}' is also the name of operation.flights[{j}]", f.name),
            });
        }
        check_incidence(f.incidence_deg, format!("{p}.incidence_deg"))?;
        for (k, s) in f.rotors.iter().enumerate() {
            let q = format!("{p}.rotors[{k}]");
            if self.select(&s.select).is_empty() {
                let mut known: Vec<&str> = self.rotors.iter().map(|r| r.name.as_str()).collect();
                known.extend(
                    self.rotors
                        .iter()
                        .filter(|r| !r.group.is_empty())
                        .map(|r| r.group.as_str()),
                );
                let hint = crate::model::validate::closest(&s.select, &known)
                    .map(|x| format!(" (did you mean '{x}'?)"))
                    .unwrap_or_default();
                return Err(OperationError {
                    path: format!("{q}.select"),
                    reason: format!("'{}' names no rotor and no rotor group{hint}", s.select),
                });
            }
            if let Some(v) = s.incidence_deg {
                check_incidence(v, format!("{q}.incidence_deg"))?;
            }
            if let Some(v) = s.speed_hz {
                check_speed(v, format!("{q}.speed_hz"))?;
            }
            for (field, loads) in [("loads_1p", &s.loads_1p), ("loads_nb", &s.loads_nb)] {
                if let Some(l) = loads {
                    check_loads(l, &format!("{q}.{field}"))?;
                    check(
                        s.turning != Some(false) || l.is_zero(),
                        format!("{q}.{field}"),
                        format!(
                            "'{}' is stopped in this condition (turning: false), so it carries no load; remove the load or let it turn",
                            s.select
                        ),
                    )?;
                }
            }
        }
        Ok(())
    }

    fn validate_analysis(&self) -> Result<(), OperationError> {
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
        )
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
        assert_eq!(op.rotors[0].speed_rpm(), 600.0);
        op.rotors[0].speed_hz = -1.0;
        let e = op.validate().unwrap_err();
        assert_eq!(e.path, "operation.rotors[0].speed_hz");
        assert!(e.to_string().contains("got -1"), "{e}");
        op.rotors[0].speed_hz = 10.0;
        op.analysis.freq_max_hz = f64::NAN;
        assert_eq!(
            op.validate().unwrap_err().path,
            "operation.analysis.freq_max_hz"
        );
    }

    #[test]
    fn operation_section_round_trips_and_refuses_unknown_fields() {
        let op = OperationSpec::paper_default(&["w/e".to_owned()]);
        let text = serde_json::to_string(&op).unwrap();
        assert_eq!(serde_json::from_str::<OperationSpec>(&text).unwrap(), op);
        let e = serde_json::from_str::<OperationSpec>(&text.replace("\"speed_hz\"", "\"sped_hz\""))
            .unwrap_err();
        assert!(e.to_string().contains("sped_hz"), "{e}");
    }

    /// The hub frame is a proper rotation (orthonormal columns, det +1) that takes the thrust axis
    /// to `(cos α, 0, sin α)` — the paper's thrust direction.
    #[test]
    fn hub_frame_is_a_rotation_taking_thrust_to_the_incidence() {
        for alpha in [-30.0, 0.0, 10.0, 45.0, 90.0, 135.0] {
            let r = hub_to_vehicle(alpha);
            let m = r.matrix();
            assert!((m.transpose() * m - nalgebra::Matrix3::identity()).amax() < 1e-15);
            assert!((m.determinant() - 1.0).abs() < 1e-15);
            let t = load_in_vehicle_axes(&HubLoads::thrust(1.0).complex_hub(0.0), alpha);
            let a = f64::to_radians(alpha);
            assert!((t[0].re - a.cos()).abs() < 1e-15 && (t[2].re - a.sin()).abs() < 1e-15);
            assert!(t[1].norm() == 0.0 && t[3..].iter().all(|m| m.norm() == 0.0));
        }
    }

    fn two_groups() -> OperationSpec {
        let mut op = OperationSpec::paper_default(&["a/n1".into(), "a/n2".into(), "a/n3".into()]);
        op.rotors[0].group = "lift".into();
        op.rotors[1].group = "lift".into();
        op.rotors[2].name = "pusher".into();
        op.rotors[2].loads_nb = HubLoads::thrust(10.0);
        op.flights[0].rotors = vec![
            RotorSetting {
                select: "lift".into(),
                turning: Some(false),
                ..RotorSetting::default()
            },
            RotorSetting {
                select: "pusher".into(),
                incidence_deg: Some(0.0),
                speed_hz: Some(20.0),
                ..RotorSetting::default()
            },
        ];
        op
    }

    /// Settings select by rotor then group, apply in order; stopped rotors give no line; the
    /// blade-passage line sits at N_b × speed with phase N_b φ_r.
    #[test]
    fn flight_settings_resolve_per_rotor_and_group() {
        let mut op = two_groups();
        op.validate().unwrap();
        op.rotors[2].phase_deg = 10.0;
        let lines = op.lines(0);
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert!(lines.iter().all(|l| l.rotor == 2));
        assert_eq!(lines[0].freq_hz, 20.0);
        assert_eq!(lines[1].freq_hz, 60.0);
        assert!((lines[0].load[0].arg().to_degrees() - 10.0).abs() < 1e-12);
        assert!((lines[1].load[0].arg().to_degrees() - 30.0).abs() < 1e-12);
        assert_eq!(op.line_label(&lines[1]), "pusher 3P");
        // Transition: every rotor turns at 45°.
        assert_eq!(op.lines(1).len(), 4);
    }

    #[test]
    fn unknown_selection_and_loaded_stopped_rotor_are_refused() {
        let mut op = two_groups();
        op.flights[0].rotors[0].select = "lifd".into();
        let e = op.validate().unwrap_err();
        assert_eq!(e.path, "operation.flights[0].rotors[0].select");
        assert!(e.reason.contains("did you mean 'lift'"), "{e}");
        let mut op = two_groups();
        op.flights[0].rotors[0].loads_1p = Some(HubLoads::thrust(5.0));
        let e = op.validate().unwrap_err();
        assert_eq!(e.path, "operation.flights[0].rotors[0].loads_1p");
        assert!(e.reason.contains("stopped"), "{e}");
    }
}
